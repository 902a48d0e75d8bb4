"""Seed 002 §2:3.6-2:3.7 at full size: the 8-point experiments (Graphs 1-7, the reconstruction-accuracy experiment,
the conclusions) on the synthetic analogues of the report's five image pairs.

The report's images are not available; :mod:`exactchiral.estimation.eight_point_scenes` builds one analogue per
pair to the report's description (512 x 512 images, the epipoles where the captions put them, the stated accuracy
of the matches; the noise levels are our choice and are printed below).  The protocol is the report's: the noisy
matched points of a pair are fixed, each algorithm is run on ``--subsets`` random subsets of N matches for N from 8
to three quarters of the matches, and scored by the mean point-to-epipolar-line distance over all matches in both
images.  The claims ``hartley-mundy/section-2.3.6/*`` of ``exactchiral verify`` run small seeded versions of the
same functions; this script prints the numbers at full size and draws the graphs (matplotlib, the ``plot`` extra)
into ``--out``.

    python examples/eight_point_experiments.py --seed 0 --subsets 100 > examples/eight_point_experiments_output.txt

The optimal and epipolar-distance algorithms need scipy (``least_squares``); without it they are skipped.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from exactchiral.estimation import eight_point_experiments as ex
from exactchiral.estimation import eight_point_scenes as es
from exactchiral.floating import eight_point as ep
from exactchiral.optional import optional_module

GRAPH_2 = ("unnormalised", "stage-1", "stage-2", "normalised")
ALL_METHODS = ("unnormalised", "stage-1", "stage-2", "normalised", "non-isotropic", "optimal", "epipolar-distance",
               "approximate-calibration", "iterative-linear")


def _rng(seed, *key) -> np.random.Generator:
    """A generator per (seed, experiment, scene): any part of the output reproduces on its own."""
    import hashlib

    h = hashlib.sha256("|".join(str(k) for k in (seed,) + key).encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))


def _table(title, Ns, curves, fmt="{:8.3f}") -> None:
    print(f"\n{title}")
    print(f"{'N':>22} " + " ".join(f"{n:>8d}" for n in Ns))
    for name, vals in curves.items():
        print(f"{name:>22} " + " ".join(fmt.format(v) for v in vals))


def run(args) -> dict:
    methods = [m for m in ALL_METHODS if ex.have_scipy() or m not in ex.SCIPY_ESTIMATORS]
    results = {"scenes": {}, "curves": {}, "timing": {}}
    print("# seed 002 §2:3.6 experiments on synthetic analogues; command: python examples/eight_point_experiments.py "
          + " ".join(sys.argv[1:]))
    scipy_note = "yes" if ex.have_scipy() else "no (optimal and epipolar-distance skipped)"
    print(f"# subsets per N: {args.subsets}; seed {args.seed}; scipy: {scipy_note}; approximate calibration's focal "
          f"length = true x {ex.APPROXIMATE_FOCAL_ERROR}")
    print(f"\n{'scene':>12} {'matches':>7} {'noise px':>8} {'focal':>6}  epipole image 1       epipole image 2    "
          "  description")
    scenes = {}
    for name, (desc, _, sigma, focal) in es.SCENES.items():
        rng = _rng(args.seed, "scene", name)
        sc = es.scene(name, rng)
        scenes[name] = (sc, es.observe(sc, rng))
        e1, e2 = sc.epipoles()
        f = (lambda e: "at infinity" if e is None else f"({e[0]:9.0f}, {e[1]:7.0f})")
        print(f"{name:>12} {len(sc.X):>7} {sigma:>8.2f} {focal:>6.0f}  {f(e1):<20} {f(e2):<20}  {desc}")
        results["scenes"][name] = {"n": len(sc.X), "sigma": sigma, "epipoles": (e1, e2),
                                   "true_F_error": ep.mean_epipolar_distance(sc.F, *scenes[name][1])}
    print("\nthe error of the true F on the noisy matches (the floor any estimate is compared with):")
    print("  " + "  ".join(f"{n} {r['true_F_error']:.3f}" for n, r in results["scenes"].items()))

    # Graph 1: condition numbers, house
    sc, matches = scenes["house"]
    Ns = ex.n_values(len(sc.X), args.points)
    raw, nrm = ex.condition_curves(matches, Ns, args.subsets, _rng(args.seed, "graph-1"))
    _table("Graph 1 (house): log10 of the condition number kappa = d1/d8 of A^T A", Ns,
           {"unnormalised": raw, "normalised": nrm, "improvement": raw - nrm}, "{:8.2f}")
    results["curves"]["graph-1"] = (Ns, {"unnormalised": raw, "normalised": nrm})

    # Graphs 2-7: error curves, every method on every scene
    for name, (sc, matches) in scenes.items():
        Ns = ex.n_values(len(sc.X), args.points)
        t0 = time.perf_counter()
        curves = ex.error_curves(sc, matches, methods, Ns, args.subsets, _rng(args.seed, "curves", name))
        _table(f"mean epipolar distance (px), scene {name} ({time.perf_counter() - t0:.0f} s)", Ns, curves)
        results["curves"][name] = (Ns, curves)

    # timing: the conclusions' "about 20 times faster"
    sc, (a, b) = scenes["house"]
    idx = _rng(args.seed, "timing").choice(len(a), 50, replace=False)
    for m in methods:
        reps = 200 if m not in ex.SCIPY_ESTIMATORS else 20
        t0 = time.perf_counter()
        for _ in range(reps):
            ex.ESTIMATORS[m](a[idx], b[idx], sc)
        results["timing"][m] = (time.perf_counter() - t0) / reps
    print("\ntime per estimate, house scene, N = 50 (ms):  " + "  ".join(
        f"{m} {1000 * t:.2f}" for m, t in results["timing"].items()))
    if "optimal" in results["timing"]:
        ratio = results["timing"]["optimal"] / results["timing"]["normalised"]
        print(f"optimal / normalised 8-point time ratio: {ratio:.0f} (the report: 'about 20 times faster')")

    # reconstruction accuracy
    if ex.have_scipy():
        sig = args.accuracy_sigmas
        acc = ex.accuracy_experiment(_rng(args.seed, "accuracy"), sig, args.trials)
        _table(f"reconstruction accuracy (calibration cube, 128 points, {args.trials} trials): mean 3-D error in "
               "units of a square's side; columns are noise sigma (px) x 100", [int(round(100 * s)) for s in sig], acc,
               "{:8.4f}")
        results["curves"]["accuracy"] = (sig, acc)
    summary(results)
    return results


def summary(results) -> None:
    """The report's stated conclusions, as the numbers that bear on them."""
    print("\nconclusions (§2:3.6-2:3.7), measured:")
    for name in es.SCENES:
        Ns, c = results["curves"][name]
        m0, m3 = c["unnormalised"], c["normalised"]
        line = (f"  {name:>12}: unnormalised / normalised error, mean over N: {np.mean(m0 / m3):6.2f}; largest "
                f"unnormalised mean error {m0.max():6.2f} px")
        if "optimal" in c:
            r = m3 / c["optimal"]
            line += f"; normalised / optimal: {np.mean(r):5.3f} (N > 8: {np.mean(r[1:]):5.3f})"
        line += f"; non-isotropic / isotropic: {np.mean(c['non-isotropic'] / m3):5.3f}"
        print(line)


