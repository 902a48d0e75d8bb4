"""exactchiral.strategies and exactchiral.generate: every draw really has its stated property, and the
generators are deterministic by seed.  Each property is checked with independent exact computations."""

import random

import pytest
from flint import fmpq
from hypothesis import Phase, given, settings, strategies as st

from exactchiral import generate as gen
from exactchiral import strategies as xst
from exactchiral.claims.runner import instance_source
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Matrix, Vector, identity, projectively_equal


class Found(Exception):
    pass


def occurs(strategy, predicate, max_examples=500):
    """Some draw of ``strategy`` satisfies ``predicate`` (searched without shrinking, so it is quick)."""
    @settings(max_examples=max_examples, phases=[Phase.generate], database=None)
    @given(strategy)
    def search(x):
        if predicate(x):
            raise Found
    with pytest.raises(Found):
        search()
    return True


def proportional(u: Vector, v: Vector) -> bool:
    return Matrix.from_rows([u, v]).rank() == 1


# ---------------------------------------------------------------------------------------------------------------
# scalars, cameras, rotations
# ---------------------------------------------------------------------------------------------------------------

@given(xst.rationals(height=7))
def test_rationals_have_bounded_height(x):
    assert isinstance(x, fmpq)
    # p/q with |p| <= 7 and 1 <= q <= 7 before reduction, so the reduced form is bounded too
    assert abs(int(x.p)) <= 7 and 1 <= int(x.q) <= 7


@pytest.mark.parametrize("det_sign", [1, -1])
def test_cameras_with_fixed_det_sign(det_sign):
    @given(xst.cameras(det_sign=det_sign))
    def check(A):
        assert isinstance(A, Camera) and A.matrix.rank() == 3
        assert A.det_G != 0 and (A.det_G > 0) == (det_sign > 0)
        assert A.G.det() == A.det_G
    check()


def test_cameras_draw_both_det_signs_by_default():
    assert occurs(xst.cameras(), lambda A: A.det_G > 0)
    assert occurs(xst.cameras(), lambda A: A.det_G < 0)


@given(xst.cameras(height=3, rational_entries=True))
def test_rational_cameras_are_finite_with_bounded_entries(A):
    assert A.is_finite and A.matrix.rank() == 3
    assert all(abs(int(x.p)) <= 3 and int(x.q) <= 3 for x in A.matrix.entries())


def test_rational_cameras_have_non_integer_entries_sometimes():
    assert occurs(xst.cameras(rational_entries=True), lambda A: any(x.q != 1 for x in A.matrix.entries()))


@given(xst.cameras(height=4))
def test_integer_cameras_have_bounded_integer_entries(A):
    assert all(x.q == 1 and abs(int(x.p)) <= 4 for x in A.matrix.entries())


@pytest.mark.parametrize("center", [[1, 2, 3], [0, 0, 0], ["1/2", -1, 4, 2]])
def test_cameras_with_center(center):
    c = Vector(center)
    expected = Vector(list(c) + [1]) if len(c) == 3 else c / c[3]

    @given(xst.cameras_with_center(center, det_sign=-1))
    def check(A):
        assert A.center == expected and (A.matrix @ expected).is_zero()
        assert A.det_G < 0
    check()


def test_camera_with_center_at_infinity_is_refused():
    with pytest.raises(ValueError, match="finite"):
        gen.camera_with_center(gen.RandomSource(0), [1, 0, 0, 0])


@given(xst.rotations())
def test_rotations_are_exactly_orthogonal_with_det_one(R):
    assert R.shape == (3, 3)
    assert R @ R.T == identity(3) == R.T @ R
    assert R.det() == 1


def test_rotations_are_not_all_trivial():
    assert occurs(xst.rotations(), lambda R: R != identity(3) and any(x.q != 1 for x in R.entries()))


@given(xst.euclidean_cameras())
def test_euclidean_cameras(A):
    R = A.G
    assert R @ R.T == identity(3) and R.det() == 1
    assert A.det_G == 1 and A.is_finite
    assert A.principal_ray == A.principal_plane  # det G = 1
    assert sum(x * x for x in R.row(2)) == 1       # unit principal normal: depth is the z coordinate


@given(xst.homographies(), xst.homographies(det_sign=1), xst.homographies(det_sign=-1))
def test_homographies_are_invertible_with_the_given_det_sign(H, P, N):
    for M in (H, P, N):
        assert M.shape == (4, 4) and M.det() != 0 and M @ M.inverse() == identity(4)
    assert P.det() > 0 and N.det() < 0


def test_homography_with_last_row():
    src = gen.RandomSource(5)
    for _ in range(20):
        h = gen.integer_vector(src, 4, 5)
        H = gen.homography(src, last_row=h, det_sign=-1)
        assert H.row(3) == h and H.det() < 0
    with pytest.raises(gen.GenerationFailed):
        gen.homography(src, last_row=Vector([0, 0, 0, 0]))


