"""Counterexample search: random search reproducible by seed, shrinking towards small integers, instance files.

A :class:`Target` is a conjecture to break: ``generate(src)`` draws an instance, ``refutes(instance)`` returns an
:class:`~exactchiral.claims.base.Outcome` whose ``ok`` is True when the instance is a *verified* counterexample
(its evidence holds the certificate).  Try ``i`` of a search with seed ``S`` draws from
``random.Random(f"{S}|{target}|{i}")``; the reported hit is the one with the smallest index, so a run with
``workers=N`` (local processes) or on a Dask cluster returns exactly what a serial run returns.  Searches can be
stopped and resumed (``state_file``).

Each hit is shrunk (:func:`shrink_integer_instance`: scale to primitive integers, then greedily move entries
towards 0 while the instance stays a counterexample) and written as an instance file (with its certificate under
``certificate``), a Python snippet and a LaTeX matrix; :func:`recheck_file` re-verifies a written file from the
file alone.
"""

from __future__ import annotations

import json
import random
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from ..outcome import Outcome, jsonable
from ..generate import GenerationFailed
from ..numbers import Matrix, Vector

__all__ = ["Target", "TARGETS", "target", "SearchResult", "search", "shrink_integer_instance", "write_hit",
           "recheck_file", "predicate_target", "shrink", "shrink_draws", "DrawSource"]

CHUNK = 200


@dataclass
class Target:
    """A conjecture to refute.  ``to_data``/``from_data`` map an instance to and from instance-file keys
    (``cameras``, ``points``, ...); ``entries``/``with_entries`` expose its integer entries to the shrinker."""

    name: str
    statement: str
    generate: Callable
    refutes: Callable
    to_data: Callable
    from_data: Callable
    entries: Callable | None = None
    with_entries: Callable | None = None
    #: an optional map to an equivalent counterexample with smaller entries (e.g. a change of projective frame)
    reduce: Callable | None = None


TARGETS: dict = {}


def target(t: Target) -> Target:
    TARGETS[t.name] = t
    return t


@dataclass
class SearchResult:
    target: str
    seed: object
    hit: bool
    tries: int
    index: int | None = None
    instance: object = None
    outcome: Outcome | None = None
    seconds: float = 0.0
    files: dict = field(default_factory=dict)


class DrawSource:
    """A generator source that records its integer draws (``log``), or replays a given list of draws (clamped into
    each requested range; past the end it draws the value of the range closest to 0).  Choices and booleans are
    integer draws too, so a whole instance is a function of its draw list: shrinking the list towards 0 (as
    hypothesis does) shrinks the instance.  Past the end of a replay, draws come from ``random.Random(0)``
    (deterministic; a constant would hang rejection loops)."""

    MAX_DRAWS = 100_000

    def __init__(self, rng: random.Random | None = None, replay: list | None = None):
        self.replay, self.log = replay, []
        self.rng = rng if rng is not None else random.Random(0)

    def integer(self, lo: int, hi: int) -> int:
        k = len(self.log)
        if k >= self.MAX_DRAWS:
            raise GenerationFailed(f"more than {self.MAX_DRAWS} draws")
        if self.replay is not None and k < len(self.replay):
            v = min(max(self.replay[k], lo), hi)
        else:  # recording, or past the end of a replay: deterministic pseudo-random draws
            v = self.rng.randint(lo, hi)
        self.log.append(v)
        return v

    def choice(self, seq):
        return seq[self.integer(0, len(seq) - 1)]

    def boolean(self) -> bool:
        return self.integer(0, 1) == 1


def _source(seed, name: str, i: int) -> DrawSource:
    return DrawSource(rng=random.Random(f"{seed}|{name}|{i}"))


def _try(tgt: Target, seed, i: int):
    src = _source(seed, tgt.name, i)
    try:
        inst = tgt.generate(src)
    except GenerationFailed:
        return None
    out = tgt.refutes(inst)
    return (inst, out, src.log) if out.ok else None


def _chunk(args):
    name, seed, start, stop = args
    tgt = _get(name)
    for i in range(start, stop):
        r = _try(tgt, seed, i)
        if r is not None:
            return i
    return None


def _get(name: str) -> Target:
    load_targets()
    if name not in TARGETS:
        raise KeyError(f"unknown search target {name!r}; targets: {', '.join(sorted(TARGETS))}")
    return TARGETS[name]


def load_targets() -> None:
    import importlib

    for mod in ("exactchiral.search.targets",):
        importlib.import_module(mod)


