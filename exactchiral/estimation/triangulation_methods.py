"""The other triangulation methods of seed 002 §2:4.4, exactly: Linear-LS, Linear-Eigen, Iterative-LS and
Mid-point (Iterative-Eigen is float only: :mod:`.triangulation_methods_float`; Poly is
:mod:`.triangulation`; Poly-Abs is :mod:`.triangulation_abs`).

**(2.27)** (its display is lost in the text extraction; the surrounding text fixes it): with ``u = w (u, v, 1)^T =
P x`` and ``p_i^T`` the rows of P, eliminating ``w = p_3^T x`` gives ``u p_3^T x - p_1^T x = 0`` and ``v p_3^T x -
p_2^T x = 0``; two views give the 4 x 4 system ``A x = 0`` (:func:`linear_equations`).  Under ``P -> P H^{-1}`` the
matrix becomes ``A H^{-1}`` (§2:4.4, "Discussion").

* **Linear-LS** (:func:`linear_ls`): ``x = (x, y, z, 1)^T``, the least-squares solution of the 4 x 3 inhomogeneous
  system ``A_3 y = -a_4`` (A = [A_3 | a_4]), by the normal equations ``A_3^T A_3 y = -A_3^T a_4``: rational.
* **Linear-EIGEN** (:func:`linear_eigen`): x minimising ``||A x||`` with ``||x|| = 1``, "the unit eigenvector
  corresponding to the smallest eigenvalue" of ``N = A^T A`` (the text says "smallest eigenvector").  Exactly: the
  smallest eigenvalue lambda is the least real root of the characteristic polynomial of N (an algebraic number,
  isolated exactly), and an eigenvector is a nonzero column of ``adj(N - lambda I)``, a vector of polynomials in
  lambda reduced modulo its minimal polynomial -- an exact element of Q(lambda)^4 (:class:`LeastEigenvector`).
  The unit normalisation is irrelevant projectively.  On noise-free data lambda = 0 and x is the rational null
  vector.
* **Iterative-LS** (:func:`iterative_ls`): the rows of view k divided by ``w_k = p_3^(k)T x_{i-1}`` (``w_0 =
  w'_0 = 1``, so ``x_0`` is Linear-LS), each step a weighted Linear-LS; rational at every step, so the iterates are
  exact.  The text prints the second weight as ``w' = p_3^T x``; it must be ``p'_3^T x`` (its next paragraph says
  so): an extraction-level slip, the evident form is used.  The report stops "when the change in the weights is
  small" (and falls back to Poly after 10 iterations); the exact version runs a given number of iterations
  (bit sizes grow geometrically), the float one (:mod:`.triangulation_methods_float`) has the stopping rule.
* **Mid-point** (:func:`mid_point`): ``P = [M | -M c]``, the ray ``c + alpha M^{-1} u``; the least-squares
  solution of ``alpha M^{-1} u - alpha' M'^{-1} u' = c' - c`` (3 equations, 2 unknowns) gives the closest points
  of the two rays, and the method returns their mid-point (the report does not print that last formula).
  c is the normalised centre ``-M^{-1} (P's last column)``; finite cameras only.

**Invariance** (§2:4.1): ``tau(u, u', P, P') = H^{-1} tau(u, u', P H^{-1}, P' H^{-1})`` as points of P^3; P H^{-1}
is the matrix product (no rescaling).  :func:`linear_eigen_corresponds` decides it exactly for Linear-Eigen: when
lambda != 0, ``x_H ~ H x`` forces ``lambda x = lambda_H H^T H x`` (``N_H = H^{-T} N H^{-1}``), so x must be an
eigenvector of ``H^T H`` -- a test of 2x2 minors in Q(lambda); conversely, if it is one with eigenvalue mu, H x
is the eigenvector of N_H for lambda / mu, and the method corresponds iff that is N_H's least eigenvalue.

Shapes: cameras 3 x 4 (:class:`~exactchiral.geometry.Camera` or nested lists), image points (x, y) or
homogeneous (x, y, w != 0), space points homogeneous 4-vectors.  No floats anywhere.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_poly

from ..errors import InputError
from ..geometry import as_camera
from ..numbers import Matrix, Vector, identity, to_rational
from .real_roots import RealRoot, enclose, real_roots
from .triangulation import TriangulationError, image_point

__all__ = ["linear_equations", "linear_ls", "LeastEigenvector", "least_eigenvector", "linear_eigen",
           "linear_eigen_corresponds", "iterative_ls", "IterativeLS", "view_weights", "ray", "mid_point",
           "closest_points", "corresponds", "reprojection_residuals"]


# =================================================================================================================
# (2.27): the linear equations
# =================================================================================================================

def linear_equations(P1, P2, u1, u2, weights=(1, 1)) -> Matrix:
    """The 4 x 4 matrix A of (2.27): rows ``(u p_3 - p_1) / w``, ``(v p_3 - p_2) / w`` for view 1 (P1, u1, weight
    w = weights[0]), then the same for view 2; unit weights give the report's A."""
    rows = []
    for P, u, w in ((P1, u1, weights[0]), (P2, u2, weights[1])):
        P, u, w = as_camera(P), image_point(u), to_rational(w)
        if w == 0:
            raise TriangulationError("a weight 1/w of (2.27) needs w != 0 (the point is on a principal plane)")
        p1, p2, p3 = P.row(0), P.row(1), P.row(2)
        rows.append((p3 * u[0] - p1) / w)
        rows.append((p3 * u[1] - p2) / w)
    return Matrix.from_rows(rows)


