"""Inputs and reported fields that the first mutation runs found unchecked (issue 14): the LP's input errors name
the input and its pairing rules hold at their boundaries, an LP result says whether it minimised, decimal
exponents at the documented limit, numpy scalars as vector entries, the membership cache's cold path, the sign
statistics a batch reports."""

from __future__ import annotations

import numpy as np
import pytest
from flint import fmpq

from exactchiral.chirality import membership as mb
from exactchiral.cones.lp import solve_lp
from exactchiral.errors import CertificateFormatError, NotANumberError, ShapeError
from exactchiral.geometry import Arrangement, Camera
from exactchiral.parse import MAX_DECIMAL_EXPONENT, certificate_index, parse_vector, to_rational


# --- solve_lp: bad inputs name the input; A and b go together ---------------------------------------------------

@pytest.mark.parametrize("kw, words", [
    (dict(c="x"), "^c"),
    (dict(c=[1, 2], A_ub=[[1, 2], [1]], b_ub=[1, 1]), "^A_ub"),
    (dict(c=[1, 2], A_ub=[[1, 2]], b_ub=[1], A_eq=[[1, 2, 3]], b_eq=[1]), "^A_eq"),
    (dict(c=[1, 2], A_eq=[[1]], b_eq=[1]), "^A_eq"),
    (dict(c=[1, 2], A_ub=[[1, 2]]), "b_ub is missing"),
    (dict(c=[1, 2], A_eq=[[1, 2]]), "b_eq is missing"),
    (dict(c=[1, 2], b_ub=[1]), "b_ub"),
    (dict(c=[1, 2], b_eq=[1]), "b_eq"),
    (dict(c=[1], bounds=[("x", 1)]), r"bounds\[0\]\[0\]"),
    (dict(c=[1], bounds=[(0, "y")]), r"bounds\[0\]\[1\]"),
])
def test_lp_input_errors_name_the_input(kw, words):
    with pytest.raises((ShapeError, NotANumberError), match=words):
        solve_lp(**kw)


def test_an_lp_result_says_whether_it_maximised():
    inf = solve_lp([1], A_ub=[[1], [-1]], b_ub=[0, -1], maximize=False)
    unb = solve_lp([1], A_ub=[[1]], b_ub=[0], maximize=False)
    opt = solve_lp([1], A_ub=[[-1]], b_ub=[0], maximize=False)
    assert (inf.status, unb.status, opt.status) == ("infeasible", "unbounded", "optimal")
    assert inf.maximize is False and unb.maximize is False and opt.maximize is False
    assert unb.ray[0] < 0 and opt.value == 0
    assert solve_lp([1], A_ub=[[1], [-1]], b_ub=[0, -1]).maximize is True


# --- the number readers at their limits ---------------------------------------------------------------------------

def test_decimal_exponents_are_refused_beyond_the_limit_only():
    assert to_rational(f"1e{MAX_DECIMAL_EXPONENT}") == fmpq(10) ** MAX_DECIMAL_EXPONENT
    assert to_rational(f"1e-{MAX_DECIMAL_EXPONENT}") == fmpq(1, 10 ** MAX_DECIMAL_EXPONENT)
    for s in (f"1e{MAX_DECIMAL_EXPONENT + 1}", f"2.5E-{MAX_DECIMAL_EXPONENT + 1}", "1e999999999999"):
        with pytest.raises(NotANumberError, match=f"decimal string '{s}' has an exponent beyond"):
            to_rational(s)


def test_a_bad_hexadecimal_string_is_named():
    with pytest.raises(NotANumberError, match="hexadecimal string '0xp3' has no digits"):
        to_rational("0xp3")


def test_numpy_scalars_are_vector_entries_and_arrays_are_not():
    v = parse_vector([np.float64(0.5), np.int64(-3), np.int32(2)], "v")
    assert v == [fmpq(1, 2), fmpq(-3), fmpq(2)]
    with pytest.raises(ShapeError, match="v: vector entry 1 is itself a sequence"):
        parse_vector([1, np.array([1, 2])], "v")
    with pytest.raises(ShapeError, match=r"v: expected a 1-dimensional array, got shape \(2, 2\)"):
        parse_vector(np.array([[1, 2], [3, 4]], dtype=object), "v")


def test_a_bad_certificate_index_is_named():
    for bad in (1.0, "1", True, np.float64(1)):
        with pytest.raises(CertificateFormatError, match="pair: expected an integer index, got"):
            certificate_index(bad, "pair")


