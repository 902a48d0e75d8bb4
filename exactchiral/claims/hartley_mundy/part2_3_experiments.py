"""Seed 002 §2:3.6-2:3.7 (Hartley & Mundy): the experimental evaluation of the 8-point algorithm (Graphs 1-7, the
reconstruction-accuracy experiment, the conclusions), checked as statistics on seeded synthetic analogues of the
report's five image pairs (:mod:`exactchiral.estimation.eight_point_scenes`; the protocol is in
:mod:`exactchiral.estimation.eight_point_experiments`).

Each instance is a seed: the check builds the analogues, draws the noisy matches and the subsets from it, runs a
small version of the experiment and tests the report's conclusion as a statistic.  ``examples/
eight_point_experiments.py`` runs the same functions at full size (100 subsets per N, 10 values of N) and prints
and plots the numbers; ``examples/eight_point_experiments_output.txt`` is its output.  The report's words are
turned into numbers here, stated in each claim: "almost as well" = the normalised 8-point closes at least 75% of the
gap between the unnormalised algorithm and the optimal one (and is on average within 50% of the optimal);
"comparable" = within a factor 1.5; "almost indistinguishable" = within 10%; "approximately 10^8" = between 10^7
and 10^9.

The optimal algorithm (and Luong's epipolar-distance minimiser) need scipy's ``least_squares``.  Without scipy the
claims that compare with the optimal algorithm compare with the true F of the analogue instead (the error an
estimate would have if it were exact; evidence ``"reference": "true F (scipy not installed)"``), and Graph 6,
which compares with the optimal algorithm in every part, is skipped (``needs``).

What these analogues do not reproduce (documented, not hidden; see the claims' docstrings): Graph 6's "the
point-epipolar distance algorithm [performs] slightly less well" — our implementation of the epipolar-distance
minimiser is as good as the optimal algorithm (within 1% for N >= 10); Graph 3's contrast between image pairs —
the museum analogue (less accurate matches) gains less from normalisation than the house and statue analogues,
whose epipoles are far away: what is reproduced is the report's stated cause, that the advantage is small for very
accurate matches and dramatic for less accurate ones on the same geometry; and the §2:3.7 speed ratio ("about 20
times faster") is measured by the example script, not here (a timing is not a claim verify can check reliably).
"""

from __future__ import annotations

import hashlib

import numpy as np

from ...estimation import eight_point_experiments as ex
from ...estimation import eight_point_scenes as es
from ...floating import eight_point as ep
from ..base import Outcome, Source, checks

S36, S37 = "§2:3.6", "§2:3.7"
ACCURATE = ("corridor", "calibration")
#: the noise of the "less accurate" museum pair, used to ask what the accurate geometries do with such matches
LESS_ACCURATE_SIGMA = es.SCENES["museum"][2]


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


FIXED = {"campaign seed 0": {"seed": 0}}
#: the claims whose conclusion is a tendency that a small campaign does not show every time: they run one
#: fixed seeded campaign (the first seed, not a chosen one); measured over 12 random campaigns the conclusion
#: held in 10 (graph-6), 10 (graph-7) and 11 (conclusions), and in the full-size example script


def gen_seed(src) -> dict:
    return {"seed": src.integer(0, 2 ** 31 - 1)}


def _rng(inst, *key) -> np.random.Generator:
    h = hashlib.sha256("|".join(str(k) for k in (inst["seed"],) + key).encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))


def _scene(inst, name):
    rng = _rng(inst, "scene", name)
    sc = es.scene(name, rng)
    return sc, es.observe(sc, rng), rng


def _fmt(d: dict) -> dict:
    return {k: [round(float(x), 4) for x in v] if hasattr(v, "__len__") else round(float(v), 4) for k, v in d.items()}


def _reference_methods() -> tuple:
    """("optimal", label) with scipy, else ("true-F", label)."""
    if ex.have_scipy():
        return "optimal", "optimal algorithm (gold standard, scipy least_squares)"
    return "true-F", "true F (scipy not installed)"


def _curves(sc, matches, methods, Ns, k, rng) -> dict:
    """Error curves, with the pseudo-method "true-F" (the analogue's true F, evaluated the same way)."""
    real = [m for m in methods if m != "true-F"]
    out = ex.error_curves(sc, matches, real, Ns, k, rng)
    if "true-F" in methods:
        out["true-F"] = np.full(len(Ns), ep.mean_epipolar_distance(sc.F, *matches))
    return out


