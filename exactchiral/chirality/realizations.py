"""Epipolar configurations and their realizations (seed 002 §4:4-4:9): weak and strong realizations, the sign
condition of Theorem 4.16 with Hartley's constructive proof, the cheiral inequalities (4.4) and their LP,
quasi-affine reconstruction (§4:7.1), orientations (Theorem 4.20), third-view visibility (Prop. 4.21) and the
order of points on a ray (Prop. 4.22).

The cheiral inequalities are *decided* by the project's one solver (:mod:`.cheiral`): a weak realization
(P, P', {x_i}) with finite cameras is a projective reconstruction of seed 000 §5.1, and (4.4) for delta = +1
(-1) is the strict system T_1 (T_2) of :func:`.cheiral.theorem_6_systems` up to positive row scalings and the
global sign h -> -h (Hartley normalises w_i > 0, seed 000 signs by n_1^T q_k > 0; Cramer centres c_P = det(M)
times seed 000's normalised centres).  :func:`cheiral_inequalities` writes (4.4) as printed so that this
identity can be checked; :func:`cheiral_lp` is the report's LP formulation (maximise d) used as a cross-check.

Sign conventions: w_i = (P x_i)_3 (so P x_i = w_i u^_i, §4:5), c_P the signed centre of Definition 4.8,
delta = sign(det H) (§4:4.1; seed 000's delta = det H^{-1} has the same sign).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..cones import feasible, solve_lp
from ..errors import CameraError, PointError, ShapeError
from ..geometry import Camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, projectively_equal, sign
from ..tensors import fundamental_matrix, skew
from ..tensors.factorisation import factor_fundamental
from .cheiral import complete_to_homography, theorem_6_systems
from .hartley import (as_hartley_camera, camera_w, chi_cubed, chi_sign, hat, normalized, signed_centre)
from .reconstruction import Reconstruction, sign_reconstruction

__all__ = ["EpipolarCheck", "check_epipolar_configuration", "image_points", "is_weak_realization",
           "is_strong_realization", "strong_violations", "normal_form_realization",
           "depth_products", "sign_condition", "normalise_weak_realization", "cheiral_inequalities", "cheiral_lp",
           "make_centres_finite", "transform", "StrongRealizationAnswer", "strong_realization",
           "ConstructiveAnswer", "constructive_strong_realization", "separating_step", "orientations_available",
           "separating_plane",
           "quasi_affine_reconstruction", "swap_reconstruction", "SWAP", "visible_in_third_view", "nearer_point",
           "frame_orientation", "DIAG_REVERSE"]

#: the affine map with det < 0 used in §4:5 to swap X from behind both cameras to the front
DIAG_REVERSE = Matrix([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]])
#: §4:7.1: swaps the last two coordinates of points (h_4 = p_3 = (0, 0, 1, 0) for P = [I | 0]); det = -1
SWAP = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]])


# --- epipolar configurations ------------------------------------------------------------------------------------

@dataclass
class EpipolarCheck:
    """(F, {u_i}, {u'_i}) is an epipolar configuration iff rank F = 2 and every u'_i^T F u_i = 0 (§4:4)."""

    ok: bool
    rank: int
    residuals: list


def image_points(us) -> list:
    """The u^_i (last coordinate 1).  Condition 4.15 (1) for a finite set: every image point is finite."""
    out = []
    for k, u in enumerate(us):
        u = as_vector(u)
        if len(u) != 3:
            raise ShapeError("image points are homogeneous 3-vectors")
        if u[2] == 0:
            raise PointError(f"image point {k + 1} is at infinity: its image coordinates are unbounded "
                             "(Condition 4.15 (1))")
        out.append(u / u[2])
    return out


def check_epipolar_configuration(F, us, vs) -> EpipolarCheck:
    F = as_matrix(F, shape=(3, 3))
    res = [as_vector(v).dot(F @ as_vector(u)) for u, v in zip(us, vs)]
    r = F.rank()
    return EpipolarCheck(r == 2 and all(x == 0 for x in res) and len(us) == len(vs), r, res)


def is_weak_realization(F, us, vs, P, P2, xs) -> tuple:
    """(ok, reason): (P, P') realize F (their F of (5.19) is proportional to F) and u_i ≈ P x_i, u'_i ≈ P' x_i."""
    P, P2 = as_hartley_camera(P), as_hartley_camera(P2)
    Fr = fundamental_matrix(P, P2)
    if not projectively_equal(Vector(Fr.entries()), Vector(as_matrix(F).entries())):
        return False, "F(P, P') is not proportional to F"
    for k, (u, v, x) in enumerate(zip(us, vs, xs)):
        x = as_vector(x)
        if not projectively_equal(P.matrix @ x, as_vector(u)) or not projectively_equal(P2.matrix @ x, as_vector(v)):
            return False, f"point {k + 1} does not project to its image points"
    if not (len(us) == len(vs) == len(xs)):
        return False, "lengths differ"
    return True, ""


def strong_violations(P, P2, xs) -> list:
    """The (camera, point) pairs with chi(x_i; P) <= 0 (strong realization needs chi > 0 for both cameras)."""
    out = []
    for j, A in enumerate((P, P2)):
        for k, x in enumerate(xs):
            if camera_w(A, x) == 0 or chi_sign(x, A) <= 0:
                out.append((j, k))
    return out


def is_strong_realization(F, us, vs, P, P2, xs) -> tuple:
    """Weak, and chi(x_i; P) > 0 and chi(x_i; P') > 0 for all i (§4:4; printed 'chi(x_i; P) > 0 and
    chi(x_i; P) > 0', the second P being P')."""
    ok, why = is_weak_realization(F, us, vs, P, P2, xs)
    if not ok:
        return ok, why
    bad = strong_violations(P, P2, xs)
    return (not bad), ("" if not bad else f"chi <= 0 at (camera, point) {bad[0]}")


# --- normal form (Part II, needed by §4:7.1) -----------------------------------------------------------------------

def normal_form_realization(F, us, vs) -> tuple:
    """(P, P', xs, betas): P = [I | 0], P' = [M | t], and for each match M u^ = beta u^' - alpha t, x = (u^; alpha),
    so P x = u^ (w = 1) and P' x = beta u^' (w' = beta).  An error if u^' is the epipole t (triangulation
    undetermined)."""
    fac = factor_fundamental(F)  # F = [t]_x M, M non-singular (seed 002 Prop. 2.5, Lemma 2.6)
    t, M = fac.t, fac.M
    P = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera([list(M.row(i)) + [t[i]] for i in range(3)])
    xs, betas = [], []
    for k, (u, v) in enumerate(zip(image_points(us), image_points(vs))):
        A = Matrix.from_columns([v, -t])
        if A.rank() < 2:
            raise PointError(f"point {k + 1}: u' is the epipole, so the ray is not determined by the match")
        sol = A.solve(M @ u)
        beta, alpha = sol[0], sol[1]
        if A @ sol != M @ u:
            raise PointError(f"point {k + 1} violates the epipolar constraint u'^T F u = 0")
        xs.append(Vector(list(u) + [alpha]))
        betas.append(beta)
    return P, P2, xs, betas


# --- the sign condition ------------------------------------------------------------------------------------------

def depth_products(P, P2, xs) -> list:
    """w_i w'_i (Prop. 4.14)."""
    return [camera_w(P, x) * camera_w(P2, x) for x in xs]


def sign_condition(P, P2, xs) -> bool:
    """Theorem 4.16's condition: every w_i w'_i nonzero and all of one sign."""
    ps = depth_products(P, P2, xs)
    return all(p > 0 for p in ps) or all(p < 0 for p in ps)


def normalise_weak_realization(P, P2, xs) -> tuple:
    """§4:7: P -> -P if w_i w'_i < 0, then x_i -> sign(w_i) x_i, so that w_i > 0 and w'_i > 0 (needs the sign
    condition)."""
    if not sign_condition(P, P2, xs):
        raise PointError("the products w_i w'_i do not have one sign (Theorem 4.16: no strong realization)")
    P, P2 = as_hartley_camera(P), as_hartley_camera(P2)
    if camera_w(P, xs[0]) * camera_w(P2, xs[0]) < 0:
        P = Camera(-P.matrix)
    xs = [as_vector(x) * sign(camera_w(P, x)) for x in xs]
    return P, P2, xs


def cheiral_inequalities(P, P2, xs, delta: int) -> dict:
    """(4.4) exactly as printed, after the normalisation of §4:7: strict rows x_i^T, delta c^T, delta c'^T in the
    unknown h_4 (c = c_P, c' = c_P' of Definition 4.8 computed after the normalisation).  Returns the question
    dict (for :func:`exactchiral.cones.feasible` / the certificate checker) with the normalised data."""
    if delta not in (1, -1):
        raise ValueError("delta is +1 or -1")
    Pn, P2n, xn = normalise_weak_realization(P, P2, xs)
    c, c2 = signed_centre(Pn), signed_centre(P2n)
    rows = [list(x) for x in xn] + [list(c * delta), list(c2 * delta)]
    return {"strict": rows, "n": 4, "normalised": (Pn, P2n, xn)}


def cheiral_lp(P, P2, xs, delta: int):
    """The report's LP (§4:7): maximise d subject to a^T h_4 >= d for every row a of (4.4) and -1 <= v_j <= 1.
    Returns (d*, h_4, LPResult, question) — d* > 0 iff (4.4) is solvable (the LP is feasible at h = 0, d = 0)."""
    q = cheiral_inequalities(P, P2, xs, delta)
    A_ub = [[-a for a in row] + [fmpq(1)] for row in q["strict"]]
    b_ub = [0] * len(A_ub)
    bounds = [(-1, 1)] * 4 + [(None, None)]
    question = {"c": [0, 0, 0, 0, 1], "A_ub": A_ub, "b_ub": b_ub, "bounds": bounds, "maximize": True}
    res = solve_lp(**question)
    if res.status != "optimal":
        raise AssertionError(f"the cheiral LP is feasible and bounded, got {res.status}")
    return res.value, Vector(res.x[0:4]), res, question


# --- frames -------------------------------------------------------------------------------------------------------

def transform(H, cams, xs) -> tuple:
    """(P_j H^{-1}, H x_i)."""
    H = as_matrix(H, shape=(4, 4))
    Hi = H.inverse()
    return [Camera(as_hartley_camera(A).matrix @ Hi) for A in cams], [H @ as_vector(x) for x in xs]


def make_centres_finite(cams) -> Matrix:
    """§4:5 preliminary step (Prop. 2.4): H' = [[I, 0], [v^T, 1]] with (v^T, 1) c_j != 0 for every camera, so
    every P_j H'^{-1} has a finite centre (its c_4 = det(H'^{-1}) (v^T, 1) c_j, (4.2)); the identity if they
    already are finite."""
    cs = [signed_centre(A) for A in cams]
    # the fixed candidates first (their results are recorded elsewhere), then v_k = (k, k^2, k^3): each centre
    # c != 0 excludes at most 3 values of k (c_4 + c_1 k + c_2 k^2 + c_3 k^3 is a nonzero polynomial), so the
    # search ends for any number of cameras (three centres can lie on all seven fixed planes)
    fixed = ([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, 3], [3, -1, 2], [5, 7, -3])
    for v in list(fixed) + [[k, k * k, k ** 3] for k in range(1, 3 * len(cs) + 2)]:
        h = Vector(v + [1])
        if all(h.dot(c) != 0 for c in cs):
            return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], v + [1]])
    raise AssertionError("unreachable: each centre excludes at most three v_k")  # pragma: no cover


