"""The 8-point family of seed 002 §2:3: exact algebra (estimation.eight_point, linear_fundamental, seven_point,
real_roots), the float algorithms (floating.eight_point, estimation.fundamental_iterative), the synthetic scenes
and experiments, and the OpenCV cross-check.  Independent references: sympy (determinants, roots, ranks) and
numpy (SVD)."""

from __future__ import annotations

import random

import numpy as np
import pytest
import sympy as sp
from flint import fmpq, fmpq_poly

from exactchiral.errors import InputError
from exactchiral.estimation import eight_point as e8
from exactchiral.estimation import eight_point_experiments as ex
from exactchiral.estimation import eight_point_scenes as es
from exactchiral.estimation.linear_fundamental import degeneracy, homography_relating, solve_linear
from exactchiral.estimation.real_roots import isolate_real_roots, roots_above, sturm_count
from exactchiral.estimation.seven_point import det_pencil, seven_point, singular_members
from exactchiral.floating import eight_point as ep
from exactchiral.numbers import Matrix, Vector, projectively_equal
from exactchiral.optional import optional_module
from exactchiral.tensors import fundamental_matrix
from _exact_scenes import scene_pairs

scipy_missing = pytest.mark.skipif(optional_module("scipy.optimize") is None, reason="scipy not installed")


def as_float(pairs):
    a = np.array([[float(x) for x in u / u[2]] for u, _ in pairs])
    b = np.array([[float(x) for x in v / v[2]] for _, v in pairs])
    return a, b


# ---------------------------------------------------------------------------------------------------------------
# real roots
# ---------------------------------------------------------------------------------------------------------------

def test_isolation_of_rational_and_irrational_roots():
    p = fmpq_poly([-2, 0, 1]) * fmpq_poly([1, 3]) * fmpq_poly([1, 0, 1]) * fmpq_poly([-3, 0, 1]) ** 2
    roots = isolate_real_roots(p, width=fmpq(1, 1000))
    assert len(roots) == 5                                    # -sqrt3, -sqrt2, -1/3, sqrt2, sqrt3 (distinct)
    assert [r.exact for r in roots].count(fmpq(-1, 3)) == 1
    x = sp.symbols("x")
    true = sorted(float(t) for t in sp.real_roots(sp.Poly(sp.expand((x**2 - 2) * (3*x + 1) * (x**2 - 3)), x)))
    for r, t in zip(roots, true):
        lo, hi = r.interval
        assert float(lo) <= t <= float(hi) and hi - lo <= fmpq(1, 1000)
        if r.exact is None:
            assert r.factor(lo) * r.factor(hi) < 0
    assert all(a.interval[1] < b.interval[0] for a, b in zip(roots, roots[1:]))


def test_close_roots_of_different_factors_get_disjoint_intervals():
    # sqrt(2) and 99/70 differ by 7e-5: the wide first interval must be refined off the rational root
    p = fmpq_poly([-2, 0, 1]) * fmpq_poly([-99, 70])
    roots = isolate_real_roots(p, width=fmpq(1, 10))
    assert len(roots) == 3 and all(a.interval[1] < b.interval[0] for a, b in zip(roots, roots[1:]))


def test_root_counts():
    p = fmpq_poly([-6, 11, -6, 1])                            # (x-1)(x-2)(x-3)
    assert roots_above(p, 0) == 3 and roots_above(p, 1) == 2 and roots_above(p, fmpq(5, 2)) == 1
    assert roots_above(fmpq_poly([4, -4, 1]), 1) == 2         # (x-2)^2 counted twice
    assert sturm_count(p, 0, 3) == 3 and sturm_count(p, 1, 2) == 1 and sturm_count(p, 3, 10) == 0
    with pytest.raises(ValueError):
        isolate_real_roots(fmpq_poly([]))


# ---------------------------------------------------------------------------------------------------------------
# exact algebra of the 8-point algorithm
# ---------------------------------------------------------------------------------------------------------------

