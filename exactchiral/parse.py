"""Reading inputs exactly: numbers, vectors, matrices and certificates (layer ``parse``, below ``numbers``).

Every value entering the package goes through :func:`to_rational`, which converts exactly (a Python float becomes
the rational it denotes) and rejects everything that is not a finite real number; nested lists are checked for
shape (:func:`rows_of`, :func:`parse_matrix`, :func:`parse_vector`) and never evaluated.  The certificate readers
(:func:`certificate_number`, :func:`certificate_vector`, :func:`certificate_index`) are the front door of the
checkers: a certificate of the wrong type (a bool, NaN, a string where a number or a vector belongs, a ragged list,
a number with more than :data:`MAX_CERTIFICATE_BITS` bits) raises :class:`~exactchiral.errors.CertificateFormatError`
at once, before any arithmetic on it.

:mod:`exactchiral.numbers` re-exports the public names (``to_rational``, ``to_fraction``), so no caller changes.
No function in this module uses a tolerance.
"""

from __future__ import annotations

import math
import re
from decimal import Decimal
from fractions import Fraction
from numbers import Integral

from flint import fmpq, fmpq_mat, fmpz, fmpz_mat

from .errors import CertificateFormatError, NotANumberError, ShapeError

__all__ = ["to_rational", "to_fraction", "rows_of", "parse_matrix", "parse_vector", "MAX_DECIMAL_EXPONENT",
           "MAX_BINARY_EXPONENT", "MAX_CERTIFICATE_BITS", "certificate_number", "certificate_vector",
           "certificate_index"]

# re.ASCII: only the digits 0-9 are digits (\d would also match other scripts' digits, which int() accepts)
_INT_RE = re.compile(r"[+-]?\d+", re.ASCII)
_FRAC_RE = re.compile(r"([+-]?\d+)\s*/\s*([+-]?\d+)", re.ASCII)
_DEC_RE = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", re.ASCII)
_HEX_RE = re.compile(r"([+-]?)0[xX]([0-9a-fA-F]*)(?:\.([0-9a-fA-F]*))?(?:[pP]([+-]?\d+))?", re.ASCII)
#: exponents beyond this in decimal strings are refused (they would build astronomically large integers)
MAX_DECIMAL_EXPONENT = 10_000
#: binary exponents beyond this in hexadecimal strings are refused (2^40000 is about 10^12041)
MAX_BINARY_EXPONENT = 4 * MAX_DECIMAL_EXPONENT


def _from_fraction(f: Fraction) -> fmpq:
    return fmpq(f.numerator, f.denominator)


def _int(t: str) -> int:
    """int(t) for a string of ASCII digits with an optional sign, beyond Python's int-string digit limit too."""
    try:
        return int(t)
    except ValueError:  # more digits than sys.get_int_max_str_digits(): GMP parses them exactly
        return int(fmpz(t.lstrip("+")))


def _parse_hex(s: str, m: re.Match) -> fmpq:
    """The exact dyadic rational a hexadecimal literal denotes (never rounded to a double)."""
    sign, whole, frac, exp = m.group(1), m.group(2), m.group(3) or "", m.group(4)
    if not whole and not frac:
        raise NotANumberError(f"hexadecimal string {s!r} has no digits")
    e = int(exp) if exp is not None else 0
    if abs(e) > MAX_BINARY_EXPONENT:
        raise NotANumberError(f"hexadecimal string {s!r} has a binary exponent beyond +-{MAX_BINARY_EXPONENT}")
    mant = int(whole + frac, 16) * (-1 if sign == "-" else 1)
    e -= 4 * len(frac)
    return fmpq(mant * 2 ** e) if e >= 0 else fmpq(mant, 2 ** -e)


def _parse_string(s: str) -> fmpq:
    t = s.strip()
    if _INT_RE.fullmatch(t):
        return fmpq(_int(t))
    m = _FRAC_RE.fullmatch(t)
    if m:
        num, den = _int(m.group(1)), _int(m.group(2))
        if den == 0:
            raise NotANumberError(f"rational string {s!r} has denominator zero")
        return fmpq(num, den)
    if _DEC_RE.fullmatch(t):
        exp = re.search(r"[eE]([+-]?\d+)", t)
        if exp and abs(int(exp.group(1))) > MAX_DECIMAL_EXPONENT:
            raise NotANumberError(f"decimal string {s!r} has an exponent beyond +-{MAX_DECIMAL_EXPONENT}")
        return _from_fraction(Fraction(Decimal(t)))
    m = _HEX_RE.fullmatch(t)
    if m:
        return _parse_hex(s, m)
    raise NotANumberError(
        f"string {s!r} is not a number: expected an integer ('3'), a rational ('-2/7'), a decimal ('0.125', "
        "'1e-3') or a hexadecimal binary64 literal ('0x1.8p-1')")


