"""Seed 002 Part III §3:1.2: the geometric invariants of four lines — transversals (Lemma 3.2, Theorem 3.3), the
dual construction, independence, completeness, the isotropy, and their relation (3.13) to the algebraic
invariant (3.7).

Transversals of rational lines have coordinates in Q(sqrt(D)) (:mod:`exactchiral.invariants.quadratic_field`):
real, or complex conjugate when D < 0; every statement below is checked in that field exactly.

Extraction notes (not errata): the dual-construction paragraph is garbled ("plane <tau_1, lambda_i> = max tau_2 in
the point lambda_i ∩ tau_2 ... equal to the cross-ratio of the four planes"); its evident reading is that the
plane <tau_1, lambda_i> *meets* tau_2 in lambda_i ∩ tau_2, so the cross ratio of the planes about tau_1 equals the
cross ratio of the points lambda_i ∩ tau_2 (the invariant of tau_2).  In (3.13)'s point list b_2 is missing; by
symmetry with a_2 it is (0, 1, 0, 0).
"""

from __future__ import annotations

from flint import fmpq

from ...invariants import four_lines as fl
from ...invariants import transversals as tr
from ...invariants.brackets import collinear_cross_ratio, det4, meet_line_plane
from ...invariants.counting import orbit_rank
from ...invariants.degenerate import DegenerateConfiguration, rank_of
from ...invariants.equivalence import collineation_space, find_collineation, maps_configuration
from ...invariants.quadratic_field import rational_sqrt
from ...numbers import Matrix, Vector
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from .._shapes import degenerate
from . import _part3_instances as gi

S = "§3:1.2"


def _src(number: str) -> Source:
    return Source("002", S, number)


def gen_transversal_kinds(src) -> dict:
    """Lines with rational transversals (the independence construction), with irrational real ones (random skew
    lines), or with complex conjugate ones (Gaussian-rational construction)."""
    kind = src.choice(("rational", "random", "complex"))
    if kind == "rational":
        inst = gi.transversal_configuration(src)
    elif kind == "complex":
        inst = gi.complex_configuration(src)
    else:
        inst = {"lines": gi.skew_lines(src, 4)}
    inst["drawn"] = kind
    return inst


def _T(inst):
    try:
        return tr.transversals(inst["lines"])
    except DegenerateConfiguration as e:
        return e


# --- Lemma 3.2 ----------------------------------------------------------------------------------------------------

def gen_lemma_3_2(src) -> dict:
    ls = gi.skew_lines(src, 3)
    on = src.boolean()
    if on:  # a point of S off the lines: on the transversal through a point y of l_1
        y = gi.point_on(src, ls[0])
        from ...invariants.brackets import plane_through

        p2 = Vector(plane_through(ls[1][0], ls[1][1], y))
        p3 = Vector(plane_through(ls[2][0], ls[2][1], y))
        t = fl.dual_line((p2, p3))
        z = t[0] * src.integer(1, 5) + t[1] * src.choice((-3, -2, -1, 1, 2, 3))
    else:
        z = gi.ivec(src)
    return {"lines": ls, "x": z, "drawn_on_S": on}


@checks("hartley-mundy/lemma-3.2", _src("Lemma 3.2 and its proof"), "lemma", generate=gen_lemma_3_2,
        default_instances=14, directions={"if": 4, "only_if": 4})
