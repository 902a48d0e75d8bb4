"""Seed 000's claims on the builder (issues 15 and 18): every erratum claim has its kind, a printed form that fails
on its witness and is reached by its own generator, hypotheses are declared (no check flags an instance vacuous),
"iff" claims exercise both directions, and ``verify --paper chiral-domain`` keeps its id -> status map."""

import pytest

from exactchiral.chirality import domain as dom
from exactchiral.chirality import joint_image as ji
from exactchiral.claims.base import all_claims, get_claim
from exactchiral.claims.chiral_domain import _common, _joint_image, section3, section4_theorem5, section5_1_cones
from exactchiral.claims.runner import instance_source, run_claim, verify
from exactchiral.generate import RandomSource

PAPER = "chiral-domain"

#: the kinds an independent referee assigned (brief conv000): E1, E9, E14 and the two-camera part of E13 are
#: readings, E4 and E15 typos, the others errors
KINDS = {
    "remark-4": "reading", "example-3/regions": "reading", "section-4/E0-closure": "reading",
    "theorem-5/eq-8/collinear": "reading", "section-2/figure-3": "typo", "section-7/b-ij-restatement": "typo",
    "example-3": "error", "example-3/kernel-argument": "error", "example-3/sigma-n-argument": "error",
    "lemma-1": "error", "lemma-1/eq-35": "error", "lemma-2": "error", "theorem-5/eq-8": "error",
    "theorem-5/eq-9": "error", "theorem-8": "error", "theorem-10": "error", "theorem-10/equivalently": "error",
    "theorem-10/proof-last-rows": "error",
}

#: the id -> status map of `exactchiral verify --paper chiral-domain` before the conversion (seed 0, default
#: instances), plus theorem-5/eq-8/collinear, split from the mixed erratum E13
STATUS = {**{f"{PAPER}/{k}": "erratum" for k in KINDS}, **{f"{PAPER}/{k}": "proved" for k in (
    "lemma-4/1", "lemma-4/2", "lemma-4/3", "lemma-7/eq-21", "lemma-7/eq-22", "lemma-7/eq-23", "lemma-7/eq-24",
    "lemma-7/eq-25-28", "lemma-9", "any-rank-3-cameras/lemma-4")}, **{f"{PAPER}/{k}": "verified" for k in (
    "definition-1", "definition-2", "definition-3", "definition-4/b-ij", "definition-4/degree",
    "definition-4/order-independent", "definition-4/well-defined", "definition-6", "definition-8", "example-1",
    "example-2", "figure-5/A", "figure-5/B", "lemma-1/closure-in-C", "lemma-1/collinear", "lemma-1/eq-38-40",
    "lemma-10", "lemma-3", "lemma-5", "lemma-6", "lemma-8", "lemma-8/proof", "remark-1", "remark-2", "remark-3",
    "remark-3/general", "remark-5", "remark-6", "remark-7", "section-2/biduality",
    "section-2/full-dimensional-iff-dual-pointed", "section-2/interior-of-dual",
    "section-2/pointed-iff-dual-full-dimensional", "section-3/not-intersection", "section-3/one-camera-approach",
    "section-4/E-sets", "section-4/E0-in-C", "section-4/multiview-constraints",
    "section-5.1.1/hartley-definition-21.3", "section-5.1/depth-identity", "section-5.2/homographies-58-61",
    "section-5.2/no-finite-reconstruction", "section-5.2/normalisation", "theorem-1", "theorem-11", "theorem-2",
    "theorem-2/corollary", "theorem-3", "theorem-4", "theorem-5/eq-10", "theorem-6", "theorem-6/completion",
    "theorem-7", "theorem-8/nister", "theorem-8/remark-strict", "theorem-9",
    # the general form for any rank-3 cameras (issue 17; claims of ours, not the seed's)
    "any-rank-3-cameras/definition-6", "any-rank-3-cameras/theorem-6")}}