def test_invertible_matrix_and_vectors():
    src = gen.RandomSource(9)
    for n in (1, 2, 5):
        for s in (1, -1):
            M = gen.invertible_matrix(src, n, det_sign=s, rational_entries=True)
            assert M.shape == (n, n) and M.det() != 0 and (M.det() > 0) == (s > 0)
    assert all(not gen.integer_vector(src, 3, height=1).is_zero() for _ in range(50))
    assert all(not gen.rational_vector(src, 2, height=1).is_zero() for _ in range(50))
    assert any(gen.integer_vector(src, 2, height=1, nonzero=False).is_zero() for _ in range(200))


# ---------------------------------------------------------------------------------------------------------------
# arrangements
# ---------------------------------------------------------------------------------------------------------------

def distinct_finite(arr):
    assert isinstance(arr, Arrangement)
    assert all(A.is_finite for A in arr)
    cs = arr.centers
    for i in range(len(cs)):
        for j in range(i):
            assert Matrix.from_rows([cs[i], cs[j]]).rank() == 2  # distinct points of P^3


@given(xst.arrangements(m=3, kind="generic"))
def test_generic_arrangements(arr):
    assert arr.m == 3
    distinct_finite(arr)


@given(xst.arrangements(kind="collinear", min_m=2, max_m=5))
def test_collinear_arrangements_really_are_collinear(arr):
    assert 2 <= arr.m <= 5
    distinct_finite(arr)
    assert Matrix.from_rows(arr.centers).rank() == 2  # all centres on one line (and not all equal)


@given(xst.arrangements(kind="center-on-principal-plane", min_m=2, max_m=4))
def test_center_on_principal_plane(arr):
    distinct_finite(arr)
    assert arr[0].principal_plane.dot(arr[1].center) == 0
    assert arr[0].depth_sign(arr[1].center) == 0


@given(xst.arrangements(kind="parallel-principal-planes", min_m=2, max_m=5))
def test_parallel_principal_planes_really_are_parallel(arr):
    distinct_finite(arr)
    normals = [A.principal_plane[0:3] for A in arr]  # the normals G_{3,.} of the planes in R^3
    assert Matrix.from_rows(normals).rank() == 1
    assert all(proportional(normals[0], nrm) for nrm in normals)


@given(xst.arrangements(min_m=1, max_m=6))
def test_arrangements_of_any_kind_have_distinct_finite_centres(arr):
    assert 1 <= arr.m <= 6
    distinct_finite(arr)


@given(xst.arrangements(m=4, mixed_det_signs=False))
def test_unmixed_det_signs_are_positive(arr):
    assert all(A.det_G > 0 for A in arr)


def test_mixed_det_signs_occur():
    assert occurs(xst.arrangements(m=3, kind="generic"), lambda a: len({A.det_G > 0 for A in a}) == 2)


def test_every_kind_is_drawn_by_default():
    for kind_test in (
        lambda a: a.m >= 3 and Matrix.from_rows(a.centers).rank() == 2,                     # collinear
        lambda a: a.m >= 2 and a[0].principal_plane.dot(a[1].center) == 0,                 # centre on plane
        lambda a: a.m >= 2 and Matrix.from_rows([A.principal_plane[0:3] for A in a]).rank() == 1,  # parallel
    ):
        assert occurs(xst.arrangements(min_m=2, max_m=4), kind_test)


def test_bad_arrangement_requests():
    src = gen.RandomSource(0)
    with pytest.raises(ValueError, match="unknown arrangement kind"):
        gen.arrangement(src, kind="fancy")
    with pytest.raises(ValueError, match="at least one"):
        gen.arrangement(src, m=0)
    with pytest.raises(ValueError, match="m >= 2"):
        gen.arrangement(src, m=1, kind="center-on-principal-plane")
    with pytest.raises(ValueError, match="unknown point kind"):
        gen.point(src, kind="nowhere")
    with pytest.raises(ValueError, match="needs an arrangement"):
        gen.point(src, kind="center")


# ---------------------------------------------------------------------------------------------------------------
# points
# ---------------------------------------------------------------------------------------------------------------

@given(xst.points(kind="finite"))
def test_finite_points(q):
    assert len(q) == 4 and q[3] != 0


@given(xst.points(kind="infinity"))
def test_points_at_infinity(q):
    assert len(q) == 4 and q[3] == 0 and not q.is_zero()


@given(xst.points())
def test_points_without_arrangement_are_finite_or_at_infinity(q):
    assert len(q) == 4 and not q.is_zero()


def test_points_are_scaled_by_both_signs():
    assert occurs(xst.points(kind="finite"), lambda q: q[3] < 0)
    assert occurs(xst.points(kind="finite"), lambda q: q[3] > 1)