def check_lemma_3_2(inst) -> Outcome:
    """Three lines in general position lie on a unique quadric surface S, and S is the locus of the points x through
    which a line meeting the three lines passes (the planes <x, l_i> then share a line: rank 2).

    Uniqueness: the nine linear conditions on the ten coefficients have a one-dimensional solution space.  The
    proof's construction (3.8)-(3.12) run with polynomials gives R with every division det P^(j) / (±x_j)
    exact, R proportional to the unique quadric, and each line on R = 0.  The locus, both ways: for x drawn on S
    (on a transversal through a point of l_1) or at random, rank P(x) = 2 iff R(x) = 0."""
    ls, x = inst["lines"], inst["x"]
    Ss = tr.quadric_through_lines(ls)
    lem = tr.lemma_3_2_construction(ls)
    if len(Ss) != 1:
        return Outcome(False, f"{len(Ss)} independent quadrics contain the lines", {})
    prop = rank_of([Vector(Ss[0].entries()), Vector(lem.matrix().entries())]) == 1
    from ...invariants.brackets import plane_through

    P = Matrix([list(plane_through(a, b, x)) for a, b in ls])
    Rx = tr.bilinear(Ss[0], x, x)
    rank2 = P.rank() == 2
    ok = prop and lem.exact and all(lem.contains) and rank2 == (Rx == 0)
    return Outcome(ok, "" if ok else f"R ∝ quadric {prop}, exact {lem.exact}, lines on R {lem.contains}, "
                   f"rank P(x) = {P.rank()} with R(x) = {Rx}",
                   {"R": str(lem.R), "R_of_x": Rx, "rank_P_of_x": P.rank()},
                   direction="only_if" if rank2 else "if")


@checks("hartley-mundy/equation-3.12", _src("(3.9)-(3.12)"), "text claim",
        generate=lambda src: {"lines": gi.skew_lines(src, 3)}, default_instances=6, proof="hartley_mundy_equation_3_12",
        expected="proved")
def check_3_12(inst) -> Outcome:
    """For the planes p_i through x and the lines l_i (3.8): x p_i1 + y p_i2 + z p_i3 + t p_i4 = 0 (3.9); x det P^(4) =
    -t det P^(1) (3.11) and det P^(1)/x = -det P^(2)/y = det P^(3)/z = -det P^(4)/t = R, a quadric (3.12), on which the
    three lines lie.

    On each instance: the divisions are exact with one common quotient R of degree 2, and R(s a_i + t b_i)
    vanishes identically for each line (the symbolic proof covers generic lines)."""
    lem = tr.lemma_3_2_construction(inst["lines"])
    deg = lem.R.total_degree()
    ok = lem.exact and all(lem.contains) and deg == 2
    return Outcome(ok, "" if ok else f"exact {lem.exact}, lines on R {lem.contains}, degree {deg}", {"R": str(lem.R)})


# --- Theorem 3.3 ----------------------------------------------------------------------------------------------------

def _on_quadric(S, pts) -> bool:
    p, q = pts[0], pts[1]
    r = [a + b for a, b in zip(p, q)]
    return all(tr.bilinear(S, v, v) == 0 for v in (p, q, r))


@checks("hartley-mundy/theorem-3.3", Source("002", S, "Theorem 3.3"), "theorem", generate=gen_transversal_kinds,
        default_instances=15)
def check_theorem_3_3(inst) -> Outcome:
    """Four lines in general position have exactly two transversals (complex or double solutions allowed); for four real
    lines they are two real lines or two complex conjugate lines, and the cross ratios on two conjugate transversals are
    complex conjugates.

    The proof's algorithm: S (Lemma 3.2) restricted to l_4 is a nonzero binary quadratic; its roots (in Q or
    Q(sqrt D)) give two transversals, each meeting all four lines and lying on S, distinct when D != 0.  The
    Plücker method (an independent computation: the pencil of lines meeting l_1..l_4 and the Klein quadric) has a
    discriminant in the same square class.  Real (D > 0) or complex (D < 0); for D < 0 the second transversal
    and its cross ratio are the conjugates of the first."""
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return Outcome(False, f"lines in general position reported degenerate: {T}", {})
    pl = tr.plucker_transversals(inst["lines"])
    D, Dp = T.roots.discriminant, pl.discriminant
    same_class = (D == 0) == (Dp == 0) and (D == 0 or rational_sqrt(D / Dp) is not None)
    meets = [m.meets_all(inst["lines"]) for m in T.members]
    on_S = [_on_quadric(T.quadric, m.points) for m in T.members]
    # distinct transversals when D != 0 (over Q(sqrt D) distinctness is D != 0 itself); a double one is allowed
    distinct = D == 0 or T.roots.field is not None or rank_of_lines(T)
    conj = True
    if T.roots.field is not None:
        a1, a2 = T.members[0].cross_ratio, T.members[1].cross_ratio
        conj = a1 is not None and a2 == a1.conjugate()
    kind_ok = T.kind in ("rational", "real", "complex", "double") and ((T.kind == "complex") == (D < 0))
    ok = len(T.members) == 2 and all(meets) and all(on_S) and same_class and conj and kind_ok and distinct
    return Outcome(ok, "" if ok else f"meets {meets}, on S {on_S}, same class {same_class} ({D}, {Dp}), conj "
                   f"{conj}, kind {T.kind}", {"kind": T.kind, "discriminant": D, "plucker_discriminant": Dp,
                                               "drawn": inst["drawn"]})


