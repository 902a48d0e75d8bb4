"""Running claims: examples, generated instances, float cross-checks, errata evidence and proofs -> a status.

Instance ``i`` of claim ``C`` under seed ``S`` is generated from ``random.Random(f"{S}|{C.id}|{i}")``, so a run
is reproducible claim by claim, whatever subset of claims is selected.
"""

from __future__ import annotations

import random
import time
import traceback

from .. import __version__
from ..generate import GenerationFailed, RandomSource
from ..outcome import DIRECTIONS, Outcome
from .base import PASSING, STATUSES, Claim, jsonable

__all__ = ["run_claim", "verify", "instance_source", "exit_code"]

MAX_FLOAT_EXAMPLES = 3


def instance_source(seed, claim_id: str, i: int) -> RandomSource:
    """The deterministic source of instance ``i`` of a claim."""
    return RandomSource(rng=random.Random(f"{seed}|{claim_id}|{i}"))


#: a claim whose instances are mostly vacuous, or short of an "iff" direction, draws more, up to this many
#: times its requested number of instances (issue 15); what it still lacks is reported in the record
EXTRA_DRAWS_FACTOR = 4


def _count(c: Claim, instances: int | None) -> int:
    if c.generate is None:
        return 0
    n = c.default_instances if instances is None else instances
    return max(1, round(n * c.weight)) if n > 0 else 0


def run_claim(c: Claim, seed=0, instances: int | None = None) -> dict:
    """Run one claim; return its JSON-able result record (the ``claims`` entries of ``verify --json``)."""
    t0 = time.perf_counter()
    rec = {"id": c.id, "source": str(c.source), "kind": c.kind, "expected": c.expected, "status": "error",
           "instances": 0, "checked": 0, "vacuous": 0, "drawn": 0, "directions": None, "detail": "",
           "evidence": {}, "float": {"instances": 0, "agree": 0, "disagree": 0, "skipped": 0, "examples": []}}
    if c.erratum is not None:
        rec["erratum_kind"] = c.erratum.kind or None
    if c.directions is not None:
        rec["directions"] = {d: 0 for d in DIRECTIONS}
    missing = c.missing_needs()
    if missing:
        rec.update(status="skipped", detail="not checked on this install: " + "; ".join(missing))
        rec["seconds"] = round(time.perf_counter() - t0, 3)
        return rec
    try:
        _run(c, seed, _count(c, instances), rec)
    except Exception as exc:  # a crash is a status, never hidden
        rec["status"] = "error"
        rec["detail"] = f"{type(exc).__name__}: {exc}"
        rec["evidence"] = {"traceback": traceback.format_exc(limit=8)}
    rec["seconds"] = round(time.perf_counter() - t0, 3)
    return rec


def _float(c: Claim, inst, label, rec) -> None:
    if c.float_check is None:
        return
    fo = c.float_check(inst)
    if fo is None:
        return
    f = rec["float"]
    if fo.skipped:
        f["skipped"] += 1
        f.setdefault("skipped_reason", fo.note)
        return
    f["instances"] += 1
    if fo.agree:
        f["agree"] += 1
    else:
        f["disagree"] += 1
        if len(f["examples"]) < MAX_FLOAT_EXAMPLES:
            f["examples"].append({"instance": label, "note": fo.note})


def _check_one(c: Claim, inst, rec) -> Outcome | None:
    """Check one instance; None when it is vacuous (the claim's declared hypothesis fails there)."""
    if c.hypothesis is not None and not c.hypothesis(inst):
        rec["vacuous"] += 1
        return None
    out = c.check(inst)
    if out.vacuous:  # vacuity is declared (Claim.hypothesis), never guessed by the check (issue 15)
        raise RuntimeError("the check marked an instance vacuous " + (
            "on which the declared hypothesis holds" if c.hypothesis is not None else
            "but the claim declares no hypothesis: declare it (Claim.hypothesis)"))
    rec["checked"] += 1
    if out.direction is not None and rec["directions"] is not None:
        rec["directions"][out.direction] += 1
    return out