def test_design_rows_in_both_orders_match_the_float_rows():
    _, pairs = scene_pairs(1, 9)
    for order in (e8.ROW_MAJOR, e8.COLUMN_MAJOR):
        A = e8.design_matrix(pairs, order)
        a, b = (np.array([[float(x) for x in p[k]] for p in pairs]) for k in (0, 1))
        assert np.allclose(A.to_numpy(), ep.design_matrix(a, b, order))
    F = Matrix([[1, 2, 3], [4, 5, 6], [7, 8, 10]])
    u, u2 = Vector([2, 3, 1]), Vector([5, -1, 1])
    assert e8.design_row(u, u2).dot(e8.vec(F, e8.COLUMN_MAJOR)) == e8.epipolar_residual(F, u, u2)
    assert e8.unvec(e8.vec(F, e8.COLUMN_MAJOR), e8.COLUMN_MAJOR) == F and e8.unvec(e8.vec(F)) == F


def test_transformation_matrix_and_printed_example():
    T = Matrix([[10, 0, 0], [0, 10, 0], [0, 0, 1]])
    S = e8.transformation_matrix(T, T)
    assert [S[i, i] for i in range(9)] == [100, 100, 10, 100, 100, 10, 10, 10, 1]
    T1, T2 = Matrix([[2, 1, 3], [0, 1, -1], [1, 0, 2]]), Matrix([[1, 0, 5], [0, 3, 1], [0, 0, 1]])
    _, pairs = scene_pairs(2, 10)
    for order in (e8.ROW_MAJOR, e8.COLUMN_MAJOR):
        S = e8.transformation_matrix(T1, T2, order)
        assert e8.design_matrix([(T1 @ u, T2 @ v) for u, v in pairs], order) == e8.design_matrix(pairs, order) @ S


def test_choleski_form_and_collinear_points():
    pts = [Vector([3, 4, 1]), Vector([10, 2, 1]), Vector([7, 9, 1]), Vector([1, 1, 1]), Vector([10, -6, 2])]
    U, D = e8.choleski_form(pts)
    assert U @ D @ U.T * len(pts) == e8.moment_matrix(pts) and D[2, 2] == 1
    K = sp.Matrix(U.to_sympy()) * sp.diag(*[sp.sqrt(sp.Rational(str(D[i, i]))) for i in range(3)])
    assert sp.simplify(K * K.T * len(pts) - e8.moment_matrix(pts).to_sympy()) == sp.zeros(3, 3)
    y = [U.inverse() @ e8.finite(p) for p in pts]
    assert sum(y, Vector([0, 0, 0])) == Vector([0, 0, len(pts)])
    with pytest.raises(InputError, match="collinear"):
        e8.choleski_form([Vector([0, 0, 1]), Vector([1, 1, 1]), Vector([2, 2, 1])])
    with pytest.raises(InputError, match="infinity"):
        e8.finite(Vector([1, 2, 0]))


def test_distances_and_weights_are_exact():
    F = Matrix([[1, 2, 0], [0, 1, 3], [1, 1, 1]])
    u, u2 = Vector([1, 2, 1]), Vector([3, -1, 1])
    l = F @ u
    d2 = e8.epipolar_distance_squared(F, u, u2)
    assert d2 == (u2.dot(l)) ** 2 / (l[0] ** 2 + l[1] ** 2)
    # the scale of either point does not matter
    assert e8.epipolar_distance_squared(F, u * 3, u2 * -2) == d2
    w2 = e8.symmetric_weight_squared(F, u, u2)
    l2 = F.T @ u2
    assert w2 * e8.epipolar_residual(F, u, u2) ** 2 == d2 + (u.dot(l2)) ** 2 / (l2[0] ** 2 + l2[1] ** 2)
    d2f, d1f = ep.epipolar_distances(F.to_numpy(), np.array([[1, 2, 1.0]]), np.array([[3, -1, 1.0]]))
    assert abs(d2f[0] ** 2 - float(d2)) < 1e-12


