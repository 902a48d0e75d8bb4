"""The input parsers (:mod:`exactchiral.parse`) on the edges of what they accept (issue 14, the survivors of the
mutation run): hexadecimal literals up to the documented exponent limit, ``approximate=1`` (the smallest
maximal denominator), numpy scalars and 0-d arrays, and the error messages that say what was wrong."""

from __future__ import annotations

import re
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpz

from exactchiral.errors import CertificateFormatError, NotANumberError, ShapeError
from exactchiral.numbers import Matrix
from exactchiral.parse import (MAX_BINARY_EXPONENT, MAX_CERTIFICATE_BITS, MAX_DECIMAL_EXPONENT, certificate_index,
                               certificate_number, certificate_vector, parse_vector, to_rational)


def test_hexadecimal_exponents_up_to_the_limit_are_read_exactly():
    assert to_rational(f"0x1p{MAX_BINARY_EXPONENT}") == fmpq(2) ** MAX_BINARY_EXPONENT
    assert to_rational(f"0x1p-{MAX_BINARY_EXPONENT}") == fmpq(1, 2 ** MAX_BINARY_EXPONENT)
    with pytest.raises(NotANumberError, match="binary exponent beyond"):
        to_rational(f"0x1p{MAX_BINARY_EXPONENT + 1}")
    with pytest.raises(NotANumberError, match="has no digits"):
        to_rational("0x.p1")


@pytest.mark.parametrize("x", [0.6, np.float64(0.6), np.float32(0.6), np.array(0.6)],
                         ids=["float", "float64", "float32", "0-d array"])
def test_approximate_1_rounds_to_the_nearest_integer(x):
    assert to_rational(x, approximate=1) == 1
    assert to_rational(x, approximate=2) == fmpq(1, 2)


@pytest.mark.parametrize("bad", [0, -3, True, 1.5], ids=["0", "-3", "True", "1.5"])
def test_approximate_must_be_a_positive_int(bad):
    with pytest.raises(NotANumberError, match="approximate must be a positive int"):
        to_rational(0.6, approximate=bad)


@pytest.mark.parametrize("x, words", [
    (np.True_, "booleans are not numbers"),
    (np.float64("nan"), "is not a finite number"),
    (np.float32("-inf"), "is not a finite number"),
    (np.complex128(1), "of numpy type complex128 is not a real number"),
    (np.array(1 + 2j), "of numpy type complex128 is not a real number"),
    (np.datetime64("2020-01-01"), "of numpy type datetime64 is not a real number"),
], ids=["bool", "nan", "-inf", "complex", "0-d complex", "datetime"])
def test_numpy_values_that_are_not_real_numbers_are_refused_with_the_reason(x, words):
    with pytest.raises(NotANumberError, match=words):
        to_rational(x)


def test_numpy_0d_arrays_are_read_as_their_scalar():
    assert to_rational(np.array(7)) == 7
    assert to_rational(np.array(0.1)) == fmpq(3602879701896397, 2 ** 55)


@pytest.mark.parametrize("x", [sympy.sqrt(2), sympy.Float(0.5), sympy.Symbol("x")], ids=["sqrt2", "Float", "Symbol"])
def test_sympy_non_rationals_are_refused_with_the_value(x):
    with pytest.raises(NotANumberError, match=re.escape(f"sympy object {x!r} is not a rational number")):
        to_rational(x)


def test_integers_beyond_the_int_string_digit_limit_are_read_exactly_with_their_sign():
    digits = "7" * 6000                     # more than sys.get_int_max_str_digits() (4300)
    n = int(fmpz(digits))
    assert to_rational("+" + digits) == n and to_rational("-" + digits) == -n and to_rational(digits) == n
    assert to_rational(f"+{digits}/3") == fmpq(n, 3)


# --- the certificate readers every checker shares ----------------------------------------------------------------

BIG = 2 ** MAX_CERTIFICATE_BITS          # one bit too many


@pytest.mark.parametrize("x, words", [
    (np.True_, "gordan\\[n_1\\]: a boolean"),
    (True, "gordan\\[n_1\\]: a boolean"),
    (BIG, "^gordan\\[n_1\\]"), (fmpz(BIG), "^gordan\\[n_1\\]"),
    (Fraction(BIG, 3), "^gordan\\[n_1\\]"), (Fraction(1, BIG), "^gordan\\[n_1\\]"),
    (fmpq(BIG, 3), "^gordan\\[n_1\\]"), (fmpq(1, BIG), "^gordan\\[n_1\\]"),
    (sympy.Rational(1, BIG), "^gordan\\[n_1\\]"),
    ("7" * 200_000, "gordan\\[n_1\\]: a string of 200000 characters is too long for a number"),
    (Decimal(f"1e{MAX_DECIMAL_EXPONENT + 1}"), "gordan\\[n_1\\]: .* has a decimal exponent beyond"),
    (np.array([1, 2]), "gordan\\[n_1\\]: expected a number, got a ndarray"),
    ([1], "gordan\\[n_1\\]: expected a number, got a list"),
], ids=["np.bool", "bool", "int", "fmpz", "Fraction-num", "Fraction-den", "fmpq-num", "fmpq-den", "sympy-den",
        "long-string", "decimal-exponent", "array", "list"])
