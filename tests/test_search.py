"""Counterexample search (exactchiral.search): verified hits, reproducibility by seed, serial = parallel = Dask,
stop and resume, shrinking, and the files written for a hit (re-checked from the file alone)."""

import json
import random
import runpy
from pathlib import Path

import pytest

from exactchiral.errors import InputError
import sympy as sp

from exactchiral import search as S
from exactchiral.claims.base import jsonable
from exactchiral.io import load_instance

COLLINEAR = "chiral-domain/three-collinear-view-signed-is-chiral"  # hits within a few tries
TWO_VIEW = "chiral-domain/two-view-signed-is-chiral"  # never hits (seed 000 Theorem 9)


def data(tgt_name, inst):
    S.load_targets()
    return jsonable(S.TARGETS[tgt_name].to_data(inst))


def key(r: S.SearchResult):
    """What a search returns, as comparable data."""
    return (r.hit, r.index, r.tries, data(r.target, r.instance) if r.hit else None,
            jsonable(r.outcome.evidence) if r.hit else None)


# independent checks of a hit (sympy, from the instance data alone)

def Q(x):
    return sp.Rational(str(x))


def sgn(x) -> int:
    return int(bool(x > 0)) - int(bool(x < 0))


def ray(A):
    return A[:, :3].det() * A[2, :].T


def centre(A):
    c = [(-1) ** (i + 1) * A[:, [j for j in range(4) if j != i]].det() for i in range(4)]
    return sp.Matrix(c) / c[3]


def motzkin_ok(strict_rows, nonstrict_rows, y) -> bool:
    yS, yB = [Q(x) for x in y["y_strict"]], [Q(x) for x in y["y_nonstrict"]]
    if len(yS) != len(strict_rows) or len(yB) != len(nonstrict_rows) or y.get("y_equal"):
        return False
    if any(v < 0 for v in yS + yB) or all(v == 0 for v in yS):
        return False
    total = sp.zeros(4, 1)
    for v, r in list(zip(yS, strict_rows)) + list(zip(yB, nonstrict_rows)):
        total += v * r
    return total == sp.zeros(4, 1)


def verify_counterexample(d: dict) -> None:
    """d: instance-file data with its certificate.  Three collinear centres, a signed reconstruction, and Motzkin
    multipliers showing that both linear systems of Theorem 6 are infeasible: no H makes it chiral."""
    cams = [sp.Matrix([[Q(x) for x in r] for r in M]) for M in d["cameras"]]
    pts = [sp.Matrix([Q(x) for x in q]) for q in d["points"]]
    assert len(cams) == 3 and all(A[:, :3].det() != 0 for A in cams)
    cs = [centre(A) for A in cams]
    assert sp.Matrix.hstack(*cs).rank() == 2  # collinear centres
    S_ = [[sgn((ray(A).T * q)[0]) for q in pts] for A in cams]
    assert all(len(set(row)) == 1 and row[0] != 0 for row in S_)  # signed, off every principal plane
    assert d["certificate"]["sigma"] == [row[0] for row in S_]
    cert = d["certificate"]["no_chiral_certificate"]
    # the certificate is for the points signed by camera 1 (q_k -> sign(n_1^T q_k) q_k)
    assert cert["flips"] == [k for k in range(len(pts)) if S_[0][k] < 0]
    signed = [q * S_[0][k] for k, q in enumerate(pts)]
    sigma = [sgn((ray(A).T * signed[0])[0]) for A in cams]
    strict = [s * c for s, c in zip(sigma, cs)]
    assert motzkin_ok(strict, signed, cert["T1"]) and motzkin_ok(strict, [-q for q in signed], cert["T2"])


# ---------------------------------------------------------------------------------------------------------------
# search
# ---------------------------------------------------------------------------------------------------------------

def test_targets_are_registered():
    S.load_targets()
    assert {COLLINEAR, TWO_VIEW, "chiral-domain/three-view-signed-is-chiral"} <= set(S.TARGETS)
    with pytest.raises(KeyError, match="unknown search target"):
        S.search("no/such-target")


def test_a_hit_is_a_verified_counterexample():
    r = S.search(COLLINEAR, seed=0, max_tries=50)
    assert r.hit and r.outcome.ok and r.tries == r.index + 1
    verify_counterexample({**data(COLLINEAR, r.instance), "certificate": jsonable(r.outcome.evidence)})


def test_the_hit_is_the_smallest_index():
    """Try i draws from random.Random(f"{seed}|{target}|{i}") (README); the hit is the first refuting try."""
    tgt = S.TARGETS[COLLINEAR]
    for seed in (0, 4):
        r = S.search(COLLINEAR, seed=seed, max_tries=100)
        refuting = []
        for i in range(r.index + 1):
            src = S.DrawSource(rng=random.Random(f"{seed}|{COLLINEAR}|{i}"))
            try:
                inst = tgt.generate(src)
            except S.GenerationFailed:
                continue
            if tgt.refutes(inst).ok:
                refuting.append(i)
        assert refuting == [r.index]
    assert S.search(COLLINEAR, seed=4, max_tries=100).index > 0  # the first tries do not all hit


