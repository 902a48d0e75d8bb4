"""The ``exactchiral`` command line: ``list``, ``verify`` (and more as the workflow grows).

Exit codes: 0 success (for ``verify``: every claim proved, verified or a documented erratum), 1 a claim failed
(refuted or error), 2 a usage error.
"""

from __future__ import annotations

import argparse
import json
import sys

from . import __version__

PAPERS = {
    "chiral-domain": "seed 000: Agarwal, Pryhuber, Sinn, Thomas, The chiral domain of a camera arrangement",
    "triggs": "seed 001: Triggs, The geometry of projective reconstruction I",
    "hartley-mundy": "seed 002: Hartley & Mundy, Invariant and calibration-free methods ...",
    "cones": "seed 000 §2: polyhedral cones and their duals (background facts)",
}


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
    v.add_argument("--report", metavar="FILE.md", help="also write a Markdown report (claims table, errata)")

    pr = sub.add_parser("prove", help="run the symbolic proofs in proofs/ (all, or those of the given claims)")
    pr.add_argument("ids", nargs="*", metavar="ID", help="claim ids (default: every claim with a proof)")
    pr.add_argument("--json", action="store_true")
    pr.add_argument("--no-cache", action="store_true", help="expand even if a result is recorded")

    ck = sub.add_parser("check", help="answer a chirality question about your own instance file (JSON)")
    ck.add_argument("file", nargs="?", help="instance file (schema exactchiral-instance/1, see the README)")
    ck.add_argument("--question", "-q", help="the question (see `exactchiral check --list`)")
    ck.add_argument("--list", action="store_true", help="list the questions and the instance keys each needs")
    ck.add_argument("--json", action="store_true")

    se = sub.add_parser("search", help="search for counterexamples to a conjecture")
    se.add_argument("target", help="a search target (`exactchiral search list` shows them)")
    se.add_argument("--seed", default="0")
    se.add_argument("--seeds", type=int, default=1, metavar="K", help="run K seeds: seed, seed+1, ...")
    se.add_argument("--max-tries", type=int, default=100_000)
    se.add_argument("--workers", type=int, default=1, help="local worker processes")
    se.add_argument("--scheduler", metavar="ADDRESS", help="a Dask distributed scheduler (extra 'dask')")
    se.add_argument("--out", default="counterexamples", help="directory for the instance files")
    se.add_argument("--no-shrink", action="store_true")
    se.add_argument("--state", metavar="FILE", help="resume file (stop with Ctrl-C, rerun to resume)")
    se.add_argument("--json", action="store_true")
    return p


def _select(claims, only=None, paper=None) -> list:
    if paper is not None:
        if paper not in {c.paper for c in claims}:
            raise SystemExit(_usage(f"unknown paper {paper!r}; papers with claims: "
                                    + ", ".join(sorted({c.paper for c in claims}))))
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
                raise SystemExit(_usage(f"no claim matches {pat!r}" + ("" if pat in ids else
                                        "; `exactchiral list` shows the ids")))
            chosen += [c for c in hits if c not in chosen]
        claims = chosen
    return claims


def _usage(msg: str) -> int:
    print(f"exactchiral: error: {msg}", file=sys.stderr)
    return 2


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
        return _usage("--instances must be >= 0")
    claims = _select(all_claims(), only=args.only, paper=args.paper)
    report = verify(claims, seed=_seed(args.seed), instances=args.instances,
                    progress=_progress_printer(not args.quiet and not args.json and sys.stderr.isatty()))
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
    from .errors import ExactChiralError
    from .io import load_instance

    if args.list:
        for q in QUESTIONS.values():
            needs = ", ".join(k.replace("|", " or ") for k in q.needs)
            opt = f" (optional: {', '.join(q.optional)})" if q.optional else ""
            print(f"{q.name}\n  needs: {needs}{opt}\n  {q.description}")
        return 0
    if not args.file or not args.question:
        return _usage("check needs an instance FILE and --question Q (`exactchiral check --list` shows the questions)")
    try:
        inst = load_instance(args.file)
        out = ask(inst, args.question)
    except OSError as e:
        return _usage(f"cannot read {args.file}: {e}")
    except ExactChiralError as e:
        print(f"exactchiral: error: {e}", file=sys.stderr)
        if args.question not in QUESTIONS:
            print("questions: " + ", ".join(sorted(QUESTIONS)), file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"question: {out['question']}\nanswer:   {out['answer']}\nchecked:  {out['checked']}")
        if out.get("witness") is not None:
            print("witness:  " + json.dumps(out["witness"]))
        if out.get("certificate") is not None:
            print("certificate: " + json.dumps(out["certificate"]))
    return 0 if out["checked"] else 1