@dataclass
class StrongRealizationAnswer:
    """Answer of :func:`strong_realization`.  ``feasible``: a strong realization exists; ``H[delta]`` (delta in
    {+1, -1}) a matrix with sign(det H) = delta taking the given weak realization to a strong one, or absent;
    ``certificates[delta]`` a Motzkin certificate for the infeasible system; ``unsignable`` the (i, j, k, l) of
    Lemma 5 if the sign condition fails; ``H0`` the preliminary frame change (finite centres) that H includes;
    ``systems`` the cheiral.py systems T_1 / T_2 actually decided (after H0)."""

    feasible: bool
    H: dict = field(default_factory=dict)
    certificates: dict = field(default_factory=dict)
    unsignable: tuple | None = None
    H0: Matrix | None = None
    systems: dict = field(default_factory=dict)
    reconstruction: Reconstruction | None = None


def strong_realization(P, P2, xs) -> StrongRealizationAnswer:
    """Decide (4.4) for both delta by the project's solver (:func:`.cheiral.theorem_6_systems`, strict points):
    T_1 <-> delta = +1, T_2 <-> delta = -1 (seed 000 delta = det H^{-1})."""
    cams = [as_hartley_camera(P), as_hartley_camera(P2)]
    H0 = make_centres_finite(cams)
    cams0, xs0 = transform(H0, cams, xs)
    rec = Reconstruction(cams0, xs0)
    sa = sign_reconstruction(rec)
    if not sa.signable:
        return StrongRealizationAnswer(False, unsignable=sa.certificate, H0=H0, reconstruction=rec)
    systems = theorem_6_systems(sa.signed, strict_points=True)
    ans = StrongRealizationAnswer(False, H0=H0, systems={1: systems["T1"], -1: systems["T2"]}, reconstruction=rec)
    for delta, name in ((1, "T1"), (-1, "T2")):
        res = feasible(system=systems[name])
        if res.feasible:
            H = complete_to_homography(res.witness, fmpq(delta))
            ans.H[delta] = H @ H0
            ans.feasible = True
        else:
            ans.certificates[delta] = res.certificate
    return ans


