"""check_epipolar_segment against an independent oracle, on answers written in any chart of the line (issue 14).

An answer's parametrisation p(s) = o + s v is the user's choice: any two independent points o, v of the epipolar line
will do, and in a chart whose v is a finite point of the segment the arcs pass through s = infinity.  Here the
solver's answer is rewritten exactly in such charts (the Moebius change of parameter s' = (s - s0) / (s1 - s) for
o' = p(s0), v' = p(s1)), and then perturbed in every way that keeps it well formed: an end's closedness, the
through-infinity flag, an end moved by 1/1000 or to infinity, an arc dropped or cut down to its two ends, a point
added at the epipole e_21, at infinity or at an end, a ray beyond the outermost end, the arcs listed in another
order (the same set).  The checker must accept exactly the answers whose three sets equal the solver's, decided
here by :func:`same_set`: membership of sample points by :meth:`Arc.contains` (points of P^2, not parameters) at
every end of both answers, between consecutive ends, beyond the outermost ones and at infinity -- both sets are
unions of arcs with ends among those values, so that decides equality.  Also: the epipole e_21 at infinity
(camera 1's centre on camera 2's principal plane), an empty domain D_A (every set must be empty) and an
irrational end (rejected).
"""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import pytest

from exactchiral.chirality import epipolar_segment as es
from exactchiral.claims.chiral_domain import _joint_image as c4
from exactchiral.geometry import Arrangement, Camera
from exactchiral.numbers import Vector

FIELDS = ("closure", "matches", "open")


def _point(seg, s):
    """o + s v (v for s = None) of the answer's chart, a homogeneous 3-vector."""
    o, v = Vector(seg.o), Vector(seg.v)
    return v if s is None else o + v * s


def _param(seg, p):
    """The parameter of the point p of the line in the answer's chart (None = infinity)."""
    q = es._s_of(Vector(p), Vector(seg.o), Vector(seg.v))
    return None if q is None else q.a


def _ends(seg, arcs):
    out = set()
    for a in arcs:
        if a.kind != "line":
            out |= {x.s.a for x in (a.start, a.end) if x.s is not None}
    return out


def same_set(claimed_seg, claimed, truth_seg, truth) -> bool:
    """Do the arcs ``claimed`` (in claimed_seg's chart) and ``truth`` (in truth_seg's) hold the same points?"""
    vals = _ends(claimed_seg, claimed)
    for a in truth:
        if a.kind != "line":
            for x in (a.start, a.end):
                t = _param(claimed_seg, _point(truth_seg, None if x.s is None else x.s.a))
                if t is not None:
                    vals.add(t)
    e = _param(claimed_seg, truth_seg.epipole)
    if e is not None:
        vals.add(e)
    pts = sorted(vals)
    samples = [None] + pts + [(u + t) / 2 for u, t in zip(pts, pts[1:])]
    samples += [pts[0] - 1, pts[-1] + 1] if pts else [Fraction(0)]
    line = Vector(truth_seg.line)
    for s in samples:
        p = _point(claimed_seg, s)
        if any(a.contains(p, line) for a in claimed) != any(a.contains(p, line) for a in truth):
            return False
    return True


def _mobius(s, s0, s1):
    """s' of the point p(s) in the chart o' = p(s0), v' = p(s1) (s1 > s0: the direction of s is kept)."""
    if s is None:
        return Fraction(-1)
    if s == s1:
        return None
    return (s - s0) / (s1 - s)


def _passes(arc, s1) -> bool:
    """Does the arc pass the finite parameter s1 strictly between its ends (in its direction of increasing s)?"""
    a = None if arc.start.s is None else arc.start.s.a
    b = None if arc.end.s is None else arc.end.s.a
    if arc.through_infinity:
        return (a is not None and s1 > a) or (b is not None and s1 < b)
    return (a is None or s1 > a) and (b is None or s1 < b)


def rechart(seg, s0, s1):
    """The same answer in the chart o' = p(s0), v' = p(s1) (exact)."""
    o, v = _point(seg, s0), _point(seg, s1)

    def pt(x):
        t = _mobius(None if x.s is None else x.s.a, s0, s1)
        return es.P1Point(None if t is None else es.QNum(t), tuple(o), tuple(v))

    def arc(a):
        if a.kind == "line":
            return a
        if a.kind == "point":
            p = pt(a.start)
            return es.Arc("point", p, p, (True, True), False)
        return es.Arc("arc", pt(a.start), pt(a.end), a.closed, _passes(a, s1))

    new = replace(seg, o=o, v=v, **{f: [arc(a) for a in getattr(seg, f)] for f in FIELDS})
    new.epipole_s = None
    return new


