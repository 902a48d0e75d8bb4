"""Mutation testing of the trust core (issue 14), outside CI: mutmut on the checkers and what they rest on.

The trust core: every function of the checker modules (``cones/certificates.py``, ``chirality/certify.py``), of
the float filter (``chirality/membership.py``, ``predicates.py``), of the input parsers (``parse.py``) and of
``cones/systems.py``; the solvers' certificate paths (``cones/lp.py``: ``solve_lp``, its bounds, ``_solve_general``,
``_split_multipliers``, ``_package``; ``cones/fourier_motzkin.py``: the rows' multiplier histories, the elimination
steps, ``_certificate``, the back-substitution and ``feasible`` -- the simplex's pivoting, its constraint
generation and Fourier-Motzkin's redundancy pruning only search, and what they find reaches the user as a
certificate the checkers verify or a witness checked exactly); and the checker functions (with their helpers) of
``chirality/domain.py``, ``joint_image.py``, ``euclidean.py``, ``reconstruction.py``, ``cheiral.py`` and
``epipolar_segment.py``.  See :data:`TRUST_CORE`.

What makes it fit the budget (``[tool.mutmut]`` in pyproject.toml): mutmut 3 runs, for each mutant, only the tests
that call the mutated function (recorded in its stats run), fastest first and stopping at the first failure; the
test selection is the trust core's own test files; every property test runs at most ``MUTATION_MAX_EXAMPLES``
(20) hypothesis examples under mutation (``benchmarks/mutation_plugin.py``); a test that uses more than 10x its
measured time + 2 s of CPU under a mutant fails at once (the plugin: a hanging mutant is detected in seconds, not
after mutmut's per-mutant wall limit, (the sum of all its tests' times + 2 s) x 3, which is kept as a backstop);
string contents are not mutated.  ``mutants/`` is git-ignored.

``--recheck`` compares the source with the hashes saved with the verdicts (the source the saved run ran on; a
function's hash covers its arguments, its body and its module's / class's assignments), never with the
``mutants/`` copy, which mutmut rewrites on every run: every mutant of a function changed or added since is run,
the mutants of deleted functions are dropped, and the saved survivors of the other functions are re-run (after
adding tests; mutmut collects the new tests' coverage itself).

Prints, per module and in total: the number of mutants, killed, survived, timed out, not run; the **raw kill
rate** (killed / run), the mutants marked equivalent (``benchmarks/mutation_equivalents.txt``: one mutant name per
line, ``#`` and a one-line reason after it; at most 3% of all mutants) and the kill rate over the non-equivalent
mutants (target >= 95%); then the survivors (``--show`` prints each survivor's diff), the wall time and the CPU
time of the run (on a shared machine the CPU time / 2 is what the run takes on 2 free cores).

    pip install -e '.[mutation]'
    python benchmarks/mutation.py                      # everything, 60-minute budget, 2 workers
    python benchmarks/mutation.py --modules certify domain --budget 15
    python benchmarks/mutation.py --recheck            # after adding tests: re-run only the saved survivors
    python benchmarks/mutation.py --report-only        # re-read the saved results
"""

from __future__ import annotations

import argparse
import ast
import fnmatch
import hashlib
import json
import os
import pathlib
import re
import resource
import signal
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
EQUIVALENTS = ROOT / "benchmarks" / "mutation_equivalents.txt"
#: the verdicts of the last run (``--recheck`` updates the survivors' verdicts in place)
SAVED = ROOT / "mutants" / "trust_core_results.json"
#: statuses that count as survived (a mutant no test covers has survived too)
SURVIVED = ("survived", "no tests", "suspicious")

