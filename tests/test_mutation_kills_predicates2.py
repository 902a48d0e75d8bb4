"""exactchiral.predicates, second round of mutation survivors (issue 14): which stage decides a sign
(:class:`~exactchiral.predicates.SignStats`, reported to the user) on ties and on the closed safe range of
TwoProduct, the pass budgets a caller passes are honoured, stage 1's overflow cut at 2^1019 and its column layout,
the form checks and the zero form's exponent, and no floating-point warning where an overflow gives inf - inf
(a bug fixed here: the NaN sign was cast to int8 outside the warnings guard)."""

from __future__ import annotations

import warnings
from fractions import Fraction

import numpy as np
import pytest

from exactchiral import predicates as pr


def _exact(form, q) -> int:
    v = sum((Fraction(a) * Fraction(b) for a, b in zip(form, q)), Fraction(0))
    return (v > 0) - (v < 0)


def _one_pair(form, q):
    """(sign, stats) of one form at one point through form_signs."""
    stats = pr.SignStats()
    s = pr.form_signs(np.array([q]), pr.prepare_forms([form]), stats=stats)
    return int(s[0, 0]), stats


def test_a_true_tie_is_decided_error_free_not_by_rationals():
    """(1, 1, 0, 0) at (0.1, -0.1, 0, 1) is exactly 0: stage 1 cannot decide it, the compensated sum cannot
    either (res = 0), the distillation does (E = 0): sign 0 counted in stage 2 ("error_free"), none in stage 3."""
    sign, stats = _one_pair((1, 1, 0, 0), (0.1, -0.1, 0.0, 1.0))
    assert sign == 0
    assert stats.as_dict() == {"float_filter": 0, "error_free": 1, "exact_rational": 0}


def test_a_batch_of_ties_and_near_ties_is_decided_in_stage_2():
    """Several undecided pairs at once: ties (0) and one-ulp imbalances (+-1) all decided error-free, correctly."""
    forms = [(1, 1, 0, 0), (1, -1, 0, 0), (3, 1, 0, 0)]
    pts = [(0.1, -0.1, 0.0, 1.0), (0.1, 0.1, 0.0, 1.0), (0.1, -0.30000000000000004, 0.0, 1.0),
           (0.1, np.nextafter(-0.1, 0.0), 0.0, 1.0)]
    stats = pr.SignStats()
    got = pr.form_signs(np.array(pts), pr.prepare_forms(forms), stats=stats)
    assert [[int(x) for x in row] for row in got] == [[_exact(f, q) for f in forms] for q in pts]
    assert stats.exact == 0 and stats.eft >= 3


def test_the_safe_range_of_two_product_is_closed_at_2_to_the_minus_400():
    """A form entry whose exact expansion has a component exactly SAFE_MIN = 2^-400 (2^400 + 1 scaled to
    1 + 2^-400) is eligible for stage 2: decided error-free, with the right sign (+1: the 2^-400 decides it)."""
    form = (2 ** 400 + 1, -(2 ** 400), 0, 0)
    F = pr.prepare_forms([form])
    assert bool(F.eligible[0]) and F.expansions[0, 1, 0] == pr.SAFE_MIN
    sign, stats = _one_pair(form, (1.0, 1.0, 0.0, 0.0))
    assert sign == 1 and stats.eft == 1 and stats.exact == 0


def test_a_caller_s_pass_budget_is_honoured():
    """expansion_dot_signs(max_passes=0) leaves open what the compensated sum leaves (the tie: UNDECIDED); the
    default budget decides it (0)."""
    F = pr.prepare_forms([(1, 1, 0, 0)])
    Q = np.array([[0.1], [-0.1], [0.0], [1.0]])
    assert int(pr.expansion_dot_signs(F.expansions, F.exp_split, Q, max_passes=0)[0]) == pr.UNDECIDED
    assert int(pr.expansion_dot_signs(F.expansions, F.exp_split, Q)[0]) == 0


