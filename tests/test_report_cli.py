"""The workflow commands through the real entry point (subprocess): `verify --report` and `verify --json`, `prove`,
`check` and `search`; plus in-process tests where a toy claim or target is needed (failures section, progress,
the search command's shrinking, a Dask scheduler)."""

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import exactchiral
from exactchiral import cli
from exactchiral.claims import Outcome, Source, claim, get_claim
from exactchiral.claims import base

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
EXAMPLES = ROOT / "examples" / "instances"
EXE = shutil.which("exactchiral")
COLLINEAR = "chiral-domain/three-collinear-view-signed-is-chiral"
#: two documented errata, a proved claim with float comparisons, a verified claim
REPORT_IDS = ["chiral-domain/example-3", "chiral-domain/example-3/kernel-argument", "chiral-domain/lemma-4/3",
              "chiral-domain/section-3/not-intersection"]


def run(*args, timeout=300, module=False):
    cmd = [sys.executable, "-m", "exactchiral.cli"] if module else [EXE]
    assert cmd[0] is not None, "the exactchiral console script is not on PATH (pip install -e .)"
    return subprocess.run([*cmd, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT)


def no_traceback(p):
    assert "Traceback" not in p.stderr, p.stderr


# ---------------------------------------------------------------------------------------------------------------
# verify --report and verify --json
# ---------------------------------------------------------------------------------------------------------------

def table_rows(md: str) -> dict:
    rows = {}
    for line in md.splitlines():
        m = re.fullmatch(r"\| `([^`]+)` \| (.*) \| (.*) \| (.*) \| \*\*(\w+)\*\* \| (.*) \| (.*) \|", line)
        if m:
            rows[m.group(1)] = m.groups()[1:]
    return rows


def test_verify_report_sections(tmp_path):
    md_path = tmp_path / "r.md"
    p = run("verify", "--only", *REPORT_IDS, "--seed", "5", "--report", md_path)
    assert p.returncode == 0, p.stderr
    md = md_path.read_text()
    rep = json.loads(run("verify", "--json", "--only", *REPORT_IDS, "--seed", "5").stdout)
    assert [r["status"] for r in rep["claims"]] == ["erratum", "erratum", "proved", "verified"]

    lines = md.splitlines()
    assert lines[0] == "# exactchiral verify report"
    # the run: version, seed, number of claims and the summary
    assert f"exactchiral {exactchiral.__version__}, seed 5, 4 claims: 1 proved, 1 verified, 2 erratum." in md
    # the table: id, source, kind, expected, status, instances, float agreement
    assert "| claim | source | kind | expected | status | instances | float agreement |" in lines
    rows = table_rows(md)
    assert list(rows) == REPORT_IDS
    for r in rep["claims"]:
        c = get_claim(r["id"])
        source, kind, expected, status, inst, fl = rows[r["id"]]
        assert (source, kind, expected, status) == (str(c.source), c.kind, c.expected, r["status"])
        assert inst.split()[0] == str(r["instances"])
        f = r["float"]
        assert fl == (f"{f['agree']}/{f['instances']}" if f["instances"] else "—")
    assert rows["chiral-domain/lemma-4/3"][5] != "—"  # a claim with float comparisons
    # the errata: heading, claim, printed statement, evidence, corrected statement
    errata = md.split("\n## Errata\n", 1)[1]
    for r in rep["claims"][:2]:
        e = get_claim(r["id"]).erratum
        block = errata.split(f"### {e.errata_id}\n", 1)[1].split("\n### ", 1)[0]
        assert f"* Claim: `{r['id']}` ({r['source']})" in block
        assert f"* Kind: {e.kind}" in block and e.kind in ("error", "typo", "reading")
        assert f"* Printed: {e.printed}" in block
        assert f"* Evidence: {r['detail']}" in block
        assert f"* Corrected: {e.corrected}" in block
    assert "## Failures" not in md
    # the errata entries are ERRATA.md's
    headings = [h[3:] for h in (ROOT / "ERRATA.md").read_text().splitlines() if h.startswith("## ")]
    for r in rep["claims"][:2]:
        assert any(get_claim(r["id"]).erratum.errata_id in h for h in headings)


def test_verify_report_is_deterministic(tmp_path):
    a, b, c = tmp_path / "a.md", tmp_path / "b.md", tmp_path / "c.md"
    for path, seed in ((a, "3"), (b, "3"), (c, "4")):
        p = run("verify", "--only", *REPORT_IDS, "--seed", seed, "--instances", "4", "--report", path, "--quiet")
        assert p.returncode == 0, p.stderr
    assert a.read_bytes() == b.read_bytes()  # same seed, same Markdown (no timings)
    assert a.read_text() != c.read_text() and "seed 4," in c.read_text()


def test_verify_json_shape_for_errata_and_float_claims():
    p = run("verify", "--json", "--only", *REPORT_IDS)
    assert p.returncode == 0, p.stderr
    rep = json.loads(p.stdout)
    documented = set(re.findall(r'"([a-z_]+)"\s*:', README.split("### `verify --json`", 1)[1].split("```", 2)[1]))
    assert set(rep) == {"exactchiral", "seed", "claims", "summary"} <= documented
    assert set(rep["summary"]) == set(base.STATUSES) and sum(rep["summary"].values()) == len(REPORT_IDS)
    for r in rep["claims"]:
        assert set(r) <= documented and {"id", "status", "instances", "detail", "evidence", "float"} <= set(r)
        assert set(r["float"]) - {"skipped_reason"} == {"instances", "agree", "disagree", "skipped", "examples"}
        assert r["float"]["agree"] + r["float"]["disagree"] == r["float"]["instances"]
    for r in rep["claims"][:2]:
        e = r["evidence"]["erratum"]
        c = get_claim(r["id"]).erratum
        assert (e["printed"], e["corrected"], e["errata_entry"]) == (c.printed, c.corrected, c.errata_id)

    def exact(obj, key=None):  # numbers in evidence: integers or "p/q" strings (timings aside)
        if isinstance(obj, dict):
            return all(exact(v, k) for k, v in obj.items())
        if isinstance(obj, list):
            return all(exact(v, key) for v in obj)
        return not isinstance(obj, float) or key == "seconds"
    assert all(exact(r["evidence"]) for r in rep["claims"])


SRC = Source("000", "§0", "Toy 1")


def toy(id, **kw):
    kw.setdefault("kind", "lemma")
    kw.setdefault("statement", "a toy statement")
    kw.setdefault("generate", lambda src: {"x": src.integer(0, 9)})
    kw.setdefault("check", lambda inst: Outcome(True, "", {"x": inst["x"]}))
    return claim(id=id, source=kw.pop("source", SRC), **kw)


def test_report_failures_and_escaping(monkeypatch, tmp_path, capsys):
    import exactchiral.claims as claims_pkg
    from exactchiral import report

    claims = [toy("toy/fails", check=lambda inst: Outcome(False, "x = 3 | fails\nhere", {"x": inst["x"]})),
              toy("toy/crashes", check=lambda inst: 1 / 0),
              toy("toy/pipe", source=Source("000", "§a|b", "Toy 2"))]
    monkeypatch.setattr(claims_pkg, "all_claims", lambda: claims)
    monkeypatch.setattr(report, "all_claims", lambda: claims)
    path = tmp_path / "f.md"
    assert cli.main(["verify", "--instances", "3", "--report", str(path), "--quiet"]) == 1
    capsys.readouterr()
    md = path.read_text()
    assert "## Errata\n\nNone in this run." in md
    failures = md.split("\n## Failures\n", 1)[1]
    assert "* `toy/fails` **refuted**: " in failures and "x = 3 \\| fails here" in failures
    assert "* `toy/crashes` **error**: " in failures and "ZeroDivisionError" in failures
    assert "toy/pipe" not in failures
    assert "| seed 000 §a\\|b Toy 2 |" in md  # a '|' in a cell does not break the table
    assert set(table_rows(md)) == {"toy/fails", "toy/crashes", "toy/pipe"}


def test_progress_on_a_terminal_only(monkeypatch, capsys):
    ids = ["chiral-domain/lemma-4/1", "chiral-domain/lemma-4/2"]
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    assert cli.main(["verify", "--only", *ids, "--instances", "1"]) == 0
    err = capsys.readouterr().err
    assert "[1/2] chiral-domain/lemma-4/1" in err and "[2/2] chiral-domain/lemma-4/2" in err
    for quiet in (["--quiet"], ["--json"]):
        assert cli.main(["verify", "--only", *ids, "--instances", "1", *quiet]) == 0
        assert "[1/2]" not in capsys.readouterr().err
    monkeypatch.setattr(sys.stderr, "isatty", lambda: False)
    assert cli.main(["verify", "--only", *ids, "--instances", "1"]) == 0
    assert "[1/2]" not in capsys.readouterr().err


# ---------------------------------------------------------------------------------------------------------------
# prove
# ---------------------------------------------------------------------------------------------------------------

def test_prove():
    p = run("prove", "chiral-domain/lemma-4/1", "--json", "--no-cache")
    assert p.returncode == 0, p.stderr
    (res,) = json.loads(p.stdout)
    assert res["claim"] == "chiral-domain/lemma-4/1" and res["proof"] == get_claim(res["claim"]).proof
    assert res["ok"] is True and res["cached"] is False and res["identities"]
    assert all(i["zero"] and i["terms_left"] == 0 and i["terms_expanded"] > 0 for i in res["identities"])
    assert res["assumptions"] and res["argument"] and isinstance(res["seconds"], float)
    # the result is now recorded (in the session's private cache) and reused
    again = json.loads(run("prove", "chiral-domain/lemma-4/1", "--json").stdout)[0]
    assert again["cached"] is True and again["identities"] == res["identities"]
    text = run("prove", "chiral-domain/lemma-4/*")
    assert text.returncode == 0
    lines = text.stdout.strip().splitlines()
    assert lines[-1] == "3/3 proofs passed"
    assert re.match(r"ok +chiral-domain/lemma-4/1 +\S+ +\d+ identities, \d+ terms expanded, [\d.]+s", lines[0])
    bad = run("prove", "no/such-claim")
    assert bad.returncode == 2 and "no claim matches" in bad.stderr
    no_traceback(bad)


# ---------------------------------------------------------------------------------------------------------------
# check
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, question, answer", [
    ("example3_printed.json", "chiral-reconstruction", True),  # ERRATA E2
    ("example3_corrected.json", "chiral-reconstruction", False),
    ("train_track.json", "in-chiral-domain", [False, False]),
    ("train_track.json", "chiral-domain-nonempty", False),
])
def test_check_examples(name, question, answer):
    p = run("check", EXAMPLES / name, "--question", question, "--json")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    batch = {"method", "exact", "domain_nonempty", "signs_by_stage", "points_past_the_float_filter"}
    assert set(out) == {"question", "answer", "witness", "certificate", "checked"} | (
        batch if question == "in-chiral-domain" else set())
    assert out["question"] == question and out["answer"] == answer and out["checked"] is True
    if answer is True:
        assert len(out["witness"]["H"]) == 4 and out["certificate"] is None
    elif answer is False:
        assert out["witness"] is None and out["certificate"]


