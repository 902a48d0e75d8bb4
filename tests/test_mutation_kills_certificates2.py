"""The certificate checkers' input reading (``exactchiral.cones.certificates``): what a user hands them is read
exactly or refused with a :class:`CertificateFormatError` that names the field, at the documented limits decided
exactly (issue 14: the survivors of the checker module's mutation run).

Every test goes through the public checkers (``check_lp``, ``check_feasibility``)."""

from __future__ import annotations

import ctypes
from collections import namedtuple
from decimal import Decimal
from types import SimpleNamespace

import numpy as np
import pytest

from exactchiral.cones import certificates
from exactchiral.cones.certificates import (_MAX_CHARS, CertificateFormatError, check_cone_membership,
                                            check_dual_membership, check_feasibility, check_lp, check_remark1)
from exactchiral.numbers import Matrix

#: max x s.t. x <= 1: optimum x = 1 with the dual y_ub = [1]
Q = {"c": [1], "A_ub": [[1]], "b_ub": [1], "bounds": None, "maximize": True}


def optimal(x=(1,), y_ub=(1,), **kw):
    return dict({"status": "optimal", "x": list(x), "y_ub": list(y_ub), "value": None}, **kw)


# -- the question: a right-hand side belongs to its rows ---------------------------------------------------------

@pytest.mark.parametrize("key, rows", [("b_ub", "A_ub"), ("b_eq", "A_eq")])
def test_a_right_hand_side_without_its_rows_is_a_malformed_question(key, rows):
    """A ``b_ub`` / ``b_eq`` given without ``A_ub`` / ``A_eq`` (or with an empty one) has the wrong length: a
    malformed question, refused as ``solve_lp`` and ``check_feasibility`` refuse it (it was silently ignored);
    an empty right-hand side with no rows stays well-formed."""
    q = {"c": [1], "bounds": [(0, 1)]}
    ok = optimal(y_ub=(), y_upper=[1])
    assert check_lp(q, ok)
    assert check_lp(dict(q, **{key: [], rows: []}), ok)
    for extra in ({key: [1]}, {key: [1], rows: []}):
        with pytest.raises(CertificateFormatError, match=f"the question's {key} has length 1, expected 0"):
            check_lp(dict(q, **extra), ok)


# -- error messages name the field -------------------------------------------------------------------------------

def test_a_missing_vector_is_a_format_error_naming_it():
    """A vector that has no length to default to (the cone checkers' x, lambdas, y; Remark 1's y) given as
    None is refused with a CertificateFormatError naming it (the checker's private exception escaped)."""
    G = [[1, 0], [0, 1]]
    cases = [(lambda: check_cone_membership(G, [1, 1], ("in", None)), "lambdas"),
             (lambda: check_cone_membership(G, [-1, 1], ("out", None)), "y"),
             (lambda: check_cone_membership(G, None, ("in", [1, 1])), "x"),
             (lambda: check_dual_membership(G, None, ("in", None)), "y"),
             (lambda: check_remark1([[1, -1]], [[1, 1]], {"value": 1}), "y")]
    for call, name in cases:
        with pytest.raises(CertificateFormatError, match=f"^{name} is missing$"):
            call()
    assert check_cone_membership(G, [1, 1], ("in", [1, 1]))


def test_nested_and_ragged_entries_are_refused_naming_the_field_and_row():
    """A nested entry in a certificate vector or in a question row is refused with the field's name (and the
    row's index for a matrix), not a message without a subject."""
    with pytest.raises(CertificateFormatError, match=r"^x is nested or ragged"):
        check_lp(Q, optimal(x=([1], 2)))
    with pytest.raises(CertificateFormatError, match=r"^A_ub row 1 is nested or ragged"):
        check_lp(dict(Q, A_ub=[[1], [1, [2]]], b_ub=[1, 1]), optimal(y_ub=(1, 0)))


def test_columns_are_read_as_vectors_and_matrices_are_not():
    """A column (every row of length 1) is read as the flat vector; rows of length 2 (a matrix given where a
    vector belongs) are refused as nested, whatever their count."""
    q = {"c": [1, 1], "A_ub": [[1, 0], [0, 1]], "b_ub": [1, 2]}
    assert check_lp(q, {"status": "optimal", "x": [[1], [2]], "y_ub": [[1], [1]]})
    assert not check_lp(q, {"status": "optimal", "x": [[1], [1]], "y_ub": [[1], [1]]})
    for bad in ([[1, 2], [3, 4]], [[1, 2]]):
        with pytest.raises(CertificateFormatError, match=r"^x is nested or ragged"):
            check_lp(q, {"status": "optimal", "x": bad, "y_ub": [1, 1]})


