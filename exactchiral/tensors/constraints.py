"""Matching constraints: epipolar, trilinear (every printed form), quadrilinear, transfer, mixed point/line forms.

Every function returns the exact residual (zero on an exact correspondence).  Image points ``u`` are contravariant
3-vectors, image lines ``l`` covariant 3-vectors; indices are 0-based (seed 002 counts from 1).  The trifocal
tensor has the layout of :mod:`.trifocal` (axis 0 = the covariant index, view 1), and ``M(u) = sum_i u^i T_i``
below is its contraction with the view-1 point (rows = view 2, columns = view 3).

Seed 002 (Hartley & Mundy), in 5:2 lettering ``T_k^{jl}`` and 5:3 lettering ``T_i^{qr}``:

* (5.18) ``epipolar``: ``u'^T F u`` (F in the ``"hartley-mundy"`` layout).
* (5.10) ``trilinear_510``: ``u^k(u'^i u''^m T_k^{jl} - u'^j u''^m T_k^{il}) - u^k(u'^i u''^l T_k^{jm} -
  u'^j u''^l T_k^{im})`` for all (i, j, l, m): a (3, 3, 3, 3) tensor.
* (5.11) ``trilinear_511``: ``u^k(u'^i u''^l T_k^{33} - u''^l T_k^{i3} - u'^i T_k^{3l} + T_k^{il})`` for i, l in
  {1, 2} after scaling ``u^3 = u'^3 = u''^3 = 1`` (a 2x2 matrix; the third coordinates must be nonzero).
* (5.29) ``trilinear_529``: ``u^i u'^j u''^k eps_{jqx} eps_{kry} T_i^{qr}`` (3x3, rows x, columns y);
  in matrices ``[u']_x M(u) [u'']_x^T``.
* (5.33) ``point_line_line``: ``u^i l'_q l''_r T_i^{qr}`` (also (5.6) with u an end point of the view-1 line).
* (5.34)/(5.5) ``line_transfer``: ``l_p ~ l'_q l''_r T_p^{qr}`` (returns the transferred line).
* (5.35) ``trilinear_535``: ``l_p l'_q l''_r eps^{piw} T_i^{qr}`` (Table 1 form; the running text prints
  ``eps^{ipw}``, the negative) = ``l x (line transfer)``.
* (5.36) ``trilinear_536``: ``u^i u'^j l''_r eps_{jqx} T_i^{qr}`` (3-vector over x).
* (5.9) ``point_transfer``: ``u''^l ~ u^k (u'^i T_k^{jl} - u'^j T_k^{il})`` for a pair i != j.
* (5.39) and Table 2 ``quadrilinear``: one factor per view, ``u^i eps_{ipw}`` for a point, ``l_p`` for a line.

Seed 001 (Triggs, §7): ``epipolar(F, x1, x2, "triggs") = x_1^T F x_2``; ``trilinear_triggs`` is
``eps_{A2 B2 C2} eps_{A3 B3 C3} G_{A1}^{B2 B3} x^{A1} x^{A2} x^{A3}`` (free C2, C3), which equals the HM (5.29)
form and is the *negative* of the printed matrix form ``[x_2]_x [G x_1] [x_3]_x`` (``trilinear_triggs_matrix``);
``quadrilinear_triggs`` (free C1..C4), ``point_line_line_triggs`` ``x^{A1} G_{A1}^{A2 A3} l_{A2} l'_{A3}``,
``four_line_triggs`` ``H^{A1..A4} l l' l'' l'''``, ``line_transfer_triggs`` ``l_{A1} ~ l_{A2} l_{A3} G_{A1}^{A2A3}``,
``point_transfer_triggs`` ``x^{A3} ~ eps_{C2 A2 B2} x^{A1} x^{A2} G_{A1}^{B2 A3}``.

Reconstruction systems: ``reconstruction_matrix`` is the basic system ``[P | diag(x_1, .., x_m)]`` of seed 001 §6
(= seed 002 (5.17), (5.24), (5.38)); ``line_plane_matrix`` stacks the pulled-back planes ``l_i^T P_i`` (§7.4).
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..errors import PointError, ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector
from .conventions import HARTLEY_MUNDY, check_convention
from .epsilon import camera_rows, skew
from .tensor import Tensor, as_tensor

__all__ = ["point", "line", "epipolar", "trilinear", "trilinear_510", "trilinear_511", "trilinear_529",
           "point_line_line", "line_transfer", "trilinear_535", "trilinear_536", "point_transfer", "quadrilinear",
           "quadrilinear_539", "four_line", "trilinear_triggs", "trilinear_triggs_matrix", "quadrilinear_triggs",
           "point_line_line_triggs", "four_line_triggs", "line_transfer_triggs", "point_transfer_triggs",
           "reconstruction_matrix", "line_plane_matrix", "factor_matrix"]


def _v3(u, what: str) -> Vector:
    v = as_vector(u)
    if len(v) != 3:
        raise ShapeError(f"an image {what} has 3 homogeneous coordinates, got {len(v)}")
    if v.is_zero():
        raise PointError(f"the zero vector is not an image {what}")
    return v


def point(u) -> tuple:
    """An image point, tagged for :func:`trilinear` / :func:`quadrilinear`."""
    return ("point", _v3(u, "point"))


def line(l) -> tuple:
    """An image line, tagged for :func:`trilinear` / :func:`quadrilinear`."""
    return ("line", _v3(l, "line"))


def _item(x) -> tuple:
    if isinstance(x, tuple) and len(x) == 2 and x[0] in ("point", "line"):
        return x
    raise ShapeError(f"expected point(u) or line(l), got {x!r}")


def factor_matrix(item, covariant: bool) -> Matrix:
    """The matrix one view contributes to a constraint.

    Contravariant tensor index (views 2, 3 of T; all views of Q): a point gives ``[u]_x`` (``u^j eps_{jqx}`` as
    rows x, columns q), a line the 1x3 row ``l``.  Covariant index (view 1 of T): a point gives the row ``u``, a line
    ``[l]_x`` (``l_p eps^{piw}`` as rows w, columns i)."""
    kind, v = _item(item)
    if (kind == "point") != covariant:
        return skew(v)
    return v.row()


def _squeeze(t: Tensor, keep: list):
    shape = tuple(n for n, k in zip(t.shape, keep) if k)
    if not shape:
        return t.entries()[0]
    if len(shape) == 1:
        return Vector._raw(t.entries())
    if len(shape) == 2:
        return Matrix._wrap(fmpq_mat(shape[0], shape[1], list(t.entries())))
    return Tensor._raw(shape, t.entries())


def _contract_items(T: Tensor, items, covariant: tuple):
    items = [_item(x) for x in items]
    mats = [factor_matrix(it, cov) for it, cov in zip(items, covariant)]
    keep = [(it[0] == "point") != cov for it, cov in zip(items, covariant)]
    return _squeeze(T.apply(*mats), keep)


# ---------------------------------------------------------------------------------------------------------------
# bilinear
# ---------------------------------------------------------------------------------------------------------------

def epipolar(F, u1, u2, convention: str = HARTLEY_MUNDY) -> fmpq:
    """The epipolar residual: ``u2^T F u1`` (5.18) for ``"hartley-mundy"``; ``u1^T F u2`` (seed 001 §7.1) for
    ``"triggs"``; u1 in view 1, u2 in view 2."""
    check_convention(convention)
    F = as_matrix(F, shape=(3, 3))
    u1, u2 = _v3(u1, "point"), _v3(u2, "point")
    if convention == HARTLEY_MUNDY:
        return u2.dot(F @ u1)
    return u1.dot(F @ u2)


# ---------------------------------------------------------------------------------------------------------------
# trilinear, seed 002
# ---------------------------------------------------------------------------------------------------------------

def trilinear(T, first, second, third):
    """The general trilinear relation of seed 002 Table 1: ``first`` (view 1, covariant index) and ``second``,
    ``third`` (views 2, 3) are ``point(u)`` or ``line(l)``; free indices remain for the point views 2, 3 and for
    a line in view 1.  Three points: (5.29); point, point, line: (5.36); point, line, line: (5.33); three lines:
    (5.35)."""
    T = as_tensor(T, shape=(3, 3, 3))
    return _contract_items(T, (first, second, third), (True, False, False))


def _M(T: Tensor, u: Vector) -> Matrix:
    return T.contract(u, None, None)


def trilinear_510(T, u, u1, u2) -> Tensor:
    """(5.10) for all index choices: ``R[i, j, l, m] = u^k(u'^i u''^m T_k^{jl} - u'^j u''^m T_k^{il}) -
    u^k(u'^i u''^l T_k^{jm} - u'^j u''^l T_k^{im})`` (u' = ``u1`` in view 2, u'' = ``u2`` in view 3)."""
    T = as_tensor(T, shape=(3, 3, 3))
    u, a, b = _v3(u, "point"), _v3(u1, "point"), _v3(u2, "point")
    M = _M(T, u)
    ent = []
    for i in range(3):
        for j in range(3):
            for l in range(3):
                for m in range(3):
                    ent.append(a[i] * b[m] * M[j, l] - a[j] * b[m] * M[i, l]
                               - a[i] * b[l] * M[j, m] + a[j] * b[l] * M[i, m])
    return Tensor._raw((3, 3, 3, 3), ent)


def _dehomogenise(v: Vector, what: str) -> Vector:
    if v[2] == 0:
        raise PointError(f"(5.11) sets the third coordinate of the {what} to 1; it is 0 here (a point at infinity)")
    return v / v[2]


def trilinear_511(T, u, u1, u2) -> Matrix:
    """(5.11): ``u^k(u'^i u''^l T_k^{33} - u''^l T_k^{i3} - u'^i T_k^{3l} + T_k^{il})`` for i, l in {1, 2}, after
    scaling each point to third coordinate 1 (a 2x2 matrix, rows i, columns l)."""
    T = as_tensor(T, shape=(3, 3, 3))
    u = _dehomogenise(_v3(u, "point"), "view-1 point")
    a = _dehomogenise(_v3(u1, "point"), "view-2 point")
    b = _dehomogenise(_v3(u2, "point"), "view-3 point")
    M = _M(T, u)
    ent = [a[i] * b[l] * M[2, 2] - b[l] * M[i, 2] - a[i] * M[2, l] + M[i, l] for i in range(2) for l in range(2)]
    return Matrix._wrap(fmpq_mat(2, 2, ent))


def trilinear_529(T, u, u1, u2) -> Matrix:
    """(5.29): ``u^i u'^j u''^k eps_{jqx} eps_{kry} T_i^{qr} = 0_{xy}`` (rows x, columns y)."""
    return trilinear(T, point(u), point(u1), point(u2))


def point_line_line(T, u, l1, l2) -> fmpq:
    """(5.33) / (5.6): ``u^i l'_q l''_r T_i^{qr}`` (u in view 1, lines in views 2, 3 through its images)."""
    return trilinear(T, point(u), line(l1), line(l2))


def line_transfer(T, l1, l2) -> Vector:
    """(5.34) / (5.5): the view-1 line ``l_p ~ l'_q l''_r T_p^{qr}`` from lines in views 2 and 3."""
    T = as_tensor(T, shape=(3, 3, 3))
    return T.contract(None, _v3(l1, "line"), _v3(l2, "line"))


def trilinear_535(T, l, l1, l2) -> Vector:
    """(5.35), Table 1 form: ``l_p l'_q l''_r eps^{piw} T_i^{qr} = 0^w`` (= ``l x line_transfer(T, l', l'')``)."""
    return trilinear(T, line(l), line(l1), line(l2))


def trilinear_536(T, u, u1, l2) -> Vector:
    """(5.36): ``u^i u'^j l''_r eps_{jqx} T_i^{qr} = 0_x``."""
    return trilinear(T, point(u), point(u1), line(l2))


def point_transfer(T, u, u1, i: int = 0, j: int = 1) -> Vector:
    """(5.9): the view-3 point ``u''^l ~ u^k (u'^i T_k^{jl} - u'^j T_k^{il})`` for the pair ``i != j`` (0-based).

    It is zero (no information) when the line ``(l_j = u'^i, l_i = -u'^j)`` through u' is the epipolar line of u."""
    if i == j or i not in range(3) or j not in range(3):
        raise ShapeError(f"(5.9) needs two different indices in 0..2, got {i}, {j}")
    T = as_tensor(T, shape=(3, 3, 3))
    u, a = _v3(u, "point"), _v3(u1, "point")
    M = _M(T, u)
    return Vector._raw(tuple(a[i] * M[j, l] - a[j] * M[i, l] for l in range(3)))


# ---------------------------------------------------------------------------------------------------------------
# quadrilinear, seed 002
# ---------------------------------------------------------------------------------------------------------------

def quadrilinear(Q, items):
    """Seed 002 Table 2: four items ``point(u)`` / ``line(l)``, one per view; a point contributes
    ``u^i eps_{ipw}`` (free index w), a line ``l_p``.  Four points: (5.39)."""
    Q = as_tensor(Q, shape=(3, 3, 3, 3))
    items = list(items)
    if len(items) != 4:
        raise ShapeError(f"a quadrilinear relation has one item per view (4), got {len(items)}")
    return _contract_items(Q, items, (False,) * 4)


def quadrilinear_539(Q, u, u1, u2, u3) -> Tensor:
    """(5.39): ``u^i u'^j u''^k u'''^l eps_{ipw} eps_{jqx} eps_{kry} eps_{lsz} Q^{pqrs} = 0_{wxyz}``."""
    return quadrilinear(Q, [point(u), point(u1), point(u2), point(u3)])


def four_line(Q, l0, l1, l2, l3) -> fmpq:
    """Table 2, last row: ``l_p l'_q l''_r l'''_s Q^{pqrs}``."""
    return quadrilinear(Q, [line(l0), line(l1), line(l2), line(l3)])


# ---------------------------------------------------------------------------------------------------------------
# seed 001 forms
# ---------------------------------------------------------------------------------------------------------------

def trilinear_triggs(G, x1, x2, x3) -> Matrix:
    """Seed 001 §7.2 index form ``eps_{A2 B2 C2} eps_{A3 B3 C3} G_{A1}^{B2 B3} x^{A1} x^{A2} x^{A3}`` (rows C2,
    columns C3), summed literally over the epsilons."""
    from .epsilon import levi_civita

    G = as_tensor(G, shape=(3, 3, 3))
    x1, x2, x3 = _v3(x1, "point"), _v3(x2, "point"), _v3(x3, "point")
    M = _M(G, x1)
    ent = []
    for C2 in range(3):
        for C3 in range(3):
            acc = fmpq(0)
            for A2 in range(3):
                for B2 in range(3):
                    e2 = levi_civita(A2, B2, C2)
                    if not e2:
                        continue
                    for A3 in range(3):
                        for B3 in range(3):
                            e3 = levi_civita(A3, B3, C3)
                            if e3:
                                acc += e2 * e3 * M[B2, B3] * x2[A2] * x3[A3]
            ent.append(acc)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


def trilinear_triggs_matrix(G, x1, x2, x3) -> Matrix:
    """Seed 001 §7.2 matrix form ``[x_2]_x [G x_1] [x_3]_x`` (the negative of the index form)."""
    G = as_tensor(G, shape=(3, 3, 3))
    return skew(_v3(x2, "point")) @ _M(G, _v3(x1, "point")) @ skew(_v3(x3, "point"))


def quadrilinear_triggs(H, x1, x2, x3, x4) -> Tensor:
    """Seed 001 §7.3: ``eps_{A1B1C1} .. eps_{A4B4C4} x^{A1} .. x^{A4} H^{B1 B2 B3 B4}`` (free C1..C4)."""
    H = as_tensor(H, shape=(3, 3, 3, 3))
    # eps_{ABC} x^A as (C, B) is [x]_x[C, B]
    return H.apply(*(skew(_v3(x, "point")) for x in (x1, x2, x3, x4)))


def point_line_line_triggs(G, x1, l2, l3) -> fmpq:
    """Seed 001 §7.4: ``x^{A1} G_{A1}^{A2 A3} l_{A2} l'_{A3}``."""
    G = as_tensor(G, shape=(3, 3, 3))
    return G.contract(_v3(x1, "point"), _v3(l2, "line"), _v3(l3, "line"))


def four_line_triggs(H, l1, l2, l3, l4) -> fmpq:
    """Seed 001 §7.4: ``H^{A1 A2 A3 A4} l_{A1} l'_{A2} l''_{A3} l'''_{A4}`` (four lines whose planes meet)."""
    H = as_tensor(H, shape=(3, 3, 3, 3))
    return H.contract(*(_v3(x, "line") for x in (l1, l2, l3, l4)))


def line_transfer_triggs(G, l2, l3) -> Vector:
    """Seed 001 §7.4: ``l_{A1} ~ l_{A2} l_{A3} G_{A1}^{A2 A3}``."""
    G = as_tensor(G, shape=(3, 3, 3))
    return G.contract(None, _v3(l2, "line"), _v3(l3, "line"))


def point_transfer_triggs(G, x1, x2, C2: int) -> Vector:
    """Seed 001 §7.2: ``x^{A3} ~ eps_{C2 A2 B2} x^{A1} x^{A2} G_{A1}^{B2 A3}`` for a fixed ``C2`` (0..2)."""
    if C2 not in range(3):
        raise ShapeError(f"C2 is an image index 0..2, got {C2!r}")
    G = as_tensor(G, shape=(3, 3, 3))
    x2 = _v3(x2, "point")
    # eps_{C2 A2 B2} x^{A2} = [x2]_x[C2, B2]
    return G.contract(_v3(x1, "point"), skew(x2).row(C2), None)


# ---------------------------------------------------------------------------------------------------------------
# reconstruction systems
# ---------------------------------------------------------------------------------------------------------------

def reconstruction_matrix(cameras, points) -> Matrix:
    """The basic reconstruction matrix ``[P^alpha_a | diag(x_1, .., x_m)]`` (3m x (4 + m)) of seed 001 §6; its
    null vectors are ``(X; -lambda_1; ..; -lambda_m)``.  Seed 002 (5.17), (5.24), (5.38) for m = 2, 3, 4."""
    cams = [camera_rows(P) for P in cameras]
    pts = [_v3(x, "point") for x in points]
    if len(cams) != len(pts):
        raise ShapeError(f"{len(cams)} cameras but {len(pts)} image points")
    m = len(cams)
    zero = fmpq(0)
    ent = []
    for i, (rows, x) in enumerate(zip(cams, pts)):
        for A in range(3):
            ent.extend(rows[A])
            ent.extend(x[A] if k == i else zero for k in range(m))
    return Matrix._wrap(fmpq_mat(3 * m, 4 + m, ent))


def line_plane_matrix(cameras, lines) -> Matrix:
    """The m x 4 matrix of pulled-back planes ``l_i^T P_i`` (seed 001 §7.4; seed 002 Prop. 5.1); the lines
    correspond iff its rank is 2."""
    cams = list(cameras)
    ls = [_v3(l, "line") for l in lines]
    if len(cams) != len(ls):
        raise ShapeError(f"{len(cams)} cameras but {len(ls)} lines")
    from ..geometry import as_camera

    return Matrix.from_rows([as_camera(P).matrix.T @ l for P, l in zip(cams, ls)])
