"""Seed 002 Part III §3:1.2: lines from two views (Lemma 3.1, (3.2)), the algebraic invariants of four lines
(3.3)-(3.7) and their degenerate cases.

Extraction notes (not errata): the seed calls meeting lines "coincident"; "It is easily seen, that I_3 = I_1/I_2".
"""

from __future__ import annotations

from itertools import combinations

from ...invariants import four_lines as fl
from ...invariants.degenerate import rank_of
from ...invariants.dual import jacobian
from ...invariants.two_views import back_projected_plane, line_from_two_views
from ...numbers import Matrix, Vector, projectively_equal
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from . import _part3_instances as gi

S = "§3:1.2"


def _src(number: str) -> Source:
    return Source("002", S, number)


# --- Lemma 3.1 ----------------------------------------------------------------------------------------------------

def gen_lemma_3_1(src) -> dict:
    A, B = gi.two_cameras(src)
    l3 = gi.line(src)
    off = src.boolean()
    x = gi.ivec(src)
    return {"P": A, "P2": B, "line": l3, "x": x, "x_on_plane": not off}


@checks("hartley-mundy/lemma-3.1", _src("Lemma 3.1, (3.2)"), "lemma", generate=gen_lemma_3_1, default_instances=16,
        directions={"if": 4, "only_if": 4})
def check_lemma_3_1(inst) -> Outcome:
    """The points of P^3 mapped by P onto the image line l form the plane pi = P^T l, which passes through the camera
    centre and contains the line lambda imaged as l; the lines of two views are the intersections P^T l ∩ P'^T l'.

    For the image l = (P a) x (P b) of lambda = ab: pi = P^T l contains a, b and the Cramer centre of P; a
    point x (drawn on pi or at random) maps onto l iff pi . x = 0 (both directions, x tested by projecting it:
    l . (P x) = 0); the plane pair (P^T l, P'^T l') spans the same line as (a, b)."""
    P, P2, (a, b) = inst["P"], inst["P2"], inst["line"]
    l = (P.matrix @ a).cross(P.matrix @ b)
    lp = (P2.matrix @ a).cross(P2.matrix @ b)
    if l.is_zero() or lp.is_zero():
        return Outcome(False, "degenerate although the declared hypothesis holds: " "the line passes through a centre")
    pi = back_projected_plane(P.matrix, l)
    x = inst["x"]
    if inst["x_on_plane"]:
        basis = Matrix([list(pi)]).nullspace()
        x = basis[0] * 2 + basis[1] * (-3) + basis[2]
    contains = pi.dot(a) == 0 and pi.dot(b) == 0 and pi.dot(P.cramer_center) == 0
    image_on_l = l.dot(P.matrix @ x) == 0
    on_plane = pi.dot(x) == 0
    try:
        pa, pb = line_from_two_views(P.matrix, l, P2.matrix, lp)
    except Exception as e:  # the line lies in an epipolar plane
        return Outcome(False, "degenerate although the declared hypothesis holds: " + str(e))
    points = fl.dual_line((pa, pb))
    same_line = rank_of([a, b, points[0], points[1]]) == 2
    ok = contains and image_on_l == on_plane and same_line
    return Outcome(ok, "" if ok else f"contains {contains}, x: image on l {image_on_l} vs on plane {on_plane}, "
                   f"two-view line {same_line}", {"plane": pi, "x_maps_onto_l": image_on_l},
                   direction="only_if" if on_plane else "if")


# --- (3.3): the bracket vanishes iff the lines meet ------------------------------------------------------------

def gen_pair(src) -> dict:
    l1 = gi.line(src)
    if src.boolean():
        l2 = gi.line_through_point(src, gi.point_on(src, l1))
    else:
        l2 = gi.line(src)
    return {"lines": [l1, l2]}


@checks("hartley-mundy/equation-3.3", _src("(3.3) and Degenerate Cases"), "definition", generate=gen_pair,
        default_instances=16, directions={"if": 4, "only_if": 4})
def check_3_3(inst) -> Outcome:
    """|l_i l_j| = det[a_i; b_i; a_j; b_j] vanishes if and only if the four points are coplanar, that is, exactly when
    the two lines meet.

    Witnesses both ways: a zero bracket comes with a common point (the kernel of the four planes through the
    two lines, re-checked on both lines) and a common plane; a nonzero bracket with the four planes spanning
    P^3* (no common point)."""
    l1, l2 = inst["lines"]
    d = fl.line_bracket(l1, l2)
    x = fl.common_point([l1, l2])
    if d == 0:
        ok = x is not None and rank_of([l1[0], l1[1], x]) == 2 and rank_of([l2[0], l2[1], x]) == 2 and \
            rank_of(list(l1) + list(l2)) == 3
        return Outcome(ok, "" if ok else "zero bracket but no common point", {"bracket": d, "common_point": x},
                       direction="only_if")
    planes = list(fl.dual_line(l1)) + list(fl.dual_line(l2))
    ok = x is None and rank_of(planes) == 4
    return Outcome(ok, "" if ok else "nonzero bracket but the lines meet", {"bracket": d}, direction="if")


