"""Seed 002 (Hartley & Mundy) §2:4.5-§2:4.6: the experimental comparison of the triangulation methods -- Fig. 2.8's
two configurations, Graphs 1-9 (synthetic), Graph 10 (real images in the report; a synthetic stand-in here) --
its conclusions checked as statistics on small seeded runs of
:mod:`exactchiral.estimation.triangulation_experiment` (the report's protocol; what we had to choose is stated
there).  The full-size runs (50 points x 100 noise draws x 10 noise levels, every graph, every conclusion, the
medians too) are ``examples/triangulation_experiments.py``, with their output and plots committed.

What the small runs (20 points x 8 draws, sigma = 1, 4, 10 pixels: 160 trials per level) can and cannot decide:
the RMS 3D errors of Configuration 1 are heavy-tailed (a point near the baseline is now and then reconstructed far
along its ray), so the parts of the commentary that rest on a few per cent between methods' RMS 3D errors
("all perform almost equally", "Poly marginally worse" in Graph 1; Graph 7; the bottom curve of Graph 8) change
from one small seeded run to another; they are checked at full size by the example only (and reported there),
not here.  The claims below carry the parts that hold on every seeded small run we tried (seeds 0-9; the tests
re-run several).  Not reproduced at all (at full size either, with our unstated choices, notably the projective
frame): Graph 5's and Graph 7's order Iterative-Eigen below Iterative-LS (we find Iterative-LS lower), Graph 4's
"Iterative-LS ... slightly worse", Graph 8's Mid-point "off scale at 1 pixel" (we find 0.25 units) and the
non-convergence rate "about 1%" (we measure up to 7.6% at 10 pixels at full size): see the README.

§2:4.7's timing table is checked against the text of §2:4.8 by its own numbers (E131: "a factor of 2 or 3 only"
and "about 3 times as fast" do not fit the table); the measured order of the run times is
``benchmarks/triangulation_methods.py``'s, not a timed check.
"""

from __future__ import annotations

from functools import lru_cache, partial

from flint import fmpq

from ...estimation import triangulation_experiment as te
from ...numbers import Matrix, Vector, projectively_equal
from ...tensors import fundamental_matrix
from ..base import Erratum, Outcome, Source, checks, first_paragraph
from .._shapes import Parts

S5 = "§2:4.5"
SIGMAS = (1, 4, 10)
N_POINTS, REPS = 20, 8
SEEDED = {"seeded run": {"seed": 0}}


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


@lru_cache(maxsize=4)
def near_run(seed: int) -> dict:
    return te.summarise(te.run_experiment(te.configuration_1(0.15), SIGMAS, N_POINTS, REPS, seed=seed))


@lru_cache(maxsize=4)
def far_run(seed: int) -> dict:
    return te.summarise(te.run_experiment(te.configuration_1(0.55), SIGMAS, N_POINTS, REPS, seed=seed,
                                          frames=("euclidean",)))


@lru_cache(maxsize=4)
def stand_in_run(seed: int) -> dict:
    return te.run_stand_in((0.02, 0.5, 1.0, 2.0), runs=1, seed=seed)


@lru_cache(maxsize=4)
def configuration_2_run(seed: int) -> dict:
    return te.summarise(te.run_experiment(te.configuration_2(4.0), (1, 10), N_POINTS, REPS, seed=seed,
                                          frames=("euclidean",)))


def _outcome(parts: list, keep=None) -> Outcome:
    """Parts from the conclusions (statement, holds, numbers), restricted to the statements in ``keep``."""
    p = Parts()
    for st, ok, num in parts:
        if keep is None or st in keep:
            p.evidence[st] = num
            p.add(f"{st} ({num})", ok)
    return p.outcome(sigmas=list(SIGMAS), points=N_POINTS, draws=REPS)


# =================================================================================================================
# Fig. 2.8: the configurations, exactly
# =================================================================================================================

def _exact_configuration_1():
    K = Matrix([[700, 0, 0], [0, 700, 0], [0, 0, 1]])
    P1 = Matrix([[700, 0, 0, 0], [0, 700, 0, 0], [0, 0, 1, 0]])
    P2 = K @ Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -1]])
    return P1, P2


