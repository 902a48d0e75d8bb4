"""Counterexample search on any claim and on a user's own conjecture (issue 19)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import Phase, given, settings

from exactchiral import search as S
from exactchiral import strategies as xst
from exactchiral.claims.base import all_claims
from exactchiral.errors import InputError
from exactchiral.search.claims import claim_target, searchable_claims
from exactchiral.search.conjecture import conjecture_target, search_conjecture

ROOT = Path(__file__).resolve().parents[1]
EXE = shutil.which("exactchiral")
CONJ_FILE = ROOT / "examples" / "conjectures" / "three_cameras.py"
CONJ = f"{CONJ_FILE}:face_a_common_point"
sys.path.insert(0, str(CONJ_FILE.parent))
from three_cameras import face_a_common_point  # noqa: E402


def run(*args, timeout=300):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT)


# --- claims as targets -------------------------------------------------------------------------------------------

def test_every_claim_with_a_generator_is_a_target_and_claims_without_one_are_refused():
    ids = {c.id for c in searchable_claims()}
    assert ids == {c.id for c in all_claims() if c.generate is not None
                   and (c.erratum is None or c.erratum.printed_check is not None)}
    listed = json.loads(run("search", "list", "--json").stdout)
    assert ids <= {r["target"] for r in listed}
    no_gen = [c for c in all_claims() if c.generate is None]
    if no_gen:
        p = run("search", no_gen[0].id)
        assert p.returncode == 2 and "has no generator" in p.stderr and len(p.stderr.strip().splitlines()) == 1


def test_a_verified_claim_target_tests_the_statement_it_verifies():
    """Its refutation predicate is the claim's own check: a broken check makes a hit (a new erratum candidate)."""
    t = claim_target("chiral-domain/lemma-4/2")
    src = S.DrawSource()
    inst = t.generate(src)
    assert not t.refutes(inst).ok
    from exactchiral.claims import base

    c = base.get_claim("chiral-domain/lemma-4/2")
    broken = base.Claim(id="x/broken", source=c.source, kind=c.kind, statement="broken", generate=c.generate,
                        check=lambda inst: base.Outcome(False, "always fails", {}))
    S.claim_target.cache_clear() if hasattr(S, "claim_target") else None
    from exactchiral.search import claims as SC

    real = SC._claims
    try:
        SC._claims = lambda: {**real(), "x/broken": broken}
        SC.claim_target.cache_clear()
        r = S.search("x/broken", seed=0, max_tries=5)
        assert r.hit and r.index == 0 and SC.claim_target("x/broken").kind == "claim"
    finally:
        SC._claims = real
        SC.claim_target.cache_clear()


def test_a_claim_hit_is_written_and_rechecked_from_the_file(tmp_path, monkeypatch):
    """A hit file of a claim target holds the typed instance and the draws; re-checking decodes it (and a
    tampered file is re-checked as not a counterexample)."""
    from exactchiral.claims import base
    from exactchiral.search import claims as SC

    c = base.get_claim("chiral-domain/lemma-4/3")
    # the printed form of a toy erratum: "n'^T (H q) = 0 for every q" (false whenever n^T q != 0)
    printed = lambda inst: base.Outcome(c.check(inst).evidence["n_dot_Hq"] == 0, "n'^T Hq != 0")  # noqa: E731
    toy = base.Claim(id="x/toy-erratum", source=c.source, kind=c.kind, statement="toy", generate=c.generate,
                     check=c.check, erratum=base.Erratum(printed="n'^T (H q) = 0", corrected="", errata_id="E0",
                                                         kind="error", printed_check=printed, witness={}))
    real = SC._claims
    monkeypatch.setattr(SC, "_claims", lambda: {**real(), toy.id: toy})
    SC.claim_target.cache_clear()
    try:
        tgt = SC.claim_target(toy.id)
        r = S.search(toy.id, seed=0, max_tries=50)
        assert r.hit and tgt.kind == "claim-erratum"
        inst, out = S.shrink(tgt, r)
        files = S.write_hit(tgt, inst, out, tmp_path, "toy", draws=r.shrunk_draws)
        data = json.loads(Path(files["json"]).read_text())
        assert data["claim"] == toy.id and "instance" in data and isinstance(data["draws"], list)
        assert S.recheck_file(files["json"]).ok
        # the same file with the point replaced by the centre of A (n'^T H q = 0 there): not a counterexample
        inst2 = dict(inst)
        inst2["q"] = inst["A"].center
        S.write_hit(tgt, inst2, out, tmp_path, "tampered")
        assert not S.recheck_file(tmp_path / "tampered.json").ok
    finally:
        SC.claim_target.cache_clear()


def test_search_a_claim_from_the_command_line(tmp_path):
    p = run("search", "chiral-domain/lemma-4/2", "--max-tries", "100", "--out", tmp_path, "--json")
    assert p.returncode == 0, p.stderr
    rep = json.loads(p.stdout)
    assert rep["runs"][0]["hit"] is False and rep["runs"][0]["tries"] == 100


# --- a user's conjecture -----------------------------------------------------------------------------------------

