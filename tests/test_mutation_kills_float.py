"""The float filter's exact layers (:mod:`exactchiral.predicates`, :mod:`exactchiral.chirality.membership`) on
what their users rely on (issue 14, the survivors of the mutation run): chunking never changes a sign, the
signs come back as the documented int8 array, the stage counters add up, and the exact reference reads every
coordinate of the point."""

from __future__ import annotations

import re
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from exactchiral import predicates as pr
from exactchiral.chirality import membership as mb

from test_predicates import exact_dot, forms_for_tests, hard_points


def _pairs(n, seed=0):
    forms = forms_for_tests()
    Q = hard_points(forms, seed=seed)
    rng = np.random.default_rng(seed)
    fi = rng.integers(0, len(forms), size=n)
    pi = rng.integers(0, len(Q), size=n)
    want = np.array([exact_dot(forms[a], Q[b]) for a, b in zip(fi, pi)])
    return pr.prepare_forms(forms), Q, fi, pi, want


def test_pair_signs_are_the_same_in_every_chunk_size():
    F, Q, fi, pi, want = _pairs(400)
    for chunk in (7, 64, 399, 400, 1 << 20):
        stats = pr.SignStats()
        got = pr.pair_signs(F, Q, fi, pi, stats=stats, chunk=chunk)
        assert got.dtype == np.int8 and got.shape == (400,)
        assert np.array_equal(got, want), chunk
        assert stats.float + stats.eft + stats.exact == 400 and stats.float > 0


def test_pair_signs_of_two_batches_do_not_leak_into_each_other():
    F1, Q1, fi1, pi1, want1 = _pairs(300, seed=1)
    F2, Q2, fi2, pi2, want2 = _pairs(300, seed=2)
    assert not np.array_equal(want1, want2)
    assert np.array_equal(pr.pair_signs(F1, Q1, fi1, pi1, chunk=50), want1)
    assert np.array_equal(pr.pair_signs(F2, Q2, fi2, pi2, chunk=50), want2)


def test_exact_form_signs_read_every_coordinate():
    """Forms and a point whose four products have different magnitudes: dropping, repeating or negating any
    one of them changes some sign."""
    Nq = [[fmpq(1), fmpq(2), fmpq(4), fmpq(-5)], [fmpq(1), fmpq(-2), fmpq(4), fmpq(-1)],
          [fmpq(-1), fmpq(2), fmpq(-4), fmpq(1)], [fmpq(0), fmpq(1), fmpq(-1, 2), fmpq(0)]]
    q = [1.0, 1.0, 0.5, 1.0]
    ref = [(v > 0) - (v < 0) for v in (sum(Fraction(int(a.p), int(a.q)) * Fraction(b) for a, b in zip(col, q))
                                       for col in Nq)]
    assert ref == [0, 0, 0, 1]                   # three points exactly on their planes
    assert mb.exact_form_signs(q, Nq) == ref


def _forms_with_a_zero_form():
    forms = forms_for_tests() + [[0, 0, 0, 0]]
    return forms, pr.prepare_forms(forms)


def test_form_signs_for_affine_and_homogeneous_points_agree_and_are_exact():
    forms, F = _forms_with_a_zero_form()
    Q4 = hard_points(forms_for_tests(), seed=5)
    want = np.array([[exact_dot(f, q) for f in forms] for q in Q4])
    assert (want[:, -1] == 0).all() and (want[:, :-1] == 0).sum() > 10
    stats = pr.SignStats()
    got = pr.form_signs(Q4, F, stats=stats)
    assert got.dtype == np.int8 and got.shape == want.shape and np.array_equal(got, want)
    assert stats.float + stats.eft + stats.exact == want.size and stats.float > 0
    rows = [4, 0, 2]
    assert np.array_equal(pr.form_signs(Q4, F, rows=rows), want[rows])
    A3 = [[0.0, 7.0, 0.0], [0.0, 0.0, 5.0], [1.5, -2.0, 0.25], [0.0, 0.0, 0.0]]   # on planes 0 and 5, off, origin
    want3 = np.array([[exact_dot(f, q + [1]) for f in forms] for q in A3])
    assert want3[0, 0] == 0 and want3[1, 5] == 0
    assert np.array_equal(pr.form_signs(np.array(A3), F), want3)             # (n, 3) means (x, y, z, 1)
    assert np.array_equal(pr.form_signs(A3, F), want3)                       # a list of rows
    assert np.array_equal(pr.form_signs(np.array([q + [1.0] for q in A3]), F), want3)


def test_integer_points_are_read_as_their_values():
    forms, F = _forms_with_a_zero_form()
    P = np.array([[1, 2, 3], [-4, 0, 7], [0, 0, 0]], dtype=np.int64)
    want = np.array([[exact_dot(f, list(q) + [1]) for f in forms] for q in P.tolist()])
    assert np.array_equal(pr.form_signs(P, F), want)
    fi = np.repeat(np.arange(len(forms)), 3)
    pi = np.tile(np.arange(3), len(forms))
    assert np.array_equal(pr.pair_signs(F, P, fi, pi), want.T.reshape(-1))


def test_pair_signs_of_a_zero_form_are_zero():
    forms, F = _forms_with_a_zero_form()
    Q = hard_points(forms_for_tests(), seed=6)
    z = len(forms) - 1
    got = pr.pair_signs(F, Q, np.full(len(Q), z), np.arange(len(Q)))
    assert got.dtype == np.int8 and not got.any()


