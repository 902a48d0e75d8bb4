"""exactchiral: an exact verifier for multiview geometry and chirality.

Layers (each imports only the ones above it): numbers, cones, geometry, tensors, chirality, claims, and the
user-facing search / strategies / io / cli.  See the README for a tour.
"""

__version__ = "0.1.0"

from .errors import ExactChiralError  # noqa: E402,F401
from .numbers import Matrix, Vector, to_rational  # noqa: E402,F401
from .geometry import Arrangement, Camera  # noqa: E402,F401
