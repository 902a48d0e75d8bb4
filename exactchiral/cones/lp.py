"""Exact linear programming over Q with certificates.

``solve_lp`` maximises (or minimises) ``c^T x`` subject to ``A_ub x <= b_ub``, ``A_eq x = b_eq`` and bounds, in exact
rational arithmetic (python-flint), and returns an :class:`LPResult` whose status is certified:

* ``optimal``    — a primal point ``x`` and duals ``(y_ub, y_eq, y_lower, y_upper)`` with equal objective values
  (weak duality then proves optimality);
* ``infeasible`` — a Farkas vector (:class:`Farkas`): nonnegative multipliers whose combination of the constraints
  reads ``0 <= negative``;
* ``unbounded``  — a feasible ``x`` and an improving ray ``d``.

**Dual convention** (the one of scipy's ``marginals``): in every case
``A_ub^T y_ub + A_eq^T y_eq + y_lower + y_upper = c`` and
``value = b_ub.y_ub + b_eq.y_eq + lo.y_lower + hi.y_upper``; for maximisation ``y_ub >= 0, y_upper >= 0,
y_lower <= 0``, for minimisation the signs are reversed.  A Farkas certificate always has the maximisation signs,
right-hand side 0 in place of ``c`` and ``b_ub.y_ub + b_eq.y_eq + lo.y_lower + hi.y_upper < 0``.

**Bounds**: ``bounds=None`` means every variable is free (unlike scipy, whose default is ``x >= 0``); otherwise
one ``(lo, hi)`` pair for all variables or a list of ``n`` pairs, with ``None`` (or ``±math.inf``) for "no bound".

**Algorithm.**  Equalities are eliminated exactly (``x = x0 + N z``), bounds become rows, and the remaining problem
``max c^T x, A x <= b, x free`` is solved through its dual ``min b^T y, A^T y = c, y >= 0`` by a two-phase revised
simplex whose basis has only ``n`` columns (good for many constraints in few variables).  Anti-cycling: Dantzig's
rule, switching to Bland's rule (smallest index enters, smallest index leaves on ties) after every degenerate pivot;
a cycle would consist of degenerate pivots only, all chosen by Bland's rule, which is impossible (Bland 1977).
For many rows the simplex runs inside an exact constraint-generation loop: solve on a working set ``W`` of rows,
check the answer on all rows with one flint matrix product, add violated rows, repeat.  The answer on ``W`` is
always exact and its certificate is valid for the whole problem once no row is violated (Farkas vectors of a
subsystem are Farkas vectors of the system).  Every round warm starts from the previous optimal basis (adding
primal rows adds dual columns, so it stays dual feasible): phase 1 runs at most once per problem.  A caller may
hand in a starting basis (``start``; :func:`~exactchiral.cones.systems.feasible` knows a dual feasible one in
closed form), which is used only after an exact check; the initial working set is then the rows most violated at
its vertex.  Pricing and the all-rows check are integer (fmpz) matrix products after one common-denominator split
(:class:`_RowCheck`).  The initial working set may also come from a float LP (``hint="highs"``): that is only a
hint; nothing a float says is trusted.

**Many rows in few variables** (at least :data:`~exactchiral.cones.lowdim.MIN_ROWS` inequality rows, at most
:data:`~exactchiral.cones.lowdim.MAX_VARS` variables, no equations, integer data below ``2^40``, as numpy arrays
or lists of ints): :mod:`.lowdim` solves the same problem with machine-integer exact row checks, constraint
sampling and an exact lexicographic dual simplex; same statuses, certificates and result fields.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

import heapq

from flint import fmpq, fmpq_mat, fmpz, fmpz_mat

from ..errors import InputError, NotANumberError, ShapeError
from ..numbers import Vector, to_rational
from . import lowdim
from ._linalg import ONE, ZERO, dot, from_rows, matvec, nullspace, parse_matrix, parse_vector, pivots_of, rows, \
    solve_any, vec, vecmat

__all__ = ["solve_lp", "LPResult", "Farkas", "solve_inequality_form"]

#: above this many rows the simplex runs inside the constraint-generation loop
CG_THRESHOLD = 120
#: with a start basis, the initial working set is the START_ROWS_FACTOR * n rows most violated at its vertex
START_ROWS_FACTOR = 4
#: the anti-cycling rule (Bland's rule after a degenerate pivot); always on — a switch only so that the tests can
#: show a degenerate LP that cycles without it (tests/test_lp_degenerate.py)
ANTI_CYCLING = True


@dataclass(frozen=True)
class Farkas:
    """Multipliers proving infeasibility: ``A_ub^T y_ub + A_eq^T y_eq + y_lower + y_upper = 0``,
    ``y_ub >= 0, y_upper >= 0, y_lower <= 0`` and ``b_ub.y_ub + b_eq.y_eq + lo.y_lower + hi.y_upper < 0``."""

    y_ub: Vector
    y_eq: Vector
    y_lower: Vector
    y_upper: Vector


@dataclass
class LPResult:
    """Result of :func:`solve_lp`; see the module docstring for the meaning of each certificate."""

    status: str
    x: Vector | None = None
    value: fmpq | None = None
    y_ub: Vector | None = None
    y_eq: Vector | None = None
    y_lower: Vector | None = None
    y_upper: Vector | None = None
    farkas: Farkas | None = None
    ray: Vector | None = None
    maximize: bool = True
    stats: dict = field(default_factory=dict)

    def __repr__(self) -> str:
        return f"LPResult(status={self.status!r}, value={self.value}, x={self.x})"


# ---------------------------------------------------------------------------------------------------------------
# The two-phase simplex on the dual of  max c^T x, A x <= b  (A of full column rank)
# ---------------------------------------------------------------------------------------------------------------

class _Simplex:
    """Revised simplex for ``min b^T y  s.t.  A^T y = c, y >= 0`` with ``A`` (m x n) of rank ``n >= 1``.

    Columns ``0..m-1`` are the rows of ``A``; columns ``m..m+n-1`` are phase-1 artificials ``s_k e_k`` with
    ``s_k = sign(c_k)`` (``+1`` for ``c_k = 0``).  The simplex multipliers ``pi`` of phase 2 form the primal point:
    ``A_B pi = b_B`` and the reduced costs ``b - A pi`` are the primal slacks.
    """

    def __init__(self, A: fmpq_mat, b: list, c: list, stats: dict):
        self.A, self.b, self.c = A, b, c
        self.m, self.n = A.nrows(), A.ncols()
        self.Arows = rows(A)
        self.s = [ONE if ck >= 0 else -ONE for ck in c]
        self.stats = stats
        self.check = None

    def col(self, j: int) -> list:
        if j < self.m:
            return self.Arows[j]
        k = j - self.m
        return [self.s[k] if i == k else ZERO for i in range(self.n)]

    def basis_matrix(self, basis: list) -> fmpq_mat:
        n = self.n
        cols = [self.col(j) for j in basis]
        return fmpq_mat(n, n, [cols[p][i] for i in range(n) for p in range(n)])

    def _pricing(self, pi: list, phase: int) -> tuple:
        """Reduced costs of all columns at ``pi``, as integers ``e_j`` with ``e_j = -K * red_j`` for one common
        factor ``K > 0`` (so ``red_j < 0`` iff ``e_j > 0``, and larger ``e_j`` means more negative ``red_j``).
        Phase 2: ``red = b - A pi`` (``e`` is the :class:`_RowCheck` excess); phase 1: ``red = -A pi`` for the
        rows and ``1 - s_k pi_k`` for the artificials."""
        if self.check is None:
            self.check = _RowCheck(self.A, self.b)
        ch = self.check
        D = fmpz(1)
        for v in pi:
            if v.q != 1:
                D = D * v.q // D.gcd(v.q)
        pz = [v.p * (D // v.q) for v in pi]
        e = ch.N * fmpz_mat(self.n, 1, pz)
        if phase == 2:
            e = e * ch.db - ch.bN * (ch.dA * D)
            return e.entries(), D
        # phase 1: e_j = dA D (A pi)_j for rows; artificial k: -dA D (1 - s_k pi_k) = dA (s_k p_k - D)
        return e.entries() + [ch.dA * (pk if sk > 0 else -pk) - ch.dA * D for pk, sk in zip(pz, self.s)], D

    def run(self, basis: list, phase: int) -> tuple:
        """Pivot until optimal; returns ``("optimal", basis, pi)`` or ``("unbounded", basis, ray_y)``."""
        m, n = self.m, self.n
        degenerate = False
        cvec = fmpq_mat(n, 1, self.c)
        while True:
            self.stats["pivots"] = self.stats.get("pivots", 0) + 1
            B = self.basis_matrix(basis)
            cost = [self.cost(j, phase) for j in basis]
            pi = B.transpose().solve(fmpq_mat(n, 1, cost)).entries()
            e, _ = self._pricing(pi, phase)
            inb = set(basis)
            enter = None
            if degenerate and ANTI_CYCLING:  # Bland: smallest index with negative reduced cost
                for j, r in enumerate(e):
                    if r > 0 and j not in inb:
                        enter = j
                        break
            else:  # Dantzig: most negative reduced cost
                best = 0
                for j, r in enumerate(e):
                    if r > best and j not in inb:
                        best, enter = r, j
            if enter is None:
                return "optimal", basis, pi
            u = B.solve(fmpq_mat(n, 1, self.col(enter))).entries()
            yB = B.solve(cvec).entries()
            leave, ratio = None, None
            for p in range(n):
                if u[p] > 0:
                    t = yB[p] / u[p]
                    if ratio is None or t < ratio or (t == ratio and basis[p] < basis[leave]):
                        leave, ratio = p, t
            if leave is None:  # the dual is unbounded along y_enter = 1, y_B = -u
                ray = [ZERO] * (m + n)
                ray[enter] = ONE
                for p in range(n):
                    ray[basis[p]] -= u[p]
                return "unbounded", basis, ray[:m]
            degenerate = ratio == 0
            basis = basis[:leave] + [enter] + basis[leave + 1:]

    def cost(self, j: int, phase: int) -> fmpq:
        if phase == 1:
            return ONE if j >= self.m else ZERO
        return self.b[j] if j < self.m else ZERO

    def basic_values(self, basis: list) -> list:
        return self.basis_matrix(basis).solve(fmpq_mat(self.n, 1, self.c)).entries()

    def drive_out_artificials(self, basis: list) -> list:
        """Pivot every (zero-level) artificial out of a phase-1 optimal basis (possible as rank A = n)."""
        m, n = self.m, self.n
        basis = list(basis)
        for p in range(n):
            if basis[p] < m:
                continue
            B = self.basis_matrix(basis)
            e = [ONE if i == p else ZERO for i in range(n)]
            w = B.transpose().solve(fmpq_mat(n, 1, e)).entries()  # row p of B^{-1}
            Aw = matvec(self.A, w)
            inb = set(basis)
            j = next(j for j in range(m) if Aw[j] != 0 and j not in inb)
            basis[p] = j
        return basis


def _simplex_full_rank(A: fmpq_mat, b: list, c: list, stats: dict, start: list | None = None) -> tuple:
    """Solve ``max c^T x, A x <= b`` for ``A`` of full column rank ``n >= 1``.

    Returns ``("optimal", x, y)``, ``("infeasible", farkas_y)`` or ``("unbounded", x, d)``.  ``start`` is an
    optional basis (n row indices) that is used when it is dual feasible (A_B^T y = c has a solution y >= 0).
    """
    S = _Simplex(A, b, c, stats)
    m, n = S.m, S.n
    basis = None
    if start is not None and len(set(start)) == n:
        B = S.basis_matrix(list(start))
        if B.det() != 0 and all(v >= 0 for v in S.basic_values(list(start))):
            basis = list(start)
            stats["warm_start"] = True
    if basis is None:
        status, basis, pi = S.run(list(range(m, m + n)), phase=1)
        if dot(c, pi) > 0:  # phase-1 optimum c^T pi > 0: the dual is infeasible, pi is a ray of the primal
            d = pi
            feas = _simplex_full_rank(A, b, [ZERO] * n, stats)
            if feas[0] == "infeasible":
                return feas
            return "unbounded", feas[1], d
        basis = S.drive_out_artificials(basis)
    status, basis, out = S.run(basis, phase=2)
    if status == "unbounded":
        return "infeasible", out
    y = [ZERO] * m
    for p, v in zip(basis, S.basic_values(basis)):
        y[p] = v
    stats["basis"] = list(basis)  # row indices of the optimal basis (a warm start for the next round)
    return "optimal", out, y


# ---------------------------------------------------------------------------------------------------------------
# max c^T x, A x <= b, x free: rank reduction and constraint generation
# ---------------------------------------------------------------------------------------------------------------

def _core(A: fmpq_mat, b: list, c: list, stats: dict, start: list | None = None) -> tuple:
    """``max c^T x  s.t.  A x <= b`` for any ``A``; same return values as :func:`_simplex_full_rank`."""
    m, n = A.nrows(), A.ncols()
    if start is not None and len(set(start)) == n == len(start) and _nonsingular(A, start):
        J = list(range(n))  # rows ``start`` already have full rank n: no rref of the whole of A needed
    else:
        J = pivots_of(A)
    ray = None
    if len(J) < n:
        for v in nullspace(A):
            cv = dot(c, v)
            if cv != 0:
                ray = v if cv > 0 else [-t for t in v]
                break
    if not J:  # A = 0 (or no rows): feasible iff b >= 0
        for i, bi in enumerate(b):
            if bi < 0:
                return "infeasible", [ONE if k == i else ZERO for k in range(m)]
        if ray is not None:
            return "unbounded", [ZERO] * n, ray
        return "optimal", [ZERO] * n, [ZERO] * m
    AJ = A if len(J) == n else from_rows([[r[j] for j in J] for r in rows(A)], len(J))
    cJ = [ZERO] * len(J) if ray is not None else [c[j] for j in J]
    stats.pop("basis", None)
    res = _simplex_full_rank(AJ, b, cJ, stats, start if len(J) == n and ray is None else None)
    if len(J) < n or ray is not None:
        stats.pop("basis", None)
    if res[0] == "infeasible":
        return res

    def embed(w):
        x = [ZERO] * n
        for j, wj in zip(J, w):
            x[j] = wj
        return x

    if ray is not None:
        return "unbounded", embed(res[1]), ray
    if res[0] == "unbounded":
        return "unbounded", embed(res[1]), embed(res[2])
    return "optimal", embed(res[1]), res[2]


def _initial_rows(A: fmpq_mat, b: list, c: list, hint: str | None, stats: dict) -> tuple:
    """Initial working set (and, when the float hint gives one, a candidate optimal basis)."""
    m, n = A.nrows(), A.ncols()
    if hint == "highs":
        guess = _highs_guess(A, b, c)
        if guess is not None:
            stats["hint"] = "highs"
            return guess
    stats["hint"] = "none"
    rng = random.Random(m * 1000003 + n)
    k = min(m, max(4 * n, int(3 * n * math.sqrt(m) ** 0.5)))
    return sorted(rng.sample(range(m), k)), None


def _highs_guess(A: fmpq_mat, b: list, c: list):
    """Rows that HiGHS (float) believes active at an optimum, or ``None``.  A hint only."""
    import numpy as np

    from ..optional import optional_module

    opt = optional_module("scipy.optimize")
    if opt is None:  # scipy is optional: no hint, the exact method still answers
        return None
    linprog = opt.linprog
    m, n = A.nrows(), A.ncols()
    try:
        Af = np.array([float(v) for v in A.entries()], dtype=float).reshape(m, n)
        bf = np.array([float(v) for v in b], dtype=float)
        cf = np.array([float(v) for v in c], dtype=float)
    except (OverflowError, ValueError):
        return None
    if not (np.all(np.isfinite(Af)) and np.all(np.isfinite(bf)) and np.all(np.isfinite(cf))):
        return None
    res = linprog(-cf, A_ub=Af, b_ub=bf, bounds=[(None, None)] * n, method="highs")
    if res.status != 0 or res.x is None:
        return None
    duals = -np.asarray(res.ineqlin.marginals)
    slack = bf - Af @ res.x
    order = np.lexsort((slack, -np.abs(duals)))
    start = [int(i) for i in order[:n]]
    W = set(start) | {int(i) for i in np.argsort(slack)[:2 * n]}
    return sorted(W), start


class _RowCheck:
    """Exact check of ``A x <= b`` on all rows at once, in integers: with ``A = N / d_A`` and ``b = b_N / d_b``
    (flint's common-denominator split) and ``x = p / D`` (``D > 0``), row ``i`` is violated iff
    ``e_i = d_b (N p)_i - d_A D (b_N)_i > 0``.  ``e_i`` is ``d_A d_b D (A_i x - b_i)``, one positive factor for
    all rows, so it also ranks the violations exactly.  (fmpz products avoid most of the cost of fmpq.)"""

    def __init__(self, A: fmpq_mat, b: list):
        self.m, self.n = A.nrows(), A.ncols()
        self.N, self.dA = A.numer_denom()
        self.bN, self.db = fmpq_mat(self.m, 1, b).numer_denom()

    def violated(self, x: list, homogeneous: bool = False) -> list:
        """``(e_i, i)`` for the violated rows (``homogeneous``: test ``A x <= 0`` instead of ``A x <= b``)."""
        D = fmpz(1)
        for v in x:
            D = D * v.q // D.gcd(v.q) if v.q != 1 else D
        p = fmpz_mat(self.n, 1, [v.p * (D // v.q) for v in x])
        e = self.N * p
        if not homogeneous:
            e = e * self.db - self.bN * (self.dA * D)
        return [(v, i) for i, v in enumerate(e.entries()) if v > 0]


def _nonsingular(A: fmpq_mat, idx: list) -> bool:
    n = A.ncols()
    return fmpq_mat(n, n, [A[i, j] for i in idx for j in range(n)]).det() != 0


def _solve_ineq(A: fmpq_mat, b: list, c: list, hint: str | None, stats: dict, start: list | None = None) -> tuple:
    """``max c^T x, A x <= b`` (x free) by exact constraint generation around :func:`_core`.

    ``start``: optional row indices of a basis of ``A`` that the caller believes dual feasible (``A_B^T y = c``
    with ``y >= 0``); :func:`_simplex_full_rank` checks it exactly and ignores it otherwise.  Every round warm
    starts from the previous round's optimal basis, which stays dual feasible when rows are added (adding primal
    rows adds dual columns), so phase 1 runs at most once.
    """
    m, n = A.nrows(), A.ncols()
    if m <= CG_THRESHOLD:
        return _core(A, b, c, stats, start)
    if hint is not None:
        W, hstart = _initial_rows(A, b, c, hint, stats)
        if start is None or hstart is not None:
            start = hstart
    else:
        W = _start_rows(A, b, start, stats)
    if start is not None:
        W = sorted(set(W) | set(start))
    check = _RowCheck(A, b)
    batch = max(2 * n, 8)
    stats["rounds"] = 0
    while True:
        stats["rounds"] += 1
        AW = fmpq_mat(len(W), n, [A[i, j] for i in W for j in range(n)])
        pos = {i: p for p, i in enumerate(W)}
        st = [pos[i] for i in start] if start is not None and all(i in pos for i in start) else None
        res = _core(AW, [b[i] for i in W], c, stats, st)
        basis = stats.pop("basis", None)
        start = [W[p] for p in basis] if basis is not None else None
        if res[0] == "infeasible":
            y = [ZERO] * m
            for i, v in zip(W, res[1]):
                y[i] = v
            return "infeasible", y
        viol = check.violated(res[1])
        if res[0] == "unbounded":
            viol += check.violated(res[2], homogeneous=True)
        if not viol:
            if res[0] == "unbounded":
                return res
            y = [ZERO] * m
            for i, v in zip(W, res[2]):
                y[i] = v
            if start is not None:
                stats["basis"] = start
            return "optimal", res[1], y
        new = {i for _, i in heapq.nlargest(batch, viol)}
        W = sorted(set(W) | new)
        stats["working_rows"] = len(W)


def _start_rows(A: fmpq_mat, b: list, start: list | None, stats: dict) -> list:
    """Initial working set without a float hint: with a start basis, the rows most violated at its vertex
    (one flint product), otherwise a random sample."""
    m, n = A.nrows(), A.ncols()
    k = min(m, max(4 * n, int(3 * n * math.sqrt(m) ** 0.5)))
    if start is not None and len(set(start)) == n == len(start) and _nonsingular(A, start):
        stats["hint"] = "start-vertex"
        AB = fmpq_mat(n, n, [A[i, j] for i in start for j in range(n)])
        x = AB.solve(fmpq_mat(n, 1, [b[i] for i in start])).entries()
        viol = _RowCheck(A, b).violated(x)
        return sorted({i for _, i in heapq.nlargest(START_ROWS_FACTOR * n, viol)})
    stats["hint"] = "none"
    rng = random.Random(m * 1000003 + n)
    return sorted(rng.sample(range(m), k))


def solve_inequality_form(A, b, c, hint: str | None = "auto") -> tuple:
    """``max c^T x  s.t.  A x <= b`` with ``x`` free, on flint inputs; returns the raw tuple
    ``("optimal", x, y)`` / ``("infeasible", y)`` / ``("unbounded", x, d)`` (lists of ``fmpq``)."""
    stats: dict = {}
    return _solve_ineq(A, b, c, _resolve_hint(hint, A.nrows()), stats)


def _resolve_hint(hint, m: int):
    """``None`` (pure exact) or ``"highs"``.  ``"auto"`` is the pure exact path: measured (benchmarks/lp.py), the
    exact constraint-generation loop from a random working set beats calling HiGHS for a starting set."""
    if hint not in ("auto", None, "highs"):
        raise InputError(f"hint must be 'auto', 'highs' or None, got {hint!r}")
    if hint == "auto" or m <= CG_THRESHOLD:
        return None
    return hint


# ---------------------------------------------------------------------------------------------------------------
# The user-facing LP
# ---------------------------------------------------------------------------------------------------------------

def _parse_bound(v, name: str):
    if v is None:
        return None
    if isinstance(v, float) and math.isinf(v):
        return None
    try:
        return to_rational(v)
    except NotANumberError as e:  # name the bound: "bounds[2][0]: string 'x' is not a number ..."
        raise NotANumberError(f"{name}: {e}") from None


def _parse_bounds(bounds, n: int) -> tuple:
    """Lists ``lo`` and ``hi`` of length n with ``None`` for a missing bound; ``None`` means all free."""
    if bounds is None:
        return [None] * n, [None] * n
    if isinstance(bounds, tuple) and len(bounds) == 2 and not isinstance(bounds[0], (list, tuple)):
        pairs = [bounds] * n
    else:
        pairs = list(bounds)
        if len(pairs) != n:
            raise ShapeError(f"bounds has {len(pairs)} pairs, expected one (lo, hi) pair per variable ({n})")
    lo, hi = [], []
    for j, p in enumerate(pairs):
        if p is None:
            p = (None, None)
        if not isinstance(p, (list, tuple)) or len(p) != 2:
            raise ShapeError(f"bounds[{j}] = {p!r} is not a (lo, hi) pair")
        lo.append(_parse_bound(p[0], f"bounds[{j}][0]"))
        hi.append(_parse_bound(p[1], f"bounds[{j}][1]"))
        if lo[-1] is not None and hi[-1] is not None and lo[-1] > hi[-1]:
            pass  # an empty interval is simply an infeasible problem; the Farkas certificate shows it
    return lo, hi


def solve_lp(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, bounds=None, maximize: bool = True,
             hint: str | None = "auto") -> LPResult:
    """Solve ``max`` (or ``min`` with ``maximize=False``) ``c^T x`` s.t. ``A_ub x <= b_ub``, ``A_eq x = b_eq``,
    ``lo <= x <= hi`` exactly.  Inputs: anything :func:`~exactchiral.numbers.to_rational` accepts, as nested lists,
    numpy arrays or :class:`~exactchiral.numbers.Matrix`.  ``bounds=None``: all variables free.  ``hint``:
    ``"auto"`` or ``None`` (pure exact), or ``"highs"`` (a float HiGHS guess of the active rows seeds the
    working set on large problems; needs scipy).  The result never depends on the hint, only the running time does.
    """
    cq = parse_vector(c, "c")
    n = len(cq)
    if n == 0:
        raise ShapeError("c is empty: the LP needs at least one variable")
    if lowdim.applicable(A_ub, A_eq, n):  # many rows, few variables, small integers: the large-m path
        lo, hi = _parse_bounds(bounds, n)
        R = lowdim.integer_rows(A_ub, b_ub, lo, hi, n)
        if R is not None:
            h = _resolve_hint(hint, R.m)
            return _solve_lowdim(R, cq, lo, hi, maximize, h, {})
    Aub = parse_matrix(A_ub, "A_ub", n)
    Aeq = parse_matrix(A_eq, "A_eq", n)
    bub = parse_vector(b_ub, "b_ub", Aub.nrows(), default_zero=A_ub is None)
    beq = parse_vector(b_eq, "b_eq", Aeq.nrows(), default_zero=A_eq is None)
    if (A_ub is None) != (b_ub is None) and Aub.nrows() > 0:
        raise ShapeError("A_ub and b_ub must be given together")
    if (A_eq is None) != (b_eq is None) and Aeq.nrows() > 0:
        raise ShapeError("A_eq and b_eq must be given together")
    lo, hi = _parse_bounds(bounds, n)
    sgn = ONE if maximize else -ONE
    stats: dict = {}
    raw = _solve_general(Aub, bub, Aeq, beq, lo, hi, [sgn * v for v in cq], hint, stats)
    return _package(raw, cq, Aub.nrows(), maximize, stats)


def _solve_lowdim(R, c: list, lo: list, hi: list, maximize: bool, hint, stats: dict) -> LPResult:
    """The large-m path (:mod:`.lowdim`): same certificates, packaged as :func:`_solve_general`'s."""
    n = len(c)
    sgn = ONE if maximize else -ONE
    m_ub = R.m - len(R.fixed)
    brow = [(kind, j, None, None) for kind, j in R.bounds]  # what _split_multipliers reads of _bound_rows
    res = lowdim.solve_rows(R, [sgn * v for v in c], stats, hint)
    if res[0] == "infeasible":
        raw = {"status": "infeasible", "y": lowdim.lift_multipliers(R, res[1]), "y_eq": [], "brow": brow}
    elif res[0] == "unbounded":
        raw = {"status": "unbounded", "x": list(res[1]), "ray": list(res[2]), "brow": brow}
    else:
        raw = {"status": "optimal", "x": list(res[1]), "y": lowdim.lift_multipliers(R, res[2]), "y_eq": [],
               "brow": brow}
    return _package(raw, c, m_ub, maximize, stats)


