"""Generators of scenes for seed 002 Part IV (sources as in :mod:`exactchiral.generate`).

* :func:`true_scene` — m finite cameras facing a common point, n points in front of all of them, plus optional
  extra points with a prescribed pattern of depth signs (e.g. in front of camera 1 and behind camera 2, the
  configuration Theorem 4.16 excludes, or behind both);
* :func:`projective_frame` — a random H0 (det of both signs), optionally with its plane sent to infinity through
  a scene point (a point at infinity in the frame), through a camera centre (a camera at infinity), or within
  2^-k of a point (the float backend's hard case);
* :func:`weak_realization` — (P_j H0^{-1} s_j, H0 x_i t_i) with random signs and scales s_j, t_i;
* :func:`planar_scene` — points of a plane in R^3 with a parametrisation E (x^ = E s^);
* :func:`real_camera` — K R [I | -c] with K upper triangular with positive diagonal and R an exact rotation.
"""

from __future__ import annotations

from flint import fmpq

from .. import generate as gen
from ..geometry import Arrangement, Camera
from ..numbers import Matrix, Vector
from .scenes import point_in_front

__all__ = ["true_scene", "projective_frame", "weak_realization", "planar_scene", "real_camera", "pattern_point",
           "random_point"]


def random_point(src, height: int = 8) -> Vector:
    return Vector(list(gen.integer_vector(src, 3, height, nonzero=False)) + [1])


def pattern_point(src, cams, x0: Vector, pattern, tries: int = 400):
    """A finite point whose depth signs in the cameras are ``pattern`` (+1 / -1 each), or None: random points,
    and points near the centres on the far side from x0."""
    for k in range(tries):
        if k % 2 == 0:
            q = random_point(src, 12)
        else:
            A = cams[src.integer(0, len(cams) - 1)]
            c = A.center
            t = fmpq(src.integer(1, 8), src.integer(1, 8))
            q = c + (c - x0) * t + Vector(list(gen.integer_vector(src, 3, 2, nonzero=False)) + [0]) * fmpq(1, 8)
        if all(A.principal_plane.dot(q) != 0 for A in cams) and \
                tuple(A.depth_sign(q) for A in cams) == tuple(pattern):
            return q
    return None


def _surrounding(src, m: int, height: int):
    """Cameras around x0: centres x0 + v and x0 - v (and random ones for m > 2), each mirrored to face x0; and two
    points x0 ± u (u not parallel to v, small enough to be in front of every camera).  The segments between the
    first two centres and between the two points cross at x0, so no plane separates the centres from the points;
    no point lies on the baseline."""
    for _ in range(gen.RETRIES):
        x0 = Vector(list(gen.integer_vector(src, 3, height, nonzero=False)) + [1])
        v = Vector(list(gen.integer_vector(src, 3, height)) + [0])
        cs = [x0 + v, x0 - v]
        cs += [x0 + Vector(list(gen.integer_vector(src, 3, height)) + [0]) for _ in range(m - 2)]
        cams = [gen.camera_with_center(src, c, height) for c in cs]
        if any(A.principal_plane.dot(x0) == 0 for A in cams):
            continue
        cams = [A if A.depth_sign(x0) > 0 else gen.mirrored(A) for A in cams]
        u = Vector(list(gen.integer_vector(src, 3, height)) + [0])
        if v[0:3].cross(u[0:3]).is_zero():
            continue
        for _ in range(60):
            pair = [x0 + u, x0 - u]
            if all(A.principal_plane.dot(p) != 0 and A.depth_sign(p) > 0 for A in cams for p in pair):
                return Arrangement(cams), x0, pair
            u = u / 2
    raise gen.GenerationFailed("no surrounding cameras")


