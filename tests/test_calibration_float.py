"""The float side of the calibration layer: the numpy mirror agrees with the exact answers, the report's float
routes recover planted calibrations, the scipy problems converge from good starts, the experiment setups are what
their docstrings say."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from exactchiral.calibration import absolute_conic as ac
from exactchiral.calibration import experiments as ex
from exactchiral.calibration import floating as fl
from exactchiral.calibration import focal_lengths as fo
from exactchiral.calibration import optimise as opt
from exactchiral.calibration import scenes
from exactchiral.floating.tensors import fundamental_matrix as ffund
from exactchiral.numbers import identity
from exactchiral.tensors import fundamental_matrix

needs_scipy = pytest.mark.skipif(not opt.available(), reason="scipy not installed")


def test_float_cholesky_matches_exact():
    K = scenes.calibration_matrix(7, 5, 1, 2, -3)
    Kf = fl.calibration_from_diac(ac.diac(K).to_numpy())
    assert np.allclose(Kf, K.to_numpy())
    assert fl.calibration_from_diac(np.array([[1.0, 2, 0], [2, 1, 0], [0, 0, 1]])) is None


def test_float_focal_lengths_match_exact_on_exact_F():
    R = scenes.cayley([fmpq(1, 3), fmpq(1, 2), fmpq(-1, 5)])
    A = scenes.euclidean_camera(scenes.calibration_matrix(400, 400, 0, 10, -5), identity(3), [0, 0, 0])
    B = scenes.euclidean_camera(scenes.calibration_matrix(550, 550, 0, 3, 8), R, [3, fmpq(1, 2), 1])
    F = fundamental_matrix(A, B)
    ex_ = fo.focal_lengths(F, (10, -5), (3, 8))
    f = fl.focal_lengths(F.to_numpy(), (10, -5), (3, 8))
    assert np.isclose(f["f1_squared"], float(ex_.f1_squared)) and np.isclose(f["f2_squared"], float(ex_.f2_squared))


def test_kruppa_svd_ratios_equal_for_true_C_only():
    K = np.array([[500.0, 3, 20], [0, 480, -10], [0, 0, 1]])
    R = fl.rodrigues([0.2, -0.3, 0.1])
    P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = K @ np.hstack([R, np.array([[1.0], [0.2], [0.3]])])
    F = ffund(P1, P2)
    r = fl.kruppa_svd_ratios(F, K @ K.T)
    assert np.ptp(r) / abs(r).max() < 1e-8
    r2 = fl.kruppa_svd_ratios(F, np.diag([1e5, 2e5, 1.0]))
    assert np.ptp(r2) / abs(r2).max() > 1e-3
    A, Ap, rr, ss = fl.svd_factorisation(F)
    assert np.allclose(Ap.T @ fl.E_SPECIAL @ A, F)


@pytest.mark.parametrize("axis,constraint", [((0.2, 1, 0.1), "zero-skew"), ((0.2, 1, 0.1), "square-pixels"),
                                             ((0, 1, 0), "square-pixels")])
def test_two_view_six_step_algorithm(axis, constraint):
    K = np.array([[1000.0, 0, 20], [0, 1000.0, 30], [0, 0, 1]])
    R = fl.rodrigues(np.radians(19.29) * np.array(axis) / np.linalg.norm(axis))
    res = fl.two_view_calibration(K @ R @ np.linalg.inv(K), constraint)
    assert np.allclose(res["K"], K, rtol=1e-6, atol=1e-5) and abs(res["angle"] - 19.29) < 1e-8


def test_printed_square_pixel_quadratic_gives_a_wrong_K():
    K = np.array([[1000.0, 0, 20], [0, 1000.0, 30], [0, 0, 1]])
    R = fl.rodrigues(np.radians(19.29) * np.array([0.2, 1, 0.1]) / np.linalg.norm([0.2, 1, 0.1]))
    res = fl.two_view_calibration(K @ R @ np.linalg.inv(K), "square-pixels", printed_quadratic=True)
    assert res["K"] is None or abs(res["K"][0, 0] - res["K"][1, 1]) > 1


def test_rq_and_horn():
    M = np.array([[3.0, 1, 2], [0.5, 4, 1], [1, -1, 2]])
    K, R = fl.rq(M)
    assert np.allclose(K @ R, M) and np.allclose(np.tril(K, -1), 0) and np.all(np.diag(K) > 0)
    X = np.random.default_rng(0).normal(size=(10, 3))
    Rt = fl.rodrigues([0.3, -0.2, 0.5])
    s, R2, t = fl.horn_alignment(X, 2.5 * X @ Rt.T + [1, 2, 3])
    assert np.isclose(s, 2.5) and np.allclose(R2, Rt) and np.allclose(t, [1, 2, 3])


def test_focal_experiment_is_exact_without_noise_and_alpha_is_as_asked():
    rng = np.random.default_rng(1)
    sc = ex.focal_scene(rng, 39)
    assert np.allclose(sc["alpha"], 39, atol=1e-6)
    r = ex.focal_run(sc, 0.0, rng)
    assert r["success"] and abs(r["f1"] - 400) < 1e-6 and r["rms3d"] < 1e-8


def test_rotating_experiment_noise_free_is_exact():
    rng = np.random.default_rng(2)
    sc = ex.rotating_scene(rng, 3, 10, n_points=30)
    assert all(len(p) >= 2 for p in sc["images"])
    r = ex.rotating_run(sc, 0.0, rng=rng, lm=False, refine=False)
    assert np.allclose(r["K_choleski"], np.diag([1000.0, 1000, 1]), atol=1e-6)


@needs_scipy
def test_upgrade_lm_converges_from_nearby_and_residual_is_zero_at_truth():
    rng = np.random.default_rng(5)
    sc = ex.upgrade_scene(rng, 4, 20, ex.TABLE_6_2_K)
    K, v = sc["K"], np.array([3e-4, -2e-4, 1e-4])
    H = np.linalg.inv(np.block([[K, np.zeros((3, 1))], [-(v @ K)[None, :], np.ones((1, 1))]]))
    cams = [P @ H for P in sc["cameras"]]
    assert np.abs(opt.upgrade_residuals(np.concatenate([opt.k_params(K), v]), cams)).max() < 1e-9
    fit = opt.upgrade_lm(cams, K @ np.diag([1.02, 0.99, 1]), v * 1.05)
    assert np.allclose(fit["K"], K, rtol=1e-6, atol=1e-4)


@needs_scipy
def test_refinements_lower_the_image_error():
    rng = np.random.default_rng(3)
    sc = ex.rotating_scene(rng, 3, 10, n_points=30)
    imgs = [{j: uv + 0.5 * rng.normal(size=2) for j, uv in p.items()} for p in sc["images"]]
    ref = opt.refine_homographies(imgs, ex.chained_homographies(imgs, 3))
    assert ref["rms"] < ref["initial_rms"]
    C, K = fl.calibrate_from_conjugates(ref["P"][1:])
    Rs = [np.eye(3)] + [ex._nearest_rotation(np.linalg.inv(K) @ fl.unit_determinant(P) @ K) for P in ref["P"][1:]]
    lm = opt.refine_rotating(imgs, K, Rs)
    assert lm["rms"] <= ref["rms"] * 1.05


@needs_scipy
def test_upgrade_pipeline_noise_free_recovers_K():
    rng = np.random.default_rng(0)
    sc = ex.upgrade_scene(rng, 3, 15, ex.TABLE_6_2_K)
    r = ex.upgrade_run(sc, 0.0, rng, n_candidates=2)
    assert r["ok"] and np.allclose(r["K5"], ex.TABLE_6_2_K, rtol=1e-5, atol=1e-3) and r["delta1"] < 1e-6
