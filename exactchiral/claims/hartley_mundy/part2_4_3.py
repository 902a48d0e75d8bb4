"""Seed 002 (Hartley & Mundy) Part II, §2:4.1 and §2:4.3, second part: the local minima (at most three; Figs. 2.6
and 2.7), the danger of iterative minimisation, t = oo, the Polynomial method's global minimum (with OpenCV's
correctMatches as float check), the degenerate configurations at the epipoles and the method's projective
invariance.  Instances and extraction notes: see :mod:`.part2_4`.

Errata: t = oo (E80), Fig. 2.6 (E81).
"""

from __future__ import annotations

from flint import fmpq, fmpq_poly

from ... import generate as gen
from ...estimation import triangulation as tri
from ...estimation import triangulation_float as tfl
from ...estimation.real_roots import RealRoot, enclose
from ...geometry import Camera
from ...numbers import Matrix, Vector, projectively_equal
from ...optional import optional_module
from ...tensors import fundamental_matrix
from ...tensors.epsilon import skew
from ..base import Erratum, FloatOutcome, Outcome, Source, checks

S2 = "§2:4.2"
S3 = "§2:4.3"
from .part2_4 import gen_rays, _ray_system, gen_normal_form, _params, gen_rigid
from ._part2_4_common import (CORRESPONDENCE_KINDS, F_with_epipoles, S2, S3, _correction, _finite_image, _src, _two_cameras, gen_correspondence)


# =================================================================================================================
# local minima: at most three; Figs. 2.6 and 2.7
# =================================================================================================================

def _count(land) -> tuple:
    return len(land.minima), len(land.maxima)


def _cost_instance(inst) -> tri.CostFunction:
    if "normal_form" in inst:
        return tri.special_cost(*inst["normal_form"])
    return tri.cost_function(tri.epipolar_pencil(inst["F"]), inst["u1"], inst["u2"])


def _three_minima_example() -> dict:
    """A cost with three local minima: the printed structure with (a, b, c, d) = (2, 3, 3, 4), f = f' = 1."""
    p = (2, 3, 3, 4, fmpq(1), fmpq(1))
    return {"F": tri.special_form(*p), "u1": Vector([0, 0, 1]), "u2": Vector([0, 0, 1]), "normal_form": p,
            "witness_of_three": True}


def _landscape_of(inst):
    if "_land" not in inst:
        inst["_land"] = tri.landscape(_cost_instance(inst))
    return inst["_land"]


def _not_constant(inst) -> bool:
    return not _landscape_of(inst).constant


@checks("hartley-mundy/section-2.4.3/at-most-three-minima", _src(S3, "Local Minima, first sentence"), "text claim",
        generate=gen_correspondence, default_instances=25, examples={"three minima": _three_minima_example},
        hypothesis=_not_constant)
def check_three_minima(inst) -> Outcome:
    """Since f(t) has degree 6, s(t) has at most 6 real critical points, hence at most three minima (and three maxima);
    three minima do occur.

    Over the projective line (t = oo included, poles counted as maxima) the number of local minima is <= 3
    and equals the number of maxima (they alternate around the circle); on the example with three minima it is
    exactly 3.  (A constant s, e.g. both points at the epipoles, has no strict extrema: outside the hypothesis.)"""
    land = _landscape_of(inst)
    nmin, nmax = _count(land)
    ok = 1 <= nmin <= 3 and nmin == nmax
    if inst.get("witness_of_three"):
        ok = ok and nmin == 3
    return Outcome(ok, "" if ok else f"{nmin} minima, {nmax} maxima",
                   {"minima": nmin, "maxima": nmax, "kind": inst.get("kind"),
                    "t": [str(p.t) if p.is_infinity else [p.t.lo, p.t.hi] for p in land.minima]})


def _printed_cost(num2: tuple, den2a: tuple) -> tri.CostFunction:
    """t^2/(1 + t^2) + (p t + q)^2 / ((r t + s)^2 + (p t + q)^2) from the printed coefficients."""
    t = fmpq_poly([0, 1])
    n = tri._lin(num2[1], num2[0])
    m = tri._lin(den2a[1], den2a[0])
    return tri.CostFunction(t * t, fmpq_poly([1, 0, 1]), n * n, m * m + n * n)


