"""Tests of exactchiral.chirality.joint_image (seed 000 §4): J_A, its closure, C_A, E-sets, X_A, closure of X_A."""

import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral.chirality import domain as dom
from exactchiral.chirality import joint_image as ji
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.errors import PointError, ShapeError
from exactchiral.generate import GenerationFailed, RandomSource
from exactchiral.numbers import Vector
from exactchiral.strategies import HypothesisSource


def test_phi_and_preimage():
    arr = c4.lemma_1_counterexample()
    q = Vector([1, 2, 3, 4])
    p = [u * k for u, k in zip(ji.phi(arr, q), (2, -3, 5))]
    ans = ji.decide_joint_image(arr, p)
    assert ans.inside and ji.check_joint_image_answer(arr, p, ans)
    assert len(ans.fibre) == 1 and projectively_eq(ans.preimage, q)


def projectively_eq(u, v):
    from exactchiral.numbers import projectively_equal
    return projectively_equal(u, v)


def test_E_point_not_in_J_has_certificate_and_tampering_is_rejected():
    arr = c4.lemma_1_counterexample()
    p = ji.E_point(arr, 0, [1, 2, 3])
    ans = ji.decide_joint_image(arr, p)
    assert not ans.inside and ans.certificate["camera"] == 0
    assert ji.check_joint_image_answer(arr, p, ans)
    bad = ji.JointImageAnswer(p, False, certificate={"camera": 1, "y": ans.certificate["y"]})
    assert not ji.check_joint_image_answer(arr, p, bad)
    cl = ji.decide_joint_image_closure(arr, p)
    assert cl.inside and not cl.in_J and cl.E == [0]


def test_random_point_outside_closure_certificate():
    arr = c4.lemma_1_counterexample()
    p = [Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([1, 1, 1])]
    cl = ji.decide_joint_image_closure(arr, p)
    assert not cl.inside and ji.check_closure_certificate(arr, p, cl.certificate)
    assert ji.MultiviewConstraints(arr).residuals(p)


def test_trifocal_plane_points_satisfy_epipolar_but_not_trifocal():
    arr = c4.lemma_1_counterexample()
    src = RandomSource(3)
    for _ in range(20):
        inst = c4.any_point(src, arr)
        if inst[1] == "epipolar-only":
            p = inst[0]
            mv = ji.MultiviewConstraints(arr)
            if mv.epipolar_only(p) and not mv.contains(p):
                assert not ji.decide_joint_image_closure(arr, p).inside
                return
    pytest.fail("no epipolar-only point generated")


def test_bad_input():
    arr = c4.example_2()
    with pytest.raises(ShapeError):
        ji.decide_joint_image(arr, [[1, 2, 3]])
    with pytest.raises(PointError):
        ji.in_C(arr, [[0, 0, 0], [1, 2, 3]])
    with pytest.raises(ShapeError):
        ji.in_C(arr, [[1, 2], [1, 2, 3]])
    with pytest.raises(PointError):
        ji.phi(arr, arr.centers[0])


def test_definition_4_scaling_and_eq_35_differs():
    arr = c4.example_2()
    p = ji.phi(arr, Vector([1, 0, 1, 1]))
    t = ji.definition_4_terms(arr, p)
    t2 = ji.definition_4_terms(arr, [p[0] * -3, p[1] * fmpq(1, 2)])
    for a, b in zip(t, t2):
        mu = {0: 9, 1: fmpq(1, 4)}
        assert b["value"] == a["value"] * mu[a["i"]] * mu[a["j"]]
    printed = ji.definition_4_terms(arr, [p[0], -p[1]], first_cross="a_i")
    assert [x["value"] for x in printed] != [x["value"] for x in ji.definition_4_terms(arr, [p[0], -p[1]])]


def test_lemma_1_counterexample_is_in_C_but_not_in_X_or_its_closure():
    arr = c4.lemma_1_counterexample()
    p = ji.phi(arr, Vector([0, 0, 1, 0]))
    assert ji.in_C(arr, p)[0] and ji.decide_joint_image(arr, p).inside
    x = ji.decide_chiral_joint_image(arr, p)
    assert not x.inside and ji.check_chiral_answer(arr, p, x)
    cx = ji.decide_chiral_closure(arr, p)
    assert not cx.inside and ji.check_chiral_closure_certificate(arr, p, cx.certificate)
    assert ji.in_exceptional(arr, p)
    assert ji.e_sets(arr).zero == []


