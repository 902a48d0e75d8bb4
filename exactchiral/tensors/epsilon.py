"""Epsilon tensors, skew matrices [u]_x, and signed minors of stacked camera rows.

* ``levi_civita(i_0, ..., i_{n-1})`` is +1 / -1 for an even / odd permutation of ``(0, ..., n-1)`` and 0 otherwise
  (0-based; seed 001 §2 / App. A.1 writes ``eps^{0 1 .. d} = +1``, seed 002 §5:3.1 ``eps_{123} = +1`` with 1-based
  indices: the same tensor).  Upper and lower epsilons have the same components.
* ``skew(u)`` is the standard ``[u]_x = [[0, -u3, u2], [u3, 0, -u1], [-u2, u1, 0]]`` with ``[u]_x v = u x v``.
  The extraction of seed 002 (2.11) prints a garbled version; this is the standard form.  In index notation
  ``[u]_x[w, p] = u^i eps_{ipw}`` (seed 002 §5:3.4, ``S_{wp}``) and ``([x]_x)_{BC} = eps_{BAC} x^A``.
* ``signed_minor(cameras, picks)`` is ``det`` of the 4x4 matrix whose rows are the picked camera rows, in the order
  given: the building block of every determinant recipe (seed 002 (5.19), (5.30), (5.40); seed 001 §5, ``I``).
"""

from __future__ import annotations

from itertools import combinations

from flint import fmpq, fmpq_mat

from ..errors import ShapeError
from ..geometry import as_camera
from ..numbers import Matrix, as_vector
from .tensor import Tensor

__all__ = ["levi_civita", "epsilon", "skew", "camera_rows", "stacked_rows", "signed_minor", "det_rows",
           "all_maximal_minors", "is_generic", "row_without", "permutation_parity_sort"]


def levi_civita(*indices) -> int:
    """The sign of the permutation ``indices`` of ``(0, .., n-1)`` (n = number of indices); 0 if it is not one."""
    n = len(indices)
    if sorted(indices) != list(range(n)):
        return 0
    seen = [False] * n
    sign = 1
    for start in range(n):
        if seen[start]:
            continue
        length, j = 0, start
        while not seen[j]:
            seen[j] = True
            j = indices[j]
            length += 1
        if length % 2 == 0:
            sign = -sign
    return sign


def epsilon(n: int) -> Tensor:
    """The order-n epsilon tensor, shape ``(n,) * n``, ``epsilon(n)[0, 1, .., n-1] = +1``."""
    if not isinstance(n, int) or n < 1:
        raise ShapeError(f"an epsilon tensor has a positive integer order, got {n!r}")
    return Tensor.from_function((n,) * n, levi_civita)


def skew(u) -> Matrix:
    """``[u]_x``, the 3x3 matrix with ``[u]_x v = u x v`` (standard form; seed 002 (2.11) is garbled)."""
    u = as_vector(u)
    if len(u) != 3:
        raise ShapeError(f"[u]_x needs a 3-vector, got length {len(u)}")
    z = fmpq(0)
    u1, u2, u3 = u
    return Matrix._wrap(fmpq_mat(3, 3, [z, -u3, u2, u3, z, -u1, -u2, u1, z]))


def camera_rows(P) -> tuple:
    """The three rows of a camera (``Camera`` or 3x4 array; rank 3 is checked) as tuples of ``fmpq``."""
    M = as_camera(P).matrix
    return tuple(tuple(M[i, j] for j in range(4)) for i in range(3))


def row_without(rows: tuple, i: int) -> list:
    """The rows with row ``i`` omitted, kept in their original order (seed 002's ``~a^i``)."""
    return [r for k, r in enumerate(rows) if k != i]


def det_rows(rows) -> fmpq:
    """The determinant of the square matrix with the given rows."""
    rows = list(rows)
    n = len(rows)
    if any(len(r) != n for r in rows):
        raise ShapeError(f"det_rows needs {n} rows of length {n}")
    return fmpq_mat(n, n, [x for r in rows for x in r]).det()


def stacked_rows(cameras) -> list:
    """The rows of the joint projection matrix ``[P_1; ..; P_m]`` (3m rows of length 4), seed 001 §3."""
    out = []
    for P in cameras:
        out.extend(camera_rows(P))
    return out


def signed_minor(cameras, picks) -> fmpq:
    """``det`` of the 4 rows ``picks = [(camera index, row index), ...]`` (0-based), stacked in the given order."""
    cams = [camera_rows(P) for P in cameras]
    picks = list(picks)
    if len(picks) != 4:
        raise ShapeError(f"a maximal minor of stacked 3x4 cameras takes 4 rows, got {len(picks)}")
    return det_rows([cams[c][r] for c, r in picks])


def all_maximal_minors(cameras) -> dict:
    """Every 4x4 minor of the stacked cameras: ``{(a, b, c, d): det}`` over joint row indices a < b < c < d
    (joint index ``3 * camera + row``, 0-based)."""
    rows = stacked_rows(cameras)
    return {ix: det_rows([rows[i] for i in ix]) for ix in combinations(range(len(rows)), 4)}


def is_generic(cameras) -> bool:
    """True iff every 4x4 minor of the stacked cameras is nonzero (the genericity test of issue 9)."""
    return all(v != 0 for v in all_maximal_minors(cameras).values())


def permutation_parity_sort(seq) -> tuple:
    """``(sign, sorted tuple)``: the sign of the permutation sorting ``seq`` (0 if it has repeats)."""
    s = tuple(sorted(seq))
    if len(set(s)) != len(s):
        return 0, s
    pos = {v: k for k, v in enumerate(s)}
    return levi_civita(*(pos[v] for v in seq)), s