# --- (3.4)-(3.7): invariance --------------------------------------------------------------------------------------

def gen_four(src) -> dict:
    ls = gi.patterned_lines(src, src.choice(("generic", "generic", "generic", "one-meets-two", "two-pairs")))
    return {"lines": ls, "H": gi.homography(src), "reparametrised": [gi.reparametrise(src, l) for l in ls]}


def _transformed(inst) -> list:
    H = inst["H"]
    return [(H @ a, H @ b) for a, b in inst["reparametrised"]]


@checks("hartley-mundy/equation-3.4", _src("(3.4), (3.5) and their proof"), "proposition", generate=gen_four,
        default_instances=12, proof="hartley_mundy_equation_3_4", expected="proved",
        float_check=lambda inst: float_3_4(inst))
def check_3_4(inst) -> Outcome:
    """I_1 = |l1 l2||l3 l4| / (|l1 l3||l2 l4|) and I_2 = |l1 l2||l3 l4| / (|l1 l4||l2 l3|) do not depend on the points
    chosen on each line and are unchanged by collineations of P^3: changing the points by D_i multiplies |l_i l_j| by
    det D_i det D_j, a collineation H multiplies it by det H.

    On each instance the bracket factors are checked one by one (det D_i det D_j det H), and I_1, I_2 (where
    defined) are equal before and after."""
    ls, rp, H = inst["lines"], inst["reparametrised"], inst["H"]
    new = _transformed(inst)
    D = []
    for (a, b), (a2, b2) in zip(ls, rp):
        # [a2; b2] = D [a; b]: D read off two columns on which [a; b] is invertible
        p, q = next((p, q) for p, q in combinations(range(4), 2) if a[p] * b[q] - a[q] * b[p] != 0)
        S = Matrix([[a[p], a[q]], [b[p], b[q]]])
        T = Matrix([[a2[p], a2[q]], [b2[p], b2[q]]])
        D.append((T @ S.inverse()).det())
    dH = H.det()
    bad = [(i, j) for i, j in combinations(range(4), 2)
           if fl.line_bracket(new[i], new[j]) != fl.line_bracket(ls[i], ls[j]) * D[i] * D[j] * dH]
    same = fl.I1(new) == fl.I1(ls) and fl.I2(new) == fl.I2(ls)
    ok = not bad and same
    return Outcome(ok, "" if ok else f"bracket factors wrong at {bad}, I1/I2 equal {same}",
                   {"I1": fl.I1(ls), "I2": fl.I2(ls)})


def float_3_4(inst) -> FloatOutcome:
    from ...invariants import floating as f

    I = fl.invariant_vector(inst["lines"])
    if I.is_zero():
        return None
    a = f.invariant_vector([[p.to_numpy() for p in l] for l in inst["lines"]])
    b = f.invariant_vector([[p.to_numpy() for p in l] for l in _transformed(inst)])
    d = f.distance_317(a, b)
    return FloatOutcome(d < 1e-6, f"d(I, I') = {d:.2e} in floats")


def gen_meeting_12(src) -> dict:
    """Four lines, in half of the draws with lines 1 and 2 meeting and no other pair meeting; otherwise with a
    random meeting pattern (so that I_1, I_2 or I_3 may be undefined)."""
    import exactchiral.generate as gen

    if not src.boolean():
        return gen_four(src)

    def draw():
        ls = gi.skew_lines(src, 4)
        ls[1] = gi.line_through_point(src, gi.point_on(src, ls[0]))
        return {"lines": ls} if fl.meeting_pairs(ls) == [(0, 1)] else None
    return gen._retry(draw, "four lines of which only 1 and 2 meet", src)


@checks("hartley-mundy/equation-3.6", _src("(3.6)"), "text claim", generate=gen_meeting_12, default_instances=12,
        directions={"if": 3, "only_if": 3})