@given(xst.arrangements(min_m=1, max_m=4), st.data())
def test_points_relative_to_an_arrangement(arr, data):
    planes = [A.principal_plane for A in arr]

    q = data.draw(xst.points(kind="on-principal-plane", arrangement=arr))
    assert q[3] != 0 and any(p.dot(q) == 0 for p in planes)

    q = data.draw(xst.points(kind="center", arrangement=arr))
    assert any(projectively_equal(q, c) for c in arr.centers)
    assert any((A.matrix @ q).is_zero() for A in arr)

    q = data.draw(xst.points(kind="on-two-principal-planes", arrangement=arr))
    on = [i for i, p in enumerate(planes) if p.dot(q) == 0]
    assert not q.is_zero() and len(on) >= min(2, arr.m)

    q = data.draw(xst.points(kind="infinity-on-principal-plane", arrangement=arr))
    assert not q.is_zero() and q[3] == 0 and any(p.dot(q) == 0 for p in planes)

    q = data.draw(xst.points(kind="near-boundary", arrangement=arr))
    # q0 + 2^-k d with q0 (entries bounded by 3 * height * ...) on a principal plane or on L_inf and k >= 30:
    # some boundary form is tiny compared with the size of q
    size = max(abs(x) for x in q)
    forms = [abs(q[3])] + [abs(p.dot(q)) / max(sum(abs(x) for x in p), 1) for p in planes]
    assert not q.is_zero() and min(forms) <= 10 * fmpq(1, 2 ** 30) * max(size, 1)

    q = data.draw(xst.points(arrangement=arr))  # any kind
    assert len(q) == 4 and not q.is_zero()


# ---------------------------------------------------------------------------------------------------------------
# determinism of the generators under RandomSource
# ---------------------------------------------------------------------------------------------------------------

GENERATORS = {
    "rational": lambda s: gen.rational(s),
    "integer_vector": lambda s: gen.integer_vector(s, 4),
    "rational_vector": lambda s: gen.rational_vector(s, 3),
    "invertible_matrix": lambda s: gen.invertible_matrix(s, 4, rational_entries=True),
    "camera": lambda s: gen.camera(s, det_sign=-1),
    "camera_with_center": lambda s: gen.camera_with_center(s, [1, 2, 3]),
    "rotation": lambda s: gen.rotation(s),
    "euclidean_camera": lambda s: gen.euclidean_camera(s),
    "homography": lambda s: gen.homography(s),
    **{f"arrangement-{k}": (lambda k: lambda s: gen.arrangement(s, m=3, kind=k).to_strings())(k)
       for k in gen.ARRANGEMENT_KINDS},
    **{f"point-{k}": (lambda k: lambda s: gen.point(s, kind=k, arrangement=gen.arrangement(s, m=2)))(k)
       for k in gen.POINT_KINDS},
}


def as_data(x):
    return x.to_strings() if hasattr(x, "to_strings") else str(x)


@pytest.mark.parametrize("name", sorted(GENERATORS))
def test_generators_are_deterministic_by_seed(name):
    g = GENERATORS[name]
    for seed in (0, 1, "abc"):
        a = [as_data(g(gen.RandomSource(seed))) for _ in range(3)]
        b = [as_data(g(gen.RandomSource(seed))) for _ in range(3)]
        assert a == b
        rng = random.Random(seed)
        assert as_data(g(gen.RandomSource(rng=rng))) == a[0]  # seed or rng: the same stream
    outs = {str(as_data(g(gen.RandomSource(seed)))) for seed in range(10)}
    assert len(outs) > 1  # and the seed matters


def test_runner_instance_sources_are_deterministic():
    a = gen.camera(instance_source(7, "some/claim", 3))
    assert gen.camera(instance_source(7, "some/claim", 3)) == a
    assert gen.camera(instance_source("7", "some/claim", 3)) == a  # the seed enters as text
    others = {gen.camera(instance_source(7, "some/claim", i)).to_strings().__repr__() for i in range(5)}
    others |= {gen.camera(instance_source(8, "some/claim", 3)).to_strings().__repr__(),
               gen.camera(instance_source(7, "other/claim", 3)).to_strings().__repr__()}
    assert len(others) == 7


def test_random_source_methods():
    src = gen.RandomSource(42)
    xs = [src.integer(-2, 2) for _ in range(500)]
    assert set(xs) == {-2, -1, 0, 1, 2}
    assert {src.choice("abc") for _ in range(200)} == {"a", "b", "c"}
    assert {src.boolean() for _ in range(100)} == {True, False}


def test_generation_failure_is_reported():
    class ZeroSource:  # always draws the degenerate zero: every camera is singular
        def integer(self, lo, hi):
            return 0 if lo <= 0 <= hi else lo

        def choice(self, seq):
            return seq[0]

        def boolean(self):
            return False
    with pytest.raises(gen.GenerationFailed, match="finite camera"):
        gen.camera(ZeroSource())
