"""Small exact helpers shared by the cone solvers (not by the certificate checker).

Inputs are parsed with :mod:`exactchiral.numbers` (exact conversion, clear errors for ragged / NaN / wrong
shapes); inside the solvers matrices are raw :class:`flint.fmpq_mat` and vectors are lists of :class:`flint.fmpq`.
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..errors import ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector

ZERO = fmpq(0)
ONE = fmpq(1)


def parse_matrix(data, name: str, ncols: int | None = None) -> fmpq_mat:
    """``data`` (nested lists, numpy array, :class:`Matrix`, ``None``) as an ``fmpq_mat``.

    ``None`` and an empty list give a 0 x ``ncols`` matrix.  Raises :class:`ShapeError` naming ``name`` when the
    number of columns differs from ``ncols``.
    """
    if data is None:
        return fmpq_mat(0, ncols or 0)
    if isinstance(data, (list, tuple)) and len(data) == 0:
        return fmpq_mat(0, ncols or 0)
    if hasattr(data, "shape") and hasattr(data, "ndim") and not isinstance(data, Matrix) \
            and data.ndim == 2 and data.shape[0] == 0:
        if ncols is not None and data.shape[1] not in (0, ncols):
            raise ShapeError(f"{name} has {data.shape[1]} columns, expected {ncols}")
        return fmpq_mat(0, ncols or data.shape[1])
    fast = _fast_matrix(data)
    if fast is not None:
        if ncols is not None and fast.ncols() != ncols:
            raise ShapeError(f"{name} has {fast.ncols()} columns, expected {ncols} (one per variable)")
        return fast
    try:
        M = as_matrix(data)
    except ShapeError as e:
        raise ShapeError(f"{name}: {e}") from None
    if ncols is not None and M.ncols != ncols:
        raise ShapeError(f"{name} has {M.ncols} columns, expected {ncols} (one per variable)")
    return M.flint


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


def parse_vector(data, name: str, length: int | None = None, default_zero: bool = False) -> list:
    """``data`` as a list of ``fmpq`` of the given length (``None`` gives zeros when ``default_zero``)."""
    if data is None:
        if default_zero and length is not None:
            return [ZERO] * length
        raise ShapeError(f"{name} is missing")
    if hasattr(data, "dtype") and getattr(data, "ndim", 0) == 1 and data.dtype.kind in "iuf":
        data = data.tolist()
    fast = _fast_entry_list(data) if type(data) is list else None
    if fast is not None:
        v = [fmpq(x) if type(x) is int else x for x in fast]
    else:
        try:
            v = list(as_vector(data))
        except ShapeError as e:
            raise ShapeError(f"{name}: {e}") from None
    if length is not None and len(v) != length:
        raise ShapeError(f"{name} has length {len(v)}, expected {length}")
    return v


def rows(M: fmpq_mat) -> list:
    """The rows of ``M`` as lists of ``fmpq``."""
    n = M.ncols()
    e = M.entries()
    return [e[i * n:(i + 1) * n] for i in range(M.nrows())]


def from_rows(rs: list, ncols: int) -> fmpq_mat:
    return fmpq_mat(len(rs), ncols, [x for r in rs for x in r])


def matvec(M: fmpq_mat, v: list) -> list:
    """``M v`` as a list (one flint product: fast for many rows)."""
    if M.nrows() == 0:
        return []
    if M.ncols() == 0:
        return [ZERO] * M.nrows()
    return (M * fmpq_mat(len(v), 1, v)).entries()


def vecmat(y: list, M: fmpq_mat) -> list:
    """``y^T M`` as a list."""
    if M.ncols() == 0:
        return []
    if M.nrows() == 0:
        return [ZERO] * M.ncols()
    return (fmpq_mat(1, len(y), y) * M).entries()


def dot(u, v) -> fmpq:
    acc = fmpq(0)
    for a, b in zip(u, v):
        acc += a * b
    return acc


def pivots_of(M: fmpq_mat) -> list:
    """Pivot columns of the reduced row echelon form of ``M`` (a maximal independent set of columns)."""
    if M.nrows() == 0 or M.ncols() == 0:
        return []
    R, r = M.rref()
    piv, i = [], 0
    for j in range(M.ncols()):
        if i < r and R[i, j] != 0:
            piv.append(j)
            i += 1
    return piv


def nullspace(M: fmpq_mat) -> list:
    """A basis of {x : M x = 0} as lists of ``fmpq`` (from the rref: one vector per free column)."""
    n = M.ncols()
    if M.nrows() == 0:
        return [[ONE if i == j else ZERO for i in range(n)] for j in range(n)]
    return [list(v) for v in Matrix._wrap(M).nullspace()]


def solve_any(M: fmpq_mat, rhs: list):
    """A solution of ``M x = rhs`` (free variables zero) or ``None`` when inconsistent."""
    n = M.ncols()
    if M.nrows() == 0:
        return [ZERO] * n
    aug = fmpq_mat(M.nrows(), n + 1, [x for r, b in zip(rows(M), rhs) for x in (*r, b)])
    R, r = aug.rref()
    x = [ZERO] * n
    i = 0
    for j in range(n + 1):
        if i < r and R[i, j] != 0:
            if j == n:
                return None
            x[j] = R[i, n]
            i += 1
    return x


def vec(v) -> Vector:
    return Vector._raw(tuple(v))