#: the claims whose statements are "iff"s (or pointwise set equalities checked as one): directions declared
IFF = {f"{PAPER}/{k}" for k in (
    "definition-1", "definition-6", "figure-5/B", "lemma-4/2", "lemma-6", "lemma-9", "remark-1", "remark-2",
    "remark-4", "remark-5", "remark-7", "section-2/full-dimensional-iff-dual-pointed",
    "section-2/pointed-iff-dual-full-dimensional", "section-5.1.1/hartley-definition-21.3",
    "section-5.2/homographies-58-61", "theorem-1", "theorem-10", "theorem-10/equivalently", "theorem-11",
    "theorem-2", "theorem-6", "theorem-7", "theorem-8", "theorem-9",
    "any-rank-3-cameras/lemma-4", "any-rank-3-cameras/definition-6", "any-rank-3-cameras/theorem-6")}


def claims():
    return [c for c in all_claims() if c.paper == PAPER]


def test_every_claim_is_built_by_the_decorator_in_a_module_of_readable_size():
    import inspect

    for c in claims():
        assert c.module.startswith("exactchiral.claims.chiral_domain."), c.id
        assert c.check.__module__ == c.module, c.id  # the declaration sits on its check function
    for mod in {c.module for c in claims()}:
        src = inspect.getsource(__import__(mod, fromlist=["_"]))
        assert "register(claim(" not in src and len(src.splitlines()) <= 700, mod


def test_erratum_claims_carry_their_kind_a_printed_check_and_a_witness_on_which_it_fails():
    errata = {c.id.split("/", 1)[1]: c for c in claims() if c.erratum is not None}
    assert set(errata) == set(KINDS)
    for name, c in errata.items():
        e = c.erratum
        assert e.kind == KINDS[name], name
        assert e.printed_check is not None and e.witness is not None, name
        out = e.printed_check(e.witness_instance())
        assert not out.ok and out.detail, name


def test_e13_is_split_by_kind_and_each_part_has_its_errata_heading():
    from pathlib import Path

    headings = [ln[3:] for ln in (Path(__file__).resolve().parents[1] / "ERRATA.md").read_text().splitlines()
                if ln.startswith("## E13 ")]
    ids = {get_claim(f"{PAPER}/theorem-5/{k}").erratum.errata_id for k in ("eq-8", "eq-9", "eq-8/collinear")}
    assert len(ids) == 2 and len(headings) == 2 and all(any(h.startswith(i) for h in headings) for i in ids)


def _printed_failures(cid: str, n: int) -> list:
    c = get_claim(cid)
    return [i for i in range(n) if not c.erratum.printed_check(c.generate(instance_source(0, cid, i))).ok]


@pytest.mark.parametrize("cid,n,at_least", [(f"{PAPER}/lemma-1", 20, 5), (f"{PAPER}/remark-4", 30, 5),
                                            (f"{PAPER}/theorem-10", 12, 1)])
def test_the_generators_refute_the_printed_forms_from_scratch(cid, n, at_least):
    """The counterexample search will run printed_check on the claim's own generator: Lemma 1 (6), Remark 4 and
    Theorem 10 as printed fail on a good share of the first draws (measured 9/20, 10/30, 2/12 for seed 0)."""
    fails = _printed_failures(cid, n)
    assert len(fails) >= at_least, fails


@pytest.mark.parametrize("cid", [f"{PAPER}/{k}" for k in KINDS if k not in (
    "theorem-10/proof-last-rows", "section-7/b-ij-restatement", "theorem-10", "theorem-10/equivalently")
    and get_claim(f"{PAPER}/{k}").generate is not None])
def test_printed_forms_are_not_false_everywhere(cid):
    """A printed_check that fails on every instance would refute nothing in particular: each holds on some of
    the first generated instances (those whose printed form is false everywhere are tested on a named case)."""
    c = get_claim(cid)
    assert any(c.erratum.printed_check(c.generate(instance_source(0, cid, i))).ok for i in range(12))


def test_the_printed_forms_that_hold_only_on_special_instances():
    from exactchiral.claims.chiral_domain.proofs_section4 import b_restated_printed

    assert b_restated_printed({"arrangement": _joint_image.stereo_pair()}).ok  # G_1 = G_2: the typo is harmless
    assert not get_claim(f"{PAPER}/theorem-10/proof-last-rows").erratum.printed_check(
        get_claim(f"{PAPER}/theorem-10/proof-last-rows").generate(RandomSource("t"))).ok  # false whenever t != 0


