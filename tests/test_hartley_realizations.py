"""Seed 002 §4:4-4:9: realizations, Theorem 4.16 (both directions, constructive proof), the cheiral inequalities
(4.4) through cheiral.py, the printed LP, orientations (Thm 4.20), visibility (Prop. 4.21), order on a ray
(Prop. 4.22); on true scenes seen through random projective frames with random sign flips (det of both signs,
planes at infinity through / near a point or through a centre)."""

import pytest

from exactchiral.errors import InputError
from exactchiral.tensors.factorisation import factor_fundamental
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import generate as gen
from exactchiral.chirality import certify
from exactchiral.chirality import hartley as hm
from exactchiral.chirality import realizations as rz
from exactchiral.chirality.hartley_scenes import projective_frame, true_scene, weak_realization
from exactchiral.claims.hartley_mundy import part4 as cl
from exactchiral.claims.base import get_claim
from exactchiral.claims.runner import run_claim
from exactchiral.cones import feasible
from exactchiral.cones.certificates import check_feasibility, check_lp
from exactchiral.errors import CameraError, PointError, ShapeError
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, sign
from exactchiral.tensors import fundamental_matrix, skew

SEEDS = st.integers(0, 10 ** 9)
I0 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


def _weak(seed):
    src = gen.RandomSource(seed)
    extra = src.choice(((), (), ((1, -1),), ((-1, 1),), ((-1, -1),)))
    sc = true_scene(src, m=2, n=src.integer(2, 6), extra=extra)
    H0 = projective_frame(src, sc["points"], sc["cameras"], src.choice(cl.FRAME_MODES))
    cams, xs = weak_realization(src, sc["cameras"], sc["points"], H0)
    return sc, H0, cams, xs


@given(SEEDS)
@settings(max_examples=25)
def test_theorem_4_16_both_directions_with_certificates(seed):
    sc, H0, (P, P2), xs = _weak(seed)
    cond = rz.sign_condition(P, P2, xs)
    ans = rz.strong_realization(P, P2, xs)
    assert ans.feasible == cond
    truth_ok = all(p == (1, 1) for p in sc["patterns"])
    if truth_ok:
        assert cond
    for d, H in ans.H.items():
        assert sign(H.det()) == d and certify.check_yes([P, P2], xs, H)
        cams, ys = rz.transform(H, [P, P2], xs)
        assert not rz.strong_violations(*cams, ys)
    if cond:
        c = rz.constructive_strong_realization(P, P2, xs)
        assert certify.check_yes([P, P2], xs, c.H)
        for d in (1, -1):  # the printed (4.4): decided, certified, same verdict as cheiral.py
            q = rz.cheiral_inequalities(P, P2, xs, d)
            res = feasible(strict=q["strict"], n=4)
            assert check_feasibility({"strict": q["strict"], "n": 4}, res)
            assert res.feasible == (d in ans.H)
            dstar, h, lp, question = rz.cheiral_lp(P, P2, xs, d)
            assert check_lp(question, lp) and (dstar > 0) == res.feasible
    else:
        with pytest.raises(PointError):
            rz.normalise_weak_realization(P, P2, xs)
        assert ans.unsignable is not None


@given(SEEDS)
@settings(max_examples=15)
def test_orientations_and_separating_plane(seed):
    sc, H0, (P, P2), xs = _weak(seed)
    ans = rz.strong_realization(P, P2, xs)
    if not ans.feasible:
        return
    H = next(iter(ans.H.values()))
    (A, B), ys = rz.transform(H, [P, P2], xs)
    res, q = rz.separating_plane([A.cramer_center, B.cramer_center], ys)
    assert check_feasibility(q, res)
    assert res.feasible == (len(ans.H) == 2)  # Thm 4.20
    if all(p == (1, 1) for p in sc["patterns"]) and len(ans.H) == 1:
        assert rz.frame_orientation(P, P2, xs) == sign(H0.inverse().det())  # §4:9


def test_examples_e2_e3_lp_values_and_certificate():
    cube = cl._cube()
    for P2, dstars in ((cl.E2_P2, {1: 1, -1: 1}), (cl.E3_P2, {1: 1, -1: 0})):
        got = {d: rz.cheiral_lp(I0, P2, cube, d)[0] for d in (1, -1)}
        assert got == dstars
        assert rz.orientations_available(I0, P2, cube) == {d for d, v in dstars.items() if v > 0}
    q = rz.cheiral_inequalities(I0, cl.E3_P2, cube, -1)
    res = feasible(strict=q["strict"], n=4)
    assert not res.feasible and check_feasibility({"strict": q["strict"], "n": 4}, res)


