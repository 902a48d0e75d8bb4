"""Invariants of six points of P^3 and their planar analogue, five points of P^2 (seed 002 §3:1.1).

* **Frame invariants.** The first n+2 points (n = 3: five; n = 2: four) are sent to the standard frame
  e_1, .., e_{n+1}, (1, .., 1); the homogeneous coordinates of the last point in that frame are the invariants
  (:func:`frame_coordinates`, scaled so that the first nonzero coordinate is 1).  The frame exists iff no n+1 of
  the first n+2 points lie on a hyperplane (:func:`frame_failure` names the offending points).
* **Pencil cross ratios.** For base points x_i, x_j of P^3 the four other points span four planes of the pencil
  through the line x_i x_j; since the plane <x_i, x_j, x_k> has bracket ``[ijkl] = det[x_i; x_j; x_k; x_l]``
  with the plane through x_l, its cross ratio is (:func:`pencil_cross_ratio`, convention of :mod:`.brackets`)
  ``cr_{ij}(k_1, k_2; k_3, k_4) = [i j k_1 k_2][i j k_3 k_4] / ([i j k_1 k_3][i j k_2 k_4])``
  with k_1 < k_2 < k_3 < k_4 the other four points; keys ``"12|3456"`` (1-based).  In P^2 the pencil of lines
  through x_i gives ``cr_i = [i k_1 k_2][i k_3 k_4] / ([i k_1 k_3][i k_2 k_4])``, keys ``"1|2345"``.  The seed's
  own definition — the cross ratio of the points where a line skew to x_i x_j meets the four planes — is
  :func:`pencil_cross_ratio_via_line` (a different computation, compared by the claims).
* **Degenerate configurations** (footnote 5): a cross ratio is None where its denominator vanishes; the frame is
  refused with a sentence naming the points.
"""

from __future__ import annotations

from itertools import combinations

from flint import fmpq

from ..chirality.hartley import standard_frame
from ..numbers import Matrix, Vector, as_vector
from .brackets import bracket, collinear_cross_ratio, cross_ratio, meet_line_plane, plane_through
from .degenerate import DegenerateConfiguration, coincident, collinear_triple, coplanar_quadruple, names

__all__ = ["frame_failure", "frame_matrix", "frame_coordinates", "normalise_first_nonzero", "pencil_key",
           "pencil_cross_ratio", "pencil_cross_ratios", "pencil_cross_ratio_via_line", "planar_pencil_cross_ratio",
           "planar_pencil_cross_ratios", "as_points", "frame_point_list", "bracket_table",
           "pencil_cross_ratios_from", "signed_bracket"]


def as_points(points, dim: int) -> list:
    pts = [as_vector(p) for p in points]
    for k, p in enumerate(pts):
        if len(p) != dim:
            raise DegenerateConfiguration(f"point {k + 1} has {len(p)} coordinates, expected {dim}")
        if p.is_zero():
            raise DegenerateConfiguration(f"point {k + 1} is the zero vector (not a point)")
    return pts


def normalise_first_nonzero(v) -> Vector:
    v = as_vector(v)
    k = next(i for i, x in enumerate(v) if x != 0)
    return v / v[k]


def frame_failure(points) -> str | None:
    """Why the first n+2 points of P^n (n = 2, 3) do not form a projective frame, or None."""
    pts = [as_vector(p) for p in points]
    n1 = len(pts[0])
    base = pts[:n1 + 1]
    c = coincident(base)
    if c is not None:
        return f"{names(c)} coincide: the first {n1 + 1} points are not a projective frame"
    t = collinear_triple(base)
    if t is not None:
        return (f"{names(t)} are collinear (seed 002 footnote 5): the first {n1 + 1} points are not a projective "
                "frame")
    if n1 == 4:
        q = coplanar_quadruple(base)
        if q is not None:
            return f"{names(q)} are coplanar: the first five points are not a projective frame"
    return None


def frame_matrix(points) -> Matrix:
    """B with B e_i ≈ x_i (i <= n+1) and B (1, .., 1) ≈ x_{n+2}: the frame of the first n+2 points
    (:func:`exactchiral.chirality.hartley.standard_frame`).  The frame coordinates of x are ``B^{-1} x``.
    The frame exists iff det[x_1 .. x_{n+1}] != 0 and x_{n+2} has no zero coordinate in that basis; only when
    it does not is :func:`frame_failure` asked for the reason."""
    pts = [as_vector(p) for p in points]
    n1 = len(pts[0])
    X = Matrix.from_columns(pts[:n1])
    if X.det() != 0 and all(c != 0 for c in X.solve(pts[n1])):
        return standard_frame(pts[:n1 + 1])
    raise DegenerateConfiguration(frame_failure(pts) or "the first points are not a projective frame")


def frame_coordinates(points) -> Vector:
    """§3:1.1 / §3:4.2: the coordinates of the last point (the sixth in P^3, the fifth in P^2) in the frame in
    which the first n+2 are e_1, .., e_{n+1}, (1, .., 1), scaled so that the first nonzero one is 1."""
    pts = [as_vector(p) for p in points]
    n1 = len(pts[0])
    if len(pts) != n1 + 2:
        raise DegenerateConfiguration(f"frame coordinates need {n1 + 2} points of P^{n1 - 1}, got {len(pts)}")
    B = frame_matrix(pts)
    return normalise_first_nonzero(B.solve(pts[-1]))


