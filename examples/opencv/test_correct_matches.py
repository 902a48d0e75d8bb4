"""Property tests of OpenCV's ``cv2.correctMatches`` (optimal two-view triangulation, seed 002 §2:4.3; OpenCV's
convention x2^T F x1 = 0 is the Hartley–Mundy one) against the exact oracle.

The oracle is ``exactchiral.estimation.triangulation_batch.certified_argmin``: for each correspondence (float64,
read exactly) a rigorous interval [cost_lo, cost_hi] holding the global minimum of d(u1, x1)^2 + d(u2, x2)^2 over
x2^T F x1 = 0 (exact where the float filter cannot decide).  OpenCV's corrected points must satisfy the constraint
to float accuracy and reach that minimum.

Both points at the epipoles, or the first point at its epipole, are valid correspondences with cost 0 (x1 = e1
satisfies x2^T F e1 = 0 for every x2): the certified answer is the data themselves, and OpenCV 4.14 returns NaN —
kept below as strict xfails.  The property tests therefore draw no points on the baseline.
"""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from exactchiral import strategies as xst
from exactchiral.estimation.triangulation import optimal_correction
from exactchiral.estimation.triangulation_batch import certified_argmin
from exactchiral.geometry import Camera
from exactchiral.interop import as_image_array, project_to_cv, to_cv_image_points, to_cv_matrix
from exactchiral.numbers import Vector
from exactchiral.tensors import fundamental_matrix

import cv2  # noqa: E402  (the test extra installs OpenCV 4.14: a missing cv2 is a failure, not a skip)

SUITE = settings(max_examples=100, deadline=None, derandomize=True)
ANY_KIND = xst.euclidean_arrangements(kind=None)


def correct(F, x1, x2):
    """OpenCV's corrected points as N x 2 arrays (it takes and returns the 1 x N x 2 layout)."""
    c1, c2 = cv2.correctMatches(to_cv_matrix(F), x1.reshape(1, -1, 2), x2.reshape(1, -1, 2))
    return as_image_array(c1.reshape(-1, 1, 2)), as_image_array(c2.reshape(-1, 1, 2))


def check_optimal(F, x1, x2):
    c1, c2 = correct(F, x1, x2)
    assert np.all(np.isfinite(c1)) and np.all(np.isfinite(c2))
    Ff = to_cv_matrix(F) / np.linalg.norm(to_cv_matrix(F))
    h1, h2 = np.c_[c1, np.ones(len(c1))], np.c_[c2, np.ones(len(c2))]
    residual = np.abs(np.einsum("ij,jk,ik->i", h2, Ff, h1)) / (np.linalg.norm(h1, axis=1) * np.linalg.norm(h2, axis=1))
    assert np.all(residual <= 1e-12)  # on the epipolar constraint (normalised residual)
    cost = np.sum((c1 - x1) ** 2, axis=1) + np.sum((c2 - x2) ** 2, axis=1)
    best = certified_argmin(F, x1, x2)
    # the global minimum: at most the certified upper bound (relative float slack of the cost sum, 1e-9), and not
    # below the lower bound by more than OpenCV's residual off the constraint can explain
    assert np.all(cost <= best.cost_hi * (1 + 1e-9) + 1e-30)
    assert np.all(cost >= best.cost_lo * (1 - 1e-6) - 1e-30)


@SUITE
@given(xst.scenes(max_n=6, arrangements=ANY_KIND), st.integers(0, 2 ** 32 - 1),
       st.sampled_from([1e-9, 1e-6, 1e-3, 1e-1]))
def test_noisy_matches_are_corrected_to_the_certified_optimum(scene, seed, sigma):
    arr, pts = scene
    rng = np.random.default_rng(seed)
    x1, x2 = (project_to_cv(A, pts) + rng.normal(0, sigma, (len(pts), 2)) for A in arr)
    check_optimal(fundamental_matrix(arr[0], arr[1]), x1, x2)


@SUITE
@given(xst.scenes(max_n=6, exact_doubles=True, arrangements=ANY_KIND))
def test_exact_matches_are_left_in_place(scene):
    """Images that satisfy x2^T F x1 = 0 exactly: the minimum is 0 and OpenCV moves nothing (to float accuracy)."""
    arr, pts = scene
    x1, x2 = (project_to_cv(A, pts, require_exact=True) for A in arr)
    F = fundamental_matrix(arr[0], arr[1])
    best = certified_argmin(F, x1, x2)
    assert np.all(best.cost_lo <= 0) and np.all(best.cost_hi >= 0)  # the certified interval holds the minimum, 0
    c1, c2 = correct(F, x1, x2)
    assert np.allclose(c1, x1, rtol=1e-12, atol=1e-12) and np.allclose(c2, x2, rtol=1e-12, atol=1e-12)


#: forward motion: A_2 = [I | (0, 0, -2)], both epipoles at the image origin
FORWARD = fundamental_matrix(Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                             Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]]))


@pytest.mark.parametrize("u1, u2", [((0.0, 0.0), (0.0, 0.0)), ((0.0, 0.0), (0.3, 0.2))],
                         ids=["both-at-the-epipoles", "first-at-its-epipole"])
def test_the_oracle_at_the_epipoles(u1, u2):
    """The exact side of the regressions below: cost 0, corrected points = the data."""
    oc = optimal_correction(FORWARD, Vector(list(u1) + [1]), Vector(list(u2) + [1]))
    assert oc.cost == (0, 0)
    assert [[float(a) for a, _ in xy] for xy in oc.corrected] == [list(u1), list(u2)]


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="OpenCV 4.14 correctMatches returns NaN when both points are the epipoles (a valid match "
                          "of cost 0, e.g. a point at the focus of expansion of a forward motion)")
def test_regression_correct_matches_both_points_at_the_epipoles():
    check_optimal(FORWARD, to_cv_image_points([Vector([0, 0, 1])]), to_cv_image_points([Vector([0, 0, 1])]))


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="OpenCV 4.14 correctMatches returns NaN when the first point is its epipole (x2^T F e1 = 0 "
                          "for every x2: cost 0)")
def test_regression_correct_matches_first_point_at_its_epipole():
    check_optimal(FORWARD, to_cv_image_points([Vector([0, 0, 1])]), to_cv_image_points([Vector([0.3, 0.2, 1])]))