def test_check_text_output_and_module_entry_point():
    for module in (False, True):
        p = run("check", EXAMPLES / "example3_printed.json", "-q", "chiral-reconstruction", module=module)
        assert p.returncode == 0, p.stderr
        lines = p.stdout.splitlines()
        assert lines[0] == "question: chiral-reconstruction"
        assert lines[1] == "answer:   True" and lines[2] == "checked:  True"
        assert lines[3].startswith("witness:  ") and json.loads(lines[3][10:])["H"]
    p = run("check", EXAMPLES / "example3_corrected.json", "-q", "chiral-reconstruction")
    assert p.returncode == 0 and "answer:   False" in p.stdout and "certificate: " in p.stdout


def test_check_a_file_built_here(tmp_path):
    f = tmp_path / "mine.json"
    f.write_text(json.dumps({"schema": "exactchiral-instance/1",
                             "cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]],
                                         [[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]]],
                             "points": [[0.5, "1/3", 2, 1], [0, 0, -2, 1], [0, 0, -1, -1]]}))
    out = json.loads(run("check", f, "-q", "in-chiral-domain", "--json").stdout)
    # both cameras look along +z: (x, y, 2) in front; (0, 0, -2) behind; (0, 0, -1, -1) ~ (0, 0, 1, 1) in front
    assert out["answer"] == [True, False, True] and out["checked"] is True
    out = json.loads(run("check", f, "-q", "signed", "--json").stdout)
    assert out["answer"] is True and out["checked"] is True