def rank_of_lines(T) -> bool:
    """The two rational transversals are different lines."""
    a, b = T.members
    return rank_of([Vector(a.points[0]), Vector(a.points[1]), Vector(b.points[0]), Vector(b.points[1])]) > 2


# --- the dual construction ----------------------------------------------------------------------------------------

@checks("hartley-mundy/section-3.1.2/dual-construction", _src("Geometric Formulation, dual construction"), "text claim",
        generate=gen_transversal_kinds, default_instances=12)
def check_dual(inst) -> Outcome:
    """The cross ratio of the four planes <tau_1, l_i> through a transversal tau_1 equals the cross ratio of the points
    l_i ∩ tau_2 on the other transversal, so the dual construction gives no new invariant.

    For each transversal tau (points q_1, q_2 on it) the planes <tau, l_i> contain a point p_i of l_i off tau
    (a_i or b_i); their pencil cross ratio [q1 q2 p1 p2][q1 q2 p3 p4] / ([q1 q2 p1 p3][q1 q2 p2 p4]) equals the
    point cross ratio on the other transversal (in Q or Q(sqrt D))."""
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return degenerate(T)
    bad = []
    for k in (0, 1):
        tau, other = T.members[k], T.members[1 - k]
        q1, q2 = tau.points[0], tau.points[1]
        ps = [b if _on(q1, q2, a) else a for a, b in inst["lines"]]
        br = lambda u, v: det4(q1, q2, ps[u], ps[v])  # noqa: E731
        den = br(0, 2) * br(1, 3)
        plane_cr = None if den == 0 else br(0, 1) * br(2, 3) / den
        if plane_cr != other.cross_ratio:
            bad.append(k)
    return Outcome(not bad, f"transversals {bad}: plane cross ratio differs" if bad else "", {"kind": T.kind})


def _on(q1, q2, p) -> bool:
    """p on the line q1 q2 (over Q or Q(sqrt D)): all 3x3 minors of [q1; q2; p] vanish."""
    from ...invariants.brackets import plane_through

    return all(c == 0 for c in plane_through(q1, q2, p))


# --- degenerate transversals ----------------------------------------------------------------------------------------

def gen_two_pairs(src) -> dict:
    import exactchiral.generate as gen

    def draw():
        ls = gi.patterned_lines(src, "two-pairs", relabel=False)
        return {"lines": ls} if set(fl.meeting_pairs(ls)) == {(0, 1), (2, 3)} else None
    return gen._retry(draw, "two pairs of meeting lines", src)


@checks("hartley-mundy/section-3.1.2/degenerate-transversals", Source("002", S, "after Theorem 3.3"), "text claim",
        generate=gen_two_pairs, default_instances=8)