def orientations_available(P, P2, xs) -> set:
    """Theorem 4.20 / §4:7: the set of delta for which (4.4) is solvable ({}, {+1}, {-1} or {+1, -1})."""
    return set(strong_realization(P, P2, xs).H)


def frame_orientation(P, P2, xs):
    """§4:9: if exactly one delta is feasible, the sign of det of the map from this frame to the true scene is
    that delta (the orientation is determined); None if both are (ambiguous, Fig. 4.9) or none is."""
    d = orientations_available(P, P2, xs)
    return next(iter(d)) if len(d) == 1 else None


def separating_plane(centres, points):
    """Theorem 4.20's plane, decided by exact LP: pi = (n, n_0) with pi^T c^ > 0 for every centre and
    pi^T x^ < 0 for every point.  Returns (FeasibilityResult, question)."""
    rows = [list(hat(c)) for c in centres] + [list(-hat(x)) for x in points]
    q = {"strict": rows, "n": 4}
    return feasible(**q), q


# --- Hartley's constructive proof of Theorem 4.16 -------------------------------------------------------------------

@dataclass
class ConstructiveAnswer:
    """The strong realization built by the proof of Theorem 4.16 (§4:5, Figs 4.4-4.7): ``H`` (the composite),
    ``steps`` (name, matrix) and ``case`` of step 2 ("done", "both-behind", "fig-4.5", "fig-4.6", "fig-4.7"),
    ``displaced`` (step 1's plane had to be displaced: a centre on the line of the principal planes, or
    identical principal planes), ``after_step_1`` the cheiralities (s, s') of X after step 1."""

    H: Matrix
    steps: list
    case: str
    displaced: bool
    after_step_1: tuple


