"""Brackets and cross ratios: the algebra every invariant of seed 002 Part III is built from.

Everything here uses only ``+``, ``-``, ``*`` (and ``/`` for a ratio), so the same functions run on rationals
(``fmpq``), on the dual numbers of :mod:`.dual` (exact derivatives) and on the quadratic field of
:mod:`.quadratic_field` (transversals with irrational or complex coordinates).

* ``bracket(v_1, .., v_n)`` = det[v_1; ..; v_n] (the vectors as rows), n = 2, 3, 4;
* ``meet_line_plane(line, pi)``: the point where a line meets a plane;
* ``plane_through(a, b, x)`` (3.8): the plane p with ``(-1)^j p_j`` = the 3x3 minor of ``[a; b; x]`` without
  column j (j = 1..4), so that ``p . y = det[a; b; x; y]`` for every y and ``p . x = 0`` (3.9);
* ``cross_ratio_pair(b12, b34, b13, b24)`` = ``(b12 b34, b13 b24)`` — **the cross-ratio convention of this
  package**: ``cr(p_1, p_2; p_3, p_4) = [p_1 p_2][p_3 p_4] / ([p_1 p_3][p_2 p_4])``, the pattern of I_1 (3.4)
  (the seed never states one; this is the one under which (3.13) holds, see ERRATA E90).  On the affine
  parameter of a line, ``cr(0, alpha; 1, inf) = alpha``;
* ``line_coordinate_brackets(points)``: the brackets ``[p q]`` of collinear points in P^3 (or P^2) — the 2x2
  minor of one coordinate pair (r, s) on which the line's Plücker coordinate is nonzero, which is the scalar
  coordinate of ``p ^ q`` along the line (any other choice multiplies every bracket by one common factor).
"""

from __future__ import annotations

from itertools import combinations

__all__ = ["det2", "det3", "det4", "bracket", "plane_through", "dot", "cross", "cross_ratio_pair", "cross_ratio",
           "line_coordinate_pair", "line_bracket_on", "collinear_cross_ratio", "PAIRS4", "meet_line_plane"]

#: the six coordinate pairs (r, s), r < s, of P^3 in the order (01, 02, 03, 12, 13, 23)
PAIRS4 = tuple(combinations(range(4), 2))


def det2(a, b, c, d):
    """det [[a, b], [c, d]]."""
    return a * d - b * c


def det3(r0, r1, r2):
    """The determinant of the 3x3 matrix with rows r0, r1, r2."""
    return (r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0])
            + r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]))


def det4(r0, r1, r2, r3):
    """The determinant of the 4x4 matrix with rows r0..r3 (Laplace expansion on the first two rows)."""
    lo = [r0[i] * r1[j] - r0[j] * r1[i] for i, j in PAIRS4]          # 2x2 minors of rows 0, 1
    hi = [r2[i] * r3[j] - r2[j] * r3[i] for i, j in PAIRS4]          # of rows 2, 3
    # complementary pairs: 01-23, 02-13, 03-12, 12-03, 13-02, 23-01 with signs + - + + - +
    return lo[0] * hi[5] - lo[1] * hi[4] + lo[2] * hi[3] + lo[3] * hi[2] - lo[4] * hi[1] + lo[5] * hi[0]


def bracket(*vs):
    """[v_1 .. v_n] = det of the n x n matrix with rows v_i (n = 2, 3, 4)."""
    n = len(vs)
    vs = [getattr(v, "_e", v) for v in vs]  # exact Vectors: index their tuple directly (speed)
    if any(len(v) != n for v in vs):
        raise ValueError(f"a bracket of {n} vectors needs vectors of length {n}")
    if n == 2:
        return det2(vs[0][0], vs[0][1], vs[1][0], vs[1][1])
    if n == 3:
        return det3(*vs)
    if n == 4:
        return det4(*vs)
    raise ValueError(f"brackets of {n} vectors are not implemented (n = 2, 3, 4)")


def dot(u, v):
    acc = u[0] * v[0]
    for a, b in zip(u[1:], v[1:]):
        acc = acc + a * b
    return acc


def cross(u, v):
    """u x v for 3-vectors (the line through two image points, the meet of two image lines)."""
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def plane_through(a, b, x) -> tuple:
    """(3.8): the plane through the points a, b, x of P^3: ``p_j = (-1)^j det([a; b; x] without column j)``
    (j = 1..4), so that ``p . y = det[a; b; x; y]``; zero iff a, b, x are collinear."""
    rows = (a, b, x)
    out = []
    for j in range(4):
        cols = [c for c in range(4) if c != j]
        m = det3(*[[r[c] for c in cols] for r in rows])
        out.append(m if (j + 1) % 2 == 0 else -m)
    return tuple(out)


def meet_line_plane(line, plane) -> list:
    """The point where the line (a, b) meets the plane pi: (pi . b) a - (pi . a) b (the zero vector when the line
    lies in the plane)."""
    a, b = line
    pb, pa = dot(plane, b), dot(plane, a)
    return [x * pb - y * pa for x, y in zip(a, b)]


def cross_ratio_pair(b12, b34, b13, b24) -> tuple:
    """The cross ratio as a point (numerator, denominator) of P^1: ``([12][34], [13][24])``."""
    return b12 * b34, b13 * b24


def cross_ratio(b12, b34, b13, b24):
    """``[12][34] / ([13][24])``, or None when the denominator vanishes (the seed's "undefined")."""
    num, den = cross_ratio_pair(b12, b34, b13, b24)
    if den == 0:
        return None
    return num / den


def line_coordinate_pair(points) -> tuple:
    """The coordinate pair (r, s) on which the brackets of collinear points are read: the first pair whose 2x2
    minor is nonzero for some two of the points.  Raises ValueError if all the points coincide."""
    n = len(points[0])
    for r, s in combinations(range(n), 2):
        for p, q in combinations(points, 2):
            if det2(p[r], p[s], q[r], q[s]) != 0:
                return r, s
    raise ValueError("the points all coincide: they span no line")


def line_bracket_on(rs: tuple, p, q):
    """[p q] read on the coordinate pair rs (see :func:`line_coordinate_pair`)."""
    r, s = rs
    return det2(p[r], p[s], q[r], q[s])


def collinear_cross_ratio(p1, p2, p3, p4):
    """cr(p_1, p_2; p_3, p_4) of four collinear points (None where the denominator vanishes).  Collinearity is
    the caller's promise (every claim that uses this checks it)."""
    rs = line_coordinate_pair([p1, p2, p3, p4])
    b = lambda p, q: line_bracket_on(rs, p, q)  # noqa: E731
    return cross_ratio(b(p1, p2), b(p3, p4), b(p1, p3), b(p2, p4))
