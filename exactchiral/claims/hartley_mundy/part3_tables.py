"""Seed 002 Part III §3:4: the metric (3.17) and the tables (3.18), (3.19).

The experiment's images (Fig. 3.4) and measurements are not in the report, so the tables are checked for what the
text says about them, as printed (the numbers are read as the decimals they spell), with these criteria:

* "close to 0" / a match: a diagonal entry below 0.05 that is the smallest entry of its row and of its column;
* "approximately symmetric": every |T_ij - T_ji| <= 0.05;
* "not close to zero": at least 0.2.

Extraction notes (not errata): the equation labels of both tables are printed "(2.19)/(3.18)" and
"(2.10)/(3.19)"; "13 edges and 15 lines" means 13 vertices and 15 edges; "six sets of six lines" are sets of
points; the frame of §3:4.2 omits (0, 0, 1, 0).
"""

from __future__ import annotations

from fractions import Fraction

from ...invariants import four_lines as fl
from ...numbers import Vector, projectively_equal
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from . import _part3_instances as gi

def _printed_table(text: str) -> tuple:
    """A table as printed, one row a line, entries separated by white space: a tuple of rows of decimal strings."""
    return tuple(tuple(line.split()) for line in text.strip().splitlines())


#: (3.18) as printed
TABLE_3_18 = _printed_table("""
    0.0266367   0.970462    0.975994    0.619897    0.847914    0.823575
    0.995416    0.0155304   0.0648768   0.841029    0.252926    0.548214
    0.967114    0.066834    0.0136234   0.863063    0.276384    0.516868
    0.617346    0.830651    0.873538    0.0166752   0.704992    0.752215
    0.861618    0.238502    0.289846    0.708237    0.00561718  0.590905
    0.828638    0.54423     0.519272    0.719518    0.574651    0.0263892
""")

#: (3.19) as printed
TABLE_3_19 = _printed_table("""
    0.0128906   0.674135    0.302728    0.688589    0.642501    0.449448
    0.646976    0.0337898   0.741489    0.83827     0.706921    0.221636
    0.0619738   0.691264    0.229193    0.707536    0.708276    0.461339
    0.286604    0.607681    0.182331    0.890303    0.855833    0.383939
    0.656635    0.72182     0.899625    0.718942    0.00349575  0.694361
    0.473184    0.239022    0.555218    0.947915    0.719282    0.0332098
""")

CLOSE = Fraction(5, 100)
SYMMETRIC = Fraction(5, 100)
FAR = Fraction(2, 10)


def table(rows) -> list:
    return [[Fraction(x) for x in r] for r in rows]


def bad_diagonal(T) -> list:
    """The (i, j) (1-based) diagonal entries that are not matches by the criterion above."""
    n = len(T)
    bad = []
    for i in range(n):
        d = T[i][i]
        if not (d < CLOSE and d == min(T[i]) and d == min(T[k][i] for k in range(n))):
            bad.append((i + 1, i + 1))
    return bad


def max_asymmetry(T) -> Fraction:
    n = len(T)
    return max(abs(T[i][j] - T[j][i]) for i in range(n) for j in range(n))


# --- (3.17) --------------------------------------------------------------------------------------------------------

def gen_317(src) -> dict:
    v1 = gi.ivec(src, 3, 9)
    if src.boolean():
        v2 = v1 * gi.nonzero_rational(src)
    else:
        v2 = gi.ivec(src, 3, 9)
    return {"v1": v1, "v2": v2}


@checks("hartley-mundy/equation-3.17", Source("002", "§3:4.1", "(3.17)"), "definition", generate=gen_317,
        default_instances=16, directions={"if": 4, "only_if": 4}, float_check=lambda inst: float_317(inst))
def check_317(inst) -> Outcome:
    """d(v1, v2) = (1 - |v1 . v2| / (||v1|| ||v2||))^(1/2) is a distance between homogeneous vectors up to scale and
    sign; for any v1, v2 it lies between 0 and 1 (and it is 0 exactly for proportional vectors).

    Exactly, with c^2 = (v1 . v2)^2 / (|v1|^2 |v2|^2) (rational): 0 <= c^2 <= 1 (Cauchy-Schwarz), so
    1 - |c| is in [0, 1] and so is d; c^2 is unchanged by scaling either vector by any nonzero rational (either
    sign); d = 0 iff c^2 = 1 iff v1, v2 are proportional (both ways)."""
    v1, v2 = inst["v1"], inst["v2"]
    c2 = v1.dot(v2) ** 2 / (v1.dot(v1) * v2.dot(v2))
    c2s = (v1 * -3).dot(v2 * 5) ** 2 / ((v1 * -3).dot(v1 * -3) * (v2 * 5).dot(v2 * 5))
    prop = projectively_equal(v1, v2)
    in_range = 0 <= c2 <= 1
    ok = in_range and c2 == c2s and (c2 == 1) == prop
    return Outcome(ok, "" if ok else f"c^2 = {c2} (scaled {c2s}), proportional {prop}", {"c_squared": c2},
                   direction="only_if" if prop else "if")


