"""Degenerate configurations: detected exactly and named, never a crash (seed 002 Part III).

Part III's invariants need general position, which the seed mostly assumes in passing: footnote 5 ("both these
definitions of invariants fail if three of the points happen to be collinear"), the vanishing vector I = 0 of
(3.7) for four lines, coincident and intersecting lines for the transversals.  The functions here find the
first failure in a fixed order and return a sentence naming the points or lines by their 1-based numbers, which
:class:`DegenerateConfiguration` carries.

* :func:`coincident` / :func:`collinear_triple` / :func:`coplanar_quadruple` — the first offending subset;
* :func:`general_position_failure` — "points 1, 2, 3 are collinear" etc., or None;
* :func:`rank_of` — the rank of a list of exact vectors.
"""

from __future__ import annotations

from itertools import combinations

from ..errors import PointError
from ..numbers import Matrix, Vector, as_vector

__all__ = ["DegenerateConfiguration", "rank_of", "coincident", "collinear_triple", "coplanar_quadruple",
           "general_position_failure", "names", "dependent_subset"]


class DegenerateConfiguration(PointError):
    """The configuration is degenerate for the invariant asked (``reason`` names the points or lines)."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


def rank_of(vectors) -> int:
    vs = [as_vector(v) for v in vectors]
    return Matrix.from_rows(vs).rank() if vs else 0


def names(idx, what: str = "points") -> str:
    """``points 1, 2, 3`` from 0-based indices."""
    return f"{what} " + ", ".join(str(i + 1) for i in idx)


def coincident(points) -> tuple | None:
    """The first pair (i, j) of projectively equal points, or None."""
    for i, j in combinations(range(len(points)), 2):
        if rank_of([points[i], points[j]]) < 2:
            return i, j
    return None


def collinear_triple(points) -> tuple | None:
    """The first triple of distinct collinear points (rank 2), or None."""
    for t in combinations(range(len(points)), 3):
        if rank_of([points[k] for k in t]) < 3:
            return t
    return None


def coplanar_quadruple(points) -> tuple | None:
    """The first quadruple of points of P^3 on one plane (rank < 4), or None."""
    for q in combinations(range(len(points)), 4):
        if rank_of([points[k] for k in q]) < 4:
            return q
    return None


def dependent_subset(points) -> tuple | None:
    """The first subset of k points spanning less than k dimensions (k = 2, 3, and 4 in P^3), as (indices, k),
    or None: the witness behind :func:`general_position_failure` (re-checkable by one rank)."""
    pts = [Vector(p) for p in points]
    for find, k in ((coincident, 2), (collinear_triple, 3), (coplanar_quadruple, 4)):
        if k == 4 and len(pts[0]) != 4:
            break
        s = find(pts)
        if s is not None:
            return s, k
    return None


def general_position_failure(points) -> str | None:
    """Why the points (of P^2 or P^3) are not in general position, or None: coincident points first, then three
    collinear points (footnote 5), then (in P^3) four coplanar points."""
    pts = [Vector(p) for p in points]
    if any(p.is_zero() for p in pts):
        k = next(i for i, p in enumerate(pts) if p.is_zero())
        return f"point {k + 1} is the zero vector (not a point)"
    d = dependent_subset(pts)
    if d is None:
        return None
    idx, k = d
    return {2: f"{names(idx)} coincide", 3: f"{names(idx)} are collinear (seed 002 footnote 5)",
            4: f"{names(idx)} are coplanar"}[k]
