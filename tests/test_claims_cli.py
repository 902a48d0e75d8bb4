"""The claims registry, the runner's statuses, the symbolic proofs, and the command line (through the installed
``exactchiral`` entry point, in a subprocess, and in-process where a toy registry is needed)."""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import exactchiral
from exactchiral import cli
from exactchiral.claims import Erratum, FloatOutcome, Outcome, Source, all_claims, claim, get_claim, register
from exactchiral.claims import base, proofs, runner
from exactchiral.generate import GenerationFailed
from exactchiral.polynomials import PolyContext, adjugate, cramer_center, det, matmul, transpose

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
LEMMA4 = ["chiral-domain/lemma-4/1", "chiral-domain/lemma-4/2", "chiral-domain/lemma-4/3"]
SEED_OF_PAPER = {"chiral-domain": "000", "triggs": "001", "hartley-mundy": "002", "cones": "000"}


# ---------------------------------------------------------------------------------------------------------------
# the registry
# ---------------------------------------------------------------------------------------------------------------

def test_registry_invariants():
    claims = all_claims()
    ids = [c.id for c in claims]
    assert len(ids) == len(set(ids)) and ids == sorted(ids)
    assert set(LEMMA4) <= set(ids)
    for c in claims:
        assert c.kind in base.KINDS, c.id
        assert c.expected in base.EXPECTED, c.id            # expected comes from the text: never erratum/refuted
        assert c.paper in cli.PAPERS and c.id.startswith(c.paper + "/") and len(c.id.split("/")) >= 2, c.id
        assert re.fullmatch(r"[a-z0-9.\-]+(/[A-Za-z0-9.\-]+)+", c.id), c.id
        assert isinstance(c.source, Source), c.id
        assert c.source.seed == SEED_OF_PAPER[c.paper], c.id
        assert c.source.section.strip() and c.source.number.strip(), c.id
        assert str(c.source).startswith(f"seed {c.source.seed} "), c.id
        assert c.summary() and "\n" not in c.summary(), c.id
        assert callable(c.check) and (c.generate is not None or c.examples or c.erratum is not None), c.id
        assert 0 < c.weight <= 1 and c.default_instances >= 0, c.id
        if c.proof is not None:
            assert c.proof in proofs.available_proofs(), c.id
        assert get_claim(c.id) is c


def test_errata_claims_are_documented_in_errata_md():
    """An `erratum` is a documented finding: its entry (errata_id) is a heading of ERRATA.md (issue 2)."""
    headings = [line.lstrip("#").strip() for line in (ROOT / "ERRATA.md").read_text().splitlines()
                if line.startswith("## ")]
    missing = [(c.id, c.erratum.errata_id) for c in all_claims()
               if c.erratum is not None and not any(c.erratum.errata_id in h for h in headings)]
    assert not missing, f"errata without an ERRATA.md entry: {missing}"


def test_lemma4_claims_are_the_papers():
    for i, cid in enumerate(LEMMA4, start=1):
        c = get_claim(cid)
        assert c.kind == "lemma" and c.expected == "proved" and c.source.seed == "000"
        assert c.source.number == f"Lemma 4 ({i})" and c.proof == f"chiral_domain_lemma_4_{i}"


def test_get_claim_unknown():
    with pytest.raises(KeyError, match="exactchiral list"):
        get_claim("no/such-claim")


def _ok(inst):
    return Outcome(True, "", {"x": inst["x"]})


def _gen(src):
    return {"x": src.integer(0, 9)}


def test_claim_validation():
    src = Source("000", "§0", "toy")
    with pytest.raises(ValueError, match="unknown kind"):
        claim(id="toy/a", source=src, kind="lemma-ish", statement="s", check=_ok, generate=_gen)
    with pytest.raises(ValueError, match="expected status"):
        claim(id="toy/a", source=src, kind="lemma", statement="s", check=_ok, generate=_gen, expected="erratum")
    with pytest.raises(ValueError, match="name the paper"):
        claim(id="toy", source=src, kind="lemma", statement="s", check=_ok, generate=_gen)
    with pytest.raises(ValueError, match="generator, examples or an erratum"):
        claim(id="toy/a", source=src, kind="lemma", statement="s", check=_ok)


