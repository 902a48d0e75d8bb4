"""Exact scenes for property tests of structure-from-motion code: Euclidean arrangements, points in front of every
camera spread over the visible region, points near a chosen boundary with bounded images, points whose images are
exact doubles.  Generators take a draw source ``src`` (:mod:`exactchiral.generate`); :mod:`exactchiral.strategies`
runs them on hypothesis' draws.

**Euclidean arrangements** (:func:`euclidean_arrangement`): cameras [R_i | t_i], R_i exact rational rotations
(:func:`exactchiral.generate.rotation`), A_1 = [I | 0] when ``normalised`` (OpenCV's two-view frame).  Kinds
(:data:`EUCLIDEAN_KINDS`): ``facing`` — every camera looks at a common point x (centre c = x - d R^T e_3, d > 0,
so x has depth d); ``forward`` — every centre on the optical axis of camera 1, all looking along it (the focus of
expansion is in view; the baseline meets the region in front of both cameras); ``sideways`` — camera 2's centre
on camera 1's principal plane (a stereo rig), facing a common point; ``collinear`` — centres on one line, facing a
common point; ``random`` — rotations and translations at random (the chiral domain may be empty).

**The region sampled** (:func:`front_region`).  For a finite camera A = [G | t] with principal ray n = det(G)
A_{3,.}^T and a point q = (X, w), w > 0: depth(q; A) > 0 iff n^T q > 0 (seed 000 eq. (2)); the affine image is
((A q)_1, (A q)_2) / (A q)_3 and, in front, sign((A q)_3) = sign(det G), so "|image coordinates| < beta" is
|(A q)_k| < beta sign(det G) (A q)_3, k = 1, 2; the distance from X to the principal plane is
n^T q / (w s) with s = |det G| ||G_{3,.}|| (s = 1 for [R | t]; for other cameras ||G_{3,.}|| is rounded up to a
rational, so distances and depths are exact for Euclidean cameras and within a relative 1e-12 otherwise).  Every
request is a finite set of strict linear inequalities a_k^T q > 0 in R^4 (homogeneous), sliced by one
normalisation g^T q = 1:

* ``boundary=None``: depth in (near, far) in every camera (``depth``), images bounded by ``image_bound``; g = n_inf;
* ``boundary="principal-plane"``: the distance to the principal plane of camera ``camera`` in ``distance`` (tiny),
  in front of every other camera; with the image bound this puts X close to that camera's centre, and it is
  feasible only when that centre is not behind another camera (another camera is tried, else the draw fails);
  g = n_inf;
* ``boundary="infinity"``: w / (n_i^T q / s_i) in ``distance`` for camera i = ``camera`` (1 / depth tiny: X far
  away), in front of every camera; g = n_i.

``avoid_centres=r``: depth >= r in every camera (distance >= r from every centre), except, for
``boundary="principal-plane"``, the chosen camera, where X keeps a lateral distance >= r from the optical axis
(one of the four half-spaces sigma (A q)_k >= r s w, drawn).  The image bound defaults to :data:`DEFAULT_IMAGE_BOUND`
so that every region is bounded.  The interior point is the witness of the exact strict LP
(:func:`exactchiral.cones.feasible`); infeasible requests raise GenerationFailed.

**Spread** (:func:`points_in_front`): each point is a short hit-and-run walk inside the region from that witness:
a random integer direction d (projected onto g^T d = 0), the exact interval of steps that keep every inequality,
and a step at a drawn fraction of it (centred: hypothesis shrinks towards the middle of the chord); then the point
is rounded to the coarsest dyadic grid (2^-4, 2^-8, ...) that keeps every inequality, so coordinates stay small.
Points are never drawn by rejection, so no health check trips.

``on_baseline``: some points are drawn on the baseline of cameras 1 and 2 (when it meets the region) — their
images are the epipoles (the focus of expansion of a forward motion), where two-view triangulation is undetermined.

**Exact doubles** (:func:`exact_double_pair`, two views): the image u_i of X in the camera X is nearest to is
rounded to a dyadic grid (2^-24 first, :data:`GRID_BITS`), l = F u_i is scaled to a primitive integer line, and a
dyadic point u_j = (a, b) / 2^k of l (an integer solution of l_1 a + l_2 b = -l_3 2^k by the extended Euclidean
algorithm; gcd(l_1, l_2) must be a power of 2, else u_i moves by one grid step) is taken next to X's image in the
other camera, with |a|, |b| < 2^53 so both coordinates are doubles; X is replaced by the exact intersection of the
two rays, which must still lie in the region (otherwise another grid is tried).  When the epipolar lines of one
image are all parallel (its epipole at infinity, e.g. the ``sideways`` kind) l_1 : l_2 is fixed, gcd(l_1, l_2) is
rarely a power of 2 and some draws fail (GenerationFailed, hypothesis' reject: about 1 draw in 10, more near
infinity).  The images of the new X in both cameras are then exactly the doubles u_1,
u_2.  For three or more views the third image is fixed by the first two and is not a double in general: refused.
"""