def direction_minimums(c: Claim, n: int) -> dict:
    """The minimum per direction for a run of n generated instances: the claim's stated minimum applies to its
    default run and scales with the number asked (``--instances``), rounded down."""
    if c.directions is None:
        return {}
    full = _count(c, None)
    return {d: (k * n) // full if full else 0 for d, k in c.directions.items()}


def _enough(c: Claim, n: int, rec: dict, drawn: int) -> bool:
    """At least n draws, at least half of them non-vacuous, and each direction's minimum met."""
    if drawn < n:
        return False
    if rec["checked"] < (drawn + 1) // 2 and rec["checked"] < (n + 1) // 2:
        return False
    return all(rec["directions"][d] >= k for d, k in direction_minimums(c, n).items())


def _run(c: Claim, seed, n: int, rec: dict) -> None:
    evidence = {}
    examples = 0
    for name, inst in c.examples.items():
        inst = inst() if callable(inst) else inst
        out = _check_one(c, inst, rec)
        examples += 1
        _float(c, inst, f"example {name}", rec)
        if out is None:
            continue
        if not out.ok:
            rec.update(status="refuted", instances=examples,
                       detail=f"the paper's example {name!r} fails: {out.detail}",
                       evidence={"example": name, "instance": jsonable(inst), "outcome": jsonable(out.evidence)})
            return
        evidence.setdefault("examples", {})[name] = jsonable(out.evidence)
    drawn, bound = 0, n * EXTRA_DRAWS_FACTOR
    while drawn < bound and not _enough(c, n, rec, drawn):
        i = drawn
        try:
            inst = c.generate(instance_source(seed, c.id, i))
        except GenerationFailed as exc:
            raise RuntimeError(f"instance {i}: {exc}") from exc
        drawn += 1
        out = _check_one(c, inst, rec)
        _float(c, inst, f"instance {i}", rec)
        if out is None:
            continue
        if not out.ok:
            rec.update(status="refuted", instances=examples + drawn, drawn=drawn,
                       detail=f"instance {i} (seed {seed}) is a counterexample: {out.detail}",
                       evidence={"instance_index": i, "counterexample": jsonable(inst),
                                 "outcome": jsonable(out.evidence)})
            return
        if "first_instance" not in evidence:
            evidence["first_instance"] = jsonable(out.evidence)
    rec["drawn"] = drawn
    rec["instances"] = examples + drawn
    checked = rec["checked"]
    short = _shortfall(c, n, rec, drawn)
    if short:
        rec["shortfall"] = short
    if checked == 0 and c.erratum is None:
        rec.update(status="error", detail="no instance was checked (--instances 0 and no paper example)"
                   if rec["instances"] == 0 else f"all {rec['instances']} instances were vacuous (hypothesis "
                   "never met)", evidence=evidence)
        return
    if c.erratum is not None:
        ev = c.erratum.confirm()
        evidence["erratum"] = {"printed": c.erratum.printed, "corrected": c.erratum.corrected,
                               "kind": c.erratum.kind, "errata_entry": c.erratum.errata_id,
                               "evidence": jsonable(ev.evidence)}
        if ev.ok and not _documented(c.erratum.errata_id):
            rec.update(status="error", detail=f"erratum {c.erratum.errata_id!r} has no heading in ERRATA.md "
                                              "(an erratum is a documented finding)", evidence=evidence)
        elif ev.ok:
            rec.update(status="erratum", detail=f"as printed the claim fails ({ev.detail}); the corrected "
                                                f"statement holds on {checked} instances", evidence=evidence)
        else:
            rec.update(status="error", detail=f"documented erratum not reproduced: {ev.detail}", evidence=evidence)
        return
    if c.proof is not None:
        from .proofs import run_proof

        pr = run_proof(c.proof)
        evidence["proof"] = {k: v for k, v in pr.items() if k != "cached"}
        if pr["ok"]:
            rec.update(status="proved", detail=f"symbolic proof {c.proof} passed; {checked} instance checks passed",
                       evidence=evidence)
        else:
            rec.update(status="error", detail=f"symbolic proof {c.proof} failed: {pr.get('detail', '')}",
                       evidence=evidence)
        return
    rec.update(status="verified", detail=f"{checked} checks passed", evidence=evidence)


def _shortfall(c: Claim, n: int, rec: dict, drawn: int) -> str:
    """What the run still lacks after the bounded extra draws (empty when nothing)."""
    if n == 0:
        return ""
    parts = []
    if rec["checked"] < (n + 1) // 2 and c.generate is not None:
        parts.append(f"only {rec['checked']} of {drawn} draws met the hypothesis (bound {n * EXTRA_DRAWS_FACTOR})")
    for d, k in direction_minimums(c, n).items():
        if rec["directions"][d] < k:
            parts.append(f"direction {d!r}: {rec['directions'][d]} instances, {k} asked")
    return "; ".join(parts)


def _errata_headings() -> list:
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "ERRATA.md"
    try:
        return [ln[3:].strip() for ln in path.read_text(encoding="utf-8").splitlines() if ln.startswith("## ")]
    except OSError:
        return []


def _documented(errata_id: str) -> bool:
    """The erratum's id is (the start of) a heading of ERRATA.md beside the package."""
    return any(h.startswith(errata_id) or errata_id.startswith(h) for h in _errata_headings())


def verify(claims, seed=0, instances: int | None = None, progress=None) -> dict:
    """Run the given claims; the result has the documented ``verify --json`` shape."""
    results = []
    for k, c in enumerate(claims):
        if progress is not None:
            progress(k, len(claims), c.id)
        results.append(run_claim(c, seed=seed, instances=instances))
    if progress is not None:
        progress(len(claims), len(claims), "")
    summary = {s: 0 for s in STATUSES}
    for r in results:
        summary[r["status"]] += 1
    return {"exactchiral": __version__, "seed": seed, "claims": results, "summary": summary}


def exit_code(report: dict) -> int:
    """0 when every claim is proved, verified, a documented erratum or skipped (needs a missing optional package);
    1 otherwise."""
    return 0 if all(r["status"] in PASSING for r in report["claims"]) else 1