def linear_ls(P1, P2, u1, u2, weights=(1, 1)) -> Vector:
    """Linear-LS: ``x = (x, y, z, 1)`` minimising ``||A x||`` (module docstring); a TriangulationError when the
    4 x 3 part has rank < 3 (the least-squares solution is not unique)."""
    A = linear_equations(P1, P2, u1, u2, weights)
    A3 = A[:, 0:3]
    a4 = A.col(3)
    N = A3.T @ A3
    if N.det() == 0:
        raise TriangulationError("Linear-LS: the 4 x 3 system A_3 y = -a_4 has rank < 3 (no unique solution)")
    y = N.solve(-(A3.T @ a4))
    return Vector(list(y) + [1])


# =================================================================================================================
# Linear-Eigen, exactly: the least eigenvector of N = A^T A over Q(lambda)
# =================================================================================================================

def _charpoly(N: Matrix) -> fmpq_poly:
    return fmpq_poly(list(N.flint.charpoly().coeffs()))


def _poly_matrix_minus(N: Matrix) -> list:
    """N - t I as a 4 x 4 list of fmpq_poly."""
    n = N.nrows
    return [[fmpq_poly([N[i, j], -1]) if i == j else fmpq_poly([N[i, j]]) for j in range(n)] for i in range(n)]


def _det_poly(M: list) -> fmpq_poly:
    n = len(M)
    if n == 1:
        return M[0][0]
    out = fmpq_poly([0])
    for j in range(n):
        if M[0][j].is_zero():
            continue
        minor = [row[:j] + row[j + 1:] for row in M[1:]]
        term = M[0][j] * _det_poly(minor)
        out = out + term if j % 2 == 0 else out - term
    return out


def _adjugate_column(M: list, j: int) -> list:
    """Column j of adj(M): entry i is the cofactor C_{j i} = (-1)^(i+j) det(M without row j and column i)."""
    n = len(M)
    col = []
    for i in range(n):
        minor = [[M[r][c] for c in range(n) if c != i] for r in range(n) if r != j]
        d = _det_poly(minor)
        col.append(d if (i + j) % 2 == 0 else -d)
    return col


@dataclass
class LeastEigenvector:
    """The least eigenvalue ``lam`` of a symmetric positive semidefinite N (a :class:`RealRoot`, simple) and its
    eigenvector ``coords``: four polynomials in lambda reduced modulo ``minpoly`` (constants when lambda is
    rational).  ``rational_vector`` is the exact eigenvector when lambda is rational (else None)."""

    N: Matrix
    charpoly: fmpq_poly
    lam: RealRoot
    coords: list
    minpoly: fmpq_poly

    @property
    def is_rational(self) -> bool:
        return self.lam.is_rational

    @property
    def rational_vector(self):
        if not self.is_rational:
            return None
        return Vector([c(self.lam.value) for c in self.coords])

    def reduce(self, p: fmpq_poly) -> fmpq_poly:
        """p(lambda) as the canonical remainder modulo the minimal polynomial."""
        return p % self.minpoly

    def is_zero_at(self, p: fmpq_poly) -> bool:
        """p(lambda) == 0 exactly."""
        return self.reduce(p).is_zero()

    def apply(self, M: Matrix) -> list:
        """M x(lambda) as polynomials in lambda (reduced)."""
        return [self.reduce(sum((self.coords[j] * M[i, j] for j in range(M.ncols)), fmpq_poly([0])))
                for i in range(M.nrows)]

    def enclosure(self, bits: int = 64) -> list:
        """Rational intervals (lo, hi) for x(lambda), coordinate by coordinate."""
        one = fmpq_poly([1])
        return [enclose(c, one, self.lam, bits) for c in self.coords]

    def approximate(self) -> list:
        """Floats of x(lambda), normalised to unit length, the first nonzero coordinate's sign positive (for
        comparison with float code only)."""
        vals = [float((lo + hi) / 2) for lo, hi in self.enclosure(80)]
        n = sum(v * v for v in vals) ** 0.5
        k = next(i for i, v in enumerate(vals) if v != 0)
        s = 1.0 if vals[k] > 0 else -1.0
        return [s * v / n for v in vals]


