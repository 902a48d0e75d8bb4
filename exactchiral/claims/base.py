"""The claims registry: one named, checkable statement per claim of the seeds.

A :class:`Claim` knows its id, its source in the seed (file, section, number), its kind, the statement in our own
words, how to generate an instance, how to check one, the paper's own examples, and the status the seed's text
implies.  Claim modules (one per paper section, in this package) build claims with :func:`claim` and register
them; :func:`all_claims` imports every claim module and returns the registry in a stable order.

Statuses (issue 2):

* ``proved``   — a symbolic proof for all inputs ran and passed (and every instance check passed);
* ``verified`` — checked on N generated instances and on the paper's own examples;
* ``erratum``  — the seed is wrong as printed: the claim carries an :class:`Erratum` whose evidence the checker
  confirms, with an entry in ERRATA.md and the corrected statement where known (the corrected statement is what
  the instance checks then test);
* ``refuted``  — a check failed and no erratum is documented: the counterexample is in the evidence;
* ``error``    — the check crashed (never hidden).

Writing a claim::

    register(claim(
        id="chiral-domain/lemma-4/1", source=Source("000", "§5.1", "Lemma 4 (1)"), kind="lemma",
        statement="...", generate=gen_fn, check=check_fn, float_check=float_fn, examples={"name": inst}))

``generate(src)`` receives a source (see :mod:`exactchiral.generate`) and returns an instance (a dict);
``check(instance)`` returns an :class:`Outcome`; ``float_check(instance)`` returns a :class:`FloatOutcome` or
None when the float backend has nothing to say on that instance.
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable

from flint import fmpq, fmpz

__all__ = ["STATUSES", "KINDS", "EXPECTED", "Source", "Outcome", "FloatOutcome", "Erratum", "Claim", "claim",
           "register", "all_claims", "get_claim", "jsonable", "REGISTRY"]

STATUSES = ("proved", "verified", "erratum", "refuted", "error")
#: statuses with which ``verify`` exits 0 (an erratum only when documented, which the status implies)
PASSING = ("proved", "verified", "erratum")
KINDS = ("definition", "theorem", "lemma", "proposition", "corollary", "remark", "example", "table", "figure",
         "text claim", "algorithm", "condition")
EXPECTED = ("proved", "verified")


@dataclass(frozen=True)
class Source:
    """Where a claim is printed: seed file prefix ("000", "001", "002"), section and number."""

    seed: str
    section: str
    number: str

    def __str__(self) -> str:
        return f"seed {self.seed} {self.section} {self.number}"


@dataclass
class Outcome:
    """The result of checking one instance: ``ok`` and a JSON-able ``evidence`` dict (witness, certificate or
    counterexample data)."""

    ok: bool
    detail: str = ""
    evidence: dict = field(default_factory=dict)
    #: the instance did not meet the statement's hypothesis (counted apart: a vacuous check checks nothing)
    vacuous: bool = False


@dataclass
class FloatOutcome:
    """What the float backend said on one instance compared with the exact answer."""

    agree: bool
    note: str = ""


@dataclass
class Erratum:
    """A documented error of the seed.

    ``printed``: the statement as printed; ``corrected``: the corrected statement (or "" if unknown);
    ``evidence``: a function returning an :class:`Outcome` whose ``ok`` is True iff the checker confirms that the
    printed statement fails (the counterexample / certificate is in its evidence); ``errata_id``: the heading
    of the entry in ERRATA.md.
    """

    printed: str
    corrected: str
    evidence: Callable[[], Outcome]
    errata_id: str


@dataclass
class Claim:
    id: str
    source: Source
    kind: str
    statement: str
    check: Callable
    generate: Callable | None = None
    examples: dict = field(default_factory=dict)
    expected: str = "verified"
    float_check: Callable | None = None
    proof: str | None = None
    erratum: Erratum | None = None
    default_instances: int = 30
    #: the claim's instances cost more than most; verify's --instances N is multiplied by this (0 < w <= 1)
    weight: float = 1.0

    @property
    def paper(self) -> str:
        return self.id.split("/", 1)[0]

    def summary(self) -> str:
        return " ".join(self.statement.split())


def claim(*, id: str, source: Source, kind: str, statement: str, check: Callable, **kw) -> Claim:
    """Build a :class:`Claim`, validating its fields."""
    if kind not in KINDS:
        raise ValueError(f"claim {id}: unknown kind {kind!r}; expected one of {KINDS}")
    expected = kw.get("expected", "verified")
    if expected not in EXPECTED:
        raise ValueError(f"claim {id}: expected status must come from the seed's text: one of {EXPECTED}")
    if "/" not in id:
        raise ValueError(f"claim id {id!r} must name the paper and the number, e.g. chiral-domain/lemma-4/1")
    c = Claim(id=id, source=source, kind=kind, statement=statement, check=check, **kw)
    if c.generate is None and not c.examples and c.erratum is None:
        raise ValueError(f"claim {id}: a claim needs a generator, examples or an erratum to check")
    return c


REGISTRY: dict = {}


def register(c: Claim) -> Claim:
    if c.id in REGISTRY and REGISTRY[c.id] is not c:
        raise ValueError(f"duplicate claim id {c.id}")
    REGISTRY[c.id] = c
    return c


_LOADED = False


def _load_all() -> None:
    global _LOADED
    if _LOADED:
        return
    from . import __name__ as pkg_name
    import exactchiral.claims as pkg

    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if info.name in ("base", "runner") or info.name.startswith("_"):
            continue
        importlib.import_module(f"{pkg_name}.{info.name}")
    _LOADED = True


def all_claims() -> list:
    """Every registered claim, sorted by id."""
    _load_all()
    return [REGISTRY[k] for k in sorted(REGISTRY)]


def get_claim(claim_id: str) -> Claim:
    _load_all()
    if claim_id not in REGISTRY:
        raise KeyError(f"no claim with id {claim_id!r}; `exactchiral list` shows them all")
    return REGISTRY[claim_id]


def jsonable(obj):
    """A JSON-able rendering of exact objects: rationals as int or "p/q" strings, vectors and matrices as
    (nested) lists, anything with ``to_strings()`` through it, containers recursively."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, int):
        return obj
    if isinstance(obj, fmpz):
        return int(obj)
    if isinstance(obj, fmpq):
        return int(obj.p) if obj.q == 1 else f"{obj.p}/{obj.q}"
    if isinstance(obj, Fraction):
        return obj.numerator if obj.denominator == 1 else f"{obj.numerator}/{obj.denominator}"
    if isinstance(obj, float):
        return obj
    if hasattr(obj, "to_strings"):
        return obj.to_strings()
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.repr}
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [jsonable(v) for v in obj]
    if hasattr(obj, "tolist"):
        return obj.tolist()
    return repr(obj)
