"""Seed 002 (Hartley & Mundy) Part IV, one module per section of the report: :mod:`.section4_2` (cheirality),
:mod:`.section4_3` (quasi-affine maps), :mod:`.section4_4` (realizations, §4:4.1-4:4.2), :mod:`.section4_5` (Theorem
4.16), :mod:`.section4_6` (orientation), :mod:`.section4_7` (the cheiral inequalities, §4:7.1), :mod:`.section4_8`
(visibility), :mod:`.section4_9` (orientation of a reconstruction), :mod:`.section4_10` (cheiral sequences) and
:mod:`.section4_11` (the experiments); shared pieces in :mod:`._common`.  Their public names (and the shared
examples) are re-exported here, so that Part IV can be addressed as one namespace
(``from exactchiral.claims.hartley_mundy import part4``)."""


from ._common import *  # noqa: F401,F403
from ._common import _cube, _example, _map_between  # noqa: F401
from .section4_2 import *  # noqa: F401,F403
from .section4_3 import *  # noqa: F401,F403
from .section4_4 import *  # noqa: F401,F403
from .section4_5 import *  # noqa: F401,F403
from .section4_6 import *  # noqa: F401,F403
from .section4_7 import *  # noqa: F401,F403
from .section4_8 import *  # noqa: F401,F403
from .section4_9 import *  # noqa: F401,F403
from .section4_10 import *  # noqa: F401,F403
from .section4_11 import *  # noqa: F401,F403
