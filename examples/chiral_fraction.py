"""The realisability table: how often can a signed reconstruction be made chiral? (seed 000 §5.1: Theorems 6, 7
and 9, Example 3; issue 7.)

For m = 2..6 cameras and n = 1..20 points, the fraction of sampled *signed* reconstructions (A, Q) that are
projectively equivalent to a chiral reconstruction, decided exactly by the project's cheiral-inequality solver
(:func:`exactchiral.chirality.cheiral.make_chiral`) and every answer re-checked by the independent Fraction-only
checker (:mod:`exactchiral.chirality.certify`: a verified H for "yes", Motzkin multipliers for "no"); with a 95%
Wilson score interval and the number of instances on which a floating-point decision (scipy ``linprog`` / HiGHS on
the same linear systems, margin 1e-9) disagrees with the exact one.  By Theorem 9 the m = 2 row is exactly 1:
the script stops with an error if it is not.

**The sampler is part of the result** (a different sampler gives different fractions):

1. cameras: m finite cameras [G | t] with entries i.i.d. uniform integers in [-10, 10], redrawn while det G = 0
   or two centres coincide (``exactchiral.generate.arrangement(kind="generic")``; the sign of det G is uniform);
2. the sign pattern sigma is drawn *first*, uniform in {-1, +1}^m; if the open cone
   C_sigma = {q : sigma_i n_i^T q > 0 for all i} is empty (exact LP), the pair (cameras, sigma) is redrawn
   (counted as "empty-cone redraws");
3. points: q_k i.i.d. uniform on the integer box [-20, 20]^4, rejection-sampled until
   sign(n_i^T q_k) = sigma_i for every i (exact: integer arithmetic, |n_i^T q| < 2^23), so the points are the
   lattice points of the box in C_sigma, uniformly; points at infinity (q_4 = 0) occur naturally.  The
   rejection budget is 2^20 candidates per instance; an instance that exhausts it is discarded and redrawn
   (counted as "budget discards"; this conditions on C_sigma not being extremely thin).
The instances are therefore signed with sign pattern sigma by construction (Definition 6).

Reproducibility: cell (m, n) draws from ``random.Random(f"{seed}|{m}|{n}")`` and a numpy generator seeded with
the SHA-256 of the same string, so any subset of cells reproduces the full run's numbers.

Usage::

    python examples/chiral_fraction.py --seed 0 --samples 200 > examples/chiral_fraction_output.txt
    python examples/chiral_fraction.py --m 2 3 --n 1 2 5 --samples 10
"""

from __future__ import annotations

import argparse
import hashlib
import random
import sys
import time

import numpy as np

from exactchiral import generate as gen
from exactchiral.chirality import certify
from exactchiral.chirality.cheiral import make_chiral
from exactchiral.chirality.reconstruction import Reconstruction
from exactchiral.cones import feasible
from exactchiral.floating.chirality import chiral_decision
from exactchiral.floating.statistics import wilson
from exactchiral.numbers import Vector

CAMERA_HEIGHT = 10
POINT_HEIGHT = 20
BUDGET = 2 ** 20
BATCH = 2 ** 14
MARGIN = 1e-9


def _rngs(seed, m: int, n: int):
    key = f"{seed}|{m}|{n}"
    h = int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "little")
    return gen.RandomSource(rng=random.Random(key)), np.random.default_rng(h)


def sample_signed(src, rng, m: int, n: int, stats: dict) -> Reconstruction:
    """One signed reconstruction from the documented sampler (steps 1-3 of the module docstring)."""
    while True:
        arr = gen.arrangement(src, m=m, kind="generic", height=CAMERA_HEIGHT)
        sigma = [src.choice((1, -1)) for _ in range(m)]
        rows = [list(nv * s) for nv, s in zip(arr.rays, sigma)]
        if not feasible(strict=rows, n=4).feasible:
            stats["empty_cone_redraws"] += 1
            continue
        N = np.array([[int(x) for x in r] for r in rows], dtype=np.int64)  # integer cameras: integer rays
        pts, used = [], 0
        while len(pts) < n and used < BUDGET:
            Q = rng.integers(-POINT_HEIGHT, POINT_HEIGHT + 1, size=(BATCH, 4), dtype=np.int64)
            used += BATCH
            ok = np.all(Q @ N.T > 0, axis=1)
            for q in Q[ok]:
                pts.append(Vector([int(x) for x in q]))
                if len(pts) == n:
                    break
        if len(pts) < n:
            stats["budget_discards"] += 1
            continue
        stats["candidates"] += used
        rec = Reconstruction(arr, pts)
        assert rec.is_signed() and rec.signs() == sigma
        return rec


