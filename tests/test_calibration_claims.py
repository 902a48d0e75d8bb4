"""The Part VI claims on another seed than verify's, their iff directions, the errata entries, and that their
checks reject wrong data (a claim that cannot fail checks nothing)."""

from __future__ import annotations

import pytest
from flint import fmpq

from exactchiral.claims.base import all_claims, get_claim
from exactchiral.claims.runner import instance_source, run_claim

PART6 = [c for c in all_claims() if c.module and c.module.split(".")[-1].startswith("part6")]
GENERATED = [c for c in PART6 if c.generate is not None]


def test_part6_has_its_claims():
    ids = {c.id for c in PART6}
    for want in ("hartley-mundy/theorem-6.1", "hartley-mundy/equation-6.9", "hartley-mundy/proposition-6.4",
                 "hartley-mundy/table-6.2", "hartley-mundy/figure-6.5", "hartley-mundy/equation-6.20"):
        assert want in ids
    assert len(PART6) >= 60


@pytest.mark.parametrize("claim", GENERATED, ids=lambda c: c.id)
def test_generated_part6_claims_hold_on_seed_7(claim):
    rec = run_claim(claim, seed=7, instances=max(3, claim.default_instances // 3))
    assert rec["status"] in ("verified", "proved", "erratum"), rec["detail"]
    assert rec["float"]["disagree"] == 0, rec["float"]["examples"]


def test_iff_claims_reach_both_directions_at_verify_size():
    for c in PART6:
        if c.directions:
            rec = run_claim(c, seed=0)
            assert "shortfall" not in rec, (c.id, rec.get("shortfall"))
            assert all(rec["directions"][d] >= k for d, k in c.directions.items()), (c.id, rec["directions"])


def test_part6_errata_are_confirmed_and_documented():
    errata = [c for c in PART6 if c.erratum is not None]
    assert {c.erratum.errata_id.split()[0] for c in errata} >= {"E100", "E101", "E102", "E103", "E104"}
    text = open(__import__("pathlib").Path(__file__).resolve().parents[1] / "ERRATA.md").read()
    for c in errata:
        assert f"## {c.erratum.errata_id}" in text and c.id in text
        assert c.erratum.confirm().ok


def test_checks_reject_wrong_data():
    """Each exact check fails on a well-formed wrong instance."""
    from exactchiral.calibration import scenes

    inst = get_claim("hartley-mundy/equation-6.13").generate(instance_source(0, "x", 3))
    assert get_claim("hartley-mundy/equation-6.13").check({**inst, "f1": inst["f1"] + 1}).ok is False
    inst = get_claim("hartley-mundy/equation-6.6").generate(instance_source(0, "x", 1))
    assert get_claim("hartley-mundy/equation-6.6").check({**inst, "K": inst["K"] * 2 - scenes.calibration_matrix(
        1, 1)}).ok is False
    inst = get_claim("hartley-mundy/equation-6.9").generate(instance_source(0, "x", 2))
    assert get_claim("hartley-mundy/equation-6.9").check({**inst, "v": inst["v"] * 2}).ok is False
    inst = get_claim("hartley-mundy/section-6.4.2/cheiral-bound").generate(instance_source(0, "x", 2))
    far = inst["v"] * 1000 + inst["v"].__class__([1000, 1000, 1000])
    assert get_claim("hartley-mundy/section-6.4.2/cheiral-bound").check({**inst, "v": far}).ok is False
    inst = get_claim("hartley-mundy/proposition-6.2").generate(instance_source(0, "x", 0))
    bad = {**inst, "homographies": [inst["homographies"][0], inst["homographies"][1] * 2]}
    assert get_claim("hartley-mundy/proposition-6.2").check(bad).ok is False


def test_principal_rays_meet_check_exercises_the_second_pair():
    """The 'vary freely' part of §6:5.4 is exercised: on some instances a second positive pair satisfies the
    relation and Kruppa's equations."""
    from exactchiral.calibration import focal_lengths as fo

    c = get_claim("hartley-mundy/section-6.5.4/principal-rays-meet")
    hits = 0
    for i in range(15):
        inst = c.generate(instance_source(0, c.id, i))
        if not c.hypothesis(inst):
            continue
        r = fo.focal_lengths(inst["F"], inst["p1"], inst["p2"])
        a, b, cc, d = r.abcd
        e, e2 = r.epipoles
        k_alt = inst["f1"] ** 2 * 4
        rhs = cc * cc * (e[0] ** 2 / (k_alt * r.rho_squared[0]) + e[2] ** 2) - b * b * e2[2] ** 2
        hits += rhs > 0 and b != 0
    assert hits >= 3
