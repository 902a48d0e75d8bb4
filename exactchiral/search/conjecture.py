"""A user's own conjecture as a search target (``exactchiral search FILE.py:NAME``,
:func:`search_conjecture`).

A conjecture is a function of a draw source ``src`` — the ``integer(lo, hi)``, ``choice(seq)``, ``boolean()``
interface of the generators, so every helper of :mod:`exactchiral.generate` works with it — returning
``(instance, holds)``: ``instance`` a dict of instance-file keys (``cameras``, ``points``, ...; exact objects or
numbers), ``holds`` a bool.  The search reports the try of smallest index where ``holds`` is False, shrinks it
through its draw list, writes the instance file together with the draw list, and re-checks the file by replaying
the draws.  The same function runs as a hypothesis property test with ``exactchiral.strategies.conjectures(fn)``.

The file is the user's own Python code and is executed as such (``FILE.py`` is imported); instance files are
still data and are never evaluated.  Workers receive the file's text, so a Dask cluster needs no shared disk.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from pathlib import Path

from ..errors import InputError
from ..outcome import Outcome, jsonable
from . import Target

__all__ = ["conjecture_target", "function_target", "search_conjecture"]

_CACHE: dict = {}


def _load(path: str, source: str | None):
    """The module of the user's file (from ``source`` when given: a worker without the file)."""
    if source is None:
        p = Path(path)
        if not p.is_file():
            raise InputError(f"conjecture file {path!r} does not exist")
        try:
            source = p.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            raise InputError(f"conjecture file {path!r} is not UTF-8 text") from None
    key = hashlib.sha256(source.encode()).hexdigest()[:16]
    name = f"exactchiral_conjecture_{key}"
    if name in sys.modules:
        return sys.modules[name], source
    spec = importlib.util.spec_from_loader(name, loader=None, origin=path)
    mod = importlib.util.module_from_spec(spec)
    mod.__file__ = str(path)
    sys.modules[name] = mod
    try:
        exec(compile(source, str(path), "exec"), mod.__dict__)
    except Exception as e:
        del sys.modules[name]
        raise InputError(f"conjecture file {path!r} failed to run: {type(e).__name__}: {e}") from None
    return mod, source


def function_target(fn, name: str, statement: str | None = None, payload=None) -> Target:
    """A target from a conjecture function (see the module docstring)."""
    def generate(src):
        out = fn(src)
        if not (isinstance(out, tuple) and len(out) == 2 and isinstance(out[1], bool)):
            raise InputError(f"conjecture {name!r} must return (instance, holds) with holds a bool, got "
                             f"{type(out).__name__}")
        return out

    def refutes(drawn) -> Outcome:
        inst, holds = drawn
        return Outcome(not holds, "the conjecture is false on this instance" if not holds else "")

    def to_data(drawn) -> dict:
        inst = drawn[0]
        if not isinstance(inst, dict):
            raise InputError(f"conjecture {name!r}: the instance must be a dict of instance-file keys")
        return jsonable(inst)

    def from_data(d):  # re-checking replays the draws; the instance keys are for the reader
        raise InputError("a conjecture's hit is re-checked by replaying its draw list")
    doc = statement or " ".join((fn.__doc__ or fn.__name__).split())
    return Target(name=name, statement=doc, generate=generate, refutes=refutes, to_data=to_data,
                  from_data=from_data, kind="conjecture", payload=payload)


def conjecture_target(spec: str, source: str | None = None) -> Target:
    """The target ``FILE.py:NAME``."""
    if spec in _CACHE:
        return _CACHE[spec]
    path, _, fname = spec.rpartition(":")
    mod, text = _load(path, source)
    fn = getattr(mod, fname, None)
    if not callable(fn):
        raise InputError(f"{path!r} defines no function {fname!r}")
    t = function_target(fn, spec, payload=text)
    t.draw_name = f"{Path(path).name}:{fname}"  # the directories do not change the tries
    _CACHE[spec] = t
    return t


def search_conjecture(fn, seed=0, max_tries: int = 10_000, workers: int = 1, shrink: bool = True,
                      out: str | None = None, name: str | None = None):
    """Search a conjecture function in process (``workers`` > 1 needs a function importable by the workers, e.g.
    defined in a module).  Returns the :class:`~exactchiral.search.SearchResult`; with a hit and ``shrink``, its
    ``instance``/``draws`` are the shrunk ones; with ``out``, the hit is written there (``files``).  ``name`` seeds
    the tries: ``name="FILE-NAME.py:NAME"`` gives the tries of ``exactchiral search FILE.py:NAME``."""
    from . import TARGETS, search as run_search, shrink_draws, write_hit

    label = name or f"conjecture:{getattr(fn, '__module__', '?')}.{getattr(fn, '__qualname__', fn)}"
    tgt = function_target(fn, label)
    TARGETS[label] = tgt
    try:
        res = run_search(label, seed=seed, max_tries=max_tries, workers=workers)
        if res.hit and shrink:
            inst, o, draws = shrink_draws(tgt, res.draws)
            res.instance, res.outcome, res.draws = inst, o, draws
        if res.hit and out is not None:
            res.files = write_hit(tgt, res.instance, res.outcome, out, label.replace("/", "_").replace(":", "_"),
                                  draws=res.draws)
    finally:
        TARGETS.pop(label, None)
    return res
