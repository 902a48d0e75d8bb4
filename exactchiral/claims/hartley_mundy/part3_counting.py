"""Seed 002 Part III §3:1: the counting bound (3.1), the configurations it lists, and the actual numbers of
invariants, computed exactly as dim(configuration) - rank(orbit Jacobian) at random rational configurations
(:mod:`exactchiral.invariants.counting`).

A rank at one rational configuration is a lower bound for the generic rank, and the rank is at most 15 (the
scalars act trivially), so a rank of 15 proves the generic count; for four lines the upper bound 14 comes from the
isotropy (the claim ``hartley-mundy/section-3.1.2/isotropy``).
"""

from __future__ import annotations

from ...invariants.counting import SEED_TABLE, invariant_count, lower_bound, minimal_configurations, orbit_rank
from ..base import Outcome, Source, checks
from . import _part3_instances as gi

S31 = "§3:1"

#: the actual numbers the text states: 6 points "three independent" (§3:1.1); 4 points + 1 line "a single
#: invariant" and 3 points + 2 lines "two invariants" (§3:2); 4 lines "two independent invariants" (§3:1.2);
#: 2 points + 3 lines: not stated (None)
STATED_COUNTS = {(6, 0): 3, (4, 1): 1, (3, 2): 2, (2, 3): None, (0, 4): 2}


def _configuration(src, p: int, l: int) -> dict:
    return {"points": gi.points(src, p) if p else [], "lines": gi.skew_lines(src, l) if l else [], "p": p, "l": l}


def gen_any_configuration(src) -> dict:
    return _configuration(src, src.integer(0, 7), src.integer(0, 4))


@checks("hartley-mundy/equation-3.1", Source("002", S31, "(3.1)"), "text claim", generate=gen_any_configuration,
        default_instances=12)
def check_bound(inst) -> Outcome:
    """The number of invariants of a configuration of points and lines in P^3 is at least 3 #points + 4 #lines - 15.

    The exact count dim - rank(orbit Jacobian) at the drawn configuration is compared with (3.1); the count
    at a random configuration is the generic one when the rank is 15 (and a lower bound otherwise)."""
    p, l = inst["p"], inst["l"]
    count = invariant_count(inst["points"], inst["lines"])
    bound = lower_bound(p, l)
    ok = count >= bound
    return Outcome(ok, "" if ok else f"{p} points + {l} lines: {count} invariants < bound {bound}",
                   {"points": p, "lines": l, "count": count, "bound": bound,
                    "orbit_rank": orbit_rank(inst["points"], inst["lines"])})


def check_listed_configurations(_inst) -> Outcome:
    mins = minimal_configurations()
    ok = mins == list(SEED_TABLE)
    return Outcome(ok, "" if ok else f"the minimal configurations with a positive bound are {mins}",
                   {"minimal_configurations": [list(c) for c in mins], "printed": [list(c) for c in SEED_TABLE]})


@checks("hartley-mundy/section-3.1/configurations", Source("002", S31, "text after (3.1)"), "text claim",
        examples={"printed list": {}})
def check_configurations(inst) -> Outcome:
    """By (3.1), invariants exist for 6 points, 4 points + a line, 3 points + 2 lines, 2 points + 3 lines or 4 lines:
    exactly the configurations with a positive bound none of whose sub-configurations has one.

    Enumerate (points, lines) up to (8, 6) with 3p + 4l - 15 > 0 and keep the minimal ones."""
    return check_listed_configurations(inst)


def gen_table_configuration(src) -> dict:
    p, l = src.choice(SEED_TABLE)
    return _configuration(src, p, l)


@checks("hartley-mundy/section-3.1/invariant-counts",
        Source("002", "§3:1, §3:1.1, §3:1.2, §3:2",
            "numbers of invariants"),
        "text claim", generate=gen_table_configuration, default_instances=10)
def check_counts(inst) -> Outcome:
    """The actual numbers of independent invariants: 6 points 3, 4 points + 1 line 1, 3 points + 2 lines 2, 4 lines 2
    (one more than (3.1), because of an isotropy); 2 points + 3 lines is not discussed (its count is 3).

    The exact count at a random configuration of the drawn type equals the stated number (for 2 points +
    3 lines, the computed 3 equals the bound); the orbit rank is 15, or 14 for four lines."""
    p, l = inst["p"], inst["l"]
    count = invariant_count(inst["points"], inst["lines"])
    stated = STATED_COUNTS[(p, l)]
    expect = stated if stated is not None else lower_bound(p, l)
    rank = orbit_rank(inst["points"], inst["lines"])
    ok = count == expect and rank == (14 if (p, l) == (0, 4) else 15)
    return Outcome(ok, "" if ok else f"{p} points + {l} lines: count {count}, expected {expect} (orbit rank {rank})",
                   {"points": p, "lines": l, "count": count, "stated": stated, "orbit_rank": rank})


def gen_planar(src) -> dict:
    return {"points": gi.points(src, 5, dim=3)}


@checks("hartley-mundy/section-3.1.1/planar-count", Source("002", "§3:1.1", "5 points in P^2"), "text claim",
        generate=gen_planar, default_instances=6)
def check_planar_count(inst) -> Outcome:
    """Five points in general position in P^2 have two independent invariants (the planar analogue: 10 parameters, 8 for
    PGL(3)).
    """
    count = invariant_count(inst["points"], n=2)
    return Outcome(count == 2, "" if count == 2 else f"count {count}", {"count": count})
