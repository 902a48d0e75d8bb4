"""Seed 002 §5:2.10, exactly: the line fitted to several image points and its reduction to two weighted points.

For points ``u_i`` scaled to ``u^3 = 1`` and a line with ``lambda_1^2 + lambda_2^2 = 1``, the squared distances sum to
``lambda^T E lambda`` with ``E = sum_i u_i u_i^T``.  The best line minimises it under the constraint: with
``J = diag(1, 1, 0)``, ``(E - xi J) lambda = 0`` and the minimum is the least root ``xi_0`` of the quadratic
``det(E - xi J) = 0``; ``E - xi_0 J`` is positive semi-definite of rank 2, so ``E = xi_0 J + r v_1 v_1^T + s v_2 v_2^T``
and, for normalised lambda, ``sum_i (u_i^T lambda)^2 = xi_0 + (sqrt(r) v_1^T lambda)^2 + (sqrt(s) v_2^T lambda)^2``
(5.13): two weighted points replace the several.

The root ``xi_0 = (-c_1 - sqrt(Delta)) / (2 c_2)`` is a quadratic irrational in general, so the computation runs in
the field Q(sqrt(Delta)) (:class:`QuadraticNumber`: exact sums, products, quotients and signs).  The orthogonal
eigenvectors of the report are of higher degree; any factorisation ``E - xi_0 J = d_1 l_1 l_1^T + d_2 l_2 l_2^T``
with ``d_1, d_2 > 0`` gives the same two-point reduction, and the symmetric (LDL^T) one stays in Q(sqrt(Delta)).
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq

from ..errors import InputError, PointError
from ..numbers import Matrix, Vector, as_vector

__all__ = ["rational_sqrt", "QuadraticNumber", "scatter_matrix", "fit_polynomial", "LineFit", "least_squares_line",
           "sum_of_squares", "is_positive_definite"]


def rational_sqrt(x: fmpq):
    """The rational square root of x >= 0, or None when x is not the square of a rational."""
    from math import isqrt

    p, q = int(x.p), int(x.q)
    rp, rq = isqrt(p), isqrt(q)
    return fmpq(rp, rq) if rp * rp == p and rq * rq == q else None


class QuadraticNumber:
    """``a + b sqrt(d)`` with a, b rational and d >= 0 rational (one d per computation).  Exact arithmetic with
    numbers of the same d (and rationals), and the exact sign.  When d is the square of a rational the number is
    stored as the rational a + b sqrt(d) (Q(sqrt(d)) = Q; the conjugate a - b sqrt(d) would not be its conjugate)."""

    __slots__ = ("a", "b", "d")

    def __init__(self, a, b=0, d=0):
        self.a, self.b, self.d = fmpq(a), fmpq(b), fmpq(d)
        if self.d < 0:
            raise ValueError("QuadraticNumber needs d >= 0 (real numbers)")
        r = rational_sqrt(self.d)
        if r is not None and self.b != 0:  # Q(sqrt(d)) = Q: fold b sqrt(d) into a (conjugates would be wrong)
            self.a, self.b = self.a + self.b * r, fmpq(0)

    def _lift(self, other) -> "QuadraticNumber":
        if isinstance(other, QuadraticNumber):
            if other.d != self.d and other.b != 0 and self.b != 0:
                raise ValueError(f"numbers of Q(sqrt({self.d})) and Q(sqrt({other.d})) do not mix")
            return other
        return QuadraticNumber(other, 0, self.d)

    def _d(self, other: "QuadraticNumber") -> fmpq:
        return self.d if self.b != 0 or other.b == 0 else other.d

    def __add__(self, other):
        o = self._lift(other)
        return QuadraticNumber(self.a + o.a, self.b + o.b, self._d(o))

    __radd__ = __add__

    def __neg__(self):
        return QuadraticNumber(-self.a, -self.b, self.d)

    def __sub__(self, other):
        return self + (-self._lift(other))

    def __rsub__(self, other):
        return self._lift(other) - self

    def __mul__(self, other):
        o = self._lift(other)
        d = self._d(o)
        return QuadraticNumber(self.a * o.a + self.b * o.b * d, self.a * o.b + self.b * o.a, d)

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = self._lift(other)
        d = self._d(o)
        n = o.a * o.a - o.b * o.b * d
        if n == 0:
            raise ZeroDivisionError("division by zero in Q(sqrt(d))")
        return self * QuadraticNumber(o.a / n, -o.b / n, d)

    def __rtruediv__(self, other):
        return self._lift(other) / self

    def sign(self) -> int:
        """The exact sign of a + b sqrt(d)."""
        sa, sb = (self.a > 0) - (self.a < 0), (self.b > 0) - (self.b < 0)
        if sb == 0 or self.d == 0:
            return sa
        if sa == 0 or sa == sb:
            return sb
        big = self.a * self.a - self.b * self.b * self.d  # compare |a| with |b| sqrt(d)
        return sa if big > 0 else (sb if big < 0 else 0)

    def is_zero(self) -> bool:
        return self.sign() == 0

    def __eq__(self, other):
        return (self - other).is_zero()

    def __hash__(self):
        return hash((self.a, self.b, self.d))

    def __float__(self):
        return float(self.a) + float(self.b) * float(self.d) ** 0.5

    def __repr__(self):
        return f"{self.a} + {self.b} sqrt({self.d})" if self.b != 0 else str(self.a)

    def to_strings(self):
        return {"a": str(self.a), "b": str(self.b), "d": str(self.d)}


def _homogeneous(points) -> list:
    out = []
    for k, p in enumerate(points):
        v = as_vector(p)
        if len(v) == 2:
            v = Vector(list(v) + [1])
        if len(v) != 3:
            raise InputError(f"point {k}: an image point has 2 coordinates or 3 homogeneous ones, got {len(v)}")
        if v[2] == 0:
            raise PointError(f"point {k} is at infinity: §5:2.10 scales each point to u^3 = 1")
        out.append(v / v[2])
    return out


def scatter_matrix(points) -> Matrix:
    """``E = sum_i u_i u_i^T`` for the points scaled to ``u^3 = 1`` (§5:2.10)."""
    pts = _homogeneous(points)
    if not pts:
        raise InputError("a line is fitted to at least one point")
    return Matrix([[sum((u[i] * u[j] for u in pts), fmpq(0)) for j in range(3)] for i in range(3)])


def fit_polynomial(E: Matrix) -> tuple:
    """``(c_2, c_1, c_0)`` with ``det(E - xi J) = c_2 xi^2 + c_1 xi + c_0``, J = diag(1, 1, 0)."""
    c2 = E[2, 2]
    c1 = -(E[0, 0] * E[2, 2] - E[0, 2] * E[2, 0] + E[1, 1] * E[2, 2] - E[1, 2] * E[2, 1])
    return c2, c1, E.det()


def is_positive_definite(M: Matrix) -> bool:
    """Sylvester's criterion (exact): every leading principal minor is positive."""
    n = M.nrows
    return all(Matrix([[M[i, j] for j in range(k)] for i in range(k)]).det() > 0 for k in range(1, n + 1))


