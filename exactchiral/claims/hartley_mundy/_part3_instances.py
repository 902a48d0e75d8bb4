"""Instance generators shared by the Part III claims (seed 002 §3): points, lines, cameras, and the special
configurations Part III talks about — lines built on chosen transversals (rational, or complex conjugate through
Gaussian-rational parameters), meeting, coplanar and concurrent lines, collinear points.

Every generator takes a draw source (``src.integer``, ``src.choice``, ``src.boolean``) and retries a bounded number
of times (:func:`exactchiral.generate._retry`)."""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...geometry import Camera
from ...invariants.degenerate import general_position_failure, rank_of
from ...invariants.quadratic_field import QuadraticField
from ...invariants.transversals import lines_on_transversals, points_with_cross_ratio
from ...numbers import Matrix, Vector

H4 = 6


def ivec(src, n: int = 4, h: int = H4) -> Vector:
    return gen.integer_vector(src, n, h)


def nonzero_rational(src, h: int = 9) -> fmpq:
    while True:
        q = gen.rational(src, h)
        if q != 0:
            return q


def points(src, n: int, dim: int = 4, h: int = H4) -> list:
    """n points of P^(dim-1) in general position."""
    def draw():
        pts = [ivec(src, dim, h) for _ in range(n)]
        return None if general_position_failure(pts) else pts
    return gen._retry(draw, f"{n} points in general position", src)


def line(src, h: int = H4) -> tuple:
    def draw():
        a, b = ivec(src, 4, h), ivec(src, 4, h)
        return (a, b) if rank_of([a, b]) == 2 else None
    return gen._retry(draw, "a line", src)


def skew_lines(src, k: int, h: int = H4) -> list:
    """k pairwise skew lines."""
    from ...invariants.four_lines import line_bracket

    def draw():
        ls = [line(src, h) for _ in range(k)]
        ok = all(line_bracket(ls[i], ls[j]) != 0 for i in range(k) for j in range(i + 1, k))
        return ls if ok else None
    return gen._retry(draw, f"{k} skew lines", src)


def homography(src) -> Matrix:
    return gen.homography(src, height=4, det_sign=src.choice((1, -1)))


def reparametrise(src, l) -> tuple:
    """Two other points of the line: D [a; b] with D a random invertible 2x2 matrix."""
    D = gen.invertible_matrix(src, 2, 5)
    a, b = l
    return a * D[0, 0] + b * D[0, 1], a * D[1, 0] + b * D[1, 1]


def camera(src) -> Camera:
    return gen.camera(src, height=6, det_sign=src.choice((1, -1)))


def two_cameras(src) -> tuple:
    def draw():
        A, B = camera(src), camera(src)
        return (A, B) if rank_of([A.cramer_center, B.cramer_center]) == 2 else None
    return gen._retry(draw, "two cameras with distinct centres", src)


def cross_ratio_value(src) -> fmpq:
    """A rational cross ratio other than 0, 1."""
    while True:
        q = gen.rational(src, 7)
        if q not in (0, 1):
            return q


def _moebius_params(src, params) -> list:
    """Apply a random invertible 2x2 map to parameters (s, t): cross ratios are unchanged."""
    D = gen.invertible_matrix(src, 2, 4)
    return [(D[0, 0] * s + D[0, 1] * t, D[1, 0] * s + D[1, 1] * t) for s, t in params]


def transversal_configuration(src, alpha=None, beta=None) -> dict:
    """Four lines a_i b_i with a_i on tau1, b_i on tau2 (skew), cr(a_i) = alpha and cr(b_i) = beta (the seed's
    independence construction), in a random frame."""
    def draw():
        p, q, r, w = (ivec(src) for _ in range(4))
        if Matrix.from_rows([p, q, r, w]).det() == 0:
            return None
        al = alpha if alpha is not None else cross_ratio_value(src)
        be = beta if beta is not None else cross_ratio_value(src)
        if al == be:
            return None
        ls = lines_on_transversals((p, q), (r, w), _moebius_params(src, points_with_cross_ratio(al)),
                                   _moebius_params(src, points_with_cross_ratio(be)))
        if any(rank_of(l) < 2 for l in ls):
            return None
        return {"lines": ls, "tau1": (p, q), "tau2": (r, w), "alpha": al, "beta": be}
    return gen._retry(draw, "four lines on two chosen transversals", src)


