"""Exact LP in low dimension with many rows: ``max c^T x  s.t.  A x <= b`` (``x`` free) for ``m`` rows in
``n <= MAX_VARS`` variables, ``m`` up to millions.

This is the large-``m`` path of :func:`~exactchiral.cones.lp.solve_lp`.  Its answers are the same kind of certified
answer as the general path (same statuses, same certificates, same :class:`~exactchiral.cones.lp.LPResult`
fields); only the work is organised for ``m >> n``.

**Rows as machine integers.**  The problem is stored once as an ``m x (n + 1)`` ``int64`` matrix
``M = [A | -b]`` (:class:`IntegerRows`): integer inputs (numpy integer arrays, lists of Python ints, numpy float
arrays whose entries are integers) with every ``|M_ij| < 2^MAX_ENTRY_BITS``.  Anything else (fractions, huge
integers, non-integral floats) is left to the general path of ``lp.py``.  ``A x <= b`` at a rational point
``x = p / D`` (``p`` integer, ``D > 0``) reads ``M z <= 0`` with ``z = (p, D)``; a ray ``d`` reads
``M_A d' <= 0`` for the integer multiple ``d'`` of ``d``.

**Exact signs of M z in int64** (:func:`exact_signs`).  The entries of ``z`` are Python integers of any size.
Split ``|z_j| = sum_k l_jk 2^(L k)`` into ``K`` limbs ``0 <= l_jk < 2^L`` and put the sign of ``z_j`` on its limbs
(``Z_jk = sgn(z_j) l_jk``), so that ``(M z)_i = sum_k 2^(L k) E_ik`` with ``E = M Z`` computed in ``int64``.  With
``|M_ij| < 2^a`` (``a`` the bit length of ``max |M|``), ``q = ceil(log2 (n + 1))`` and ``L = 61 - a - q``, every
``|E_ik| < (n + 1) 2^a 2^L <= 2^61``: the ``int64`` products and sums cannot overflow, so ``E`` is exact.  Then
carry from the lowest limb up: ``t_k = E_k + c_k``, ``r_k = t_k mod 2^L`` in ``[0, 2^L)``, ``c_(k+1) =
floor(t_k / 2^L)`` (arithmetic shift), ``c_0 = 0``.  By induction ``|c_k| <= 2^61`` and ``|t_k| < 2^62`` (for
``L >= 2``), again no overflow, and ``(M z)_i = sum_k r_k 2^(L k) + c_K 2^(L K)`` with
``0 <= sum_k r_k 2^(L k) <= 2^(L K) - 1``.  Hence ``(M z)_i > 0`` iff ``c_K >= 1``, or ``c_K = 0`` and some
``r_k != 0``; ``(M z)_i < 0`` iff ``c_K <= -1``; ``(M z)_i = 0`` iff ``c_K = 0`` and every ``r_k = 0``.  No
float is involved: this is integer arithmetic with a proved range.

**The exact simplex** (:class:`_DualSimplex`).  A simplex on the dual ``min b^T y, A^T y = c, y >= 0`` from a
dual feasible basis ``B`` of ``n`` rows, keeping the primal vertex ``x = A_B^(-1) b_B``: an exactly violated row
enters, the ratio test is exact (the basis kept fraction-free as ``det A_B`` and the integer adjugate, updated by
one exact rank-one step per pivot: :class:`_Adjugate`), and ties are broken by the lexicographic rule, which
rules out cycling whatever row enters.  The start: the bound rows when they form a dual feasible basis
(:func:`_bound_start`: ``x_j <= hi_j`` for ``c_j > 0``, ``-x_j <= -lo_j`` for ``c_j < 0``, either for ``c_j = 0``),
otherwise (and whenever a proposed basis fails its exact check) the two-phase revised simplex of
:mod:`~exactchiral.cones.lp` on the working set, whose optimal basis then warm starts the next rounds.

**Clarkson-style constraint sampling** (:func:`solve_rows`).  Up to ``FULL_ROWS`` rows the working set ``W`` is
every row.  Beyond, ``W`` starts as the bound rows plus a seeded random sample of ``SAMPLE_FACTOR n m^(1/4)`` rows;
each round solves ``max c^T x, A_W x <= b_W`` exactly, warm started from the previous round's optimal basis
(adding rows to the primal adds columns to the dual: that basis stays dual feasible), and up to ``ADD_FACTOR n``
rows that the round's answer violates exactly enter ``W``; the loop ends when no row is violated.  The answer on
``W`` is exact and its certificate holds for all rows then: an optimal dual ``y_W >= 0`` with ``A_W^T y_W = c``
and ``b_W . y_W = c^T x``, extended by zeros, is a dual of the whole problem; a Farkas vector of a subsystem is one
of the system; a feasible point and an improving ray are checked on all rows.

**Floats are hints only.**  Float residuals per unit row norm (:attr:`IntegerRows.normalized`) choose *which*
exactly violated row enters the basis and which enter ``W``; every candidate is confirmed exactly before it is
used, and "no row is violated" is only ever concluded by :func:`exact_signs` on every row.  A float that misses a
violation, or calls a satisfied row violated, costs an exact check, never a wrong answer (the counters
``float_missed`` and ``float_false_alarms`` in the result's ``stats`` say how often it happened).  Optionally
(``hint="highs"``, used only when the bound rows give no start) HiGHS on the working set proposes a starting
basis, used only if it is exactly nonsingular and dual feasible.
"""