from __future__ import annotations

from fractions import Fraction
from math import gcd, isqrt

from flint import fmpq

from .. import generate as gen
from ..cones import feasible
from ..geometry import N_INF, Arrangement, Camera
from ..numbers import Matrix, Vector, hstack, identity, to_rational

__all__ = ["EUCLIDEAN_KINDS", "BOUNDARIES", "DEFAULT_IMAGE_BOUND", "DEFAULT_DEPTH", "DEFAULT_DISTANCE",
           "half_turn", "turned_to_face", "euclidean_arrangement", "front_region", "points_in_front",
           "baseline_points", "exact_double_pair", "WALK_STEPS", "STEP_FRACTIONS"]

EUCLIDEAN_KINDS = ("facing", "forward", "sideways", "collinear", "random")
BOUNDARIES = (None, "principal-plane", "infinity")
#: |image coordinates| < DEFAULT_IMAGE_BOUND unless another bound is asked (normalised coordinates for [R | t])
DEFAULT_IMAGE_BOUND = fmpq(2 ** 10)
DEFAULT_DEPTH = (fmpq(1, 2), fmpq(32))
DEFAULT_DISTANCE = (fmpq(1, 2 ** 40), fmpq(1, 2 ** 20))
#: hit-and-run steps per point, and the number of fractions of a chord a step can stop at
WALK_STEPS = 4
STEP_FRACTIONS = 16


# ---------------------------------------------------------------------------------------------------------------
# arrangements
# ---------------------------------------------------------------------------------------------------------------

def half_turn(A: Camera) -> Camera:
    """diag(1, -1, -1) A: the half-turn about the camera's x axis.  Same centre and principal plane, opposite
    principal ray (the third row changes sign, det G does not), and [R | t] stays [R' | t'] with R' in SO(3)."""
    M = A.matrix
    return Camera(Matrix([list(M.row(0)), list(-M.row(1)), list(-M.row(2))]))


def turned_to_face(src, arr: Arrangement, height: int = 10) -> tuple:
    """``(arr', x)``: every camera that sees the random finite point x from behind is turned round
    (:func:`half_turn`), so x has positive depth in every camera and D_A' != {}; centres, principal planes, det G
    signs, the arrangement's kind and Euclidean cameras stay as they were."""
    def draw():
        x = Vector(list(gen.integer_vector(src, 3, height, nonzero=False)) + [1])
        signs = [A.depth_sign(x) for A in arr]
        if 0 in signs:
            return None
        return Arrangement([A if s > 0 else half_turn(A) for A, s in zip(arr, signs)]), x
    return gen._retry(draw, "a point off every principal plane", src)


def _rt(R: Matrix, c: Vector) -> Camera:
    """[R | -R c], the Euclidean camera with rotation R and centre c."""
    return Camera(hstack([R, -(R @ c)]))


def _axis(R: Matrix) -> Vector:
    """R^T e_3: the viewing direction of [R | t] in the world."""
    return R.row(2)


def _facing_camera(src, x: Vector, height: int) -> Camera:
    R = gen.rotation(src, 3)
    d = fmpq(src.integer(1, 2 * height), 2)
    return _rt(R, x - _axis(R) * d)