def to_rational(x, approximate: int | None = None) -> fmpq:
    """Convert ``x`` to the exact rational it denotes.

    Accepted: ``int`` (not ``bool``), :class:`fractions.Fraction`, :class:`decimal.Decimal`, strings (``"3"``,
    ``"-2/7"``, ``"0.125"``, ``"1e-3"``, ``"0x1.999999999999ap-4"``), sympy ``Integer``/``Rational``, numpy integers
    and floats, Python floats, flint ``fmpz``/``fmpq``.  A float converts to the binary value it holds
    (``0.1`` becomes 3602879701896397/36028797018963968).  With ``approximate=D`` a float (or a numpy float) is
    instead replaced by the closest rational with denominator at most ``D`` (``Fraction.limit_denominator``);
    this never happens silently.

    Raises :class:`~exactchiral.errors.NotANumberError` for NaN, infinities, complex numbers, booleans, ``None``
    and every other object.
    """
    if isinstance(x, fmpq):
        return x
    if isinstance(x, bool):
        raise NotANumberError(f"booleans are not numbers here (got {x!r}); use 0 or 1")
    if isinstance(x, int):
        return fmpq(x)
    if isinstance(x, fmpz):
        return fmpq(x)
    if isinstance(x, Fraction):
        return _from_fraction(x)
    if isinstance(x, float):
        return _from_float(x, approximate)
    if isinstance(x, str):
        return _parse_string(x)
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise NotANumberError(f"{x!r} is not a finite number")
        if x and abs(x.adjusted()) > MAX_DECIMAL_EXPONENT:  # as for strings: no astronomically large integers
            raise NotANumberError(f"{x!r} has a decimal exponent beyond +-{MAX_DECIMAL_EXPONENT}")
        return _from_fraction(Fraction(x))
    mod = type(x).__module__ or ""
    if mod.startswith("numpy"):
        return _from_numpy_scalar(x, approximate)
    if mod.startswith("sympy"):
        return _from_sympy(x)
    if isinstance(x, complex):
        raise NotANumberError(f"complex number {x!r} is not a real rational")
    if isinstance(x, Integral):
        return fmpq(int(x))
    raise NotANumberError(f"{x!r} of type {type(x).__name__} is not a number")


def _from_float(x: float, approximate: int | None) -> fmpq:
    if math.isnan(x) or math.isinf(x):
        raise NotANumberError(f"{x!r} is not a finite number")
    return _from_fraction(_approx(Fraction(x), approximate))


def _approx(f: Fraction, approximate: int | None) -> Fraction:
    if approximate is None:
        return f
    if not isinstance(approximate, int) or isinstance(approximate, bool) or approximate < 1:
        raise NotANumberError(f"approximate must be a positive int (a maximal denominator), got {approximate!r}")
    return f.limit_denominator(approximate)


def _from_numpy_scalar(x, approximate: int | None) -> fmpq:
    import numpy as np

    if isinstance(x, np.bool_):
        raise NotANumberError(f"booleans are not numbers here (got {x!r})")
    if isinstance(x, np.integer):
        return fmpq(int(x))
    if isinstance(x, np.floating):
        if not np.isfinite(x):
            raise NotANumberError(f"{x!r} is not a finite number")
        num, den = x.as_integer_ratio()
        return _from_fraction(_approx(Fraction(int(num), int(den)), approximate))
    if isinstance(x, np.ndarray) and x.ndim == 0:
        return _from_numpy_scalar(x[()], approximate)
    raise NotANumberError(f"{x!r} of numpy type {type(x).__name__} is not a real number")


def _from_sympy(x) -> fmpq:
    import sympy

    if isinstance(x, sympy.Rational):  # includes Integer
        return fmpq(int(x.p), int(x.q))
    raise NotANumberError(f"sympy object {x!r} is not a rational number")


