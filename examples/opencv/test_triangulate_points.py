"""Property tests of OpenCV's ``cv2.triangulatePoints`` against the exact oracle.

Scenes are drawn with ``exactchiral.strategies.scenes(exact_doubles=True)``: every image coordinate is a double, so
OpenCV receives exactly the scene, and the truth is known exactly.  OpenCV's homogeneous 4 x N output is read
exactly (``exact_homogeneous_columns``) and judged by exact predicates: "in front of both cameras" is
``strictly_in_front`` (finite, positive depth in each camera, whatever the sign of the representative OpenCV
chose), never a float "z > 0" test.
"""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from exactchiral import strategies as xst
from exactchiral.chirality.in_front import strictly_in_front
from exactchiral.estimation.decidability import IN_FRONT, two_view_sides
from exactchiral.interop import exact_homogeneous_columns, project_to_cv, to_cv_matrix

import cv2  # noqa: E402  (the test extra installs OpenCV 4.14: a missing cv2 is a failure, not a skip)

SUITE = settings(max_examples=100, deadline=None, derandomize=True)
NEAR = settings(SUITE, max_examples=60)
ANY_KIND = xst.euclidean_arrangements(kind=None)


def triangulate(arr, x1, x2):
    """OpenCV's points, read exactly (the 4 x N columns)."""
    return exact_homogeneous_columns(cv2.triangulatePoints(to_cv_matrix(arr[0]), to_cv_matrix(arr[1]), x1, x2))


def images(arr, pts, layout="2xN"):
    return [project_to_cv(A, pts, layout, require_exact=True) for A in arr]


@SUITE
@given(xst.scenes(max_n=6, exact_doubles=True, arrangements=ANY_KIND))
def test_points_in_front_of_both_cameras_come_back_in_front_and_reproject(scene):
    """In front of both cameras (exactly), and the DLT solution reprojects onto the (exactly consistent) images to
    float accuracy."""
    arr, pts = scene
    got = triangulate(arr, *images(arr, pts))
    assert strictly_in_front(got, arr).inside.all()
    for A, xa in zip(arr, images(arr, pts, "Nx2")):
        for q, u in zip(got, xa):
            p = A.matrix @ q
            back = np.array([float(p[0] / p[2]), float(p[1] / p[2])])
            assert np.all(np.abs(back - u) <= 1e-9 * (1 + np.abs(u)))


@NEAR
@given(xst.scenes(max_n=4, exact_doubles=True, boundary="principal-plane", image_bound=100, arrangements=ANY_KIND))
def test_points_near_a_principal_plane(scene):
    """Points at distance 2^-40 .. 2^-20 from a principal plane (close to that camera's centre, images bounded)."""
    arr, pts = scene
    assert strictly_in_front(triangulate(arr, *images(arr, pts)), arr).inside.all()


@NEAR
@given(xst.scenes(max_n=4, exact_doubles=True, boundary="infinity", image_bound=100, arrangements=ANY_KIND))
def test_points_near_infinity(scene):
    """Points at depth 2^20 .. 2^40: w is tiny, and its sign must still agree with the depths."""
    arr, pts = scene
    assert strictly_in_front(triangulate(arr, *images(arr, pts)), arr).inside.all()


@settings(SUITE, max_examples=40)
@given(xst.scenes(max_n=4, depth=(1, 16), arrangements=ANY_KIND), st.integers(0, 2 ** 32 - 1),
       st.sampled_from([1e-12, 1e-8, 1e-4]))
def test_on_noisy_images_opencv_is_on_the_certified_side(scene, seed, sigma):
    """Noisy images (no longer consistent) of points at depth >= 1: wherever the data determine the side of the
    optimally triangulated point (exactchiral.estimation.decidability, certified), OpenCV's linear triangulation
    lies on that side too (the two methods differ by O(noise), far less than the distance to any boundary)."""
    arr, pts = scene
    rng = np.random.default_rng(seed)
    x1, x2 = (project_to_cv(A, pts) + rng.normal(0, sigma, (len(pts), 2)) for A in arr)
    got = strictly_in_front(triangulate(arr, np.ascontiguousarray(x1.T), np.ascontiguousarray(x2.T)), arr)
    for k, side in enumerate(two_view_sides(arr[0], arr[1], x1, x2)):
        if side.determined:
            assert got.inside[k] == (side.sides == (IN_FRONT, IN_FRONT))


@NEAR
@given(xst.scenes(max_n=4, arrangements=xst.facing_arrangements(m=2, height=4).map(lambda ax: ax[0])))
def test_the_naive_z_test_is_wrong_for_cameras_with_negative_det_g(scene):
    """Why ``mixed_det_signs=True`` is the strategies' default: for a projective camera [G | t] with det G < 0, the
    points in front of it have (P X)_3 / X_4 < 0, so the usual "z > 0 in both cameras" test calls them behind.
    exactchiral's strict test does not (seed 000 eq. (2): depth = sign(det G) (P X)_3 / X_4 up to a positive
    factor)."""
    arr, pts = scene
    x1, x2 = (project_to_cv(A, pts, "2xN") for A in arr)
    H = cv2.triangulatePoints(to_cv_matrix(arr[0]), to_cv_matrix(arr[1]), x1, x2)
    got = exact_homogeneous_columns(H)
    assert strictly_in_front(got, arr).inside.all()
    naive = np.all([(to_cv_matrix(A) @ H)[2] / H[3] > 0 for A in arr], axis=0)
    assert naive.all() == all(A.det_G > 0 for A in arr)
