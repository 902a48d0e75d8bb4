"""Seed 002 §4:6 after Prop. 4.17 (P^3 orientable, h orientation-preserving on all of P^3 iff det H > 0; the P^2
contrast), Condition 4.15, and the float mirror exactchiral.floating.hartley."""

import sys
from itertools import product
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import generate as gen
from exactchiral.chirality import hartley as hm
from exactchiral.chirality import realizations as rz
from exactchiral.chirality import cheiral_sequences as cs
from exactchiral.claims.hartley_mundy import part4 as part4
from exactchiral.claims.base import get_claim
from exactchiral.claims.proofs import expand_proof
from exactchiral.claims.runner import run_claim
from exactchiral.errors import PointError, ShapeError
from exactchiral.floating import hartley as fl
from exactchiral.numbers import Matrix, Vector, sign

SEEDS = st.integers(0, 10 ** 9)
PROOF = "hartley_mundy_section_4_6_orientable"


def _proof_module():
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "proofs"))
    try:
        import hartley_mundy_section_4_6_orientable as m
    finally:
        sys.path.pop(0)
    return m


def _chart_point(src, n, k):
    while True:
        x = gen.integer_vector(src, n + 1, 6, nonzero=False)
        if x[k - 1] != 0:
            return x


# --- the proof --------------------------------------------------------------------------------------------------

def test_proof_expands_to_zero():
    res = expand_proof(PROOF)
    assert res["ok"] and res["claim"] == "hartley-mundy/section-4.6/p3-orientable"
    names = [i["identity"] for i in res["identities"]]
    assert sum(n.startswith("(P3-H") for n in names) == 16 and sum(n.startswith("(P3-T") for n in names) == 12
    assert sum(n.startswith("(P2-H") for n in names) == 9 and sum(n.startswith("(P2-T") for n in names) == 6


def test_proof_fails_with_the_natural_charts(monkeypatch):
    """The P^3 identities claim det N = +det(H) w^2: with eps = 1 the 8 + 8 pairs with k + l odd fail."""
    m = _proof_module()
    monkeypatch.setattr(m, "_eps", lambda k, n: 1)
    failed = [name for name, p, _ in m._identities(3, oriented=True) if len(p)]
    assert len(failed) == 16


@given(SEEDS)
@settings(max_examples=20, deadline=None)
def test_proof_charts_are_the_code_charts(seed):
    m = _proof_module()
    src = gen.RandomSource(seed)
    for n in (2, 3):
        for k in range(1, n + 2):
            x = _chart_point(src, n, k)
            e = hm.chart_orientation(k, n)
            assert e == m._eps(k, n)
            assert hm.chart(x, k) == Vector([a / x[k - 1] for a in m._num(list(x), k, e)])
            y = hm.chart(x, k)
            assert hm.chart_inverse(y, k) == Vector(m._lift(list(y), k, e, fmpq(1)))


# --- charts and the Jacobian formula ----------------------------------------------------------------------------

@given(SEEDS, st.sampled_from((2, 3)))
@settings(max_examples=40, deadline=None)
def test_chart_jacobian_formula_any_chart_signs(seed, n):
    """det D(psi_l o h o psi_k^{-1}) = eps_k eps_l (-1)^(k+l) det H / w^(n+1), for arbitrary chart signs."""
    src = gen.RandomSource(seed)
    H = gen.invertible_matrix(src, n + 1, 5, det_sign=src.choice((1, -1)))
    eps = tuple(src.choice((1, -1)) for _ in range(n + 1))
    for k in range(1, n + 2):
        x = _chart_point(src, n, k)
        y = hm.chart(x, k, eps)
        assert hm.chart_inverse(y, k, eps) == x / x[k - 1]
        for l in range(1, n + 2):
            z = H @ x
            if z[l - 1] == 0:
                with pytest.raises(PointError):
                    hm.chart_map_jacobian_det(H, y, k, l, eps)
                continue
            s = eps[k - 1] * eps[l - 1] * (-1) ** (k + l)
            w = z[l - 1] / x[k - 1]
            d = hm.chart_map_jacobian_det(H, y, k, l, eps)
            assert d == s * H.det() / w ** (n + 1) == hm.chart_jacobian_formula(H, x, k, l, eps)
            if n == 3:
                assert sign(hm.chart_map_jacobian_det(H, hm.chart(x, k), k, l)) == sign(H.det())


def test_oriented_atlas_sign_convention():
    assert [hm.chart_orientation(k, 3) for k in range(1, 5)] == [-1, 1, -1, 1]
    x = Vector([2, -3, 5, 7])
    for k, l in product(range(1, 5), repeat=2):
        if k != l:
            w = x[l - 1] / x[k - 1]
            assert hm.transition_jacobian_det(hm.chart(x, k), k, l) == 1 / w ** 4
            natural = hm.transition_jacobian_det(hm.chart(x, k, False), k, l, False)
            assert natural == (-1) ** (k + l) / w ** 4


