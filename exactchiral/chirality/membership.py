"""Batch membership in the chiral domain for float64 point clouds, exact through filtered sign predicates.

The points are float64 arrays read *exactly* (each double is the rational it denotes).  For a nonempty chiral
domain, q is in D_A iff the values l(q) of the forms l in (n_1, ..., n_m, n_inf) are all >= 0 or all <= 0
(Remark 4 with its hypothesis restored, see ERRATA.md E1; Theorem 1).  The signs come from the exact predicates
of :mod:`exactchiral.predicates` (the proofs are in its docstring): a float64 matrix product with a rigorous
error bound (``BOUND_FACTOR`` = 8u relative, ``UNDERFLOW`` = 2^-1022 per unit of sum|q_j| + 16 absolute) decides
every sign it can; the others are decided by error-free transformations in floating point (TwoProduct,
TwoSum, distillation), and only over/underflow and undistillable cases by exact rationals.  The forms are first
scaled to primitive integer vectors times a power of two (largest |entry| in [1, 2)), so huge or tiny cameras
never overflow.

A point whose float-decided signs already contain a +1 and a -1 is outside D_A whatever its undecided signs are;
those are not computed (lazy evaluation, as in CGAL's filtered predicates).  ``fallback_entries`` counts the
signs that went past the float filter, ``fallback_points`` the points with at least one such sign.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from flint import fmpq

from .. import predicates as pr
from ..errors import NotANumberError, ShapeError
from ..geometry import Arrangement
from .domain import forms, nonempty

__all__ = ["U", "BOUND_FACTOR", "UNDERFLOW", "MembershipBatch", "members", "exact_form_signs"]

U = pr.U
#: the relative part of the float filter's threshold (see exactchiral.predicates, stage 1)
BOUND_FACTOR = pr.BOUND_FACTOR
#: the absolute part of the threshold per unit of fl(sum |q_i| + 16): gradual underflow and subnormal rounding
UNDERFLOW = pr.UNDERFLOW


@dataclass
class MembershipBatch:
    """``inside[k]``: point k is in D_A.  ``fallback_entries``: how many of the n x (m+1) signs went past the float
    filter; ``fallback_points``: how many points had at least one such sign.  ``stages``: signs decided by the
    float filter, by error-free transformations, by exact rationals."""

    inside: np.ndarray
    fallback_entries: int
    fallback_points: int
    domain_nonempty: bool
    stages: dict = field(default_factory=dict)

    @property
    def fallback_rate(self) -> float:
        return self.fallback_points / max(1, len(self.inside))


def _form_matrix(arr: Arrangement) -> list:
    return [list(l) for _, l in forms(arr)]


def exact_form_signs(q_row, Nq: list) -> list:
    """Exact signs of l(q) for a float64 point q (read exactly) and the exact forms (pure rationals, no filter)."""
    qx = [fmpq(*Fraction(float(v)).as_integer_ratio()) for v in q_row]
    out = []
    for col in Nq:
        s = qx[0] * col[0] + qx[1] * col[1] + qx[2] * col[2] + qx[3] * col[3]
        out.append((s > 0) - (s < 0))
    return out


_CACHE: dict = {}


def _prepared(arr: Arrangement) -> tuple:
    """(prepared forms, D_A nonempty) of an arrangement, kept for the last few arrangements (keyed by the exact
    forms themselves, so equal arrangements share the entry): repeated batches skip the exact preparation."""
    Nq = _form_matrix(arr)
    key = tuple(tuple(col) for col in Nq)
    hit = _CACHE.get(key)
    if hit is None:
        if len(_CACHE) >= 16:
            _CACHE.clear()
        hit = _CACHE[key] = (pr.prepare_forms(Nq), nonempty(arr).nonempty)
    return hit


def _check_points(points) -> np.ndarray:
    Q = np.asarray(points)
    if Q.dtype != np.float64:
        raise ShapeError(f"points must be a float64 array, got dtype {Q.dtype}")
    if Q.ndim != 2 or Q.shape[1] != 4:
        raise ShapeError(f"points must have shape (n, 4), got {Q.shape}")
    return Q


def _reject_nonfinite(Q: np.ndarray, rows: np.ndarray) -> None:
    bad = rows[~np.all(np.isfinite(Q[rows]), axis=1)]
    if len(bad):
        raise NotANumberError(f"row {int(bad[0])} of the points is not finite (NaN or infinity)")


def members(points, arr: Arrangement, exact_point=None) -> MembershipBatch:
    """Decide q in D_A for every row q of the float64 array ``points`` (shape (n, 4)), exactly.

    ``exact_point``: None when the doubles are the points' exact values; otherwise a function k -> the four exact
    coordinates (Fractions) of point k, of which ``points`` holds the correctly rounded doubles (points read from
    decimal text): stage 1's bound covers that rounding, and the signs it leaves are computed from the exact values.

    Stage 1 per point, from the row minimum and maximum of the float values P_j of the forms and the point's
    threshold T (:func:`exactchiral.predicates.thresholds`): min P > T (all forms surely positive) or max P < -T
    (all surely negative) decides "inside"; min P < -T and max P > T (a sure +1 and a sure -1) decides "outside".
    Every other point has its undecided signs computed by stages 2 and 3."""
    Q = _check_points(points)
    F, domain_nonempty = _prepared(arr)
    T = pr.thresholds(Q, F, BOUND_FACTOR, UNDERFLOW)
    if not T.max(initial=0.0) < np.inf:
        _reject_nonfinite(Q, np.flatnonzero(np.isinf(T)))
    if not domain_nonempty:
        return MembershipBatch(np.zeros(len(Q), dtype=bool), 0, 0, False)
    stats = pr.SignStats()
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        P = F.approx @ Q.T                                  # (m + 1, n)
        lo, hi = P.min(axis=0), P.max(axis=0)
    negT = -T
    inside = (lo > T) | (hi < negT)
    cand = np.flatnonzero(~inside)
    sure_pos = hi[cand] > T[cand]                           # some sign surely +1 / surely -1
    sure_neg = lo[cand] < negT[cand]
    keep = ~(sure_pos & sure_neg)
    hard, sure_pos, sure_neg = cand[keep], sure_pos[keep], sure_neg[keep]
    entries = 0
    if len(hard):
        # the hard points have no sure sign of one kind (or none at all): inside iff their undecided signs
        # contain none of the other kind ("all >= 0" or "all <= 0", Remark 4)
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            Ph = F.approx @ Q[hard].T
        fi, ri = np.nonzero(~(np.abs(Ph) > T[hard]))
        entries = len(ri)
        s = pr._resolve(F, Q, fi, hard[ri], exact_point, stats)
        h = len(hard)
        pos_u = np.bincount(ri, weights=s > 0, minlength=h)
        neg_u = np.bincount(ri, weights=s < 0, minlength=h)
        inside[hard] = ((~sure_neg) & (neg_u == 0)) | ((~sure_pos) & (pos_u == 0))
    stats.float = int(P.size - entries)
    rows = len(hard)
    return MembershipBatch(inside, entries, rows, True, stats.as_dict())