def float_decision(rec: Reconstruction) -> bool:
    """The same question in float64 (:func:`exactchiral.floating.chirality.chiral_decision`: scipy linprog, HiGHS,
    unit-normalised rows, margin MARGIN)."""
    return chiral_decision([A.matrix.to_numpy().astype(float) for A in rec.cameras],
                           [q.to_numpy().astype(float) for q in rec.points], MARGIN)


def run_cell(seed, m: int, n: int, samples: int) -> dict:
    """``samples`` instances of cell (m, n): exact decisions (each certified), float disagreements."""
    src, rng = _rngs(seed, m, n)
    stats = {"empty_cone_redraws": 0, "budget_discards": 0, "candidates": 0}
    chiral = disagree = 0
    for _ in range(samples):
        rec = sample_signed(src, rng, m, n, stats)
        ans = make_chiral(rec)
        if ans.possible:
            ok = certify.check_yes(rec.cameras, rec.points, ans.H)
        else:
            ok = certify.check_no(rec.cameras, rec.points, ans.certificate)
        if not ok:
            raise AssertionError(f"cell m={m}, n={n}: the exact answer does not certify: {rec.to_strings()}")
        chiral += ans.possible
        disagree += float_decision(rec) != ans.possible
    lo, hi = wilson(chiral, samples)
    return {"m": m, "n": n, "samples": samples, "chiral": chiral, "fraction": chiral / samples, "lo": lo, "hi": hi,
            "float_disagree": disagree, **stats}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", default="0")
    ap.add_argument("--samples", type=int, default=200, help="instances per cell")
    ap.add_argument("--m", type=int, nargs="+", default=list(range(2, 7)))
    ap.add_argument("--n", type=int, nargs="+", default=list(range(1, 21)))
    args = ap.parse_args(argv)
    cmd = "python examples/chiral_fraction.py " + " ".join(sys.argv[1:] if argv is None else argv)
    out = sys.stdout
    print(f"# command: {cmd.strip()}", file=out)
    print(f"# exactchiral realisability table: fraction of signed reconstructions that can be made chiral", file=out)
    print(f"# seed {args.seed}, {args.samples} samples per cell; cameras: integer entries in "
          f"[-{CAMERA_HEIGHT}, {CAMERA_HEIGHT}]; sigma uniform first (pairs with empty cone redrawn); points "
          f"uniform in [-{POINT_HEIGHT}, {POINT_HEIGHT}]^4, rejection-sampled to sign(n_i^T q) = sigma_i "
          f"(budget {BUDGET} candidates per instance)", file=out)
    print("# exact: make_chiral, every answer certified (certify.check_yes / check_no); 95% Wilson intervals; "
          f"float: scipy linprog HiGHS, margin {MARGIN}", file=out)
    print(f"{'m':>2} {'n':>3} {'N':>5} {'chiral':>6} {'fraction':>8} {'95% CI':>17} {'float!=':>7} "
          f"{'redraw':>6} {'discard':>7} {'cand/inst':>9}", file=out)
    t0 = time.perf_counter()
    table = {}
    for m in args.m:
        for n in args.n:
            r = run_cell(args.seed, m, n, args.samples)
            table[(m, n)] = r
            acc = r["candidates"] / r["samples"]
            print(f"{m:>2} {n:>3} {r['samples']:>5} {r['chiral']:>6} {r['fraction']:>8.4f} "
                  f"[{r['lo']:.4f}, {r['hi']:.4f}] {r['float_disagree']:>7} {r['empty_cone_redraws']:>6} "
                  f"{r['budget_discards']:>7} {acc:>9.2e}", file=out, flush=True)
            if m == 2 and r["chiral"] != r["samples"]:
                print("# ERROR: Theorem 9 fails: a signed two-view reconstruction cannot be made chiral", file=out)
                return 1
    print("#", file=out)
    print("# fraction (rows m, columns n)", file=out)
    print("#  m\\n " + " ".join(f"{n:>5}" for n in args.n), file=out)
    for m in args.m:
        print(f"#  {m:>3} " + " ".join(f"{table[(m, n)]['fraction']:>5.2f}" for n in args.n), file=out)
    total = sum(r["float_disagree"] for r in table.values())
    print(f"# float disagreements in total: {total} of {sum(r['samples'] for r in table.values())}", file=out)
    print(f"# wall time {time.perf_counter() - t0:.1f} s", file=out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