def test_counterexample_e1():
    inst = cl.e1_instance()
    assert cl.check_counterexample(inst).ok
    F = fundamental_matrix(inst["P"], inst["P2"])
    us = [inst["P"].matrix @ x for x in inst["X"]]
    vs = [inst["P2"].matrix @ x for x in inst["X"]]
    assert rz.check_epipolar_configuration(F, us, vs).ok
    _, _, _, betas = rz.normal_form_realization(F, us, vs)
    assert betas[-1] == fmpq(-1, 2) and betas[0] == 1  # point 9 is behind the second camera


@given(SEEDS)
@settings(max_examples=20)
def test_normal_form_realization(seed):
    src = gen.RandomSource(seed)
    sc = true_scene(src, m=2, n=src.integer(1, 6))
    A, B = sc["cameras"]
    F = fundamental_matrix(A, B) * src.choice((-3, 1, fmpq(1, 2)))
    us = [A.matrix @ x * src.choice((-1, 2)) for x in sc["points"]]
    vs = [B.matrix @ x for x in sc["points"]]
    fac = factor_fundamental(F)
    t, M = fac.t, fac.M
    assert skew(t) @ M == F and M.det() != 0
    try:
        P, P2, xs, betas = rz.normal_form_realization(F, us, vs)
    except PointError:
        return  # a point at the epipole
    ok, why = rz.is_weak_realization(F, us, vs, P, P2, xs)
    assert ok, why
    assert all(hm.camera_w(P, x) == 1 and hm.camera_w(P2, x) == b for x, b in zip(xs, betas))
    assert rz.sign_condition(P, P2, xs)  # a true scene: all beta of one sign


def test_bad_input():
    with pytest.raises(InputError, match="has rank 2"):
        factor_fundamental([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(PointError):
        rz.image_points([[1, 2, 0]])  # Condition 4.15 (1)
    with pytest.raises(ValueError):
        rz.cheiral_inequalities(I0, cl.E2_P2, cl._cube(), 0)
    with pytest.raises(CameraError):
        rz.swap_reconstruction([cl.E2_P2, I0], cl._cube())


@given(SEEDS)
@settings(max_examples=20)
def test_visibility_and_ray_order(seed):
    src = gen.RandomSource(seed)
    inst = cl.gen_visibility(src)
    (P1, _, P3), xs = inst["cams"], inst["xs"]
    assert rz.visible_in_third_view(P1, P3, xs, inst["j0"]) == inst["visible"]
    r = cl.gen_ray_pair(src)
    P, x1, x2, H = r["P"], r["x1"], r["x2"], r["H"]
    if P.depth_sign(x1) > 0 and P.depth_sign(x2) > 0:
        d = [hm.camera_w(hm.normalized(P), x / x[3]) for x in (x1, x2)]
        nearer = 0 if d[0] < d[1] else 1
        P2 = Camera(P.matrix @ H.inverse())
        assert rz.nearer_point(P2, H @ x1, H @ x2, sign(H.det())) == nearer
        assert rz.nearer_point(P, x1, x2, 1) == nearer


def test_quasi_affine_reconstruction_and_swap():
    cube = cl._cube()
    F = fundamental_matrix(Camera(I0), Camera(cl.E3_P2))
    us = [Matrix(I0) @ x for x in cube]
    vs = [Matrix(cl.E3_P2) @ x for x in cube]
    P, P2, xs, _ = rz.normal_form_realization(F, us, vs)
    cams, ys = rz.swap_reconstruction([P, P2], xs)
    assert all(y[3] != 0 for y in ys) and cams[0].det_G == 0  # camera 1's centre at infinity
    K = cl._map_between(cube, ys)
    assert hm.is_quasi_affine(K, cube) and hm.quasi_affine_by_hull(K, cube).quasi_affine
    H = rz.quasi_affine_reconstruction(P, P2, xs, fmpq(1, 3))
    assert hm.is_quasi_affine(H @ cl._map_between(cube, xs), cube)


@pytest.mark.parametrize("cid", ["hartley-mundy/theorem-4.16", "hartley-mundy/section-4.7/linear-program",
                                 "hartley-mundy/definition-4.2"])
def test_float_cross_checks_are_counted(cid):
    rec = run_claim(get_claim(cid), instances=4)
    assert rec["status"] == "verified" and rec["float"]["instances"] > 0


def test_one_factorisation_of_F_in_both_forms():
    """Issue 18: one factor_fundamental (tensors.factorisation) gives Triggs' u v'^T - v u'^T and Hartley–Mundy's
    [t]_x M of the same F; the chirality layer has no second one."""
    assert getattr(rz, "factor_fundamental", factor_fundamental) is factor_fundamental  # no second definition
    for seed in range(6):
        src = gen.RandomSource(seed)
        sc = true_scene(src, m=2, n=1)
        F = fundamental_matrix(*sc["cameras"])
        fac = factor_fundamental(F)
        assert fac.F() == F and skew(fac.t) @ fac.M == F and fac.M.det() != 0
        assert (F.T @ fac.t).is_zero() and fac.t == fac.t.primitive()
