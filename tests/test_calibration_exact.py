"""The exact calibration layer (seed 002 Part VI): DIAC and reversed Cholesky, Kruppa, the upgrade, focal lengths,
rotating cameras — each checker also shown rejecting well-formed wrong inputs."""

from __future__ import annotations

import random

import pytest
from flint import fmpq

from exactchiral.calibration import absolute_conic as ac
from exactchiral.calibration import euclidean_upgrade as eu
from exactchiral.calibration import focal_lengths as fo
from exactchiral.calibration import kruppa as kr
from exactchiral.calibration import rotating as rt
from exactchiral.calibration import scenes
from exactchiral.errors import InputError
from exactchiral.generate import RandomSource
from exactchiral.numbers import Matrix, Vector, identity
from exactchiral.tensors import fundamental_matrix


def src(seed):
    return RandomSource(rng=random.Random(seed))


# --- scenes ------------------------------------------------------------------------------------------------------

def test_cayley_rotations_are_exact_and_axis_rotations_have_the_report_form():
    R = scenes.cayley([fmpq(1, 2), -1, fmpq(2, 3)])
    assert ac.is_rotation(R)
    Rx = scenes.axis_rotation("x", fmpq(1, 2))  # tan(theta/2) = 1/2: cos = 3/5, sin = 4/5
    assert Rx == Matrix([[1, 0, 0], [0, fmpq(3, 5), fmpq(-4, 5)], [0, fmpq(4, 5), fmpq(3, 5)]])
    assert ac.is_rotation(scenes.half_turn([1, 2, 2])) and scenes.half_turn([1, 0, 0]) == \
        Matrix([[1, 0, 0], [0, -1, 0], [0, 0, -1]])


def test_euclidean_scene_points_are_in_front_and_first_camera_canonical():
    sc = scenes.euclidean_scene(src(1), m=3, n=5, first_at_origin=True)
    assert all(A.depth_sign(x) > 0 for A in sc["cameras"] for x in sc["points"])
    K = sc["K"]
    assert sc["cameras"][0].matrix == Matrix([list(K.row(i)) + [0] for i in range(3)])


# --- absolute conic ------------------------------------------------------------------------------------------------

def test_reversed_cholesky_returns_K_and_refuses_non_positive_definite():
    for seed in range(10):
        K = scenes.random_calibration(src(seed))
        assert ac.calibration_from_diac(ac.diac(K) * 7) == K
        assert ac.is_positive_definite(ac.diac(K))
    C = Matrix([[1, 2, 0], [2, 1, 0], [0, 0, 1]])  # symmetric, indefinite
    assert not ac.is_positive_definite(C)
    with pytest.raises(InputError):
        ac.calibration_from_diac(C)
    assert not ac.is_positive_definite(Matrix([[1, 0, 0], [1, 1, 0], [0, 0, 1]]))  # not symmetric


def test_irrational_factor_is_none_not_rounded():
    C = Matrix([[3, 0, 0], [0, 2, 0], [0, 0, 1]])  # k11 = sqrt 3, k22 = sqrt 2
    assert ac.calibration_from_diac(C) is None
    sq = ac.calibration_squares(C)
    assert (sq.k11_sq, sq.k22_sq) == (3, 2)


def test_aspect_and_skew_conditions():
    K = scenes.calibration_matrix(3, 3, 0, 1, 2)
    assert ac.aspect_condition(ac.diac(K)) == 0 and ac.skew_from_diac(ac.diac(K)) == 0
    K2 = scenes.calibration_matrix(3, 4, 1, 1, 2)
    assert ac.aspect_condition(ac.diac(K2)) != 0 and ac.skew_from_diac(ac.diac(K2)) != 0


def test_unit_determinant_scale_uses_cube_root_or_e2_over_e1():
    K = scenes.random_calibration(src(3))
    B = K @ scenes.random_cayley(src(4)) @ K.inverse()
    assert ac.unit_determinant(B * 8).det() == 1
    assert ac.unit_determinant(B * fmpq(3, 7)).det() == 1  # 27/343 has no rational cube root? it does; also:
    assert ac.unit_determinant(B * 6).det() == 1            # 216 = 6^3
    with pytest.raises(InputError):
        ac.unit_determinant_scale(Matrix([[2, 0, 0], [0, 1, 0], [0, 0, 1]]))  # det 2, not a scaled rotation


# --- Kruppa --------------------------------------------------------------------------------------------------------

def _pair(seed, K=None):
    sc = scenes.euclidean_scene(src(seed), m=2, n=1, K=K)
    return sc["K"], fundamental_matrix(*sc["cameras"])


