"""Small exact helpers shared by the cone solvers (not by the certificate checker).

Inputs are parsed with :func:`exactchiral.parse.parse_matrix` / :func:`~exactchiral.parse.parse_vector` (exact
conversion, clear errors for ragged / NaN / wrong shapes; re-exported here for the solvers); inside the solvers
matrices are raw :class:`flint.fmpq_mat` and vectors are lists of :class:`flint.fmpq`.
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..numbers import Matrix, Vector
from ..parse import parse_matrix, parse_vector  # noqa: F401  (the solvers' input readers)

ZERO = fmpq(0)
ONE = fmpq(1)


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
