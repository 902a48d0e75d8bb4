"""Exact integer arithmetic in bulk for the 8-point equation matrix (seed 002 (2.17)): the fast path of
:func:`exactchiral.estimation.linear_fundamental.solve_linear`.

Two exact tools, both free of floats:

* :func:`integer_coordinates` -- a list of rationals as an ``int64`` array when every one of them is an integer of
  moderate size (below 2^63, every chunk's sum of squares below 2^126), else None.  The values enter flint in
  chunks as one ``fmpq_mat`` each (one C loop), whose common denominator proves that they are integers and whose
  ``Z^T Z`` bounds them; they leave it 48 at a time as one bit-packed integer read as little-endian 64-bit words
  (:func:`integer_words`).  This costs a small constant
  per value where ``int()`` of each ``fmpq`` costs several times more.
* :func:`nonzero_residual_rows` -- which rows of an integer matrix A (N x 9, ``int64``) have ``A_i . f != 0`` for
  some integer vector f of any size: f is cut into signed b-bit limbs ``f = sum_t f_t 2^(b t)``, the products
  ``s_t = A f_t`` are exact in ``int64`` (b is chosen so that ``9 max|A| 2^b < 2^61``), and ``A f = sum_t s_t
  2^(b t)`` is zero exactly when the carries propagate to zero: ``v_t = s_t + c_t`` divisible by ``2^b`` at every
  t, ``c_(t+1) = v_t / 2^b``, and a final carry of 0.
"""

from __future__ import annotations

import math

import numpy as np
from flint import fmpq_mat, fmpz_mat

__all__ = ["integer_words", "integer_coordinates", "words_to_ints", "point_bound", "bilinear_residuals_vanish",
           "design_rows", "nonzero_residual_rows",
           "integer_vector", "CHUNK", "MAX_BITS"]

WIDTH = 48           # values per packed integer (one row of a chunk)
CHUNK = 64 * WIDTH   # values per fmpq_mat (64 rows): bounds the cost of a chunk of non-integers
MAX_BITS = 63        # |value| < 2^63: each value + 2^63 fits one unsigned 64-bit word
_POWERS = fmpz_mat(WIDTH, 1, [1 << (64 * j) for j in range(WIDTH)])
_OFFSET = int.from_bytes(b"\0\0\0\0\0\0\0\x80" * WIDTH, "little")  # sum_j 2^63 2^(64 j)
_BOUND = 1 << (2 * MAX_BITS)
_SIGN = np.uint64(1 << 63)


