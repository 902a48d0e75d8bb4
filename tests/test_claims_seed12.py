"""The claims of seeds 001 (Triggs) and 002 (Hartley & Mundy) on the builder (issues 18 and 15): one declaration
per check, errata with their kind, printed-form predicate and witness, declared hypotheses instead of vacuous
returns, "iff" claims with directions, and the printed forms the counterexample search must refute from scratch."""

import ast
import re
from pathlib import Path

import pytest

from exactchiral.claims import all_claims, get_claim
from exactchiral.claims.base import ERRATUM_KINDS, Outcome
from exactchiral.claims.runner import instance_source, run_claim
from exactchiral.generate import RandomSource

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = [ROOT / "exactchiral" / "claims" / "triggs", ROOT / "exactchiral" / "claims" / "hartley_mundy"]
SEEDS = ("triggs/", "hartley-mundy/")

#: the kind of each erratum of seeds 001 / 002 (the referee's classification, issue 15; E140 is new)
KINDS = {"E5": "error", "E6": "reading", "E16": "error", "E17": "error", "E18": "error", "E19": "error",
         "E20": "error", "E21": "typo", "E22": "typo", "E50": "reading", "E51": "typo", "E140": "typo"}


def seed12_claims():
    return [c for c in all_claims() if c.id.startswith(SEEDS)]


def errata_claims():
    return [c for c in seed12_claims() if c.erratum is not None]


def _modules():
    return sorted(p for pkg in PACKAGES for p in pkg.rglob("*.py"))


