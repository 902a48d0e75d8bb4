"""The linear system A f = 0 of the 8-point algorithm (seed 002 (2.17)) solved exactly, with certificates, and its
degenerate configurations named.

:func:`solve_linear` returns the rank of A, a basis of its null space (as 3x3 matrices, Hartley-Mundy convention
``u'^T F u = 0``, row-major), and a certificate of the rank: the row and column indices of a nonzero r x r minor
(rank >= r) together with the null basis (9 - r independent vectors with A f = 0: rank <= r).  It works on
integer rows (each point scaled by the lcm of its denominators, which changes neither rank nor null space).  The
fast path (:func:`solve_linear_fast`: integer points of moderate size, the usual case) finds the null space from
the first 36 rows of A and certifies it on all N rows with exact ``int64`` limb arithmetic
(:mod:`~exactchiral.estimation.design_integers`), adding a row whenever one is not annihilated; the general path
(:func:`solve_linear_general`: any rationals) works on ``A^T A`` (9 x 9), whose rank and null space over Q are
those of A.  Both return the same solution (same rank, basis, minor rows and columns).

:func:`degeneracy` names why the null space is larger than the 8-point algorithm needs (§2:3.1: "except for
exceptional configurations the matrix A will have rank exactly 8"): too few or repeated correspondences,
collinear image points, all matches related by one homography (coplanar scene points, or coincident centres), or,
when none of these explains it, a critical configuration (e.g. scene points and both centres on a ruled quadric).
Each named configuration comes with its witness (the line, the homography).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import chain
from operator import attrgetter, mul

import numpy as np

from flint import fmpq, fmpq_mat, fmpz_mat

from ..errors import InputError
from ..geometry import as_point
from ..numbers import Matrix, Vector, as_vector, projectively_equal
from . import design_integers as di

__all__ = ["LinearSolution", "integer_rows", "solve_linear", "solve_linear_arrays", "solve_linear_fast",
           "solve_linear_general",
           "independent_rows", "Degeneracy", "degeneracy", "homography_relating", "normalised_first_nonzero"]


@dataclass(frozen=True)
class LinearSolution:
    """rank of A (N x 9), the null space basis as 3x3 matrices, and the rank certificate ``(rows, cols)`` of a
    nonzero rank x rank minor of A."""

    rank: int
    basis: tuple
    minor_rows: tuple
    minor_cols: tuple
    n: int


def _point(u, what: str) -> Vector:
    try:
        return as_point(u, 3, "image point")
    except InputError as e:
        raise InputError(f"{what}: {e}") from None


def _integer_point(u, what: str) -> list:
    """The point scaled by the lcm of its denominators: integers (Python ints), the same projective point."""
    e = u._e if isinstance(u, Vector) else tuple(_point(u, what))
    if len(e) != 3:
        _point(u, what)  # raises the shape error
    a, b, c = e
    if a.q == 1 and b.q == 1 and c.q == 1:
        out = [int(a.p), int(b.p), int(c.p)]
    else:
        m = math.lcm(int(a.q), int(b.q), int(c.q))
        out = [int(x.p) * (m // int(x.q)) for x in e]
    if not (out[0] or out[1] or out[2]):
        _point(u, what)  # raises: the zero vector
    return out


def integer_rows(pairs) -> fmpz_mat:
    """The design rows ``kron(u', u)`` of the points scaled to integer vectors (N x 9 ``fmpz_mat``; a row scaled
    by a nonzero factor changes neither the rank nor the null space)."""
    ents = []
    for k, (u, u2) in enumerate(pairs):
        a = _integer_point(u, f"correspondence {k}, image 1")
        b = _integer_point(u2, f"correspondence {k}, image 2")
        ents.extend(y * x for y in b for x in a)
    if not ents:
        raise InputError("no correspondences")
    return fmpz_mat(len(ents) // 9, 9, ents)


def independent_rows(Z: fmpz_mat, r: int) -> tuple:
    """Indices of r linearly independent rows of Z (rank r), trying the leading rows first."""
    n = Z.nrows()
    for size in (min(n, 4 * Z.ncols()), n):
        sub = Matrix._wrap(fmpq_mat(fmpz_mat([[Z[i, j] for j in range(Z.ncols())] for i in range(size)])))
        _, piv = sub.T.rref()
        if len(piv) == r:
            return tuple(piv)
    raise ArithmeticError("rank inconsistency")  # pragma: no cover - rank(Z) = r by construction


def solve_linear(pairs) -> LinearSolution:
    """Rank, null space and rank certificate of the 8-point equation matrix of ``pairs`` (module doc): the fast
    path when it applies (integer points of at most 62 bits, and ``max|u| max|u'| < 2^50`` beyond 36
    correspondences), else the general path;
    both give the same :class:`LinearSolution`."""
    pairs = pairs if isinstance(pairs, list) else list(pairs)
    sol = solve_linear_fast(pairs)
    return sol if sol is not None else solve_linear_general(pairs)


def solve_linear_general(pairs) -> LinearSolution:
    """:func:`solve_linear` on any exact input: each point scaled to integers, rank and null space from the 9 x 9
    ``A^T A``, the minor's rows the first independent rows of A."""
    pairs = list(pairs)
    Z = integer_rows(pairs)
    X = Z.transpose() * Z
    Xq = Matrix._wrap(fmpq_mat(X))
    basis = Xq.nullspace()
    r = 9 - len(basis)
    rows = independent_rows(Z, r) if r else ()
    sub = Matrix._wrap(fmpq_mat(fmpz_mat([[Z[i, j] for j in range(9)] for i in rows]))) if r else None
    cols = sub.rref()[1] if r else ()
    return _solution(r, [di.integer_vector(v) for v in basis], rows, cols, len(pairs))