def plot(results, out: Path) -> None:
    mpl = optional_module("matplotlib")
    if mpl is None:
        print("matplotlib is not installed: skipping the plots (pip install -e '.[plot]')")
        return
    mpl.use("Agg")
    plt = optional_module("matplotlib.pyplot")
    out.mkdir(parents=True, exist_ok=True)
    Ns, g1 = results["curves"]["graph-1"]
    fig, ax = plt.subplots(figsize=(5, 4))
    for k, v in g1.items():
        ax.plot(Ns, v, marker="o", label=k)
    ax.set(xlabel="N", ylabel="log10 condition number", title="Graph 1 (house analogue)")
    ax.legend()
    fig.savefig(out / "eight_point_graph_1.png", dpi=100, bbox_inches="tight")
    panels = [("Graph 2: the stages (house)", ["house"], GRAPH_2),
              ("Graph 3: normalised vs unnormalised", list(es.SCENES), ("unnormalised", "normalised")),
              ("Graph 4: normalised vs optimal", list(es.SCENES), ("normalised", "optimal")),
              ("Graph 5: isotropic vs non-isotropic", list(es.SCENES), ("normalised", "non-isotropic")),
              ("Graph 6: vs epipolar distance (house)", ["house"], ("normalised", "optimal", "epipolar-distance")),
              ("Graph 7: vs Beardsley-Zisserman", list(es.SCENES),
               ("normalised", "optimal", "approximate-calibration", "iterative-linear"))]
    for k, (title, names, meths) in enumerate(panels, start=2):
        fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3), squeeze=False)
        for ax, name in zip(axes[0], names):
            Ns, c = results["curves"][name]
            for m in meths:
                if m in c:
                    ax.plot(Ns, c[m], marker=".", label=m)
            ax.set(xlabel="N", ylabel="mean epipolar distance (px)", title=name, yscale="log")
        axes[0][0].legend(fontsize=7)
        fig.suptitle(title)
        fig.savefig(out / f"eight_point_graph_{k}.png", dpi=100, bbox_inches="tight")
    if "accuracy" in results["curves"]:
        sig, acc = results["curves"]["accuracy"]
        fig, axes = plt.subplots(1, 2, figsize=(8, 3.2))
        for m, v in acc.items():
            axes[0].plot(sig, v, marker="o", label=m)
            if m != "unnormalised":
                axes[1].plot(sig, v, marker="o", label=m)
        for ax in axes:
            ax.set(xlabel="noise sigma (px)", ylabel="mean 3-D error (square sides)")
            ax.legend(fontsize=7)
        fig.suptitle("Reconstruction accuracy (calibration cube analogue)")
        fig.savefig(out / "eight_point_accuracy.png", dpi=100, bbox_inches="tight")
    print(f"\nplots written to {out}/eight_point_*.png")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", default="0")
    ap.add_argument("--subsets", type=int, default=100, help="random subsets per N (the report: 100)")
    ap.add_argument("--points", type=int, default=10, help="about this many values of N per curve")
    ap.add_argument("--trials", type=int, default=10, help="noise draws per sigma in the accuracy experiment")
    ap.add_argument("--accuracy-sigmas", type=float, nargs="+", default=[0.25, 0.5, 1.0, 2.0, 3.0, 4.0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent)
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    results = run(args)
    if not args.no_plots:
        plot(results, args.out)
    print(f"\n# wall time {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
