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
    #: "target" (built in), "claim", "claim-erratum" (a claim's printed form) or "conjecture" (a user's file)
    kind: str = "target"
    #: what a worker needs to rebuild the target when it is not registered there (a conjecture's source text)
    payload: object = None
    #: the name the tries' random sources are seeded with when it is not ``name``: a conjecture's
    #: ``FILE-NAME.py:NAME`` without the directories, so the same file gives the same tries wherever it lies
    draw_name: str | None = None

    @property
    def seed_name(self) -> str:
        return self.draw_name or self.name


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
    #: the generator's draw list of the hit (a replay re-creates it)
    draws: list | None = None
    #: indices of the tries that exceeded the per-try timeout (skipped, never hits)
    timeouts: list = field(default_factory=list)
    #: the draw list of the shrunk hit (set by :func:`shrink`; None when it is not a replay of the generator)
    shrunk_draws: list | None = None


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
    src = _source(seed, tgt.seed_name, i)
    try:
        inst = tgt.generate(src)
    except GenerationFailed:
        return None
    out = tgt.refutes(inst)
    return (inst, out, src.log) if out.ok else None


class TryTimeout(Exception):
    """A try ran longer than the search's per-try timeout."""


def _timed(fn, timeout: float | None):
    """fn() with a wall-clock limit (SIGALRM; only in a process's main thread, e.g. serial searches and local
    worker processes): raises :class:`TryTimeout`.  Elsewhere (threads of a Dask worker) the try runs to its end
    and is reported as timed out afterwards when it took longer."""
    import signal
    import threading

    if not timeout:
        return fn()
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        t0 = time.perf_counter()
        r = fn()
        if time.perf_counter() - t0 > timeout:
            raise TryTimeout
        return r

    def alarm(signum, frame):
        raise TryTimeout
    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        return fn()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _chunk(args):
    """Tries start..stop-1: (index of the first hit or None, indices of the tries that timed out)."""
    name, seed, start, stop = args[:4]
    timeout = args[4] if len(args) > 4 else None
    payload = args[5] if len(args) > 5 else None
    tgt = _get(name, payload)
    timeouts = []
    for i in range(start, stop):
        try:
            r = _timed(lambda: _try(tgt, seed, i), timeout)
        except TryTimeout:
            timeouts.append(i)
            continue
        if r is not None:
            return i, timeouts
    return None, timeouts


def _get(name: str, payload=None) -> Target:
    """The target ``name``: a built-in target, a claim id (the claim's statement, as printed for an erratum), or
    a user's conjecture ``FILE.py:NAME`` (``payload``: the file's text, for workers that do not have the file)."""
    load_targets()
    if name in TARGETS:
        return TARGETS[name]
    if ":" in name and name.rsplit(":", 1)[0].endswith(".py"):
        from .conjecture import conjecture_target

        return conjecture_target(name, source=payload)
    from .claims import claim_target, is_claim

    if is_claim(name):
        return claim_target(name)
    raise KeyError(f"unknown search target {name!r}; `exactchiral search list` shows the targets and claims")


def load_targets() -> None:
    import importlib

    for mod in ("exactchiral.search.targets",):
        importlib.import_module(mod)


def search(name: str, seed=0, max_tries: int = 100_000, workers: int = 1, scheduler: str | None = None,
           progress: Callable | None = None, state_file: str | None = None,
           try_timeout: float | None = None) -> SearchResult:
    """Search target ``name`` for the counterexample of smallest try index below ``max_tries``.  A try that
    exceeds ``try_timeout`` seconds is skipped and reported in ``SearchResult.timeouts`` (never a hit)."""
    tgt = _get(name)
    t0 = time.perf_counter()
    start = read_state(state_file, name, seed) if state_file else 0
    payload = getattr(tgt, "payload", None)
    chunks = [(name, seed, a, min(a + CHUNK, max_tries), try_timeout, payload)
              for a in range(start, max_tries, CHUNK)]
    hit_index = None
    done = start
    timeouts = []
    for idx, tos in _map_in_order(_chunk, chunks, workers, scheduler):
        timeouts += tos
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
        res = SearchResult(name, seed, False, done, seconds=time.perf_counter() - t0)
        res.timeouts = timeouts
        return res
    inst, out, draws = _try(tgt, seed, hit_index)
    res = SearchResult(name, seed, True, hit_index + 1, hit_index, inst, out, time.perf_counter() - t0)
    res.draws = draws
    res.timeouts = timeouts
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


def shrink_draws(tgt: Target, draws: list, max_rounds: int = 30, max_evals: int = 3000, progress=None,
                 timeout: float | None = None):
    """Shrink the generator's draw list towards 0 (entry by entry, as hypothesis shrinks) while the regenerated
    instance stays a verified counterexample, with at most ``max_evals`` regenerations, each within the per-try
    ``timeout`` (a candidate that exceeds it is rejected).  Returns (instance, outcome, draws).
    ``progress(stage, evaluations, size)`` is called after each round."""
    evals = [0]

    def attempt(ds):
        src = DrawSource(replay=ds)
        inst = tgt.generate(src)
        return inst, tgt.refutes(inst), src.log

    def regen(ds):
        evals[0] += 1
        if evals[0] > max_evals:
            return None
        try:
            inst, out, log = _timed(lambda: attempt(ds), timeout)
        except TryTimeout:
            return None
        except Exception:
            return None
        return (inst, out, log) if out.ok else None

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