# --- membership: the cache's cold path, and the statistics -------------------------------------------------------

def _arr():
    return Arrangement([Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]),
                        Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]])])


def test_membership_is_the_same_cold_and_cached():
    pts = np.array([[0, 0, 1, 1], [0, 0, 3, 1], [0, 0, -1, 1], [0, 0, 2, 1], [1, 1, 1, 0]], dtype=np.float64)
    mb._CACHE.clear()
    cold = mb.members(pts, _arr())
    assert len(mb._CACHE) == 1
    warm = mb.members(pts, _arr())
    assert list(cold.inside) == list(warm.inside) == [False, True, False, True, True]
    assert cold.domain_nonempty and len(mb._CACHE) == 1


def test_membership_statistics_add_up():
    rng = np.random.default_rng(3)
    pts = np.hstack([rng.normal(size=(200, 3)), np.ones((200, 1))])
    pts[:20, 2] = 0.0                         # on the principal plane of camera 1: zero signs, past the filter
    pts[20:40, 2] = 2.0                       # on camera 2's
    mb._CACHE.clear()
    b = mb.members(pts, _arr())
    st = b.stages
    assert set(st) == {"float_filter", "error_free", "exact_rational"}
    assert b.fallback_entries > 0 and b.fallback_points > 0
    assert st["float_filter"] + b.fallback_entries == 3 * len(pts)
    assert st["error_free"] + st["exact_rational"] == b.fallback_entries
    assert b.fallback_rate == b.fallback_points / len(pts)
    assert [bool(x) for x in b.inside] == [_inside(q) for q in pts]


def _inside(q):
    s = mb.exact_form_signs(q, [[0, 0, 1, 0], [0, 0, 1, -2], [0, 0, 0, 1]])   # n_1, n_2, n_inf
    return all(t >= 0 for t in s) or all(t <= 0 for t in s)


def test_points_of_the_wrong_kind_are_refused_with_the_reason():
    with pytest.raises(ShapeError, match="points must be a float64 array, got dtype int64"):
        mb.members(np.zeros((2, 4), dtype=np.int64), _arr())
    with pytest.raises(ShapeError, match=r"points must have shape \(n, 4\), got \(2, 3\)"):
        mb.members(np.zeros((2, 3)), _arr())


def test_an_empty_right_hand_side_alone_is_an_empty_block():
    r = solve_lp([1], b_ub=[], bounds=[(0, 5)])
    assert r.status == "optimal" and r.value == 5
    r = solve_lp([1], b_eq=[], bounds=[(0, 5)], maximize=False)
    assert r.status == "optimal" and r.value == 0


def test_a_huge_sympy_number_is_refused_by_name():
    import sympy as sp

    from exactchiral.parse import MAX_CERTIFICATE_BITS, certificate_number

    with pytest.raises(CertificateFormatError, match=r"^y\[0\]"):
        certificate_number(sp.Integer(2 ** (MAX_CERTIFICATE_BITS + 5)), "y[0]")
    with pytest.raises(CertificateFormatError, match=r"^y\[1\]"):
        certificate_number(sp.Rational(1, 2 ** (MAX_CERTIFICATE_BITS + 5)), "y[1]")
    assert certificate_number(sp.Rational(-3, 4), "y") == fmpq(-3, 4)


def test_an_empty_domain_says_so_and_contains_nothing():
    from exactchiral.claims.chiral_domain import _joint_image as c4

    b = mb.members(np.array([[0.0, 0.0, 1.0, 1.0], [1.0, 2.0, 3.0, 0.0]]), c4.train_track_plus())
    assert b.domain_nonempty is False and not b.inside.any()


def test_sign_statistics_accumulate_over_calls():
    from exactchiral import predicates as pr

    F = pr.prepare_forms([[1, -1, 0, 0], [0, 0, 1, 0]])
    Q = np.array([[1.0, 1.0, 0.0, 1.0], [2.0, 1.0, 3.0, 1.0], [0.1, 0.3, -1.0, 1.0]])
    st = pr.SignStats()
    pr.form_signs(Q, F, stats=st)
    once = st.as_dict()
    pr.form_signs(Q, F, stats=st)
    assert st.as_dict() == {k: 2 * v for k, v in once.items()} and st.total == 2 * Q.shape[0] * 2
