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
           "planar_homography", "chart_orientation", "chart_numerators", "chart_lift", "chart", "chart_inverse",
           "chart_map_jacobian_det", "transition_jacobian_det", "chart_jacobian_formula", "chart_jacobian_sign"]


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


# --- the affine charts of P^n and orientation on the whole of P^n (§4:6, after Prop. 4.17) -------------------------
#
# Chart k (k = 1..n+1, 1-indexed as in the paper) is U_k = {x : x_k != 0} with coordinates
#     psi_k(x) = (eps_k x_{j_1} / x_k, x_{j_2} / x_k, ..., x_{j_n} / x_k),   j_1 < ... < j_n the indices != k,
# i.e. the natural chart with its first coordinate negated when eps_k = -1.  The sign convention of the oriented
# atlas is eps_k = (-1)^(k+n+1) (for P^3: eps = (-1, +1, -1, +1), so chart 4 = R^3 keeps its standard
# orientation).  Derivation: psi_k^{-1}(y) = A_k (y; 1) and psi_l(z) = dehom(B_l z) with B_l the signed
# permutation matrix moving coordinate l last and multiplying the first coordinate by eps_l, det B_l =
# eps_l (-1)^(n+1-l), A_k = B_k^{-1}.  So psi_l o h o psi_k^{-1} is the affine-chart map of B_l H A_k, and by the
# quotient rule identity of Prop. 4.17/4.18 (det N = det(K) w^(n-1) for y -> dehom(K (y;1)))
#     det J_{kl}(y) = eps_k eps_l (-1)^(k+l) det(H) / w^(n+1),   w = (H psi_k^{-1}(y))_l  (psi_k^{-1}(y)_k = 1).
# H = I gives the transition maps: det = eps_k eps_l (-1)^(k+l) / (x_l/x_k)^(n+1).  For n odd, w^(n+1) > 0 and
# eps_k eps_l (-1)^(k+l) = 1 for all k, l iff eps_k = c (-1)^k: the atlas is oriented, and then det J_{kl} has the
# sign of det H at every point of every chart.  For n even (P^2) w^(n+1) has the sign of w, which takes both signs
# on every overlap U_k ∩ U_l, whatever the eps_k.  proofs/hartley_mundy_section_4_6_orientable.py expands the
# identities; chart_map_jacobian_det computes det J by differentiating the rational map itself.

def chart_orientation(k: int, n: int = 3) -> int:
    """eps_k = (-1)^(k+n+1): the orientation sign of chart k (1-indexed) of P^n in the oriented atlas (n odd)."""
    if not 1 <= k <= n + 1:
        raise ShapeError(f"P^{n} has charts 1..{n + 1}, got {k}")
    return 1 if (k + n + 1) % 2 == 0 else -1


def _eps(k: int, n: int, oriented) -> int:
    """The chart sign used for chart k: ``oriented`` is True (the oriented atlas, eps_k = (-1)^(k+n+1)), False
    (the natural charts, eps = 1) or a sequence (eps_1, ..., eps_{n+1}) of +-1."""
    if oriented is True:
        return chart_orientation(k, n)
    if oriented is False:
        return 1
    eps = tuple(int(e) for e in oriented)
    if len(eps) != n + 1 or any(e not in (1, -1) for e in eps):
        raise ShapeError(f"chart signs are n+1 = {n + 1} values +-1, got {oriented!r}")
    return eps[k - 1]


def chart_numerators(z, k: int, eps: int = 1) -> list:
    """The numerators of psi_k(z): (eps z_{j_1}, z_{j_2}, ..., z_{j_n}) (the denominator is z_k).  Pure ring
    arithmetic on any sequence (rationals, floats, polynomials), so proofs use the very same chart."""
    z = list(z)
    out = [z[j] for j in range(len(z)) if j != k - 1]
    out[0] = out[0] * eps
    return out


def chart_lift(y, k: int, eps: int = 1, one=1) -> list:
    """psi_k^{-1}(y) with x_k = one: insert ``one`` at position k and multiply the first chart coordinate by
    eps (eps = +-1, so this inverts :func:`chart_numerators`)."""
    y = list(y)
    y[0] = y[0] * eps
    return y[:k - 1] + [one] + y[k - 1:]


