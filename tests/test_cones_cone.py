"""Polyhedral cones (seed 000 §2): duals, lineality, the three interiors, Remark 1, membership certificates."""

import pytest
from hypothesis import given, settings, strategies as st

from exactchiral.cones.certificates import (check_cone_membership, check_dual_membership, check_dual_strict,
                                            check_remark1)
from exactchiral.cones.cone import Cone, remark1_lp
from exactchiral.errors import ShapeError

gens = st.integers(1, 5).flatmap(
    lambda l: st.lists(st.lists(st.integers(-2, 2), min_size=3, max_size=3), min_size=l, max_size=l))


@settings(max_examples=40, deadline=None)
@given(gens)
def test_biduality_and_pointedness_dimension_duality(U):
    K = Cone(U)
    D = K.dual()
    for u in U:  # K ⊆ K**
        assert D.dual_contains(u).member
    for g in D.dual().generators:  # K** ⊆ K
        m = K.contains(g)
        assert m.member and check_cone_membership(U, g, m.certificate)
    assert K.is_pointed == (D.dim == 3)
    assert (K.dim == 3) == D.is_pointed
    assert K.dual_dim == D.dim and K.dual_is_pointed == D.is_pointed


@settings(max_examples=40, deadline=None)
@given(gens, st.lists(st.integers(-3, 3), min_size=3, max_size=3))
def test_membership_certificates_verify(U, x):
    K = Cone(U)
    m = K.contains(x)
    assert check_cone_membership(U, x, m.certificate)
    assert check_dual_membership(U, x, K.dual_contains(x).certificate)
    assert check_dual_strict(U, x, K.strict_dual_contains(x).certificate)


@settings(max_examples=40, deadline=None)
@given(gens)
def test_split_and_interiors(U):
    K = Cone(U)
    L, W = K.split()
    Kw = Cone([list(w) for w in W], ambient=3)
    assert Kw.is_pointed
    assert K.in_relative_interior(K.relative_interior_point()).member
    r = K.remark1()
    assert check_remark1([list(v) for v in L], [list(w) for w in W], r)
    # with the split of Cone.split (no w_j in L) the LP optimum is 1: relint K* is never empty
    assert r.value == 1
    assert K.dual_relative_interior_contains(r.y).member
    # strict set ⊆ int K* ⊆ relint K*
    for y in ([1, 0, 0], [0, 1, 1], [1, 1, 1], [-1, 2, 0], list(r.y)):
        s, i, ri = K.strict_dual_contains(y), K.dual_interior_contains(y), K.dual_relative_interior_contains(y)
        assert (not s.member or i.member) and (not i.member or ri.member)


def test_three_interiors_differ():
    line_plus = Cone([[1, 0], [-1, 0], [0, 1]])  # not pointed: K* = {y1 = 0, y2 >= 0}
    y = [0, 1]
    assert line_plus.dual_relative_interior_contains(y).member
    assert not line_plus.dual_interior_contains(y).member
    assert not line_plus.strict_dual_contains(y).member
    zero_gen = Cone([[1, 0], [0, 1], [0, 0]])  # pointed, with a zero generator
    assert zero_gen.dual_interior_contains([1, 1]).member
    assert not zero_gen.strict_dual_contains([1, 1]).member
    flat = Cone([[1, 0, 0], [0, 1, 0]])  # not full-dimensional: relint != int on the primal side
    assert flat.in_relative_interior([1, 1, 0]).member and not flat.in_interior([1, 1, 0]).member


def test_remark1_value_zero_has_a_dual_bound():
    # A = [1 0]: y1 = 0; w = e1 lies in L: no y in ker A has y^T w > 0
    r = remark1_lp([[1, 0]], [[1, 0]])
    assert r.value == 0 and check_remark1([[1, 0]], [[1, 0]], r)
    # tampering with the bound is caught
    t = type(r)(r.value, r.y, mu=type(r.mu)([2]), z=r.z)
    assert not check_remark1([[1, 0]], [[1, 0]], t)


def test_membership_out_certificate_and_tampering():
    U = [[1, 0], [1, 1]]
    K = Cone(U)
    m = K.contains([0, 1])
    assert not m.member and check_cone_membership(U, [0, 1], m.certificate)
    assert not check_cone_membership(U, [2, 1], m.certificate)  # a different question
    assert not check_cone_membership(U, [0, 1], ("in", [0, 1]))


def test_bad_input():
    with pytest.raises(ShapeError):
        Cone([[1, 2], [3]])
    with pytest.raises(ShapeError):
        Cone([])
    with pytest.raises(ShapeError):
        Cone([[1, 2]]).contains([1, 2, 3])
    assert Cone([], ambient=2).contains([0, 0]).member
