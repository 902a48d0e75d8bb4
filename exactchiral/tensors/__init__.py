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

# seed 001 (Triggs) beyond §7: exterior algebra, the joint image Grassmannian, Table 1, reconstruction equations
from .exterior import (AntisymmetricTensor, antisymmetrize, dual_grassmann_coordinates, dual_grassmann_relation,
                       grassmann_coordinates, grassmann_relation, grassmann_relations, hodge_dual, hodge_inverse,
                       in_span, is_simple, simple_factors, simplicity_certificate, symmetrize, wedge)
from .joint_image import (JointImage, degrees_of_freedom, grassmannian_dimension, grassmannian_from_tensors,
                          jacobian_rank, joint_projection, tensors_from_grassmannian)
from .reconstruction_equations import (basic_reconstruction_matrix, joint_image_system, reconstruct,
                                       reconstruct_in_joint_image, reduced_reconstruction_matrix)
from . import grassmann_identities

__all__ += ["AntisymmetricTensor", "antisymmetrize", "dual_grassmann_coordinates", "dual_grassmann_relation",
            "grassmann_coordinates", "grassmann_relation", "grassmann_relations", "hodge_dual", "hodge_inverse",
            "in_span", "is_simple", "simple_factors", "simplicity_certificate", "symmetrize", "wedge", "JointImage",
            "degrees_of_freedom", "grassmannian_dimension", "grassmannian_from_tensors", "jacobian_rank",
            "joint_projection", "tensors_from_grassmannian", "basic_reconstruction_matrix", "joint_image_system",
            "reconstruct", "reconstruct_in_joint_image", "reduced_reconstruction_matrix", "grassmann_identities"]
