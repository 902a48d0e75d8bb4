"""Batch membership in the chiral domain for float64 point clouds, exact through a filtered predicate.

The points are float64 arrays read *exactly* (each double is the rational it denotes).  For a nonempty chiral
domain, q is in D_A iff the values l(q) of the forms l in (n_1, ..., n_m, n_inf) are all >= 0 or all <= 0
(Remark 4 with its hypothesis restored, see ERRATA.md E1; Theorem 1).  The signs are computed in the style of
Shewchuk's and CGAL's filtered predicates: a float64 matrix product with a rigorous error bound decides every
sign it can, and only the entries the bound cannot decide are recomputed exactly over Q.

Error bound (u = 2^-53, round to nearest, any summation order, with or without FMA): with N_f = fl(N) entrywise
(|N_f - N| <= u |N|) and P = fl(Q N_f),

    |P - Q N| <= |Q (N_f - N)| + gamma_4 |Q| |N_f| <= (u / (1 - u) + gamma_4) |Q| |N_f|,   gamma_4 = 4u / (1 - 4u),

and |Q| |N_f| <= fl(|Q| |N_f|) / (1 - gamma_4).  We use ``BOUND_FACTOR = 8u`` (> 5.0001u, the value of the
product of these factors, so the extra rounding in the comparison is covered too) plus an absolute term
``UNDERFLOW`` = 4 * 2^-1022 for gradual underflow.  A sign is certain when |P| > BOUND_FACTOR * fl(|Q||N_f|) +
UNDERFLOW; other entries (and rows with non-finite values) are decided exactly.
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
BOUND_FACTOR = 8 * U
UNDERFLOW = 4 * 2.0 ** -1022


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


def _float_matrix(Nq: list) -> np.ndarray:
    out = np.array([[float(Fraction(int(x.p), int(x.q))) for x in col] for col in Nq]).T  # 4 x (m+1)
    if not np.all(np.isfinite(out)):
        raise NotANumberError("a principal ray entry overflows float64; use the exact decision")
    return out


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
    Nq = _form_matrix(arr)
    Nf = _float_matrix(Nq)
    P = Q @ Nf
    B = np.abs(Q) @ np.abs(Nf)
    sure = np.abs(P) > BOUND_FACTOR * B + UNDERFLOW
    S = np.sign(P).astype(np.int8)
    S[~sure] = 2  # undecided marker
    undecided_rows = np.flatnonzero(~sure.all(axis=1))
    if len(undecided_rows):
        S[undecided_rows] = _exact_signs_block(Q[undecided_rows], Nq)
    inside = np.all(S >= 0, axis=1) | np.all(S <= 0, axis=1)
    return MembershipBatch(inside, int((~sure).sum()), len(undecided_rows), True)