def check_degenerate_transversals(inst) -> Outcome:
    """If l_1, l_2 meet and l_3, l_4 meet, one transversal joins the two intersection points and has cross-ratio
    invariant 0; the other is the intersection of the planes <l_1, l_2> and <l_3, l_4>, whose invariant is in general
    nonzero, as for the algebraic invariants.

    Both lines are built as described and each meets the four lines; they are the only transversals (the
    Plücker pencil's quadratic has exactly these two roots: both satisfy <T, L_i> = 0 and the quadratic is
    nonzero with nonzero discriminant); cross ratios 0 and beta != 0, and both roots of the (corrected (3.13))
    quadratic of I, which has I_1 = 0."""
    ls = inst["lines"]
    P12, P34 = fl.common_point(ls[:2]), fl.common_point(ls[2:])
    pi12, pi34 = fl.common_plane(ls[:2]), fl.common_plane(ls[2:])
    tau_a = (P12, P34)
    tau_b = fl.dual_line((pi12, pi34))
    meets = [all(det4(t[0], t[1], a, b) == 0 for a, b in ls) for t in (tau_a, tau_b)]
    pts_a = [P12, P12, P34, P34]
    pts_b = [_meet(ls[0], pi34), _meet(ls[1], pi34), _meet(ls[2], pi12), _meet(ls[3], pi12)]
    cr_a, cr_b = collinear_cross_ratio(*pts_a), collinear_cross_ratio(*pts_b)
    pl = tr.plucker_transversals(ls)
    Q = tr.invariant_quadratic(fl.invariant_vector(ls))
    only_two = pl.kind in ("rational", "real", "complex")
    ok = all(meets) and cr_a == 0 and cr_b not in (None, 0) and only_two and Q.vanishes_at(cr_a) and \
        Q.vanishes_at(cr_b)
    return Outcome(ok, "" if ok else f"meets {meets}, cross ratios {cr_a}, {cr_b}, plucker {pl.kind}",
                   {"cross_ratio_through_points": cr_a, "cross_ratio_planes": cr_b, "I": fl.invariant_vector(ls)})


def _meet(line, plane) -> Vector:
    return Vector(meet_line_plane(line, plane))


# --- independence, completeness, isotropy ---------------------------------------------------------------------------

def gen_independence(src) -> dict:
    return gi.transversal_configuration(src)


def _member_on(T, tau) -> int:
    """Which transversal of T is the line tau = (p, q) (rational case)."""
    for k, m in enumerate(T.members):
        if rank_of([Vector(m.points[0]), Vector(m.points[1]), tau[0], tau[1]]) == 2:
            return k
    return -1


@checks("hartley-mundy/section-3.1.2/independence", _src("Independence and Completeness"), "text claim",
        generate=gen_independence, default_instances=10)
def check_independence(inst) -> Outcome:
    """The two geometric invariants are independent: joining points a_i on a line tau_1 with any chosen cross ratio to
    points b_i on a skew line tau_2 with any other chosen cross ratio gives four lines having these two invariants.

    The seed's construction with random alpha != beta (rational), random skew tau_1, tau_2 and a random
    Möbius reparametrisation of each: the transversals found from the four lines alone (Theorem 3.3) are tau_1
    and tau_2, with cross ratios alpha on tau_1 and beta on tau_2."""
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return Outcome(False, str(T), {})
    k1, k2 = _member_on(T, inst["tau1"]), _member_on(T, inst["tau2"])
    ok = {k1, k2} == {0, 1} and T.members[k1].cross_ratio == inst["alpha"] and \
        T.members[k2].cross_ratio == inst["beta"]
    return Outcome(ok, "" if ok else f"transversals on tau1/tau2: {k1}, {k2}; cross ratios {T.cross_ratios} vs "
                   f"{inst['alpha']}, {inst['beta']}", {"alpha": inst["alpha"], "beta": inst["beta"]})


