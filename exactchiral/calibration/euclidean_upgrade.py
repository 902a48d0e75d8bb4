"""From a projective to a Euclidean reconstruction (seed 002 §6:3-6:4, (6.5)-(6.9)), the exact algebra.

A projective reconstruction ({P_i}, {x_j}) with P_0 = [I | 0] differs from a Euclidean one with the same first
camera K [I | 0] by ``H^{-1} = [[K, 0], [-v^T K, 1]] = [[I, 0], [-v^T, 1]] [[K, 0], [0, 1]]`` (6.5), i.e.
``H = [[K^{-1}, 0], [0, 1]] [[I, 0], [v^T, 1]]``; ``(v^T, 1)`` is the plane that H sends to infinity, the plane at
infinity of the projective frame.  With ``P_i = [A_i | -A_i t_i]`` (t_i the centre of P_i in the projective frame):

* (6.6) ``A_i (I + t_i v^T) K ~ K R_i`` (R_i a rotation);
* (6.7) the "QR" (RQ) factorisation ``A_i (I + t_i v^T) K = K'_i R_i`` and ``X_i = K^{-1} K'_i`` (X_i ~ I at the
  truth); the cost (6.8) is float and lives in :mod:`exactchiral.calibration.optimise`;
* (6.9) ``(K K^T) B_i^{-T} = B_i (K K^T)`` for ``B_i = A_i (I + t_i v^T) / beta_i`` with det B_i = 1, nine linear
  equations per view in the entries of C = K K^T (:func:`exactchiral.calibration.absolute_conic
  .diac_invariance_system`); C is the null vector of the stacked system, K its reversed Cholesky factor.

The plane at infinity is bounded by cheirality (§6:4.2, Part IV §4:7): the Euclidean scene has every point in front
of every camera, so ``h = (v^T, 1)`` satisfies the cheiral inequalities of the projective reconstruction — the
systems T_1 / T_2 of :func:`exactchiral.chirality.cheiral.theorem_6_systems` after signing (the project's one
cheiral solver, reused here).  :func:`cheiral_region` writes them as linear inequalities in v (h_4 normalised by the
first camera, whose centre is e_4) and :func:`plane_at_infinity_bounds` bounds each v_j by exact LP.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..chirality.cheiral import make_chiral, theorem_6_systems
from ..chirality.reconstruction import Reconstruction, sign_reconstruction
from ..cones import feasible, solve_lp
from ..errors import CameraError, InputError
from ..geometry import Camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, identity
from .absolute_conic import (calibration_from_diac, diac_invariance_system, symmetric_from_entries,
                             unit_determinant_scale)

__all__ = ["upgrade_inverse", "upgrade_homography", "split_camera", "projective_frame", "conjugate_of_rotation",
           "scaled_rotation_factor", "b_matrix", "b_matrices", "calibration_from_conjugates", "calibration_from_plane", "CalibrationAnswer",
           "CheiralRegion", "cheiral_region", "plane_at_infinity_bounds", "plane_from_cheirality"]


def upgrade_inverse(K, v) -> Matrix:
    """H^{-1} = [[K, 0], [-v^T K, 1]] of (6.5)."""
    K, v = as_matrix(K, (3, 3)), as_vector(v)
    w = -(K.T @ v)
    return Matrix([list(K.row(0)) + [0], list(K.row(1)) + [0], list(K.row(2)) + [0], list(w) + [1]])


def upgrade_homography(K, v) -> Matrix:
    """H = [[K^{-1}, 0], [0, 1]] [[I, 0], [v^T, 1]] (§6:4.1); its last row (v^T, 1) is the plane sent to infinity."""
    K, v = as_matrix(K, (3, 3)), as_vector(v)
    Ki = K.inverse()
    left = Matrix([list(Ki.row(0)) + [0], list(Ki.row(1)) + [0], list(Ki.row(2)) + [0], [0, 0, 0, 1]])
    right = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(v) + [1]])
    return left @ right


def split_camera(P) -> tuple:
    """(A, t) with P = [A | -A t] (A non-singular: t is the centre of P)."""
    M = P.matrix if isinstance(P, Camera) else as_matrix(P, (3, 4))
    A = M[:, 0:3]
    if A.det() == 0:
        raise CameraError("P = [A | -A t] needs A non-singular (a finite camera)")
    return A, -(A.inverse() @ M.col(3))


def projective_frame(cameras, points, K, v, camera_scales=None, point_scales=None) -> dict:
    """The projective reconstruction (P_i H, H^{-1} x_j) of a Euclidean scene whose first camera is K [I | 0], for
    H = :func:`upgrade_homography` (K, v): P_0 becomes [I | 0].  Optional nonzero scales (of either sign) per
    camera and per point make the representatives arbitrary, as a reconstruction algorithm returns them."""
    H = upgrade_homography(K, v)
    Hi = H.inverse()
    cams = [Camera((A.matrix if isinstance(A, Camera) else as_matrix(A, (3, 4))) @ H) for A in cameras]
    if cams[0].matrix != Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]):
        raise CameraError("the first camera of the Euclidean scene must be K [I | 0]")
    pts = [Hi @ as_vector(x) for x in points]
    if camera_scales is not None:
        cams = [cams[0]] + [Camera(c.matrix * s) for c, s in zip(cams[1:], camera_scales[1:])]
    if point_scales is not None:
        pts = [x * s for x, s in zip(pts, point_scales)]
    return {"cameras": cams, "points": pts, "H": H, "plane_at_infinity": Vector(list(as_vector(v)) + [1])}


def conjugate_of_rotation(P, K, v) -> Matrix:
    """A_i (I + t_i v^T) K, the left side of (6.6)."""
    A, t = split_camera(P)
    v = as_vector(v)
    return A @ (identity(3) + t.column() @ v.row()) @ as_matrix(K, (3, 3))


def scaled_rotation_factor(M) -> fmpq | None:
    """lambda if M = lambda R with R a rotation (M M^T = lambda^2 I, det M = lambda^3), exactly; else None."""
    M = as_matrix(M, (3, 3))
    G = M @ M.T
    lam2 = G[0, 0]
    if lam2 == 0 or G != identity(3) * lam2:
        return None
    lam = M.det() / lam2
    return lam if lam * lam == lam2 else None


def b_matrix(P, v) -> Matrix:
    """B_i = A_i (I + t_i v^T) / beta_i with det B_i = 1 (§6:4.1), exactly (see
    :func:`exactchiral.calibration.absolute_conic.unit_determinant_scale`)."""
    A, t = split_camera(P)
    B = A @ (identity(3) + t.column() @ as_vector(v).row())
    return B / unit_determinant_scale(B)


def b_matrices(cameras, v) -> list:
    """B_1 .. B_{N-1} for the cameras after the first ([I | 0], whose B_0 = I)."""
    return [b_matrix(P, v) for P in cameras[1:]]


@dataclass
class CalibrationAnswer:
    """C (the DIAC, normalised c_33 = 1) from (6.9) / (6.17), its null space dimension, and K when C is positive
    definite with a rational reversed Cholesky factor (``K`` None otherwise; ``positive_definite``)."""

    nullity: int | None
    C: Matrix | None = None
    K: Matrix | None = None
    positive_definite: bool | None = None
    basis: list = field(default_factory=list)
    note: str = ""


def calibration_from_conjugates(Bs) -> CalibrationAnswer:
    """Solve X a = 0 (X of :func:`diac_invariance_system`) exactly; when the null space is one-dimensional, C is
    its element with c_33 = 1 and K = reversed Cholesky of C (§6:4.1 / §6:6.4)."""
    from .absolute_conic import is_positive_definite

    X = diac_invariance_system(Bs)
    basis = [symmetric_from_entries(a) for a in X.nullspace()]
    ans = CalibrationAnswer(len(basis), basis=basis)
    if len(basis) != 1 or basis[0][2, 2] == 0:
        return ans
    C = basis[0] / basis[0][2, 2]
    ans.C = C
    ans.positive_definite = is_positive_definite(C)
    if ans.positive_definite:
        ans.K = calibration_from_diac(C)
    return ans


def calibration_from_plane(cameras, v) -> CalibrationAnswer:
    """§6:4.1: K from the projective cameras and the plane at infinity (v^T, 1), by (6.9).  When some
    A_i (I + t_i v^T) has no rational scale of determinant 1 (v is then not the plane at infinity of a rational
    scene), (6.9) cannot be written over Q: ``nullity`` is None and ``note`` says why."""
    try:
        Bs = b_matrices(cameras, v)
    except InputError as e:
        return CalibrationAnswer(None, note=f"(6.9) not formed over Q: {e}")
    return calibration_from_conjugates(Bs)


# --- the plane at infinity from cheirality ----------------------------------------------------------------------

@dataclass
class CheiralRegion:
    """The cheiral inequalities in v for h = s (v^T, 1) (s = sign fixed by the first camera): strict rows
    ``G v > g`` for the systems T_1 and T_2 that are feasible (``systems`` maps "T1"/"T2" to (G, g)), the
    signed reconstruction and the chiral answer of the Part IV solver."""

    systems: dict
    answer: object
    signed: Reconstruction | None = None


def cheiral_region(cameras, points) -> CheiralRegion:
    """The cheiral inequalities (§4:7, §6:4.2) of a projective reconstruction with P_0 = [I | 0], in v.

    For a signed reconstruction, T_j is ``sigma_i c_i^T h > 0`` (all cameras) and ``+-q_k^T h >= 0``; the strict
    version (points strictly in front, as in the true scene) is used.  The first camera's Cramer centre is
    c_0 = (0, 0, 0, 1) (det I = 1), so ``sigma_0 h_4 > 0`` and h = sigma_0 t (v^T, 1) with t > 0: each row r gives
    ``sigma_0 r_{1..3}^T v > -sigma_0 r_4``."""
    P0 = cameras[0].matrix if isinstance(cameras[0], Camera) else as_matrix(cameras[0], (3, 4))
    if P0 != Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]):
        raise CameraError("the cheiral region in v is stated for a reconstruction with P_0 = [I | 0] (§6:4)")
    rec = Reconstruction([c if isinstance(c, Camera) else Camera(c) for c in cameras], points)
    ans = make_chiral(rec)
    sa = sign_reconstruction(rec)
    out = CheiralRegion({}, ans, sa.signed if sa.signable else None)
    if not sa.signable:
        return out
    s0 = sa.signed.signs()[0]
    for name, sy in theorem_6_systems(sa.signed, strict_points=True).items():
        G = [[r[k] * s0 for k in range(3)] for r in sy.S]
        g = [-r[3] * s0 for r in sy.S]
        if feasible(strict=G, strict_rhs=g, n=3).feasible:
            out.systems[name] = (Matrix(G), Vector(g))
    return out


def plane_at_infinity_bounds(G, g) -> list:
    """For each j, the exact [inf v_j, sup v_j] over the closure {G v >= g} of the cheiral region (None for an
    unbounded side): "the cheiral inequalities give bounds on the individual entries in the vector v" (§6:4.3)."""
    G, g = as_matrix(G), as_vector(g)
    A_ub = [[-x for x in G.row(i)] for i in range(G.nrows)]
    b_ub = [-x for x in g]
    out = []
    for j in range(3):
        c = [1 if k == j else 0 for k in range(3)]
        lo = solve_lp(c, A_ub, b_ub, maximize=False)
        hi = solve_lp(c, A_ub, b_ub, maximize=True)
        out.append([lo.value if lo.status == "optimal" else None, hi.value if hi.status == "optimal" else None])
    return out


def plane_from_cheirality(cameras, points) -> Vector:
    """A v with (v^T, 1) satisfying the cheiral inequalities (step 2 of §6:4.3), from the Part IV solver's h."""
    ans = make_chiral(Reconstruction([c if isinstance(c, Camera) else Camera(c) for c in cameras], points))
    if not ans.possible or ans.h[3] == 0:
        raise InputError("the reconstruction cannot be made chiral: no plane at infinity satisfies the cheiral "
                         "inequalities")
    return ans.h[0:3] / ans.h[3]
