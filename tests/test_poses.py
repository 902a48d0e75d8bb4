"""exactchiral.chirality.poses: the four (R, t) candidates of [t]_x R and their exact X_A verdicts — the
candidates against their closed forms, the verdicts against an independent triangulation with depth signs and
against the independent certificate checker of the joint image."""

import pytest
from hypothesis import given, settings

from exactchiral import strategies as xst
from exactchiral.chirality.domain import in_remark_4_cone, nonempty
from exactchiral.chirality.euclidean import is_rotation
from exactchiral.chirality.joint_image import ChiralAnswer, check_chiral_answer
from exactchiral.chirality.poses import four_pose_candidates, pose_cameras
from exactchiral.errors import CameraError, ShapeError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.interop import essential_matrix
from exactchiral.numbers import Matrix, Vector, hstack, identity, projectively_equal

I0 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])


def closed_forms(R: Matrix, t: Vector) -> dict:
    """The four candidates written out: R_a = 2 t t^T / ||t||^2 - I (the half-turn about t)."""
    tt = t.dot(t)
    Ra = Matrix.from_columns([t]) @ Matrix.from_rows([t]) * (2 / tt) - identity(3)
    return {"H_1": (R, t), "H_2": (R, -t), "H_3": (Ra @ R, -t), "H_4": (Ra @ R, t)}


def scene_correspondences(arr, pts):
    return [[arr[0].project(q), arr[1].project(q)] for q in pts]


@given(xst.euclidean_arrangements(m=2, kind=None))
def test_the_candidates_are_the_closed_forms_and_share_the_essential_matrix(arr):
    A2 = arr[1]
    R, t = A2.G, A2.t
    cands = pose_cameras(A2)
    assert [c[0] for c in cands] == ["H_1", "H_2", "H_3", "H_4"]
    E = essential_matrix(R, t)
    forms = closed_forms(R, t)
    for name, Rc, tc in cands:
        assert is_rotation(Rc)
        assert (Rc, tc) == forms[name]
        Ec = essential_matrix(Rc, tc)
        assert Matrix.from_rows([Vector(E.entries()), Vector(Ec.entries())]).rank() == 1  # proportional
    assert len({(c[1], c[2]) for c in cands}) == 4


@settings(max_examples=25)
@given(xst.scenes(n=4))
def test_the_true_pose_is_chiral_and_the_verdicts_match_an_independent_triangulation(scene):
    arr, pts = scene
    pc = four_pose_candidates(arr[1], scene_correspondences(arr, pts))
    assert pc[0].name == "H_1" and pc[0].all_chiral
    for cand in pc:
        B = Arrangement([I0, cand.camera])
        for p, verdict in zip(pc.correspondences, cand.verdicts):
            assert check_chiral_answer(B, p, verdict)
            # independent: intersect the two rays (A_1 q ~ p_1, A_2 q ~ p_2) and test the closed cone of Remark 4
            rows = []
            for A, u in zip(B, p):
                for r in range(3):
                    for s in range(r + 1, 3):  # the two independent rows of u x (A q) = 0
                        rows.append(A.matrix.row(s) * u[r] - A.matrix.row(r) * u[s])
            ker = Matrix.from_rows(rows).nullspace()
            if len(ker) == 1:
                assert verdict.inside == (nonempty(B).nonempty and in_remark_4_cone(ker[0], B))


@settings(max_examples=25)
@given(xst.scenes(n=3, arrangements=xst.euclidean_arrangements(kind="facing")))
def test_points_off_the_baseline_and_the_bisector_single_out_the_true_pose(scene):
    """For a point strictly in front of both cameras, off the baseline and off the bisector plane of the
    centres (which the twisted pair sends to infinity), the other three candidates each put it outside D_A."""
    arr, pts = scene
    c1, c2 = arr[0].center, arr[1].center
    mid, b = (c1 + c2) / 2, (c2 - c1)[0:3]
    generic = [q for q in pts if Matrix.from_rows([c1, c2, q]).rank() == 3
               and b.dot((q / q[3] - mid)[0:3]) != 0]
    pc = four_pose_candidates(arr[1], scene_correspondences(arr, generic))
    if generic:
        assert pc.unique is pc[0]
        assert all(not c.all_chiral for c in pc[1:])