def _exact_configuration_2():
    a, b, c, d = te.CONFIGURATION_2_QUATERNION
    n = a * a + b * b + c * c + d * d
    R = Matrix([[a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
                [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
                [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]]) / n
    K = Matrix([[700, 0, 0], [0, 700, 0], [0, 0, 1]])
    Rc = R @ Vector([1, 0, 0])
    P2 = K @ Matrix([list(R.row(i)) + [-Rc[i]] for i in range(3)])
    return Matrix([[700, 0, 0, 0], [0, 700, 0, 0], [0, 0, 1, 0]]), P2, R


@checks("hartley-mundy/figure-2.8", _src(S5, "Fig. 2.8 and Configurations 1-2"), "figure",
        examples={"the report's numbers": {}})
def check_figure_2_8(inst) -> Outcome:
    """Configuration 1: two cameras with K = diag(700, 700, 1) one unit apart on their common optical axis; the epipoles
    are at the image centres, and the centre of the sphere of points (radius 0.05) lies on the baseline, 0.15 or 0.55
    units in front of the front camera.  Configuration 2: nearly parallel cameras (our numbers: baseline 1 across the
    optical axes, a rotation of about 2 degrees), epipoles far outside the 700 x 700 image.

    Exact (rational cameras): the Cramer centres, the baseline length 1, the epipoles P c' and P' c (the image
    centre (0, 0, 1) for Configuration 1), the sphere centres on the baseline at the stated distances from the
    front camera, in front of both cameras; for Configuration 2 the angle between the principal axes is small
    (cos > 0.999) and both epipoles lie outside the image (|x| > 350 pixels) -- at infinity here."""
    P1, P2 = _exact_configuration_1()
    c1 = Vector([0, 0, 0, 1])
    c2 = Vector([0, 0, 1, 1])
    p = Parts()
    p.add("centres", (P1 @ c1).is_zero() and (P2 @ c2).is_zero())
    p.add("baseline 1", (c2 - c1).dot(c2 - c1) == 1)
    e1, e2 = P1 @ c2, P2 @ c1
    p.add("epipoles at the image centres", projectively_equal(e1, Vector([0, 0, 1])) and
          projectively_equal(e2, Vector([0, 0, 1])))
    for dist in (fmpq(15, 100), fmpq(55, 100)):
        s = Vector([0, 0, 1 + dist, 1])
        front = all((P @ s)[2] > 0 for P in (P1, P2))
        p.add(f"sphere centre {dist} beyond the front camera, on the baseline, in front of both",
              front and Matrix.from_rows([c1, c2, s]).rank() == 2 and (s - c2).dot(s - c2) == dist * dist)
    Q1, Q2, R = _exact_configuration_2()
    cos = R[2, 2]
    p.add("configuration 2: nearly parallel principal axes", cos > fmpq(999, 1000))
    F = fundamental_matrix(Q1, Q2)
    epi = [F.nullspace()[0], F.T.nullspace()[0]]
    p.add("configuration 2: epipoles outside the image", all(e[2] == 0 or abs(e[0] / e[2]) > 350 for e in epi))
    return p.outcome(configuration_2_cos=cos)


# =================================================================================================================
# Graphs 1-10 and Configuration 2: conclusions of one seeded run, from a table
# =================================================================================================================

#: (claim id, source (section, number), kind, the run (a function of the seed), the conclusions of
#: :mod:`~exactchiral.estimation.triangulation_experiment` it is checked by, the statements of those kept (None: all),
#: the statement, a text block like a docstring's first paragraph)
GRAPHS = (
    ("hartley-mundy/section-2.4.5/graph-1", (S5, "Graph 1"), "figure", near_run, te.graph_1,
     {"Mid-point, Linear-LS and Iterative-LS are almost indistinguishable", "they are (marginally) the best"},
     """
     3D error (RMS), Euclidean reconstruction, near points: Mid-point, Linear-LS and Iterative-LS are almost
     indistinguishable and marginally the best.  ("All perform almost equally" and "Polynomial marginally worse" are
     checked at full size by the example only: see the module docstring.)"""),
    ("hartley-mundy/section-2.4.5/graph-2", (S5, "Graph 2"), "figure", far_run, te.graph_2, None,
     """
     3D error (RMS), Euclidean reconstruction, far points: from the bottom Linear-LS (Mid-point and Iterative-LS
     identical with it), then Poly-Abs, then Poly and Linear-Eigen (Iterative-Eigen identical with
     Linear-Eigen).  (Whether Poly and Linear-Eigen cross is not checked.)"""),
    ("hartley-mundy/section-2.4.5/graph-3", (S5, "Graph 3"), "figure", near_run, te.graph_3, None,
     """
     Average 2D error, Euclidean reconstruction, near points: Poly-Abs performs best; Poly, Iterative-LS and
     Iterative-Eigen are almost indistinguishable; Linear-Eigen, Linear-LS and Mid-point are very bad (2D and 3D error
     are not well correlated)."""),
    ("hartley-mundy/section-2.4.5/graph-4", (S5, "Graph 4"), "figure", near_run, te.graph_4, None,
     """
     Iterative-Eigen is almost projective-invariant (its Euclidean and projective 2D error curves, over the converged
     trials, are almost the same); it fails to converge occasionally in unstable situations; Poly is exactly
     projective-invariant."""),
    ("hartley-mundy/section-2.4.5/graph-5", (S5, "Graph 5"), "figure", near_run, te.graph_5, None,
     """
     2D error (RMS), projective reconstruction, near points: Poly is the bottom curve, below Iterative-Eigen and
     Iterative-LS; Poly-Abs performs almost identically with Poly; full Y-scale 20 pixels.  (The order of
     Iterative-Eigen and Iterative-LS is not reproduced: see the module docstring.)"""),
    ("hartley-mundy/section-2.4.5/graph-6", (S5, "Graph 6"), "figure", near_run, te.graph_6, None,
     """
     Average 2D error, projective reconstruction, near points: from the bottom Poly-Abs, Linear-Eigen, Linear-LS,
     Mid-point -- non-invariance under transformations is a serious problem."""),
    ("hartley-mundy/section-2.4.5/graph-8", (S5, "Graph 8"), "figure", near_run, partial(te.graph_8, stat="median3"),
     {"Mid-point is the top curve, far above from the lowest noise level on"},
     """
     3D error, projective reconstruction, near points: Mid-point is the top curve, far above Poly-Abs from the lowest
     noise level on (median 3D error, which the report says leads to the same conclusions; the RMS form and the bottom
     curve are checked at full size by the example)."""),
    ("hartley-mundy/section-2.4.5/graph-9", (S5, "Graph 9"), "figure", near_run, te.graph_9, None,
     """
     Affine invariance: Iterative-LS is precisely affine-invariant (its Euclidean and affine curves are superimposed),
     Iterative-Eigen is not (but almost)."""),
    ("hartley-mundy/section-2.4.5/configuration-2", (S5, "Configuration 2"), "text claim", configuration_2_run,
     te.configuration_2_benign, None,
     """
     Configuration 2 (nearly parallel cameras) is fairly benign: most of the methods work relatively well (Euclidean
     frame, RMS 3D error)."""),
    ("hartley-mundy/section-2.4.6/graph-10", ("§2:4.6", "Graph 10 (synthetic stand-in)"), "figure", stand_in_run,
     te.graph_10, None,
     """
     Triangulating in a projective frame computed once from noiseless data (a synthetic calibration-jig stand-in for the
     report's real images): Mid-point has a larger reconstruction error than Poly; Linear-LS, Linear-Eigen, Iterative-LS
     and Iterative-Eigen are close to Poly; at the matches' own accuracy (0.02 pixels) the error is small and it grows
     with the noise."""),
)


def _conclusions_check(claim_id: str, run, conclusions, keep):
    """The check of one row of :data:`GRAPHS`: the kept conclusions of ``run(seed)``, each a part of the verdict."""
    def check(inst) -> Outcome:
        return _outcome(conclusions(run(inst["seed"])), keep)
    check.__name__ = check.__qualname__ = "check_" + claim_id.rsplit("/", 1)[1].replace("-", "_")
    return check


for _id, (_section, _number), _kind, _run, _conclusions, _keep, _statement in GRAPHS:
    checks(_id, _src(_section, _number), _kind, first_paragraph(_statement), examples=SEEDED)(
        _conclusions_check(_id, _run, _conclusions, _keep))


# =================================================================================================================
# §2:4.7: the timing table, against the text of §2:4.8
# =================================================================================================================

#: §2:4.7's table as printed
TIMING_TABLE = {"Poly": 28, "Linear-Eigen": 6, "Iterative-Eigen": 10, "Mid-point": 4, "Poly-Abs": 60, "Linear-LS": 4,
                "Iterative-LS": 6}
OTHERS = ("Linear-Eigen", "Iterative-Eigen", "Mid-point", "Linear-LS", "Iterative-LS")


def _ratios(table: dict) -> dict:
    T = {k: fmpq(v) for k, v in table.items()}
    return {"poly_vs_others": (min(T["Poly"] / T[m] for m in OTHERS), max(T["Poly"] / T[m] for m in OTHERS)),
            "abs_vs_others": (min(T["Poly-Abs"] / T[m] for m in OTHERS), max(T["Poly-Abs"] / T[m] for m in OTHERS)),
            "poly_vs_iterative_ls": T["Poly"] / T["Iterative-LS"]}


def _printed_timing(inst) -> Outcome:
    """Poly, Poly-Abs: 'They are a bit slower that the other methods, but by a factor of 2 or 3 only' (§2:4.8);
    Iterative-LS: 'about 3 times as fast as the polynomial method'.

    As printed in §2:4.8: Poly and Poly-Abs are slower than the other methods "by a factor of 2 or 3 only", and
    Iterative-LS is "about 3 times as fast as the polynomial method" (read generously: factors in [2, 3.5])."""
    r = _ratios(inst["table"])
    lo, hi = fmpq(2), fmpq(7, 2)
    ok = (lo <= r["poly_vs_others"][0] and r["poly_vs_others"][1] <= hi and lo <= r["abs_vs_others"][0]
          and r["abs_vs_others"][1] <= hi and lo <= r["poly_vs_iterative_ls"] <= hi)
    return Outcome(ok, "" if ok else
                   f"by the table Poly is {float(r['poly_vs_others'][0]):.2f}-{float(r['poly_vs_others'][1]):.2f} "
                   f"times slower than the other methods, Poly-Abs {float(r['abs_vs_others'][0]):.2f}-"
                   f"{float(r['abs_vs_others'][1]):.2f} times, and Iterative-LS is "
                   f"{float(r['poly_vs_iterative_ls']):.3g} times as fast as Poly", r)


@checks("hartley-mundy/section-2.4.7/timing", _src("§2:4.7, §2:4.8", "the timing table and its discussion"), "table",
        examples={"the printed table": {"table": TIMING_TABLE}},
        erratum=Erratum(corrected="By the report's own table Poly is 2.8 (vs Iterative-Eigen) to 7 (vs Linear-LS, "
                                  "Mid-point) times slower than the other methods, Poly-Abs 6 to 15 times, and "
                                  "Iterative-LS is 14/3 ~ 4.7 times as fast as Poly",
                        errata_id="E131 seed 002 §2:4.8 timing", kind="error", printed_check=_printed_timing,
                        witness={"table": TIMING_TABLE}))
def check_timing(inst) -> Outcome:
    """The table's values are relative run times (larger is slower; the heading says 'relative speeds'): by it Poly is
    2.8 to 7 times slower than the non-polynomial methods, Poly-Abs 6 to 15 times, and Iterative-LS is 14/3 times as
    fast as Poly.  (The measured order of the run times is benchmarks/triangulation_methods.py's, not a timed test.)

    Exact ratios of the printed numbers; and the table read as run times is the only reading consistent with
    the text's 'they [Poly, Poly-Abs] are a bit slower': as times, Poly-Abs and Poly are the two largest."""
    r = _ratios(inst["table"])
    T = inst["table"]
    order = sorted(T, key=T.get, reverse=True)
    ok = (r["poly_vs_others"] == (fmpq(14, 5), fmpq(7)) and r["abs_vs_others"] == (fmpq(6), fmpq(15))
          and r["poly_vs_iterative_ls"] == fmpq(14, 3) and order[:2] == ["Poly-Abs", "Poly"])
    return Outcome(ok, "" if ok else f"ratios {r}", {**r, "slowest_first": order})