def _bound_rows(lo: list, hi: list, n: int) -> list:
    """The bound rows ``(kind, j, row, rhs)``: ``-x_j <= -lo_j`` for each finite lower bound, then ``x_j <= hi_j``."""
    brow = []
    for j in range(n):
        if lo[j] is not None:
            brow.append(("lo", j, [(-ONE if k == j else ZERO) for k in range(n)], -lo[j]))
    for j in range(n):
        if hi[j] is not None:
            brow.append(("hi", j, [(ONE if k == j else ZERO) for k in range(n)], hi[j]))
    return brow


def _solve_general(Aub, bub, Aeq, beq, lo, hi, c, hint, stats, start=None) -> dict:
    """Maximise ``c^T x``; returns a dict with the status and the multipliers of every original constraint.
    ``start``: optional basis (indices into the rows A_ub, then lower bounds, then upper bounds, in variable
    order) believed dual feasible; a hint only (checked exactly), used when there are no equations."""
    n = len(c)
    m_ub, m_eq = Aub.nrows(), Aeq.nrows()
    # inequality rows: A_ub, then -x_j <= -lo_j, then x_j <= hi_j
    brow = _bound_rows(lo, hi, n)
    b = list(bub) + [v for _, _, _, v in brow]
    m = m_ub + len(brow)
    # eliminate equalities: x = x0 + N z
    x0 = solve_any(Aeq, beq) if m_eq else [ZERO] * n
    if x0 is None:
        for v in nullspace(Aeq.transpose()):  # v^T A_eq = 0 with v.b_eq != 0
            s = dot(v, beq)
            if s != 0:
                return {"status": "infeasible", "y": [ZERO] * m, "y_eq": [t / (-s) for t in v], "brow": brow}
    N = nullspace(Aeq) if m_eq else [[ONE if i == j else ZERO for i in range(n)] for j in range(n)]
    k = len(N)
    Afull = Aub if not brow else fmpq_mat(m, n, Aub.entries() + [x for _, _, r, _ in brow for x in r])
    if m_eq == 0:
        Ared = Afull
    elif k:
        Ared = Afull * fmpq_mat(n, k, [v[i] for i in range(n) for v in N])
    else:
        Ared = fmpq_mat(m, 0)
    bred = b if m_eq == 0 else [bi - ai for bi, ai in zip(b, matvec(Afull, x0))]
    cred = list(c) if m_eq == 0 else [dot(c, v) for v in N]

    def lift(z):
        if m_eq == 0:
            return list(z)
        return [x0[i] + sum((zj * v[i] for zj, v in zip(z, N)), ZERO) for i in range(n)]

    def lift_dir(z):
        if m_eq == 0:
            return list(z)
        return [sum((zj * v[i] for zj, v in zip(z, N)), ZERO) for i in range(n)]

    def eq_mult(y, target):  # solve A_eq^T y_eq = target - A^T y
        if m_eq == 0:
            return []
        rhs = [t - s for t, s in zip(target, vecmat(y, Afull) if m else [ZERO] * n)]
        ye = solve_any(Aeq.transpose(), rhs)
        if ye is None:  # cannot happen: target - A^T y is orthogonal to ker A_eq
            raise AssertionError("internal error: equality multipliers do not exist")
        return ye

    res = _solve_ineq(Ared, bred, cred, _resolve_hint(hint, m), stats, start if m_eq == 0 else None)
    if res[0] == "infeasible":
        y = res[1]
        return {"status": "infeasible", "y": y, "y_eq": eq_mult(y, [ZERO] * n), "brow": brow}
    if res[0] == "unbounded":
        return {"status": "unbounded", "x": lift(res[1]), "ray": lift_dir(res[2]), "brow": brow}
    y = res[2]
    return {"status": "optimal", "x": lift(res[1]), "y": y, "y_eq": eq_mult(y, c), "brow": brow}


