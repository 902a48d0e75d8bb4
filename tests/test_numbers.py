"""exactchiral.numbers: exact conversion of inputs, rejection of everything else, exact linear algebra over Q.

Exact results are compared with exact references (Fraction, sympy, hand computations); no tolerance appears
anywhere except in the float conversions, which are compared with Python's own correctly rounded float().
"""

import sys
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
import sympy
from flint import fmpq, fmpz
from hypothesis import assume, given, strategies as st

from exactchiral.errors import (ExactChiralError, InconsistentSystemError, InputError, NotANumberError, ShapeError,
                                SingularMatrixError)
from exactchiral.numbers import (Matrix, Vector, as_matrix, as_vector, hstack, identity, is_zero_vector,
                                 oriented_equal, projectively_equal, sign, to_fraction, to_rational, vstack, zeros)

F = Fraction


def fr(q) -> Fraction:
    """An fmpq as a Fraction (for comparisons with independent Fraction arithmetic)."""
    assert isinstance(q, fmpq), type(q)
    return F(int(q.p), int(q.q))


# ---------------------------------------------------------------------------------------------------------------
# conversion of accepted inputs
# ---------------------------------------------------------------------------------------------------------------

ACCEPTED = [
    (3, F(3)), (-7, F(-7)), (0, F(0)), (10 ** 40 + 1, F(10 ** 40 + 1)),
    (F(-2, 7), F(-2, 7)), (F(6, 4), F(3, 2)),
    (Decimal("0.125"), F(1, 8)), (Decimal("-1.5E3"), F(-1500)), (Decimal("0.1"), F(1, 10)), (Decimal("-0"), F(0)),
    ("3", F(3)), ("-2/7", F(-2, 7)), ("0.125", F(1, 8)), ("1e-3", F(1, 1000)), ("1E3", F(1000)),
    (" 5 ", F(5)), ("+3", F(3)), ("-.5", F(-1, 2)), ("5.", F(5)), ("2/-4", F(-1, 2)), ("1 / 2", F(1, 2)),
    ("0.1", F(1, 10)), ("-0", F(0)), ("007", F(7)),
    ("0x1.999999999999ap-4", F(0.1)), ("0x10", F(16)), ("-0x1p-3", F(-1, 8)), ("0x.8", F(1, 2)),
    ("0X1.P1", F(2)), ("+0xAp-2", F(5, 2)),
    (sympy.Integer(5), F(5)), (sympy.Rational(-3, 4), F(-3, 4)), (sympy.Integer(-10) ** 30, F((-10) ** 30)),
    (np.int64(7), F(7)), (np.int8(-128), F(-128)), (np.uint64(2 ** 64 - 1), F(2 ** 64 - 1)),
    (np.float64(0.1), F(0.1)), (np.float32(0.1), F(13421773, 134217728)), (np.float16(0.1), F(819, 8192)),
    (np.array(2.5), F(5, 2)), (np.array(3), F(3)),
    (0.1, F(3602879701896397, 36028797018963968)), (-0.0, F(0)), (5e-324, F(1, 2 ** 1074)),
    (1.7976931348623157e308, F(1.7976931348623157e308)), (0.5, F(1, 2)),
    (fmpz(12), F(12)), (fmpq(-5, 6), F(-5, 6)),
]


@pytest.mark.parametrize("x, expected", ACCEPTED, ids=[repr(x)[:40] for x, _ in ACCEPTED])
def test_accepted_inputs_convert_exactly(x, expected):
    q = to_rational(x)
    assert isinstance(q, fmpq)
    assert fr(q) == expected
    assert to_fraction(x) == expected and isinstance(to_fraction(x), Fraction)


def test_float_is_the_binary_value_not_the_decimal():
    assert to_rational(0.1) != fmpq(1, 10)
    assert fr(to_rational(0.1)) == F(0.1) == F(*(0.1).as_integer_ratio())
    assert to_rational(0.1, approximate=1000) == fmpq(1, 10)
    assert to_rational(np.float64(0.1), approximate=1000) == fmpq(1, 10)
    assert to_rational(np.float32(0.1), approximate=1000) == fmpq(1, 10)
    assert to_rational(1 / 3, approximate=10) == fmpq(1, 3)
    # approximate is the nearest rational with bounded denominator, not a rounding to a grid
    assert to_rational(0.3333, approximate=100) == fmpq(1, 3)
    assert to_rational(3.14159, approximate=1000) == fmpq(355, 113)
    # exact inputs are exact whatever approximate says
    assert to_rational("0.1", approximate=5) == fmpq(1, 10)
    assert to_rational(F(1, 3), approximate=2) == fmpq(1, 3)


