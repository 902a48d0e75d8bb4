"""Seed 002 (Hartley & Mundy) §2:2, the fundamental matrix: the cross-product notation (2.11), the essential
matrix, (2.12)-(2.13) with their oriented form, Propositions 2.1-2.5, the uniqueness of F given (P, P'), the
normal form and the plane-at-infinity freedom, the factorisation of F into cameras, Lemma 2.6, Theorem 2.7 (with
the constructive H), §2:2.3 point reconstruction and Theorem 2.8; plus §2:1.5's count of the freedom left by
P_0 = [I | 0], which the normal form decides.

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


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def proportional(A, B) -> bool:
    """Projective equality of two matrices (nonzero, one a nonzero multiple of the other)."""
    return projectively_equal(Vector(A.entries()), Vector(B.entries()))


def _ratio(A, B):
    """lambda with A = lambda B (B nonzero, proportional)."""
    a, b = A.entries(), B.entries()
    k = next(i for i, x in enumerate(b) if x != 0)
    return a[k] / b[k]


#: the second camera of the errata witnesses (with P = [I | 0]; det M = 5, centre (-9, -3, 13, 5))
WITNESS_CAMERA = [[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]]


def _witness_pair(**extra) -> dict:
    return {"P": Camera(ft.I0), "Q": Camera(WITNESS_CAMERA), "X": Vector([1, 2, 3, 5]), "point_kind": "finite",
            "coincident": False, **extra}


def _distinct_centres(inst) -> bool:
    return Matrix.from_rows([inst["P"].cramer_center, inst["Q"].cramer_center]).rank() == 2


def _image(P, X):
    return P.matrix @ X


def _pair_with_point(src, finite=False, coincident_every=0, kinds=None) -> dict:
    coincident = coincident_every and src.integer(0, coincident_every - 1) == 0
    P, Q = cams.camera_pair(src, finite=finite, coincident=coincident)
    if coincident:
        X, kind = cams.point(src, P, Q, src.choice(("finite", "infinity", "behind")))
    else:
        X, kind = cams.point(src, P, Q, src.choice(kinds) if kinds else None)
    return {"P": P, "Q": Q, "X": X, "point_kind": kind, "coincident": bool(coincident)}


def gen_finite_pair(src) -> dict:
    """Two finite cameras (det M of either sign, coincident centres in one draw of six) and a point of any kind."""
    return _pair_with_point(src, finite=True, coincident_every=6)


def gen_general_pair(src) -> dict:
    """Two cameras, finite or at infinity (det M of either sign), coincident centres in one draw of six, and a
    point of any kind."""
    return _pair_with_point(src, coincident_every=6)


# =================================================================================================================
# §2:1.5 and §2:2.2: the freedom left by P_0 = [I | 0]
# =================================================================================================================

def _reconstruction(src, m: int) -> dict:
    P0 = Camera(ft.I0)
    others = []
    while len(others) < m - 1:  # centres pairwise distinct (coincident centres leave depths undetermined)
        P = cams.camera(src)
        if all(Matrix.from_rows([P.cramer_center, A.cramer_center]).rank() == 2 for A in [P0] + others):
            others.append(P)
    pts = []
    while len(pts) < 8:
        x = gen.integer_vector(src, 3, 8, nonzero=False)
        xh = Vector(list(x) + [1])
        if all((P.matrix @ xh)[2] != 0 for P in [P0] + others):
            pts.append(x)
    return {"cameras": [P0] + others, "points": pts}


def gen_ba(src) -> dict:
    """P_0 = [I | 0], one to three more cameras (finite or at infinity), eight finite points imaged at finite
    points in every camera (so the image coordinates of §2:1.5 are defined)."""
    return _reconstruction(src, src.integer(2, 4))


def _printed_215(inst) -> Outcome:
    """As printed: with P_0 = [I | 0] the projective freedom is 3 (beyond the scale of each free camera), and three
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
        "text claim",
        "Fixing P_0 = [I | 0] leaves 4 = 15 - 11 projective degrees of freedom: the plane at infinity (3) and a "
        "scaling about the first centre (1), H = [[I, 0], [v^T, k]].  In the LM parametrisation of §2:1.5 (3D "
        "points and the 12 entries of each P_i, i > 0) the Jacobian's null space is spanned by these 4 gauge "
        "directions and one scale per free camera; fixing the plane at infinity leaves the 1-dimensional "
        "diag(1, 1, 1, k), which fixes every point at infinity.",
        generate=gen_ba, default_instances=8,
        erratum=Erratum(
            printed="Setting P_0 = [I | 0] still leaves three degrees of freedom. ... If desired, however, it is "
                    "possible to constrain the solution completely by specifying three arbitrary points to lie on "
                    "the plane at infinity.",
            corrected="Setting P_0 = [I | 0] leaves four degrees of freedom (15 - 11): H = [[I, 0], [v^T, k]]; "
                      "specifying the plane at infinity (three points on it) fixes v and leaves the scaling "
                      "diag(1, 1, 1, k) about the centre of P_0, which must be fixed separately (e.g. one more "
                      "point coordinate)",
            errata_id="E66 seed 002 §2:1.5", kind="error", printed_check=_printed_215,
            witness=lambda: {"cameras": [Camera(ft.I0), Camera(WITNESS_CAMERA)],
                             "points": [Vector(v) for v in ([1, 2, 3], [2, -1, 1], [0, 1, 4], [3, 3, 1],
                                                            [-1, 2, 2], [1, -3, 5], [2, 2, -1], [4, 0, 3])]}))
