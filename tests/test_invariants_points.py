"""Six points of P^3 and five of P^2: frame coordinates, pencil cross ratios, the rational normal curves, and the
degenerate configurations of footnote 5 (detected and named, never a crash)."""

from __future__ import annotations

import random

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral.generate import RandomSource
from exactchiral.invariants import six_points as sp
from exactchiral.invariants.degenerate import DegenerateConfiguration, dependent_subset, general_position_failure
from exactchiral.invariants.normal_curves import quadric_value, quadrics_through, rational_normal_curve
from exactchiral.numbers import Matrix, Vector

from exactchiral.claims.hartley_mundy import _part3_instances as gi

E = [Vector([int(r == c) for r in range(4)]) for c in range(4)] + [Vector([1, 1, 1, 1])]


def six(seed):
    return gi.points(RandomSource(seed), 6)


def moved(pts, seed):
    src = RandomSource(seed)
    H = gi.homography(src)
    return [(H @ p) * gi.nonzero_rational(src) for p in pts]


def test_frame_coordinates_of_the_frame_itself():
    y = Vector([3, -1, 2, 5])
    assert sp.frame_coordinates(E + [y]) == Vector([1, fmpq(-1, 3), fmpq(2, 3), fmpq(5, 3)])
    assert sp.frame_coordinates(E + [Vector([0, 0, 2, 1])]) == Vector([0, 0, 1, fmpq(1, 2)])


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10 ** 6))
def test_frame_coordinates_are_projective_invariants(seed):
    pts = six(seed)
    assert sp.frame_coordinates(moved(pts, seed + 1)) == sp.frame_coordinates(pts)
    assert sp.pencil_cross_ratios(moved(pts, seed + 2)) == sp.pencil_cross_ratios(pts)


def test_pencil_cross_ratio_in_the_frame():
    """About x_1 x_2 the pencil cross ratio is [1234][1256]/([1235][1246]) = (d - c)/(-c) for x_6 = (a, b, c, d)."""
    a, b, c, d = (fmpq(x) for x in (2, 3, 5, 7))
    crs = sp.pencil_cross_ratios(E + [Vector([a, b, c, d])])
    assert crs["12|3456"] == (d - c) / (-c)


def test_pencil_via_a_skew_line_equals_the_brackets():
    pts = six(7)
    ln = (Vector([1, 2, 3, 5]), Vector([7, -1, 2, 3]))
    for i in range(6):
        for j in range(i + 1, 6):
            ks = [k for k in range(6) if k not in (i, j)]
            if Matrix.from_rows([pts[i], pts[j], ln[0], ln[1]]).det() != 0:
                assert sp.pencil_cross_ratio_via_line(pts, i, j, ks, ln) == sp.pencil_cross_ratio(pts, i, j, ks)


def test_planar_pencils_are_invariant():
    src = RandomSource("planar")
    pts = gi.points(src, 5, dim=3)
    import exactchiral.generate as gen

    H = gen.invertible_matrix(src, 3, 4)
    assert sp.planar_pencil_cross_ratios([H @ p for p in pts]) == sp.planar_pencil_cross_ratios(pts)


def test_twisted_cubic_through_six_points():
    pts = six(11)
    c = rational_normal_curve(pts)
    assert all(c.on_curve()) and c.coefficients().rank() == 4
    qs = quadrics_through(pts)
    assert len(qs) == 4
    M = Matrix([[quadric_value(q, c(k, 1)) for k in range(7)] for q in qs])
    assert M.rank() == 1  # the curve lies on a net of 3 of them
    assert rational_normal_curve(moved(pts, 3)).parameters() == c.parameters()


def test_conic_through_five_points_is_unique_and_parametrised():
    pts = gi.points(RandomSource("conic"), 5, dim=3)
    c = rational_normal_curve(pts)
    conics = quadrics_through(pts)
    assert len(conics) == 1 and all(quadric_value(conics[0], c(k, 1)) == 0 for k in range(-3, 6))
    params = c.parameters()
    assert set(params) == {3, 4} and all(v not in (None, 0, 1) for v in params.values())


@pytest.mark.parametrize("triple,frame_fails,pencil12_fails", [((0, 1, 2), True, True), ((0, 1, 5), False, True),
                                                                ((2, 3, 4), True, False), ((3, 4, 5), False, False)])
def test_footnote_5_cases_are_detected(triple, frame_fails, pencil12_fails):
    pts = list(E) + [Vector([2, 3, 5, 7])]
    i, j, k = triple
    pts[k] = pts[i] * 2 + pts[j] * 3
    why = sp.frame_failure(pts)
    assert (why is not None) == frame_fails
    if frame_fails:
        assert "collinear" in why and "footnote 5" in why
        with pytest.raises(DegenerateConfiguration, match="collinear"):
            sp.frame_coordinates(pts)
    else:
        assert sp.frame_coordinates(pts) is not None
    assert (sp.pencil_cross_ratio(pts, 0, 1, [2, 3, 4, 5]) is None) == pencil12_fails
    assert "collinear" in general_position_failure(pts)
    idx, k_ = dependent_subset(pts)
    assert k_ == 3 and sorted(idx) == sorted(triple)


def test_coplanar_and_coincident_points_are_named():
    pts = list(E) + [Vector([1, 1, 0, 0])]
    assert general_position_failure(pts) == "points 1, 2, 6 are collinear (seed 002 footnote 5)"
    pts = list(E[:4]) + [Vector([1, 1, 1, 0]), Vector([3, 1, 4, 1])]
    assert "coplanar" in sp.frame_failure(pts)
    assert "coincide" in general_position_failure(list(E) + [E[2] * 5])
    with pytest.raises(DegenerateConfiguration, match="zero vector"):
        sp.pencil_cross_ratios(list(E) + [Vector([0, 0, 0, 0])])


def test_curve_refuses_points_not_in_general_position():
    pts = list(E) + [Vector([1, 1, 2, 3])]  # y_1 = y_2: points 3, 4, 5, 6 on one plane
    with pytest.raises(DegenerateConfiguration, match="one hyperplane"):
        rational_normal_curve(pts)
    with pytest.raises(DegenerateConfiguration, match="one hyperplane"):
        rational_normal_curve(list(E) + [Vector([0, 1, 2, 3])])


def test_random_instances_from_hypothesis_source_are_general():
    r = random.Random(5)
    for _ in range(5):
        pts = gi.points(RandomSource(r.random()), 6)
        assert general_position_failure(pts) is None