@pytest.mark.parametrize("bad", [0, -1, 1.5, 2.0, True, "10"])
def test_approximate_must_be_a_positive_int(bad):
    with pytest.raises(NotANumberError, match="approximate"):
        to_rational(0.1, approximate=bad)


def test_hexadecimal_literals_are_exact_even_beyond_binary64():
    # more precision than a double holds: not rounded to 1
    assert fr(to_rational("0x1.0000000000000001p0")) == 1 + F(1, 16 ** 16)
    # below the smallest subnormal: not flushed to 0
    assert fr(to_rational("0x1p-1075")) == F(1, 2 ** 1075)
    # beyond the largest double: not an OverflowError
    assert fr(to_rational("0x1p2000")) == F(2 ** 2000)
    assert fr(to_rational("-0x1.8p1")) == F(-3)


def test_integer_strings_beyond_pythons_digit_limit():
    big = "7" * (sys.get_int_max_str_digits() + 100) if hasattr(sys, "get_int_max_str_digits") else "7" * 5000
    assert fr(to_rational(big)) == F(int(fmpz(big)))
    assert fr(to_rational("-" + big + "/3")) == F(-int(fmpz(big)), 3)


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_every_finite_float_converts_to_its_exact_value(x):
    q = to_rational(x)
    assert fr(q) == F(x)
    assert float(fr(q)) == x
    assert to_rational(x.hex()) == q
    assert to_rational(np.float64(x)) == q


@given(st.floats(allow_nan=False, allow_infinity=False, width=32))
def test_every_float32_converts_to_its_exact_value(x):
    assert fr(to_rational(np.float32(x))) == F(float(np.float32(x)))


@given(st.fractions(max_denominator=10 ** 30))
def test_fraction_strings_round_trip(f):
    assert fr(to_rational(str(f))) == f
    assert fr(to_rational(f)) == f
    assert fr(to_rational(sympy.Rational(f.numerator, f.denominator))) == f


@given(st.integers(-10 ** 30, 10 ** 30), st.integers(-300, 300))
def test_decimal_strings_are_exact(m, e):
    assert fr(to_rational(f"{m}e{e}")) == F(m) * F(10) ** e
    assert fr(to_rational(Decimal(f"{m}E{e}"))) == F(m) * F(10) ** e


# ---------------------------------------------------------------------------------------------------------------
# rejections
# ---------------------------------------------------------------------------------------------------------------

REJECTED = [
    (True, "boolean"), (False, "boolean"), (np.bool_(True), "boolean"),
    (float("nan"), "finite"), (float("inf"), "finite"), (-float("inf"), "finite"),
    (np.float64("nan"), "finite"), (np.float32("inf"), "finite"), (np.float16("-inf"), "finite"),
    (Decimal("NaN"), "finite"), (Decimal("Infinity"), "finite"), (Decimal("sNaN"), "finite"),
    (1j, "complex"), (complex(1, 0), "complex"), (np.complex128(1), "complex"),
    (None, "None"), (object(), "object"), ([1], "list"), ((1,), "tuple"), (b"3", "bytes"),
    ("abc", "not a number"), ("", "not a number"), ("nan", "not a number"), ("inf", "not a number"),
    ("Infinity", "not a number"), ("1/2/3", "not a number"), ("--1", "not a number"), ("1_000", "not a number"),
    ("\u0663", "not a number"),  # ARABIC-INDIC DIGIT THREE: int() accepts it, an instance file must not
    ("1/0", "denominator zero"), ("-3/0", "denominator zero"), ("0x", "no digits"), ("0x.", "no digits"),
    ("0x1.8p", "not a number"), ("1e99999", "exponent"), ("1e-99999", "exponent"), ("0x1p99999999", "exponent"),
    (Decimal("1e99999999"), "exponent"), ("1.5.2", "not a number"), ("3 4", "not a number"),
    (sympy.sqrt(2), "not a rational"), (sympy.pi, "not a rational"), (sympy.oo, "not a rational"),
    (sympy.nan, "not a rational"), (sympy.zoo, "not a rational"), (sympy.Float(0.5), "not a rational"),
    (sympy.Symbol("x"), "not a rational"),
]


