"""The fast isotropic route of :func:`exactchiral.floating.eight_point.eight_point` ((2, N) / (9, N) layouts) against
the plain route it replaces (``_normalised``, ``design_matrix``, ``least_eigenvector``): the same values to float
rounding, on random data of sizes on both sides of 8, 9 and ``NORMAL_EQUATIONS_ABOVE``."""

import numpy as np
import pytest

from exactchiral.floating import eight_point as ep

SIZES = [8, 9, 10, 37, ep.NORMAL_EQUATIONS_ABOVE, ep.NORMAL_EQUATIONS_ABOVE + 1, 4000]


def noisy_matches(n: int, seed: int) -> tuple:
    """(u1, u2) as (N, 2) pixel arrays: N random scene points seen by two random cameras, 0.5 px noise."""
    rng = np.random.default_rng(seed)
    K = np.array([[800.0, 0.0, 320.0], [0.0, 800.0, 240.0], [0.0, 0.0, 1.0]])
    X = np.hstack([rng.normal(size=(n, 3)) + (0.0, 0.0, 10.0), np.ones((n, 1))])
    P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    a = rng.normal(size=3) * 0.2
    R = np.linalg.qr(np.eye(3) + np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]]))[0]
    P2 = K @ np.hstack([R, rng.normal(size=(3, 1))])
    u1, u2 = X @ P1.T, X @ P2.T
    u1, u2 = u1[:, :2] / u1[:, 2:], u2[:, :2] / u2[:, 2:]
    return u1 + rng.normal(0, 0.5, u1.shape), u2 + rng.normal(0, 0.5, u2.shape)


def plain_eight_point(u1, u2, stages=(1, 2)) -> np.ndarray:
    """The route of eight_point before the fast layouts: (N, 3) normalised rows, design_matrix, least_eigenvector."""
    p1, p2 = ep.pixels(u1), ep.pixels(u2)
    (T1, n1), (T2, n2) = ep._normalised(p1, "isotropic"), ep._normalised(p2, "isotropic")
    F = ep.linear_solution(n1, n2, True)
    if 2 not in stages:
        F = ep.denormalise(F, T1, T2)
    F = ep.closest_singular(F)
    if 2 in stages:
        F = ep.denormalise(F, T1, T2)
    return ep.unit(F)


def close(x, y, rel=1e-13) -> bool:
    x, y = np.asarray(x), np.asarray(y)
    return x.shape == y.shape and float(np.abs(x - y).max()) <= rel * max(1.0, float(np.abs(y).max()))


@pytest.mark.parametrize("n", [2, 3] + SIZES)
def test_isotropic_columns_are_the_transposed_isotropic_rows(n):
    u1, _ = noisy_matches(n, n)
    T, h = ep._isotropic(u1)
    Tc, d = ep._isotropic_columns(u1)
    assert d.shape == (2, n) and d.flags.c_contiguous
    assert close(Tc, T) and close(d, h[:, :2].T)
    assert close(Tc, ep.isotropic_transform(u1))
    # the defining properties of §2:3.4, independently of the plain route: centroid 0, mean distance sqrt 2
    assert np.abs(d.mean(axis=1)).max() < 1e-12
    assert abs(np.hypot(d[0], d[1]).mean() - np.sqrt(2.0)) < 1e-12


def test_isotropic_columns_reject_coincident_points_like_the_plain_route():
    x = np.tile([[3.0, 4.0]], (5, 1))
    with pytest.raises(ValueError, match="all points coincide"):
        ep._isotropic_columns(x)
    with pytest.raises(ValueError, match="all points coincide"):
        ep.eight_point(x, x + 1.0)


@pytest.mark.parametrize("n", [1, 7] + SIZES)
def test_design_columns_are_the_transposed_design_matrix(n):
    rng = np.random.default_rng(100 + n)
    x1, x2 = rng.normal(size=(2, n)) * 300, rng.normal(size=(2, n)) * 300
    At = ep._design_columns(x1, x2)
    A = ep.design_matrix(x1.T, x2.T)             # the broadcast formula, rows kron(u2_i, u1_i)
    assert At.shape == (9, n)
    assert np.array_equal(At, A.T)               # the same products of the same numbers: equal, not just close
    assert close(At @ At.T, A.T @ A)
    # one row by hand: kron((x', y', 1), (x, y, 1))
    u, v = np.append(x1[:, 0], 1.0), np.append(x2[:, 0], 1.0)
    assert np.array_equal(At[:, 0], np.kron(v, u))


@pytest.mark.parametrize("n", [7, 8, 9, 10, 50, ep.NORMAL_EQUATIONS_ABOVE, ep.NORMAL_EQUATIONS_ABOVE + 1, 3000])
def test_least_eigenvector_columns_is_the_plain_least_eigenvector(n):
    u1, u2 = noisy_matches(n, 200 + n)
    (_, d1), (_, d2) = ep._isotropic_columns(u1), ep._isotropic_columns(u2)
    At = ep._design_columns(d1, d2)
    f = ep._least_eigenvector_columns(At)
    g = ep.least_eigenvector(At.T, True)
    assert f.shape == (9,) and abs(np.linalg.norm(f) - 1.0) < 1e-12
    if n >= 8:   # a unique least eigenvector (generic data): the same up to sign
        assert min(np.abs(f - g).max(), np.abs(f + g).max()) < 1e-10
    else:        # N < 8: a null space of dimension >= 2; any unit vector of it
        assert np.linalg.norm(At.T @ f) < 1e-9 * np.linalg.norm(At)


@pytest.mark.parametrize("n", SIZES + [10000])
@pytest.mark.parametrize("stages", [(1, 2), (1,)])
def test_eight_point_fast_route_equals_the_plain_route(n, stages):
    u1, u2 = noisy_matches(n, 300 + n)
    F = ep.eight_point(u1, u2, stages=stages)
    G = plain_eight_point(u1, u2, stages)
    assert close(F, G, 1e-10), np.abs(F - G).max()
    if n > 8:
        assert np.linalg.matrix_rank(F, tol=1e-12) == 2


def test_eight_point_fast_route_reads_homogeneous_rows_as_pixels():
    u1, u2 = noisy_matches(200, 7)
    w = np.random.default_rng(8).uniform(0.5, 3.0, size=(200, 1))
    h1, h2 = np.hstack([u1, np.ones((200, 1))]) * w, np.hstack([u2, np.ones((200, 1))]) * -w
    assert close(ep.eight_point(h1, h2), plain_eight_point(u1, u2), 1e-10)


def test_eight_point_fast_route_rejects_unequal_point_counts():
    u1, u2 = noisy_matches(20, 9)
    with pytest.raises(ValueError, match="20 points in image 1 against 19 in image 2"):
        ep.eight_point(u1, u2[:19])


def test_other_normalisations_keep_the_plain_route():
    u1, u2 = noisy_matches(500, 10)
    T1, T2 = ep.nonisotropic_transform(u1), ep.nonisotropic_transform(u2)
    n1, n2 = ep.homogeneous(u1) @ T1.T, ep.homogeneous(u2) @ T2.T
    G = ep.unit(ep.denormalise(ep.closest_singular(ep.linear_solution(n1, n2, True)), T1, T2))
    assert close(ep.eight_point(u1, u2, normalisation="non-isotropic"), G, 1e-10)
    assert close(ep.eight_point(u1, u2, normalisation=None),
                 ep.unit(ep.closest_singular(ep.linear_solution(u1, u2))), 1e-10)
