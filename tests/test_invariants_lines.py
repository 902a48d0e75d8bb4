"""Four lines: (3.3)-(3.7), the degenerate cases by meeting pattern, transversals over Q(sqrt D) (rational,
irrational, complex), the corrected (3.13), completeness and the isotropy, and the collineation checker (which
must reject well-formed wrong witnesses)."""

from __future__ import annotations

import pytest
from flint import fmpq

from exactchiral.claims.hartley_mundy import _part3_instances as gi
from exactchiral.generate import RandomSource
from exactchiral.invariants import four_lines as fl
from exactchiral.invariants import transversals as tr
from exactchiral.invariants.degenerate import DegenerateConfiguration
from exactchiral.invariants.equivalence import (collineation_space, find_collineation, maps_configuration,
                                                stabilizer_dimension)
from exactchiral.numbers import Matrix, Vector, identity, projectively_equal


def src(tag):
    return RandomSource(f"lines-{tag}")


def test_bracket_is_the_plucker_reciprocal_product():
    for k in range(20):
        l1, l2 = gi.line(src(k)), gi.line(src(k + 100))
        assert fl.line_bracket(l1, l2) == tr.reciprocal(tr.plucker(*l1), tr.plucker(*l2))
        assert tr.reciprocal(tr.plucker(*l1), tr.plucker(*l1)) == 0


def test_invariant_vector_from_points_and_from_planes_agree():
    ls = gi.skew_lines(src("dual"), 4)
    assert projectively_equal(fl.invariant_vector(ls), fl.invariant_vector([fl.dual_line(l) for l in ls]))


def test_I1_I2_I3_and_the_vector():
    ls = gi.skew_lines(src("I"), 4)
    I = fl.invariant_vector(ls)
    assert fl.I1(ls) == I[0] / I[1] and fl.I2(ls) == I[0] / I[2] and fl.I3(ls) == fl.I1(ls) / fl.I2(ls)
    n = fl.normalised(I)
    assert n[0] == 1 and projectively_equal(n, I)
    assert fl.normalised(Vector([0, 0, 0])) is None


@pytest.mark.parametrize("pattern,zero", [("generic", False), ("coplanar-triple", True), ("concurrent-triple", True),
                                          ("star", True), ("one-meets-two", False), ("two-pairs", False),
                                          ("path", False)])
def test_degeneracy_by_pattern(pattern, zero):
    for k in range(4):
        ls = gi.patterned_lines(src(f"{pattern}{k}"), pattern)
        I = fl.invariant_vector(ls)
        assert I.is_zero() == zero, (pattern, I)
        reason = fl.degeneracy(ls)
        assert (reason is not None) == zero
        if pattern == "coplanar-triple":
            assert "one plane" in reason
        if pattern == "concurrent-triple":
            assert "one point" in reason and "missing from seed 002" in reason
        if pattern == "star":
            assert "meets the other three" in reason


def test_one_line_meeting_two_leaves_one_component():
    ls = gi.patterned_lines(src("omt"), "one-meets-two", relabel=False)
    if set(fl.meeting_pairs(ls)) == {(0, 1), (0, 2)}:
        assert fl.normalised(fl.invariant_vector(ls)) == Vector([0, 0, 1])


def test_a_line_needs_two_independent_vectors():
    a = Vector([1, 2, 3, 4])
    with pytest.raises(DegenerateConfiguration, match="line 2"):
        fl.as_lines([(a, Vector([0, 0, 0, 1])), (a, a * 3), (a, Vector([1, 0, 0, 0])), (a, Vector([0, 1, 0, 0]))])


def test_transversals_of_a_rational_configuration():
    inst = gi.transversal_configuration(src("rat"), alpha=fmpq(3), beta=fmpq(-2, 5))
    T = tr.transversals(inst["lines"])
    assert T.kind == "rational"
    assert sorted(T.cross_ratios) == sorted([fmpq(3), fmpq(-2, 5)])
    assert all(m.meets_all(inst["lines"]) for m in T.members)