#: the default bound on re-checks of each shrinking stage (draw list, then entries); a check of a few tens of ms
#: (a trifocal identity, an exact LP) makes the default a minute or more: ``--shrink-evals`` lowers it
SHRINK_EVALS = 3000


def shrink(tgt: Target, result: "SearchResult", progress=None, timeout: float | None = None,
           max_evals: int = SHRINK_EVALS):
    """Draw-list shrinking, then entry-wise shrinking of the instance itself, each stage with at most ``max_evals``
    re-checks (deterministic: the same hit shrinks to the same instance on every machine; the best instance so far
    when the bound is reached).  Returns (instance, outcome) and
    sets ``result.shrunk_draws`` to the shrunk draw list (None when entry shrinking moved the instance away from
    it); ``result.draws`` stays the hit's own.
    ``progress(stage, evaluations, size)`` reports each round (size: the sum of |draws|, or the largest |entry|)."""
    inst, out, result.shrunk_draws = shrink_draws(tgt, result.draws, progress=progress, timeout=timeout,
                                                  max_evals=max_evals)
    if tgt.entries is not None:
        result.shrunk_draws = None
        inst, out = shrink_integer_instance(tgt, inst, progress=progress, max_evals=max_evals)
    if tgt.reduce is not None and tgt.entries is not None:
        size = max(abs(e) for e in tgt.entries(inst))
        for _ in range(8):  # alternate equivalence-preserving reduction and entry shrinking while it helps
            red = tgt.reduce(inst)
            o = tgt.refutes(red)
            if not o.ok:  # the reduction must keep a verified counterexample
                break
            red, o = shrink_integer_instance(tgt, red, max_evals=max(1, max_evals // 3), progress=progress)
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


def write_hit(tgt: Target, inst, out: Outcome, directory, stem: str, draws: list | None = None) -> dict:
    """Write the instance file (with its certificate and, when given, the generator's draw list), a Python
    snippet and a LaTeX rendering of its cameras and points."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    keys = tgt.to_data(inst)
    data = {"schema": "exactchiral-instance/1", "claim": tgt.name, **jsonable(keys),
            "certificate": jsonable(out.evidence)}
    if draws is not None:
        data["draws"] = list(draws)
    jpath = d / f"{stem}.json"
    jpath.write_text(json.dumps(data, indent=1))
    cams = keys.get("cameras", [])
    pts = keys.get("points", [])
    py = ["# counterexample to: " + tgt.statement, f"# re-check: exactchiral.search.recheck_file('{jpath.name}')",
          "from exactchiral import Camera"]
    if cams:
        py.append("cameras = [Camera(M) for M in " + json.dumps(jsonable(cams)) + "]")
    if pts:
        py.append("points = " + json.dumps(jsonable(pts)))
    if cams and pts:
        py += ["from exactchiral.chirality.reconstruction import Reconstruction",
               "reconstruction = Reconstruction(cameras, points)"]
    if "instance" in keys:
        py += ["from exactchiral.search.codec import decode",
               "instance = decode(" + json.dumps(keys["instance"]) + ")"]
    (d / f"{stem}.py").write_text("\n".join(py) + "\n")
    tex = [f"% counterexample to: {tgt.statement}"]
    for i, A in enumerate(cams):
        tex.append(f"A_{{{i + 1}}} = {_latex(Matrix(A) if not isinstance(A, Matrix) else A)}")
    for k, q in enumerate(pts):
        tex.append(f"q_{{{k + 1}}} = {_latex(Vector(q).column())}")
    (d / f"{stem}.tex").write_text("\n".join(tex) + "\n")
    return {"json": str(jpath), "python": str(d / f"{stem}.py"), "latex": str(d / f"{stem}.tex")}


def replay(tgt: Target, draws: list):
    """The instance the target's generator draws from ``draws`` (exactly the recorded list)."""
    src = DrawSource(replay=list(draws))
    return tgt.generate(src)


def recheck_file(path, target: Target | None = None) -> Outcome:
    """Re-verify a written counterexample from the file alone (its ``claim`` names the target): from the encoded
    instance where the file has one, otherwise by replaying its draw list through the target's generator."""
    from ..io import load_instance

    inst_data = load_instance(path)
    tgt = target if target is not None else _get(inst_data["claim"])
    if "draws" in inst_data and (tgt.kind == "conjecture" or not ({"instance", "data"} & set(inst_data))
                                 and tgt.kind != "target"):
        draws = inst_data["draws"]
        if not isinstance(draws, list) or not all(isinstance(x, int) and not isinstance(x, bool) for x in draws):
            from ..errors import InputError

            raise InputError(f"{path}: draws must be a list of integers")
        return tgt.refutes(replay(tgt, draws))
    return tgt.refutes(tgt.from_data(inst_data))


def predicate_target(name: str, statement: str, generate: Callable, predicate: Callable, to_data: Callable,
                     from_data: Callable, **kw) -> Target:
    """A target from a user's conjecture: ``predicate(instance)`` is True when the conjecture holds on it."""
    def refutes(inst):
        return Outcome(not predicate(inst), "the predicate is False on this instance")
    return target(Target(name, statement, generate, refutes, to_data, from_data, **kw))
