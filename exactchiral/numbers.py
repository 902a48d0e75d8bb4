"""Exact scalars, vectors and matrices over Q (python-flint ``fmpq`` / ``fmpq_mat``).

Nothing geometric lives here.  The scalar type is :class:`flint.fmpq`; :class:`Vector` is an immutable tuple of
``fmpq`` and :class:`Matrix` wraps an ``fmpq_mat``.  Every value entering the package goes through
:func:`~exactchiral.parse.to_rational` (the input parsers are in :mod:`exactchiral.parse`; ``to_rational`` and
``to_fraction`` are re-exported here), which converts exactly (a Python float becomes the rational it denotes) and
rejects everything that is not a finite real number.  No function in this module uses a tolerance.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Iterable, Sequence

from flint import fmpq, fmpq_mat, fmpz_mat

from .errors import InconsistentSystemError, ShapeError, SingularMatrixError
# the input parsers live in exactchiral.parse; re-exported here so that every caller keeps its import
from .parse import MAX_BINARY_EXPONENT, MAX_DECIMAL_EXPONENT, parse_matrix, rows_of, to_fraction, to_rational  # noqa: F401

__all__ = [
    "Q", "to_rational", "to_fraction", "sign", "Vector", "Matrix", "vector", "matrix", "identity", "zeros",
    "hstack", "vstack", "projectively_equal", "oriented_equal", "is_zero_vector",
]

Q = fmpq  #: the exact scalar type

def sign(x) -> int:
    """-1, 0 or +1: the sign of the exact rational ``x``."""
    q = to_rational(x)
    return (q > 0) - (q < 0)


# ---------------------------------------------------------------------------------------------------------------
# Vectors
# ---------------------------------------------------------------------------------------------------------------

class Vector(Sequence):
    """An immutable exact vector over Q.  ``v[i]`` is an ``fmpq``; arithmetic is entrywise and exact."""

    __slots__ = ("_e",)

    def __init__(self, entries: Iterable = ()):
        if isinstance(entries, Vector):
            self._e = entries._e
            return
        if isinstance(entries, (str, bytes)):
            raise ShapeError("a vector is built from a sequence of numbers, not a string")
        if isinstance(entries, (set, frozenset, dict)):
            raise ShapeError(f"a vector is built from an ordered sequence of numbers, not a {type(entries).__name__}")
        try:
            items = list(entries)
        except TypeError:
            raise ShapeError(f"{entries!r} is not a sequence of numbers") from None
        out = []
        for i, x in enumerate(items):
            if isinstance(x, (list, tuple, Vector)) or (hasattr(x, "ndim") and getattr(x, "ndim", 0) > 0):
                raise ShapeError(f"vector entry {i} is itself a sequence: expected a flat list of numbers")
            out.append(to_rational(x))
        self._e = tuple(out)

    @classmethod
    def _raw(cls, entries: tuple) -> "Vector":
        v = object.__new__(cls)
        v._e = entries
        return v

    # sequence protocol
    def __len__(self) -> int:
        return len(self._e)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return Vector._raw(self._e[i])
        return self._e[i]

    def __iter__(self):
        return iter(self._e)

    def __repr__(self) -> str:
        return "Vector([" + ", ".join(str(x) for x in self._e) + "])"

    def __eq__(self, other) -> bool:
        if isinstance(other, Vector):
            return self._e == other._e
        if isinstance(other, (list, tuple)):
            try:
                return self == Vector(other)
            except Exception:
                return False
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self._e)

    def _check_len(self, other: "Vector", op: str) -> None:
        if len(self) != len(other):
            raise ShapeError(f"cannot {op} vectors of lengths {len(self)} and {len(other)}")

    def __add__(self, other) -> "Vector":
        other = as_vector(other)
        self._check_len(other, "add")
        return Vector._raw(tuple(a + b for a, b in zip(self._e, other._e)))

    __radd__ = __add__

    def __sub__(self, other) -> "Vector":
        other = as_vector(other)
        self._check_len(other, "subtract")
        return Vector._raw(tuple(a - b for a, b in zip(self._e, other._e)))

    def __rsub__(self, other) -> "Vector":
        return as_vector(other) - self

    def __neg__(self) -> "Vector":
        return Vector._raw(tuple(-a for a in self._e))

    def __mul__(self, s) -> "Vector":
        if isinstance(s, (Vector, Matrix)):
            return NotImplemented
        s = to_rational(s)
        return Vector._raw(tuple(a * s for a in self._e))

    __rmul__ = __mul__

    def __truediv__(self, s) -> "Vector":
        s = to_rational(s)
        if s == 0:
            raise ZeroDivisionError("division of a vector by zero")
        return Vector._raw(tuple(a / s for a in self._e))

    def dot(self, other) -> fmpq:
        """The exact inner product."""
        other = as_vector(other)
        self._check_len(other, "take the inner product of")
        acc = fmpq(0)
        for a, b in zip(self._e, other._e):
            acc += a * b
        return acc

    def cross(self, other) -> "Vector":
        """The cross product of two 3-vectors."""
        other = as_vector(other)
        if len(self) != 3 or len(other) != 3:
            raise ShapeError(f"the cross product needs two 3-vectors, got lengths {len(self)} and {len(other)}")
        a1, a2, a3 = self._e
        b1, b2, b3 = other._e
        return Vector._raw((a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1))

    def is_zero(self) -> bool:
        return all(a == 0 for a in self._e)

    def signs(self) -> tuple:
        """The tuple of signs (-1, 0, +1) of the entries."""
        return tuple((a > 0) - (a < 0) for a in self._e)

    def column(self) -> "Matrix":
        """This vector as an n x 1 matrix."""
        return Matrix._wrap(fmpq_mat(len(self), 1, list(self._e)))

    def row(self) -> "Matrix":
        """This vector as a 1 x n matrix."""
        return Matrix._wrap(fmpq_mat(1, len(self), list(self._e)))

    def to_fractions(self) -> list:
        return [Fraction(int(a.p), int(a.q)) for a in self._e]

    def to_strings(self) -> list:
        """Entries as integers or ``"p/q"`` strings (the instance-file format)."""
        return [_q_to_json(a) for a in self._e]

    def to_sympy(self):
        import sympy

        return sympy.Matrix([sympy.Rational(int(a.p), int(a.q)) for a in self._e])

    def to_numpy(self):
        import numpy as np

        return np.array([_q_to_float(a) for a in self._e], dtype=float)

    def primitive(self) -> "Vector":
        """The positive multiple of this vector with coprime integer entries (the zero vector stays zero)."""
        if self.is_zero():
            return self
        from math import gcd, lcm

        den = 1
        for a in self._e:
            den = lcm(den, int(a.q))
        ints = [int(a.p) * (den // int(a.q)) for a in self._e]
        g = 0
        for n in ints:
            g = gcd(g, n)
        return Vector._raw(tuple(fmpq(n // g) for n in ints))


def _q_to_float(a: fmpq) -> float:
    # correctly rounded: Fraction.__float__ divides the integers exactly
    return float(Fraction(int(a.p), int(a.q)))


def _q_to_json(a: fmpq):
    return int(a.p) if a.q == 1 else f"{a.p}/{a.q}"


def as_vector(v) -> Vector:
    """``v`` as a :class:`Vector` (no copy if it already is one)."""
    if isinstance(v, Vector):
        return v
    if isinstance(v, Matrix):
        if v.ncols == 1:
            return v.col(0)
        if v.nrows == 1:
            return v.row(0)
        raise ShapeError(f"a {v.nrows}x{v.ncols} matrix is not a vector")
    if hasattr(v, "ndim") and hasattr(v, "tolist"):
        if v.ndim != 1:
            raise ShapeError(f"expected a 1-dimensional array, got shape {getattr(v, 'shape', '?')}")
        return Vector(list(v))
    return Vector(v)


vector = as_vector


def is_zero_vector(v) -> bool:
    return as_vector(v).is_zero()


def projectively_equal(u, v) -> bool:
    """True iff ``u`` and ``v`` are nonzero and ``u = lambda v`` for a nonzero scalar (equality in P^n)."""
    u, v = as_vector(u), as_vector(v)
    if len(u) != len(v):
        raise ShapeError(f"cannot compare points of lengths {len(u)} and {len(v)}")
    if u.is_zero() or v.is_zero():
        return False
    return _ratio(u, v) is not None


def oriented_equal(u, v) -> bool:
    """True iff ``u`` and ``v`` are nonzero and ``u = lambda v`` for a positive scalar (oriented equality)."""
    u, v = as_vector(u), as_vector(v)
    if len(u) != len(v):
        raise ShapeError(f"cannot compare points of lengths {len(u)} and {len(v)}")
    if u.is_zero() or v.is_zero():
        return False
    lam = _ratio(u, v)
    return lam is not None and lam > 0


def _ratio(u: Vector, v: Vector):
    """The scalar lambda with u = lambda v, or None (u, v nonzero, equal length)."""
    k = next(i for i, x in enumerate(v) if x != 0)
    lam = u[k] / v[k]
    if lam == 0:
        return None
    for a, b in zip(u, v):
        if a != lam * b:
            return None
    return lam


# ---------------------------------------------------------------------------------------------------------------
# Matrices
# ---------------------------------------------------------------------------------------------------------------

def _is_empty(rows) -> bool:
    return isinstance(rows, (list, tuple)) and len(rows) == 0


class Matrix:
    """An exact matrix over Q, wrapping :class:`flint.fmpq_mat`.

    ``M[i, j]`` is an ``fmpq``; ``M[i]`` is row ``i`` as a :class:`Vector`; ``M @ N`` and ``M @ v`` are exact
    products.  Matrices are treated as immutable values.
    """

    __slots__ = ("_m",)

    def __init__(self, rows, shape: tuple | None = None):
        if isinstance(rows, Matrix):
            self._m = rows._m
            return
        if isinstance(rows, fmpq_mat):
            self._m = rows
            return
        if isinstance(rows, fmpz_mat):
            self._m = fmpq_mat(rows)
            return
        if rows is None:
            rows_of(rows)  # raises: None is not a list of rows
        if isinstance(rows, (list, tuple)) and rows and all(isinstance(r, Vector) for r in rows):
            rows = [list(r._e) for r in rows]
        m = parse_matrix(rows, None, shape[1] if shape is not None and _is_empty(rows) else None)
        if shape is not None and (m.nrows(), m.ncols()) != tuple(shape):
            raise ShapeError(f"expected a {shape[0]}x{shape[1]} matrix, got {m.nrows()}x{m.ncols()}")
        self._m = m

    @classmethod
    def _wrap(cls, m: fmpq_mat) -> "Matrix":
        obj = object.__new__(cls)
        obj._m = m
        return obj

    @classmethod
    def from_columns(cls, cols) -> "Matrix":
        """The matrix whose columns are the given vectors."""
        cols = [as_vector(c) for c in cols]
        if not cols:
            raise ShapeError("from_columns needs at least one column")
        n = len(cols[0])
        for j, c in enumerate(cols):
            if len(c) != n:
                raise ShapeError(f"column 0 has length {n} but column {j} has length {len(c)}")
        return cls._wrap(fmpq_mat(n, len(cols), [cols[j][i] for i in range(n) for j in range(len(cols))]))

    @classmethod
    def from_rows(cls, rows) -> "Matrix":
        """The matrix whose rows are the given vectors."""
        return cls(list(as_vector(r) for r in rows))

    # shape and access
    @property
    def nrows(self) -> int:
        return self._m.nrows()

    @property
    def ncols(self) -> int:
        return self._m.ncols()

    @property
    def shape(self) -> tuple:
        return (self._m.nrows(), self._m.ncols())

    @property
    def flint(self) -> fmpq_mat:
        """The underlying ``fmpq_mat`` (do not mutate it)."""
        return self._m

    def __getitem__(self, key):
        if isinstance(key, tuple):
            i, j = key
            if isinstance(i, slice) or isinstance(j, slice):
                ri = range(*i.indices(self.nrows)) if isinstance(i, slice) else [self._index(i, self.nrows)]
                cj = range(*j.indices(self.ncols)) if isinstance(j, slice) else [self._index(j, self.ncols)]
                return Matrix._wrap(fmpq_mat(len(ri), len(cj), [self._m[a, b] for a in ri for b in cj]))
            return self._m[self._index(i, self.nrows), self._index(j, self.ncols)]
        if isinstance(key, slice):
            return self[key, :]
        return self.row(key)

    @staticmethod
    def _index(i: int, n: int) -> int:
        if not isinstance(i, int) or isinstance(i, bool):
            raise ShapeError(f"matrix index {i!r} is not an int")
        if i < -n or i >= n:
            raise IndexError(f"index {i} out of range for size {n}")
        return i % n

    def row(self, i: int) -> Vector:
        i = self._index(i, self.nrows)
        return Vector._raw(tuple(self._m[i, j] for j in range(self.ncols)))

    def col(self, j: int) -> Vector:
        j = self._index(j, self.ncols)
        return Vector._raw(tuple(self._m[i, j] for i in range(self.nrows)))

    def rows(self) -> list:
        return [self.row(i) for i in range(self.nrows)]

    def cols(self) -> list:
        return [self.col(j) for j in range(self.ncols)]

    def entries(self) -> list:
        """Entries in row-major order."""
        return self._m.entries()

    def __repr__(self) -> str:
        return "Matrix(" + repr([[str(x) for x in r] for r in self.rows()]) + ")"

    def __eq__(self, other) -> bool:
        if isinstance(other, Matrix):
            return self.shape == other.shape and self._m == other._m
        if isinstance(other, (list, tuple)):
            try:
                return self == Matrix(other)
            except Exception:
                return False
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self.shape, tuple(self.entries())))

    # arithmetic
    def _same_shape(self, other: "Matrix", op: str) -> None:
        if self.shape != other.shape:
            raise ShapeError(f"cannot {op} matrices of shapes {self.shape} and {other.shape}")

    def __add__(self, other) -> "Matrix":
        other = as_matrix(other)
        self._same_shape(other, "add")
        return Matrix._wrap(self._m + other._m)

    def __sub__(self, other) -> "Matrix":
        other = as_matrix(other)
        self._same_shape(other, "subtract")
        return Matrix._wrap(self._m - other._m)

    def __neg__(self) -> "Matrix":
        return Matrix._wrap(-self._m)

    def __mul__(self, s) -> "Matrix":
        if isinstance(s, (Matrix, Vector)):
            raise TypeError("use @ for matrix products; * is scalar multiplication")
        return Matrix._wrap(self._m * to_rational(s))

    __rmul__ = __mul__

    def __truediv__(self, s) -> "Matrix":
        s = to_rational(s)
        if s == 0:
            raise ZeroDivisionError("division of a matrix by zero")
        return Matrix._wrap(self._m * (1 / s))

    def __matmul__(self, other):
        if isinstance(other, Vector):
            if len(other) != self.ncols:
                raise ShapeError(f"cannot multiply a {self.nrows}x{self.ncols} matrix by a vector of length "
                                 f"{len(other)}")
            m = self._m * fmpq_mat(len(other), 1, list(other))
            return Vector._raw(tuple(m[i, 0] for i in range(self.nrows)))
        other = as_matrix(other)
        if self.ncols != other.nrows:
            raise ShapeError(f"cannot multiply matrices of shapes {self.shape} and {other.shape}")
        return Matrix._wrap(self._m * other._m)

    def __rmatmul__(self, other):
        if isinstance(other, Vector):  # row vector times matrix
            return (self.T @ other)
        return as_matrix(other) @ self

    @property
    def T(self) -> "Matrix":
        return Matrix._wrap(self._m.transpose())

    def transpose(self) -> "Matrix":
        return self.T

    # linear algebra
    def is_square(self) -> bool:
        return self.nrows == self.ncols

    def _require_square(self, what: str) -> None:
        if not self.is_square():
            raise ShapeError(f"{what} needs a square matrix, got {self.nrows}x{self.ncols}")

    def det(self) -> fmpq:
        """The exact determinant."""
        self._require_square("det")
        if self.nrows == 0:
            return fmpq(1)
        return self._m.det()

    def rank(self) -> int:
        if self.nrows == 0 or self.ncols == 0:
            return 0
        if self.ncols > self.nrows:
            # flint clears denominators row by row (each row times the lcm of its denominators): on a wide matrix
            # that lcm is huge (a 4 x 1000 matrix of 10-digit p/q: ~10^4 digits, seconds); the transpose has short
            # rows and the same rank.
            return self._m.transpose().rank()
        return self._m.rank()

    def rref(self) -> tuple:
        """``(R, pivots)``: the reduced row echelon form and the tuple of pivot columns."""
        if self.nrows == 0 or self.ncols == 0:
            return self, ()
        if self.ncols > 2 * self.nrows and self.nrows > 2:
            R, pivots = self._rref_wide()
            return Matrix._wrap(R), pivots
        R, r = self._m.rref()
        pivots = []
        i = 0
        for j in range(self.ncols):
            if i >= r:
                break
            if R[i, j] != 0:
                pivots.append(j)
                i += 1
        return Matrix._wrap(R), tuple(pivots)

    def _rref_wide(self) -> tuple:
        """rref of a wide matrix through the integer matrix Z = M C, C = diag(c_j), c_j the lcm of the
        denominators of column j (flint's own rref would clear each long row instead: see :meth:`rank`).

        Z = M C has the same pivot columns as M; if R_Z / den = rref(Z) = E M C then row i of rref(M) is
        c_{p_i} (row i of R_Z C^{-1} / den), p_i the pivot column of row i (it puts 1 at the pivot)."""
        n, m = self.shape
        ents = self._m.entries()
        dens = [int(e.q) for e in ents]
        c = [math.lcm(*dens[j::m]) for j in range(m)]
        Z = fmpz_mat(n, m, [e.p * (c[k % m] // dens[k]) for k, e in enumerate(ents)])
        RZ, den, r = Z.rref()
        RE = RZ.entries()
        dc = [den * ck for ck in c]
        zero = fmpq(0)
        out = [zero] * (n * m)
        pivots = []
        j = 0
        for i in range(r):
            row = i * m
            while RE[row + j] == 0:
                j += 1
            pivots.append(j)
            scale = c[j]
            for k in range(j, m):
                x = RE[row + k]
                if x != 0:
                    out[row + k] = fmpq(x * scale, dc[k])  # canonicalised here: the cost of the output
            j += 1
        return fmpq_mat(n, m, out), tuple(pivots)

    def nullspace(self) -> list:
        """An exact basis of {x : M x = 0} as a list of vectors (empty if the kernel is zero).

        The basis is the one read off the reduced row echelon form: one vector per free column, with entry 1 there.
        """
        n = self.ncols
        R, pivots = self.rref()
        piv_set = set(pivots)
        free = [j for j in range(n) if j not in piv_set]
        RE = R._m.entries()
        basis = []
        one, zero = fmpq(1), fmpq(0)
        zeros = [zero] * n
        for f in free:
            v = zeros.copy()
            v[f] = one
            for i, p in enumerate(pivots):
                x = RE[i * n + f]
                if x != 0:
                    v[p] = -x
            basis.append(Vector._raw(tuple(v)))
        return basis

    def nullspace_matrix(self) -> "Matrix":
        """The kernel basis of :meth:`nullspace` as the columns of an n x k matrix."""
        basis = self.nullspace()
        if not basis:
            return Matrix._wrap(fmpq_mat(self.ncols, 0))
        return Matrix.from_columns(basis)

    def left_nullspace(self) -> list:
        """An exact basis of {y : y^T M = 0}."""
        return self.T.nullspace()

    def inverse(self) -> "Matrix":
        self._require_square("inverse")
        if self.nrows == 0:
            return self
        try:
            return Matrix._wrap(self._m.inv())
        except ZeroDivisionError:
            raise SingularMatrixError(f"the {self.nrows}x{self.nrows} matrix is singular (det = 0)") from None

    inv = inverse

    def solve(self, b):
        """A solution x of ``M x = b`` (``b`` a vector or a matrix of right-hand sides).

        For square invertible ``M`` the unique solution; otherwise (any shape) the solution of the consistent
        system with all free variables zero.  Raises :class:`InconsistentSystemError` if there is none.
        """
        as_vec = not isinstance(b, Matrix)
        B = as_vector(b).column() if as_vec else b
        if B.nrows != self.nrows:
            raise ShapeError(f"right-hand side has {B.nrows} rows, the matrix has {self.nrows}")
        X = None
        if self.is_square() and self.nrows > 0:
            try:
                X = self._m.solve(B._m)
            except ZeroDivisionError:  # singular: fall through to the general (rref) solver
                pass
        X = self._solve_general(B) if X is None else Matrix._wrap(X)
        if as_vec:
            m = X._m
            return Vector._raw(tuple(m[i, 0] for i in range(m.nrows())))
        return X

    def _solve_general(self, B: "Matrix") -> "Matrix":
        n, k = self.ncols, B.ncols
        aug = hstack([self, B])
        R, pivots = aug.rref()
        if any(p >= n for p in pivots):
            raise InconsistentSystemError("the linear system M x = b has no solution (b is not in the column space)")
        X = [[fmpq(0)] * k for _ in range(n)]
        for i, p in enumerate(pivots):
            for c in range(k):
                X[p][c] = R[i, n + c]
        return Matrix._wrap(fmpq_mat(n, k, [x for row in X for x in row]))

    def is_zero(self) -> bool:
        return all(x == 0 for x in self._m.entries())

    # conversions
    def to_fractions(self) -> list:
        return [r.to_fractions() for r in self.rows()]

    def to_strings(self) -> list:
        return [r.to_strings() for r in self.rows()]

    def to_sympy(self):
        import sympy

        return sympy.Matrix(self.nrows, self.ncols,
                            [sympy.Rational(int(x.p), int(x.q)) for x in self._m.entries()])

    def to_numpy(self):
        import numpy as np

        return np.array([_q_to_float(x) for x in self._m.entries()], dtype=float).reshape(self.shape)

    def to_flint_integer(self) -> tuple:
        """``(Z, d)`` with ``Z`` an ``fmpz_mat`` and ``d`` a positive int such that ``M = Z / d``."""
        Z, d = self._m.numer_denom()
        return Z, int(d)


def as_matrix(m, shape: tuple | None = None) -> Matrix:
    """``m`` as a :class:`Matrix`, checking ``shape`` when given."""
    if isinstance(m, Matrix):
        if shape is not None and m.shape != tuple(shape):
            raise ShapeError(f"expected a {shape[0]}x{shape[1]} matrix, got {m.nrows}x{m.ncols}")
        return m
    return Matrix(m, shape=shape)


matrix = as_matrix


def identity(n: int) -> Matrix:
    return Matrix._wrap(fmpq_mat(n, n, [fmpq(int(i == j)) for i in range(n) for j in range(n)]))


def zeros(nrows: int, ncols: int) -> Matrix:
    return Matrix._wrap(fmpq_mat(nrows, ncols))


def hstack(blocks) -> Matrix:
    """Matrices (or vectors, as columns) side by side."""
    mats = [b.column() if isinstance(b, Vector) else as_matrix(b) for b in blocks]
    if not mats:
        raise ShapeError("hstack needs at least one block")
    nr = mats[0].nrows
    for k, M in enumerate(mats):
        if M.nrows != nr:
            raise ShapeError(f"hstack: block 0 has {nr} rows but block {k} has {M.nrows}")
    nc = sum(M.ncols for M in mats)
    entries = []
    for i in range(nr):
        for M in mats:
            m = M._m
            entries.extend(m[i, j] for j in range(M.ncols))
    return Matrix._wrap(fmpq_mat(nr, nc, entries))


def vstack(blocks) -> Matrix:
    """Matrices (or vectors, as rows) stacked vertically."""
    mats = [b.row() if isinstance(b, Vector) else as_matrix(b) for b in blocks]
    if not mats:
        raise ShapeError("vstack needs at least one block")
    nc = mats[0].ncols
    for k, M in enumerate(mats):
        if M.ncols != nc:
            raise ShapeError(f"vstack: block 0 has {nc} columns but block {k} has {M.ncols}")
    entries = []
    for M in mats:
        entries.extend(M._m.entries())
    return Matrix._wrap(fmpq_mat(sum(M.nrows for M in mats), nc, entries))