def least_eigenvector(N: Matrix) -> LeastEigenvector:
    """The least eigenvalue of the symmetric PSD matrix N (exactly isolated) and its eigenvector over Q(lambda);
    a TriangulationError when the least eigenvalue is repeated (the minimiser of ||A x|| is then not unique)."""
    if N != N.T:
        raise InputError("least_eigenvector: N must be symmetric")
    cp = _charpoly(N)
    roots = real_roots(cp)
    lam, mult = roots[0]
    if mult > 1:
        raise TriangulationError("Linear-Eigen: the least eigenvalue of A^T A is repeated; ||A x|| = min on a "
                                 "subspace of dimension > 1")
    minpoly = fmpq_poly(lam.poly)
    if lam.is_rational:
        ns = (N - identity(N.nrows) * lam.value).nullspace()
        if len(ns) != 1:
            raise TriangulationError("Linear-Eigen: the least eigenspace has dimension > 1")
        return LeastEigenvector(N, cp, lam, [fmpq_poly([x]) for x in ns[0]], minpoly)
    M = _poly_matrix_minus(N)
    for j in range(N.nrows):
        col = [c % minpoly for c in _adjugate_column(M, j)]
        if any(not c.is_zero() for c in col):
            return LeastEigenvector(N, cp, lam, col, minpoly)
    raise ArithmeticError("adj(N - lambda I) vanished at a simple eigenvalue")  # impossible


def linear_eigen(P1, P2, u1, u2, weights=(1, 1)) -> LeastEigenvector:
    """Linear-Eigen: the least eigenvector of ``A^T A`` (module docstring), exactly."""
    A = linear_equations(P1, P2, u1, u2, weights)
    return least_eigenvector(A.T @ A)


def _minors_vanish(ev: LeastEigenvector, a: list, b: list) -> bool:
    return all(ev.is_zero_at(a[i] * b[j] - a[j] * b[i]) for i in range(4) for j in range(i + 1, 4))


def linear_eigen_corresponds(P1, P2, u1, u2, H) -> dict:
    """Exactly: does Linear-Eigen in the frame (P1 H^{-1}, P2 H^{-1}) return H x, x its answer in the original
    frame?  ``{"corresponds": bool, "reason": str, "lambda_zero": bool}`` (module docstring)."""
    H = Matrix(H) if not isinstance(H, Matrix) else H
    P1, P2 = as_camera(P1), as_camera(P2)
    ev = linear_eigen(P1, P2, u1, u2)
    evH = linear_eigen(P1.transformed(H), P2.transformed(H), u1, u2)
    if ev.is_rational and ev.lam.value == 0:
        # A x = 0 and (A H^{-1})(H x) = 0: both kernels are lines, so they correspond
        ok = evH.is_rational and evH.lam.value == 0
        return {"corresponds": ok, "reason": "noise-free: both are the null vector", "lambda_zero": True}
    HtH = H.T @ H
    x = ev.coords
    y = ev.apply(HtH)
    if not _minors_vanish(ev, x, y):
        return {"corresponds": False, "lambda_zero": False,
                "reason": "x is not an eigenvector of H^T H (a 2x2 minor of [x, H^T H x] is nonzero in Q(lambda)), "
                          "so H x is not an eigenvector of H^{-T} A^T A H^{-1}"}
    # H^T H x = mu x: mu = (H^T H x)_k / x_k for a coordinate with x_k != 0; H x has eigenvalue lambda / mu
    k = next(i for i in range(4) if not ev.is_zero_at(x[i]))
    # lambda / mu = lambda x_k / (H^T H x)_k: a rational function of lambda; is it N_H's least eigenvalue?
    num = ev.reduce(fmpq_poly([0, 1]) * x[k])
    den = y[k]
    cpH = evH.charpoly
    # cpH(num/den) == 0 <=> sum c_i num^i den^(n-i) == 0 in Q(lambda)
    n = cpH.degree()
    acc = fmpq_poly([0])
    for i, c in enumerate(cpH.coeffs()):
        acc = acc + num ** i * den ** (n - i) * c
    if not ev.is_zero_at(acc):
        raise ArithmeticError("H x is an eigenvector of N_H but lambda/mu is not a root of its characteristic "
                              "polynomial")
    roots = real_roots(cpH)
    bits = 64
    while True:
        lo, hi = enclose(num, den, ev.lam, bits)
        hits = [i for i, (r, _) in enumerate(roots) if r.lo <= hi and lo <= r.hi]
        if len(hits) == 1:
            least = hits[0] == 0
            return {"corresponds": least, "lambda_zero": False,
                    "reason": "H x is the eigenvector of N_H for lambda/mu, " +
                              ("its least eigenvalue" if least else "not its least eigenvalue")}
        for i in hits:
            roots[i][0].refine(bits)
        bits *= 2