def test_condition_bound_is_certified_and_rejects_false_counts():
    r = random.Random(3)
    pairs = [(Vector([r.randint(60, 140), r.randint(60, 140), 1]), Vector([r.randint(60, 140), r.randint(60, 140), 1]))
             for _ in range(12)]
    A = e8.design_matrix(pairs)
    cb = e8.condition_bound(A)
    assert cb.certified and cb.above_trace <= 7 and cb.above_max_diagonal >= 1
    ev = sorted(np.linalg.eigvalsh(A.T.to_numpy() @ A.to_numpy()), reverse=True)
    assert ev[0] >= float(cb.max_diagonal) * (1 - 1e-12) and ev[7] <= float(cb.trace_X2) * (1 + 1e-9)
    assert ep.condition_number(A.to_numpy()) >= float(cb.bound)
    bad = e8.ConditionBound(cb.max_diagonal, cb.trace_X2, 0, cb.above_trace, cb.charpoly)
    worse = e8.ConditionBound(cb.max_diagonal, cb.trace_X2, 1, 8, cb.charpoly)
    assert not bad.certified and not worse.certified


# ---------------------------------------------------------------------------------------------------------------
# the exact linear system, degeneracies, seven points
# ---------------------------------------------------------------------------------------------------------------

def test_rank_8_gives_the_true_F_with_a_nonzero_minor():
    (A, B), pairs = scene_pairs(4, 12)
    sol = solve_linear(pairs)
    assert sol.rank == 8 and len(sol.basis) == 1
    F = fundamental_matrix(A, B)
    assert projectively_equal(list(sol.basis[0].flint.entries()), list(F.flint.entries()))
    D = sp.Matrix(e8.design_matrix(pairs).to_sympy())
    assert D.rank() == 8 and D.extract(list(sol.minor_rows), list(sol.minor_cols)).det() != 0


def test_noisy_matches_have_rank_9():
    _, pairs = scene_pairs(5, 10)
    u, v = pairs[0]
    pairs[0] = (u, v + Vector([fmpq(1, 7), 0, 0]))
    assert solve_linear(pairs).rank == 9 and degeneracy(pairs, 9) is None


def test_degenerate_configurations_are_named_with_witnesses():
    _, planar = scene_pairs(6, 10, planar=True)
    sol = solve_linear(planar)
    d = degeneracy(planar, sol.rank)
    assert sol.rank == 6 and d.kind == "homography"
    H = d.witness
    assert all(projectively_equal(list(v), list(H @ u)) for u, v in planar)
    line = [(Vector([k, 2 * k + 1, 1]), Vector([k * k + 1, k - 3, 1])) for k in range(9)]
    d = degeneracy(line, solve_linear(line).rank)
    assert d.kind == "collinear" and all(d.witness.dot(u) == 0 for u, _ in line)
    rep = [(Vector([1, 2, 1]), Vector([3, 4, 1]))] * 5 + [(Vector([k, 1, 1]), Vector([2, k, 1])) for k in range(3)]
    assert degeneracy(rep, solve_linear(rep).rank).kind == "repeated"
    assert degeneracy(rep[:4], 4).kind == "too-few"
    assert homography_relating(scene_pairs(7, 9)[1]) is None


def test_a_critical_configuration_has_rank_7():
    """Scene points on the ruled quadric x y = z w through both centres ((0,0,0,1) and (1, 2, 2, 1))."""
    A = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    B = Matrix([[1, 0, 0, -1], [0, 1, 0, -2], [0, 0, 1, -2]])
    r = random.Random(8)
    pairs = []
    while len(pairs) < 10:
        x, y = fmpq(r.randint(-9, 9), r.randint(1, 4)), fmpq(r.randint(-9, 9), r.randint(1, 4))
        X = Vector([x, y, x * y, 1])
        u, v = A @ X, B @ X
        if not v.is_zero() and u[2] != 0 and v[2] != 0:
            pairs.append((u, v))
    sol = solve_linear(pairs)
    assert sol.rank == 7 and degeneracy(pairs, 7).kind == "critical"
    pencil = seven_point(pairs)
    F = fundamental_matrix(A, B)
    # two members of the pencil of this quadric's ambiguity are singular at rational x, a third at infinity
    assert not pencil.all_singular and len(pencil.exact_solutions()) == 3
    assert any(projectively_equal(list(G.flint.entries()), list(F.flint.entries())) for G in pencil.exact_solutions())


