"""Seed 002 (Hartley & Mundy) §2:2, the fundamental matrix, second part: Proposition 2.3 and the realisations,
the uniqueness of F given (P, P'), Propositions 2.4-2.5 (the normal form, making centres finite), the factorisation
of F into cameras, Lemma 2.6, Theorem 2.7 (with the constructive H), §2:2.3 point reconstruction and Theorem 2.8.
Conventions, instances and extraction notes: see :mod:`.part2_2`.

Errata: "(P'H, PH)" (E64), the uniqueness of the reconstructed point (E67) and Theorem 2.8 on the baseline (E68).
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
from ...tensors.factorisation import factor_fundamental
from . import _cameras as cams
from ._part2_common import (WITNESS_CAMERA, _F, _distinct_centres, _epipoles, _image, _pair_with_point, _ratio,
    _reconstruction, _src, _witness_pair, gen_ba, gen_finite_pair, gen_general_pair, gen_identity, proportional)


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


@checks("hartley-mundy/proposition-2.3", _src("§2:2.2", "Proposition 2.3"), "proposition", generate=gen_candidate_F,
        default_instances=20, hypothesis=_distinct_centres, directions={"if": 5, "only_if": 5})
def check_prop_2_3(inst) -> Outcome:
    """A matrix F satisfies u'^T F u = 0 for all matched points of the cameras P, P' iff P'^T F P is skew-symmetric ((P,
    P') is then a realisation of F).

    only_if: P'^T F P skew => the residual vanishes at every point (checked on the instance's point and on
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
    """This shows that (P, P') and (P'H, PH) are both realizations of the matrix F.

    As printed: (P'H, PH) is also a realisation of F, i.e. (PH)^T F (P'H) is skew-symmetric."""
    P, Q, H = inst["P"], inst["Q"], inst["H"]
    F = _F(P, Q)
    A = (P.matrix @ H).T @ F @ (Q.matrix @ H)
    ok = ft.is_skew(A)
    return Outcome(ok, "" if ok else "(P'H, PH) is not a realisation of F: (PH)^T F (P'H) is not skew",
                   {"symmetric_part": A + A.T})


@checks("hartley-mundy/section-2.2.2/realisation-ambiguity", _src("§2:2.2", "after Proposition 2.3"), "text claim",
        generate=gen_realisation_ambiguity, default_instances=15, hypothesis=_distinct_centres,
        erratum=Erratum(corrected="(P, P') and (PH, P'H) are both realisations of F",
                        errata_id="E64 seed 002 §2:2.2 (P'H, PH)", kind="typo", printed_check=_printed_ambiguity,
                        witness=lambda: _witness_pair(H=identity(4))))
def check_realisation_ambiguity(inst) -> Outcome:
    """If P'^T F P is skew-symmetric then so is H^T P'^T F P H for every non-singular H, so (P, P') and (PH, P'H) are
    both realisations of F.
    """
    P, Q, H = inst["P"], inst["Q"], inst["H"]
    F = _F(P, Q)
    ok = ft.is_realisation(F, P, Q) and ft.is_realisation(F, Camera(P.matrix @ H), Camera(Q.matrix @ H))
    return Outcome(ok, "" if ok else "(PH, P'H) is not a realisation", {})


@checks("hartley-mundy/section-2.2.2/projective-transform", _src("§2:2.2", "projective transform of a reconstruction"),
        "text claim", generate=gen_realisation_ambiguity, default_instances=12)
def check_projective_transform(inst) -> Outcome:
    """Replacing P by P H^{-1} and x by H x leaves the image point u = P x unchanged, for every non-singular H."""
    P, X, H = inst["P"], inst["X"], inst["H"]
    ok = (P.matrix @ H.inverse()) @ (H @ X) == P.matrix @ X
    return Outcome(ok, "" if ok else "image changed", {})


@checks("hartley-mundy/section-2.2.2/uniqueness-of-F", _src("§2:2.2", "uniqueness of F given (P, P')"), "text claim",
        generate=gen_general_pair, default_instances=20, directions={"if": 3, "only_if": 10})
