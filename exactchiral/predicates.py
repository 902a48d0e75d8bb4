"""Exact sign predicates on doubles: sign(l^T q) for exact linear forms l and double-precision points q, decided
in floating point wherever that is provably right (layer 2; issue 21 item 1).

The predicate.  A *form* l in Q^4 is exact (a principal ray n_A = det(G) A_{3,.}, the third row (G_3, t_3) of an
SfM pose, n_inf, ...).  A *point* q in R^4 is a row of float64 numbers read exactly (each double is the dyadic
rational it denotes), or, for points read from text, the decimals as written, of which the doubles are the
rounded values.  The answer is sign(l^T q) in {-1, 0, 1}, exactly.  Three stages, in the style of Shewchuk's
adaptive predicates and CGAL's filtered kernels; each later stage sees only what the earlier ones left open:

1. **Float filter** (:func:`filter_signs`): P = fl(sum_j f_j q^_j) with a rigorous error bound T.  Decides every
   sign with |P| > T.
2. **Error-free transformations** (:func:`expansion_dot_signs`): the exact value l^T q is rewritten, without any
   rounding, as a sum of doubles (TwoProduct of every product, the form given as a floating-point expansion),
   and the sign of that sum is found by repeated error-free distillation (VecSum) until the largest part
   provably dominates (:func:`sum_signs`).  This decides true ties (exact zeros) too.
3. **Exact rationals** (:func:`exact_dot_sign`): only where stage 2 does not apply — a factor outside the range
   where TwoProduct is proved exact (over/underflow), a form whose exact value is not a short expansion of
   doubles, points read from text (their decimals are not doubles), or a distillation that did not settle in its
   pass budget.

**Forms are scaled first** (:func:`prepare_forms`).  Signs do not change under a positive factor, so each form
is replaced by the primitive integer vector on its ray (times the positive lcm of its denominators, divided by
the gcd of the numerators), then multiplied by the power of two 2^-e that puts its largest |entry| in [1, 2).
Huge or tiny cameras (10^300, 10^-300) then never overflow; the scaled entries are dyadic, and each is stored as
f^ = fl(entry) (correctly rounded: |entry - f^| <= u |f^| + eta) and, when possible, as an exact expansion
(entry = sum of at most ``MAX_EXPANSION`` doubles, built by exact rational arithmetic: r_0 = entry,
c_k = fl(r_k), r_{k+1} = r_k - c_k, until r = 0).

Notation: binary64, round to nearest, u = 2^-53, eta = 2^-1075 (half the smallest subnormal); the standard
model fl(x op y) = (x op y)(1 + d) + e with |d| <= u, |e| <= eta, and e = 0 for + and - (Higham, *Accuracy and
Stability of Numerical Algorithms*, 2nd ed., §2.2, §3.1); gamma_k = k u / (1 - k u).  A result that overflows is
+-inf and stays inf or NaN through + and x, so *a finite result means that no operation overflowed*; every stage
tests finiteness.

**Stage 1, the bound.**  For one form (scaled: |f^_j| <= 2) and one point q with its doubles q^_j, where
|q_j - q^_j| <= rho |q^_j| + eta (rho = 0 for doubles read exactly, rho = u for a correctly rounded decimal;
the bound below holds up to rho = 2u, i.e. for a faithful conversion), let v = l^T q (exact), P the computed
sum of the four products (any order, with or without FMA), W = sum_j |f^_j q^_j|, and let c_j >= |f^_j| be
column bounds shared by all the forms of a batch (c_j = max over the forms of |f^_j|, so c_j <= 2); B is the
computed value of W_c = sum_j c_j |q^_j| >= W, S^ the computed value of S = sum_j |q^_j|.

(a) |P - sum_j f^_j q^_j| <= gamma_4 W + 4 eta (1 + gamma_3)   (each term passes at most one product and three
    additions; only products underflow);
(b) |f^_j q^_j - f_j q_j| <= |f^_j - f_j| |q_j| + |f^_j| |q^_j - q_j|, so, summed over j with sum_j |f^_j| <= 8,
    |sum_j (f^_j q^_j - f_j q_j)| <= (u + rho + u rho) W + eta (8 (1 + u) + (1 + rho) S + 4 eta);
(c) B >= (1 - gamma_4) W_c - 4 eta (1 + gamma_3) >= (1 - gamma_4) W - 4 eta (1 + gamma_3), and
    S^ >= (1 - gamma_3) S (sums of doubles underflow exactly);
(d) hence |P - v| <= c_2 B + eta (14 + 1.02 S^), c_2 = (gamma_4 + u + rho + u rho) / (1 - gamma_4) < 7.0001 u.

The threshold of a row is T = fl(fl(BOUND_FACTOR B) + fl(UNDERFLOW fl(S^ + 16))) with BOUND_FACTOR = 8u = 2^-50
and UNDERFLOW = 2^-1022: multiplying by a power of two is exact except for underflow (error <= eta) and
2^-1022 (S^ + 16) is normal, so T >= (1 - u)(8u B - eta + 2^-1022 (1 - u)(S^ + 16)) >= c_2 B + eta (14 + 1.02 S^)
(as 8u (1 - u) > 7.0001 u and 2^-1022 = 2^53 eta).  Overflow: a row with some |q^_j| >= 2^1019 gets T = +inf
(never decided here); for the others every product is below 2^1020 and every sum below 2^1023, so nothing
overflows.  **Therefore |P| > T implies sign(P) = sign(v) and v != 0.**  Every other entry goes to stage 2 or 3.
One threshold per point serves every form of the batch: the per-entry bound sum_j |f^_j||q^_j| would be
tighter, but costs a second matrix product (or gather) per entry.

**Stage 2, TwoProduct** (Dekker 1971, with Veltkamp's splitting; Ogita, Rump, Oishi, *Accurate sum and dot
product*, SIAM J. Sci. Comput. 26 (2005), Algorithms 3.1-3.3): split(a) = (h, l) with c = (2^27 + 1) a,
h = c - (c - a), l = a - h; p = fl(a b), e = l_a l_b - (((p - h_a h_b) - l_a h_b) - h_a l_b).  Then a b = p + e
exactly whenever no operation overflows or underflows (their Theorem 3.4).  We use it only when every factor is
0 or has 2^-400 <= |x| <= 2^500 (:data:`SAFE_MIN`, :data:`SAFE_MAX`): then c does not overflow, |p| <= 2^1000,
and every nonzero partial product is at least ulp(a) ulp(b) > |a| |b| 2^-106 >= 2^-906, far above the
underflow threshold 2^-1022; so the theorem applies and no underflow can occur.  A product with a zero factor is
computed as p = e = 0, exactly.  **TwoSum** (Knuth; Ogita-Rump-Oishi Algorithm 3.1): s = fl(a + b),
z = s - a, e = (a - (s - z)) + (b - z) gives a + b = s + e exactly for any doubles whose sum does not overflow
(additions are exact in the subnormal range, so underflow never hurts it).  All our sums stay below
2^1000 * 2 * 4 * MAX_EXPANSION < 2^1010.

**Stage 2, a compensated sum first** (:func:`compensated_signs`; Sum2 / Dot2 of Ogita-Rump-Oishi, Algorithms
4.4 and 5.3, with a rigorous test).  Given the N products p_j and their errors e_j (exact sum V), chain TwoSum
over the p_j: s = p_1, (s, t_k) = TwoSum(s, p_{k+1}), so V = s + R exactly with R = sum_k t_k + sum_j e_j
(2N - 1 doubles).  Let c and a be the computed values of R and of sum |R_i| (any order; additions only, so no
underflow error): |c - R| <= gamma_{2N-2} sum |R_i| <= gamma_{2N-2} a / (1 - gamma_{2N-2}) =: epsilon.  With
res = fl(s + c), |s + c| >= |res| / (1 + u).  So if |res| / (1 + u) > epsilon, then V = (s + c) + (R - c) has the
sign of s + c, which is the sign of res, and V != 0.  The test is |res| > fl(fl(f_N a) + 2^-1022) with
f_N = 2^ceil(log2 2N) u (a power of two times u, >= 2N u): fl(f_N a) >= f_N a - eta, and
(1 - u)(f_N a - eta + 2^-1022) >= (1 + u) epsilon.  What it leaves goes to the distillation below.

**Stage 2, the sign of a sum** (:func:`sum_signs`; the distillation of Ogita-Rump-Oishi's VecSum, Algorithm 4.3,
and Rump-Ogita-Oishi, *Accurate floating-point summation part II: sign, K-fold faithful and rounding to
nearest*, SIAM J. Sci. Comput. 31 (2008), whose AccSign is the model).  One VecSum pass replaces
(x_1, ..., x_N) by TwoSum-chained values with the same exact sum.  After a pass let s = x_N and
E = sum_{j<N} |x_j| (exact), E^ its computed value; |E^ - E| <= gamma_{N-2} E.  If E^ = 0 then every x_j = 0
(j < N) and the exact sum is s: its sign, zero included, is decided.  Otherwise if |s| > fl(E^ C) with
C = 1 + 2^-40, then |s| > E >= |sum_{j<N} x_j|, and the exact sum has the sign of s (nonzero).  Proof of
fl(E^ C) >= E: if E^ >= 2^-1022, fl(E^ C) >= (1 - u) C E^ >= (1 - u) C (1 - gamma_{N-2}) E >= E for N <= 2^10;
if E^ < 2^-1022 then E < 2^-1021 (else E^ >= (1 - gamma) E > 2^-1022), every exact partial sum is a multiple
of 2^-1074 below 2^-1021, hence a double, so every addition was exact and E^ = E, and fl(E^ C) >= E^ = E by
monotonicity of rounding.  Rows not decided after ``max_passes`` passes go to stage 3 (the passes themselves are
error-free, so the cap only costs time, never correctness).

**Stage 3** evaluates sum_j n_j q_j with Python integers: n the primitive integer form, q the exact rational
point (doubles via ``float.as_integer_ratio``, decimals via :class:`fractions.Fraction`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
import math
from math import gcd, lcm

import numpy as np

__all__ = [
    "U", "ETA", "BOUND_FACTOR", "UNDERFLOW", "SAFE_MIN", "SAFE_MAX", "MAX_EXPANSION", "UNDECIDED",
    "two_sum", "split", "two_product", "vec_sum", "compensated_signs", "sum_signs", "expansion", "scaled_integer_form",
    "PreparedForms", "prepare_forms", "thresholds", "filter_signs", "expansion_dot_signs", "exact_dot_sign",
    "SignStats", "form_signs", "pair_signs",
]

U = 2.0 ** -53
ETA = 2.0 ** -1075
#: relative part of the stage-1 threshold: 8u > c_2 (module docstring, step (d))
BOUND_FACTOR = 8 * U
#: absolute part of the stage-1 threshold, per unit of fl(S^ + 16) (module docstring)
UNDERFLOW = 2.0 ** -1022
#: TwoProduct is used only on factors x = 0 or SAFE_MIN <= |x| <= SAFE_MAX (module docstring, stage 2)
SAFE_MIN = 2.0 ** -400
SAFE_MAX = 2.0 ** 500
#: longest exact expansion stored for a form entry (8 doubles hold any dyadic rational spanning <= 424 bits)
MAX_EXPANSION = 8
#: the marker of a sign not decided (yet)
UNDECIDED = 2
_SPLITTER = 134217729.0          # 2^27 + 1 (Veltkamp)
_DOMINANCE = 1.0 + 2.0 ** -40    # C of the distillation test


def _quiet():
    """Overflow / underflow / invalid are expected and handled (finiteness tests), never warnings."""
    return np.errstate(over="ignore", under="ignore", invalid="ignore")


# --- error-free transformations (vectorised) --------------------------------------------------------------------

def two_sum(a, b):
    """(s, e) with s = fl(a + b) and a + b = s + e exactly (Knuth's TwoSum; no overflow assumed)."""
    s = a + b
    z = s - a
    e = (a - (s - z)) + (b - z)
    return s, e


def split(a):
    """Veltkamp's split a = h + l, h and l with at most 26 significant bits each (|a| <= 2^996)."""
    c = _SPLITTER * a
    h = c - (c - a)
    return h, a - h


def two_product(a, b, a_split=None, b_split=None):
    """(p, e) with p = fl(a b) and a b = p + e exactly, for factors in the safe range (module docstring).
    ``a_split`` / ``b_split``: precomputed :func:`split` of a / b."""
    ah, al = split(a) if a_split is None else a_split
    bh, bl = split(b) if b_split is None else b_split
    p = a * b
    e = al * bl - (((p - ah * bh) - al * bh) - ah * bl)
    return p, e


def vec_sum(X: np.ndarray) -> None:
    """One VecSum pass along axis 0 of X (N, r), in place: the exact column sums are unchanged, the last row holds
    the float sums, the others the rounding errors (Ogita-Rump-Oishi Algorithm 4.3; TwoSum written with reused
    buffers, same operations)."""
    for j in range(1, X.shape[0]):
        a, b = X[j], X[j - 1]
        s = a + b
        z = s - a
        t = s - z
        np.subtract(a, t, out=t)        # a - (s - z)
        np.subtract(b, z, out=z)        # b - z
        np.add(t, z, out=t)             # the error e, a + b = s + e
        X[j] = s
        X[j - 1] = t


def sum_signs(X: np.ndarray, max_passes: int = 24) -> np.ndarray:
    """The exact sign of every column sum of the float64 array ``X`` (N, r), N <= 1024, finite entries whose sums
    do not overflow; :data:`UNDECIDED` where ``max_passes`` distillation passes did not settle it.  ``X`` is
    consumed (overwritten)."""
    n, r = X.shape
    signs = np.full(r, UNDECIDED, dtype=np.int8)
    if r == 0:
        return signs
    if n == 1:
        return np.sign(X[0]).astype(np.int8)
    active = np.arange(r)
    with _quiet():
        for _ in range(max_passes):
            vec_sum(X)
            s = X[-1]
            E = np.abs(X[:-1]).sum(axis=0)
            done = (E == 0) | (np.abs(s) > E * _DOMINANCE)
            signs[active[done]] = np.sign(s[done]).astype(np.int8)
            if done.all():
                break
            keep = ~done
            X = X[:, keep]
            active = active[keep]
    return signs


# --- forms ------------------------------------------------------------------------------------------------------

def _fraction(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    if hasattr(x, "p") and hasattr(x, "q"):        # flint fmpq
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, float):
        return Fraction(x)
    return Fraction(str(x))


def scaled_integer_form(form) -> tuple:
    """(n, e): n the primitive integer vector on the ray of the exact form (a positive multiple of it; zero stays
    zero) and e with 2^(e-1) <= max|n_j| < 2^e, so n / 2^(e-1) has its largest |entry| in [1, 2)."""
    fs = [_fraction(x) for x in form]
    den = 1
    for x in fs:
        den = lcm(den, x.denominator)
    ints = [x.numerator * (den // x.denominator) for x in fs]
    g = 0
    for v in ints:
        g = gcd(g, v)
    if g == 0:
        return tuple(ints), 0
    ints = [v // g for v in ints]
    return tuple(ints), max(abs(v) for v in ints).bit_length()


def expansion(x: Fraction, max_len: int = MAX_EXPANSION):
    """The exact expansion x = c_1 + ... + c_k (doubles, |c_{i+1}| <= ulp(c_i) / 2, k <= max_len) by exact
    rational arithmetic (c_i = fl(r_i), r_{i+1} = r_i - c_i), or None if x is not such a sum (not dyadic, too
    many bits, below the subnormal range or beyond the double range)."""
    out, r = [], Fraction(x)
    while r != 0:
        if len(out) == max_len:
            return None
        try:
            c = float(r)
        except OverflowError:
            return None
        if c == 0.0:
            return None
        out.append(c)
        r -= Fraction(c)
    return out


@dataclass
class PreparedForms:
    """k exact forms prepared for the three stages.

    ``approx`` (k, 4): f^ = fl(scaled entry), |f^| < 2 (stage 1).  ``ints``: the primitive integer forms
    (stage 3).  ``expansions`` (4, L, k) float64: exact expansions of the scaled entries, zero-padded (stage 2),
    ``exp_split``: their Veltkamp splits; ``eligible`` (k,) bool: the form has an expansion whose every component
    is in the safe range of TwoProduct.  ``zero`` (k,) bool: the form is 0 (every sign is 0)."""

    approx: np.ndarray
    ints: list
    expansions: np.ndarray
    exp_split: tuple
    eligible: np.ndarray
    zero: np.ndarray

    @property
    def k(self) -> int:
        return len(self.ints)

    @property
    def colmax(self) -> np.ndarray:
        """c_j = max over the forms of |f^_j| (stage 1's column bounds; each <= 2)."""
        return np.abs(self.approx).max(axis=0) if len(self.approx) else np.zeros(4)


def _form_entries(n: tuple, e: int) -> tuple:
    """(approx, expansions, eligible) of the primitive integer form n scaled by 2^(1-e) (max |entry| in [1, 2))."""
    if all(abs(v) < 2 ** 53 for v in n):      # fast path: every scaled entry is one double, exactly
        vals = [math.ldexp(float(v), 1 - e) for v in n]
        return vals, [[v] if v else [] for v in vals], True
    scale = Fraction(1, 2 ** (e - 1)) if e >= 1 else Fraction(1)
    entries = [Fraction(v) * scale for v in n]
    ex = [expansion(x) if x != 0 else [] for x in entries]
    ok = all(c is not None for c in ex) and all(SAFE_MIN <= abs(v) <= SAFE_MAX for c in ex if c for v in c)
    return [float(x) for x in entries], (ex if ok else [[] for _ in range(4)]), ok


def prepare_forms(forms) -> PreparedForms:
    """Prepare exact 4-forms (any exact scalars: int, Fraction, fmpq, exact float) for the predicates."""
    ints, approx, exps, eligible = [], [], [], []
    for form in forms:
        n, e = scaled_integer_form(form)
        if len(n) != 4:
            raise ValueError(f"a form has 4 entries, got {len(n)}")
        ints.append(n)
        vals, ex, ok = _form_entries(n, e)
        approx.append(vals)
        exps.append(ex)
        eligible.append(ok)
    L = max([len(c) for ex in exps for c in ex] + [1])
    E = np.zeros((4, L, len(ints)))
    for a, ex in enumerate(exps):
        for j, c in enumerate(ex):
            E[j, :len(c), a] = c
    zero = np.array([not any(n) for n in ints], dtype=bool)
    return PreparedForms(np.array(approx, dtype=np.float64).reshape(-1, 4), ints, E, split(E),
                         np.array(eligible, dtype=bool), zero)


# --- the stages -------------------------------------------------------------------------------------------------

def thresholds(Q: np.ndarray, forms: PreparedForms, bound_factor: float = BOUND_FACTOR,
               underflow: float = UNDERFLOW, columns: bool = False) -> np.ndarray:
    """Stage 1's threshold T per point (module docstring): fl(bound_factor B) + fl(underflow fl(S^ + 16)) with
    B = fl(sum_j c_j |q_j|), c_j = max over the forms of |f^_j|, S^ = fl(sum_j |q_j|) (both by one small matrix
    product: any summation order is covered); +inf where S^ >= 2^1019 (then some |q_j| may be >= 2^1019:
    overflow is possible) or is not finite.  ``Q``: (n, 4) points, or with ``columns`` their transpose (4, n)."""
    cs = np.stack([forms.colmax, np.ones(4)])
    with _quiet():
        A = np.abs(Q)
        B, S = cs @ (A if columns else A.T)
        T = S + 16.0
        T *= underflow
        B *= bound_factor
        T += B
    if not S.max(initial=0.0) < 2.0 ** 1019:          # rare: huge, infinite or NaN coordinates
        T[~(S < 2.0 ** 1019)] = np.inf
    return T


def filter_signs(P: np.ndarray, T: np.ndarray) -> np.ndarray:
    """Stage 1: sign(P) where |P| > T, else UNDECIDED (T broadcastable to P)."""
    with _quiet():
        sure = np.abs(P) > T
        out = np.sign(P).astype(np.int8)      # NaN (an overflowed inf - inf) casts to 0, then UNDECIDED: no warning
    out[~sure] = UNDECIDED
    return out


def _safe(x: np.ndarray) -> np.ndarray:
    a = np.abs(x)
    return (a == 0) | ((a >= SAFE_MIN) & (a <= SAFE_MAX))


def compensated_signs(P: np.ndarray, E: np.ndarray) -> np.ndarray:
    """The sign of every column sum of [P; E] (each (N, r), finite, no overflow) decided by one compensated
    summation with a rigorous test (module docstring), UNDECIDED where the test fails."""
    n = P.shape[0]
    fac = 2.0 ** math.ceil(math.log2(2 * n)) * U
    with _quiet():
        s = P[0].copy()
        c = E[0].copy()
        a = np.abs(c)
        for j in range(1, n):
            s, t = two_sum(s, P[j])
            c += t
            c += E[j]
            a += np.abs(t)
            a += np.abs(E[j])
        res = s + c
        done = np.abs(res) > fac * a + UNDERFLOW
    out = np.sign(res).astype(np.int8)
    out[~done] = UNDECIDED
    return out


def expansion_dot_signs(Fexp: np.ndarray, Fsplit: tuple, Q: np.ndarray, max_passes: int = 24) -> np.ndarray:
    """Stage 2 on r columns: the exact sign of sum_j (sum_l Fexp[j, l, t]) Q[j, t] for form expansions Fexp
    (4, L, r) (with their Veltkamp splits, same shape) and exact doubles Q (4, r); UNDECIDED where a factor is
    outside the safe range of TwoProduct or the distillation did not settle."""
    r = Q.shape[1]
    out = np.full(r, UNDECIDED, dtype=np.int8)
    if r == 0:
        return out
    ok = _safe(Q).all(axis=0)
    if not ok.all():
        if not ok.any():
            return out
        Fexp, Q = Fexp[:, :, ok], Q[:, ok]
        Fsplit = (Fsplit[0][:, :, ok], Fsplit[1][:, :, ok])
    L = Fexp.shape[1]
    with _quiet():
        qh, ql = split(Q)
        p, e = two_product(Fexp, Q[:, None, :], Fsplit, (qh[:, None, :], ql[:, None, :]))
    p, e = p.reshape(4 * L, -1), e.reshape(4 * L, -1)
    first = compensated_signs(p, e)
    rest = np.flatnonzero(first == UNDECIDED)
    if len(rest):
        first[rest] = sum_signs(np.concatenate([p[:, rest], e[:, rest]], axis=0), max_passes)
    out[ok] = first
    return out


def _exact_value(n: tuple, q) -> Fraction:
    return sum((Fraction(a) * (b if isinstance(b, Fraction) else Fraction(b)) for a, b in zip(n, q)), Fraction(0))


def exact_dot_sign(n: tuple, q) -> int:
    """Stage 3: the sign of n^T q with n a tuple of ints and q four exact scalars (doubles read exactly, or
    Fractions)."""
    v = _exact_value(n, q)
    return (v > 0) - (v < 0)


@dataclass
class SignStats:
    """How many signs each stage decided (``float``: stage 1, ``eft``: stage 2, ``exact``: stage 3)."""

    float: int = 0
    eft: int = 0
    exact: int = 0
    by_reason: dict = field(default_factory=dict)

    @property
    def total(self) -> int:
        return self.float + self.eft + self.exact

    def as_dict(self) -> dict:
        return {"float_filter": self.float, "error_free": self.eft, "exact_rational": self.exact}


def _homogeneous(points: np.ndarray) -> np.ndarray:
    Q = np.asarray(points, dtype=np.float64)
    if Q.ndim != 2 or Q.shape[1] not in (3, 4):
        raise ValueError(f"points must have shape (n, 3) or (n, 4), got {Q.shape}")
    if Q.shape[1] == 3:
        Q = np.hstack([Q, np.ones((len(Q), 1))])
    return Q


def form_signs(points: np.ndarray, forms: PreparedForms, rows=None, bound_factor: float = BOUND_FACTOR,
               underflow: float = UNDERFLOW, stats: SignStats | None = None) -> np.ndarray:
    """The exact signs of l^T q for every point (rows of the float64 array ``points``, (n, 4) or (n, 3) meaning
    (x, y, z, 1), read exactly; finite) and every prepared form: (n, k) int8 (a transposed view of a (k, n)
    array).  ``rows``: compute only these rows (returns (len(rows), k))."""
    Q = _homogeneous(points)
    if rows is not None:
        Q = Q[rows]
    stats = stats if stats is not None else SignStats()
    T = thresholds(Q, forms, bound_factor, underflow)
    with _quiet():
        P = forms.approx @ Q.T                     # (k, n)
    signs = filter_signs(P, T)
    signs[forms.zero, :] = 0
    fi, ri = np.nonzero(signs == UNDECIDED)
    stats.float += signs.size - len(fi)
    if len(ri):
        signs[fi, ri] = _resolve(forms, Q, fi, ri, None, stats)
    return signs.T


def pair_signs(forms: PreparedForms, points: np.ndarray, form_index: np.ndarray, point_index: np.ndarray,
               exact_point=None, bound_factor: float = BOUND_FACTOR, underflow: float = UNDERFLOW,
               stats: SignStats | None = None, chunk: int = 1 << 20) -> np.ndarray:
    """The exact signs of l_{form_index[t]}^T q_{point_index[t]} for every pair t: (N,) int8.

    ``points`` (n, 3) means (x, y, z, 1); (n, 4) homogeneous.  ``exact_point``: None when the doubles are the
    exact values; otherwise a function k -> the four exact coordinates (Fractions) of point k, whose doubles in
    ``points`` are the correctly rounded values (stage 1 covers that rounding, stage 2 is skipped, stage 3 uses
    the exact values).  Processed in chunks of ``chunk`` pairs (memory stays bounded)."""
    Q = np.ascontiguousarray(_homogeneous(points))
    form_index = np.asarray(form_index)
    point_index = np.asarray(point_index)
    stats = stats if stats is not None else SignStats()
    out = np.empty(len(form_index), dtype=np.int8)
    A = forms.approx
    T = thresholds(Q, forms, bound_factor, underflow)
    for lo in range(0, len(form_index), chunk):
        fi = form_index[lo:lo + chunk]
        pi = point_index[lo:lo + chunk]
        with _quiet():
            q = Q[pi]
            f = A[fi]
            P = f[:, 0] * q[:, 0] + f[:, 1] * q[:, 1] + f[:, 2] * q[:, 2] + f[:, 3] * q[:, 3]
        s = filter_signs(P, T[pi])
        s[forms.zero[fi]] = 0
        und = np.flatnonzero(s == UNDECIDED)
        stats.float += len(s) - len(und)
        if len(und):
            s[und] = _resolve(forms, Q, fi[und], pi[und], exact_point, stats)
        out[lo:lo + chunk] = s
    return out


def _resolve(forms: PreparedForms, Q: np.ndarray, fi: np.ndarray, pi: np.ndarray, exact_point,
             stats: SignStats) -> np.ndarray:
    """Stages 2 and 3 for the pairs (form fi[t], point pi[t])."""
    res = np.full(len(fi), UNDECIDED, dtype=np.int8)
    if exact_point is None:
        el = np.flatnonzero(forms.eligible[fi])
        if len(el):
            f = fi[el]
            res[el] = expansion_dot_signs(np.take(forms.expansions, f, axis=2),
                                          (np.take(forms.exp_split[0], f, axis=2),
                                           np.take(forms.exp_split[1], f, axis=2)),
                                          np.ascontiguousarray(Q[pi[el]].T))
        stats.eft += int((res != UNDECIDED).sum())
    rest = np.flatnonzero(res == UNDECIDED)
    cache: dict = {}
    for t in rest.tolist():
        k = int(pi[t])
        if k not in cache:
            cache[k] = (tuple(Fraction(float(x)) for x in Q[k]) if exact_point is None
                        else tuple(exact_point(k)))
        res[t] = exact_dot_sign(forms.ints[int(fi[t])], cache[k])
    stats.exact += len(rest)
    return res
