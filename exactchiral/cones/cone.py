"""Polyhedral cones ``K_U = cone(u_1, ..., u_l)`` and their duals (seed 000 §2, Figures 2–3, Remark 1).

``K_U = {sum lambda_i u_i : lambda >= 0}`` and ``K_U^* = {y : y^T u_i >= 0 for all i}`` (closed).  Three different
"interiors" of the dual cone are kept apart by name (seed 000 writes "int" for all of them):

* :meth:`Cone.dual_relative_interior_contains` — ``relint K^*``, the interior of ``K^*`` inside its own span
  ``L^perp``: ``{y : y^T u_i = 0 for u_i in L, y^T u_i > 0 for u_i not in L}`` (``L`` the lineality space of
  ``K``; the rows ``u_i in L`` are exactly the implicit equalities of ``U y >= 0``).  Never empty.
* :meth:`Cone.dual_interior_contains` — ``int K^*``, the topological interior in ``R^d``.  Non-empty iff ``K^*``
  is full-dimensional iff ``K`` is pointed; then ``int K^* = relint K^* = {y : y^T u_i > 0 for all u_i != 0}``.
* :meth:`Cone.strict_dual_contains` — the strict set ``{y : y^T u_i > 0 for all i}``.

Relations (proved in :mod:`exactchiral.claims.chiral_domain.section2` on instances): strict set ``⊆ int K^* ⊆ relint K^*``;
``strict = int`` unless ``K`` is pointed and has a zero generator; ``int = relint`` iff ``K`` is pointed.  The seed's
formula ``int K_U^* = {y : y^T u_i > 0}`` for full-dimensional ``K_U^*`` therefore needs ``u_i != 0``.

The same three names exist on the primal side: :meth:`Cone.in_relative_interior` (``{U^T lambda : lambda > 0}``),
:meth:`Cone.in_interior` (empty unless ``dim K = d``) and, for completeness, the cone itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

from flint import fmpq, fmpq_mat

from ..errors import ShapeError
from ..numbers import Vector
from ._linalg import ONE, ZERO, dot, from_rows, nullspace, parse_matrix, parse_vector, pivots_of, rows, vec
from .lp import solve_lp
from .systems import feasible

__all__ = ["Cone", "remark1_lp", "Remark1Result", "MembershipResult"]


@dataclass(frozen=True)
class MembershipResult:
    """``member`` and a certificate the checker understands.

    Primal cone: ``("in", lambdas)`` or ``("out", y)`` with ``y in K^*``, ``y^T x < 0``; relative interior:
    ``("in", lambdas > 0)`` or ``("out", motzkin)``.  Dual cone and strict set: ``("in", None)`` or
    ``("out", i)`` naming a generator ``u_i`` with ``y^T u_i < 0`` (resp. ``<= 0``).
    """

    member: bool
    certificate: tuple

    def __bool__(self) -> bool:
        return self.member


@dataclass(frozen=True)
class Remark1Result:
    """Remark 1's LP ``max{eps : A y = 0, eps <= 1, y^T w_j >= eps}``: ``value`` (always 0 or 1), the optimal
    ``y``, and when ``value < 1`` a dual bound ``(mu, z)``: ``mu >= 0``, ``sum mu = 1``,
    ``sum_j mu_j w_j + A^T z = 0``, which proves that no ``y`` in ``ker A`` has ``y^T w_j > 0`` for all ``j``."""

    value: fmpq
    y: Vector
    mu: Vector | None = None
    z: Vector | None = None


def remark1_lp(A, W, d: int | None = None) -> Remark1Result:
    """Solve seed 000 Remark 1's LP exactly.  ``A``: rows spanning ``L`` (``L^perp = ker A``), ``W``: the
    generators ``w_j`` of the pointed part.  The optimum is positive iff ``{y : A y = 0, y^T w_j > 0 ∀j}`` is
    non-empty (then it is 1: scale ``y``).  Which "int" that set is: see the module docstring and
    ``claims.chiral_domain.section2``."""
    Wm = parse_matrix(W, "W", d)
    d = Wm.ncols() if d is None else d
    Am = parse_matrix(A, "A", d)
    p, k = Wm.nrows(), Am.nrows()
    ub = [[-a for a in r] + [ONE] for r in rows(Wm)]
    eq = [list(r) + [ZERO] for r in rows(Am)]
    bounds = [(None, None)] * d + [(None, 1)]
    res = solve_lp([ZERO] * d + [ONE], A_ub=from_rows(ub, d + 1) if p else None, b_ub=[ZERO] * p if p else None,
                   A_eq=from_rows(eq, d + 1) if k else None, b_eq=[ZERO] * k if k else None, bounds=bounds)
    y = vec(res.x[:d])
    if res.value == 1:
        return Remark1Result(res.value, y)
    return Remark1Result(res.value, y, mu=vec(res.y_ub), z=vec([-v for v in res.y_eq]))


class Cone:
    """The cone spanned by the rows of ``generators`` (an ``l x d`` array; ``ambient=d`` when ``l = 0``)."""

    def __init__(self, generators, ambient: int | None = None):
        G = parse_matrix(generators, "generators", ambient)
        if G.nrows() == 0 and ambient is None and G.ncols() == 0:
            raise ShapeError("an empty list of generators needs ambient=d")
        self._G = G
        self.d = G.ncols()
        self.U = [list(r) for r in rows(G)]
        self._lin_idx = None

    # basic invariants ------------------------------------------------------------------------------------------
    @property
    def generators(self) -> list:
        return [vec(u) for u in self.U]

    @property
    def dim(self) -> int:
        """Dimension of ``K`` (= rank of the generators)."""
        return len(pivots_of(self._G.transpose())) if self.U else 0

    def _lineality_indices(self) -> list:
        """``I = {i : -u_i in K}`` = the support of a maximal-support ``lambda >= 0`` with ``U^T lambda = 0``.

        One LP: ``max sum t_i`` s.t. ``U^T lambda = 0``, ``t_i <= lambda_i``, ``0 <= t_i <= 1``; scaling makes every
        attainable ``t_i`` equal to 1."""
        if self._lin_idx is None:
            l, d = len(self.U), self.d
            if l == 0:
                self._lin_idx = []
                return self._lin_idx
            # variables (lambda, t); constraints t - lambda <= 0; bounds lambda >= 0, 0 <= t <= 1
            ub = [[(-ONE if j == i else ZERO) for j in range(l)] + [(ONE if j == i else ZERO) for j in range(l)]
                  for i in range(l)]
            eq = [[self.U[i][k] for i in range(l)] + [ZERO] * l for k in range(d)]
            res = solve_lp([ZERO] * l + [ONE] * l, A_ub=ub, b_ub=[ZERO] * l, A_eq=eq, b_eq=[ZERO] * d,
                           bounds=[(0, None)] * l + [(0, 1)] * l)
            self._lin_idx = [i for i in range(l) if res.x[l + i] > 0]
        return self._lin_idx

    def lineality_space(self) -> list:
        """A basis of ``L = K ∩ -K`` (= span of the generators ``u_i`` with ``-u_i in K``)."""
        I = self._lineality_indices()
        if not I:
            return []
        M = from_rows([self.U[i] for i in I], self.d)
        piv = pivots_of(M.transpose())
        return [vec(self.U[I[p]]) for p in piv]

    @property
    def is_pointed(self) -> bool:
        """``K ∩ -K = {0}``."""
        return not self.lineality_space()

    def split(self) -> tuple:
        """``(L_basis, W)`` with ``K = L + cone(W)`` and ``cone(W)`` pointed (seed 000 §2, Figure 3).

        ``W`` are the generators with ``-u_i not in K``: a nonnegative combination of them that vanishes would put
        them in ``I``, so ``cone(W)`` is pointed, and no ``w in W`` lies in ``L``.  ``L^perp = ker A`` for the
        matrix ``A`` whose rows are ``L_basis``."""
        I = set(self._lineality_indices())
        return self.lineality_space(), [vec(u) for i, u in enumerate(self.U) if i not in I]

    # membership in K -------------------------------------------------------------------------------------------
    def _combination(self, x, strict: bool):
        xq = parse_vector(x, "x", self.d)
        l = len(self.U)
        if l == 0:
            return xq, None
        eq = [[self.U[i][k] for i in range(l)] for k in range(self.d)]
        ident = [[ONE if j == i else ZERO for j in range(l)] for i in range(l)]
        kw = {"strict": ident} if strict else {"nonstrict": ident}
        return xq, feasible(**kw, equal=eq, equal_rhs=xq, n=l)

    def contains(self, x) -> MembershipResult:
        """``x in K``: ``("in", lambdas >= 0)`` or ``("out", y)`` with ``U y >= 0`` and ``y^T x < 0`` (Farkas)."""
        xq, r = self._combination(x, strict=False)
        if r is None:
            if all(v == 0 for v in xq):
                return MembershipResult(True, ("in", vec([])))
            return MembershipResult(False, ("out", vec([-v for v in xq])))
        if r.feasible:
            return MembershipResult(True, ("in", r.witness))
        # Motzkin: y_B + U y_C = 0, x.y_C = sigma > 0  ->  y = -y_C has U y = y_B >= 0, y.x = -sigma < 0
        return MembershipResult(False, ("out", vec([-v for v in r.certificate.y_equal])))

    def relative_interior_point(self) -> Vector:
        """``sum_i u_i``, a point of ``relint K = {U^T lambda : lambda > 0}`` (0 for ``K = {0}``)."""
        return vec([sum((u[k] for u in self.U), ZERO) for k in range(self.d)])

    def in_relative_interior(self, x) -> MembershipResult:
        """``x in relint K`` iff ``x = U^T lambda`` with every ``lambda_i > 0``.  Certificate: ``("in", lambdas)``
        or ``("out", motzkin)`` for ``{lambda > 0, U^T lambda = x}``."""
        xq, r = self._combination(x, strict=True)
        if r is None:
            return MembershipResult(all(v == 0 for v in xq), ("in", vec([])) if all(v == 0 for v in xq)
                                    else ("out", None))
        if r.feasible:
            return MembershipResult(True, ("in", r.witness))
        return MembershipResult(False, ("out", r.certificate))

    def in_interior(self, x) -> MembershipResult:
        """``x in int K`` (topological interior in ``R^d``): ``dim K = d`` and ``x in relint K``.  When
        ``dim K < d`` the certificate is ``("out", normal)``, a nonzero ``y`` with ``y^T u_i = 0`` for all i."""
        if self.dim < self.d:
            normal = nullspace(self._G)[0] if self.U else [ONE] + [ZERO] * (self.d - 1)
            return MembershipResult(False, ("out", vec(normal)))
        return self.in_relative_interior(x)

    # the dual cone ---------------------------------------------------------------------------------------------
    def dual_inequalities(self) -> list:
        """``K^* = {y : u_i^T y >= 0}``: the rows ``u_i`` (the H-description of the dual is the V-description of
        ``K``)."""
        return self.generators

    def dual(self) -> "Cone":
        """``K^*`` as a cone given by generators: ``±`` a basis of its lineality space ``ker U = K^perp`` and its
        extreme rays modulo lineality (each is cut out by ``rank(U) - 1`` independent tight rows inside
        ``rowspace(U)``; exhaustive over row subsets, fine for the small cones of the seeds)."""
        d = self.d
        if not self.U:
            return Cone([[ONE if i == j else ZERO for i in range(d)] for j in range(d)]
                        + [[-ONE if i == j else ZERO for i in range(d)] for j in range(d)], ambient=d)
        lin = nullspace(self._G)
        gens = [v for v in lin] + [[-a for a in v] for v in lin]
        r = len(pivots_of(self._G.transpose()))
        seen = set()
        lin_rows = [list(v) for v in lin]
        for T in combinations(range(len(self.U)), r - 1) if r > 0 else ():
            M = from_rows([self.U[i] for i in T] + lin_rows, d)
            ker = nullspace(M)
            if len(ker) != 1:
                continue
            y = ker[0]
            vals = [dot(u, y) for u in self.U]
            if all(v >= 0 for v in vals):
                pass
            elif all(v <= 0 for v in vals):
                y = [-a for a in y]
            else:
                continue
            key = tuple(vec(y).primitive())
            if key not in seen:
                seen.add(key)
                gens.append(list(key))
        return Cone(gens, ambient=d) if gens else Cone([], ambient=d)

    @property
    def dual_dim(self) -> int:
        """``dim K^* = d - dim L``."""
        return self.d - len(self.lineality_space())

    @property
    def dual_is_pointed(self) -> bool:
        """``K^*`` is pointed iff ``K`` is full-dimensional (its lineality is ``K^perp``)."""
        return self.dim == self.d

    def dual_contains(self, y) -> MembershipResult:
        """``y in K^*``: ``("in", None)`` or ``("out", i)`` with ``y^T u_i < 0``."""
        yq = parse_vector(y, "y", self.d)
        for i, u in enumerate(self.U):
            if dot(u, yq) < 0:
                return MembershipResult(False, ("out", i))
        return MembershipResult(True, ("in", None))

    def strict_dual_contains(self, y) -> MembershipResult:
        """``y`` in the strict set ``{y : y^T u_i > 0 for all i}``: ``("in", None)`` or ``("out", i)`` with
        ``y^T u_i <= 0``.  Equals ``int K^*`` unless ``K`` is pointed with a zero generator."""
        yq = parse_vector(y, "y", self.d)
        for i, u in enumerate(self.U):
            if dot(u, yq) <= 0:
                return MembershipResult(False, ("out", i))
        return MembershipResult(True, ("in", None))

    def dual_relative_interior_contains(self, y) -> MembershipResult:
        """``y in relint K^*``: ``y^T u_i = 0`` for ``u_i in L`` and ``> 0`` for the others.  ``("in", None)`` or
        ``("out", i)`` naming the generator that fails."""
        yq = parse_vector(y, "y", self.d)
        I = set(self._lineality_indices())
        for i, u in enumerate(self.U):
            v = dot(u, yq)
            if (i in I and v != 0) or (i not in I and v <= 0):
                return MembershipResult(False, ("out", i))
        return MembershipResult(True, ("in", None))

    def dual_interior_contains(self, y) -> MembershipResult:
        """``y in int K^*`` (topological): ``K`` pointed and ``y^T u_i > 0`` for every nonzero ``u_i``.  When ``K``
        is not pointed ``int K^* = {}``: ``("out", "not pointed")``."""
        if not self.is_pointed:
            return MembershipResult(False, ("out", "not pointed"))
        yq = parse_vector(y, "y", self.d)
        for i, u in enumerate(self.U):
            if any(u) and dot(u, yq) <= 0:
                return MembershipResult(False, ("out", i))
        return MembershipResult(True, ("in", None))

    def dual_interior_point(self):
        """A point of ``int K^*`` or ``None`` when it is empty (``K`` not pointed); from Remark 1's LP."""
        if not self.is_pointed:
            return None
        W = [u for u in self.U if any(u)]
        if not W:
            return vec([ZERO] * self.d)
        return remark1_lp([], W, d=self.d).y

    def remark1(self) -> Remark1Result:
        """Remark 1's LP for this cone with the split ``K = L + cone(W)`` of :meth:`split` (``A`` = basis of L)."""
        L, W = self.split()
        return remark1_lp([list(v) for v in L], [list(w) for w in W], d=self.d)

    def __repr__(self) -> str:
        return f"Cone({[[str(a) for a in u] for u in self.U]})"
