"""Lines and k-subspaces across images (seed 001, Triggs §7.4, §7.5, §8).

* an image line ``l_{A_i}`` pulls back to the world plane ``l_{A_i} P^{A_i}_a`` (:func:`pulled_back_plane`);
* two views: the 3D line ``l_{ab} = l_{A_1} l_{A_2} P^{A_1}_{[a} P^{A_2}_{b]}`` (covariant, the wedge of the two
  planes) or ``l^{ab} = l_{A_1} l_{A_2} P^{A_1}_c P^{A_2}_d eps^{abcd}`` (contravariant), :func:`line_from_two_views`;
* m views correspond iff the m x 4 plane matrix has rank 2 (:func:`lines_correspond`), i.e. every
  ``l_{A_1} l_{A_2} l_{A_3} I^{alpha A_1 A_2 A_3}`` vanishes (:func:`line_constraints`);
* line transfer into image 3 by projecting and dualising the two-view line (:func:`projected_line_transfer`);
* k-subspaces (§7.5): the covariant constraint ``x_{..} .. x_{..} I^{alpha_1..alpha_k A_i..B_k}`` with chosen
  contracted indices (:func:`subspace_constraint`).
"""

from __future__ import annotations

from itertools import product

from flint import fmpq

from ..numbers import Matrix, Vector, as_vector
from .epsilon import levi_civita
from .exterior import AntisymmetricTensor, grassmann_coordinates, wedge
from .joint_image import JointImage, camera_matrix

__all__ = ["pulled_back_plane", "line_plane_matrix", "lines_correspond", "line_from_two_views", "line_constraints",
           "projected_line_transfer", "subspace_constraint", "image_point_dual"]


def pulled_back_plane(P, l) -> Vector:
    """``l_A P^A_a``."""
    return camera_matrix(P).T @ as_vector(l)


def line_plane_matrix(cameras, lines) -> Matrix:
    return Matrix.from_rows([pulled_back_plane(P, l) for P, l in zip(cameras, lines)])


def lines_correspond(cameras, lines) -> bool:
    """§7.4: the lines come from one 3D line iff the plane matrix has rank 2 (a 2D space of solutions)."""
    return line_plane_matrix(cameras, lines).rank() == 2


def line_from_two_views(P1, l1, P2, l2, covariant: bool = True) -> AntisymmetricTensor:
    """§7.4/§8: ``l_{ab} = l_{A1} l_{A2} P^{A1}_{[a} P^{A2}_{b]}`` (covariant) or
    ``l^{ab} = l_{A1} l_{A2} P^{A1}_c P^{A2}_d eps^{abcd}`` (contravariant)."""
    p1, p2 = pulled_back_plane(P1, l1), pulled_back_plane(P2, l2)
    cov = wedge(AntisymmetricTensor._raw(4, 1, {(i,): a for i, a in enumerate(p1)}, True),
                AntisymmetricTensor._raw(4, 1, {(i,): a for i, a in enumerate(p2)}, True))
    if covariant:
        return cov
    comps = {}
    for a in range(4):
        for b in range(a + 1, 4):
            s = fmpq(0)
            for c in range(4):
                for d in range(4):
                    e = levi_civita(a, b, c, d)
                    if e:
                        s += e * p1[c] * p2[d]
            comps[a, b] = s
    return AntisymmetricTensor(4, 2, comps)


def line_constraints(J: JointImage, images, lines) -> Vector:
    """§7.4: ``l_{A_i} l_{A_j} l_{A_k} I^{alpha A_i A_j A_k}`` for every joint index alpha (a D+m vector)."""
    i, j, k = images
    l1, l2, l3 = (as_vector(l) for l in lines)
    out = []
    for al in range(J.n):
        s = fmpq(0)
        for A, B, C in product(range(3), repeat=3):
            x = l1[A] * l2[B] * l3[C]
            if x != 0:
                s += x * J.component(al, (i, A), (j, B), (k, C))
        out.append(s)
    return Vector(out)


def projected_line_transfer(P1, l1, P2, l2, P3) -> Vector:
    """§8: ``l_{A3} ~ l_{A1} l_{A2} eps_{A3 B3 C3} P^{B3}_a P^{C3}_b P^{A1}_c P^{A2}_d eps^{abcd}`` (the two-view
    line projected into image 3 and dualised), summed literally."""
    M3 = camera_matrix(P3)
    p1, p2 = pulled_back_plane(P1, l1), pulled_back_plane(P2, l2)
    out = []
    for A3 in range(3):
        s = fmpq(0)
        for B3, C3 in product(range(3), repeat=2):
            e3 = levi_civita(A3, B3, C3)
            if not e3:
                continue
            for a, b, c, d in product(range(4), repeat=4):
                e = levi_civita(a, b, c, d)
                if e:
                    s += e3 * e * M3[B3, a] * M3[C3, b] * p1[c] * p2[d]
        out.append(s)
    return Vector(out)


def image_point_dual(x) -> AntisymmetricTensor:
    """A 2D image point as the covariant 2-index Grassmann tensor ``x_{AB} = eps_{ABC} x^C`` (a 0-subspace has
    D_i - k = 2 covariant indices, §7.5)."""
    x = as_vector(x)
    return AntisymmetricTensor(3, 2, {(A, B): sum((levi_civita(A, B, C) * x[C] for C in range(3)), fmpq(0))
                                      for A in range(3) for B in range(A + 1, 3)}, covariant=True)


def subspace_constraint(J: JointImage, items, k: int) -> dict:
    """§7.5: ``0 = x_{A_i..B_i C_i..E_i} .. x_{A_l..B_l C_l..E_l} I^{alpha_1..alpha_k A_i..B_i .. A_l..B_l}``.
    ``items`` = [(image, covariant image tensor (AntisymmetricTensor on 3 coordinates), number of its leading
    indices contracted with I)]; the contracted numbers must add up to d + 1 - k.  Returns ``{(alphas, remaining
    image indices): value}``."""
    total = sum(c for _, _, c in items)
    if total != J.d + 1 - k:
        raise ValueError(f"contract d + 1 - k = {J.d + 1 - k} indices, got {total}")
    out = {}
    free_sizes = [T.k - c for _, T, c in items]
    for alphas in product(range(J.n), repeat=k):
        for rest in product(*(product(range(3), repeat=f) for f in free_sizes)):
            s = fmpq(0)
            for con in product(*(product(range(3), repeat=c) for _, _, c in items)):
                w = fmpq(1)
                for (i, T, c), ci, ri in zip(items, con, rest):
                    w *= T[tuple(ci) + tuple(ri)]
                    if w == 0:
                        break
                if w == 0:
                    continue
                idx = list(alphas) + [J.alpha(i, A) for (i, _, _), ci in zip(items, con) for A in ci]
                s += w * J.I[tuple(idx)]
            out[tuple(alphas), tuple(rest)] = s
    return out