def test_declared_hypotheses_replace_vacuous_outcomes():
    """No seed-000 check flags an instance vacuous: each claim with a hypothesis declares it, and on the first
    generated instances that meet it the check runs and passes."""
    for c in claims():
        if c.generate is None:
            continue
        checked = 0
        for i in range(8):
            inst = c.generate(instance_source(0, c.id, i))
            if c.hypothesis is not None and not c.hypothesis(inst):
                continue
            out = c.check(inst)
            assert not out.vacuous and out.ok, (c.id, i, out.detail)
            checked += 1
            if checked == 2:
                break
        assert checked, c.id


def test_hypotheses_on_named_arrangements():
    assert not get_claim(f"{PAPER}/remark-4").hypothesis({"arrangement": section3.train_track()})
    h8, h8c = section4_theorem5.t5_hypothesis(8), section4_theorem5.t5_hypothesis("8-collinear")
    coll = {"arrangement": _joint_image.collinear_e_outside()}
    lem1 = {"arrangement": _joint_image.lemma_1_counterexample()}
    assert h8c(coll) and not h8(coll) and h8(lem1) and not h8c(lem1)
    assert section4_theorem5.t5_hypothesis(9)({"arrangement": _joint_image.lemma_1_counterexample_e0()})


def test_empty_domain_arrangements_are_empty_with_a_checked_gordan_certificate():
    for i in range(15):
        src = RandomSource(f"empty|{i}")
        base = section3._arrangement(src, m_max=3)
        arr = _common.empty_domain_arrangement(src, base)
        e = dom.nonempty(arr)
        assert arr.m == base.m + 1 and not e.nonempty and dom.check_emptiness_answer(arr, e)


def test_lemma_2_family_has_an_empty_domain_and_a_centre_of_nonnegative_depth():
    for i in range(8):
        arr = _joint_image.arrangement_empty_nonneg_centre(RandomSource(f"lemma2|{i}"))
        es = ji.e_sets(arr)
        assert not es.domain_nonempty and 0 in es.nonneg and es.plus == []


def test_sign_vectors_met_by_the_cones_of_example_3_agree_with_sampled_points():
    """_regions_met decides each sign vector by an exact LP; every sampled point of K_sigmaN (nonnegative
    combinations of sigma_i n_i) has a sign vector in its list, and the E9 witnesses' vectors are in K_Q^*'s."""
    from itertools import product

    from exactchiral.numbers import Vector

    rec = section5_1_cones.example_3(corrected=True)
    kn, kq = section5_1_cones._regions_met(rec, "KsigmaN"), section5_1_cones._regions_met(rec, "KQ*")
    sN = section5_1_cones._sigma_n(rec)
    for lam in product(range(3), repeat=3):
        if any(lam):
            h = sum((g * l for g, l in zip(sN, lam)), Vector([0, 0, 0, 0]))
            assert section5_1_cones._sign_region(h, rec) in kn
    for h in (Vector([1, -1, 0, 0]), Vector([-1, 1, 0, 0])):
        assert section5_1_cones._sign_region(h, rec) in kq
    assert (1, 1, 1) not in kq and (-1, -1, -1) not in kq and len(kq) == 7 and len(kn) == 5


def test_verify_keeps_the_status_map_and_exercises_both_directions():
    report = verify(claims(), seed=0)
    got = {r["id"]: r["status"] for r in report["claims"]}
    assert got == STATUS
    for r in report["claims"]:
        assert not r.get("shortfall"), (r["id"], r["shortfall"])
        assert (r["directions"] is not None) == (r["id"] in IFF), r["id"]
        if r["directions"] is not None and r["id"] != f"{PAPER}/remark-1":
            assert min(r["directions"].values()) > 0, r["id"]
        assert r["checked"] >= (r["drawn"] + 1) // 2 or r["drawn"] == 0, r["id"]  # at least half non-vacuous
    # Remark 1 under its reading: both sides always hold, only "only if" can be counted (see its docstring)
    rem1 = next(r for r in report["claims"] if r["id"] == f"{PAPER}/remark-1")
    assert rem1["directions"] == {"if": 0, "only_if": rem1["checked"]}


def test_run_claim_of_the_new_e13_part():
    r = run_claim(get_claim(f"{PAPER}/theorem-5/eq-8/collinear"), seed=1, instances=6)
    assert r["status"] == "erratum" and r["erratum_kind"] == "reading", r["detail"]