@pytest.mark.parametrize("content, question, words", [
    ('{"points": [[1, 0, 0, "__import__(\'os\').system(\'x\')"]]}', "in-chiral-domain", r"points\[0\]\[3\]"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0]]]}', "chiral-domain-nonempty", r"cameras\[0\].*3x4"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, NaN, 0]]]}', "chiral-domain-nonempty",
     r"cameras\[0\]\[2\]\[2\].*NaN"),
    ('{"points": [[%s, 0, 0, 1]]}' % ("1" * 100_000), "in-chiral-domain", r"points\[0\]\[0\].*exceeds"),
    ('{"points": ' + "[" * 100 + "]" * 100 + "}", "in-chiral-domain", "nesting"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]', "chiral-domain-nonempty", "not valid JSON"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]}', "in-chiral-domain", r"needs.*\['points'\]"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]}', "frobnicate", "unknown question"),
])
def test_check_errors_exit_2_with_a_clear_message(tmp_path, content, question, words):
    f = tmp_path / "bad.json"
    f.write_text(content)
    p = run("check", f, "-q", question, "--json")
    # issue 16: with --json the error is also one JSON object on stdout, the same message as the stderr line
    err = json.loads(p.stdout)
    assert p.returncode == 2 and set(err) == {"error", "field"}
    assert p.stderr == f"exactchiral: error: {err['error']}\n"
    assert re.search(words, p.stderr), p.stderr
    no_traceback(p)
    if question == "frobnicate":
        assert "chiral-reconstruction" in p.stderr and "epipolar-segment" in p.stderr