#: module key -> mutmut name patterns (mutmut names a mutant ``<module>.x_<function>__mutmut_<k>``, methods
#: ``<module>.xǁ<Class>ǁ<method>__mutmut_<k>``)
TRUST_CORE = {
    "certificates": ["exactchiral.cones.certificates.*"],
    "certify": ["exactchiral.chirality.certify.*"],
    "membership": ["exactchiral.chirality.membership.*"],
    "predicates": ["exactchiral.predicates.*"],
    "parse": ["exactchiral.parse.*"],
    "systems": ["exactchiral.cones.systems.*"],
    # the solvers: the paths that turn a search result into the returned certificate (the simplex's pivoting, the
    # constraint-generation loop and Fourier-Motzkin's redundancy pruning only search: whatever they find reaches
    # the user through these functions, as a certificate the checkers verify, or as a witness checked exactly)
    "lp": [f"exactchiral.cones.lp.x_{f}__*" for f in (
        "solve_lp", "_parse_bound", "_parse_bounds", "_bound_rows", "_solve_general", "_split_multipliers",
        "_package", "_resolve_hint")],
    "fourier_motzkin": [f"exactchiral.cones.fourier_motzkin.{f}__*" for f in (
        "xǁFMRowǁscaled", "xǁFMRowǁplus", "xǁFMRowǁis_contradiction", "x__normalise", "x__initial_rows",
        "x__check_constant", "x__eliminate_equation", "x__eliminate_inequalities", "x__run", "x__certificate",
        "x__parse", "x__pick", "x__back_substitute", "x_feasible")],
    "domain": [f"exactchiral.chirality.domain.x_{f}__*" for f in (
        "check_membership_witness", "check_membership_certificate", "check_emptiness_answer", "_mapping",
        "_sign_field", "eps_for")],
    "joint_image": [f"exactchiral.chirality.joint_image.x_{f}__*" for f in (
        "check_joint_image_answer", "check_closure_certificate", "check_chiral_closure_witness",
        "check_chiral_answer", "check_chiral_closure_certificate", "_cvec", "_cmap", "_cbool", "_maps_to",
        "_fibre_basis", "_check_line_certificate", "_rows_of_certificate", "_is_centre")],
    "euclidean": ["exactchiral.chirality.euclidean.x_check_euclidean_answer__*"],
    "reconstruction": ["exactchiral.chirality.reconstruction.x_check_signing_certificate__*"],
    "cheiral": [f"exactchiral.chirality.cheiral.x_{f}__*" for f in ("check_reduction_at", "in_printed_S")],
    "epipolar_segment": [f"exactchiral.chirality.epipolar_segment.x_{f}__*" for f in (
        "check_epipolar_segment", "_arcs", "_arc_param", "_contains")],
}

STATUS_RE = re.compile(r"^\s*(\S+__mutmut_\d+): (.+)$")


def read_equivalents() -> dict:
    out = {}
    if EQUIVALENTS.exists():
        for line in EQUIVALENTS.read_text(encoding="utf-8").splitlines():
            name, _, reason = line.partition("#")
            if name.strip():
                out[name.strip()] = reason.strip()
    return out


def function_hashes(root: pathlib.Path, mutated: bool = False) -> dict:
    """{mutmut function name (``module.x_f``, ``module.xǁCǁm``): hash of what decides its behaviour} for the
    trust-core files under ``root``: the source (default) or the ``mutants/`` copy (``mutated``: its
    ``__mutmut_orig`` functions; only a fallback for results saved before the hashes were saved with them).

    The hash of a function covers its arguments (defaults included), its body, and the module-level (or class-level)
    assignments of its module or class: a changed constant (a bit limit, a tolerance) changes every verdict that
    rests on it, so it counts as a change of every function beside it."""
    out = {}
    for path in sorted((root / "exactchiral").rglob("*.py")):
        module = ".".join(path.relative_to(root).with_suffix("").parts)
        if not any(p.startswith(module + ".") for ps in TRUST_CORE.values() for p in ps):
            continue
        out.update(source_function_hashes(module, path.read_text(encoding="utf-8"), mutated))
    return out


def source_function_hashes(module: str, source: str, mutated: bool = False) -> dict:
    """:func:`function_hashes` of one module's ``source`` (a pure function of the text, tested)."""
    tree = ast.parse(source)
    out = {}

    def constants(node) -> str:
        return "".join(ast.dump(st) for st in node.body if isinstance(st, (ast.Assign, ast.AnnAssign, ast.AugAssign))
                       and not any("mutmut" in ast.dump(t) for t in getattr(st, "targets", [getattr(st, "target",
                                                                                                   None)])))

    module_constants = constants(tree)
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Module, ast.ClassDef)):
            continue
        scope_constants = module_constants + (constants(node) if isinstance(node, ast.ClassDef) else "")
        for fn in node.body:
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            if mutated:
                if not fn.name.endswith("__mutmut_orig"):
                    continue
                name = fn.name[:-len("__mutmut_orig")]
            elif isinstance(node, ast.ClassDef):
                name = f"x\u01c1{node.name}\u01c1{fn.name}"
            else:
                name = f"x_{fn.name}"
            code = ast.dump(ast.Module(body=fn.body, type_ignores=[])) + ast.dump(fn.args) + scope_constants
            out[f"{module}.{name}"] = hashlib.sha256(code.encode()).hexdigest()[:16]
    return out