def gen_completeness(src) -> dict:
    a = gi.transversal_configuration(src)
    b = gi.transversal_configuration(src, alpha=a["beta"], beta=a["alpha"])  # the roles swapped, another frame
    return {"lines": a["lines"], "other": b["lines"], "alpha": a["alpha"], "beta": a["beta"]}


@checks("hartley-mundy/section-3.1.2/completeness", _src("Independence and Completeness"), "text claim",
        generate=gen_completeness, default_instances=10)
def check_completeness(inst) -> Outcome:
    """The two geometric invariants completely characterise four lines up to collineation: two sets of four lines with
    the same invariants are related by a collineation.

    The seed's construction: B' diag(H_1, H_2) B^{-1} with B, B' two points on each transversal and H_j the
    1-D homographies (:func:`~exactchiral.invariants.transversals.completeness_collineation`); the witness is
    re-checked: det != 0 and each line onto the same-numbered line."""
    H = tr.completeness_collineation(inst["lines"], inst["other"])
    ok = H is not None and maps_configuration(H, inst["lines"], inst["other"])
    return Outcome(ok, "" if ok else "the construction gave no collineation mapping the lines", {"H": H})


@checks("hartley-mundy/section-3.1.2/isotropy", _src("Existence of an Isotropy"), "text claim",
        generate=gen_independence, default_instances=8)
def check_isotropy(inst) -> Outcome:
    """A collineation fixes four given lines iff it fixes the two transversals pointwise; in a frame where they are x =
    y = 0 and z = t = 0 these are the matrices diag(k_1, k_1, k_2, k_2), a one-parameter subgroup (modulo scale), so the
    group acts on four lines with 14 degrees of freedom and there are two invariants.

    The matrices fixing the four lines (linear system) form a 2-dimensional space; in the transversal frame
    B = [p, q, r, w] every basis element is block-scalar diag(k_1, k_1, k_2, k_2) and both block identities
    occur; the matrices fixing six points on each transversal form the same space; the orbit map has rank 14."""
    ls = inst["lines"]
    (p, q), (r, w) = inst["tau1"], inst["tau2"]
    B = Matrix.from_columns([p, q, r, w])
    stab = collineation_space(ls, ls)
    in_frame = [B.inverse() @ H @ B for H in stab]
    block_scalar = all(_is_block_scalar(M) for M in in_frame)
    spans = Matrix([[M[0, 0], M[2, 2]] for M in in_frame]).rank() == 2 if in_frame else False
    pts = [p, q, p + q, r, w, r + w]
    fix_pts = collineation_space((), (), pts, pts)
    same = len(fix_pts) == len(stab) and rank_of([Vector(M.entries()) for M in stab + fix_pts]) == len(stab)
    orank = orbit_rank((), ls)
    ok = len(stab) == 2 and block_scalar and spans and same and orank == 14
    return Outcome(ok, "" if ok else f"stabilizer dim {len(stab)}, block scalar {block_scalar}, spans {spans}, "
                   f"= pointwise stabilizer {same}, orbit rank {orank}",
                   {"stabilizer_dimension": len(stab), "orbit_rank": orank})


def _is_block_scalar(M: Matrix) -> bool:
    zero_off = all(M[i, j] == 0 for i in range(4) for j in range(4) if (i < 2) != (j < 2) or (i != j))
    return zero_off and M[0, 0] == M[1, 1] and M[2, 2] == M[3, 3]


# --- (3.13) ------------------------------------------------------------------------------------------------------

def printed_points(alpha, beta) -> list:
    """The lines of (3.13)'s point list: a_1 = (0,0,alpha,1), a_2 = (0,0,0,1), a_3 = (0,0,1,1), a_4 = (0,0,1,0);
    b_1 = (beta,1,0,0), b_2 = (0,1,0,0) (missing in the text, by symmetry), b_3 = (1,1,0,0), b_4 = (1,0,0,0)."""
    al, be = fmpq(alpha), fmpq(beta)
    a = [Vector([0, 0, al, 1]), Vector([0, 0, 0, 1]), Vector([0, 0, 1, 1]), Vector([0, 0, 1, 0])]
    b = [Vector([be, 1, 0, 0]), Vector([0, 1, 0, 0]), Vector([1, 1, 0, 0]), Vector([1, 0, 0, 0])]
    return list(zip(a, b))


