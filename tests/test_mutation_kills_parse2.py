"""The input readers of :mod:`exactchiral.parse`, second round (issue 14: the survivors of the 2026-12 mutation
run): which reader a plain numeric input takes, the shapes of empty inputs, entries that are themselves sequences,
duck-typed array-likes, and the words of the errors (they name the field and the value's type)."""

from __future__ import annotations

import numbers
import re
import types
from decimal import Decimal

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpq_mat, fmpz_mat

import exactchiral.parse as parse
from exactchiral.errors import CertificateFormatError, NotANumberError, ShapeError
from exactchiral.parse import (certificate_number, certificate_vector, parse_matrix, parse_vector, rows_of,
                               to_rational)


# --- plain numeric input is read without the per-entry reader ---------------------------------------------------

def _no_entry_reader(monkeypatch):
    def refuse(*a, **k):
        raise AssertionError("the per-entry reader was called on plain numeric input")
    monkeypatch.setattr(parse, "to_rational", refuse)
    monkeypatch.setattr(parse, "_slow_matrix", refuse)
    monkeypatch.setattr(parse, "_slow_vector", refuse)


@pytest.mark.parametrize("data", [
    [[1, 2], [3, -4]], [[0.5, 2], [3, -0.25]], [[0.5, 1.5], [-2.0, 0.125]],
    np.array([[1, 2], [3, -4]]), np.array([[1, 2], [3, 4]], dtype=np.uint8), np.array([[0.5, 2], [3, -0.25]]),
])
def test_plain_numeric_matrices_take_the_fast_reader(monkeypatch, data):
    """int / float nested lists (mixed too) and numeric 2-d arrays are converted in one pass, with no call of
    the per-entry reader (the cost guarantee of the one matrix reader), and to the exact values."""
    expected = [to_rational(x) for r in np.asarray(data).tolist() for x in r]
    _no_entry_reader(monkeypatch)
    M = parse_matrix(data)
    assert (M.nrows(), M.ncols()) == (2, 2) and M.entries() == expected


@pytest.mark.parametrize("data", [[1, -2, 3], [0.5, 2, -0.25], np.array([1, -2, 3]), np.array([0.5, 2.0, -0.25])])
def test_plain_numeric_vectors_take_the_fast_reader_and_give_fmpq(monkeypatch, data):
    """int / float lists and numeric 1-d arrays are read in one pass, and every entry is an ``fmpq`` (so that
    ``v[0] / 2`` is exact: a Python int left in the list would divide to a float)."""
    expected = [to_rational(x) for x in np.asarray(data).tolist()]
    _no_entry_reader(monkeypatch)
    v = parse_vector(data)
    assert v == expected and all(type(x) is fmpq for x in v)
    assert v[0] / 2 == expected[0] / 2 and type(v[0] / 2) is fmpq


def test_int_vectors_are_fmpq_entries():
    """An all-int list becomes fmpq entries (the exact arithmetic downstream relies on it)."""
    v = parse_vector([1, 3])
    assert [type(x) for x in v] == [fmpq, fmpq] and v[1] / 2 == fmpq(3, 2)


# --- empty inputs keep their shape --------------------------------------------------------------------------------

def test_empty_inputs_give_matrices_without_rows_of_the_right_width():
    """``None`` and ``[]`` give 0 x ncols (0 x 0 without ncols); an empty array keeps its width, or takes
    ``ncols`` when it has none; a width that contradicts ``ncols`` is refused; an empty sympy matrix keeps its
    width (it was read as 0 x 0 and then refused as 'has 0 columns, expected 3': fixed)."""
    for data, ncols, shape in [(None, None, (0, 0)), (None, 3, (0, 3)), ([], None, (0, 0)), ((), 2, (0, 2)),
                               (np.zeros((0, 3)), None, (0, 3)), (np.zeros((0, 3)), 3, (0, 3)),
                               (np.zeros((0, 0)), 3, (0, 3)), (sympy.zeros(0, 3), 3, (0, 3)),
                               (sympy.zeros(0, 3), None, (0, 3)), (sympy.Array([]), None, (0, 0)),
                               (iter(()), None, (0, 0))]:
        M = parse_matrix(data, ncols=ncols)
        assert (M.nrows(), M.ncols()) == shape, (data, ncols)
    with pytest.raises(ShapeError, match="^blk has 1 columns, expected 3$"):
        parse_matrix(np.zeros((0, 1)), "blk", ncols=3)


