"""Seed 002 Part V, the forms of the trifocal tensor and of F that :mod:`.constraints` does not build: the equations
of Shashua's trilinearities (5.10), (5.11) as linear forms in T, the mixed line/point design of §5:2.5, the epsilon
forms (5.20), (5.21) of F, the 7x7 minors of the three-view matrix (5.24)-(5.27), and the lines through a point of
(5.37).

Layout as in :mod:`.trifocal`: ``T[i, q, r]`` (axis 0 = the covariant index of view 1), flattened in C order, so a
row of 27 coefficients ``c`` stands for the equation ``sum c[9 i + 3 q + r] T_i^{qr} = 0``.  Indices are 0-based
(the seed counts from 1).  Image points ``u`` (view 1), ``u1`` = u' (view 2), ``u2`` = u'' (view 3).

* (5.10) ``shashua_510_row``: ``u^k (u'^i u''^m T_k^{jl} - u'^j u''^m T_k^{il}) - u^k (u'^i u''^l T_k^{jm} -
  u'^j u''^l T_k^{im})`` is the row ``u (x) (u'^i e_j - u'^j e_i) (x) (u''^m e_l - u''^l e_m)``: a point-line-line
  equation (5.33) for the line ``u'^i e_j - u'^j e_i`` through u' and the line ``u''^m e_l - u''^l e_m`` through u''.
* (5.11) ``shashua_511_rows``: j = m = 3 and ``u^3 = u'^3 = u''^3 = 1``: ``u (x) (u'^i e_3 - e_i) (x) (u''^l e_3 -
  e_l)``, i, l in {1, 2} (4 rows); it is ``-(5.10)`` at (i, 3, l, 3).
* §5:2.5 ``design_lines_points``: two equations (5.6) ``u^i l'_j l''_k T_i^{jk} = 0`` per line (one per end point u
  of its view-1 segment) and four (5.11) (or nine (5.29)) per point.
* (5.21) ``contract_521``: ``F_{ji} eps^{ipq} eps^{jrs}`` and ``minors_521``: ``det[a^p; a^q; b^r; b^s]`` ((5.20)
  is :func:`exactchiral.tensors.fundamental.fundamental_hm_520`).
* (5.24) ``three_view_minors``: the 36 maximal (7x7) minors of the 9x7 matrix ``[[A, u, 0, 0], [B, 0, u', 0],
  [C, 0, 0, u'']]``, keyed by the two omitted rows; (5.27) ``trilinear_527``: ``(1/2) u^i u'^j u''^k eps_{ilm}
  eps_{jqx} eps_{kry} det[a^l; a^m; b^q; c^r]`` summed literally (rows x, columns y).
* (5.37) ``lines_through``: the matrix ``lambda_{qx} = u^j eps_{jqx}`` (rows q, columns x): column x is a line
  through u (x = 1: through (1, 0, 0), x = 2: through (0, 1, 0), x = 3: through the origin (0, 0, 1)).
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..errors import PointError, ShapeError
from ..numbers import Matrix, Vector, vstack
from .constraints import line, point, reconstruction_matrix
from .epsilon import camera_rows, det_rows, levi_civita
from .estimation import Estimate, EstimationError, design_trifocal
from .tensor import Tensor

__all__ = ["unit", "shashua_510_row", "shashua_510_rows", "shashua_511_rows", "point_rows", "line_rows",
           "design_lines_points", "estimate_trifocal_lines_points", "contract_521",
           "minors_521", "three_view_minors", "minor_kind", "trilinear_527", "lines_through"]

_PAIRS = ((0, 1), (0, 2), (1, 2))
#: the nonzero components of eps_{ijk}: (i, j, k, sign), and for each last index z the (i, j, sign) with
#: eps_{ijz} != 0
_EPS = [(i, j, k, levi_civita(i, j, k)) for i in range(3) for j in range(3) for k in range(3) if levi_civita(i, j, k)]
_EPS_LAST = [[(i, j, e) for i, j, k, e in _EPS if k == z] for z in range(3)]


def _v3(u, what: str) -> Vector:
    """A validated image point or line (3 homogeneous coordinates, not all 0)."""
    return (point(u) if what == "point" else line(u))[1]


def unit(k: int, n: int = 3) -> Vector:
    """The k-th standard basis vector e_k of Q^n (0-based)."""
    return Vector([1 if i == k else 0 for i in range(n)])


def _row(u: Vector, a: Vector, b: Vector) -> Vector:
    """The 27 coefficients of ``u^i a_q b_r T_i^{qr}`` (``kron(u, a, b)``)."""
    return Vector._raw(tuple(u[i] * a[q] * b[r] for i in range(3) for q in range(3) for r in range(3)))


def _pair_line(v: Vector, i: int, j: int) -> Vector:
    """``v^i e_j - v^j e_i``: the line through v of the index pair (i, j) of (5.10)."""
    return unit(j) * v[i] - unit(i) * v[j]


def shashua_510_row(u, u1, u2, i: int, j: int, l: int, m: int) -> Vector:
    """(5.10) for the indices (i, j, l, m) as 27 coefficients: ``u^k (u'^i u''^m T_k^{jl} - u'^j u''^m T_k^{il}) -
    u^k (u'^i u''^l T_k^{jm} - u'^j u''^l T_k^{im})``."""
    u, a, b = _v3(u, "point"), _v3(u1, "point"), _v3(u2, "point")
    return _row(u, _pair_line(a, i, j), _pair_line(b, m, l))


def shashua_510_rows(u, u1, u2) -> Matrix:
    """The 9 equations (5.10) with i < j and l < m (rows ordered (i, j) then (l, m): (1,2), (1,3), (2,3))."""
    return Matrix.from_rows([shashua_510_row(u, u1, u2, i, j, l, m) for i, j in _PAIRS for l, m in _PAIRS])


def _dehomogenise(v: Vector, what: str) -> Vector:
    if v[2] == 0:
        raise PointError(f"(5.11) sets the third coordinate of the {what} to 1; it is 0 here (a point at infinity)")
    return v / v[2]


def shashua_511_rows(u, u1, u2) -> Matrix:
    """(5.11): ``u^k (u'^i u''^l T_k^{33} - u''^l T_k^{i3} - u'^i T_k^{3l} + T_k^{il})`` for i, l in {1, 2} after
    scaling each point to third coordinate 1: the rows ``u (x) (u'^i e_3 - e_i) (x) (u''^l e_3 - e_l)`` (4 x 27)."""
    u = _dehomogenise(_v3(u, "point"), "view-1 point")
    a = _dehomogenise(_v3(u1, "point"), "view-2 point")
    b = _dehomogenise(_v3(u2, "point"), "view-3 point")
    e3 = unit(2)
    return Matrix.from_rows([_row(u, e3 * a[i] - unit(i), e3 * b[l] - unit(l)) for i in range(2) for l in range(2)])


def point_rows(u, u1, u2, equations: str = "5.11") -> Matrix:
    """The equations one point triple gives: the four (5.11) (§5:2.8 step 3) or the nine (5.29) (§5:2.4: 'the
    experiments ... use all 9 equations')."""
    if equations == "5.11":
        return shashua_511_rows(u, u1, u2)
    if equations == "5.29":
        return design_trifocal([[point(u), point(u1), point(u2)]])
    raise ShapeError(f"point equations are '5.11' (4 per point) or '5.29' (9 per point), got {equations!r}")


def line_rows(ends, l1, l2) -> Matrix:
    """(5.6) for a line correspondence: one row ``u (x) l' (x) l''`` per end point u of the view-1 segment (the
    line l in view 1 is given by its end points, §5:2.3)."""
    ends = list(ends)
    if len(ends) != 2:
        raise ShapeError(f"a view-1 line segment has two end points, got {len(ends)}")
    return vstack([design_trifocal([[point(u), line(l1), line(l2)]]) for u in ends])


def design_lines_points(points=(), lines=(), equations: str = "5.11") -> Matrix:
    """§5:2.5: the stacked equations ``A t = 0`` of point triples ``(u, u', u'')`` (``equations`` per
    :func:`point_rows`) and line correspondences ``((end_1, end_2), l', l'')`` (two (5.6) rows each)."""
    blocks = [point_rows(*p, equations=equations) for p in points] + [line_rows(*ln) for ln in lines]
    if not blocks:
        raise ShapeError("a design matrix needs at least one point or line correspondence")
    return vstack(blocks)


def estimate_trifocal_lines_points(points=(), lines=(), equations: str = "5.11") -> Estimate:
    """T up to scale from a mixture of lines and points (§5:2.5), exactly: the null vector of the design matrix,
    which must be 1-dimensional (``2 #lines + 4 #points >= 26`` for generic data)."""
    D = design_lines_points(points, lines, equations)
    basis = D.nullspace()
    if len(basis) != 1:
        raise EstimationError(f"the design matrix of {len(points)} points and {len(lines)} lines has rank {D.rank()} "
                              f"in 27 unknowns: its null space has dimension {len(basis)}, not 1")
    return Estimate(Tensor._raw((3, 3, 3), basis[0]), D, D.rank(), 27)


# ---------------------------------------------------------------------------------------------------------------
# (5.20), (5.21): epsilon forms of F
# ---------------------------------------------------------------------------------------------------------------

def minors_521(A, B) -> Tensor:
    """``det[a^p; a^q; b^r; b^s]`` for all (p, q, r, s): the right side of (5.21), a (3, 3, 3, 3) tensor."""
    a, b = camera_rows(A), camera_rows(B)
    ent = [det_rows([a[p], a[q], b[r], b[s]]) for p in range(3) for q in range(3) for r in range(3)
           for s in range(3)]
    return Tensor._raw((3, 3, 3, 3), ent)


def contract_521(F) -> Tensor:
    """The left side of (5.21): ``F_{ji} eps^{ipq} eps^{jrs}`` for all (p, q, r, s), summed over i, j
    (``F[j, i]`` layout)."""
    F = Matrix(F) if not isinstance(F, Matrix) else F
    ent = []
    for p in range(3):
        for q in range(3):
            for r in range(3):
                for s in range(3):
                    acc = fmpq(0)
                    for i in range(3):
                        e1 = levi_civita(i, p, q)
                        if not e1:
                            continue
                        for j in range(3):
                            e2 = levi_civita(j, r, s)
                            if e2:
                                acc += e1 * e2 * F[j, i]
                    ent.append(acc)
    return Tensor._raw((3, 3, 3, 3), ent)


# ---------------------------------------------------------------------------------------------------------------
# (5.24)-(5.27): the 9 x 7 matrix of three views and its maximal minors
# ---------------------------------------------------------------------------------------------------------------

def three_view_minors(cameras, points) -> dict:
    """The 36 maximal minors of the 9x7 matrix (5.24) ``[[A, u, 0, 0], [B, 0, u', 0], [C, 0, 0, u'']]``:
    ``{(r, s): det}`` where r < s are the two omitted rows (0..8; rows 3 v .. 3 v + 2 belong to view v), the other
    seven kept in their order."""
    X = reconstruction_matrix(cameras, points)
    if X.shape != (9, 7):
        raise ShapeError(f"(5.24) is the matrix of three views (9 x 7), got {X.shape}")
    rows = [[X[i, j] for j in range(7)] for i in range(9)]
    out = {}
    for r in range(9):
        for s in range(r + 1, 9):
            out[(r, s)] = fmpq_mat(7, 7, [x for k in range(9) if k not in (r, s) for x in rows[k]]).det()
    return out


def minor_kind(omitted: tuple) -> tuple:
    """The type of the 7x7 minor omitting the rows ``omitted`` (§5:3.2): ``("bilinear", v, row kept)`` when both
    rows belong to view v (three rows from each of two cameras and one from view v), ``("trilinear", x, y)`` when one
    row x of view 2 and one row y of view 3 are omitted (all rows of view 1: (5.26)), and ``("trilinear-other",
    views, rows)`` for the two other choices of the camera giving three rows."""
    r, s = sorted(omitted)
    vr, vs = r // 3, s // 3
    if vr == vs:
        kept = ({0, 1, 2} - {r % 3, s % 3}).pop()
        return ("bilinear", vr, kept)
    if (vr, vs) == (1, 2):
        return ("trilinear", r % 3, s % 3)
    return ("trilinear-other", (vr, vs), (r % 3, s % 3))


def trilinear_527(A, B, C, u, u1, u2) -> Matrix:
    """(5.27) summed literally: ``(1/2) u^i u'^j u''^k eps_{ilm} eps_{jqx} eps_{kry} det[a^l; a^m; b^q; c^r]``
    (rows x, columns y).  The extraction prints ``det[a^i; a^m; ...]``; the repeated i is the garble of the
    ``a^l`` that (5.28) has."""
    a, b, c = camera_rows(A), camera_rows(B), camera_rows(C)
    u, u1, u2 = _v3(u, "point"), _v3(u1, "point"), _v3(u2, "point")
    D = {(l, m, q, r): det_rows([a[l], a[m], b[q], c[r]]) for l in range(3) for m in range(3) if l != m
         for q in range(3) for r in range(3)}
    ent = []
    for x in range(3):
        for y in range(3):
            acc = fmpq(0)
            for i, l, m, e1 in _EPS:
                for j, q, e2 in _EPS_LAST[x]:
                    for k, r, e3 in _EPS_LAST[y]:
                        acc += e1 * e2 * e3 * u[i] * u1[j] * u2[k] * D[l, m, q, r]
            ent.append(acc / 2)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


# ---------------------------------------------------------------------------------------------------------------
# (5.37): the lines lambda_{qx} = u^j eps_{jqx} through a point
# ---------------------------------------------------------------------------------------------------------------

def lines_through(u) -> Matrix:
    """``lambda_{qx} = u^j eps_{jqx}`` as a 3x3 matrix, rows q, columns x (column x is the line lambda_{.x})."""
    u = _v3(u, "point")
    ent = [sum((u[j] * levi_civita(j, q, x) for j in range(3)), fmpq(0)) for q in range(3) for x in range(3)]
    return Matrix._wrap(fmpq_mat(3, 3, ent))