def _split_multipliers(y: list, m_ub: int, brow: list, n: int) -> tuple:
    y_ub = y[:m_ub]
    ylo, yhi = [ZERO] * n, [ZERO] * n
    for (kind, j, _, _), v in zip(brow, y[m_ub:]):
        if kind == "lo":
            ylo[j] = -v
        else:
            yhi[j] = v
    return y_ub, ylo, yhi


def _package(raw, c, m_ub: int, maximize, stats) -> LPResult:
    n = len(c)
    st = raw["status"]
    if st == "infeasible":
        y_ub, ylo, yhi = _split_multipliers(raw["y"], m_ub, raw["brow"], n)
        return LPResult("infeasible", farkas=Farkas(vec(y_ub), vec(raw["y_eq"]), vec(ylo), vec(yhi)),
                        maximize=maximize, stats=stats)
    if st == "unbounded":
        return LPResult("unbounded", x=vec(raw["x"]), ray=vec(raw["ray"]), maximize=maximize, stats=stats)
    x = raw["x"]
    y_ub, ylo, yhi = _split_multipliers(raw["y"], m_ub, raw["brow"], n)
    y_eq = raw["y_eq"]
    if not maximize:
        y_ub, y_eq, ylo, yhi = ([-v for v in t] for t in (y_ub, y_eq, ylo, yhi))
    return LPResult("optimal", x=vec(x), value=dot(c, x), y_ub=vec(y_ub), y_eq=vec(y_eq), y_lower=vec(ylo),
                    y_upper=vec(yhi), maximize=maximize, stats=stats)