def _solution(r: int, basis, rows, cols, n: int) -> LinearSolution:
    """The :class:`LinearSolution` of rank r with the null basis given as integer 9-lists, each scaled so that
    its first nonzero entry is 1 (:func:`normalised_first_nonzero`) and read as a 3x3 matrix."""
    mats = []
    for f in basis:
        k = 0
        while not f[k]:
            k += 1
        mats.append(Matrix._wrap(fmpq_mat(3, 3, f) * fmpq(1, f[k])))
    return LinearSolution(r, tuple(mats), tuple(rows), tuple(cols), n)


PREFIX = 8   # rows of A solved first
SMALL = 36   # up to this many correspondences the rows stay Python ints (numpy's per-call cost would dominate)
_E = attrgetter("_e")


def solve_linear_fast(pairs: list) -> LinearSolution | None:
    """:func:`solve_linear` for integer points (``Vector`` 3-vectors of integers below 2^63; beyond 36
    correspondences also ``max|u| max|u'| < 2^50``, for the ``int64`` rows), None for anything else (including
    zero points, which the general path names).

    The points leave their ``fmpq`` exactly as machine integers (:func:`design_integers.integer_words`) and the
    rows of A are built from them.  The null space comes from a few rows (:func:`_grow`): S = the first
    min(N, 8) rows; while some later row i has ``A_i . f != 0`` for a null vector f of A_S (exact: Python ints
    for N <= 36, ``int64`` limb arithmetic beyond, :func:`design_integers.nonzero_residual_rows`), the first such
    row joins S (it raises the rank of A_S).  At the end every row of A is annihilated by null(A_S) and null(A)
    is contained in null(A_S), so null(A) = null(A_S); the basis is read off the rref of A_S, whose row space is
    A's, hence it is the basis of the general path.  The minor's rows are the first independent rows of A (those
    of the first 8 rows, then the rows that joined S, each independent of all rows before it), as in
    :func:`independent_rows`; its columns are the pivots of that rref.
    """
    n = len(pairs)
    try:
        us, vs = zip(*pairs)
        e1, e2 = list(map(_E, us)), list(map(_E, vs))
    except (AttributeError, TypeError, ValueError):
        return None
    if len(e1) != n or set(map(len, e1)) != {3} or set(map(len, e2)) != {3}:
        return None
    flat = list(chain.from_iterable(e1))
    flat.extend(chain.from_iterable(e2))
    if n <= SMALL:
        return _solve_small(flat, n)
    X = di.integer_coordinates(flat)
    if X is None:
        return None
    U = X.reshape(2, n, 3)
    return _solve_points(U[0], U[1], n)


