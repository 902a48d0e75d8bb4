"""Honest instance counts across the whole catalogue (issue 15): vacuity is declared, never guessed; a check is
never ok on an instance its statement says nothing about; "iff" claims state both directions."""

from __future__ import annotations

import pytest

from exactchiral.claims.base import all_claims
from exactchiral.claims.runner import instance_source
from exactchiral.generate import GenerationFailed

CLAIMS = all_claims()
WITH_HYPOTHESIS = [c for c in CLAIMS if c.hypothesis is not None and c.generate is not None]


def test_every_declared_hypothesis_guards_its_check():
    """The registered check of a claim with a hypothesis is the guarded one (the builder wraps it)."""
    assert WITH_HYPOTHESIS, "no claim declares a hypothesis"
    unguarded = [c.id for c in CLAIMS if c.hypothesis is not None and not getattr(c.check, "_guarded", False)]
    assert not unguarded, unguarded


@pytest.mark.parametrize("c", WITH_HYPOTHESIS, ids=lambda c: c.id)
def test_no_check_is_ok_outside_its_hypothesis(c):
    """On generated instances where the declared hypothesis fails, the check answers vacuous, never ok."""
    seen = 0
    for i in range(12):
        try:
            inst = c.generate(instance_source("honesty", c.id, i))
        except GenerationFailed:
            continue
        if c.hypothesis(inst):
            continue
        out = c.check(inst)
        assert out.vacuous, f"{c.id}: instance {i} fails the hypothesis but the check says ok={out.ok}"
        seen += 1
        if seen >= 2:
            break


#: "iff" claims of which only one direction can occur, with the reason (their docstrings say the same)
ONE_DIRECTION = {"chiral-domain/remark-1": "under its reading (int = relative interior) both sides always hold, "
                                          "so no instance has a false left side"}


def test_iff_claims_declare_both_directions():
    """A claim that declares directions states a positive minimum for both, unless one cannot occur (listed)."""
    for c in CLAIMS:
        if c.directions is None:
            continue
        assert all(v >= 1 for v in c.directions.values()), c.id
        assert set(c.directions) == {"if", "only_if"} or c.id in ONE_DIRECTION, c.id
