"""Seed 002 (Hartley & Mundy) §4:11: the experimental result that the cheiral sequences computed from either pair
of views agree (on synthetic three-view scenes: the report's images are not available)."""

from __future__ import annotations

from ..._shapes import checks_under
from ...base import Outcome
from ._common import S411, _src
from ._common import per_instance
from .section4_10 import gen_experiment, sequences_agree, sequences_from_views


@per_instance
def _views_12_and_23(inst) -> list:
    return sequences_from_views(inst, ((0, 1), (1, 2)))


def some_set_nondegenerate(inst) -> bool:
    """At least one of the instance's 6-point sets is in the algorithm's setting for both view pairs."""
    return any(r is not None for r in _views_12_and_23(inst))


@checks_under("hartley-mundy/section-4.11/view-pairs-agree", _src(S411, "experimental results"), "text claim",
              generate=gen_experiment, hypothesis=some_set_nondegenerate, default_instances=6)
def check_view_pairs(inst) -> Outcome:
    """The cheiral sequences computed from the first and from the second pair of views agree.

    §4:11: 'these invariant values were the same whether computed using the first pair of views or the second
    pair' (Thm 4.13 + Thm 4.24), on a synthetic three-view scene (the report's images are not available), for every
    non-degenerate 6-point set."""
    return sequences_agree(inst, _views_12_and_23(inst), ("views 1-2", "views 2-3"))