def solve_linear_arrays(u1, u2) -> LinearSolution:
    """:func:`solve_linear` for integer image points given as two integer numpy arrays, N x 3 (row i: u_i and
    u'_i, homogeneous) or N x 2 (integer pixel coordinates, w = 1 implied): the same :class:`LinearSolution` as
    ``solve_linear`` on the ``Vector`` pairs of the same rows, without turning N x 6 numbers into ``fmpq`` and
    back.  Beyond 36 points, points too large for the ``int64`` rows (``max|u| max|u'| >= 2^50``) and zero points
    go through the general path, which names the zero point; anything that is not two such integer arrays is an
    :class:`~exactchiral.errors.InputError`."""
    U1, U2 = _integer_array(u1, "u1"), _integer_array(u2, "u2")
    if U1.shape != U2.shape:
        raise InputError(f"solve_linear_arrays: u1 has {len(U1)} points and u2 has {len(U2)}")
    n = len(U1)
    if n <= SMALL:
        flat = U1.ravel().tolist() + U2.ravel().tolist()
        sol = _solve_small_ints(flat, n)
    else:
        sol = _solve_points(U1, U2, n)
    if sol is not None:
        return sol
    return solve_linear_general([(Vector(a), Vector(b)) for a, b in zip(U1.tolist(), U2.tolist())])


def _integer_array(u, what: str) -> np.ndarray:
    """u as an N x 3 ``int64`` array (N >= 1; an N x 2 array gets w = 1), exactly, or an InputError naming
    ``what``."""
    if type(u) is np.ndarray and u.dtype == np.int64 and u.ndim == 2 and u.shape[1] == 3 and len(u):
        return u
    if not isinstance(u, np.ndarray) or u.dtype.kind not in "iu":
        kind = u.dtype if isinstance(u, np.ndarray) else type(u).__name__
        raise InputError(f"solve_linear_arrays: {what} must be an integer numpy array (N x 3 or N x 2), not "
                         f"{kind}: rational points go through solve_linear")
    if u.ndim != 2 or u.shape[1] not in (2, 3) or not len(u):
        raise InputError(f"solve_linear_arrays: {what} must have shape (N, 3) or (N, 2) with N >= 1, not "
                         f"{u.shape}")
    if u.dtype.kind == "u" and u.itemsize == 8 and int(u.max()) >= 1 << 63:
        raise InputError(f"solve_linear_arrays: {what} has entries of 2^63 or more")
    u = u.astype(np.int64, copy=False)
    return np.hstack([u, np.ones((len(u), 1), dtype=np.int64)]) if u.shape[1] == 2 else u


def _solve_points(U1: np.ndarray, U2: np.ndarray, n: int) -> LinearSolution | None:
    """:func:`solve_linear_fast` on integer points (N x 3 ``int64`` each), or None when a point is zero or
    ``max|u| max|u'| >= 2^50``.  The usual case first: when the first 8 rows have rank 8 and their null vector f
    satisfies ``u'_i^T F u_i = 0`` at every i (:func:`design_integers.bilinear_residuals_vanish`, without forming
    A), that is the solution :func:`_grow` returns (rank 8, minor rows 0..7); otherwise the row-growing solve on
    the design matrix A."""
    m = di.point_bound(U1, U2)
    if m is None or m >= 1 << 50:
        return None
    head = (U2[:PREFIX, :, None] * U1[:PREFIX, None, :]).ravel().tolist()
    r, cols, basis = null_basis(fmpz_mat(PREFIX, 9, head))
    if r == PREFIX and di.bilinear_residuals_vanish(U1, U2, basis[0], m):
        return _solution(r, basis, tuple(range(PREFIX)), cols, n)
    return _solve_design(di.design_rows(U1, U2), m, n)


def _solve_design(A: np.ndarray, amax: int, n: int) -> LinearSolution:
    """The row-growing solve (:func:`_grow`) on the ``int64`` design matrix A (N x 9, ``max|A| <= amax <
    2^50``)."""

    def first_bad(start: int, vectors: list):
        bad = di.nonzero_residual_rows(A[start:], vectors, amax)
        if not bad.any():
            return None
        return start + int(np.argmax(bad))

    return _grow(n, A[:PREFIX].ravel().tolist(), lambda idx: A[list(idx)].ravel().tolist(), first_bad)