def test_the_worked_conjecture_from_the_command_line(tmp_path):
    p = run("search", CONJ, "--out", tmp_path, "--max-tries", "2000")
    assert p.returncode == 0, p.stderr
    assert "hit after" in p.stdout and "re-checked from file: True" in p.stdout
    (hit,) = tmp_path.glob("*.json")
    data = json.loads(hit.read_text())
    assert data["claim"] == CONJ and len(data["cameras"]) == 3 and data["draws"]
    # replaying the draws re-creates the counterexample; the cameras in the file have an empty chiral domain
    from exactchiral.chirality.domain import nonempty
    from exactchiral.geometry import Arrangement, Camera

    assert not nonempty(Arrangement([Camera(M) for M in data["cameras"]])).nonempty
    assert S.recheck_file(hit).ok


def test_the_conjecture_api_serial_and_with_workers_give_the_same_hit(tmp_path):
    # tries are seeded by the target's name (a file's conjecture: FILE-NAME.py:NAME): the API and the command
    # line agree under the same name
    a = search_conjecture(face_a_common_point, seed=3, max_tries=3000, shrink=False,
                          name="three_cameras.py:face_a_common_point")
    b = S.search(CONJ, seed=3, max_tries=3000, workers=2)
    assert a.hit and b.hit and a.index == b.index
    assert a.instance[0] == b.instance[0]
    shrunk = search_conjecture(face_a_common_point, seed=3, max_tries=3000, out=str(tmp_path))
    assert shrunk.hit and not shrunk.instance[1] and sum(map(abs, shrunk.draws)) <= sum(map(abs, a.draws))
    assert S.recheck_file(shrunk.files["json"], target=S.conjecture.function_target(face_a_common_point, "x")).ok


def test_the_conjecture_on_a_dask_cluster_gives_the_serial_hit():
    import dask.distributed as distributed

    serial = S.search(CONJ, seed=1, max_tries=3000)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        dask = S.search(CONJ, seed=1, max_tries=3000, scheduler=cl.scheduler_address)
    assert serial.hit and dask.index == serial.index


def test_the_same_conjecture_as_a_property_test():
    # no shrink phase here: the test only needs the failure (shrinking it takes tens of seconds)
    @settings(max_examples=1000, database=None, derandomize=True, phases=(Phase.explicit, Phase.generate))
    @given(xst.conjectures(face_a_common_point))
    def prop(pair):
        inst, holds = pair
        assert holds

    with pytest.raises(AssertionError):
        prop()


def test_a_conjecture_state_file_resumes(tmp_path):
    state = tmp_path / "s.json"
    full = S.search(CONJ, seed=5, max_tries=5000)
    first = S.search(CONJ, seed=5, max_tries=max(1, full.index - full.index % S.CHUNK), state_file=str(state))
    assert not first.hit
    resumed = S.search(CONJ, seed=5, max_tries=5000, state_file=str(state))
    assert resumed.index == full.index


def test_try_timeout_skips_slow_tries_and_reports_them(tmp_path):
    slow = tmp_path / "slow.py"
    # half of the tries sleep for a second; one in twenty is false
    slow.write_text("import time\n\ndef slow_then_false(src):\n    i = src.integer(0, 1000)\n"
                    "    if i < 500:\n        time.sleep(1)\n    return {'comment': str(i)}, i <= 950\n")
    r = S.search(f"{slow}:slow_then_false", seed=0, max_tries=400, try_timeout=0.05)
    assert r.timeouts and r.hit and r.index not in r.timeouts and all(i < r.index for i in r.timeouts)
    t = conjecture_target(f"{slow}:slow_then_false")
    for i in r.timeouts:  # each skipped try is one of the slow ones (its first draw, without running it)
        assert S._source(0, t.seed_name, i).integer(0, 1000) < 500
    p = run("search", f"{slow}:slow_then_false", "--max-tries", "400", "--try-timeout", "0.05", "--out", tmp_path)
    assert p.returncode == 0 and "exceeded --try-timeout and were skipped" in p.stdout


def test_a_conjectures_tries_do_not_depend_on_where_its_file_lies(tmp_path):
    """The tries are seeded with FILE-NAME.py:NAME: the same file in another directory, or named by a relative
    path, gives the same hit (the README's output is reproducible from any working directory)."""
    copy = tmp_path / "sub" / CONJ_FILE.name
    copy.parent.mkdir()
    copy.write_text(CONJ_FILE.read_text())
    a = S.search(CONJ, seed=1, max_tries=3000)
    b = S.search(f"{copy}:face_a_common_point", seed=1, max_tries=3000)
    assert a.hit and (a.index, a.draws) == (b.index, b.draws)
    assert conjecture_target(CONJ).seed_name == "three_cameras.py:face_a_common_point"


def test_bad_conjecture_specs_are_one_line_errors(tmp_path):
    p = run("search", tmp_path / "missing.py:fn")
    assert p.returncode == 2 and "does not exist" in p.stderr
    bad = tmp_path / "bad.py"
    bad.write_text("def fn(src):\n    return 3\n")
    p = run("search", f"{bad}:fn", "--max-tries", "5")
    assert p.returncode == 2 and "must return (instance, holds)" in p.stderr and "Traceback" not in p.stderr
    p = run("search", f"{bad}:nope")
    assert p.returncode == 2 and "defines no function 'nope'" in p.stderr
    with pytest.raises(InputError):
        conjecture_target(f"{bad}:nope")


def test_the_command_lines_shrink_bound_is_the_librarys():
    """`--shrink-evals` defaults to search.SHRINK_EVALS (the parser does not import the search layer, so the
    literal is repeated there; this keeps the two equal)."""
    from exactchiral import cli

    args = cli._parser().parse_args(["search", "x"])
    assert args.shrink_evals == S.SHRINK_EVALS