def check_uniqueness_of_F(inst) -> Outcome:
    """P and P' determine F uniquely (up to scale) iff their centres differ: in the normal form P H^{-1} = [I | 0], P'
    H^{-1} = [M | -M c] (c != 0, M non-singular) the skew condition reads M^T F = [c]_x, F = M^{-T} x c; for coincident
    centres the realisations form a 3-dimensional space.

    The exact space {F : P'^T F P skew}: dimension 1 iff the centres differ (only_if), 3 when they coincide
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


@checks("hartley-mundy/proposition-2.4", _src("§2:2.2", "Proposition 2.4"), "proposition", generate=gen_cameras_24,
        default_instances=15)
def check_prop_2_4(inst) -> Outcome:
    """For cameras P_0, ..., P_N there is a 4x4 H with P_0 H^{-1} = [I | 0] and no centre of P_i H^{-1} (i >= 1) at
    infinity: H = H' [P_0; r] with H' = [[I, 0], [v^T, 1]] for a plane (v^T, 1) through none of the centres (and not
    through (0, 0, 0, 1)).

    The construction of the proof (:func:`~exactchiral.estimation.fundamental_theory.normal_form`):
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
        "algorithm", generate=gen_cameras_24, default_instances=15)
def check_make_centres_finite(inst) -> Outcome:
    """chirality.realizations.make_centres_finite returns H' = [[I, 0], [v^T, 1]] with (v^T, 1) c_j != 0 for every
    camera, so that every P_j H'^{-1} has a finite centre (the step of Proposition 2.4 used by §4:5).
    """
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


@checks("hartley-mundy/proposition-2.5", _src("§2:2.2", "Proposition 2.5"), "proposition", generate=gen_canonical,
        default_instances=20, hypothesis=_distinct_centres, proof="hartley_mundy_proposition_2_5", expected="proved")
def check_prop_2_5(inst) -> Outcome:
    """The fundamental matrix of P = [I | 0] and P' = [M | t] (M possibly singular: cameras at infinity allowed) is F =
    t x M = [t]_x M.

    P'^T F P = [[M^T [t]_x M, 0], [0, 0]] is skew (Proposition 2.3), F spans the realisation space, equals (5.19)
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
        "text claim", generate=gen_svd, default_instances=15, float_check=lambda inst: float_svd(inst))
def check_svd_factorisation(inst) -> Outcome:
    """For the SVD F = U diag(r, s, 0) V^T: F = S M with S = U Z U^T skew-symmetric, S = [t]_x, and M = U E diag(r, s,
    alpha) V^T (alpha arbitrary; M non-singular iff alpha != 0), so P = [I | 0], P' = [M | t] is a pair of cameras with
    fundamental matrix F.

    Exactly, with rational orthogonal U, V: S M = F, S skew with t = -det(U) u_3 (the left kernel of F),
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
        "text claim", generate=gen_rank2_F, default_instances=15)
def check_rational_factorisation(inst) -> Outcome:
    """Conversely, every fundamental matrix (rank 2) factors as F = t x M with M non-singular, and P = [I | 0], P' = [M
    | t] realise it (Proposition 2.5): the package's rational factorisation (tensors.factorisation.factor_fundamental),
    and every other M for the same F is related by Lemma 2.6.

    [t]_x M = F exactly, M non-singular, t the left kernel, ([I | 0], [M | t]) a realisation of F; its Triggs
    form u v'^T - v u'^T is the same F; another factorisation (t2, M2) = (2 t, (M_0 + t a^T) / 2) for a fixed
    a gives t2 = k t, M2 = (M + t a^T) / k (Lemma 2.6), found exactly."""
    F = inst["F"]
    t, M = ft.factor_into_cameras(F)
    ok = skew(t) @ M == F and M.det() != 0 and (F.T @ t).is_zero()
    ok = ok and ft.is_realisation(F, Camera(ft.I0), Camera(hstack([M, t])))
    fac = factor_fundamental(F)
    ok = ok and fac.F() == F and (fac.t, fac.M) == (t, M)
    t1, M1 = ft.factor_into_cameras(F, a=[1, -2, 3])
    t2, M2 = t1 * 2, M1 / 2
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


@checks("hartley-mundy/lemma-2.6", _src("§2:2.2", "Lemma 2.6"), "lemma", generate=gen_two_factorisations,
        default_instances=15)
