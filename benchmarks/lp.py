"""Benchmark: cheiral-inequality shaped strict feasibility problems  {v : a_k^T v > 0 for all k}.

Rows a_k = sigma_k H X_k for a random rational scene: points X_k (integer homogeneous 4-vectors, or 5-vectors for
d = 5), a random integer homography H, and signs sigma_k = sign(v*^T H X_k) for a hidden plane v* (feasible), or
the same with 2% of the signs flipped (noisy: infeasible once n is large; the exact answer decides).

Compared: exactchiral (``feasible`` + the independent checker ``check_feasibility``), scipy HiGHS (float LP
max t s.t. A v >= t, t <= 1, -1 <= v <= 1) and sympy ``lpmax`` on the same LP (in a subprocess with a time cap; its
verdict "t* > 0" and its argmax are checked exactly against exactchiral's certified answer).

    python benchmarks/lp.py [--sizes 10 100 1000 10000] [--sympy-cap 20] [--sympy-max-n 10000]
"""

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import numpy as np  # noqa: E402
from scipy.optimize import linprog  # noqa: E402

from exactchiral.cones import feasible  # noqa: E402
from exactchiral.cones.certificates import check_feasibility  # noqa: E402


def scene(n, d, noisy, seed):
    rng = random.Random(seed)
    H = [[rng.randint(-5, 5) for _ in range(d)] for _ in range(d)]
    v = [rng.randint(-5, 5) for _ in range(d)]
    rows = []
    while len(rows) < n:
        X = [rng.randint(-20, 20) for _ in range(d - 1)] + [rng.randint(1, 5)]
        a = [sum(H[i][j] * X[j] for j in range(d)) for i in range(d)]
        s = sum(x * y for x, y in zip(a, v))
        if s == 0:
            continue
        sg = 1 if s > 0 else -1
        if noisy and rng.random() < 0.02:
            sg = -sg
        rows.append([sg * x for x in a])
    return rows


def run_exact(rows):
    t = time.perf_counter()
    r = feasible(strict=rows)
    ok = check_feasibility({"strict": rows}, r)
    return time.perf_counter() - t, r.feasible, ok


def run_highs(rows):
    A = np.array(rows, dtype=float)
    n, d = A.shape
    t = time.perf_counter()
    res = linprog(np.r_[np.zeros(d), -1.0], A_ub=np.c_[-A, np.ones(n)], b_ub=np.zeros(n),
                  bounds=[(-1, 1)] * d + [(None, 1)], method="highs")
    el = time.perf_counter() - t
    return el, (res.status == 0 and -res.fun > 0)


SYMPY_CODE = r"""
import json, sys, time
from sympy import symbols, Rational
from sympy.solvers.simplex import lpmax
rows = json.load(open(sys.argv[1]))
d = len(rows[0]); v = symbols(f"v0:{d}"); t = symbols("t")
cons = [sum(a * x for a, x in zip(r, v)) >= t for r in rows] + [t <= 1] + [x <= 1 for x in v] + [x >= -1 for x in v]
t0 = time.perf_counter()
try:
    val, arg = lpmax(t, cons)
    out = {"time": time.perf_counter() - t0, "value": str(val), "arg": {str(k): str(w) for k, w in arg.items()}}
except Exception as e:
    out = {"time": time.perf_counter() - t0, "error": type(e).__name__ + ": " + str(e)[:100]}
print(json.dumps(out))
"""


def run_sympy(rows, cap):
    from fractions import Fraction

    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(rows, f)
    try:
        p = subprocess.run([sys.executable, "-c", SYMPY_CODE, f.name], capture_output=True, text=True, timeout=cap)
        out = json.loads(p.stdout.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return None, "timeout", None
    finally:
        os.unlink(f.name)
    if "error" in out:
        return out["time"], "error", out["error"]
    d = len(rows[0])
    val = Fraction(out["value"])
    arg = [Fraction(out["arg"].get(f"v{i}", "0")) for i in range(d)]
    targ = Fraction(out["arg"].get("t", "0"))
    argmax_ok = all(sum(a * x for a, x in zip(r, arg)) >= targ for r in rows) and targ == val
    return out["time"], val > 0, argmax_ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000, 10000])
    ap.add_argument("--dims", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--sympy-cap", type=float, default=20.0, help="seconds per sympy problem")
    ap.add_argument("--sympy-max-n", type=int, default=1000, help="largest n given to sympy (10000: minutes)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    run_exact([[1, 0, 0, 0]])  # warm-up imports
    run_highs([[1.0, 0, 0, 0]])
    wrong = finished = timeouts = 0
    print(f"{'d':>2} {'n':>6} {'case':>8} {'exact':>9} {'HiGHS':>9} {'ratio':>7} {'sympy':>9} {'sym/ex':>8}  verdicts")
    for d in args.dims:
        for n in args.sizes:
            for noisy in (False, True):
                rows = scene(n, d, noisy, seed=1000 * d + n + noisy)
                te = min(run_exact(rows)[0] for _ in range(args.repeat))
                _, verdict, ok = run_exact(rows)
                th, hv = min((run_highs(rows) for _ in range(args.repeat)), key=lambda x: x[0])
                ts, sv, sarg = run_sympy(rows, args.sympy_cap) if n <= args.sympy_max_n else (None, "skipped", None)
                note = f"exact={'feas' if verdict else 'infeas'} checked={ok} highs={'feas' if hv else 'infeas'}"
                if sv in ("timeout", "error", "skipped"):
                    timeouts += sv == "timeout"
                    note += f" sympy={sv}" + (f" (cap {args.sympy_cap:g} s)" if sv == "timeout" else "")
                    sym = "-"
                    ratio_s = "-"
                else:
                    finished += 1
                    bad = (sv != verdict) or not sarg
                    wrong += bad
                    note += f" sympy={'feas' if sv else 'infeas'} argmax_ok={sarg}" + (" WRONG" if bad else "")
                    sym = f"{ts:9.3f}"
                    ratio_s = f"{ts / te:8.1f}"
                case = "noisy" if noisy else "feasible"
                print(f"{d:>2} {n:>6} {case:>8} {te:9.4f} {th:9.4f} {te / th:7.2f} {sym:>9} {ratio_s:>8}  {note}",
                      flush=True)
    print(f"sympy finished {finished} problems, wrong answers: {wrong}; timed out: {timeouts}")


if __name__ == "__main__":
    main()