def test_a_refused_certificate_number_names_the_entry(x, words):
    with pytest.raises(CertificateFormatError, match=words):
        certificate_number(x, "gordan[n_1]")


def test_certificate_numbers_at_the_limits_are_read():
    assert certificate_number(Decimal(f"1e{MAX_DECIMAL_EXPONENT}")) == fmpq(10) ** MAX_DECIMAL_EXPONENT
    assert certificate_number(Decimal("0.5")) == fmpq(1, 2) and certificate_number(Decimal("0")) == 0
    assert certificate_number(np.array(3)) == 3                                  # a 0-d array is a number
    edge = 2 ** (MAX_CERTIFICATE_BITS - 1)
    assert certificate_number(fmpq(1, edge)) == fmpq(1, edge) and certificate_number(Fraction(edge, 3)) * 3 == edge


@pytest.mark.parametrize("v, words", [
    (5, "y: expected a sequence of numbers, got int"),
    (np.zeros((2, 2)), "y: expected a 1-dimensional array, got shape \\(2, 2\\)"),
    (object(), "y: object is not a sequence of numbers"),
    ([1, "x"], "y\\[1\\]: string 'x' is not a number"),
    ([0] * (MAX_CERTIFICATE_BITS + 1), f"y: {MAX_CERTIFICATE_BITS + 1} entries \\(refused unread\\)"),
], ids=["int", "2-d", "object", "entry", "too-many"])
def test_a_refused_certificate_vector_names_the_field(v, words):
    with pytest.raises(CertificateFormatError, match=words):
        certificate_vector(v, "y")


def test_certificate_vectors_at_the_limits_are_read():
    assert len(certificate_vector([0] * MAX_CERTIFICATE_BITS, "y")) == MAX_CERTIFICATE_BITS
    assert certificate_vector(np.array([1, 2]), "y") == [1, 2]


def test_certificate_indices_up_to_64_bits():
    assert certificate_index(2 ** 64 - 1) == 2 ** 64 - 1 and certificate_index(np.int64(3)) == 3
    with pytest.raises(CertificateFormatError, match=f"camera: {2 ** 64} is not an index"):
        certificate_index(2 ** 64, "camera")
    with pytest.raises(CertificateFormatError, match="camera: expected an integer index, got 1.0"):
        certificate_index(1.0, "camera")


# --- parse_vector on everything that is not a plain list of numbers ---------------------------------------------


def test_column_and_row_matrices_are_vectors():
    from flint import fmpq_mat

    col, row = fmpq_mat(3, 1, [1, 2, fmpq(1, 3)]), fmpq_mat(1, 3, [1, 2, fmpq(1, 3)])
    for M in (col, row, Matrix([[1], [2], [fmpq(1, 3)]]), Matrix([[1, 2, fmpq(1, 3)]])):
        assert parse_vector(M, "b") == [1, 2, fmpq(1, 3)]
    assert parse_vector(fmpq_mat(1, 1, [5]), "b") == [5]
    assert parse_vector((fmpq(1, 2), "3", 0.25), "b") == [fmpq(1, 2), 3, fmpq(1, 4)]           # a tuple
    assert parse_vector(np.array([fmpq(1, 3), 2], dtype=object), "b") == [fmpq(1, 3), 2]       # object array


@pytest.mark.parametrize("v, words", [
    (Matrix([[1, 2], [3, 4]]), "b: a 2x2 matrix is not a vector"),
    (np.zeros((2, 2), dtype=object), "b: expected a 1-dimensional array, got shape \\(2, 2\\)"),
    ({1: 2}, "b: a vector is built from an ordered sequence of numbers, not a dict"),
    ({1, 2}, "b: a vector is built from an ordered sequence of numbers, not a set"),
    ("12", "b: a vector is built from a sequence of numbers, not a string"),
    (5, "b: 5 is not a sequence of numbers"),
    ((1, (2, 3)), "b: vector entry 1 is itself a sequence"),
    ((1, np.array([2, 3])), "b: vector entry 1 is itself a sequence"),
    ((1, range(2)), "b: vector entry 1 is itself a sequence"),
], ids=["2x2", "2-d", "dict", "set", "str", "int", "nested", "nested-array", "nested-range"])
def test_a_vector_that_is_not_one_is_named(v, words):
    with pytest.raises(ShapeError, match=words):
        parse_vector(v, "b")