def sum_of_squares(points, line) -> fmpq:
    """``sum_i (u_i^T lambda)^2 / (lambda_1^2 + lambda_2^2)``: the sum of squared distances of the points (u^3 = 1)
    from the line, for any scale of lambda."""
    l = as_vector(line)
    n = l[0] * l[0] + l[1] * l[1]
    if n == 0:
        raise InputError("the line at infinity has no distances")
    return sum((u.dot(l) ** 2 for u in _homogeneous(points)), fmpq(0)) / n


@dataclass
class LineFit:
    """The exact least-squares line of §5:2.10.  ``xi0`` (a :class:`QuadraticNumber` of Q(sqrt(discriminant))),
    ``R = E - xi0 J`` (3x3 nested lists of QuadraticNumber), ``line`` (its null vector, the best line, unnormalised),
    ``invariants`` (trace, sum of principal 2x2 minors, det of R: (> 0, > 0, 0) certify that R is positive
    semi-definite of rank 2), and the two weighted points ``[(d_1, l_1), (d_2, l_2)]`` with
    ``R = d_1 l_1 l_1^T + d_2 l_2 l_2^T``."""

    E: Matrix
    coefficients: tuple
    discriminant: fmpq
    xi0: QuadraticNumber
    R: list
    line: list
    invariants: tuple
    weighted_points: list


def _q(x, d) -> QuadraticNumber:
    return x if isinstance(x, QuadraticNumber) else QuadraticNumber(x, 0, d)


def least_squares_line(points) -> LineFit:
    """§5:2.10 exactly: E, the least root xi_0 of det(E - xi J), R = E - xi_0 J, its invariants, the best line and
    the symmetric factorisation of R into two weighted points.  The best line must be unique: the discriminant of
    the quadratic must be positive (a double root means an isotropic point set: every line through the centroid
    fits equally well) - else InputError."""
    E = scatter_matrix(points)
    c2, c1, c0 = fit_polynomial(E)
    disc = c1 * c1 - 4 * c2 * c0
    if disc <= 0:
        raise InputError(f"det(E - xi J) has a double root (discriminant {disc}): the points do not determine a "
                         "unique best line")
    xi0 = (QuadraticNumber(-c1, 0, disc) - QuadraticNumber(0, 1, disc)) / (2 * c2)
    J = (1, 1, 0)
    R = [[_q(E[i, j], disc) - (xi0 if i == j and J[i] else 0) for j in range(3)] for i in range(3)]
    tr = R[0][0] + R[1][1] + R[2][2]
    e2 = sum((R[i][i] * R[j][j] - R[i][j] * R[j][i] for i, j in ((0, 1), (0, 2), (1, 2))), _q(0, disc))
    det = (R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) - R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0])
           + R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]))
    line = None
    for a, b in ((0, 1), (0, 2), (1, 2)):
        ra, rb = R[a], R[b]
        c = [ra[1] * rb[2] - ra[2] * rb[1], ra[2] * rb[0] - ra[0] * rb[2], ra[0] * rb[1] - ra[1] * rb[0]]
        if any(not x.is_zero() for x in c):
            line = c
            break
    weighted, M = [], [row[:] for row in R]
    for _ in range(2):
        piv = next((i for i in range(3) if not M[i][i].is_zero()), None)
        if piv is None:
            break
        dk = M[piv][piv]
        lk = [M[i][piv] / dk for i in range(3)]
        weighted.append((dk, lk))
        M = [[M[i][j] - dk * lk[i] * lk[j] for j in range(3)] for i in range(3)]
    return LineFit(E, (c2, c1, c0), disc, xi0, R, line, (tr, e2, det), weighted)
