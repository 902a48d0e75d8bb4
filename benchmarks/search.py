"""Benchmark (issue 19): counterexample search throughput and time to first hit.

1. Tries per second on three targets without a counterexample, so that every try is run: the built-in
   ``chiral-domain/two-view-signed-is-chiral`` and ``three-view-signed-is-chiral`` and the claim
   ``chiral-domain/lemma-4/2`` (``three-collinear-view-...`` is left out: it has a counterexample at try 2): serially, with ``workers=2``
   (local processes) and on a local Dask cluster (2 worker processes, 1 thread each), the same seed and the same
   number of tries.  Printed: tries/s and the ratio to the serial run measured in this process.  The parallel runs
   use wall-clock time (process time would not count the workers); on a 2-core machine shared with other work the
   ratios say more than the absolute rates.
2. Time to first hit from scratch (seed 0, the claim's own generator, no witness handed in) for the printed forms
   of seed 000 Theorem 10, Lemma 1 (6) and Remark 4, seed 001 Table 1 T13 and seed 002 (5.7): the try index of the
   hit, the search time, and the time of shrinking with the default bound (``--shrink-evals 3000``).

    python benchmarks/search.py [--tries 400] [--no-dask] [--no-shrink]
"""

import argparse
import time

from exactchiral import search as S
from exactchiral.optional import optional_module
from exactchiral.search.claims import claim_target

TARGETS = ["chiral-domain/two-view-signed-is-chiral", "chiral-domain/three-view-signed-is-chiral",
           "chiral-domain/lemma-4/2"]
PRINTED = ["chiral-domain/theorem-10", "chiral-domain/lemma-1", "chiral-domain/remark-4", "triggs/table-1/T13",
           "hartley-mundy/equation-5.7"]


def timed_search(name, tries, **kw):
    t0 = time.perf_counter()
    r = S.search(name, seed=0, max_tries=tries, **kw)
    return time.perf_counter() - t0, r


def throughput(tries: int, dask: bool) -> None:
    cluster = None
    if dask:
        dd = optional_module("dask.distributed")
        if dd is None:
            print("dask.distributed not installed (pip install -e '.[dask]'): the Dask column is left out")
        else:
            cluster = dd.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    print(f"{'target':<52} {'serial':>10} {'workers=2':>16} {'dask (2 procs)':>18}")
    try:
        for name in TARGETS:
            ts, rs = timed_search(name, tries)
            tw, rw = timed_search(name, tries, workers=2)
            assert (rs.hit, rs.tries) == (rw.hit, rw.tries), "workers changed the answer"
            row = f"{name:<52} {tries / ts:>7.1f}/s {tries / tw:>7.1f}/s ({ts / tw:4.2f}x)"
            if cluster is not None:
                td, rd = timed_search(name, tries, scheduler=cluster.scheduler_address)
                assert (rs.hit, rs.tries) == (rd.hit, rd.tries), "dask changed the answer"
                row += f" {tries / td:>7.1f}/s ({ts / td:4.2f}x)"
            print(row + ("" if not rs.hit else f"   hit at try {rs.index}"))
    finally:
        if cluster is not None:
            cluster.close()


def first_hits(shrink: bool) -> None:
    print(f"\n{'printed form':<30} {'hit at try':>10} {'search':>9} {'shrink (3000 evals/stage)':>27}")
    for name in PRINTED:
        t, r = timed_search(name, 10_000)
        if not r.hit:
            print(f"{name:<30} {'none':>10} {t:>8.2f}s")
            continue
        s = ""
        if shrink:
            t0 = time.perf_counter()
            S.shrink(claim_target(name), r)
            s = f"{time.perf_counter() - t0:>26.1f}s"
        print(f"{name:<30} {r.index:>10} {t:>8.2f}s {s}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tries", type=int, default=400)
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--no-shrink", action="store_true")
    a = ap.parse_args()
    throughput(a.tries, not a.no_dask)
    first_hits(not a.no_shrink)


if __name__ == "__main__":
    main()
