"""The other triangulation methods of seed 002 §2:4.4 (exact and float), Poly-Abs, the invariance verdicts, and the
experiments of §2:4.5-§2:4.6: exact answers against independent computations (numpy SVD, brute force), the
checkers rejecting wrong inputs, the float mirror against the exact code, and the experiment conclusions on
seeded runs other than the claims' own."""

import numpy as np
import pytest
from flint import fmpq, fmpq_poly

from exactchiral.claims.hartley_mundy import part2_4_experiments as exps
from exactchiral.claims.hartley_mundy import part2_4_methods as pm
from exactchiral.estimation import triangulation as tri
from exactchiral.estimation import triangulation_abs as tabs
from exactchiral.estimation import triangulation_experiment as te
from exactchiral.estimation import triangulation_float as tfl
from exactchiral.estimation.real_roots import arb_to_interval
from exactchiral.estimation import triangulation_invariance as ti
from exactchiral.estimation import triangulation_methods as tm
from exactchiral.estimation import triangulation_methods_float as tmf
from exactchiral.errors import CameraError
from exactchiral.generate import RandomSource
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector, identity, projectively_equal, to_rational
from exactchiral.claims.hartley_mundy import _triangulation_instances as ins
from exactchiral.tensors import fundamental_matrix

P1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
P2 = Camera([[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]])
X = Vector([1, 2, 3, 1])


def _images(X=X, d1=(0, 0), d2=(0, 0)):
    """The images of X in P1, P2, displaced by d1, d2."""
    a, b = P1.matrix @ X, P2.matrix @ X
    a, b = a / a[2], b / b[2]
    return (Vector([a[0] + to_rational(d1[0]), a[1] + to_rational(d1[1]), 1]),
            Vector([b[0] + to_rational(d2[0]), b[1] + to_rational(d2[1]), 1]))


NOISY = _images(d1=(fmpq(1, 7), 0), d2=(0, fmpq(-1, 5)))


def _unit(v):
    v = np.asarray(v, float)
    v = v / np.linalg.norm(v)
    return v * np.sign(v[np.argmax(np.abs(v))])


def _floats(u):
    return np.array([[float(u[0] / u[2]), float(u[1] / u[2])]])


# --- (2.27) and the exact methods ------------------------------------------------------------------------------

def test_linear_equations_vanish_at_the_true_point_and_transform_by_H_inverse():
    u1, u2 = _images()
    A = tm.linear_equations(P1, P2, u1, u2)
    assert (A @ X).is_zero() and A.shape == (4, 4)
    H = Matrix([[2, 1, 0, 3], [0, 1, 1, -1], [1, 0, 3, 2], [1, 0, 0, 1]])
    assert tm.linear_equations(P1.transformed(H), P2.transformed(H), u1, u2) == A @ H.inverse()
    Aw = tm.linear_equations(P1, P2, u1, u2, (2, 3))
    assert Aw.row(0) == A.row(0) / 2 and Aw.row(3) == A.row(3) / 3
    with pytest.raises(tri.TriangulationError):
        tm.linear_equations(P1, P2, u1, u2, (0, 1))


def test_every_exact_method_returns_the_true_point_without_noise():
    u1, u2 = _images()
    assert tm.linear_ls(P1, P2, u1, u2) == X
    assert tm.mid_point(P1, P2, u1, u2) == X
    assert tm.iterative_ls(P1, P2, u1, u2, 2).point == X
    ev = tm.linear_eigen(P1, P2, u1, u2)
    assert ev.is_rational and ev.lam.value == 0 and projectively_equal(ev.rational_vector, X)


def test_exact_methods_agree_with_numpy_on_noisy_data():
    u1, u2 = NOISY
    A1, A2 = P1.to_numpy(), P2.to_numpy()
    p1, p2 = _floats(u1), _floats(u2)
    A = tm.linear_equations(P1, P2, u1, u2).to_numpy()
    svd = np.linalg.svd(A)[2][-1]
    assert _unit(tm.linear_eigen(P1, P2, u1, u2).approximate()) == pytest.approx(_unit(svd), abs=1e-12)
    ls = np.linalg.lstsq(A[:, :3], -A[:, 3], rcond=None)[0]
    assert tm.linear_ls(P1, P2, u1, u2).to_numpy()[:3] == pytest.approx(ls, rel=1e-12)
    for exact, flt in ((tm.linear_ls(P1, P2, u1, u2), tmf.linear_ls), (tm.mid_point(P1, P2, u1, u2), tmf.mid_point)):
        assert _unit(exact.to_numpy()) == pytest.approx(_unit(flt(A1, A2, p1, p2)[0]), abs=1e-12)
    it = tm.iterative_ls(P1, P2, u1, u2, 3)
    fl = tmf.iterative_ls(A1, A2, p1, p2, max_iter=3, tol=0.0)
    assert fl.iterations[0] == 3 and _unit(it.point.to_numpy()) == pytest.approx(_unit(fl.X[0]), abs=1e-12)


