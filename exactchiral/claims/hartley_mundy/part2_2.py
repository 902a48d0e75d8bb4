"""Seed 002 (Hartley & Mundy) §2:2, the fundamental matrix, first part: the cross-product notation (2.11), the
essential matrix, (2.12)-(2.13) with their oriented form, Propositions 2.1-2.2, the general form of H fixing
[I | 0]; plus §2:1.5's count of the freedom left by P_0 = [I | 0], which the normal form decides.  Propositions
2.3-2.5, the factorisation, Lemma 2.6, Theorems 2.7-2.8 and §2:2.3 are in :mod:`.part2_2_2`.

Convention: u'^T F u = 0 (u in image 1, camera P; u' in image 2, camera P'); every "=" between homogeneous
objects holds up to a nonzero scale (§1:2), so F's, cameras and points are compared projectively and the exact
scales are recorded in the evidence.  Instances: camera pairs with det M of both signs, one or both cameras at
infinity, coincident centres where a statement needs distinct ones (counted vacuous), points finite, at
infinity, behind the cameras, on the baseline (images at the epipoles).

Extraction garbles (not errata): the text after Proposition 2.2 uses M^* without defining it; it must be the
cofactor matrix det(M) M^{-T} (the identity is false with the adjugate: see the evidence of
``hartley-mundy/proposition-2.2/identity``).  Proposition 2.1 (3) names the cameras (J, J').  The proof of
Lemma 2.6 writes "t F = 0" for t^T F = 0.  §2:2.3 writes "P' x = u'" for P' x = beta u' (equal as points), and
step 1 of its algorithm "u_i^T F u_i = 0" for u'_i^T F u_i = 0.

Errata: (2.11) (E62), Proposition 2.1 (4) and (6) (E63), "(P'H, PH)" (E64), the general form of H with
[I | 0] H^{-1} = [I | 0] (E65), §2:1.5's "three degrees of freedom" (E66), the uniqueness of the reconstructed
point (E67) and Theorem 2.8 on the baseline (E68).
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ... import generate as gen
from ...chirality import realizations as rz
from ...errors import PointError
from ...estimation import fundamental_theory as ft
from ...estimation import gauge
from ...estimation import oriented_epipolar as oe
from ...floating import fundamental_theory as ffl
from ...floating import geometry as fgeo
from ...floating import tensors as ftens
from ...geometry import Camera
from ...numbers import Matrix, Vector, hstack, identity, projectively_equal, sign
from ...tensors import fundamental_matrix, skew
from ...tensors.estimation import EstimationError, estimate_fundamental
from ...tensors.reconstruction_equations import basic_reconstruction_matrix
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from . import _cameras as cams
from ._part2_common import (WITNESS_CAMERA, _F, _distinct_centres, _epipoles, _image, _pair_with_point, _ratio,
    _reconstruction, _src, _witness_pair, gen_ba, gen_finite_pair, gen_general_pair, gen_identity, proportional)


def _printed_215(inst) -> Outcome:
    """Setting P_0 = [I | 0] still leaves three degrees of freedom. ... If desired, however, it is possible to constrain
    the solution completely by specifying three arbitrary points to lie on the plane at infinity.

    As printed: with P_0 = [I | 0] the projective freedom is 3 (beyond the scale of each free camera), and three
    points on the plane at infinity remove it completely."""
    nz = gauge.ba_nullity(inst["cameras"], inst["points"])
    left = len(gauge.plane_fixing_stabiliser()) - 1
    ok = nz["projective_freedom"] == 3 and left == 0
    return Outcome(ok, "" if ok else f"the Jacobian's null space has dimension {nz['nullity']} = "
                                     f"{nz['projective_freedom']} + {nz['camera_scales']} camera scales, spanned by "
                                     f"the gauge directions: {nz['projective_freedom']} projective degrees of "
                                     f"freedom, not 3; fixing the plane at infinity leaves {left}",
                   {**nz, "freedom_after_fixing_plane_at_infinity": left})


@checks("hartley-mundy/section-2.1.5/free-parameters", _src("§2:1.5", "projective reconstruction, P_0 = [I | 0]"),
        "text claim", generate=gen_ba, default_instances=8,
        erratum=Erratum(
            corrected="Setting P_0 = [I | 0] leaves four degrees of freedom (15 - 11): H = [[I, 0], [v^T, k]]; "
                      "specifying the plane at infinity (three points on it) fixes v and leaves the scaling diag(1, "
                      "1, 1, k) about the centre of P_0, which must be fixed separately (e.g. one more point "
                      "coordinate)",
            errata_id="E66 seed 002 §2:1.5", kind="error", printed_check=_printed_215,
            witness=lambda: {"cameras": [Camera(ft.I0), Camera(WITNESS_CAMERA)],
                             "points": [Vector(v) for v in ([1, 2, 3], [2, -1, 1], [0, 1, 4], [3, 3, 1],
                                                            [-1, 2, 2], [1, -3, 5], [2, 2, -1], [4, 0, 3])]}))
def check_free_parameters(inst) -> Outcome:
    """Fixing P_0 = [I | 0] leaves 4 = 15 - 11 projective degrees of freedom: the plane at infinity (3) and a scaling
    about the first centre (1), H = [[I, 0], [v^T, k]].  In the LM parametrisation of §2:1.5 (3D points and the 12
    entries of each P_i, i > 0) the Jacobian's null space is spanned by these 4 gauge directions and one scale per free
    camera; fixing the plane at infinity leaves the 1-dimensional diag(1, 1, 1, k), which fixes every point at infinity.

    Exactly: the stabiliser {G : [I | 0] G = lambda [I | 0]} is 5-dimensional (4 up to scale); the exact
    Jacobian of §2:1.5's residuals has nullity 4 + (m - 1), its null space spanned by the explicit gauge
    directions (J g = 0, rank of the g's = nullity); the homographies keeping [I | 0] and the plane at infinity
    are diag(lambda, lambda, lambda, k) (2-dimensional, 1 up to scale), and diag(1, 1, 1, 2) fixes the points at
    infinity while changing every other camera [M | t], t != 0."""
    nz = gauge.ba_nullity(inst["cameras"], inst["points"])
    stab = len(gauge.canonical_stabiliser())
    plane = len(gauge.plane_fixing_stabiliser())
    K = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2]])
    moved = all(not proportional(P.matrix @ K.inverse(), P.matrix) for P in inst["cameras"][1:])
    fixes_infinity = all(K @ Vector(list(x) + [0]) == Vector(list(x) + [0]) for x in inst["points"][:3])
    ok = (stab == 5 and plane == 2 and nz["projective_freedom"] == 4 and nz["gauge_spans_null_space"]
          and gauge.stabilises_canonical_camera(K) and moved and fixes_infinity)
    return Outcome(ok, "" if ok else f"nullity data {nz}, stabiliser dims {stab}, {plane}",
                   {**nz, "stabiliser_dimension": stab, "plane_fixing_stabiliser_dimension": plane})


def gen_plane_homography(src) -> dict:
    """v and k != 0 (k = 1 in about a quarter of the draws: the printed form), and a point of P^3."""
    k = fmpq(1) if src.integer(0, 3) == 0 else cams.SCALES[src.integer(0, len(cams.SCALES) - 1)]
    X = Vector(list(gen.integer_vector(src, 3, 5, nonzero=False)) + [src.integer(-2, 2)])
    if X.is_zero():
        X = Vector([0, 0, 0, 1])
    return {"v": gen.integer_vector(src, 3, 5, nonzero=False), "k": fmpq(k), "X": X,
            "on_plane": src.boolean(), "idx": src.integer(0, 2)}


def _printed_general_form(inst) -> Outcome:
    """It may be easily verified that a matrix of the type H = [[I, 0], [v^T, 1]] is the general form for a 4 x 4 matrix
    satisfying the condition [I | 0] H^{-1} = [I | 0].

    As printed: every H with [I | 0] H^{-1} = [I | 0] is [[I, 0], [v^T, 1]] (up to scale)."""
    H = ft.plane_homography(inst["v"], inst["k"])
    holds = gauge.stabilises_canonical_camera(H)
    printed_form = H[3, 3] == H[0, 0]  # mu [[I, 0], [v^T, 1]] has equal (1, 1) and (4, 4) entries
    ok = (not holds) or printed_form
    return Outcome(ok, "" if ok else f"H = [[I, 0], [v^T, {inst['k']}]] satisfies [I | 0] H^-1 = [I | 0] but is not "
                                     "a multiple of any [[I, 0], [v^T, 1]]", {"H": H})


@checks("hartley-mundy/section-2.2.2/general-form-of-H", _src("§2:2.2", "normal form, the general form of H"),
        "text claim", generate=gen_plane_homography, default_instances=15,
        erratum=Erratum(corrected="the general form is H = [[I, 0], [v^T, k]] with k != 0 (the scaling k about the "
                                  "first centre is not removed by the scale of H)",
                        errata_id="E65 seed 002 §2:2.2 general form of H", kind="error",
                        printed_check=_printed_general_form,
                        witness={"v": Vector([0, 0, 0]), "k": fmpq(2), "X": Vector([0, 0, 0, 1]), "on_plane": False,
                                 "idx": 0}))
def check_general_form_of_H(inst) -> Outcome:
    """The 4x4 matrices H with [I | 0] H^{-1} = [I | 0] are exactly H = [[I, 0], [v^T, k]], k != 0; the choice of (v, k)
    is the choice of the plane at infinity: H maps x to infinity iff (v^T, k) x = 0.

    Both inclusions: [[I, 0], [v^T, k]] satisfies [I | 0] H^{-1} = [I | 0]; conversely the solutions G = H^{-1}
    of [I | 0] G = lambda [I | 0] (a linear system, :func:`~exactchiral.estimation.gauge.canonical_stabiliser`) are
    5-dimensional with top block lambda [I | 0], so those with lambda = 1 are [[I, 0], [w^T, kappa]] and their
    inverses [[I, 0], [-w^T / kappa, 1 / kappa]]: every k occurs.  And H x is at infinity iff (v^T, k) x = 0,
    on points on and off that plane."""
    v, k = inst["v"], inst["k"]
    H = ft.plane_homography(v, k)
    ok = gauge.stabilises_canonical_camera(H)
    basis = gauge.canonical_stabiliser()
    ok = ok and len(basis) == 5 and all(B[0:3, :] == ft.I0 * B[0, 0] for B in basis)
    Hi = H.inverse()
    ok = ok and Hi[0:3, :] == ft.I0 and Hi[3, 3] == 1 / k
    X = inst["X"]
    if inst["on_plane"]:
        X = Matrix([list(v) + [k]]).nullspace()[inst["idx"]]
    ok = ok and (((H @ X)[3] == 0) == (Vector(list(v) + [k]).dot(X) == 0))
    return Outcome(ok, "" if ok else f"H = {H}", {"H": H})


# =================================================================================================================
# (2.11), the essential matrix
# =================================================================================================================

def gen_cross(src) -> dict:
    return {"t": gen.integer_vector(src, 3, 9), "v": gen.integer_vector(src, 3, 9),
            "M": Matrix([[src.integer(-6, 6) for _ in range(3)] for _ in range(3)])}


def _printed_211(inst) -> Outcome:
    """[t]_x = [[0, -t_x, t_y], [t_x, 0, -t_z], [-t_y, t_z, 0]] (2.11)

    (2.11) as printed is the cross-product matrix: [t]_x v = t x v."""
    t, v = inst["t"], inst["v"]
    got = ft.skew_as_printed(t) @ v
    ok = got == t.cross(v)
    return Outcome(ok, "" if ok else f"printed [t]_x v = {got}, t x v = {t.cross(v)}", {"printed": got})


@checks("hartley-mundy/equation-2.11", _src("§2:2", "(2.11)"), "definition", generate=gen_cross, default_instances=15,
        erratum=Erratum(corrected="[t]_x = [[0, -t_z, t_y], [t_z, 0, -t_x], [-t_y, t_x, 0]]",
                        errata_id="E62 seed 002 (2.11)", kind="typo", printed_check=_printed_211,
                        witness={"t": Vector([2, 3, 5]), "v": Vector([7, -1, 4]), "M": identity(3)}))
def check_equation_2_11(inst) -> Outcome:
    """[t]_x = [[0, -t_z, t_y], [t_z, 0, -t_x], [-t_y, t_x, 0]], so that [t]_x v = t x v; then t x M = [t]_x M (cross
    product with the columns of M) and M x t = M [t]_x (each row of M crossed with t).

    [t]_x v equals the cross product; the column-wise and row-wise cross products (computed as cross
    products) equal [t]_x M and M [t]_x; [t]_x is skew with kernel t."""
    t, v, M = inst["t"], inst["v"], inst["M"]
    S = skew(t)
    ok = S @ v == t.cross(v) and ft.cross_columns(t, M) == S @ M and ft.cross_rows(M, t) == M @ S
    ok = ok and S.T == -S and (S @ t).is_zero()
    return Outcome(ok, "" if ok else "the cross-product identities fail", {"skew": S})


def gen_essential(src) -> dict:
    R = gen.rotation(src, 4)
    c = gen.integer_vector(src, 3, 6)
    X, _ = cams.point(src, Camera(ft.I0), Camera(hstack([R, -(R @ c)])))
    return {"R": R, "c": c, "X": X}


@checks("hartley-mundy/section-2.2/essential-matrix", _src("§2:2", "Longuet-Higgins' essential matrix"), "text claim",
        generate=gen_essential, default_instances=12)
def check_essential_matrix(inst) -> Outcome:
    """For calibrated cameras [I | 0] and [R | -R c] = [R | t] the essential matrix Q = t x R satisfies u'^T Q u = 0 for
    every pair of corresponding points.
    """
    R, c, X = inst["R"], inst["c"], inst["X"]
    t = -(R @ c)
    Q = ft.essential_matrix(R, t)
    u, u2 = ft.I0 @ X, hstack([R, t]) @ X
    r = u2.dot(Q @ u)
    ok = r == 0 and Q == ft.cross_columns(t, R) and Q.rank() == 2
    return Outcome(ok, "" if ok else f"u'^T Q u = {r}", {"Q": Q, "residual": r})


# =================================================================================================================
# (2.12), (2.13) and the oriented form
# =================================================================================================================

def _u_not_epipole(inst) -> bool:
    """Distinct centres and u not the image-1 epipole (the ray of u is not the baseline)."""
    if not _distinct_centres(inst):
        return False
    return not projectively_equal(_image(inst["P"], inst["X"]), inst["P"].matrix @ inst["Q"].cramer_center)


@checks("hartley-mundy/equation-2.12", _src("§2:2.1", "(2.12)"), "text claim", generate=gen_finite_pair,
        default_instances=20, hypothesis=_u_not_epipole)
def check_equation_2_12(inst) -> Outcome:
    """For finite P = [M | -M c], P' = [M' | -M' c'], the ray of u passes through (c; 1) and (M^{-1} u; 0); P' maps them
    to M'(c - c') and M' M^{-1} u, so the epipolar line of u is M'(c - c') x M' M^{-1} u, a line through the epipole
    M'(c - c') (the image of the first centre) containing the image of every point of the ray.
    """
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    u = _image(P, X)
    M, c = P.G, P.center_affine
    M2, c2 = Q.G, Q.center_affine
    far = Vector(list(M.inverse() @ u) + [0])
    C = Vector(list(c) + [1])
    ok = (P.matrix @ C).is_zero() and projectively_equal(P.matrix @ far, u)
    ok = ok and Q.matrix @ C == M2 @ (c - c2) and Q.matrix @ far == M2 @ (M.inverse() @ u)
    line = ft.epipolar_line_212(P, Q, u)
    ok = ok and not line.is_zero() and line.dot(M2 @ (c - c2)) == 0 and line.dot(_image(Q, X)) == 0
    ok = ok and line.dot(Q.matrix @ (C * 3 + far * 5)) == 0
    return Outcome(ok, "" if ok else f"line {line}", {"line": line, "point_kind": inst["point_kind"]})


@checks("hartley-mundy/equation-2.13", _src("§2:2.1", "(2.13)"), "text claim", generate=gen_finite_pair,
        default_instances=20, hypothesis=_distinct_centres)
def check_equation_2_13(inst) -> Outcome:
    """F = [M'(c - c')]_x M' M^{-1} gives the epipolar line (2.12) as F u, and u'^T F u = 0 for every pair of matched
    points u = P x, u' = P' x; it is the fundamental matrix of the pair (equal up to scale to (5.19): F_(5.19) = -det(M)
    F_(2.13)).
    """
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    F = ft.fundamental_213(P, Q)
    u, u2 = _image(P, X), _image(Q, X)
    ok = F @ u == ft.epipolar_line_212(P, Q, u) and u2.dot(F @ u) == 0
    F519 = fundamental_matrix(P, Q)
    ok = ok and F519 == F * (-P.det_G)
    return Outcome(ok, "" if ok else f"F = {F}, residual {u2.dot(F @ u)}", {"F": F})


@checks("hartley-mundy/equation-2.13/oriented", _src("§2:2.1 (2.13) with §4:4", "oriented epipolar constraint"),
        "text claim", generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres,
        proof="hartley_mundy_equation_2_13_oriented", expected="proved", float_check=lambda inst: float_oriented(inst))
def check_equation_2_13_oriented(inst) -> Outcome:
    """The chirality form of F: for any cameras P, P' (finite or not), F = F_(5.19) and e' = P' c_P (c_P the Cramer
    centre) satisfy F P = -[e']_x P', so for x with P x = w u, P' x = w' u' (u' not the epipole) sign((e' x u') . F u) =
    -sign(w w'); for normalised cameras (det M > 0) and finite x with u, u' scaled to last coordinate 1, the sign is -1
    exactly when x is in front of both cameras or behind both.

    The 3x4 identity F P = kappa [e']_x P' with kappa = -1 (:func:`~exactchiral.estimation.oriented_epipolar.
    camera_kappa`); for the image vectors u = P x, u' = P' x (w = w' = 1) and for random positive and negative
    rescalings of u and u' the sign relation; for finite cameras normalised to det M > 0 and finite x (u, u' with
    last coordinate 1) the sign is -1 iff chi(x; P) chi(x; P') > 0."""
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    kappa, F, e2 = oe.camera_kappa(P, Q)
    ok = kappa == oe.KAPPA
    u, u2 = _image(P, X), _image(Q, X)
    at_epipole = projectively_equal(u2, e2)
    ev = {"kappa": kappa, "point_kind": inst["point_kind"], "at_epipole": at_epipole}
    if at_epipole:
        ok = ok and oe.oriented_sign(F, e2, u, u2) == 0
        return Outcome(ok, "" if ok else "nonzero sign at the epipole", ev)
    for w, w2 in ((1, 1), (2, -3), (fmpq(-1, 2), fmpq(-5))):
        s = oe.oriented_sign(F, e2, u / w, u2 / w2)   # P x = w (u / w)
        ok = ok and s == kappa * sign(w * w2)
    if P.is_finite and Q.is_finite and X[3] != 0:
        Pn = P if P.det_G > 0 else P.scaled(-1)
        Qn = Q if Q.det_G > 0 else Q.scaled(-1)
        kn, Fn, en = oe.camera_kappa(Pn, Qn)
        a, b = _image(Pn, X), _image(Qn, X)
        if a[2] != 0 and b[2] != 0:
            s = oe.oriented_sign(Fn, en, a / a[2], b / b[2])
            both = Pn.depth_sign(X) * Qn.depth_sign(X) > 0
            ok = ok and (s == -1) == both
            ev["front_or_behind_both"] = both
    return Outcome(ok, "" if ok else f"sign relation fails ({ev})", ev)


def float_oriented(inst):
    """The float sign of (e' x u') . F u (float F of (5.19), float epipole) vs the exact one."""
    if not _distinct_centres(inst):
        return None
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    _, F, e2 = oe.camera_kappa(P, Q)
    u, u2 = _image(P, X), _image(Q, X)
    exact = oe.oriented_sign(F, e2, u, u2)
    Ff = ftens.fundamental_matrix(P.to_numpy(), Q.to_numpy())
    ef = Q.to_numpy() @ fgeo.cramer_center(P.to_numpy())
    val = float(np.cross(ef, u2.to_numpy()) @ (Ff @ u.to_numpy()))
    scale = float(np.linalg.norm(ef) * np.linalg.norm(u2.to_numpy()) * np.linalg.norm(Ff) * np.linalg.norm(
        u.to_numpy()))
    fs = 0 if abs(val) <= 1e-9 * scale else int(np.sign(val))
    return FloatOutcome(fs == exact, f"float {val!r} vs exact sign {exact}")


# =================================================================================================================
# Proposition 2.1
# =================================================================================================================

def _prop21(part: str) -> Source:
    return Source("002", "§2:2.1", f"Proposition 2.1 ({part})")


@checks("hartley-mundy/proposition-2.1/1", _prop21("1"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_distinct_centres)
def check_prop_2_1_1(inst) -> Outcome:
    """The fundamental matrix of two cameras with distinct centres is a 3x3 matrix of rank 2.

    rank F = 2 for (2.13) / Proposition 2.5's F, and for (5.19)'s (coincident centres give F = 0: vacuous)."""
    P, Q = inst["P"], inst["Q"]
    r, r2 = _F(P, Q).rank(), fundamental_matrix(P, Q).rank()
    ok = r == 2 == r2
    return Outcome(ok, "" if ok else f"rank {r}, (5.19) rank {r2}", {"rank": r})


@checks("hartley-mundy/proposition-2.1/2", _prop21("2"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_distinct_centres)
def check_prop_2_1_2(inst) -> Outcome:
    """If u <-> u' are matching points (u = P x, u' = P' x), then u'^T F u = 0."""
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    r = _image(Q, X).dot(_F(P, Q) @ _image(P, X))
    return Outcome(r == 0, "" if r == 0 else f"residual {r}", {"residual": r, "point_kind": inst["point_kind"]})


@checks("hartley-mundy/proposition-2.1/3", _prop21("3"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_distinct_centres)
def check_prop_2_1_3(inst) -> Outcome:
    """If F is the fundamental matrix of the pair (J, J'), then F^T is the fundamental matrix of (J', J).

    F(J', J) is proportional to F(J, J')^T (computed independently by the same route), and (5.19) gives
    exactly the transpose."""
    P, Q = inst["P"], inst["Q"]
    ok = proportional(_F(Q, P), _F(P, Q).T) and fundamental_matrix(Q, P) == fundamental_matrix(P, Q).T
    return Outcome(ok, "" if ok else "F(J', J) is not F(J, J')^T", {})


def _printed_prop_214(inst) -> Outcome:
    """If p and p' are the two epipoles, then p^T F = F p = 0.

    As printed: p^T F = F p = 0 for an epipole p (either of the two)."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    res = {}
    for name, p in zip(("p (image 1)", "p' (image 2)"), _epipoles(P, Q)):
        res[name] = {"p^T F": F.T @ p, "F p": F @ p}
        if (F.T @ p).is_zero() and (F @ p).is_zero():
            return Outcome(True, "", res)
    return Outcome(False, "no epipole satisfies both p^T F = 0 and F p = 0", res)


@checks("hartley-mundy/proposition-2.1/4", _prop21("4"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_distinct_centres,
        erratum=Erratum(corrected="F p = 0 and p'^T F = 0 (p the epipole of image 1, p' that of image 2)",
                        errata_id="E63 seed 002 Proposition 2.1 (4) and (6)", kind="typo",
                        printed_check=_printed_prop_214, witness=lambda: _witness_pair()))
def check_prop_2_1_4(inst) -> Outcome:
    """If p and p' are the two epipoles (p = P c' in image 1, p' = P' c in image 2), then F p = 0 and p'^T F = 0."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    p, p2 = _epipoles(P, Q)
    e, e2 = ft.epipoles(F)
    ok = (F @ p).is_zero() and (F.T @ p2).is_zero() and projectively_equal(p, e) and projectively_equal(p2, e2)
    return Outcome(ok, "" if ok else "an epipole is not a kernel of F", {"p": p, "p_prime": p2})


@checks("hartley-mundy/proposition-2.1/5", _prop21("5"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_u_not_epipole)
def check_prop_2_1_5(inst) -> Outcome:
    """F u is the epipolar line in the second image of the point u of the first image (u not the epipole): the image of
    the ray of u, a line through the epipole p'.

    F u != 0 contains p' and the images of two points of the ray {x : P x ~ u} (its centre and a particular
    solution of P x = u), for cameras finite or not."""
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    u = _image(P, X)
    F = _F(P, Q)
    line = F @ u
    x0 = P.matrix.solve(u)
    ok = not line.is_zero() and line.dot(_epipoles(P, Q)[1]) == 0
    ok = ok and line.dot(Q.matrix @ x0) == 0 and line.dot(Q.matrix @ (x0 + P.cramer_center * 7)) == 0
    return Outcome(ok, "" if ok else f"F u = {line}", {"line": line, "point_kind": inst["point_kind"]})


def _printed_prop_216(inst) -> Outcome:
    """F factors as a product F = p^T x M, where M is non-singular.

    As printed: F = p^T x M, read as p x M = [p]_x M with p the epipole of image 1 (F p = 0), for some M:
    [p]_x M = F is solvable iff every column of F is orthogonal to p, i.e. p^T F = 0."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    p = _epipoles(P, Q)[0]
    ok = (F.T @ p).is_zero()
    return Outcome(ok, "" if ok else f"[p]_x M = F has no solution M: p^T F = {F.T @ p} != 0", {"p": p})


@checks("hartley-mundy/proposition-2.1/6", _prop21("6"), "proposition", generate=gen_general_pair, default_instances=20,
        hypothesis=_distinct_centres,
        erratum=Erratum(corrected="F = p' x M with p' the epipole of the second image (the left kernel of F) and M "
                                  "non-singular",
                        errata_id="E63 seed 002 Proposition 2.1 (4) and (6)", kind="typo",
                        printed_check=_printed_prop_216, witness=lambda: _witness_pair()))
def check_prop_2_1_6(inst) -> Outcome:
    """F factors as F = p' x M = [p']_x M with M non-singular, p' the epipole of the second image.

    :func:`~exactchiral.estimation.fundamental_theory.factor_into_cameras` gives F = [t]_x M exactly with M
    non-singular and t proportional to p'."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    t, M = ft.factor_into_cameras(F)
    ok = skew(t) @ M == F and M.det() != 0 and projectively_equal(t, _epipoles(P, Q)[1])
    return Outcome(ok, "" if ok else "no factorisation p' x M", {"t": t, "det_M": M.det()})


# =================================================================================================================
# Proposition 2.2 and its identity
# =================================================================================================================

@checks("hartley-mundy/proposition-2.2", _src("§2:2.1", "Proposition 2.2"), "proposition", generate=gen_finite_pair,
        default_instances=20, hypothesis=_distinct_centres, proof="hartley_mundy_proposition_2_2", expected="proved")
def check_prop_2_2(inst) -> Outcome:
    """For P = [M | -M c], P' = [M' | -M' c'] (finite cameras), F = [M'(c' - c)]_x M'M^{-1} = M'^{-T}[c' - c]_x M^{-1} =
    (M'M^{-1})^{-T}[M(c' - c)]_x, equal as projective matrices: the first is det(M') times the second and the third
    det(M) times the second.

    The three forms with the exact factors det M' and det M, and equal to (2.13) times -1 (c - c' against
    c' - c)."""
    P, Q = inst["P"], inst["Q"]
    f1, f2, f3 = ft.proposition_22_forms(P, Q)
    ok = f1 == f2 * Q.det_G and f3 == f2 * P.det_G and f1 == -ft.fundamental_213(P, Q)
    return Outcome(ok, "" if ok else "the three forms are not related by det M', det M",
                   {"ratio_1_2": _ratio(f1, f2), "ratio_3_2": _ratio(f3, f2), "det_M": P.det_G, "det_M'": Q.det_G})



@checks("hartley-mundy/proposition-2.2/identity", _src("§2:2.1", "after Proposition 2.2"), "text claim",
        generate=gen_identity, default_instances=15, proof="hartley_mundy_proposition_2_2_identity", expected="proved")
def check_prop_2_2_identity(inst) -> Outcome:
    """M^* [t]_x = [M t]_x M for every 3x3 matrix M and vector t, where M^* is the cofactor matrix (det(M) M^{-T} for
    invertible M).

    The identity with the cofactor matrix, for singular M too; whether the adjugate reading (M^* = adj M =
    cof(M)^T) holds is recorded per instance (it fails on generic M)."""
    M, t = inst["M"], inst["t"]
    lhs, rhs = ft.cofactor(M) @ skew(t), skew(M @ t) @ M
    ok = lhs == rhs
    adj_holds = ft.cofactor(M).T @ skew(t) == rhs
    return Outcome(ok, "" if ok else f"cof(M)[t]_x = {lhs}, [Mt]_x M = {rhs}",
                   {"rank_M": M.rank(), "adjugate_reading_holds": adj_holds})


# =================================================================================================================
# Proposition 2.3, realisations, the uniqueness of F
# =================================================================================================================

