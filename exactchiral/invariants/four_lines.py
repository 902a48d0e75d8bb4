"""Algebraic invariants of four lines of P^3 (seed 002 §3:1.2, (3.3)-(3.7)) and their degenerate cases.

A line is a pair of 4-vectors: two distinct points on it, or dually two distinct planes through it (the seed:
"the dual approach could be taken with no change whatever to the algebra").

* (3.3) ``|l_i l_j| = det[a_i; b_i; a_j; b_j]`` (:func:`line_bracket`); it vanishes iff the two lines meet
  (the seed's "coincident");
* (3.4) ``I_1 = |12||34| / (|13||24|)``, (3.5) ``I_2 = |12||34| / (|14||23|)``,
  (3.6) ``I_3 = |14||23| / (|13||24|)`` (:func:`I1`, :func:`I2`, :func:`I3`: None where a denominator vanishes);
* (3.7) ``I = (|12||34|, |13||24|, |14||23|)``, a homogeneous 3-vector (:func:`invariant_vector`), compared
  projectively; :func:`normalised` scales it so that its first nonzero entry is 1;
* :func:`meeting_pairs` — which pairs of lines meet; :func:`degeneracy` — why I = 0, by the meeting pattern:
  three lines pairwise meeting and coplanar, three lines pairwise meeting through one point (not coplanar), or
  one line meeting the other three.  I = 0 iff the pairs that meet hit all three pairings
  {12, 34}, {13, 24}, {14, 23}, i.e. contain a triangle or a star; a triangle of distinct lines is either
  coplanar or concurrent.  The seed lists only the first and the third (ERRATA E91).
* :func:`dual_line` — the pair of planes through a line given by two points (nullspace of [a; b]).
"""

from __future__ import annotations

from itertools import combinations

from ..numbers import Matrix, Vector, as_vector
from .brackets import bracket, det4
from .degenerate import DegenerateConfiguration, rank_of

__all__ = ["as_line", "as_lines", "line_bracket", "bracket_table", "invariant_vector", "I1", "I2", "I3",
           "normalised", "meeting_pairs", "degeneracy", "dual_line", "PAIRINGS", "line_through_points",
           "common_point", "common_plane"]

#: the three ways of splitting four lines into two pairs, in the order of the components of (3.7)
PAIRINGS = (((0, 1), (2, 3)), ((0, 2), (1, 3)), ((0, 3), (1, 2)))


def as_line(line, k: int = 0) -> tuple:
    """A line as a pair of exact 4-vectors, refused (naming line k+1) unless they are distinct points."""
    try:
        a, b = line
    except (TypeError, ValueError):
        raise DegenerateConfiguration(f"line {k + 1} must be given by two 4-vectors") from None
    a, b = as_vector(a), as_vector(b)
    if len(a) != 4 or len(b) != 4:
        raise DegenerateConfiguration(f"line {k + 1}: each of its two vectors must have 4 coordinates")
    if rank_of([a, b]) < 2:
        raise DegenerateConfiguration(f"line {k + 1}: its two vectors are dependent, so they span no line")
    return a, b


def as_lines(lines, n: int = 4) -> list:
    ls = list(lines)
    if n is not None and len(ls) != n:
        raise DegenerateConfiguration(f"{n} lines are needed, got {len(ls)}")
    return [as_line(l, k) for k, l in enumerate(ls)]


def line_bracket(li, lj):
    """(3.3) |l_i l_j| = det[a_i; b_i; a_j; b_j]."""
    return bracket(li[0], li[1], lj[0], lj[1])


def bracket_table(lines) -> dict:
    """{(i, j): |l_i l_j|} for i < j (0-based)."""
    return {(i, j): line_bracket(lines[i], lines[j]) for i, j in combinations(range(len(lines)), 2)}


def invariant_vector(lines) -> Vector:
    """(3.7) I = (|12||34|, |13||24|, |14||23|)."""
    rows = [(getattr(a, "_e", a), getattr(b, "_e", b)) for a, b in lines]
    t = {(i, j): det4(rows[i][0], rows[i][1], rows[j][0], rows[j][1]) for i, j in combinations(range(4), 2)}
    return Vector([t[p] * t[q] for p, q in PAIRINGS])


def _ratio(num, den):
    return None if den == 0 else num / den


def I1(lines):
    """(3.4) |12||34| / (|13||24|), None if the denominator vanishes."""
    I = invariant_vector(lines)
    return _ratio(I[0], I[1])


def I2(lines):
    """(3.5) |12||34| / (|14||23|)."""
    I = invariant_vector(lines)
    return _ratio(I[0], I[2])


def I3(lines):
    """(3.6) |14||23| / (|13||24|)."""
    I = invariant_vector(lines)
    return _ratio(I[2], I[1])


def normalised(I) -> Vector | None:
    """I scaled so that its first nonzero entry is 1; None for I = 0 (undefined)."""
    I = as_vector(I)
    if I.is_zero():
        return None
    k = next(i for i, x in enumerate(I) if x != 0)
    return I / I[k]


def meeting_pairs(lines) -> list:
    """The pairs (i, j), i < j, of lines that meet (|l_i l_j| = 0), 0-based."""
    return [p for p, v in bracket_table(lines).items() if v == 0]


def line_through_points(line) -> Matrix:
    return Matrix.from_rows(list(line))


def _span_rank(lines) -> int:
    return rank_of([v for l in lines for v in l])


def common_point(lines) -> Vector | None:
    """A point on every line (lines as point pairs), or None: the kernel of the stacked planes through them."""
    planes = [v for l in lines for v in dual_line(l)]
    ker = Matrix.from_rows(planes).nullspace()
    return ker[0] if len(ker) == 1 else None


def common_plane(lines) -> Vector | None:
    """A plane containing every line, or None (the kernel of the stacked points)."""
    ker = Matrix.from_rows([v for l in lines for v in l]).nullspace()
    return ker[0] if len(ker) == 1 else None


def dual_line(line) -> tuple:
    """The line as two planes through it: a basis of the nullspace of [a; b] (for a line given by points; applied
    to a line given by planes it returns two points on it)."""
    a, b = line
    ker = Matrix.from_rows([as_vector(a), as_vector(b)]).nullspace()
    return ker[0], ker[1]


def degeneracy(lines) -> str | None:
    """Why the invariant vector (3.7) vanishes, or None when it does not.  Lines given by point pairs; the cases
    are found from the meeting pattern and told apart exactly (coplanar: the six points span a plane;
    concurrent: the lines share a point)."""
    I = invariant_vector(lines)
    if not I.is_zero():
        return None
    meet = set(meeting_pairs(lines))
    for t in combinations(range(4), 3):
        if all(p in meet for p in combinations(t, 2)):
            ls = [lines[k] for k in t]
            names = ", ".join(str(k + 1) for k in t)
            if _span_rank(ls) <= 3:
                return f"lines {names} lie in one plane (I = 0, seed 002 §3:1.2 case 1)"
            return f"lines {names} pass through one point (I = 0; the dual of case 1, missing from seed 002)"
    for k in range(4):
        if all(tuple(sorted((k, j))) in meet for j in range(4) if j != k):
            return f"line {k + 1} meets the other three (I = 0, seed 002 §3:1.2 case 2)"
    raise AssertionError("unreachable: I = 0 forces a triangle or a star of meeting lines")  # pragma: no cover