FIG_2_6 = {"F_printed": Matrix([[3, -4, -3], [-2, 3, 2], [-3, 4, 3]]), "params": (3, 2, 4, 3, fmpq(1), fmpq(1)),
           # s(t) = t^2/(1+t^2) + (4t+3)^2/((3t+2)^2 + (4t+3)^2), as printed
           "s_printed": ((4, 3), (3, 2))}


def _fig26_instance() -> dict:
    return dict(FIG_2_6)


def _fig_2_6_printed(inst) -> Outcome:
    """Setting f = f' = 1 and F = [[3, -4, -3], [-2, 3, 2], [-3, 4, 3]] gives a function s(t) = t^2/(1+t^2) +
    (4t+3)^2/((3t+2)^2 + (4t+3)^2) with graph as shown in Fig 2.6. The three minima are clearly shown. (Figure 2.6:
    Example of a cost function with three minima.)

    As printed: the function of Fig. 2.6 has three local minima."""
    land = tri.landscape(tri.special_cost(*inst["params"]))
    n = land.local_minima
    return Outcome(n == 3, f"the printed s(t) has {n} local minima over the projective line", {"local_minima": n})


def _fig_2_6_evidence() -> Outcome:
    """The corrected example (a, b, c, d) = (2, 3, 3, 4), f = f' = 1 has three minima (two of them tied: the
    global minimum is attained twice, proved by the exact comparison)."""
    ex = _three_minima_example()
    land = tri.landscape(tri.special_cost(*ex["normal_form"]))
    gm = tri.global_minimum(land)
    ok = land.local_minima == 3 and len(gm.minimizers) == 2
    return Outcome(ok, "(a, b, c, d) = (2, 3, 3, 4) gives 3 minima, the global one attained twice" if ok else
                   "the corrected example does not have three minima",
                   {"local_minima": land.local_minima, "global_minimizers": len(gm.minimizers),
                    "minimum_cost": gm.cost})


@checks("hartley-mundy/figure-2.6", _src(S3, "Fig. 2.6 and the text before it"), "figure",
        examples={"printed": _fig26_instance},
        erratum=Erratum(corrected="This s(t) has two local minima (t ~ -0.74885, s ~ 0.35964; t ~ 0.032634, s ~ "
                                  "0.69115) and two maxima; t = oo is not critical.  Three minima occur, e.g., for "
                                  "(a, b, c, d) = (2, 3, 3, 4), F = [[4, -3, -4], [-3, 2, 3], [-4, 3, 4]], f = f' = "
                                  "1: minima at t = -2 (s = 8/5) and at two irrational t with the same cost s ~ "
                                  "0.63962.",
                        errata_id="E81 seed 002 §2:4.3 Fig. 2.6", kind="error", printed_check=_fig_2_6_printed,
                        witness=_fig26_instance, evidence=_fig_2_6_evidence))
def check_figure_2_6(inst) -> Outcome:
    """With f = f' = 1 and F = [[3, -4, -3], [-2, 3, 2], [-3, 4, 3]], s(t) = t^2/(1+t^2) + (4t+3)^2/((3t+2)^2 +
    (4t+3)^2) has exactly two local minima over the projective line (at t ~ -0.7488, the global minimum s ~ 0.35964, and
    at t ~ 0.03263, s ~ 0.69115), not three.

    The printed F is the special form of (a, b, c, d) = (3, 2, 4, 3) with f = f' = 1 and the printed s(t) is
    its (2.24); the exact landscape has two minima, two maxima, oo not critical, the global minimum at the left
    minimum."""
    p = inst["params"]
    ok = inst["F_printed"] == tri.special_form(*p)
    cost = tri.special_cost(*p)
    pc = _printed_cost(*inst["s_printed"])
    ok = ok and (cost.N1, cost.D1, cost.N2, cost.D2) == (pc.N1, pc.D1, pc.N2, pc.D2)
    land = tri.landscape(cost)
    gm = tri.global_minimum(land)
    ok = ok and land.local_minima == 2 and len(land.maxima) == 2 and not any(q.is_infinity for q in land.points)
    ok = ok and gm.t is land.minima[0].t and len(gm.minimizers) == 1
    return Outcome(ok, "" if ok else "Fig. 2.6's function is not as corrected",
                   {"kinds": [q.kind for q in land.points], "t": [float(q.t) for q in land.points],
                    "minimum": gm.cost})


