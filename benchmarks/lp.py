"""Benchmark: the certified exact LP (``exactchiral.cones.solve_lp``) against the exact LPs of cddlib (GMP) and PPL,
and against the float LP HiGHS, on cheiral-inequality shaped problems with n rows in d = 4 and 5 dimensions.

The problems.  Rows a_k = sigma_k H X_k for a random rational scene: points X_k (integer homogeneous d-vectors), a
random integer homography H, and signs sigma_k = sign(v*^T H X_k) for a hidden plane v* ("feasible"), or the same
with 2% of the signs flipped ("noisy": infeasible once n is large).  Every solver gets the same LP, which decides
whether {v : a_k^T v > 0 for all k} is non-empty (optimum t* > 0):

    max t  s.t.  a_k^T v >= t (k = 1..n),  t <= 1,  -1 <= v_j <= 1      (d + 1 variables, n + 2d + 1 rows)

Each solver gets it in its own input form, built outside the timed region from the same integer rows: exactchiral
int64 numpy arrays (``A_ub = [-A | 1]``, ``b_ub = 0``, bounds), HiGHS (``scipy.optimize.linprog``) the same arrays
in float64, cddlib the list-of-lists array ``[b | A]`` (``0 <= b + A x``), PPL a ``Constraint_System``.

Timed.  exactchiral: the whole ``solve_lp`` call (conversion, solve, certificate); its certificate is then checked
by the independent checker ``exactchiral.cones.certificates.check_lp`` (column "check", not in the ratios: no peer
checks anything).  cddlib: ``linprog_from_array`` ("build") and ``linprog_solve`` ("solve") separately; PPL: the
``MIP_Problem`` construction and ``solve()`` separately; the ratios use the peers' solve time only (in their
favour; "(build)" is printed beside).  HiGHS: the ``linprog`` call.  Every answer is compared with exactchiral's certified optimum: the exact
peers must give the same rational t*, HiGHS the same verdict and t* to 1e-6.  Optionally sympy ``lpmax`` (in a
subprocess with a time cap, as before).

Measurement: each solver runs ``--repeat`` times per problem, interleaved with the others (so that they share the
machine's load); the median is printed (the targets also give the ratio of the best runs, which a
loaded machine disturbs less).  The time cap (``--cap`` seconds, per run) stops PPL by an alarm signal
(cysignals turns it into an exception); a peer that hits the cap is reported as "cap" and not run again at larger
n (at larger n its column reads "cap" too: it would need longer still).  The load average is printed before and
after.  The machine may be shared: run it under ``nice -n 19``.

Targets (issue 21, item 3): exactchiral ahead of both exact peers at n = 10^3 .. 10^5; within 1.0x of HiGHS at
n = 10^5 .. 10^6.

Peers (benchmark only, not dependencies of the package)::

    apt-get install -y libcdd-dev libgmp-dev      # Debian's cddlib, which pycddlib >= 3 builds against
    pip install 'pycddlib>=3' pplpy               # cdd.gmp.linprog_from_array / linprog_solve; ppl.MIP_Problem

Run::

    nice -n 19 python benchmarks/lp.py [--sizes 1000 10000 100000 1000000] [--dims 4 5] [--repeat 5] [--cap 60]
                                       [--ppl-max-n 100000] [--sympy-max-n 0]
"""

import argparse
import json
import os
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import numpy as np  # noqa: E402

from exactchiral.cones import solve_lp  # noqa: E402
from exactchiral.cones.certificates import check_lp  # noqa: E402
from exactchiral.errors import CertificateFormatError  # noqa: E402

PEERS_MISSING = """benchmarks/lp.py needs the exact peers cddlib (pycddlib >= 3, GMP) and PPL (pplpy), and scipy:
    apt-get install -y libcdd-dev libgmp-dev
    pip install 'pycddlib>=3' pplpy scipy
(benchmark only: they are not dependencies of exactchiral)"""


def _peers():
    try:
        import cdd
        import cdd.gmp
        import ppl
        from scipy.optimize import linprog
    except ImportError as e:
        sys.exit(f"{PEERS_MISSING}\nmissing: {e}")
    version = getattr(cdd, "__version__", None)
    if not hasattr(cdd.gmp, "linprog_from_array"):
        sys.exit(f"{PEERS_MISSING}\npycddlib {version} is older than 3")
    return cdd, ppl, linprog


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


# ---------------------------------------------------------------------------------------------------------------
# one LP, four input forms
# ---------------------------------------------------------------------------------------------------------------

def exact_question(rows):
    """``max t  s.t.  -A v + t <= 0,  -1 <= v <= 1,  t <= 1`` for ``solve_lp`` (int64 arrays)."""
    A = np.asarray(rows, dtype=np.int64)
    n, d = A.shape
    return {"c": [0] * d + [1], "A_ub": np.c_[-A, np.ones(n, dtype=np.int64)], "b_ub": np.zeros(n, dtype=np.int64),
            "bounds": [(-1, 1)] * d + [(None, 1)]}


