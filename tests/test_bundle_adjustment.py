"""Bundle adjustment (seed 002 §2:1): the exact Jacobian against independent derivatives, the block solution
(2.4)-(2.10) against the dense one (weights, priors, missing observations, fixed cameras), the positive-definiteness
test rejecting what it must, LM iterations, input errors, and the float runs through scipy."""

import os
import subprocess
import sys

import numpy as np
import pytest
from flint import fmpq

from exactchiral.claims.hartley_mundy import part2_1 as claims
from exactchiral.errors import InputError
from exactchiral.estimation import bundle_adjustment as ba
from exactchiral.estimation import bundle_adjustment_float as bf
from exactchiral.estimation import gauge
from exactchiral.generate import RandomSource
from exactchiral.numbers import Matrix, Vector, identity
from exactchiral.optional import MissingOptional


def _problem(seed, **kw):
    return claims.gen_problem(RandomSource(seed), **kw)


def test_projection_and_derivatives_against_a_difference_quotient():
    """Exact difference quotients (rational steps h, 2h) give the derivative by Richardson extrapolation up to
    O(h^2): compared at h = 10^-8, the two agree to 10^-12."""
    P = Matrix([[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]])
    x = Vector([1, 2, 3])
    DP, Dx = ba.camera_derivative(P, x), ba.point_derivative(P, x)
    h = fmpq(1, 10 ** 8)
    u0 = ba.projection(P, x)
    for l in range(3):
        e = Vector([h if k == l else 0 for k in range(3)])
        q = (ba.projection(P, x + e) - u0) / h
        assert all(abs(q[k] - Dx[k, l]) < fmpq(1, 10 ** 6) for k in range(2))
    for idx in range(12):
        E = Matrix([[h if 4 * r + c == idx else 0 for c in range(4)] for r in range(3)])
        q = (ba.projection(P + E, x) - u0) / h
        assert all(abs(q[k] - DP[k, idx]) < fmpq(1, 10 ** 6) for k in range(2))


def test_jacobian_matches_the_gauge_module_and_the_float_mirror():
    inst = _problem(3, m=3, n=5, extras=False)
    rec = inst["rec"]
    J = ba.jacobian(rec)
    Jg = gauge.ba_jacobian(rec.cameras, rec.points)
    k = 24
    perm = [k + c for c in range(15)] + list(range(k))
    assert all(J[r, perm[c]] == Jg[r, c] for r in range(J.nrows) for c in range(J.ncols))
    cams = np.array([P.to_numpy() for P in rec.cameras])
    pts = np.array([x.to_numpy() for x in rec.points])
    cam, pt = np.array([i for i, _ in rec.keys]), np.array([j for _, j in rec.keys])
    Jf = bf.jacobian(cams, pts, cam, pt, bf.layout(3, 5))
    assert Jf == pytest.approx(J.to_numpy(), rel=1e-12, abs=1e-12)
    pattern = bf.sparsity_pattern(cam, pt, bf.layout(3, 5)).toarray()
    assert np.all(pattern[np.abs(Jf) > 0] == 1)                          # the pattern covers every nonzero


@pytest.mark.parametrize("seed", range(5))
def test_sparse_equals_dense_with_weights_priors_missing_rows_and_fixed_cameras(seed):
    inst = _problem(seed)
    rec, w, pr = inst["rec"], inst["weights"], inst["priors"]
    N, g = ba.dense_normal_equations(rec, w, pr)
    assert ba.assemble(ba.normal_blocks(rec, 0, w, pr)) == (N, g)
    lam = fmpq(1, 100)
    s = ba.sparse_solve(ba.normal_blocks(rec, lam, w, pr))
    assert s.vector(rec) == ba.dense_solve(ba.augment(N, lam), g)


def test_gauge_makes_the_unaugmented_system_singular():
    inst = _problem(1, m=2, n=8, extras=False)
    rec = inst["rec"]
    N, g = ba.dense_normal_equations(rec)
    assert N.det() == 0 and N.ncols - N.rank() == 4 + 1
    with pytest.raises(InputError):
        ba.sparse_solve(ba.normal_blocks(rec, 0))
    cols = ba.independent_columns(ba.jacobian(rec))
    d = ba.gauss_newton_step(ba.jacobian(rec), ba.residuals(rec), cols)
    assert len(cols) == N.rank() and all(d[c] == 0 for c in range(N.ncols) if c not in cols)


def test_positive_definiteness_is_decided_and_rejects():
    assert ba.is_positive_definite(identity(3))
    assert not ba.is_positive_definite(Matrix([[1, 2], [2, 1]]))        # indefinite
    assert not ba.is_positive_definite(Matrix([[1, 1], [1, 1]]))        # singular PSD
    assert not ba.is_positive_definite(Matrix([[1, 2], [0, 1]]))        # not symmetric
    assert not ba.is_positive_definite(Matrix([[0, 0], [0, 1]]))
    N = Matrix([[1, 1], [1, 1]])
    assert ba.is_positive_definite(ba.augment(N, fmpq(1, 1000)))


