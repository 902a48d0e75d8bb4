"""Seed 000 §3 as property tests: Definition 1 (decided directly), Theorem 1's inequalities and Remark 4's cone
agree wherever D_A != {}, on points of every kind; certificates always verify; Theorem 2 both ways."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import strategies as xst
from exactchiral.chirality import domain as dom
from exactchiral.chirality.membership import members
from exactchiral.generate import POINT_KINDS
from exactchiral.numbers import Vector


@st.composite
def arrangement_and_point(draw, facing=True):
    if facing:
        arr, x = draw(xst.facing_arrangements(max_m=5))
    else:
        arr = draw(xst.arrangements(max_m=5))
    q = draw(xst.points(kind=draw(st.sampled_from(POINT_KINDS)), arrangement=arr))
    return arr, q


@settings(max_examples=60, deadline=None)
@given(arrangement_and_point(facing=True))
def test_definition_1_theorem_1_and_remark_4_agree_when_nonempty(data):
    arr, q = data
    m = dom.decide_definition_1(q, arr)
    assert m.inside == dom.in_theorem_1_set(q, arr)[0] == dom.in_remark_4_cone(q, arr)
    if m.inside:
        assert dom.check_membership_witness(q, arr, m.witness)
    else:
        assert dom.check_membership_certificate(q, arr, m.certificate)


@settings(max_examples=60, deadline=None)
@given(arrangement_and_point(facing=False))
def test_definition_1_always_certified_and_empty_domains_contain_nothing(data):
    arr, q = data
    m = dom.decide_definition_1(q, arr)
    e = dom.nonempty(arr)
    assert dom.check_emptiness_answer(arr, e)
    if not e.nonempty:
        assert not m.inside  # closure of the empty set
    assert (dom.check_membership_witness(q, arr, m.witness) if m.inside
            else dom.check_membership_certificate(q, arr, m.certificate))


@settings(max_examples=40, deadline=None)
@given(xst.arrangements(max_m=6))
def test_theorem_2_simplex_and_fourier_motzkin_agree(arr):
    e = dom.nonempty(arr)
    assert dom.check_emptiness_answer(arr, e)
    assert dom.theorem_2_independent(arr) == e.nonempty


def test_certificates_reject_tampering():
    from exactchiral.claims.chiral_domain.section3 import train_track

    arr = train_track()
    q = Vector([1, 0, 0, 0])
    m = dom.decide_definition_1(q, arr)
    assert not m.inside and dom.check_membership_certificate(q, arr, m.certificate)
    bad = {k: dict(v) for k, v in m.certificate.items()}
    bad["s=+1"] = {"gordan": {"n_1": 1, "n_2": 2, "n_inf": 0}}  # n_1 + 2 n_2 != 0
    assert not dom.check_membership_certificate(q, arr, bad)
    inside_pt = Vector([0, 0, 1, 1])
    single = dom.decide_definition_1(inside_pt, type(arr)([arr[0]]))
    assert single.inside
    w = dict(single.witness)
    w["s"] = -w["s"]
    assert not dom.check_membership_witness(inside_pt, type(arr)([arr[0]]), w)


@settings(max_examples=15, deadline=None)
@given(xst.facing_arrangements(min_m=2, max_m=5), st.integers(0, 2 ** 32 - 1))
def test_filtered_batch_membership_is_exact(data, seed):
    arr, x = data
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(200, 4)) * 4
    pts[:50, 3] = 0.0  # points at infinity
    batch = members(pts, arr)
    for k in range(0, 200, 7):
        q = Vector([float(v) for v in pts[k]]) if np.any(pts[k]) else None
        if q is not None:
            assert batch.inside[k] == dom.decide_definition_1(q, arr).inside