def true_scene(src, m: int = 2, n: int = 6, kind: str | None = None, extra=(), height: int = 6) -> dict:
    """{"cameras", "points", "x0", "patterns"}: cameras facing x0; n points in front of all; then one point per
    pattern in ``extra`` (skipped if none is found; ``patterns`` lists the depth signs of every point).
    ``kind`` is an arrangement kind of :func:`exactchiral.generate.arrangement` or "surrounding" (centres on both
    sides of x0, two points on both sides of x0: then no plane separates the centres from the points)."""
    kinds = [k for k in gen.ARRANGEMENT_KINDS if m >= 2 or k != "center-on-principal-plane"] + ["surrounding"]
    kind = kind or src.choice(kinds)
    pair = []
    if kind == "surrounding":
        arr, x0, pair = _surrounding(src, m, height)
    else:
        arr, x0 = gen.facing(src, gen.arrangement(src, m=m, kind=kind, height=height), height=height)
    cams = list(arr)
    pts = pair + [point_in_front(src, arr, x0, height) for _ in range(max(0, n - len(pair)))]
    pts = [p / p[3] for p in pts]
    for pat in extra:
        q = pattern_point(src, cams, x0, pat)
        if q is not None:
            pts.append(q / q[3])
    pats = [tuple(A.depth_sign(q) for A in cams) for q in pts]
    return {"cameras": cams, "points": pts, "x0": x0, "patterns": pats, "kind": kind}


def projective_frame(src, points, cams, mode: str = "random", height: int = 4) -> Matrix:
    """A random H0.  mode: "random"; "through-point" (h0^T x_k = 0 for a random scene point: x_k goes to
    infinity); "through-centre" (h0^T c_j = 0: camera j goes to infinity); "near-point" (h0^T x_k = 2^-k')."""
    for _ in range(gen.RETRIES):
        if mode == "random":
            H = gen.homography(src, height=height, det_sign=src.choice((1, -1)))
        else:
            target = (src.choice(points) if mode in ("through-point", "near-point")
                      else src.choice(cams).center)
            h = gen.integer_vector(src, 4, height)
            k = next((i for i in range(4) if target[i] != 0), 3)
            h = list(h)
            h[k] = 0
            h[k] = -Vector(h).dot(target) / target[k]
            h = Vector(h)
            if mode == "near-point":
                h = h + Vector([0, 0, 0, 1]) * fmpq(1, 2 ** src.integer(20, 40)) / target[3]
            if h.is_zero():
                continue
            H = gen.homography(src, height=height, last_row=h, det_sign=src.choice((1, -1)))
        return H
    raise gen.GenerationFailed("no frame")


def weak_realization(src, cams, points, H0) -> tuple:
    """(P_j H0^{-1} s_j, H0 x_i t_i) with s_j, t_i random nonzero rationals of random sign."""
    Hi = H0.inverse()
    cs = [Camera(A.matrix @ Hi * src.choice((-3, -2, -1, 1, 2, fmpq(1, 2)))) for A in cams]
    xs = [(H0 @ x) * src.choice((-2, -1, fmpq(-1, 3), 1, 2, 3)) for x in points]
    return cs, xs


def planar_scene(src, n: int = 6, height: int = 5) -> dict:
    """A plane x^ = E s^ (E 4x3: directions e1, e2 and an origin o, last row (0, 0, 1)) and n points s_i of it."""
    while True:
        e1, e2 = gen.integer_vector(src, 3, height), gen.integer_vector(src, 3, height)
        if not e1.cross(e2).is_zero():
            break
    o = gen.integer_vector(src, 3, height, nonzero=False)
    E = Matrix([[e1[i], e2[i], o[i]] for i in range(3)] + [[0, 0, 1]])
    ss = []
    while len(ss) < n:
        s = Vector([fmpq(src.integer(-height, height), src.integer(1, 3)) for _ in range(2)] + [1])
        if s not in ss:
            ss.append(s)
    return {"E": E, "s": ss, "x": [E @ s for s in ss]}


def real_camera(src, centre, height: int = 4) -> Camera:
    """K R [I | -c~] with K = [[a, s, p], [0, b, q], [0, 0, 1]] (a, b > 0) and R a random exact rotation."""
    R = gen.rotation(src, height)
    K = Matrix([[src.integer(1, 5), src.integer(-2, 2), src.integer(-3, 3)], [0, src.integer(1, 5),
                src.integer(-3, 3)], [0, 0, 1]])
    M = K @ R
    c = Vector(centre)[0:3]
    t = -(M @ c)
    return Camera(Matrix([list(M.row(i)) + [t[i]] for i in range(3)]))