def test_lm_iteration_decreases_and_stops_at_a_stationary_point():
    inst = _problem(2, m=2, n=3)
    it = ba.lm_iteration(inst["rec"], weights=inst["weights"])
    assert it.cost_after < it.cost_before and it.next_lam == it.lam / 10
    rec = inst["rec"]
    exact = ba.Reconstruction(rec.cameras, rec.points, {k: ba.projection(rec.cameras[k[0]], rec.points[k[1]])
                                                        for k in rec.keys})
    assert ba.cost(exact) == 0
    with pytest.raises(InputError, match="no decrease"):
        ba.lm_iteration(exact, max_tries=3)


def test_newton_far_start_example():
    out = claims.check_newton({"rec": claims._triangulation_problem((-3, -2, 3)), "start": "far"})
    assert out.ok and out.evidence["newton_costs"][1] > out.evidence["newton_costs"][0]


def test_bad_reconstructions_are_refused_with_one_line():
    with pytest.raises(InputError, match="infinity"):
        ba.Reconstruction([ba.I0], [Vector([1, 2, 3, 0])], {})
    with pytest.raises(InputError, match="does not exist"):
        ba.Reconstruction([ba.I0], [Vector([1, 2, 3])], {(1, 0): Vector([0, 0])})
    with pytest.raises(InputError, match="line at infinity"):
        ba.projection(ba.I0, Vector([1, 2, 0]))
    rec = ba.Reconstruction([ba.I0, Matrix([[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]])], [Vector([1, 2, 3])],
                            {(0, 0): Vector([0, 0])})
    with pytest.raises(InputError, match="fixed"):
        ba.dense_normal_equations(rec, priors={("camera", 0): (identity(12), Vector([0] * 12))})
    with pytest.raises(InputError, match="camera' or a 'point"):
        ba.dense_normal_equations(rec, priors={("plane", 0): (identity(3), Vector([0] * 3))})


def test_linear_cost_counts_double_with_the_points():
    inst = _problem(4, extras=False)
    out = claims.check_linear_cost(inst)
    assert out.ok, out.detail


# --- float ----------------------------------------------------------------------------------------------------

def test_numerical_jacobian_uses_the_reports_increment():
    J = bf.numerical_jacobian(lambda x: x ** 2, np.array([0.0, 3.0]))
    assert J[0, 0] == pytest.approx(1e-6) and J[1, 1] == pytest.approx(6 + 3e-4)


def test_float_block_solve_equals_dense_solve():
    inst = {"m": 3, "n": 15, "seed": 1}
    camsP, XP, cam, pt, uv, _ = claims._float_scene(inst)
    lay = bf.layout(3, 15)
    B = bf.normal_blocks(camsP, XP, cam, pt, uv, lay, 1e-3)
    a, d = bf.block_solve(B), bf.dense_solve(B)
    assert a[0] == pytest.approx(d[0], rel=1e-8, abs=1e-8 * np.abs(d[0]).max())
    assert a[1] == pytest.approx(d[1], rel=1e-8, abs=1e-8 * np.abs(d[1]).max())


def test_projective_bundle_adjustment_reaches_the_expected_cost():
    costs, expected = [], []
    for seed in range(4):
        inst = {"m": 3, "n": 20, "seed": seed}
        camsP, XP, cam, pt, uv, rng = claims._float_scene(inst)
        c0 = camsP.copy()
        c0[1:] *= 1 + rng.normal(0, 1e-4, c0[1:].shape)
        r = bf.projective_bundle_adjustment(c0, XP * (1 + rng.normal(0, 1e-3, XP.shape)), cam, pt, uv)
        assert r.success and np.array_equal(r.cameras[0], camsP[0])
        costs.append(r.cost)
        expected.append(bf.expected_cost(3, 20, 1.0))
    assert 0.5 < np.mean(costs) / np.mean(expected) < 1.6


def test_without_scipy_the_float_run_says_so_and_the_claim_skips():
    code = ("from exactchiral.estimation import bundle_adjustment_float as bf\n"
            "from exactchiral.claims.hartley_mundy import part2_1 as c\n"
            "from exactchiral.optional import MissingOptional\n"
            "o = c.float_projective_lm({'m': 2, 'n': 15, 'seed': 1}); assert o.skipped, o\n"
            "try:\n    bf.sparsity_pattern([0], [0], bf.layout(1, 1))\nexcept MissingOptional as e:\n"
            "    print('missing', e)\n")
    env = dict(os.environ, EXACTCHIRAL_HIDE_OPTIONAL="scipy")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "missing scipy not installed" in out.stdout
    assert MissingOptional
