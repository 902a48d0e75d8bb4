"""A small exact multi-index array over Q: the representation of every matching tensor.

:class:`Tensor` holds a shape (a tuple of ints) and its entries as a flat tuple of ``flint.fmpq`` in C order
(the last index varies fastest), so ``T.flat()`` is the vector the papers' combined indices use: ``(i q r)`` for a
trifocal tensor (seed 002 (5.48)), ``(p q r s)`` for a quadrifocal one ((5.41)).  Indices are **0-based** in code;
docstrings say which paper index each axis is (Hartley & Mundy count from 1, Triggs from 0).

``T[i, j, k]`` is an entry; ``T.matrix(i)`` is the slice ``T[i, :, :]`` of a 3-index tensor as a
:class:`~exactchiral.numbers.Matrix`; ``T.to_numpy()`` converts to floats; ``T.apply(M0, M1, ...)`` applies a matrix
to each axis (the multilinear change of coordinates behind every covariance statement); ``T.contract(v0, v1, ...)``
contracts axes with vectors.  Tensors are immutable values; arithmetic is exact.
"""

from __future__ import annotations

from itertools import product
from math import prod

from flint import fmpq, fmpq_mat

from ..errors import ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector, to_rational

__all__ = ["Tensor", "as_tensor"]


def _nested_shape(data) -> tuple:
    if hasattr(data, "shape") and hasattr(data, "tolist") and not isinstance(data, (list, tuple)):
        return tuple(int(s) for s in data.shape)
    shape = []
    x = data
    while isinstance(x, (list, tuple)):
        shape.append(len(x))
        if not x:
            break
        x = x[0]
    return tuple(shape)


def _flatten(data, shape: tuple, where: tuple = ()) -> list:
    if len(where) == len(shape):
        if isinstance(data, (list, tuple)):
            raise ShapeError(f"ragged tensor: entry at {where} is a sequence")
        return [to_rational(data)]
    if not isinstance(data, (list, tuple)) or len(data) != shape[len(where)]:
        raise ShapeError(f"ragged tensor: expected {shape[len(where)]} entries at index prefix {where}")
    out = []
    for k, sub in enumerate(data):
        out.extend(_flatten(sub, shape, where + (k,)))
    return out


