"""The float three-view algorithm of seed 002 §5:2.8 (exactchiral.floating.three_view), issue 27."""

from __future__ import annotations

import numpy as np
import pytest

from exactchiral.claims.hartley_mundy.part5._scenes import house_scene, synthetic_scene
from exactchiral.floating import three_view as tv
from exactchiral.floating.three_view import _derivatives, _jacobian, _residuals


@pytest.fixture(scope="module")
def scene():
    return synthetic_scene(3, n_points=7, n_lines=6)


def test_zero_noise_reconstruction(scene):
    pts, segs = scene.pixels()
    for kind in ("9", "4", "householder"):
        rec = tv.reconstruct_linear(pts, segs, kind=kind, triangulation="linear")
        assert rec.point_rms < 1e-6 and rec.line_rms < 1e-6
    T = rec.tensor
    # the float T is a trifocal tensor of the normalised cameras: it satisfies the point equations
    Ns = rec.transforms
    u = [Ns[v] @ np.append(pts[0, v], 1.0) for v in range(3)]
    assert np.abs(tv.point_equations(*u, kind="9") @ T.ravel()).max() < 1e-8


def test_house_scene_is_inside_and_sized():
    sc = house_scene(0)
    pts, segs = sc.pixels()
    assert pts.shape == (13, 3, 2) and segs.shape == (15, 3, 2, 2) and sc.inside()
    assert pts[..., 0].max() <= 640 and pts[..., 1].max() <= 480


def test_jacobian_matches_finite_differences(scene):
    pts, segs = scene.pixels()
    rng = np.random.default_rng(1)
    p, s = pts + rng.normal(0, 2, pts.shape), segs + rng.normal(0, 2, segs.shape)
    rec = tv.reconstruct_linear(p, s, triangulation="linear")
    Ninv = [np.linalg.inv(N) for N in rec.transforms]
    x0 = np.concatenate([rec.normalised_cameras[1].ravel(), rec.normalised_cameras[2].ravel(), rec.points.ravel(),
                         rec.lines.ravel()])
    args = (len(p), len(s), Ninv, p, s)
    J = _jacobian(x0, *args)
    h = 1e-6
    Jf = np.stack([(_residuals(x0 + h * e, *args) - _residuals(x0 - h * e, *args)) / (2 * h)
                   for e in np.eye(len(x0))], axis=1)
    assert np.abs(J - Jf).max() < 1e-4 * max(1.0, np.abs(J).max())


def test_refinement_lowers_the_error_and_triangulation_helps(scene):
    pts, segs = scene.pixels()
    rng = np.random.default_rng(2)
    p, s = pts + rng.normal(0, 3, pts.shape), segs + rng.normal(0, 3, segs.shape)
    lin_lin = tv.reconstruct_linear(p, s, triangulation="linear")
    lin = tv.reconstruct_linear(p, s)
    ref = tv.refine(lin, p, s)

    def cost(r):
        return 3 * len(p) * r.point_rms ** 2 + 6 * len(s) * r.line_rms ** 2
    assert cost(lin) <= cost(lin_lin) * (1 + 1e-9)
    assert cost(ref) <= cost(lin) * (1 + 1e-9)
    assert ref.point_rms < 3 * np.sqrt(2) and ref.line_rms < 3


def test_refinement_without_scipy(scene, monkeypatch):
    monkeypatch.setenv("EXACTCHIRAL_HIDE_OPTIONAL", "scipy")
    pts, segs = scene.pixels()
    rec = tv.reconstruct_linear(pts, segs)          # falls back to linear triangulation
    assert tv.refine(rec, pts, segs) is None
    assert rec.point_rms < 1e-6


def test_householder_and_lines():
    u = np.array([3.0, -2.0, 7.0])
    H = tv.householder(u)
    assert np.allclose(H @ H.T, np.eye(3)) and np.allclose((u / np.linalg.norm(u)) @ H, [0, 0, 1])
    L = tv.householder_lines(u)
    assert np.allclose(L.T @ L, np.eye(2)) and np.allclose(u @ L, 0)
    assert np.allclose(tv.householder(np.array([0, 0, 2.0])), np.eye(3))
    A = tv.point_equations(u, np.array([1.0, 2, 1]), np.array([-1.0, 0.5, 1]), kind="householder")
    assert np.allclose(A @ A.T, (u @ u) * np.eye(4))
    C = tv.lines_through_point(u)
    assert np.allclose(u @ C, 0) and np.allclose(C, -C.T)
    with pytest.raises(ValueError):
        tv.point_equations(u, u, u, kind="5")
    with pytest.raises(ValueError):
        tv.reconstruct_linear(np.zeros((7, 3, 2)), np.zeros((0, 3, 2, 2)), triangulation="best")


def test_normalising_transform():
    xy = np.array([[10.0, 20], [30, 40], [50, 10], [0, 0]])
    N = tv.normalising_transform(xy)
    h = (N @ tv.homogeneous(xy).T).T
    assert np.allclose(h[:, :2].mean(axis=0), 0) and np.isclose(np.linalg.norm(h[:, :2], axis=1).mean(), np.sqrt(2))


def test_derivative_blocks_shapes(scene):
    pts, segs = scene.pixels()
    rec = tv.reconstruct_linear(pts, segs, triangulation="linear")
    Ninv = [np.linalg.inv(N) for N in rec.transforms]
    x0 = np.concatenate([rec.normalised_cameras[1].ravel(), rec.normalised_cameras[2].ravel(), rec.points.ravel(),
                         rec.lines.ravel()])
    (cp, dX), (cl, d1, d2) = _derivatives(x0, len(pts), len(segs), Ninv, pts, segs)
    assert cp.shape == (7, 3, 2, 24) and dX.shape == (7, 3, 2, 4) and cl.shape == (6, 3, 2, 24)
    assert np.all(cp[:, 0] == 0) and np.all(cl[:, 0] == 0)       # view 1 is [I | 0], fixed