def test_sum_signs_tests_each_column_against_its_own_errors():
    """One pass over two columns: [0, 0] (no error: exactly 0) and [2^-60, 1] (error 2^-60, sum 1 dominates):
    both decided after one pass, each by its own error sum, not by the batch's."""
    X = np.array([[0.0, 2.0 ** -60], [0.0, 1.0]])
    assert [int(x) for x in pr.sum_signs(X, max_passes=1)] == [0, 1]


def test_stage_1_gives_up_exactly_from_2_to_the_1019():
    """T = +inf for a point with S^ = sum |q_j| >= 2^1019 (overflow possible), finite below, and only for that
    point: a moderate point beside it keeps its finite threshold."""
    F = pr.prepare_forms([(1, 0, 0, 1)])
    Q = np.array([[2.0 ** 1019, 0.0, 0.0, 0.0], [3000.0, 0.0, 0.0, 1.0], [2.0 ** 1018, 0.0, 0.0, 0.0]])
    T = pr.thresholds(Q, F)
    assert T[0] == np.inf
    assert np.isfinite(T[1]) and np.isfinite(T[2])
    assert np.isfinite(pr.thresholds(Q[1:], F)).all()


def test_thresholds_of_transposed_points_are_the_same():
    """``columns=True`` takes the (4, n) transpose: the same thresholds as the (n, 4) points."""
    rng = np.random.default_rng(3)
    Q = rng.normal(size=(7, 4)) * 10.0 ** rng.integers(-5, 6, size=(7, 1))
    F = pr.prepare_forms([(1, 2, 3, 4), (-5, 0, 1, 0)])
    assert np.array_equal(pr.thresholds(np.ascontiguousarray(Q.T), F, columns=True), pr.thresholds(Q, F))


def test_a_form_of_the_wrong_length_is_refused_saying_so():
    """A form of 3 entries: ValueError naming the count."""
    with pytest.raises(ValueError, match=r"a form has 4 entries, got 3"):
        pr.prepare_forms([(1, 2, 3)])


def test_the_zero_form_has_exponent_zero():
    """scaled_integer_form: e = bit_length of the largest |entry| (2^(e-1) <= max < 2^e), so e = 0 for the zero
    form, whose entries stay 0."""
    assert pr.scaled_integer_form((0, 0, 0, 0)) == ((0, 0, 0, 0), 0)
    assert pr.scaled_integer_form((Fraction(1, 2), 0, 0, Fraction(-3, 4))) == ((2, 0, 0, -3), 2)
    assert pr.scaled_integer_form((6, 0, 0, 4)) == ((3, 0, 0, 2), 2)


def test_an_overflowing_inf_minus_inf_raises_no_warning():
    """(7, 6, 0, 0) scaled to (1.75, 1.5) at (1.7e308, -1.7e308, 0, 1): both products overflow, P = inf - inf =
    NaN; the sign (+1, exactly) is found by the later stages without a RuntimeWarning (neither 'invalid value'
    in the arithmetic nor in the cast of NaN to int8)."""
    form = (7, 6, 0, 0)
    F = pr.prepare_forms([form])
    Q = np.array([[1.7e308, -1.7e308, 0.0, 1.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a = pr.pair_signs(F, Q, np.array([0]), np.array([0]))
        b = pr.form_signs(Q, F)
    assert int(a[0]) == int(b[0, 0]) == _exact(form, Q[0]) == 1


def test_prepared_forms_have_the_documented_shapes_and_types():
    """``expansions`` is (4, L, k) with L the longest exact expansion (1 for integer forms below 2^53, 2 for
    2^400 + 1 scaled to 1 + 2^-400); ``eligible`` and ``zero`` are bool arrays, also for no forms at all."""
    assert pr.prepare_forms([(1, 2, 3, 4), (0, 0, 0, 0)]).expansions.shape == (4, 1, 2)
    assert pr.prepare_forms([(2 ** 400 + 1, 1, 0, 0)]).expansions.shape == (4, 2, 1)
    empty = pr.prepare_forms([])
    assert empty.eligible.dtype == bool and empty.zero.dtype == bool and empty.approx.shape == (0, 4)