def function_of(mutant: str) -> str:
    """``module.x_f__mutmut_7`` -> ``module.x_f``."""
    return mutant.rsplit("__mutmut_", 1)[0]


def plan_recheck(saved: dict, baseline: dict, now: dict, equivalents, in_scope) -> tuple[list, list, list]:
    """What ``--recheck`` must run: ``(survivors, changed, removed)``.

    ``saved`` {mutant: status} and ``baseline`` {function: hash} are the saved run's verdicts and the hashes of the
    source it ran on; ``now`` the hashes of the source today; ``in_scope(function) -> bool``.  ``changed``: every
    in-scope function whose hash differs from the baseline, or that the baseline does not know (added since: its
    mutants were never run); all their mutants run again.  ``removed``: functions of the baseline deleted since
    (their mutants are gone).  ``survivors``: the saved survivors, not marked equivalent, of the other functions."""
    changed = sorted(f for f in now if in_scope(f) and baseline.get(f) != now[f])
    removed = sorted(f for f in baseline if f not in now)
    skip = set(changed) | set(removed)
    survivors = sorted(n for n, st in saved.items() if st in SURVIVED and n not in equivalents
                       and in_scope(function_of(n)) and function_of(n) not in skip)
    return survivors, changed, removed


def merge_recheck(saved: dict, new: dict, survivors, changed, removed) -> dict:
    """The saved verdicts updated by a recheck run: the mutants of changed and removed functions are dropped and the
    changed functions' mutants today (``new``, mutmut's verdicts after the run) take their place; a survivor
    re-run gets its new verdict (one not reached in the budget keeps its saved one)."""
    skip = set(changed) | set(removed)
    merged = {n: st for n, st in saved.items() if function_of(n) not in skip}
    merged.update({n: new[n] for n in survivors if new.get(n) not in (None, "not checked")})
    merged.update({n: st for n, st in new.items() if function_of(n) in set(changed)})
    return merged


def load_saved() -> tuple[dict, dict | None]:
    """(verdicts, source hashes of the run that produced them, or None for a file saved without them)."""
    data = json.loads(SAVED.read_text(encoding="utf-8"))
    if "verdicts" in data and isinstance(data["verdicts"], dict):
        return data["verdicts"], data.get("function_hashes")
    return data, None


def save(verdicts: dict, hashes: dict) -> None:
    SAVED.write_text(json.dumps({"function_hashes": hashes, "verdicts": verdicts}, indent=0, sort_keys=True),
                     encoding="utf-8")


def results() -> dict:
    """{mutant name: status} from ``mutmut results --all true``."""
    out = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=ROOT,
                         capture_output=True, text=True).stdout
    res = {}
    for line in out.splitlines():
        m = STATUS_RE.match(line)
        if m:
            res[m.group(1)] = m.group(2).strip()
    return res


def module_of(name: str, modules) -> str | None:
    for key in modules:
        if any(fnmatch.fnmatchcase(name, p) for p in TRUST_CORE[key]):
            return key
    return None


def report(modules, show: bool) -> int:
    res = load_saved()[0] if SAVED.exists() else results()
    eq = read_equivalents()
    rows, survivors = {}, []
    for name, status in res.items():
        key = module_of(name, modules)
        if key is None:
            continue
        r = rows.setdefault(key, {"mutants": 0, "killed": 0, "survived": 0, "timeout": 0, "not run": 0,
                                  "equivalent": 0})
        r["mutants"] += 1
        if status in ("killed", "segfault", "caught by type check"):
            r["killed"] += 1
        elif status in SURVIVED:
            if name in eq:
                r["equivalent"] += 1
            else:
                survivors.append(name)
            r["survived"] += 1
        elif status == "timeout":
            r["timeout"] += 1
            r["killed"] += 1  # a mutant that makes the tests hang is detected (mutmut's convention)
        else:  # not checked, skipped: not run within the budget
            r["not run"] += 1
    total = {k: sum(r[k] for r in rows.values()) for k in ("mutants", "killed", "survived", "timeout", "not run",
                                                            "equivalent")}
    print(f"{'module':18s} {'mutants':>8s} {'run':>6s} {'killed':>7s} {'survived':>8s} {'equiv':>6s} "
          f"{'raw kill':>9s} {'non-equiv kill':>15s}")
    for key, r in list(sorted(rows.items())) + [("TOTAL", total)]:
        run = r["mutants"] - r["not run"]
        raw = r["killed"] / run if run else float("nan")
        ne = r["killed"] / (run - r["equivalent"]) if run - r["equivalent"] else float("nan")
        print(f"{key:18s} {r['mutants']:8d} {run:6d} {r['killed']:7d} {r['survived']:8d} {r['equivalent']:6d} "
              f"{100 * raw:8.1f}% {100 * ne:14.1f}%")
    share = total["equivalent"] / max(1, total["mutants"])
    print(f"equivalents marked: {total['equivalent']} of {total['mutants']} mutants ({100 * share:.2f}%; at most 3%)")
    for name in sorted(n for n in eq if n in res and module_of(n, modules)):
        print(f"  equivalent {name}: {eq[name]}")
    print(f"survivors ({len(survivors)}):")
    for name in sorted(survivors):
        print(f"  {name}")
        if show:
            diff = subprocess.run([sys.executable, "-m", "mutmut", "show", name], cwd=ROOT, capture_output=True,
                                  text=True).stdout
            print("\n".join("      " + ln for ln in diff.splitlines() if ln.startswith(("-", "+"))
                            and not ln.startswith(("---", "+++"))))
    if share > 0.03:
        print("more than 3% of the mutants are marked equivalent: the measurement does not count")
        return 1
    return 0