class Tensor:
    """An exact tensor over Q with a fixed shape (0-based indices, C-order flat storage)."""

    __slots__ = ("shape", "_e")

    def __init__(self, data, shape: tuple | None = None):
        if isinstance(data, Tensor):
            self.shape, self._e = data.shape, data._e
            return
        if isinstance(data, Matrix):
            self.shape, self._e = data.shape, tuple(data.entries())
            return
        if isinstance(data, Vector):
            self.shape, self._e = (len(data),), tuple(data)
            return
        if hasattr(data, "tolist") and not isinstance(data, (list, tuple)):
            data = data.tolist()
        if shape is None:
            shape = _nested_shape(data)
            self._e = tuple(_flatten(data, shape))
        else:
            shape = tuple(shape)
            flat = list(data)
            if len(flat) != prod(shape):
                raise ShapeError(f"{len(flat)} entries do not fill a tensor of shape {shape}")
            self._e = tuple(to_rational(x) for x in flat)
        self.shape = tuple(shape)

    @classmethod
    def _raw(cls, shape: tuple, entries) -> "Tensor":
        t = object.__new__(cls)
        t.shape = tuple(shape)
        t._e = tuple(entries)
        return t

    @classmethod
    def from_function(cls, shape: tuple, f) -> "Tensor":
        """The tensor with entry ``f(*index)`` at each index (``f`` returns an exact-convertible number)."""
        return cls._raw(shape, (to_rational(f(*ix)) for ix in product(*(range(n) for n in shape))))

    @classmethod
    def zeros(cls, shape: tuple) -> "Tensor":
        return cls._raw(shape, [fmpq(0)] * prod(shape))

    # shape and access -------------------------------------------------------------------------------------------
    @property
    def ndim(self) -> int:
        return len(self.shape)

    @property
    def size(self) -> int:
        return len(self._e)

    def _offset(self, index: tuple) -> int:
        if len(index) != len(self.shape):
            raise ShapeError(f"a tensor of shape {self.shape} needs {len(self.shape)} indices, got {len(index)}")
        off = 0
        for i, n in zip(index, self.shape):
            if not isinstance(i, int) or isinstance(i, bool):
                raise ShapeError(f"tensor index {i!r} is not an int")
            if not 0 <= i < n:
                raise IndexError(f"index {i} out of range 0..{n - 1}")
            off = off * n + i
        return off

    def __getitem__(self, index):
        if not isinstance(index, tuple):
            index = (index,)
        return self._e[self._offset(index)]

    def entries(self) -> tuple:
        """All entries, C order."""
        return self._e

    def flat(self) -> Vector:
        """The entries as one vector (C order: the combined index of seed 002 (5.41), (5.48))."""
        return Vector._raw(self._e)

    def indices(self):
        """All index tuples in C order."""
        return product(*(range(n) for n in self.shape))

    def items(self):
        return zip(self.indices(), self._e)

    def matrix(self, i: int) -> Matrix:
        """The slice ``T[i, :, :]`` of a 3-index tensor (rows = axis 1, columns = axis 2)."""
        if self.ndim != 3:
            raise ShapeError(f"matrix(i) slices a 3-index tensor; this one has shape {self.shape}")
        n1, n2 = self.shape[1], self.shape[2]
        start = self._offset((i, 0, 0))
        return Matrix._wrap(fmpq_mat(n1, n2, list(self._e[start:start + n1 * n2])))

    def as_matrix(self) -> Matrix:
        """A 2-index tensor as a Matrix."""
        if self.ndim != 2:
            raise ShapeError(f"as_matrix needs a 2-index tensor; this one has shape {self.shape}")
        return Matrix._wrap(fmpq_mat(self.shape[0], self.shape[1], list(self._e)))

    # algebra ----------------------------------------------------------------------------------------------------
    def _same(self, other: "Tensor", op: str) -> None:
        if self.shape != other.shape:
            raise ShapeError(f"cannot {op} tensors of shapes {self.shape} and {other.shape}")

    def __add__(self, other) -> "Tensor":
        other = as_tensor(other)
        self._same(other, "add")
        return Tensor._raw(self.shape, (a + b for a, b in zip(self._e, other._e)))

    def __sub__(self, other) -> "Tensor":
        other = as_tensor(other)
        self._same(other, "subtract")
        return Tensor._raw(self.shape, (a - b for a, b in zip(self._e, other._e)))

    def __neg__(self) -> "Tensor":
        return Tensor._raw(self.shape, (-a for a in self._e))

    def __mul__(self, s) -> "Tensor":
        if isinstance(s, (Tensor, Matrix, Vector)):
            return NotImplemented
        s = to_rational(s)
        return Tensor._raw(self.shape, (a * s for a in self._e))

    __rmul__ = __mul__

    def __truediv__(self, s) -> "Tensor":
        s = to_rational(s)
        if s == 0:
            raise ZeroDivisionError("division of a tensor by zero")
        return self * (1 / s)

    def __eq__(self, other) -> bool:
        if isinstance(other, Tensor):
            return self.shape == other.shape and self._e == other._e
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self.shape, self._e))

    def is_zero(self) -> bool:
        return all(a == 0 for a in self._e)

    def transpose(self, *axes) -> "Tensor":
        """The tensor with axes permuted: ``T.transpose(0, 2, 1)[i, r, q] == T[i, q, r]``."""
        if sorted(axes) != list(range(self.ndim)):
            raise ShapeError(f"{axes} is not a permutation of the {self.ndim} axes")
        shape = tuple(self.shape[a] for a in axes)
        out = []
        for ix in product(*(range(n) for n in shape)):
            src = [0] * self.ndim
            for k, a in enumerate(axes):
                src[a] = ix[k]
            out.append(self._e[self._offset(tuple(src))])
        return Tensor._raw(shape, out)

    def unfold(self, axis: int) -> fmpq_mat:
        """The mode-``axis`` unfolding: an ``n_axis x (size / n_axis)`` matrix, other axes in C order."""
        perm = (axis,) + tuple(a for a in range(self.ndim) if a != axis)
        t = self.transpose(*perm)
        n = self.shape[axis]
        return fmpq_mat(n, self.size // n, list(t._e))

    @staticmethod
    def _fold(m: fmpq_mat, axis: int, shape: tuple) -> "Tensor":
        perm = (axis,) + tuple(a for a in range(len(shape)) if a != axis)
        pshape = tuple(shape[a] for a in perm)
        t = Tensor._raw(pshape, m.entries())
        inv = [perm.index(a) for a in range(len(shape))]
        return t.transpose(*inv)

    def apply_axis(self, M, axis: int) -> "Tensor":
        """``T'[.., a, ..] = sum_b M[a, b] T[.., b, ..]`` on one axis (``M`` a matrix with ``n_axis`` columns)."""
        M = as_matrix(M)
        if M.ncols != self.shape[axis]:
            raise ShapeError(f"a {M.nrows}x{M.ncols} matrix cannot act on axis {axis} of size {self.shape[axis]}")
        out = M.flint * self.unfold(axis)
        shape = self.shape[:axis] + (M.nrows,) + self.shape[axis + 1:]
        return Tensor._fold(out, axis, shape)

    def apply(self, *mats) -> "Tensor":
        """Apply ``mats[k]`` to axis k (``None`` leaves the axis alone): the multilinear map
        ``T'[a, b, ..] = M0[a, a'] M1[b, b'] .. T[a', b', ..]``."""
        if len(mats) != self.ndim:
            raise ShapeError(f"apply needs one matrix (or None) per axis: {self.ndim}, got {len(mats)}")
        t = self
        for axis, M in enumerate(mats):
            if M is not None:
                t = t.apply_axis(M, axis)
        return t

    def contract(self, *vecs):
        """Contract axis k with ``vecs[k]`` (``None`` keeps the axis free).  Returns an ``fmpq`` when every axis
        is contracted, a :class:`Vector` when one stays free, a :class:`Tensor` otherwise."""
        mats = [None if v is None else as_vector(v).row() for v in vecs]
        t = self.apply(*mats)
        free = [k for k, v in enumerate(vecs) if v is None]
        shape = tuple(t.shape[k] for k in free)
        if not shape:
            return t._e[0]
        if len(shape) == 1:
            return Vector._raw(t._e)
        if len(shape) == 2:
            return Matrix._wrap(fmpq_mat(shape[0], shape[1], list(t._e)))
        return Tensor._raw(shape, t._e)

    # projective comparison ----------------------------------------------------------------------------------------
    def ratio(self, other) -> fmpq | None:
        """The nonzero scalar s with ``self == s * other``, or None (also None if either is zero)."""
        other = as_tensor(other)
        self._same(other, "compare")
        if self.is_zero() or other.is_zero():
            return None
        k = next(i for i, x in enumerate(other._e) if x != 0)
        s = self._e[k] / other._e[k]
        if s == 0 or any(a != s * b for a, b in zip(self._e, other._e)):
            return None
        return s

    def projectively_equal(self, other) -> bool:
        """True iff both are nonzero and equal up to a nonzero scalar."""
        return self.ratio(other) is not None

    # conversions ------------------------------------------------------------------------------------------------
    def to_nested(self):
        """Nested tuples of ``fmpq``."""
        def build(level, off):
            if level == self.ndim:
                return self._e[off]
            stride = prod(self.shape[level + 1:])
            return tuple(build(level + 1, off + k * stride) for k in range(self.shape[level]))
        return build(0, 0)

    def to_numpy(self):
        import numpy as np
        from fractions import Fraction

        return np.array([float(Fraction(int(a.p), int(a.q))) for a in self._e], dtype=float).reshape(self.shape)

    def to_strings(self):
        """Nested lists of ints / "p/q" strings (JSON-able)."""
        def s(a):
            return int(a.p) if a.q == 1 else f"{a.p}/{a.q}"

        def conv(x):
            return [conv(y) for y in x] if isinstance(x, tuple) else s(x)
        return conv(self.to_nested())

    def __repr__(self) -> str:
        return f"Tensor({self.to_strings()!r})"


def as_tensor(t, shape: tuple | None = None) -> Tensor:
    """``t`` as a :class:`Tensor`, checking ``shape`` when given."""
    out = t if isinstance(t, Tensor) else Tensor(t)
    if shape is not None and out.shape != tuple(shape):
        raise ShapeError(f"expected a tensor of shape {tuple(shape)}, got {out.shape}")
    return out