def test_no_hit_for_a_true_statement():
    r = S.search(TWO_VIEW, seed=0, max_tries=30)
    assert not r.hit and r.tries == 30 and r.instance is None


def test_same_seed_same_result_and_seeds_differ():
    a, b = S.search(COLLINEAR, seed=3, max_tries=50), S.search(COLLINEAR, seed=3, max_tries=50)
    assert key(a) == key(b) and a.draws == b.draws
    c = S.search(COLLINEAR, seed="3", max_tries=50)  # the seed's text is what counts
    assert key(c)[1:] == key(a)[1:]
    others = {json.dumps(key(S.search(COLLINEAR, seed=s, max_tries=50))[3]) for s in range(4)}
    assert len(others) == 4


def test_serial_equals_parallel(monkeypatch):
    seed = 4  # first hit at a later index
    serial = S.search(COLLINEAR, seed=seed, max_tries=300)
    assert serial.hit and serial.index > 0
    for chunk in (1, 3, S.CHUNK):  # small chunks: several in flight, later ones may finish first
        monkeypatch.setattr(S, "CHUNK", chunk)
        par = S.search(COLLINEAR, seed=seed, max_tries=300, workers=2)
        assert key(par) == key(serial), chunk
        assert key(S.search(COLLINEAR, seed=seed, max_tries=300)) == key(serial)
    monkeypatch.setattr(S, "CHUNK", 5)
    none = [S.search(TWO_VIEW, seed=1, max_tries=12, workers=w) for w in (1, 2)]
    assert key(none[0]) == key(none[1]) and none[0].tries == 12


def test_dask_localcluster_equals_serial(monkeypatch):
    import dask.distributed as distributed  # in the test extra
    monkeypatch.setattr(S, "CHUNK", 2)
    serial = S.search(COLLINEAR, seed=4, max_tries=60)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        dask = S.search(COLLINEAR, seed=4, max_tries=60, scheduler=cluster.scheduler_address)
        none = S.search(TWO_VIEW, seed=0, max_tries=6, scheduler=cluster.scheduler_address)
    assert key(dask) == key(serial) and serial.hit
    assert not none.hit and none.tries == 6


def recording_try(monkeypatch, interrupt_at=None):
    """Record the tried indices; raise KeyboardInterrupt (once) when trying index ``interrupt_at``."""
    tried, interrupted = [], []
    real = S._try

    def rec(tgt, seed, i):
        tried.append(i)
        if i == interrupt_at and not interrupted:
            interrupted.append(i)
            raise KeyboardInterrupt
        return real(tgt, seed, i)
    monkeypatch.setattr(S, "_try", rec)
    return tried


def test_stop_and_resume(tmp_path, monkeypatch):
    monkeypatch.setattr(S, "CHUNK", 4)
    full = S.search(COLLINEAR, seed=4, max_tries=200)
    assert full.index >= 10
    state = tmp_path / "state.json"
    tried = recording_try(monkeypatch, interrupt_at=9)

    # stopped (Ctrl-C) during the third chunk: the state records the two finished chunks
    with pytest.raises(KeyboardInterrupt):
        S.search(COLLINEAR, seed=4, max_tries=200, state_file=str(state))
    assert json.loads(state.read_text()) == {"target": COLLINEAR, "seed": 4, "next": 8}
    assert tried == list(range(10))

    # resumed: starts at try 8 and returns what the uninterrupted run returns
    tried.clear()
    resumed = S.search(COLLINEAR, seed=4, max_tries=200, state_file=str(state))
    assert tried[0] == 8 and min(tried) == 8
    assert (resumed.index, data(COLLINEAR, resumed.instance)) == (full.index, data(COLLINEAR, full.instance))

    # run again on the finished state: the same hit, not a later one
    again = S.search(COLLINEAR, seed=4, max_tries=200, state_file=str(state))
    assert (again.index, data(COLLINEAR, again.instance)) == (full.index, data(COLLINEAR, full.instance))

    # a state file of another seed or target is refused, naming what it was written for (issue 16)
    tried.clear()
    with pytest.raises(InputError, match="written for seed 4"):
        S.search(COLLINEAR, seed=0, max_tries=200, state_file=str(state))
    with pytest.raises(InputError, match=f"written for target {COLLINEAR!r}"):
        S.search(TWO_VIEW, seed=4, max_tries=200, state_file=str(state))
    assert tried == []


def test_a_finished_search_without_hit_resumes_past_its_end(tmp_path):
    state = tmp_path / "s.json"
    r1 = S.search(TWO_VIEW, seed=0, max_tries=10, state_file=str(state))
    assert not r1.hit and json.loads(state.read_text())["next"] == 10
    r2 = S.search(TWO_VIEW, seed=0, max_tries=14, state_file=str(state))  # only tries 10..13 are new
    assert not r2.hit and r2.tries == 14