from __future__ import annotations

import math
from itertools import chain
from operator import mul

import numpy as np
from flint import fmpq, fmpq_mat, fmpz, fmpz_mat

from ._linalg import ONE, ZERO

__all__ = ["IntegerRows", "exact_signs", "solve_rows", "integer_rows", "MIN_ROWS", "MAX_VARS"]

#: the large-m path is taken from this many inequality rows on (below it the general path of lp.py is used)
MIN_ROWS = 1000
#: ... and for at most this many variables
MAX_VARS = 12
#: entries of M = [A | -b] must be below 2^MAX_ENTRY_BITS in absolute value (so that the limbs have >= 17 bits)
MAX_ENTRY_BITS = 40
LIMIT = 1 << MAX_ENTRY_BITS
#: initial sample: SAMPLE_FACTOR * n * m^(1/4) random rows (plus the bound rows)
SAMPLE_FACTOR = 3
#: rows entering the working set per round: at most ADD_FACTOR * n (the most violated by the float ranking)
ADD_FACTOR = 2
#: up to this many rows the working set is every row (no constraint-sampling rounds)
FULL_ROWS = 3000
#: a float residual per unit row norm above FLOAT_VIOLATION (1 + |x|_max) makes a row the candidate to enter the
#: basis (then checked exactly)
FLOAT_VIOLATION = 1e-12
#: ... and above FLOAT_CANDIDATE a candidate to enter the working set; CANDIDATE_FACTOR * k of them are checked
FLOAT_CANDIDATE = 1e-9
CANDIDATE_FACTOR = 4


class IntegerRows:
    """The rows ``A x <= b`` as ``M = [A | -b]`` (``int64``, ``m x (n + 1)``), with exact positive integer row
    scales: original row ``i`` is ``M_i / scale_i`` (``scale`` is ``None`` when every scale is 1).

    ``bits`` is the bit length of ``max |M_ij|`` (``< MAX_ENTRY_BITS``); ``fixed`` are row indices that always
    belong to the working set (the bound rows)."""

    def __init__(self, M: np.ndarray, scale: list | None = None, fixed: list | None = None,
                 bits: int | None = None):
        self.M = M
        self.m, self.n = M.shape[0], M.shape[1] - 1
        self.scale = scale
        self.fixed = list(fixed or [])
        self.bits = bits if bits is not None else (int(np.abs(M).max()).bit_length() if M.size else 0)
        self._float = None
        self._rows: dict = {}
        self.bounds: dict = {}  # ("lo" | "hi", j) -> row index of that bound row

    def row(self, i: int) -> list:
        """Row ``i`` of ``M`` as Python ints (cached)."""
        r = self._rows.get(i)
        if r is None:
            r = self._rows[i] = self.M[i].tolist()
        return r

    @property
    def normalized(self) -> tuple:
        """``((A / |A_i|)^T, -b / |A_i|)`` in float64 (the transpose C-contiguous, ``n x m``; zero rows divided by
        1): float residuals per unit row norm are ``x^T AnT + bn``.  For the ranking hints only."""
        if self._float is None:
            A = self.M[:, :self.n].T.astype(np.float64, order="C")
            nr = np.sqrt(np.einsum("ji,ji->i", A, A))
            nr[nr == 0] = 1.0
            inv = 1.0 / nr
            A *= inv
            self._float = (A, self.M[:, self.n] * inv)
        return self._float

    def exact_rows(self, idx: list) -> tuple:
        """``(A_W, b_W)`` for the rows ``idx`` as an ``fmpq_mat`` and a list of ``fmpq`` (scaled rows)."""
        sub = self.M[idx]
        n = self.n
        A = fmpq_mat(len(idx), n, sub[:, :n].ravel().tolist())
        b = [fmpq(-int(v)) for v in sub[:, n].tolist()]
        return A, b


