"""Collineations between configurations of points and lines, and stabilizers, by exact linear algebra.

A 4x4 matrix H (16 unknowns, row-major) maps the line (a, b) into the line l' iff ``pi^T H a = pi^T H b = 0``
for the two planes pi through l'; it maps the point x to x' (up to scale) iff ``(H x)_r x'_s - (H x)_s x'_r = 0``
for all r < s.  These conditions are linear in H, so:

* :func:`collineation_space` — a basis of the matrices H satisfying them (invertible or not);
* :func:`find_collineation` — an invertible element of that space, or None if none was found (the space's basis
  elements first, then a fixed sequence of integer combinations: det is a polynomial of degree 4 on the space,
  so when it does not vanish identically almost every combination is invertible).  A returned H is a witness
  that :func:`maps_configuration` re-checks; None is not a proof of inequivalence;
* :func:`stabilizer_dimension` — the dimension of {H : H fixes every line and point} (scalars included): 1 for
  a configuration without isotropy, 2 for four general lines (seed 002 "Existence of an Isotropy").
"""

from __future__ import annotations

import random

from flint import fmpq

from ..numbers import Matrix, as_vector, projectively_equal
from .four_lines import dual_line

__all__ = ["collineation_space", "find_collineation", "maps_configuration", "stabilizer_dimension",
           "maps_line"]


def _line_rows(src, dst) -> list:
    rows = []
    for pi in dual_line(dst):
        for p in src:
            p = as_vector(p)
            rows.append([pi[r] * p[c] for r in range(4) for c in range(4)])
    return rows


def _point_rows(x, xp) -> list:
    x, xp = as_vector(x), as_vector(xp)
    n = len(x)
    rows = []
    for r in range(n):
        for s in range(r + 1, n):
            row = [fmpq(0)] * (n * n)
            for c in range(n):
                row[r * n + c] += x[c] * xp[s]
                row[s * n + c] -= x[c] * xp[r]
            rows.append(row)
    return rows


def collineation_space(src_lines=(), dst_lines=(), src_points=(), dst_points=()) -> list:
    """A basis (4x4 matrices) of {H : H src_lines[i] ⊂ dst_lines[i], H src_points[i] ≈ dst_points[i] or 0}."""
    rows = []
    for l, lp in zip(src_lines, dst_lines):
        rows += _line_rows(l, lp)
    for x, xp in zip(src_points, dst_points):
        rows += _point_rows(x, xp)
    if not rows:
        return [Matrix([[1 if (r, c) == (i, j) else 0 for c in range(4)] for r in range(4)])
                for i in range(4) for j in range(4)]
    return [Matrix([list(v[4 * r:4 * r + 4]) for r in range(4)]) for v in Matrix(rows).nullspace()]


def maps_line(H: Matrix, src, dst) -> bool:
    """H maps the line src onto the line dst (H invertible assumed): both images lie on dst."""
    return all(all(pi.dot(H @ as_vector(p)) == 0 for pi in dual_line(dst)) for p in src)


def maps_configuration(H: Matrix, src_lines=(), dst_lines=(), src_points=(), dst_points=()) -> bool:
    """The witness check: det H != 0, every line onto its image line, every point to its image point."""
    if H.det() == 0:
        return False
    if not all(maps_line(H, l, lp) for l, lp in zip(src_lines, dst_lines)):
        return False
    return all(projectively_equal(H @ as_vector(x), xp) for x, xp in zip(src_points, dst_points))


def find_collineation(src_lines=(), dst_lines=(), src_points=(), dst_points=(), tries: int = 24) -> Matrix | None:
    basis = collineation_space(src_lines, dst_lines, src_points, dst_points)
    if not basis:
        return None
    for H in basis:
        if H.det() != 0:
            return H
    rng = random.Random(len(basis))
    for _ in range(tries):
        H = basis[0] * 0
        for B in basis:
            H = H + B * rng.randint(-50, 50)
        if H.det() != 0:
            return H
    return None


def stabilizer_dimension(lines=(), points=()) -> int:
    """dim {H : H fixes every line (as a set) and every point}, scalars included."""
    return len(collineation_space(lines, lines, points, points))
