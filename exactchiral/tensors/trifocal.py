"""The trifocal tensor from three cameras, by each paper's recipe.

Layout in both conventions: ``T[i, q, r]``, **axis 0 = the covariant index of view 1 (camera A, the one that
contributes two rows)**, axis 1 = view 2 (B), axis 2 = view 3 (C).  ``T.matrix(i)`` is the slice ``T_i`` (rows q,
columns r) of seed 002 §5:2.6.

* ``"hartley-mundy"``: (5.30) ``T_i^{qr} = (-1)^{i+1} det[~a^i; b^q; c^r]``; equal to (5.28)
  ``(1/2) eps_{ilm} det[a^l; a^m; b^q; c^r]`` and, for ``A = [I | 0]``, to (5.31) ``b_i^q c_4^r - b_4^q c_i^r``
  (= (5.4) with ``a -> b``, ``b -> c``).  Satisfies (5.29) ``u^i u'^j u''^k eps_{jqx} eps_{kry} T_i^{qr} = 0_{xy}``.
* ``"triggs"``: §7.2 ``G_{A1}^{A2 A3} = (1/2) eps_{A1 B1 C1} I^{B1 C1 A2 A3}`` (``I = det / 24``); satisfies
  ``[x_2]_x [G x_1] [x_3]_x = 0``.  Equals ``T / 24``.

Swapping views 2 and 3 transposes and negates: ``T(A, C, B)[i, r, q] = -T(A, B, C)[i, q, r]``.
"""

from __future__ import annotations

from flint import fmpq

from .conventions import HARTLEY_MUNDY, check_convention
from .epsilon import camera_rows, det_rows, levi_civita, row_without
from .grassmannian import grassmannian_component
from .tensor import Tensor

__all__ = ["trifocal_tensor", "trifocal_hm_530", "trifocal_hm_528", "trifocal_normal_form", "trifocal_triggs", "trifocal_slices"]


def trifocal_hm_530(A, B, C) -> Tensor:
    """seed 002 (5.30): ``T_i^{qr} = (-1)^{i+1} det[~a^i; b^q; c^r]`` (1-based i; 0-based sign ``(-1)^i``)."""
    a, b, c = camera_rows(A), camera_rows(B), camera_rows(C)
    ent = []
    for i in range(3):
        rest = row_without(a, i)
        for q in range(3):
            for r in range(3):
                d = det_rows(rest + [b[q], c[r]])
                ent.append(d if i % 2 == 0 else -d)
    return Tensor._raw((3, 3, 3), ent)


def trifocal_hm_528(A, B, C) -> Tensor:
    """seed 002 (5.28): ``T_i^{qr} = (1/2) eps_{ilm} det[a^l; a^m; b^q; c^r]``, summed literally."""
    a, b, c = camera_rows(A), camera_rows(B), camera_rows(C)
    ent = []
    for i in range(3):
        for q in range(3):
            for r in range(3):
                acc = fmpq(0)
                for l in range(3):
                    for m in range(3):
                        e = levi_civita(i, l, m)
                        if e:
                            acc += e * det_rows([a[l], a[m], b[q], c[r]])
                ent.append(acc / 2)
    return Tensor._raw((3, 3, 3), ent)


def trifocal_normal_form(B, C) -> Tensor:
    """seed 002 (5.31) / (5.4): the trifocal tensor of ``([I | 0], B, C)``, ``T_i^{qr} = b_i^q c_4^r - b_4^q c_i^r``
    (``b_i`` = column i of B, ``b_4`` its last column)."""
    b, c = camera_rows(B), camera_rows(C)
    ent = [b[q][i] * c[r][3] - b[q][3] * c[r][i] for i in range(3) for q in range(3) for r in range(3)]
    return Tensor._raw((3, 3, 3), ent)


def trifocal_triggs(A, B, C) -> Tensor:
    """seed 001 §7.2: ``G_{A1}^{A2 A3} = (1/2) eps_{A1 B1 C1} I^{B1 C1 A2 A3}``, summed literally."""
    rows = list(camera_rows(A)) + list(camera_rows(B)) + list(camera_rows(C))
    ent = []
    for A1 in range(3):
        for A2 in range(3):
            for A3 in range(3):
                acc = fmpq(0)
                for B1 in range(3):
                    for C1 in range(3):
                        e = levi_civita(A1, B1, C1)
                        if e:
                            acc += e * grassmannian_component(rows, (B1, C1, 3 + A2, 6 + A3))
                ent.append(acc / 2)
    return Tensor._raw((3, 3, 3), ent)


def trifocal_tensor(A, B, C, convention: str = HARTLEY_MUNDY) -> Tensor:
    """The trifocal tensor of (A, B, C) with A the distinguished view (axis 0, covariant); see the module doc."""
    check_convention(convention)
    return trifocal_hm_530(A, B, C) if convention == HARTLEY_MUNDY else trifocal_triggs(A, B, C)


def trifocal_slices(T) -> list:
    """``[T_1, T_2, T_3]``: the three 3x3 slices (rows = view 2, columns = view 3), seed 002 §5:2.6."""
    return [T.matrix(i) for i in range(3)]