def check_3_6(inst) -> Outcome:
    """I_3 = |l1 l4||l2 l3| / (|l1 l3||l2 l4|) = I_1 / I_2; if |l1 l2| = 0 then I_1 = I_2 = 0 while I_3 is in general
    nonzero, so I_3 cannot always be deduced from I_1 and I_2.

    Where I_1, I_2, I_3 are defined and I_2 != 0, I_3 = I_1 / I_2; on instances where lines 1 and 2 meet and
    no other pair does, I_1 = I_2 = 0 and I_3 is defined and nonzero ("in general": with another pair meeting,
    I_3 may vanish or be undefined too)."""
    ls = inst["lines"]
    i1, i2, i3 = fl.I1(ls), fl.I2(ls), fl.I3(ls)
    meet12 = fl.meeting_pairs(ls) == [(0, 1)]
    if meet12:
        ok = i1 == 0 and i2 == 0 and i3 is not None and i3 != 0
        return Outcome(ok, "" if ok else f"I1 {i1}, I2 {i2}, I3 {i3}", {"I1": i1, "I2": i2, "I3": i3},
                       direction="only_if")
    if i1 is None or i2 is None or i3 is None or i2 == 0:
        return Outcome(True, "a denominator vanishes", {"I1": i1, "I2": i2, "I3": i3}, direction="if")
    ok = i3 == i1 / i2
    return Outcome(ok, "" if ok else f"I3 {i3} != I1/I2 {i1 / i2}", {"I1": i1, "I2": i2, "I3": i3}, direction="if")


@checks("hartley-mundy/equation-3.7", _src("(3.7)"), "definition", generate=gen_four, default_instances=12)
def check_3_7(inst) -> Outcome:
    """The homogeneous vector I = (|l1 l2||l3 l4|, |l1 l3||l2 l4|, |l1 l4||l2 l3|) is invariant up to scale (and is the
    same whether the lines are given by pairs of points or dually by pairs of planes); it stays defined where a
    denominator of (3.4) or (3.5) vanishes.

    I of the transformed, reparametrised lines is proportional to I; I computed from the plane pairs through
    the lines (nullspaces of [a_i; b_i]) is proportional to I computed from the points; on instances where I_1 or
    I_2 is undefined, I is still nonzero (unless the configuration is degenerate, which gen_four does not draw)."""
    ls = inst["lines"]
    I = fl.invariant_vector(ls)
    I_moved = fl.invariant_vector(_transformed(inst))
    I_planes = fl.invariant_vector([fl.dual_line(l) for l in ls])
    ok = projectively_equal(I, I_moved) and projectively_equal(I, I_planes) and not I.is_zero()
    return Outcome(ok, "" if ok else f"I {I}, moved {I_moved}, planes {I_planes}",
                   {"I": fl.normalised(I), "I1_defined": fl.I1(ls) is not None, "I2_defined": fl.I2(ls) is not None})


def _I12(x):
    pts = [x[k:k + 4] for k in range(0, 32, 4)]
    ls = [(pts[2 * k], pts[2 * k + 1]) for k in range(4)]
    t = {(i, j): fl.line_bracket(ls[i], ls[j]) for i, j in combinations(range(4), 2)}
    return [t[0, 1] * t[2, 3] / (t[0, 2] * t[1, 3]), t[0, 1] * t[2, 3] / (t[0, 3] * t[1, 2])]


def gen_generic_four(src) -> dict:
    return {"lines": gi.skew_lines(src, 4)}


@checks("hartley-mundy/section-3.1.2/I1-and-I2-independent", _src("after (3.7)"), "text claim",
        generate=gen_generic_four, default_instances=6)
def check_independent(inst) -> Outcome:
    """I_1 cannot be obtained from I_2 by some simple arithmetic combination: the two invariants are functionally
    independent.

    The Jacobian of (I_1, I_2) with respect to the 32 point coordinates has rank 2 (exact, dual numbers), so
    no relation f(I_1, I_2) = 0 holds near the configuration."""
    x = [c for l in inst["lines"] for p in l for c in p]
    r = jacobian(_I12, x).rank()
    return Outcome(r == 2, "" if r == 2 else f"rank {r}", {"jacobian_rank": r})


# --- degenerate cases -------------------------------------------------------------------------------------------------

def gen_patterns(src) -> dict:
    pattern = src.choice(gi.PATTERNS)
    return {"lines": gi.patterned_lines(src, pattern), "pattern": pattern}


def _triples(ls, meet) -> tuple:
    coplanar = concurrent = False
    for t in combinations(range(4), 3):
        if all(p in meet for p in combinations(t, 2)):
            sub = [ls[k] for k in t]
            if rank_of([v for l in sub for v in l]) <= 3:
                coplanar = True
            elif fl.common_point(sub) is not None:
                concurrent = True
    return coplanar, concurrent


def _star(meet) -> bool:
    return any(all(tuple(sorted((k, j))) in meet for j in range(4) if j != k) for k in range(4))