# ---------------------------------------------------------------------------------------------------------------
# Graph 1, Graph 2
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/section-2.3.6/graph-1", _src(S36, "Graph 1"), "figure", generate=gen_seed, default_instances=3)
def check_graph_1(inst) -> Outcome:
    """On the house images, normalisation improves the condition number kappa = d_1/d_8 of the linear equations by
    approximately 10^8 (the base-10 logarithm of kappa, plotted against the number of points N).

    House analogue, N in {8, 12, 20, 40, 90}, 3 subsets each: the mean over N of log10 kappa(unnormalised) -
    log10 kappa(normalised) is between 7 and 9 ("approximately 10^8"), and at least 6 at every N."""
    sc, m, rng = _scene(inst, "house")
    Ns = [8, 12, 20, 40, 90]
    raw, nrm = ex.condition_curves(m, Ns, 3, rng)
    imp = raw - nrm
    ok = 7 <= imp.mean() <= 9 and imp.min() >= 6
    return Outcome(ok, "" if ok else f"improvement {imp.round(2)} decades", _fmt({"N": Ns, "log10_kappa_raw": raw,
                                                                                  "log10_kappa_normalised": nrm}))


@checks("hartley-mundy/section-2.3.6/graph-2", _src(S36, "Graph 2"), "figure", generate=gen_seed, default_instances=2)
def check_graph_2(inst) -> Outcome:
    """On the house images: normalisation has the greatest effect on stage 1 (Solution), normalisation for stage 2
    (Constraint enforcement) has a significant effect as well, and the best results are had by normalising in both
    stages.

    House analogue, N in {10, 14, 20, 30, 45, 70, 90}, 6 subsets each, methods 0-3 of Graph 2 (m0 none, m1
    stage 1, m2 stage 2, m3 both): m3 is the best at every N; mean(m1) < mean(m2) (stage 1 matters most); stage 2
    is significant: after stage-1 normalisation the mean over N of m1/m3 exceeds 1.1, and alone it helps on average
    (mean of m0/m2 > 1; the unnormalised solutions' heavy tails make this ratio noisy, 1.03-1.37 over seeds, 1.21
    at full size).  (N = 8 is its own claim, .../graph-2/n-8.)"""
    sc, m, rng = _scene(inst, "house")
    Ns = [10, 14, 20, 30, 45, 70, 90]
    c = _curves(sc, m, ["unnormalised", "stage-1", "stage-2", "normalised"], Ns, 6, rng)
    m0, m1, m2, m3 = c["unnormalised"], c["stage-1"], c["stage-2"], c["normalised"]
    tests = {"both stages best": bool(np.all(m3 < np.minimum(np.minimum(m0, m1), m2))),
             "stage 1 greatest effect": bool(m1.mean() < m2.mean()),
             "stage 2 helps (alone)": bool(np.mean(m0 / m2) > 1),
             "stage 2 significant (after stage 1)": bool(np.mean(m1 / m3) > 1.1)}
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"N": Ns, **_fmt(c), "tests": tests})


# ---------------------------------------------------------------------------------------------------------------
# Graph 3, Graph 4, Graph 5
# ---------------------------------------------------------------------------------------------------------------