@pytest.mark.parametrize("bad, words", REJECTED, ids=[repr(x)[:30] for x, _ in REJECTED])
def test_rejected_inputs_raise_a_clear_package_error(bad, words):
    with pytest.raises(NotANumberError) as info:
        to_rational(bad)
    err = info.value
    assert isinstance(err, ExactChiralError) and isinstance(err, InputError)
    assert isinstance(err, ValueError) and isinstance(err, TypeError)  # `except ValueError` keeps working
    assert words.lower() in str(err).lower()


def test_rejection_messages_name_the_value():
    for bad in ["abc", "1/0", float("nan"), None, 1j]:
        with pytest.raises(NotANumberError) as info:
            to_rational(bad)
        assert repr(bad) in str(info.value) or str(bad) in str(info.value)


SHAPE_ERRORS = [
    (lambda: Matrix([[1, 2], [3]]), "ragged"),
    (lambda: Matrix([[1, 2], [3, 4, 5]]), "ragged"),
    (lambda: Matrix([[1, 2], 3]), "not a sequence"),
    (lambda: Matrix([1, 2, 3]), "not a sequence"),
    (lambda: Matrix([[[1]]]), "itself a sequence"),
    (lambda: Matrix(np.zeros((2, 2, 2))), "2-dimensional"),
    (lambda: Matrix(np.zeros(3)), "2-dimensional"),
    (lambda: Matrix("ab"), "string"),
    (lambda: Matrix(5), "not a list of rows"),
    (lambda: Matrix(None), "not a list of rows"),
    (lambda: Matrix({(1, 2), (3, 4)}), "ordered"),
    (lambda: Matrix([{1, 2}]), "not a sequence"),
    (lambda: Matrix([{1: 2}]), "not a sequence"),
    (lambda: Matrix([[1, 2]], shape=(2, 1)), "2x1"),
    (lambda: as_matrix([[1, 2]], shape=(1, 3)), "1x3"),
    (lambda: as_matrix(Matrix([[1, 2]]), shape=(2, 2)), "2x2"),
    (lambda: Vector([1, [2]]), "itself a sequence"),
    (lambda: Vector([1, np.array([2, 3])]), "itself a sequence"),
    (lambda: Vector(5), "not a sequence"),
    (lambda: Vector("12"), "string"),
    (lambda: Vector({1, 2}), "ordered"),
    (lambda: Vector(np.array([[1, 2]])), "itself a sequence"),
    (lambda: as_vector(np.array([[1, 2]])), "1-dimensional"),
    (lambda: as_vector(Matrix([[1, 2], [3, 4]])), "not a vector"),
    (lambda: Vector([1, 2]) + [1, 2, 3], "lengths 2 and 3"),
    (lambda: Vector([1, 2]).dot([1]), "lengths 2 and 1"),
    (lambda: Vector([1, 2]).cross([1, 2]), "3-vectors"),
    (lambda: Matrix([[1, 2]]) + Matrix([[1]]), "shapes"),
    (lambda: Matrix([[1, 2]]) @ Matrix([[1, 2]]), "shapes"),
    (lambda: Matrix([[1, 2]]) @ Vector([1, 2, 3]), "length 3"),
    (lambda: Matrix([[1, 2, 3]]).det(), "square"),
    (lambda: Matrix([[1, 2, 3]]).inverse(), "square"),
    (lambda: Matrix([[1, 2], [3, 4]]).solve([1, 2, 3]), "3 rows"),
    (lambda: Matrix([[1, 2]])[True, 0], "not an int"),
    (lambda: hstack([Vector([1, 2]), Matrix([[1]])]), "rows"),
    (lambda: vstack([Vector([1, 2]), Vector([1, 2, 3])]), "columns"),
    (lambda: hstack([]), "at least one"),
    (lambda: vstack([]), "at least one"),
    (lambda: Matrix.from_columns([]), "at least one"),
    (lambda: Matrix.from_columns([[1, 2], [1]]), "length"),
    (lambda: Matrix.from_rows([[1, 2], [3]]), "ragged"),
    (lambda: projectively_equal([1, 2], [1, 2, 3]), "lengths"),
    (lambda: oriented_equal([1, 2], [1, 2, 3]), "lengths"),
]