def test_seven_points_give_the_true_F_among_the_real_roots():
    (A, B), pairs = scene_pairs(9, 7)
    pencil = seven_point(pairs)
    assert len(pencil.roots) in (1, 3)
    F = fundamental_matrix(A, B)
    assert any(projectively_equal(list(G.flint.entries()), list(F.flint.entries())) for G in pencil.exact_solutions())
    x = sp.symbols("x")
    M = sp.Matrix(pencil.F1.to_sympy()) + x * sp.Matrix(pencil.F2.to_sympy())
    p = sp.Poly(M.det(), x)
    ours = sp.Poly([sp.Rational(str(c)) for c in reversed(pencil.cubic)], x)
    assert sp.simplify(p.as_expr() * ours.LC() - ours.as_expr() * p.LC()) == 0 and ours.LC() * p.LC() > 0
    assert len(pencil.roots) == len(sp.real_roots(p))


def test_pencil_with_singular_F2_has_a_root_at_infinity():
    F1, F2 = Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0]])
    sol = singular_members(F1, F2)      # det(I + x diag(1,1,0)) = (1 + x)^2: degree 2
    assert sol.at_infinity and [r.exact for r in sol.roots] == [-1] and sol.exact_solutions()[-1] == F2
    assert det_pencil(F1, F2) == fmpq_poly([1, 2, 1])
    assert singular_members(F2, F2).all_singular


def test_solve_linear_bad_input():
    with pytest.raises(InputError, match="zero vector"):
        solve_linear([(Vector([0, 0, 0]), Vector([1, 2, 1]))])
    with pytest.raises(InputError, match="rank"):
        seven_point(scene_pairs(10, 9)[1])


# ---------------------------------------------------------------------------------------------------------------
# the float algorithms
# ---------------------------------------------------------------------------------------------------------------

def test_float_methods_recover_F_from_exact_matches():
    (A, B), pairs = scene_pairs(11, 20)
    a, b = as_float(pairs)
    F = fundamental_matrix(A, B).to_numpy()
    for stages in ep.METHODS.values():
        for norm in ("isotropic", "non-isotropic"):
            assert ep.projective_distance(ep.eight_point(a, b, norm, stages=stages), F) < 1e-7
    assert ep.projective_distance(ep.iterative_linear(a, b), F) < 1e-7
    assert ep.projective_distance(ep.approximate_calibration(a, b, (0, 0), 10.0), F) < 1e-7
    assert ep.mean_epipolar_distance(F, a, b) < 1e-9


def test_normalising_transforms_do_what_section_2_3_4_says():
    rng = np.random.default_rng(1)
    p = rng.uniform(0, 512, (40, 2)) * [1, 0.3]
    T = ep.isotropic_transform(p)
    y = ep.homogeneous(p) @ T.T
    assert np.allclose(y[:, :2].mean(0), 0) and np.isclose(np.mean(np.linalg.norm(y[:, :2], axis=1)), np.sqrt(2))
    K = ep.nonisotropic_transform(p)
    z = ep.homogeneous(p) @ K.T
    assert np.allclose(z.T @ z / len(z), np.eye(3)) and np.allclose(K[2], [0, 0, 1]) and np.allclose(np.tril(K, -1), 0)
    with pytest.raises(ValueError):
        ep.isotropic_transform(np.ones((5, 2)))


