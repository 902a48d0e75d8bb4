"""The float filter's exact layers (:mod:`exactchiral.predicates`, :mod:`exactchiral.chirality.membership`) on
what their users rely on (issue 14, the survivors of the mutation run): chunking never changes a sign, the
signs come back as the documented int8 array, the stage counters add up, and the exact reference reads every
coordinate of the point."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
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