FIG_2_7 = {"F_printed": Matrix([[0, -1, 0], [1, 2, -1], [0, 1, 0]]), "params": (2, -1, 1, 0, fmpq(1), fmpq(1)),
           # s(t) = t^2/(t^2 + 1) + t^2/(t^2 + (2t - 1)^2), as printed
           "s_printed": ((1, 0), (2, -1))}


@checks("hartley-mundy/figure-2.7", _src(S3, "Fig. 2.7 and the text before it"), "figure",
        examples={"printed": lambda: dict(FIG_2_7)})
def check_figure_2_7(inst) -> Outcome:
    """With f = f' = 1 and F = [[0, -1, 0], [1, 2, -1], [0, 1, 0]], s(t) = t^2/(t^2+1) + t^2/(t^2 + (2t-1)^2); u'^T F u
    = 0 (a perfect match); s has the absolute minimum at t = 0 and a second local minimum at t = 1, so two minima.

    The printed F is the special form of (2, -1, 1, 0), f = f' = 1; the printed s(t) is its (2.24); u = u' = 0
    satisfy u'^T F u = F_33 = 0; exactly two local minima, at the rational roots t = 0 (s = 0, the global
    minimum) and t = 1 (s = 1)."""
    p = inst["params"]
    ok = inst["F_printed"] == tri.special_form(*p)
    cost = tri.special_cost(*p)
    pc = _printed_cost(*inst["s_printed"])
    ok = ok and (cost.N1, cost.D1, cost.N2, cost.D2) == (pc.N1, pc.D1, pc.N2, pc.D2)
    o = Vector([0, 0, 1])
    ok = ok and o.dot(inst["F_printed"] @ o) == 0
    land = tri.landscape(cost)
    mins = land.minima
    ok = ok and len(mins) == 2 and all(not m.is_infinity and m.t.is_rational for m in mins)
    if ok:
        ok = [m.t.value for m in mins] == [0, 1] and cost.value(0) == 0 and cost.value(1) == 1
        gm = tri.global_minimum(land)
        ok = ok and len(gm.minimizers) == 1 and gm.t.value == 0
    return Outcome(ok, "" if ok else "Fig. 2.7's function is not as printed",
                   {"minima_t": [m.t.value if not m.is_infinity and m.t.is_rational else str(m.t) for m in mins]})


# --- the danger of iterative minimisation ----------------------------------------------------------------------

def gen_trap(src) -> dict:
    kind = src.choice(("normal-form", "normal-form", "perfect-match", "cameras-exact", "random", "cameras-noisy"))
    return gen_correspondence(src, kind)


def _trap(inst):
    """(cost, landscape, global minimum, a finite non-global local minimum, its two neighbours) or None."""
    if "_trap" not in inst:
        inst["_trap"] = _find_trap(inst)
    return inst["_trap"]


def _find_trap(inst):
    cost = _cost_instance(inst)
    land = tri.landscape(cost)
    if land.constant or land.local_minima < 2:
        return None
    gm = tri.global_minimum(land)
    glob = {id(m) for m in gm.minimizers}
    pts = land.points
    for k, p in enumerate(pts):
        if p.kind != "min" or p.is_infinity or id(p) in glob:
            continue
        left, right = pts[k - 1], pts[(k + 1) % len(pts)]
        return cost, land, gm, p, left, right
    return None


def _trap_hypothesis(inst) -> bool:
    return _trap(inst) is not None


def _max_cost(cost, q, bits=128):
    if q.kind == "pole":
        return None
    if q.is_infinity:
        return cost.value(tri.INF)
    return enclose(cost.numerator, cost.denominator, q.t, bits)[0]


def _start_point(inst) -> tuple:
    """A rational t0 beside the local minimum, inside its basin: between the minimum and its right neighbour
    (left when the right one is oo or a wrap-around), with s(t0) below both neighbouring maxima."""
    cost, land, gm, p, left, right = _trap(inst)
    r = p.t
    lows = [v for v in (_max_cost(cost, left), _max_cost(cost, right)) if v is not None]
    bound = min(lows) if lows else None
    # to the right of the minimum: up to the next finite critical point, or (none: oo or wrap-around) any gap
    gap = right.t.lo - r.hi if not right.is_infinity and right.t.lo > r.hi else fmpq(1)
    for k in range(6, 200):  # 1/64 of the way to the next critical point, or nearer
        t0 = r.hi + gap / 2 ** k
        v = cost.value(t0)
        if v is not None and (bound is None or v < bound):
            return t0, v, bound, cost, land, gm, p
    raise RuntimeError("no start point found in the basin")


