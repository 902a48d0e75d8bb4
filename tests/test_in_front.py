"""exactchiral.chirality.in_front: the strict set F_A ("finite, positive depth in every camera") and the closure D_A,
batched, for exact and float64 points — each compared with independent exact decisions (Camera.depth_sign,
Definition 1)."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from exactchiral import generate as gen
from exactchiral import strategies as xst
from exactchiral.chirality.domain import decide_definition_1, nonempty
from exactchiral.chirality.in_front import form_signs, in_domain_closure, strictly_in_front
from exactchiral.errors import NotANumberError, ShapeError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Vector


def strict_by_depth(q, arr) -> bool:
    """The definition, camera by camera: q finite and depth(q; A_i) > 0 for every i (seed 000 eq. (2))."""
    return q[3] != 0 and all(A.depth_sign(q) == 1 for A in arr)


@st.composite
def arrangement_and_points(draw):
    arr = draw(xst.arrangements(min_m=1, max_m=4, height=5))
    kinds = st.sampled_from(list(gen.POINT_KINDS))
    pts = draw(st.lists(kinds.flatmap(lambda k: xst.points(kind=k, arrangement=arr, height=5)), min_size=1,
                        max_size=6))
    return arr, pts


@given(arrangement_and_points())
def test_strict_set_is_the_depth_definition(ap):
    arr, pts = ap
    fb = strictly_in_front(pts, arr)
    assert fb.inside.tolist() == [strict_by_depth(q, arr) for q in pts]
    for k, q in enumerate(pts):
        assert bool(fb.at_infinity[k]) == (q[3] == 0)
        if q[3] != 0:
            assert fb.depth_signs[k].tolist() == [A.depth_sign(q) for A in arr]
            assert fb.behind(k) == [i for i, A in enumerate(arr) if A.depth_sign(q) < 0]
        assert fb.on_principal_plane(k) == [i for i, A in enumerate(arr) if A.principal_plane.dot(q) == 0]


@given(arrangement_and_points())
def test_closure_is_definition_1_and_contains_the_strict_set(ap):
    arr, pts = ap
    closure = in_domain_closure(pts, arr)
    assert closure.tolist() == [decide_definition_1(q, arr).inside for q in pts]
    assert not np.any(strictly_in_front(pts, arr).inside & ~closure)


def test_the_two_sets_differ_where_they_should():
    """A camera centre in front of the other camera, a point on a principal plane and a point at infinity can lie
    in D_A, never in F_A; a point of F_A is in D_A."""
    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    A2 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])  # centre (0, 0, 2), both looking along +z
    arr = Arrangement([A1, A2])
    pts = [[0, 0, 5, 1], [0, 0, 2, 1], [1, 0, 0, 1], [0, 0, 1, 0], [0, 0, -1, 1], [0, 0, -5, -1]]
    assert strictly_in_front(pts, arr).inside.tolist() == [True, False, False, False, False, True]
    assert in_domain_closure(pts, arr).tolist() == [True, True, False, True, False, True]
    assert strictly_in_front([[0, 0, 2, 1]], arr).on_principal_plane(0) == [1]


@settings(max_examples=30)
@given(xst.facing_arrangements(max_m=4), st.lists(st.integers(1, 60), min_size=1, max_size=5),
       st.integers(0, 2 ** 32 - 1))
def test_float64_points_are_read_exactly(ax, ks, seed):
    """Near-boundary float64 points (a point of D_A plus 2^-k times a direction, every entry a double): the float
    route agrees with the exact decision on the rationals the doubles denote, for both sets."""
    arr, x = ax
    rng = np.random.default_rng(seed)
    rows = []
    for k in ks:
        q0 = np.array([float(Fraction(int(c.p), int(c.q))) for c in x])
        rows.append(q0 + rng.integers(-3, 4, 4) * 2.0 ** -k)
        rows.append(np.array([float(c) for c in arr[0].center]) + rng.integers(-3, 4, 4) * 2.0 ** -k)
    Q = np.array(rows)
    exact = [Vector([Fraction(v) for v in row]) for row in Q]
    fb = strictly_in_front(Q, arr)
    assert fb.inside.tolist() == [strict_by_depth(q, arr) if not q.is_zero() else False for q in exact]
    assert in_domain_closure(Q, arr).tolist() == [decide_definition_1(q, arr).inside for q in exact]
    S, _ = form_signs(Q, arr)
    assert S.tolist() == form_signs(exact, arr)[0].tolist()


def test_affine_rows_are_homogeneous_rows_with_w_one():
    arr = gen.facing(gen.RandomSource(3), gen.arrangement(gen.RandomSource(3), m=3, height=5))[0]
    X = np.random.default_rng(0).normal(size=(50, 3)) * 4
    a = strictly_in_front(X, arr)
    b = strictly_in_front(np.hstack([X, np.ones((50, 1))]), arr)
    assert a.inside.tolist() == b.inside.tolist() and a.signs.tolist() == b.signs.tolist()
    assert strictly_in_front([[1, 2, 3]], arr).inside.tolist() == strictly_in_front([[1, 2, 3, 1]], arr).inside.tolist()


def test_negated_representatives_give_the_same_answer():
    src = gen.RandomSource(11)
    arr, x = gen.facing(src, gen.arrangement(src, m=3, height=5))
    pts = [gen.point(src, kind=k, arrangement=arr) for k in gen.POINT_KINDS for _ in range(3)] + [x]
    neg = [-q for q in pts]
    assert strictly_in_front(pts, arr).inside.tolist() == strictly_in_front(neg, arr).inside.tolist()
    assert in_domain_closure(pts, arr).tolist() == in_domain_closure(neg, arr).tolist()
    assert strictly_in_front([x], arr).inside.tolist() == [True]


def test_empty_domain_has_no_members():
    tracks = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                          Camera([[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]])])  # seed 000 Fig. 4
    assert not nonempty(tracks).nonempty
    pts = [[0, 5, 1, 1], [1, 0, 0, 0], [0, 0, 0, 1]]
    assert in_domain_closure(pts, tracks).tolist() == [False] * 3
    assert in_domain_closure(np.array(pts, dtype=float), tracks).tolist() == [False] * 3
    assert strictly_in_front(pts, tracks).inside.tolist() == [False] * 3


def test_bad_points_are_refused_with_one_clear_error():
    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
    with pytest.raises(NotANumberError, match="row 1"):
        strictly_in_front(np.array([[0, 0, 1, 1.0], [np.nan, 0, 1, 1]]), arr)
    with pytest.raises(ShapeError, match=r"\(n, 4\)"):
        strictly_in_front(np.zeros((3, 5)), arr)
    with pytest.raises(ShapeError, match="zero vector"):
        strictly_in_front(np.zeros((1, 4)), arr)
    with pytest.raises(ShapeError, match="float64"):
        in_domain_closure(np.ones((2, 4), dtype=np.float32), arr)
    with pytest.raises(ShapeError, match="points\\[1\\]"):
        strictly_in_front([[1, 2, 3, 1], [1, 2]], arr)
    with pytest.raises(ShapeError, match="zero vector"):
        in_domain_closure([[0, 0, 0, 0]], arr)


@pytest.mark.parametrize("scale", ["1", "10^300", "10^-300"])
def test_huge_and_tiny_cameras_and_points_on_the_boundaries(scale):
    """Cameras scaled by 10^+-300 (their forms overflow or underflow as doubles): the float route still decides
    every sign exactly, ties (a point on a principal plane, a camera centre) included, and counts the points the
    float filter left open."""
    k = {"1": Fraction(1), "10^300": Fraction(10 ** 300), "10^-300": Fraction(1, 10 ** 300)}[scale]
    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]).scaled(k)
    A2 = Camera([["3/5", "-4/5", 0, 1], ["4/5", "3/5", 0, 0], [0, 0, 1, "1/3"]]).scaled(k)
    arr = Arrangement([A1, A2])
    tiny = 2.0 ** -1074
    Q = np.array([[0, 0, 5, 1], [1, 2, 0, 1], [0, 0, tiny, 1], [0, 0, -tiny, 1], [0.5, 0.25, 3, 0],
                  [0, 0, 1 + 2.0 ** -52, 1], [-0.6, 0.8, -1 / 3, 1]])  # the last: next to A2's centre
    exact = [Vector([Fraction(v) for v in row]) for row in Q]
    fb = strictly_in_front(Q, arr)
    assert fb.inside.tolist() == [strict_by_depth(q, arr) for q in exact]
    assert fb.signs.tolist() == form_signs(exact, arr)[0].tolist()
    assert fb.inside.tolist() == [True, False, True, False, False, True, False]
    assert fb.on_principal_plane(1) == [0]
    assert fb.fallback_points >= 1  # an exact zero (point 1 on A1's principal plane) passes the float filter
    assert in_domain_closure(Q, arr).tolist() == [decide_definition_1(q, arr).inside for q in exact]