def test_e_sets_of_named_arrangements():
    es = ji.e_sets(c4.stereo_pair())
    assert es.zero == [0, 1] and es.plusplus == [] and es.plus == [0, 1]
    es = ji.e_sets(c4.example_2())
    assert es.plusplus == [0] and es.plus == [0] and es.zero == []
    es = ji.e_sets(c4.train_track_plus())
    assert not es.domain_nonempty and es.plus == [] and 0 in es.nonneg


def test_stereo_pair_E0_in_closure_with_witness_and_tampered_witness_rejected():
    arr = c4.stereo_pair()
    for u in ([1, 2, 3], [0, 1, 0], [3, -1, -2]):
        p = ji.E_point(arr, 1, u)
        cx = ji.decide_chiral_closure(arr, p)
        assert cx.inside and cx.route == "centre" and ji.check_chiral_closure_witness(arr, p, cx.witness)
        w = dict(cx.witness)
        w["mu"] = -w["mu"]
        assert not ji.check_chiral_closure_witness(arr, p, w)


def test_mixed_E0_point_outside_closure_but_in_C():
    arr = c4.e0_mixed()
    a = Vector([-2, 0, 1])  # n_1.(a,0) = 1 > 0 > -1 = n_2.(a,0)
    p = ji.E_point(arr, 1, arr[1].G @ a)
    holds, sig = ji.e_zero_sign_rule(arr, 1, p[1])
    assert not holds and set(sig.values()) == {1, -1}
    cx = ji.decide_chiral_closure(arr, p)
    assert not cx.inside and ji.check_chiral_closure_certificate(arr, p, cx.certificate)
    assert ji.in_C(arr, p)[0]
    # a tampered certificate (swap the two Motzkin certificates) is rejected
    c = dict(cx.certificate)
    b = dict(c["b1"])
    t = b["tangent_cone_infeasible"]
    b["tangent_cone_infeasible"] = {"+": t["-"], "-": t["+"]}
    c["b1"] = b
    assert not ji.check_chiral_closure_certificate(arr, p, c)


def test_empty_domain_closure_empty():
    arr = c4.train_track_plus()
    p = ji.E_point(arr, 0, [1, 2, 3])
    cx = ji.decide_chiral_closure(arr, p)
    assert not cx.inside and "domain_empty" in cx.certificate
    assert ji.check_chiral_closure_certificate(arr, p, cx.certificate)


def test_collinear_point_of_epipoles():
    arr = c4.collinear_e_outside()
    e = ji.point_of_epipoles(arr)
    x = ji.decide_chiral_joint_image(arr, e)
    assert x.joint.inside and len(x.joint.fibre) == 2
    assert not x.inside and ji.check_chiral_answer(arr, e, x)
    assert not ji.decide_chiral_closure(arr, e).inside and ji.in_C(arr, e)[0]
    st_ = c4.stereo_pair()
    e2 = ji.point_of_epipoles(st_)
    x2 = ji.decide_chiral_joint_image(st_, e2)
    assert x2.inside and ji.check_chiral_answer(st_, e2, x2)


def test_lemma_7_proof_identities_can_fail():
    """The proof machinery is not vacuous: the identity with the roles of (22)/(23) swapped is not zero."""
    import sys
    from exactchiral.claims.proofs import proofs_dir
    sys.path.insert(0, str(proofs_dir()))
    from _lemma7 import cross, dot, free

    D1, D2, q4, u1, u2, beta = free()
    x12 = cross(u1, u2)
    wrong = q4 * dot(x12, cross(beta, u1)) - D2 * dot(x12, x12)
    assert not wrong.is_zero()
    right = q4 * dot(x12, cross(beta, u1)) - D1 * dot(x12, x12)
    assert right.is_zero()


@st.composite
def instances(draw):
    src = HypothesisSource(draw)
    try:
        return c4.gen_point_instance(src)
    except GenerationFailed:
        from hypothesis import reject
        reject()


@settings(max_examples=25, deadline=None)
@given(instances())
def test_property_decisions_are_certified_and_consistent(inst):
    arr, p = inst["arrangement"], inst["p"]
    x = ji.decide_chiral_joint_image(arr, p)
    assert ji.check_chiral_answer(arr, p, x)
    cx = ji.decide_chiral_closure(arr, p)
    if cx.inside:
        assert ji.check_chiral_closure_witness(arr, p, cx.witness)
        assert ji.in_C(arr, p)[0]                      # Lemma 1: closure(X_A) ⊆ C_A
        assert ji.decide_joint_image_closure(arr, p).inside
    else:
        assert ji.check_chiral_closure_certificate(arr, p, cx.certificate)
    if x.inside:
        assert cx.inside
    cl = ji.decide_joint_image_closure(arr, p)
    assert cl.inside == ji.MultiviewConstraints(arr).contains(p)
