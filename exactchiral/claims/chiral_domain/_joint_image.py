"""Instances for seed 000 §4 and its §7 proofs (private: registers no claim): the paper's and our named
arrangements, random arrangements of every kind the hypotheses admit, and points of (P^2)^m of every kind.

Arrangements: generic, collinear (m = 2 included), centre on a principal plane, parallel principal planes, each
also with its cameras mirrored to face a random point (D_A != {}); E^0 built on purpose (c_2 on L_1); centres on a
common principal plane (the stereo pair, the planar camera array); the family of the Lemma 1 erratum (a baseline
point at infinity on every other principal plane); the named arrangements below.  Points: images of points of
every kind (finite, at infinity, on principal planes, on baselines, the baselines' points at infinity, near a
centre, in front), points of every E_j (p_j random, at infinity, on the sign-rule boundary, epipoles), the point
of epipoles e, points satisfying the epipolar constraints only, random points.
"""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...chirality import domain as dom
from ...chirality import joint_image as ji
from ...geometry import Arrangement, Camera, camera_from_ray
from ...numbers import Matrix, Vector, projectively_equal

# --- the paper's and our named arrangements ------------------------------------------------------------------

def example_2() -> Arrangement:
    """Example 2: A_1 = [I | 0], A_2 = [I | t], t = (1, 1, 1) (printed)."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]])])


def lemma_1_counterexample() -> Arrangement:
    """Ours: c_1 = 0 facing +z, c_2 = (0, 0, 1) facing -z, c_3 = (5, 0, 1/2) facing +x.  The baseline l_12 meets
    L_inf at q = (0, 0, 1, 0), which lies on L_3, with n_1^T q = 1 > 0 > -1 = n_2^T q."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((0, 0, -1, 1), (0, 0, 1)),
                        camera_from_ray((1, 0, 0, -5), (5, 0, fmpq(1, 2)))])


def lemma_1_counterexample_e0() -> Arrangement:
    """As :func:`lemma_1_counterexample` with c_3 = (5, 0, 0) on L_1 (so E^0 = E_3 != {}): a counterexample to (9)."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((0, 0, -1, 1), (0, 0, 1)),
                        camera_from_ray((1, 0, 0, -5), (5, 0, 0))])


def collinear_e_outside() -> Arrangement:
    """Ours (m = 2): c_1 = 0 facing +z, c_2 = (0, 0, -1) with n_2 = (1, 0, -1, -1): D_A != {}, E^0 = E^+ = {},
    and the baseline misses D_A, so e is in the closure of J_A and in C_A but not in the closure of X_A."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((1, 0, -1, -1), (0, 0, -1))])


