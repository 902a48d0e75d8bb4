"""Linear estimation of F, T and Q from exact correspondences; epipoles and cameras from T (seed 002 §5:2.3-5:2.8,
§5:3.4; seed 001 §11.1).

Design matrices (one row per scalar equation, columns = the tensor's entries in C order):

* ``design_fundamental``: a pair (u, u') gives ``kron(u', u)`` in the ``"hartley-mundy"`` layout ``F[j, i]``
  ((5.18): ``u^i u'^j F_{ji}``), ``kron(x_1, x_2)`` in the ``"triggs"`` layout ``F[A1, A2]``.
* ``design_trifocal``: a correspondence is three items, ``point(u)`` or ``line(l)`` (bare vectors are points); the
  block is ``kron(f_1, f_2, f_3)`` with the factor matrices of :func:`.constraints.factor_matrix`: three points
  give (5.48) ``A_{(xy)(iqr)} = u^i u'^j u''^k eps_{jqx} eps_{kry}`` (9 x 27), three lines (5.35), a point and
  two lines (5.33)/(5.6), two points and a line (5.36).  The same rows serve ``G = T / 24`` (seed 001).
* ``design_quadrifocal``: four items; four points give (5.41) ``A_{(wxyz)(pqrs)} = S_{wp} S'_{xq} S''_{yr}
  S'''_{zs}`` (81 x 81).

``estimate_*`` returns an :class:`Estimate`: the tensor spanning the (required 1-dimensional) null space of the
design matrix, exact and equal to the true tensor up to a nonzero scale, with the design matrix and its rank as
witness.  :class:`EstimationError` says when the null space has another dimension.

Camera retrieval (§5:2.6): ``epipoles_from_trifocal`` finds ``a_4 ~ e'`` and ``b_4 ~ e''`` as the common normals of
the left / right null vectors of the slices ``T_1, T_2, T_3``; ``cameras_from_trifocal`` solves the linear system
``t = H y`` of (5.4) together with the gauge constraints ``a_j^i a_4^i = 0`` exactly and returns
``([I | 0], [a_j^i | a_4], [b_j^i | b_4])``; ``projective_gauge`` finds the homography relating two camera sets.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_mat

from ..errors import InputError, ShapeError
from ..geometry import Camera, as_camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, vstack
from .constraints import factor_matrix, point
from .conventions import HARTLEY_MUNDY, check_convention
from .tensor import Tensor, as_tensor

__all__ = ["Estimate", "EstimationError", "kron", "design_fundamental", "design_trifocal", "design_quadrifocal",
           "estimate_fundamental", "estimate_trifocal", "estimate_quadrifocal", "epipoles_from_trifocal",
           "cameras_from_trifocal", "closed_form_512", "projective_gauge", "retrieval_system"]


class EstimationError(InputError):
    """The design matrix does not determine the tensor up to scale (its null space is not 1-dimensional), or a
    tensor does not have the structure a retrieval step needs."""


@dataclass(frozen=True)
class Estimate:
    """A linearly estimated tensor with its witness: the design matrix, its rank and the number of unknowns."""

    tensor: object
    design: Matrix
    rank: int
    unknowns: int


def kron(*mats) -> Matrix:
    """The Kronecker product of matrices (rows and columns in C order of the factors' indices)."""
    out = as_matrix(mats[0])
    for M in mats[1:]:
        M = as_matrix(M)
        a, b = out.flint, M.flint
        ar, ac, br, bc = a.nrows(), a.ncols(), b.nrows(), b.ncols()
        ent = [a[i, j] * b[k, l] for i in range(ar) for k in range(br) for j in range(ac) for l in range(bc)]
        out = Matrix._wrap(fmpq_mat(ar * br, ac * bc, ent))
    return out


def _item(x):
    if isinstance(x, tuple) and len(x) == 2 and x[0] in ("point", "line"):
        return x
    return point(x)


def design_fundamental(pairs, convention: str = HARTLEY_MUNDY) -> Matrix:
    """One row per point pair (u in view 1, u' in view 2): ``kron(u', u)`` (HM, F[j, i]) or ``kron(x1, x2)``
    (Triggs, F[A1, A2])."""
    check_convention(convention)
    rows = []
    for u1, u2 in pairs:
        a, b = point(u1)[1], point(u2)[1]
        rows.append(kron(b.row(), a.row()) if convention == HARTLEY_MUNDY else kron(a.row(), b.row()))
    if not rows:
        raise ShapeError("a design matrix needs at least one correspondence")
    return vstack(rows)


def _design(correspondences, n_views: int, covariant: tuple) -> Matrix:
    blocks = []
    for corr in correspondences:
        corr = [_item(x) for x in corr]
        if len(corr) != n_views:
            raise ShapeError(f"a correspondence has one item per view ({n_views}), got {len(corr)}")
        blocks.append(kron(*(factor_matrix(it, cov) for it, cov in zip(corr, covariant))))
    if not blocks:
        raise ShapeError("a design matrix needs at least one correspondence")
    return vstack(blocks)


def design_trifocal(correspondences) -> Matrix:
    """Stacked blocks ``kron(f_1, f_2, f_3)`` (columns (i, q, r)); see the module doc."""
    return _design(correspondences, 3, (True, False, False))


def design_quadrifocal(correspondences) -> Matrix:
    """Stacked blocks ``kron(f_1, f_2, f_3, f_4)`` (columns (p, q, r, s)); see the module doc."""
    return _design(correspondences, 4, (False,) * 4)


def _null_line(design: Matrix, what: str):
    basis = design.nullspace()
    if len(basis) != 1:
        raise EstimationError(f"{what}: the design matrix has rank {design.rank()} with {design.ncols} unknowns, so "
                              f"its null space has dimension {len(basis)}, not 1; the tensor is not determined up "
                              "to scale")
    return basis[0]


def estimate_fundamental(pairs, convention: str = HARTLEY_MUNDY) -> Estimate:
    """F up to scale from >= 8 generic exact point pairs (seed 001 §11.1; seed 002 Part II)."""
    D = design_fundamental(pairs, convention)
    v = _null_line(D, "fundamental matrix")
    return Estimate(Matrix._wrap(fmpq_mat(3, 3, list(v))), D, D.rank(), 9)


def estimate_trifocal(correspondences) -> Estimate:
    """T (or G, the same up to scale) from points and lines: 7 generic point triples suffice (rank 26), seed 002
    §5:2.4-5:2.5, seed 001 §11.1."""
    D = design_trifocal(correspondences)
    v = _null_line(D, "trifocal tensor")
    return Estimate(Tensor._raw((3, 3, 3), v), D, D.rank(), 27)


def estimate_quadrifocal(correspondences) -> Estimate:
    """Q (or H) from 6 generic point quadruples (rank 80; seed 001 §11.1, seed 002 §5:3.4)."""
    D = design_quadrifocal(correspondences)
    v = _null_line(D, "quadrifocal tensor")
    return Estimate(Tensor._raw((3, 3, 3, 3), v), D, D.rank(), 81)


# ---------------------------------------------------------------------------------------------------------------
# epipoles and cameras from T (seed 002 §5:2.6)
# ---------------------------------------------------------------------------------------------------------------

def _common_normal(vectors: list, what: str) -> Vector:
    for a in range(len(vectors)):
        for b in range(a + 1, len(vectors)):
            n = vectors[a].cross(vectors[b])
            if not n.is_zero():
                if any(v.dot(n) != 0 for v in vectors):
                    raise EstimationError(f"the {what} null vectors of T_1, T_2, T_3 have no common normal: this is "
                                          "not a trifocal tensor (seed 002 §5:2.6)")
                return n
    raise EstimationError(f"the {what} null vectors of T_1, T_2, T_3 are all parallel; the epipole is not "
                          "determined (degenerate configuration)")


def epipoles_from_trifocal(T) -> tuple:
    """``(e', e'')``, up to scale (returned primitive: coprime integers): the common normal of the left null vectors of ``T_1, T_2, T_3`` (``e' ~ a_4``)
    and of their right null vectors (``e'' ~ b_4``), seed 002 §5:2.6 and §5:2.8 step 5."""
    T = as_tensor(T, shape=(3, 3, 3))
    left, right = [], []
    for i in range(3):
        S = T.matrix(i)
        if S.rank() != 2:
            raise EstimationError(f"slice T_{i + 1} has rank {S.rank()}; a trifocal tensor's slices have rank 2 for "
                                  "cameras with distinct centres (seed 002 §5:2.6)")
        left.append(S.left_nullspace()[0])
        right.append(S.nullspace()[0])
    return _common_normal(left, "left").primitive(), _common_normal(right, "right").primitive()


def retrieval_system(e2, e3) -> tuple:
    """``(H, C)``: (5.4) as ``t = H y`` (27 x 18; y = the 9 entries ``a_j^i`` of M' then the 9 ``b_j^i`` of M'',
    each row-major ``[i, j]``) and the gauge constraints ``C y = 0``, ``a_j^i a_4^i = 0`` (3 x 18), seed 002
    §5:2.6."""
    e2, e3 = as_vector(e2), as_vector(e3)
    Hent = []
    for i in range(3):
        for j in range(3):
            for k in range(3):
                row = [fmpq(0)] * 18
                row[3 * j + i] += e3[k]       # a_i^j = M'[j, i]
                row[9 + 3 * k + i] -= e2[j]   # b_i^k = M''[k, i]
                Hent.extend(row)
    Cent = []
    for j in range(3):
        row = [fmpq(0)] * 18
        for i in range(3):
            row[3 * i + j] = e2[i]
        Cent.extend(row)
    return Matrix._wrap(fmpq_mat(27, 18, Hent)), Matrix._wrap(fmpq_mat(3, 18, Cent))


def cameras_from_trifocal(T, epipoles: tuple | None = None) -> tuple:
    """Cameras ``([I | 0], M', M'')`` whose trifocal tensor (5.4) is exactly ``T``, in the gauge
    ``a_j^i a_4^i = 0`` of seed 002 §5:2.6 (solved exactly from ``[H; C] y = [t; 0]``, which has full column
    rank 18 for a generic T)."""
    T = as_tensor(T, shape=(3, 3, 3))
    e2, e3 = epipoles if epipoles is not None else epipoles_from_trifocal(T)
    H, C = retrieval_system(e2, e3)
    K = vstack([H, C])
    if K.rank() != 18:
        raise EstimationError(f"[H; C] has rank {K.rank()} < 18: the cameras are not determined in the gauge "
                              "a_j . a_4 = 0")
    rhs = Vector._raw(tuple(T.entries()) + (fmpq(0),) * 3)
    from ..errors import InconsistentSystemError

    try:
        y = K.solve(rhs)
    except InconsistentSystemError:
        raise EstimationError("T is not of the form a_i b_4^T - a_4 b_i^T with the given epipoles (5.4)") from None
    M1 = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    M2 = Matrix([[y[3 * i + j] for j in range(3)] + [e2[i]] for i in range(3)])
    M3 = Matrix([[y[9 + 3 * i + j] for j in range(3)] + [e3[i]] for i in range(3)])
    return Camera(M1), Camera(M2), Camera(M3)


def closed_form_512(T, a4, b4, rational: bool = False) -> tuple:
    """The closed form (5.12): ``a_j^i = sum_l (T_j^{il} - a_4^i a_4^k T_j^{kl}) b_4^l``,
    ``b_j^i = -sum_k T_j^{ki} a_4^k``; returns the 3x4 matrices ``(M', M'')`` (columns 4 = a4, b4).

    As printed it is right only when ``|a_4| = |b_4| = 1``.  ``rational=True`` uses the scale-free variant
    ``a_j^i = sum_l (T_j^{il} - a_4^i a_4^k T_j^{kl} / |a_4|^2) b_4^l / |b_4|^2``,
    ``b_j^i = -sum_k T_j^{ki} a_4^k / |a_4|^2`` (no square roots)."""
    T = as_tensor(T, shape=(3, 3, 3))
    a4, b4 = as_vector(a4), as_vector(b4)
    na = a4.dot(a4) if rational else fmpq(1)
    nb = b4.dot(b4) if rational else fmpq(1)
    A = [[fmpq(0)] * 3 for _ in range(3)]
    Bm = [[fmpq(0)] * 3 for _ in range(3)]
    for j in range(3):
        for i in range(3):
            acc = fmpq(0)
            for l in range(3):
                inner = T[j, i, l] - a4[i] * sum((a4[k] * T[j, k, l] for k in range(3)), fmpq(0)) / na
                acc += inner * b4[l]
            A[i][j] = acc / nb
            Bm[i][j] = -sum((T[j, k, i] * a4[k] for k in range(3)), fmpq(0)) / na
    return (Matrix([A[i] + [a4[i]] for i in range(3)]), Matrix([Bm[i] + [b4[i]] for i in range(3)]))


def projective_gauge(cameras_a, cameras_b):
    """``(G, scales)`` with ``P_k G = s_k Q_k`` for every k (P = ``cameras_a``, Q = ``cameras_b``), G an invertible
    4x4 matrix: the two camera sets are equal up to a world homography and per-camera scales.  None if there is
    no such G.  Solved exactly as the null space of the linear system in (G, s)."""
    Ps = [as_camera(P).matrix for P in cameras_a]
    Qs = [as_camera(Q).matrix for Q in cameras_b]
    if len(Ps) != len(Qs):
        raise ShapeError(f"{len(Ps)} cameras against {len(Qs)}")
    m = len(Ps)
    n = 16 + m
    ent = []
    for k, (P, Qm) in enumerate(zip(Ps, Qs)):
        for r in range(3):
            for c in range(4):
                row = [fmpq(0)] * n
                for a in range(4):
                    row[4 * a + c] = P[r, a]      # (P G)[r, c] = sum_a P[r, a] G[a, c]
                row[16 + k] = -Qm[r, c]
                ent.extend(row)
    Msys = Matrix._wrap(fmpq_mat(12 * m, n, ent))
    basis = Msys.nullspace()
    candidates = list(basis)
    if len(basis) > 1:  # a few deterministic combinations; a generic one is invertible if any element is
        for t in range(1, 4):
            v = basis[0] * 0
            for k, b in enumerate(basis):
                v = v + b * fmpq((k + 1) ** t + t)
            candidates.append(v)
    for v in candidates:
        G = Matrix([[v[4 * a + c] for c in range(4)] for a in range(4)])
        s = [v[16 + k] for k in range(m)]
        if G.det() != 0 and all(x != 0 for x in s):
            return G, s
    return None