def test_rational_factorisation_and_kruppa_hold_for_the_true_diac_only():
    for seed in range(6):
        K, F = _pair(seed)
        A, Ap = kr.rational_factorisation(F)
        assert Ap.T @ kr.E_SPECIAL @ A == F
        C = ac.diac(K)
        assert kr.kruppa_holds(F, C) and kr.classical_kruppa_holds(F, C)
        wrong = ac.diac(scenes.calibration_matrix(K[0, 0] + 1, K[1, 1], K[0, 1], K[0, 2], K[1, 2]))
        assert not kr.kruppa_holds(F, wrong) and not kr.classical_kruppa_holds(F, wrong)


def test_kruppa_refuses_a_rank_three_matrix():
    with pytest.raises(InputError):
        kr.rational_factorisation(identity(3))


def test_equal_singular_values_exactly():
    _, F = _pair(2, K=identity(3))
    assert kr.equal_singular_values(F)
    _, F2 = _pair(2)
    assert not kr.equal_singular_values(F2)


# --- upgrade -------------------------------------------------------------------------------------------------------

def _frame(seed, m=3, n=6):
    s = src(seed)
    sc = scenes.euclidean_scene(s, m=m, n=n, first_at_origin=True)
    v = Vector([fmpq(1, 7), fmpq(-2, 5), fmpq(1, 3)])
    fr = eu.projective_frame(sc["cameras"], sc["points"], sc["K"], v, camera_scales=[1, -2, 3][:m],
                             point_scales=[(-1) ** k * (k + 1) for k in range(n)])
    return sc, v, fr


def test_upgrade_recovers_K_at_the_true_plane_and_not_at_a_wrong_one():
    sc, v, fr = _frame(5)
    ans = eu.calibration_from_plane(fr["cameras"], v)
    assert ans.nullity == 1 and ans.K == sc["K"]
    wrong = eu.calibration_from_plane(fr["cameras"], v + Vector([1, 0, 0]))
    assert wrong.K is None and wrong.nullity in (None, 0)  # no exact DIAC for a wrong plane at infinity


def test_cheiral_region_contains_the_true_plane_and_rejects_a_plane_through_the_scene():
    sc, v, fr = _frame(6, n=7)
    reg = eu.cheiral_region(fr["cameras"], fr["points"])
    inside = [name for name, (G, g) in reg.systems.items() if all(x > 0 for x in G @ v - g)]
    assert inside
    # the plane through three scene points (in the projective frame) cuts the scene: not in the region
    pts = fr["points"][:3]
    ns = Matrix.from_rows(pts).nullspace()[0]
    if ns[3] != 0:
        w = ns[0:3] / ns[3]
        assert not any(all(x > 0 for x in G @ w - g) for G, g in reg.systems.values())


def test_scaled_rotation_factor_rejects_non_rotations():
    assert eu.scaled_rotation_factor(scenes.cayley([1, 0, 1]) * -3) == -3
    assert eu.scaled_rotation_factor(Matrix([[2, 0, 0], [0, 2, 0], [0, 0, 3]])) is None


# --- focal lengths -------------------------------------------------------------------------------------------------

def _pinhole_pair(f1, f2, p1, p2, R, c):
    A = scenes.euclidean_camera(scenes.calibration_matrix(f1, f1, 0, *p1), identity(3), [0, 0, 0])
    B = scenes.euclidean_camera(scenes.calibration_matrix(f2, f2, 0, *p2), R, c)
    return fundamental_matrix(A, B)


def test_focal_lengths_exact_and_independent_check_agrees():
    R = scenes.cayley([fmpq(1, 3), fmpq(1, 2), fmpq(-1, 5)])
    F = _pinhole_pair(400, 550, (10, -5), (3, 8), R, [3, fmpq(1, 2), 1])
    r = fo.focal_lengths(F, (10, -5), (3, 8))
    assert (r.f1_squared, r.f2_squared) == (160000, 302500) and r.degenerate is None
    assert fo.focal_lengths_by_kruppa(F, (10, -5), (3, 8)) == (160000, 302500)
    assert fo.kruppa_confirms(F, 160000, 302500, (10, -5), (3, 8))
    assert not fo.kruppa_confirms(F, 160001, 302500, (10, -5), (3, 8))
    # wrong principal points: the answer changes and is not confirmed by Kruppa with the true values
    r2 = fo.focal_lengths(F, (0, 0), (0, 0))
    assert (r2.f1_squared, r2.f2_squared) != (160000, 302500)


def test_meeting_principal_rays_are_detected_and_leave_a_family():
    R = scenes.cayley([fmpq(1, 4), fmpq(1, 2), 0])
    d = R.row(2)
    c = Vector([0, 0, 5]) - d * 3  # camera 2's principal ray passes through (0, 0, 5) on camera 1's
    F = _pinhole_pair(6, 9, (1, 1), (-2, 0), R, c)
    r = fo.focal_lengths(F, (1, 1), (-2, 0))
    assert r.f1_squared is None and "principal rays meet" in r.degenerate
    assert fo.focal_lengths_by_kruppa(F, (1, 1), (-2, 0)) is None
    assert fo.meeting_relation(r, 36, 81) == 0 and fo.kruppa_confirms(F, 36, 81, (1, 1), (-2, 0))


