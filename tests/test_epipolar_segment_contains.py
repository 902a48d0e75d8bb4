"""Arc.contains (exactchiral.chirality.epipolar_segment): membership of a point in an arc of an epipolar line,
against the predicate the arcs were built from, and against the independent closure decision of the joint image
(decide_chiral_closure) for the chiral epipolar segment."""

from fractions import Fraction

import pytest
from hypothesis import given, settings, strategies as st

from exactchiral import generate as gen
from exactchiral.chirality import joint_image as ji
from exactchiral.chirality.epipolar_segment import Arc, QNum, arcs_from_predicate, chiral_epipolar_segment
from exactchiral.errors import PointError
from exactchiral.numbers import Vector

O, V = (Fraction(0), Fraction(0), Fraction(1)), (Fraction(1), Fraction(0), Fraction(0))  # p(s) = (s, 0, 1)


def at(s):
    """The point of the line y = 0 with parameter s (None: its point at infinity)."""
    return Vector([1, 0, 0]) if s is None else Vector([s, 0, 1])


def samples(crit):
    xs = sorted(set(crit))
    out = [None] + xs + [xs[0] - 1, xs[-1] + 1] if xs else [None, Fraction(0), Fraction(5)]
    out += [(a + b) / 2 for a, b in zip(xs, xs[1:])]
    return out


@st.composite
def predicates(draw):
    """A set of rational critical parameters and a truth value for every cell around the circle."""
    crit = sorted(set(draw(st.lists(st.fractions(-20, 20, max_denominator=6), min_size=0, max_size=4))))
    n_cells = 2 * len(crit) + 2 if crit else 2
    vals = draw(st.lists(st.booleans(), min_size=n_cells, max_size=n_cells))
    return crit, vals


def predicate_of(crit, vals):
    """pred(s) for the cells of arcs_from_predicate's circle order: pt(c_0), (c_0, c_1), ..., pt(c_k), (c_k, inf),
    pt(inf), (inf, c_0)."""
    def pred(s):
        x = None if s is None else s.a
        if not crit:
            return vals[1] if x is None else vals[0]
        if x is None:
            return vals[2 * len(crit)]
        for k, c in enumerate(crit):
            if x == c:
                return vals[2 * k]
        if x < crit[0]:
            return vals[2 * len(crit) + 1]
        k = max(i for i, c in enumerate(crit) if c < x)
        return vals[2 * k + 1]
    return pred


@given(predicates())
def test_the_union_of_the_arcs_contains_exactly_the_points_of_the_predicate(cp):
    crit, vals = cp
    pred = predicate_of(crit, vals)
    arcs, _ = arcs_from_predicate(pred, [QNum(c) for c in crit], O, V)
    for s in samples(crit):
        inside = [a.contains(at(s)) for a in arcs]
        assert any(inside) == pred(None if s is None else QNum(s)), (crit, vals, s)
        assert sum(inside) <= 1  # the arcs are disjoint


def test_irrational_ends():
    r = QNum(Fraction(0), Fraction(1), Fraction(2))  # sqrt 2
    arcs, _ = arcs_from_predicate(lambda s: s is not None and QNum(Fraction(-10)).cmp(s) < 0 and s.cmp(r) <= 0,
                                  [r, QNum(Fraction(-10))], O, V)
    (arc,) = arcs
    assert arc.contains(at(Fraction(141, 100))) and not arc.contains(at(Fraction(142, 100)))
    assert not arc.contains(at(Fraction(-10))) and arc.contains(at(Fraction(-9)))
    assert not arc.contains(at(None))


def test_points_off_the_line_and_the_whole_line():
    arcs, _ = arcs_from_predicate(lambda s: s is not None and s.a > 0, [QNum(Fraction(0))], O, V)
    (arc,) = arcs
    assert arc.contains([3, 0]) and arc.contains(Vector([6, 0, 2])) and arc.contains(Vector([-6, 0, -2]))
    assert not arc.contains([3, 1])
    line = Arc("line", None, None, (True, True), True)
    assert line.contains([3, 1]) and not line.contains([3, 1], line=[0, 1, 0]) and line.contains([3, 0], [0, 1, 0])
    with pytest.raises(PointError):
        arc.contains([0, 0, 0])


@settings(max_examples=20)
@given(st.integers(0, 10 ** 6))
def test_the_chiral_segment_contains_exactly_the_closure_points(seed):
    """For two cameras and p_1, the points p_2 = A_2 q of the epipolar line (q on the preimage ray of p_1) are in
    the closure arcs iff (p_1, p_2) is in the closure of X_A — decided independently by decide_chiral_closure."""
    src = gen.RandomSource(seed)
    arr = gen.arrangement(src, m=2, height=4)
    if src.boolean():
        arr = gen.facing(src, arr, height=4)[0]
    p1 = gen.integer_vector(src, 3, 4)
    try:
        seg = chiral_epipolar_segment(arr[0], arr[1], p1)
    except PointError:  # p_1 is the epipole
        return
    c1, a1 = arr.centers[0], Vector(list(arr[0].G.solve(p1)) + [0])
    for alpha, beta in [(1, 0), (0, 1), (0, -1)] + [(src.integer(-6, 6), src.integer(-6, 6)) for _ in range(8)]:
        q = c1 * alpha + a1 * beta
        if q.is_zero() or (arr[1].matrix @ q).is_zero():
            continue
        p2 = arr[1].matrix @ q
        want = ji.decide_chiral_closure(arr, [p1, p2]).inside
        assert any(a.contains(p2, seg.line) for a in seg.closure) == want
    off = seg.line  # l . l > 0: the point with the line's coordinates is off the line
    assert not any(a.contains(off, seg.line) for a in seg.closure)
    assert not any(a.contains(off) for a in seg.closure if a.kind != "line")


def test_arcs_that_read_two_ways_are_refused():
    """An arc from s to the same s closed at one end only, or one passing infinity while ending there: contains
    refuses it (the checker too, tests/test_mutation_kills_epipolar.py); the well-formed coincident-end arcs read
    as documented."""
    from exactchiral.chirality.epipolar_segment import P1Point
    from exactchiral.errors import InputError

    def pt(s):
        return P1Point(None if s is None else QNum(Fraction(s)), O, V)

    for start, end, closed, thru in ((2, 2, (True, False), True), (2, 2, (False, True), False),
                                     (None, None, (True, False), False), (None, 3, (False, False), True),
                                     (1, None, (True, True), True)):
        with pytest.raises(InputError, match="this arc"):
            Arc("arc", pt(start), pt(end), closed, thru).contains(at(Fraction(5)))
    hole = Arc("arc", pt(2), pt(2), (False, False), True)         # the line less s = 2
    assert not hole.contains(at(Fraction(2))) and hole.contains(at(Fraction(7))) and hole.contains(at(None))
    whole = Arc("arc", pt(2), pt(2), (True, True), True)
    assert whole.contains(at(Fraction(2))) and whole.contains(at(Fraction(-7))) and whole.contains(at(None))
    empty = Arc("arc", pt(2), pt(2), (False, False), False)
    assert not any(empty.contains(at(s)) for s in (Fraction(2), Fraction(3), None))
    point = Arc("arc", pt(2), pt(2), (True, True), False)
    assert point.contains(at(Fraction(2))) and not point.contains(at(Fraction(3)))