def _proportional(u, v) -> bool:
    """u ∝ v over a field (entries in Q or Q(sqrt D)), both nonzero."""
    if all(x == 0 for x in u) or all(x == 0 for x in v):
        return False
    return all(u[i] * v[j] - u[j] * v[i] == 0 for i in range(3) for j in range(i + 1, 3))


def _printed_parameter(points):
    """The printed coordinates' meaning: the parameter of point 1 when points 2, 3, 4 are 0, 1, infinity:
    [p1 p2][p3 p4] / ([p1 p4][p3 p2])."""
    from ...invariants.brackets import line_bracket_on, line_coordinate_pair

    rs = line_coordinate_pair(points)
    b = lambda i, j: line_bracket_on(rs, points[i], points[j])  # noqa: E731
    den = b(0, 3) * b(2, 1)
    return None if den == 0 else b(0, 1) * b(2, 3) / den


def gen_3_13(src) -> dict:
    if src.integer(0, 3) == 0:
        al, be = gi.cross_ratio_value(src), gi.cross_ratio_value(src)
        return {"lines": printed_points(al, be), "alpha": al, "beta": be, "drawn": "printed points"}
    return gen_transversal_kinds(src)


def printed_3_13(inst) -> Outcome:
    """I = (alpha beta, 1, 1 + alpha beta - alpha - beta) (3.13) for a_1 = (0,0,alpha,1), a_2 = (0,0,0,1), a_3 =
    (0,0,1,1), a_4 = (0,0,1,0), b_1 = (beta,1,0,0), b_3 = (1,1,0,0), b_4 = (1,0,0,0)

    (3.13) as printed: I ∝ (alpha beta, 1, 1 + alpha beta - alpha - beta), alpha and beta being what the
    printed coordinates make them (the parameter of l_1 ∩ tau when l_2, l_3, l_4 ∩ tau are 0, 1, infinity)."""
    I = fl.invariant_vector(inst["lines"])
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return degenerate(T)
    al, be = (_printed_parameter(m.points) for m in T.members)
    if al is None or be is None:
        return degenerate("a printed parameter is infinite")
    printed = [al * be, al * 0 + 1, 1 + al * be - al - be]
    ok = _proportional(printed, list(I))
    return Outcome(ok, "" if ok else f"I = {list(I)} is not proportional to the printed (3.13) "
                   f"(alpha beta, 1, 1 + alpha beta - alpha - beta) with alpha, beta = {al}, {be}",
                   {"I": I, "alpha": al, "beta": be})


@checks("hartley-mundy/equation-3.13", _src("(3.13)"), "text claim", generate=gen_3_13, default_instances=16,
        float_check=lambda inst: float_3_13(inst),
        erratum=Erratum(
            corrected="For the printed points (b_2 = (0,1,0,0)) I = (alpha beta, (alpha-1)(beta-1), 1), the printed "
                      "value with components 2 and 3 swapped.  With alpha, beta the cross ratios cr(l_1∩tau, l_2∩tau; "
                      "l_3∩tau, l_4∩tau) = [12][34]/([13][24]) of the pattern of I_1 (the printed value holds when "
                      "points 1 and 2 swap labels), I ∝ (alpha beta, 1, (1-alpha)(1-beta)): alpha and beta are the "
                      "roots of I_2 z^2 - (I_1 + I_2 - I_3) z + I_1.",
            errata_id="E90 seed 002 (3.13)", kind="error", printed_check=printed_3_13,
            witness=lambda: {"lines": printed_points(2, 3), "alpha": fmpq(2), "beta": fmpq(3),
                             "drawn": "printed points"}))