def search(name: str, seed=0, max_tries: int = 100_000, workers: int = 1, scheduler: str | None = None,
           progress: Callable | None = None, state_file: str | None = None) -> SearchResult:
    """Search target ``name`` for the counterexample of smallest try index below ``max_tries``."""
    tgt = _get(name)
    t0 = time.perf_counter()
    start = read_state(state_file, name, seed) if state_file else 0
    chunks = [(name, seed, a, min(a + CHUNK, max_tries)) for a in range(start, max_tries, CHUNK)]
    hit_index = None
    done = start
    for idx in _map_in_order(_chunk, chunks, workers, scheduler):
        done = min(done + CHUNK, max_tries)
        if progress is not None:
            progress(done, max_tries)
        if state_file:  # no hit below "next": a resumed run returns what an uninterrupted run returns
            Path(state_file).write_text(json.dumps({"target": name, "seed": seed,
                                                    "next": done if idx is None else idx}))
        if idx is not None:
            hit_index = idx
            break
    if hit_index is None:
        return SearchResult(name, seed, False, done, seconds=time.perf_counter() - t0)
    inst, out, draws = _try(tgt, seed, hit_index)
    res = SearchResult(name, seed, True, hit_index + 1, hit_index, inst, out, time.perf_counter() - t0)
    res.draws = draws
    return res


def read_state(state_file, name: str, seed) -> int:
    """The try index a resumed search starts from: 0 when the file does not exist yet; an
    :class:`~exactchiral.errors.InputError` naming the file when its directory is missing, it is not valid JSON,
    or it was written for another target or seed."""
    from ..errors import InputError

    path = Path(state_file)
    if not path.parent.is_dir():
        raise InputError(f"--state {state_file}: directory {str(path.parent)!r} does not exist")
    if path.is_dir():
        raise InputError(f"--state {state_file}: is a directory")
    if not path.exists():
        return 0
    try:
        st = json.loads(path.read_text(encoding="utf-8"))
    except (ValueError, OSError) as e:
        raise InputError(f"--state {state_file}: not a search state file ({e})") from None
    if not isinstance(st, dict) or not {"target", "seed", "next"} <= set(st) or not isinstance(st["next"], int) \
            or isinstance(st["next"], bool) or st["next"] < 0:
        raise InputError(f"--state {state_file}: not a search state file (expected keys target, seed, next)")
    if st["target"] != name:
        raise InputError(f"--state {state_file}: written for target {st['target']!r}, not {name!r}")
    if st["seed"] != seed:
        raise InputError(f"--state {state_file}: written for seed {st['seed']!r}, not {seed!r}")
    return st["next"]


#: seconds to wait for a Dask scheduler to answer before giving up (``--scheduler``)
SCHEDULER_TIMEOUT = 5


def _map_in_order(fn, items, workers: int, scheduler: str | None):
    """Yield fn(item) in item order, computed serially, on local processes, or on a Dask cluster; stops early
    when the consumer stops (the remaining work is cancelled)."""
    if scheduler:
        from ..optional import require

        Client = require("dask.distributed").Client
        try:
            client = Client(scheduler, timeout=SCHEDULER_TIMEOUT)
        except (OSError, TimeoutError, ValueError) as e:
            from ..errors import InputError

            raise InputError(f"--scheduler {scheduler}: no Dask scheduler answered within {SCHEDULER_TIMEOUT} s "
                             f"({type(e).__name__})") from None
        with client:
            futures = client.map(fn, items, pure=False)
            try:
                for f in futures:
                    yield f.result()
            finally:
                client.cancel(futures)
        return
    if workers <= 1:
        for it in items:
            yield fn(it)
        return
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(workers) as ex:
        window = workers * 2
        pending = [ex.submit(fn, it) for it in items[:window]]
        nxt = window
        try:
            while pending:
                res = pending.pop(0).result()
                if nxt < len(items):
                    pending.append(ex.submit(fn, items[nxt]))
                    nxt += 1
                yield res
        finally:
            for p in pending:
                p.cancel()


# --- shrinking --------------------------------------------------------------------------------------------------