def to_fraction(x) -> Fraction:
    """The exact rational ``x`` as a :class:`fractions.Fraction`."""
    q = to_rational(x)
    return Fraction(int(q.p), int(q.q))



def rows_of(data) -> list:
    """A list of row lists from nested sequences or a 2-d array, with ragged and scalar inputs rejected."""
    if isinstance(data, (str, bytes)):
        raise ShapeError("a matrix is built from a list of rows, not a string")
    if isinstance(data, (set, frozenset, dict)):
        raise ShapeError(f"a matrix is built from an ordered list of rows, not a {type(data).__name__}")
    if hasattr(data, "ndim") and hasattr(data, "tolist") and not isinstance(data, (list, tuple)):
        if data.ndim != 2:
            raise ShapeError(f"expected a 2-dimensional array, got shape {data.shape}")
        return [list(r) for r in data]
    try:
        rows = list(data)
    except TypeError:
        raise ShapeError(f"{data!r} is not a list of rows") from None
    out = []
    for i, r in enumerate(rows):
        if isinstance(r, (str, bytes, set, frozenset, dict)) or not hasattr(r, "__iter__"):
            raise ShapeError(f"matrix row {i} is not a sequence (got {r!r})")
        out.append(list(r))
    if out:
        n = len(out[0])
        for i, r in enumerate(out):
            if len(r) != n:
                raise ShapeError(f"ragged matrix: row 0 has {n} entries but row {i} has {len(r)}")
    return out




def _is_matrix_object(data) -> bool:
    """A :class:`exactchiral.numbers.Matrix` (duck-typed: this layer does not import it)."""
    return hasattr(data, "flint") and isinstance(getattr(data, "flint", None), fmpq_mat)


def _flint_of(data):
    """``data`` as an ``fmpq_mat`` when it already is an exact matrix object (Matrix, fmpq_mat, fmpz_mat)."""
    if isinstance(data, fmpq_mat):
        return data
    if isinstance(data, fmpz_mat):
        return fmpq_mat(data)
    if _is_matrix_object(data):
        return data.flint
    return None


def parse_matrix(data, name: str | None = "matrix", ncols: int | None = None) -> fmpq_mat:
    """``data`` (nested lists, numpy array, Matrix, fmpq_mat, sympy Matrix, ``None``) as an ``fmpq_mat``.

    ``None`` and an empty list give a 0 x ``ncols`` matrix.  Raises :class:`ShapeError` naming ``name`` when the
    rows are ragged or the number of columns differs from ``ncols``, :class:`NotANumberError` for an entry that is
    not a finite real number.  (The one matrix reader: ``numbers.Matrix`` and the cone solvers use it; with
    ``name=None`` messages carry no prefix.)
    """
    if data is None:
        return fmpq_mat(0, ncols or 0)
    if isinstance(data, (list, tuple)) and len(data) == 0:
        return fmpq_mat(0, ncols or 0)
    M = _flint_of(data)
    if M is None and hasattr(data, "shape") and hasattr(data, "ndim") and data.ndim == 2 and data.shape[0] == 0:
        if ncols is not None and data.shape[1] not in (0, ncols):
            raise ShapeError(f"{name or 'matrix'} has {data.shape[1]} columns, expected {ncols}")
        return fmpq_mat(0, ncols or data.shape[1])
    if M is None:
        M = _fast_matrix(data)
    if M is None:
        M = _slow_matrix(data, name)
    if ncols is not None and M.ncols() != ncols:
        raise ShapeError(f"{name or 'matrix'} has {M.ncols()} columns, expected {ncols} (one per variable)")
    return M


def _slow_matrix(data, name: str) -> fmpq_mat:
    empty_ncols = 0  # the number of columns of a matrix without rows (a sympy matrix knows it; a row list does not)
    if type(data).__module__.startswith("sympy") and hasattr(data, "tolist"):
        shape = tuple(data.shape)  # every sympy class with tolist has a shape (matrices, NDimArray, ...)
        empty_ncols = shape[1] if len(shape) == 2 else 0
        data = data.tolist()
    prefix = f"{name}: " if name else ""
    try:
        r = rows_of(data)
    except ShapeError as e:
        raise ShapeError(f"{prefix}{e}") from None
    entries = []
    for i, row in enumerate(r):
        for j, x in enumerate(row):
            if _is_sequence(x):
                raise ShapeError(f"{prefix}matrix entry ({i}, {j}) is itself a sequence")
            entries.append(to_rational(x))
    return fmpq_mat(len(r), len(r[0]) if r else empty_ncols, entries)


