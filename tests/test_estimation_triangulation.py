"""Optimal two-view triangulation (seed 002 §2:4.3): exact real roots, the pencil, the certified optimum, the
degenerate configurations, the triangulated point, the float mirror, OpenCV's convention, and the certified batch
path against the exact one.  Expected values are re-derived here independently (sympy, brute force)."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from flint import fmpq, fmpq_poly, fmpz_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from exactchiral.claims.hartley_mundy import _part2_4_common as claims
from exactchiral.estimation import real_roots as rr
from exactchiral.estimation import triangulation as tri
from exactchiral.estimation import triangulation_batch as tb
from exactchiral.estimation import triangulation_float as tfl
from exactchiral.generate import RandomSource
from exactchiral.geometry import Camera
from exactchiral.numbers import Matrix, Vector, projectively_equal, to_rational
from exactchiral.optional import optional_module
from exactchiral.tensors import fundamental_matrix

t = sp.symbols("t")


# ---------------------------------------------------------------------------------------------------------------
# exact real roots
# ---------------------------------------------------------------------------------------------------------------

def test_real_roots_are_isolated_disjoint_with_multiplicities():
    g = fmpq_poly([0, 1]) * fmpq_poly([-1, 1]) * fmpq_poly([1, -4, 10, -12, 1]) * fmpq_poly([-2, 0, 1]) ** 2 \
        * fmpq_poly([fmpq(1, 3), -1]) * fmpq_poly([1, 0, 1])
    roots = rr.real_roots(g)
    expected = sorted(float(r) for r in sp.Poly(sp.expand((t) * (t - 1) * (t ** 4 - 12 * t ** 3 + 10 * t ** 2 - 4 * t + 1)
                                                          * (t ** 2 - 2) * (sp.Rational(1, 3) - t)), t).real_roots())
    assert [float(r) for r, _ in roots] == pytest.approx(expected, abs=1e-12)
    assert [m for _, m in roots] == [2, 1, 1, 1, 1, 2, 1]
    for (a, _), (b, _) in zip(roots, roots[1:]):
        assert a.hi < b.lo
    for r, _ in roots:
        if not r.is_rational:  # the factor changes sign exactly on the interval
            p = fmpq_poly(r.poly)
            assert p(r.lo) * p(r.hi) < 0
    assert [r.value for r, _ in roots if r.is_rational] == [0, fmpq(1, 3), 1]


def test_refine_sign_at_and_enclose():
    (r, _), = [x for x in rr.real_roots(fmpq_poly([-2, 0, 1])) if x[0].lo > 0]
    r.refine(200)
    assert r.width < fmpq(1, 2 ** 199) and r.lo ** 2 < 2 < r.hi ** 2
    assert rr.sign_at(fmpq_poly([-2, 0, 1]), r) == 0
    assert rr.sign_at(fmpq_poly([fmpq(-141421356237, 10 ** 11), 1]), r) == 1  # sqrt 2 > 1.41421356237
    assert rr.sign_at(fmpq_poly([fmpq(-141421356238, 10 ** 11), 1]), r) == -1
    lo, hi = rr.enclose(fmpq_poly([0, 0, 3]), fmpq_poly([1]), r, 128)  # 3 r^2 = 6
    assert lo <= 6 <= hi and hi - lo < fmpq(1, 10 ** 30)


def test_value_polynomial_and_exact_equality():
    p = fmpz_poly([-2, 0, 1])
    assert rr.value_polynomial(p, fmpq_poly([0, 1]), fmpq_poly([1])) == fmpq_poly([-2, 0, 1])
    neg, pos = (r for r, _ in rr.real_roots(fmpq_poly(p)))
    square, ident = fmpq_poly([0, 0, 1]), fmpq_poly([0, 1])
    assert rr.values_equal(neg, pos, square, fmpq_poly([1]))          # (-sqrt2)^2 == (sqrt2)^2
    assert not rr.values_equal(neg, pos, ident, fmpq_poly([1]))
    # a rational root against an irrational one: f = (t^2 - 2)(t - 1) + 5 has f(1) = f(sqrt 2) = 5, f(2) = 7
    f = fmpq_poly([-2, 0, 1]) * fmpq_poly([-1, 1]) + 5
    one, two = (rr.real_roots(fmpq_poly([-k, 1]))[0][0] for k in (1, 2))
    assert rr.values_equal(one, pos, f, fmpq_poly([1])) and rr.values_equal(pos, one, f, fmpq_poly([1]))
    assert not rr.values_equal(two, pos, f, fmpq_poly([1]))
    # two irrational roots of different factors with equal values: t^2 at sqrt 2 and at -sqrt 2 via t^2 - 2 and
    # the factor (t^2 - 2) itself, and t^2 + t at the roots of t^2 - 3 (3 + sqrt3 vs 3 - sqrt 3: unequal)
    r3 = [r for r, _ in rr.real_roots(fmpq_poly([-3, 0, 1]))]
    assert not rr.values_equal(r3[0], r3[1], fmpq_poly([0, 1, 1]), fmpq_poly([1]))
    assert not rr.values_equal(r3[1], pos, square, fmpq_poly([1]))  # 3 != 2


# ---------------------------------------------------------------------------------------------------------------
# the pencil and the cost
# ---------------------------------------------------------------------------------------------------------------

def _F(e1, e2, seed=0):
    return claims.F_with_epipoles(RandomSource(seed), Vector(e1), Vector(e2))


@pytest.mark.parametrize("e1, kind", [((2, -1, 3), "slope"), ((3, 4, 0), "x-axis"), ((5, 0, 0), "y-axis")])
def test_pencil_rule_and_correspondence(e1, kind):
    F = _F(e1, (1, 2, 1))
    pen = tri.epipolar_pencil(F)
    assert pen.kind == kind and projectively_equal(pen.e1, Vector(e1)) and (F @ pen.e1).is_zero()
    for tv in (fmpq(-3, 2), fmpq(0), fmpq(7), tri.INF):
        l1, l2 = pen.line1(tv), pen.line2(tv)
        assert l1.dot(pen.e1) == 0 and l2.dot(pen.e2) == 0 and not l1.is_zero()
        # every point of lambda(t) but e1 has lambda'(t) as its epipolar line
        x = pen.point(tv) + pen.e1 * 3
        assert projectively_equal(F @ x, l2)
    # lambda(t) runs through every epipolar line once: the lines at t and t' differ
    assert not projectively_equal(pen.line1(1), pen.line1(2))


def test_cost_is_the_sum_of_squared_distances_to_the_lines():
    F = _F((2, -1, 3), (1, 2, 1))
    u1, u2 = Vector([fmpq(1, 3), 2, 1]), Vector([-1, fmpq(5, 2), 1])
    pen = tri.epipolar_pencil(F)
    cost = tri.cost_function(pen, u1, u2)
    for tv in (fmpq(-2), fmpq(1, 7), fmpq(9, 4), tri.INF):
        x1, x2 = tri._foot_exact(pen.line1(tv), u1), tri._foot_exact(pen.line2(tv), u2)
        d = (x1[0] - u1[0]) ** 2 + (x1[1] - u1[1]) ** 2 + (x2[0] - u2[0]) ** 2 + (x2[1] - u2[1]) ** 2
        assert cost.value(tv) == d
        assert Vector(list(x2) + [1]).dot(F @ Vector(list(x1) + [1])) == 0


def test_bad_inputs_are_named():
    with pytest.raises(tri.TriangulationError, match="F: .*rank 2.*rank 3"):
        tri.epipolar_pencil(Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]))
    with pytest.raises(tri.TriangulationError, match="F: .*rank 1"):
        tri.optimal_correction(Matrix([[1, 0, 0], [0, 0, 0], [0, 0, 0]]), [0, 0], [0, 0])
    with pytest.raises(tri.TriangulationError, match="u1: a point at infinity"):
        tri.optimal_correction(_F((2, -1, 3), (1, 2, 1)), [1, 2, 0], [0, 0])
    with pytest.raises(tri.TriangulationError, match="u2: expected"):
        tri.optimal_correction(_F((2, -1, 3), (1, 2, 1)), [1, 2], [0, 0, 1, 1])


# ---------------------------------------------------------------------------------------------------------------
# the certified optimum
# ---------------------------------------------------------------------------------------------------------------

def _width_ok(oc):
    lo, hi = oc.cost
    return hi - lo <= fmpq(1, 10 ** 30) * max(fmpq(1), abs(lo), abs(hi))


def test_figures_in_the_general_parameterisation():
    o = Vector([0, 0, 1])
    oc = tri.optimal_correction(tri.special_form(3, 2, 4, 3, 1, 1), o, o)
    assert oc.local_minima == 2 and _width_ok(oc) and oc.degenerate is None
    lo, hi = oc.cost  # the minimum of the printed s(t) (2.24), by sympy's own root isolation
    s = t ** 2 / (1 + t ** 2) + (4 * t + 3) ** 2 / ((3 * t + 2) ** 2 + (4 * t + 3) ** 2)
    crit = sp.Poly(sp.numer(sp.together(sp.diff(s, t))), t).real_roots()
    m = min(sp.N(s.subs(t, r), 60) for r in crit)
    assert sp.Rational(int(lo.p), int(lo.q)) <= m + sp.Rational(1, 10 ** 40) and m <= sp.Rational(int(hi.p), int(hi.q)) + sp.Rational(1, 10 ** 40)
    oc7 = tri.optimal_correction(tri.special_form(2, -1, 1, 0, 1, 1), o, o)
    assert oc7.cost == (0, 0) and oc7.local_minima == 2 and oc7.corrected == (((0, 0), (0, 0)), ((0, 0), (0, 0)))


def test_three_minima_with_a_proved_tie():
    o = Vector([0, 0, 1])
    oc = tri.optimal_correction(tri.special_form(2, 3, 3, 4, 1, 1), o, o)
    assert oc.local_minima == 3 and len(oc.minimizers) == 2 and oc.minimum.exact_comparisons >= 1
    assert _width_ok(oc)
    # the two tied minima are conjugate roots of one quartic: both values enclosed in the reported interval
    a, b = oc.minimizers
    for r in (a, b):
        lo, hi = rr.enclose(oc.cost_function.numerator, oc.cost_function.denominator, r, 256)
        assert lo <= oc.cost[1] and oc.cost[0] <= hi


def test_constant_cost_configuration():
    # F = diag(1, 1, 0): lambda' is lambda turned by 90 degrees about the common epipole; u1 = u2 = u gives
    # s = |u|^2 sin^2 + |u|^2 cos^2, constant
    u = Vector([fmpq(3, 2), fmpq(-1, 3), 1])
    oc = tri.optimal_correction(Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0]]), u, u)
    assert oc.degenerate == "constant cost" and oc.local_minima is None
    assert oc.cost == (u[0] ** 2 + u[1] ** 2,) * 2


def test_points_at_the_epipoles():
    F = _F((2, -1, 3), (1, 2, 1))
    e1, e2 = Vector([fmpq(2, 3), fmpq(-1, 3), 1]), Vector([1, 2, 1])
    both = tri.optimal_correction(F, e1, e2)
    assert both.degenerate == "both points at the epipoles" and both.cost == (0, 0)
    one = tri.optimal_correction(F, e1, Vector([5, -7, 1]))
    assert one.degenerate == "first point at the epipole" and one.cost == (0, 0) and one.local_minima == 1
    two = tri.optimal_correction(F, Vector([5, -7, 1]), e2)
    assert two.degenerate == "second point at the epipole" and two.cost == (0, 0)


def test_minimum_at_infinity_and_poles():
    inst = claims.gen_correspondence(RandomSource(3), "match-at-infinity")
    oc = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
    assert oc.t == tri.INF and oc.cost == (0, 0) and oc.landscape.points[-1].kind == "min"
    # e2 at infinity: lambda'(t) is the line at infinity at one rational t, a pole (a maximum, s = +oo)
    F = _F((2, -1, 3), (1, 1, 0))
    oc = tri.optimal_correction(F, Vector([1, 1, 1]), Vector([-2, 3, 1]))
    poles = [p for p in oc.landscape.points if p.kind == "pole"]
    assert poles and all(oc.cost_function.value(p.t.value) is None for p in poles)
    assert len(oc.landscape.minima) == len(oc.landscape.maxima)


def _independent_minimum(F, u1, u2, starts=6):
    """min over x1 of |x1 - u1|^2 + d(u2, F x1)^2 (x2 the foot on the epipolar line of x1: the same problem
    (2.22), without any pencil), by scipy from a grid of starts around u1 (float, an upper bound)."""
    from scipy.optimize import minimize

    Ff = F.to_numpy()
    a, b = u1.to_numpy()[:2], u2.to_numpy()[:2]

    def phi(x):
        l = Ff @ np.array([x[0], x[1], 1.0])
        n = l[0] ** 2 + l[1] ** 2
        return np.sum((x - a) ** 2) + ((l @ np.array([b[0], b[1], 1.0])) ** 2 / n if n > 0 else np.inf)

    best = np.inf
    for dx in np.linspace(-3, 3, starts):
        for dy in np.linspace(-3, 3, starts):
            r = minimize(phi, a + [dx, dy], method="Nelder-Mead", options={"xatol": 1e-12, "fatol": 1e-15})
            best = min(best, r.fun)
    return best


@pytest.mark.skipif(optional_module("scipy") is None, reason="scipy not installed")
@settings(max_examples=12)
@given(st.integers(0, 10 ** 6))
def test_no_feasible_pair_beats_the_certified_minimum(seed):
    inst = claims.gen_correspondence(RandomSource(seed), RandomSource(seed).choice(
        ("cameras-noisy", "random", "epipole-infinity", "near-epipole", "normal-form")))
    oc = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
    assert _width_ok(oc)
    found = _independent_minimum(inst["F"], oc.u1, oc.u2, starts=3)
    lo, hi = float(oc.cost[0]), float(oc.cost[1])
    assert found >= lo * (1 - 1e-9) - 1e-12  # nothing feasible below the certified minimum
    # the corrected pair is feasible and attains the minimum (enclosures of its coordinates)
    (x1, y1), (x2, y2) = oc.corrected
    mid = [float((a + b) / 2) for a, b in (x1, y1, x2, y2)]
    u = [float(v) for v in (oc.u1[0], oc.u1[1], oc.u2[0], oc.u2[1])]
    c = sum((p - q) ** 2 for p, q in zip(mid, u))
    assert c == pytest.approx(lo, rel=1e-9, abs=1e-12)


def test_triangulated_point_and_chirality():
    src = RandomSource(11)
    for kind in ("cameras-exact", "cameras-noisy"):
        inst = claims.gen_correspondence(src, kind)
        P1, P2 = inst["cameras"]
        oc = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
        tp = tri.triangulated_point(P1, P2, oc)
        assert tp.point is not None
        if tp.exact:
            X = Vector([a for a, _ in tp.point])
            for P, x in ((P1, oc.corrected[0]), (P2, oc.corrected[1])):
                assert projectively_equal(P.matrix @ X, Vector([x[0][0], x[1][0], 1]))
            assert tp.in_front == [P1.depth_sign(X) > 0, P2.depth_sign(X) > 0]
        else:
            X = np.array([float((a + b) / 2) for a, b in tp.point])
            for P, x in ((P1, oc.corrected[0]), (P2, oc.corrected[1])):
                y = P.to_numpy() @ X
                assert y[:2] / y[2] == pytest.approx([float(x[0][0]), float(x[1][0])], rel=1e-9, abs=1e-9)
    # a perfect match of a point in front of both cameras: the point itself, in front of both
    P1 = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    P2 = Camera([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]])
    X = Vector([1, 2, 5, 1])
    u1, u2 = P1.matrix @ X, P2.matrix @ X
    oc = tri.optimal_correction(fundamental_matrix(P1, P2), u1 / u1[2], u2 / u2[2])
    tp = tri.triangulated_point(P1, P2, oc)
    assert oc.cost == (0, 0) and tp.exact and projectively_equal(Vector([a for a, _ in tp.point]), X)
    assert tp.in_front == [True, True]
    Xb = Vector([1, 2, -5, 1])  # behind both
    u1, u2 = P1.matrix @ Xb, P2.matrix @ Xb
    tp = tri.triangulated_point(P1, P2, tri.optimal_correction(fundamental_matrix(P1, P2), u1 / u1[2],
                                                               u2 / u2[2]))
    assert tp.in_front == [False, False]


# ---------------------------------------------------------------------------------------------------------------
# float mirror, OpenCV, the certified batch path
# ---------------------------------------------------------------------------------------------------------------

def test_float_polynomial_method_agrees_on_generic_instances():
    src = RandomSource(5)
    for _ in range(20):
        inst = claims.gen_correspondence(src, src.choice(("cameras-noisy", "random", "near-epipole")))
        oc = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
        fc = tfl.optimal_correction(inst["F"].to_numpy(), [inst["u1"].to_numpy()[:2]],
                                    [inst["u2"].to_numpy()[:2]])
        assert fc.cost[0] == pytest.approx(float(oc.cost[0]), rel=1e-9, abs=1e-12)


@pytest.mark.skipif(optional_module("cv2") is None, reason="cv2 not installed")
def test_opencv_uses_the_hartley_mundy_convention():
    P1 = Camera([[2, 0, 1, 0], [0, 2, 1, 0], [0, 0, 1, 0]])
    P2 = Camera([[2, 1, 1, -3], [0, 2, 1, 1], [1, 0, 2, 1]])
    F = fundamental_matrix(P1, P2)
    rng = np.random.default_rng(0)
    X = np.hstack([rng.normal(size=(20, 3)) + [0, 0, 6], np.ones((20, 1))])
    p1 = X @ P1.to_numpy().T
    p2 = X @ P2.to_numpy().T
    p1, p2 = p1[:, :2] / p1[:, 2:] + rng.normal(size=(20, 2)) * 0.01, p2[:, :2] / p2[:, 2:] + 0.01
    c1, c2 = tfl.opencv_correct_matches(F.to_numpy(), p1, p2)
    assert np.max(np.abs(tfl.epipolar_residual(F.to_numpy(), c1, c2))) < 1e-8  # u2^T F u1 = 0 holds
    costs = tfl.correction_cost(p1, p2, c1, c2)
    for i in range(5):
        oc = tri.optimal_correction(F, [to_rational(v) for v in p1[i]], [to_rational(v) for v in p2[i]])
        assert costs[i] == pytest.approx(float(oc.cost[0]), rel=1e-9)
    d1, d2 = tfl.opencv_correct_matches(F.to_numpy().T, p1, p2)  # the transposed convention is not OpenCV's
    assert np.max(np.abs(tfl.epipolar_residual(F.to_numpy(), d1, d2))) > 1e-3


def _contains_exact(b, i, oc):
    lo, hi = float(oc.cost[0]), float(oc.cost[1])
    ok_cost = b.cost_lo[i] <= hi and lo <= b.cost_hi[i]
    ok_t = False
    for m in oc.minimizers:
        if m == tri.INF:
            ok_t |= bool(b.t_inf[i])
        else:
            a, c = (m.lo, m.hi) if isinstance(m, rr.RealRoot) else (m, m)
            ok_t |= (not b.t_inf[i]) and b.t_lo[i] <= float(c) and float(a) <= b.t_hi[i]
    return ok_cost and ok_t


def test_batch_certifies_only_what_the_exact_path_confirms():
    kinds = claims.CORRESPONDENCE_KINDS
    filtered = 0
    for i in range(3 * len(kinds)):
        inst = claims.gen_correspondence(RandomSource(f"batch|{i}"), kinds[i % len(kinds)])
        u1 = np.array([[float(inst["u1"][0]), float(inst["u1"][1])]])
        u2 = np.array([[float(inst["u2"][0]), float(inst["u2"][1])]])
        b = tb.certified_argmin(inst["F"], u1, u2)
        oc = tri.optimal_correction(inst["F"], [to_rational(v) for v in u1[0]], [to_rational(v) for v in u2[0]])
        assert _contains_exact(b, 0, oc), (i, inst["kind"])
        filtered += int(not b.exact[0])
    assert filtered >= 2 * len(kinds)  # most are decided by the float filter


def test_batch_on_a_pixel_scene_and_its_errors():
    P1 = Camera([[700, 0, 320, 0], [0, 700, 240, 0], [0, 0, 1, 0]])
    P2 = Camera([[700, 40, 320, -1400], [-30, 700, 240, 200], [0, 0, 1, 100]])
    F = fundamental_matrix(P1, P2)
    rng = np.random.default_rng(1)
    X = np.hstack([rng.normal(size=(300, 3)) + [0, 0, 8], np.ones((300, 1))])
    p1 = X @ P1.to_numpy().T
    p2 = X @ P2.to_numpy().T
    p1 = p1[:, :2] / p1[:, 2:] + rng.normal(size=(300, 2))
    p2 = p2[:, :2] / p2[:, 2:] + rng.normal(size=(300, 2))
    b = tb.certified_argmin(F, p1, p2)
    assert b.fallbacks == 0 and np.all(b.cost_lo <= b.cost_hi)
    for i in range(0, 300, 60):
        oc = tri.optimal_correction(F, [to_rational(v) for v in p1[i]], [to_rational(v) for v in p2[i]])
        assert _contains_exact(b, i, oc)
    fc = tfl.optimal_correction(F.to_numpy(), p1, p2)
    assert np.all(fc.cost >= b.cost_lo * (1 - 1e-9)) and np.all(fc.cost <= b.cost_hi * (1 + 1e-9))
    with pytest.raises(ValueError, match="finite"):
        tb.certified_argmin(F, np.array([[np.nan, 0.0]]), np.array([[0.0, 0.0]]))
    with pytest.raises(tri.TriangulationError, match="rank"):
        tb.certified_argmin(np.eye(3), p1[:2], p2[:2])


def test_interval_rounding_is_outward():
    a = tb.I(np.array([0.1, -3.0, 1e-310]))
    s = a + tb.I(np.array([0.2, 1e-17, 1e-310]))
    exact = [Fraction(0.1) + Fraction(0.2), Fraction(-3.0) + Fraction(1e-17), Fraction(1e-310) * 2]
    for k, e in enumerate(exact):
        assert Fraction(float(s.lo[k])) <= e <= Fraction(float(s.hi[k]))
    p = tb.I(np.array([0.1]), np.array([0.3])) * tb.I(np.array([-0.7]), np.array([0.9]))
    assert Fraction(float(p.lo[0])) <= Fraction(0.3) * Fraction(-0.7) and Fraction(float(p.hi[0])) >= Fraction(0.3) * Fraction(0.9)