def test_register_refuses_a_duplicate_id(monkeypatch):
    monkeypatch.setattr(base, "REGISTRY", dict(base.REGISTRY))
    src = Source("000", "§0", "toy")
    c1 = claim(id="toy/dup", source=src, kind="lemma", statement="s", check=_ok, generate=_gen)
    c2 = claim(id="toy/dup", source=src, kind="lemma", statement="t", check=_ok, generate=_gen)
    assert register(c1) is c1 and register(c1) is c1  # re-registering the same object is harmless
    with pytest.raises(ValueError, match="duplicate claim id toy/dup"):
        register(c2)


# ---------------------------------------------------------------------------------------------------------------
# the runner's statuses, on toy claims
# ---------------------------------------------------------------------------------------------------------------

SRC = Source("000", "§0", "toy")


def toy(id="toy/claim", **kw):
    kw.setdefault("kind", "lemma")
    kw.setdefault("statement", "a toy statement")
    kw.setdefault("check", _ok)
    if "examples" not in kw:
        kw.setdefault("generate", _gen)
    return claim(id=id, source=SRC, **kw)


def test_true_claim_is_verified():
    rec = runner.run_claim(toy(default_instances=12), seed=3)
    assert rec["status"] == "verified" and rec["instances"] == 12
    assert rec["evidence"]["first_instance"] == {"x": rec["evidence"]["first_instance"]["x"]}
    rec = runner.run_claim(toy(), seed=3, instances=5)
    assert rec["status"] == "verified" and rec["instances"] == 5
    rec = runner.run_claim(toy(weight=0.5), seed=3, instances=10)
    assert rec["instances"] == 5


def test_false_claim_is_refuted_with_its_counterexample():
    def check(inst):  # false whenever x >= 5
        return Outcome(inst["x"] < 5, f"x = {inst['x']} is too big", {"x": inst["x"]})
    rec = runner.run_claim(toy(check=check, default_instances=50), seed=0)
    assert rec["status"] == "refuted"
    ev = rec["evidence"]
    assert ev["counterexample"]["x"] >= 5 and ev["outcome"] == {"x": ev["counterexample"]["x"]}
    i = ev["instance_index"]
    assert rec["instances"] == i + 1 and f"instance {i}" in rec["detail"] and "too big" in rec["detail"]
    # the counterexample is the instance the seed generates: it can be regenerated
    assert _gen(runner.instance_source(0, "toy/claim", i)) == ev["counterexample"]


def test_failing_paper_example_is_refuted():
    def check(inst):
        return Outcome(inst["x"] != 7, "seven", {})
    rec = runner.run_claim(toy(check=check, examples={"printed": {"x": 7}}, generate=_gen), seed=0)
    assert rec["status"] == "refuted" and "'printed'" in rec["detail"] and rec["evidence"]["example"] == "printed"
    assert rec["evidence"]["instance"] == {"x": 7}


def test_examples_only_claim_counts_its_examples():
    rec = runner.run_claim(toy(examples={"a": {"x": 1}, "b": lambda: {"x": 2}}), instances=30)
    assert rec["status"] == "verified" and rec["instances"] == 2
    assert rec["evidence"]["examples"] == {"a": {"x": 1}, "b": {"x": 2}}


def test_crashing_claim_is_error_never_hidden():
    def check(inst):
        raise ZeroDivisionError("boom")
    rec = runner.run_claim(toy(check=check), seed=0)
    assert rec["status"] == "error" and rec["detail"] == "ZeroDivisionError: boom"
    assert "ZeroDivisionError" in rec["evidence"]["traceback"]

    def bad_gen(src):
        raise GenerationFailed("no luck")
    rec = runner.run_claim(toy(generate=bad_gen), seed=0)
    assert rec["status"] == "error" and "no luck" in rec["detail"]


