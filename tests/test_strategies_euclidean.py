"""The Euclidean scene strategies (issue 29): every draw has its stated property, checked by independent exact
computations, with hypothesis' default health checks ON (``HEALTHY`` re-enables the ones the suite's profile
suppresses): no st.data(), no rejection loops that trip filter_too_much, small examples."""

from flint import fmpq

import pytest
from hypothesis import Phase, given, settings

from exactchiral import strategies as xst
from exactchiral.chirality.domain import nonempty
from exactchiral.chirality.euclidean import is_euclidean_camera, is_rotation
from exactchiral.chirality.scene_sampling import EUCLIDEAN_KINDS, half_turn
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector, identity, projectively_equal

HEALTHY = settings(suppress_health_check=(), deadline=None, max_examples=40)
I0 = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])


class Found(Exception):
    pass


def occurs(strategy, predicate, max_examples=300):
    @settings(max_examples=max_examples, phases=[Phase.generate], database=None, suppress_health_check=(),
              deadline=None)
    @given(strategy)
    def search(x):
        if predicate(x):
            raise Found
    with pytest.raises(Found):
        search()
    return True


def depth(A: Camera, q: Vector):
    """depth(q; [R | t]) = (R X + t)_3 for q = (X, w), w > 0 (seed 000 eq. (2) with |R_3| = 1, det R = 1)."""
    return (A.matrix @ (q / q[3]))[2]


def image(A: Camera, q: Vector) -> tuple:
    p = A.matrix @ q
    return p[0] / p[2], p[1] / p[2]


def strictly_in_front(arr, q) -> bool:
    return q[3] != 0 and all(A.depth_sign(q) == 1 for A in arr)


# ---------------------------------------------------------------------------------------------------------------
# arrangements
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", EUCLIDEAN_KINDS)
def test_euclidean_arrangements_of_every_kind(kind):
    m = 3 if kind == "collinear" else 2

    @HEALTHY
    @given(xst.euclidean_arrangements(m=m, kind=kind))
    def check(arr):
        assert arr.m == m and all(is_euclidean_camera(A) for A in arr)
        assert arr[0].matrix == I0  # normalised
        c = [A.center for A in arr]
        axis1 = arr[0].G.row(2)
        if kind != "random":
            assert nonempty(arr).nonempty  # a common point in front of every camera
        if kind == "forward":
            assert Matrix.from_rows([(ci - c[0])[0:3] for ci in c[1:]] + [axis1]).rank() == 1  # on the axis
            assert all(A.G.row(2) == axis1 for A in arr)  # all look along camera 1's axis
        if kind == "sideways":
            assert arr[0].principal_plane.dot(c[1]) == 0
        if kind == "collinear":
            assert Matrix.from_rows(c).rank() == 2
    check()


def test_unnormalised_and_drawn_kinds():
    assert occurs(xst.euclidean_arrangements(m=2, normalised=False), lambda a: a[0].matrix != I0)
    for k in ("facing", "forward", "sideways"):
        assert occurs(xst.euclidean_arrangements(m=2, kind=None), lambda a, k=k: _kind_of(a) == k)
    # random cameras: the chiral domain can be empty (nothing is in front of all of them)
    assert occurs(xst.euclidean_arrangements(m=5, kind="random"), lambda a: not nonempty(a).nonempty)


def _kind_of(arr) -> str:
    c1, c2 = arr.centers
    if arr[1].G.row(2) == arr[0].G.row(2) and Matrix.from_rows([(c2 - c1)[0:3], arr[0].G.row(2)]).rank() == 1:
        return "forward"
    if arr[0].principal_plane.dot(c2) == 0:
        return "sideways"
    return "facing"


def test_forward_motion_reaches_rotations_about_the_axis():
    assert occurs(xst.euclidean_arrangements(kind="forward"),
                  lambda a: a[1].G != identity(3) and a[1].G.row(2) == Vector([0, 0, 1]))


@HEALTHY
@given(xst.facing_arrangements(euclidean=True, max_m=4))
def test_facing_arrangements_keep_r_t_euclidean(ax):
    arr, x = ax
    assert all(is_euclidean_camera(A) for A in arr)
    assert all(A.depth_sign(x) == 1 for A in arr)


@HEALTHY
@given(xst.facing_arrangements(max_m=4))
def test_facing_arrangements_turn_cameras_round_without_changing_det_signs(ax):
    arr, x = ax
    assert all(A.depth_sign(x) == 1 for A in arr)


