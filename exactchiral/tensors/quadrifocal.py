"""The quadrifocal tensor from four cameras (one contravariant index per view; no distinguished view).

* ``"hartley-mundy"``: seed 002 (5.40) ``Q^{pqrs} = det[a^p; b^q; c^r; d^s]``; satisfies (5.39)
  ``u^i u'^j u''^k u'''^l eps_{ipw} eps_{jqx} eps_{kry} eps_{lsz} Q^{pqrs} = 0_{wxyz}``.
* ``"triggs"``: seed 001 §7.3 ``H^{A1 A2 A3 A4} = I^{A1 A2 A3 A4} = det / 24``.

Axis k is view k (0-based).  Permuting the views permutes the axes and multiplies by the sign of the permutation.
"""

from __future__ import annotations

from .conventions import HARTLEY_MUNDY, check_convention
from .epsilon import camera_rows, det_rows
from .grassmannian import grassmannian_component
from .tensor import Tensor

__all__ = ["quadrifocal_tensor", "quadrifocal_hm_540", "quadrifocal_triggs"]


def quadrifocal_hm_540(A, B, C, D) -> Tensor:
    """seed 002 (5.40): ``Q^{pqrs} = det[a^p; b^q; c^r; d^s]``."""
    a, b, c, d = (camera_rows(P) for P in (A, B, C, D))
    ent = [det_rows([a[p], b[q], c[r], d[s]]) for p in range(3) for q in range(3) for r in range(3)
           for s in range(3)]
    return Tensor._raw((3, 3, 3, 3), ent)


def quadrifocal_triggs(A, B, C, D) -> Tensor:
    """seed 001 §7.3: ``H^{A1 A2 A3 A4} = I^{A1 A2 A3 A4}`` (joint indices A1, 3 + A2, 6 + A3, 9 + A4)."""
    rows = [r for P in (A, B, C, D) for r in camera_rows(P)]
    ent = [grassmannian_component(rows, (p, 3 + q, 6 + r, 9 + s)) for p in range(3) for q in range(3)
           for r in range(3) for s in range(3)]
    return Tensor._raw((3, 3, 3, 3), ent)


def quadrifocal_tensor(A, B, C, D, convention: str = HARTLEY_MUNDY) -> Tensor:
    """The quadrifocal tensor of (A, B, C, D); see the module doc for the convention."""
    check_convention(convention)
    return quadrifocal_hm_540(A, B, C, D) if convention == HARTLEY_MUNDY else quadrifocal_triggs(A, B, C, D)
