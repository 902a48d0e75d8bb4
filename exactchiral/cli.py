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
    return exit_code(report)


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
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return {"list": cmd_list, "verify": cmd_verify}[args.command](args)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 2
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
