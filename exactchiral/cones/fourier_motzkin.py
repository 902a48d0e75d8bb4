"""Fourier–Motzkin elimination for mixed strict / non-strict systems: exact projection and an independent
feasibility test.

A system is ``S x > s, B x >= b, C x = c`` (:class:`~exactchiral.cones.systems.LinearSystem`).  Every derived row
``a x ⋈ beta`` carries its **history**: nonnegative multipliers of the original inequality rows and free
multipliers of the original equations with ``a = sum h_i a_i + sum g_k C_k`` and ``beta = sum h_i b_i + sum g_k c_k``;
it is strict iff some strict row has ``h_i > 0``.  A row ``0 x ⋈ beta`` that is false (``0 >= beta > 0`` or
``0 > beta >= 0``) therefore *is* a Motzkin certificate, which :func:`feasible` returns.

Elimination of ``x_j``: equations with ``x_j`` are used first (exact substitution, Gaussian elimination); otherwise
every pair of a row with positive and a row with negative coefficient of ``x_j`` is combined (Fourier 1826,
Motzkin 1936).  Redundancy control:

* rows are scaled to primitive integer left-hand sides and duplicates keep only the strongest;
* **Chernikov's rule** (1960; Imbert 1990 for its acceleration): after ``k`` eliminations a row whose history
  involves more than ``k + 1`` original inequalities is redundant (its multiplier vector is not an extreme ray of
  ``{h >= 0 : h^T A_eliminated = 0}``, so it is a sum of rows of smaller support, one of them strict whenever it is);
* optionally (``lp_redundancy=True``) exact LP-based removal: a row is dropped when the minimum of its left-hand
  side over the closure of the other rows is ``>= beta`` (non-strict) or ``> beta`` (strict).  Before an LP, the
  optimal bases of the earlier LPs of the same pruning are tried (:class:`_Bases`, an exact weak-duality test
  with one flint product); on the 200-row benchmark they decide ~97% of the rows.  After a pruning, Chernikov's
  count restarts with the kept rows as the new base (:func:`_rebase`): the rule needs every row of smaller
  support to be present, and the pruning may have removed some (keeping the old count lost a contradiction).

Witnesses for feasible systems come from back-substitution through the stored stages; every witness is checked
exactly against the original system before it is returned.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from math import floor, gcd, lcm, ceil

from flint import fmpq, fmpq_mat

from ..errors import ExactChiralError, ShapeError
from ..numbers import Vector
from ._linalg import ONE, ZERO, vec
from .systems import FeasibilityResult, LinearSystem, Motzkin, as_system

__all__ = ["project", "feasible", "Projection", "FMRow"]


@dataclass
class FMRow:
    """``a x >= beta`` (or ``>`` when ``strict``), with its history ``h`` (inequality index -> multiplier >= 0) and
    ``g`` (equation index -> free multiplier)."""

    a: list
    beta: fmpq
    strict: bool
    h: dict
    g: dict
    #: support for Chernikov's rule: the rows of the current *base* system this row combines (the input rows, or
    #: the rows kept by the last LP-based pruning, which restarts the count; see :func:`_rebase`)
    sup: frozenset = frozenset()

    def scaled(self, k: fmpq) -> "FMRow":
        return FMRow([v * k for v in self.a], self.beta * k, self.strict, {i: v * k for i, v in self.h.items()},
                     {i: v * k for i, v in self.g.items()}, self.sup)

    def plus(self, other: "FMRow", k1: fmpq, k2: fmpq) -> "FMRow":
        h = {i: v * k1 for i, v in self.h.items()}
        for i, v in other.h.items():
            h[i] = h.get(i, ZERO) + v * k2
        g = {i: v * k1 for i, v in self.g.items()}
        for i, v in other.g.items():
            g[i] = g.get(i, ZERO) + v * k2
        return FMRow([x * k1 + y * k2 for x, y in zip(self.a, other.a)], self.beta * k1 + other.beta * k2,
                     self.strict or other.strict, {i: v for i, v in h.items() if v != 0},
                     {i: v for i, v in g.items() if v != 0}, self.sup | other.sup)

    def is_contradiction(self) -> bool:
        return not any(self.a) and (self.beta >= 0 if self.strict else self.beta > 0)


def _normalise(r: FMRow) -> FMRow:
    """Scale by a positive factor so that ``a`` has coprime integer entries (rows with ``a = 0`` unchanged)."""
    if not any(r.a):
        return r
    den = 1
    for v in r.a:
        den = lcm(den, int(v.q))
    g = 0
    for v in r.a:
        g = gcd(g, int(v.p) * (den // int(v.q)))
    k = fmpq(den, g)
    return r if k == 1 else r.scaled(k)


def _stronger(r: FMRow, o: FMRow) -> bool:
    """Same ``a``: ``r`` implies ``o`` (larger ``beta``, strict on ties) and its history support is no larger, so
    dropping ``o`` keeps Chernikov's rule valid (a stronger row with a larger support could be cut by the rule
    where ``o`` would not)."""
    implies = r.beta > o.beta or (r.beta == o.beta and (r.strict or not o.strict))
    return implies and r.sup <= o.sup


def _dedupe(rs: list) -> list:
    """Among rows with the same (normalised) ``a`` drop those another row dominates (:func:`_stronger`)."""
    groups: dict = {}
    for r in rs:
        g = groups.setdefault(tuple(r.a), [])
        if any(_stronger(o, r) for o in g):
            continue
        g[:] = [o for o in g if not _stronger(r, o)] + [r]
    return [r for g in groups.values() for r in g]


def _plain_dedupe(rs: list) -> list:
    """Output rows only (histories no longer matter): one strongest row per left-hand side."""
    best: dict = {}
    for r in rs:
        o = best.get(tuple(r.a))
        if o is None or r.beta > o.beta or (r.beta == o.beta and r.strict and not o.strict):
            best[tuple(r.a)] = r
    return list(best.values())


@dataclass
class _Stage:
    var: int
    kind: str  # "eq" (substitution) or "fm"
    rows: list  # for "eq": [the equation row]; for "fm": the rows that involve var


@dataclass
class Projection:
    """Result of :func:`project`: the projected system in the kept variables (in the order of ``keep``), the row
    count after each step, and, if a contradiction appeared, ``empty=True`` with its Motzkin certificate."""

    keep: list
    system: LinearSystem
    rows: list
    log: list
    empty: bool = False
    certificate: Motzkin | None = None
    stages: list = field(default_factory=list, repr=False)


class _Contradiction(Exception):
    def __init__(self, row: FMRow):
        self.row = row


def _initial_rows(sy: LinearSystem) -> tuple:
    p = len(sy.S)
    ineq = [FMRow(list(r), v, True, {i: ONE}, {}, frozenset((i,))) for i, (r, v) in enumerate(zip(sy.S, sy.s))]
    ineq += [FMRow(list(r), v, False, {p + i: ONE}, {}, frozenset((p + i,)))
             for i, (r, v) in enumerate(zip(sy.B, sy.b))]
    eqs = [FMRow(list(r), v, False, {}, {k: ONE}) for k, (r, v) in enumerate(zip(sy.C, sy.c))]
    return ineq, eqs


def _check_constant(r: FMRow) -> bool:
    """For a row with ``a = 0``: raise on a contradiction, return True if it is trivially true."""
    if any(r.a):
        return False
    if r.is_contradiction():
        raise _Contradiction(r)
    return True


def _eliminate_equation(j: int, ineq: list, eqs: list, stages: list) -> tuple:
    k = next(t for t, e in enumerate(eqs) if e.a[j] != 0)
    e = eqs[k]
    rest = eqs[:k] + eqs[k + 1:]
    stages.append(_Stage(j, "eq", [e]))

    def sub(r):
        return r if r.a[j] == 0 else r.plus(e, ONE, -r.a[j] / e.a[j])

    new_eqs = []
    for r in map(sub, rest):
        if any(r.a):
            new_eqs.append(r)
        elif r.beta != 0:  # 0 = beta != 0: flip into 0 >= |beta| > 0
            raise _Contradiction(r if r.beta > 0 else r.scaled(-ONE))
    new_ineq = [r for r in map(sub, ineq) if not _check_constant(r)]
    return new_ineq, new_eqs


def _eliminate_inequalities(j: int, ineq: list, k_elim: int, stages: list, chernikov: bool) -> list:
    pos = [r for r in ineq if r.a[j] > 0]
    neg = [r for r in ineq if r.a[j] < 0]
    out = [r for r in ineq if r.a[j] == 0]
    stages.append(_Stage(j, "fm", pos + neg))
    for p in pos:
        for q in neg:
            if chernikov and len(p.sup | q.sup) > k_elim + 1:
                continue
            r = p.plus(q, -q.a[j], p.a[j])
            r.a[j] = ZERO
            if not _check_constant(r):
                out.append(_normalise(r))
    return _dedupe(out)


def _lp_min(r: FMRow, others: list) -> tuple:
    """``(status, x, basis)`` of the exact LP ``min r.a . x`` over the closure of ``others`` (rows handed to the
    solver as flint matrices); ``basis``: indices into ``others`` of an optimal basis, when there is one."""
    from .lp import _solve_general

    n = len(r.a)
    A = fmpq_mat(len(others), n, [-v for o in others for v in o.a])
    stats: dict = {}
    raw = _solve_general(A, [-o.beta for o in others], fmpq_mat(0, n), [], [None] * n, [None] * n,
                         [-v for v in r.a], None, stats)
    return raw["status"], raw.get("x"), stats.get("basis")


def _decides(r: FMRow, value) -> bool:
    """Given ``value = min r.a . x`` over the closure of the other rows (or a lower bound of it): is ``r``
    implied?  (Sound: the set of the other rows lies in its closure.)"""
    return value > r.beta if r.strict else value >= r.beta


def _dot(u, v):
    return sum((a * b for a, b in zip(u, v)), ZERO)


def _implied(r: FMRow, others: list) -> bool:
    """Exact LP test: ``min a.x`` over the closure of ``others`` is ``>= beta`` (``> beta`` for a strict row)."""
    if not others:
        return False
    status, x, _ = _lp_min(r, others)
    return status == "optimal" and _decides(r, _dot(r.a, x))


class _Bases:
    """Optimal bases of earlier pruning LPs, reused as an exact pre-check before a new LP.

    A basis is ``n`` kept rows ``o_i`` with invertible ``O`` (rows ``o_i.a``) and vertex ``x_B = O^{-1} beta_B``.
    For a new row ``r`` let ``lambda^T = r.a^T O^{-1}``.  If ``lambda >= 0`` then for every ``x`` in the closure
    of the kept rows ``r.a . x = lambda . (O x) >= lambda . beta_B`` (weak duality with the basis rows alone), so
    ``r`` is implied when ``lambda . beta_B >= beta`` (``>`` for a strict row); and if moreover ``x_B`` satisfies
    (the closure of) every kept row, ``lambda . beta_B`` *is* the minimum, so ``r`` is implied iff that holds.
    One flint product ``r.a^T [O_1^{-1} | O_2^{-1} | ...]`` tests all stored bases at once."""

    def __init__(self, n: int):
        self.n = n
        self.items: list = []  # [beta_B, x_B, x_B satisfies every kept row]
        self.M = None  # n x (k n): block k holds O_k^{-1}

    def add(self, rows_B: list):
        n = self.n
        O = fmpq_mat(n, n, [v for o in rows_B for v in o.a])
        if O.det() == 0:
            return
        Oi = O.inv()
        beta = [o.beta for o in rows_B]
        x = (Oi * fmpq_mat(n, 1, beta)).entries()
        k = len(self.items)
        old = self.M.entries() if self.M is not None else []
        new = Oi.entries()
        ent = []
        for i in range(n):
            ent += old[i * k * n:(i + 1) * k * n] + new[i * n:(i + 1) * n]
        self.items.append([beta, x, True])
        self.M = fmpq_mat(n, (k + 1) * n, ent)

    def kept(self, row: FMRow):
        """``row`` joined the kept set: stored vertices that violate its closure are no longer known minima."""
        for it in self.items:
            if it[2] and _dot(row.a, it[1]) < row.beta:
                it[2] = False

    def decide(self, r: FMRow):
        """``True`` (implied by the kept rows), ``False`` (not implied) or ``None`` (no stored basis decides)."""
        if not self.items or self.n == 0:
            return None
        n = self.n
        lam = (fmpq_mat(1, n, r.a) * self.M).entries()
        for k, (beta, x, feas) in enumerate(self.items):
            block = lam[k * n:(k + 1) * n]
            if all(v >= 0 for v in block):
                if _decides(r, _dot(block, beta)):
                    return True
                if feas:
                    return False
        return None


def _lp_prune(rs: list, stats: dict | None = None) -> list:
    """Exact LP-based removal of implied rows, in two passes: (1) keep a row only if the rows kept so far do not
    imply it (implied by a subset means implied by the whole set); (2) re-test every kept row against the other
    kept rows.  The result is irredundant and defines the same set.  Pass 1 first asks :class:`_Bases` (the
    optimal bases of the earlier LPs of this pass, an exact test); only rows it cannot decide get an LP."""
    st = stats if stats is not None else {}
    if not rs:
        return rs
    # work in the variables that still occur (eliminated ones are zero columns: the LPs would be rank deficient)
    cols = [j for j in range(len(rs[0].a)) if any(r.a[j] != 0 for r in rs)]
    proxies = [FMRow([r.a[j] for j in cols], r.beta, r.strict, {}, {}, frozenset((i,))) for i, r in enumerate(rs)]
    return [rs[next(iter(p.sup))] for p in _prune_proxies(proxies, len(cols), st)]


def _prune_proxies(rs: list, n: int, st: dict) -> list:
    kept: list = []
    bases = _Bases(n)
    for r in rs:
        d = bases.decide(r)
        if d is None:
            if kept:
                st["lp"] = st.get("lp", 0) + 1
                status, x, basis = _lp_min(r, kept)
                d = status == "optimal" and _decides(r, _dot(r.a, x))
                if status == "optimal" and basis is not None:
                    bases.add([kept[i] for i in basis])
            else:
                d = False
        else:
            st["precheck"] = st.get("precheck", 0) + 1
        if not d:
            kept.append(r)
            bases.kept(r)
    i = 0
    while i < len(kept):
        st["lp"] = st.get("lp", 0) + 1
        if _implied(kept[i], kept[:i] + kept[i + 1:]):
            kept.pop(i)
        else:
            i += 1
    return kept


def _rebase(rs: list) -> list:
    """Make ``rs`` the base system for Chernikov's rule.  The rule (a row combining more than ``k + 1`` rows of
    the base after ``k`` eliminations is redundant) relies on every row of smaller support still being there; LP
    pruning may have removed such rows (as implied by others), so after a pruning the count restarts with the
    kept rows as the new base: each kept row gets its own support.  The histories ``h`` / ``g`` (the Motzkin
    certificates) still refer to the input rows."""
    return [FMRow(r.a, r.beta, r.strict, r.h, r.g, frozenset((i,))) for i, r in enumerate(rs)]


def _run(sy: LinearSystem, order: list, chernikov: bool, lp_redundancy: bool) -> tuple:
    """Eliminate the variables in ``order``; returns (ineq rows, eq rows, stages, log)."""
    ineq, eqs = _initial_rows(sy)
    ineq = _dedupe([_normalise(r) for r in ineq if not _check_constant(r)])
    for r in eqs:
        if not any(r.a) and r.beta != 0:
            raise _Contradiction(r if r.beta > 0 else r.scaled(-ONE))
    eqs = [r for r in eqs if any(r.a)]
    stages: list = []
    log = [{"step": 0, "eliminated": None, "rows": len(ineq), "equations": len(eqs)}]
    k_elim = 0
    for j in order:
        if any(e.a[j] != 0 for e in eqs):
            ineq, eqs = _eliminate_equation(j, ineq, eqs, stages)
            how = "equation"
        else:
            k_elim += 1
            generated = sum(1 for r in ineq if r.a[j] > 0) * sum(1 for r in ineq if r.a[j] < 0)
            ineq = _eliminate_inequalities(j, ineq, k_elim, stages, chernikov)
            how = f"fourier-motzkin ({generated} pairs)"
        before = len(ineq)
        if lp_redundancy and len(ineq) > 1:
            pst: dict = {}
            ineq = _rebase(_lp_prune(ineq, pst))
            k_elim = 0  # Chernikov's count restarts from the pruned (equivalent) system
        log.append({"step": len(log), "eliminated": j, "how": how, "rows": len(ineq), "equations": len(eqs),
                    "generated": before, **({"lp": pst.get("lp", 0), "precheck": pst.get("precheck", 0)}
                                            if lp_redundancy and before > 1 else {})})
    return ineq, eqs, stages, log


def _certificate(row: FMRow, sy: LinearSystem) -> Motzkin:
    p, q, k = len(sy.S), len(sy.B), len(sy.C)
    yS = [row.h.get(i, ZERO) for i in range(p)]
    yB = [row.h.get(p + i, ZERO) for i in range(q)]
    yC = [row.g.get(i, ZERO) for i in range(k)]
    return Motzkin(vec(yS), vec(yB), vec(yC))


def _parse(system, kw) -> LinearSystem:
    if isinstance(system, LinearSystem):
        return system
    if isinstance(system, dict):
        return as_system(**system)
    if system is None:
        return as_system(**kw)
    raise ShapeError(f"expected a LinearSystem or a dict of blocks, got {type(system).__name__}")


def project(system=None, keep=(), chernikov: bool = True, lp_redundancy: bool = False, **kw) -> Projection:
    """Project ``system`` onto the variables ``keep`` (indices, in output order): the result's system in
    ``len(keep)`` variables is exactly ``{x_keep : exists x_rest with (x_keep, x_rest) in P}``."""
    sy = _parse(system, kw)
    keep = list(keep)
    if any(not isinstance(j, int) or not 0 <= j < sy.n for j in keep) or len(set(keep)) != len(keep):
        raise ShapeError(f"keep must list distinct variable indices in 0..{sy.n - 1}, got {keep!r}")
    order = [j for j in range(sy.n) if j not in set(keep)]
    try:
        ineq, eqs, stages, log = _run(sy, order, chernikov, lp_redundancy)
    except _Contradiction as c:
        empty = LinearSystem(len(keep), (), (), ((ZERO,) * len(keep),), (ONE,), (), ())
        return Projection(keep, empty, [c.row], [], True, _certificate(c.row, sy))

    ineq = _plain_dedupe(ineq)

    def restrict(rs):
        return tuple(tuple(r.a[j] for j in keep) for r in rs), tuple(r.beta for r in rs)

    S, s = restrict([r for r in ineq if r.strict])
    B, b = restrict([r for r in ineq if not r.strict])
    C, c = restrict(eqs)
    return Projection(keep, LinearSystem(len(keep), S, s, B, b, C, c), ineq + eqs, log, stages=stages)


def _pick(lo, lo_strict, hi, hi_strict) -> fmpq:
    """A simple rational in the interval (integers near 0 first, else the midpoint)."""
    def ok(t):
        return ((lo is None or t > lo or (t == lo and not lo_strict))
                and (hi is None or t < hi or (t == hi and not hi_strict)))

    cands = [fmpq(0)]
    if lo is not None:
        cands += [fmpq(ceil(lo)), fmpq(floor(lo) + 1)]
    if hi is not None:
        cands += [fmpq(floor(hi)), fmpq(ceil(hi) - 1)]
    for t in sorted(cands, key=abs):
        if ok(t):
            return t
    if lo is not None and hi is not None:
        t = (lo + hi) / 2
        if ok(t):
            return t
        if lo == hi and ok(lo):
            return lo
    raise ExactChiralError("internal error: empty interval during Fourier-Motzkin back-substitution")


def _back_substitute(stages: list, n: int) -> list:
    x = [None] * n
    for st in reversed(stages):
        j = st.var
        if st.kind == "eq":
            e = st.rows[0]
            rest = sum((e.a[k] * x[k] for k in range(n) if k != j and e.a[k] != 0), ZERO)
            x[j] = (e.beta - rest) / e.a[j]
            continue
        lo = hi = None
        los = his = False
        for r in st.rows:
            rest = sum((r.a[k] * x[k] for k in range(n) if k != j and r.a[k] != 0), ZERO)
            t = (r.beta - rest) / r.a[j]
            if r.a[j] > 0 and (lo is None or t > lo or (t == lo and r.strict)):
                lo, los = t, r.strict
            if r.a[j] < 0 and (hi is None or t < hi or (t == hi and r.strict)):
                hi, his = t, r.strict
        x[j] = _pick(lo, los, hi, his)
    return [ZERO if v is None else v for v in x]


def feasible(system=None, chernikov: bool = True, lp_redundancy: bool = False, **kw) -> FeasibilityResult:
    """Decide ``S x > s, B x >= b, C x = c`` by eliminating every variable.  Feasible: a witness by
    back-substitution (checked exactly); infeasible: the history of the contradictory row (a Motzkin certificate).
    ``result.stats["log"]`` has the row count after each step."""
    sy = _parse(system, kw)
    try:
        ineq, eqs, stages, log = _run(sy, list(range(sy.n))[::-1], chernikov, lp_redundancy)
    except _Contradiction as c:
        return FeasibilityResult(False, certificate=_certificate(c.row, sy), system=sy)
    x = _back_substitute(stages, sy.n)
    if sy.violated(x):
        raise ExactChiralError(f"internal error: Fourier-Motzkin witness violates {sy.violated(x)[:3]}")
    return FeasibilityResult(True, witness=vec(x), system=sy, stats={"log": log})