def test_facing_keeps_both_det_signs():
    assert occurs(xst.facing_arrangements(min_m=2, max_m=3), lambda ax: len({A.det_G > 0 for A in ax[0]}) == 2)


@HEALTHY
@given(xst.euclidean_cameras())
def test_the_half_turn_flips_the_ray_and_keeps_everything_else(A):
    B = half_turn(A)
    assert B.center == A.center and projectively_equal(B.principal_plane, A.principal_plane)
    assert B.principal_ray == -A.principal_ray and B.det_G == A.det_G
    assert is_rotation(B.G)


@HEALTHY
@given(xst.euclidean_reconstructions(m=2, n=4))
def test_euclidean_reconstructions(rec):
    assert all(is_euclidean_camera(A) for A in rec.cameras) and rec.cameras[0].matrix == I0
    sig = rec.signs()
    assert sig is not None and len(sig) == 2  # signed: each camera sees every point with one sign


# ---------------------------------------------------------------------------------------------------------------
# points in front
# ---------------------------------------------------------------------------------------------------------------

@HEALTHY
@given(xst.scenes(max_n=6, arrangements=xst.euclidean_arrangements(m=None, kind=None, max_m=3)))
def test_scene_points_are_strictly_in_front_within_the_default_ranges(scene):
    arr, pts = scene
    assert 1 <= len(pts) <= 6
    for q in pts:
        assert strictly_in_front(arr, q)
        for A in arr:
            assert fmpq(1, 2) < depth(A, q) < 32
            assert all(abs(c) < 2 ** 10 for c in image(A, q))


@HEALTHY
@given(xst.scenes(n=5, depth=(2, 3), image_bound=1))
def test_depth_range_and_image_bound(scene):
    arr, pts = scene
    for q in pts:
        for A in arr:
            assert 2 < depth(A, q) < 3 and all(abs(c) < 1 for c in image(A, q))


def test_points_spread_over_the_region():
    """Not clustered: within one scene, points reach both ends of the depth range and both sides of the image."""
    s = xst.scenes(n=8, depth=(1, 16), image_bound=1)
    assert occurs(s, lambda sc: min(depth(sc[0][0], q) for q in sc[1]) < 4
                  and max(depth(sc[0][0], q) for q in sc[1]) > 6, 100)
    assert occurs(s, lambda sc: min(image(sc[0][0], q)[0] for q in sc[1]) < fmpq(-3, 10)
                  and max(image(sc[0][0], q)[0] for q in sc[1]) > fmpq(3, 10), 100)


@pytest.mark.parametrize("boundary", ["principal-plane", "infinity"])
def test_near_boundary_points_have_the_asked_distance_and_bounded_images(boundary):
    lo, hi = fmpq(1, 2 ** 40), fmpq(1, 2 ** 20)

    @HEALTHY
    @given(xst.scenes(max_n=4, boundary=boundary, camera=1, image_bound=100,
                      arrangements=xst.euclidean_arrangements(kind="forward")))
    def check(scene):
        arr, pts = scene
        for q in pts:
            assert strictly_in_front(arr, q)
            d = depth(arr[1], q)  # the distance to camera 2's principal plane ([R | t]: the depth)
            assert (lo < d < hi) if boundary == "principal-plane" else (lo < 1 / d < hi)
            for A in arr:
                assert all(abs(c) < 100 for c in image(A, q))  # not 10^9 - 10^15 px
    check()
    # log-uniform: both ends of the range are reached
    s = xst.scenes(n=1, boundary=boundary, camera=1, arrangements=xst.euclidean_arrangements(kind="forward"))
    f = (lambda d: d) if boundary == "principal-plane" else (lambda d: 1 / d)
    assert occurs(s, lambda sc: f(depth(sc[0][1], sc[1][0])) < fmpq(1, 2 ** 36), 200)
    assert occurs(s, lambda sc: f(depth(sc[0][1], sc[1][0])) > fmpq(1, 2 ** 24), 200)


@HEALTHY
@given(xst.scenes(max_n=4, avoid_centres=2, arrangements=xst.euclidean_arrangements(kind="facing")))
def test_avoid_centres(scene):
    arr, pts = scene
    for q in pts:
        assert strictly_in_front(arr, q)
        for c in arr.centers:
            x = (q / q[3] - c)[0:3]
            assert x.dot(x) >= 4


