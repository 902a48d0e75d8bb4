"""The exact sign predicates of exactchiral.predicates (issue 21 item 1), tested against Fraction arithmetic where
floating point is weakest: exact ties, cancellation far below one ulp, subnormals, the edges of the safe range,
huge and tiny or non-dyadic forms, decimals read from text.  Each weakened stage (bound, dominance test,
compensated test) is shown to give wrong answers on inputs of these tests, so the tests can fail."""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest

from exactchiral import predicates as pr


def exact_sign(values) -> int:
    v = sum((Fraction(x) for x in values), Fraction(0))
    return (v > 0) - (v < 0)


def exact_dot(form, q) -> int:
    v = sum((Fraction(a) * Fraction(b) for a, b in zip(form, q)), Fraction(0))
    return (v > 0) - (v < 0)


def rand_double(rng, lo=-60, hi=60):
    return rng.choice((-1, 1)) * (1 + rng.random()) * 2.0 ** rng.randint(lo, hi - 1)


# --- error-free transformations -------------------------------------------------------------------------------

def test_two_sum_is_exact_including_subnormals():
    rng = random.Random(0)
    a = np.array([rand_double(rng, -1074, 1000) for _ in range(3000)] + [5e-324, -5e-324, 2.0 ** -1022, 0.0])
    b = np.array([rand_double(rng, -1074, 1000) for _ in range(3000)] + [5e-324, 1e-310, -2.0 ** -1023, -0.0])
    s, e = pr.two_sum(a, b)
    assert all(Fraction(x) + Fraction(y) == Fraction(p) + Fraction(q) for x, y, p, q in zip(a, b, s, e))


@pytest.mark.parametrize("lo,hi", [(-60, 60), (-400, -300), (400, 500), (-400, 500)])
def test_two_product_is_exact_in_the_safe_range(lo, hi):
    rng = random.Random(lo)
    a = np.array([rand_double(rng, lo, hi) for _ in range(2000)])
    b = np.array([rand_double(rng, lo, hi) for _ in range(2000)])
    a[:5] = [pr.SAFE_MAX, -pr.SAFE_MIN, 0.0, 1.0 + 2.0 ** -52, -(2.0 - 2.0 ** -52)]
    b[:5] = [pr.SAFE_MAX * (1 - 2.0 ** -53), pr.SAFE_MIN, 3.0, 1.0 - 2.0 ** -53, 2.0 - 2.0 ** -52]
    keep = pr._safe(a) & pr._safe(b)
    p, e = pr.two_product(a, b)
    assert keep.all()
    assert all(Fraction(x) * Fraction(y) == Fraction(u) + Fraction(v) for x, y, u, v in zip(a, b, p, e))


def test_two_product_outside_the_safe_range_is_not_exact_so_the_range_matters():
    """Underflow breaks TwoProduct (2^-600 * 2^-500 has an error below the subnormals): the safe range excludes
    such factors, and the predicate sends them to stage 3."""
    a, b = np.array([3.0 * 2.0 ** -560]), np.array([(1 + 2.0 ** -30) * 2.0 ** -500])
    p, e = pr.two_product(a, b)
    assert Fraction(a[0]) * Fraction(b[0]) != Fraction(p[0]) + Fraction(e[0])
    assert not pr._safe(a)[0]


# --- the sign of a sum ------------------------------------------------------------------------------------------

def cancelling_sums(seed: int, count: int = 400):
    """Columns whose exact sum is tiny, zero or of either sign, far below the float error of their sum."""
    rng = random.Random(seed)
    cols = []
    for _ in range(count):
        n = rng.randint(2, 12)
        xs = [rand_double(rng, -80, 80) for _ in range(n - 1)]
        tail = -sum((Fraction(x) for x in xs), Fraction(0))
        r = rng.random()
        if r < 0.3:
            xs.append(float(tail))              # nearest double: the sum is the rounding error (tiny, any sign)
        elif r < 0.5:
            hi = float(tail)                    # an exact zero with two tail terms
            lo = float(tail - Fraction(hi))
            if tail - Fraction(hi) == Fraction(lo):
                xs += [hi, lo]
            else:
                xs.append(hi)
        else:
            xs.append(float(tail) * (1 + rng.choice((-1, 1)) * 2.0 ** -rng.randint(1, 52)))
        rng.shuffle(xs)
        cols.append(xs)
    return cols


def as_columns(cols):
    n = max(len(c) for c in cols)
    X = np.zeros((n, len(cols)))
    for j, c in enumerate(cols):
        X[:len(c), j] = c
    return X


