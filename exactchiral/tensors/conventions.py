"""The two papers' conventions for matching tensors, by name, and the exact conversions between them.

``"hartley-mundy"`` (seed 002 Part V; images and coordinates numbered from 1, arrays here 0-based):

* fundamental matrix ``F[j, i] = F_{ji} = (-1)^{i+j} det[~a^i; ~b^j]`` (5.19): **rows = view 2 (B), columns =
  view 1 (A)**, ``u'^T F u = 0`` (5.18) with ``u`` in view 1;
* trifocal tensor ``T[i, q, r] = T_i^{qr} = (-1)^{i+1} det[~a^i; b^q; c^r]`` (5.30): **axis 0 = the covariant
  index, of view 1 (A, the camera that contributes two rows)**, axis 1 = view 2 (B), axis 2 = view 3 (C);
* quadrifocal tensor ``Q[p, q, r, s] = det[a^p; b^q; c^r; d^s]`` (5.40), one contravariant index per view;
* epipole of A in B: ``B c_A`` with ``c_A`` the Cramer's-rule centre of A (``c_4 = det G``), which is the 4th
  column ``a_4`` of B when ``A = [I | 0]`` (the normal form of §5:2.2).

``"triggs"`` (seed 001 §5, §7; coordinates numbered from 0), everything read off ``I = det / 24``:

* ``F[A1, A2] = (1/4) eps_{A1 B1 C1} eps_{A2 B2 C2} I^{B1 C1 B2 C2}`` (§7.1): **rows = image 1, columns = image 2**,
  ``x_1^T F x_2 = 0``;
* ``G[A1, A2, A3] = (1/2) eps_{A1 B1 C1} I^{B1 C1 A2 A3}`` (§7.2): axis 0 = the covariant index, of image 1;
* ``H[A1, A2, A3, A4] = I^{A1 A2 A3 A4}`` (§7.3);
* epipole ``e_i^{A_j} = (1/3!) eps_{A_i B_i C_i} I^{A_j A_i B_i C_i}`` (§7.9, "stated"); Tables 1-2 of §9-10 are
  consistent with the opposite sign (the catalogue's ``\\hat e``), available as ``"triggs-table"`` for epipoles.

The exact relations (tested, not assumed): ``F_triggs = F_hm^T / 24``, ``G = T / 24``, ``H = Q / 24``,
``e_triggs = -e_hm / 24``, ``e_triggs-table = e_hm / 24``.
"""

from __future__ import annotations

from flint import fmpq

from ..errors import InputError
from ..numbers import as_matrix, as_vector
from .tensor import as_tensor

__all__ = ["HARTLEY_MUNDY", "TRIGGS", "TRIGGS_TABLE", "CONVENTIONS", "ConventionError", "check_convention", "convert_fundamental",
           "convert_trifocal", "convert_quadrifocal", "convert_epipole"]

HARTLEY_MUNDY = "hartley-mundy"
TRIGGS = "triggs"
TRIGGS_TABLE = "triggs-table"
CONVENTIONS = (HARTLEY_MUNDY, TRIGGS)


class ConventionError(InputError):
    """An unknown convention name."""


def check_convention(name: str, allowed=CONVENTIONS) -> str:
    if name not in allowed:
        raise ConventionError(f"unknown convention {name!r}; expected one of {tuple(allowed)}")
    return name


_S = fmpq(1, 24)


def convert_fundamental(F, frm: str, to: str):
    """Convert a fundamental matrix of the same camera pair between conventions (``F_triggs = F_hm^T / 24``)."""
    check_convention(frm), check_convention(to)
    F = as_matrix(F, shape=(3, 3))
    if frm == to:
        return F
    return F.T * _S if frm == HARTLEY_MUNDY else F.T * 24


def convert_trifocal(T, frm: str, to: str):
    """Convert a trifocal tensor (same layout in both papers; ``G = T / 24``)."""
    check_convention(frm), check_convention(to)
    T = as_tensor(T, shape=(3, 3, 3))
    if frm == to:
        return T
    return T * _S if frm == HARTLEY_MUNDY else T * 24


def convert_quadrifocal(Q, frm: str, to: str):
    """Convert a quadrifocal tensor (``H = Q / 24``)."""
    check_convention(frm), check_convention(to)
    Q = as_tensor(Q, shape=(3, 3, 3, 3))
    if frm == to:
        return Q
    return Q * _S if frm == HARTLEY_MUNDY else Q * 24


_EPI = {HARTLEY_MUNDY: fmpq(1), TRIGGS: fmpq(-1, 24), TRIGGS_TABLE: fmpq(1, 24)}


def convert_epipole(e, frm: str, to: str):
    """Convert an epipole (``e_triggs = -e_hm / 24``; ``e_triggs-table = e_hm / 24``)."""
    allowed = (HARTLEY_MUNDY, TRIGGS, TRIGGS_TABLE)
    check_convention(frm, allowed), check_convention(to, allowed)
    return as_vector(e) * (_EPI[to] / _EPI[frm])
