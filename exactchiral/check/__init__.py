"""Answering questions about a user's own instance (``exactchiral check FILE --question Q``).

Every answer has the shape ``{"question", "answer", "witness", "certificate", "checked"}`` plus the question's own
fields; ``checked`` is True only when an independent checker re-verified the answer against the instance itself.
``answer`` is a boolean for questions about the whole instance and a list (input order) for per-item questions.

A question lives in one module of this package (``chirality``: seed 000's questions; the seed-002 layers add
theirs beside it) and registers itself with :func:`question`, naming the instance keys it needs; importing the
package imports every question module.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from typing import Callable

from ..errors import InputError
from ..outcome import jsonable

__all__ = ["QUESTIONS", "Question", "ask", "question"]


@dataclass
class Question:
    name: str
    needs: tuple
    description: str
    run: Callable
    #: keys that may be given instead of / beside ``needs`` (documented by ``check --list``)
    optional: tuple = ()
    #: keyword options of the answer (``check --certificates`` -> ``certificates=True``)
    options: tuple = ()


QUESTIONS: dict = {}


def question(name: str, needs: tuple, description: str, optional: tuple = (), options: tuple = ()):
    """Register the decorated function as the answer to question ``name``.  ``needs``: the instance keys it
    requires (a tuple of alternatives ``("F|cameras",)`` means one of them)."""
    def deco(fn):
        if name in QUESTIONS:
            raise ValueError(f"question {name!r} registered twice")
        QUESTIONS[name] = Question(name, needs, description, fn, optional, options)
        return fn
    return deco


def _missing(inst: dict, needs: tuple) -> list:
    return [k for k in needs if not any(alt in inst for alt in k.split("|"))]


def ask(inst: dict, name: str, **options) -> dict:
    """Answer question ``name`` on a parsed instance (see :func:`exactchiral.io.parse_instance`); ``options``
    are the question's own (e.g. ``certificates=True`` for ``in-chiral-domain``)."""
    if name not in QUESTIONS:
        raise InputError(f"unknown question {name!r}; questions: {', '.join(sorted(QUESTIONS))} "
                         "(`exactchiral check --list` shows what each needs)")
    q = QUESTIONS[name]
    missing = _missing(inst, q.needs)
    if missing:
        raise InputError(f"question {name!r} needs the instance key(s) {[m.replace('|', ' or ') for m in missing]}")
    unknown = [o for o in options if o not in q.options]
    if unknown:
        raise InputError(f"question {name!r} has no option(s) {unknown}" + (
            f"; its options: {list(q.options)}" if q.options else ""))
    out = q.run(inst, **{k: v for k, v in options.items() if v is not None})
    return {"question": name, **{k: jsonable(out.get(k)) for k in ("answer", "witness", "certificate")},
            "checked": bool(out.get("checked")), **{k: jsonable(v) for k, v in out.get("extra", {}).items()}}


def _load_questions() -> None:
    for info in pkgutil.iter_modules(__path__):
        if not info.name.startswith("_"):
            importlib.import_module(f"{__name__}.{info.name}")


_load_questions()