def check_free_parameters(inst) -> Outcome:
    """Exactly: the stabiliser {G : [I | 0] G = lambda [I | 0]} is 5-dimensional (4 up to scale); the exact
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
    """As printed: every H with [I | 0] H^{-1} = [I | 0] is [[I, 0], [v^T, 1]] (up to scale)."""
    H = ft.plane_homography(inst["v"], inst["k"])
    holds = gauge.stabilises_canonical_camera(H)
    printed_form = H[3, 3] == H[0, 0]  # mu [[I, 0], [v^T, 1]] has equal (1, 1) and (4, 4) entries
    ok = (not holds) or printed_form
    return Outcome(ok, "" if ok else f"H = [[I, 0], [v^T, {inst['k']}]] satisfies [I | 0] H^-1 = [I | 0] but is not "
                                     "a multiple of any [[I, 0], [v^T, 1]]", {"H": H})


@checks("hartley-mundy/section-2.2.2/general-form-of-H", _src("§2:2.2", "normal form, the general form of H"),
        "text claim",
        "The 4x4 matrices H with [I | 0] H^{-1} = [I | 0] are exactly H = [[I, 0], [v^T, k]], k != 0; the "
        "choice of (v, k) is the choice of the plane at infinity: H maps x to infinity iff (v^T, k) x = 0.",
        generate=gen_plane_homography, default_instances=15,
        erratum=Erratum(
            printed="It may be easily verified that a matrix of the type H = [[I, 0], [v^T, 1]] is the general form "
                    "for a 4 x 4 matrix satisfying the condition [I | 0] H^{-1} = [I | 0].",
            corrected="the general form is H = [[I, 0], [v^T, k]] with k != 0 (the scaling k about the first centre "
                      "is not removed by the scale of H)",
            errata_id="E65 seed 002 §2:2.2 general form of H", kind="error", printed_check=_printed_general_form,
            witness={"v": Vector([0, 0, 0]), "k": fmpq(2), "X": Vector([0, 0, 0, 1]), "on_plane": False,
                     "idx": 0}))
def check_general_form_of_H(inst) -> Outcome:
    """Both inclusions: [[I, 0], [v^T, k]] satisfies [I | 0] H^{-1} = [I | 0]; conversely the solutions G = H^{-1}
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
    """(2.11) as printed is the cross-product matrix: [t]_x v = t x v."""
    t, v = inst["t"], inst["v"]
    got = ft.skew_as_printed(t) @ v
    ok = got == t.cross(v)
    return Outcome(ok, "" if ok else f"printed [t]_x v = {got}, t x v = {t.cross(v)}", {"printed": got})


@checks("hartley-mundy/equation-2.11", _src("§2:2", "(2.11)"), "definition",
        "[t]_x = [[0, -t_z, t_y], [t_z, 0, -t_x], [-t_y, t_x, 0]], so that [t]_x v = t x v; then t x M = [t]_x M "
        "(cross product with the columns of M) and M x t = M [t]_x (each row of M crossed with t).",
        generate=gen_cross, default_instances=15,
        erratum=Erratum(
            printed="[t]_x = [[0, -t_x, t_y], [t_x, 0, -t_z], [-t_y, t_z, 0]] (2.11)",
            corrected="[t]_x = [[0, -t_z, t_y], [t_z, 0, -t_x], [-t_y, t_x, 0]]",
            errata_id="E62 seed 002 (2.11)", kind="typo", printed_check=_printed_211,
            witness={"t": Vector([2, 3, 5]), "v": Vector([7, -1, 4]), "M": identity(3)}))