def _is_sequence(x) -> bool:
    return isinstance(x, (list, tuple)) or (hasattr(x, "__len__") and hasattr(x, "__getitem__")
                                            and not isinstance(x, str) and not hasattr(x, "p")) \
        or (hasattr(x, "ndim") and getattr(x, "ndim", 0) > 0)


def _fast_entry_list(flat: list):
    """``flat`` as fmpq-convertible entries when every entry is a Python int or a finite float, else None."""
    types = set(map(type, flat))
    if types <= {int}:
        return flat
    if types <= {int, float}:
        out = []
        for x in flat:
            if type(x) is float:
                if x != x or x in (float("inf"), float("-inf")):
                    return None  # let the slow path raise its clear error
                out.append(fmpq(*x.as_integer_ratio()))
            else:
                out.append(x)
        return out
    return None


def _fast_matrix(data):
    """Fast exact conversion of int / float nested lists and numpy int / float arrays; None if not applicable."""
    if hasattr(data, "dtype") and hasattr(data, "tolist") and getattr(data, "ndim", 0) == 2:
        if data.dtype.kind not in "iuf":
            return None
        data = data.tolist()
    if not isinstance(data, list) or not data or not all(type(r) is list for r in data):
        return None
    n = len(data[0])
    if any(len(r) != n for r in data):
        return None
    flat = _fast_entry_list([x for r in data for x in r])
    if flat is None:
        return None
    return fmpq_mat(len(data), n, flat)


def parse_vector(data, name: str = "vector", length: int | None = None, default_zero: bool = False) -> list:
    """``data`` as a list of ``fmpq`` of the given length (``None`` gives zeros when ``default_zero``)."""
    if data is None:
        if default_zero and length is not None:
            return [fmpq(0)] * length
        raise ShapeError(f"{name} is missing")
    if hasattr(data, "dtype") and getattr(data, "ndim", 0) == 1 and data.dtype.kind in "iuf":
        data = data.tolist()
    fast = _fast_entry_list(data) if type(data) is list else None
    if fast is not None:
        v = [fmpq(x) if type(x) is int else x for x in fast]
    else:
        v = _slow_vector(data, name)
    if length is not None and len(v) != length:
        raise ShapeError(f"{name} has length {len(v)}, expected {length}")
    return v


def _slow_vector(data, name: str) -> list:
    if isinstance(data, (str, bytes)):
        raise ShapeError(f"{name}: a vector is built from a sequence of numbers, not a string")
    if isinstance(data, (set, frozenset, dict)):
        raise ShapeError(f"{name}: a vector is built from an ordered sequence of numbers, not a "
                         f"{type(data).__name__}")
    if isinstance(data, fmpq_mat) or _is_matrix_object(data):
        M = _flint_of(data)
        if M.ncols() == 1 or M.nrows() == 1:
            return list(M.entries())
        raise ShapeError(f"{name}: a {M.nrows()}x{M.ncols()} matrix is not a vector")
    if hasattr(data, "ndim") and hasattr(data, "tolist") and data.ndim != 1:
        raise ShapeError(f"{name}: expected a 1-dimensional array, got shape {getattr(data, 'shape', '?')}")
    try:
        items = list(data)
    except TypeError:
        raise ShapeError(f"{name}: {data!r} is not a sequence of numbers") from None
    out = []
    for i, x in enumerate(items):
        if isinstance(x, (list, tuple)) or (hasattr(x, "ndim") and getattr(x, "ndim", 0) > 0) \
                or (hasattr(x, "__iter__") and not isinstance(x, str) and not hasattr(x, "p")):
            raise ShapeError(f"{name}: vector entry {i} is itself a sequence: expected a flat list of numbers")
        out.append(to_rational(x))
    return out


# ---------------------------------------------------------------------------------------------------------------
# certificates: the checkers' front door
# ---------------------------------------------------------------------------------------------------------------