# =================================================================================================================
# Iterative-LS
# =================================================================================================================

def view_weights(P1, P2, x: Vector) -> tuple:
    """(w, w') = (p_3^T x, p'_3^T x): the weights of the next iteration (the equations are divided by them)."""
    return as_camera(P1).row(2).dot(x), as_camera(P2).row(2).dot(x)


@dataclass
class IterativeLS:
    """The iterates x_0 (Linear-LS), x_1, ... of Iterative-LS and the weights (w_i, w'_i) used for each
    (``weights[0] == (1, 1)``)."""

    iterates: list
    weights: list

    @property
    def point(self) -> Vector:
        return self.iterates[-1]


def iterative_ls(P1, P2, u1, u2, iterations: int = 3) -> IterativeLS:
    """Iterative-LS with ``iterations`` re-weightings after x_0 (module docstring), exactly."""
    xs, ws = [linear_ls(P1, P2, u1, u2)], [(fmpq(1), fmpq(1))]
    for _ in range(iterations):
        w = view_weights(P1, P2, xs[-1])
        xs.append(linear_ls(P1, P2, u1, u2, w))
        ws.append(w)
    return IterativeLS(xs, ws)


# =================================================================================================================
# Mid-point
# =================================================================================================================

def ray(P, u) -> tuple:
    """(c, d): the normalised centre c = -M^{-1} p_4 of P = [M | -M c] and the direction d = M^{-1} u of the ray
    c + alpha d mapping to u (§2:4.4, Mid-point)."""
    P = as_camera(P)
    P.require_finite("the Mid-point method writes P = [M | -M c] (§2:4.4)")
    Minv = P.G.inverse()
    return P.center_affine, Minv @ image_point(u)


def closest_points(P1, P2, u1, u2) -> tuple:
    """(alpha, alpha', q, q'): the least-squares solution of ``alpha d - alpha' d' = c' - c`` and the closest points
    q = c + alpha d, q' = c' + alpha' d' of the two rays (a TriangulationError for parallel rays)."""
    (c1, d1), (c2, d2) = ray(P1, u1), ray(P2, u2)
    b = c2 - c1
    a11, a12, a22 = d1.dot(d1), -d1.dot(d2), d2.dot(d2)
    det = a11 * a22 - a12 * a12
    if det == 0:
        raise TriangulationError("Mid-point: the two rays are parallel (the common perpendicular is not unique)")
    r1, r2 = d1.dot(b), -d2.dot(b)
    alpha = (r1 * a22 - a12 * r2) / det
    alpha2 = (a11 * r2 - a12 * r1) / det
    return alpha, alpha2, c1 + d1 * alpha, c2 + d2 * alpha2


def mid_point(P1, P2, u1, u2) -> Vector:
    """Mid-point: the mid-point of the common perpendicular of the two rays, as (x, y, z, 1)."""
    _, _, q1, q2 = closest_points(P1, P2, u1, u2)
    m = (q1 + q2) / 2
    return Vector(list(m) + [1])


# =================================================================================================================
# helpers shared by the claims and tests
# =================================================================================================================

def corresponds(x: Vector, xH: Vector, H) -> bool:
    """``x_H ~ H x`` in P^3 (the invariance equation of §2:4.1 for one method's two answers)."""
    H = Matrix(H) if not isinstance(H, Matrix) else H
    Hx = H @ x
    return Matrix.from_rows([Hx, xH]).rank() == 1 and not xH.is_zero()


def reprojection_residuals(P1, P2, u1, u2, x: Vector) -> list:
    """Squared image distances (d(u1, P1 x)^2, d(u2, P2 x)^2) exactly (x not on a principal plane)."""
    out = []
    for P, u in ((P1, u1), (P2, u2)):
        p = as_camera(P).matrix @ x
        if p[2] == 0:
            raise TriangulationError("the point projects to the line at infinity")
        u = image_point(u)
        out.append((p[0] / p[2] - u[0]) ** 2 + (p[1] / p[2] - u[1]) ** 2)
    return out

