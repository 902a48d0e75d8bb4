"""Property tests of OpenCV's ``cv2.findFundamentalMat`` (FM_8POINT, FM_7POINT) on exact data.

The scenes are exact and their images exact doubles, so the data satisfy x2^T F x1 = 0 exactly for the true F (seed
002 (5.19), ``fundamental_matrix``), and the exact solvers of seed 002 §2:3 decide what the data determine:
``solve_linear`` (the rank of the 8-point equation matrix, with its certificate) and ``seven_point`` (the real roots
of the cubic det(F1 + x F2), isolated exactly).

Finding (a strict xfail below): OpenCV 4.14's ``findFundamentalMat`` rounds the points to float32 before it
estimates (its answer for double points is bit for bit its answer for the same points rounded to float32: asserted
on every example below), so on exact double data its F is off by ~ u_32 kappa (u_32 = 2^-24, kappa = the condition
number of the normalised equation matrix) where an SVD in double reaches ~ u kappa: 1.1e-7 instead of ~1e-15 on a
well-conditioned configuration (kappa = 29).  Its 8-point solver also works from the 9 x 9 normal equations A^T A
(``run8Point``), whose error in double would be ~ N u kappa^2.  The property test asserts the bound OpenCV does
meet, 10 (u_32 kappa + N u kappa^2) (the largest ratio seen over 200 drawn scenes is 0.21; vacuous beyond
kappa ~ 10^6).
"""

import numpy as np
import pytest
from hypothesis import given, settings

from exactchiral import strategies as xst
from exactchiral.estimation.linear_fundamental import solve_linear
from exactchiral.estimation.seven_point import seven_point
from exactchiral.floating import eight_point as ep
from exactchiral.geometry import Arrangement, Camera
from exactchiral.interop import correspondences, project_to_cv, to_cv_matrix
from exactchiral.numbers import Matrix, Vector
from exactchiral.tensors import fundamental_matrix

import cv2  # noqa: E402  (the test extra installs OpenCV 4.14: a missing cv2 is a failure, not a skip)

SUITE = settings(max_examples=60, deadline=None, derandomize=True)
ANY_KIND = xst.euclidean_arrangements(kind=None)
U = 2.0 ** -53
U32 = 2.0 ** -24


def exact_images(arr, pts):
    return [project_to_cv(A, pts, require_exact=True) for A in arr]


def kappa(x1, x2) -> float:
    """sigma_1 / sigma_8 of the isotropically normalised 8-point equation matrix (seed 002 §2:3.4)."""
    h1 = ep.homogeneous(x1) @ ep.isotropic_transform(x1).T
    h2 = ep.homogeneous(x2) @ ep.isotropic_transform(x2).T
    s = np.linalg.svd(ep.design_matrix(h1, h2), compute_uv=False)
    return float(s[0] / s[7])


def proportional(M: Matrix, N: Matrix) -> bool:
    return Matrix.from_rows([Vector(M.entries()), Vector(N.entries())]).rank() == 1


@SUITE
@given(xst.scenes(min_n=8, max_n=16, exact_doubles=True, arrangements=ANY_KIND))
def test_eight_points_recover_the_exact_fundamental_matrix(scene):
    arr, pts = scene
    x1, x2 = exact_images(arr, pts)
    F = fundamental_matrix(arr[0], arr[1])
    sol = solve_linear(correspondences(x1, x2))
    if sol.rank != 8:  # a critical configuration: the data do not determine F
        return
    assert proportional(sol.basis[0], F)  # the data determine F exactly, and it is the true one
    Fc, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
    assert Fc is not None and Fc.shape == (3, 3)
    Fc32, _ = cv2.findFundamentalMat(x1.astype(np.float32), x2.astype(np.float32), cv2.FM_8POINT)
    assert np.array_equal(Fc, Fc32)  # what OpenCV solves is the float32 rounding of the data
    k = kappa(x1, x2)
    assert ep.projective_distance(Fc, to_cv_matrix(F)) <= 10 * (U32 * k + len(pts) * U * k * k)
    assert abs(np.linalg.det(Fc / np.linalg.norm(Fc))) < 1e-12  # rank 2 enforced