def test_the_recover_pose_reproducer_points_on_the_baseline_are_chiral_for_every_candidate():
    """Issue 29's configuration: R a rotation about z, t = (0, 0, 1), X = (0, 0, 5), (0, 0, 6), (1, 2, 5).  The
    first two lie on the baseline (their images are the epipoles): every candidate accepts them, so only
    (1, 2, 5) decides — and it singles out (R, t), not (R, -t)."""
    A2 = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])
    pts = [Vector([0, 0, 5, 1]), Vector([0, 0, 6, 1]), Vector([1, 2, 5, 1])]
    pc = four_pose_candidates(A2, scene_correspondences(Arrangement([I0, A2]), pts))
    assert [c.chiral for c in pc] == [[True, True, True], [True, True, False], [True, True, False],
                                      [True, True, False]]
    assert pc.unique.name == "H_1" and pc.unique.t == Vector([0, 0, 1])
    assert [c.name for c in pc.chiral] == ["H_1"]
    baseline_only = four_pose_candidates(A2, scene_correspondences(Arrangement([I0, A2]), pts[:2]))
    assert len(baseline_only.chiral) == 4 and baseline_only.unique is None


def test_a_wrong_verdict_is_rejected_by_the_checker():
    A2 = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])
    p = [I0.project([1, 2, 5, 1]), A2.project([1, 2, 5, 1])]
    pc = four_pose_candidates(A2, [p])
    good, bad = pc[0].verdicts[0], pc[1].verdicts[0]
    assert good.inside and not bad.inside
    B2 = Arrangement([I0, pc[1].camera])
    assert check_chiral_answer(B2, p, bad)
    # the H_1 witness does not prove membership for H_2, and H_2's certificate does not prove non-membership for H_1
    assert not check_chiral_answer(B2, p, good)
    assert not check_chiral_answer(Arrangement([I0, pc[0].camera]), p, bad)
    assert not check_chiral_answer(B2, p, ChiralAnswer(True, preimage=good.preimage, lambdas=good.lambdas,
                                                       domain_witness=good.domain_witness))


def test_calibrated_pixels_give_the_same_verdicts_as_normalised_points():
    K = Matrix([[800, 0, 320], [0, 800, 240], [0, 0, 1]])
    A2 = Camera(hstack([Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 1]]), Vector([1, 0, 0])]))
    pts = [Vector([1, 2, 5, 1]), Vector([-1, 0, 3, 1]), Vector([2, -2, 9, 1]), Vector([0, 1, -4, 1])]
    norm = scene_correspondences(Arrangement([I0, A2]), pts)
    pix = [[K @ u for u in p] for p in norm]
    a, b = four_pose_candidates(A2, norm), four_pose_candidates(A2, pix, K=K)
    assert [c.chiral for c in a] == [c.chiral for c in b]
    assert a[0].chiral == [True, True, True, False]
    assert projectively_equal(b[0].camera.matrix.row(0), (K @ A2.matrix).row(0))


def test_affine_correspondences_are_accepted():
    A2 = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])
    pc = four_pose_candidates(A2, [[(0.2, 0.6), ("1/2", "-1/6")]])  # X = (1, 3, 5): x1 = (1/5, 3/5)
    # the doubles 0.2 and 0.6 are not 1/5 and 3/5, nor on the epipolar line through (0, 0) of direction (1, 3):
    # not in the joint image, for every candidate
    assert [c.chiral for c in pc] == [[False]] * 4
    assert all("not_in_J" in c.verdicts[0].certificate for c in pc)
    pc = four_pose_candidates(A2, [[("1/5", "3/5"), ("1/2", "-1/6")]])
    assert pc[0].chiral == [True]


def test_bad_inputs():
    with pytest.raises(CameraError, match="Euclidean"):
        four_pose_candidates(Camera([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 1]]), [])
    with pytest.raises(CameraError, match="t = 0"):
        four_pose_candidates(Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0]]), [])
    A2 = Camera([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 1]])
    with pytest.raises(ShapeError, match=r"correspondences\[0\]"):
        four_pose_candidates(A2, [[(0, 0)]])
    with pytest.raises(CameraError, match="invertible"):
        four_pose_candidates(A2, [], K=[[1, 0, 0], [0, 0, 0], [0, 0, 1]])
