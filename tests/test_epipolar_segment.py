"""Tests of exactchiral.chirality.epipolar_segment (seed 000 Example 2, Figs. 6-7)."""

import json
from fractions import Fraction

import pytest

from exactchiral import generate as gen
from exactchiral.chirality import epipolar_segment as es
from exactchiral.chirality import joint_image as ji
from exactchiral.claims.chiral_domain import section4 as c4
from exactchiral.errors import PointError
from exactchiral.generate import RandomSource
from exactchiral.numbers import Vector


def test_example_2_printed_point():
    arr = c4.example_2()
    seg = es.chiral_epipolar_segment(arr[0], arr[1], [-4, 0, 1])
    assert seg.consistent and seg.epipole_in_closure
    (cl,) = seg.closure
    assert cl.kind == "arc" and cl.closed == (True, True)
    assert {tuple(cl.start.point_list()), tuple(cl.end.point_list())} == {(1, 1, 1), (-4, 0, 1)}
    (mt,) = seg.matches
    ends = {tuple(mt.start.point_list()): mt.closed[0], tuple(mt.end.point_list()): mt.closed[1]}
    assert ends == {(-4, 0, 1): True, (1, 1, 1): False}   # e_21 (the centre's image) is not a match
    (op,) = seg.open
    assert op.closed == (False, False)
    json.dumps(seg.to_json())
    assert es.degrees_on_chart(arr[0], arr[1], [-4, 0, 1]) == [2, 1, 1]


def test_epipole_e12_rejected():
    arr = c4.example_2()
    with pytest.raises(PointError):
        es.chiral_epipolar_segment(arr[0], arr[1], arr.epipole(0, 1) * 3)


def test_qnum_exact_order():
    r2 = es.QNum(Fraction(0), Fraction(1), Fraction(2))
    assert es.QNum(Fraction(1414, 1000)) < r2 < es.QNum(Fraction(1415, 1000))
    assert es.QNum(Fraction(0), Fraction(2), Fraction(2)).cmp(es.QNum(Fraction(0), Fraction(1), Fraction(8))) == 0
    a = es.QNum(Fraction(1), Fraction(1), Fraction(3))     # 1 + sqrt 3 = 2.732
    b = es.QNum(Fraction(0), Fraction(1), Fraction(7))     # sqrt 7 = 2.6458
    assert b < a and not a < b
    assert es.QNum(Fraction(3), Fraction(-1), Fraction(9)).sign() == 0


def test_irrational_roots_and_arc_through_infinity():
    roots = es.binary_form_roots([-2, 0, 1])                # s^2 - 2
    assert [r.sign() for r in roots] == [-1, 1] and not roots[0].is_rational
    f = [-2, 0, 1]
    arcs, _ = es.arcs_from_predicate(lambda s: es._eval_sign(f, s) >= 0, roots, (0, 0, 1), (1, 0, 0))
    (arc,) = arcs
    assert arc.through_infinity and arc.closed == (True, True)
    assert arc.start.s == roots[1] and arc.end.s == roots[0]
    arcs, _ = es.arcs_from_predicate(lambda s: es._eval_sign(f, s) < 0, roots, (0, 0, 1), (1, 0, 0))
    (arc,) = arcs
    assert not arc.through_infinity and arc.closed == (False, False)
    j = arc.to_json()  # irrational ends in the package's JSON number form a + b sqrt(d), d squarefree
    assert j["from"]["s"] == {"a": 0, "b": -1, "sqrt": 2} and j["to"]["s"] == {"a": 0, "b": 1, "sqrt": 2}
    assert j["from"]["point"] == [{"a": 0, "b": -1, "sqrt": 2}, 0, 1]
    # a single point and the whole line
    g = [0, 0, 1]                                           # s^2: zero only at s = 0 ... and at infinity? no
    arcs, _ = es.arcs_from_predicate(lambda s: es._eval_sign(g, s) <= 0, es.binary_form_roots(g), (0, 0, 1),
                                     (1, 0, 0))
    assert [a.kind for a in arcs] == ["point"]
    arcs, _ = es.arcs_from_predicate(lambda s: True, [], (0, 0, 1), (1, 0, 0))
    assert arcs[0].kind == "line"


def _sample_points(seg):
    """Rational parameters s (and infinity) on the line, for membership cross-checks."""
    return [None] + [es.QNum(Fraction(k, 3)) for k in range(-30, 31)]


def _eq(x, y):
    return (x is None and y is None) or (x is not None and y is not None and x.cmp(y) == 0)


def _in_arc(a, s):
    """Membership of s (QNum or None = infinity) in an arc running from start to end in increasing s."""
    if a.kind == "line":
        return True
    lo, hi = a.start.s, a.end.s
    if a.kind == "point":
        return _eq(s, lo)
    if _eq(s, lo):
        return a.closed[0]
    if _eq(s, hi):
        return a.closed[1]
    if lo is None:
        return s is not None and s.cmp(hi) < 0
    if hi is None:
        return s is not None and s.cmp(lo) > 0
    if lo.cmp(hi) < 0:
        return s is not None and lo.cmp(s) < 0 and s.cmp(hi) < 0
    return s is None or s.cmp(lo) > 0 or s.cmp(hi) < 0


def _in_arcs(arcs, s):
    return any(_in_arc(a, s) for a in arcs)


def test_random_pairs_agree_with_pointwise_decisions():
    """For random camera pairs (det G of both signs, D_A empty or not) and random p_1, the arcs agree with the
    independent pointwise decisions (X_A, closure of X_A) at rational points of the line."""
    checked = 0
    for i in range(25):
        src = RandomSource(100 + i)
        arr = gen.arrangement(src, m=2, height=4)
        if src.boolean():
            arr = gen.facing(src, arr, height=4)[0]
        p1 = gen.integer_vector(src, 3, 4)
        try:
            seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
        except PointError:
            continue
        assert seg.consistent
        for s in _sample_points(seg):
            pt = seg.v if s is None else seg.o + seg.v * Fraction(s.a)
            p = [p1, pt]
            if projectively_eq(pt, seg.epipole):
                continue
            assert _in_arcs(seg.closure, s) == ji.decide_chiral_closure(arr, p).inside
            assert _in_arcs(seg.matches, s) == ji.decide_chiral_joint_image(arr, p).inside
            checked += 1
    assert checked > 500


def projectively_eq(u, v):
    from exactchiral.numbers import projectively_equal
    return projectively_equal(u, v)