@pytest.mark.parametrize("make, words", SHAPE_ERRORS, ids=[w for _, w in SHAPE_ERRORS])
def test_shape_errors(make, words):
    with pytest.raises(ShapeError, match=words):
        make()


def test_bad_entries_raise_not_a_number_with_the_package_type():
    with pytest.raises(NotANumberError):
        Matrix([[1, None]])
    with pytest.raises(NotANumberError):
        Vector([1, float("nan")])
    with pytest.raises(NotANumberError):
        Matrix(np.array([[1.0, np.inf]]))
    with pytest.raises(NotANumberError):
        Matrix(sympy.Matrix([[sympy.sqrt(2)]]))
    with pytest.raises(NotANumberError):
        Vector([True, 1])


def test_singular_and_inconsistent_are_package_errors():
    with pytest.raises(SingularMatrixError, match="singular"):
        Matrix([[1, 2], [2, 4]]).inverse()
    with pytest.raises(InconsistentSystemError, match="no solution"):
        Matrix([[1, 2], [2, 4]]).solve([1, 3])
    with pytest.raises(InconsistentSystemError):
        Matrix([[1], [2]]).solve([1, 3])
    for cls in (SingularMatrixError, InconsistentSystemError, ShapeError):
        assert issubclass(cls, ExactChiralError) and issubclass(cls, ValueError)


def test_index_errors_and_division_by_zero_are_the_builtin_ones():
    M = Matrix([[1, 2], [3, 4]])
    with pytest.raises(IndexError):
        M[2, 0]
    with pytest.raises(IndexError):
        M[0, -3]
    with pytest.raises(ZeroDivisionError):
        M / 0
    with pytest.raises(ZeroDivisionError):
        Vector([1]) / 0
    with pytest.raises(TypeError, match="@"):
        M * M


# ---------------------------------------------------------------------------------------------------------------
# vectors and matrices: construction, access, arithmetic, conversions
# ---------------------------------------------------------------------------------------------------------------

def test_matrix_access_and_shape():
    M = Matrix([[1, "2/3", 0.5], [Decimal("4"), np.int32(5), F(-6)]])
    assert M.shape == (2, 3) and M.nrows == 2 and M.ncols == 3
    assert M[0, 1] == fmpq(2, 3) and M[1, -1] == -6 and M[-1, 0] == 4
    assert M[0] == Vector([1, fmpq(2, 3), fmpq(1, 2)]) == M.row(0)
    assert M.col(2) == Vector([fmpq(1, 2), -6])
    assert M[:, 1:] == Matrix([["2/3", "1/2"], [5, -6]])
    assert M[1:, :] == Matrix([[4, 5, -6]])
    assert M[0:1] == Matrix([[1, "2/3", "1/2"]])
    assert M[:, 0] == Matrix([[1], [4]])
    assert M.T == Matrix([[1, 4], ["2/3", 5], ["1/2", -6]]) == M.transpose()
    assert M.rows() == [M.row(0), M.row(1)] and M.cols() == [M.col(j) for j in range(3)]
    assert M.entries() == [1, fmpq(2, 3), fmpq(1, 2), 4, 5, -6]
    assert Matrix(M) == M and hash(Matrix(M.to_fractions())) == hash(M)
    assert Matrix([[1, 2]]) != Matrix([[1], [2]])
    assert Matrix([]).shape == (0, 0) and Matrix([], shape=(0, 3)).shape == (0, 3)


def test_matrix_arithmetic_by_hand():
    A = Matrix([[1, 2], [3, 4]])
    B = Matrix([["1/2", 0], [0, -1]])
    assert A + B == Matrix([["3/2", 2], [3, 3]])
    assert A - B == Matrix([["1/2", 2], [3, 5]])
    assert -A == Matrix([[-1, -2], [-3, -4]])
    assert A * "1/2" == "1/2" * A == A / 2 == Matrix([["1/2", 1], ["3/2", 2]])
    assert A @ B == Matrix([["1/2", -2], ["3/2", -4]])
    assert A @ Vector([1, -1]) == Vector([-1, -1])
    assert Vector([1, -1]) @ A == Vector([-2, -2])  # row vector times matrix
    assert A @ [[1], [0]] == Matrix([[1], [3]])
    assert A + [[1, 1], [1, 1]] == Matrix([[2, 3], [4, 5]])
    assert A.is_square() and not Matrix([[1, 2]]).is_square()
    assert zeros(2, 3).is_zero() and not A.is_zero()
    assert identity(3) @ Matrix([[1], [2], [3]]) == Matrix([[1], [2], [3]]) and identity(0).shape == (0, 0)


