"""exactchiral.interop: OpenCV's shapes to and from exact objects (points in the three layouts, space points, E,
cameras from (R, t) and (K, R, t), snapping float rotations and poses to exact candidates).  Exactness is checked
with Fractions; OpenCV itself only confirms that it accepts the shapes produced."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given

from exactchiral import strategies as xst
from exactchiral.chirality.poses import four_pose_candidates
from exactchiral.errors import CameraError, InputError, ShapeError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.interop import (LAYOUTS, as_image_array, camera_from_cv, camera_from_pose, correspondences,
                                 essential_matrix, exact_homogeneous_columns, exact_image_points, exact_points_3d,
                                 nearest_double, pose_from_camera, project_to_cv, snap_pose, snap_rotation,
                                 to_cv_image_points, to_cv_matrix, to_cv_points_3d, to_cv_pose)
from exactchiral.numbers import Matrix, Vector, projectively_equal, to_rational
from exactchiral.tensors import fundamental_matrix

I0 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
PTS = [Vector([1, 2, 1]), Vector(["1/2", "-3/4", 1]), Vector([6, 3, 3]), Vector([0.1, 2.5, 1])]


def test_image_points_in_every_layout_round_trip_exactly():
    for layout in LAYOUTS:
        a = to_cv_image_points(PTS, layout)
        assert a.dtype == np.float64
        assert a.shape == {"Nx2": (4, 2), "2xN": (2, 4), "Nx1x2": (4, 1, 2)}[layout]
        N2 = as_image_array(a, layout)
        assert N2.tolist() == [[1.0, 2.0], [0.5, -0.75], [2.0, 1.0], [0.1, 2.5]]
        back = exact_image_points(a, layout if layout != "Nx2" else None)
        assert all(projectively_equal(u, v) for u, v in zip(back, PTS))  # every value here is a double
        assert back[3][0] == to_rational(0.1) and back[3][0] != to_rational("0.1")  # the double, exactly


def test_rounding_is_to_the_nearest_double_and_can_be_refused():
    a = to_cv_image_points([Vector(["1/3", "2/3", 1])])
    assert a.tolist() == [[1 / 3, 2 / 3]]
    assert nearest_double("1/3") == 1 / 3 and nearest_double(Fraction(1, 2 ** 60) + 1) == 1.0
    with pytest.raises(InputError, match="image point 0: x = 1/3 is not exactly representable"):
        to_cv_image_points([Vector(["1/3", "1/2", 1])], require_exact=True)
    with pytest.raises(InputError, match="infinity"):
        to_cv_image_points([Vector([1, 2, 0])])


def test_projections_in_every_layout():
    """project_to_cv(A, points) is the image A q of each space point, scaled to w = 1, in the asked layout."""
    A = Camera([["3/5", "-4/5", 0, 1], ["4/5", "3/5", 0, 0], [0, 0, 1, 2]])
    # images (1/4, 0), (1/8, 0) and (2/5, 4/45), the last not a double
    pts = [Vector([0, 0, 2, 1]), Vector([0, 0, -12, -2]), Vector(["1/3", 0, 1, 1])]
    want = [[(A.matrix @ q)[0] / (A.matrix @ q)[2], (A.matrix @ q)[1] / (A.matrix @ q)[2]] for q in pts]
    for layout in LAYOUTS:
        got = as_image_array(project_to_cv(A, pts, layout), layout)
        assert got.tolist() == [[nearest_double(x) for x in row] for row in want]
    assert project_to_cv(A, pts[:2], "2xN", require_exact=True).tolist() == [[0.25, 0.125], [0.0, 0.0]]
    with pytest.raises(InputError, match="not exactly representable"):
        project_to_cv(A, pts, require_exact=True)
    with pytest.raises(InputError, match="infinity"):
        project_to_cv(A, [Vector([0, 0, -2, 1])])  # on A's principal plane: its image is at infinity


def test_ambiguous_and_malformed_point_arrays_are_refused():
    two = np.array([[1.0, 2.0], [3.0, 4.0]])
    assert as_image_array(two).tolist() == two.tolist()  # 2 x 2: N x 2 unless told otherwise
    assert as_image_array(np.array([[1.0, 2.0], [3.0, 4.0]]), "2xN").tolist() == [[1.0, 3.0], [2.0, 4.0]]
    with pytest.raises(ShapeError, match="N x 2, 2 x N or N x 1 x 2"):
        as_image_array(np.zeros((3, 3)))
    with pytest.raises(ShapeError, match="N x 1 x 2"):
        as_image_array(np.zeros((3, 2, 1)))
    with pytest.raises(InputError, match="NaN"):
        exact_image_points(np.array([[np.nan, 1.0]]))
    with pytest.raises(InputError, match="layout must be"):
        to_cv_image_points(PTS, "Nx3")
    with pytest.raises(ShapeError, match="numeric"):
        as_image_array(np.array([["a", "b"]]))
    with pytest.raises(ShapeError, match="4 and 3"):
        correspondences(np.zeros((4, 2)), np.zeros((3, 2)))


def test_space_points():
    X = np.array([[1.0, 2.0, 3.0], [0.5, -1.0, 4.0]])
    assert exact_points_3d(X) == [Vector([1, 2, 3, 1]), Vector(["1/2", -1, 4, 1])]
    H = np.array([[2.0, 0.0], [4.0, 1.0], [6.0, 2.0], [2.0, 0.0]])  # 4 x N, what triangulatePoints returns
    assert exact_homogeneous_columns(H) == [Vector([2, 4, 6, 2]), Vector([0, 1, 2, 0])]
    assert exact_points_3d(H.T) == exact_homogeneous_columns(H)
    with pytest.raises(ShapeError, match="4 x N"):
        exact_homogeneous_columns(np.zeros((3, 4)))
    with pytest.raises(ShapeError, match="N x 3 or N x 4"):
        exact_points_3d(np.zeros((4, 5)))
    with pytest.raises(InputError, match="zero vector"):
        exact_points_3d(np.zeros((2, 4)))
    assert to_cv_points_3d([Vector([2, 4, 6, 2]), Vector([1, 1, 1])]).tolist() == [[1, 2, 3], [1, 1, 1]]
    with pytest.raises(InputError, match="infinity"):
        to_cv_points_3d([Vector([0, 1, 2, 0])])


@given(xst.scenes(n=4, arrangements=xst.euclidean_arrangements(kind=None)))
def test_essential_matrix_is_the_fundamental_matrix_of_the_pose(scene):
    arr, pts = scene
    R, t = pose_from_camera(arr[1])
    E = essential_matrix(R, t)
    for q in pts:  # x2^T E x1 = 0 exactly
        assert arr[1].project(q).dot(E @ arr[0].project(q)) == 0
    F = fundamental_matrix(arr[0], arr[1])  # seed 002 (5.19), an independent construction
    if not t.is_zero():
        assert Matrix.from_rows([Vector(E.entries()), Vector(F.entries())]).rank() == 1


def test_cameras_from_poses_and_back():
    R = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    t = np.array([[0.5], [0.0], [1.0]])
    K = np.array([[800.0, 0.0, 320.0], [0.0, 800.0, 240.0], [0.0, 0.0, 1.0]])
    A = camera_from_pose(R, t)
    assert A.matrix == Matrix([[0, 1, 0, "1/2"], [-1, 0, 0, 0], [0, 0, 1, 1]])
    KA = camera_from_pose(R, t.ravel(), K)
    X = Vector([1, 2, 5, 1])
    assert KA.project(X) == Matrix(K.tolist()) @ A.project(X)
    Re, te = pose_from_camera(KA, K)
    assert Re == Matrix(R.tolist()) and te == Vector(["1/2", 0, 1])
    Rf, tf = to_cv_pose(A)
    assert Rf.tolist() == R.tolist() and tf.shape == (3, 1) and tf.ravel().tolist() == [0.5, 0, 1]
    assert camera_from_cv(to_cv_matrix(KA)) == KA
    with pytest.raises(CameraError, match="SO\\(3\\)"):
        pose_from_camera(Camera([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 1]]))
    with pytest.raises(ShapeError, match="3 x 3"):
        camera_from_pose(np.eye(2), t)
    with pytest.raises(ShapeError, match="3-vector"):
        camera_from_pose(R, [1, 2])


def test_a_float_rotation_snaps_to_the_nearest_exact_candidate():
    A2 = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])
    pc = four_pose_candidates(A2, [])
    rng = np.random.default_rng(1)
    for k, cand in enumerate(pc):
        noise = rng.normal(size=(3, 3)) * 1e-9
        Rf = cand.R.to_numpy() + noise
        s = snap_rotation(Rf, pc)
        assert s.index in (k, {0: 1, 1: 0, 2: 3, 3: 2}[k])  # H_1/H_2 (and H_3/H_4) share R
        assert s.candidate.R == cand.R
        assert abs(s.distance - np.linalg.norm(noise)) < 1e-15
        assert sorted(s.distances)[2] > 1 and s.margin == sorted(s.distances)[1] - s.distance
        ps = snap_pose(Rf, cand.t.to_numpy() * 3.0, pc)  # recoverPose returns ||t|| = 1: only the direction counts
        assert ps.index == k and ps.direction_distance < 1e-15 and ps.rotation_distance < 1e-8
        flipped = snap_pose(Rf, -cand.t.to_numpy(), [(cand.R, cand.t)])
        assert flipped.direction_distance == 2.0
    assert snap_rotation(np.eye(3), [Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])]).distance == 0.0
    with pytest.raises(InputError, match="no candidates"):
        snap_rotation(np.eye(3), [])
    with pytest.raises(InputError, match="no direction"):
        snap_pose(np.eye(3), np.zeros(3), pc)


def test_opencv_accepts_the_shapes_produced():
    import cv2
    P1, P2 = to_cv_matrix(I0), to_cv_matrix(Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]]))
    X = [Vector([1, 2, 4, 1]), Vector([-1, 1, 8, 1]), Vector([2, -1, 2, 1])]
    x1 = [I0.project(q) for q in X]
    x2 = [camera_from_cv(P2).project(q) for q in X]
    H = cv2.triangulatePoints(P1, P2, to_cv_image_points(x1, "2xN"), to_cv_image_points(x2, "2xN"))
    assert H.shape == (4, 3)
    back = exact_homogeneous_columns(H)
    assert all(np.allclose(to_cv_points_3d([b]), to_cv_points_3d([q])) for b, q in zip(back, X))
    F = to_cv_matrix(fundamental_matrix(I0, camera_from_cv(P2)))
    c1, c2 = cv2.correctMatches(F, to_cv_image_points(x1, "Nx1x2"), to_cv_image_points(x2, "Nx1x2"))
    assert c1.shape == (1, 3, 2) or c1.shape == (3, 1, 2)
    assert as_image_array(c1.reshape(-1, 1, 2)).shape == (3, 2)
    E = to_cv_matrix(essential_matrix(*pose_from_camera(camera_from_cv(P2))))
    n, R, t, _ = cv2.recoverPose(E, to_cv_image_points(x1), to_cv_image_points(x2), np.eye(3))
    assert n == 3 and snap_pose(R, t, four_pose_candidates(camera_from_cv(P2), [])).index == 0
    corr = correspondences(to_cv_image_points(x1), to_cv_image_points(x2))
    assert len(corr) == 3 and all(len(p) == 2 for p in corr)
    assert Arrangement([I0, camera_from_cv(P2)]).m == 2