@checks("hartley-mundy/section-2.4.3/local-minimum-trap", _src(S3, "Local Minima, last paragraph"), "text claim",
        generate=gen_trap, default_instances=12, hypothesis=_trap_hypothesis,
        examples={"figure 2.7": lambda: {"F": FIG_2_7["F_printed"], "u1": Vector([0, 0, 1]),
                                         "u2": Vector([0, 0, 1]), "normal_form": FIG_2_7["params"]}},
        float_check=lambda inst: float_trap(inst))
def check_local_minimum_trap(inst) -> Outcome:
    """An algorithm that minimises (2.22) (equivalently (2.23)) by an iterative search from an arbitrary initial point
    is in danger of finding a local minimum, even in the case of perfect point matches.

    For a local minimum that is not global, a rational start t0 is constructed with s(t0) below both
    neighbouring maxima (poles count as +oo) and no critical point between t0 and the minimum: the component of
    {s <= s(t0)} containing t0 then holds only that minimum, so a descent from t0 ends there, at a cost strictly
    above the global minimum (exact)."""
    t0, v, bound, cost, land, gm, p = _start_point(inst)
    lo_min = enclose(cost.numerator, cost.denominator, p.t, 128)[0]
    ok = lo_min > gm.cost[1] and (bound is None or v < bound)
    between = [q for q in land.points if not q.is_infinity and q is not p
               and min(t0, p.t.lo) <= q.t.hi and q.t.lo <= max(t0, p.t.hi)]
    ok = ok and not between
    return Outcome(ok, "" if ok else "the start point is not in the local minimum's basin",
                   {"t0": t0, "s_t0": v, "local_min_t": [p.t.lo, p.t.hi], "global_min": gm.cost,
                    "perfect_match": gm.cost == (0, 0), "kind": inst.get("kind")})


def float_trap(inst):
    """scipy.optimize.least_squares on the two signed distances, started at t0: it converges to the local
    minimum (agree) rather than to the global one."""
    if _trap(inst) is None:
        return None
    opt = optional_module("scipy.optimize")
    if opt is None:
        return FloatOutcome.skipped_for("scipy")
    import numpy as np

    t0, v, bound, cost, land, gm, p = _start_point(inst)
    def coeffs(P):
        return np.array([float(c) for c in P.coeffs()] + [0.0] * 3)[:3]

    def linear(N):  # N = (n0 + n1 t)^2
        n1 = np.sqrt(N[2])
        return (N[1] / (2 * n1), n1) if n1 > 0 else (np.sqrt(N[0]), 0.0)

    terms = [(linear(coeffs(N)), coeffs(D)) for N, D in ((cost.N1, cost.D1), (cost.N2, cost.D2))]

    def residuals(x):
        t = x[0]
        return np.array([(n0 + n1 * t) / np.sqrt(D[0] + D[1] * t + D[2] * t * t) for (n0, n1), D in terms])

    res = opt.least_squares(residuals, x0=[float(t0)], method="trf", xtol=1e-14, ftol=1e-14, gtol=1e-14)
    tf = float(res.x[0])
    target = float(p.t)
    agree = abs(tf - target) <= 1e-5 * max(1.0, abs(target))  # a flat minimum: t is found to ~sqrt(eps)
    return FloatOutcome(agree, f"least_squares from t0 = {float(t0)!r} ended at {tf!r}; local minimum {target!r}, "
                               f"global minimum cost {float(gm.cost[0])!r}")


# =================================================================================================================
# t = oo
# =================================================================================================================

def _printed_line_at_infinity(inst) -> Outcome:
    """One should also check the asymptotic value of s(t) as t -> oo to see if the minimum distance occurs when t = oo,
    corresponding to an epipolar line -fu = 1 in the first image.

    As printed: t = oo corresponds to the epipolar line -f u = 1, i.e. the line vector (-f, 0, -1)."""
    a, b, c, d, f, fp = _params(inst)
    printed = Vector([-f, 0, -1])
    lam_inf = Vector([f, 0, -1])
    e = Vector([1, 0, f])
    ok = projectively_equal(printed, lam_inf)
    return Outcome(ok, f"-f u = 1 is (-f, 0, -1); lambda(oo) = (f, 0, -1); the printed line "
                       f"{'passes' if printed.dot(e) == 0 else 'does not pass'} through the epipole (1, 0, f) "
                       f"(f = {f})", {"printed_line": printed, "lambda_infinity": lam_inf, "through_epipole":
                                      printed.dot(e) == 0})