@pytest.mark.parametrize("shape", [(4, 2), (4, 5), (6,), (2, 3, 4)])
def test_points_of_another_shape_are_refused_with_the_shape(shape):
    forms, F = _forms_with_a_zero_form()
    with pytest.raises(ValueError, match=re.escape(f"points must have shape (n, 3) or (n, 4), got {shape}")):
        pr.form_signs(np.zeros(shape), F)
    with pytest.raises(ValueError, match="points must have shape"):
        pr.pair_signs(F, np.zeros(shape), np.array([0]), np.array([0]))


def test_a_nonfinite_point_is_refused_naming_its_row():
    from exactchiral.errors import NotANumberError
    from test_float_filter import arrangements

    arr = arrangements()[1]
    pts = np.array([[1.0, 2.0, 3.0, 1.0], [0.0, 0.0, 1.0, 1.0], [np.nan, 0.0, 0.0, 1.0], [np.inf, 0, 0, 1]])
    with pytest.raises(NotANumberError, match=re.escape("row 2 of the points is not finite (NaN or infinity)")):
        mb.members(pts, arr)


def test_forms_given_as_fmpq_fraction_int_float_or_exact_strings_prepare_alike():
    """prepare_forms takes any exact scalar; the same rational in another type gives the same exact signs."""
    import sympy

    base = [[Fraction(1, 3), Fraction(-2, 7), 5, Fraction(1, 2)], [3, -1, 2, 7], [0, 0, 0, 0]]
    variants = [
        base,
        [[fmpq(int(Fraction(x).numerator), int(Fraction(x).denominator)) for x in f] for f in base],
        [[sympy.Rational(Fraction(x).numerator, Fraction(x).denominator) for x in f] for f in base],
        [[x if Fraction(x).denominator != 1 else float(x) for x in f] for f in base],
    ]
    pts = np.array([[3.0, 7.0, 0.0, 2.0], [1.0, 2.0, 3.0, 4.0], [-1.0, 0.5, 0.25, 1.0]])   # the first on plane 0
    want = np.array([[exact_dot(f, q) for f in base] for q in pts])
    assert want[0, 0] == 0
    for forms in variants:
        F = pr.prepare_forms(forms)
        assert np.array_equal(F.zero, [False, False, True])
        assert np.array_equal(pr.form_signs(pts, F), want)


def test_members_of_decimal_points_use_their_exact_values():
    """z = 0.3 lies on camera 1's principal plane 10 z = 3; its double lies just below it.  Read exactly the
    point is in D_A (every form >= 0, one = 0); as the double it is not (n_1 < 0 < n_2)."""
    from exactchiral.geometry import Arrangement, Camera

    arr = Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 10, -3]]),
                       Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])
    pts = np.array([[0.5, 0.25, 0.3, 1.0], [0.5, 0.25, 0.5, 1.0]])
    exact = [[Fraction("0.5"), Fraction("0.25"), Fraction("0.3"), Fraction(1)], [Fraction("0.5"), Fraction("0.25"),
                                                                                 Fraction("0.5"), Fraction(1)]]
    assert mb.members(pts, arr, exact_point=lambda k: exact[k]).inside.tolist() == [True, True]
    assert mb.members(pts, arr).inside.tolist() == [False, True]


def test_members_of_no_points():
    from test_float_filter import arrangements

    out = mb.members(np.zeros((0, 4)), arrangements()[1])
    assert out.inside.shape == (0,)


def test_a_callers_underflow_and_bound_factor_are_honoured():
    """A threshold so large that stage 1 can decide nothing sends every sign to the exact stages: the signs stay
    exact and the counters say so (the parameters are how the tests make the filter distrust itself)."""
    forms, F = _forms_with_a_zero_form()
    Q = hard_points(forms_for_tests(), seed=7)
    want = np.array([[exact_dot(f, q) for f in forms] for q in Q])
    for kw in (dict(underflow=1e300), dict(bound_factor=1e300)):
        st = pr.SignStats()
        assert np.array_equal(pr.form_signs(Q, F, stats=st, **kw), want)
        assert st.float == F.zero.sum() * len(Q) and st.eft + st.exact > 0
        st2 = pr.SignStats()
        fi = np.repeat(np.arange(len(forms)), len(Q))
        pi = np.tile(np.arange(len(Q)), len(forms))
        assert np.array_equal(pr.pair_signs(F, Q, fi, pi, stats=st2, **kw), want.T.reshape(-1))
        assert st2.float == F.zero.sum() * len(Q)


def test_sum_signs_of_one_two_and_many_terms_are_exact():
    """Column sums of 1, 2 and 30 doubles, with cancellations to exactly 0 and to one ulp."""
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 30):
        X = rng.standard_normal((n, 40)) * 2.0 ** rng.integers(-40, 40, size=(n, 40))
        if n > 1:
            X[-1, :10] = -X[:-1, :10].sum(axis=0)          # rounded: the exact sum is tiny but maybe not 0
            X[:, 10:12] = 0.0
            X[0, 12], X[1, 12] = 1.0, -1.0
            X[0, 13], X[1, 13] = 1.0, -(1.0 + 2.0 ** -52)
        want = [(s > 0) - (s < 0) for s in (sum(Fraction(float(v)) for v in X[:, j]) for j in range(X.shape[1]))]
        got = pr.sum_signs(X.copy())
        assert got.dtype == np.int8 and got.tolist() == want, n
