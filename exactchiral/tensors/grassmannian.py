"""The joint image Grassmannian of seed 001 (Triggs) §5, the source of every Triggs-convention matching tensor.

Joint indices are 0-based: ``alpha = 3 * i + A`` for coordinate ``A`` (0, 1, 2) of image ``i`` (0-based; the paper
numbers images 1..m and coordinates 0..2).  With ``P^alpha_a`` the 3m x 4 joint projection matrix,

    I^{alpha_0 alpha_1 alpha_2 alpha_3} = (1/4!) P^{alpha_0}_{a_0} .. P^{alpha_3}_{a_3} eps^{a_0 a_1 a_2 a_3}
                                        = det[row alpha_0; row alpha_1; row alpha_2; row alpha_3] / 24,

antisymmetric in its indices (seed 001 §5; the 1/4! is the paper's).  It has C(3m, 4) independent components.
"""

from __future__ import annotations

from itertools import combinations

from flint import fmpq

from ..errors import ShapeError
from .epsilon import det_rows, stacked_rows

__all__ = ["joint_index", "grassmannian_component", "joint_image_grassmannian", "GRASSMANN_SCALE"]

#: the 1/(d+1)! = 1/24 of seed 001 §5
GRASSMANN_SCALE = fmpq(1, 24)


def joint_index(image: int, coordinate: int) -> int:
    """``3 * image + coordinate`` (both 0-based)."""
    if coordinate not in (0, 1, 2):
        raise ShapeError(f"an image coordinate index is 0, 1 or 2, got {coordinate!r}")
    return 3 * image + coordinate


def grassmannian_component(rows, alphas) -> fmpq:
    """``I^{alphas}`` from the joint rows (a list from :func:`~exactchiral.tensors.epsilon.stacked_rows`), for
    any 4 joint indices in any order (0 when two coincide)."""
    alphas = tuple(alphas)
    if len(alphas) != 4:
        raise ShapeError(f"I has 4 indices (d + 1 = 4), got {len(alphas)}")
    if len(set(alphas)) < 4:
        return fmpq(0)
    return det_rows([rows[a] for a in alphas]) * GRASSMANN_SCALE


def joint_image_grassmannian(cameras) -> dict:
    """All C(3m, 4) independent components ``{(a, b, c, d): I^{abcd}}``, a < b < c < d (seed 001 §5)."""
    rows = stacked_rows(cameras)
    return {ix: grassmannian_component(rows, ix) for ix in combinations(range(len(rows)), 4)}