def test_check_missing_file_and_usage():
    p = run("check", "/nonexistent/instance.json", "-q", "signed")
    assert p.returncode == 2 and "cannot read" in p.stderr
    no_traceback(p)
    p = run("check", EXAMPLES / "train_track.json")  # --question is required
    assert p.returncode == 2 and "--question" in p.stderr


# ---------------------------------------------------------------------------------------------------------------
# search
# ---------------------------------------------------------------------------------------------------------------

def test_search_list():
    p = run("search", "list")
    assert p.returncode == 0
    for name in (COLLINEAR, "chiral-domain/two-view-signed-is-chiral", "chiral-domain/three-view-signed-is-chiral"):
        assert re.search(rf"^{re.escape(name)}\n    \S", p.stdout, re.M)


def search_json(out_dir, *extra):
    p = run("search", COLLINEAR, "--max-tries", "50", "--no-shrink", "--out", out_dir, "--json", *extra)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def test_search_writes_rechecked_files_and_is_deterministic(tmp_path):
    out = search_json(tmp_path / "a")
    assert out["target"] == COLLINEAR
    (run1,) = out["runs"]
    assert run1["seed"] == 0 and run1["hit"] is True and run1["rechecked_from_file"] is True
    stem = "chiral-domain_three-collinear-view-signed-is-chiral_seed0"
    assert run1["files"] == {"json": str(tmp_path / "a" / f"{stem}.json"),
                             "python": str(tmp_path / "a" / f"{stem}.py"),
                             "latex": str(tmp_path / "a" / f"{stem}.tex")}
    data = json.loads(Path(run1["files"]["json"]).read_text())
    assert data["claim"] == COLLINEAR and data["certificate"]["no_chiral_certificate"]
    # the written instance answers "no" to the check command, independently checked
    chk = json.loads(run("check", run1["files"]["json"], "-q", "chiral-reconstruction", "--json").stdout)
    assert chk["answer"] is False and chk["checked"] is True
    # same seed, same files; serial = --workers 2
    out2 = search_json(tmp_path / "b", "--workers", "2")
    (run2,) = out2["runs"]
    assert run2["tries"] == run1["tries"] and run2["max_abs_entry"] == run1["max_abs_entry"]
    for k in ("json", "python", "latex"):
        assert Path(run1["files"][k]).read_bytes() == Path(run2["files"][k]).read_bytes()