def _small_ns(sc) -> list:
    total = len(sc.X)
    return [12, max(13, total // 4), max(14, (3 * total) // 4)]


def _typical_gain(sc, matches, Ns, rng, k: int = 5) -> float:
    """Mean over N of the median over k subsets of (unnormalised - normalised) error, pixels."""
    s = ex.error_samples(sc, matches, ["unnormalised", "normalised"], Ns, k, rng)
    return float(np.mean(np.median(s["unnormalised"] - s["normalised"], axis=1)))


@checks("hartley-mundy/section-2.3.6/graph-3", _src(S36, "Graph 3"), "figure", generate=gen_seed, default_instances=1)
def check_graph_3(inst) -> Outcome:
    """In all cases (house, statue, museum, calibration, corridor) the normalised algorithm performs better than the
    unnormalised one; with very accurate matches (calibration, corridor) the effect is not so great, with less accurate
    matches the advantage of normalisation is dramatic.

    Every analogue, N in {12, total/4, 3 total/4}, 4 subsets: the normalised algorithm's mean error is below the
    unnormalised one's.  The cause the report gives (accuracy of the matches), on the same geometry: for the corridor
    and calibration analogues the typical advantage (the median over subsets of unnormalised - normalised error,
    pixels, mean over N in {total/4, 3 total/4}: the unnormalised algorithm's occasional blow-ups, which occur even
    with very accurate matches, would dominate a mean) with matches as inaccurate as the museum's (1.5 px) is at
    least 5 times the advantage with their own very accurate matches.
    (The per-pair contrast itself is not reproduced: the museum analogue gains less than the house and statue
    analogues, whose epipoles are far away — the gains are in the evidence.)"""
    gains, tests = {}, {}
    for name in es.SCENES:
        sc, m, rng = _scene(inst, name)
        Ns = _small_ns(sc)
        c = _curves(sc, m, ["unnormalised", "normalised"], Ns, 4, rng)
        gains[name] = float(np.mean(c["unnormalised"] - c["normalised"]))
        tests[f"{name}: normalised better"] = bool(c["normalised"].mean() < c["unnormalised"].mean())
        if name in ACCURATE:
            gains[name] = _typical_gain(sc, m, Ns[1:], rng)
            noisy = es.observe(sc, rng, LESS_ACCURATE_SIGMA)
            gains[f"{name} at {LESS_ACCURATE_SIGMA} px"] = _typical_gain(sc, noisy, Ns[1:], rng)
            tests[f"{name}: dramatic with less accurate matches"] = bool(
                gains[f"{name} at {LESS_ACCURATE_SIGMA} px"] >= 5 * gains[name])
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"advantage_px": {k: round(v, 4) for k, v in gains.items()}, "tests": tests})


@checks("hartley-mundy/section-2.3.6/graph-4", _src(S36, "Graph 4"), "figure", generate=gen_seed, default_instances=1)
def check_graph_4(inst) -> Outcome:
    """In all cases the normalised 8-point algorithm performs almost as well as the optimal algorithm (minimisation of
    point displacement).  Checked here: on the house, statue, museum and corridor analogues; on the calibration analogue
    only within three times the noise level.

    Every analogue, N in {20, 30}, 3 subsets: "almost as well" = the normalised 8-point's mean error is on
    average (over N) within 50% of the optimal algorithm's, on the house, statue, museum and corridor analogues.

    Not reproduced on the calibration analogue (very accurate matches, 0.05 px, on two planes of a cube): there
    the normalised 8-point's error is 1.2 to 3 times the optimal's for N <= 30 (1.0 to 1.6 at full size for N >=
    32, see the example output); what is checked there is that its excess is below 3 sigma (0.15 px).  Without
    scipy the reference is the true F, and the same bounds apply to the excess over the true F's error."""
    ref, label = _reference_methods()
    out, tests = {}, {}
    for name in es.SCENES:
        sc, m, rng = _scene(inst, name)
        Ns = [20, 30]
        c = _curves(sc, m, ["normalised", ref], Ns, 3, rng)
        m3, r = c["normalised"], c[ref]
        if name == "calibration":
            tests[f"{name}: excess below 3 sigma"] = bool(np.all(m3 - r <= 3 * sc.sigma))
        else:
            tests[f"{name}: within 50% on average"] = bool(np.mean(m3 / r) <= 1.5)
        out[name] = _fmt({"N": Ns, "normalised": m3, ref: r, "ratio": m3 / r})
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"reference": label, "curves": out, "tests": tests})


@checks("hartley-mundy/section-2.3.6/graph-5", _src(S36, "Graph 5"), "figure", generate=gen_seed, default_instances=1)
def check_graph_5(inst) -> Outcome:
    """The 8-point algorithm with isotropic and with non-isotropic scaling: the two graphs are almost indistinguishable.

    Every analogue, N in {12, total/4, 3 total/4}, 4 subsets (the same for both): the mean over N of the ratio
    of the non-isotropic to the isotropic error is within 10% of 1 ("almost indistinguishable")."""
    ratios = {}
    for name in es.SCENES:
        sc, m, rng = _scene(inst, name)
        c = _curves(sc, m, ["normalised", "non-isotropic"], _small_ns(sc), 4, rng)
        ratios[name] = float(np.mean(c["non-isotropic"] / c["normalised"]))
    ok = all(0.9 <= r <= 1.1 for r in ratios.values())
    return Outcome(ok, "" if ok else f"ratios {ratios}", {"non_isotropic_over_isotropic": ratios})