def test_the_least_eigenvector_is_an_exact_eigenvector_of_the_least_eigenvalue():
    ev = tm.linear_eigen(P1, P2, *NOISY)
    assert not ev.is_rational
    assert ev.is_zero_at(ev.charpoly)
    Nx = ev.apply(ev.N)
    lam_x = [ev.reduce(c * fmpq_poly([0, 1])) for c in ev.coords]
    assert all(ev.is_zero_at(a - b) for a, b in zip(Nx, lam_x))          # N x = lambda x in Q(lambda)
    eig = np.linalg.eigvalsh(ev.N.to_numpy())
    assert float(ev.lam) == pytest.approx(eig[0], rel=1e-9)


def test_repeated_least_eigenvalue_parallel_rays_and_infinite_cameras_are_refused():
    with pytest.raises(tri.TriangulationError):
        tm.least_eigenvector(identity(4))
    Q = Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]])             # a translate of P1 along x
    with pytest.raises(tri.TriangulationError):
        tm.mid_point(P1, Q, Vector([1, 2, 0]), Vector([1, 2, 0]))       # both rays along (1, 2, 0): parallel
    inf = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 1]])
    with pytest.raises(CameraError):
        tm.mid_point(P1, inf, Vector([0, 0, 1]), Vector([0, 0, 1]))


def test_linear_eigen_correspondence_certificate_both_ways():
    u1, u2 = NOISY
    H = Matrix([[2, 1, 0, 3], [0, 1, 1, -1], [1, 0, 3, 2], [0, 0, 0, 1]])
    assert tm.linear_eigen_corresponds(P1, P2, u1, u2, H)["corresponds"] is False
    R = Matrix([[fmpq(3, 5), fmpq(-4, 5), 0], [fmpq(4, 5), fmpq(3, 5), 0], [0, 0, 1]])
    O = Matrix([list(R.row(i) * 2) + [0] for i in range(3)] + [[0, 0, 0, 2]])
    assert tm.linear_eigen_corresponds(P1, P2, u1, u2, O)["corresponds"] is True
    # and a float check of that: the transformed answer really is O x
    x = np.array(tm.linear_eigen(P1, P2, u1, u2).approximate())
    xO = np.array(tm.linear_eigen(P1.transformed(O), P2.transformed(O), u1, u2).approximate())
    assert _unit(O.to_numpy() @ x) == pytest.approx(_unit(xO), abs=1e-12)
    assert tm.linear_eigen_corresponds(P1, P2, *_images(), H)["corresponds"] is True   # noise-free


def test_corresponds_rejects_wrong_points():
    H = identity(4)
    assert tm.corresponds(X, X * 3, H)
    assert not tm.corresponds(X, X + Vector([0, 0, 0, 1]), H)
    assert not tm.corresponds(X, Vector([0, 0, 0, 0]), H)


# --- Poly-Abs -------------------------------------------------------------------------------------------------

def test_poly_abs_on_the_printed_example_is_at_a_kink():
    cost = tabs.special_abs_cost(3, 2, 4, 3, 1, 1)
    m = tabs.abs_minimum(cost)
    assert m.kind == "kink" and m.t == fmpq(-3, 4)
    lo, hi = arb_to_interval(m.value)
    assert lo <= fmpq(3, 5) <= hi and cost.squared_terms(fmpq(-3, 4)) == (fmpq(9, 25), 0)
    roots = [c for c in m.candidates if c.kind == "root"]
    assert len(roots) == 6 and all(tabs.s2_ball(cost, c, 64) > m.value for c in roots)
    grid = np.linspace(-60, 60, 240001)
    s2 = np.abs(grid) / np.sqrt(1 + grid ** 2) + np.abs(4 * grid + 3) / np.sqrt((3 * grid + 2) ** 2 + (4 * grid + 3) ** 2)
    assert s2.min() == pytest.approx(0.6, abs=1e-6) and grid[np.argmin(s2)] == pytest.approx(-0.75, abs=1e-3)