def cmd_search(args) -> int:
    from .search import TARGETS, load_targets, recheck_file, search, shrink, write_hit

    load_targets()
    if args.target == "list":
        for name, t in sorted(TARGETS.items()):
            print(f"{name}\n    {t.statement}")
        return 0
    if args.target not in TARGETS:
        return _usage(f"unknown search target {args.target!r}; `exactchiral search list` shows them")
    tgt = TARGETS[args.target]
    base = _seed(args.seed)
    seeds = [base + k for k in range(args.seeds)] if isinstance(base, int) else [base]
    summary = []
    for s in seeds:
        prog = None
        if sys.stderr.isatty() and not args.json:
            def prog(done, total, s=s):
                print(f"\rseed {s}: {done}/{total} tries", end="", file=sys.stderr, flush=True)
        r = search(args.target, seed=s, max_tries=args.max_tries, workers=args.workers, scheduler=args.scheduler,
                   progress=prog, state_file=(f"{args.state}.{s}" if args.state and len(seeds) > 1 else args.state))
        if prog:
            print(file=sys.stderr)
        rec = {"seed": s, "hit": r.hit, "tries": r.tries, "seconds": round(r.seconds, 2)}
        if r.hit:
            inst, out = (r.instance, r.outcome) if args.no_shrink else shrink(tgt, r)
            stem = f"{args.target.replace('/', '_')}_seed{s}"
            files = write_hit(tgt, inst, out, args.out, stem)
            re = recheck_file(files["json"])
            ents = tgt.entries(inst) if tgt.entries else []
            rec.update(files=files, rechecked_from_file=re.ok, max_abs_entry=max((abs(e) for e in ents), default=None))
        summary.append(rec)
        if not args.json:
            line = f"seed {s}: " + (f"hit after {r.tries} tries ({r.seconds:.1f}s)" if r.hit
                                    else f"no hit in {r.tries} tries ({r.seconds:.1f}s)")
            if r.hit:
                line += f"; {'' if args.no_shrink else 'shrunk to '}max |entry| {rec['max_abs_entry']}; " \
                        f"re-checked from file: " \
                        f"{rec['rechecked_from_file']}; {rec['files']['json']}"
            print(line)
    if args.json:
        print(json.dumps({"target": args.target, "runs": summary}, indent=1))
    return 0 if all(x.get("rechecked_from_file", True) for x in summary) else 1


def _print_report(report: dict) -> None:
    width = max((len(r["id"]) for r in report["claims"]), default=10)
    for r in report["claims"]:
        f = r["float"]
        fl = f"  float {f['agree']}/{f['instances']} agree" if f["instances"] else ""
        vac = f" ({r['vacuous']} vacuous)" if r.get("vacuous") else ""
        print(f"{r['status']:<9} {r['id']:<{width}}  {r['instances']:>4} inst{vac}{fl}  ({r['seconds']:.2f}s)")
        if r["status"] not in ("proved", "verified"):
            print(f"          {r['detail']}")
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
    try:
        return {"list": cmd_list, "verify": cmd_verify, "prove": cmd_prove, "check": cmd_check,
                "search": cmd_search}[args.command](args)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 2
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
