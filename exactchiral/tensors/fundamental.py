"""Epipoles and the fundamental matrix from two cameras, by each paper's determinant recipe.

``fundamental_matrix(A, B, convention)``:

* ``"hartley-mundy"`` — seed 002 (5.19): ``F[j, i] = (-1)^{i+j} det[~a^i; ~b^j]`` (``~a^i`` = A without row i, two
  rows in their order).  Rows index view 2 (B), columns view 1 (A): ``u'^T F u = 0`` (5.18), u in A, u' in B.
  ``fundamental_hm_520`` is the epsilon form (5.20), equal entry by entry.
* ``"triggs"`` — seed 001 §7.1: ``F[A1, A2] = (1/4) eps_{A1 B1 C1} eps_{A2 B2 C2} I^{B1 C1 B2 C2}`` with
  ``I = det / 24`` (§5).  Rows index image 1 (A), columns image 2 (B): ``x_1^T F x_2 = 0``.

``epipole(image=B, of=A, convention)`` is the image in B of the centre of A (see :mod:`.conventions` for the signs).
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat

from ..errors import CameraError
from ..numbers import Matrix, Vector
from ..geometry import as_camera
from .conventions import HARTLEY_MUNDY, TRIGGS, TRIGGS_TABLE, check_convention
from .epsilon import camera_rows, det_rows, levi_civita, row_without
from .grassmannian import grassmannian_component

__all__ = ["fundamental_matrix", "fundamental_hm_519", "fundamental_hm_520", "fundamental_triggs", "epipole"]


def fundamental_hm_519(A, B) -> Matrix:
    """seed 002 (5.19): ``F_{ji} = (-1)^{i+j} det[~a^i; ~b^j]`` (0-based i, j have the same parity)."""
    a, b = camera_rows(A), camera_rows(B)
    ent = []
    for j in range(3):
        for i in range(3):
            d = det_rows(row_without(a, i) + row_without(b, j))
            ent.append(d if (i + j) % 2 == 0 else -d)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


def fundamental_hm_520(A, B) -> Matrix:
    """seed 002 (5.20): ``F_{ji} = (1/4) eps_{ipq} eps_{jrs} det[a^p; a^q; b^r; b^s]``, summed literally."""
    a, b = camera_rows(A), camera_rows(B)
    ent = []
    for j in range(3):
        for i in range(3):
            acc = fmpq(0)
            for p in range(3):
                for q in range(3):
                    e1 = levi_civita(i, p, q)
                    if not e1:
                        continue
                    for r in range(3):
                        for s in range(3):
                            e2 = levi_civita(j, r, s)
                            if e2:
                                acc += e1 * e2 * det_rows([a[p], a[q], b[r], b[s]])
            ent.append(acc / 4)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


def fundamental_triggs(A, B) -> Matrix:
    """seed 001 §7.1: ``F_{A1 A2} = (1/4) eps_{A1 B1 C1} eps_{A2 B2 C2} I^{B1 C1 B2 C2}``, summed literally."""
    rows = list(camera_rows(A)) + list(camera_rows(B))
    ent = []
    for A1 in range(3):
        for A2 in range(3):
            acc = fmpq(0)
            for B1 in range(3):
                for C1 in range(3):
                    e1 = levi_civita(A1, B1, C1)
                    if not e1:
                        continue
                    for B2 in range(3):
                        for C2 in range(3):
                            e2 = levi_civita(A2, B2, C2)
                            if e2:
                                acc += e1 * e2 * grassmannian_component(rows, (B1, C1, 3 + B2, 3 + C2))
            ent.append(acc / 4)
    return Matrix._wrap(fmpq_mat(3, 3, ent))


def fundamental_matrix(A, B, convention: str = HARTLEY_MUNDY) -> Matrix:
    """The fundamental matrix of cameras A (view 1) and B (view 2).

    ``"hartley-mundy"``: (5.19), satisfies ``u_B^T F u_A = 0``.  ``"triggs"``: §7.1, satisfies
    ``x_A^T F x_B = 0``.  Both vanish identically when the centres coincide (every 4x4 minor is 0).
    """
    check_convention(convention)
    return fundamental_hm_519(A, B) if convention == HARTLEY_MUNDY else fundamental_triggs(A, B)


def epipole(*, image, of, convention: str = HARTLEY_MUNDY) -> Vector:
    """The epipole in the image of camera ``image`` = B: the image of the centre of camera ``of`` = A, in the
    tensor conventions (keyword-only, as :func:`exactchiral.geometry.epipole`, which this extends).

    * ``"hartley-mundy"``: ``B c_A`` with ``c_A`` the Cramer's-rule centre (``c_4 = det G_A``) — exactly
      ``geometry.epipole(image=B, of=A, centre="cramer")``, the VGG convention e_2 = P_2 C_1; for
      ``A = [I | 0]`` it is the 4th column of B, the ``a_4`` of seed 002 §5:2.2.
    * ``"triggs"``: ``e_A^{(B)} = (1/3!) eps_{ABC} I^{A_B A B C} = det[B^{row}; A] / 24`` (seed 001 §7.9, the
      stated sign), which is ``-B c_A / 24``.
    * ``"triggs-table"``: the opposite sign, ``det[A; B^{row}] / 24`` (consistent with seed 001 Tables 1-2).

    Raises :class:`~exactchiral.errors.CameraError` if the centres coincide (the epipole is then 0).
    """
    check_convention(convention, (HARTLEY_MUNDY, TRIGGS, TRIGGS_TABLE))
    A, B = as_camera(of), as_camera(image)
    if convention == TRIGGS:
        rows = list(camera_rows(B)) + list(camera_rows(A))
        acc = []
        for Aj in range(3):
            s = fmpq(0)
            for Ai in range(3):
                for Bi in range(3):
                    for Ci in range(3):
                        e = levi_civita(Ai, Bi, Ci)
                        if e:
                            s += e * grassmannian_component(rows, (Aj, 3 + Ai, 3 + Bi, 3 + Ci))
            acc.append(s / 6)
        e = Vector._raw(tuple(acc))
    else:
        e = B.matrix @ A.cramer_center
        if convention == TRIGGS_TABLE:
            e = e / 24
    if e.is_zero():
        raise CameraError("the two cameras have the same centre, so the epipole is zero (seed 002 §5:2.2 assumes "
                          "no two cameras are located at the same point)")
    return e
