"""Small shapes shared by the claim modules of seeds 001 (``claims/triggs``) and 002 (``claims/hartley_mundy``)
(registers no claim).

* :func:`iff` — the verdict of an "iff" on one instance, with its direction (see :class:`Outcome`);
* :class:`Parts` — a statement checked part by part: every computed part enters the verdict and a failing part
  is named in the detail;
* :func:`nonzero` / :func:`residual_outcome` — "compare the printed row with the computed one": a residual (a dict
  of components) must vanish, the first nonzero component is the counterexample;
* :func:`proof_evidence` — the bespoke evidence of an erratum whose corrected form is proved symbolically (the
  runner does not run the proof of an erratum claim itself);
* :func:`degenerate` — what a check returns when its computation finds the configuration degenerate although the
  claim's declared hypothesis holds (a failure: the hypothesis or the computation is wrong);
* :func:`unmet` — what a check returns when it is called directly (tests, search) on an instance outside the
  hypothesis its claim declares (the runner never calls it there);
* :func:`checks_under` — :func:`exactchiral.claims.base.checks` for a claim with a declared hypothesis: the check
  it registers answers :func:`unmet` outside the hypothesis, which is evaluated once per instance
  (:func:`per_instance`).
"""

from __future__ import annotations

import functools

from ..outcome import Outcome

__all__ = ["direction", "iff", "Parts", "nonzero", "residual_outcome", "proof_evidence", "degenerate", "unmet",
           "per_instance", "checks_under"]


def direction(left: bool) -> str:
    """The direction an "iff" instance exercises: ``only_if`` when its left side holds, ``if`` otherwise."""
    return "only_if" if left else "if"


def iff(left: bool, right: bool, what: str = "", evidence: dict | None = None) -> Outcome:
    """``left <=> right`` on one instance: ok iff both sides agree; the direction is that of the left side."""
    ok = bool(left) == bool(right)
    return Outcome(ok, "" if ok else f"{what}: left side {bool(left)}, right side {bool(right)}".lstrip(": "),
                   dict(evidence or {}, left=bool(left), right=bool(right)), direction=direction(left))


class Parts:
    """The parts of a printed statement checked on one instance: ``parts.add(name, ok)`` for each, then
    :meth:`outcome` is ok iff every part holds and names the parts that fail."""

    def __init__(self, evidence: dict | None = None):
        self.failed: list = []
        self.evidence = dict(evidence or {})

    def add(self, name: str, ok) -> bool:
        ok = bool(ok)
        if not ok:
            self.failed.append(name)
        return ok

    @property
    def ok(self) -> bool:
        return not self.failed

    def outcome(self, direction: str | None = None, **evidence) -> Outcome:
        self.evidence.update(evidence)
        return Outcome(self.ok, "" if self.ok else "failed: " + "; ".join(self.failed), self.evidence,
                       direction=direction)


def nonzero(residual: dict) -> list:
    """The (index, value) pairs of a residual whose value is not zero, in the residual's order."""
    return [(k, v) for k, v in residual.items() if v != 0]


def residual_outcome(label: str, residual: dict, evidence: dict | None = None) -> Outcome:
    """ok iff every component of ``residual`` vanishes; otherwise the first nonzero component is the
    counterexample (in the detail and the evidence)."""
    bad = nonzero(residual)
    ev = dict(evidence or {}, components=len(residual), nonzero_components=len(bad))
    if bad:
        ev["first_nonzero"] = {"index": list(bad[0][0]) if isinstance(bad[0][0], tuple) else bad[0][0],
                               "value": bad[0][1]}
        return Outcome(False, f"{label}: {len(bad)} of {len(residual)} components nonzero, e.g. {bad[0]}", ev)
    return Outcome(True, f"{label}: all {len(residual)} components vanish", ev)


def proof_evidence(proof: str):
    """An ``Erratum.evidence`` function: the symbolic proof ``proof`` (in ``proofs/``) of the corrected form runs
    and passes."""
    def evidence() -> Outcome:
        from .proofs import run_proof

        pr = run_proof(proof)
        rec = {k: pr[k] for k in ("proof", "ok", "seconds", "identities") if k in pr}
        return Outcome(bool(pr["ok"]), f"the corrected form is proved ({proof})" if pr["ok"]
                       else f"the proof of the corrected form failed: {pr.get('detail', '')}",
                       {"corrected_form_proof": rec})
    return evidence


def degenerate(reason) -> Outcome:
    """A failing outcome: the check's computation found the configuration degenerate (``reason``, e.g. the
    DegenerateConfiguration raised) although the claim's declared hypothesis holds."""
    return Outcome(False, f"degenerate although the declared hypothesis holds: {reason}")


def unmet(reason: str) -> Outcome:
    """A vacuous outcome, for a check called directly on an instance outside its claim's declared hypothesis."""
    return Outcome(True, f"outside the hypothesis: {reason}", {}, vacuous=True)


def per_instance(fn):
    """Memoise ``fn(inst)`` for the instance last seen (by identity): a claim's hypothesis and its check often need
    the same costly answer (an exact LP) on the same instance, which the runner passes to both in turn.  The
    builder's own memo (:func:`exactchiral.claims.base._last_instance_memo`), for checks to share."""
    from .base import _last_instance_memo

    return _last_instance_memo(fn)


def checks_under(claim_id: str, source, kind: str, statement: str | None = None, *, hypothesis, **kw):
    """Decorator: :func:`exactchiral.claims.base.checks` with the declared ``hypothesis``, returning the guarded
    check (the builder wraps every check with its hypothesis) so that the module-level name, too, answers
    vacuous outside the hypothesis and never claims ok there."""
    from .base import REGISTRY, checks

    def deco(fn):
        checks(claim_id, source, kind, statement, hypothesis=hypothesis, **kw)(fn)
        REGISTRY[claim_id].module = fn.__module__   # the module that declares it, not this helper's
        return REGISTRY[claim_id].check
    return deco