def test_progress_reports_every_chunk(monkeypatch):
    monkeypatch.setattr(S, "CHUNK", 5)
    seen = []
    S.search(TWO_VIEW, seed=0, max_tries=12, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(5, 12), (10, 12), (12, 12)]


# ---------------------------------------------------------------------------------------------------------------
# shrinking
# ---------------------------------------------------------------------------------------------------------------

def _toy_generate(src):
    n = src.integer(1, 8)
    return [src.integer(-1000, 1000) for _ in range(n)]


def toy_target():
    """Conjecture: "sum(x) < 50" for lists of integers — false; its minimal counterexamples sum to exactly 50."""
    return S.predicate_target(
        "toy/sum-below-50", "the entries sum to less than 50", _toy_generate, lambda xs: sum(xs) < 50,
        to_data=lambda xs: {"comment": json.dumps(xs)}, from_data=lambda d: json.loads(d["comment"]),
        entries=lambda xs: list(xs), with_entries=lambda xs, e: list(e))


def test_shrink_a_predicate_target():
    tgt = toy_target()
    r = S.search(tgt.name, seed=0, max_tries=100)
    assert r.hit and sum(r.instance) >= 50
    inst, out = S.shrink(tgt, r)
    assert out.ok and sum(inst) >= 50 and inst == tgt.from_data(tgt.to_data(inst))
    # the shrunk instance is locally minimal: no entry can move towards 0 and keep the counterexample
    assert sum(inst) == 50 and all(x >= 0 for x in inst)
    assert all(sum(inst[:k] + [c] + inst[k + 1:]) < 50 for k in range(len(inst)) for c in S._candidates(inst[k]))
    assert sum(abs(x) for x in inst) <= sum(abs(x) for x in r.instance)
    inst2, out2, draws = S.shrink_draws(tgt, r.draws)
    assert out2.ok and inst2 == _toy_generate(S.DrawSource(replay=draws))  # the draws reproduce it
    assert sum(abs(x) for x in draws) <= sum(abs(x) for x in r.draws)


def test_shrink_a_real_counterexample():
    tgt = S.TARGETS[COLLINEAR]
    r = S.search(COLLINEAR, seed=0, max_tries=50)
    inst, out = S.shrink_integer_instance(tgt, r.instance, max_rounds=3)
    assert out.ok
    before, after = tgt.entries(r.instance), tgt.entries(inst)
    assert len(after) == len(before) and all(abs(a) <= abs(b) for a, b in zip(after, before))
    assert sum(map(abs, after)) < sum(map(abs, before))
    verify_counterexample({**data(COLLINEAR, inst), "certificate": jsonable(out.evidence)})


# ---------------------------------------------------------------------------------------------------------------
# the files of a hit
# ---------------------------------------------------------------------------------------------------------------

def test_write_hit_and_recheck_from_the_file(tmp_path):
    tgt = S.TARGETS[COLLINEAR]
    r = S.search(COLLINEAR, seed=1, max_tries=50)
    files = S.write_hit(tgt, r.instance, r.outcome, tmp_path, "hit")
    assert files == {"json": str(tmp_path / "hit.json"), "python": str(tmp_path / "hit.py"),
                     "latex": str(tmp_path / "hit.tex")}
    # the instance file: schema, claim, data, certificate; it parses as an instance and verifies independently
    raw = json.loads(Path(files["json"]).read_text())
    assert raw["schema"] == "exactchiral-instance/1" and raw["claim"] == COLLINEAR
    verify_counterexample(raw)
    inst = load_instance(files["json"])
    assert [M.to_strings() for M in inst["cameras"]] == data(COLLINEAR, r.instance)["cameras"]
    assert S.recheck_file(files["json"]).ok
    # the Python snippet rebuilds the same reconstruction
    ns = runpy.run_path(files["python"])
    rec = ns["reconstruction"]
    assert data(COLLINEAR, rec) == data(COLLINEAR, r.instance)
    # the LaTeX: one bmatrix per camera and per point, with the entries
    tex = Path(files["latex"]).read_text()
    assert tex.count("\\begin{bmatrix}") == 3 + r.instance.n
    first_row = " & ".join(str(x) for x in data(COLLINEAR, r.instance)["cameras"][0][0])
    assert f"A_{{1}} = \\begin{{bmatrix}} {first_row} \\\\" in tex
    # a tampered file is not re-confirmed: add the first point with the opposite sign (no longer signed)
    raw["points"].append([f"-{x}" if not x.startswith("-") else x[1:] for x in map(str, raw["points"][0])])
    bad = tmp_path / "tampered.json"
    bad.write_text(json.dumps(raw))
    assert not S.recheck_file(bad).ok