def check_equation_2_11(inst) -> Outcome:
    """[t]_x v equals the cross product; the column-wise and row-wise cross products (computed as cross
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


@checks("hartley-mundy/section-2.2/essential-matrix", _src("§2:2", "Longuet-Higgins' essential matrix"),
        "text claim",
        "For calibrated cameras [I | 0] and [R | -R c] = [R | t] the essential matrix Q = t x R satisfies "
        "u'^T Q u = 0 for every pair of corresponding points.",
        generate=gen_essential, default_instances=12)
def check_essential_matrix(inst) -> Outcome:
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


@checks("hartley-mundy/equation-2.12", _src("§2:2.1", "(2.12)"), "text claim",
        "For finite P = [M | -M c], P' = [M' | -M' c'], the ray of u passes through (c; 1) and (M^{-1} u; 0); "
        "P' maps them to M'(c - c') and M' M^{-1} u, so the epipolar line of u is M'(c - c') x M' M^{-1} u, a line "
        "through the epipole M'(c - c') (the image of the first centre) containing the image of every point of the "
        "ray.",
        generate=gen_finite_pair, default_instances=20, hypothesis=_u_not_epipole)
def check_equation_2_12(inst) -> Outcome:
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


@checks("hartley-mundy/equation-2.13", _src("§2:2.1", "(2.13)"), "text claim",
        "F = [M'(c - c')]_x M' M^{-1} gives the epipolar line (2.12) as F u, and u'^T F u = 0 for every pair of "
        "matched points u = P x, u' = P' x; it is the fundamental matrix of the pair (equal up to scale to (5.19): "
        "F_(5.19) = -det(M) F_(2.13)).",
        generate=gen_finite_pair, default_instances=20, hypothesis=_distinct_centres)
def check_equation_2_13(inst) -> Outcome:
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    F = ft.fundamental_213(P, Q)
    u, u2 = _image(P, X), _image(Q, X)
    ok = F @ u == ft.epipolar_line_212(P, Q, u) and u2.dot(F @ u) == 0
    F519 = fundamental_matrix(P, Q)
    ok = ok and F519 == F * (-P.det_G)
    return Outcome(ok, "" if ok else f"F = {F}, residual {u2.dot(F @ u)}", {"F": F})


@checks("hartley-mundy/equation-2.13/oriented", _src("§2:2.1 (2.13) with §4:4", "oriented epipolar constraint"),
        "text claim",
        "The chirality form of F: for any cameras P, P' (finite or not), F = F_(5.19) and e' = P' c_P (c_P the "
        "Cramer centre) satisfy F P = -[e']_x P', so for x with P x = w u, P' x = w' u' (u' not the epipole) "
        "sign((e' x u') . F u) = -sign(w w'); for normalised cameras (det M > 0) and finite x with u, u' scaled "
        "to last coordinate 1, the sign is -1 exactly when x is in front of both cameras or behind both.",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres,
        proof="hartley_mundy_equation_2_13_oriented", expected="proved",
        float_check=lambda inst: float_oriented(inst))
def check_equation_2_13_oriented(inst) -> Outcome:
    """The 3x4 identity F P = kappa [e']_x P' with kappa = -1 (:func:`~exactchiral.estimation.oriented_epipolar.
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

def _F(P, Q) -> Matrix:
    """F of the pair: (2.13) for finite cameras, else Proposition 2.5 through the normal form."""
    return ft.fundamental_213(P, Q) if P.is_finite and Q.is_finite else ft.fundamental_from_cameras(P, Q)


def _epipoles(P, Q) -> tuple:
    """(p, p'): p = P c_{P'} (image 1), p' = P' c_P (image 2)."""
    return P.matrix @ Q.cramer_center, Q.matrix @ P.cramer_center


def _prop21(part: str) -> Source:
    return Source("002", "§2:2.1", f"Proposition 2.1 ({part})")


@checks("hartley-mundy/proposition-2.1/1", _prop21("1"), "proposition",
        "The fundamental matrix of two cameras with distinct centres is a 3x3 matrix of rank 2.",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres)
def check_prop_2_1_1(inst) -> Outcome:
    """rank F = 2 for (2.13) / Proposition 2.5's F, and for (5.19)'s (coincident centres give F = 0: vacuous)."""
    P, Q = inst["P"], inst["Q"]
    r, r2 = _F(P, Q).rank(), fundamental_matrix(P, Q).rank()
    ok = r == 2 == r2
    return Outcome(ok, "" if ok else f"rank {r}, (5.19) rank {r2}", {"rank": r})


@checks("hartley-mundy/proposition-2.1/2", _prop21("2"), "proposition",
        "If u <-> u' are matching points (u = P x, u' = P' x), then u'^T F u = 0.",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres)
def check_prop_2_1_2(inst) -> Outcome:
    P, Q, X = inst["P"], inst["Q"], inst["X"]
    r = _image(Q, X).dot(_F(P, Q) @ _image(P, X))
    return Outcome(r == 0, "" if r == 0 else f"residual {r}", {"residual": r, "point_kind": inst["point_kind"]})


@checks("hartley-mundy/proposition-2.1/3", _prop21("3"), "proposition",
        "If F is the fundamental matrix of the pair (J, J'), then F^T is the fundamental matrix of (J', J).",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres)
def check_prop_2_1_3(inst) -> Outcome:
    """F(J', J) is proportional to F(J, J')^T (computed independently by the same route), and (5.19) gives
    exactly the transpose."""
    P, Q = inst["P"], inst["Q"]
    ok = proportional(_F(Q, P), _F(P, Q).T) and fundamental_matrix(Q, P) == fundamental_matrix(P, Q).T
    return Outcome(ok, "" if ok else "F(J', J) is not F(J, J')^T", {})


def _printed_prop_214(inst) -> Outcome:
    """As printed: p^T F = F p = 0 for an epipole p (either of the two)."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    res = {}
    for name, p in zip(("p (image 1)", "p' (image 2)"), _epipoles(P, Q)):
        res[name] = {"p^T F": F.T @ p, "F p": F @ p}
        if (F.T @ p).is_zero() and (F @ p).is_zero():
            return Outcome(True, "", res)
    return Outcome(False, "no epipole satisfies both p^T F = 0 and F p = 0", res)


@checks("hartley-mundy/proposition-2.1/4", _prop21("4"), "proposition",
        "If p and p' are the two epipoles (p = P c' in image 1, p' = P' c in image 2), then F p = 0 and "
        "p'^T F = 0.",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres,
        erratum=Erratum(
            printed="If p and p' are the two epipoles, then p^T F = F p = 0.",
            corrected="F p = 0 and p'^T F = 0 (p the epipole of image 1, p' that of image 2)",
            errata_id="E63 seed 002 Proposition 2.1 (4) and (6)", kind="typo", printed_check=_printed_prop_214,
            witness=lambda: _witness_pair()))
def check_prop_2_1_4(inst) -> Outcome:
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    p, p2 = _epipoles(P, Q)
    e, e2 = ft.epipoles(F)
    ok = (F @ p).is_zero() and (F.T @ p2).is_zero() and projectively_equal(p, e) and projectively_equal(p2, e2)
    return Outcome(ok, "" if ok else "an epipole is not a kernel of F", {"p": p, "p_prime": p2})


@checks("hartley-mundy/proposition-2.1/5", _prop21("5"), "proposition",
        "F u is the epipolar line in the second image of the point u of the first image (u not the epipole): "
        "the image of the ray of u, a line through the epipole p'.",
        generate=gen_general_pair, default_instances=20, hypothesis=_u_not_epipole)
def check_prop_2_1_5(inst) -> Outcome:
    """F u != 0 contains p' and the images of two points of the ray {x : P x ~ u} (its centre and a particular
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
    """As printed: F = p^T x M, read as p x M = [p]_x M with p the epipole of image 1 (F p = 0), for some M:
    [p]_x M = F is solvable iff every column of F is orthogonal to p, i.e. p^T F = 0."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    p = _epipoles(P, Q)[0]
    ok = (F.T @ p).is_zero()
    return Outcome(ok, "" if ok else f"[p]_x M = F has no solution M: p^T F = {F.T @ p} != 0", {"p": p})


@checks("hartley-mundy/proposition-2.1/6", _prop21("6"), "proposition",
        "F factors as F = p' x M = [p']_x M with M non-singular, p' the epipole of the second image.",
        generate=gen_general_pair, default_instances=20, hypothesis=_distinct_centres,
        erratum=Erratum(
            printed="F factors as a product F = p^T x M, where M is non-singular.",
            corrected="F = p' x M with p' the epipole of the second image (the left kernel of F) and M non-singular",
            errata_id="E63 seed 002 Proposition 2.1 (4) and (6)", kind="typo", printed_check=_printed_prop_216,
            witness=lambda: _witness_pair()))
def check_prop_2_1_6(inst) -> Outcome:
    """:func:`~exactchiral.estimation.fundamental_theory.factor_into_cameras` gives F = [t]_x M exactly with M
    non-singular and t proportional to p'."""
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    t, M = ft.factor_into_cameras(F)
    ok = skew(t) @ M == F and M.det() != 0 and projectively_equal(t, _epipoles(P, Q)[1])
    return Outcome(ok, "" if ok else "no factorisation p' x M", {"t": t, "det_M": M.det()})


# =================================================================================================================
# Proposition 2.2 and its identity
# =================================================================================================================

@checks("hartley-mundy/proposition-2.2", _src("§2:2.1", "Proposition 2.2"), "proposition",
        "For P = [M | -M c], P' = [M' | -M' c'] (finite cameras), F = [M'(c' - c)]_x M'M^{-1} = "
        "M'^{-T}[c' - c]_x M^{-1} = (M'M^{-1})^{-T}[M(c' - c)]_x, equal as projective matrices: the first is "
        "det(M') times the second and the third det(M) times the second.",
        generate=gen_finite_pair, default_instances=20, hypothesis=_distinct_centres,
        proof="hartley_mundy_proposition_2_2", expected="proved")
def check_prop_2_2(inst) -> Outcome:
    """The three forms with the exact factors det M' and det M, and equal to (2.13) times -1 (c - c' against
    c' - c)."""
    P, Q = inst["P"], inst["Q"]
    f1, f2, f3 = ft.proposition_22_forms(P, Q)
    ok = f1 == f2 * Q.det_G and f3 == f2 * P.det_G and f1 == -ft.fundamental_213(P, Q)
    return Outcome(ok, "" if ok else "the three forms are not related by det M', det M",
                   {"ratio_1_2": _ratio(f1, f2), "ratio_3_2": _ratio(f3, f2), "det_M": P.det_G, "det_M'": Q.det_G})


def gen_identity(src) -> dict:
    """M of rank 3, 2 or 1 and t."""
    rank = src.choice((3, 3, 2, 1))
    while True:
        A = Matrix([[src.integer(-5, 5) for _ in range(3)] for _ in range(rank)])
        B = Matrix([[src.integer(-3, 3) for _ in range(rank)] for _ in range(3)])
        M = B @ A
        if M.rank() == rank:
            return {"M": M, "t": gen.integer_vector(src, 3, 7)}


@checks("hartley-mundy/proposition-2.2/identity", _src("§2:2.1", "after Proposition 2.2"), "text claim",
        "M^* [t]_x = [M t]_x M for every 3x3 matrix M and vector t, where M^* is the cofactor matrix "
        "(det(M) M^{-T} for invertible M).",
        generate=gen_identity, default_instances=15, proof="hartley_mundy_proposition_2_2_identity",
        expected="proved")
def check_prop_2_2_identity(inst) -> Outcome:
    """The identity with the cofactor matrix, for singular M too; whether the adjugate reading (M^* = adj M =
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

def gen_candidate_F(src) -> dict:
    """A camera pair (distinct centres) and a candidate F: the pair's F times a scale, or a random F, or the
    true F plus a small random perturbation, or F^T."""
    inst = _pair_with_point(src)
    P, Q = inst["P"], inst["Q"]
    F = _F(P, Q)
    kind = src.choice(("true", "true", "random", "perturbed", "transpose"))
    if kind == "true":
        C = F * src.choice(cams.SCALES)
    elif kind == "random":
        C = Matrix([[src.integer(-5, 5) for _ in range(3)] for _ in range(3)])
    elif kind == "perturbed":
        C = F + Matrix([[src.integer(-1, 1) for _ in range(3)] for _ in range(3)])
    else:
        C = F.T
    inst.update(candidate=C, candidate_kind=kind)
    return inst


@checks("hartley-mundy/proposition-2.3", _src("§2:2.2", "Proposition 2.3"), "proposition",
        "A matrix F satisfies u'^T F u = 0 for all matched points of the cameras P, P' iff P'^T F P is "
        "skew-symmetric ((P, P') is then a realisation of F).",
        generate=gen_candidate_F, default_instances=20, hypothesis=_distinct_centres,
        directions={"if": 5, "only_if": 5})
def check_prop_2_3(inst) -> Outcome:
    """only_if: P'^T F P skew => the residual vanishes at every point (checked on the instance's point and on
    random points x^T A x for A = P'^T F P, which is 0 for skew A).  if: P'^T F P not skew => a witness point x
    (a unit vector or a sum of two) with x^T S x != 0, S the symmetric part, whose images violate the
    constraint (and P x, P' x are image points: neither is 0)."""
    P, Q, F, X = inst["P"], inst["Q"], inst["candidate"], inst["X"]
    A = Q.matrix.T @ F @ P.matrix
    if ft.is_skew(A):
        r = _image(Q, X).dot(F @ _image(P, X))
        ok = r == 0 and all(v.dot(A @ v) == 0 for v in (Vector([1, 2, 3, 4]), Vector([-2, 0, 5, 1])))
        return Outcome(ok, "" if ok else f"skew but residual {r}", {"kind": inst["candidate_kind"]},
                       direction="only_if")
    S = A + A.T
    basis = [Vector([1 if k == i else 0 for k in range(4)]) for i in range(4)]
    cands = basis + [basis[i] + basis[j] for i in range(4) for j in range(i + 1, 4)]
    x = next(v for v in cands if v.dot(S @ v) != 0)
    r = _image(Q, x).dot(F @ _image(P, x))
    ok = r != 0 and not _image(P, x).is_zero() and not _image(Q, x).is_zero()
    return Outcome(ok, "" if ok else "no violating match found", {"witness_point": x, "residual": r,
                                                                   "kind": inst["candidate_kind"]},
                   direction="if")


def gen_realisation_ambiguity(src) -> dict:
    inst = _pair_with_point(src)
    inst["H"] = gen.homography(src, 4, det_sign=src.choice((1, -1)))
    return inst


def _printed_ambiguity(inst) -> Outcome:
    """As printed: (P'H, PH) is also a realisation of F, i.e. (PH)^T F (P'H) is skew-symmetric."""
    P, Q, H = inst["P"], inst["Q"], inst["H"]
    F = _F(P, Q)
    A = (P.matrix @ H).T @ F @ (Q.matrix @ H)
    ok = ft.is_skew(A)
    return Outcome(ok, "" if ok else "(P'H, PH) is not a realisation of F: (PH)^T F (P'H) is not skew",
                   {"symmetric_part": A + A.T})


@checks("hartley-mundy/section-2.2.2/realisation-ambiguity", _src("§2:2.2", "after Proposition 2.3"), "text claim",
        "If P'^T F P is skew-symmetric then so is H^T P'^T F P H for every non-singular H, so (P, P') and (PH, P'H) "
        "are both realisations of F.",
        generate=gen_realisation_ambiguity, default_instances=15, hypothesis=_distinct_centres,
        erratum=Erratum(
            printed="This shows that (P, P') and (P'H, PH) are both realizations of the matrix F.",
            corrected="(P, P') and (PH, P'H) are both realisations of F",
            errata_id="E64 seed 002 §2:2.2 (P'H, PH)", kind="typo", printed_check=_printed_ambiguity,
            witness=lambda: _witness_pair(H=identity(4))))
def check_realisation_ambiguity(inst) -> Outcome:
    P, Q, H = inst["P"], inst["Q"], inst["H"]
    F = _F(P, Q)
    ok = ft.is_realisation(F, P, Q) and ft.is_realisation(F, Camera(P.matrix @ H), Camera(Q.matrix @ H))
    return Outcome(ok, "" if ok else "(PH, P'H) is not a realisation", {})


@checks("hartley-mundy/section-2.2.2/projective-transform", _src("§2:2.2", "projective transform of a reconstruction"),
        "text claim",
        "Replacing P by P H^{-1} and x by H x leaves the image point u = P x unchanged, for every non-singular H.",
        generate=gen_realisation_ambiguity, default_instances=12)
def check_projective_transform(inst) -> Outcome:
    P, X, H = inst["P"], inst["X"], inst["H"]
    ok = (P.matrix @ H.inverse()) @ (H @ X) == P.matrix @ X
    return Outcome(ok, "" if ok else "image changed", {})


@checks("hartley-mundy/section-2.2.2/uniqueness-of-F", _src("§2:2.2", "uniqueness of F given (P, P')"), "text claim",
        "P and P' determine F uniquely (up to scale) iff their centres differ: in the normal form P H^{-1} = [I | 0], "
        "P' H^{-1} = [M | -M c] (c != 0, M non-singular) the skew condition reads M^T F = [c]_x, F = M^{-T} x c; "
        "for coincident centres the realisations form a 3-dimensional space.",
        generate=gen_general_pair, default_instances=20, directions={"if": 3, "only_if": 10})
def check_uniqueness_of_F(inst) -> Outcome:
    """The exact space {F : P'^T F P skew}: dimension 1 iff the centres differ (only_if), 3 when they coincide
    (if).  With distinct centres: the normal form of Proposition 2.4, the block form
    H^{-T} P'^T F P H^{-1} = [[M^T F, 0], [-c^T M^T F, 0]], M^T F proportional to [c]_x and F to M^{-T} [c]_x and to
    the pair's F."""
    P, Q = inst["P"], inst["Q"]
    space = ft.realisation_space(P, Q)
    if not _distinct_centres(inst):
        ok = len(space) == 3
        return Outcome(ok, "" if ok else f"coincident centres, dimension {len(space)}", {"dimension": len(space)},
                       direction="if")
    F = space[0]
    nf = ft.normal_form([P, Q])
    B = nf.transformed[1].matrix
    M, t = B[:, 0:3], B.col(3)
    c = -(M.inverse() @ t)
    Hi = nf.H.inverse()
    block = Hi.T @ Q.matrix.T @ F @ P.matrix @ Hi
    ok = len(space) == 1 and nf.transformed[0].matrix == ft.I0 and not c.is_zero()
    ok = ok and block.col(3).is_zero() and block[0:3, 0:3] == M.T @ F
    ok = ok and Vector(list(block.row(3))[0:3]) == -(F.T @ (M @ c))
    ok = ok and proportional(M.T @ F, skew(c)) and proportional(F, M.inverse().T @ skew(c))
    ok = ok and proportional(F, _F(P, Q))
    return Outcome(ok, "" if ok else "the normal-form derivation fails", {"dimension": len(space)},
                   direction="only_if")


# =================================================================================================================
# Proposition 2.4 and make_centres_finite
# =================================================================================================================

def gen_cameras_24(src) -> dict:
    """N + 1 = 2..4 cameras (finite or at infinity, P_0 too), and in a quarter of the draws an adversarial
    three-camera set whose centres lie on the seven planes (v^T, 1) that a fixed candidate list tries first."""
    if src.integer(0, 3) == 0:
        C = [Vector([0, 0, 1, 0]), Matrix([[0, 0, 1, 1], [1, 2, 3, 1], [3, -1, 2, 1]]).nullspace()[0],
             Matrix([[5, 7, -3, 1], [1, 0, 0, 0], [0, 1, 0, 0]]).nullspace()[0]]
        cs = [cams.camera(src)] + [cams.camera_with_centre(src, c) for c in C]
        return {"cameras": cs, "adversarial": True}
    return {"cameras": [cams.camera(src) for _ in range(src.integer(2, 4))], "adversarial": False}


@checks("hartley-mundy/proposition-2.4", _src("§2:2.2", "Proposition 2.4"), "proposition",
        "For cameras P_0, ..., P_N there is a 4x4 H with P_0 H^{-1} = [I | 0] and no centre of P_i H^{-1} (i >= 1) "
        "at infinity: H = H' [P_0; r] with H' = [[I, 0], [v^T, 1]] for a plane (v^T, 1) through none of the centres "
        "(and not through (0, 0, 0, 1)).",
        generate=gen_cameras_24, default_instances=15)
def check_prop_2_4(inst) -> Outcome:
    """The construction of the proof (:func:`~exactchiral.estimation.fundamental_theory.normal_form`):
    P_0 H^{-1} = [I | 0] exactly, every other transformed Cramer centre has c_4 != 0, H' c'_i is the centre of
    P'_i H'^{-1}, [I | 0] H'^{-1} = [I | 0], and (v^T, 1) (0, 0, 0, 1) = 1 != 0."""
    cs = inst["cameras"]
    nf = ft.normal_form(cs)
    ok = nf.transformed[0].matrix == ft.I0 and all(P.cramer_center[3] != 0 for P in nf.transformed[1:])
    H1 = ft.complete_to_homography(cs[0])
    Hp = ft.plane_homography(nf.v)
    ok = ok and nf.H == Hp @ H1 and ft.I0 @ Hp.inverse() == ft.I0
    for P in cs[1:]:
        Pp = Camera(P.matrix @ H1.inverse())
        ok = ok and projectively_equal(Hp @ Pp.cramer_center, Camera(Pp.matrix @ Hp.inverse()).cramer_center)
    return Outcome(ok, "" if ok else "normal form failed", {"v": nf.v, "adversarial": inst["adversarial"]})


@checks("hartley-mundy/proposition-2.4/make-centres-finite", _src("§2:2.2 and §4:5", "Proposition 2.4, second step"),
        "algorithm",
        "chirality.realizations.make_centres_finite returns H' = [[I, 0], [v^T, 1]] with (v^T, 1) c_j != 0 for every "
        "camera, so that every P_j H'^{-1} has a finite centre (the step of Proposition 2.4 used by §4:5).",
        generate=gen_cameras_24, default_instances=15)
def check_make_centres_finite(inst) -> Outcome:
    cs = inst["cameras"]
    H = rz.make_centres_finite(cs)
    Hi = H.inverse()
    ok = H[0:3, :] == ft.I0 and H[3, 3] == 1 and all(Camera(P.matrix @ Hi).is_finite for P in cs)
    return Outcome(ok, "" if ok else f"H' = {H} leaves a centre at infinity", {"v": H.row(3)[0:3],
                                                                                "adversarial": inst["adversarial"]})


# =================================================================================================================
# Proposition 2.5 and the factorisation of F
# =================================================================================================================

def gen_canonical(src) -> dict:
    """M of rank 3 or 2 (a camera at infinity), t with [M | t] of rank 3 (t = 0 for invertible M in one draw of
    eight: coincident centres), and a point."""
    while True:
        inst = gen_identity(src)
        M = inst["M"]
        t = Vector([0, 0, 0]) if (M.rank() == 3 and src.integer(0, 7) == 0) else gen.integer_vector(src, 3, 6)
        if hstack([M, t]).rank() == 3:
            P, Q = Camera(ft.I0), Camera(hstack([M, t]))
            X, kind = cams.point(src, P, Q, src.choice(("finite", "infinity", "behind")))
            return {"M": M, "t": t, "P": P, "Q": Q, "X": X, "point_kind": kind}


@checks("hartley-mundy/proposition-2.5", _src("§2:2.2", "Proposition 2.5"), "proposition",
        "The fundamental matrix of P = [I | 0] and P' = [M | t] (M possibly singular: cameras at infinity allowed) "
        "is F = t x M = [t]_x M.",
        generate=gen_canonical, default_instances=20, hypothesis=_distinct_centres,
        proof="hartley_mundy_proposition_2_5", expected="proved")
def check_prop_2_5(inst) -> Outcome:
    """P'^T F P = [[M^T [t]_x M, 0], [0, 0]] is skew (Proposition 2.3), F spans the realisation space, equals (5.19)
    up to scale and satisfies the constraint at the instance's point."""
    M, t, P, Q, X = inst["M"], inst["t"], inst["P"], inst["Q"], inst["X"]
    F = ft.fundamental_canonical(M, t)
    A = Q.matrix.T @ F @ P.matrix
    ok = ft.is_skew(A) and A[0:3, 0:3] == M.T @ skew(t) @ M and A.col(3).is_zero() and A.row(3).is_zero()
    space = ft.realisation_space(P, Q)
    ok = ok and len(space) == 1 and proportional(space[0], F) and proportional(F, fundamental_matrix(P, Q))
    ok = ok and _image(Q, X).dot(F @ _image(P, X)) == 0
    return Outcome(ok, "" if ok else "t x M is not the fundamental matrix", {"rank_M": M.rank()})


def gen_svd(src) -> dict:
    """Exact orthogonal U, V (rational rotations, times -1 in half of the draws: det -1), r >= s > 0 and alpha
    (0 in a quarter of the draws)."""
    U = gen.rotation(src, 3) * src.choice((1, -1))
    V = gen.rotation(src, 3) * src.choice((1, -1))
    s = fmpq(src.integer(1, 6), src.integer(1, 3))
    r = s + fmpq(src.integer(0, 6), src.integer(1, 3))
    alpha = fmpq(0) if src.integer(0, 3) == 0 else gen.rational(src, 5)
    return {"U": U, "V": V, "r": r, "s": s, "alpha": alpha}


@checks("hartley-mundy/section-2.2.2/factorisation", _src("§2:2.2", "factorisation of the fundamental matrix"),
        "text claim",
        "For the SVD F = U diag(r, s, 0) V^T: F = S M with S = U Z U^T skew-symmetric, S = [t]_x, and "
        "M = U E diag(r, s, alpha) V^T (alpha arbitrary; M non-singular iff alpha != 0), so P = [I | 0], "
        "P' = [M | t] is a pair of cameras with fundamental matrix F.",
        generate=gen_svd, default_instances=15, float_check=lambda inst: float_svd(inst))
def check_svd_factorisation(inst) -> Outcome:
    """Exactly, with rational orthogonal U, V: S M = F, S skew with t = -det(U) u_3 (the left kernel of F),
    Z E = diag(1, 1, 0), M singular iff alpha = 0, and ([I | 0], [M | t]) a realisation of F."""
    U, V, r, s, alpha = inst["U"], inst["V"], inst["r"], inst["s"], inst["alpha"]
    F, S, M = ft.svd_factorisation(U, r, s, V, alpha)
    t = ft.vector_of_skew(S)
    ok = S @ M == F and ft.Z @ ft.E == Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0]])
    ok = ok and t == U.col(2) * (-U.det()) and (F.T @ t).is_zero() and ((M.det() == 0) == (alpha == 0))
    Q = hstack([M, t])
    ok = ok and Q.rank() == 3 and ft.is_realisation(F, Camera(ft.I0), Camera(Q))
    return Outcome(ok, "" if ok else "S M != F or S is not [t]_x", {"alpha": alpha, "t": t})


def float_svd(inst) -> FloatOutcome:
    """numpy's SVD of the (exact) F through the float recipe (:func:`exactchiral.floating.fundamental_theory.
    svd_factorisation`): S M reproduces F, S is skew, t is the left null vector."""
    F = ft.svd_factorisation(inst["U"], inst["r"], inst["s"], inst["V"], inst["alpha"])[0].to_numpy()
    S, M, t = ffl.svd_factorisation(F, float(inst["alpha"]))
    err = float(np.max(np.abs(S @ M - F)) / np.max(np.abs(F)))
    agree = err < 1e-12 and np.allclose(S, -S.T) and np.linalg.norm(t @ F) < 1e-12 * np.linalg.norm(F)
    return FloatOutcome(bool(agree), f"relative error of S M {err:.1e}")


def gen_rank2_F(src) -> dict:
    """F of a random camera pair (finite or at infinity), times a random scale."""
    P, Q = cams.camera_pair(src)
    return {"F": _F(P, Q) * src.choice(cams.SCALES), "P": P, "Q": Q}


@checks("hartley-mundy/section-2.2.2/factorisation/rational", _src("§2:2.2", "factorisation of the fundamental matrix"),
        "text claim",
        "Conversely, every fundamental matrix (rank 2) factors as F = t x M with M non-singular, and "
        "P = [I | 0], P' = [M | t] realise it (Proposition 2.5); a rational factorisation built on "
        "tensors.factorisation.factor_fundamental, related by Lemma 2.6 to the one of chirality.realizations.",
        generate=gen_rank2_F, default_instances=15)
def check_rational_factorisation(inst) -> Outcome:
    """[t]_x M = F exactly, M non-singular, t the left kernel, ([I | 0], [M | t]) a realisation of F; the other
    factorisation function of the package (chirality.realizations.factor_fundamental) gives (t2, M2) with
    t2 = k t, M2 = (M + t a^T) / k (Lemma 2.6), found exactly."""
    F = inst["F"]
    t, M = ft.factor_into_cameras(F)
    ok = skew(t) @ M == F and M.det() != 0 and (F.T @ t).is_zero()
    ok = ok and ft.is_realisation(F, Camera(ft.I0), Camera(hstack([M, t])))
    t2, M2 = rz.factor_fundamental(F)
    rel = ft.lemma_26_relation(t, M, t2, M2)
    ok = ok and rel is not None
    return Outcome(ok, "" if ok else "factorisation failed", {"t": t, "lemma_2_6": rel})


# =================================================================================================================
# Lemma 2.6 and Theorem 2.7
# =================================================================================================================

def gen_two_factorisations(src) -> dict:
    inst = gen_rank2_F(src)
    k = src.choice(cams.SCALES)
    a = gen.integer_vector(src, 3, 5, nonzero=False)
    inst.update(k=fmpq(k), a=a)
    return inst


@checks("hartley-mundy/lemma-2.6", _src("§2:2.2", "Lemma 2.6"), "lemma",
        "If the rank-2 matrix F factors as F = t x M = t' x M', then t' = k t and M' = k^{-1}(M + t a^T) for some "
        "k != 0 and vector a (the printed t = t', M' = M + t a^T hold up to that scale, the report's '=' for "
        "homogeneous objects).",
        generate=gen_two_factorisations, default_instances=15)
def check_lemma_2_6(inst) -> Outcome:
    """Two factorisations (the rational one and (k t, (M + t a^T)/k) for random k, a): both are factorisations of
    the same F, :func:`~exactchiral.estimation.fundamental_theory.lemma_26_relation` recovers exactly (k, a), and
    t' = k t is proportional to t.  (The literal t = t' fails when k != 1: recorded.)"""
    F, k, a = inst["F"], inst["k"], inst["a"]
    t, M = ft.factor_into_cameras(F)
    t2, M2 = t * k, (M + t.column() @ a.row()) / k
    ok = skew(t2) @ M2 == F
    rel = ft.lemma_26_relation(t, M, t2, M2)
    ok = ok and rel is not None and rel[0] == k and rel[1] == a and projectively_equal(t, t2)
    return Outcome(ok, "" if ok else f"relation {rel}", {"k": k, "a": a, "literally_t_equals_t_prime": k == 1})


def gen_theorem_27(src) -> dict:
    """A pair (P_1, P'_1) (distinct centres, finite or at infinity); (P_2, P'_2) = (s P_1 H^{-1}, s' P'_1 H^{-1})
    for a random H and scales (same F) in about two draws of three, else an independent pair or the pair with
    P'_1 replaced by a camera with the same centre (different F)."""
    P, Q = cams.camera_pair(src)
    kind = src.choice(("same", "same", "other", "same-centre"))
    if kind == "same":
        H = gen.homography(src, 4, det_sign=src.choice((1, -1)))
        Hi = H.inverse()
        P2, Q2 = Camera(P.matrix @ Hi * src.choice(cams.SCALES)), Camera(Q.matrix @ Hi * src.choice(cams.SCALES))
    elif kind == "other":
        P2, Q2 = cams.camera_pair(src)
    else:
        P2, Q2 = P, cams.camera_with_centre(src, Q.cramer_center)
    return {"P": P, "Q": Q, "P2": P2, "Q2": Q2, "kind": kind}


def _both_distinct(inst) -> bool:
    return _distinct_centres(inst) and _distinct_centres({"P": inst["P2"], "Q": inst["Q2"]})


@checks("hartley-mundy/theorem-2.7", _src("§2:2.2", "Theorem 2.7"), "theorem",
        "Two camera pairs (P_1, P'_1), (P_2, P'_2) (each with distinct centres) have the same fundamental matrix iff "
        "there is a non-singular H with P_1 H^{-1} = P_2 and P'_1 H^{-1} = P'_2 (as cameras, up to scale).",
        generate=gen_theorem_27, default_instances=20, hypothesis=_both_distinct, directions={"if": 5, "only_if": 8})
def check_theorem_2_7(inst) -> Outcome:
    """only_if: proportional F's => the constructive H (:func:`~exactchiral.estimation.fundamental_theory.
    relating_homography`: both pairs to [I | 0], Lemma 2.6 with its scales, H^{-1} = H_1^{-1} G H_2) with
    P_1 H^{-1} = P_2 exactly and P'_1 H^{-1} = rho P'_2.  if: F's not proportional => no H exists, certified by
    P'_2^T F_1 P_2 not skew (with such an H it would be rho H^{-T} P'_1^T F_1 P_1 H^{-1}, skew); the
    construction returns None."""
    P, Q, P2, Q2 = inst["P"], inst["Q"], inst["P2"], inst["Q2"]
    F1, F2 = _F(P, Q), _F(P2, Q2)
    res = ft.relating_homography((P, Q), (P2, Q2))
    if proportional(F1, F2):
        ok = res is not None
        if ok:
            H, rho = res
            Hi = H.inverse()
            ok = P.matrix @ Hi == P2.matrix and Q.matrix @ Hi == Q2.matrix * rho and rho != 0
        return Outcome(ok, "" if ok else "no H found for the same F", {"kind": inst["kind"]}, direction="only_if")
    ok = res is None and not ft.is_realisation(F1, P2, Q2)
    return Outcome(ok, "" if ok else "different F but an H was found", {"kind": inst["kind"]}, direction="if")


# =================================================================================================================
# §2:2.3: point reconstruction and Theorem 2.8
# =================================================================================================================

def gen_reconstruction_point(src) -> dict:
    """True cameras (finite or at infinity), a true point X (finite, at infinity, behind, or on the baseline in
    about one draw in four), and the realisation ([I | 0], [M' | t']) of their F from the rational factorisation
    with a random a."""
    inst = _pair_with_point(src, kinds=("finite", "infinity", "behind", "baseline"))
    F = _F(inst["P"], inst["Q"])
    t, M = ft.factor_into_cameras(F, a=gen.integer_vector(src, 3, 3, nonzero=False))
    inst.update(t=t, M=M)
    return inst


def _solutions(P, Q, u, u2) -> int:
    """The dimension of {x : P x ~ u, P' x ~ u'} as the x-part of the kernel of the basic reconstruction matrix
    (seed 001 §6), i.e. how many independent space points are imaged at (u, u')."""
    null = basic_reconstruction_matrix([P.matrix, Q.matrix], [u, u2]).nullspace()
    return Matrix.from_rows([Vector(list(v)[:4]) for v in null]).rank() if null else 0


def _printed_unique(inst) -> Outcome:
    """As printed: the space point x giving rise to a matched pair u <-> u' is uniquely defined (for the
    realisation ([I | 0], [M' | t']))."""
    R, R2 = Camera(ft.I0), Camera(hstack([inst["M"], inst["t"]]))
    H = ft.relating_homography((inst["P"], inst["Q"]), (R, R2))[0]
    x = H @ inst["X"]
    n = _solutions(R, R2, R.matrix @ x, R2.matrix @ x)
    return Outcome(n == 1, "" if n == 1 else f"the points imaged at (u, u') span a space of dimension {n}: the "
                                              "whole baseline", {"dimension": n})


@checks("hartley-mundy/section-2.2.3/point-reconstruction", _src("§2:2.3", "point set reconstruction"), "text claim",
        "For a realisation P = [I | 0], P' = [M' | t'] of F = t' x M' and a match u = P x, u' = P' x: if x is not on "
        "the baseline, M' u = beta u' - alpha t' has a unique solution with beta != 0, x = (u; alpha) satisfies "
        "P x = u, P' x = beta u', and it is the only point imaged at (u, u'); if x is on the baseline (u, u' the "
        "epipoles), every point of the baseline is imaged there, so x is not determined.",
        generate=gen_reconstruction_point, default_instances=20, directions={"if": 3, "only_if": 10},
        erratum=Erratum(
            printed="Given a pair of camera matrices P and P' and a pair of matched points u <-> u' it is evident "
                    "that the space point x that gives rise to the two matching image points is uniquely defined",
            corrected="x is uniquely defined unless it lies on the baseline (u and u' the epipoles), where every "
                      "point of the baseline gives rise to the same pair; §2:4's triangulation assumes neither u "
                      "nor u' is an epipole",
            errata_id="E67 seed 002 §2:2.3 point reconstruction", kind="reading", printed_check=_printed_unique,
            witness=lambda: _baseline_witness()))
def check_point_reconstruction(inst) -> Outcome:
    """The true point in the realisation's frame is x = H X (H of Theorem 2.7 relating the true pair to the
    realisation).  only_if (off the baseline): :func:`~exactchiral.estimation.fundamental_theory.reconstruct_point`
    gives x_rec with P x_rec = u, P' x_rec = beta u' (beta != 0), x_rec proportional to H X, and a 1-dimensional
    solution space.  if (on the baseline): the solution space is 2-dimensional and the construction raises
    (u' ~ t')."""
    P, Q, X, t, M = inst["P"], inst["Q"], inst["X"], inst["t"], inst["M"]
    R, R2 = Camera(ft.I0), Camera(hstack([M, t]))
    H, rho = ft.relating_homography((P, Q), (R, R2))
    x = H @ X
    u, u2 = R.matrix @ x, R2.matrix @ x
    n = _solutions(R, R2, u, u2)
    if inst["point_kind"] == "baseline":
        try:
            ft.reconstruct_point(M, t, u, u2)
            raised = False
        except PointError:
            raised = True
        ok = n == 2 and raised
        return Outcome(ok, "" if ok else f"baseline point: dimension {n}, raised {raised}", {"dimension": n},
                       direction="if")
    xr, alpha, beta = ft.reconstruct_point(M, t, u, u2)
    ok = n == 1 and R.matrix @ xr == u and R2.matrix @ xr == u2 * beta and beta != 0 and projectively_equal(xr, x)
    return Outcome(ok, "" if ok else f"reconstruction {xr} vs {x}", {"alpha": alpha, "beta": beta,
                                                                     "point_kind": inst["point_kind"]},
                   direction="only_if")


def _baseline_witness() -> dict:
    P, Q = Camera(ft.I0), Camera(WITNESS_CAMERA)
    t, M = ft.factor_into_cameras(ft.fundamental_from_cameras(P, Q))
    X = P.cramer_center * 2 + Q.cramer_center
    return {"P": P, "Q": Q, "X": X, "point_kind": "baseline", "coincident": False, "t": t, "M": M}


def gen_theorem_28(src) -> dict:
    """True cameras (finite or at infinity) and 8 to 10 points (finite, at infinity, behind) whose 8-point design
    matrix has rank 8; in about one draw in four one more point on the baseline."""
    P, Q = cams.camera_pair(src)
    while True:
        pts = [cams.point(src, P, Q, src.choice(("finite", "finite", "infinity", "behind")))[0]
               for _ in range(src.integer(8, 10))]
        pairs = [(P.matrix @ X, Q.matrix @ X) for X in pts]
        try:
            estimate_fundamental(pairs)
            break
        except EstimationError:
            continue
    baseline = src.integer(0, 3) == 0
    if baseline:
        pts.append(cams.point(src, P, Q, "baseline")[0])
    return {"P": P, "Q": Q, "points": pts, "baseline": baseline}


def _pipeline(inst) -> dict:
    """§2:2.3's algorithm: F from u'_i^T F u_i = 0 (exact null vector of the 8-point design matrix), F = [t]_x M,
    P = [I | 0], P' = [M | t], each point by its solution space; then H of Theorem 2.7 from the true pair."""
    P, Q, pts = inst["P"], inst["Q"], inst["points"]
    pairs = [(P.matrix @ X, Q.matrix @ X) for X in pts]
    F = estimate_fundamental(pairs).tensor
    t, M = ft.factor_into_cameras(F)
    R, R2 = Camera(ft.I0), Camera(hstack([M, t]))
    dims, xs = [], []
    for u, u2 in pairs:
        n = _solutions(R, R2, u, u2)
        dims.append(n)
        xs.append(ft.reconstruct_point(M, t, u, u2)[0] if n == 1 else None)
    H, rho = ft.relating_homography((P, Q), (R, R2))
    return {"F": F, "dims": dims, "xs": xs, "H": H, "rho": rho, "R2": R2}


def _printed_28(inst) -> Outcome:
    """As printed: every x_i is computed (determined) up to one collineation."""
    out = _pipeline(inst)
    ok = all(n == 1 for n in out["dims"]) and all(projectively_equal(x, out["H"] @ X)
                                                  for x, X in zip(out["xs"], inst["points"]))
    return Outcome(ok, "" if ok else f"solution-space dimensions {out['dims']}: a point on the baseline is not "
                                     "determined", {"dimensions": out["dims"]})


@checks("hartley-mundy/theorem-2.8", _src("§2:2.3", "Theorem 2.8"), "theorem",
        "Given correspondences sufficient to determine F, the points x_i not on the baseline are computed up to a "
        "collineation of P^3: the reconstruction of §2:2.3's algorithm is H x_i for one H (with [I | 0] = P H^{-1}, "
        "[M | t] = rho P' H^{-1}); a point on the baseline is not determined by its images.",
        generate=gen_theorem_28, default_instances=10,
        erratum=Erratum(
            printed="Given a set of image correspondences {u_i} <-> {u'_i} sufficient to determine the fundamental "
                    "matrix, the corresponding object space coordinates {x_i} may be computed up to a collineation "
                    "of projective 3-space P^3.",
            corrected="... the x_i not on the baseline (u_i, u'_i not the epipoles) may be computed up to a "
                      "collineation; a point on the baseline is not determined by its images",
            errata_id="E68 seed 002 Theorem 2.8", kind="reading", printed_check=_printed_28,
            witness=lambda: _witness_28()))
def check_theorem_2_8(inst) -> Outcome:
    """The pipeline from the true images only (F by the exact 8-point null vector, the rational factorisation,
    the §2:2.3 reconstruction); the true pair is related to the realisation by H (Theorem 2.7), every point off
    the baseline has a 1-dimensional solution space and its reconstruction is proportional to H X_i; the baseline
    point's space is 2-dimensional."""
    out = _pipeline(inst)
    ok = True
    for n, x, X in zip(out["dims"], out["xs"], inst["points"]):
        on_base = Matrix.from_rows([X, inst["P"].cramer_center, inst["Q"].cramer_center]).rank() == 2
        ok = ok and (n == 2 if on_base else (n == 1 and projectively_equal(x, out["H"] @ X)))
    return Outcome(ok, "" if ok else f"dimensions {out['dims']}", {"dimensions": out["dims"], "rho": out["rho"]})


def _witness_28() -> dict:
    from ...generate import RandomSource

    src = RandomSource(28)
    inst = gen_theorem_28(src)
    if not inst["baseline"]:
        inst["points"].append(inst["P"].cramer_center + inst["Q"].cramer_center * 2)
        inst["baseline"] = True
    return inst
