"""Minimal reconstructions (seed 001, Triggs §8, Note 3).

* :func:`minor_vector`: the unique (up to scale) solution of a rank-k, k x (k+1) homogeneous system,
  ``v_j = (-1)^j det(A without column j)`` (Note 3: ``det[r; A] = r . v`` for any row r);
* :func:`minimal_tensor`: ``P^{a[alpha_1..alpha_d]} = (1/d!) P^{alpha_1}_{a_1} .. P^{alpha_d}_{a_d}
  eps^{a a_1..a_d}``;
* :func:`two_view_candidates` (free B_2: ray of x_1 meets a plane through the ray of x_2) and
  :func:`three_view_candidates` (free B_1 B_2 B_3: three constraint planes), the 2D-of-3D formulas of §8, with
  the printed last factor ``P^{C_2}_d`` repaired to ``P^{C_3}_d`` (``printed=True`` evaluates it literally).
"""

from __future__ import annotations

from itertools import permutations, product

from flint import fmpq

from ..numbers import Matrix, Vector, as_matrix, as_vector
from .epsilon import levi_civita
from .joint_image import camera_matrix

__all__ = ["minor_vector", "minimal_tensor", "two_view_candidates", "three_view_candidates", "solvable_by_minors"]


def minor_vector(A) -> Vector:
    """``v_j = (-1)^j det(A without column j)`` for a k x (k+1) matrix (0-based j)."""
    A = as_matrix(A)
    k = A.nrows
    if A.ncols != k + 1:
        raise ValueError(f"a minor vector needs a k x (k+1) matrix, got {A.nrows}x{A.ncols}")
    out = []
    for j in range(k + 1):
        d = Matrix([[A[r, c] for c in range(k + 1) if c != j] for r in range(k)]).det() if k else fmpq(1)
        out.append(d if j % 2 == 0 else -d)
    return Vector(out)


def solvable_by_minors(A) -> bool:
    """Note 3 / §8: an n x (k+1) system of rank <= k has a nonzero solution iff every minor vector of k of its
    rows is orthogonal to every row (checked over all k-row choices)."""
    from itertools import combinations

    A = as_matrix(A)
    k = A.ncols - 1
    rows = A.rows()
    vecs = [minor_vector(Matrix.from_rows([rows[i] for i in S])) for S in combinations(range(len(rows)), k)]
    return all(r.dot(v) == 0 for v in vecs for r in rows)


def minimal_tensor(rows) -> Vector:
    """``P^{a[alpha_1..alpha_3]}`` for three joint rows (d = 3): ``(1/3!) sum eps^{a a_1 a_2 a_3} r_1 r_2 r_3``."""
    r = [as_vector(x) for x in rows]
    out = []
    for a in range(4):
        s = fmpq(0)
        for a1, a2, a3 in permutations([x for x in range(4) if x != a]):
            s += levi_civita(a, a1, a2, a3) * r[0][a1] * r[1][a2] * r[2][a3]
        out.append(s / 6)
    return Vector(out)


def _eps3(A, B, C):
    return levi_civita(A, B, C)


def two_view_candidates(P1, x1, P2, x2) -> dict:
    """§8: ``x^a ~ (eps_{A1B1C1} x^{A1} P^{B1}_b P^{C1}_c)(eps_{A2B2C2} x^{A2} P^{C2}_d) eps^{abcd}``, one vector per
    free index B_2."""
    M1, M2 = camera_matrix(P1), camera_matrix(P2)
    x1, x2 = as_vector(x1), as_vector(x2)
    out = {}
    for B2 in range(3):
        v = []
        for a in range(4):
            s = fmpq(0)
            for b, c, d in permutations([t for t in range(4) if t != a]):
                e = levi_civita(a, b, c, d)
                ray = sum((_eps3(A1, B1, C1) * x1[A1] * M1[B1, b] * M1[C1, c]
                           for A1, B1, C1 in permutations(range(3))), fmpq(0))
                pl = sum((_eps3(A2, B2, C2) * x2[A2] * M2[C2, d] for A2 in range(3) for C2 in range(3)), fmpq(0))
                s += e * ray * pl
            v.append(s)
        out[B2,] = Vector(v)
    return out


def three_view_candidates(P1, x1, P2, x2, P3, x3, printed: bool = False) -> dict:
    """§8: ``x^a ~ (eps_{A1B1C1} x^{A1} P^{C1}_b)(eps_{A2B2C2} x^{A2} P^{C2}_c)(eps_{A3B3C3} x^{A3} P^{C3}_d)
    eps^{abcd}``, one vector per (B_1, B_2, B_3).  ``printed=True``: the extraction's last factor ``P^{C2}_d``,
    read literally (C_2 then occurs three times and is summed once over the product; C_3 is free and summed over
    as the contraction with eps_{A3B3C3} x^{A3} leaves it)."""
    Ms = [camera_matrix(P) for P in (P1, P2, P3)]
    xs = [as_vector(x) for x in (x1, x2, x3)]

    def plane(i, B, C_row):
        return sum((_eps3(A, B, C) * xs[i][A] * C_row(C) for A in range(3) for C in range(3)), fmpq(0))
    out = {}
    for B1, B2, B3 in product(range(3), repeat=3):
        v = []
        for a in range(4):
            s = fmpq(0)
            for b, c, d in permutations([t for t in range(4) if t != a]):
                e = levi_civita(a, b, c, d)
                if not printed:
                    s += e * plane(0, B1, lambda C: Ms[0][C, b]) * plane(1, B2, lambda C: Ms[1][C, c]) * \
                        plane(2, B3, lambda C: Ms[2][C, d])
                else:
                    # (eps_{A2B2C2} x^{A2} P^{C2}_c)(eps_{A3B3C3} x^{A3} P^{C2}_d): C2 shared, C3 summed with eps
                    t = fmpq(0)
                    for C2 in range(3):
                        f2 = sum((_eps3(A2, B2, C2) * xs[1][A2] for A2 in range(3)), fmpq(0)) * Ms[1][C2, c]
                        f3 = sum((_eps3(A3, B3, C3) * xs[2][A3] for A3 in range(3) for C3 in range(3)), fmpq(0)) * \
                            Ms[1][C2, d]
                        t += f2 * f3
                    s += e * plane(0, B1, lambda C: Ms[0][C, b]) * t
            v.append(s)
        out[B1, B2, B3] = Vector(v)
    return out