def integer_words(values: list) -> bytes | None:
    """The values (``fmpq``) as little-endian words ``c + 2^63`` (8 bytes each; the last chunk padded with zeros
    to a multiple of 48 values), or None when one of them is not an integer or the sum of the squares of a chunk
    reaches 2^126 (which every chunk of values below 2^56 passes; the fast path needs far smaller ones).

    Each chunk of values is an R x 48 ``fmpq_mat`` (entered in C); ``numer_denom()`` gives its integer matrix Z
    and the common denominator (1 iff every value is an integer); the trace of ``Z^T Z`` or ``Z Z^T`` (the sum of
    the squares, < 2^126) bounds every value by 2^63; ``Z (1, 2^64, ..., 2^(64*47))^T`` packs each row into one
    integer, and that integer plus ``sum_j 2^63 2^(64 j)`` has the base-2^64 digits ``c_j + 2^63`` (each in
    [0, 2^64): the digits of a base-2^64 expansion are unique)."""
    out = []
    for s in range(0, len(values), CHUNK):
        chunk = values[s:s + CHUNK]
        pad = -len(chunk) % WIDTH
        if pad:
            chunk = chunk + [0] * pad
        Z, den = fmpq_mat(len(chunk) // WIDTH, WIDTH, chunk).numer_denom()
        if den != 1:
            return None
        r = Z.nrows()
        G = Z * Z.transpose() if r < WIDTH else Z.transpose() * Z  # the smaller Gram matrix: same trace
        if sum(G[j, j] for j in range(min(r, WIDTH))) >= _BOUND:
            return None
        out += [(int(e) + _OFFSET).to_bytes(8 * WIDTH, "little") for e in (Z * _POWERS).entries()]
    return b"".join(out)


def integer_coordinates(values: list) -> np.ndarray | None:
    """The values (``fmpq``) as an exact ``int64`` array of the same length, or None (module doc)."""
    words = integer_words(values)
    if words is None:
        return None
    return (np.frombuffer(words, dtype=np.uint64, count=len(values)) ^ _SIGN).view(np.int64)


def words_to_ints(words: bytes) -> list:
    """The Python ints of :func:`integer_words` (for small inputs, where numpy's per-call cost dominates)."""
    n = len(words) // 8
    return [x - (1 << 63) for x in memoryview(words).cast("Q")[:n]]


_ONES = np.ones(3, dtype=np.uint64)
_ONES_INT = np.ones(3, dtype=np.int64)


def point_bound(U1: np.ndarray, U2: np.ndarray) -> int | None:
    """``max|u| max|u'|`` over integer points (N x 3 ``int64`` each), exactly, or None when a point is zero (or,
    harmlessly, when the moduli of a point's coordinates sum to a multiple of 2^64: such a point has a coordinate
    of modulus above 2^62, which the fast path refuses anyway).  ``np.abs`` is read as ``uint64``, where the most
    negative ``int64`` (whose ``np.abs`` wraps to itself) reads as 2^63, its true modulus."""
    a1, a2 = np.abs(U1).view(np.uint64), np.abs(U2).view(np.uint64)
    if not ((a1 @ _ONES).all() and (a2 @ _ONES).all()):
        return None
    return int(a1.max()) * int(a2.max())


def bilinear_residuals_vanish(U1: np.ndarray, U2: np.ndarray, f: list, m: int) -> bool | None:
    """Whether ``u'_i^T F u_i = 0`` for every i (F the 3x3 of the integer 9-list f, row-major; U1, U2 the points,
    N x 3 ``int64`` with ``max|u| max|u'| <= m``, no zero point), exactly, without forming A: ``G = U2 F``, then the
    row sums of ``G * U1`` (a product with (1, 1, 1)).  Every intermediate is below ``9 m max|f|`` in modulus
    (``|G| <= 3 max|u'| max|f|``, ``max|u'| <= m``), so when that is below 2^63 ``int64`` is exact; else None."""
    fmax = max(map(abs, f))
    if 9 * m * fmax >= 1 << 63:
        return None
    G = U2 @ np.array(f, dtype=np.int64).reshape(3, 3)
    return not ((G * U1) @ _ONES_INT).any()


def design_rows(U1: np.ndarray, U2: np.ndarray) -> np.ndarray:
    """The rows ``kron(u'_i, u_i)`` (N x 9 ``int64``, entry ``3 r + c = u'_r u_c``) of integer points (N x 3
    ``int64`` each, ``max|u| max|u'| < 2^63`` (:func:`point_bound`): the products must fit).

    The result is the transpose of a C-ordered 9 x N array (row ``3 r + c`` of it holds the N products
    ``u'_r * u_c``): the products run along N, where a broadcast over the length-3 axes runs numpy's inner loop
    three elements at a time (5x slower at N = 10^4)."""
    n = len(U1)
    At = np.empty((9, n), dtype=np.int64)
    np.multiply(U2.T[:, None, :], U1.T[None, :, :], out=At.reshape(3, 3, n))
    return At.T


def integer_vector(v) -> list:
    """A rational vector times the lcm of its denominators: Python ints, the same line."""
    d = math.lcm(*(int(x.q) for x in v))
    return [int(x.p) * (d // int(x.q)) for x in v]


def nonzero_residual_rows(A: np.ndarray, vectors: list, amax: int | None = None) -> np.ndarray:
    """Boolean mask of the rows i of A (N x 9, ``int64``, ``max|A| < 2^50``) with ``A_i . f != 0`` for some f in
    ``vectors`` (9-lists of Python ints, any size); exact (module doc).  ``amax``: a known bound on ``max|A|``
    (else it is computed).  When one limb holds every f (T = 1: every ``|f_j| < 2^(b-1)``), ``A f`` itself is exact
    in ``int64`` (``|A f| < 9 max|A| 2^b < 2^61``) and is tested directly."""
    n = len(A)
    bad = np.zeros(n, dtype=bool)
    if not n or not vectors:
        return bad
    if amax is None:
        amax = int(np.abs(A).max())
    b = 61 - (9 * amax).bit_length()
    if b < 1:
        raise ValueError("nonzero_residual_rows: entries of A too large for int64 limbs")
    T = max(abs(x).bit_length() for v in vectors for x in v) // b + 1
    if T == 1:
        return (A @ np.array(vectors, dtype=np.int64).T).any(axis=1)
    mask = (1 << b) - 1
    limbs = [[0] * (len(vectors) * T) for _ in range(9)]
    for k, v in enumerate(vectors):
        for j, x in enumerate(v):
            a = abs(x)
            sgn = -1 if x < 0 else 1
            for t in range(T):
                limbs[j][k * T + t] = sgn * ((a >> (b * t)) & mask)
    S = A @ np.array(limbs, dtype=np.int64)
    for k in range(len(vectors)):
        c = np.zeros(n, dtype=np.int64)
        for t in range(T):
            v = S[:, k * T + t] + c
            bad |= (v & mask) != 0
            c = v >> b
        bad |= c != 0
    return bad
