"""Property tests of OpenCV's ``cv2.recoverPose`` against the exact oracle.

The scene is exact (``scenes(exact_doubles=True)``: the images OpenCV receives are the scene's images exactly), E is
[t]_x R of the true pose (rounded once to doubles), and the oracle is
``exactchiral.chirality.poses.four_pose_candidates``: each of the four (R, t) choices of E with the exact verdict of
every correspondence in its chiral joint image.  OpenCV's float (R, t) is snapped to the nearest exact candidate
(``snap_pose``, distances reported) and must be the only candidate under which every correspondence is chiral.

Points on the baseline (at the focus of expansion of a forward motion) image to the epipoles: they are chiral for
every candidate, so they carry no information about the pose (``exactchiral.estimation.decidability`` calls their
side "undetermined").  OpenCV triangulates them anyway and counts them in its vote; when they outnumber the
informative points it returns the wrong sign of t — the known failure kept below as a strict xfail.
"""

import numpy as np
import pytest
from hypothesis import given, settings

from exactchiral import strategies as xst
from exactchiral.chirality.poses import four_pose_candidates
from exactchiral.geometry import Camera
from exactchiral.interop import (correspondences, essential_matrix, pose_from_camera, project_to_cv, snap_pose,
                                 to_cv_matrix)
from exactchiral.numbers import Matrix, Vector

import cv2  # noqa: E402  (the test extra installs OpenCV 4.14: a missing cv2 is a failure, not a skip)

SUITE = settings(max_examples=80, deadline=None, derandomize=True)
#: depths and a 90 degree field of view keep every point within recoverPose's distanceThresh (50 |t|)
SCENE = dict(exact_doubles=True, depth=(0.5, 12), image_bound=1)


def recover(arr, pts, require_exact=True):
    """OpenCV's pose for the images of ``pts`` (exact doubles unless told otherwise), snapped to the exact
    candidates; and the candidates (decided on the doubles OpenCV received, read exactly)."""
    x1, x2 = (project_to_cv(A, pts, require_exact=require_exact) for A in arr)
    E = to_cv_matrix(essential_matrix(*pose_from_camera(arr[1])))
    _, R, t, _ = cv2.recoverPose(E, x1, x2, np.eye(3))
    pc = four_pose_candidates(arr[1], correspondences(x1, x2))
    return snap_pose(R, t, pc), pc


def on_baseline(arr, q) -> bool:
    return Matrix.from_rows([arr.centers[0], arr.centers[1], q]).rank() == 2


@SUITE
@given(xst.scenes(min_n=1, max_n=8, arrangements=xst.euclidean_arrangements(kind=None), **SCENE))
def test_recover_pose_returns_the_unique_chiral_candidate(scene):
    arr, pts = scene
    snap, pc = recover(arr, pts)
    assert pc.unique is not None and pc.unique.name == "H_1"  # points off the baseline decide the pose
    assert snap.candidate is pc.unique
    assert snap.rotation_distance < 1e-9 and snap.direction_distance < 1e-9


@SUITE
@given(xst.scenes(min_n=2, max_n=8, on_baseline=True, arrangements=xst.euclidean_arrangements(kind="forward"),
                  **SCENE))
def test_recover_pose_with_a_minority_of_points_at_the_focus_of_expansion(scene):
    """Forward motion with some points on the baseline: while the informative points are the majority, OpenCV's
    vote still returns the unique chiral pose (the baseline points cannot outvote them)."""
    arr, pts = scene
    informative = [q for q in pts if not on_baseline(arr, q)]
    snap, pc = recover(arr, pts)
    if pc.unique is not None and len(informative) > len(pts) - len(informative):
        assert snap.candidate is pc.unique


#: issue 29's reproducer: R a rotation about z (here cos = 3/5, sin = 4/5; OpenCV is right for the rotations whose
#: entries are 0 and +-1, wrong for most others), t = (0, 0, 1) (forward motion), two points at the focus of
#: expansion and one informative point
REPRODUCER_CAMERA = Camera([["3/5", "-4/5", 0, 0], ["4/5", "3/5", 0, 0], [0, 0, 1, 1]])
REPRODUCER_POINTS = [Vector([0, 0, 5, 1]), Vector([0, 0, 6, 1]), Vector([1, 2, 5, 1])]


def test_the_reproducer_has_a_unique_chiral_pose():
    """The oracle's side of the regression: exactly one candidate, (R, t) itself, makes every correspondence
    chiral; the two baseline points are chiral under all four."""
    x1, x2 = (project_to_cv(A, REPRODUCER_POINTS)
              for A in (Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), REPRODUCER_CAMERA))
    pc = four_pose_candidates(REPRODUCER_CAMERA, correspondences(x1, x2))
    assert pc.unique is pc[0] and pc[0].t == Vector([0, 0, 1])
    assert all(c.chiral[:2] == [True, True] for c in pc)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="OpenCV 4.14 recoverPose counts points at the focus of expansion (images at the epipoles, "
                          "side undetermined) in its cheirality vote and returns t = (0, 0, -1) for issue 29's "
                          "reproducer; strict, so an upstream fix is noticed")
def test_regression_recover_pose_at_the_focus_of_expansion():
    from exactchiral.geometry import Arrangement

    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), REPRODUCER_CAMERA])
    # the images (0.2, 0.4) and (-1/6, 1/3) are rounded to doubles, and the rounded pair is still exactly consistent
    # (both on epipolar lines through the epipole (0, 0), of directions (1, 2) and R (1, 2) = (-1, 2))
    snap, pc = recover(arr, REPRODUCER_POINTS, require_exact=False)
    assert pc.unique is pc[0]
    assert snap.candidate is pc.unique  # OpenCV 4.14: H_2, t = (0, 0, -1)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="OpenCV 4.14 recoverPose: the shrunk counterexample of the property above with the majority "
                          "condition dropped (four points at the focus of expansion, one informative point): t comes "
                          "back as (0, 0, -1)")
def test_regression_recover_pose_shrunk_counterexample():
    from exactchiral.geometry import Arrangement

    A2 = Camera([["-3/5", "4/5", 0, 0], ["-4/5", "-3/5", 0, 0], [0, 0, 1, "1/2"]])
    X = Vector(["281474976710655/140737387692032", "281474976710655/140737387692032", "50331651/8388602", 1])
    pts = [Vector([0, 0, 6, 1])] * 4 + [X]
    snap, pc = recover(Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), A2]), pts)
    assert pc.unique is pc[0]
    assert snap.candidate is pc.unique  # OpenCV 4.14: H_2, t = (0, 0, -1)
