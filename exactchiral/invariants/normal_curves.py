"""The conic through five points of P^2 and the twisted cubic through six points of P^3 (seed 002 §3:1.1).

Both are rational normal curves through n+3 points of P^n in general position (n = 2, 3).  In the frame of the
first n+2 points (:func:`.six_points.frame_matrix`) with the last point at y = (y_1, .., y_{n+1}) (all y_i
nonzero and distinct: general position), the curve is

    X(s : t) = ( y_i prod_{j != i} (y_j s + t) )_i ,

which passes through e_k at (s : t) = (-1 : y_k), through (1, .., 1) at (1 : 0) and through y at (0 : 1) (a
classical construction, e.g. Semple & Kneebone [60]); in the original coordinates the curve is B X(s : t).

The seed's parameters: the curve is reparametrised so that three chosen points get 0, 1, infinity; the other
parameters are then ``phi(theta) = [theta theta_1][theta_2 theta_3] / ([theta theta_3][theta_2 theta_1])``
(homogeneous brackets of parameters), the Möbius map with phi(theta_1) = 0, phi(theta_2) = 1,
phi(theta_3) = infinity (:meth:`RationalNormalCurve.parameters`).  By default the first three points get
0, 1, infinity and the parameters alpha, beta (, gamma) are those of the remaining points in order.

Checks used by the claims: :meth:`RationalNormalCurve.on_curve` (each point is the image of its parameter),
:meth:`RationalNormalCurve.coefficients` (rank n+1: the curve spans P^n, so it is a conic / twisted cubic),
:func:`quadrics_through` and :func:`quadric_vanishes_on_curve` (the curve lies on a quadric iff the degree-2n
polynomial Q(X(theta)) vanishes at 2n+1 parameter values).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations_with_replacement

from flint import fmpq

from ..numbers import Matrix, Vector, as_vector, projectively_equal
from .brackets import det2
from .degenerate import DegenerateConfiguration
from .six_points import frame_matrix

__all__ = ["RationalNormalCurve", "rational_normal_curve", "quadric_monomials", "quadrics_through",
           "quadric_value", "quadric_vanishes_on_curve", "moebius_to_01inf"]


def moebius_to_01inf(theta, t1, t2, t3):
    """phi(theta) for parameters given as (s, t) pairs: [theta t1][t2 t3] / ([theta t3][t2 t1]); None at
    theta = t3 (infinity)."""
    b = lambda p, q: det2(p[0], p[1], q[0], q[1])  # noqa: E731
    den = b(theta, t3) * b(t2, t1)
    if den == 0:
        return None
    return b(theta, t1) * b(t2, t3) / den


@dataclass
class RationalNormalCurve:
    """The rational normal curve through ``points`` (n+3 points of P^n): ``B`` the frame matrix, ``y`` the frame
    coordinates of the last point; ``thetas[k]`` the parameter (s, t) of point k."""

    points: list
    B: Matrix
    y: Vector

    @property
    def n(self) -> int:
        return len(self.y) - 1

    @property
    def thetas(self) -> list:
        one, zero = fmpq(1), fmpq(0)
        return [(-one, yk) for yk in self.y] + [(one, zero), (zero, one)]

    def frame_point(self, s, t) -> Vector:
        y = self.y
        out = []
        for i in range(len(y)):
            v = y[i]
            for j in range(len(y)):
                if j != i:
                    v = v * (y[j] * s + t)
            out.append(v)
        return Vector(out)

    def __call__(self, s, t=1) -> Vector:
        """The point B X(s : t) in the original coordinates."""
        return self.B @ self.frame_point(fmpq(s), fmpq(t))

    def on_curve(self) -> list:
        """For each point, whether it is (projectively) the image of its parameter."""
        return [projectively_equal(self(*th), p) for th, p in zip(self.thetas, self.points)]

    def coefficients(self) -> Matrix:
        """The (n+1) x (n+1) matrix C with B X(s : t) = C (s^n, s^{n-1} t, .., t^n)^T (interpolated exactly at
        n+1 parameter values)."""
        n = self.n
        ts = [fmpq(k) for k in range(n + 1)]
        V = Matrix([[x ** (n - e) for e in range(n + 1)] for x in ts])  # rows: (s^n .. s^0) at t = 1
        vals = Matrix.from_columns([self(x, 1) for x in ts])             # columns: curve points
        return vals @ V.T.inverse()

    def parameters(self, fixed=(0, 1, 2)) -> dict:
        """The parameters of the other points after the Möbius map sending the points ``fixed`` (0-based) to
        0, 1, infinity: {point index: rational}."""
        th = self.thetas
        t1, t2, t3 = (th[k] for k in fixed)
        return {k: moebius_to_01inf(th[k], t1, t2, t3) for k in range(len(th)) if k not in fixed}


def rational_normal_curve(points) -> RationalNormalCurve:
    """The conic (n = 2, five points) or twisted cubic (n = 3, six points) through the points.  Raises
    :class:`DegenerateConfiguration` unless the points are in general position (no n+1 on a hyperplane)."""
    pts = [as_vector(p) for p in points]
    n1 = len(pts[0])
    if len(pts) != n1 + 2 or n1 not in (3, 4):
        raise DegenerateConfiguration(f"a rational normal curve of P^{n1 - 1} needs {n1 + 2} points")
    B = frame_matrix(pts)
    y = B.solve(pts[-1])
    if any(c == 0 for c in y):
        k = next(i for i, c in enumerate(y) if c == 0)
        on = [i + 1 for i in range(n1) if i != k] + [n1 + 2]
        raise DegenerateConfiguration(f"points {', '.join(map(str, on))} lie on one hyperplane: not in general "
                                      "position")
    for i in range(n1):
        for j in range(i + 1, n1):
            if y[i] == y[j]:
                on = [k + 1 for k in range(n1) if k not in (i, j)] + [n1 + 1, n1 + 2]
                raise DegenerateConfiguration(f"points {', '.join(map(str, on))} lie on one hyperplane: not in "
                                              "general position")
    return RationalNormalCurve(pts, B, y)


def quadric_monomials(n1: int) -> list:
    return list(combinations_with_replacement(range(n1), 2))


def quadric_value(q, x):
    """sum_m q_m x^m over the monomials x_a x_b (a <= b)."""
    acc = fmpq(0)
    for c, (a, b) in zip(q, quadric_monomials(len(x))):
        acc += c * x[a] * x[b]
    return acc


def quadrics_through(points) -> list:
    """A basis (nullspace vectors over the monomials x_a x_b, a <= b) of the quadrics through the points."""
    pts = [as_vector(p) for p in points]
    mons = quadric_monomials(len(pts[0]))
    return Matrix([[p[a] * p[b] for a, b in mons] for p in pts]).nullspace()


def quadric_vanishes_on_curve(q, curve: RationalNormalCurve) -> bool:
    """Q(X(theta)) has degree 2n in theta; it vanishes identically iff it vanishes at 2n+1 values."""
    return all(quadric_value(q, curve(k, 1)) == 0 for k in range(2 * curve.n + 1))
