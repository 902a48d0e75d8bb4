"""The quadratic field Q(sqrt(D)), exactly: where the transversals of four rational lines live.

Four real lines have two transversals (seed 002 Theorem 3.3), which are real or complex conjugate, and whose
coordinates lie in Q(sqrt(D)) for the discriminant D of one binary quadratic.  An element is ``a + b sqrt(D)``
with a, b rational; ``D`` is a rational that is not a square (D < 0: complex conjugate transversals).  When D is
a rational square the roots are rational and no extension is needed (:func:`binary_quadratic_roots` returns
rationals then).

* :func:`rational_sqrt` — the rational square root of a rational, or None;
* :class:`QuadraticField` and its elements :class:`QF` (``+ - * /``, ``conjugate``, ``== 0``);
* :func:`binary_quadratic_roots` — the two roots ``(sigma : tau)`` of ``A s^2 + B s t + C t^2`` as pairs over Q
  or over Q(sqrt(D)), homogeneously (a root at ``tau = 0`` is kept: the affine parameter would lose it);
* :func:`isolating_intervals` — disjoint rational intervals, one around each real root of ``a z^2 + b z + c``.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpz

__all__ = ["rational_sqrt", "QuadraticField", "QF", "binary_quadratic_roots", "isolating_intervals",
           "QuadraticRoots"]


def _isqrt(n: int) -> int:
    return int(fmpz(n).isqrt())


def rational_sqrt(q) -> fmpq | None:
    """sqrt(q) if q is the square of a rational, else None."""
    q = fmpq(q)
    if q < 0:
        return None
    p, d = int(q.p), int(q.q)
    rp, rd = _isqrt(p), _isqrt(d)
    if rp * rp == p and rd * rd == d:
        return fmpq(rp, rd)
    return None


class QuadraticField:
    """Q(sqrt(D)) for a rational D that is not a square."""

    def __init__(self, D):
        D = fmpq(D)
        if rational_sqrt(D) is not None:
            raise ValueError(f"D = {D} is a rational square: Q(sqrt(D)) = Q")
        self.D = D

    def __call__(self, a, b=0) -> "QF":
        return QF(fmpq(a), fmpq(b), self)

    @property
    def sqrt(self) -> "QF":
        return QF(fmpq(0), fmpq(1), self)

    def __eq__(self, other):
        return isinstance(other, QuadraticField) and other.D == self.D

    __hash__ = None

    def __repr__(self) -> str:
        return f"Q(sqrt({self.D}))"


class QF:
    """``a + b sqrt(D)``."""

    __slots__ = ("a", "b", "K")

    def __init__(self, a, b, K: QuadraticField):
        self.a, self.b, self.K = a, b, K

    def _of(self, o) -> "QF":
        if isinstance(o, QF):
            if o.K != self.K:
                raise ValueError(f"elements of different fields {self.K} and {o.K}")
            return o
        return QF(fmpq(o), fmpq(0), self.K)

    def __add__(self, o):
        o = self._of(o)
        return QF(self.a + o.a, self.b + o.b, self.K)

    __radd__ = __add__

    def __sub__(self, o):
        o = self._of(o)
        return QF(self.a - o.a, self.b - o.b, self.K)

    def __rsub__(self, o):
        return self._of(o) - self

    def __neg__(self):
        return QF(-self.a, -self.b, self.K)

    def __mul__(self, o):
        o = self._of(o)
        return QF(self.a * o.a + self.b * o.b * self.K.D, self.a * o.b + self.b * o.a, self.K)

    __rmul__ = __mul__

    def norm(self) -> fmpq:
        """a^2 - D b^2 (zero only for the zero element, D not being a square)."""
        return self.a * self.a - self.K.D * self.b * self.b

    def conjugate(self) -> "QF":
        return QF(self.a, -self.b, self.K)

    def __truediv__(self, o):
        o = self._of(o)
        n = o.norm()
        if n == 0:
            raise ZeroDivisionError("division by zero in Q(sqrt(D))")
        c = o.conjugate()
        p = self * c
        return QF(p.a / n, p.b / n, self.K)

    def __rtruediv__(self, o):
        return self._of(o) / self

    def __eq__(self, o):
        try:
            o = self._of(o)
        except (TypeError, ValueError):
            return NotImplemented
        return self.a == o.a and self.b == o.b

    def __ne__(self, o):
        r = self.__eq__(o)
        return r if r is NotImplemented else not r

    __hash__ = None

    def is_rational(self) -> bool:
        return self.b == 0

    def __repr__(self) -> str:
        return f"{self.a} + {self.b}*sqrt({self.K.D})"

    def to_json(self) -> dict:
        from ..outcome import jsonable

        return {"a": jsonable(self.a), "b": jsonable(self.b), "D": jsonable(self.K.D)}


@dataclass
class QuadraticRoots:
    """The roots of a binary quadratic ``A s^2 + B s t + C t^2``.  ``kind``: "zero" (the form vanishes
    identically), "double", "rational" (two distinct rational roots), "real" (irrational, real), "complex"
    (conjugate); ``roots``: two (s, t) pairs (over Q or over ``field``); ``discriminant`` B^2 - 4AC."""

    kind: str
    discriminant: fmpq
    roots: list
    field: QuadraticField | None = None


def binary_quadratic_roots(A, B, C) -> QuadraticRoots:
    """The two roots (s : t) of ``A s^2 + B s t + C t^2`` (homogeneous: a root (1 : 0) when A = 0)."""
    A, B, C = fmpq(A), fmpq(B), fmpq(C)
    disc = B * B - 4 * A * C
    if A == 0 and B == 0 and C == 0:
        return QuadraticRoots("zero", disc, [])
    if A == 0:  # t (B s + C t) = 0: roots (1 : 0) and (-C : B)
        other = (-C, B) if B != 0 else (fmpq(1), fmpq(0))
        return QuadraticRoots("double" if B == 0 else "rational", disc, [(fmpq(1), fmpq(0)), other])
    r = rational_sqrt(disc)
    if r is not None:
        kind = "double" if disc == 0 else "rational"
        return QuadraticRoots(kind, disc, [((-B + r) / (2 * A), fmpq(1)), ((-B - r) / (2 * A), fmpq(1))])
    K = QuadraticField(disc)
    s = K.sqrt
    one = K(1)
    return QuadraticRoots("real" if disc > 0 else "complex", disc,
                          [((s - B) / (2 * A), one), ((-B - s) / (2 * A), one)], K)


def _sqrt_interval(q: fmpq, bits: int) -> tuple:
    """Rationals lo <= sqrt(q) <= hi with hi - lo <= 2^-bits (q >= 0)."""
    scale = 1 << (2 * bits)
    # sqrt(p/d) = sqrt(p d) / d; bracket sqrt(p d scale) by integers
    p, d = int(q.p), int(q.q)
    n = p * d * scale
    lo = _isqrt(n)
    hi = lo if lo * lo == n else lo + 1
    den = d * (1 << bits)
    return fmpq(lo, den), fmpq(hi, den)


def isolating_intervals(a, b, c, bits: int = 30) -> list:
    """For ``a z^2 + b z + c`` (a != 0) with a positive discriminant: two disjoint closed rational intervals
    ``[lo, hi]``, each containing exactly one root, of width at most about 2^-bits / |a| (refined further until
    they are disjoint).  [] when the roots are not real; one degenerate interval per root when they are
    rational."""
    a, b, c = fmpq(a), fmpq(b), fmpq(c)
    if a == 0:
        raise ValueError("isolating_intervals needs a quadratic (a != 0)")
    disc = b * b - 4 * a * c
    if disc < 0:
        return []
    r = rational_sqrt(disc)
    if r is not None:
        z1, z2 = sorted([(-b - r) / (2 * a), (-b + r) / (2 * a)])
        return [(z1, z1), (z2, z2)]
    while True:
        lo, hi = _sqrt_interval(disc, bits)
        roots = []
        for sgn in (-1, 1):
            e1, e2 = (-b + sgn * lo) / (2 * a), (-b + sgn * hi) / (2 * a)
            roots.append((min(e1, e2), max(e1, e2)))
        roots.sort()
        if roots[0][1] < roots[1][0]:
            return roots
        bits *= 2
