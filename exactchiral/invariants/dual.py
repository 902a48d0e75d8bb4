"""Exact first derivatives by dual numbers over Q, and exact Jacobian ranks.

A dual number ``a + b eps`` (eps^2 = 0) carries a value and a derivative; evaluating any rational function on
``x + eps v`` gives ``(f(x), Df(x) v)`` exactly.  Seed 002 Part III counts invariants (3.1) and states their
independence; both are ranks of Jacobians, computed here exactly at rational points:

* :func:`jacobian` — the matrix ``Df(x)`` column by column (one evaluation per direction);
* :func:`jacobian_rank` — its rank over Q.  The rank at one rational point is a lower bound for the generic rank
  (the rank of a matrix of rational functions is lower semicontinuous), which is how the claims use it.
"""

from __future__ import annotations

from flint import fmpq

from ..numbers import Matrix

__all__ = ["Dual", "lift", "jacobian", "jacobian_rank", "value", "derivative"]


class Dual:
    """``a + b eps`` with a, b rational (or anything with exact arithmetic), eps^2 = 0."""

    __slots__ = ("a", "b")

    def __init__(self, a, b=0):
        self.a = a if not isinstance(a, int) else fmpq(a)
        self.b = b if not isinstance(b, int) else fmpq(b)

    @staticmethod
    def _mk(a, b) -> "Dual":
        d = object.__new__(Dual)
        d.a, d.b = a, b
        return d

    def __add__(self, o):
        if type(o) is Dual:
            return Dual._mk(self.a + o.a, self.b + o.b)
        return Dual._mk(self.a + o, self.b)

    __radd__ = __add__

    def __sub__(self, o):
        if type(o) is Dual:
            return Dual._mk(self.a - o.a, self.b - o.b)
        return Dual._mk(self.a - o, self.b)

    def __rsub__(self, o):
        return Dual._mk(o - self.a, -self.b)

    def __neg__(self):
        return Dual._mk(-self.a, -self.b)

    def __mul__(self, o):
        if type(o) is Dual:
            return Dual._mk(self.a * o.a, self.a * o.b + self.b * o.a)
        return Dual._mk(self.a * o, self.b * o)

    __rmul__ = __mul__

    def __truediv__(self, o):
        if type(o) is not Dual:
            if o == 0:
                raise ZeroDivisionError("division of a dual number by zero")
            return Dual._mk(self.a / o, self.b / o)
        if o.a == 0:
            raise ZeroDivisionError("division by a dual number with zero value")
        return Dual._mk(self.a / o.a, (self.b * o.a - self.a * o.b) / (o.a * o.a))

    def __rtruediv__(self, o):
        return Dual._mk(o, self.b * 0) / self

    def __eq__(self, o):
        """Equality of values (what ``== 0`` tests in the shared bracket code mean: a vanishing value)."""
        return self.a == (o.a if type(o) is Dual else o)

    def __ne__(self, o):
        return not self.__eq__(o)

    __hash__ = None

    def __repr__(self) -> str:
        return f"Dual({self.a}, {self.b})"

    @staticmethod
    def _of(x) -> "Dual":
        return x if type(x) is Dual else Dual._mk(x, x * 0)


def lift(x: list, v: list) -> list:
    """The point ``x + eps v`` (lists of rationals)."""
    return [Dual(a, b) for a, b in zip(x, v)]


def value(y) -> list:
    return [Dual._of(t).a for t in y]


def derivative(y) -> list:
    return [Dual._of(t).b for t in y]


def jacobian(f, x: list, directions: list | None = None) -> Matrix:
    """``Df(x)``: rows index the outputs of ``f``, columns the directions (default: the coordinate axes).
    ``f`` maps a list of scalars to a list of scalars using only + - * /."""
    n = len(x)
    dirs = directions if directions is not None else [[1 if i == k else 0 for i in range(n)] for k in range(n)]
    cols = [derivative(f(lift(x, [fmpq(c) for c in d]))) for d in dirs]
    return Matrix.from_columns(cols) if cols else Matrix([[]])


def jacobian_rank(f, x: list, directions: list | None = None) -> int:
    return jacobian(f, x, directions).rank()