def test_vector_arithmetic_by_hand():
    u, v = Vector([1, "1/2", -3]), Vector([2, 0, F(1, 3)])
    assert u + v == Vector([3, "1/2", "-8/3"]) and u - v == Vector([-1, "1/2", "-10/3"])
    assert [1, 1, 1] + u == Vector([2, "3/2", -2]) and [0, 0, 0] - u == -u
    assert 2 * u == u * 2 == Vector([2, 1, -6]) and u / 2 == Vector(["1/2", "1/4", "-3/2"])
    assert u.dot(v) == 1 and u.dot([0, 2, 0]) == 1
    assert Vector([1, 0, 0]).cross([0, 1, 0]) == Vector([0, 0, 1])
    assert Vector([1, 2, 3]).cross([4, 5, 6]) == Vector([-3, 6, -3])
    assert u.signs() == (1, 1, -1) and Vector([0, -2]).signs() == (0, -1)
    assert Vector([0, 0]).is_zero() and is_zero_vector([0, 0]) and not is_zero_vector([0, 1])
    assert Vector(["-2/3", "4/9"]).primitive() == Vector([-3, 2])
    assert Vector([0, 0]).primitive() == Vector([0, 0]) and Vector([-4, 6]).primitive() == Vector([-2, 3])
    assert u == [1, F(1, 2), -3] and u == (1, "1/2", -3) and u != [1, "x", 3] and u != [1, 2]
    assert len(u) == 3 and list(u) == [1, fmpq(1, 2), -3] and u[1:] == Vector(["1/2", -3])
    assert hash(u) == hash(Vector(u.to_fractions()))
    assert u.column().shape == (3, 1) and u.row().shape == (1, 3) and u.column().col(0) == u
    assert Vector([]).to_fractions() == [] and len(Vector([])) == 0


def test_vector_conversions_round_trip():
    u = Vector([1, "-1/3", "5/2"])
    assert u.to_fractions() == [F(1), F(-1, 3), F(5, 2)] and Vector(u.to_fractions()) == u
    assert u.to_strings() == [1, "-1/3", "5/2"] and Vector(u.to_strings()) == u
    assert Vector(list(u.to_sympy())) == u and u.to_sympy().shape == (3, 1)
    assert u.to_numpy().tolist() == [1.0, -1 / 3, 2.5] and u.to_numpy().dtype == np.float64
    assert as_vector(np.array([1, 2])) == Vector([1, 2]) and as_vector(Matrix([[1], [2]])) == Vector([1, 2])
    assert as_vector(Matrix([[1, 2]])) == Vector([1, 2])


small_q = st.builds(Fraction, st.integers(-6, 6), st.integers(1, 4))


@st.composite
def rational_matrices(draw, min_rows=1, max_rows=5, min_cols=1, max_cols=6, deficient=True):
    """Small rational matrices, about half of them with deliberately dependent or zero rows."""
    n = draw(st.integers(min_rows, max_rows))
    m = draw(st.integers(min_cols, max_cols))
    rows = [draw(st.lists(small_q, min_size=m, max_size=m)) for _ in range(n)]
    if deficient and n >= 2 and draw(st.booleans()):
        for i in range(draw(st.integers(1, n - 1))):
            a, b = draw(small_q), draw(small_q)
            k = draw(st.integers(1, n - 1))
            rows[k] = [a * x + b * y for x, y in zip(rows[0], rows[k - 1])] if draw(st.booleans()) else [F(0)] * m
    return rows


def wide_matrices():
    """3..5 rows and more than twice as many columns: the column-cleared rref path of numbers.Matrix."""
    return st.integers(3, 5).flatmap(lambda n: rational_matrices(n, n, 2 * n + 1, 3 * n + 2))


def square_matrices(n_max=5):
    return st.integers(1, n_max).flatmap(lambda n: rational_matrices(n, n, n, n))


def sym(rows):
    return sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in r] for r in rows])


def sym_to_fracs(S):
    return [[F(int(x.p), int(x.q)) for x in S.row(i)] for i in range(S.rows)]