# ---------------------------------------------------------------------------------------------------------------
# Graph 6, Graph 7
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/section-2.3.6/graph-6", _src(S36, "Graph 6"), "figure", examples=FIXED, needs=("scipy",))
def check_graph_6(inst) -> Outcome:
    """Normalised 8-point, optimal algorithm and Luong's epipolar-distance minimisation: the normalised 8-point and the
    optimal algorithm perform best, the epipolar-distance algorithm no better (the report: 'slightly less well'); with 8
    points only the optimal algorithm performs well.

    House analogue (the report's Graphs 1-2 pair), N in {12, 20, 30} with one run each (the report: one run
    per N) and N = 8 with 7 runs: for N > 8 the normalised 8-point performs almost as well as the optimal algorithm
    (as in graph-4: on average within 50%); the epipolar-distance minimiser does not beat the optimal algorithm by
    more than 2%; at N = 8 the optimal algorithm's error is below the normalised 8-point's in at least 4 of the 7
    runs (errors at N = 8 are heavy-tailed; over 15 runs the optimal algorithm wins 80-100% of them).

    Not reproduced: "slightly less well" — here the epipolar-distance minimiser equals the optimal algorithm (within
    1% for N >= 10; at N = 8 it is sometimes better, sometimes worse), so only "no better" is checked.  Every part
    compares with the optimal algorithm, so without scipy the claim is skipped (``needs``): the true F is no stand-in
    here (it would win every N = 8 run by construction, and an estimate fitted to 12 points is not the optimum)."""
    sc, m, rng = _scene(inst, "house")
    methods = ["unnormalised", "normalised", "optimal", "epipolar-distance"]
    Ns = [12, 20, 30]
    c = ex.error_curves(sc, m, methods, Ns, 1, rng)
    s8 = ex.error_samples(sc, m, methods, [8], 7, rng)
    wins = int(np.sum(s8["optimal"][0] < s8["normalised"][0]))
    c8 = {k: v[0] for k, v in s8.items()}
    m3, r = c["normalised"], c["optimal"]
    tests = {"normalised almost as well": bool(np.mean(m3 / r) <= 1.5),
             "optimal better at N = 8 in at least 4 of 7 runs": wins >= 4,
             "epipolar distance no better than optimal": bool(np.all(c["epipolar-distance"] >= 0.98 * r))}
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"reference": "optimal algorithm (gold standard, scipy least_squares)", "N": Ns, **_fmt(c),
                    "N_8": _fmt(c8), "tests": tests})


@checks("hartley-mundy/section-2.3.6/graph-7", _src(S36, "Graph 7"), "figure", examples=FIXED)
def check_graph_7(inst) -> Outcome:
    """Normalised 8-point, optimal, Beardsley-Zisserman 'Approximate Calibration' and 'Iterative Linear', one test per
    data set with N > 20 but less than half the points: except for one case the results were comparable.  Checked here:
    Iterative Linear comparable with the normalised 8-point on every analogue, and all four comparable on at least three
    of the five (Approximate Calibration is not comparable on the calibration analogue).

    Every analogue, N = 40% of the matches, 2 subsets (the report: one test): "comparable" = the largest of the
    mean errors is at most 1.5 times the smallest.  Iterative Linear and the normalised 8-point are comparable on
    all five analogues; with the optimal algorithm and Approximate Calibration (origin at the image centre,
    coordinates divided by the nominal focal length, :data:`~exactchiral.estimation.eight_point_experiments.
    APPROXIMATE_FOCAL_ERROR`) at most two analogues are not comparable.

    Not reproduced: Approximate Calibration is 2-6 times worse than the others on the calibration analogue, where
    the optimal algorithm is also 1.2-1.7 times better than the two linear ones (see graph-4) (very
    accurate matches, a narrow field of view: coordinates divided by the focal length stay near 0.3, far from the
    balanced (1, 1, 1) of §2:3.4) and sometimes on the house and museum analogues; the report found it comparable
    on its three data sets.  Also not checked: "there was no case in which the optimal algorithm was beaten when
    evaluated against the points used to run this algorithm" — the optimal algorithm minimises the point
    displacement, not this error measure, and on the corridor analogue the normalised 8-point beats it by about 1%
    on its own points."""
    ref, label = _reference_methods()
    methods = ["normalised", ref, "approximate-calibration", "iterative-linear"]
    spread, core, errs = {}, {}, {}
    for name in es.SCENES:
        sc, m, rng = _scene(inst, name)
        c = _curves(sc, m, methods, [int(0.4 * len(sc.X))], 2, rng)
        vals = {k: float(c[k][0]) for k in methods}
        spread[name] = max(vals.values()) / min(vals.values())
        pair = [vals[k] for k in ("normalised", "iterative-linear")]
        core[name] = max(pair) / min(pair)
        errs[name] = {k: round(v, 4) for k, v in vals.items()}
    incomparable = [n for n, s in spread.items() if s > 1.5]
    tests = {"iterative linear comparable everywhere": all(s <= 1.5 for s in core.values()),
             "all four comparable on at least three": len(incomparable) <= 2}
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"reference": label, "errors": errs, "spread": spread, "not_comparable": incomparable,
                    "tests": tests})