def pencil_key(i: int, j: int, ks, planar: bool = False) -> str:
    base = f"{i + 1}" if planar else f"{i + 1}{j + 1}"
    return base + "|" + "".join(str(k + 1) for k in ks)


def pencil_cross_ratio(points, i: int, j: int, ks):
    """cr of the planes <x_i, x_j, x_k> (k in ks, in that order) of the pencil through the line x_i x_j:
    ``[i j k1 k2][i j k3 k4] / ([i j k1 k3][i j k2 k4])`` (0-based indices; None where the denominator
    vanishes)."""
    x = points
    b = lambda p, q: bracket(x[i], x[j], x[p], x[q])  # noqa: E731
    k1, k2, k3, k4 = ks
    return cross_ratio(b(k1, k2), b(k3, k4), b(k1, k3), b(k2, k4))


def _perm_sign(idx) -> int:
    s = 1
    idx = list(idx)
    for a in range(len(idx)):
        for b in range(a + 1, len(idx)):
            if idx[a] > idx[b]:
                s = -s
    return s


def bracket_table(points) -> dict:
    """{sorted index tuple: bracket} for every (n+1)-subset of the points (the only brackets the pencil cross
    ratios use: 15 for six points of P^3, 10 for five points of P^2)."""
    n1 = len(points[0])
    return {t: bracket(*[points[k] for k in t]) for t in combinations(range(len(points)), n1)}


def signed_bracket(table: dict, idx) -> object:
    """The bracket of the points idx (any order) from :func:`bracket_table`."""
    return table[tuple(sorted(idx))] * _perm_sign(idx)


def _pencil_plan() -> list:
    """For each base pair (i, j) and the other points k1 < k2 < k3 < k4, the four brackets
    [ijk1k2], [ijk3k4], [ijk1k3], [ijk2k4] as (sorted index tuple, sign) pairs (computed once)."""
    plan = []
    for i, j in combinations(range(6), 2):
        k1, k2, k3, k4 = [k for k in range(6) if k not in (i, j)]
        plan.append([(tuple(sorted(idx)), _perm_sign(idx)) for idx in
                     ((i, j, k1, k2), (i, j, k3, k4), (i, j, k1, k3), (i, j, k2, k4))])
    return plan


_PLAN = _pencil_plan()


def pencil_cross_ratios_from(points, table: dict | None = None) -> list:
    """The 15 pencil cross ratios in the order of :func:`pencil_cross_ratios`, from the bracket table (works
    over any ring with + - * /, e.g. dual numbers)."""
    t = table if table is not None else bracket_table(points)
    out = []
    for quad in _PLAN:
        b12, b34, b13, b24 = (t[idx] if sg > 0 else -t[idx] for idx, sg in quad)
        out.append(cross_ratio(b12, b34, b13, b24))
    return out


def pencil_cross_ratios(points) -> dict:
    """All 15 pencil cross ratios of six points of P^3, keyed ``"ij|klmn"`` (1-based; the four other points in
    increasing order)."""
    pts = as_points(points, 4)
    if len(pts) != 6:
        raise DegenerateConfiguration(f"six points are needed, got {len(pts)}")
    keys = [pencil_key(i, j, [k for k in range(6) if k not in (i, j)]) for i, j in combinations(range(6), 2)]
    return dict(zip(keys, pencil_cross_ratios_from(pts)))


def pencil_cross_ratio_via_line(points, i: int, j: int, ks, line):
    """The seed's definition: the line ``line = (c, d)`` (skew to x_i x_j) meets the plane
    ``pi_k = <x_i, x_j, x_k>`` (3.8) at ``(pi_k . d) c - (pi_k . c) d``; the cross ratio of these four points on
    the line.  None where a plane contains the line or the denominator vanishes."""
    c, d = (as_vector(v) for v in line)
    meets = []
    for k in ks:
        p = Vector(meet_line_plane((c, d), plane_through(points[i], points[j], points[k])))
        if p.is_zero():
            return None
        meets.append(p)
    return collinear_cross_ratio(*meets)


def planar_pencil_cross_ratio(points, i: int, ks):
    """P^2: cr of the lines x_i x_k (k in ks) through x_i: ``[i k1 k2][i k3 k4] / ([i k1 k3][i k2 k4])``."""
    x = points
    b = lambda p, q: bracket(x[i], x[p], x[q])  # noqa: E731
    k1, k2, k3, k4 = ks
    return cross_ratio(b(k1, k2), b(k3, k4), b(k1, k3), b(k2, k4))


def planar_pencil_cross_ratios(points) -> dict:
    """The 5 pencil cross ratios of five points of P^2, keyed ``"i|klmn"``."""
    pts = as_points(points, 3)
    if len(pts) != 5:
        raise DegenerateConfiguration(f"five points of P^2 are needed, got {len(pts)}")
    out = {}
    for i in range(5):
        ks = [k for k in range(5) if k != i]
        out[pencil_key(i, i, ks, planar=True)] = planar_pencil_cross_ratio(pts, i, ks)
    return out


def frame_point_list(coords) -> list:
    """e_1, .., e_{n+1}, (1, .., 1), coords: the configuration in its own frame (for closed forms)."""
    y = as_vector(coords)
    n1 = len(y)
    pts = [Vector([fmpq(1) if r == c else fmpq(0) for r in range(n1)]) for c in range(n1)]
    return pts + [Vector([1] * n1), y]