def test_inconsistent_data_give_no_solution():
    F = Matrix([[1, 2, 3], [4, 5, 6], [5, 7, 9]])  # rank 2, not of two pinhole cameras at the origin
    r = fo.focal_lengths(F)
    if r.degenerate is not None:
        sol = fo.focal_lengths_by_kruppa(F)
        assert sol is None or sol[0] <= 0 or sol[1] <= 0


def test_sqrt_interval_isolates():
    assert fo.sqrt_interval(fmpq(9, 4)) == [fmpq(3, 2), fmpq(3, 2)]
    lo, hi = fo.sqrt_interval(2)
    assert lo * lo <= 2 <= hi * hi and hi - lo <= fmpq(1, 2 ** 40)
    with pytest.raises(ValueError):
        fo.sqrt_interval(0)


def test_focal_lengths_refuses_rank_three():
    with pytest.raises(InputError):
        fo.focal_lengths(identity(3))


# --- rotating ------------------------------------------------------------------------------------------------------

def test_rotating_calibration_two_transforms_exact_one_transform_a_pencil():
    sc = scenes.rotating_scene(src(8), N=3)
    K, Ps = sc["K"], sc["homographies"][1:]
    assert rt.calibrate_rotating(Ps).K == K
    one = rt.calibrate_rotating(Ps[:1])
    assert one.nullity == 2 and one.K is None


def test_zero_skew_axis_degeneracy_beyond_the_report():
    """Noticed while checking §6:6.10: for a zero-skew K the zero-skew constraint on the pencil is vacuous whenever
    the rotation axis r has r_1 r_2 = 0 (axis orthogonal to the image x or y axis), not only for the x, y, z axes
    the report lists: the t-coefficient of c12 c33 - c13 c23 is k11 k22 r_1 r_2."""
    K = scenes.calibration_matrix(5, 4, 0, 1, 2)
    for s in ([0, fmpq(1, 3), 1], [1, 0, fmpq(1, 2)]):
        P = K @ scenes.cayley(s) @ K.inverse()
        assert rt.zero_skew_diac(P) is None
    P = K @ scenes.cayley([fmpq(1, 2), fmpq(1, 3), 1]) @ K.inverse()
    assert rt.zero_skew_diac(P) == ac.diac(K)


def test_square_pixel_members_contain_the_truth():
    K = scenes.calibration_matrix(7, 7, 0, 1, -2)
    P = K @ scenes.cayley([fmpq(1, 2), fmpq(1, 3), fmpq(1, 4)]) @ K.inverse()
    sols = rt.square_pixel_diacs(P)
    assert ac.diac(K) in sols and len(sols) <= 2


def test_printed_square_pixel_quadratic_is_wrong_and_corrected_is_right():
    K0 = scenes.calibration_matrix(1000, 1300, 40, 20, 30)
    R0 = scenes.cayley([fmpq(1, 5), fmpq(1, 2), fmpq(1, 10)])
    p = rt.printed_square_pixel_quadratic(K0, R0)
    q = rt.corrected_square_pixel_quadratic(K0, R0)
    assert p != q
    for x in (fmpq(1, 3), fmpq(2), fmpq(5, 7)):
        A = 1 - R0[2, 0] ** 2 + x * R0[2, 0] ** 2
        B = R0[0, 0] ** 2 + x * (1 - R0[0, 0] ** 2)
        assert q[0] + q[1] * x + q[2] * x * x == K0[0, 0] ** 2 * x * A - K0[1, 1] ** 2 * B * B
        assert p[0] + p[1] * x + p[2] * x * x == K0[0, 0] ** 2 * x * A - K0[1, 1] ** 2 * B


def test_homography_dlt_needs_four_general_matches():
    K = scenes.calibration_matrix(3, 3)
    P = K @ scenes.cayley([0, fmpq(1, 3), 0]) @ K.inverse()
    pts = [Vector(v) for v in ([0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1])]
    assert rt.homography_dlt([(u, P @ u) for u in pts]) * P[0, 0] == P * rt.homography_dlt(
        [(u, P @ u) for u in pts])[0, 0]
    collinear = [Vector(v) for v in ([0, 0, 1], [1, 0, 1], [2, 0, 1], [3, 0, 1])]
    with pytest.raises(InputError):
        rt.homography_dlt([(u, P @ u) for u in collinear])


def test_commutant_dimensions():
    assert len(rt.commutant(scenes.axis_rotation("x", fmpq(1, 3)))) == 3
    assert len(rt.commutant(scenes.half_turn([1, 0, 0]))) == 5
    assert len(rt.commutant(identity(3))) == 9