def check_lemma_2_6(inst) -> Outcome:
    """If the rank-2 matrix F factors as F = t x M = t' x M', then t' = k t and M' = k^{-1}(M + t a^T) for some k != 0
    and vector a (the printed t = t', M' = M + t a^T hold up to that scale, the report's '=' for homogeneous objects).

    Two factorisations (the rational one and (k t, (M + t a^T)/k) for random k, a): both are factorisations of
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


@checks("hartley-mundy/theorem-2.7", _src("§2:2.2", "Theorem 2.7"), "theorem", generate=gen_theorem_27,
        default_instances=20, hypothesis=_both_distinct, directions={"if": 5, "only_if": 8})
def check_theorem_2_7(inst) -> Outcome:
    """Two camera pairs (P_1, P'_1), (P_2, P'_2) (each with distinct centres) have the same fundamental matrix iff there
    is a non-singular H with P_1 H^{-1} = P_2 and P'_1 H^{-1} = P'_2 (as cameras, up to scale).

    only_if: proportional F's => the constructive H (:func:`~exactchiral.estimation.fundamental_theory.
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
    """Given a pair of camera matrices P and P' and a pair of matched points u <-> u' it is evident that the space point
    x that gives rise to the two matching image points is uniquely defined

    As printed: the space point x giving rise to a matched pair u <-> u' is uniquely defined (for the
    realisation ([I | 0], [M' | t']))."""
    R, R2 = Camera(ft.I0), Camera(hstack([inst["M"], inst["t"]]))
    H = ft.relating_homography((inst["P"], inst["Q"]), (R, R2))[0]
    x = H @ inst["X"]
    n = _solutions(R, R2, R.matrix @ x, R2.matrix @ x)
    return Outcome(n == 1, "" if n == 1 else f"the points imaged at (u, u') span a space of dimension {n}: the "
                                              "whole baseline", {"dimension": n})


@checks("hartley-mundy/section-2.2.3/point-reconstruction", _src("§2:2.3", "point set reconstruction"), "text claim",
        generate=gen_reconstruction_point, default_instances=20, directions={"if": 3, "only_if": 10},
        erratum=Erratum(corrected="x is uniquely defined unless it lies on the baseline (u and u' the epipoles), "
                                  "where every point of the baseline gives rise to the same pair; §2:4's "
                                  "triangulation assumes neither u nor u' is an epipole",
                        errata_id="E67 seed 002 §2:2.3 point reconstruction", kind="reading",
                        printed_check=_printed_unique, witness=lambda: _baseline_witness()))
def check_point_reconstruction(inst) -> Outcome:
    """For a realisation P = [I | 0], P' = [M' | t'] of F = t' x M' and a match u = P x, u' = P' x: if x is not on the
    baseline, M' u = beta u' - alpha t' has a unique solution with beta != 0, x = (u; alpha) satisfies P x = u, P' x =
    beta u', and it is the only point imaged at (u, u'); if x is on the baseline (u, u' the epipoles), every point of
    the baseline is imaged there, so x is not determined.

    The true point in the realisation's frame is x = H X (H of Theorem 2.7 relating the true pair to the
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
    """Given a set of image correspondences {u_i} <-> {u'_i} sufficient to determine the fundamental matrix, the
    corresponding object space coordinates {x_i} may be computed up to a collineation of projective 3-space P^3.

    As printed: every x_i is computed (determined) up to one collineation."""
    out = _pipeline(inst)
    ok = all(n == 1 for n in out["dims"]) and all(projectively_equal(x, out["H"] @ X)
                                                  for x, X in zip(out["xs"], inst["points"]))
    return Outcome(ok, "" if ok else f"solution-space dimensions {out['dims']}: a point on the baseline is not "
                                     "determined", {"dimensions": out["dims"]})


@checks("hartley-mundy/theorem-2.8", _src("§2:2.3", "Theorem 2.8"), "theorem", generate=gen_theorem_28,
        default_instances=10,
        erratum=Erratum(
            corrected="... the x_i not on the baseline (u_i, u'_i not the epipoles) may be computed up to a "
                      "collineation; a point on the baseline is not determined by its images",
            errata_id="E68 seed 002 Theorem 2.8", kind="reading", printed_check=_printed_28,
            witness=lambda: _witness_28()))
def check_theorem_2_8(inst) -> Outcome:
    """Given correspondences sufficient to determine F, the points x_i not on the baseline are computed up to a
    collineation of P^3: the reconstruction of §2:2.3's algorithm is H x_i for one H (with [I | 0] = P H^{-1}, [M | t] =
    rho P' H^{-1}); a point on the baseline is not determined by its images.

    The pipeline from the true images only (F by the exact 8-point null vector, the rational factorisation,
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
