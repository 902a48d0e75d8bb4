"""Batch membership in the chiral domain for float64 point clouds, exact through a filtered predicate.

The points are float64 arrays read *exactly* (each double is the rational it denotes).  For a nonempty chiral
domain, q is in D_A iff the values l(q) of the forms l in (n_1, ..., n_m, n_inf) are all >= 0 or all <= 0
(Remark 4 with its hypothesis restored, see ERRATA.md E1; Theorem 1).  The signs are computed in the style of
Shewchuk's and CGAL's filtered predicates: a float64 matrix product with a rigorous error bound decides every
sign it can, and only the entries the bound cannot decide are recomputed exactly over Q.

**Scaling.**  Only signs matter, so each exact form n (a column of N) is first multiplied by the power of two
2^-e that puts its largest entry in [1, 2) (exact; positive).  Its doubles n^_i = fl(n_i) then never overflow,
whatever the cameras' entries (10^300, 10^-300, ...); tiny entries may round into the subnormal range, which
the bound covers.

**The bound** (binary64, round to nearest, u = 2^-53, eta = 2^-1075 half the smallest subnormal; the standard
model fl(x op y) = (x op y)(1 + delta) + e with |delta| <= u, |e| <= eta, e = 0 for + and -, Higham,
*Accuracy and Stability of Numerical Algorithms*, 2nd ed., §2.2 and §3.1; gamma_k = k u / (1 - k u)).  For one
point q (4 doubles, exact) and one form n:

1. input rounding: |n_i - n^_i| <= max(u |n^_i|, eta) <= u |n^_i| + eta (half a unit in the last place of n^_i);
2. the computed P = fl(sum_i q_i n^_i), in *any* summation order, with or without FMA, with no overflow: each
   term carries at most 4 rounding factors (one product, at most 3 additions), so
   |P - sum q_i n^_i| <= gamma_4 W + 4 eta (1 + gamma_3),   W = sum |q_i| |n^_i|;
3. so the exact value v = sum q_i n_i = n^T q satisfies
   |P - v| <= (gamma_4 + u) W + 4 eta (1 + gamma_3) + eta S,   S = sum |q_i|;
4. the computed B = fl(sum |q_i| |n^_i|) (all terms >= 0) has B >= (1 - gamma_4) W - 4 eta (1 + gamma_3), and
   the computed S^ = fl(sum |q_i|) has S^ >= (1 - gamma_3) S (sums of doubles underflow exactly);
5. hence |P - v| <= c_1 B + 5 eta + 1.0001 eta S^ with c_1 = (gamma_4 + u) / (1 - gamma_4) < 5.0001 u.

The filter's threshold is T = fl(fl(8 u B) + fl(2^-1022 fl(S^ + 8))), computed in float64.  Scaling by a power of
two is exact except for underflow (error <= eta), and 2^-1022 x is normal for x >= 1, so
T >= (1 - u) (8 u B - eta + 2^-1022 (1 - u)(S^ + 8)) >= c_1 B + 5 eta + 1.0001 eta S^ >= |P - v|
(8 u (1 - u) > 5.0001 u, and 2^-1022 = 2^53 eta dwarfs the eta terms).  Therefore **|P| > T implies
sign(P) = sign(v) and v != 0**.  An entry is decided by the float only when P, B and T are all finite (a
non-finite value means some operation overflowed, where the model does not hold: such entries, and every entry
that fails |P| > T, are decided exactly — never an error).  The constants are exported as ``U``, ``BOUND_FACTOR``
(= 8u) and ``UNDERFLOW`` (= 2^-1022).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from math import lcm

from flint import fmpq, fmpz_mat

from ..errors import NotANumberError, ShapeError
from ..geometry import Arrangement
from .domain import forms, nonempty

__all__ = ["BOUND_FACTOR", "UNDERFLOW", "MembershipBatch", "members", "exact_form_signs"]

U = 2.0 ** -53
#: the relative part of the threshold: 8u > (gamma_4 + u) / (1 - gamma_4) (module docstring, step 5)
BOUND_FACTOR = 8 * U
#: the absolute part of the threshold per unit of fl(sum |q_i| + 8): covers gradual underflow of the products and
#: the rounding of tiny form entries into the subnormal range (module docstring, steps 1-5)
UNDERFLOW = 2.0 ** -1022


@dataclass
class MembershipBatch:
    """``inside[k]``: point k is in D_A.  ``fallback_entries``: how many of the n x (m+1) signs needed exact
    arithmetic; ``fallback_points``: how many points had at least one such sign."""

    inside: np.ndarray
    fallback_entries: int
    fallback_points: int
    domain_nonempty: bool

    @property
    def fallback_rate(self) -> float:
        return self.fallback_points / max(1, len(self.inside))


def _form_matrix(arr: Arrangement) -> list:
    return [list(l) for _, l in forms(arr)]


def _scaled_forms(Nq: list) -> list:
    """Each form multiplied by the power of two 2^-e with its largest |entry| in [1, 2) (exact, positive: the
    signs of l(q) are unchanged); zero forms stay zero."""
    out = []
    for col in Nq:
        big = max((abs(x) for x in col), default=fmpq(0))
        if big == 0:
            out.append(list(col))
            continue
        e = int(big.p).bit_length() - int(big.q).bit_length()   # 2^(e-1) < big < 2^(e+1)
        k = fmpq(1, 2 ** e) if e >= 0 else fmpq(2 ** -e)
        scaled = [x * k for x in col]
        m = max(abs(x) for x in scaled)
        while m >= 2:
            scaled, m = [x / 2 for x in scaled], m / 2
        while m < 1:
            scaled, m = [x * 2 for x in scaled], m * 2
        out.append(scaled)
    return out


def _float_matrix(Nq: list) -> np.ndarray:
    """The (scaled) forms as doubles, correctly rounded (entries below the normal range round to subnormals or 0:
    covered by the bound); never overflows since every entry has |x| < 2."""
    return np.array([[float(Fraction(int(x.p), int(x.q))) for x in col] for col in Nq]).T  # 4 x (m+1)


def exact_form_signs(q_row, Nq: list) -> list:
    """Exact signs of l(q) for a float64 point q (read exactly) and the exact forms."""
    qx = [fmpq(*Fraction(float(v)).as_integer_ratio()) for v in q_row]
    out = []
    for col in Nq:
        s = qx[0] * col[0] + qx[1] * col[1] + qx[2] * col[2] + qx[3] * col[3]
        out.append((s > 0) - (s < 0))
    return out


def _integer_forms(Nq: list) -> fmpz_mat:
    """The forms as integer columns (each scaled by its positive common denominator: signs unchanged)."""
    cols = []
    for col in Nq:
        d = 1
        for x in col:
            d = lcm(d, int(x.q))
        cols.append([int(x.p) * (d // int(x.q)) for x in col])
    return fmpz_mat([[cols[j][i] for j in range(len(cols))] for i in range(4)])


def _exact_signs_block(Qb: np.ndarray, Nq: list) -> np.ndarray:
    """Exact signs of the rows of the float64 block Qb against the forms: each double is M * 2^E with M an
    integer (|M| < 2^53); each row is scaled by 2^(-min E) to integers (a positive factor), and the integer
    products are computed by one flint fmpz_mat product."""
    mant, expo = np.frexp(Qb)                      # Qb = mant * 2^expo, 0.5 <= |mant| < 1 (or 0)
    M = (mant * 2.0 ** 53).astype(np.int64)        # exact: 53-bit mantissas
    E = expo.astype(np.int64) - 53
    E = np.where(M == 0, E.max(axis=1, keepdims=True), E)
    shift = E - E.min(axis=1, keepdims=True)
    rows = [[int(m) << int(sh) for m, sh in zip(mr, sr)] for mr, sr in zip(M.tolist(), shift.tolist())]
    prod = fmpz_mat(rows) * _integer_forms(Nq)
    vals = prod.entries()
    k = len(Nq)
    return np.array([(v > 0) - (v < 0) for v in vals], dtype=np.int8).reshape(len(rows), k)


def members(points, arr: Arrangement) -> MembershipBatch:
    """Decide q in D_A for every row q of the float64 array ``points`` (shape (n, 4)), exactly."""
    Q = np.asarray(points)
    if Q.dtype != np.float64:
        raise ShapeError(f"points must be a float64 array, got dtype {Q.dtype}")
    if Q.ndim != 2 or Q.shape[1] != 4:
        raise ShapeError(f"points must have shape (n, 4), got {Q.shape}")
    bad = ~np.all(np.isfinite(Q), axis=1)
    if bad.any():
        raise NotANumberError(f"row {int(np.argmax(bad))} of the points is not finite (NaN or infinity)")
    if not nonempty(arr).nonempty:
        return MembershipBatch(np.zeros(len(Q), dtype=bool), 0, 0, False)
    Nq = _scaled_forms(_form_matrix(arr))
    Nf = _float_matrix(Nq)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        P = Q @ Nf
        B = np.abs(Q) @ np.abs(Nf)
        S = np.abs(Q).sum(axis=1, keepdims=True)
        T = BOUND_FACTOR * B + UNDERFLOW * (S + 8.0)
        sure = np.isfinite(P) & np.isfinite(T) & (np.abs(P) > T)
    signs = np.sign(np.where(sure, P, 0.0)).astype(np.int8)
    signs[~sure] = 2  # undecided marker
    undecided_rows = np.flatnonzero(~sure.all(axis=1))
    if len(undecided_rows):
        signs[undecided_rows] = _exact_signs_block(Q[undecided_rows], Nq)
    inside = np.all(signs >= 0, axis=1) | np.all(signs <= 0, axis=1)
    return MembershipBatch(inside, int((~sure).sum()), len(undecided_rows), True)