def complex_configuration(src) -> dict:
    """Four real lines whose transversals are complex conjugate: tau = span(P, R) with P, R in Q(i)^4,
    a_k = z_k P + w_k R for Gaussian-rational (z_k, w_k), and the real line through a_k and its conjugate
    (spanned by Re a_k, Im a_k).  The cross ratio on tau is then complex in general."""
    K = QuadraticField(-1)
    i = K.sqrt

    def draw():
        p, q, r, w = (ivec(src, 4, 4) for _ in range(4))
        if Matrix.from_rows([p, q, r, w]).det() == 0:
            return None
        P = [K(a) + i * b for a, b in zip(p, q)]
        R = [K(a) + i * b for a, b in zip(r, w)]
        ls = []
        for _ in range(4):
            z = K(src.integer(-4, 4)) + i * src.integer(-4, 4)
            u = K(src.integer(-4, 4)) + i * src.integer(-4, 4)
            a = [z * x + u * y for x, y in zip(P, R)]
            re, im = Vector([c.a for c in a]), Vector([c.b for c in a])
            if rank_of([re, im]) < 2:
                return None
            ls.append((re, im))
        from ...invariants.four_lines import line_bracket

        if any(line_bracket(ls[a], ls[b]) == 0 for a in range(4) for b in range(a + 1, 4)):
            return None
        return {"lines": ls}
    return gen._retry(draw, "four real lines with complex transversals", src)


def point_on(src, l) -> Vector:
    a, b = l
    while True:
        s, t = src.integer(-4, 4), src.integer(-4, 4)
        if (s, t) != (0, 0):
            return a * s + b * t


def line_through_point(src, x) -> tuple:
    def draw():
        y = ivec(src)
        return (x, y) if rank_of([x, y]) == 2 else None
    return gen._retry(draw, "a line through a point", src)


def line_in_plane(src, basis3) -> tuple:
    """A random line in the plane spanned by three points."""
    def draw():
        c1 = [src.integer(-4, 4) for _ in range(3)]
        c2 = [src.integer(-4, 4) for _ in range(3)]
        a = basis3[0] * c1[0] + basis3[1] * c1[1] + basis3[2] * c1[2]
        b = basis3[0] * c2[0] + basis3[1] * c2[1] + basis3[2] * c2[2]
        return (a, b) if rank_of([a, b]) == 2 else None
    return gen._retry(draw, "a line in a plane", src)


#: the meeting patterns of four lines the degenerate-case claims draw
PATTERNS = ("generic", "coplanar-triple", "concurrent-triple", "star", "one-meets-two", "two-pairs", "path")


#: the degree sequence of each pattern's meeting graph (which lines meet which)
PATTERN_DEGREES = {"generic": (0, 0, 0, 0), "coplanar-triple": (0, 2, 2, 2), "concurrent-triple": (0, 2, 2, 2),
                   "star": (1, 1, 1, 3), "one-meets-two": (0, 1, 1, 2), "two-pairs": (1, 1, 1, 1),
                   "path": (1, 1, 2, 2)}


def patterned_lines(src, pattern: str, relabel: bool = True) -> list:
    """Four lines with a prescribed meeting pattern and no other incidence (checked: the meeting graph has the
    pattern's degree sequence), relabelled at random unless ``relabel=False`` (then: the triple is lines 1-3,
    the star's centre and the line meeting two is line 1)."""
    from ...invariants.four_lines import meeting_pairs

    def draw():
        ls = _patterned(src, pattern)
        deg = [0] * 4
        for i, j in meeting_pairs(ls):
            deg[i] += 1
            deg[j] += 1
        return ls if tuple(sorted(deg)) == PATTERN_DEGREES[pattern] else None
    ls = gen._retry(draw, f"four lines with the pattern {pattern}", src)
    if not relabel:
        return ls
    perm = list(range(4))
    for k in range(3, 0, -1):  # relabel the lines at random
        j = src.integer(0, k)
        perm[k], perm[j] = perm[j], perm[k]
    return [ls[k] for k in perm]


def _patterned(src, pattern: str) -> list:
    if pattern == "generic":
        return skew_lines(src, 4)
    if pattern == "coplanar-triple":
        base = points(src, 3)
        ls = [line_in_plane(src, base) for _ in range(3)] + [line(src)]
    elif pattern == "concurrent-triple":
        o = ivec(src)
        ls = [line_through_point(src, o) for _ in range(3)] + [line(src)]
    elif pattern == "star":
        l0 = line(src)
        ls = [l0] + [line_through_point(src, point_on(src, l0)) for _ in range(3)]
    elif pattern == "one-meets-two":
        l0 = line(src)
        ls = [l0, line_through_point(src, point_on(src, l0)), line_through_point(src, point_on(src, l0)),
              line(src)]
    elif pattern == "two-pairs":
        l0, l2 = line(src), line(src)
        ls = [l0, line_through_point(src, point_on(src, l0)), l2, line_through_point(src, point_on(src, l2))]
    elif pattern == "path":  # 1-2, 2-3, 3-4 meet
        l0 = line(src)
        l1 = line_through_point(src, point_on(src, l0))
        l2 = line_through_point(src, point_on(src, l1))
        l3 = line_through_point(src, point_on(src, l2))
        ls = [l0, l1, l2, l3]
    else:
        raise ValueError(pattern)
    return ls


def images_of_line(cams, l) -> list:
    return [(A.matrix @ l[0]).cross(A.matrix @ l[1]) for A in cams]
