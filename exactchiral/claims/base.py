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

Writing a claim (the builder: one decorator beside the check it registers)::

    @checks("chiral-domain/lemma-4/1", Source("000", "§5.1", "Lemma 4 (1)"), "lemma",
            generate=gen_fn, hypothesis=None, float_check=float_fn, examples={"name": inst})
    def check_part1(inst) -> Outcome:
        \"\"\"Under q -> H q, the plane h^T q = 0 maps to the plane at infinity.

        How the check tests it (which equation, which direction, the certificate).\"\"\"

The statement is the first paragraph of the check's docstring (:func:`docstring_statement`), or the fourth
argument of :func:`checks` when the check is shared (a family of claims registered from a table of rows by one
loop, the ids written out in full in the rows so that grepping an id finds its claim).

``generate(src)`` receives a source (see :mod:`exactchiral.generate`) and returns an instance (a dict);
``check(instance)`` returns an :class:`Outcome`; ``hypothesis(instance) -> bool`` is the statement's hypothesis
(the runner counts an instance where it fails as vacuous and does not check it); ``float_check(instance)``
returns a :class:`FloatOutcome` or None when the float backend has nothing to say on that instance.  An "iff"
claim sets ``Outcome.direction`` and may ask for a minimum number of instances per direction with
``directions={"if": k, "only_if": k}``.  An erratum claim passes ``erratum=Erratum(...)`` with the printed
statement (by default the first paragraph of ``printed_check``'s docstring), its kind, a per-instance predicate
``printed_check`` for the printed form, and the instance (``witness``) on which that predicate fails; the check then
tests the corrected statement.
"""

from __future__ import annotations

import functools
import importlib
import pkgutil
import sys
from dataclasses import dataclass, field
from typing import Callable

from ..outcome import DIRECTIONS, FloatOutcome, Outcome, jsonable

__all__ = ["STATUSES", "KINDS", "EXPECTED", "ERRATUM_KINDS", "Source", "Outcome", "FloatOutcome", "Erratum", "Claim",
           "claim", "checks", "docstring_statement", "first_paragraph", "register", "all_claims", "get_claim",
           "claim_modules", "jsonable", "REGISTRY"]

STATUSES = ("proved", "verified", "erratum", "refuted", "error", "skipped")
#: statuses with which ``verify`` exits 0 (an erratum only when documented, which the status implies; ``skipped``:
#: the claim's check needs an optional package this install lacks, so nothing was checked and nothing failed)
PASSING = ("proved", "verified", "erratum", "skipped")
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


def first_paragraph(text: str) -> str:
    """The first paragraph of a text block (up to the first blank line), its lines stripped and joined by single
    spaces: how a statement written as prose (a docstring, a row of a table of claims) becomes one line."""
    para = []
    for line in (text or "").strip().splitlines():
        if not line.strip():
            break
        para.append(line.strip())
    return " ".join(para)


def docstring_statement(fn: Callable) -> str:
    """The statement ``fn``'s docstring declares: its :func:`first_paragraph`."""
    statement = first_paragraph(fn.__doc__)
    if not statement:
        raise ValueError(f"{fn.__qualname__}: no statement given and no docstring to take it from")
    return statement


#: the kinds of an erratum (issue 15): false under every reasonable reading; a misprint whose intended form is
#: clear; false as literally printed but true under the intended reading (e.g. a hypothesis stated elsewhere)
ERRATUM_KINDS = ("error", "typo", "reading")


@dataclass
class Erratum:
    """A documented error of the seed.

    ``printed``: the statement as printed (omitted: the first paragraph of ``printed_check``'s docstring, the
    statement that predicate tests, see :func:`docstring_statement`); ``corrected``: the corrected statement (or ""
    if unknown); ``errata_id``: the heading of the entry in ERRATA.md; ``kind``: one of :data:`ERRATUM_KINDS`.

    ``printed_check(instance) -> Outcome``: the printed statement tested on one instance (``ok`` iff it holds
    there); counterexample search refutes it on the claim's own generator.  ``witness``: an instance (or a
    function returning one) on which the printed form fails.  ``evidence() -> Outcome``: a bespoke confirmation
    (``ok`` iff the checker confirms that the printed statement fails, the certificate in its evidence), for
    errata whose evidence is more than one failing instance.  :meth:`confirm` runs whichever are given; at
    least one is required.
    """

    printed: str | None = None
    corrected: str = ""
    errata_id: str = ""
    kind: str = ""
    printed_check: Callable | None = None
    witness: object = None
    evidence: Callable | None = None

    def __post_init__(self):
        if not self.errata_id:
            raise ValueError("an erratum needs the errata_id of its ERRATA.md entry")
        if self.printed is None:
            if self.printed_check is None:
                raise ValueError(f"erratum {self.errata_id!r}: give the printed statement, or a printed_check whose "
                                 "docstring states it")
            self.printed = docstring_statement(self.printed_check)
        if self.kind and self.kind not in ERRATUM_KINDS:
            raise ValueError(f"erratum {self.errata_id!r}: kind {self.kind!r} is not one of {ERRATUM_KINDS}")
        if self.evidence is None and (self.printed_check is None or self.witness is None):
            raise ValueError(f"erratum {self.errata_id!r}: give evidence, or printed_check with a witness")

    def witness_instance(self):
        w = self.witness
        return w() if callable(w) else w

    def confirm(self) -> Outcome:
        """``ok`` iff the printed statement is confirmed to fail: the printed form is false on the witness and
        the bespoke evidence (if any) holds."""
        evidence, details = {}, []
        if self.printed_check is not None and self.witness is not None:
            inst = self.witness_instance()
            out = self.printed_check(inst)
            evidence["witness"] = {"instance": jsonable(inst), "printed_form": jsonable(out.evidence)}
            if out.ok:
                return Outcome(False, f"the printed form holds on the witness ({out.detail})", evidence)
            details.append(f"the printed form fails on the witness: {out.detail}")
        if self.evidence is not None:
            ev = self.evidence()
            evidence.update(jsonable(ev.evidence) if isinstance(ev.evidence, dict) else {"evidence": ev.evidence})
            if not ev.ok:
                return Outcome(False, ev.detail, evidence)
            details.append(ev.detail)
        return Outcome(True, "; ".join(d for d in details if d), evidence)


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
    #: the statement's hypothesis on an instance; where it fails the instance is vacuous (not checked)
    hypothesis: Callable | None = None
    #: for an "iff": the minimum number of generated instances exercising each direction (see Outcome.direction)
    directions: dict | None = None
    #: instance <-> JSON-able data (instance-file keys where they exist), for search hit files
    to_data: Callable | None = None
    from_data: Callable | None = None
    #: the module that registered the claim (set by :func:`register`)
    module: str | None = None
    #: optional packages (names of :data:`exactchiral.optional.EXTRAS`) without which the check cannot run at all:
    #: where one is missing the claim is reported ``skipped`` with the reason, never checked on a stand-in
    needs: tuple = ()

    @property
    def paper(self) -> str:
        return self.id.split("/", 1)[0]

    def summary(self) -> str:
        return " ".join(self.statement.split())

    def missing_needs(self) -> list:
        """The install hints of the optional packages in :attr:`needs` that this install lacks (empty: the check
        can run)."""
        from ..optional import missing_message, optional_module

        return [missing_message(n) for n in self.needs if optional_module(n) is None]


def claim(*, id: str, source: Source, kind: str, statement: str, check: Callable, **kw) -> Claim:
    """Build a :class:`Claim`, validating its fields."""
    if kind not in KINDS:
        raise ValueError(f"claim {id}: unknown kind {kind!r}; expected one of {KINDS}")
    expected = kw.get("expected", "verified")
    if expected not in EXPECTED:
        raise ValueError(f"claim {id}: expected status must come from the seed's text: one of {EXPECTED}")
    if "/" not in id:
        raise ValueError(f"claim id {id!r} must name the paper and the number, e.g. chiral-domain/lemma-4/1")
    dirs = kw.get("directions")
    if dirs is not None and (not set(dirs) <= set(DIRECTIONS) or any(int(v) < 0 for v in dirs.values())):
        raise ValueError(f"claim {id}: directions must map {DIRECTIONS} to minimum counts, got {dirs!r}")
    from ..optional import EXTRAS

    unknown = [n for n in kw.get("needs", ()) if n not in EXTRAS]
    if unknown:
        raise ValueError(f"claim {id}: needs names packages that are not optional extras: {unknown}")
    if kw.get("hypothesis") is not None:
        kw["hypothesis"] = _last_instance_memo(kw["hypothesis"])
        check = _guarded(check, kw["hypothesis"])
    c = Claim(id=id, source=source, kind=kind, statement=statement, check=check, **kw)
    if c.generate is None and not c.examples and c.erratum is None:
        raise ValueError(f"claim {id}: a claim needs a generator, examples or an erratum to check")
    return c


def _last_instance_memo(fn):
    """fn(inst), remembered for the instance last seen (by identity): the runner and the guarded check ask the same
    hypothesis of the same instance in turn, and some hypotheses cost an exact LP."""
    if getattr(fn, "_memoised", False):
        return fn
    last = [None, None]

    @functools.wraps(fn)
    def memo(inst):
        if last[0] is not inst:
            last[0], last[1] = inst, fn(inst)
        return last[1]
    memo._memoised = True
    return memo


def _guarded(check, hypothesis):
    """The registered check of a claim with a declared hypothesis: outside the hypothesis it answers vacuous
    (never ok), so a direct call — by the search, a test, a user — cannot mistake an instance the statement says
    nothing about for a confirmation (issue 15)."""
    if getattr(check, "_guarded", False):
        return check

    @functools.wraps(check)
    def guarded(inst):
        if not hypothesis(inst):
            return Outcome(True, "outside the claim's hypothesis: the statement says nothing here", {},
                           vacuous=True)
        return check(inst)
    guarded._guarded = True
    return guarded


def checks(id: str, source: Source, kind: str, statement: str | None = None, **kw):
    """Decorator: register the decorated function as the check of the claim ``id`` (see :func:`claim` for the
    keywords); the function is returned unchanged, so it stays importable and testable by name.  Without
    ``statement`` the claim's statement is the first paragraph of the function's docstring
    (:func:`docstring_statement`); the rest of the docstring says how the check tests it."""
    def deco(fn):
        register(claim(id=id, source=source, kind=kind,
                       statement=docstring_statement(fn) if statement is None else statement, check=fn, **kw))
        return fn
    return deco


REGISTRY: dict = {}


def register(c: Claim) -> Claim:
    if c.id in REGISTRY and REGISTRY[c.id] is not c:
        raise ValueError(f"duplicate claim id {c.id}")
    frame = sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame = frame.f_back
    c.module = frame.f_globals.get("__name__") if frame is not None else None
    REGISTRY[c.id] = c
    return c


_LOADED = False
#: modules of this package that hold no claims
_NOT_CLAIMS = ("base", "runner", "proofs", "patterns")


def claim_modules() -> list:
    """The dotted names of every claim module: the modules of this package and of its subpackages (one per
    seed), recursively, except the machinery (:data:`_NOT_CLAIMS`) and private helpers (``_name``)."""
    import exactchiral.claims as pkg

    names = []
    for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{pkg.__name__}."):
        leaf = info.name.rsplit(".", 1)[1]
        if info.ispkg or leaf.startswith("_") or leaf in _NOT_CLAIMS:
            continue
        names.append(info.name)
    return sorted(names)


def _load_all() -> None:
    global _LOADED
    if _LOADED:
        return
    for name in claim_modules():
        importlib.import_module(name)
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
