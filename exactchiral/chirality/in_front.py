"""Strict, batched "finite and in front of every camera", beside the closure D_A (seed 000 §2-§3).

For an arrangement A of finite cameras with principal rays n_1, ..., n_m and n_inf = (0, 0, 0, 1) there are two
sets of points of P^3 that a test of "in front of the cameras" may mean:

* the **strict** set F_A = {q : q_4 != 0 and depth(q; A_i) > 0 for every i} — what a vision engineer's
  "z > 0 in every camera" test means.  By seed 000 eq. (2), depth(q; A_i) > 0 iff n_i^T q and q_4 are nonzero of
  the same sign, so q is in F_A iff the m + 1 values l(q), l in (n_1, ..., n_m, n_inf), are all > 0 or all < 0.
  F_A is open: it contains no camera centre (n_i^T c_i = 0), no point of a principal plane and no point at
  infinity.  :func:`strictly_in_front`.
* the **closure** D_A of F_A — the chiral domain of Definition 1.  When D_A != {} (Theorem 2), q is in D_A iff the
  m + 1 values are all >= 0 or all <= 0 (Remark 4 with its hypothesis restored, ERRATA E1), so a camera centre in
  front of the other cameras, points on principal planes and points at infinity can belong to it.
  :func:`in_domain_closure` (float64 points: :func:`exactchiral.chirality.membership.members`, whose filtered
  predicate decides it; exact points: the same signs, with D_A != {} decided by the Theorem 2 LP).

Points are given as a float64 array of shape (n, 4) (homogeneous) or (n, 3) (affine, q_4 = 1), read *exactly*
(every double is the rational it denotes), or as a sequence of exact homogeneous 4-vectors (or affine 3-vectors)
of anything :func:`exactchiral.numbers.to_rational` accepts.  Both decisions are exact: the float64 route takes its
signs from the filtered predicates of :mod:`exactchiral.predicates` (a float filter with a proved bound decides
most signs; error-free transformations and exact rationals the others).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import NotANumberError, ShapeError
from ..geometry import Arrangement
from ..numbers import Matrix, Vector, as_vector
from .. import predicates as pr
from . import membership
from .domain import forms, nonempty

__all__ = ["FrontBatch", "form_signs", "strictly_in_front", "in_domain_closure"]


@dataclass
class FrontBatch:
    """The strict answer for n points.

    ``inside[k]``: point k is finite with positive depth in every camera.  ``signs`` (n, m + 1) int8: the exact
    signs of n_1^T q, ..., n_m^T q, n_inf^T q = q_4 (the representative as given).  ``depth_signs`` (n, m) int8:
    sign(depth(q_k; A_i)) = sign(n_i^T q) sign(q_4), 0 on a principal plane and at infinity (where depth is
    undefined: see ``at_infinity``).  ``at_infinity[k]``: q_4 = 0.  ``fallback_points``: how many points needed
    exact arithmetic (float64 input only)."""

    inside: np.ndarray
    signs: np.ndarray
    depth_signs: np.ndarray
    at_infinity: np.ndarray
    fallback_points: int = 0

    def behind(self, k: int) -> list:
        """The (0-based) cameras that see point k behind them (depth < 0)."""
        return [int(i) for i in np.flatnonzero(self.depth_signs[k] < 0)]

    def on_principal_plane(self, k: int) -> list:
        """The cameras whose principal plane contains point k (n_i^T q = 0)."""
        return [int(i) for i in np.flatnonzero(self.signs[k, :-1] == 0)]


def _is_float(points) -> bool:
    """A float array (float64 only: other float types would have been rounded already)."""
    if isinstance(points, np.ndarray) and points.dtype.kind == "f":
        if points.dtype != np.float64:
            raise ShapeError(f"float points must be float64 (read exactly), got dtype {points.dtype}")
        return True
    return False


def _float_points(Q: np.ndarray) -> np.ndarray:
    if Q.ndim != 2 or Q.shape[1] not in (3, 4):
        raise ShapeError(f"points must have shape (n, 4) (homogeneous) or (n, 3) (affine), got {Q.shape}")
    bad = ~np.all(np.isfinite(Q), axis=1)
    if bad.any():
        raise NotANumberError(f"row {int(np.argmax(bad))} of the points is not finite (NaN or infinity)")
    if Q.shape[1] == 3:
        Q = np.hstack([Q, np.ones((len(Q), 1))])
    zero = ~np.any(Q != 0, axis=1)
    if zero.any():
        raise ShapeError(f"row {int(np.argmax(zero))} of the points is the zero vector, not a point of P^3")
    return Q


def _exact_points(points) -> list:
    out = []
    for k, q in enumerate(points):
        v = as_vector(q)
        if len(v) == 3:
            v = Vector(list(v) + [1])
        if len(v) != 4:
            raise ShapeError(f"points[{k}] has {len(v)} coordinates; a point of P^3 has 4 (or 3, affine)")
        if v.is_zero():
            raise ShapeError(f"points[{k}] is the zero vector, not a point of P^3")
        out.append(v)
    return out


def _signs_float(Q: np.ndarray, cols: list) -> tuple:
    """Exact signs of Q @ N for float64 Q read exactly, by the filtered predicates of :mod:`exactchiral.predicates`
    (float filter with its proved bound, error-free transformations, rationals last; the forms are scaled first,
    so huge or tiny cameras never overflow).  Returns (signs, number of points with a sign past the float
    filter)."""
    F = pr.prepare_forms(cols)
    with np.errstate(all="ignore"):
        sure = np.abs(F.approx @ Q.T) > pr.thresholds(Q, F)     # (m + 1, n): stage 1 decides these
    S = np.ascontiguousarray(pr.form_signs(Q, F), dtype=np.int8)
    return S, int(np.count_nonzero(~sure.all(axis=0)))


def _signs_exact(points: list, cols: list) -> np.ndarray:
    if not points:
        return np.zeros((0, len(cols)), dtype=np.int8)
    V = Matrix.from_rows(points) @ Matrix.from_columns(cols)
    return np.array([[(x > 0) - (x < 0) for x in V.row(k)] for k in range(V.nrows)], dtype=np.int8)


def form_signs(points, arr: Arrangement) -> tuple:
    """``(S, fallback)``: S (n, m + 1) int8, the exact signs of n_1^T q, ..., n_m^T q, q_4 for every point (module
    docstring for the input forms); ``fallback``: rows of a float64 input recomputed exactly."""
    cols = [list(l) for _, l in forms(arr)]
    if _is_float(points):
        return _signs_float(_float_points(points), cols)
    if isinstance(points, np.ndarray) and points.dtype.kind not in "iu":
        raise ShapeError(f"points must be float64 or integer arrays, or exact vectors; got dtype {points.dtype}")
    return _signs_exact(_exact_points(points), cols), 0


def strictly_in_front(points, arr: Arrangement) -> FrontBatch:
    """F_A membership for every point (module docstring): finite and of positive depth in every camera.  Exact."""
    S, fallback = form_signs(points, arr)
    inside = np.all(S > 0, axis=1) | np.all(S < 0, axis=1)
    w = S[:, -1:]
    depth = (S[:, :-1] * w).astype(np.int8)
    return FrontBatch(inside, S, depth, (w[:, 0] == 0), fallback)


def in_domain_closure(points, arr: Arrangement) -> np.ndarray:
    """D_A membership (the closure, Definition 1) for every point, as a bool array; False for every point when
    D_A is empty.  float64 points go through :func:`.membership.members`; exact ones through the same signs."""
    if _is_float(points):
        return membership.members(_float_points(points), arr).inside
    S, _ = form_signs(points, arr)
    if not nonempty(arr).nonempty:
        return np.zeros(len(S), dtype=bool)
    return np.all(S >= 0, axis=1) | np.all(S <= 0, axis=1)