def test_chart_errors():
    with pytest.raises(PointError):
        hm.chart(Vector([1, 2, 0, 1]), 3)
    with pytest.raises(ShapeError):
        hm.chart(Vector([1, 2, 3, 1]), 5)
    with pytest.raises(ShapeError):
        hm.chart(Vector([1, 2, 3, 1]), 1, (1, -1))
    with pytest.raises(ShapeError):
        hm.chart(Vector([1, 2, 3, 1]), 1, (1, 1, 2, 1))


# --- the claims --------------------------------------------------------------------------------------------------

def test_orientation_claim_proved():
    r = run_claim(get_claim("hartley-mundy/section-4.6/p3-orientable"), seed=3, instances=3)
    assert r["status"] == "proved", r


def test_orientation_check_catches_a_wrong_convention(monkeypatch):
    inst = part4.gen_orientation(gen.RandomSource(5))
    assert part4.check_p3_orientable(inst).ok
    monkeypatch.setattr(hm, "chart_orientation", lambda k, n=3: 1)
    assert not part4.check_p3_orientable(inst).ok


def test_orientation_check_catches_a_wrong_jacobian(monkeypatch):
    inst = part4.gen_orientation(gen.RandomSource(6))
    real = hm.chart_map_jacobian_det
    monkeypatch.setattr(hm, "chart_map_jacobian_det", lambda *a, **k: abs(real(*a, **k)))
    H = inst["H"]
    if H.det() < 0:
        assert not part4.check_p3_orientable(inst).ok
    inst["H"] = Matrix([[-a for a in H.row(0)]] + [list(H.row(i)) for i in range(1, 4)])  # det H < 0
    assert not part4.check_p3_orientable(inst).ok


def test_condition_4_15_claim_and_mutation(monkeypatch):
    r = run_claim(get_claim("hartley-mundy/condition-4.15"), seed=2, instances=8)
    assert r["status"] == "verified", r
    inst = part4.gen_condition_4_15(gen.RandomSource(11))
    assert part4.check_condition_4_15(inst).ok
    real = rz.transform
    # a wrong action on cameras (P H^T instead of P H^{-1}): the images change
    monkeypatch.setattr(rz, "transform", lambda H, cams, xs: (
        [type(c)(c.matrix @ H.transpose()) for c in cams], real(H, cams, xs)[1]))
    assert not part4.check_condition_4_15(inst).ok


def test_a_point_at_the_centre_is_not_imaged():
    inst = part4.gen_condition_4_15(gen.RandomSource(4))
    c = hm.signed_centre(inst["P"])
    ok, _ = rz.is_weak_realization(inst["F"], inst["us"], inst["vs"], inst["P"], inst["P2"],
                                   [c] + list(inst["xs"][1:]))
    assert not ok and (inst["P"].matrix @ c).is_zero()


# --- the float mirror ------------------------------------------------------------------------------------------

@given(SEEDS)
@settings(max_examples=25, deadline=None)
def test_float_mirror_agrees_on_generic_instances(seed):
    src = gen.RandomSource(seed)
    inst = part4.gen_two_view(src)
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    Pf, P2f, Xf = P.to_numpy(), P2.to_numpy(), [x.to_numpy() for x in xs]
    assert np.allclose(fl.signed_centre(Pf), hm.signed_centre(P).to_numpy())
    prods = rz.depth_products(P, P2, xs)
    if min(abs(float(p)) for p in prods) > 1e-6 * max(abs(float(p)) for p in prods):
        assert fl.sign_condition(Pf, P2f, Xf) == rz.sign_condition(P, P2, xs)
    for x in xs:
        if P.det_G != 0 and x[3] != 0 and abs(float(hm.camera_w(P, x))) > 1e-6:
            assert fl.chi_sign(x.to_numpy(), Pf) == hm.chi_sign(x, P)
    H = gen.invertible_matrix(src, 4, 5)
    x = Vector([1, 2, -1, 3])
    for k, l in product(range(1, 5), repeat=2):
        if (H @ x)[l - 1] != 0:
            ex = float(hm.chart_map_jacobian_det(H, hm.chart(x, k), k, l))
            assert np.isclose(fl.chart_map_jacobian_det(H.to_numpy(), fl.chart(x.to_numpy(), k), k, l), ex,
                              rtol=1e-9, atol=0)
    xh = Vector([1, 2, 3, 1])
    if H.row(3).dot(xh) != 0:
        assert np.isclose(fl.jacobian_det(H.to_numpy(), xh.to_numpy()), float(hm.jacobian_det(H, xh)), rtol=1e-9)


def test_float_cheiral_sequence_and_lp():
    pts = [hm.homogeneous(p) for p in ((0, 0), (3, 0), (0, 2), (2, 2), (5, 1), (-1, 4))]
    eta, signs = fl.cheiral_sequence([p.to_numpy() for p in pts])
    assert signs == cs.cheiral_sequence(pts).signs
    inst = part4._example(part4.E2_P2)
    P, P2, xs = inst["P"], inst["P2"], inst["xs"]
    for d in (1, -1):
        dstar, h, ok = fl.cheiral_lp(P.to_numpy(), P2.to_numpy(), [x.to_numpy() for x in xs], d)
        ex, _, _, _ = rz.cheiral_lp(P, P2, xs, d)
        assert ok == (ex > 0)