def cdd_array(rows):
    d = len(rows[0])
    arr = [[0] + list(r) + [-1] for r in rows]
    arr.append([1] + [0] * d + [-1])
    for j in range(d):
        arr.append([1] + [-int(k == j) for k in range(d)] + [0])
        arr.append([1] + [int(k == j) for k in range(d)] + [0])
    arr.append([0] * (d + 1) + [1])  # objective t
    return arr


def run_exact(q):
    t = time.perf_counter()
    r = solve_lp(**q)
    return time.perf_counter() - t, r


def run_highs(linprog, Af, d):
    n = Af.shape[0]
    t = time.perf_counter()
    res = linprog(np.r_[np.zeros(d), -1.0], A_ub=np.c_[-Af, np.ones(n)], b_ub=np.zeros(n),
                  bounds=[(-1, 1)] * d + [(None, 1)], method="highs")
    el = time.perf_counter() - t
    return el, (-res.fun if res.status == 0 else None)


def run_cdd(cdd, arr):
    t0 = time.perf_counter()
    lp = cdd.gmp.linprog_from_array(arr, cdd.LPObjType.MAX)
    t1 = time.perf_counter()
    cdd.gmp.linprog_solve(lp)
    t2 = time.perf_counter()
    ok = lp.status == cdd.LPStatusType.OPTIMAL
    return t1 - t0, t2 - t1, (Fraction(lp.obj_value) if ok else None)


def run_ppl(ppl, rows):
    d = len(rows[0])
    t0 = time.perf_counter()
    cs = ppl.Constraint_System()
    for r in rows:
        cs.insert(ppl.Linear_Expression(list(r) + [-1], 0) >= 0)
    T = ppl.Variable(d)
    cs.insert(T <= 1)
    for j in range(d):
        cs.insert(ppl.Variable(j) <= 1)
        cs.insert(ppl.Variable(j) >= -1)
    mip = ppl.MIP_Problem(d + 1, cs, ppl.Linear_Expression(T), "maximization")
    t1 = time.perf_counter()
    st = mip.solve()
    t2 = time.perf_counter()
    val = mip.optimal_value() if st.get("status") == "optimized" else None
    return t1 - t0, t2 - t1, (Fraction(int(val.numerator), int(val.denominator)) if val is not None else None)


class Capped(Exception):
    pass


def capped(fn, cap):
    """``fn()`` with an alarm after ``cap`` seconds (PPL's solve is interruptible through cysignals)."""
    def alarm(signum, frame):
        raise Capped()

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, cap)
    try:
        return fn()
    except KeyboardInterrupt:  # cysignals' AlarmInterrupt inside the C++ solver
        raise Capped() from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


SYMPY_CODE = r"""
import json, sys, time
from sympy.solvers.simplex import lpmax
from sympy import symbols
rows = json.load(open(sys.argv[1]))
d = len(rows[0]); v = symbols(f"v0:{d}"); t = symbols("t")
cons = [sum(a * x for a, x in zip(r, v)) >= t for r in rows] + [t <= 1] + [x <= 1 for x in v] + [x >= -1 for x in v]
t0 = time.perf_counter()
try:
    val, arg = lpmax(t, cons)
    out = {"time": time.perf_counter() - t0, "value": str(val)}
except Exception as e:
    out = {"time": time.perf_counter() - t0, "error": type(e).__name__ + ": " + str(e)[:100]}
print(json.dumps(out))
"""