def frac_matmul(A, B):
    return [[sum((A[i][k] * B[k][j] for k in range(len(B))), F(0)) for j in range(len(B[0]))] for i in range(len(A))]


@given(rational_matrices())
def test_conversions_round_trip(rows):
    M = Matrix(rows)
    assert M.to_fractions() == rows
    assert Matrix(M.to_fractions()) == M
    assert Matrix(M.to_strings()) == M
    S = M.to_sympy()
    assert S == sym(rows) and Matrix(S) == M
    a = M.to_numpy()
    assert a.shape == M.shape and a.dtype == np.float64
    assert a.tolist() == [[float(x) for x in r] for r in rows]  # correctly rounded, entry by entry
    Z, d = M.to_flint_integer()
    assert d > 0 and all(F(int(Z[i, j]), d) == rows[i][j] for i in range(M.nrows) for j in range(M.ncols))


@given(st.lists(st.lists(st.floats(-1e300, 1e300, allow_nan=False), min_size=3, max_size=3), min_size=1,
                max_size=3))
def test_float_arrays_convert_exactly(rows):
    M = Matrix(np.array(rows))
    assert M.to_fractions() == [[F(x) for x in r] for r in rows]
    assert M.to_numpy().tolist() == rows


@given(rational_matrices(), st.data())
def test_products_and_sums_match_fraction_arithmetic(a, data):
    A = Matrix(a)
    n, m = A.shape
    At = [list(c) for c in zip(*a)]
    assert (A @ A.T).to_fractions() == frac_matmul(a, At)
    assert (A.T @ A).to_fractions() == frac_matmul(At, a)
    b = data.draw(st.lists(st.lists(small_q, min_size=2, max_size=2), min_size=m, max_size=m))
    assert (A @ Matrix(b)).to_fractions() == frac_matmul(a, b)
    v = data.draw(st.lists(small_q, min_size=m, max_size=m))
    assert (A @ Vector(v)).to_fractions() == [sum((x * y for x, y in zip(r, v)), F(0)) for r in a]
    assert (A + A).to_fractions() == [[2 * x for x in r] for r in a]
    assert (A - A).is_zero() and (A * 0).is_zero()


@given(square_matrices())
def test_det_matches_sympy(rows):
    M = Matrix(rows)
    d = M.det()
    assert isinstance(d, fmpq)
    assert fr(d) == F(int(sympy.Rational(sym(rows).det()).p), int(sympy.Rational(sym(rows).det()).q))


@given(st.one_of(rational_matrices(), wide_matrices()))
def test_rank_rref_and_pivots_match_sympy(rows):
    M = Matrix(rows)
    S = sym(rows)
    R, pivots = M.rref()
    SR, spiv = S.rref()
    assert R.to_fractions() == sym_to_fracs(SR)
    assert pivots == tuple(spiv)
    assert M.rank() == S.rank() == len(pivots)
    assert M.T.rank() == M.rank()


@given(st.one_of(rational_matrices(), wide_matrices()))
def test_nullspace_spans_the_kernel(rows):
    M = Matrix(rows)
    n = M.ncols
    basis = M.nullspace()
    assert len(basis) == n - M.rank()                          # the right dimension
    for v in basis:
        assert len(v) == n and (M @ v).is_zero()                # in the kernel
    if basis:
        assert Matrix.from_rows(basis).rank() == len(basis)     # independent
        K = M.nullspace_matrix()
        assert K.shape == (n, len(basis)) and (M @ K).is_zero()
    else:
        assert M.nullspace_matrix().shape == (n, 0)
    # the documented basis: the rref one, exactly what sympy returns
    assert [v.to_fractions() for v in basis] == [[F(int(x.p), int(x.q)) for x in w] for w in sym(rows).nullspace()]
    for y in M.left_nullspace():
        assert (M.T @ y).is_zero()
    assert len(M.left_nullspace()) == M.nrows - M.rank()