def float_317(inst) -> FloatOutcome:
    from ...invariants import floating as f

    d = f.distance_317(inst["v1"].to_numpy(), inst["v2"].to_numpy())
    prop = projectively_equal(inst["v1"], inst["v2"])
    ok = 0.0 <= d <= 1.0 and (d < 1e-6 if prop else True)
    return FloatOutcome(ok, f"d = {d:.3g}")


# --- table (3.18) ---------------------------------------------------------------------------------------------------

@checks("hartley-mundy/table-3.18", Source("002", "§3:4.2", "table (3.18)"), "table",
        examples={"printed table": {"table": TABLE_3_18}})
def check_318(inst) -> Outcome:
    """Six-point invariants from images 1-2 against images 2-3: the diagonal entries are close to 0 (matches), the
    matrix is approximately symmetric, and the off-diagonal entries are not close to zero except the (2, 3) entry, which
    is still greater than the diagonal entries.

    With the criteria of the module docstring: no bad diagonal entry; max |T - T^T| <= 0.05; every
    off-diagonal entry other than (2, 3) and its mirror (3, 2) at least 0.2; (2, 3) above every diagonal entry."""
    T = table(inst["table"])
    n = len(T)
    bad = bad_diagonal(T)
    asym = max_asymmetry(T)
    near = sorted((i + 1, j + 1) for i in range(n) for j in range(n) if i != j and T[i][j] < FAR)
    above = T[1][2] > max(T[i][i] for i in range(n))
    ok = not bad and asym <= SYMMETRIC and near == [(2, 3), (3, 2)] and above
    return Outcome(ok, "" if ok else f"bad diagonal {bad}, asymmetry {float(asym):.4f}, off-diagonal entries below "
                   f"0.2 {near}, (2,3) above the diagonal {above}",
                   {"bad_diagonal": bad, "max_asymmetry": str(asym), "near_zero_off_diagonal": near})


# --- table (3.19) ---------------------------------------------------------------------------------------------------

def printed_319(inst) -> Outcome:
    """The only bad entry in this matrix is in the position (4, 4).

    As printed: the only bad entry of the table is (4, 4)."""
    bad = bad_diagonal(table(inst["table"]))
    ok = bad == [(4, 4)]
    T = table(inst["table"])
    return Outcome(ok, "" if ok else f"the bad diagonal entries are {bad}: (3,3) = {float(T[2][2])} exceeds "
                   f"(3,1) = {float(T[2][0])} and (4,3) = {float(T[3][2])}", {"bad_diagonal": bad})


@checks("hartley-mundy/table-3.19", Source("002", "§3:4.3", "table (3.19)"), "table",
        examples={"printed table": {"table": TABLE_3_19}},
        erratum=Erratum(
            corrected="As printed the table has two bad diagonal entries: (4, 4) = 0.890303 (explained by the three "
                      "coplanar lines) and (3, 3) = 0.229193, which exceeds (3, 1) = 0.0619738 and (4, 3) = 0.182331, "
                      "so S_3 would be matched with S_1; the text does not mention it (it cannot be resolved without "
                      "the original data).",
            errata_id="E93 seed 002 table (3.19)", kind="error", printed_check=printed_319,
            witness={"table": TABLE_3_19}))
def check_319(inst) -> Outcome:
    """Four-line invariants from images 1-2 against images 2-3: the only bad entry is (4, 4), caused by three coplanar
    lines (B, D, E), which make the invariant (0, 0, 0).

    The corrected statement on the printed table: exactly (3, 3) and (4, 4) are bad; the other four diagonal
    entries are matches."""
    bad = bad_diagonal(table(inst["table"]))
    ok = bad == [(3, 3), (4, 4)]
    return Outcome(ok, "" if ok else f"bad diagonal entries {bad}", {"bad_diagonal": bad})


def gen_coplanar(src) -> dict:
    ls = gi.patterned_lines(src, "coplanar-triple")
    return {"lines": ls}


@checks("hartley-mundy/section-3.4.3/three-coplanar-lines", Source("002", "§3:4.3", "text after table (3.19)"),
        "text claim", generate=gen_coplanar, default_instances=10, float_check=lambda inst: float_coplanar(inst))
def check_coplanar(inst) -> Outcome:
    """Four lines of which three are coplanar have the indeterminate invariant (0, 0, 0), so such instances must be
    detected and avoided.

    I = 0 exactly, and :func:`~exactchiral.invariants.four_lines.degeneracy` names the coplanar lines."""
    I = fl.invariant_vector(inst["lines"])
    reason = fl.degeneracy(inst["lines"])
    ok = I.is_zero() and reason is not None and "plane" in reason
    return Outcome(ok, "" if ok else f"I = {I}, reason {reason}", {"reason": reason})


