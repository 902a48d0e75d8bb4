"""exactchiral.predicates where its fast paths stop being exact (issue 14): the exact stage on doubles whose
float sum cancels wrongly, forms with integer entries just past 2^53 (a double no longer holds them), numpy
integer entries, and no floating-point warnings on overflowing points (the module promises none)."""

from __future__ import annotations

import warnings
from fractions import Fraction

import numpy as np

from exactchiral import predicates as pr


def _exact(form, q) -> int:
    v = sum((Fraction(a) * Fraction(b) for a, b in zip(form, q)), Fraction(0))
    return (v > 0) - (v < 0)


def test_the_exact_stage_reads_doubles_exactly():
    # 2^53 + 1 - 2^53 = 1 exactly; in doubles 2^53 + 1 rounds to 2^53 and the sum is 0
    q = (2.0 ** 53, 1.0, 2.0 ** 53, 0.0)
    assert pr.exact_dot_sign((1, 1, -1, 0), q) == 1
    assert pr.exact_dot_sign((-1, -1, 1, 0), q) == -1
    assert pr.exact_dot_sign((1, 0, -1, 0), q) == 0
    assert pr.exact_dot_sign((1, 1, -1, 0), (Fraction(2 ** 53), Fraction(1), Fraction(2 ** 53), Fraction(0))) == 1


def test_forms_past_2_to_the_53_keep_every_bit():
    """(2^53 + 1, -2^53, 0, 0) at (1, 1, 0, 0) is +1 exactly; with 2^53 + 1 rounded to a double it would be 0."""
    big = 2 ** 53 + 1
    for form, q in [((big, -(2 ** 53), 0, 0), (1.0, 1.0, 0.0, 0.0)),
                    ((-big, 2 ** 53, 0, 0), (1.0, 1.0, 0.0, 0.0)),
                    ((2 ** 54 + 1, -(2 ** 54), 0, 0), (1.0, 1.0, 0.0, 0.0)),
                    ((big, -(2 ** 53), 7, 0), (1.0, 1.0, 0.0, 1.0))]:
        F = pr.prepare_forms([form])
        got = pr.form_signs(np.array([q]), F)
        assert int(got[0, 0]) == _exact(form, q), (form, q)


def test_numpy_integer_form_entries_are_their_values():
    forms = [[np.int64(3), np.int64(-1), np.int32(0), np.int64(2)], [np.int64(1), 0, 0, np.int16(-1)]]
    plain = [[3, -1, 0, 2], [1, 0, 0, -1]]
    rng = np.random.default_rng(1)
    Q = np.hstack([rng.integers(-3, 4, size=(40, 3)).astype(float), np.ones((40, 1))])
    a = pr.form_signs(Q, pr.prepare_forms(forms))
    b = pr.form_signs(Q, pr.prepare_forms(plain))
    assert (a == b).all()
    assert [tuple(r) for r in a[:5]] == [tuple(_exact(f, q) for f in plain) for q in Q[:5]]


def test_overflowing_and_underflowing_points_raise_no_warning():
    F = pr.prepare_forms([[1, -1, 0, 0], [0, 0, 1, 0], [1, 1, 1, 1]])
    Q = np.array([[1e308, 1e308, -1e308, 1.0], [5e-324, -5e-324, 0.0, 1.0], [1e308, -1e308, 1e308, 1e308]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = pr.form_signs(Q, F)
    for k, q in enumerate(Q):
        assert [int(x) for x in got[k]] == [_exact(f, q) for f in ([1, -1, 0, 0], [0, 0, 1, 0], [1, 1, 1, 1])]
