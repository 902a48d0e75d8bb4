"""Cheirality after Hartley (seed 002 Part IV, §4:1-4:4.1, §4:6, §4:10): chi(x; P), the signed camera centre,
normalised cameras, quasi-affine maps, plane separation and the Jacobian of a projectivity.

Conventions (each fixed here once, with the equation it comes from):

* Points of R^n are homogeneous (n+1)-vectors; ``x^ = x / x_{n+1}`` ("hat", §4:1).  ``a ≐ b`` (same sign) is
  ``sign(a) == sign(b)``.
* :func:`signed_centre` is Definition 4.8: ``c_i = (-1)^i det P^(i)`` (column i deleted, i = 1..4), so that
  ``det(P / v^T) = v^T c_P`` for every v, ``P c_P = 0`` and ``c_4 = det M`` for ``P = [M | v]``.  It is defined for
  every rank-3 P (also for a camera at infinity, c_4 = 0), flips sign with P -> -P and is never taken from a
  nullspace routine.  It equals :attr:`Camera.cramer_center` (seed 000's Cramer centre).
* ``w`` of a point for a camera is ``(P x)_3 = p_3^T x`` (§4:2, ``w u^ = P x^``).
* chi (Definition 4.2) is ``(det M)^{1/3} t / w`` with the real cube root.  Its cube
  :func:`chi_cubed` ``= det(M) t^3 / w^3`` is rational, has the sign of chi and orders points like chi (the cube is
  increasing), and is invariant under x -> lambda x and P -> k P exactly as chi is.  :func:`chi_value` is (4.1)'s
  ``c_4 t / w``: a positive multiple of chi for one fixed matrix P (the factor ``|c_4|^{2/3}``).
* ``H`` acts on points by ``x -> H x`` and on cameras by ``P -> P H^{-1}`` (§4:4.1); ``h_4`` (``h_last``) is the
  last row of H, the plane sent to infinity; ``delta = sign(det H)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..cones import feasible
from ..errors import CameraError, PointError, ShapeError
from ..geometry import Camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, sign

__all__ = ["as_hartley_camera", "signed_centre", "augmented_det", "camera_w", "chi_sign", "chi_cubed", "chi_value",
           "is_normalized", "normalized", "in_front", "predicted_cheirality", "hat", "homogeneous",
           "QuasiAffineAnswer", "quasi_affine_by_hull", "quasi_affine_by_signs", "is_quasi_affine", "w_values",
           "hull_membership", "same_side", "jacobian_det", "projective_basis_map", "standard_frame",
           "planar_homography"]


# --- cameras and centres -----------------------------------------------------------------------------------------

def as_hartley_camera(P) -> Camera:
    """``P`` as a :class:`Camera` (any 3x4 matrix of rank 3: seed 002 allows cameras at infinity, §4:4)."""
    return P if isinstance(P, Camera) else Camera(P)


def signed_centre(P) -> Vector:
    """c_P of Definition 4.8: ``c_i = (-1)^i det P^(i)``, i = 1..4 (P^(i) is P without column i)."""
    M = as_hartley_camera(P).matrix
    c = []
    for i in range(4):
        minor = Matrix([[M[r, j] for j in range(4) if j != i] for r in range(3)]).det()
        c.append(minor if (i + 1) % 2 == 0 else -minor)
    return Vector(c)


def augmented_det(P, v) -> fmpq:
    """det(P / v^T): the 4x4 matrix P with the row v^T appended (Definition 4.8's notation)."""
    M = as_hartley_camera(P).matrix
    v = as_vector(v)
    if len(v) != 4:
        raise ShapeError("v is a 4-vector")
    return Matrix([list(M.row(i)) for i in range(3)] + [list(v)]).det()


def _point(x, dim=4) -> Vector:
    v = as_vector(x)
    if len(v) != dim:
        raise ShapeError(f"a point of P^{dim - 1} has {dim} homogeneous coordinates, got {len(v)}")
    if v.is_zero():
        raise PointError("the zero vector is not a point")
    return v


def camera_w(P, x) -> fmpq:
    """w = (P x)_3 = p_3^T x (§4:2); for x = x^ it is the w of ``w u^ = P x^``."""
    return as_hartley_camera(P).principal_plane.dot(_point(x))


def chi_sign(x, P) -> int:
    """sign(chi(x; P)) (Definition 4.2): ``sign(t det M / w)``; 0 on the plane at infinity (t = 0) and for a
    camera at infinity (det M = 0).  On the principal plane (w = 0) chi is infinite: a :class:`PointError`."""
    x = _point(x)
    A = as_hartley_camera(P)
    w = A.principal_plane.dot(x)
    if w == 0:
        raise PointError("chi(x; P) is infinite on the principal plane of P (w = 0), seed 002 Prop. 4.3")
    return sign(x[3]) * sign(A.det_G) * sign(w)


def chi_cubed(x, P) -> fmpq:
    """chi(x; P)^3 = det(M) t^3 / w^3 exactly (Definition 4.2 cubed); an error on the principal plane."""
    x = _point(x)
    A = as_hartley_camera(P)
    w = A.principal_plane.dot(x)
    if w == 0:
        raise PointError("chi(x; P) is infinite on the principal plane of P (w = 0)")
    return A.det_G * x[3] ** 3 / w ** 3


def chi_value(x, P) -> fmpq:
    """(4.1)'s ``(e_4^T x)(e_4^T c_P) / w = c_4 t / w``: a positive multiple of chi(x; P) for this matrix P."""
    x = _point(x)
    A = as_hartley_camera(P)
    w = A.principal_plane.dot(x)
    if w == 0:
        raise PointError("chi(x; P) is infinite on the principal plane of P (w = 0)")
    return signed_centre(A)[3] * x[3] / w


def is_normalized(P) -> bool:
    """Definition 4.1: ``P = [M | v]`` is normalised iff det M > 0."""
    return as_hartley_camera(P).det_G > 0


def normalized(P) -> Camera:
    """P or -P, whichever has det M > 0 (Definition 4.1); a :class:`CameraError` if det M = 0."""
    A = as_hartley_camera(P)
    if A.det_G == 0:
        raise CameraError("a camera with det M = 0 (centre at infinity) cannot be normalised (Definition 4.1)")
    return A if A.det_G > 0 else Camera(-A.matrix)


def in_front(x, P) -> bool:
    """Definition 4.1 decided as printed: normalise P, write ``P x^ = w u^``; in front iff w > 0, behind iff w < 0.
    Needs a finite point and a finite camera; an error on the principal plane (w = 0, neither)."""
    x = _point(x)
    if x[3] == 0:
        raise PointError("Definition 4.1 needs a finite point (x^ = x / t with t != 0)")
    Pn = normalized(P)
    w = Pn.principal_plane.dot(x / x[3])
    if w == 0:
        raise PointError("the point lies on the principal plane: neither in front nor behind")
    return w > 0


def predicted_cheirality(H, x, P) -> int:
    """(4.3): ``chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c_P) / w`` with delta = sign det H, w = (P x)_3."""
    H = as_matrix(H, shape=(4, 4))
    x = _point(x)
    A = as_hartley_camera(P)
    w = A.principal_plane.dot(x)
    if w == 0:
        raise PointError("x lies on the principal plane (w = 0)")
    h = H.row(3)
    return sign(H.det()) * sign(h.dot(x)) * sign(h.dot(signed_centre(A))) * sign(w)


# --- points of R^n ------------------------------------------------------------------------------------------------

def hat(x) -> Vector:
    """x^ = x / x_last (a finite point); a :class:`PointError` at infinity."""
    x = as_vector(x)
    if x[len(x) - 1] == 0:
        raise PointError("a point at infinity has no x^ (its last coordinate is 0)")
    return x / x[len(x) - 1]


def homogeneous(p) -> Vector:
    """(p, 1) for a point p of R^n given by its n coordinates."""
    return Vector(list(as_vector(p)) + [1])


def _finite_points(points, dim=None) -> list:
    pts = [as_vector(p) for p in points]
    if not pts:
        raise PointError("the point set is empty")
    d = dim or len(pts[0])
    for k, p in enumerate(pts):
        if len(p) != d:
            raise ShapeError(f"point {k + 1} has {len(p)} homogeneous coordinates, expected {d}")
        if p[d - 1] == 0:
            raise PointError(f"point {k + 1} is at infinity; B is a subset of R^n (Definition 4.4)")
    return [p / p[d - 1] for p in pts]


# --- quasi-affine maps (Definition 4.4, Theorem 4.5) ---------------------------------------------------------------

@dataclass
class QuasiAffineAnswer:
    """``quasi_affine`` with its evidence.

    By the hull (Definition 4.4): ``hull_point`` z (a point of conv(B) on pi_inf = h^{-1}(L_inf)) with convex
    coefficients ``coefficients`` when the answer is no, otherwise ``certificate`` (Motzkin multipliers proving
    the LP {lambda >= 0, sum lambda = 1, z = sum lambda_i x~_i, h_last^T (z; 1) = 0} infeasible) and
    ``question`` (the system, for :func:`exactchiral.cones.certificates.check_feasibility`).  By the signs
    (Theorem 4.5): ``w`` = (h_last^T x^_i)_i.
    """

    quasi_affine: bool
    method: str
    w: list = field(default_factory=list)
    hull_point: Vector | None = None
    coefficients: Vector | None = None
    certificate: object = None
    question: dict | None = None


def w_values(H, points) -> list:
    """w_i with H x^_i = w_i x^'_i (Theorem 4.5): the last row of H times x^_i."""
    H = as_matrix(H)
    pts = _finite_points(points, H.nrows)
    h = H.row(H.nrows - 1)
    return [h.dot(p) for p in pts]


def quasi_affine_by_signs(H, points) -> QuasiAffineAnswer:
    """Theorem 4.5: H is quasi-affine w.r.t. B (B off pi_inf) iff the w_i all have one sign.  Points on pi_inf
    (some w_i = 0) are outside the theorem's hypothesis B ⊂ R^n - h^{-1}(L_inf); they lie in the hull, so the
    answer is then no (as Definition 4.4 says)."""
    ws = w_values(H, points)
    ok = all(w > 0 for w in ws) or all(w < 0 for w in ws)
    return QuasiAffineAnswer(ok, "theorem-4.5", w=ws)


def _hull_question(h: Vector, pts: list) -> dict:
    """Variables (lambda_1..lambda_N, z_1..z_n): lambda >= 0, sum lambda = 1, z - sum lambda_i x~_i = 0,
    h^T (z; 1) = 0."""
    N, n = len(pts), len(pts[0]) - 1
    zero = fmpq(0)
    nonstrict = [[fmpq(int(i == j)) for j in range(N)] + [zero] * n for i in range(N)]
    equal = [[fmpq(1)] * N + [zero] * n]
    rhs = [fmpq(1)]
    for r in range(n):
        equal.append([-p[r] for p in pts] + [fmpq(int(r == j)) for j in range(n)])
        rhs.append(zero)
    equal.append([zero] * N + [h[j] for j in range(n)])
    rhs.append(-h[n])
    return {"nonstrict": nonstrict, "equal": equal, "equal_rhs": rhs, "n": N + n}


def quasi_affine_by_hull(H, points) -> QuasiAffineAnswer:
    """Definition 4.4 decided by LP: does pi_inf = {x : h_last^T x^ = 0} meet the convex hull of B?"""
    H = as_matrix(H)
    if H.nrows != H.ncols or H.det() == 0:
        raise ShapeError("H is an invertible (n+1)x(n+1) matrix")
    pts = _finite_points(points, H.nrows)
    q = _hull_question(H.row(H.nrows - 1), pts)
    res = feasible(**q)
    if res.feasible:
        N = len(pts)
        lam = Vector(res.witness[0:N])
        z = Vector(list(res.witness[N:]) + [1])
        return QuasiAffineAnswer(False, "definition-4.4", hull_point=z, coefficients=lam, question=q,
                                 certificate=res)
    return QuasiAffineAnswer(True, "definition-4.4", certificate=res, question=q)


def is_quasi_affine(H, points) -> bool:
    """H quasi-affine w.r.t. the finite points (Theorem 4.5's sign test)."""
    return quasi_affine_by_signs(H, points).quasi_affine


def hull_membership(z, points):
    """Is the finite point z in conv(points)?  A :class:`FeasibilityResult` over lambda (witness: convex
    coefficients; otherwise a Motzkin certificate) and the question dict."""
    pts = _finite_points(points)
    z = hat(z)
    N, d = len(pts), len(pts[0])
    nonstrict = [[fmpq(int(i == j)) for j in range(N)] for i in range(N)]
    equal = [[p[r] for p in pts] for r in range(d)]  # last row: sum lambda = 1
    q = {"nonstrict": nonstrict, "equal": equal, "equal_rhs": list(z), "n": N}
    return feasible(**q), q


def same_side(v, x0, x1) -> bool:
    """Prop. 4.23: x0, x1 (off the plane v) lie on the same side of v iff v^T x^_0 ≐ v^T x^_1."""
    v = as_vector(v)
    a, b = v.dot(hat(x0)), v.dot(hat(x1))
    if a == 0 or b == 0:
        raise PointError("a point lies on the plane")
    return (a > 0) == (b > 0)


def jacobian_det(H, x) -> fmpq:
    """det J of h : R^n -> R^n, x~ -> (H x^)_{1..n} / (H x^)_{n+1}, at the finite point x (exact: J_ij =
    (H_ij w - y_i h_j) / w^2 with y = H x^, w = h_last^T x^); an error on pi_inf."""
    H = as_matrix(H)
    n = H.nrows - 1
    xh = hat(x)
    y = H @ xh
    w = y[n]
    if w == 0:
        raise PointError("x lies on pi_inf = h^{-1}(L_inf); h is not defined there as a map to R^n")
    hl = H.row(n)
    J = Matrix([[(H[i, j] * w - y[i] * hl[j]) / (w * w) for j in range(n)] for i in range(n)])
    return J.det()


# --- projective frames --------------------------------------------------------------------------------------------

def standard_frame(points) -> Matrix:
    """For n+2 points of P^n in general position, the matrix sending the standard frame (e_1..e_{n+1},
    e_1+...+e_{n+1}) to them: [p_1..p_{n+1}] diag([p_1..p_{n+1}]^{-1} p_{n+2})."""
    pts = [as_vector(p) for p in points]
    d = len(pts[0])
    if len(pts) != d + 1:
        raise ShapeError(f"a projective frame of P^{d - 1} has {d + 1} points")
    B = Matrix.from_columns(pts[:d])
    if B.det() == 0:
        raise PointError("the first n+1 points of the frame are dependent (not in general position)")
    lam = B.solve(pts[d])
    if any(l == 0 for l in lam):
        raise PointError("n+1 of the frame's points lie on a hyperplane (not in general position)")
    return Matrix.from_columns([p * l for p, l in zip(pts[:d], lam)])


def projective_basis_map(source, target) -> Matrix:
    """The matrix G (unique up to scale) with G source_i ≈ target_i for two frames of n+2 points in P^n:
    std(target) std(source)^{-1}."""
    return standard_frame(target) @ standard_frame(source).inverse()


def planar_homography(us, vs) -> Matrix:
    """The plane projectivity H with H u_i ≈ v_i, from the first four correspondences (no three collinear)."""
    return projective_basis_map([as_vector(u) for u in us[:4]], [as_vector(v) for v in vs[:4]])