def _common_chi(A, xs) -> int:
    s = {chi_sign(x, A) for x in xs}
    if len(s) != 1:
        raise AssertionError(f"the points are not on one side of the camera: cheiralities {s}")
    return s.pop()


def constructive_strong_realization(P, P2, xs) -> ConstructiveAnswer:
    """The two-step construction of §4:5, exactly: step 0 makes the centres finite; after normalising (w_i,
    w'_i > 0) step 1 sends pi_inf = (p_3 + p'_3) / 2 (through the line of the principal planes, through the two
    quadrants without points, Fig. 4.4) to infinity, displaced by eps e_4 if a centre lies on it; then X lies
    on one side of each camera.  Step 2: done, diag(-1, -1, -1, 1) if X is behind both, otherwise a plane
    separating the centres but not X (Figs 4.5 / 4.6 / 4.7 by the position of the second centre relative to the
    first camera's principal plane) is sent to infinity, followed by diag(-1, -1, -1, 1) if needed."""
    cams = [as_hartley_camera(P), as_hartley_camera(P2)]
    steps = []
    H0 = make_centres_finite(cams)
    steps.append(("step 0: finite centres", H0))
    (A, B), ys = transform(H0, cams, xs)
    A, B, ys = normalise_weak_realization(A, B, ys)
    c, c2 = signed_centre(A), signed_centre(B)
    h = (A.row(2) + B.row(2)) / 2
    displaced = h.dot(c) == 0 or h.dot(c2) == 0
    if displaced:
        g = Vector([0, 0, 0, 1])  # g^T c = c_4 != 0 and g^T c' = c'_4 != 0 (finite centres)
        eps = fmpq(1)
        for x in ys:
            if g.dot(x) < 0:
                eps = min(eps, h.dot(x) / -g.dot(x) / 2)
        for cc in (c, c2):
            if h.dot(cc) != 0 and h.dot(cc) * g.dot(cc) < 0:
                eps = min(eps, h.dot(cc) / -g.dot(cc) / 2)
        h = h + g * eps
    H1 = complete_to_homography(h, fmpq(1))
    steps.append(("step 1: pi_inf through the line of the principal planes", H1))
    (A, B), ys = transform(H1, [A, B], ys)
    s = (_common_chi(A, ys), _common_chi(B, ys))
    total = H1 @ H0
    if s == (1, 1):
        return ConstructiveAnswer(total, steps, "done", displaced, s)
    if s == (-1, -1):
        steps.append(("step 2: diag(-1, -1, -1, 1)", DIAG_REVERSE))
        return ConstructiveAnswer(DIAG_REVERSE @ total, steps, "both-behind", displaced, s)
    H2, case = separating_step(A, B, ys)
    steps.append((f"step 2 ({case}): a plane separating the centres, not X", H2))
    (A, B), ys = transform(H2, [A, B], ys)
    total = H2 @ total
    s2 = (_common_chi(A, ys), _common_chi(B, ys))
    if s2 == (-1, -1):
        steps.append(("step 2: diag(-1, -1, -1, 1)", DIAG_REVERSE))
        total = DIAG_REVERSE @ total
    elif s2 != (1, 1):
        raise AssertionError(f"after step 2 the cheiralities are {s2}")
    return ConstructiveAnswer(total, steps, case, displaced, s)