def _qpt(seg, s):
    return es.P1Point(None if s is None else es.QNum(Fraction(s)), tuple(seg.o), tuple(seg.v))


def _unambiguous(arc) -> bool:
    """An arc whose two ends are one parameter with different closedness, or that passes s = infinity while ending
    there, reads two ways: the checker refuses it as a format error (and Arc.contains as bad input)."""
    if arc.kind != "arc":
        return True
    a, b = arc.start.s, arc.end.s
    if arc.through_infinity and (a is None or b is None):
        return False
    same = (a is None and b is None) or (a is not None and b is not None and a == b)
    return not (same and arc.closed[0] != arc.closed[1])


def perturbations(seg):
    """Variants of the answer seg: some right, most wrong, a few ill-formed (:func:`_unambiguous`)."""
    e = _param(seg, seg.epipole)
    for f in FIELDS:
        arcs = getattr(seg, f)
        ends = sorted(_ends(seg, arcs))
        yield f, list(reversed(arcs)) + arcs[:1]                 # the same set, in another order, one arc twice
        for k, a in enumerate(arcs):
            rest = arcs[:k] + arcs[k + 1:]
            yield f, rest
            if a.kind != "arc":
                continue
            yield f, rest + [replace(a, closed=(not a.closed[0], a.closed[1]))]
            yield f, rest + [replace(a, closed=(a.closed[0], not a.closed[1]))]
            yield f, rest + [replace(a, through_infinity=not a.through_infinity)]
            yield f, rest + [es.Arc("point", a.start, a.start, (True, True)), es.Arc("point", a.end, a.end,
                                                                                       (True, True))]
            for which in ("start", "end"):
                x = getattr(a, which)
                yield f, rest + [replace(a, **{which: _qpt(seg, None)})]
                if x.s is not None:
                    for d in (Fraction(1, 1000), Fraction(-1, 1000)):
                        yield f, rest + [replace(a, **{which: _qpt(seg, x.s.a + d)})]
        for s in ([e] if e is not None else []) + [None] + ends[:1]:
            yield f, [es.Arc("point", _qpt(seg, s), _qpt(seg, s), (True, True))] + arcs
        if ends:
            yield f, arcs + [es.Arc("arc", _qpt(seg, ends[-1]), _qpt(seg, None), (False, False))]
            yield f, arcs + [es.Arc("arc", _qpt(seg, None), _qpt(seg, ends[0]), (False, False))]
        else:
            yield f, arcs + [es.Arc("arc", _qpt(seg, 0), _qpt(seg, 1), (True, True))]
    yield "matches", seg.closure


def _pairs():
    arr = c4.example_2()
    yield "example 2, p1 = (-4, 0, 1)", arr[0], arr[1], [-4, 0, 1]
    yield "example 2, p1 = (1, 2, 1)", arr[0], arr[1], [1, 2, 1]
    # p_1 at infinity: n_1 vanishes on the whole preimage ray, so e_21 is no root of a form and is listed alone
    yield "example 2, p1 = (1, 2, 0)", arr[0], arr[1], [1, 2, 0]
    # camera 1's centre on camera 2's principal plane: e_21 is a point at infinity of image 2
    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    A2 = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]])
    yield "e_21 at infinity", A1, A2, [1, 1, 1]
    A3 = Camera([[2, 0, 1, 1], [0, 1, 0, -1], [1, 0, 3, 2]])
    yield "a general pair", A1, A3, [1, -2, 1]


