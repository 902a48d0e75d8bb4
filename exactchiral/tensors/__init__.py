"""The tensors layer: epsilon tensors, the joint image Grassmannian, matching tensors (epipoles, F, trifocal,
quadrifocal) in the conventions of seed 002 (Hartley & Mundy, Part V) and seed 001 (Triggs, §7), their matching
constraints, and their exact linear estimation.

Tensors are :class:`~exactchiral.tensors.tensor.Tensor` objects (exact, 0-based indices, C-order flat storage);
fundamental matrices are :class:`~exactchiral.numbers.Matrix`.  Conventions are chosen by name,
``convention="hartley-mundy"`` (default) or ``"triggs"``: see :mod:`exactchiral.tensors.conventions`.
"""

from .conventions import (CONVENTIONS, HARTLEY_MUNDY, TRIGGS, TRIGGS_TABLE, ConventionError, convert_epipole,
                          convert_fundamental, convert_quadrifocal, convert_trifocal)
from .epsilon import all_maximal_minors, epsilon, is_generic, levi_civita, signed_minor, skew
from .fundamental import epipole, fundamental_matrix
from .grassmannian import joint_image_grassmannian
from .matching import all_matching_tensors
from .quadrifocal import quadrifocal_tensor
from .tensor import Tensor, as_tensor
from .trifocal import trifocal_tensor

__all__ = ["CONVENTIONS", "HARTLEY_MUNDY", "TRIGGS", "TRIGGS_TABLE", "ConventionError", "Tensor", "all_matching_tensors",
           "all_maximal_minors", "as_tensor", "convert_epipole", "convert_fundamental", "convert_quadrifocal",
           "convert_trifocal", "epipole", "epsilon", "fundamental_matrix", "is_generic", "joint_image_grassmannian",
           "levi_civita", "quadrifocal_tensor", "signed_minor", "skew", "trifocal_tensor"]