def check_3_13(inst) -> Outcome:
    """For four lines with geometric invariants alpha and beta (transversals x = y = 0, z = t = 0 and the printed
    intersection points), I = (alpha beta, 1, 1 + alpha beta - alpha - beta); so I follows from alpha, beta and alpha,
    beta are found from I by solving (3.13).

    The corrected statement, for rational, irrational and complex transversals: the two cross ratios computed
    on the transversals (Theorem 3.3, in Q(sqrt D)) are the roots of I_2 z^2 - (I_1 + I_2 - I_3) z + I_1, and on
    the printed points I ∝ (alpha beta, (alpha - 1)(beta - 1), 1)."""
    I = fl.invariant_vector(inst["lines"])
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return degenerate(T)
    Q = tr.invariant_quadratic(I)
    roots_ok = all(Q.vanishes_at(m.cross_ratio) for m in T.members)
    printed_ok = True
    if inst.get("drawn") == "printed points":
        al, be = inst["alpha"], inst["beta"]
        printed_ok = _proportional([al * be, (al - 1) * (be - 1), fmpq(1)], list(I))
    ok = roots_ok and printed_ok
    return Outcome(ok, "" if ok else f"cross ratios {T.cross_ratios} vs quadratic {Q.coefficients}; printed points "
                   f"{printed_ok}", {"I": fl.normalised(I), "quadratic": list(Q.coefficients), "kind": T.kind})


def float_3_13(inst) -> FloatOutcome | None:
    """The float roots of the quadratic against the exact cross ratios (as complex numbers)."""
    import numpy as np

    from ...invariants import floating as f

    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return None
    roots = f.transversal_invariants(f.invariant_vector([[p.to_numpy() for p in l] for l in inst["lines"]]))
    exact = []
    for m in T.members:
        a = m.cross_ratio
        if a is None:
            return None
        if hasattr(a, "K"):
            D = float(a.K.D)
            exact.append(float(a.a) + (float(a.b) * np.sqrt(D) if D > 0 else 1j * float(a.b) * np.sqrt(-D)))
        else:
            exact.append(float(a))
    err = max(min(abs(r - e) for r in roots) / max(1.0, abs(e)) for e in exact)
    return FloatOutcome(err < 1e-7, f"relative error of the float roots {err:.2e}")


# --- I is real, alpha and beta may be complex; I is complete ---------------------------------------------------------

@checks("hartley-mundy/section-3.1.2/algebraic-invariant-complete",
        _src("Relationship of Geometric to Algebraic "
            "Invariants"),
        "text claim", generate=gen_transversal_kinds, default_instances=12)
def check_complete(inst) -> Outcome:
    """For real lines the algebraic invariant I is real while the geometric invariants may be complex (so they are not
    the same), yet I determines alpha and beta, so (3.7) is complete: four lines with proportional I are related by a
    collineation.

    I is rational; for the complex draws the cross ratios are non-real (b != 0) conjugates; the relabelled
    configuration (l_2, l_1, l_4, l_3), whose I is the same, is mapped onto the original by a collineation found
    by the linear system and re-checked."""
    ls = inst["lines"]
    T = _T(inst)
    if isinstance(T, DegenerateConfiguration):
        return degenerate(T)
    non_real = all(hasattr(a, "b") and a.b != 0 for a in T.cross_ratios) if T.kind == "complex" else True
    other = [ls[1], ls[0], ls[3], ls[2]]
    same_I = fl.invariant_vector(other) == fl.invariant_vector(ls)
    H = find_collineation(ls, other)
    ok = non_real and same_I and H is not None and maps_configuration(H, ls, other)
    return Outcome(ok, "" if ok else f"non-real {non_real}, same I {same_I}, collineation "
                   f"{'found' if H is not None else 'not found'}", {"kind": T.kind, "H": H})