def test_a_sympy_object_that_is_not_a_matrix_is_refused_with_a_shape_error():
    """A sympy number (it was an AttributeError: fixed) or a 1-d sympy array where a matrix belongs is a
    ShapeError naming the field."""
    with pytest.raises(ShapeError, match="^F: 3 is not a list of rows$"):
        parse_matrix(sympy.Integer(3), "F")
    with pytest.raises(ShapeError, match=r"^F: matrix row 0 is not a sequence \(got 1\)$"):
        parse_matrix(sympy.Array([1, 2]), "F")


def test_exact_matrix_objects_are_taken_as_they_are():
    """fmpz_mat and fmpq_mat are read as the same exact matrix; an object that merely has a ``flint`` attribute
    that is not an fmpq_mat is not mistaken for a Matrix."""
    assert parse_matrix(fmpz_mat(2, 2, [1, 2, 3, 4])) == fmpq_mat(2, 2, [1, 2, 3, 4])
    with pytest.raises(ShapeError, match="is not a list of rows"):
        parse_matrix(types.SimpleNamespace(flint=[[1, 2]]))


def test_a_missing_vector_is_an_error_unless_zeros_are_asked_for():
    """``parse_vector(None)`` names the missing field; zeros only with ``default_zero=True``."""
    with pytest.raises(ShapeError, match="^rhs is missing$"):
        parse_vector(None, "rhs", 3)
    assert parse_vector(None, "rhs", 2, default_zero=True) == [0, 0]


# --- entries that are sequences, and duck-typed array-likes -------------------------------------------------------

@pytest.mark.parametrize("entry", [{0: 1}, b"12", range(2)])
def test_a_matrix_entry_that_is_a_sequence_is_named_as_one(entry):
    """A mapping, a bytes object or a range where a number belongs is a ShapeError naming the entry's position."""
    with pytest.raises(ShapeError, match=r"^M: matrix entry \(0, 1\) is itself a sequence$"):
        parse_matrix([[1, entry]], "M")


class _ArrayLike:
    """An array-like without len(): ``ndim`` and iteration only (plus what the test adds)."""

    def __init__(self, rows, **attrs):
        self._rows = rows
        self.__dict__.update(attrs)

    def __iter__(self):
        return iter(self._rows)


def test_an_entry_with_array_dimensions_is_a_nested_sequence_even_without_len():
    """An entry with ``ndim >= 1`` is refused as a nested sequence (not as 'not a number'), also when it has no
    ``len()``."""
    for ndim in (1, 2):
        with pytest.raises(ShapeError, match=r"matrix entry \(0, 0\) is itself a sequence"):
            parse_matrix([[_ArrayLike([1], ndim=ndim), 2]])


def test_duck_typed_inputs_with_a_dtype_but_no_ndim_are_read_by_iteration():
    """An iterable with a ``dtype`` (and ``tolist``) but no ``ndim`` is read as the sequence it iterates."""
    dt = types.SimpleNamespace(kind="i")
    M = parse_matrix(_ArrayLike([[1, 2], [3, 4]], dtype=dt, tolist=lambda: [[9, 9], [9, 9]]))
    assert M == fmpq_mat(2, 2, [1, 2, 3, 4])
    assert parse_vector(_ArrayLike([1, 2], dtype=dt)) == [1, 2]
    assert parse_matrix(_ArrayLike([[1, 2]], dtype=dt)) == fmpq_mat(1, 2, [1, 2])  # no tolist either