@pytest.mark.parametrize("seed", range(3))
def test_sum_signs_are_exact_on_cancelling_sums(seed):
    cols = cancelling_sums(seed)
    got = pr.sum_signs(as_columns(cols))
    want = np.array([exact_sign(c) for c in cols])
    assert (got != pr.UNDECIDED).all()
    assert np.array_equal(got, want)
    assert (want == 0).sum() > 20 and (want == 1).sum() > 20 and (want == -1).sum() > 20


def test_sum_signs_exact_zero_with_huge_dynamic_range():
    cols = [[2.0 ** 900, 1.0, -2.0 ** 900, -1.0], [2.0 ** -1000, -2.0 ** -1000, 2.0 ** 500, -2.0 ** 500],
            [1e308, -1e308, 5e-324], [5e-324, -5e-324], [2.0 ** 100, 2.0 ** -100, -2.0 ** 100]]
    got = pr.sum_signs(as_columns(cols))
    assert got.tolist() == [0, 0, 1, 0, 1]


#: a column whose float sum after one VecSum pass has the wrong sign (found by search): the dominance test is what
#: keeps sum_signs from answering there
WRONG_AFTER_ONE_PASS = [-2.0, 0.015625, -175921857298430.03, -3145728.0, 175921860444160.0, 5.7220458984375e-06]


def test_the_dominance_test_is_needed(monkeypatch):
    assert exact_sign(WRONG_AFTER_ONE_PASS) == -1
    assert pr.sum_signs(as_columns([WRONG_AFTER_ONE_PASS]))[0] == -1
    monkeypatch.setattr(pr, "_DOMINANCE", 0.0)        # "decide as soon as s != 0"
    assert pr.sum_signs(as_columns([WRONG_AFTER_ONE_PASS]))[0] == 1


#: products P and errors E whose compensated sum s + c has the wrong sign (found by search)
COMP_P = [2.6020852139652106e-18, 8.881784197001252e-16, 1.0339757656912846e-24, 3.009265538105056e-36]
COMP_E = [-0.75, -7.378697629483821e+19, 7.378697629483821e+19, 4.163336342344337e-17]


