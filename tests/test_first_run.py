"""The command line as a new user meets it (issue 16): one-line errors with exit 2 for every bad input, path and
option; true help; progress where it belongs; verify lines that fit 100 columns."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXE = shutil.which("exactchiral")
EXAMPLES = ROOT / "examples" / "instances"
COLLINEAR = "chiral-domain/three-collinear-view-signed-is-chiral"
THREE_VIEW = "chiral-domain/three-view-signed-is-chiral"


def run(*args, timeout=120, **kw):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT, **kw)


def one_line_error(p, *words):
    """Exit 2, exactly one line on stderr, no traceback, the words in it."""
    assert p.returncode == 2, (p.returncode, p.stdout[-500:], p.stderr[-500:])
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("exactchiral: error: "), p.stderr
    assert "Traceback" not in p.stderr
    for w in words:
        assert re.search(w, lines[0]), (w, lines[0])
    return lines[0]


def test_a_non_utf8_instance_file(tmp_path):
    f = tmp_path / "latin1.json"
    f.write_bytes('{"comment": "caf\xe9", "cameras": [[[1,0,0,0],[0,1,0,0],[0,0,1,0]]]}'.encode("latin-1"))
    one_line_error(run("check", f, "-q", "chiral-domain-nonempty"), re.escape(str(f)), "not UTF-8", "0xe9")


def test_json_errors_are_one_object_on_stdout_too(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{"cameras": [[[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0]]]}')
    p = run("check", f, "-q", "chiral-domain-nonempty", "--json")
    line = one_line_error(p, r"cameras\[0\] \(A_1\)", "rank 2")
    assert json.loads(p.stdout) == {"error": line[len("exactchiral: error: "):], "field": None}
    p = run("search", COLLINEAR, "--max-tries", "0", "--json")
    one_line_error(p, "--max-tries")
    assert json.loads(p.stdout) == {"error": "--max-tries must be a positive integer, got 0", "field": "--max-tries"}


def test_verify_report_into_a_missing_directory_fails_before_any_claim_runs(tmp_path):
    t0 = time.perf_counter()
    p = run("verify", "--report", tmp_path / "no" / "such" / "dir" / "r.md")
    one_line_error(p, "--report", "does not exist")
    assert p.stdout == "" and time.perf_counter() - t0 < 20  # no claim ran (the catalogue takes ~30 s)
    (tmp_path / "file").write_text("x")
    one_line_error(run("verify", "--report", tmp_path / "file" / "r.md", "--only", "chiral-domain/lemma-4/1"),
                   "is not a directory")
    one_line_error(run("verify", "--report", tmp_path, "--only", "chiral-domain/lemma-4/1"), "is a directory")


def test_search_out_below_a_regular_file(tmp_path):
    (tmp_path / "plain").write_text("not a directory")
    one_line_error(run("search", COLLINEAR, "--out", tmp_path / "plain" / "hits", "--max-tries", "50"),
                   "--out", "is not a directory")


def test_search_state_files_that_cannot_be_used(tmp_path):
    one_line_error(run("search", COLLINEAR, "--state", tmp_path / "missing" / "s.json", "--max-tries", "5"),
                   "--state", "does not exist")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    one_line_error(run("search", COLLINEAR, "--state", bad, "--max-tries", "5"), "not a search state file")
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"target": THREE_VIEW, "seed": 0, "next": 3}))
    one_line_error(run("search", COLLINEAR, "--state", other, "--max-tries", "5"),
                   f"written for target '{THREE_VIEW}'")


def test_search_options_must_be_positive():
    for opt in ("--max-tries", "--workers", "--seeds"):
        for v in ("0", "-3"):
            one_line_error(run("search", COLLINEAR, opt, v), opt, "positive")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_search_scheduler_where_nothing_listens():
    import distributed  # noqa: F401  (in the test extra)
    t0 = time.perf_counter()
    p = run("search", COLLINEAR, "--scheduler", f"tcp://127.0.0.1:{_free_port()}", "--max-tries", "10")
    one_line_error(p, "--scheduler", "no Dask scheduler answered within 5 s")
    assert time.perf_counter() - t0 < 60


def test_ctrl_c_during_a_search_reports_the_tries_and_the_saved_state(tmp_path):
    state = tmp_path / "s.json"
    proc = subprocess.Popen([EXE, "search", THREE_VIEW, "--state", str(state), "--max-tries", "10000000",
                             "--seed", "12345"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            # a foreground process, as a user's Ctrl-C reaches it: a shell's background job (`cmd &`
                            # without job control) inherits SIGINT ignored, and the search then rightly ignores it
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 60
    while not state.exists() and time.time() < deadline:  # the first chunk of tries is done
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 2 and "Traceback" not in err
    line = err.strip().splitlines()[-1]
    assert re.search(r"interrupted: seed 12345, \d+ tries done", line), err
    assert f"state saved in {state}: rerun the same command to resume" in line
    saved = json.loads(state.read_text())
    assert saved["target"] == THREE_VIEW and saved["next"] > 0


def test_check_list_and_check_help_are_true():
    p = run("check", "--list")
    assert p.returncode == 0
    from exactchiral.check import QUESTIONS

    for name, q in QUESTIONS.items():
        assert name in p.stdout
        for k in q.needs:
            assert k.replace("|", " or ") in p.stdout
    rows = json.loads(run("check", "--list", "--json").stdout)
    assert {r["question"] for r in rows} == set(QUESTIONS)
    assert all(set(r) == {"question", "needs", "optional", "description"} for r in rows)
    h = run("check", "--help").stdout
    assert "--list" in h and "--list x" not in h
    one_line_error(run("check", EXAMPLES / "train_track.json"), "--question")
    one_line_error(run("check", EXAMPLES / "train_track.json", "-q", "frobnicate"), "unknown question",
                   "chiral-reconstruction")


def test_paper_options_offer_only_papers_that_exist():
    from exactchiral.claims import all_claims

    papers = {c.paper for c in all_claims()}
    for cmd in ("list", "verify"):
        h = re.sub(r"-\n\s*", "-", run(cmd, "--help").stdout)  # argparse wraps lines at hyphens
        offered = set(re.findall(r"\b(chiral-domain|triggs|hartley-mundy|cones)\b", h))
        assert offered == papers, (cmd, offered)
    one_line_error(run("list", "--paper", "cones"), "unknown paper 'cones'")


def test_prove_a_claim_without_a_proof_says_so():
    one_line_error(run("prove", "chiral-domain/section-3/not-intersection"), "has no symbolic proof")
    one_line_error(run("prove", "no/such/claim"), "no claim matches")


def test_center_on_principal_plane_arrangements_with_the_default_min_m():
    from hypothesis import given, settings

    from exactchiral import strategies as xst

    @settings(max_examples=10)
    @given(xst.arrangements(kind="center-on-principal-plane"))
    def t(arr):
        assert arr.m >= 2 and arr[0].principal_plane.dot(arr[1].center) == 0
    t()
    with pytest.raises(ValueError, match="needs m >= 2"):
        xst.arrangements(m=1, kind="center-on-principal-plane")


def test_verify_lines_fit_100_columns():
    p = run("verify", "--paper", "triggs", "--instances", "1")
    assert p.returncode == 0
    long = [ln for ln in p.stdout.splitlines() if len(ln) > 100]
    assert not long, long[:3]
    assert any(ln.startswith("erratum") for ln in p.stdout.splitlines())
    assert re.search(r"^ {10}\[(error|typo|reading)\] ", p.stdout, re.M) or "erratum" in p.stdout


def test_progress_only_on_a_terminal_unless_forced():
    quiet = run("verify", "--only", "chiral-domain/lemma-4/1", "--instances", "2")
    assert quiet.stderr == ""  # stderr is a pipe here: no progress
    forced = run("verify", "--only", "chiral-domain/lemma-4/1", "--instances", "2", "--progress")
    untimed = lambda out: re.sub(r"\(\d+\.\d+s\)", "", out)  # noqa: E731
    assert "[1/1] chiral-domain/lemma-4/1" in forced.stderr and untimed(forced.stdout) == untimed(quiet.stdout)


def test_search_shrinking_reports_its_progress_and_time(tmp_path, monkeypatch, capsys):
    """In process, on a toy target whose counterexamples shrink in a few steps (a real target's shrinking takes a
    minute): the shrinking rounds are reported on stderr with their time, and the summary line gives it."""
    from exactchiral import cli, search as S
    from exactchiral.numbers import Vector

    def gen(src):
        return {"points": [Vector([src.integer(-40, 40) for _ in range(3)] + [1])]}

    def data(inst):
        return {"points": inst["points"]}
    toy = S.predicate_target("toy/no-big-first-entry", "the first entry is below 7", gen,
                             lambda inst: inst["points"][0][0] < 7, data, lambda d: {"points": d["points"]},
                             entries=lambda inst: [int(x) for x in inst["points"][0][:3]],
                             with_entries=lambda inst, e: {"points": [Vector(list(e) + [1])]})
    monkeypatch.setitem(S.TARGETS, toy.name, toy)
    monkeypatch.setattr(S, "load_targets", lambda: None)
    monkeypatch.setattr(S, "_get", lambda name, payload=None: S.TARGETS[name])
    code = cli.main(["search", toy.name, "--out", str(tmp_path), "--max-tries", "50", "--progress"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert re.search(r"shrinking \((draw list|entries)\): \d+ evaluations, size \d+, \d+\.\ds", err), err
    assert re.search(r"shrunk in \d+\.\ds to max \|entry\| 7", out), out