def test_every_claim_is_declared_with_the_builder():
    """No ``register(claim(...))`` block remains; every claim's module is a section module of its seed's package."""
    for path in _modules():
        tree = ast.parse(path.read_text())
        calls = [n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
        assert "register" not in calls and "claim" not in calls, path
    for c in seed12_claims():
        assert c.module.startswith(("exactchiral.claims.triggs.", "exactchiral.claims.hartley_mundy.")), c.id
        assert not c.module.rsplit(".", 1)[1].startswith("_"), c.id


def test_modules_have_a_readable_size():
    for path in _modules():
        assert len(path.read_text().splitlines()) <= 700, path


def test_no_check_marks_an_instance_vacuous_itself():
    """Vacuity comes from declared hypotheses: the claim modules never build ``Outcome(..., vacuous=True)``
    themselves (a check called outside its hypothesis returns ``_shapes.unmet``)."""
    for path in _modules():
        assert not re.search(r"vacuous\s*=\s*(True|[a-z])", path.read_text()), path


@pytest.mark.parametrize("cid", [c.id for c in errata_claims()])
def test_erratum_has_kind_printed_check_and_witness(cid):
    c = get_claim(cid)
    e = c.erratum
    number = e.errata_id.split()[0]
    assert e.kind in ERRATUM_KINDS and e.kind == KINDS[number], (cid, e.kind)
    assert e.printed_check is not None and e.witness is not None, cid
    out = e.printed_check(e.witness_instance())
    assert isinstance(out, Outcome) and not out.ok, (cid, out.detail)   # the printed form fails on the witness
    assert e.confirm().ok, cid


def test_errata_entries_state_their_kind():
    """Each seed 001/002 entry of ERRATA.md has a ``* Kind:`` bullet naming the kind its claims carry."""
    text = (ROOT / "ERRATA.md").read_text()
    entries = {m.group(1): m.group(2) for m in re.finditer(r"^## (E\d+) seed 00[12].*?\n(.*?)(?=^## |\Z)", text,
                                                           re.M | re.S)}
    assert set(KINDS) <= set(entries)
    for number, kind in KINDS.items():
        m = re.search(r"^\* Kind: (\w+)", entries[number], re.M)
        assert m and m.group(1) == kind, number
    for c in errata_claims():
        assert entries[c.erratum.errata_id.split()[0]], c.id


@pytest.mark.parametrize("cid, draws, at_least", [("triggs/table-1/T13", 8, 6), ("hartley-mundy/equation-5.7", 12, 6),
                                                   ("hartley-mundy/section-5.2.4/projection-into-view-2", 12, 6)])
def test_printed_forms_are_refuted_from_scratch_on_the_claims_generator(cid, draws, at_least):
    """The search (a later issue) refutes a printed form from the claim's own generator: here the printed form
    fails on most of the first instances drawn, and the corrected check holds on them."""
    c = get_claim(cid)
    fails = 0
    for i in range(draws):
        inst = c.generate(instance_source(1, cid, i))
        if c.hypothesis is not None and not c.hypothesis(inst):
            continue
        fails += not c.erratum.printed_check(inst).ok
        assert c.check(inst).ok, (cid, i)
    assert fails >= at_least, (cid, fails)


def _hypothesis_claims():
    return [c.id for c in seed12_claims() if c.hypothesis is not None]


@pytest.mark.parametrize("cid", _hypothesis_claims())
def test_a_check_never_claims_ok_outside_its_hypothesis(cid):
    """On drawn instances where the declared hypothesis fails, the check (when called directly) is not ok, or says
    vacuous, or refuses the instance; where it holds, the check never says vacuous."""
    c = get_claim(cid)
    if c.generate is None:
        return
    n = min(6, c.default_instances)
    for i in range(n):
        inst = c.generate(instance_source(2, cid, i))
        if c.hypothesis(inst):
            continue
        try:
            out = c.check(inst)
        except Exception:  # outside its hypothesis a check may refuse the instance
            continue
        assert not out.ok or out.vacuous, (cid, i, out.detail)


def test_iff_claims_declare_directions_and_exercise_both():
    iff = [c for c in seed12_claims() if c.directions is not None]
    assert len(iff) >= 25
    for c in iff:
        assert set(c.directions) == {"if", "only_if"} and min(c.directions.values()) >= 1, c.id


@pytest.mark.parametrize("cid", ["triggs/section-3/epipolar-geometry", "triggs/section-5/grassmann-coordinates",
                                 "triggs/section-7.2/trilinear-implies-matching", "hartley-mundy/theorem-4.16",
                                 "hartley-mundy/equation-4.2/agrees-with-chiral-domain-lemma-4",
                                 "hartley-mundy/theorem-4.24", "hartley-mundy/section-4.7/linear-program"])
def test_iff_runs_meet_their_direction_minimums(cid):
    r = run_claim(get_claim(cid), seed=0)
    assert r["status"] in ("verified", "proved", "erratum"), r["detail"]
    assert "shortfall" not in r, r["shortfall"]
    assert all(r["directions"][d] >= k for d, k in get_claim(cid).directions.items()), r["directions"]


@pytest.mark.parametrize("cid", ["hartley-mundy/definition-4.1", "hartley-mundy/section-4.3/inverse-and-composition",
                                 "hartley-mundy/section-4.7/simple-form", "hartley-mundy/theorem-4.24/eta-zero",
                                 "triggs/section-5/degrees-of-freedom", "hartley-mundy/equation-5.7"])
def test_hypothesis_claims_check_at_least_half_of_their_draws(cid):
    r = run_claim(get_claim(cid), seed=0)
    assert r["status"] in ("verified", "proved", "erratum"), r["detail"]
    assert r["checked"] * 2 >= r["drawn"] + len(get_claim(cid).examples), (r["checked"], r["drawn"])


def test_new_erratum_E140_claim():
    r = run_claim(get_claim("hartley-mundy/section-5.2.4/projection-into-view-2"), seed=0)
    assert r["status"] == "erratum" and r["erratum_kind"] == "typo" and r["checked"] >= 10


def test_a_lucky_simple_tensor_no_longer_ends_the_check():
    """triggs/section-9/grassmann-relations used to return ok as soon as its random tensor was simple; now a
    simple test tensor is checked in the "only if" direction and the rest of the check still runs."""
    from exactchiral.claims.triggs import grassmannian as g
    from exactchiral.tensors import exterior as ex

    c = get_claim("triggs/section-9/grassmann-relations")
    inst = next(inst for i in range(40) if (inst := c.generate(instance_source(0, c.id, i)))
                and ex.is_simple(inst["test"]) and c.hypothesis(inst))
    out = g.check_relations(inst)
    assert out.ok and out.direction == "only_if"
    T = inst["test"]
    other = ex.random_antisymmetric(RandomSource(seed=5), T.n, T.k)
    assert not ex.is_simple(other)
    assert not g.check_relations(dict(inst, simple=other)).ok      # a later part still decides the verdict