def test_all_vacuous_is_error():
    rec = runner.run_claim(toy(hypothesis=lambda inst: False), instances=4)
    # issue 15: a mostly vacuous claim draws more, up to EXTRA_DRAWS_FACTOR times the instances asked
    assert rec["status"] == "error" and rec["vacuous"] == 4 * runner.EXTRA_DRAWS_FACTOR and "vacuous" in rec["detail"]
    assert rec["checked"] == 0 and "met the hypothesis" in rec["shortfall"]
    rec = runner.run_claim(toy(hypothesis=lambda inst: inst["x"] <= 4), instances=30)
    assert rec["status"] == "verified" and 0 < rec["vacuous"] < rec["instances"]


def test_vacuity_is_declared_not_guessed():
    """A check that marks an instance vacuous itself, with no declared hypothesis, is an error; a declared
    hypothesis guards the registered check, so a direct call outside it answers vacuous, never ok."""
    rec = runner.run_claim(toy(check=lambda inst: Outcome(True, "", {}, vacuous=True)), instances=3)
    assert rec["status"] == "error" and "declares no hypothesis" in rec["detail"]
    c = toy(hypothesis=lambda inst: inst["x"] > 0, check=lambda inst: Outcome(True, "holds", {}))
    assert c.check({"x": 1}).ok and not c.check({"x": 1}).vacuous
    out = c.check({"x": -1})
    assert out.vacuous and "outside the claim's hypothesis" in out.detail


@pytest.fixture(autouse=True)
def _toy_errata_are_documented(monkeypatch):
    """The toy erratum "E0 toy erratum" counts as documented; every real one must have its ERRATA.md heading."""
    original = runner._documented
    monkeypatch.setattr(runner, "_documented", lambda eid: eid.startswith("E0 toy") or original(eid))


def test_undocumented_erratum_is_error():
    e = Erratum(printed="p", corrected="c", evidence=lambda: Outcome(True, "fails", {}), errata_id="E999 nowhere")
    rec = runner.run_claim(toy(erratum=e), instances=2)
    assert rec["status"] == "error" and "ERRATA.md" in rec["detail"]


def test_zero_instances_is_not_verified():
    rec = runner.run_claim(toy(), instances=0)
    assert rec["status"] == "error" and "no instance" in rec["detail"]


def _erratum(confirmed: bool):
    return Erratum(printed="the printed statement", corrected="the corrected statement",
                   evidence=lambda: Outcome(confirmed, "printed fails on the witness" if confirmed else "it holds",
                                            {"witness": [1, "2/3"]}),
                   errata_id="E0 toy erratum", kind="error")


def test_erratum_with_confirmed_evidence_is_erratum():
    rec = runner.run_claim(toy(erratum=_erratum(True)), instances=3)
    assert rec["status"] == "erratum" and rec["instances"] == 3
    e = rec["evidence"]["erratum"]
    assert e == {"printed": "the printed statement", "corrected": "the corrected statement", "kind": "error",
                 "errata_entry": "E0 toy erratum", "evidence": {"witness": [1, "2/3"]}}
    assert runner.exit_code(runner.verify([toy(erratum=_erratum(True))], instances=2)) == 0


def test_erratum_with_unconfirmed_evidence_is_error():
    rec = runner.run_claim(toy(erratum=_erratum(False)), instances=3)
    assert rec["status"] == "error" and "not reproduced" in rec["detail"]
    assert runner.exit_code(runner.verify([toy(erratum=_erratum(False))], instances=2)) == 1


def test_erratum_without_instances_rests_on_its_evidence():
    rec = runner.run_claim(toy(erratum=_erratum(True), generate=None), instances=3)
    assert rec["status"] == "erratum" and rec["instances"] == 0


def test_erratum_whose_corrected_statement_fails_is_refuted():
    rec = runner.run_claim(toy(erratum=_erratum(True), check=lambda inst: Outcome(False, "no", {})), instances=3)
    assert rec["status"] == "refuted"


