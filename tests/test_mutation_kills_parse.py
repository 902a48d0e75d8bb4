"""The input parsers (:mod:`exactchiral.parse`) on the edges of what they accept (issue 14, the survivors of the
mutation run): hexadecimal literals up to the documented exponent limit, ``approximate=1`` (the smallest
maximal denominator), numpy scalars and 0-d arrays, and the error messages that say what was wrong."""

from __future__ import annotations

import re

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpz

from exactchiral.errors import NotANumberError
from exactchiral.parse import MAX_BINARY_EXPONENT, to_rational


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
