"""exactchiral.estimation.decidability: the certified side ("in front", "behind", "undetermined by the data") of
the optimally triangulated point of float image points, against scenes whose truth is known exactly, the
degenerate cases named by reason, and the independent re-check (which must refuse wrong or undecided answers)."""

import numpy as np
import pytest
from hypothesis import given, settings

from exactchiral import strategies as xst
from exactchiral.chirality.scene_sampling import half_turn
from exactchiral.errors import CameraError, ShapeError
from exactchiral.estimation import fundamental_theory as ft
from exactchiral.estimation.decidability import (BEHIND, IN_FRONT, UNDETERMINED, check_side, two_view_side,
                                                 two_view_sides)
from exactchiral.geometry import Arrangement, Camera
from exactchiral.interop import to_cv_image_points
from exactchiral.numbers import Matrix, Vector, hstack

I0 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
FORWARD = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])  # issue 29: R about z, t = (0, 0, 1)


def images(arr, pts):
    return [to_cv_image_points([A.project(q) for q in pts]) for A in arr]


@settings(max_examples=15)
@given(xst.scenes(max_n=3, exact_doubles=True))
def test_exact_double_images_of_points_in_front_are_in_front(scene):
    arr, pts = scene
    x1, x2 = images(arr, pts)
    for r in two_view_sides(arr[0], arr[1], x1, x2):
        assert r.sides == (IN_FRONT, IN_FRONT) and r.in_front_of_both and r.determined
        assert all(check_side(A, s, r.points) for A, s in zip(arr, r.sides))


@settings(max_examples=15)
@given(xst.scenes(max_n=3, exact_doubles=True))
def test_a_camera_turned_round_sees_the_same_points_behind(scene):
    """The half-turn diag(1, -1, -1) A_2 has the same images up to the sign of x (doubles stay doubles) and the
    opposite principal ray: every point is behind it, still in front of camera 1."""
    arr, pts = scene
    B = half_turn(arr[1])
    x1, x2 = images(Arrangement([arr[0], B]), pts)
    for r in two_view_sides(arr[0], B, x1, x2):
        assert r.sides == (IN_FRONT, BEHIND)
        assert check_side(arr[0], IN_FRONT, r.points) and check_side(B, BEHIND, r.points)
        assert not check_side(B, IN_FRONT, r.points) and not check_side(arr[0], BEHIND, r.points)


@settings(max_examples=10)
@given(xst.scenes(max_n=4, depth=(1, 8), arrangements=xst.euclidean_arrangements(kind=None)))
def test_rounded_images_keep_the_side_of_points_well_inside(scene):
    """Images rounded to doubles violate x2^T F x1 = 0 by about 1e-16: the optimal correction moves them, and a point
    at depth >= 1 stays in front (the answer is exact for the rounded data, so this is a statement about them)."""
    arr, pts = scene
    x1, x2 = images(arr, pts)
    assert all(r.sides == (IN_FRONT, IN_FRONT) for r in two_view_sides(arr[0], arr[1], x1, x2))


def test_points_at_the_focus_of_expansion_are_undetermined():
    pts = [Vector([0, 0, 5, 1]), Vector([0, 0, 6, 1]), Vector([1, 2, 5, 1])]
    x1, x2 = images(Arrangement([I0, FORWARD]), pts)
    res = two_view_sides(I0, FORWARD, x1, x2)
    assert [r.sides for r in res[:2]] == [(UNDETERMINED, UNDETERMINED)] * 2
    assert [r.reasons for r in res[:2]] == [("baseline", "baseline")] * 2 and res[0].points == [None]
    assert not check_side(I0, IN_FRONT, res[0].points)
    assert res[2].sides == (IN_FRONT, IN_FRONT)


def test_parallel_rays_meet_at_infinity():
    A2 = Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]])  # centre (1, 0, 0), same orientation
    r = two_view_side(I0, A2, [0.5, 0.25], [0.5, 0.25])       # the images of the direction (2, 1, 4, 0)
    assert r.sides == (UNDETERMINED, UNDETERMINED) and r.reasons == ("infinity", "infinity")
    assert r.points[0][3] == (0, 0)


def test_a_point_at_an_epipole_triangulates_to_the_other_centre():
    """u1 = e_12 (the image of c_2): ray 1 is the baseline, and X = c_2 — on camera 2's principal plane (its
    own centre), in front of camera 1 here."""
    A2 = Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, -2]])  # centre (1, 0, 2)
    r = two_view_side(I0, A2, [0.5, 0.0], [0.25, 0.5])
    assert r.sides == (IN_FRONT, UNDETERMINED) and r.reasons == (None, "principal plane")
    assert check_side(I0, IN_FRONT, r.points) and not check_side(A2, IN_FRONT, r.points)


def test_tied_optima_on_different_sides_are_undetermined():
    """seed 002 §2:4.3's tie (examples/instances/triangulation/three_minima_tie.json, u = u' = origin): the
    minimum is attained twice, and in this realisation of F the two corrections lie on opposite sides."""
    F = Matrix([[4, -3, -4], [-3, 2, 3], [-4, 3, 4]])
    t, M = ft.factor_into_cameras(F)
    same = Camera(hstack([M, t]))
    r = two_view_side(I0, same, [0, 0], [0, 0])
    assert len(r.points) == 2 and r.sides == (BEHIND, BEHIND)  # both corrections behind: determined
    opposite = Camera(hstack([M + Matrix.from_columns([t]) @ Matrix.from_rows([Vector([-3, 0, 1])]), t]))
    r = two_view_side(I0, opposite, [0, 0], [0, 0])
    assert len(r.points) == 2 and r.sides == (UNDETERMINED, UNDETERMINED) and r.reasons == ("tie", "tie")
    assert not any(check_side(A, s, r.points) for A in (I0, opposite) for s in (IN_FRONT, BEHIND))


def test_the_checker_refuses_wrong_and_undecided_boxes():
    r = two_view_side(I0, FORWARD, [0.2, 0.4], ["1/3", "1/6"])
    box = r.points[0]
    assert check_side(FORWARD, r.sides[1], r.points)
    flipped = [[(-b, -a) for a, b in box[:3]] + [box[3]]]          # the mirror point -X: the other side
    assert not check_side(FORWARD, r.sides[1], flipped)
    straddling = [[box[0], box[1], (-abs(box[2][1]) - 1, abs(box[2][1]) + 1), box[3]]]
    assert not check_side(I0, r.sides[0], straddling)
    assert not check_side(I0, "maybe", r.points) and not check_side(I0, IN_FRONT, [])
    assert not check_side(I0, IN_FRONT, [None])


def test_inputs():
    res = two_view_sides(I0, FORWARD.matrix.to_numpy(), np.array([[0.2, 0.4]]), np.array([[1 / 3, 1 / 6, 1.0]]))
    assert res[0].determined
    with pytest.raises(ShapeError, match="1 and 2"):
        two_view_sides(I0, FORWARD, [[0, 0]], [[0, 0], [1, 1]])
    with pytest.raises(ShapeError, match="u2"):
        two_view_side(I0, FORWARD, [0, 0], [1, 2, 3, 4])
    with pytest.raises(CameraError, match="finite"):
        two_view_side(I0, Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]), [0, 0], [0, 0])
