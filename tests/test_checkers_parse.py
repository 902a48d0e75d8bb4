"""The input parsers of exactchiral.parse (moved out of numbers.py, issue 14): exact conversion, shapes, and the
certificate readers' limits.  (tests/test_numbers.py covers to_rational through its numbers re-export.)"""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq, fmpq_mat, fmpz

from exactchiral import numbers, parse
from exactchiral.errors import CertificateFormatError, NotANumberError, ShapeError


def test_numbers_reexports_the_parsers():
    assert numbers.to_rational is parse.to_rational and numbers.to_fraction is parse.to_fraction
    assert numbers.as_matrix([[1, 2]]).flint == parse.parse_matrix([[1, 2]])


@pytest.mark.parametrize("data, expected", [
    ([[1, 2], [3, 4]], [1, 2, 3, 4]), ([[0.5, 1], [2, 0.25]], [fmpq(1, 2), 1, 2, fmpq(1, 4)]),
    (np.array([[1.5, 2]]), [fmpq(3, 2), 2]), ([["1/3", Fraction(2, 5)]], [fmpq(1, 3), fmpq(2, 5)]),
    (fmpq_mat(1, 2, [1, 2]), [1, 2]), (numbers.Matrix([[7, 8]]), [7, 8]), ([[Decimal("0.5"), fmpz(3)]], [fmpq(1, 2), 3]),
])
def test_parse_matrix(data, expected):
    assert parse.parse_matrix(data).entries() == [fmpq(x) for x in expected]


def test_parse_matrix_shapes_and_names():
    assert parse.parse_matrix(None, "A", 3).ncols() == 3 and parse.parse_matrix([], "A", 2).nrows() == 0
    assert parse.parse_matrix(np.zeros((0, 3)), "A", 3).ncols() == 3
    with pytest.raises(ShapeError, match="A has 2 columns, expected 3"):
        parse.parse_matrix([[1, 2]], "A", 3)
    with pytest.raises(ShapeError, match="A: ragged"):
        parse.parse_matrix([[1, 2], [3]], "A")
    with pytest.raises(ShapeError, match="itself a sequence"):
        parse.parse_matrix([[1, [2]]], "A")
    with pytest.raises(NotANumberError):
        parse.parse_matrix([[1, float("nan")]], "A")
    with pytest.raises(NotANumberError):
        parse.parse_matrix([[True, 1]], "A")
    with pytest.raises(ShapeError, match="B has 2 columns"):
        parse.parse_matrix(np.zeros((0, 2)), "B", 3)


def test_parse_vector():
    assert parse.parse_vector([1, 0.5], "v") == [fmpq(1), fmpq(1, 2)]
    assert parse.parse_vector(np.array([1, 2]), "v", 2) == [1, 2]
    assert parse.parse_vector(None, "v", 3, default_zero=True) == [0, 0, 0]
    assert parse.parse_vector(numbers.Vector([1, 2]), "v") == [1, 2]
    for bad, words in ((None, "missing"), ("12", "string"), ({1, 2}, "ordered"), ([1, [2]], "itself"),
                       (np.zeros((2, 2)), "1-dimensional"), (5, "not a sequence")):
        with pytest.raises(ShapeError, match=words):
            parse.parse_vector(bad, "v")
    with pytest.raises(ShapeError, match="length 2, expected 3"):
        parse.parse_vector([1, 2], "v", 3)


def test_certificate_limits():
    big = 2 ** parse.MAX_CERTIFICATE_BITS
    assert parse.certificate_number(big - 1) == big - 1
    for bad in (big, -big, Fraction(1, big), fmpq(1, big), fmpz(big), "9" * 200_000, Decimal("1e20000")):
        with pytest.raises(CertificateFormatError):
            parse.certificate_number(bad)
    assert parse.certificate_index(3) == 3 and parse.certificate_index(np.int64(2)) == 2
    for bad in (True, 1.0, "1", None, 2 ** 70, np.float64(1)):
        with pytest.raises(CertificateFormatError):
            parse.certificate_index(bad)
    assert parse.certificate_vector((1, "1/2", 0.25)) == [1, fmpq(1, 2), fmpq(1, 4)]
    assert parse.certificate_vector(np.array([1, 2])) == [1, 2]
    with pytest.raises(CertificateFormatError):
        parse.certificate_vector(np.zeros((2, 2)))
