"""A conjecture to search: "any three finite cameras face a common point" (their chiral domain D_A is nonempty).

It is false (seed 000 §3: the chiral domain of an arrangement can be empty, e.g. two cameras facing away from each
other on "train tracks"), and ``exactchiral search examples/conjectures/three_cameras.py:face_a_common_point``
finds a counterexample in a few tries.  The same function runs as a hypothesis property test through
``exactchiral.strategies.conjectures`` (see tests/test_search_claims.py).
"""

from exactchiral import generate as gen
from exactchiral.chirality.domain import nonempty


def face_a_common_point(src):
    """Any three finite cameras face a common point (D_A is nonempty)."""
    arr = gen.arrangement(src, m=3, kind="generic", height=3)
    return {"cameras": [A.matrix for A in arr]}, nonempty(arr).nonempty