def test_search_seeds_state_and_no_hit(tmp_path):
    out = search_json(tmp_path, "--seed", "2", "--seeds", "3")
    assert [r["seed"] for r in out["runs"]] == [2, 3, 4] and all(r["hit"] for r in out["runs"])
    assert len({Path(r["files"]["json"]).read_text() for r in out["runs"]}) == 3
    # --state: a rerun returns the same hit
    state = tmp_path / "state.json"
    a = search_json(tmp_path / "s1", "--seed", "4", "--state", state)
    assert json.loads(state.read_text())["seed"] == 4
    b = search_json(tmp_path / "s2", "--seed", "4", "--state", state)
    assert a["runs"][0]["tries"] == b["runs"][0]["tries"]
    assert Path(a["runs"][0]["files"]["json"]).read_text() == Path(b["runs"][0]["files"]["json"]).read_text()
    # a true statement: no hit, exit 0, text output
    p = run("search", "chiral-domain/two-view-signed-is-chiral", "--max-tries", "20", "--out", tmp_path / "n")
    assert p.returncode == 0 and re.fullmatch(r"seed 0: no hit in 20 tries \([\d.]+s\)\n", p.stdout)
    assert not (tmp_path / "n").exists()
    p = run("search", "no/such-target")
    assert p.returncode == 2 and "unknown search target" in p.stderr
    no_traceback(p)


def test_search_command_shrinks_the_hit(tmp_path, capsys):
    """In-process with a toy conjecture (the real targets take ~20 s or more to shrink)."""
    from exactchiral import search as S

    S.predicate_target("toy/cli-sum-below-50", "the entries sum to less than 50",
                       lambda src: [src.integer(-1000, 1000) for _ in range(src.integer(1, 6))],
                       lambda xs: sum(xs) < 50, to_data=lambda xs: {"comment": json.dumps(xs)},
                       from_data=lambda d: json.loads(d["comment"]), entries=list, with_entries=lambda xs, e: list(e))
    args = ["search", "toy/cli-sum-below-50", "--max-tries", "200", "--out", str(tmp_path), "--json"]
    assert cli.main(args) == 0
    (r,) = json.loads(capsys.readouterr().out)["runs"]
    assert r["hit"] and r["rechecked_from_file"]
    shrunk = json.loads(json.loads(Path(r["files"]["json"]).read_text())["comment"])
    assert sum(shrunk) == 50 and r["max_abs_entry"] == max(map(abs, shrunk)) <= 50
    assert cli.main(args[:-1] + ["--no-shrink", "--out", str(tmp_path / "raw")]) == 0
    line = capsys.readouterr().out
    raw = json.loads(json.loads(Path(tmp_path / "raw" / "toy_cli-sum-below-50_seed0.json").read_text())["comment"])
    assert sum(raw) >= 50 and raw != shrunk and f"; max |entry| {max(map(abs, raw))};" in line


def test_search_command_on_a_dask_scheduler(tmp_path, capsys, monkeypatch):
    import dask.distributed as distributed  # in the test extra
    from exactchiral import search as S

    monkeypatch.setattr(S, "CHUNK", 3)  # several chunks on the cluster at once
    base_args = ["search", COLLINEAR, "--seed", "4", "--max-tries", "30", "--no-shrink", "--json"]
    assert cli.main([*base_args, "--out", str(tmp_path / "serial")]) == 0
    serial = json.loads(capsys.readouterr().out)["runs"][0]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        assert cli.main([*base_args, "--out", str(tmp_path / "dask"), "--scheduler",
                         cluster.scheduler_address]) == 0
    dask = json.loads(capsys.readouterr().out)["runs"][0]
    assert serial["hit"] and dask["tries"] == serial["tries"]
    assert Path(dask["files"]["json"]).read_text() == Path(serial["files"]["json"]).read_text()