@pytest.mark.parametrize("name, A1, A2, p1", list(_pairs()), ids=[p[0] for p in _pairs()])
def test_the_checker_accepts_exactly_the_answers_with_the_right_sets_in_every_chart(name, A1, A2, p1):
    seg = es.chiral_epipolar_segment(A1, A2, p1)
    assert es.check_epipolar_segment(A1, A2, p1, seg)
    ends = sorted(_ends(seg, seg.closure) | _ends(seg, seg.matches)) or [Fraction(0)]
    inner = (ends[0] + ends[-1]) / 2 if len(ends) > 1 else ends[0] + 1
    charts = [seg, rechart(seg, ends[0] - 3, inner)]          # v' inside the segment: arcs through infinity
    assert any(a.through_infinity for c in charts[1:] for f in FIELDS for a in getattr(c, f)) or not seg.closure
    rejected = accepted = ill_formed = 0
    for chart in charts:
        assert es.check_epipolar_segment(A1, A2, p1, chart)
        for field, arcs in perturbations(chart):
            claim = replace(chart, **{field: arcs})
            if not all(_unambiguous(a) for a in arcs):
                with pytest.raises(es.CertificateFormatError, match=f"{field}\\[\\d+\\]: the arc "):
                    es.check_epipolar_segment(A1, A2, p1, claim)
                ill_formed += 1
                continue
            right = all(same_set(claim, getattr(claim, f), seg, getattr(seg, f)) for f in FIELDS)
            assert es.check_epipolar_segment(A1, A2, p1, claim) == right, (name, field, arcs)
            rejected += not right
            accepted += right
    assert rejected > 20 and accepted >= 4 and ill_formed >= 1


def test_the_epipole_at_infinity_has_no_parameter_and_its_hole_is_checked():
    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    A2 = Camera([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]])
    seg = es.chiral_epipolar_segment(A1, A2, [1, 1, 1])
    assert seg.epipole[2] == 0 and _param(seg, seg.epipole) is None
    assert es.check_epipolar_segment(A1, A2, [1, 1, 1], seg)
    # the closure reaches e_21, the matches stop short of it; in a chart whose v is another point of the line the
    # epipole has a finite parameter, and the hole in `matches` is still checked
    assert seg.epipole_in_closure and seg.closure != seg.matches
    assert not es.check_epipolar_segment(A1, A2, [1, 1, 1], replace(seg, matches=seg.closure))
    ends = sorted(_ends(seg, seg.closure))
    chart = rechart(seg, ends[0] - 2, ends[0] - 1)
    assert _param(chart, seg.epipole) is not None
    assert es.check_epipolar_segment(A1, A2, [1, 1, 1], chart)
    assert not es.check_epipolar_segment(A1, A2, [1, 1, 1], replace(chart, matches=chart.closure))


def test_an_empty_domain_admits_only_empty_sets():
    from exactchiral.claims.chiral_domain import _common
    from exactchiral.generate import RandomSource

    A1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    arr = _common.empty_domain_arrangement(RandomSource(5), Arrangement([A1]))
    assert arr.m == 2
    A1, A2 = arr[0], arr[1]
    p1 = [1, 2, 1]
    seg = es.chiral_epipolar_segment(A1, A2, p1)
    assert not seg.domain_nonempty and not seg.closure and not seg.matches and not seg.open
    assert es.check_epipolar_segment(A1, A2, p1, seg)
    some = es.Arc("arc", _qpt(seg, 0), _qpt(seg, 1), (True, True))
    for f in FIELDS:
        assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, **{f: [some]}))
        assert not es.check_epipolar_segment(A1, A2, p1, replace(seg, **{f: [es.Arc("line", None, None,
                                                                                    (True, True), True)]}))


def test_an_irrational_end_is_rejected():
    arr = c4.example_2()
    p1 = [-4, 0, 1]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    (cl,) = seg.closure
    irr = es.P1Point(es.QNum(Fraction(0), Fraction(1), Fraction(2)), cl.start.o, cl.start.v)
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[replace(cl, end=irr)]))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, open=seg.open + [
        es.Arc("point", irr, irr, (True, True))]))


def test_every_arc_after_a_whole_line_is_still_read():
    """p_1 = (1, 2, 0) in Example 2: the closure is the whole line.  An arc listed after the line is read all the
    same: an irrational end makes the answer wrong, a malformed arc is a format error."""
    arr = c4.example_2()
    p1 = [1, 2, 0]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    (line,) = seg.closure
    assert line.kind == "line" and es.check_epipolar_segment(arr[0], arr[1], p1, seg)
    irr = es.P1Point(es.QNum(Fraction(0), Fraction(1), Fraction(2)), tuple(seg.o), tuple(seg.v))
    assert not es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[line, es.Arc(
        "point", irr, irr, (True, True))]))
    bad = es.Arc("arc", _qpt(seg, 0), _qpt(seg, 1), (True, 1))
    with pytest.raises(es.CertificateFormatError, match="closure\\[1\\]: closed is a pair of bools"):
        es.check_epipolar_segment(arr[0], arr[1], p1, replace(seg, closure=[line, bad]))