def euclidean_arrangement(src, m: int = 2, kind: str = "facing", height: int = 5, normalised: bool = True
                          ) -> Arrangement:
    """m Euclidean cameras of the given kind (module docstring), distinct centres; A_1 = [I | 0] when
    ``normalised``."""
    if kind not in EUCLIDEAN_KINDS:
        raise ValueError(f"unknown Euclidean arrangement kind {kind!r}; expected one of {EUCLIDEAN_KINDS}")
    if m < 1 or (kind in ("forward", "sideways") and m < 2) or (kind == "collinear" and m < 3):
        raise ValueError(f"kind {kind!r} needs more cameras than m = {m}")
    I3 = identity(3)

    def first():
        return _rt(I3, Vector([0, 0, 0])) if normalised else gen.euclidean_camera(src, height)

    def draw():
        A1 = first()
        c1, a1 = A1.center_affine, _axis(A1.G)
        if kind == "random":
            cams = [A1] + [gen.euclidean_camera(src, height) for _ in range(m - 1)]
        elif kind == "forward":
            cams = [A1]
            for _ in range(m - 1):
                R = A1.G if src.boolean() else _rotation_about(src, a1, A1.G)
                cams.append(_rt(R, c1 + a1 * fmpq(src.integer(-2 * height, 2 * height), 2)))
        else:
            x = c1 + a1 * fmpq(src.integer(2, 2 * height), 2)
            if kind == "sideways":
                e = gen.integer_vector(src, 3, height)
                e = e - a1 * e.dot(a1)  # a1 is a unit vector: e lies in camera 1's principal plane
                if e.is_zero():
                    return None
                R = gen.rotation(src, 3)
                c2 = c1 + e
                if _axis(R).dot(x - c2) <= 0:
                    R = half_turn(_rt(R, c2)).G
                cams = [A1, _rt(R, c2)] + [_facing_camera(src, x, height) for _ in range(m - 2)]
            elif kind == "collinear":
                step = gen.integer_vector(src, 3, height)
                cams = [A1]
                for k in range(1, m):
                    R = gen.rotation(src, 3)
                    c = c1 + step * k
                    cams.append(_rt(R, c) if _axis(R).dot(x - c) > 0 else half_turn(_rt(R, c)))
            else:
                cams = [A1] + [_facing_camera(src, x, height) for _ in range(m - 1)]
        try:
            return Arrangement(cams)
        except ValueError:
            return None
    return gen._retry(draw, f"a {kind} Euclidean arrangement of {m} cameras", src)


def _rotation_about(src, axis: Vector, R0: Matrix) -> Matrix:
    """R = R0 Q^T with Q a rational rotation about the world direction ``axis`` (a unit vector, Rodrigues'
    formula with a rational point (c, s) of the unit circle): for axis = R0^T e_3 the viewing direction
    R^T e_3 = Q R0^T e_3 = axis is unchanged, and the relative rotation R R0^T is a rotation about e_3."""
    a, b = src.integer(-3, 3), src.integer(-3, 3)
    if a == 0 and b == 0:
        a = 1
    n = a * a + b * b
    c, s = fmpq(a * a - b * b, n), fmpq(2 * a * b, n)  # a rational point of the unit circle
    u = axis
    K = Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    Q = identity(3) * c + K * s + Matrix.from_columns([u]) @ Matrix.from_rows([u]) * (1 - c)  # Rodrigues
    return R0 @ Q.T


# ---------------------------------------------------------------------------------------------------------------
# the region and the walk
# ---------------------------------------------------------------------------------------------------------------

def _rational_norm_up(v: Vector) -> fmpq:
    """A rational >= ||v||_2, within a relative 1e-12 (exactly ||v|| when ||v||^2 is a rational square)."""
    n2 = v.dot(v)
    p, q = int(n2.p), int(n2.q)
    rp, rq = isqrt(p), isqrt(q)
    if rp * rp == p and rq * rq == q:
        return fmpq(rp, rq)
    scale = 10 ** 12
    return fmpq(isqrt(p * q * scale * scale) + 1, q * scale)


def _scale(A: Camera) -> fmpq:
    """s = |det G| ||G_{3,.}|| (rounded up for non-Euclidean cameras): n^T q / (w s) is the distance to the
    principal plane."""
    return abs(A.det_G) * _rational_norm_up(A.G.row(2))


def _pick(src, seq: list):
    return seq[src.integer(0, len(seq) - 1)]