def test_float_outcomes_are_counted():
    def fl(inst):
        if inst["x"] == 0:
            return None  # nothing to say
        return FloatOutcome(inst["x"] % 2 == 0, f"x = {inst['x']}")
    rec = runner.run_claim(toy(float_check=fl), seed=1, instances=40)
    f = rec["float"]
    xs = [_gen(runner.instance_source(1, "toy/claim", i))["x"] for i in range(40)]
    assert f["instances"] == sum(1 for x in xs if x != 0)
    assert f["agree"] == sum(1 for x in xs if x != 0 and x % 2 == 0)
    assert f["disagree"] == f["instances"] - f["agree"] and f["disagree"] > 3
    assert len(f["examples"]) == runner.MAX_FLOAT_EXAMPLES
    assert all(re.fullmatch(r"instance \d+", e["instance"]) for e in f["examples"])


def test_summary_and_exit_code():
    claims = [toy("toy/a"), toy("toy/b", check=lambda i: Outcome(False, "", {})), toy("toy/c", erratum=_erratum(True))]
    rep = runner.verify(claims, seed=0, instances=2)
    assert rep["summary"] == {"proved": 0, "verified": 1, "erratum": 1, "refuted": 1, "error": 0, "skipped": 0}
    assert list(rep["summary"]) == list(base.STATUSES)
    assert runner.exit_code(rep) == 1 and runner.exit_code(runner.verify(claims[:1], instances=2)) == 0
    assert runner.exit_code(runner.verify([], instances=2)) == 0


def strip_seconds(obj):
    if isinstance(obj, dict):
        return {k: strip_seconds(v) for k, v in obj.items() if k != "seconds"}
    if isinstance(obj, list):
        return [strip_seconds(v) for v in obj]
    return obj


def test_runner_is_deterministic_by_seed():
    claims = [get_claim(c) for c in LEMMA4] + [toy()]
    a = json.dumps(strip_seconds(runner.verify(claims, seed=11, instances=4)), sort_keys=True)
    b = json.dumps(strip_seconds(runner.verify(list(reversed(claims)), seed=11, instances=4)["claims"][::-1]),
                   sort_keys=True)
    assert json.loads(a)["claims"] == json.loads(b)  # per claim, whatever the order and the selection
    assert a == json.dumps(strip_seconds(runner.verify(claims, seed=11, instances=4)), sort_keys=True)
    c = json.dumps(strip_seconds(runner.verify(claims, seed=12, instances=4)), sort_keys=True)
    assert c != a


# ---------------------------------------------------------------------------------------------------------------
# symbolic proofs
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", proofs.available_proofs())
def test_each_proof_runs_and_passes(name):
    pr = proofs.run_proof(name, use_cache=False)  # really expanded, not a recorded result
    assert pr["ok"] and pr["proof"] == name and pr["detail"] == "" and not pr["cached"]
    assert pr["identities"] and all(i["zero"] and i["terms_left"] == 0 for i in pr["identities"])
    assert sum(i["terms_expanded"] for i in pr["identities"]) > 0  # something was actually expanded
    assert pr["argument"] and isinstance(pr["assumptions"], list)
    c = get_claim(pr["claim"])  # every proof proves a registered claim, which names it
    assert c.proof == name


def test_lemma4_proofs_are_available():
    assert {"chiral_domain_lemma_4_1", "chiral_domain_lemma_4_2", "chiral_domain_lemma_4_3"} <= \
        set(proofs.available_proofs())


def test_polynomial_identities_true_and_false():
    P = PolyContext({"a": (3, 3), "b": (3, 3), "c": (3, 4)})
    A, B, C = P.matrix("a"), P.matrix("b"), P.matrix("c")
    assert (det(matmul(A, B)) - det(A) * det(B)).is_zero()           # det is multiplicative
    assert (det(transpose(A)) - det(A)).is_zero()
    adj = adjugate(A)
    AadjA = matmul(A, adj)
    assert all((AadjA[i][j] - (det(A) if i == j else P.constant(0))).is_zero() for i in range(3) for j in range(3))
    c = cramer_center(C)
    assert all(sum((C[i][k] * c[k] for k in range(1, 4)), C[i][0] * c[0]).is_zero() for i in range(3))  # C c = 0
    wrong = det([[A[i][j] + B[i][j] for j in range(3)] for i in range(3)]) - (det(A) + det(B))
    assert not wrong.is_zero() and len(wrong) > 0                     # det is not additive: detected
    off_by_sign = det(matmul(A, B)) + det(A) * det(B)
    assert not off_by_sign.is_zero()
    four = PolyContext({"h": (4, 4)})
    H = four.matrix("h")
    assert len(det(H)) == 24 and not det(H).is_zero()