@given(st.one_of(rational_matrices(), wide_matrices()), st.data())
def test_kernel_contains_every_random_kernel_vector(rows, data):
    """Spanning, checked from the other side: a random combination of the basis is in the kernel, and a random
    kernel vector built independently (from sympy's rref) is a combination of the basis."""
    M = Matrix(rows)
    basis = M.nullspace()
    assume(basis)
    coeffs = data.draw(st.lists(small_q, min_size=len(basis), max_size=len(basis)))
    x = sum((b * c for b, c in zip(basis, coeffs)), Vector([0] * M.ncols))
    assert (M @ x).is_zero()
    sympy_basis = [Vector([F(int(e.p), int(e.q)) for e in w]) for w in sym(rows).nullspace()]
    y = sum((b * c for b, c in zip(sympy_basis, reversed(coeffs))), Vector([0] * M.ncols))
    assert (M @ y).is_zero()
    assert Matrix.from_rows(basis + [y]).rank() == len(basis)  # y is in the span of our basis


@given(square_matrices(), st.data())
def test_solve_square(rows, data):
    M = Matrix(rows)
    n = M.nrows
    b = Vector(data.draw(st.lists(small_q, min_size=n, max_size=n)))
    if M.det() != 0:
        x = M.solve(b)
        assert isinstance(x, Vector) and M @ x == b
        assert x == M.inverse() @ b
        B = Matrix.from_columns([b, 2 * b])
        X = M.solve(B)
        assert isinstance(X, Matrix) and M @ X == B
        Minv = M.inverse()
        assert M @ Minv == identity(n) == Minv @ M and M.inv() == Minv
        # compare with sympy's solution
        sympy_x = sym(rows).LUsolve(sym([[q] for q in b.to_fractions()]))
        assert x.to_fractions() == [F(int(s.p), int(s.q)) for s in sympy_x]
    else:
        with pytest.raises(SingularMatrixError):
            M.inverse()
        x0 = Vector(data.draw(st.lists(small_q, min_size=n, max_size=n)))
        x = M.solve(M @ x0)  # consistent
        assert M @ x == M @ x0


@given(st.one_of(rational_matrices(), wide_matrices()), st.data())
def test_solve_general_consistent_and_inconsistent(rows, data):
    M = Matrix(rows)
    n, m = M.shape
    x0 = Vector(data.draw(st.lists(small_q, min_size=m, max_size=m)))
    b = M @ x0
    x = M.solve(b)
    assert M @ x == b
    # the documented solution: all free variables zero
    _, pivots = M.rref()
    assert all(x[j] == 0 for j in range(m) if j not in pivots)
    X = M.solve(Matrix.from_columns([b, -b, Vector([0] * n)]))
    assert M @ X == Matrix.from_columns([b, -b, Vector([0] * n)])
    if M.rank() < n:
        y = M.left_nullspace()[0]  # y^T M = 0, so y^T b' = y^T y != 0 means b' is not in the column space
        with pytest.raises(InconsistentSystemError):
            M.solve(b + y)
        with pytest.raises(InconsistentSystemError):
            M.solve(Matrix.from_columns([b, b + y]))


def test_solve_degenerate_shapes():
    assert Matrix([[1, 2, 3]]).solve([6]) == Vector([6, 0, 0])
    assert Matrix([[0, 0], [0, 0]]).solve([0, 0]) == Vector([0, 0])
    with pytest.raises(InconsistentSystemError):
        Matrix([[0, 0], [0, 0]]).solve([0, 1])
    assert Matrix([], shape=(0, 3)).solve(Vector([])) == Vector([0, 0, 0])
    assert Matrix([[2]]).solve(["1/3"]) == Vector(["1/6"])


def test_rref_and_nullspace_by_hand():
    M = Matrix([[0, 2, 4, 2], [0, 1, 2, 3], [0, 0, 0, 0]])
    R, pivots = M.rref()
    assert R == Matrix([[0, 1, 2, 0], [0, 0, 0, 1], [0, 0, 0, 0]]) and pivots == (1, 3)
    assert M.nullspace() == [Vector([1, 0, 0, 0]), Vector([0, -2, 1, 0])]
    assert Matrix([[1, 2], [3, 4]]).nullspace() == []
    assert Matrix([[0, 0]]).nullspace() == [Vector([1, 0]), Vector([0, 1])]
    assert Matrix([[0, 0], [0, 0]]).rref() == (Matrix([[0, 0], [0, 0]]), ())
    assert Matrix([], shape=(0, 3)).nullspace() == [Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([0, 0, 1])]
    assert Matrix([], shape=(0, 3)).rank() == 0 and Matrix([]).det() == 1