def front_region(arr: Arrangement, depth=DEFAULT_DEPTH, image_bound=None, boundary=None, camera=None,
                 distance=DEFAULT_DISTANCE, avoid_centres=None, lateral=None) -> tuple:
    """``(rows, g)``: the strict inequalities a^T q > 0 (a list of 4-vectors) and the normalisation g^T q = 1 of
    the request (module docstring).  ``lateral``: for ``boundary="principal-plane"`` with ``avoid_centres``, which
    half-space keeps X off the optical axis, (k, sign) with k in (0, 1)."""
    if boundary not in BOUNDARIES:
        raise ValueError(f"boundary must be one of {BOUNDARIES}, got {boundary!r}")
    beta = DEFAULT_IMAGE_BOUND if image_bound is None else to_rational(image_bound)
    lo, hi = (to_rational(x) for x in depth)
    dlo, dhi = (to_rational(x) for x in distance)
    if not (0 <= lo < hi) or not (0 < dlo < dhi) or not beta > 0:
        raise ValueError("depth must be 0 <= near < far, distance 0 < lo < hi, image_bound > 0")
    r = None if avoid_centres is None else to_rational(avoid_centres)
    rows = [N_INF]
    for j, A in enumerate(arr):
        n, s = A.principal_ray, _scale(A)
        sig = 1 if A.det_G > 0 else -1
        M = A.matrix
        rows.append(n)
        for k in (0, 1):
            rows += [M.row(2) * (beta * sig) + M.row(k), M.row(2) * (beta * sig) - M.row(k)]
        chosen = j == camera
        if boundary is None:
            rows += [n - N_INF * (lo * s), N_INF * (hi * s) - n]
        elif boundary == "principal-plane" and chosen:
            rows += [n - N_INF * (dlo * s), N_INF * (dhi * s) - n]
            if r is not None:
                k, sg = lateral or (0, 1)
                rows.append(M.row(k) * (sg * sig) - N_INF * (r * s))
        elif boundary == "infinity" and chosen:
            rows += [N_INF * s - n * dlo, n * dhi - N_INF * s]
        if r is not None and not (boundary == "principal-plane" and chosen):
            rows.append(n - N_INF * (r * s))
    g = arr[camera].principal_ray if boundary == "infinity" else N_INF
    return [Vector(a) for a in rows], Vector(g)


def _interior(rows: list, g: Vector):
    res = feasible(strict=[list(a) for a in rows], n=4)
    if not res.feasible:
        return None
    q = res.witness
    return q / g.dot(q)


def _chord(rows: list, q: Vector, d: Vector) -> tuple:
    """(lo, hi): q + lam d satisfies every row for lo < lam < hi (the region is bounded, so both are finite)."""
    lo = hi = None
    for a in rows:
        aq, ad = a.dot(q), a.dot(d)
        if ad > 0:
            b = -aq / ad
            lo = b if lo is None or b > lo else lo
        elif ad < 0:
            b = aq / -ad
            hi = b if hi is None or b < hi else hi
    return lo, hi


def _centred_fraction(src) -> fmpq:
    """k / STEP_FRACTIONS, k in 1 .. STEP_FRACTIONS - 1, drawn so that the simplest draw (0) is the middle."""
    z = src.integer(0, STEP_FRACTIONS - 2)
    half = STEP_FRACTIONS // 2
    k = half + (z + 1) // 2 if z % 2 else half - z // 2
    return fmpq(k, STEP_FRACTIONS)


def _inside(rows: list, q: Vector) -> bool:
    return all(a.dot(q) > 0 for a in rows)


def _rounded(rows: list, q: Vector, g: Vector) -> Vector:
    """The point on the coarsest dyadic grid 2^-4, 2^-8, ... (in the chart g^T q = 1) still inside."""
    for bits in range(4, 129, 4):
        N = 2 ** bits
        v = Vector([fmpq(round(Fraction(int(x.p), int(x.q)) * N), N) for x in q])
        if _inside(rows, v):
            return v
    return q


def _walk(src, rows: list, g: Vector, start: Vector) -> Vector:
    q = start
    for _ in range(WALK_STEPS):
        d = gen.integer_vector(src, 4, 3)
        d = d - q * g.dot(d)  # g^T d = 0 (g^T q = 1): stay in the chart
        if d.is_zero():
            continue
        lo, hi = _chord(rows, q, d)
        if lo is None or hi is None or not lo < hi:
            continue
        q = q + d * (lo + (hi - lo) * _centred_fraction(src))
    return _rounded(rows, q, g)