def test_poly_context_never_identifies_two_entries():
    """Generic entries must be distinct variables; aliasing two would 'prove' identities only on a subvariety."""
    P = PolyContext({"a": (11, 11), "v": (12, 1)})
    A, v = P.matrix("a"), P.vector("v")
    assert P.nvars == 121 + 12
    gens = [x for row in A for x in row] + v
    assert len({str(g) for g in gens}) == len(gens)
    assert not (A[0][10] - A[10][0]).is_zero() and not (v[0] - v[10]).is_zero()
    with pytest.raises(ValueError, match="more than one entry"):
        PolyContext({"a": (2, 2), "a1": (2, 1)})  # a11 would be both a[0][0] and a1[0]
    # a 2x2 symmetric-looking identity that holds only if a12 == a21 is not proved
    Q = PolyContext({"a": (2, 2)})
    M = Q.matrix("a")
    assert not (M[0][1] - M[1][0]).is_zero()


WRONG_PROOF = '''
from exactchiral.polynomials import PolyContext, det

CLAIM = "toy/proof"
STATEMENT = "det(A + B) = det A + det B (false)"
ASSUMPTIONS = []
ARGUMENT = "expanded directly"


def identities():
    P = PolyContext({"a": (2, 2), "b": (2, 2)})
    A, B = P.matrix("a"), P.matrix("b")
    lhs = det([[A[i][j] + B[i][j] for j in range(2)] for i in range(2)])
    rhs = det(A) + det(B)
    yield ("det(A + B) = det A + det B", lhs - rhs, len(lhs) + len(rhs))
    yield ("det A = det A", det(A) - det(A), 2 * len(det(A)))
'''

RIGHT_PROOF = WRONG_PROOF.replace("lhs = det([[A[i][j] + B[i][j] for j in range(2)] for i in range(2)])",
                                  "lhs = det([[A[i][0] * B[0][j] + A[i][1] * B[1][j] for j in range(2)] "
                                  "for i in range(2)])").replace("rhs = det(A) + det(B)", "rhs = det(A) * det(B)")


@pytest.fixture
def toy_proofs(tmp_path, monkeypatch):
    (tmp_path / "toy_wrong.py").write_text(WRONG_PROOF)
    (tmp_path / "toy_right.py").write_text(RIGHT_PROOF)
    monkeypatch.setattr(proofs, "proofs_dir", lambda: tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))  # toy results never reach a shared record
    return tmp_path


def test_a_wrong_identity_is_detected(toy_proofs):
    pr = proofs.run_proof("toy_wrong")
    assert not pr["ok"] and pr["detail"]
    first, second = pr["identities"]
    assert not first["zero"] and first["terms_left"] > 0 and second["zero"]
    rec = runner.run_claim(toy("toy/proof", proof="toy_wrong"), instances=2)
    assert rec["status"] == "error" and "toy_wrong failed" in rec["detail"]


def test_a_right_identity_proves_the_claim(toy_proofs):
    assert proofs.available_proofs() == ["toy_right", "toy_wrong"]
    rec = runner.run_claim(toy("toy/proof", proof="toy_right"), instances=2)
    assert rec["status"] == "proved" and rec["evidence"]["proof"]["ok"]