@SUITE
@given(xst.scenes(n=7, exact_doubles=True, arrangements=ANY_KIND))
def test_seven_points_give_every_real_root_of_the_cubic_once(scene):
    """FM_7POINT returns one F per real root of det(F1 + x F2) = 0 (stacked 3 x 3 blocks); the exact root count
    decides how many, and each OpenCV solution snaps to a different exact one."""
    arr, pts = scene
    x1, x2 = exact_images(arr, pts)
    corr = correspondences(x1, x2)
    if solve_linear(corr).rank != 7:
        return
    pencil = seven_point(corr)
    exact = [to_cv_matrix(pencil.member((r.interval[0] + r.interval[1]) / 2)) for r in pencil.roots]
    exact += [to_cv_matrix(pencil.F2)] if pencil.at_infinity else []
    Fc, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_7POINT)
    got = [] if Fc is None else [Fc[3 * i:3 * i + 3] for i in range(Fc.shape[0] // 3)]
    assert len(got) == len(exact)
    nearest = [min(range(len(exact)), key=lambda j: ep.projective_distance(G, exact[j])) for G in got]
    assert sorted(nearest) == list(range(len(exact)))


# a counterexample drawn by hypothesis (scenes(n=8, exact_doubles=True), kappa < 60): 8 exact points in front of
# both cameras, well conditioned (kappa = 29.1), whose images are exact doubles
SHRUNK_CAMERA = Camera([["-5/21", "-20/21", "-4/21", "4/7"], ["-4/21", "5/21", "-20/21", "20/7"],
                        ["20/21", "-4/21", "-5/21", "31/14"]])
SHRUNK_POINTS = [Vector(v + ["1"]) for v in (
    ["251260094928889/12722043793748", "-58839378490725/25444087587496", "70368744177664/3180510948437"],
    ["4847889780033495/165386425545488", "5633475307591885/165386425545488", "228698418577408/10336651596593"],
    ["176253827984373/47797626136670", "418229401330743/191190504546680", "89620589051904/23898813068335"],
    ["3715552509952/837308175033", "-7256665652121/2232821800088", "3715552509952/837308175033"],
    ["122871833128529/13943362591384", "67318416599855/3485840647846", "35184372088832/1742920323923"],
    ["282596195248595/188397640123048", "44155655946240/23549705015381", "29437103964160/23549705015381"],
    ["4370267930923515/592579258362704", "1703664184070505/592579258362704", "527765581332480/37036203647669"],
    ["92543465238537/92538399885940", "348839353119/223253075720", "211106232532992/23134599971485"])]
SHRUNK = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]), SHRUNK_CAMERA])


def test_the_configuration_determines_f_and_an_svd_in_double_recovers_it():
    """The control for the xfail below: the data are exact doubles, determine F (rank 8), the configuration is
    well conditioned, and the SVD 8-point in double (exactchiral.floating.eight_point, isotropic normalisation)
    meets the backward-stable bound 100 u kappa; OpenCV's answer is the one for the float32-rounded points."""
    x1, x2 = exact_images(SHRUNK, SHRUNK_POINTS)
    F = fundamental_matrix(*SHRUNK)
    sol = solve_linear(correspondences(x1, x2))
    assert sol.rank == 8 and proportional(sol.basis[0], F)
    k = kappa(x1, x2)
    assert 10 < k < 100
    assert ep.projective_distance(ep.eight_point(x1, x2, "isotropic"), to_cv_matrix(F)) <= 100 * U * k
    Fc, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
    Fc32, _ = cv2.findFundamentalMat(x1.astype(np.float32), x2.astype(np.float32), cv2.FM_8POINT)
    assert np.array_equal(Fc, Fc32)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="OpenCV 4.14 findFundamentalMat rounds double points to float32: F off by 1.1e-7 on exact "
                          "double data with kappa = 29 (an SVD in double: below 100 u kappa = 3.2e-13)")
def test_regression_eight_point_accuracy_on_exact_double_data():
    x1, x2 = exact_images(SHRUNK, SHRUNK_POINTS)
    Fc, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
    assert ep.projective_distance(Fc, to_cv_matrix(fundamental_matrix(*SHRUNK))) <= 100 * U * kappa(x1, x2)