def _has_f(inst) -> bool:
    return inst["f"] != 0


@checks("hartley-mundy/section-2.4.3/t-infinity", _src(S3, "after (2.26)"), "text claim", generate=gen_normal_form,
        default_instances=15, hypothesis=_has_f,
        erratum=Erratum(
            corrected="... corresponding to the epipolar line f u = 1 (the line through the epipole (1/f, 0) parallel "
                      "to the v axis), the limit of lambda(t) = (tf, 1, -t).",
            errata_id="E80 seed 002 §2:4.3", kind="typo", printed_check=_printed_line_at_infinity,
            witness=lambda: {"abcd": (3, 2, 4, 3), "f": fmpq(1), "fp": fmpq(1), "t": fmpq(0)}))
def check_t_infinity(inst) -> Outcome:
    """One must also check s at t = oo, which corresponds to the epipolar line f u = 1 of the first image (lambda(t)/t
    -> (f, 0, -1)); its partner is (-f'c, a, c) and s(oo) = 1/f^2 + c^2/(a^2 + f'^2 c^2).

    lambda(t) = t (f, 0, -1) + (0, 1, 0), so lambda(oo) = (f, 0, -1), through (1, 0, f); F (0, 1, 0)^T =
    (-f'c, a, c) = lambda'(oo); s(oo) (the limit of (2.24)) equals the printed asymptote and the cost of that pair
    of lines computed geometrically (feet of the perpendiculars from the origin)."""
    a, b, c, d, f, fp = p = _params(inst)
    e = Vector([1, 0, f])
    # lambda(t) = (0, t, 1) x e = (0, 0, 1) x e + t (0, 1, 0) x e: its direction as t -> oo is (0, 1, 0) x e
    lam_inf = Vector([0, 1, 0]).cross(e)
    ok = Vector([0, 0, 1]).cross(e) + lam_inf * 7 == Vector([0, 7, 1]).cross(e)
    ok = ok and lam_inf == Vector([f, 0, -1]) and lam_inf.dot(e) == 0
    S = tri.special_form(*p)
    lam2 = S @ Vector([0, 1, 0])
    ok = ok and lam2 == Vector([-fp * c, a, c])
    v = tri.special_cost(*p).value(tri.INF)
    ok = ok and v == tri.special_cost_at_infinity(*p)
    if lam2[0] ** 2 + lam2[1] ** 2 != 0:
        o = Vector([0, 0, 1])
        geo = sum((x * x for x in tri._foot_exact(lam_inf, o)), fmpq(0)) + \
            sum((x * x for x in tri._foot_exact(lam2, o)), fmpq(0))
        ok = ok and v == geo
    else:
        ok = ok and v is None
    return Outcome(ok, "" if ok else "t = oo is not as corrected", {"s_infinity": v, "lambda_infinity": lam_inf})


# =================================================================================================================
# the Polynomial method finds the global minimum
# =================================================================================================================

def _all_candidates(cost, land) -> list:
    """Enclosures of s at every real root of g that is not a pole, and at oo when finite."""
    out = []
    for q in land.points:
        if q.kind == "pole":
            continue
        if q.is_infinity:
            v = cost.value(tri.INF)
            out.append((v, v))
        else:
            out.append(enclose(cost.numerator, cost.denominator, q.t, 128))
    return out


def float_opencv(inst):
    """OpenCV ``correctMatches`` (the same method in floating point): its cost, read exactly, within 1e-9 relative
    of the certified minimum."""
    if optional_module("cv2") is None:
        return FloatOutcome.skipped_for("cv2")
    oc = _correction(inst)
    u1, u2 = inst["u1"].to_numpy()[:2], inst["u2"].to_numpy()[:2]
    try:
        c1, c2 = tfl.opencv_correct_matches(inst["F"].to_numpy(), [u1], [u2])
    except Exception as exc:  # cv2.error: OpenCV's solvePoly refuses a sextic whose leading coefficient is ~0
        return FloatOutcome(False, f"OpenCV raised {type(exc).__name__}: {str(exc).strip().splitlines()[-1]} "
                                   f"({inst.get('kind')})")
    from ...numbers import to_rational

    import numpy as np

    if not (np.all(np.isfinite(c1)) and np.all(np.isfinite(c2))):
        return FloatOutcome(False, f"OpenCV returned non-finite points ({inst.get('kind')})")
    got = sum(((to_rational(float(a)) - to_rational(float(b))) ** 2
               for a, b in zip(list(c1[0]) + list(c2[0]), list(u1) + list(u2))), fmpq(0))
    lo = oc.cost[0]
    agree = got - lo <= fmpq(1, 10 ** 9) * max(lo, fmpq(1, 10 ** 12))
    return FloatOutcome(bool(agree), f"OpenCV cost {float(got)!r}, certified {float(lo)!r} ({inst.get('kind')})")