def test_recorded_proofs_are_reused_only_for_identical_files(toy_proofs):
    first = proofs.run_proof("toy_right")
    again = proofs.run_proof("toy_right")
    assert first["ok"] and not first["cached"] and again["cached"] and again["ok"]
    assert not proofs.run_proof("toy_right", use_cache=False)["cached"]
    (toy_proofs / "toy_right.py").write_text(RIGHT_PROOF + "\n# edited\n")
    assert not proofs.run_proof("toy_right")["cached"]  # a changed proof file is expanded again
    (toy_proofs / "toy_right.py").write_text(WRONG_PROOF)
    bad = proofs.run_proof("toy_right")  # now wrong: never answered from the record of the right one
    assert not bad["ok"] and not bad["cached"]
    assert not proofs.run_proof("toy_wrong")["cached"] and not proofs.run_proof("toy_wrong")["cached"]


def test_a_missing_proof_is_an_error(toy_proofs):
    rec = runner.run_claim(toy("toy/proof", proof="nonexistent"), instances=1)
    assert rec["status"] == "error" and "not found" in rec["detail"]


# ---------------------------------------------------------------------------------------------------------------
# the command line, through the installed entry point
# ---------------------------------------------------------------------------------------------------------------

EXE = shutil.which("exactchiral")


def run(*args, timeout=300):
    assert EXE is not None, "the exactchiral console script is not on PATH (pip install -e .)"
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=timeout, cwd=ROOT)


def test_help_and_version():
    p = run("--help")
    assert p.returncode == 0 and "list" in p.stdout and "verify" in p.stdout and "usage: exactchiral" in p.stdout
    p = run("--version")
    assert p.returncode == 0 and p.stdout.strip() == f"exactchiral {exactchiral.__version__}"
    p = run("verify", "--help")
    assert p.returncode == 0 and all(f in p.stdout for f in ("--only", "--paper", "--seed", "--instances", "--json"))


def test_list():
    p = run("list")
    assert p.returncode == 0
    claims = all_claims()
    for c in claims:
        assert re.search(rf"^{re.escape(c.id)}  \({re.escape(str(c.source))}; {c.kind}; expected {c.expected}\)",
                         p.stdout, re.M), c.id
        assert c.summary() in p.stdout
    assert p.stdout.strip().splitlines()[-1] == f"{len(claims)} claims"


def test_list_json():
    p = run("list", "--json")
    assert p.returncode == 0
    data = json.loads(p.stdout)
    assert [d["id"] for d in data] == [c.id for c in all_claims()]
    for d in data:
        assert set(d) >= {"id", "source", "kind", "expected", "statement"}
        c = get_claim(d["id"])
        assert d == {**d, "source": str(c.source), "kind": c.kind, "expected": c.expected,
                     "statement": c.summary(), "erratum": c.erratum is not None}
    p = run("list", "--json", "--paper", "chiral-domain")
    assert {d["id"].split("/")[0] for d in json.loads(p.stdout)} == {"chiral-domain"}


def readme_json_keys():
    """The key names of the documented `verify --json` shape, read from the README."""
    block = README.split("### `verify --json`", 1)[1].split("```", 2)[1]
    return block, set(re.findall(r'"([a-z_]+)"\s*:', block))


def check_report_shape(rep, ids):
    block, keys = readme_json_keys()
    assert {"exactchiral", "seed", "claims", "summary", "id", "source", "kind", "expected", "status", "instances",
            "drawn", "checked", "vacuous", "directions", "if", "only_if", "erratum_kind", "shortfall", "detail",
            "evidence", "seconds", "float", "agree", "disagree", "skipped", "skipped_reason", "examples", "proved", "verified",
            "erratum", "refuted", "error"} == keys
    assert set(rep) == {"exactchiral", "seed", "claims", "summary"} and rep["exactchiral"] == exactchiral.__version__
    assert [r["id"] for r in rep["claims"]] == ids
    for r in rep["claims"]:
        assert set(r) >= {"id", "source", "kind", "expected", "status", "instances", "drawn", "checked", "vacuous",
                          "directions", "detail", "evidence", "seconds", "float"}
        assert r["checked"] + r["vacuous"] == r["instances"] or r["status"] in ("refuted", "error")
        assert r["status"] in base.STATUSES and isinstance(r["instances"], int) and isinstance(r["seconds"], float)
        assert isinstance(r["detail"], str) and isinstance(r["evidence"], dict)
        assert set(r["float"]) - {"skipped_reason"} == {"instances", "agree", "disagree", "skipped", "examples"}
        assert r["float"]["agree"] + r["float"]["disagree"] == r["float"]["instances"]
        assert isinstance(r["float"]["examples"], list)
        c = get_claim(r["id"])
        assert (r["source"], r["kind"], r["expected"]) == (str(c.source), c.kind, c.expected)
        check_evidence_numbers(r["evidence"])
    assert set(rep["summary"]) == set(base.STATUSES)
    assert sum(rep["summary"].values()) == len(ids)
    for s in base.STATUSES:
        assert rep["summary"][s] == sum(1 for r in rep["claims"] if r["status"] == s)