def separating_step(A, B, ys) -> tuple:
    """Step 2 of §4:5 for finite cameras A, B and finite points X in front of one camera and behind the other:
    (H, case) with H (det H > 0) sending to infinity a plane that separates the two centres but not X, built as
    in the captions of Fig. 4.5 (the second centre behind the first camera: a plane just behind its principal
    plane), Fig. 4.6 (in front: just in front of it, closer to the centre than X) and Fig. 4.7 (on it: an oblique
    plane through the principal plane).  'First camera' is the one X is in front of."""
    sa, sb = _common_chi(A, ys), _common_chi(B, ys)
    if sa == sb:
        raise PointError("step 2 needs X in front of one camera and behind the other")
    front, back = (A, B) if sa == 1 else (B, A)
    An = normalized(front)
    xh = [hat(x) for x in ys]
    p = An.row(2)  # w(x^) = p . x^ > 0 for every x (in front of the normalised camera)
    ca, cb = hat(signed_centre(front)), hat(signed_centre(back))
    e = p.dot(cb)
    e4 = Vector([0, 0, 0, 1])
    wmin = min(p.dot(x) for x in xh)
    if e < 0:
        case, pi = "fig-4.5", p + e4 * (-e / 2)
    elif e > 0:
        case, pi = "fig-4.6", p - e4 * (min(e, wmin) / 2)
    else:
        d = ca[0:3] - cb[0:3]
        m = (ca[0:3] + cb[0:3]) / 2
        g = Vector(list(d) + [-d.dot(m)])
        eps = fmpq(1)
        for x in xh:
            if g.dot(x) < 0:
                eps = min(eps, p.dot(x) / -g.dot(x) / 2)
        case, pi = "fig-4.7", p + g * eps
    assert (pi.dot(ca) > 0) != (pi.dot(cb) > 0) and pi.dot(ca) != 0 and pi.dot(cb) != 0
    assert all(pi.dot(x) > 0 for x in xh) or all(pi.dot(x) < 0 for x in xh)
    return complete_to_homography(pi, fmpq(1)), case