def _as_int64(data, ncols: int | None):
    """``data`` (numpy integer / integral float array, or list of lists of Python ints) as an int64 matrix, or
    ``None`` when it is not that (the size of the entries is checked by :func:`integer_rows`)."""
    if isinstance(data, np.ndarray):
        if data.ndim != 2 or (ncols is not None and data.shape[1] != ncols):
            return None
        if data.dtype.kind == "i":
            return np.asarray(data, dtype=np.int64)
        if data.dtype.kind == "u":
            if data.size and int(data.max()) >= LIMIT:
                return None
            return data.astype(np.int64)
        if data.dtype.kind == "f":
            with np.errstate(invalid="ignore"):
                if not np.all(np.abs(data) < LIMIT) or np.any(data != np.round(data)):  # NaN fails the first
                    return None
            return data.astype(np.int64)
        return None
    if isinstance(data, list) and data and all(type(r) is list for r in data):
        if len(set(map(len, data))) != 1:
            return None
        if set(map(type, chain.from_iterable(data))) != {int}:  # bool, float, Fraction ...: the general path
            return None
        try:
            M = np.array(data, dtype=np.int64)
        except OverflowError:
            return None
        return M if ncols is None or M.shape[1] == ncols else None
    return None


def _as_int_vector(data, m: int):
    """``data`` (a 1-d numpy array or a list of Python ints, length ``m``) as an int64 vector, or ``None``."""
    if isinstance(data, np.ndarray):
        if data.ndim != 1 or data.shape[0] != m:
            return None
        M = _as_int64(data.reshape(-1, 1), 1)
        return None if M is None else M[:, 0]
    if isinstance(data, list) and len(data) == m and set(map(type, data)) <= {int}:
        try:
            return np.array(data, dtype=np.int64)
        except OverflowError:
            return None
    return None


def integer_rows(A_ub, b_ub, lo: list, hi: list, n: int):
    """:class:`IntegerRows` for ``A_ub x <= b_ub`` plus the bound rows (``-x_j <= -lo_j`` for each finite lower
    bound, then ``x_j <= hi_j``, in variable order, as in :func:`~exactchiral.cones.lp._solve_general`), or
    ``None`` when the inputs are not integers below ``2^MAX_ENTRY_BITS`` (the general path then solves the
    problem).  ``lo``, ``hi``: exact bounds (``fmpq`` or ``None``); a rational bound ``p/q`` becomes the integer
    row scaled by ``q``."""
    A = _as_int64(A_ub, n)
    if A is None:
        return None
    m0 = A.shape[0]
    b = _as_int_vector(b_ub, m0)
    if b is None:
        return None
    extra, scales, kinds = [], [], []  # bound row r: (column, sign * q, -sign * p)
    for kind, bounds, sign in (("lo", lo, -1), ("hi", hi, 1)):
        for j in range(n):
            if bounds[j] is not None:
                q, p = int(bounds[j].q), int(bounds[j].p)
                if q >= LIMIT or abs(p) >= LIMIT:  # beyond the entry size of M: the general path
                    return None
                extra.append((j, sign * q, -sign * p))
                scales.append(q)
                kinds.append((kind, j))
    M = np.empty((m0 + len(extra), n + 1), dtype=np.int64)
    M[:m0, :n] = A
    np.negative(b, out=M[:m0, n])
    if extra:
        M[m0:] = 0
        for r, (j, a, rhs) in enumerate(extra, m0):
            M[r, j] = a
            M[r, n] = rhs
    big = max(int(M.max()), -int(M.min())) if M.size else 0
    if big >= LIMIT:
        return None
    scale = [1] * m0 + scales if any(s != 1 for s in scales) else None
    R = IntegerRows(M, scale, fixed=list(range(m0, m0 + len(extra))), bits=big.bit_length())
    R.bounds = dict(zip(kinds, R.fixed))
    return R


# ---------------------------------------------------------------------------------------------------------------
# exact signs of M z
# ---------------------------------------------------------------------------------------------------------------

