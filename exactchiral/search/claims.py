"""Every claim with a generator as a search target (``exactchiral search CLAIM_ID``).

The target draws with the claim's own generator and tests the statement *as printed*:

* for an erratum claim, its ``printed_check`` (the search must refute it: a hit is a counterexample to the
  printed statement, re-checked from the written file);
* for any other claim, the statement it verifies (its ``check``): a hit is a new counterexample to a claim that
  ``verify`` reports as verified or proved — a new erratum to report.

Instances on which a verified claim's declared hypothesis fails, and vacuous outcomes, are never hits (an erratum's
printed form is tested wherever its ``printed_check`` applies: the hypothesis belongs to the corrected statement).  A hit file holds
``"claim": ID``, the instance in the typed encoding of :mod:`exactchiral.search.codec` (or the claim's own
``to_data`` / ``from_data`` keys when it defines them), the instance-file keys ``cameras`` / ``points`` when the
instance has them, and the generator's draw list (re-checking replays the draws when the instance cannot be
encoded).
"""

from __future__ import annotations

from functools import lru_cache

from ..errors import InputError
from ..outcome import Outcome, jsonable
from . import Target

__all__ = ["claim_target", "is_claim", "searchable_claims"]


def _claims():
    from ..claims.base import all_claims

    return {c.id: c for c in all_claims()}


def is_claim(name: str) -> bool:
    return name in _claims()


def searchable_claims() -> list:
    """The claims that have a generator (and, for an erratum, a printed predicate)."""
    return [c for c in _claims().values()
            if c.generate is not None and (c.erratum is None or c.erratum.printed_check is not None)]


def _predicate(c):
    if c.erratum is not None:
        if c.erratum.printed_check is None:
            raise InputError(f"claim {c.id!r}: its erratum has no printed_check, so the printed statement cannot "
                             "be tested on an instance")
        return c.erratum.printed_check, "as printed: " + " ".join(c.erratum.printed.split())
    return c.check, c.summary()


def _instance_keys(inst) -> dict:
    """The instance-file keys an instance already has in the right form (cameras, points), for the reader."""
    from ..geometry import Arrangement, Camera
    from ..numbers import Vector

    out = {}
    if isinstance(inst, dict):
        cams = inst.get("cameras")
        if isinstance(cams, Arrangement):
            cams = list(cams.cameras)
        if isinstance(cams, (list, tuple)) and cams and all(isinstance(A, Camera) for A in cams):
            out["cameras"] = [A.matrix for A in cams]
        pts = inst.get("points")
        if isinstance(pts, (list, tuple)) and pts and all(isinstance(q, Vector) and len(q) == 4 for q in pts):
            out["points"] = list(pts)
    return out


@lru_cache(maxsize=None)
def claim_target(claim_id: str) -> Target:
    """The search target of claim ``claim_id`` (see the module docstring)."""
    from .codec import NotEncodable, decode, encode

    c = _claims()[claim_id]
    if c.generate is None:
        raise InputError(f"claim {claim_id!r} has no generator: it is checked on the paper's own examples only, "
                         "so there is nothing to search")
    missing = c.missing_needs()
    if missing:
        raise InputError(f"claim {claim_id!r} cannot be checked on this install: " + "; ".join(missing))
    predicate, statement = _predicate(c)

    def refutes(inst) -> Outcome:
        # the declared hypothesis is the (corrected) statement's; the printed form of an erratum may assume less
        # (E1: Remark 4 as printed has no D_A != {}), so its printed_check alone decides where it applies
        if c.erratum is None and c.hypothesis is not None and not c.hypothesis(inst):
            return Outcome(False, "the claim's hypothesis fails on this instance (vacuous)")
        out = predicate(inst)
        if out.vacuous:
            return Outcome(False, "vacuous")
        if out.ok:
            return Outcome(False, "the statement holds on this instance")
        return Outcome(True, out.detail or "the statement fails on this instance", jsonable(out.evidence))

    def to_data(inst) -> dict:
        if c.to_data is not None:
            return {"data": c.to_data(inst), **_instance_keys(inst)}
        try:
            return {"instance": encode(inst), **_instance_keys(inst)}
        except NotEncodable:
            return _instance_keys(inst)

    def from_data(d: dict):
        if c.from_data is not None and "data" in d:
            return c.from_data(d["data"])
        if "instance" in d:
            return decode(d["instance"])
        raise InputError(f"the hit file of claim {claim_id!r} holds no encoded instance; re-check by its draws")

    return Target(name=claim_id, statement=statement, generate=c.generate, refutes=refutes, to_data=to_data,
                  from_data=from_data, kind="claim-erratum" if c.erratum is not None else "claim")
