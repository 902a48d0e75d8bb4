"""Seed 002 §5:2.9 (Graphs 1-5) on the synthetic stand-ins: the exact zero-noise reconstruction and the claims on
their seeded campaigns (issue 27; the full campaigns are examples/part5_experiments.py)."""

from __future__ import annotations

import pytest

from exactchiral.claims import get_claim
from exactchiral.claims.hartley_mundy.part5 import section5_2_9 as exp
from exactchiral.claims.runner import run_claim
from exactchiral.numbers import Vector


@pytest.mark.parametrize("setup", ["graph-1", "graph-2", "house"])
def test_zero_noise_is_exact_and_a_perturbation_is_not(setup):
    sc = exp.SETUPS[setup](7)
    assert exp.exact_zero_noise(sc).ok
    # move one measured point in view 3 only: the views no longer correspond, and the exact check says so
    bad = exp.SETUPS[setup](7)
    pts = bad.image_points()
    pts[0][2] = pts[0][2] + Vector([1, 0, 0])
    bad.image_points = lambda: pts
    assert not exp.exact_zero_noise(bad).ok


@pytest.mark.parametrize("cid", [f"hartley-mundy/section-5.2.9/graph-{k}" for k in range(1, 6)])
def test_graph_claims_verify(cid):
    r = run_claim(get_claim(cid), seed=0)
    assert r["status"] == "verified", r["detail"]


def test_summary_and_campaign_cache():
    c = exp.CAMPAIGNS["house"]
    runs = exp.campaign(c["setup"], c["sigmas"], c["reps"], c["seed"])
    assert runs is exp.campaign(c["setup"], c["sigmas"], c["reps"], c["seed"])
    s = exp.summary(runs, lambda r: r["lm_points"])
    assert set(s) == set(c["sigmas"]) | {"all"}
    assert all(r["lm_all"] <= r["linear_all"] * (1 + 1e-9) for r in runs)


def test_without_scipy_only_the_exact_part_runs(monkeypatch):
    monkeypatch.setenv("EXACTCHIRAL_HIDE_OPTIONAL", "scipy")
    exp.campaign.cache_clear()
    try:
        out = exp.check_graph_1(dict(exp.CAMPAIGNS["graph-1"], seed=5))
        assert out.ok and out.evidence["statistics"].startswith("skipped")
        assert exp._float_skip({}).skipped
    finally:
        exp.campaign.cache_clear()