def run_sympy(rows, cap):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(rows, f)
    try:
        p = subprocess.run([sys.executable, "-c", SYMPY_CODE, f.name], capture_output=True, text=True, timeout=cap)
        out = json.loads(p.stdout.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return None, "cap"
    finally:
        os.unlink(f.name)
    if "error" in out:
        return out["time"], "error"
    return out["time"], Fraction(out["value"])


def fmt(t):
    return "-" if t is None else ("cap" if t == "cap" else f"{t:.4f}")


def ratio(a, b):
    return "-" if a is None or b in (None, "cap") else f"{a / b:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000, 100000, 1000000])
    ap.add_argument("--dims", type=int, nargs="+", default=[4, 5])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--cap", type=float, default=60.0, help="seconds per PPL / sympy run")
    ap.add_argument("--ppl-max-n", type=int, default=100000, help="largest n given to PPL")
    ap.add_argument("--cdd-max-n", type=int, default=10 ** 7, help="largest n given to cddlib")
    ap.add_argument("--sympy-max-n", type=int, default=0, help="largest n given to sympy lpmax (0: none)")
    ap.add_argument("--no-check", action="store_true", help="skip the independent certificate check")
    args = ap.parse_args()
    cdd, ppl, linprog = _peers()
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}; {os.cpu_count()} cores; "
          f"repeat {args.repeat}, medians in seconds; ratios = exactchiral / peer (solve only for cdd and PPL)")
    warm = exact_question(scene(50, 4, False, 1))
    run_exact(warm)
    run_highs(linprog, warm["A_ub"][:, :4].astype(float) * -1, 4)
    hdr = (f"{'d':>2} {'n':>8} {'case':>8} {'exact':>8} {'check':>7} {'HiGHS':>8} {'ex/H':>6} {'cdd':>8} "
           f"{'(build)':>8} {'ex/cdd':>7} {'PPL':>8} {'(build)':>8} {'ex/PPL':>7} {'sympy':>8}  answers")
    print(hdr)
    wrong = 0
    summary = []
    for d in args.dims:
        capped_out = {"ppl": None, "sympy": None}  # the n at which a peer hit the cap: not run at larger n
        for n in args.sizes:
            for noisy in (False, True):
                rows = scene(n, d, noisy, seed=1000 * d + n + noisy)
                q = exact_question(rows)
                Af = np.asarray(rows, dtype=np.float64)
                arr = cdd_array(rows) if n <= args.cdd_max_n else None
                use_ppl = n <= args.ppl_max_n and (capped_out["ppl"] is None or n <= capped_out["ppl"])
                tp = [] if use_ppl else ("cap" if capped_out["ppl"] is not None else None)
                te, th, tc, tcb, tpb = [], [], [], [], []
                res = hval = cval = pval = None
                for _ in range(args.repeat):
                    t, res = run_exact(q)
                    te.append(t)
                    t, hval = run_highs(linprog, Af, d)
                    th.append(t)
                    if arr is not None:
                        b, s, cval = run_cdd(cdd, arr)
                        tcb.append(b)
                        tc.append(s)
                    if use_ppl:
                        try:
                            b, s, pval = capped(lambda: run_ppl(ppl, rows), args.cap)
                            tpb.append(b)
                            tp.append(s)
                        except Capped:
                            use_ppl = False
                            capped_out["ppl"] = n
                            tp = "cap"
                med = {k: (statistics.median(v) if isinstance(v, list) and v else (v if v == "cap" else None))
                       for k, v in (("e", te), ("h", th), ("c", tc), ("cb", tcb), ("p", tp), ("pb", tpb))}
                value = Fraction(int(res.value.p), int(res.value.q))
                notes = [f"t*={value}", res.status]
                check_t = None
                if not args.no_check:
                    t0 = time.perf_counter()
                    try:
                        ok = check_lp(q, res)
                    except CertificateFormatError as e:  # beyond the checker's limits (certificates.MAX_ENTRIES)
                        ok = None
                        notes.append(f"certificate=unchecked ({e})")
                    check_t = time.perf_counter() - t0 if ok is not None else None
                    if ok is not None:
                        notes.append(f"certificate={'ok' if ok else 'REJECTED'}")
                        wrong += not ok
                bad = []
                if hval is None or abs(hval - float(value)) > 1e-6 or (hval > 1e-9) != (value > 0):
                    bad.append(f"HiGHS t*={hval}")
                if arr is not None and cval != value:
                    bad.append(f"cdd t*={cval}")
                if isinstance(tp, list) and tp and pval != value:
                    bad.append(f"PPL t*={pval}")
                sym = None
                if n <= args.sympy_max_n and (capped_out["sympy"] is None or n <= capped_out["sympy"]):
                    sym, sv = run_sympy(rows, args.cap)
                    if sv == "cap":
                        capped_out["sympy"], sym = n, "cap"
                    elif sv != value:
                        bad.append(f"sympy t*={sv}")
                wrong += len(bad)
                notes.append("peers agree" if not bad else "DISAGREE: " + ", ".join(bad))
                case = "noisy" if noisy else "feasible"
                print(f"{d:>2} {n:>8} {case:>8} {fmt(med['e']):>8} {fmt(check_t):>7} {fmt(med['h']):>8} "
                      f"{ratio(med['e'], med['h']):>6} {fmt(med['c']):>8} {fmt(med['cb']):>8} "
                      f"{ratio(med['e'], med['c']):>7} {fmt(med['p']):>8} {fmt(med['pb']):>8} "
                      f"{ratio(med['e'], med['p']):>7} {fmt(sym):>8}  {' '.join(notes)}", flush=True)
                best = {k: min(v) if isinstance(v, list) and v else None for k, v in (("e", te), ("c", tc), ("p", tp))}
                summary.append((d, n, case, med, best))
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}")
    print("targets:")
    for d, n, case, med, best in summary:
        parts = []
        if 10 ** 3 <= n <= 10 ** 5:
            for k, name in (("c", "cdd"), ("p", "PPL")):
                v = med[k]
                if v == "cap":
                    parts.append(f"ahead of {name}: yes ({name} hit the cap)")
                elif v is not None:
                    b = f", best of {args.repeat}: {best['e'] / best[k]:.2f}x" if best[k] else ""
                    parts.append(f"ahead of {name}: {'yes' if med['e'] < v else 'NO'} ({med['e'] / v:.2f}x{b})")
        if 10 ** 5 <= n <= 10 ** 6:
            r = med["e"] / med["h"]
            parts.append(f"within 1.0x of HiGHS: {'yes' if r <= 1.0 else 'NO'} ({r:.2f}x)")
        if parts:
            print(f"  d={d} n={n} {case}: " + "; ".join(parts))
    print(f"wrong answers or rejected certificates: {wrong}")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