@checks("hartley-mundy/section-2.4.3/polynomial-method", _src(S3, "after (2.26)"), "algorithm",
        generate=gen_correspondence, default_instances=20, float_check=float_opencv)
def check_polynomial_method(inst) -> Outcome:
    """The absolute minimum of s(t) is found by evaluating s at the real roots of (2.26) and at t = oo; equivalently
    (more simply) at the real part of every root, real or complex, and at t = oo.

    The certified global minimum (from the classified local minima only) is the least of the enclosures of s
    at all real roots of g and at oo; s at the real part of each complex root (Arb enclosure) is not below it;
    s on a rational grid (and at oo) is not below it; and the global minimum is attained at a local minimum."""
    from flint import fmpz_poly

    from ...estimation.real_roots import _horner_arb, working_precision

    oc = _correction(inst)
    if oc.landscape.constant:
        v = oc.cost_function.value(0)
        ok = oc.cost == (v, v) and all(oc.cost_function.value(fmpq(k, 3)) in (v, None) for k in range(-9, 10))
        return Outcome(ok, "", {"constant": v, "kind": inst.get("kind")})
    cost, land = oc.cost_function, oc.landscape
    cands = _all_candidates(cost, land)
    lo, hi = oc.cost
    ok = min(c[0] for c in cands) <= hi and all(c[1] >= lo for c in cands)
    gi = fmpz_poly(land.g.numer())
    num, den = cost.numerator, cost.denominator
    with working_precision(128):
        for z, _ in gi.complex_roots():
            d = _horner_arb(den, z.real)
            if d.contains(0):
                continue
            ok = ok and not (_horner_arb(num, z.real) / d < lo)
    for k in range(-40, 41):
        v = cost.value(fmpq(k, 5))
        ok = ok and (v is None or v >= lo)
    vinf = cost.value(tri.INF)
    ok = ok and (vinf is None or vinf >= lo)
    ok = ok and all(m.kind == "min" for m in oc.minimum.minimizers)
    return Outcome(ok, "" if ok else "a candidate is below the certified minimum",
                   {"cost": oc.cost, "candidates": len(cands), "kind": inst.get("kind")})


# =================================================================================================================
# degenerate configurations: image points at the epipoles
# =================================================================================================================

def gen_degenerate(src) -> dict:
    while True:
        P1, P2 = _two_cameras(src)
        e1, e2 = P1.matrix @ P2.cramer_center, P2.matrix @ P1.cramer_center
        if e1[2] == 0 or e2[2] == 0:
            continue
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1])
        a, b = _finite_image(P1, X), _finite_image(P2, X)
        if a is None or b is None:
            continue
        mode = src.choice(("both", "first", "second"))
        u1 = e1 / e1[2] if mode in ("both", "first") else a
        u2 = e2 / e2[2] if mode in ("both", "second") else b
        if mode != "both" and (u1 == e1 / e1[2]) and (u2 == e2 / e2[2]):
            continue
        return {"P1": P1, "P2": P2, "u1": u1, "u2": u2, "mode": mode}


@checks("hartley-mundy/section-2.4.3/degenerate-epipoles", _src(S3, "Details of Minimization, first paragraph"),
        "text claim", generate=gen_degenerate, default_instances=15)