@pytest.mark.parametrize("seed", range(6))
def test_poly_abs_certified_against_float_and_brute_force(seed):
    inst = ins.two_views(RandomSource(seed))
    m = tabs.abs_minimum_for(inst["F"], inst["u1"], inst["u2"])
    c = tmf.poly_abs_correction(inst["F"].to_numpy(), _floats(inst["u1"]), _floats(inst["u2"]))
    assert c.cost[0] == pytest.approx(float(m.value.mid()), rel=1e-9, abs=1e-12)
    cost = tabs.abs_cost(tri.epipolar_pencil(inst["F"]), inst["u1"], inst["u2"])
    for k in range(-200, 201):
        terms = cost.squared_terms(fmpq(k, 10))
        if None not in terms:
            assert float(terms[0]) ** 0.5 + float(terms[1]) ** 0.5 >= float(m.value.lower()) - 1e-12


def test_poly_abs_octic_degree_and_degenerate_costs():
    g = tabs.special_octic(2, 1, 3, 5, 2, 1)
    assert g.degree() == 8 and g.coeffs()[8] == -(2 ** 2) * 2 ** 6 * (2 * 5 - 3) ** 2
    assert tabs.special_octic(0, 1, 3, 5, 2, 1).degree() < 8 and tabs.special_octic(2, 1, 3, 5, 0, 1).degree() < 8
    F = Matrix([[0, 0, 0], [0, 0, -1], [0, 1, 0]])                       # epipoles (1, 0, 0) in both images
    e = Vector([1, 0, 0])
    assert (F @ e).is_zero()
    const = tabs.abs_cost(tri.epipolar_pencil(F), Vector([3, 0, 1]), Vector([5, 0, 1]))  # on the epipolar lines
    assert tabs.abs_minimum(const).value.is_zero()


def test_poly_abs_printed_check_rejects_and_accepts():
    wit = {"normal_form": {"a": fmpq(3), "b": fmpq(2), "c": fmpq(4), "d": fmpq(3), "f": fmpq(1), "fp": fmpq(1)}}
    assert not pm._printed_abs(wit).ok
    # an instance whose minimum is at a root of the octic: the printed form holds there
    ok_inst = None
    src = RandomSource(11)
    for _ in range(200):
        inst = pm.gen_abs(src)
        if tabs.abs_minimum(pm._abs_cost(inst)).kind == "root":
            ok_inst = inst
            break
    assert ok_inst is not None and pm._printed_abs(ok_inst).ok
    assert pm.check_abs_algorithm(wit).ok and pm.check_abs_algorithm(ok_inst).ok


# --- invariance verdicts --------------------------------------------------------------------------------------

def test_invariance_table_on_one_instance():
    inst = pm.gen_table(RandomSource(4))
    for cls, H in inst["Hs"].items():
        for m, want in pm.PRINTED[cls].items():
            assert ti.invariance_verdict(m, inst["P1"], inst["P2"], inst["u1"], inst["u2"], H).invariant is want, (cls, m)


def test_the_identity_certificates_reject_a_wrong_homography():
    """The Poly / Poly-Abs certificate compares X_H(t) with H X(t): with the frame of one H but another H in the
    comparison it must fail."""
    inst = ins.with_homography(RandomSource(2), "projective")
    H = inst["H"]
    Q1, Q2 = ti.transformed_cameras(inst["P1"], inst["P2"], H)
    wrong = H + Matrix([[0, 0, 0, 0]] * 3 + [[1, 0, 0, 0]])
    assert ti._triangulation_identity(inst["P1"], inst["P2"], Q1, Q2, inst["u1"], inst["u2"], H)
    assert not ti._triangulation_identity(inst["P1"], inst["P2"], Q1, Q2, inst["u1"], inst["u2"], wrong)
    other = Camera(Q2.matrix + Matrix([[0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]]))
    assert not ti._same_cost_functions(inst["P1"], inst["P2"], Q1, other, inst["u1"], inst["u2"], True)


def test_fixed_point_certificates_are_silent_on_noise_free_data():
    """Without noise the (2.22) optimum is the true point, a fixed point of both iterations: neither certificate
    may claim otherwise."""
    u1, u2 = _images()
    inst = {"P1": P1, "P2": P2, "u1": u1, "u2": u2, "F": fundamental_matrix(P1, P2)}
    c = pm.fixed_point_certificates(inst)
    assert c == {"ls": False, "eigen": False}
    c = pm.fixed_point_certificates({**inst, "u1": NOISY[0], "u2": NOISY[1]})
    assert c == {"ls": True, "eigen": True}


# --- float: iterative methods, Poly, the degree-drop regression ----------------------------------------------