def float_coplanar(inst) -> FloatOutcome:
    """In floats I is not exactly 0: its size relative to the product of the line norms is reported (the exact
    test is what detects the case)."""
    import numpy as np

    from ...invariants import floating as f

    L = [[p.to_numpy() for p in l] for l in inst["lines"]]
    I = f.invariant_vector(L)
    scale = np.prod([np.linalg.norm(p[0]) * np.linalg.norm(p[1]) for p in L]) ** 2
    rel = float(np.linalg.norm(I) / scale)
    return FloatOutcome(rel < 1e-12, f"|I| / scale = {rel:.2e}")




# --- the experiment, reproduced in distribution on synthetic data ----------------------------------------------------

#: the thresholds of the synthetic-experiment check (stated here, not tuned per run)
SYN = {"six_argmin": 0.9, "six_diag": 0.05, "six_off": 0.3, "six_asym": 0.1, "four_argmin": 0.8, "four_diag": 0.1,
       "coplanar_diag": 0.1}


def gen_synthetic(src) -> dict:
    return {"seed": src.integer(0, 2 ** 31 - 1), "trials": 15}


def synthetic_statistics(seed: int, trials: int) -> dict:
    """Statistics of ``trials`` synthetic experiments (:mod:`exactchiral.invariants.experiment`)."""
    import numpy as np

    from ...invariants import experiment as ex

    rng = np.random.default_rng(seed)
    T6s, T4s = zip(*(ex.tables(ex.trial(rng)) for _ in range(trials)))
    T6s, T4s = np.array(T6s), np.array(T4s)
    n = T6s.shape[1]
    off = ~np.eye(n, dtype=bool)
    skew = [k for k in range(n) if k != ex.COPLANAR_LINE_SET]
    d4 = np.median(np.array([np.diag(T) for T in T4s]), axis=0)
    return {
        "six_argmin": float(np.mean(np.argmin(T6s, axis=2) == np.arange(n))),
        "six_diag": float(np.median([np.diag(T) for T in T6s])),
        "six_off": float(np.median(T6s[:, off])),
        "six_asym": float(np.median(np.abs(T6s - np.transpose(T6s, (0, 2, 1)))[:, off])),
        "four_argmin": float(np.mean((np.argmin(T4s, axis=2) == np.arange(n))[:, skew])),
        "four_diag": float(np.median(d4[skew])),
        "coplanar_diag": float(d4[ex.COPLANAR_LINE_SET]),
        "coplanar_is_worst": bool(np.argmax(d4) == ex.COPLANAR_LINE_SET),
    }


@checks("hartley-mundy/section-3.4/synthetic-experiment",
        Source("002", "§3:4", "tables (3.18), (3.19), in "
           "distribution"),
        "table", generate=gen_synthetic, default_instances=2)
def check_synthetic(inst) -> Outcome:
    """Reproduced on synthetic data built to §3:4's description (two block houses, three views, F from the point
    matches): the six-point and four-line invariants from images 1-2 and 2-3 match (the diagonal of the (3.17) tables is
    close to 0 and the row minimum), discriminate between different sets (off-diagonal entries are not close to 0), the
    six-point table is approximately symmetric, and a set of four lines with three coplanar lines gives the bad entry
    (its invariant is indeterminate).

    Over 15 seeded trials: six points — the row minimum is on the diagonal in >= 90% of rows, the median
    diagonal entry <= 0.05, the median off-diagonal entry >= 0.3, the median asymmetry <= 0.1; four lines (the
    five sets without coplanar lines) — the row minimum on the diagonal in >= 80% of rows, median diagonal <= 0.1;
    the coplanar set — median diagonal entry >= 0.1 and the largest; exactly, that set's I is (0, 0, 0)."""
    from ...invariants import experiment as ex

    st = synthetic_statistics(inst["seed"], inst["trials"])
    V = [Vector([Fraction(x).limit_denominator(10) for x in v] + [1]) for v in ex.VERTICES]
    cop = [(V[ex.EDGES[n][0]], V[ex.EDGES[n][1]]) for n in ex.FOUR_LINE_SETS[ex.COPLANAR_LINE_SET]]
    exact_zero = fl.invariant_vector(cop).is_zero()
    fails = [k for k, lim in SYN.items() if (st[k] < lim if k in ("six_argmin", "six_off", "four_argmin",
                                                                   "coplanar_diag") else st[k] > lim)]
    ok = not fails and st["coplanar_is_worst"] and exact_zero
    return Outcome(ok, "" if ok else f"thresholds missed: {fails}; coplanar worst {st['coplanar_is_worst']}, exact "
                   f"I = 0 {exact_zero}; statistics {st}", {"statistics": st, "thresholds": SYN})