def chart(x, k: int, oriented=True) -> Vector:
    """psi_k(x) in R^n for a point x of U_k = {x_k != 0} of P^n (oriented=True: eps_k of the oriented atlas;
    False: the natural chart; or an explicit sign).  A :class:`PointError` off U_k."""
    x = as_vector(x)
    n = len(x) - 1
    if not 1 <= k <= n + 1:
        raise ShapeError(f"P^{n} has charts 1..{n + 1}, got {k}")
    if x[k - 1] == 0:
        raise PointError(f"the point is not in chart {k} (x_{k} = 0)")
    return Vector([a / x[k - 1] for a in chart_numerators(x, k, _eps(k, n, oriented))])


def chart_inverse(y, k: int, oriented=True) -> Vector:
    """psi_k^{-1}(y): the representative with x_k = 1."""
    y = as_vector(y)
    n = len(y)
    if not 1 <= k <= n + 1:
        raise ShapeError(f"P^{n} has charts 1..{n + 1}, got {k}")
    return Vector(chart_lift(list(y), k, _eps(k, n, oriented), fmpq(1)))


def chart_map_jacobian_det(H, y, k: int, l: int, oriented=True) -> fmpq:
    """det of the derivative of psi_l o h o psi_k^{-1} at y (chart-k coordinates), computed from the map itself:
    z(y) = H psi_k^{-1}(y) is affine in y with dz/dy_j = H (psi_k^{-1}(e_j) - psi_k^{-1}(0)); the components are
    num_i(z) / z_l with num linear, so by the quotient rule J_ij = (num_i(dz_j) z_l - num_i(z) (dz_j)_l) / z_l^2,
    exactly.  A :class:`PointError` where h(x) is not in chart l (z_l = 0)."""
    H = as_matrix(H)
    y = as_vector(y)
    n = len(y)
    if H.nrows != n + 1 or H.ncols != n + 1:
        raise ShapeError(f"H is {n + 1}x{n + 1} for charts of P^{n}")
    ek, el = _eps(k, n, oriented), _eps(l, n, oriented)
    lift = lambda v: Vector(chart_lift(list(v), k, ek, fmpq(1)))  # noqa: E731
    z = H @ lift(y)
    zl = z[l - 1]
    if zl == 0:
        raise PointError(f"h(x) is not in chart {l} ((H x)_{l} = 0)")
    base = lift(Vector([0] * n))
    dz = [H @ (lift(Vector([int(i == j) for i in range(n)])) - base) for j in range(n)]
    num = chart_numerators(z, l, el)
    J = Matrix([[(chart_numerators(dz[j], l, el)[i] * zl - num[i] * dz[j][l - 1]) / (zl * zl) for j in range(n)]
                for i in range(n)])
    return J.det()


def transition_jacobian_det(y, k: int, l: int, oriented=True) -> fmpq:
    """det of the derivative of the transition map psi_l o psi_k^{-1} at y (H = I)."""
    n = len(as_vector(y))
    return chart_map_jacobian_det(Matrix([[int(i == j) for j in range(n + 1)] for i in range(n + 1)]), y, k, l,
                                  oriented)


def chart_jacobian_formula(H, x, k: int, l: int, oriented=True) -> fmpq:
    """The derived formula eps_k eps_l (-1)^(k+l) det(H) / w^(n+1), w = (H x)_l / x_k (x any representative of a
    point of U_k with h(x) in U_l)."""
    H = as_matrix(H)
    x = as_vector(x)
    n = len(x) - 1
    if x[k - 1] == 0:
        raise PointError(f"the point is not in chart {k}")
    w = (H @ x)[l - 1] / x[k - 1]
    if w == 0:
        raise PointError(f"h(x) is not in chart {l}")
    s = _eps(k, n, oriented) * _eps(l, n, oriented) * (1 if (k + l) % 2 == 0 else -1)
    return H.det() * s / w ** (n + 1)


def chart_jacobian_sign(H, x, oriented=True) -> int:
    """The sign of det J of h at x in the oriented atlas, using chart k = the first index with x_k != 0 and
    l = the first with (H x)_l != 0 (for P^3 the answer does not depend on the choice: it is sign det H)."""
    H = as_matrix(H)
    x = as_vector(x)
    k = next(i + 1 for i in range(len(x)) if x[i] != 0)
    z = H @ x
    l = next(i + 1 for i in range(len(z)) if z[i] != 0)
    return sign(chart_map_jacobian_det(H, chart(x, k, oriented), k, l, oriented))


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