def test_float_iterative_methods_stop_by_the_weights():
    rng = np.random.default_rng(0)
    sc = te.configuration_1(0.15)
    Xs = te.sample_points(sc, 30, rng)
    u1 = te._project(sc.P1, Xs)[0] + rng.normal(0, 3, (30, 2))
    u2 = te._project(sc.P2, Xs)[0] + rng.normal(0, 3, (30, 2))
    r = tmf.iterative_ls(sc.P1, sc.P2, u1, u2)
    assert r.converged.all() and (r.iterations <= tmf.MAX_ITERATIONS).all()
    w, wp = r.X @ sc.P1[2], r.X @ sc.P2[2]
    Xn = tmf.linear_ls(sc.P1, sc.P2, u1, u2, w, wp)                   # one more step barely moves
    assert np.max(np.abs(Xn - r.X) / np.abs(r.X).max()) < 1e-4
    capped = tmf.iterative_eigen(sc.P1, sc.P2, u1, u2, max_iter=1, tol=0.0)
    assert not capped.converged.any() and (capped.iterations == 1).all()


def test_float_poly_degree_drop_keeps_the_true_root():
    """Configuration 2 puts the epipole of image 1 at infinity: the sextic's top coefficients are rounding residue
    (1e-59); they must be dropped, not handed to np.roots (which then lost the true root, cost 6e6 for 30)."""
    sc = te.configuration_2(4.0)
    p1, p2 = np.array([[5.0857569, 10.64257446]]), np.array([[-183.0879464, 2.92344302]])
    F = tmf.fundamental_from_cameras(sc.P1, sc.P2)
    c = tfl.optimal_correction(F, p1, p2)
    assert c.cost[0] == pytest.approx(30.24, rel=1e-3)   # (the points are rounded to 8 digits here)


def test_methods_table_and_bad_names():
    assert set(tmf.METHODS) == set(te.METHOD_NAMES) == set(ti.METHODS)
    with pytest.raises(ValueError):
        tmf.triangulate("Linear-Magic", P1.to_numpy(), P2.to_numpy(), [[0, 0]], [[0, 0]])
    with pytest.raises(ValueError):
        ti.invariance_verdict("Linear-Magic", P1, P2, *NOISY, identity(4))


# --- the experiments -------------------------------------------------------------------------------------------

def test_frames_normalise_the_first_camera_and_keep_the_scene_finite():
    sc = te.configuration_1(0.15)
    for f in ("affine", "projective"):
        H = te.frame_homography(f)
        assert sc.P1 @ np.linalg.inv(H) == pytest.approx(np.hstack([np.eye(3), np.zeros((3, 1))]))
    Xs = te.sample_points(sc, 50, np.random.default_rng(1))
    Y = np.hstack([Xs, np.ones((50, 1))]) @ te.frame_homography("projective").T
    assert np.all(Y[:, 3] > 0.5)                                        # the plane g . x = 1 misses the scene
    assert np.all(np.linalg.norm(Xs - sc.centre, axis=1) <= sc.radius)
    H, Q1, Q2 = te.reconstruction_frame(*te.calibration_stand_in()[:2])
    P1s, P2s, _ = te.calibration_stand_in()
    for P, Q in ((P1s, Q1), (P2s, Q2)):
        M = P @ np.linalg.inv(H)
        assert np.linalg.matrix_rank(np.vstack([M.ravel(), Q.ravel()]), tol=1e-9 * np.abs(M).max()) == 1


@pytest.mark.parametrize("seed", [3, 7])
def test_the_claimed_conclusions_hold_on_other_seeded_runs(seed):
    """The parts the claims of part2_4_experiments check, on small runs of other seeds (their robustness)."""
    near, far = exps.near_run(seed), exps.far_run(seed)
    keep1 = {"Mid-point, Linear-LS and Iterative-LS are almost indistinguishable", "they are (marginally) the best"}
    results = [r for r in te.graph_1(near) if r[0] in keep1] + te.graph_2(far) + te.graph_3(near) + \
        te.graph_4(near) + te.graph_5(near) + te.graph_6(near) + te.graph_9(near) + \
        [r for r in te.graph_8(near, stat="median3") if r[0].startswith("Mid-point")] + \
        te.graph_10(exps.stand_in_run(seed)) + te.configuration_2_benign(exps.configuration_2_run(seed))
    bad = [(st, num) for st, ok, num in results if not ok]
    assert not bad, bad


def test_conclusions_reject_swapped_results():
    """A conclusion function must fail when the data contradict it: swap two methods' curves."""
    near = exps.near_run(0)
    swapped = {f: dict(v) for f, v in near.items()}
    swapped["euclidean"]["Poly-Abs"], swapped["euclidean"]["Linear-LS"] = near["euclidean"]["Linear-LS"], \
        near["euclidean"]["Poly-Abs"]
    assert not all(ok for _, ok, _ in te.graph_3(swapped))
    swapped["projective"]["Poly"] = near["projective"]["Mid-point"]
    assert not all(ok for _, ok, _ in te.graph_5(swapped))
