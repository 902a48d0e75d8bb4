"""All matching tensors of m cameras at once, from one pass over the 4x4 minors of the stacked cameras.

Seed 001 §7.9: the C(3m, 4) Grassmann coordinates of the joint image split into epipoles (pattern 3+1 rows),
fundamental matrices (2+2), trifocal tensors (2+1+1) and quadrifocal tensors (1+1+1+1):
``C(3m, 4) = 81 C(m, 4) + 27 * 3 C(m, 3) + 9 C(m, 2) + 3 m (m - 1)``.  This module computes each minor once, in
integer arithmetic (each camera's rows are scaled to integers, the determinant is divided back exactly), by
Laplace expansion over pairs of rows, and reads every tensor off the table with the sign of the row permutation.
The per-tensor functions in :mod:`.fundamental`, :mod:`.trifocal`, :mod:`.quadrifocal` are the reference
recipes; the tests check that both agree.

Keys of :func:`all_matching_tensors` (0-based camera indices):
``("e", i, j)`` epipole: image of centre i in camera j (i != j); ``("F", i, j)`` for i < j, view 1 = i;
``("T", i, j, k)`` with i the distinguished (covariant) view and j < k, both != i; ``("Q", i, j, k, l)``, i<j<k<l.
"""

from __future__ import annotations

from itertools import combinations
from math import lcm

from flint import fmpq

from .conventions import HARTLEY_MUNDY, check_convention
from .epsilon import camera_rows, permutation_parity_sort
from .tensor import Tensor
from ..numbers import Matrix, Vector

__all__ = ["MinorTable", "all_matching_tensors", "component_count"]

_PAIRS = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
# det[r0; r1; r2; r3] = sum over column pairs (c, d) of sign * m01(c, d) * m23(complement)
_LAPLACE = []
for _k, (_c, _d) in enumerate(_PAIRS):
    _rest = tuple(x for x in range(4) if x not in (_c, _d))
    _sgn = (-1) ** (_c + _d + 1)  # (-1)^{(0+1) + (c+d)} with 0-based rows 0, 1 and columns c, d
    _LAPLACE.append((_k, _PAIRS.index(_rest), _sgn))


class MinorTable:
    """Every 4x4 minor of the stacked cameras, exactly, indexed by joint row tuples in any order."""

    def __init__(self, cameras):
        self.m = len(cameras)
        self.rows = []
        self.den = []
        for P in cameras:
            rows = camera_rows(P)
            d = 1
            for r in rows:
                for x in r:
                    d = lcm(d, int(x.q))
            for r in rows:
                self.rows.append(tuple(int(x.p) * (d // int(x.q)) for x in r))
                self.den.append(d)
        n = len(self.rows)
        self._pair = {}
        for a, b in combinations(range(n), 2):
            ra, rb = self.rows[a], self.rows[b]
            self._pair[a, b] = tuple(ra[c] * rb[d] - ra[d] * rb[c] for c, d in _PAIRS)
        self._cache = {}

    def sorted_minor(self, ix: tuple) -> fmpq:
        """The minor of rows ``ix`` (strictly increasing)."""
        v = self._cache.get(ix)
        if v is None:
            a, b, c, d = ix
            p, q = self._pair[a, b], self._pair[c, d]
            num = sum(s * p[k] * q[kk] for k, kk, s in _LAPLACE)
            v = fmpq(num, self.den[a] * self.den[b] * self.den[c] * self.den[d])
            self._cache[ix] = v
        return v

    def minor(self, rows) -> fmpq:
        """det of the joint rows in the given order (0 if two coincide)."""
        s, ix = permutation_parity_sort(rows)
        if s == 0:
            return fmpq(0)
        v = self.sorted_minor(ix)
        return v if s > 0 else -v

    def all_sorted(self) -> dict:
        return {ix: self.sorted_minor(ix) for ix in combinations(range(3 * self.m), 4)}


def _fundamental_hm(t: MinorTable, a: int, b: int) -> Matrix:
    from flint import fmpq_mat

    ent = []
    for j in range(3):
        for i in range(3):
            rows = [3 * a + k for k in range(3) if k != i] + [3 * b + k for k in range(3) if k != j]
            d = t.minor(rows)
            ent.append(d if (i + j) % 2 == 0 else -d)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


def _trifocal_hm(t: MinorTable, a: int, b: int, c: int) -> Tensor:
    ent = []
    for i in range(3):
        rest = [3 * a + k for k in range(3) if k != i]
        for q in range(3):
            for r in range(3):
                d = t.minor(rest + [3 * b + q, 3 * c + r])
                ent.append(d if i % 2 == 0 else -d)
    return Tensor._raw((3, 3, 3), ent)


def _quadrifocal_hm(t: MinorTable, a: int, b: int, c: int, d: int) -> Tensor:
    ent = [t.minor([3 * a + p, 3 * b + q, 3 * c + r, 3 * d + s]) for p in range(3) for q in range(3)
           for r in range(3) for s in range(3)]
    return Tensor._raw((3, 3, 3, 3), ent)


def _epipole_hm(t: MinorTable, a: int, b: int) -> Vector:
    # B c_A: entry q = det[A; b^q] (det([A; v]) = v . c_A for the Cramer centre)
    return Vector._raw(tuple(t.minor([3 * a, 3 * a + 1, 3 * a + 2, 3 * b + q]) for q in range(3)))


def all_matching_tensors(cameras, convention: str = HARTLEY_MUNDY) -> dict:
    """Every epipole, fundamental matrix, trifocal and quadrifocal tensor of the cameras (keys: module doc).

    Values follow ``convention`` exactly as the per-tensor functions do (the Triggs values are the
    Hartley-Mundy ones converted by the exact relations of :mod:`.conventions`)."""
    check_convention(convention)
    t = MinorTable(list(cameras))
    m = t.m
    s = fmpq(1, 24)
    out = {}
    for a in range(m):
        for b in range(m):
            if a != b:
                e = _epipole_hm(t, a, b)
                out["e", a, b] = e if convention == HARTLEY_MUNDY else e * (-s)
    for a, b in combinations(range(m), 2):
        F = _fundamental_hm(t, a, b)
        out["F", a, b] = F if convention == HARTLEY_MUNDY else F.T * s
    for a in range(m):
        others = [x for x in range(m) if x != a]
        for b, c in combinations(others, 2):
            T = _trifocal_hm(t, a, b, c)
            out["T", a, b, c] = T if convention == HARTLEY_MUNDY else T * s
    for quad in combinations(range(m), 4):
        Q = _quadrifocal_hm(t, *quad)
        out[("Q",) + quad] = Q if convention == HARTLEY_MUNDY else Q * s
    return out


def component_count(m: int) -> dict:
    """The parts of seed 001 §7.9's count ``C(3m,4) = 81 C(m,4) + 27*3 C(m,3) + 9 C(m,2) + 3 m(m-1)``."""
    from math import comb

    return {"grassmannian": comb(3 * m, 4), "quadrifocal": 81 * comb(m, 4), "trifocal": 27 * 3 * comb(m, 3),
            "fundamental": 9 * comb(m, 2), "epipole": 3 * m * (m - 1)}

