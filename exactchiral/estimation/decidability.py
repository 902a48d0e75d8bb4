"""Do float image points determine the side of the triangulated point?  A certified two-view answer.

Question (issue 29, item 5): given two finite cameras P1, P2 and measured image points u1, u2 (float64, read as
the exact rationals they denote), on which side of each principal plane, and of the plane at infinity, does the
triangulated point lie — "in front", "behind", or "undetermined by the data"?

The triangulated point is the optimal one of seed 002 §2:4.3 (the certified minimiser of (2.22) over pairs
x2^T F x1 = 0, F = F(P1, P2) of (5.19), :func:`.triangulation.optimal_correction`) and the space point X whose
images are the corrected points (:func:`.triangulation.triangulated_point`).  Both are exact: the optimal pencil
parameter is an isolated real root, X is enclosed by rational intervals, and the sign of depth(X; P_k) (seed 000
eq. (2): sign(n_k^T X) sign(X_4)) is the exact sign of a polynomial at that root.  No tolerance is involved, and
the data need not satisfy the epipolar constraint (rounded or noisy points are the normal case).

Per camera the answer is "in front" (depth > 0), "behind" (depth < 0) or "undetermined", with the reason:

* ``baseline`` — both corrected points are the epipoles: every point of the baseline projects to them, and the
  baseline crosses the principal planes and infinity, so the data fix no side (points at the focus of expansion of
  a forward motion are the common case);
* ``infinity`` — X is at infinity (parallel rays): depth is undefined, and points just before and just beyond
  infinity lie on opposite sides;
* ``principal plane`` — X lies on the principal plane of that camera (depth 0; a camera centre included);
* ``tie`` — several corrections are equally optimal (the minimum of (2.22) is attained twice) and they lie on
  different sides.

The answer for a camera is "in front" / "behind" only when the exact X has that depth sign at every optimal
correction.  :func:`check_side` re-checks an answer independently: it rebuilds the depth sign from the enclosure
of X (rational interval arithmetic on n_k^T X and X_4; an enclosure that straddles 0 cannot confirm) and the
camera's own principal ray.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from fractions import Fraction

import numpy as np

from ..errors import ShapeError
from ..geometry import Camera, as_camera
from ..numbers import Vector, as_vector
from .triangulation import OptimalCorrection, optimal_correction, triangulated_point

__all__ = ["IN_FRONT", "BEHIND", "UNDETERMINED", "TwoViewSide", "two_view_side", "two_view_sides", "check_side"]

IN_FRONT, BEHIND, UNDETERMINED = "in front", "behind", "undetermined"


@dataclass
class TwoViewSide:
    """The answer for one correspondence.  ``sides``: one of :data:`IN_FRONT`, :data:`BEHIND`,
    :data:`UNDETERMINED` per camera; ``reasons``: None or the reason (module docstring) per camera; ``points``:
    the triangulated X of every optimal correction, as four rational intervals (lo, hi) scaled to X_4 = 1 (or,
    at infinity, to a first nonzero coordinate 1), None on the baseline; ``correction``: the
    :class:`~.triangulation.OptimalCorrection` (cost interval, optimal parameter, corrected points)."""

    sides: tuple
    reasons: tuple
    points: list = field(default_factory=list)
    correction: OptimalCorrection | None = field(default=None, repr=False)

    @property
    def in_front_of_both(self) -> bool:
        return all(s == IN_FRONT for s in self.sides)

    @property
    def determined(self) -> bool:
        return UNDETERMINED not in self.sides


def _camera(P) -> Camera:
    if isinstance(P, np.ndarray):
        P = P.tolist()
    A = as_camera(P)
    A.require_finite("the side of a triangulated point (seed 000 eq. (2)) needs finite cameras")
    return A


def _point(u, what: str) -> Vector:
    if isinstance(u, np.ndarray):
        u = u.tolist()
    v = as_vector(u)
    if len(v) == 2:
        return Vector([v[0], v[1], 1])
    if len(v) != 3:
        raise ShapeError(f"{what} must be (x, y) or a homogeneous (x, y, w), got length {len(v)}")
    return v


def _one(tp) -> tuple:
    """(sides, reasons) of one triangulated point."""
    if tp.point is None:
        return (UNDETERMINED,) * 2, ("baseline",) * 2
    if tp.at_infinity:
        return (UNDETERMINED,) * 2, ("infinity",) * 2
    sides = tuple(UNDETERMINED if f is None else (IN_FRONT if f else BEHIND) for f in tp.in_front)
    reasons = tuple("principal plane" if f is None else None for f in tp.in_front)
    return sides, reasons


def two_view_side(P1, P2, u1, u2) -> TwoViewSide:
    """The certified side of the optimally triangulated point of (u1, u2) in each camera (module docstring).
    u1, u2: (x, y) or homogeneous (x, y, w != 0), floats read exactly."""
    from ..tensors import fundamental_matrix

    A, B = _camera(P1), _camera(P2)
    corr = optimal_correction(fundamental_matrix(A, B), _point(u1, "u1"), _point(u2, "u2"), rel_width=None)
    answers, points = [], []
    for t in corr.minimizers or [corr.t]:
        tp = triangulated_point(A, B, replace(corr, t=t), rel_width=None)
        answers.append(_one(tp))
        points.append(tp.point)
    sides, reasons = [], []
    for k in range(2):
        ks = {a[0][k] for a in answers}
        if len(ks) == 1:
            sides.append(answers[0][0][k])
            reasons.append(answers[0][1][k])
        else:
            sides.append(UNDETERMINED)
            reasons.append("tie")
    return TwoViewSide(tuple(sides), tuple(reasons), points, corr)


def two_view_sides(P1, P2, pts1, pts2) -> list:
    """:func:`two_view_side` for every correspondence: ``pts1``, ``pts2`` arrays of shape (n, 2) or (n, 3), or
    sequences of points."""
    a, b = list(pts1), list(pts2)
    if len(a) != len(b):
        raise ShapeError(f"pts1 and pts2 have {len(a)} and {len(b)} points")
    return [two_view_side(P1, P2, u, v) for u, v in zip(a, b)]


def _interval_dot(n: Vector, box: list) -> tuple:
    lo = hi = Fraction(0)
    for c, (a, b) in zip(n, box):
        c = Fraction(int(c.p), int(c.q))
        a, b = Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))
        x, y = c * a, c * b
        lo, hi = lo + min(x, y), hi + max(x, y)
    return lo, hi


def check_side(P, side: str, points: list) -> bool:
    """Independent re-check of a determined side for camera P: for the enclosure of every triangulated point,
    sign(n_P^T X) sign(X_4) is the same nonzero sign on the whole box (so it holds at X), and agrees with
    ``side``.  False for an undetermined side, a missing point, or a box that does not decide."""
    A = as_camera(P)
    if side not in (IN_FRONT, BEHIND) or not points or any(p is None for p in points):
        return False
    G = A.matrix[:, 0:3]
    n = A.matrix.row(2) * G.det()  # the principal ray, rebuilt here: det(G) A_{3,.}^T (seed 000 §2)
    want = 1 if side == IN_FRONT else -1
    for box in points:
        lo, hi = _interval_dot(n, box)
        w_lo, w_hi = box[3]
        if not (lo > 0 or hi < 0) or not (w_lo > 0 or w_hi < 0):
            return False
        if (1 if lo > 0 else -1) * (1 if w_lo > 0 else -1) != want:
            return False
    return True