def points_in_front(src, arr: Arrangement, n: int, depth=DEFAULT_DEPTH, image_bound=None, boundary=None,
                    camera=None, distance=DEFAULT_DISTANCE, avoid_centres=None, on_baseline: bool = False,
                    exact_doubles: bool = False) -> list:
    """n points (homogeneous 4-vectors, w > 0) of the requested region (module docstring), each strictly in
    front of every camera.  ``camera`` (0-based) for the boundary modes is drawn among the feasible ones when
    None.  ``exact_doubles`` (two cameras): the images of every point in both cameras are doubles."""
    if exact_doubles and arr.m != 2:
        raise ValueError("exact_doubles needs exactly two cameras (the third image is fixed by the first two)")
    if on_baseline and arr.m < 2:
        raise ValueError("on_baseline needs two cameras")
    cams = list(range(arr.m)) if camera is None else [camera]
    if camera is not None and not 0 <= camera < arr.m:
        raise ValueError(f"camera must be in 0..{arr.m - 1}, got {camera}")
    if boundary is None:
        cams = [None]
    order = cams[:]
    if len(order) > 1:
        k = src.integer(0, len(order) - 1)
        order = order[k:] + order[:k]
    lateral = (src.integer(0, 1), src.choice((1, -1))) if avoid_centres is not None else None

    def region(i, dist):
        rows, g = front_region(arr, depth, image_bound, boundary, i, dist, avoid_centres, lateral)
        return rows, g, _interior(rows, g)

    for i in order:
        rows, g, start = region(i, distance)
        if start is not None:
            break
    else:
        raise gen.GenerationFailed("no point satisfies the request (empty region for every camera tried)")

    def walk():
        if boundary is None:
            return _walk(src, rows, g, start)
        r2, g2, s2 = region(i, _octave(src, distance))  # a log-uniform distance: one binary octave per point
        return _walk(src, r2, g2, s2) if s2 is not None else _walk(src, rows, g, start)

    out = []
    n_base = src.integer(1, max(1, n - 1)) if on_baseline else 0
    base = baseline_points(src, arr, rows, n_base) if n_base else []
    if exact_doubles:  # a baseline point images to the epipoles: kept when they are doubles
        base = [q for q in base if all(_is_double(c) for A in arr for c in _affine_image(A, q))]
    for _ in range(3 * n):
        if len(out) == n:
            return out
        if base:
            out.append(base.pop())
            continue
        q = walk()
        if exact_doubles:
            q = exact_double_pair(src, arr, rows, q)
        if q is not None:
            out.append(q)
    if len(out) == n:
        return out
    raise gen.GenerationFailed(f"only {len(out)} of {n} points with double images")


def _octave(src, distance) -> tuple:
    """A sub-range (2^-(k+1), 2^-k) of ``distance``, k drawn uniformly among the octaves it meets."""
    lo, hi = (to_rational(x) for x in distance)
    k_lo, k_hi = 0, 0
    while fmpq(1, 2 ** (k_lo + 1)) >= hi:
        k_lo += 1
    k_hi = k_lo
    while fmpq(1, 2 ** (k_hi + 1)) > lo:
        k_hi += 1
    k = src.integer(k_lo, k_hi)
    return max(lo, fmpq(1, 2 ** (k + 1))), min(hi, fmpq(1, 2 ** k))


def baseline_points(src, arr: Arrangement, rows: list, k: int) -> list:
    """Up to k points of the region on the baseline c_1 c_2 (finite, w = 1); none when the baseline misses it."""
    c1, c2 = arr[0].center, arr[1].center
    lo, hi = _chord(rows, c1, c2 - c1)  # q(lam) = c1 + lam (c2 - c1), w = 1 along the line
    if lo is None or hi is None or not lo < hi:
        return []
    return [_rounded(rows, c1 + (c2 - c1) * (lo + (hi - lo) * _centred_fraction(src)), N_INF) for _ in range(k)]


# ---------------------------------------------------------------------------------------------------------------
# images that are exact doubles (two views)
# ---------------------------------------------------------------------------------------------------------------

#: the grids (2^-bits) tried for the rounded image, finest needed last: 24 bits first; finer for points very close
#: to a principal plane; coarser for far points, whose disparity (~ baseline / depth) the other image's dyadic
#: solutions (spaced ~ 2^bits |F| 2^-49 along the epipolar line) must resolve
GRID_BITS = (24, 32, 16, 40, 8, 4)


def _frac(x) -> Fraction:
    return Fraction(int(x.p), int(x.q))


