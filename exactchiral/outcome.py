"""What a check returns, and how exact objects are rendered as JSON.

This module sits at the bottom of the layer order (it imports nothing of the package), so that every layer that
checks something — the claims, the search targets, the ``check`` questions — can share one :class:`Outcome`
without importing a layer above it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from fractions import Fraction

from flint import fmpq, fmpz

__all__ = ["Outcome", "FloatOutcome", "DIRECTIONS", "jsonable"]

#: the two directions of an "iff" claim: ``if`` is "right side => left side", ``only_if`` "left => right"
DIRECTIONS = ("if", "only_if")


@dataclass
class Outcome:
    """The result of checking one instance: ``ok`` and a JSON-able ``evidence`` dict (witness, certificate or
    counterexample data).

    ``vacuous``: the instance did not meet the statement's hypothesis (counted apart: a vacuous check checks
    nothing).  A claim that declares its hypothesis (``Claim.hypothesis``) has it set by the runner.

    ``direction``: for an "iff" claim, which direction this instance exercised (one of :data:`DIRECTIONS`):
    an instance on which the left side holds exercises ``only_if`` (left => right); one on which it fails
    exercises ``if`` through its contrapositive (not left => not right).  ``None`` for other claims.
    """

    ok: bool
    detail: str = ""
    evidence: dict = field(default_factory=dict)
    vacuous: bool = False
    direction: str | None = None

    def __post_init__(self):
        if self.direction is not None and self.direction not in DIRECTIONS:
            raise ValueError(f"Outcome.direction must be one of {DIRECTIONS} or None, not {self.direction!r}")


@dataclass
class FloatOutcome:
    """What the float backend said on one instance compared with the exact answer.  ``skipped``: the float
    comparison could not run (e.g. an optional package is not installed); the reason is in ``note``."""

    agree: bool
    note: str = ""
    skipped: bool = False

    @classmethod
    def skipped_for(cls, package: str) -> "FloatOutcome":
        """The float comparison could not run because ``package`` is missing (see :mod:`exactchiral.optional`)."""
        from .optional import missing_message

        return cls(agree=True, note=f"float check skipped: {missing_message(package)}", skipped=True)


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
