"""The ``exactchiral`` command line: ``list``, ``verify``, ``prove``, ``check``, ``search``, ``audit``.

Exit codes: 0 success (for ``verify``: every claim proved, verified or a documented erratum), 1 a claim failed
(refuted or error), 2 a usage error.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import textwrap
import time
from pathlib import Path

from . import __version__

PAPERS = {
    "chiral-domain": "seed 000: Agarwal, Pryhuber, Sinn, Thomas, The chiral domain of a camera arrangement",
    "triggs": "seed 001: Triggs, The geometry of projective reconstruction I",
    "hartley-mundy": "seed 002: Hartley & Mundy, Invariant and calibration-free methods ...",
}
#: the width the text output of ``verify`` fits (status column, id, counts; the detail is wrapped)
WIDTH = 100


class CLIError(Exception):
    """A usage or input problem: one line on stderr (and a JSON object on stdout with --json), exit 2."""

    def __init__(self, message: str, field: str | None = None):
        super().__init__(message)
        self.field = field


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors exit 2 with a clear message
        self.print_usage(sys.stderr)
        print(f"exactchiral: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="exactchiral", description="Exact verifier for multiview geometry and chirality: checks the "
                "claims of the seed papers over the rationals, with witnesses and certificates.")
    p.add_argument("--version", action="version", version=f"exactchiral {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)

    ls = sub.add_parser("list", help="list every claim: id, source, kind, expected status, statement")
    ls.add_argument("--paper", help="only claims of this paper (" + ", ".join(PAPERS) + ")")
    ls.add_argument("--json", action="store_true", help="machine-readable output")

    v = sub.add_parser("verify", help="run the claims and report their statuses")
    v.add_argument("--only", nargs="+", metavar="ID", help="run only these claim ids (a trailing * matches a prefix)")
    v.add_argument("--paper", help="only claims of this paper (" + ", ".join(PAPERS) + ")")
    v.add_argument("--seed", default="0", help="seed of the instance generators (default 0)")
    v.add_argument("--instances", type=int, metavar="N",
                   help="generated instances per claim (default: each claim's own default)")
    v.add_argument("--json", action="store_true", help="print the JSON report (documented in the README)")
    v.add_argument("--quiet", action="store_true", help="no progress output on stderr")
    v.add_argument("--progress", action="store_true",
                   help="progress on stderr even when it is not a terminal (default: only on a terminal)")
    v.add_argument("--report", metavar="FILE.md", help="also write a Markdown report (claims table, errata)")

    pr = sub.add_parser("prove", help="run the symbolic proofs in proofs/ (all, or those of the given claims)")
    pr.add_argument("ids", nargs="*", metavar="ID", help="claim ids (default: every claim with a proof)")
    pr.add_argument("--json", action="store_true")
    pr.add_argument("--no-cache", action="store_true", help="expand even if a result is recorded")

    ck = sub.add_parser("check", help="answer a question about your own instance file (JSON)")
    ck.add_argument("file", nargs="?", help="instance file (schema exactchiral-instance/1, see the README)")
    ck.add_argument("--question", "-q", help="the question (`exactchiral check --list` shows them)")
    ck.add_argument("--list", action="store_true", help="list every question with the instance keys it needs")
    ck.add_argument("--certificates", action="store_true",
                    help="in-chiral-domain: decide each point by Definition 1 with a witness or certificate, each "
                         "re-verified (default: exact batch verdicts, re-checked by exact integer signs)")
    ck.add_argument("--json", action="store_true")

    se = sub.add_parser("search", help="search for counterexamples to a target, a claim, or your own conjecture")
    se.add_argument("target", help="a built-in target, a claim id, or FILE.py:NAME (a conjecture function); "
                    "`exactchiral search list` shows the targets and the claims")
    se.add_argument("--seed", default="0")
    se.add_argument("--seeds", type=int, default=1, metavar="K", help="run K seeds: seed, seed+1, ...")
    se.add_argument("--max-tries", type=int, default=100_000)
    se.add_argument("--workers", type=int, default=1, help="local worker processes")
    se.add_argument("--scheduler", metavar="ADDRESS", help="a Dask distributed scheduler (extra 'dask')")
    se.add_argument("--out", default="counterexamples", help="directory for the instance files")
    se.add_argument("--no-shrink", action="store_true")
    se.add_argument("--shrink-evals", type=int, default=3000, metavar="N",
                    help="at most N re-checks per shrinking stage (default 3000; deterministic)")
    se.add_argument("--try-timeout", type=float, metavar="SECONDS",
                    help="skip a try that runs longer (reported, never a hit)")
    se.add_argument("--state", metavar="FILE", help="resume file (stop with Ctrl-C, rerun to resume); with "
                    "--seeds K, one file per seed: FILE.S")
    se.add_argument("--progress", action="store_true",
                    help="progress on stderr even when it is not a terminal (default: only on a terminal)")
    se.add_argument("--json", action="store_true")

    au = sub.add_parser("audit", help="exact chirality of a COLMAP, Bundler or NVM reconstruction: which points are "
                        "behind the cameras that see them, is it chiral, can a homography make it chiral")
    au.add_argument("model", help="a COLMAP sparse model directory (text or binary), a Bundler bundle.out (or its "
                    "directory), or an NVM file")
    au.add_argument("--format", choices=("colmap", "bundler", "nvm"), help="the model format (default: guessed)")
    au.add_argument("--json", action="store_true", help="print the JSON report (documented in the README)")
    au.add_argument("--projective", action="store_true", help="also decide whether a homography (and, for exact "
                    "rotations, a Euclidean-preserving one) makes the model chiral on its observed pairs")
    au.add_argument("--certificates", action="store_true", help="include the witnesses and certificates in full")
    au.add_argument("--limit", type=int, default=20, metavar="N",
                    help="offenders listed in the text output (default 20; the JSON lists all)")
    au.add_argument("--write-instance", metavar="FILE.json",
                    help="also write the model as an exactchiral-instance/1 file (cameras [G | t], points)")
    return p


def _select(claims, only=None, paper=None) -> list:
    if paper is not None:
        if paper not in {c.paper for c in claims}:
            raise CLIError(f"unknown paper {paper!r}; papers with claims: "
                           + ", ".join(sorted({c.paper for c in claims})), "--paper")
        claims = [c for c in claims if c.paper == paper]
    if only:
        ids = {c.id for c in claims}
        chosen = []
        for pat in only:
            if pat.endswith("*"):
                hits = [c for c in claims if c.id.startswith(pat[:-1])]
            else:
                hits = [c for c in claims if c.id == pat]
            if not hits:
                raise CLIError(f"no claim matches {pat!r}" + ("" if pat in ids else
                               "; `exactchiral list` shows the ids"), "--only")
            chosen += [c for c in hits if c not in chosen]
        claims = chosen
    return claims


def _fail(msg: str, field: str | None = None, as_json: bool = False) -> int:
    """One line on stderr; with --json also ``{"error": ..., "field": ...}`` on stdout.  Exit code 2."""
    print(f"exactchiral: error: {msg}", file=sys.stderr)
    if as_json:
        print(json.dumps({"error": msg, "field": field}))
    return 2


def _writable_file(path: str, option: str) -> None:
    """Refuse, before any work, an output file that cannot be created: its directory must exist and be a
    directory, and the path must not be a directory."""
    from pathlib import Path

    p = Path(path)
    if p.is_dir():
        raise CLIError(f"{option} {path}: is a directory", option)
    if not p.parent.is_dir():
        what = "is not a directory" if p.parent.exists() else "does not exist"
        raise CLIError(f"{option} {path}: directory {str(p.parent)!r} {what}", option)


def _writable_dir(path: str, option: str) -> None:
    """Refuse an output directory that cannot be created: every existing ancestor must be a directory (tests run
    as root, so permissions prove nothing; a path below a regular file is the case to catch)."""
    from pathlib import Path

    p = Path(path)
    for a in [p, *p.parents]:
        if a.exists():
            if not a.is_dir():
                raise CLIError(f"{option} {path}: {str(a)!r} is not a directory", option)
            return


def cmd_list(args) -> int:
    from .claims import all_claims

    claims = _select(all_claims(), paper=args.paper)
    if args.json:
        print(json.dumps([{"id": c.id, "source": str(c.source), "kind": c.kind, "expected": c.expected,
                           "statement": c.summary(), "erratum": c.erratum is not None} for c in claims], indent=1))
        return 0
    for c in claims:
        flag = "  [erratum]" if c.erratum is not None else ""
        print(f"{c.id}  ({c.source}; {c.kind}; expected {c.expected}){flag}\n    {c.summary()}")
    print(f"{len(claims)} claims")
    return 0


def _progress_printer(enabled: bool):
    if not enabled:
        return None

    def progress(k, n, cid):
        if k < n:
            print(f"\r[{k + 1}/{n}] {cid[:70]:<70}", end="", file=sys.stderr, flush=True)
        else:
            print("\r" + " " * 80 + "\r", end="", file=sys.stderr, flush=True)
    return progress


def _seed(s: str):
    try:
        return int(s)
    except ValueError:
        return s


def cmd_verify(args) -> int:
    from .claims import all_claims
    from .claims.runner import exit_code, verify

    if args.instances is not None and args.instances < 0:
        raise CLIError("--instances must be >= 0", "--instances")
    if args.report:
        _writable_file(args.report, "--report")
    claims = _select(all_claims(), only=args.only, paper=args.paper)
    show = args.progress or (not args.quiet and not args.json and sys.stderr.isatty())
    report = verify(claims, seed=_seed(args.seed), instances=args.instances, progress=_progress_printer(show))
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        _print_report(report)
    if args.report:
        from .report import markdown_report

        with open(args.report, "w", encoding="utf-8") as f:
            f.write(markdown_report(report))
    return exit_code(report)


def cmd_prove(args) -> int:
    from .claims import all_claims
    from .claims.proofs import run_proof

    claims = [c for c in all_claims() if c.proof]
    if args.ids:
        every = all_claims()
        for pat in args.ids:
            if not pat.endswith("*") and pat in {c.id for c in every} and pat not in {c.id for c in claims}:
                raise CLIError(f"claim {pat!r} has no symbolic proof (its status comes from instance checks; "
                               "`exactchiral verify --only` runs it)", "ids")
        claims = _select(claims, only=args.ids)
    results = []
    for c in claims:
        r = run_proof(c.proof, use_cache=not args.no_cache)
        results.append({"claim": c.id, **r})
        if not args.json:
            terms = sum(i["terms_expanded"] for i in r["identities"])
            print(f"{'ok  ' if r['ok'] else 'FAIL'} {c.id:<40} {r['proof']:<36} {len(r['identities'])} identities, "
                  f"{terms} terms expanded, {r['seconds']:.2f}s" + (" (recorded)" if r.get("cached") else ""))
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        print(f"{sum(r['ok'] for r in results)}/{len(results)} proofs passed")
    return 0 if all(r["ok"] for r in results) else 1


def cmd_check(args) -> int:
    from .check import QUESTIONS, ask
    from .io import load_instance

    if args.list:
        rows = [{"question": q.name, "needs": [k.replace("|", " or ") for k in q.needs],
                 "optional": list(q.optional), "description": q.description} for q in QUESTIONS.values()]
        rows.sort(key=lambda r: r["question"])
        if args.json:
            print(json.dumps(rows, indent=1))
        else:
            for r in rows:
                opt = f"; optional: {', '.join(r['optional'])}" if r["optional"] else ""
                print(f"{r['question']}\n    needs: {', '.join(r['needs'])}{opt}\n    {r['description']}")
        return 0
    if args.file is None or args.question is None:
        raise CLIError("check needs an instance FILE and --question Q (`exactchiral check --list` shows the "
                       "questions)", "file" if args.file is None else "--question")
    if args.question not in QUESTIONS:
        raise CLIError(f"unknown question {args.question!r}; questions: {', '.join(sorted(QUESTIONS))} "
                       "(`exactchiral check --list` shows what each needs)", "--question")
    q = QUESTIONS[args.question]
    if args.certificates and "certificates" not in q.options:
        raise CLIError(f"--certificates: question {args.question!r} has no such option", "--certificates")
    batch = "certificates" in q.options and not args.certificates  # large point files: no object per number
    try:
        inst = load_instance(args.file, points_as_array=batch)
    except OSError as e:
        raise CLIError(f"cannot read {args.file}: {e.strerror or e}", "file") from None
    out = ask(inst, args.question, **({"certificates": True} if args.certificates else {}))
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"question: {out['question']}\nanswer:   {out['answer']}\nchecked:  {out['checked']}")
        if out.get("witness") is not None:
            print("witness:  " + json.dumps(out["witness"]))
        if out.get("certificate") is not None:
            print("certificate: " + json.dumps(out["certificate"]))
    return 0 if out["checked"] else 1


def _search_checks(args) -> None:
    """Every option of ``search`` checked before any try is drawn."""
    for opt, v in (("--max-tries", args.max_tries), ("--workers", args.workers), ("--seeds", args.seeds),
                   ("--shrink-evals", args.shrink_evals)):
        if v <= 0:
            raise CLIError(f"{opt} must be a positive integer, got {v}", opt)
    if args.try_timeout is not None and not args.try_timeout > 0:
        raise CLIError(f"--try-timeout must be a positive number of seconds, got {args.try_timeout}",
                       "--try-timeout")
    _writable_dir(args.out, "--out")


def _search_list(as_json: bool) -> int:
    from .search import TARGETS
    from .search.claims import searchable_claims

    rows = [{"target": n, "kind": "target", "statement": t.statement} for n, t in sorted(TARGETS.items())]
    rows += [{"target": c.id, "kind": "claim-erratum" if c.erratum else "claim",
              "statement": ("as printed: " + " ".join(c.erratum.printed.split())) if c.erratum else c.summary()}
             for c in searchable_claims()]
    if as_json:
        print(json.dumps(rows, indent=1))
        return 0
    for r in rows:
        tag = {"target": "", "claim": "  [claim]", "claim-erratum": "  [claim, printed form: refutable]"}[r["kind"]]
        print(f"{r['target']}{tag}\n    {r['statement']}")
    print(f"{len(rows)} targets ({sum(r['kind'] == 'target' for r in rows)} built in, "
          f"{sum(r['kind'] != 'target' for r in rows)} claims); a conjecture of your own: FILE.py:NAME")
    return 0


def _resolve_target(name: str):
    """The target object for a name, or a one-line reason why there is none."""
    from .search import _get

    try:
        return _get(name)
    except KeyError:
        from .claims.base import all_claims

        if name in {c.id for c in all_claims()}:
            raise
        raise CLIError(f"unknown search target {name!r}; `exactchiral search list` shows the targets and claims",
                       "target") from None


def cmd_search(args) -> int:
    from .search import load_targets, read_state, recheck_file, search, shrink, write_hit

    load_targets()
    if args.target == "list":
        return _search_list(args.json)
    tgt = _resolve_target(args.target)
    _search_checks(args)
    base = _seed(args.seed)
    seeds = [base + k for k in range(args.seeds)] if isinstance(base, int) else [base]
    states = {s: (f"{args.state}.{s}" if args.state and len(seeds) > 1 else args.state) for s in seeds}
    for s in seeds:  # a bad state file is refused before any search runs
        if states[s]:
            read_state(states[s], args.target, s)
    show = args.progress or (sys.stderr.isatty() and not args.json)
    summary = []
    for s in seeds:
        done = [0]
        t0 = time.perf_counter()

        def prog(d, total, s=s):
            done[0] = d
            if show:
                rate = d / max(time.perf_counter() - t0, 1e-9)
                print(f"\rseed {s}: {d}/{total} tries, {rate:.0f} tries/s, no hit yet", end="", file=sys.stderr,
                      flush=True)
        try:
            r = search(args.target, seed=s, max_tries=args.max_tries, workers=args.workers,
                       scheduler=args.scheduler, progress=prog, state_file=states[s], try_timeout=args.try_timeout)
        except KeyboardInterrupt:
            if show:
                print(file=sys.stderr)
            tail = (f"; state saved in {states[s]}: rerun the same command to resume" if states[s]
                    else "; rerun with --state FILE to make a search resumable")
            raise CLIError(f"interrupted: seed {s}, {done[0]} tries done in {time.perf_counter() - t0:.1f}s"
                           + tail, "search") from None
        if show:
            print(file=sys.stderr)
        rec = {"seed": s, "hit": r.hit, "tries": r.tries, "seconds": round(r.seconds, 2),
               "timeouts": list(r.timeouts)}
        if r.hit:
            t1 = time.perf_counter()

            def sprog(stage, evals, size):
                if show:
                    print(f"\rshrinking ({stage}): {evals} evaluations, size {size}, "
                          f"{time.perf_counter() - t1:.1f}s   ", end="", file=sys.stderr, flush=True)
            inst, out = (r.instance, r.outcome) if args.no_shrink else shrink(
                tgt, r, progress=sprog, timeout=args.try_timeout, max_evals=args.shrink_evals)
            if show and not args.no_shrink:
                print(file=sys.stderr)
            rec["shrink_seconds"] = round(time.perf_counter() - t1, 2)
            label = args.target if tgt.kind != "conjecture" else "_".join(
                (Path(args.target.rsplit(":", 1)[0]).stem, args.target.rsplit(":", 1)[1]))
            stem = re.sub(r"[^A-Za-z0-9.-]+", "_", label) + f"_seed{s}"
            files = write_hit(tgt, inst, out, args.out, stem, draws=r.draws if args.no_shrink else r.shrunk_draws)
            chk = recheck_file(files["json"])
            ents = tgt.entries(inst) if tgt.entries else []
            rec.update(files=files, rechecked_from_file=chk.ok, max_abs_entry=max((abs(e) for e in ents), default=None))
            if tgt.kind == "claim":
                rec["new_erratum_candidate"] = True
        summary.append(rec)
        if not args.json:
            line = f"seed {s}: " + (f"hit after {r.tries} tries ({r.seconds:.1f}s)" if r.hit
                                    else f"no hit in {r.tries} tries ({r.seconds:.1f}s)")
            if r.hit:
                size = f"max |entry| {rec['max_abs_entry']}" if rec["max_abs_entry"] is not None else ""
                first = size if args.no_shrink else f"shrunk in {rec['shrink_seconds']:.1f}s" + (
                    f" to {size}" if size else "")
                parts = [first, f"re-checked from file: {rec['rechecked_from_file']}", rec["files"]["json"]]
                line += "; " + "; ".join(p for p in parts if p)
                if tgt.kind == "claim":
                    line += "\n  a verified claim fails here: a new erratum candidate — please report it"
            if r.timeouts:
                line += f"\n  {len(r.timeouts)} tries exceeded --try-timeout and were skipped: {r.timeouts[:10]}"
            print(line)
    if args.json:
        print(json.dumps({"target": args.target, "runs": summary}, indent=1))
    return 0 if all(x.get("rechecked_from_file", True) for x in summary) else 1


def cmd_audit(args) -> int:
    from .audit import audit, format_text, instance_of
    from .sfm import read_model

    if args.limit < 0:
        raise CLIError(f"--limit must be >= 0, got {args.limit}", "--limit")
    if args.write_instance:
        _writable_file(args.write_instance, "--write-instance")
    if not Path(args.model).exists():
        raise CLIError(f"{args.model}: no such file or directory", "model")
    t0 = time.perf_counter()
    model = read_model(args.model, args.format)
    t_read = time.perf_counter() - t0
    report = audit(model, projective=args.projective, certificates=args.certificates,
                   limit=None if args.json else max(args.limit, 1), read_seconds=t_read)
    if args.write_instance:
        with open(args.write_instance, "w", encoding="utf-8") as f:
            json.dump(instance_of(model), f)
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        print(format_text(report, args.limit))
    checked = all(report[k]["checked"] for k in ("projective", "euclidean") if k in report
                  and report[k]["possible"] is not None) and report["boundary_checked"]
    return 0 if checked else 1


def _print_report(report: dict) -> None:
    # the id column is as wide as the longest id that still lets the line fit WIDTH columns
    width = min(max((len(r["id"]) for r in report["claims"]), default=10), WIDTH - 46)
    for r in report["claims"]:
        f = r["float"]
        fl = f"  float {f['agree']}/{f['instances']} agree" if f["instances"] else ""
        vac = f" ({r['vacuous']} vacuous)" if r.get("vacuous") else ""
        print(f"{r['status']:<9} {r['id']:<{width}}  {r['instances']:>4} inst{vac}{fl}  ({r['seconds']:.2f}s)")
        if r["status"] not in ("proved", "verified"):
            kind = f"[{r['erratum_kind']}] " if r.get("erratum_kind") else ""
            print(textwrap.fill(kind + r["detail"], WIDTH, initial_indent=" " * 10, subsequent_indent=" " * 10))
    s = report["summary"]
    print(f"exactchiral {report['exactchiral']}, seed {report['seed']}: "
          + ", ".join(f"{v} {k}" for k, v in s.items() if v) + f" ({len(report['claims'])} claims)")


def main(argv=None) -> int:
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # --help / --version exit 0, usage errors 2
        return e.code if isinstance(e.code, int) else 2
    if args.command is None:
        parser.print_help()
        return 2
    from .errors import ExactChiralError
    from .optional import MissingOptional

    as_json = bool(getattr(args, "json", False))
    try:
        return {"list": cmd_list, "verify": cmd_verify, "prove": cmd_prove, "check": cmd_check,
                "search": cmd_search, "audit": cmd_audit}[args.command](args)
    except CLIError as e:
        return _fail(str(e), e.field, as_json)
    except (ExactChiralError, MissingOptional) as e:
        return _fail(str(e), getattr(e, "field", None), as_json)
    except BrokenPipeError:  # the reader of stdout went away (`| head`): not an error of ours
        return 0
    except OSError as e:  # a file the user named cannot be read or written
        name = e.filename if e.filename is not None else ""
        return _fail(f"{name}: {e.strerror or e}" if name else str(e), None, as_json)
    except KeyboardInterrupt:
        return _fail("interrupted", None, as_json)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 2


if __name__ == "__main__":
    sys.exit(main())
