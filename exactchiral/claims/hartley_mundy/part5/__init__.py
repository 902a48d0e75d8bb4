"""Seed 002 (Hartley & Mundy) Part V, one module per section: :mod:`.section5_2` (the trifocal tensor from
normalised cameras: transfer, the depth (5.7), camera retrieval) and :mod:`.section5_3` (the trilinear and
quadrilinear relations and their counts).  Their public names are re-exported here, so that Part V can be
addressed as one namespace (``from exactchiral.claims.hartley_mundy import part5``)."""

from .section5_2 import *  # noqa: F401,F403
from .section5_3 import *  # noqa: F401,F403
