"""Seven correspondences (or any equation matrix of rank 7): the singular members of the pencil of solutions,
exactly.

With A of rank 7 the solutions of A f = 0 are ``F(x) = F1 + x F2`` (and F2 itself, x = infinity); the
singularity constraint of §2:3.1 (det F = 0) leaves the real roots of the cubic ``det(F1 + x F2)``.  The cubic's
coefficients are exact rationals; each real root is an exact rational or an isolating interval with rational
endpoints (:func:`~.real_roots.isolate_real_roots`), and the F at it is the combination ``F1 + x F2``.  When the
cubic has degree < 3, F2 is singular and x = infinity is a solution as well; when it vanishes identically every
member of the pencil is singular.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from flint import fmpq, fmpq_poly

from ..errors import InputError
from ..numbers import Matrix, as_matrix
from .linear_fundamental import solve_linear
from .real_roots import isolate_real_roots

__all__ = ["PencilSolution", "det_pencil", "singular_members", "seven_point"]


def det_pencil(F1, F2) -> fmpq_poly:
    """det(F1 + x F2) as a polynomial in x (degree <= 3, exact), by the Leibniz formula over Q[x]."""
    F1, F2 = as_matrix(F1, (3, 3)), as_matrix(F2, (3, 3))
    E = [[fmpq_poly([F1[i, j], F2[i, j]]) for j in range(3)] for i in range(3)]
    return (E[0][0] * (E[1][1] * E[2][2] - E[1][2] * E[2][1])
            - E[0][1] * (E[1][0] * E[2][2] - E[1][2] * E[2][0])
            + E[0][2] * (E[1][0] * E[2][1] - E[1][1] * E[2][0]))


@dataclass(frozen=True)
class PencilSolution:
    """``F1``, ``F2`` (the null space basis), ``cubic`` = c det(F1 + x F2) for some c > 0 (primitive integer
    coefficients, low degree first), its
    distinct real ``roots`` (:class:`~.real_roots.IsolatedRoot`), ``at_infinity`` (F2 is singular: degree < 3),
    ``all_singular`` (the cubic is 0)."""

    F1: Matrix
    F2: Matrix
    cubic: tuple
    roots: tuple
    at_infinity: bool
    all_singular: bool

    def member(self, x) -> Matrix:
        """F1 + x F2 for a rational x."""
        return self.F1 + self.F2 * fmpq(x)

    def exact_solutions(self) -> list:
        """The singular members known exactly: F1 + r F2 at each rational root r, and F2 when at infinity."""
        out = [self.member(r.exact) for r in self.roots if r.exact is not None]
        return out + ([self.F2] if self.at_infinity else [])


def _primitive(p: fmpq_poly) -> tuple:
    """The coefficients (low degree first, 4 of them) of the primitive integer polynomial c p, c > 0 (the same
    roots and the same signs, shorter numbers)."""
    c = [fmpq(x) for x in p.coeffs()]
    if not c:
        return (fmpq(0),) * 4
    den = math.lcm(*(int(x.q) for x in c))
    ints = [int((x * den).p) for x in c]
    g = math.gcd(*ints)
    return tuple(fmpq(x // g) for x in ints) + (fmpq(0),) * (4 - len(ints))


def singular_members(F1, F2, width=fmpq(1, 2 ** 30)) -> PencilSolution:
    """The singular members of the pencil F1 + x F2 (module doc); intervals refined to ``width``."""
    F1, F2 = as_matrix(F1, (3, 3)), as_matrix(F2, (3, 3))
    p = det_pencil(F1, F2)
    coeffs = _primitive(p)
    if p.is_zero():
        return PencilSolution(F1, F2, coeffs, (), True, True)
    roots = tuple(isolate_real_roots(p, width)) if p.degree() > 0 else ()
    return PencilSolution(F1, F2, coeffs, roots, p.degree() < 3, False)


def seven_point(pairs, width=fmpq(1, 2 ** 30)) -> PencilSolution:
    """The 7-point solution of matches whose equation matrix has rank 7 (exactly 7 generic matches, or more on a
    critical configuration); an :class:`InputError` for another rank."""
    sol = solve_linear(pairs)
    if sol.rank != 7:
        raise InputError(f"the equation matrix has rank {sol.rank}: the 7-point solution needs rank 7")
    return singular_members(sol.basis[0], sol.basis[1], width)