def _candidates(v: int) -> list:
    out = []
    for c in (0, 1, -1, 2, -2, 3, -3, v // 2, -((-v) // 2), v - 1 if v > 0 else v + 1):
        if abs(c) < abs(v) or (abs(c) == abs(v) and c > v):
            if c not in out:
                out.append(c)
    return sorted(out, key=lambda c: (abs(c), -c))


def shrink_draws(tgt: Target, draws: list, max_rounds: int = 30, max_evals: int = 3000, progress=None):
    """Shrink the generator's draw list towards 0 (entry by entry, as hypothesis shrinks) while the regenerated
    instance stays a verified counterexample, with at most ``max_evals`` regenerations.  Returns
    (instance, outcome, draws).  ``progress(stage, evaluations, size)`` is called after each round."""
    evals = [0]

    def regen(ds):
        evals[0] += 1
        if evals[0] > max_evals:
            return None
        src = DrawSource(replay=ds)
        try:
            inst = tgt.generate(src)
            out = tgt.refutes(inst)
        except Exception:
            return None
        return (inst, out, src.log) if out.ok else None

    best = regen(draws)
    assert best is not None, "the draws do not reproduce a counterexample"
    cur = list(best[2])
    for _ in range(max_rounds):
        changed = False
        for size in (8, 4, 2):  # zero whole blocks of draws first (as hypothesis does)
            k = 0
            while k + size <= len(cur):
                if any(cur[k:k + size]):
                    r = regen(cur[:k] + [0] * size + cur[k + size:])
                    if r is not None:
                        best, cur, changed = r, list(r[2]), True
                k += size
        k = 0
        while k < len(cur):  # the draw list may change length when an entry changes
            for c in _candidates(cur[k]):
                trial = cur[:k] + [c] + cur[k + 1:]
                r = regen(trial)
                if r is not None:
                    best, cur, changed = r, list(r[2]), True
                    break
            k += 1
        if progress is not None:
            progress("draw list", evals[0], sum(abs(v) for v in cur))
        if not changed:
            break
    return best


def shrink(tgt: Target, result: "SearchResult", progress=None):
    """Draw-list shrinking, then entry-wise shrinking of the instance itself.  Returns (instance, outcome).
    ``progress(stage, evaluations, size)`` reports each round (size: the sum of |draws|, or the largest |entry|)."""
    inst, out, _ = shrink_draws(tgt, result.draws, progress=progress)
    if tgt.entries is not None:
        inst, out = shrink_integer_instance(tgt, inst, progress=progress)
    if tgt.reduce is not None and tgt.entries is not None:
        size = max(abs(e) for e in tgt.entries(inst))
        for _ in range(8):  # alternate equivalence-preserving reduction and entry shrinking while it helps
            red = tgt.reduce(inst)
            o = tgt.refutes(red)
            if not o.ok:  # the reduction must keep a verified counterexample
                break
            red, o = shrink_integer_instance(tgt, red, max_evals=1000, progress=progress)
            new = max(abs(e) for e in tgt.entries(red))
            if new >= size:
                break
            inst, out, size = red, o, new
    return inst, out


def shrink_integer_instance(tgt: Target, inst, max_rounds: int = 50, max_evals: int = 3000, progress=None):
    """Greedy shrinking: replace integer entries by smaller ones (towards 0) while the instance remains a
    verified counterexample, with at most ``max_evals`` checks.  Returns (instance, outcome)."""
    out = tgt.refutes(inst)
    assert out.ok, "shrink needs a counterexample"
    evals = 0
    for _ in range(max_rounds):
        if evals > max_evals:
            break
        changed = False
        ents = tgt.entries(inst)
        for k in range(len(ents)):
            for c in _candidates(ents[k]):
                trial = list(ents)
                trial[k] = c
                evals += 1
                try:
                    cand = tgt.with_entries(inst, trial)
                    o = tgt.refutes(cand)
                except Exception:
                    continue
                if o.ok:
                    inst, out, ents, changed = cand, o, trial, True
                    break
        if progress is not None:
            progress("entries", evals, max((abs(e) for e in ents), default=0))
        if not changed:
            break
    return inst, out


# --- writing and re-checking ------------------------------------------------------------------------------------

def _latex(M: Matrix) -> str:
    rows = [" & ".join(str(x) for x in r) for r in M.rows()]
    return "\\begin{bmatrix} " + " \\\\ ".join(rows) + " \\end{bmatrix}"


def write_hit(tgt: Target, inst, out: Outcome, directory, stem: str) -> dict:
    """Write the instance file (with its certificate), a Python snippet and a LaTeX rendering."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    data = {"schema": "exactchiral-instance/1", "claim": tgt.name, **jsonable(tgt.to_data(inst)),
            "certificate": jsonable(out.evidence)}
    jpath = d / f"{stem}.json"
    jpath.write_text(json.dumps(data, indent=1))
    cams = tgt.to_data(inst).get("cameras", [])
    pts = tgt.to_data(inst).get("points", [])
    py = ["# counterexample to: " + tgt.statement, "from exactchiral import Camera",
          "from exactchiral.chirality.reconstruction import Reconstruction",
          "cameras = [Camera(M) for M in " + json.dumps(jsonable(cams)) + "]",
          "points = " + json.dumps(jsonable(pts)), "reconstruction = Reconstruction(cameras, points)"]
    (d / f"{stem}.py").write_text("\n".join(py) + "\n")
    tex = [f"% counterexample to: {tgt.statement}"]
    for i, A in enumerate(cams):
        tex.append(f"A_{{{i + 1}}} = {_latex(Matrix(A) if not isinstance(A, Matrix) else A)}")
    for k, q in enumerate(pts):
        tex.append(f"q_{{{k + 1}}} = {_latex(Vector(q).column())}")
    (d / f"{stem}.tex").write_text("\n".join(tex) + "\n")
    return {"json": str(jpath), "python": str(d / f"{stem}.py"), "latex": str(d / f"{stem}.tex")}


def recheck_file(path) -> Outcome:
    """Re-verify a written counterexample from the file alone (its ``claim`` names the target)."""
    from ..io import load_instance

    inst_data = load_instance(path)
    tgt = _get(inst_data["claim"])
    return tgt.refutes(tgt.from_data(inst_data))


def predicate_target(name: str, statement: str, generate: Callable, predicate: Callable, to_data: Callable,
                     from_data: Callable, **kw) -> Target:
    """A target from a user's conjecture: ``predicate(instance)`` is True when the conjecture holds on it."""
    def refutes(inst):
        return Outcome(not predicate(inst), "the predicate is False on this instance")
    return target(Target(name, statement, generate, refutes, to_data, from_data, **kw))
