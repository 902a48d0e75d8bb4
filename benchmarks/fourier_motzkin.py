"""Benchmark: Fourier–Motzkin elimination with redundancy control.

1. a random 200-row system ``a_k x >= b_k`` in 4 variables (integer a_k in [-9, 9], b_k in [-20, -1], so 0 is
   feasible) projected onto x_0, with Chernikov's rule + exact LP-based removal;
2. the Klee–Minty cube of dimension 8 projected onto x_1 and onto x_8 (Chernikov, then also with LP removal);
3. feasibility of the 200-row system by Fourier–Motzkin vs the simplex (``cones.feasible``).

Prints the row count after each elimination step (the number of pairs combined in that step, the rows left
after Chernikov's rule and deduplication, and how many of them the pruning decided by stored LP bases /
by an LP of their own).  The projection of the random system is compared with the simplex's min / max of x_0.

    python benchmarks/fourier_motzkin.py [--rows 200]
"""

import argparse
import os
import random
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from exactchiral.cones import feasible, solve_lp  # noqa: E402
from exactchiral.cones import fourier_motzkin as fm  # noqa: E402


def random_system(m, n=4, seed=1):
    rng = random.Random(seed)
    return [[rng.randint(-9, 9) for _ in range(n)] for _ in range(m)], [-rng.randint(1, 20) for _ in range(m)]


def klee_minty(d):
    A = [[2 ** (i - j + 1) for j in range(i)] + [1] + [0] * (d - i - 1) for i in range(d)]
    rows = [[-a for a in r] for r in A] + [[1 if j == i else 0 for j in range(d)] for i in range(d)]
    return rows, [-(5 ** (i + 1)) for i in range(d)] + [0] * d


def show(title, P, el):
    print(f"{title}: {el:.2f} s")
    for s in P.log:
        extra = ""
        if "generated" in s:
            extra = f" ({s['generated']} rows before pruning"
            if "lp" in s:
                extra += f"; pruning: {s['precheck']} rows decided by stored bases, {s['lp']} exact LPs"
            extra += ")"
        print(f"  step {s['step']}: eliminated {s['eliminated']}, {s.get('how', 'input')}: {s['rows']} rows{extra}")
    print(f"  projection: {len(P.system.B)} non-strict + {len(P.system.S)} strict rows: "
          + ", ".join(f"{list(map(str, a))} x >= {b}" for a, b in zip(P.system.B, P.system.b)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=200)
    args = ap.parse_args()
    A, b = random_system(args.rows)
    t = time.perf_counter()
    P = fm.project(nonstrict=A, nonstrict_rhs=b, keep=[0], lp_redundancy=True)
    show(f"random {args.rows}x4 -> x_0 (Chernikov + LP removal)", P, time.perf_counter() - t)
    # independent check of the projection: the exact simplex's min and max of x_0 over the system
    lo = solve_lp([1, 0, 0, 0], A_ub=[[-a for a in r] for r in A], b_ub=[-v for v in b], maximize=False)
    hi = solve_lp([1, 0, 0, 0], A_ub=[[-a for a in r] for r in A], b_ub=[-v for v in b], maximize=True)
    print(f"  simplex: min x_0 = {lo.value}, max x_0 = {hi.value}")
    rows, rhs = klee_minty(8)
    for order_name, keep in (("x_1", [0]), ("x_8", [7])):
        for lp in (False, True):
            t = time.perf_counter()
            P = fm.project(nonstrict=rows, nonstrict_rhs=rhs, keep=keep, lp_redundancy=lp)
            show(f"Klee-Minty d=8 -> {order_name} (Chernikov{' + LP removal' if lp else ''})", P,
                 time.perf_counter() - t)
    for lp in (False, True):
        t = time.perf_counter()
        r = fm.feasible(nonstrict=A, nonstrict_rhs=b, lp_redundancy=lp) if lp or args.rows <= 40 else None
        if r is not None:
            print(f"FM feasibility (lp_redundancy={lp}): {r.feasible} in {time.perf_counter() - t:.2f} s")
        else:
            print("FM feasibility without LP removal: skipped (measured: 50 random rows already give 50 -> 524 -> 4723 "
                  "-> 28024 rows under Chernikov alone, 250 s)")
    t = time.perf_counter()
    r = feasible(nonstrict=A, nonstrict_rhs=b)
    print(f"simplex feasibility: {r.feasible} in {time.perf_counter() - t:.4f} s")


if __name__ == "__main__":
    main()