def exact_signs(M: np.ndarray, z: list, bits: int | None = None) -> np.ndarray:
    """``sign(M z)`` (``int8`` array of -1, 0, 1) exactly, for an ``int64`` matrix ``M`` (``m x k``) and Python
    integers ``z`` (any size), by the limb split proved in the module docstring.  ``bits``: the bit length of
    ``max |M|`` if known."""
    m, k = M.shape
    if len(z) != k:
        raise ValueError(f"z has {len(z)} entries, M has {k} columns")
    if bits is None:
        bits = int(np.abs(M).max()).bit_length() if M.size else 0
    L = 61 - bits - (k - 1).bit_length()
    if L < 2:
        raise ValueError("entries of M too large for the int64 limb split")
    mask = (1 << L) - 1
    top = max((abs(v).bit_length() for v in z), default=0)
    K = max(1, -(-top // L))
    if K == 1:  # |z_j| < 2^L: z is its own single limb
        return np.sign(M @ np.array([int(v) for v in z], dtype=np.int64)).astype(np.int8)
    Z = np.zeros((k, K), dtype=np.int64)
    for j, v in enumerate(z):
        s, a = (-1 if v < 0 else 1), abs(int(v))
        for t in range(K):
            Z[j, t] = s * ((a >> (L * t)) & mask)
    carry = np.zeros(m, dtype=np.int64)
    nonzero = np.zeros(m, dtype=bool)
    for t in range(K):
        tt = M @ Z[:, t]
        tt += carry
        nonzero |= (tt & mask) != 0
        carry = tt >> L
    out = np.sign(carry).astype(np.int8)
    out[(carry == 0) & nonzero] = 1
    return out


def _scaled_integers(x: list) -> tuple:
    """``(p, D)``: Python integers with ``x = p / D`` and ``D > 0`` (``D`` the lcm of the denominators)."""
    D = fmpz(1)
    for v in x:
        if v.q != 1:
            D = D * v.q // D.gcd(v.q)
    return [int(v.p * (D // v.q)) for v in x], int(D)


# ---------------------------------------------------------------------------------------------------------------
# the constraint-sampling loop
# ---------------------------------------------------------------------------------------------------------------

def _float_point(x: list):
    """The rational point ``x`` in float64, or ``None`` when an entry is beyond +-1e300 (then the float residuals
    of the normalised rows, at most ``n |x|_max + 1`` in size, could overflow).  A hint only."""
    try:
        xf = [float(v) for v in x]
    except OverflowError:
        return None
    if not all(-1e300 < v < 1e300 for v in xf):
        return None
    return np.array(xf)


def _float_violations(R: IntegerRows, x: list, homogeneous: bool) -> np.ndarray:
    """Float residuals per unit row norm of ``A x - b`` (``A x`` when ``homogeneous``); a ranking hint only."""
    xf = _float_point(x)
    if xf is None:
        return np.zeros(R.m)
    AnT, bn = R.normalized
    r = xf @ AnT
    if not homogeneous:
        r += bn
    return r


def _exact_violated(R: IntegerRows, x: list, homogeneous: bool, rows: np.ndarray | None = None) -> np.ndarray:
    """Positions (in ``rows``, default all rows) of the rows that ``x`` violates, exactly (``A_i x > b_i``;
    ``A_i x > 0`` when ``homogeneous``)."""
    p, D = _scaled_integers(x)
    M = R.M if rows is None else R.M[rows]
    if homogeneous:
        s = exact_signs(M[:, :R.n], p, R.bits)
    else:
        s = exact_signs(M, p + [D], R.bits)
    return np.flatnonzero(s > 0)


def _pick(score: np.ndarray, candidates: np.ndarray, k: int) -> list:
    """The ``k`` candidates with the largest score."""
    if len(candidates) <= k:
        return candidates.tolist()
    part = np.argpartition(-score[candidates], k - 1)[:k]
    return candidates[part].tolist()


def _violators(R: IntegerRows, res: tuple, inW: np.ndarray, k: int, stats: dict) -> list:
    """Rows outside ``W`` that the round's answer violates exactly, at most ``k`` of them (empty: none is).

    The float residuals rank the rows; the ``CANDIDATE_FACTOR * k`` best-ranked ones that the float calls violated
    are checked exactly and the violated ones among them returned.  When the float shows no violated row, or none
    of its candidates is violated exactly, every row is checked exactly (:func:`exact_signs`), so the loop only
    ends on an exact "no row is violated", and every row that enters ``W`` is violated: a wrong float costs time,
    never a wrong answer."""
    pts = [(res[1], False)] + ([(res[2], True)] if res[0] == "unbounded" else [])
    score = np.full(R.m, -np.inf)
    for x, hom in pts:
        score = np.maximum(score, _float_violations(R, x, hom))
    score[inW] = -np.inf
    score = np.nan_to_num(score, nan=0.0, posinf=0.0, neginf=-1.0)
    cand = np.flatnonzero(score > FLOAT_CANDIDATE)
    if len(cand):
        cand = np.array(_pick(score, cand, CANDIDATE_FACTOR * k), dtype=np.intp)
        viol = np.unique(np.concatenate([cand[_exact_violated(R, x, hom, cand)] for x, hom in pts]))
        if len(viol):
            _count(stats, "float_rounds")
            return _pick(score, viol, k)
        _count(stats, "float_false_alarms")
    _count(stats, "exact_checks")
    viol = np.unique(np.concatenate([_exact_violated(R, x, hom) for x, hom in pts]))
    if len(viol) == 0:
        return []
    _count(stats, "float_missed")
    return _pick(score, viol, k)


def _count(stats: dict, key: str) -> None:
    stats[key] = stats.get(key, 0) + 1


def solve_rows(R: IntegerRows, c: list, stats: dict, hint: str | None = None) -> tuple:
    """``max c^T x  s.t.  A x <= b`` for the rows ``R`` (``c``: list of ``fmpq``).  Returns the raw tuple of
    :func:`~exactchiral.cones.lp._solve_ineq`: ``("optimal", x, y)`` (``y`` over all ``m`` rows of ``R``, for the
    scaled rows), ``("infeasible", y)`` or ``("unbounded", x, d)``."""
    from .lp import _core

    m, n = R.m, R.n
    W = np.zeros(m, dtype=bool)
    if m <= FULL_ROWS:
        W[:] = True
    else:
        rng = np.random.default_rng(m * 1000003 + n)
        k0 = min(m, max(4 * n, int(SAMPLE_FACTOR * n * m ** 0.25)))
        W[rng.choice(m, size=k0, replace=False)] = True
        W[R.fixed] = True
    basis = _bound_start(R, c)
    if basis is None and hint == "highs":
        basis = _highs_start(R, np.flatnonzero(W), c, stats)
    batch = max(ADD_FACTOR * n, 8)
    stats["lowdim"] = True
    stats["rounds"] = 0
    P = None  # the lexicographic perturbation A_B0^T (and B0), fixed at the first basis the dual simplex accepts
    while True:
        stats["rounds"] += 1
        idx = np.flatnonzero(W)
        res = None
        if basis is not None:
            ds = _DualSimplex(R, idx, c, stats, P)
            res = ds.run(basis)
            P = (ds.P, ds.P0) if ds.P is not None else None
        if res is None:  # no exactly dual feasible basis known: the general simplex (with phase 1) on W
            _count(stats, "general_rounds")
            ilist = idx.tolist()
            AW, bW = R.exact_rows(ilist)
            raw = _core(AW, bW, c, stats, None)
            found = stats.pop("basis", None)
            basis = [ilist[p] for p in found] if found is not None else None
            if raw[0] == "infeasible":
                res = ("infeasible", dict(zip(ilist, raw[1])))
            elif raw[0] == "optimal":
                res = ("optimal", raw[1], dict(zip(ilist, raw[2])))
            else:
                res = raw
        else:
            basis = stats.pop("basis", None)
        if res[0] == "infeasible":  # a Farkas vector of a subsystem is one of the system
            return "infeasible", _spread(res[1], m)
        new = [] if len(idx) == m else _violators(R, res, W, batch, stats)
        if not new:
            stats["working_rows"] = len(idx)
            if res[0] == "unbounded":
                return res
            return "optimal", res[1], _spread(res[2], m)
        W[new] = True


def _spread(y: dict, m: int) -> list:
    """A multiplier vector over all ``m`` rows from its nonzero entries ``{row: value}``."""
    out = [ZERO] * m
    for i, v in y.items():
        if v != 0:
            out[i] = v
    return out


class _DualSimplex:
    """Exact simplex on the dual ``min b_W^T y, A_W^T y = c, y >= 0`` of ``max c^T x, A_W x <= b_W`` (the rows
    ``idx`` of ``R``), from a dual feasible basis, keeping the primal vertex ``x = A_B^(-1) b_B``.

    One pivot: a row ``j`` of ``W`` that ``x`` violates enters (``a_j x > b_j``, checked exactly); ``A_B^T u = a_j``
    and the ratio test ``min { y_q / u_q : u_q > 0 }`` are exact.  No ``u_q > 0``: ``y_j = 1, y_B = -u`` is a
    Farkas vector (``A^T y = a_j - A_B^T u = 0`` and ``b^T y = b_j - b_B^T u = b_j - a_j x < 0``).  The entering
    row is the one with the largest float residual per unit row norm, confirmed exactly; when the float shows no
    violated row, or its choice is not exactly violated, :func:`exact_signs` finds the exactly violated rows of
    ``W`` (none: ``x`` is optimal on ``W``, and its dual ``y_B`` certifies it).  So floats only choose among
    pivots; the decisions are exact.

    **The basis, fraction-free** (:class:`_Adjugate`).  ``A_B`` is an integer matrix (rows of ``M``); the simplex
    keeps ``det = det A_B`` and the adjugate ``adj = det A_B^(-1)`` in Python integers, so that ``x = adj b_B / det``
    and ``u = adj^T a_j / det``, and a pivot updates both by integer products and exact divisions; rationals are
    formed only for the values the simplex hands on (``x``, ``y_B``, the ratio).

    **Anti-cycling: the lexicographic rule** (Dantzig, Orden and Wolfe 1955).  ``c`` is perturbed to
    ``c(eps) = c + P (eps, eps^2, ..., eps^n)`` with ``P = A_B0^T`` for the first basis ``B0``, so that the basic
    solution ``y_B(eps) = y_B + G (eps, ..., eps^n)``, ``G = A_B^(-T) P``, starts lexicographically positive
    (``G = I``).  Ties of the ratio test are broken by comparing the rows ``(y_q, G_q) / u_q`` lexicographically
    (``G`` is nonsingular, so the minimum is unique).  The perturbed problem is then non-degenerate: every pivot
    decreases ``b^T y(eps)`` lexicographically, no basis repeats, and the simplex ends, whatever row enters.
    Adding rows to ``W`` leaves ``y_B(eps)`` unchanged, so a basis stays lexicographically feasible from one round
    of constraint sampling to the next (``P`` is kept).  ``P`` is stored as the rows of ``A_B0`` (Python integers:
    row ``k`` is column ``k`` of ``P``) with the indices of those rows (``P0``), and ``G_qk = adj_q . P_k / det`` is
    formed only for the tied ``q``, one column ``k`` at a time; a column whose row of ``B0`` is still basic, at
    position ``p``, is ``e_p`` (``A_B^T e_p = a_(B0_k)``) and needs no arithmetic.
    """

    def __init__(self, R: IntegerRows, idx: np.ndarray, c: list, stats: dict, P: tuple | None):
        self.R, self.idx, self.c, self.stats = R, idx, c, stats
        self.P, self.P0 = P if P is not None else (None, None)  # columns of P, and the rows of B0 they are
        AnT, bn = R.normalized
        if len(idx) == R.m:  # every row: no copies
            self.MW, self.AnT, self.bn = R.M, AnT, bn
        else:
            self.MW, self.AnT, self.bn = R.M[idx], AnT[:, idx], bn[idx]

    def _entering(self, x: list, z: tuple):
        """A row of ``W`` that the vertex ``x`` (``fmpq``; ``z = (xnum, det)`` with ``x = xnum / det``) violates
        exactly (global index), or ``None`` when there is none."""
        R, n = self.R, self.R.n
        xnum, det = z
        xf = _float_point(x)
        score = None
        if xf is not None:
            score = xf @ self.AnT
            score += self.bn
            k = int(score.argmax())
            if score[k] > FLOAT_VIOLATION * (1.0 + max(map(abs, xf.tolist()))):
                j = int(self.idx[k])
                row = R.row(j)
                e = sum(map(mul, row, xnum)) + row[n] * det  # det (a_j x - b_j)
                if e > 0 if det > 0 else e < 0:  # exactly violated
                    return j
                _count(self.stats, "float_false_alarms")  # the float's choice is not violated: decide exactly
        _count(self.stats, "exact_pricing")
        g = math.gcd(*xnum, det) * (1 if det > 0 else -1)  # x = p / D with D > 0
        p, D = [v // g for v in xnum], det // g
        viol = np.flatnonzero(exact_signs(self.MW, p + [D], R.bits) > 0)
        if len(viol) == 0:
            return None
        _count(self.stats, "float_missed")
        if score is not None:
            return int(self.idx[viol[int(np.argmax(score[viol]))]])
        return int(self.idx[viol[0]])

    def _leaving(self, B: "_Adjugate", yB: list, unum: list, basis: list | None = None):
        """The lexicographic ratio test for ``u = unum / det``: the position ``q`` leaving the basis and the step
        ``y_q / u_q`` (``(None, None)`` when no ``u_q > 0``).  ``basis``: the current basis (row indices), so that
        columns of ``G`` belonging to rows of ``B0`` that are still basic are known without arithmetic.

        ``y_B >= 0`` (dual feasibility), so every ratio is ``>= 0`` and the positions with ``y_q = 0`` tie at the
        minimum when there are any (no division needed).  Among the ``u_q > 0`` the denominators ``unum_q`` share
        the sign of ``det``, so ``a/unum_q < a'/unum_q'`` iff ``a unum_q' < a' unum_q``: the lexicographic
        comparison of ``G_qk / u_q = (adj_q . P_k) / unum_q`` is done in integers."""
        det = B.det
        cand = [q for q, uq in enumerate(unum) if (uq > 0 if det > 0 else uq < 0)]
        if not cand:
            return None, None
        tied = [q for q in cand if yB[q] == 0]
        if tied:
            ratio = ZERO
        else:  # y_q / u_q = y_q |det| / |unum_q|: the minimum of y_q / |unum_q|, times |det|
            t = [yB[q] / abs(unum[q]) for q in cand]
            best = min(t)
            tied = [q for q, v in zip(cand, t) if v == best]
            ratio = best * abs(det)
        if len(tied) > 1:
            _count(self.stats, "lex_ties")
            cols = B.cols
            at = {} if basis is None or self.P0 is None else {i: p for p, i in enumerate(basis)}
            for k, Pk in enumerate(self.P):  # column k of G = A_B^-T P, over u: G_qk / u_q = (adj_q . P_k) / unum_q
                p = at.get(self.P0[k]) if at else None
                if p is not None:  # row k of B0 is still basic, at position p: column k of G is e_p
                    if p in tied:  # G_pk / u_p > 0 = G_qk / u_q for the other tied q
                        tied.remove(p)
                        if len(tied) == 1:
                            break
                    continue
                ba = bu = None
                keep = []
                for q in tied:
                    a, uq = sum(map(mul, cols[q], Pk)), unum[q]
                    s = 1 if ba is None else a * bu - ba * uq  # the sign of a / uq - ba / bu (uq bu > 0)
                    if s < 0 or ba is None:
                        ba, bu, keep = a, uq, [q]
                    elif s == 0:
                        keep.append(q)
                tied = keep
                if len(tied) == 1:
                    break
        return tied[0], ratio

    def run(self, basis: list):
        """``("optimal", x, {row: y})``, ``("infeasible", {row: y})``, or ``None`` when ``basis`` is not an exactly
        dual feasible basis (singular, or ``y_B`` has a negative entry) or is not lexicographically feasible for
        ``P``."""
        R, n, stats = self.R, self.R.n, self.stats
        basis = list(basis)
        if len(set(basis)) != n:
            return None
        B = _Adjugate.of([R.row(i) for i in basis], n)
        if B is None:
            return None
        yB = B.solve_transposed(self.c)
        if any(v < 0 for v in yB):
            return None
        if self.P is None or not _lex_positive(yB, B.lex_rows(self.P)):
            self.P = [R.row(i)[:n] for i in basis]  # perturb afresh for this run: P = A_B^T, G = I
            self.P0 = list(basis)
        bB = [-R.row(i)[n] for i in basis]
        stats["warm_start"] = True
        while True:
            stats["pivots"] = stats.get("pivots", 0) + 1
            z = B.solve(bB)
            x = [fmpq(v, z[1]) for v in z[0]]
            j = self._entering(x, z)
            if j is None:
                stats["basis"] = list(basis)
                return "optimal", x, dict(zip(basis, yB))
            rj = R.row(j)
            unum = B.transposed_times(rj)
            leave, ratio = self._leaving(B, yB, unum, basis)
            if leave is None:
                y = {basis[q]: fmpq(-uq, B.det) for q, uq in enumerate(unum)}
                y[j] = ONE
                return "infeasible", y
            if ratio == 0:
                _count(stats, "degenerate")
            else:
                step = ratio / B.det  # y_B - ratio u, u = unum / det
                yB = [v - step * w for v, w in zip(yB, unum)]
            yB[leave] = ratio
            basis[leave] = j
            bB[leave] = -rj[n]
            B.replace_row(leave, unum)


class _Adjugate:
    """A nonsingular integer ``n x n`` matrix ``A_B`` kept as ``det = det A_B`` and its adjugate
    ``adj = det A_B^(-1)`` (Python integers; ``cols[q]`` is column ``q`` of ``adj``), so that ``A_B adj = det I``.

    :meth:`replace_row` is the rank-one update of a simplex pivot (row ``l`` of ``A_B`` becomes ``a``), with
    ``w = adj^T a`` (:meth:`transposed_times`): ``A_B' = A_B (I + A_B^(-1) e_l (a - a_l)^T)``, so
    ``det' = det (1 + (a - a_l)^T A_B^(-1) e_l) = a^T adj e_l = w_l`` (``a_l^T adj e_l = det``), and by
    Sherman-Morrison ``adj' = det' A_B'^(-1) = (w_l adj - adj e_l (w - det e_l)^T) / det``: column ``l`` of
    ``adj`` stays, column ``k != l`` becomes ``(w_l adj_k - w_k adj_l) / det``.  The entries of ``adj'`` are
    cofactors of the integer matrix ``A_B'``, so the division is exact (Bareiss's argument); ``det' = 0``
    cannot occur in a pivot (the entering position has ``u_l = w_l / det > 0``)."""

    __slots__ = ("cols", "det", "n")

    def __init__(self, cols: list, det: int, n: int):
        self.cols, self.det, self.n = cols, det, n

    @classmethod
    def of(cls, rows: list, n: int):
        """From the first ``n`` entries of each of ``n`` integer rows; ``None`` when the matrix is singular."""
        B = cls._monomial(rows, n)
        if B is not None:
            return B
        A = fmpz_mat([r[:n] for r in rows])
        det = int(A.det())
        if det == 0:
            return None
        inv = A.inv().entries()  # row-major A^(-1); adj = det A^(-1) is an integer matrix
        cols = [[int((inv[i * n + q] * det).p) for i in range(n)] for q in range(n)]
        return cls(cols, det, n)

    @classmethod
    def _monomial(cls, rows: list, n: int):
        """The closed form when every row has one nonzero entry ``d_i`` in column ``pi(i)``, ``pi`` a permutation
        (a basis of bound rows): ``det = sgn(pi) prod d_i``, and ``A_B^(-1)`` has ``1 / d_i`` at ``(pi(i), i)``,
        so column ``i`` of ``adj`` is ``det / d_i`` times ``e_pi(i)``.  ``None`` for any other matrix."""
        perm, diag = [], []
        for r in rows:
            nz = [j for j in range(n) if r[j] != 0]
            if len(nz) != 1:
                return None
            perm.append(nz[0])
            diag.append(r[nz[0]])
        if len(set(perm)) != n:
            return None
        det = -1 if sum(perm[a] > perm[b] for a in range(n) for b in range(a + 1, n)) % 2 else 1
        for d in diag:
            det *= d
        cols = [[det // d if k == p else 0 for k in range(n)] for p, d in zip(perm, diag)]
        return cls(cols, det, n)

    def solve(self, b: list) -> tuple:
        """``A_B^(-1) b = xnum / det`` for integers ``b``: ``(xnum, det)``."""
        return [sum(map(mul, r, b)) for r in zip(*self.cols)], self.det

    def transposed_times(self, a: list) -> list:
        """``adj^T a`` (``det A_B^(-T) a``) for the first ``n`` entries of the integer row ``a``."""
        return [sum(map(mul, col, a)) for col in self.cols]

    def solve_transposed(self, c: list) -> list:
        """``A_B^(-T) c`` for rationals ``c`` (``fmpq``)."""
        return [sum(map(mul, col, c), ZERO) / self.det for col in self.cols]

    def lex_rows(self, P: list) -> list:
        """``G = A_B^(-T) P`` as rows of ``fmpq`` (``P`` given by its columns ``P_k``, integers)."""
        return [[fmpq(sum(map(mul, col, Pk)), self.det) for Pk in P] for col in self.cols]

    def replace_row(self, l: int, w: list) -> None:
        """Row ``l`` of ``A_B`` becomes ``a``, given ``w = adj^T a`` (see the class docstring)."""
        cols, det, wl = self.cols, self.det, w[l]
        cl = cols[l]
        for k, wk in enumerate(w):
            if k != l:
                cols[k] = [(wl * a - wk * b) // det for a, b in zip(cols[k], cl)]
        self.det = wl


def _lex_positive(yB: list, G: list) -> bool:
    """Every row ``(y_q, G_q)`` is lexicographically positive (``G``: a list of rows)."""
    for yq, Gq in zip(yB, G):
        if yq > 0:
            continue
        if yq < 0:
            return False
        first = next((v for v in Gq if v != 0), ZERO)
        if first <= 0:
            return False
    return True


def _bound_start(R: IntegerRows, c: list):
    """A dual feasible basis of bound rows when there is one of this simple form (``None`` otherwise): for each
    ``j`` the row ``x_j <= hi_j`` if ``c_j > 0`` (multiplier ``c_j``), ``-x_j <= -lo_j`` if ``c_j < 0``
    (multiplier ``-c_j``), either one if ``c_j = 0`` (multiplier 0).  ``A_B`` is diagonal with entries ``+-1``
    (times the row scale), so ``A_B^T y = c`` has the solution ``y >= 0`` just named; the simplex re-checks it."""
    start = []
    for j, cj in enumerate(c):
        order = ("hi", "lo") if cj > 0 else ("lo", "hi") if cj < 0 else ("hi", "lo")
        i = R.bounds.get((order[0], j))
        if i is None and cj == 0:
            i = R.bounds.get((order[1], j))
        if i is None:
            return None
        start.append(i)
    return start


def _highs_start(R: IntegerRows, idx: np.ndarray, c: list, stats: dict):
    """A basis (row indices) that HiGHS (float) believes optimal for the working set, or ``None``; a hint only
    (the simplex uses it only after checking it exactly)."""
    from ..optional import optional_module

    opt = optional_module("scipy.optimize")
    if opt is None:
        return None
    n = R.n
    A = R.M[idx, :n].astype(np.float64)
    b = -R.M[idx, n].astype(np.float64)
    cf = np.array([float(v) for v in c])
    res = opt.linprog(-cf, A_ub=A, b_ub=b, bounds=[(None, None)] * n, method="highs")
    if res.status != 0 or res.x is None:
        return None
    duals = -np.asarray(res.ineqlin.marginals)
    order = np.argsort(-duals)[:n]
    stats["hint"] = "highs"
    return [int(idx[i]) for i in order]


def lift_multipliers(R: IntegerRows, y: list) -> list:
    """Multipliers of the original rows from those of the scaled rows ``M_i = scale_i * row_i``."""
    if R.scale is None:
        return y
    return [v * s if s != 1 and v != 0 else v for v, s in zip(y, R.scale)]


def applicable(A_ub, A_eq, n: int) -> bool:
    """Cheap test whether the large-m path may apply (row count and dimension only)."""
    if A_eq is not None and _nrows(A_eq) > 0:
        return False
    return 1 <= n <= MAX_VARS and _nrows(A_ub) >= MIN_ROWS


def _nrows(data) -> int:
    if data is None:
        return 0
    if isinstance(data, np.ndarray):
        return data.shape[0] if data.ndim == 2 else 0
    if isinstance(data, list):
        return len(data)
    return 0