def train_track_plus() -> Arrangement:
    """Fig. 4's train-track cameras (printed) and a third camera at (5, 0, 0) facing -x (ours): D_A = {}, centres
    not collinear, and c_1 has nonnegative depth in every camera (0, 0, 5)."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]]),
                        camera_from_ray((-1, 0, 0, 5), (5, 0, 0))])


def stereo_pair() -> Arrangement:
    """The stereo pair of §4's last paragraph: [I | 0] and [I | (-1, 0, 0)], centres on the common principal
    plane z = 0, same orientation."""
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]])])


def planar_array() -> Arrangement:
    """A planar camera array (§4): [I | -c_k], c_k = (0,0,0), (1,0,0), (0,1,0), (1,1,0) on the common principal
    plane z = 0."""
    return Arrangement([Camera([[1, 0, 0, -x], [0, 1, 0, -y], [0, 0, 1, 0]]) for x, y in ((0, 0), (1, 0), (0, 1),
                                                                                       (1, 1))])


def e0_mixed() -> Arrangement:
    """Ours (m = 2): c_2 = (1, 0, 0) on L_1 = {z = 0}, n_1 = (0,0,1,0), n_2 = (1,0,1,-1): c_2 in D_A with depth 0
    in A_1, and the restricted forms (0,0,1), (1,0,1) are not proportional: E^0 is partly outside the closure."""
    return Arrangement([camera_from_ray((0, 0, 1, 0), (0, 0, 0)), camera_from_ray((1, 0, 1, -1), (1, 0, 0))])


# --- random cameras with prescribed centre and principal ray ------------------------------------------------

def _camera(src, n, c, height=4) -> Camera:
    """K [G_0 | t_0] with [G_0 | t_0] = camera_from_ray(n, c) and K = [[*,*,*],[*,*,*],[0,0,k]] with
    det(K) k > 0 (so n_A is a positive multiple of n), then scaled by +-1 (det G of either sign)."""
    A0 = camera_from_ray(n, c)
    for _ in range(100):
        K = Matrix([[src.integer(-height, height) for _ in range(3)] for _ in range(2)] + [[0, 0, src.integer(1, 3)]])
        d = K.det()
        if d != 0:
            if d < 0:
                K = Matrix([list(-K.row(0)), list(K.row(1)), list(K.row(2))])
            A = Camera(K @ A0.matrix)
            return A if src.boolean() else A.scaled(-1)
    raise gen.GenerationFailed("no invertible K")


def _plane_through(src, c3, x, extra=None, height=5):
    """A principal ray n = (w, -w.c) through the finite centre c (3-vector) with n^T x > 0 (x finite, homog.),
    w in the plane orthogonal to ``extra`` (a 3-vector) if given."""
    if (_hom(c3) - x * (1 / x[3])).is_zero():
        raise gen.GenerationFailed("x is the centre: no plane through c has x strictly in front")
    for _ in range(200):
        w = gen.integer_vector(src, 3, height)
        if extra is not None:
            w = w.cross(extra)
            if w.is_zero():
                continue
        n = Vector(list(w) + [-w.dot(c3)])
        v = n.dot(x)
        if v != 0:
            return n if v > 0 else -n
    raise gen.GenerationFailed("no plane")


def _finite(src, height=5):
    return gen.integer_vector(src, 3, height, nonzero=False)


def _hom(c3):
    return Vector(list(c3) + [1])


def arrangement_e0(src, m=None) -> Arrangement:
    """D_A != {} (x in front of every camera) and c_2 on L_1 with positive depth in A_3..A_m: j = 2 in E^0."""
    m = m or src.integer(2, 4)
    for _ in range(50):
        try:
            return _arrangement_e0_once(src, m)
        except gen.GenerationFailed:
            continue
    raise gen.GenerationFailed("no E^0 arrangement")


def _arrangement_e0_once(src, m):
    """One attempt of :func:`arrangement_e0` (raises GenerationFailed when the draw does not fit)."""
    failed = gen.GenerationFailed("no E^0 arrangement (attempt)")
    x = _hom(_finite(src))
    c1 = _finite(src)
    n1 = _plane_through(src, c1, x)
    c2 = gen._finite_point_on_plane(src, n1, 5)
    if c2 is None or projectively_equal(c2, _hom(c1)):
        raise failed
    c2t = c2[0:3]
    rays, cents = [n1, _plane_through(src, c2t, x)], [c1, c2t]
    for _k in range(m - 2):
        ck = _finite(src)
        nk = _plane_through(src, ck, x)
        if nk.dot(c2) <= 0 or any(ck == c for c in cents):
            raise failed
        rays.append(nk)
        cents.append(ck)
    try:
        return Arrangement([_camera(src, n, c) for n, c in zip(rays, cents)])
    except Exception as exc:
        raise failed from exc


def arrangement_planar(src, m=None) -> Arrangement:
    """m >= 2 cameras, centres on one plane pi (random), all with principal ray n_pi (same orientation): the
    stereo pair (m = 2) and the planar camera array (m >= 3, centres noncollinear when drawn so)."""
    m = m or src.integer(2, 4)
    w = gen.integer_vector(src, 3, 3)
    o = _finite(src, 3)
    n = Vector(list(w) + [-w.dot(o)])
    cents = []
    while len(cents) < m:
        c = gen._finite_point_on_plane(src, n, 5)
        if c is not None and all(not projectively_equal(c, d) for d in cents):
            cents.append(c)
    return Arrangement([_camera(src, n, c[0:3]) for c in cents])


def arrangement_lemma_1_family(src, m=3, e0=False) -> Arrangement:
    """D_A != {}, centres noncollinear, q = (b_12, 0) with (n_1^T q)(n_2^T q) < 0 and q on L_k for k >= 3 (the
    family of the Lemma 1 erratum, E10).  With ``e0`` the centre c_3 is drawn on L_1 (so that, when c_3 is in D_A,
    E^0 != {}: the family of (9) in E13)."""
    for _ in range(100):
        try:
            arr = _lemma_1_family_once(src, m, e0)
        except gen.GenerationFailed:
            continue
        if arr is not None:
            return arr
    raise gen.GenerationFailed("no Lemma 1 family arrangement")


def _lemma_1_family_once(src, m, e0=False):
    x = _hom(_finite(src))
    c1, c2 = _finite(src), _finite(src)
    b = c2 - c1
    if b.is_zero():
        return None
    qb = Vector(list(b) + [0])
    n1, n2 = _plane_through(src, c1, x), _plane_through(src, c2, x)
    if n1.dot(qb) * n2.dot(qb) >= 0:
        return None
    rays, cents = [n1, n2], [c1, c2]
    for k in range(m - 2):
        on_L1 = gen._finite_point_on_plane(src, n1, 5) if e0 and k == 0 else None
        ck = on_L1[0:3] if on_L1 is not None else _finite(src)
        if (ck - c1).cross(b).is_zero():
            return None
        rays.append(_plane_through(src, ck, x, extra=b))
        cents.append(ck)
    return Arrangement([_camera(src, n, c) for n, c in zip(rays, cents)])


ARR_KINDS = ("generic", "collinear", "center-on-principal-plane", "parallel-principal-planes", "facing-generic",
             "facing-collinear", "facing-center-on-plane", "e0", "planar", "lemma-1-family", "named")
NAMED = (example_2, lemma_1_counterexample, lemma_1_counterexample_e0, collinear_e_outside, train_track_plus,
         stereo_pair, planar_array, e0_mixed)


def any_arrangement(src, kinds=ARR_KINDS, m=None) -> Arrangement:
    kind = src.choice(kinds)
    mm = m or src.integer(2, 4)
    if kind == "named":
        return src.choice(NAMED)()
    if kind == "e0":
        return arrangement_e0(src, mm)
    if kind == "planar":
        return arrangement_planar(src, mm)
    if kind == "lemma-1-family":
        return arrangement_lemma_1_family(src, 3)
    if kind == "lemma-1-family-e0":
        return arrangement_lemma_1_family(src, 3, e0=True)
    facing = kind.startswith("facing-")
    base = {"facing-generic": "generic", "facing-collinear": "collinear",
            "facing-center-on-plane": "center-on-principal-plane"}.get(kind, kind)
    arr = gen.arrangement(src, m=mm, kind=base, height=5)
    return gen.facing(src, arr, height=5)[0] if facing else arr


# --- points of (P^2)^m --------------------------------------------------------------------------------------

def _rescale(src, p):
    return [u * src.choice((-3, -2, -1, 1, 2, 5)) for u in p]


def _q_kinds(src, arr):
    kind = src.choice(("finite", "infinity", "on-principal-plane", "on-two-principal-planes",
                       "infinity-on-principal-plane", "baseline", "baseline-infinity", "front", "centre-nbhd"))
    m = arr.m
    if kind == "baseline":
        i, j = src.integer(0, m - 1), src.integer(0, m - 1)
        if i == j:
            j = (i + 1) % m
        return arr.centers[i] * src.integer(-4, 4) + arr.centers[j] * src.integer(-4, 4)
    if kind == "baseline-infinity":
        pts = list(ji.baseline_points_at_infinity(arr).values())
        return src.choice(pts)
    if kind == "front":
        e = dom.nonempty(arr)
        if e.nonempty:
            return e.witness + gen.integer_vector(src, 4, 3) * fmpq(1, src.integer(1, 4))
        return gen.point(src, "finite", arr, height=6)
    if kind == "centre-nbhd":
        return arr.centers[src.integer(0, m - 1)] + gen.integer_vector(src, 4, 3) * fmpq(1, 64)
    return gen.point(src, kind, arr, height=6)


def image_of_point(src, arr):
    for _ in range(50):
        q = _q_kinds(src, arr)
        if q.is_zero() or any(projectively_equal(q, c) for c in arr.centers):
            continue
        return _rescale(src, ji.phi(arr, q)), q
    raise gen.GenerationFailed("no non-centre point")


def e_point(src, arr, j=None):
    j = src.integer(0, arr.m - 1) if j is None else j
    kind = src.choice(("random", "infinity", "boundary", "epipole", "random"))
    G = arr[j].G
    if kind == "random":
        pj = gen.integer_vector(src, 3, 6)
    elif kind == "infinity":
        pj = Vector(list(gen.integer_vector(src, 2, 6)) + [0])
    elif kind == "epipole" and arr.m >= 2:
        k = src.choice([k for k in range(arr.m) if k != j])
        pj = arr.epipole(j, k)
    else:  # on the boundary of the sign rule: n_i^T (a, 0) = 0 for an active i (or a random plane)
        c = arr.centers[j]
        act = [n for n in arr.rays if n.dot(c) == 0] or arr.rays
        n = src.choice(act)
        a = gen.integer_vector(src, 3, 6).cross(Vector(list(n[0:3])))
        if a.is_zero():
            a = gen.integer_vector(src, 3, 6)
        pj = G @ a
    return _rescale(src, ji.E_point(arr, j, pj)), j


def e_instance(src, arr, j=None) -> dict:
    """{"arrangement", "p", "j"}: a point p of E_j of any kind (j drawn when None)."""
    p, j = e_point(src, arr, j)
    return {"arrangement": arr, "p": p, "j": j}


def e_instance_in(src, kinds, which: str, fallback, fallback_j: int) -> dict:
    """A point of E_j with j in the index set ``which`` of :func:`~exactchiral.chirality.joint_image.e_sets`
    ("plusplus", "zero", ...) of an arrangement of the given kinds (at most 40 draws), else a point of
    E_{fallback_j} of the arrangement ``fallback()``."""
    for _ in range(40):
        arr = any_arrangement(src, kinds)
        js = getattr(ji.e_sets(arr), which)
        if js:
            return e_instance(src, arr, src.choice(js))
    return e_instance(src, fallback(), fallback_j)


def any_point(src, arr):
    """(p, label): an image of a point of P^3, a point of some E_j, e, a point on the epipolar lines only (m = 3),
    or a random point."""
    kind = src.choice(("image", "image", "image", "E", "E", "e", "epipolar-only", "random"))
    if kind == "image":
        return image_of_point(src, arr)[0], kind
    if kind == "E":
        return e_point(src, arr)[0], kind
    if kind == "e":
        e = ji.point_of_epipoles(arr)
        if e is not None:
            return _rescale(src, e), kind
        return e_point(src, arr)[0], "E"
    if kind == "epipolar-only" and arr.m >= 3 and not arr.centers_collinear():
        pi = Matrix.from_rows(arr.centers[:3]).nullspace()
        if len(pi) == 1:
            plane = pi[0]
            pts = []
            for A in arr:
                for _ in range(20):
                    q = gen._random_in_kernel(src, [plane], 5)
                    if not any(projectively_equal(q, c) for c in arr.centers):
                        pts.append(A.matrix @ q)
                        break
            if len(pts) == arr.m and all(not u.is_zero() for u in pts):
                return pts, kind
    return [gen.integer_vector(src, 3, 6) for _ in range(arr.m)], "random"


def gen_point_instance(src, kinds=ARR_KINDS):
    arr = any_arrangement(src, kinds)
    p, label = any_point(src, arr)
    return {"arrangement": arr, "p": p, "label": label}


def gen_arr(src) -> dict:
    """An arrangement of any kind (no point)."""
    return {"arrangement": any_arrangement(src)}


def arrangement_empty_nonneg_centre(src, m=None) -> Arrangement:
    """D_A = {} with c_1 of nonnegative depth in every camera (the region where Lemma 2 as printed fails): A_1
    through c_1 with ray n_1, a camera on the same principal plane facing the other way (ray -n_1, so
    n_1 + n_2 = 0 is a Gordan relation), and m - 2 cameras through random centres that see c_1 in front."""
    m = m or src.integer(2, 4)
    for _ in range(50):
        c1, x = _finite(src), _hom(_finite(src))
        try:
            n1 = _plane_through(src, c1, x)
        except gen.GenerationFailed:
            continue
        c2 = gen._finite_point_on_plane(src, n1, 5)
        if c2 is None or projectively_equal(c2, _hom(c1)):
            continue
        rays, cents = [n1, -n1], [c1, c2[0:3]]
        while len(rays) < m:
            ck = _finite(src)
            if any(ck == c for c in cents):
                break
            try:
                rays.append(_plane_through(src, ck, _hom(c1)))
            except gen.GenerationFailed:
                break
            cents.append(ck)
        if len(rays) == m:
            try:
                return Arrangement([_camera(src, n, c) for n, c in zip(rays, cents)])
            except Exception:
                continue
    return train_track_plus()
