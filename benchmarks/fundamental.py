"""Benchmark (issue 23): the fundamental matrix, exact and float.

1. **Exact F from N exact correspondences** (N = 8, 100, 10^4; random integer cameras and world points, the exact
   images), in two input forms.  exactchiral and sympy run in one subprocess per sympy ground type
   (``SYMPY_GROUND_TYPES=flint``: sympy's domain matrices on python-flint, as installed here; ``python``: sympy's
   own arithmetic), with the parent's time cap as in ``benchmarks/lp.py``; in that process the two sides and the
   floor alternate in 5 rounds, each timed by the same rule (the best of at least ``--repeat`` samples and 0.5 s
   of sampling, a sample repeating the solve until it lasts 2 ms), so a change of the machine's speed reaches all
   alike.  Both answers are checked: the null space is one-dimensional and spanned by the F of the cameras
   (5.19).  Target: exactchiral >= 50x faster.

   a. *From exact rationals*: :func:`exactchiral.estimation.linear_fundamental.solve_linear` on ``Vector`` pairs
      (rank, null space and rank certificate of the 8-point equation matrix over Q) against sympy's
      ``Matrix(rows).nullspace()`` timed from the correspondences as sympy Rationals, building the rows included.
      solve_linear takes its fast path here (integer points: the null vector of the first 8 rows, made primitive,
      checked as u'^T F u = 0 on all N points in exact int64).
   b. *From integer points* (what a structure-from-motion user has: integer pixel coordinates in arrays):
      :func:`~exactchiral.estimation.linear_fundamental.solve_linear_arrays` on two N x 3 ``int64`` arrays against
      sympy from the same integers as Python lists (outside its timer), building the rows included.

   The ``floor`` column times, alone, the python-flint calls that any exact solve on python-flint makes
   (:func:`floor_call`): the null space of 8 rows entered as an 8 x 9 ``fmpz_mat`` and, from rationals, reading
   the 6N ``fmpq`` coordinates into C; ``ceiling`` is sympy's time over it, the largest ratio such a solve could
   reach.  At N = 8 it is below 50x in both forms (sympy's warm solve takes 0.6-1.4 ms, the two
   python-flint calls alone about 25 us); from rationals at N = 100 and 10^4 reading the coordinates out of their
   ``fmpq`` (about 0.12-0.15 us each) bounds the ratio near 40-60x.  A last line times the exact route without
   python-flint, a Python-int fraction-free elimination of the same 8 x 9 rows: 3.5-3.7x the floor here.  The
   load average is printed before and after: on a shared machine both sides slow down, not always equally.
2. **Float normalised 8-point on 10^4 noisy correspondences** (the statue analogue's geometry, 10^4 random scene
   points, Gaussian noise 0.5 px): :func:`exactchiral.floating.eight_point.eight_point` (isotropic) against
   ``cv2.findFundamentalMat(..., cv2.FM_8POINT)``, best of ``--repeat`` runs each; the two estimates agree (the
   difference is OpenCV's float32 reading of the points).  Target: within 3x of OpenCV.  Measured on a shared
   2-core machine (``OPENBLAS_NUM_THREADS=1 --float-n 10000 --repeat 20``, 3 runs): ratio 0.64-0.88 (0.48-0.57 ms
   against 0.62-0.89 ms), from 2.77-3.29 before the isotropic route worked in (2, N) / (9, N) layouts.

    python benchmarks/fundamental.py [--sizes 8 100 10000] [--sympy-cap 60] [--repeat 5]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import numpy as np  # noqa: E402
from flint import fmpq_mat, fmpz_mat  # noqa: E402

from exactchiral.estimation import eight_point_scenes as es  # noqa: E402
from exactchiral.estimation.design_integers import design_rows, integer_vector  # noqa: E402
from exactchiral.estimation.linear_fundamental import solve_linear, solve_linear_arrays  # noqa: E402
from exactchiral.floating import eight_point as ep  # noqa: E402
from exactchiral.numbers import Vector, projectively_equal  # noqa: E402
from exactchiral.optional import optional_module  # noqa: E402
from exactchiral.tensors import fundamental_matrix  # noqa: E402
from exactchiral.tensors.instances import generic_cameras, images, world_point  # noqa: E402


def exact_instance(n: int, seed: int):
    r = random.Random(seed)
    A, B = generic_cameras(r, 2, height=20)
    pairs = [tuple(images([A, B], world_point(r, [A, B], height=50))) for _ in range(n)]
    return (A, B), pairs


def run_peers(data, form: str, cap: float, ground_types: str, repeat: int):
    """exactchiral, the floor and sympy timed in one subprocess (``SYMPY_GROUND_TYPES=ground_types``: "flint" uses
    python-flint underneath, "python" is sympy's own arithmetic), interleaved (:func:`worker`), on ``data``
    (``form`` "rational": the pairs as strings of rationals; "integer": the two lists of integer points); None on
    timeout (the cap)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(data, f)
    env = dict(os.environ, SYMPY_GROUND_TYPES=ground_types)
    try:
        p = subprocess.run([sys.executable, __file__, "--worker", f.name, form, str(repeat), str(cap)],
                           capture_output=True, text=True, timeout=cap, env=env)
        return json.loads(p.stdout.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return None
    finally:
        os.unlink(f.name)


ROUNDS = 5   # the three timings alternate this many times; each keeps its best


def worker(path: str, form: str, repeat: int, cap: float) -> None:
    """In the subprocess: ours, the floor and sympy on the same correspondences, in the same process, in
    :data:`ROUNDS` alternating rounds (each side's best over them), so a change of the machine's speed reaches
    all three alike; sympy stops early when half the cap is spent.  Prints one JSON line."""
    import sympy as sp
    from fractions import Fraction

    data = json.load(open(path))
    if form == "rational":   # ours from exact Vectors, sympy from the same numbers as Rationals
        ours_pairs = [(Vector([Fraction(x) for x in u]), Vector([Fraction(x) for x in v])) for u, v in data]
        sym_pairs = [[[sp.Rational(x) for x in u] for u in p] for p in data]
        ours = lambda: solve_linear(ours_pairs)  # noqa: E731
    else:                    # ours from int64 arrays, sympy from the same integers as Python ints
        U1, U2 = (np.array(x, dtype=np.int64) for x in data)
        ours_pairs = [(Vector(a), Vector(b)) for a, b in zip(*data)]
        sym_pairs = list(zip(*data))
        ours = lambda: solve_linear_arrays(U1, U2)  # noqa: E731
    floor = floor_call(ours_pairs, form)

    def sympy_solve():
        rows = [[b[r] * a[c] for r in range(3) for c in range(3)] for a, b in sym_pairs]
        return sp.Matrix(rows).nullspace()

    per_round = max(1, repeat // ROUNDS)
    best = {"ours": None, "floor": None, "sympy": None}
    spent, ns = 0.0, None
    for _ in range(ROUNDS):
        for name, fn in (("ours", ours), ("floor", floor)):
            t = _best(fn, per_round, TOTAL / ROUNDS)
            best[name] = t if best[name] is None else min(best[name], t)
        if spent < cap / 2:
            t0 = time.perf_counter()
            ns = sympy_solve()
            t = _best(sympy_solve, per_round, TOTAL / ROUNDS, first=time.perf_counter() - t0)
            best["sympy"] = t if best["sympy"] is None else min(best["sympy"], t)
            spent += time.perf_counter() - t0
    print(json.dumps({**best, "null": [[str(x) for x in v] for v in ns]}))


def integer_arrays(pairs):
    """The correspondences as two N x 3 ``int64`` arrays (each point scaled by the lcm of its denominators: the
    same projective point, the same equation u'^T F u = 0)."""
    return (np.array([integer_vector(u) for u, _ in pairs], dtype=np.int64),
            np.array([integer_vector(v) for _, v in pairs], dtype=np.int64))


def floor_call(pairs, form: str):
    """The python-flint calls that any exact solve on python-flint makes, as one function to time: the null space
    of the first 8 rows of A, entered as one 8 x 9 ``fmpz_mat`` (``nullspace()``); for ``form`` "rational" also
    reading the 6N ``fmpq`` coordinates out of the Python objects (one ``fmpq_mat``, entered by python-flint's C
    loop).  sympy's time over its time is the largest ratio that an exact solve on python-flint can reach."""
    U1, U2 = integer_arrays(pairs[:8])
    head = design_rows(U1, U2).ravel().tolist()
    coords = [x for u, v in pairs for x in (*u._e, *v._e)]

    def floor():
        fmpz_mat(len(U1), 9, head).nullspace()
        if form == "rational":
            fmpq_mat(1, len(coords), coords)

    return floor


def python_elimination(rows: list) -> list:
    """Fraction-free (Bareiss) forward elimination of an integer matrix in Python ints (the pivots taken in order,
    nonzero on generic rows): the exact route that needs no python-flint, timed against the floor."""
    M = [r[:] for r in rows]
    prev = 1
    for k in range(len(M)):
        pk, p = M[k], M[k][k]
        for i in range(k + 1, len(M)):
            a = M[i][k]
            M[i] = [(p * x - a * y) // prev for x, y in zip(M[i], pk)]
        prev = p
    return M


def print_python_floor(repeat: int) -> None:
    """The N = 8 floor against an exact solve without python-flint: Python-int elimination of the same rows."""
    _, pairs = exact_instance(8, seed=8)
    U1, U2 = integer_arrays(pairs)
    rows = design_rows(U1, U2).tolist()
    floor, tp, tf = floor_call(pairs, "integer"), None, None
    for _ in range(ROUNDS):     # alternating, as in the worker: a change of the machine's speed reaches both
        a, b = _best(lambda: python_elimination(rows), repeat, TOTAL / ROUNDS), _best(floor, repeat, TOTAL / ROUNDS)
        tp, tf = min(a, tp or a), min(b, tf or b)
    print(f"   N = 8 without python-flint: Python-int fraction-free forward elimination of the 8 x 9 rows alone "
          f"{tp * 1e6:.1f} us, {tp / tf:.1f}x the floor ({tf * 1e6:.1f} us)")


def bench_exact(sizes, cap: float, repeat: int) -> None:
    print("1. exact F from N exact correspondences: exactchiral vs sympy Matrix.nullspace in one process per sympy "
          f"ground type, interleaved, best of >= {repeat} samples each (cap {cap:g} s); 'floor' = the python-flint "
          "calls any exact solve makes, timed alone; 'ceiling' = sympy's time over it")
    for form, title in (("rational", "a. from exact rationals: solve_linear(Vector pairs) vs sympy from Rationals"),
                        ("integer", "b. from integer points: solve_linear_arrays(N x 3 int64 arrays) vs sympy "
                                    "from the same Python ints")):
        print(f"   {title}")
        print(f"{'N':>7} {'ground':>7} {'exactchiral s':>14} {'sympy s':>10} {'ratio':>7} {'floor s':>10} "
              f"{'ceiling':>8}  checks")
        for n in sizes:
            cams, pairs = exact_instance(n, seed=n)
            F = list(fundamental_matrix(*cams).flint.entries())
            if form == "rational":
                sol = solve_linear(pairs)
                data = [[[str(x) for x in u], [str(x) for x in v]] for u, v in pairs]
            else:
                U1, U2 = integer_arrays(pairs)
                sol = solve_linear_arrays(U1, U2)
                data = [U1.tolist(), U2.tolist()]
            ours_ok = sol.rank == 8 and projectively_equal(list(sol.basis[0].flint.entries()), F)
            for gt in ("flint", "python"):
                r = run_peers(data, form, cap, gt, repeat)
                if r is None:
                    print(f"{n:>7} {gt:>7} {'':>14} {'>' + format(cap, 'g'):>10}  sympy timed out", flush=True)
                    continue
                ok = len(r["null"]) == 1 and projectively_equal(r["null"][0], F)
                print(f"{n:>7} {gt:>7} {r['ours']:>14.6f} {r['sympy']:>10.5f} {r['sympy'] / r['ours']:>7.0f} "
                      f"{r['floor']:>10.6f} {r['sympy'] / r['floor']:>8.0f}  ours rank 8 and = F(5.19): {ours_ok}; "
                      f"sympy null space = F: {ok}", flush=True)
    if 8 in sizes:
        print_python_floor(repeat)


SAMPLE = 0.002   # seconds: a sample repeats a solve until it lasts this long (as timeit's autorange does)
TOTAL = 0.5      # seconds: at least this much sampling per measurement (more samples than --repeat when short)


def _best(fn, repeat: int, total: float = TOTAL, first: float | None = None) -> float:
    """Seconds per call of fn: the best of at least ``repeat`` samples, each ``k`` calls in a row with k such that a
    sample lasts about :data:`SAMPLE`, and samples for at least ``total`` seconds (``first``: the time of one call
    already made).  On this shared machine the speed of a core changes by up to 2x over a second (after a pause
    above all), so a few short samples are timed mostly by the machine's state."""
    first = max(_timed(fn) if first is None else first, 1e-7)
    k = max(1, math.ceil(SAMPLE / first))

    def sample():
        t = time.perf_counter()
        for _ in range(k):
            fn()
        return (time.perf_counter() - t) / k

    return min(sample() for _ in range(max(repeat, math.ceil(total / (k * first)))))


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def bench_float(n: int, repeat: int) -> None:
    cv2 = optional_module("cv2")
    print(f"\n2. float normalised 8-point on {n} noisy correspondences vs OpenCV FM_8POINT (best of {repeat})")
    rng = np.random.default_rng(1)
    sc = es.scene("statue", rng)
    X = np.hstack([rng.normal(size=(n, 3)) * (2.0, 1.5, 1.0) + (0.0, 0.0, 12.0), np.ones((n, 1))])
    u1, _ = es.project(sc.P1, X)
    u2, _ = es.project(sc.P2, X)
    a, b = u1 + rng.normal(0, 0.5, u1.shape), u2 + rng.normal(0, 0.5, u2.shape)
    ours = _best(lambda: ep.eight_point(a, b), repeat)
    F = ep.eight_point(a, b)
    err = ep.mean_epipolar_distance(F, a, b)
    print(f"   exactchiral floating.eight_point: {1000 * ours:8.2f} ms   error {err:.3f} px")
    if cv2 is None:
        print("   OpenCV not installed (pip install -e '.[crosscheck]'): no ratio")
        return
    theirs = _best(lambda: cv2.findFundamentalMat(a, b, cv2.FM_8POINT), repeat)
    Fcv, _ = cv2.findFundamentalMat(a, b, cv2.FM_8POINT)
    a32, b32 = a.astype(np.float32).astype(float), b.astype(np.float32).astype(float)
    print(f"   OpenCV {cv2.__version__} FM_8POINT:        {1000 * theirs:8.2f} ms   error "
          f"{ep.mean_epipolar_distance(Fcv, a, b):.3f} px")
    print(f"   ratio ours / OpenCV: {ours / theirs:.2f} (target <= 3); agreement: {ep.projective_distance(Fcv, F):.1e} "
          f"(float64 points), {ep.projective_distance(Fcv, ep.eight_point(a32, b32)):.1e} (the float32 points "
          "OpenCV reads)")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--worker"]:
        worker(argv[1], argv[2], int(argv[3]), float(argv[4]))
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[8, 100, 10000])
    ap.add_argument("--sympy-cap", type=float, default=60.0, help="seconds per sympy problem")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--float-n", type=int, default=10000)
    args = ap.parse_args(argv)
    solve_linear(exact_instance(8, 0)[1])  # warm-up imports
    print("load average (1, 5, 15 min): %.2f %.2f %.2f" % os.getloadavg())
    bench_exact(args.sizes, args.sympy_cap, args.repeat)
    bench_float(args.float_n, args.repeat)
    print("load average (1, 5, 15 min): %.2f %.2f %.2f" % os.getloadavg())
    return 0


if __name__ == "__main__":
    sys.exit(main())
