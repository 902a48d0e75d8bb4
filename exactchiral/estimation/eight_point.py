"""The algebra of the 8-point algorithm over Q (seed 002 §2:3); the float algorithm is
:mod:`exactchiral.floating.eight_point` (same names, numpy in and out).

Conventions: (2.14) ``u'^T F u = 0`` with u in image 1, u' in image 2 (the Hartley-Mundy convention of
:mod:`exactchiral.tensors`).  A design row is built for one of two orders of the 9 entries of F:

* ``"row-major"`` f = (f11, f12, f13, f21, ..., f33), row ``kron(u', u)``: the order of
  :func:`exactchiral.tensors.estimation.design_fundamental`, and of the §2:3.2 scaling example;
* ``"column-major"`` f = (f11, f21, f31, f12, ..., f33), row ``kron(u, u')`` = (uu', uv', u, vu', vv', v, u', v',
  1) for w = w' = 1: the printed row (2.16), which matches (2.15).

What is here: the design row and matrix (2.15)-(2.17); the transformation of the equations ``A^ = A S`` under
``u^ = T u``, ``u^' = T' u'`` (§2:3.2, :func:`transformation_matrix`), ``F^ = T'^{-T} F T^{-1}`` and the
denormalisation ``F = T'^T F^ T``; the Choleski form of the non-isotropic normalisation (§2:3.4) over Q
(:func:`choleski_form`: ``sum u u^T = N U D U^T`` with U unit upper triangular and D diagonal, so that
``K = U D^{1/2}``); the closest singular matrix of an exactly known SVD (§2:3.1, Tsai-Huang); the squared
point-to-epipolar-line distance and the squared Beardsley-Zisserman weight (§2:3.6), which are rational; and the
interlacing bound on the condition number kappa = d_1 / d_8 of ``A^T A`` (§2:3.3), certified by exact root counts
of the characteristic polynomial.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_mat

from ..errors import InputError, ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector, vstack
from ..tensors.estimation import design_fundamental, kron
from .real_roots import roots_above

__all__ = ["ROW_MAJOR", "COLUMN_MAJOR", "design_row", "design_matrix", "vec", "unvec", "transformation_matrix",
           "transformed_fundamental", "denormalise", "moment_matrix", "choleski_form", "nonisotropic_affine",
           "epipolar_residual", "epipolar_distance_squared", "symmetric_weight_squared", "closest_singular_svd",
           "frobenius_squared", "ConditionBound", "condition_bound", "finite"]

ROW_MAJOR, COLUMN_MAJOR = "row-major", "column-major"
_ORDERS = (ROW_MAJOR, COLUMN_MAJOR)


def _order(order: str) -> str:
    if order not in _ORDERS:
        raise ValueError(f"order is {ROW_MAJOR!r} or {COLUMN_MAJOR!r}, not {order!r}")
    return order


def design_row(u, u2, order: str = COLUMN_MAJOR) -> Vector:
    """The row of the equation matrix for the match u <-> u' (homogeneous 3-vectors): ``kron(u, u')``
    (column-major, (2.16)) or ``kron(u', u)`` (row-major); its dot product with vec(F) is ``u'^T F u``."""
    u, u2 = as_vector(u), as_vector(u2)
    if len(u) != 3 or len(u2) != 3:
        raise ShapeError("image points are homogeneous 3-vectors")
    a, b = (u, u2) if _order(order) == COLUMN_MAJOR else (u2, u)
    return Vector._raw(tuple(x * y for x in a for y in b))


def design_matrix(pairs, order: str = ROW_MAJOR) -> Matrix:
    """A (N x 9) of (2.17), one :func:`design_row` per match ``(u, u')``."""
    if _order(order) == ROW_MAJOR:
        return design_fundamental(list(pairs))
    rows = [design_row(u, u2, order).row() for u, u2 in pairs]
    if not rows:
        raise ShapeError("a design matrix needs at least one correspondence")
    return vstack(rows)


def vec(F, order: str = ROW_MAJOR) -> Vector:
    """The 9 entries of F in the given order."""
    F = as_matrix(F, (3, 3))
    M = F if _order(order) == ROW_MAJOR else F.T
    return Vector._raw(tuple(M.flint.entries()))


def unvec(f, order: str = ROW_MAJOR) -> Matrix:
    """The 3x3 matrix whose entries in the given order are ``f``."""
    f = as_vector(f)
    if len(f) != 9:
        raise ShapeError(f"vec(F) has 9 entries, got {len(f)}")
    M = Matrix._wrap(fmpq_mat(3, 3, list(f)))
    return M if _order(order) == ROW_MAJOR else M.T


def transformation_matrix(T, T2, order: str = ROW_MAJOR) -> Matrix:
    """S (9x9) with ``design_matrix(T u, T' u') = design_matrix(u, u') S`` (§2:3.2, "A^ = A S"):
    ``kron(T', T)^T`` row-major, ``kron(T, T')^T`` column-major.  For T = T' = diag(10, 10, 1) both orders give
    diag(10^2, 10^2, 10, 10^2, 10^2, 10, 10, 10, 1), as printed."""
    T, T2 = as_matrix(T, (3, 3)), as_matrix(T2, (3, 3))
    return (kron(T2, T) if _order(order) == ROW_MAJOR else kron(T, T2)).T


def transformed_fundamental(F, T, T2) -> Matrix:
    """F^ = T'^{-T} F T^{-1}, the fundamental matrix of the matches T u <-> T' u' (§2:3.2)."""
    return as_matrix(T2, (3, 3)).inverse().T @ as_matrix(F, (3, 3)) @ as_matrix(T, (3, 3)).inverse()


def denormalise(Fhat, T, T2) -> Matrix:
    """F = T'^T F^ T (§2:3.2 step 3, the **Denormalization** step)."""
    return as_matrix(T2, (3, 3)).T @ as_matrix(Fhat, (3, 3)) @ as_matrix(T, (3, 3))


def finite(u) -> Vector:
    """The representative (x, y, 1) of a finite image point (an :class:`InputError` at infinity)."""
    u = as_vector(u)
    if u[2] == 0:
        raise InputError(f"the image point {u.to_strings()} is at infinity (w = 0): it has no pixel coordinates")
    return u / u[2]


def moment_matrix(points) -> Matrix:
    """``sum_i u_i u_i^T`` over the points normalised to (u, v, 1) (§2:3.4)."""
    us = [finite(u) for u in points]
    if not us:
        raise ShapeError("no points")
    M = Matrix.from_columns(us)
    return M @ M.T


def choleski_form(points) -> tuple:
    """``(U, D)``, U unit upper triangular and D diagonal (rationals), with ``sum_i u_i u_i^T = N U D U^T``
    (§2:3.4): the Choleski factorisation ``N K K^T`` with K = U D^{1/2} upper triangular, without its square
    roots.  D > 0 iff the points are not collinear (the matrix is then positive definite); D[2, 2] = 1 always (the
    (3,3) entry of the sum is N), so K^{-1} = D^{-1/2} U^{-1} has last row (0, 0, 1): an affine map.
    Raises :class:`InputError` when a pivot vanishes (collinear points)."""
    us = [finite(u) for u in points]
    M = moment_matrix(us) / len(us)
    U = [[fmpq(int(i == j)) for j in range(3)] for i in range(3)]
    d = [fmpq(0)] * 3
    for j in (2, 1, 0):   # from the bottom up: M = U D U^T with U unit upper triangular
        d[j] = M[j, j] - sum((U[j][k] ** 2 * d[k] for k in range(j + 1, 3)), fmpq(0))
        if d[j] <= 0:
            raise InputError("sum u u^T is not positive definite: the points are collinear (§2:3.4 needs a cloud "
                             "of points, not a line)")
        for i in range(j):
            U[i][j] = (M[i, j] - sum((U[i][k] * U[j][k] * d[k] for k in range(j + 1, 3)), fmpq(0))) / d[j]
    D = Matrix([[d[i] if i == j else 0 for j in range(3)] for i in range(3)])
    return Matrix(U), D


def nonisotropic_affine(points) -> Matrix:
    """U^{-1} of :func:`choleski_form`: a rational affine map (unit upper triangular) taking the points to a cloud
    with centroid 0 and diagonal second moments ``N D``; the non-isotropic normalisation is ``D^{-1/2} U^{-1}``."""
    return choleski_form(points)[0].inverse()


def epipolar_residual(F, u, u2) -> fmpq:
    """epsilon = u'^T F u (2.14)."""
    return as_vector(u2).dot(as_matrix(F, (3, 3)) @ as_vector(u))


def epipolar_distance_squared(F, u, u2) -> fmpq:
    """``d(u', F u)^2 = (u'^T F u)^2 / (lambda^2 + mu^2)`` with ``F u = (lambda, mu, nu)`` and u' normalised to
    w' = 1 (§2:3.6): the squared distance of u' from its epipolar line.  An :class:`InputError` if F u is the line
    at infinity or zero."""
    l = as_matrix(F, (3, 3)) @ as_vector(u)
    n = l[0] * l[0] + l[1] * l[1]
    if n == 0:
        raise InputError("the epipolar line F u has lambda = mu = 0 (it is the line at infinity, or u is the epipole)")
    v = finite(u2)
    return v.dot(l) ** 2 / n


def symmetric_weight_squared(F, u, u2) -> fmpq:
    """Beardsley-Zisserman's weight squared (§2:3.6), points normalised to w = 1, ``F u = (l, m, n)``,
    ``F^T u' = (l', m', n')``: ``w^2 = (l^2 + m^2 + l'^2 + m'^2) / ((l^2 + m^2)(l'^2 + m'^2))``."""
    F = as_matrix(F, (3, 3))
    a, b = finite(u), finite(u2)
    l, l2 = F @ a, F.T @ b
    n1, n2 = l[0] ** 2 + l[1] ** 2, l2[0] ** 2 + l2[1] ** 2
    if n1 == 0 or n2 == 0:
        raise InputError("an epipolar line has lambda = mu = 0: the weight is undefined")
    return (n1 + n2) / (n1 * n2)


def closest_singular_svd(U, sigmas, V) -> Matrix:
    """``U diag(r, s, 0) V^T`` for an exact SVD ``F = U diag(r, s, t) V^T`` (U, V orthogonal, r >= s >= t >= 0):
    the singular matrix nearest to F in Frobenius norm (§2:3.1, Tsai and Huang), at distance t."""
    r, s, _ = (fmpq(x) for x in sigmas)
    return as_matrix(U, (3, 3)) @ Matrix([[r, 0, 0], [0, s, 0], [0, 0, 0]]) @ as_matrix(V, (3, 3)).T


def frobenius_squared(M) -> fmpq:
    """||M||_F^2."""
    return sum((x * x for x in as_matrix(M).flint.entries()), fmpq(0))


@dataclass(frozen=True)
class ConditionBound:
    """The interlacing argument of §2:3.3 on X = A^T A, certified exactly.

    ``max_diagonal``: the largest diagonal entry of X (a lower bound for lambda_1); ``trace_X2``: the trace of the
    trailing 2x2 block (an upper bound for lambda_8); ``above_max_diagonal``: the number of eigenvalues >= the
    largest diagonal entry (>= 1 certifies lambda_1 >= max_diagonal); ``above_trace``: the number of eigenvalues
    > trace_X2 (<= 7 certifies lambda_8 <= trace_X2), both counted with multiplicity on the characteristic
    polynomial ``charpoly`` (low degree first).  ``bound``: max_diagonal / trace_X2 <= kappa."""

    max_diagonal: fmpq
    trace_X2: fmpq
    above_max_diagonal: int
    above_trace: int
    charpoly: tuple

    @property
    def certified(self) -> bool:
        return self.above_max_diagonal >= 1 and self.above_trace <= 7 and self.trace_X2 > 0

    @property
    def bound(self) -> fmpq:
        return self.max_diagonal / self.trace_X2


def condition_bound(A) -> ConditionBound:
    """:class:`ConditionBound` for the equation matrix A (N x 9): ``kappa = lambda_1 / lambda_8 >=
    max_i X_ii / (X_88 + X_99)`` with X = A^T A (§2:3.3), both inequalities certified by exact root counts
    (X is symmetric, so its characteristic polynomial has only real roots and Descartes' rule is exact)."""
    A = as_matrix(A)
    if A.ncols != 9:
        raise ShapeError(f"the equation matrix has 9 columns, got {A.ncols}")
    X = A.T @ A
    cp = X.flint.charpoly()
    dmax = max(X[i, i] for i in range(9))
    t2 = X[7, 7] + X[8, 8]
    above_dmax = roots_above(cp, dmax) + _multiplicity(cp, dmax)
    return ConditionBound(dmax, t2, above_dmax, roots_above(cp, t2), tuple(cp.coeffs()))


def _multiplicity(p, x) -> int:
    """The multiplicity of x as a root of the polynomial p (0 if p(x) != 0)."""
    from flint import fmpq_poly

    q = fmpq_poly(list(p.coeffs()))
    lin = fmpq_poly([-fmpq(x), 1])
    k = 0
    while not q.is_zero() and q(fmpq(x)) == 0:
        q = divmod(q, lin)[0]
        k += 1
    return k