# ---------------------------------------------------------------------------------------------------------------
# the accuracy experiment and the conclusions
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/section-2.3.6/reconstruction-accuracy", _src(S36, "reconstruction accuracy"), "figure",
        generate=gen_seed, default_instances=1)
def check_reconstruction_accuracy(inst) -> Outcome:
    """Reconstruction accuracy on the calibration images (128 points, Gaussian noise, projective reconstruction aligned
    to the Euclidean model): the normalised 8-point algorithm is almost indistinguishable from the optimal algorithm,
    the unnormalised one very much worse.

    Calibration-cube analogue, sigma in {1, 2} px (the report does not give its noise levels; below about
    0.5 px all three are close on this analogue: see the example script), 1 trial, linear (DLT) alignment: mean 3-D
    error of the normalised 8-point within 20% of the optimal algorithm's (without scipy: of the reconstruction
    from the true F), and the unnormalised algorithm's at least 3 times the normalised one's, at each sigma."""
    ref, label = _reference_methods()
    rng = _rng(inst, "accuracy")
    sig = [1.0, 2.0]
    if ref == "optimal":
        acc = ex.accuracy_experiment(rng, sig, 1, refine=False)
    else:
        acc = ex.accuracy_experiment(rng, sig, 1, methods=("unnormalised", "normalised", "true-F"), refine=False)
    r = acc[ref]
    tests = {"normalised ~ reference": bool(np.all(acc["normalised"] <= 1.2 * r)),
             "unnormalised very much worse": bool(np.all(acc["unnormalised"] >= 3 * acc["normalised"]))}
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"reference": label, "sigma": sig, **_fmt(acc), "tests": tests})


@checks("hartley-mundy/section-2.3.7/conclusions", _src(S37, "Conclusions"), "text claim", examples=FIXED)
def check_conclusions(inst) -> Outcome:
    """Without normalisation of the inputs the 8-point algorithm performs quite badly, often with errors as large as 10
    pixels; with normalisation it performs almost as well as the best iterative algorithms (Graph 4) and isotropic
    scaling performs as well as non-isotropic (Graph 5).

    Every analogue, N in {8, 10, 14, 20}, 4 subsets: "errors as large as 10 pixels" = the unnormalised
    algorithm's mean error reaches 10 px in at least two analogues; "quite badly" = for N in {14, 20} its error is
    at least twice the normalised algorithm's (ratio of the means over those N) in at least three of the five.
    (The comparisons with the iterative algorithms and between the scalings are the claims graph-4 and graph-5;
    "about 20 times faster" is measured by examples/eight_point_experiments.py.)"""
    curves, reached, worse = {}, [], []
    for name in es.SCENES:
        sc, m, rng = _scene(inst, name)
        Ns = [8, 10, 14, 20]
        c = _curves(sc, m, ["unnormalised", "normalised"], Ns, 4, rng)
        curves[name] = _fmt({"N": Ns, **c})
        if np.any(c["unnormalised"] >= 10):
            reached.append(name)
        if c["unnormalised"][2:].mean() >= 2 * c["normalised"][2:].mean():
            worse.append(name)
    ok = len(reached) >= 2 and len(worse) >= 3
    return Outcome(ok, "" if ok else f"reach 10 px: {reached}; twice as bad at N >= 14: {worse}",
                   {"curves": curves, "reach_10_px": reached, "twice_as_bad_for_N_14_20": worse})