def check_evidence_numbers(ev, key=None):
    """README: numbers in evidence are integers or "p/q" strings (timings aside)."""
    if isinstance(ev, dict):
        for k, v in ev.items():
            check_evidence_numbers(v, k)
    elif isinstance(ev, list):
        for v in ev:
            check_evidence_numbers(v, key)
    elif isinstance(ev, float):
        assert key == "seconds", f"a float in evidence under {key!r}: {ev!r}"


def test_verify_json_shape_as_documented():
    p = run("verify", "--json", "--only", *LEMMA4, "--instances", "3")
    assert p.returncode == 0, p.stderr
    rep = json.loads(p.stdout)
    check_report_shape(rep, LEMMA4)
    assert rep["seed"] == 0
    assert all(r["status"] == "proved" and r["instances"] == 3 for r in rep["claims"])
    assert rep["summary"]["proved"] == 3


def test_verify_only_prefix_paper_seed_instances_and_determinism(capsys):
    p = run("verify", "--json", "--only", "chiral-domain/lemma-4/*", "--seed", "7", "--instances", "2")
    assert p.returncode == 0, p.stderr
    rep = json.loads(p.stdout)
    assert [r["id"] for r in rep["claims"]] == LEMMA4 and rep["seed"] == 7
    assert all(r["instances"] == 2 for r in rep["claims"])
    again = json.loads(run("verify", "--json", "--only", "chiral-domain/lemma-4/*", "--seed", "7",
                           "--instances", "2").stdout)
    assert strip_seconds(again) == strip_seconds(rep)
    # the same results as the in-process runner, and another seed gives other instances
    assert strip_seconds(runner.verify([get_claim(c) for c in LEMMA4], seed=7, instances=2)) == strip_seconds(rep)
    assert cli.main(["verify", "--json", "--only", "chiral-domain/lemma-4/*", "--seed", "8", "--instances", "2"]) == 0
    other = json.loads(capsys.readouterr().out)
    assert other["seed"] == 8 and strip_seconds(other)["claims"] != strip_seconds(rep)["claims"]
    # --only with an id, a prefix and an overlap: no duplicates, in the order given
    assert cli.main(["verify", "--json", "--only", "chiral-domain/lemma-4/3", "chiral-domain/lemma-4/*",
                     "--instances", "1"]) == 0
    assert [r["id"] for r in json.loads(capsys.readouterr().out)["claims"]] == [LEMMA4[2], LEMMA4[0], LEMMA4[1]]


def test_verify_paper_selects_that_paper(monkeypatch, capsys):
    # in-process (the full paper may be long): --paper restricts the selection before --only
    seen = []
    monkeypatch.setattr(runner, "verify", lambda claims, **kw: seen.extend(c.id for c in claims) or
                        {"exactchiral": exactchiral.__version__, "seed": kw["seed"], "claims": [],
                         "summary": {s: 0 for s in base.STATUSES}})
    assert cli.main(["verify", "--paper", "chiral-domain", "--json"]) == 0
    assert seen == [c.id for c in all_claims() if c.paper == "chiral-domain"] and seen
    seen.clear()
    assert cli.main(["verify", "--paper", "chiral-domain", "--only", "chiral-domain/lemma-4/*", "--json"]) == 0
    assert seen == LEMMA4
    capsys.readouterr()