def _solve_small(flat: list, n: int) -> LinearSolution | None:
    """:func:`solve_linear_fast` for N <= 36, the rows of A in Python ints."""
    words = di.integer_words(flat)
    return None if words is None else _solve_small_ints(di.words_to_ints(words), n)


def _solve_small_ints(c: list, n: int) -> LinearSolution | None:
    """:func:`_solve_small` on the Python ints ``c`` (the 3N coordinates of the u_i, then those of the u'_i)."""
    ents = _rows(c, n)
    if ents is None:
        return None

    def first_bad(start: int, vectors: list):
        for i in range(start, n):
            row = ents[9 * i:9 * i + 9]
            for f in vectors:
                if sum(map(mul, row, f)):
                    return i
        return None

    return _grow(n, ents[:9 * PREFIX], lambda idx: [x for i in idx for x in ents[9 * i:9 * i + 9]], first_bad)


def _rows(c: list, n: int) -> list | None:
    """The rows ``kron(u'_i, u_i)`` of A, row-major Python ints, from the Python ints ``c`` (the 3N coordinates
    of the u_i, then those of the u'_i); None when a point is zero."""
    h = 3 * n
    ia, ib = iter(c[:h]), iter(c[h:])
    ents = []
    for (a0, a1, a2), (b0, b1, b2) in zip(zip(ia, ia, ia), zip(ib, ib, ib)):
        if not (a0 or a1 or a2) or not (b0 or b1 or b2):
            return None
        ents += (b0 * a0, b0 * a1, b0 * a2, b1 * a0, b1 * a1, b1 * a2, b2 * a0, b2 * a1, b2 * a2)
    return ents


def _grow(n: int, head: list, row_entries, first_bad) -> LinearSolution:
    """The row-growing solve of :func:`solve_linear_fast`: ``head`` the first min(N, 8) rows of A and
    ``row_entries(indices)`` those rows (row-major Python ints), ``first_bad(start, vectors)`` the first row
    index >= start with a nonzero ``A_i . f`` for an integer f in ``vectors``, or None."""
    m = min(n, PREFIX)
    extra = []
    r, cols, basis = null_basis(fmpz_mat(m, 9, head))
    while basis:
        start = (extra[-1] if extra else m - 1) + 1
        j = first_bad(start, basis) if start < n else None
        if j is None:
            break
        extra.append(j)
        r, cols, basis = null_basis(fmpz_mat(m + len(extra), 9, head + row_entries(extra)))
    rows = first_independent_rows(head, m, r - len(extra)) + tuple(extra)
    return _solution(r, basis, rows, cols, n)