def test_avoid_centres_near_a_principal_plane():
    """Near the principal plane of a camera, avoid_centres keeps the point off that camera's optical axis (so its
    image there is large: a loose image bound is needed)."""
    @HEALTHY
    @given(xst.scenes(max_n=3, boundary="principal-plane", camera=1, avoid_centres=fmpq(1, 2),
                      distance=(2 ** -20, 2 ** -10), image_bound=2 ** 40,
                      arrangements=xst.euclidean_arrangements(kind="forward")))
    def check(scene):
        arr, pts = scene
        for q in pts:
            assert strictly_in_front(arr, q)
            x = (q / q[3] - arr.centers[1])[0:3]
            assert x.dot(x) >= fmpq(1, 4)
    check()


@HEALTHY
@given(xst.scenes(max_n=5, exact_doubles=True, arrangements=xst.euclidean_arrangements(kind=None)))
def test_exact_double_images(scene):
    arr, pts = scene
    for q in pts:
        assert strictly_in_front(arr, q)
        for A in arr:
            for c in image(A, q):
                assert fmpq(*float(c).as_integer_ratio()) == c  # exactly a double: what OpenCV receives is the scene


def test_baseline_points_image_to_the_epipoles():
    def on_baseline(sc):
        arr, pts = sc
        return any(Matrix.from_rows([arr.centers[0], arr.centers[1], q]).rank() == 2 for q in pts)

    s = xst.scenes(n=4, on_baseline=True, arrangements=xst.euclidean_arrangements(kind="forward"))
    assert occurs(s, on_baseline, 20)

    @HEALTHY
    @given(s)
    def check(sc):
        arr, pts = sc
        for q in pts:
            assert strictly_in_front(arr, q)
            if Matrix.from_rows([arr.centers[0], arr.centers[1], q]).rank() == 2:
                assert projectively_equal(arr[0].project(q), arr.epipole(0, 1))
    check()


def test_points_in_front_of_a_fixed_arrangement_and_bad_requests():
    from exactchiral import generate as gen
    from exactchiral.chirality.scene_sampling import euclidean_arrangement

    arr = euclidean_arrangement(gen.RandomSource(0), m=3, kind="facing")

    @HEALTHY
    @given(xst.points_in_front(arr, n=3))
    def check(pts):
        assert len(pts) == 3 and all(strictly_in_front(arr, q) for q in pts)
    check()
    with pytest.raises(TypeError, match="scenes"):
        xst.points_in_front(xst.euclidean_arrangements())
    with pytest.raises(ValueError, match="two cameras"):
        gen_points(arr, exact_doubles=True)
    with pytest.raises(ValueError, match="boundary must be"):
        gen_points(arr, boundary="sky")
    with pytest.raises(ValueError, match="near < far"):
        gen_points(arr, depth=(3, 2))
    with pytest.raises(ValueError, match="unknown Euclidean arrangement kind"):
        euclidean_arrangement(gen.RandomSource(0), kind="orbit")


def gen_points(arr, **kw):
    from exactchiral import generate as gen
    from exactchiral.chirality.scene_sampling import points_in_front

    return points_in_front(gen.RandomSource(1), arr, 2, **kw)


# ---------------------------------------------------------------------------------------------------------------
# the README: every public strategy named, the scene example runs and can fail
# ---------------------------------------------------------------------------------------------------------------

def _readme_scene_block() -> str:
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    hits = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "xst.scenes(" in b]
    assert len(hits) == 1, "expected one README python block with xst.scenes("
    return hits[0]


def test_the_readme_names_every_public_strategy():
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    missing = [n for n in xst.__all__ if n != "HypothesisSource" and f"`{n}" not in readme]
    assert not missing, f"strategies not in the README: {missing}"
    assert "mixed_det_signs=True" in readme


def test_the_readme_scene_example_runs_and_can_fail():
    ns = {}
    exec(compile(_readme_scene_block(), "<README scenes>", "exec"), ns)
    test = settings(max_examples=10, phases=[Phase.generate], database=None)(ns["test_two_view_code"])
    test()
    broken = _readme_scene_block().replace(".inside.all()", ".at_infinity.all()")
    assert broken != _readme_scene_block()
    ns = {}
    exec(compile(broken, "<README scenes, broken>", "exec"), ns)
    with pytest.raises(AssertionError):
        settings(max_examples=10, phases=[Phase.generate], database=None)(ns["test_two_view_code"])()