def test_wide_rref_with_large_rationals_matches_flint_and_sympy():
    """A 4 x 60 matrix of 10-digit p/q (the benchmark's kind of data), rank 3: the column-cleared path."""
    import random

    rng = random.Random(11)

    def q():
        return F(rng.randint(-10 ** 10, 10 ** 10), rng.randint(10 ** 9, 10 ** 10))
    rows = [[q() for _ in range(60)] for _ in range(3)]
    rows.insert(2, [a * F(3, 7) - b * F(11, 5) for a, b in zip(rows[0], rows[1])])
    M = Matrix(rows)
    R, pivots = M.rref()
    R0, r0 = M.flint.rref()
    assert R.flint == R0 and r0 == 3 == M.rank() and pivots == (0, 1, 2)
    S = sym(rows)
    assert [v.to_fractions() for v in M.nullspace()] == [[F(int(x.p), int(x.q)) for x in w] for w in S.nullspace()]


def test_stacking():
    A = Matrix([[1, 2], [3, 4]])
    assert hstack([A, Vector([5, 6])]) == Matrix([[1, 2, 5], [3, 4, 6]])
    assert hstack([Vector([1, 2]), [[3], [4]], A]) == Matrix([[1, 3, 1, 2], [2, 4, 3, 4]])
    assert vstack([A, Vector([5, 6])]) == Matrix([[1, 2], [3, 4], [5, 6]])
    assert vstack([Vector([1, 2]), [[3, 4]]]) == Matrix([[1, 2], [3, 4]])
    assert Matrix.from_columns([[1, 2], [3, 4]]) == Matrix([[1, 3], [2, 4]])
    assert Matrix.from_rows([Vector([1, 2]), [3, 4]]) == A


@given(rational_matrices(), rational_matrices())
def test_stacking_matches_sympy(a, b):
    A, B = Matrix(a), Matrix(b)
    if A.nrows == B.nrows:
        assert hstack([A, B]).to_sympy() == sym(a).row_join(sym(b))
    if A.ncols == B.ncols:
        assert vstack([A, B]).to_sympy() == sym(a).col_join(sym(b))
    assert vstack([A, A]).shape == (2 * A.nrows, A.ncols) and hstack([A, A]).shape == (A.nrows, 2 * A.ncols)


# ---------------------------------------------------------------------------------------------------------------
# sign, projective and oriented equality
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("x, s", [(3, 1), (-2, -1), (0, 0), ("-1/3", -1), (F(1, 10 ** 50), 1), (0.0, 0),
                                  (-0.0, 0), (-5e-324, -1), (Decimal("0.000"), 0), (np.int8(-1), -1),
                                  (sympy.Rational(2, 3), 1)])
def test_sign(x, s):
    assert sign(x) == s and type(sign(x)) is int


def test_sign_rejects_non_numbers():
    with pytest.raises(NotANumberError):
        sign(float("nan"))
    with pytest.raises(NotANumberError):
        sign(True)


nonzero_vec4 = st.lists(small_q, min_size=4, max_size=4).filter(lambda v: any(v))
nonzero_q = small_q.filter(lambda x: x != 0)


@given(nonzero_vec4, nonzero_q)
def test_projective_and_oriented_equality_under_scaling(v, lam):
    u = Vector(v) * lam
    assert projectively_equal(u, v) and projectively_equal(v, u)
    assert oriented_equal(u, v) == (lam > 0) == oriented_equal(v, u)
    assert oriented_equal(v, v) and projectively_equal(v, v)
    assert not oriented_equal(Vector(v), -Vector(v))


@given(nonzero_vec4, nonzero_vec4)
def test_projective_equality_is_rank_one(u, v):
    assert projectively_equal(u, v) == (Matrix([u, v]).rank() == 1)


def test_zero_vectors_are_not_points():
    assert not projectively_equal([0, 0], [0, 0]) and not projectively_equal([0, 0], [1, 0])
    assert not oriented_equal([0, 0, 0], [0, 0, 0]) and not oriented_equal([1, 0], [0, 0])
    assert not projectively_equal([1, 0], [1, 1]) and not projectively_equal([0, 1], [1, 0])
    assert projectively_equal([0, "1/2", 0], [0, -3, 0]) and not oriented_equal([0, "1/2", 0], [0, -3, 0])
    assert projectively_equal(np.array([1.5, 3.0]), ["1/2", 1])