def printed_degenerate(inst) -> Outcome:
    """If all three components of I vanish ... there are two essentially different configurations: 1. Three of the lines
    lie in a plane. 2. One of the lines meets all the other three.

    As printed: I = 0 iff three of the lines lie in a plane or one line meets the other three."""
    ls = inst["lines"]
    meet = set(fl.meeting_pairs(ls))
    coplanar, _ = _triples(ls, meet)
    printed = coplanar or _star(meet)
    zero = fl.invariant_vector(ls).is_zero()
    ok = zero == printed
    return Outcome(ok, "" if ok else f"I = 0 is {zero} but the printed cases say {printed} (meeting pairs "
                   f"{sorted((i + 1, j + 1) for i, j in meet)})", {"I_zero": zero, "printed_cases": printed})


def _concurrent_witness() -> dict:
    o = Vector([0, 0, 0, 1])
    ls = [(o, Vector([1, 0, 0, 0])), (o, Vector([0, 1, 0, 0])), (o, Vector([0, 0, 1, 0])),
          (Vector([1, 1, 0, 1]), Vector([0, 1, 1, 2]))]
    return {"lines": ls, "pattern": "concurrent-triple"}


@checks("hartley-mundy/section-3.1.2/degenerate-cases", _src("Degenerate Cases"), "text claim", generate=gen_patterns,
        default_instances=21, directions={"if": 6, "only_if": 6},
        erratum=Erratum(corrected="I = 0 iff the pairs of meeting lines contain a triangle or a star: three lines in "
                                  "a plane, three lines through one point (the dual of case 1, missing), or one line "
                                  "meeting the other three.",
                        errata_id="E91 seed 002 §3:1.2", kind="error", printed_check=printed_degenerate,
                        witness=_concurrent_witness))
def check_degenerate(inst) -> Outcome:
    """I = (0, 0, 0) (undefined) in exactly two essentially different configurations: three of the lines lie in a plane,
    or one of the lines meets all the other three.

    The corrected statement, both ways: I = 0 iff (three coplanar) or (three concurrent) or (a star), the cases
    found from the meeting pairs and told apart by rank; :func:`~exactchiral.invariants.four_lines.degeneracy`
    names the case."""
    ls = inst["lines"]
    meet = set(fl.meeting_pairs(ls))
    coplanar, concurrent = _triples(ls, meet)
    star = _star(meet)
    zero = fl.invariant_vector(ls).is_zero()
    cases = coplanar or concurrent or star
    reason = fl.degeneracy(ls)
    ok = zero == cases and (reason is not None) == zero
    return Outcome(ok, "" if ok else f"I = 0 is {zero}, cases {cases} (coplanar {coplanar}, concurrent "
                   f"{concurrent}, star {star})", {"pattern": inst["pattern"], "I_zero": zero, "reason": reason},
                   direction="only_if" if cases else "if")


# --- one line meeting two others ----------------------------------------------------------------------------------

def gen_one_meets_two(src) -> dict:
    import exactchiral.generate as gen

    def one():
        ls = gi.patterned_lines(src, "one-meets-two", relabel=False)
        return ls if set(fl.meeting_pairs(ls)) == {(0, 1), (0, 2)} else None
    return {"lines": gen._retry(one, "line 1 meeting lines 2 and 3 only", src),
            "other": gen._retry(one, "line 1 meeting lines 2 and 3 only", src)}


@checks("hartley-mundy/section-3.1.2/one-line-meets-two", _src("Degenerate Cases, last paragraph"), "text claim",
        generate=gen_one_meets_two, default_instances=8)
def check_one_meets_two(inst) -> Outcome:
    """When one line meets two of the others the invariant is not degenerate but two components of I vanish, so such
    configurations cannot be distinguished; in fact any two of them are equivalent under collineation.

    Line 1 meets lines 2 and 3 (and no other pair meets) in two random configurations: I ∝ (0, 0, 1) for both,
    and a collineation taking each line of the first onto the same-numbered line of the second is found and
    re-checked (det != 0, both points of every line land on the image line)."""
    from ...invariants.equivalence import find_collineation, maps_configuration

    a, b = inst["lines"], inst["other"]
    if set(fl.meeting_pairs(a)) != {(0, 1), (0, 2)} or set(fl.meeting_pairs(b)) != {(0, 1), (0, 2)}:
        return Outcome(False, "degenerate although the declared hypothesis holds: " "another pair meets too")
    Ia, Ib = fl.normalised(fl.invariant_vector(a)), fl.normalised(fl.invariant_vector(b))
    H = find_collineation(a, b)
    ok = Ia == Vector([0, 0, 1]) == Ib and H is not None and maps_configuration(H, a, b)
    return Outcome(ok, "" if ok else f"I {Ia}, {Ib}; collineation {'found' if H is not None else 'not found'}",
                   {"I": Ia, "H": H})