def test_complex_transversals_are_conjugate_and_satisfy_the_corrected_3_13():
    for k in range(3):
        inst = gi.complex_configuration(src(f"cx{k}"))
        T = tr.transversals(inst["lines"])
        assert T.kind == "complex" and T.roots.discriminant < 0
        a1, a2 = T.cross_ratios
        assert a2 == a1.conjugate()
        Q = tr.invariant_quadratic(fl.invariant_vector(inst["lines"]))
        assert Q.vanishes_at(a1) and Q.vanishes_at(a2)
        pl = tr.plucker_transversals(inst["lines"])
        assert pl.kind == "complex"


def test_irrational_real_transversals_and_isolating_intervals():
    ls = gi.skew_lines(src("irr"), 4)
    T = tr.transversals(ls)
    I = fl.invariant_vector(ls)
    Q = tr.invariant_quadratic(I)
    assert all(Q.vanishes_at(a) for a in T.cross_ratios)
    if Q.roots.kind == "real":
        assert len(Q.intervals) == 2
        for (lo, hi), a in zip(Q.intervals, sorted(T.cross_ratios, key=lambda z: float(z.a) + float(z.b) * float(
                z.K.D) ** 0.5)):
            val = float(a.a) + float(a.b) * float(a.K.D) ** 0.5
            assert float(lo) <= val <= float(hi)


def test_the_printed_3_13_fails_and_the_corrected_one_holds_on_the_printed_points():
    from exactchiral.claims.hartley_mundy.part3_transversals import printed_points

    al, be = fmpq(2), fmpq(3)
    I = fl.invariant_vector(printed_points(al, be))
    assert projectively_equal(I, Vector([al * be, (al - 1) * (be - 1), 1]))
    assert not projectively_equal(I, Vector([al * be, 1, 1 + al * be - al - be]))


def test_line_4_on_the_quadric_is_degenerate():
    ls = gi.skew_lines(src("deg"), 3)
    # a fourth line of the same ruling: join points of two transversals... simplest: l_4 = l_1 moved along S is
    # hard; use l_4 = l_1 itself (it lies on S)
    with pytest.raises(DegenerateConfiguration, match="line 4 lies on the quadric"):
        tr.transversals(ls + [ls[0]])


def test_lemma_3_2_construction_matches_linear_algebra():
    ls = gi.skew_lines(src("l32"), 3)
    S = tr.quadric_through_lines(ls)
    lem = tr.lemma_3_2_construction(ls)
    assert len(S) == 1 and lem.exact and all(lem.contains)
    assert Matrix.from_rows([Vector(S[0].entries()), Vector(lem.matrix().entries())]).rank() == 1


def test_completeness_collineation_and_the_isotropy():
    a = gi.transversal_configuration(src("c1"))
    b = gi.transversal_configuration(src("c2"), alpha=a["beta"], beta=a["alpha"])
    H = tr.completeness_collineation(a["lines"], b["lines"])
    assert H is not None and maps_configuration(H, a["lines"], b["lines"])
    assert stabilizer_dimension(a["lines"]) == 2


def test_collineation_checker_rejects_wrong_witnesses():
    a = gi.transversal_configuration(src("w1"))
    b = gi.transversal_configuration(src("w2"), alpha=a["alpha"], beta=a["beta"])
    H = find_collineation(a["lines"], b["lines"])
    assert H is not None and maps_configuration(H, a["lines"], b["lines"])
    Z = Matrix([[0] * 4 for _ in range(4)])
    assert not maps_configuration(Z, a["lines"], b["lines"])                       # the zero matrix
    sing = Matrix.from_rows(H.rows()[:3] + [H.rows()[0]])
    assert not maps_configuration(sing, a["lines"], b["lines"])                   # singular
    assert not maps_configuration(identity(4), a["lines"], b["lines"])            # well-formed, wrong
    assert not maps_configuration(-H, a["lines"], b["lines"][::-1])               # right map, wrong labels
    assert maps_configuration(H * -3, a["lines"], b["lines"])                     # scale is irrelevant


def test_different_invariants_admit_no_collineation():
    a = gi.transversal_configuration(src("n1"), alpha=fmpq(2), beta=fmpq(5))
    b = gi.transversal_configuration(src("n2"), alpha=fmpq(2), beta=fmpq(7))
    space = collineation_space(a["lines"], b["lines"])
    assert all(M.det() == 0 for M in space) and find_collineation(a["lines"], b["lines"]) is None
