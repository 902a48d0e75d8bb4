"""The claims of seed 002 Part V added for issue 27: they run to their expected status, their errata reproduce, and
their checks reject well-formed wrong data (not only crashes)."""

from __future__ import annotations

import pytest

from exactchiral.claims import get_claim
from exactchiral.claims.hartley_mundy.part5 import section5_2_10 as s10
from exactchiral.claims.hartley_mundy.part5 import section5_2_extra as s2
from exactchiral.claims.hartley_mundy.part5 import section5_3_4 as s34
from exactchiral.claims.hartley_mundy.part5 import section5_3_extra as s3
from exactchiral.claims.runner import instance_source, run_claim
from exactchiral.generate import RandomSource
from exactchiral.numbers import Vector
from exactchiral.tensors.instances import generic_cameras

EXACT = ["hartley-mundy/equation-5.10", "hartley-mundy/equation-5.11", "hartley-mundy/section-5.2.4/seven-points",
         "hartley-mundy/section-5.2.5/lines-and-points", "hartley-mundy/equation-5.20", "hartley-mundy/equation-5.21",
         "hartley-mundy/equation-5.24", "hartley-mundy/equation-5.25", "hartley-mundy/equation-5.27",
         "hartley-mundy/equation-5.37", "hartley-mundy/section-5.2.10/line-from-points",
         "hartley-mundy/section-5.3.4/two-of-three-lines", "hartley-mundy/section-5.3.4/householder-equations",
         "hartley-mundy/section-5.3.4/condition-number"]
ERRATA = {"hartley-mundy/equation-5.10": "E120", "hartley-mundy/section-5.2.10/line-from-points": "E121",
          "hartley-mundy/section-5.3.4/householder-equations": "E122"}


@pytest.mark.parametrize("cid", EXACT)
def test_claims_run_to_their_status(cid):
    r = run_claim(get_claim(cid), seed=3)
    expected = "erratum" if cid in ERRATA else "verified"
    assert r["status"] == expected, r["detail"]
    assert "shortfall" not in r, r.get("shortfall")
    if cid in ERRATA:
        assert get_claim(cid).erratum.errata_id.startswith(ERRATA[cid])


@pytest.mark.parametrize("cid", list(ERRATA))
def test_printed_forms_fail_on_generated_instances(cid):
    """The printed forms are refuted from the claims' own generators (not only on the hand-made witnesses)."""
    c = get_claim(cid)
    fails = checked = 0
    for i in range(16):
        inst = c.generate(instance_source(5, cid, i))
        if c.hypothesis is not None and not c.hypothesis(inst):
            continue
        checked += 1
        fails += not c.erratum.printed_check(inst).ok
        assert c.check(inst).ok, (cid, i)
    assert checked >= 8 and fails >= 2, (checked, fails)


def test_510_and_537_reject_a_non_correspondence():
    inst = s2.gen_point_kinds(RandomSource(seed=1))
    bad = dict(inst, points=inst["other"])
    assert s2.check_510(inst).ok and not s2.check_510(bad).ok
    assert s3.check_537(inst).ok and not s3.check_537(bad).ok
    assert s3.check_524(inst).ok and not s3.check_524(bad).ok


def test_seven_points_and_mixed_count_reject_other_cameras():
    src = RandomSource(seed=2)
    inst = s2.gen_seven(src)
    assert s2.check_seven(inst).ok
    assert not s2.check_seven(dict(inst, cameras=generic_cameras(src, 3))).ok
    mixed = next(m for m in (s2.gen_mixed(RandomSource(seed=k)) for k in range(40))
                 if 2 * m["L"] + 4 * m["P"] >= 26 and s2.general_position(m))
    assert s2.check_mixed(mixed).ok
    assert not s2.check_mixed(dict(mixed, cameras=generic_cameras(src, 3))).ok


def test_527_sign_rule_is_not_trivial():
    """The minors of (5.26) carry the sign (-1)^{x+y+1}: with the sign dropped the check would fail."""
    inst = s3.gen_rig(RandomSource(seed=4))
    assert s3.check_527(inst).ok
    signs = {s3._other_sign(0, x, y) for x in range(3) for y in range(3)}
    assert signs == {1, -1}


def test_householder_check_rejects_wrong_cameras():
    inst = s34.gen_householder(RandomSource(seed=6))
    assert s34.check_householder(inst).ok
    other = s34.gen_householder(RandomSource(seed=7))
    assert not s34.check_householder(dict(inst, cameras=other["cameras"])).ok
    assert not s34.printed_householder(inst).ok or all(p.dot(p) == 1 for p in inst["points"])


def test_line_fit_hypothesis_and_kinds():
    iso = {"kind": "isotropic", "points": [Vector([1, 1, 1]), Vector([-1, 1, 1]), Vector([1, -1, 1]),
                                            Vector([-1, -1, 1])]}
    assert not s10._unique_line(iso)
    assert s10.check_line_from_points(iso).vacuous
    kinds = {s10.gen_points(RandomSource(seed=k))["kind"] for k in range(40)}
    assert kinds == set(s10.KINDS)
    w = s10.witness_pd()
    assert s10._unique_line(w) and s10.check_line_from_points(w).ok and not s10.printed_pd(w).ok


def test_two_lines_directions():
    outs = [s34.check_two_lines(s34.gen_two_lines(RandomSource(seed=k))) for k in range(60)]
    assert all(o.ok for o in outs)
    assert {o.direction for o in outs} == {"if", "only_if"}
    # the origin with the pair (1, 2): equal singular values; a generic point: not
    assert s34.check_two_lines({"u1": Vector([0, 0, 3]), "pair": (0, 1), "kind": "t", "u": Vector([1, 2, 3]),
                                "u2": Vector([2, 1, 1])}).direction == "only_if"


def test_condition_number_statistic_is_not_vacuous():
    data = s34.conditioning(seed=1, configurations=6)
    assert all(d["four_over_nine"] > 1 for d in data["raw"])
    assert min(d["four_over_nine"] for d in data["raw"]) > min(d["four_over_nine"] for d in data["normalised"])