#: a certificate number with more bits than this (numerator or denominator; about 78,900 decimal digits) is
#: refused before any arithmetic on it: a checker must answer at once, and no certificate the solvers produce on
#: the instances of this package comes near it
MAX_CERTIFICATE_BITS = 1 << 18
_MAX_CERTIFICATE_CHARS = int(MAX_CERTIFICATE_BITS * math.log10(2)) * 2 + 16


def _too_big(n, what: str) -> None:
    if n.bit_length() > MAX_CERTIFICATE_BITS:
        raise CertificateFormatError(f"{what} has more than {MAX_CERTIFICATE_BITS} bits (refused unread)")


def certificate_number(x, what: str = "certificate entry") -> fmpq:
    """``x`` as an exact ``fmpq`` for a checker, or :class:`CertificateFormatError` naming ``what``: bools,
    non-finite or non-numeric values, sequences and numbers beyond :data:`MAX_CERTIFICATE_BITS` are refused
    (the size is read from the representation, before any arithmetic)."""
    if isinstance(x, bool) or type(x).__name__ in ("bool_", "bool"):
        raise CertificateFormatError(f"{what}: a boolean ({x!r}) is not a number")
    if isinstance(x, int):
        _too_big(x, what)
    elif isinstance(x, fmpz):
        _too_big(x, what)
    elif isinstance(x, (fmpq, Fraction)):
        _too_big(fmpz(x.numerator) if isinstance(x, Fraction) else x.p, what)
        _too_big(fmpz(x.denominator) if isinstance(x, Fraction) else x.q, what)
    elif isinstance(x, str):
        if len(x) > _MAX_CERTIFICATE_CHARS:
            raise CertificateFormatError(f"{what}: a string of {len(x)} characters is too long for a number "
                                         "(refused unread)")
    elif isinstance(x, Decimal):
        if x.is_finite() and x and abs(x.adjusted()) > MAX_DECIMAL_EXPONENT:
            raise CertificateFormatError(f"{what}: {x!r} has a decimal exponent beyond +-{MAX_DECIMAL_EXPONENT}")
    elif isinstance(x, (list, tuple, dict, set, frozenset)) or (hasattr(x, "ndim") and getattr(x, "ndim", 0) > 0):
        raise CertificateFormatError(f"{what}: expected a number, got a {type(x).__name__}")
    try:
        q = to_rational(x)
    except NotANumberError as e:
        raise CertificateFormatError(f"{what}: {e}") from None
    _too_big(q.p, what)
    _too_big(q.q, what)
    return q


def certificate_vector(v, what: str = "certificate vector", length: int | None = None) -> list:
    """``v`` (a flat sequence of numbers: list, tuple, Vector, 1-d array) as a list of ``fmpq``; a string, a
    mapping, a set, a scalar or a nested (ragged) list raises :class:`CertificateFormatError`.  A wrong
    ``length`` is *not* a format error (it is a certificate of another instance): callers compare lengths."""
    if v is None or isinstance(v, (str, bytes, dict, set, frozenset, bool, int, float, Fraction, Decimal, fmpq,
                                   fmpz)):
        raise CertificateFormatError(f"{what}: expected a sequence of numbers, got {type(v).__name__}")
    if hasattr(v, "ndim") and getattr(v, "ndim", 1) != 1:
        raise CertificateFormatError(f"{what}: expected a 1-dimensional array, got shape {getattr(v, 'shape', '?')}")
    try:
        items = list(v)
    except TypeError:
        raise CertificateFormatError(f"{what}: {type(v).__name__} is not a sequence of numbers") from None
    if len(items) > MAX_CERTIFICATE_BITS:
        raise CertificateFormatError(f"{what}: {len(items)} entries (refused unread)")
    return [certificate_number(x, f"{what}[{i}]") for i, x in enumerate(items)]


def certificate_index(i, what: str = "certificate index") -> int:
    """``i`` as a Python int (an index into the instance); bools, floats and strings are format errors.  Range
    is the caller's business (an index out of range names another instance)."""
    if isinstance(i, bool) or not isinstance(i, (int, fmpz)) and type(i).__module__ != "numpy":
        raise CertificateFormatError(f"{what}: expected an integer index, got {i!r}")
    if type(i).__module__ == "numpy" and "int" not in type(i).__name__:
        raise CertificateFormatError(f"{what}: expected an integer index, got {i!r}")
    i = int(i)
    if i.bit_length() > 64:
        raise CertificateFormatError(f"{what}: {i} is not an index")
    return i