def test_compensated_signs_are_exact_or_undecided_and_its_test_is_needed(monkeypatch):
    rng = random.Random(5)
    cols = [c for c in cancelling_sums(7, 600) if len(c) >= 2]
    half = [(c[: len(c) // 2], c[len(c) // 2:]) for c in cols]
    n = max(max(len(p), len(e)) for p, e in half)
    P, E = np.zeros((n, len(half))), np.zeros((n, len(half)))
    for j, (p, e) in enumerate(half):
        P[:len(p), j], E[:len(e), j] = p, e
    got = pr.compensated_signs(P, E)
    want = np.array([exact_sign(c) for c in cols])
    decided = got != pr.UNDECIDED
    assert np.array_equal(got[decided], want[decided]) and 0 < decided.sum() < len(cols)
    Pw, Ew = np.array(COMP_P)[:, None], np.array(COMP_E)[:, None]
    assert exact_sign(COMP_P + COMP_E) == -1
    assert pr.compensated_signs(Pw, Ew)[0] in (-1, pr.UNDECIDED)
    monkeypatch.setattr(pr, "U", 0.0)                  # the test reduced to |res| > 2^-1022
    assert pr.compensated_signs(Pw, Ew)[0] == 1
    del rng


# --- forms ------------------------------------------------------------------------------------------------------

def test_expansion_is_exact_or_refused():
    x = Fraction(1, 3)
    assert pr.expansion(x) is None                               # not dyadic
    d = Fraction(2 ** 200 + 2 ** 100 + 1, 2 ** 60)
    ex = pr.expansion(d)
    assert ex is not None and sum(Fraction(c) for c in ex) == d and len(ex) == 3
    assert pr.expansion(Fraction(2 ** 3000)) is None               # beyond the double range
    assert pr.expansion(Fraction(1, 2 ** 1100)) is None            # below the subnormals
    assert pr.expansion(Fraction(2 ** 500 + 2 ** 250 + 1), max_len=2) is None  # needs 3 components


def test_prepare_forms_scales_by_positive_factors():
    forms = [[Fraction(1, 3), Fraction(-2, 7), 0, 5], [10 ** 300, -(10 ** 300), 3 * 10 ** 300, 0], [0, 0, 0, 0],
             [Fraction(1, 10 ** 300), 0, 0, Fraction(-1, 10 ** 300)], [2 ** 80 + 1, 1, 0, 0]]
    F = pr.prepare_forms(forms)
    assert F.ints[0] == (7, -6, 0, 105) and F.ints[1] == (1, -1, 3, 0) and F.ints[3] == (1, 0, 0, -1)
    assert F.zero.tolist() == [False, False, True, False, False]
    nz = ~F.zero
    m = np.abs(F.approx[nz]).max(axis=1)
    assert ((m >= 1) & (m < 2)).all()
    assert F.eligible.tolist() == [True, True, True, True, True]
    assert F.expansions.shape[1] == 2                              # 2^80 + 1 needs two doubles


# --- the predicates against exact arithmetic ---------------------------------------------------------------------

def forms_for_tests():
    return [[3, -1, 2, 7], [Fraction(1, 3), Fraction(2, 3), -1, Fraction(1, 7)], [0, 0, 0, 1],
            [10 ** 40 + 1, 1, -(10 ** 40), 3], [Fraction(2 ** 700 + 1, 2 ** 700), 1, 0, 0],
            [1, 10 ** -30, 0, 0]]


def hard_points(forms, seed=0, count=40):
    """Points on each form's plane (in exact arithmetic, then rounded), one ulp away, tiny and huge ones."""
    rng = random.Random(seed)
    pts = []
    for f in forms:
        f = [Fraction(x) for x in f]
        j = max(range(4), key=lambda i: abs(f[i]))
        for _ in range(count):
            q = [Fraction(rand_double(rng, -30, 30)) for _ in range(4)]
            q[j] = 0
            q[j] = -sum(a * b for a, b in zip(f, q)) / f[j]
            d = [float(x) for x in q]
            pts.append(d)
            nudged = list(d)
            nudged[j] = float(np.nextafter(d[j], rng.choice((-np.inf, np.inf))))
            pts.append(nudged)
            if all(Fraction(x) == y for x, y in zip(d, q)):
                pts.append([x * 2.0 ** -1040 for x in d])       # exactly on the plane, subnormal
    pts += [[1e300, -1e300, 1e-300, 1.0], [5e-324, 0.0, -5e-324, 0.0], [1.7e308, 1.7e308, -1.7e308, 1.0],
            [0.0, 0.0, 0.0, 0.0], [2.0 ** -1074, 1.0, 0.0, 0.0]]
    return np.array(pts)


def test_form_signs_are_exact_on_hard_points():
    forms = forms_for_tests()
    F = pr.prepare_forms(forms)
    Q = hard_points(forms)
    stats = pr.SignStats()
    got = pr.form_signs(Q, F, stats=stats)
    want = np.array([[exact_dot(f, q) for f in forms] for q in Q])
    assert np.array_equal(got, want), np.argwhere(got != want)[:5]
    assert stats.float > 0 and stats.eft > 0 and stats.exact > 0
    assert (want == 0).sum() > 50                                  # exact ties were asked, and answered


def test_pair_signs_match_form_signs_and_exact():
    forms = forms_for_tests()
    F = pr.prepare_forms(forms)
    Q = hard_points(forms, seed=3)
    rng = np.random.default_rng(0)
    fi = rng.integers(0, len(forms), size=3000)
    pi = rng.integers(0, len(Q), size=3000)
    got = pr.pair_signs(F, Q, fi, pi, chunk=700)
    want = np.array([exact_dot(forms[a], Q[b]) for a, b in zip(fi, pi)])
    assert np.array_equal(got, want)


def test_pair_signs_with_decimal_points_use_the_decimals():
    """Points given as decimals (text files): the doubles are their roundings; a decimal exactly on a plane is 0,
    a decimal 1e-30 off it has that sign, although the rounded doubles may say otherwise."""
    forms = [[1, 1, 1, -1], [Fraction(1, 10), 0, 0, Fraction(-1, 100)]]
    F = pr.prepare_forms(forms)
    decs = [("0.1", "0.2", "0.7", "1"), ("0.1", "0.2", "0.7000000000000000000000000000001", "1"),
            ("0.1", "5", "-4", "1"), ("0.0999999999999999999999999999", "0", "0", "1"), ("3", "0", "0", "1")]
    exact = [[Fraction(x) for x in d] for d in decs]
    Q = np.array([[float(x) for x in d] for d in decs])
    fi = np.array([0, 0, 0, 1, 1, 0, 1])
    pi = np.array([0, 1, 2, 3, 2, 4, 4])
    got = pr.pair_signs(F, Q, fi, pi, exact_point=lambda k: exact[k])
    want = [exact_dot(forms[a], exact[b]) for a, b in zip(fi, pi)]
    assert got.tolist() == want == [0, 1, 1, -1, 0, 1, 1]


def test_a_filter_without_its_bound_is_caught():
    """With the stage-1 bound set to zero the filter trusts every float sign and misclassifies hard points."""
    forms = forms_for_tests()
    F = pr.prepare_forms(forms)
    Q = hard_points(forms, seed=1)
    want = np.array([[exact_dot(f, q) for f in forms] for q in Q])
    got = pr.form_signs(Q, F, bound_factor=0.0, underflow=0.0)
    assert (got != want).sum() > 0