def test_an_iterable_with_two_dimensions_but_no_dtype_is_read_by_iteration():
    """An iterable of rows with ``ndim == 2`` but no ``dtype`` / ``tolist`` is read row by row."""
    assert parse_matrix(_ArrayLike([[1, 2], [3, 4]], ndim=2)) == fmpq_mat(2, 2, [1, 2, 3, 4])


def test_an_object_with_ndim_but_no_tolist_is_checked_row_by_row():
    """The 2-d-array shortcut of ``rows_of`` needs both ``ndim`` and ``tolist``; an iterable with only ``ndim``
    has its rows checked (ragged rows named)."""
    with pytest.raises(ShapeError, match="ragged matrix: row 0 has 2 entries but row 1 has 1"):
        rows_of(_ArrayLike([[1, 2], [3]], ndim=2))


def test_wrong_dimensions_without_a_shape_are_reported_with_a_question_mark():
    """An array-like of the wrong dimension that has no ``shape`` is still one clear line ('got shape ?')."""
    bad = _ArrayLike([[1], [2]], ndim=2, tolist=lambda: [[1], [2]])
    with pytest.raises(ShapeError, match=r"^w: expected a 1-dimensional array, got shape \?$"):
        parse_vector(bad, "w")
    with pytest.raises(CertificateFormatError, match=r"^y: expected a 1-dimensional array, got shape \?$"):
        certificate_vector(bad, "y")


# --- messages that name the field and the type ----------------------------------------------------------------------

def test_matrix_messages_carry_the_field_name_or_no_prefix():
    """With a name, messages start with it; with ``name=None`` they carry no prefix at all."""
    with pytest.raises(ShapeError, match="^A: ragged matrix"):
        parse_matrix([[1, 2], ["3"]], "A")
    with pytest.raises(ShapeError, match="^ragged matrix"):
        parse_matrix([[1, 2], ["3"]], None)
    with pytest.raises(ShapeError, match="^a matrix is built from an ordered list of rows, not a set$"):
        rows_of({1, 2})
    with pytest.raises(ShapeError, match="not a frozenset$"):
        rows_of(frozenset({(1,)}))


class _Integral:
    """A numbers.Integral that is not an int (as gmpy2's mpz is)."""

    def __init__(self, v):
        self.v = v

    def __int__(self):
        return self.v


numbers.Integral.register(_Integral)


def test_other_integral_types_are_read_by_their_int_value():
    """A registered :class:`numbers.Integral` converts to its exact integer value."""
    q = to_rational(_Integral(-7))
    assert q == -7 and type(q) is fmpq


@pytest.mark.parametrize("x, message", [
    (True, "booleans are not numbers here (got True); use 0 or 1"),
    (Decimal("NaN"), "Decimal('NaN') is not a finite number"),
    (Decimal("Infinity"), "Decimal('Infinity') is not a finite number"),
    (Decimal("1e10001"), "Decimal('1E+10001') has a decimal exponent beyond +-10000"),
    (object, "<class 'object'> of type type is not a number"),
    (types.SimpleNamespace(), "namespace() of type SimpleNamespace is not a number"),
])
def test_refused_numbers_say_what_and_why(x, message):
    """Each refusal of ``to_rational`` is one line with the value and the reason (the type's name where it is
    the reason)."""
    with pytest.raises(NotANumberError, match=f"^{re.escape(message)}$"):
        to_rational(x)


def test_certificate_strings_up_to_the_character_limit_are_read():
    """A string of exactly the character limit is read (it is refused above it, unread)."""
    limit = parse._MAX_CERTIFICATE_CHARS
    assert certificate_number("0" * (limit - 1) + "7") == 7
    with pytest.raises(CertificateFormatError, match=f"a string of {limit + 1} characters is too long"):
        certificate_number("0" * limit + "7")