def primitive(f: list) -> list:
    """A nonzero integer vector divided by the gcd of its entries (the same line, the smallest integers)."""
    g = math.gcd(*f)
    return f if g == 1 else [x // g for x in f]


def null_basis(Z: fmpz_mat) -> tuple:
    """``(rank, pivot columns, null basis)`` of an integer matrix from flint's fraction-free rref ``R / den``; the
    basis is the one :meth:`Matrix.nullspace` reads off the rref over Q (entry 1 at each free column), each vector
    as a primitive integer list (the same vector up to a nonzero factor)."""
    m = Z.ncols()
    if Z.nrows() >= m - 1:
        X, nullity = Z.nullspace()
        if nullity == 1:
            # rank m - 1: the rref's null vector has its 1 at the one free column k and zeros after it, so k is
            # the last nonzero entry of any null vector f, the basis is f / f_k and the pivots are the other
            # columns
            f = primitive([int(X[i, 0]) for i in range(m)])
            k = m - 1
            while not f[k]:
                k -= 1
            return m - 1, tuple(range(k)) + tuple(range(k + 1, m)), [f]
    R, den, r = Z.rref()
    pivots = []
    j = 0
    for i in range(r):
        while R[i, j] == 0:
            j += 1
        pivots.append(j)
        j += 1
    d = int(den)
    basis = []
    for f in range(m):
        if f in pivots:
            continue
        v = [0] * m
        v[f] = d
        for i, p in enumerate(pivots):
            v[p] = -int(R[i, f])
        basis.append(primitive(v))
    return r, tuple(pivots), basis


def first_independent_rows(ents: list, n: int, r: int) -> tuple:
    """Indices of the first r independent rows of the n x 9 integer matrix with entries ``ents`` (row-major; rank
    r): 0..r-1 when those are independent, else the pivot columns of the transpose's rref."""
    if r == 0:
        return ()
    if r == n or fmpz_mat(r, 9, ents[:9 * r]).rank() == r:
        return tuple(range(r))
    R, _, rank = fmpz_mat(n, 9, ents).transpose().rref()
    rows, j = [], 0
    for i in range(rank):
        while R[i, j] == 0:
            j += 1
        rows.append(j)
        j += 1
    return tuple(rows)


def normalised_first_nonzero(v) -> Vector:
    """v scaled so that its first nonzero entry is 1 (vectors, or matrices through their entries)."""
    if isinstance(v, Matrix):
        ent = v.flint.entries()
        s = next(x for x in ent if x != 0)
        return Matrix._wrap(fmpq_mat(v.nrows, v.ncols, [x / s for x in ent]))
    v = as_vector(v)
    s = next(x for x in v if x != 0)
    return v / s


@dataclass(frozen=True)
class Degeneracy:
    """Why A has rank below 8 (or below 7 for seven matches): a short ``kind``, a sentence ``reason`` and the
    ``witness`` (a line, a homography, indices) where there is one."""

    kind: str
    reason: str
    witness: object = None


def homography_relating(pairs):
    """A 3x3 H with ``u'_i x (H u_i) = 0`` for every match (u'_i ~ H u_i, or H u_i = 0), or None: the null space of
    the stacked ``[u'_i]_x (u_i^T kron I)`` rows."""
    rows = []
    for u, u2 in pairs:
        u, u2 = as_vector(u), as_vector(u2)
        # (H u)_j = sum_k H[j, k] u_k; row-major vec(H): the coefficient of H[j, k] in (u' x H u)_i
        for i in range(3):
            j1, j2 = (i + 1) % 3, (i + 2) % 3
            row = [fmpq(0)] * 9
            for k in range(3):
                row[3 * j2 + k] += u2[j1] * u[k]
                row[3 * j1 + k] -= u2[j2] * u[k]
            rows.append(row)
    basis = Matrix(rows).nullspace()
    return Matrix._wrap(fmpq_mat(3, 3, list(basis[0]))) if basis else None


def _line_through_all(points):
    """A line l with l . p = 0 for every point, or None."""
    basis = Matrix([list(p) for p in points]).nullspace()
    return basis[0] if basis else None


def degeneracy(pairs, rank: int) -> Degeneracy | None:
    """The configuration that makes ``rank`` < 8 (N >= 8), < 7 (N = 7) or that leaves fewer than 7 matches; None
    when the rank is the generic one (8 for N >= 8, 7 for N = 7)."""
    pairs = [(as_vector(u), as_vector(v)) for u, v in pairs]
    n = len(pairs)
    need = 8 if n >= 8 else 7
    if n >= 7 and rank >= need:
        return None
    if n < 7:
        return Degeneracy("too-few", f"only {n} correspondences: the 8-point algorithm needs 8 (7 with the "
                                     "singularity constraint)", n)
    distinct = []
    for p in pairs:
        if not any(projectively_equal(p[0], q[0]) and projectively_equal(p[1], q[1]) for q in distinct):
            distinct.append(p)
    if len(distinct) < need:
        return Degeneracy("repeated", f"only {len(distinct)} of the {n} correspondences are distinct",
                          len(distinct))
    for view in (0, 1):
        l = _line_through_all([p[view] for p in pairs])
        if l is not None:
            return Degeneracy("collinear", f"the points of image {view + 1} are collinear (on the line l): every "
                              "F = v l^T" + ("" if view == 0 else " transposed") + " satisfies them", l)
    H = homography_relating(pairs)
    if H is not None:
        return Degeneracy("homography", "all correspondences are related by one homography u' ~ H u (coplanar "
                          "scene points, or coinciding camera centres): F = [e']_x H fits for every e'", H)
    return Degeneracy("critical", f"A has rank {rank} although no homography or collinear image points explain it: a "
                      "critical configuration (e.g. the scene points and both camera centres on a ruled quadric, "
                      "seed 002 §2:3.1 ref. [45])")