def test_a_non_integer_index_is_refused_naming_it():
    """``n`` of a systems question and the generator index of a dual 'out' certificate must be integers: the
    refusal names the field and shows the value, also when the conversion itself fails."""
    class Pint:  # its type name contains "int" but int() fails on it
        def __int__(self):
            raise TypeError("no")

    with pytest.raises(CertificateFormatError, match=r"^n must be an integer index, got 1\.5"):
        check_feasibility({"n": 1.5, "nonstrict": [[1]], "nonstrict_rhs": [1]}, {"status": "feasible",
                                                                               "witness": [0]})
    with pytest.raises(CertificateFormatError, match=r"^n must be an integer index, got <"):
        check_feasibility({"n": Pint(), "nonstrict": [[1]], "nonstrict_rhs": [1]}, {"status": "feasible",
                                                                                    "witness": [0]})


def test_an_unreadable_string_is_refused_naming_it():
    """A string that only looks like a hex float or an exponent is refused with a message quoting it."""
    for s in ("0xZZ", "1e5x", "1e"):
        with pytest.raises(CertificateFormatError, match=f"^string '{s}' is not a number"):
            check_lp(Q, optimal(x=(s,)))


# -- the size limits, decided exactly at the boundary ------------------------------------------------------------

def test_exponents_up_to_the_limit_are_read():
    """An exponent of exactly ``_MAX_CHARS`` is read (``0e<limit>`` is the optimum 0 of ``max 0x``; a Decimal
    at the limit is refused for its size, by the bit limit), one past it is refused for the exponent."""
    assert check_lp({"c": [0], "A_ub": [[1]], "b_ub": [1]}, optimal(x=(f"0e{_MAX_CHARS}",), y_ub=(0,)))
    with pytest.raises(CertificateFormatError, match="exponent too large"):
        check_lp(Q, optimal(x=(f"0e{_MAX_CHARS + 1}",)))
    with pytest.raises(CertificateFormatError, match="bits is refused unread"):
        check_lp(Q, optimal(x=(Decimal(f"1e{_MAX_CHARS}"),)))
    with pytest.raises(CertificateFormatError, match="exponent too large"):
        check_lp(Q, optimal(x=(Decimal(f"1e{_MAX_CHARS + 1}"),)))


def test_vectors_up_to_the_entry_limit_are_read(monkeypatch):
    """A vector of exactly ``MAX_ENTRIES`` entries is read, one of more (or a matrix of more rows) is refused
    unread naming the field (the limit lowered to 3 here: the comparison, not the memory of a 2^24-entry list, is
    under test)."""
    monkeypatch.setattr(certificates, "MAX_ENTRIES", 3)
    q = {"c": [1, 1, 1], "A_ub": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "b_ub": [1, 1, 1]}
    assert check_lp(q, {"status": "optimal", "x": [1, 1, 1], "y_ub": [1, 1, 1]})
    with pytest.raises(CertificateFormatError, match=r"^x has 4 entries \(refused unread\)"):
        check_lp(q, {"status": "optimal", "x": [1, 1, 1, 1], "y_ub": [1, 1, 1]})
    with pytest.raises(CertificateFormatError, match=r"^A_ub has 4 rows \(refused unread\)"):
        check_lp(dict(q, A_ub=q["A_ub"] + [[1, 1, 1]], b_ub=[1, 1, 1, 3]), {"status": "optimal", "x": [1, 1, 1]})


# -- what counts as a number and as a sequence -------------------------------------------------------------------

def test_objects_that_are_not_numbers_are_refused_cleanly():
    """Objects that merely resemble numbers -- one attribute ``p`` without ``q``, a ctypes integer or float, a
    numpy object that is not an array (no ``ndim``) -- are refused with a CertificateFormatError, never an
    AttributeError or TypeError from inside the reader."""
    for bad in (SimpleNamespace(p=1), SimpleNamespace(q=1), ctypes.c_int(1), ctypes.c_double(1.0),
                np.random.default_rng(0)):
        with pytest.raises(CertificateFormatError, match="is not a number"):
            check_lp(Q, optimal(x=(bad,)))


def test_any_sequence_is_read_even_with_a_field_named_p():
    """Only rationals (objects with both ``p`` and ``q``) are refused as scalars: a sequence with a field named
    ``p`` (a namedtuple) is read as the vector it is."""
    Pair = namedtuple("Pair", ["p", "r"])
    q = {"c": [1, 1], "A_ub": [[1, 0], [0, 1]], "b_ub": [1, 2]}
    assert check_lp(q, {"status": "optimal", "x": Pair(1, 2), "y_ub": Pair(1, 1)})
    assert not check_lp(q, {"status": "optimal", "x": Pair(1, 1), "y_ub": Pair(1, 1)})


def test_exactchiral_matrices_are_read_as_questions():
    """A question's matrix given as an :class:`exactchiral.numbers.Matrix` is read exactly (its fractions)."""
    q = {"c": [1, 1], "A_ub": Matrix([[1, 0], [0, 2]]), "b_ub": [1, 1]}
    assert check_lp(q, {"status": "optimal", "x": [1, "1/2"], "y_ub": [1, "1/2"]})
    assert not check_lp(q, {"status": "optimal", "x": [1, 1], "y_ub": [1, "1/2"]})