def check_degenerate_epipoles(inst) -> Outcome:
    """If both image points are the epipoles, the space point lies on the line joining the camera centres and cannot be
    determined; if only one is at an epipole, the space point is the other camera centre.

    The points X with P X ~ u and P' X ~ u' (X may be a centre, where P X = 0) are the null space of
    [[u]_x P; [u']_x P']: for both at the epipoles it is the span of the two Cramer centres (the baseline); for u
    at the epipole of image 1 it is spanned by the centre of the second camera (and conversely).  The certified
    optimum then has cost 0, and the triangulated point is that centre (or undetermined)."""
    P1, P2, u1, u2, mode = inst["P1"], inst["P2"], inst["u1"], inst["u2"], inst["mode"]
    A = Matrix(_ray_system(P1, u1).rows() + _ray_system(P2, u2).rows())
    ns = A.nullspace()
    c1, c2 = P1.cramer_center, P2.cramer_center
    if mode == "both":
        ok = len(ns) == 2 and Matrix.from_rows(ns + [c1]).rank() == 2 and Matrix.from_rows(ns + [c2]).rank() == 2
    else:
        other = c2 if mode == "first" else c1
        ok = len(ns) == 1 and projectively_equal(ns[0], other)
    F = fundamental_matrix(P1, P2)
    oc = tri.optimal_correction(F, u1, u2)
    ok = ok and oc.cost == (0, 0)
    tp = tri.triangulated_point(P1, P2, oc)
    if mode == "both":
        ok = ok and tp.point is None and oc.degenerate == "both points at the epipoles"
    else:
        other = c2 if mode == "first" else c1
        ok = ok and tp.exact and projectively_equal(Vector([x for x, _ in tp.point]), other)
        own = 1 if mode == "first" else 0  # the camera whose centre the point is: its chirality is undefined
        ok = ok and tp.in_front[own] is None
    return Outcome(ok, "" if ok else f"degenerate configuration '{mode}' not as stated",
                   {"mode": mode, "null_space_dimension": len(ns), "degenerate": oc.degenerate})


# =================================================================================================================
# §2:4.1 transformational invariance of the Polynomial method
# =================================================================================================================

def gen_invariance(src) -> dict:
    inst = gen_correspondence(src, src.choice(("cameras-noisy", "cameras-exact")))
    inst["H"] = gen.homography(src, height=4, det_sign=src.choice((1, -1)))
    return inst


@checks("hartley-mundy/section-2.4.1/polynomial-method-invariant",
        _src("§2:4.1, §2:4 intro",
            "transformational invariance"),
        "text claim", generate=gen_invariance, default_instances=12)
def check_invariance(inst) -> Outcome:
    """The Polynomial method is invariant under projective transformations: tau(u, u', P, P') = H^{-1} tau(u, u', P
    H^{-1}, P' H^{-1}), so it is equally valid for affine and projective reconstruction.

    F(P H^{-1}, P' H^{-1}) is a multiple of F(P, P'), so the pencil and s(t) are the same and so is the
    optimum t; the triangulation polynomials satisfy X_H(t) ~ H X(t) identically (every 2x2 minor of
    [X_H(t), H X(t)] is the zero polynomial), so the triangulated points correspond for every t, the optimum
    included (exact)."""
    (P1, P2), H = inst["cameras"], inst["H"]
    Q1, Q2 = P1.transformed(H), P2.transformed(H)
    F, FH = fundamental_matrix(P1, P2), fundamental_matrix(Q1, Q2)
    ok = projectively_equal(F.entries(), FH.entries())
    pen, penH = tri.epipolar_pencil(F), tri.epipolar_pencil(FH)
    u1, u2 = tri.image_point(inst["u1"]), tri.image_point(inst["u2"])
    c, cH = tri.cost_function(pen, u1, u2), tri.cost_function(penH, u1, u2)
    ok = ok and (c.N1 * cH.D1 - c.D1 * cH.N1).is_zero() and (c.N2 * cH.D2 - c.D2 * cH.N2).is_zero()
    X = tri.triangulation_polynomials(P1, P2, pen, u1, u2)
    XH = tri.triangulation_polynomials(Q1, Q2, penH, u1, u2)
    HX = [sum((X[j] * H[i, j] for j in range(4)), fmpq_poly([0])) for i in range(4)]
    ok = ok and all((XH[i] * HX[j] - XH[j] * HX[i]).is_zero() for i in range(4) for j in range(i + 1, 4))
    ok = ok and any(not p.is_zero() for p in X)
    oc = _correction(inst)
    tp = tri.triangulated_point(P1, P2, oc)
    return Outcome(ok, "" if ok else "the Polynomial method is not invariant on this instance",
                   {"t": oc.t_interval, "cost": oc.cost, "point_exact": tp.exact})


__all__ = ["gen_correspondence", "CORRESPONDENCE_KINDS", "F_with_epipoles", "gen_rays", "gen_normal_form",
           "gen_rigid", "gen_trap", "gen_degenerate", "gen_invariance"]