def test_closest_singular_and_condition_number():
    rng = np.random.default_rng(2)
    F = rng.normal(size=(3, 3))
    G = ep.closest_singular(F)
    s = np.linalg.svd(F, compute_uv=False)
    assert abs(np.linalg.det(G)) < 1e-12 and np.isclose(np.linalg.norm(F - G), s[2])
    a, b = rng.uniform(200, 300, (20, 2)), rng.uniform(200, 300, (20, 2))
    T1, T2 = ep.isotropic_transform(a), ep.isotropic_transform(b)
    raw = ep.condition_number(ep.design_matrix(a, b))
    nrm = ep.condition_number(ep.design_matrix(ep.homogeneous(a) @ T1.T, ep.homogeneous(b) @ T2.T))
    assert raw > 1e4 * nrm


def test_bz_weights_measure_the_symmetric_distance():
    rng = np.random.default_rng(3)
    F, a, b = rng.normal(size=(3, 3)), rng.uniform(0, 100, (7, 2)), rng.uniform(0, 100, (7, 2))
    w = ep.bz_weights(F, a, b)
    d2, d1 = ep.epipolar_distances(F, a, b)
    eps = np.abs(np.einsum("ij,ij->i", ep.homogeneous(b) @ F, ep.homogeneous(a)))
    assert np.allclose(w * eps, np.hypot(d2, d1))


def test_opencv_fm_8point_agrees_on_the_points_it_reads():
    """OpenCV reads the points as float32: on the float32-rounded points the two agree to ~1e-15; on the float64
    points they differ by that rounding only (the installed version is printed in the assertion message)."""
    cv2 = optional_module("cv2")
    if cv2 is None:
        pytest.skip("opencv-python-headless not installed (the crosscheck extra)")
    rng = np.random.default_rng(4)
    sc = es.scene("statue", rng)
    a, b = es.observe(sc, rng)
    for n in (8, 30, len(a)):
        Fcv, _ = cv2.findFundamentalMat(a[:n], b[:n], cv2.FM_8POINT)
        a32, b32 = a[:n].astype(np.float32).astype(float), b[:n].astype(np.float32).astype(float)
        d32 = ep.projective_distance(Fcv, ep.eight_point(a32, b32))
        d64 = ep.projective_distance(Fcv, ep.eight_point(a[:n], b[:n]))
        assert d32 < 1e-9, f"OpenCV {cv2.__version__}, n = {n}: {d32:.2e}"
        assert d64 < 1e-4, f"OpenCV {cv2.__version__}, n = {n}: {d64:.2e}"
        assert abs(Fcv[2, 2] - 1) < 1e-12   # OpenCV's scale convention F_33 = 1


@scipy_missing
def test_gold_standard_and_epipolar_distance_minimiser():
    from exactchiral.estimation.fundamental_iterative import gold_standard, minimise_epipolar_distance

    (A, B), pairs = scene_pairs(12, 15)
    a, b = as_float(pairs)
    F = fundamental_matrix(A, B).to_numpy()
    Fg, info = gold_standard(a, b)
    assert ep.projective_distance(Fg, F) < 1e-6 and info["cost"] < 1e-12
    rng = np.random.default_rng(5)
    sc = es.scene("house", rng)
    a, b = es.observe(sc, rng)
    F8 = ep.eight_point(a[:30], b[:30])
    Fg, info = gold_standard(a[:30], b[:30])
    Fe, info_e = minimise_epipolar_distance(a[:30], b[:30])
    sq = lambda G: float(np.sum(np.concatenate(ep.epipolar_distances(G, a[:30], b[:30])) ** 2))  # noqa: E731
    assert sq(Fe) <= sq(F8) + 1e-9 and abs(np.linalg.det(Fe / np.linalg.norm(Fe))) < 1e-12
    x1, x2 = info["points"]
    assert np.all(np.abs(np.einsum("ij,ij->i", ep.homogeneous(x2) @ Fg, ep.homogeneous(x1))) < 1e-6)
    assert info["cost"] <= np.sum((x1 - a[:30]) ** 2 + (x2 - b[:30]) ** 2) + 1e-9


# ---------------------------------------------------------------------------------------------------------------
# scenes and experiments
# ---------------------------------------------------------------------------------------------------------------

