"""Markdown reports of a verify run (``exactchiral verify --report FILE.md``)."""

from __future__ import annotations

from .claims import all_claims

__all__ = ["markdown_report"]


def _cell(s) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def markdown_report(report: dict) -> str:
    """A Markdown report: run data, the table of claims, the errata with printed statement, evidence and
    corrected form.  Deterministic: the same report gives the same text (timings are left out)."""
    by_id = {c.id: c for c in all_claims()}
    s = report["summary"]
    lines = [f"# exactchiral verify report", "",
             f"exactchiral {report['exactchiral']}, seed {report['seed']}, {len(report['claims'])} claims: "
             + ", ".join(f"{v} {k}" for k, v in s.items() if v) + ".", "",
             "| claim | source | kind | expected | status | instances | float agreement |",
             "|---|---|---|---|---|---|---|"]
    for r in report["claims"]:
        f = r["float"]
        fl = f"{f['agree']}/{f['instances']}" if f["instances"] else "—"
        inst = f"{r['instances']}" + (f" ({r['vacuous']} vacuous)" if r.get("vacuous") else "")
        lines.append(f"| `{r['id']}` | {_cell(r['source'])} | {r['kind']} | {r['expected']} | **{r['status']}** "
                     f"| {inst} | {fl} |")
    errata = [r for r in report["claims"] if r["status"] == "erratum"]
    lines += ["", "## Errata", ""]
    if not errata:
        lines.append("None in this run.")
    for r in errata:
        e = by_id[r["id"]].erratum
        lines += [f"### {e.errata_id}", "", f"* Claim: `{r['id']}` ({r['source']})", f"* Kind: {e.kind}",
                  f"* Printed: {e.printed}", f"* Evidence: {r['detail']}", f"* Corrected: {e.corrected}", ""]
    bad = [r for r in report["claims"] if r["status"] in ("refuted", "error")]
    if bad:
        lines += ["", "## Failures", ""]
        for r in bad:
            lines += [f"* `{r['id']}` **{r['status']}**: {_cell(r['detail'])}"]
    return "\n".join(lines) + "\n"