def _egcd(a: int, b: int) -> tuple:
    """(g, x, y) with a x + b y = g = gcd(a, b) >= 0."""
    x0, y0, x1, y1 = 1, 0, 0, 1
    while b:
        q, a, b = a // b, b, a % b
        x0, x1 = x1, x0 - q * x1
        y0, y1 = y1, y0 - q * y1
    return (a, x0, y0) if a >= 0 else (-a, -x0, -y0)


def _is_double(f: Fraction) -> bool:
    return Fraction(float(f)) == f


def _dyadic_on_line(l: list, target: tuple):
    """A point (a / 2^k, b / 2^k) of the integer line l (l1 x + l2 y + l3 = 0) next to ``target``, both
    coordinates doubles; None when gcd(l1, l2) is not a power of 2 or no such point is representable."""
    l1, l2, l3 = l
    g = gcd(l1, l2)
    if g == 0 or g & (g - 1):
        return None
    e = g.bit_length() - 1
    big = max(abs(target[0]), abs(target[1]), Fraction(1))
    k = 51 - (int(big) + 1).bit_length()
    if k < e:
        return None
    a1, b1 = l1 // g, l2 // g
    _, x, y = _egcd(a1, b1)
    rhs = -l3 * 2 ** (k - e)
    a0, b0 = rhs * x, rhs * y
    A, B = round(target[0] * 2 ** k), round(target[1] * 2 ** k)
    s = round(Fraction((A - a0) * b1 - (B - b0) * a1, a1 * a1 + b1 * b1))
    a, b = a0 + s * b1, b0 - s * a1
    u = (Fraction(a, 2 ** k), Fraction(b, 2 ** k))
    return u if all(_is_double(c) for c in u) else None


def _affine_image(A: Camera, q: Vector) -> tuple:
    p = A.matrix @ q
    return _frac(p[0] / p[2]), _frac(p[1] / p[2])


def _ray_intersection(Ai: Camera, Aj: Camera, ui: Vector, uj: Vector):
    """The point q = alpha c_i + beta (G_i^{-1} u_i, 0) of the ray of u_i whose image in camera j is ~ u_j (the
    two rays meet: u_j^T F u_i = 0), scaled to w = 1; None when it is undetermined (u_j the epipole) or at
    infinity."""
    c, a = Ai.center, Vector(list(Ai.G.solve(ui)) + [0])
    e, w = Aj.matrix @ c, Aj.matrix @ a
    ce, cw = uj.cross(e), uj.cross(w)  # alpha ce + beta cw = 0
    k = next((r for r in range(3) if cw[r] != 0 or ce[r] != 0), None)
    if k is None:
        return None
    q = c * cw[k] - a * ce[k]
    return None if q[3] == 0 else q / q[3]


def exact_double_pair(src, arr: Arrangement, rows: list, q: Vector):
    """A point near q, inside the region, whose images in both cameras are doubles (module docstring); None if
    the grid refinements all fail.  The image rounded to the coarse grid is the one in the camera q is nearest to
    (smallest distance to its principal plane): rounding it turns that camera's ray about its centre, which moves
    q least."""
    from ..tensors import fundamental_matrix

    dist = [A.principal_ray.dot(q) / (q[3] * _scale(A)) for A in arr]
    i = 0 if dist[0] <= dist[1] else 1
    Ai, Aj = arr[i], arr[1 - i]
    F = fundamental_matrix(Ai, Aj)  # u_j^T F u_i = 0
    xi, xj = _affine_image(Ai, q), _affine_image(Aj, q)
    for bits in GRID_BITS:
        N = 2 ** bits
        base = [round(c * N) for c in xi]
        for step in ((0, 0), (1, 0), (0, 1), (1, 1), (-1, 0), (0, -1)):
            ui = Vector([fmpq(base[0] + step[0], N), fmpq(base[1] + step[1], N), 1])
            l = F @ ui
            den = 1
            for c in l:
                den = den * int(c.q) // gcd(den, int(c.q))
            li = [int(c.p) * (den // int(c.q)) for c in l]
            h = gcd(gcd(li[0], li[1]), li[2])
            if h == 0:
                continue
            uj = _dyadic_on_line([c // h for c in li], xj)
            if uj is None:
                continue
            X = _ray_intersection(Ai, Aj, ui, Vector([fmpq(uj[0].numerator, uj[0].denominator),
                                                      fmpq(uj[1].numerator, uj[1].denominator), 1]))
            if X is not None and _inside(rows, X):
                return X
    return None