def test_scenes_match_the_report_descriptions():
    rng = np.random.default_rng(6)
    out = {name: es.scene(name, rng) for name in es.SCENES}
    centre = np.array([256.0, 256.0])
    dist = {n: [np.linalg.norm(e - centre) for e in sc.epipoles()] for n, sc in out.items()}
    assert min(dist["house"]) > 4000                                  # "a long way from the image centres"
    assert min(dist["statue"]) > 1000                                 # "well away from the centre"
    assert all(300 < d < 800 for d in dist["museum"])                 # "close to the image", outside it
    assert all(np.all((0 <= e) & (e <= 512)) for e in out["corridor"].epipoles())   # "right in the image"
    assert len(out["calibration"].X) == 128
    for sc in out.values():
        assert np.all((sc.u1 >= 0) & (sc.u1 <= 512) & (sc.u2 >= 0) & (sc.u2 <= 512))
        assert ep.mean_epipolar_distance(sc.F, sc.u1, sc.u2) < 1e-8


def test_error_curves_and_condition_curves_are_reproducible():
    sc = es.scene("corridor", np.random.default_rng(7))
    m = es.observe(sc, np.random.default_rng(8))
    c1 = ex.error_curves(sc, m, ["unnormalised", "normalised"], [10, 20], 3, np.random.default_rng(9))
    c2 = ex.error_curves(sc, m, ["unnormalised", "normalised"], [10, 20], 3, np.random.default_rng(9))
    assert all(np.array_equal(c1[k], c2[k]) for k in c1) and c1["normalised"].shape == (2,)
    raw, nrm = ex.condition_curves(m, [10, 20], 2, np.random.default_rng(9))
    assert np.all(raw > nrm)
    assert ex.n_values(120)[0] == 8 and ex.n_values(120)[-1] == 90


def test_projective_alignment_recovers_a_known_homography():
    rng = np.random.default_rng(10)
    Y = rng.uniform(-1, 1, (30, 3))
    H = rng.normal(size=(4, 4))
    Xp = np.hstack([Y, np.ones((30, 1))]) @ np.linalg.inv(H).T
    G = ex.fit_projective_alignment(Xp, Y, refine=False)
    Z = Xp @ G.T
    assert np.abs(Z[:, :3] / Z[:, 3:] - Y).max() < 1e-8


def test_readme_eight_point_block_runs_and_says_what_it_prints():
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = next(b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "ep.eight_point(" in b)
    ns: dict = {}
    exec(block, ns)
    err = ep.mean_epipolar_distance(ns["F"], ns["u1"], ns["u2"])
    raw = ep.mean_epipolar_distance(ep.eight_point(ns["u1"], ns["u2"], None), ns["u1"], ns["u2"])
    assert 0.3 < err < 0.7 and 1.5 < raw < 6


def test_experiment_claims_fail_when_normalisation_does_nothing(monkeypatch):
    """The statistics can fail: with the 'normalised' estimator replaced by the unnormalised one, Graphs 2, 3 and 5
    and the conclusions are refuted on the same seed on which they hold."""
    from exactchiral.claims.hartley_mundy import part2_3_experiments as pe

    inst = {"seed": 0}
    checks = (pe.check_graph_2, pe.check_graph_3, pe.check_graph_5, pe.check_conclusions)
    assert all(c(inst).ok for c in checks)
    monkeypatch.setitem(ex.ESTIMATORS, "normalised", ex.ESTIMATORS["unnormalised"])
    assert not any(c(inst).ok for c in checks)


def test_experiment_claims_without_scipy_compare_with_the_true_F(monkeypatch):
    from exactchiral.claims.hartley_mundy import part2_3_experiments as pe

    monkeypatch.setattr(ex, "have_scipy", lambda: False)
    out = pe.check_graph_4({"seed": 1})
    assert out.ok and out.evidence["reference"].startswith("true F")
    assert all("true-F" in c for c in out.evidence["curves"].values())