# --- quasi-affine reconstruction (§4:7.1) -------------------------------------------------------------------------

def quasi_affine_reconstruction(P, P2, xs, alpha=fmpq(1, 2), delta: int = 1) -> Matrix:
    """§4:7.1: solve only x_i^T h_4 > 0: after the normalisation of §4:7 (w_i, w'_i > 0), h_4 =
    alpha p_3 + (1 - alpha) p'_3 (0 <= alpha <= 1) works; without the sign condition alpha = 1 (h_4 = p_3 of the
    given P, points x_i -> sign(w_i) x_i) still does.  Returns H with last row h_4 and sign det H = delta."""
    alpha = fmpq(alpha) if not isinstance(alpha, fmpq) else alpha
    if not (0 <= alpha <= 1):
        raise ValueError("0 <= alpha <= 1")
    if sign_condition(P, P2, xs):
        Pn, P2n, _ = normalise_weak_realization(P, P2, xs)
        h = Pn.row(2) * alpha + P2n.row(2) * (1 - alpha)
    elif alpha == 1:  # h_4 = p_3 solves p_3^T (sign(w_i) x_i) > 0 without the sign condition
        h = as_hartley_camera(P).row(2)
        if not (all(camera_w(P, x) != 0 for x in xs)):
            raise PointError("a point lies on the principal plane of P")
    else:
        raise PointError("alpha < 1 needs the sign condition (w_i w'_i of one sign)")
    return complete_to_homography(h, fmpq(delta))


def swap_reconstruction(cams, xs) -> tuple:
    """§4:7.1's algorithm for a projective reconstruction with P = [I | 0]: swap the last two coordinates of every
    point and the last two columns of every camera (H = SWAP)."""
    P = as_hartley_camera(cams[0]).matrix
    if P != Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]):
        raise CameraError("the swap algorithm of §4:7.1 needs the first camera to be [I | 0]")
    new_cams = [Camera(Matrix([[A.matrix[r, j] for j in (0, 1, 3, 2)] for r in range(3)]))
                for A in map(as_hartley_camera, cams)]
    new_xs = [Vector([x[0], x[1], x[3], x[2]]) for x in map(as_vector, xs)]
    return new_cams, new_xs


# --- §4:8-4:9 -----------------------------------------------------------------------------------------------------

def visible_in_third_view(P1, P3, xs, j0: int) -> list:
    """Prop. 4.21 (as an iff, for points seen in view 1): x_j is in front of camera 3 iff
    sign(w^1_j w^3_j) = sign(w^1_{j0} w^3_{j0}) for a reference point j0 known to be visible."""
    ref = sign(camera_w(P1, xs[j0]) * camera_w(P3, xs[j0]))
    if ref == 0:
        raise PointError("the reference point lies on a principal plane")
    return [sign(camera_w(P1, x) * camera_w(P3, x)) == ref for x in xs]


def nearer_point(P, x1, x2, orientation: int) -> int:
    """Prop. 4.22: of two points with the same image in P (chi evaluated in this frame), the one nearer the
    front of the camera in the true scene is the one with the greater chi if the frame has the orientation of
    the truth (orientation = +1), the smaller chi otherwise.  Returns 0 or 1."""
    A = as_hartley_camera(P)
    if not projectively_equal(A.matrix @ as_vector(x1), A.matrix @ as_vector(x2)):
        raise PointError("the two points do not have the same image")
    a, b = chi_cubed(x1, A), chi_cubed(x2, A)
    if a == b:
        raise PointError("the points have the same chi: they coincide or the centre is at infinity")
    greater = 0 if a > b else 1
    return greater if orientation > 0 else 1 - greater
