"""Seed 002 §4:10: cheiral sequences, Theorem 4.24 (with and without eta_i != 0), Rothwell's construction, and
the exact count of sequences of n+2 points (witness point sets and Gordan certificates)."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral import generate as gen
from exactchiral.chirality import cheiral_sequences as cs
from exactchiral.chirality import hartley as hm
from exactchiral.claims.hartley_mundy import part4 as cl
from exactchiral.cones.certificates import check_feasibility
from exactchiral.errors import PointError, ShapeError
from exactchiral.numbers import Vector, sign

SEEDS = st.integers(0, 10 ** 9)


@pytest.mark.parametrize("n, classes, missing", [(2, 7, (1, -1, -1, 1)), (3, 15, (1, -1, -1, -1, 1)),
                                                 (4, 31, (1, -1, -1, -1, -1, 1))])
def test_count_of_sequences(n, classes, missing):
    cnt = cs.enumerate_sequences(n)
    assert cnt.classes == classes == 2 ** (n + 1) - 1
    assert list(cnt.excluded) == [missing]
    for s, res in cnt.excluded.items():
        assert check_feasibility(cnt.questions[s], res)
        assert res.certificate.kind == "gordan"
    for s, (l, pts) in cnt.occurring.items():
        assert cs.cheiral_sequence(pts).signs == s
        assert all(p[n] == 1 for p in pts)


def test_count_other_basis():
    """The count does not depend on the basis; the missing class is sign(mu) of that basis."""
    basis = [hm.homogeneous(p) for p in ((0, 0), (2, 0), (1, 3), (1, 1))]  # (1, 1) inside the triangle
    cnt = cs.enumerate_sequences(2, basis)
    mu = cs.basis_dependence(basis)
    assert cnt.classes == 7 and list(cnt.excluded) == [cs.normalise_sign([sign(m) for m in mu])]


def test_geometric_classes_2d_and_3d():
    assert cl.check_seven({}).ok and cl.check_fifteen({}).ok
    basis = cs.canonical_basis(2)
    assert cs.configuration_class(basis) == ("convex", ((0, 3), (1, 2)))
    assert cs.cheiral_sequence(basis).signs == (1, 1, 1, 1)


def test_e5_and_eta_zero():
    assert cl.e5_evidence().ok


@given(SEEDS)
@settings(max_examples=50)
def test_theorem_4_24(seed):
    inst = cl.gen_sequence(gen.RandomSource(seed))
    out = cl.check_theorem_4_24(inst)
    assert out.ok, out.detail
    out2 = cl.check_eta_zero(inst)
    assert out2.ok, out2.detail
    assert cl.check_radon(inst).ok and cl.check_cheiral_sequence_definition(inst).ok


@given(SEEDS)
@settings(max_examples=30)
def test_rothwell_construction(seed):
    inst = cl.gen_four_points(gen.RandomSource(seed))
    assert cl.check_construction_2d(inst).ok


def test_value_and_display():
    assert cs.sequence_value((1, -1, -1, 1)) == abs(1 - 3 - 9 + 27)
    assert cs.sequence_value((-1, 1, 1, -1)) == cs.sequence_value((1, -1, -1, 1))
    assert cs.binary_string((1, -1, -1, 1)) == "0110" and cs.binary_string((-1, -1, 0)) == "00*"


def test_errors():
    with pytest.raises(ShapeError):
        cs.cheiral_sequence([[0, 0, 1], [1, 0, 1], [0, 1, 1]])
    with pytest.raises(PointError):
        cs.cheiral_sequence([[0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 0]])
    with pytest.raises(PointError):
        cs.cheiral_sequence([[0, 0, 1], [1, 0, 1], [2, 0, 1], [1, 1, 1]])  # three collinear
    with pytest.raises(PointError):
        cs.rothwell_line([Vector([0, 0, 1]), Vector([1, 0, 1]), Vector([2, 0, 1]), Vector([1, 1, 1])])


def test_algorithm_from_views():
    inst = cl.gen_experiment(gen.RandomSource(3))
    a = cl.check_algorithm(inst)
    b = cl.check_view_pairs(inst)
    assert a.ok and b.ok and not a.vacuous and not b.vacuous
