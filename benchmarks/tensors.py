"""Benchmark: all matching tensors of m = 3..8 cameras, and all constraints on 1000 correspondences,
exact (python-flint) vs sympy vs numpy float.

    python benchmarks/tensors.py [--cap SECONDS] [--n 1000]

Exact = exactchiral.tensors (all_matching_tensors: one pass over the 4x4 minors, integer Laplace expansion;
constraints: exact contractions).  Sympy = the same determinant recipes with sympy.Matrix.det on Rationals, and
the same contractions with sympy matrices.  Float = exactchiral.floating.tensors.  Sympy runs under a time cap:
when the cap is hit, the time is extrapolated linearly from the finished fraction and marked with '~'.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from itertools import combinations
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import sympy  # noqa: E402

from exactchiral.floating import tensors as ft  # noqa: E402
from exactchiral.tensors import all_matching_tensors, fundamental_matrix, quadrifocal_tensor, trifocal_tensor  # noqa
from exactchiral.tensors.constraints import (epipolar, line_transfer, point_line_line, quadrilinear_539,  # noqa
                                             trilinear_529)
from exactchiral.tensors.instances import generic_cameras, images, line_images, line_through, world_point  # noqa
from exactchiral.tensors import grassmann_identities as gi  # noqa: E402
from exactchiral.tensors.joint_image import JointImage, _all_minors, _int_rows  # noqa: E402


def timed(f, *a, **k):
    t = time.perf_counter()
    out = f(*a, **k)
    return time.perf_counter() - t, out


# ---------------------------------------------------------------------------------------------------------------
# sympy reference implementations (same recipes)
# ---------------------------------------------------------------------------------------------------------------

def _sym_rows(cams):
    return [[[sympy.Rational(int(x.p), int(x.q)) for x in P.matrix.row(i)] for i in range(3)] for P in cams]


def _sdet(rows):
    return sympy.Matrix(rows).det()


def sympy_tensor_jobs(cams):
    """A list of closures, one per matching tensor, each computing it with sympy determinants."""
    R = _sym_rows(cams)
    m = len(cams)
    jobs = []
    for a in range(m):
        for b in range(m):
            if a != b:
                jobs.append(lambda a=a, b=b: [_sdet(R[a] + [R[b][q]]) for q in range(3)])
    for a, b in combinations(range(m), 2):
        jobs.append(lambda a=a, b=b: [[(-1) ** (i + j) * _sdet([r for k, r in enumerate(R[a]) if k != i] +
                                                              [r for k, r in enumerate(R[b]) if k != j])
                                       for i in range(3)] for j in range(3)])
    for a in range(m):
        for b, c in combinations([x for x in range(m) if x != a], 2):
            jobs.append(lambda a=a, b=b, c=c: [[[(-1) ** i * _sdet([r for k, r in enumerate(R[a]) if k != i] +
                                                                  [R[b][q], R[c][r]])
                                                 for r in range(3)] for q in range(3)] for i in range(3)])
    for quad in combinations(range(m), 4):
        jobs.append(lambda quad=quad: [_sdet([R[quad[0]][p], R[quad[1]][q], R[quad[2]][r], R[quad[3]][s]])
                                       for p in range(3) for q in range(3) for r in range(3) for s in range(3)])
    return jobs


def run_capped(jobs, cap):
    t0 = time.perf_counter()
    done = 0
    for job in jobs:
        job()
        done += 1
        if time.perf_counter() - t0 > cap:
            break
    el = time.perf_counter() - t0
    if done == len(jobs):
        return el, False
    return el * len(jobs) / done, True


def _sym_vec(v):
    return sympy.Matrix([sympy.Rational(int(x.p), int(x.q)) for x in v])


def _sym_skew(u):
    return sympy.Matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])


def sympy_constraint_jobs(F, T, Q, data):
    Fs = sympy.Matrix(3, 3, [sympy.Rational(int(x.p), int(x.q)) for x in F.entries()])
    Ts = [sympy.Matrix(3, 3, [sympy.Rational(int(x.p), int(x.q)) for x in T.matrix(i).entries()]) for i in range(3)]
    Qe = [sympy.Rational(int(x.p), int(x.q)) for x in Q.entries()]
    Qa = sympy.Array(Qe, (3, 3, 3, 3))
    jobs = []
    for us, l1, l2, ls in data:
        u = [_sym_vec(x) for x in us]
        L1, L2, L = _sym_vec(l1), _sym_vec(l2), [_sym_vec(x) for x in ls]

        def job(u=u, L1=L1, L2=L2, L=L):
            (u[1].T * Fs * u[0])
            M = sum((Ts[i] * u[0][i] for i in range(3)), sympy.zeros(3, 3))
            _sym_skew(u[1]) * M * _sym_skew(u[2]).T
            (L1.T * M * L2)
            [(L[1].T * Ts[i] * L[2])[0] for i in range(3)]
            S = [_sym_skew(x) for x in u]
            t = sympy.tensorcontraction(sympy.tensorproduct(S[3], Qa), (1, 5))  # z, p, q, r
            t = sympy.tensorcontraction(sympy.tensorproduct(S[2], t), (1, 5))   # y, z, p, q
            t = sympy.tensorcontraction(sympy.tensorproduct(S[1], t), (1, 5))   # x, y, z, p
            sympy.tensorcontraction(sympy.tensorproduct(S[0], t), (1, 5))       # w, x, y, z
        jobs.append(job)
    return jobs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cap", type=float, default=20.0, help="time cap per sympy measurement, seconds")
    ap.add_argument("--n", type=int, default=1000, help="number of correspondences")
    args = ap.parse_args(argv)
    rng = random.Random(2024)
    print("All matching tensors of m cameras (epipoles, F, T with each distinguished view, Q)")
    print(f"{'m':>2} {'tensors':>8} {'exact s':>9} {'sympy s':>10} {'float s':>9} {'sympy/exact':>12} "
          f"{'exact/float':>12}")
    for m in range(3, 9):
        cams = generic_cameras(rng, m, height=99)
        te, tens = timed(all_matching_tensors, cams)
        tf, _ = timed(ft.all_matching_tensors, [P.to_numpy() for P in cams])
        ts, extrap = run_capped(sympy_tensor_jobs(cams), args.cap)
        mark = "~" if extrap else " "
        print(f"{m:>2} {len(tens):>8} {te:>9.4f} {mark}{ts:>9.3f} {tf:>9.4f} {mark}{ts / te:>11.1f} {te / tf:>12.1f}")
    print()
    print(f"All constraints on {args.n} correspondences (epipolar, trilinear (5.29), point-line-line (5.33), "
          "line transfer (5.34), quadrilinear (5.39))")
    cams = generic_cameras(rng, 4)
    F, T, Q = fundamental_matrix(*cams[:2]), trifocal_tensor(*cams[:3]), quadrifocal_tensor(*cams)
    data = []
    for _ in range(args.n):
        X, Y = world_point(rng, cams), world_point(rng, cams)
        us = images(cams, X)
        data.append((us, line_through(rng, us[1]), line_through(rng, us[2]), line_images(cams, X, Y)))

    def exact_all():
        worst = 0
        for us, l1, l2, ls in data:
            r = [epipolar(F, us[0], us[1]), point_line_line(T, us[0], l1, l2)]
            assert all(x == 0 for x in r) and trilinear_529(T, *us[:3]).is_zero()
            assert line_transfer(T, ls[1], ls[2]).cross(ls[0]).is_zero()
            assert quadrilinear_539(Q, *us).is_zero()
        return worst

    Ff, Tf, Qf = F.to_numpy(), T.to_numpy(), Q.to_numpy()
    fdata = [([u.to_numpy() for u in us], l1.to_numpy(), l2.to_numpy(), [l.to_numpy() for l in ls])
             for us, l1, l2, ls in data]

    def float_all():
        for us, l1, l2, ls in fdata:
            ft.epipolar(Ff, us[0], us[1])
            ft.trilinear_529(Tf, *us[:3])
            ft.point_line_line(Tf, us[0], l1, l2)
            ft.line_transfer(Tf, ls[1], ls[2])
            ft.quadrilinear_539(Qf, *us)

    te, _ = timed(exact_all)
    tf, _ = timed(float_all)
    ts, extrap = run_capped(sympy_constraint_jobs(F, T, Q, data), args.cap)
    mark = "~" if extrap else ""
    print(f"exact {te:.3f} s   sympy {mark}{ts:.2f} s   float {tf:.3f} s   sympy/exact {mark}{ts / te:.1f}   "
          f"exact/float {te / tf:.1f}")
    print("('~' = sympy stopped at the time cap; its total is extrapolated from the finished fraction)")


if __name__ == "__main__" and False:  # replaced by the guard at the end of the file (issue 10 section)
    main()


# ---------------------------------------------------------------------------------------------------------------
# issue 10: every Table 1 identity of seed 001 (Triggs §9) for all image triples of m cameras
# ---------------------------------------------------------------------------------------------------------------

def _table1_all_exact_rows(cams):
    """Exact, row code per triple (the previous method): 24 I as integer minors (integer Laplace), then all 14
    corrected rows for every ordered image triple with Python integers."""
    from itertools import permutations as _perms

    rows, den = _int_rows(JointImage(cams).cameras)
    assert all(d == 1 for d in den)
    minors = _all_minors(rows, 4)
    sgn = {}

    def I24(ix):
        r = tuple(3 * i + A for i, A in ix)
        key = tuple(sorted(r))
        if len(set(key)) < 4:
            return 0
        v = minors.get(key, 0)
        s = sgn.get(r)
        if s is None:
            pos = [key.index(x) for x in r]
            s = 1
            for a in range(4):
                for b in range(a + 1, 4):
                    if pos[a] > pos[b]:
                        s = -s
            sgn[r] = s
        return v if s > 0 else -v
    nz = 0
    for tri in _perms(range(len(cams)), 3):
        t = gi.TripleTensors.from_I(I24, images=tri, zero=0)
        for name in gi.row_names():
            res = gi.corrected(name, t)
            nz += sum(1 for v in res.values() if v != 0)
    assert nz == 0
    return nz


def _table1_all_exact(cams):
    """Exact, all triples at once: 24 I as integer minors (integer Laplace; every row is homogeneous of degree 2
    in I, so it vanishes for I iff it vanishes for 24 I), the 126 tensor entries of every ordered triple in one
    object array, and the 14 corrected rows as the compiled quadratic map of grassmann_identities (the rows' own
    expansion, compiled once per process, outside the timing) evaluated on all triples with Python integers."""
    from itertools import permutations as _perms

    rows, den = _int_rows(JointImage(cams).cameras)
    assert all(d == 1 for d in den)
    minors = _all_minors(rows, 4)
    X = gi.batch_inputs_from_minors(minors, list(_perms(range(len(cams)), 3)))
    R = gi.evaluate_batch(X)
    nz = int((R != 0).sum())
    assert nz == 0
    return nz


def _sympy_I(cams):
    """I = det / 24 with sympy.Matrix.det on Rationals, cached per row set (the sympy side's determinants)."""
    R = _sym_rows(cams)
    cache = {}

    def I(ix):
        rows = tuple(3 * i + A for i, A in ix)
        key = tuple(sorted(rows))
        if len(set(key)) < 4:
            return sympy.Integer(0)
        if key not in cache:
            cache[key] = _sdet([R[k // 3][k % 3] for k in key]) / 24
        pos = [key.index(r) for r in rows]
        s = 1
        for a in range(4):
            for b in range(a + 1, 4):
                if pos[a] > pos[b]:
                    s = -s
        return cache[key] * s
    return I


def sympy_table1_jobs(cams):
    """Sympy: the same determinants with sympy.Matrix.det on Rationals (cached per row set), the same row formulas
    with sympy arithmetic; one job per ordered triple."""
    from itertools import permutations as _perms

    I = _sympy_I(cams)
    jobs = []
    for tri in _perms(range(len(cams)), 3):
        def job(tri=tri):
            t = gi.TripleTensors.from_I(I, images=tri, zero=sympy.Integer(0))
            for name in gi.row_names():
                res = gi.corrected(name, t)
                assert all(v == 0 for v in res.values())
        jobs.append(job)
    return jobs


def sympy_table1_compiled_jobs(cams):
    """Sympy on the exact side's organisation: the same sympy determinants, and the same compiled quadratic map
    evaluated with sympy numbers in the object arrays; one job per ordered triple."""
    from itertools import permutations as _perms

    I = _sympy_I(cams)
    jobs = []
    for tri in _perms(range(len(cams)), 3):
        def job(tri=tri):
            R = gi.evaluate_batch(gi.batch_inputs(I, [tri]))
            assert all(v == 0 for v in R.ravel())
        jobs.append(job)
    return jobs


def table1_benchmark(cap: float, rng) -> None:
    print()
    print("All Table 1 identities (seed 001 §9, 14 rows, every ordered image triple), exact vs sympy")
    t0 = time.perf_counter()
    C = gi.compile_rows()
    tc = time.perf_counter() - t0
    print(f"(the 14 corrected rows compiled once to a quadratic map in the 126 tensor entries: {len(C.components)} "
          f"nonzero components + {C.zero_components} identically zero, {C.n_terms} terms, {len(C.u)} monomials; "
          f"{tc:.2f} s, independent of the cameras, not in the timings below)")
    print("exact = all triples at once (compiled map, Python integers in numpy object arrays); exact-rows = the row "
          "code per triple (Python integers); sympy = the row code per triple (sympy numbers); sympy-compiled = the "
          "compiled map per triple (sympy numbers).  Every side computes all C(3m,4) minors and every component.")
    print(f"{'m':>2} {'triples':>8} {'components':>11} {'exact s':>9} {'exact-rows s':>13} {'sympy s':>10} "
          f"{'sympy-comp s':>13} {'sympy/exact':>12} {'sympy-comp/exact':>17}")
    per_triple = sum(3 ** len(gi.FREE[n].split()) for n in gi.row_names())
    worst = None
    for m in range(3, 9):
        cams = generic_cameras(rng, m, height=99)
        te = min(timed(_table1_all_exact, cams)[0] for _ in range(3))
        tr, _ = timed(_table1_all_exact_rows, cams)
        jobs = sympy_table1_jobs(cams)
        ts, extrap = run_capped(jobs, cap)
        tsc, extrap_c = run_capped(sympy_table1_compiled_jobs(cams), cap)
        mark = "~" if extrap else " "
        markc = "~" if extrap_c else " "
        worst = ts / te if worst is None else min(worst, ts / te)
        print(f"{m:>2} {len(jobs):>8} {len(jobs) * per_triple:>11} {te:>9.4f} {tr:>13.3f} {mark}{ts:>9.2f} "
              f"{markc}{tsc:>12.2f} {mark}{ts / te:>11.1f} {markc}{tsc / te:>16.1f}")
    print("('~' = sympy stopped at the time cap; its total is extrapolated from the finished triples; exact = best of "
          "3 runs)")
    print(f"smallest sympy/exact over m = 3..8: {worst:.1f} (target >= 30)")


def _main_with_table1(argv=None):
    import sys as _sys

    args = argv if argv is not None else _sys.argv[1:]
    if "--table1-only" in args:
        args = [a for a in args if a != "--table1-only"]
        ap = argparse.ArgumentParser()
        ap.add_argument("--cap", type=float, default=20.0)
        ap.add_argument("--n", type=int, default=1000)
        ns = ap.parse_args(args)
        table1_benchmark(ns.cap, random.Random(2025))
        return
    main(args)
    ap = argparse.ArgumentParser()
    ap.add_argument("--cap", type=float, default=20.0)
    ap.add_argument("--n", type=int, default=1000)
    ns = ap.parse_args(args)
    table1_benchmark(ns.cap, random.Random(2025))


if __name__ == "__main__":  # the original benchmark, then the issue-10 section (or that alone: --table1-only)
    _main_with_table1()