def test_verify_paper_through_the_entry_point():
    p = run("verify", "--json", "--paper", "chiral-domain", "--only", "chiral-domain/lemma-4/*", "--instances", "1")
    assert p.returncode == 0, p.stderr
    check_report_shape(json.loads(p.stdout), LEMMA4)
    p = run("verify", "--paper", "triggs", "--only", "chiral-domain/lemma-4/1")  # not a claim of that paper
    assert p.returncode == 2 and "no claim matches" in p.stderr


def test_verify_text_output():
    p = run("verify", "--only", "chiral-domain/lemma-4/*", "--instances", "2", "--seed", "abc")
    assert p.returncode == 0, p.stderr
    lines = p.stdout.strip().splitlines()
    for cid, line in zip(LEMMA4, lines):
        assert line.startswith("proved") and cid in line and "2 inst" in line
    assert lines[-1].startswith(f"exactchiral {exactchiral.__version__}, seed abc: 3 proved")


@pytest.mark.parametrize("args, words", [
    (["verify", "--only", "no/such-claim"], "no claim matches"),
    (["verify", "--instances", "many"], "invalid int"),
    (["frobnicate"], "invalid choice"),
    ([], "usage"),
])
def test_usage_errors_exit_2(args, words):
    p = run(*args)
    assert p.returncode == 2
    assert words in p.stderr + p.stdout
    assert "Traceback" not in p.stderr


@pytest.mark.parametrize("args, words", [
    (["verify", "--only", "zzz*"], "no claim matches"),
    (["verify", "--paper", "no-such-paper"], "unknown paper"),
    (["list", "--paper", "no-such-paper"], "unknown paper"),
    (["verify", "--instances", "-1"], "--instances"),
    (["verify", "--frobnicate"], "unrecognized"),
    (["list", "--json", "extra"], "unrecognized"),
])
def test_usage_errors_exit_2_in_process(args, words, capsys):
    try:
        code = cli.main(args)
    except SystemExit as e:  # argparse's own usage errors leave main() as SystemExit(2)
        code = e.code
    assert code == 2
    err = capsys.readouterr()
    assert words in err.err + err.out


def test_exit_1_when_a_claim_fails(monkeypatch, capsys):
    bad = toy("toy/false", check=lambda inst: Outcome(False, "always false", {"x": inst["x"]}))
    crash = toy("toy/crash", check=lambda inst: 1 / 0)
    good = toy("toy/true")
    import exactchiral.claims as claims_pkg

    monkeypatch.setattr(claims_pkg, "all_claims", lambda: [bad, crash, good])
    assert cli.main(["verify", "--json", "--instances", "3"]) == 1
    rep = json.loads(capsys.readouterr().out)
    assert [r["status"] for r in rep["claims"]] == ["refuted", "error", "verified"]
    assert rep["summary"] == {"proved": 0, "verified": 1, "erratum": 0, "refuted": 1, "error": 1, "skipped": 0}
    assert cli.main(["verify", "--only", "toy/false"]) == 1
    out = capsys.readouterr().out
    assert out.startswith("refuted") and "always false" in out
    assert cli.main(["verify", "--only", "toy/true", "--instances", "3"]) == 0
    assert cli.main(["verify", "--only", "toy/nothing"]) == 2
    capsys.readouterr()
    assert cli.main(["list"]) == 0 and "3 claims" in capsys.readouterr().out


def test_readme_quick_start_commands_are_the_ci_ones():
    quick = README.split("## Quick start", 1)[1].split("```", 2)[1].strip().splitlines()
    assert quick == ["pip install -e . && exactchiral verify", "pip install -e '.[test]' && python -m pytest"]
    ci = (ROOT / ".ci" / "run").read_text()
    assert "pip install -q -e '.[test]'" in ci and "python -m pytest" in ci