def run_mutmut(names, jobs: int, budget: float, log) -> float:
    """Run mutmut on ``names`` (patterns or mutant names) under ``nice -n 10``; returns the wall minutes."""
    env = dict(os.environ, HYPOTHESIS_PROFILE="ci",
               PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT / "benchmarks"), os.environ.get("PYTHONPATH")])))
    env.setdefault("MUTATION_MAX_EXAMPLES", "20")
    cmd = ["nice", "-n", "10", sys.executable, "-m", "mutmut", "run", "--max-children", str(jobs), *names]
    t0 = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = open(log, "w", encoding="utf-8") if log else subprocess.DEVNULL
    # its own session, so that at the budget mutmut and its forked workers stop together (SIGINT: mutmut stops
    # its workers and keeps every verdict it has)
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        proc.wait(timeout=budget * 60)
        print(f"mutmut finished in {(time.perf_counter() - t0) / 60:.1f} min")
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        print(f"mutmut stopped at the {budget:.0f}-minute budget: the mutants not run are listed as such")
    finally:
        if log:
            out.close()
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    print(f"wall {(time.perf_counter() - t0) / 60:.1f} min, CPU {cpu / 60:.1f} min (mutmut and its workers): "
          f"{cpu / 120:.1f} min on 2 free cores")
    return (time.perf_counter() - t0) / 60


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--modules", nargs="*", default=list(TRUST_CORE), choices=list(TRUST_CORE))
    ap.add_argument("--budget", type=float, default=60.0, help="wall-clock minutes for the mutmut run")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--report-only", action="store_true")
    ap.add_argument("--recheck", action="store_true",
                    help="re-run only the survivors of the saved full run (after adding tests) and merge")
    ap.add_argument("--log", help="write mutmut's own output to this file")
    ap.add_argument("--show", action="store_true", help="print each survivor's diff")
    a = ap.parse_args()
    def in_scope(function: str) -> bool:
        return module_of(function + "__mutmut_1", a.modules) is not None

    if a.recheck:
        saved, baseline = load_saved()
        if baseline is None:  # saved before the hashes were: the mutants/ copy is the best guess of its source
            print("the saved results carry no source hashes: comparing with the mutants/ copy (mutmut rewrites it on "
                  "every run, so a function changed before an earlier recheck is not seen)")
            baseline = function_hashes(ROOT / "mutants", True)
        # the hashes of the source this recheck runs on, taken before mutmut copies it
        now = function_hashes(ROOT)
        names, changed, removed = plan_recheck(saved, baseline, now, read_equivalents(), in_scope)
        print(f"re-running the {len(names)} survivors of the saved run and every mutant of the {len(changed)} "
              f"functions changed or added since: {', '.join(changed) or '-'}; removed since: "
              f"{', '.join(removed) or '-'}")
        if names or changed:
            run_mutmut(names + [f"{f}__mutmut_*" for f in changed], a.jobs, a.budget, a.log)
        merged = merge_recheck(saved, results(), names, changed, removed)
        # the baseline moves to today's source for the functions re-run, and only for them
        hashes = {f: h for f, h in baseline.items() if f not in removed}
        hashes.update({f: now[f] for f in changed})
        save(merged, hashes)
    elif not a.report_only:
        now = function_hashes(ROOT)
        run_mutmut([p for key in a.modules for p in TRUST_CORE[key]], a.jobs, a.budget, a.log)
        save(results(), now)
    return report(a.modules, a.show)


if __name__ == "__main__":
    sys.exit(main())
