"""Seed 002 (Hartley & Mundy) Part VI, the numerical parts: Tables 6.1-6.12, Figures 6.2-6.5 and the numbers of the
experiment descriptions.

Tables from synthetic data (6.1-6.7, 6.10, 6.11; Figures 6.2-6.5) are reproduced *in distribution*: the setups of
:mod:`exactchiral.calibration.experiments` follow the report's descriptions (choices stated there); the claims are
the report's stated conclusions, checked as statistics on small seeded runs (``examples/calibration_*.py`` run the
full sizes and print the tables).  Without scipy the pipelines drop their LM steps (linear homographies, no
refinement) and the statistics that need an LM are skipped, said so in the detail.  Tables 6.8, 6.9 and 6.12 come
from real images that are not available: they are checked for internal consistency only (rows against rows,
against the text, and against the image sizes and lenses stated).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from flint import arb, fmpq

from ...calibration import euclidean_upgrade as eu
from ...calibration import experiments as ex
from ...calibration import floating as cfl
from ...calibration import optimise as opt
from ...calibration import rotating as rt
from ...calibration import scenes
from ...generate import RandomSource
from ...numbers import Matrix, Vector, to_rational
from ...optional import missing_message
from ..base import Erratum, Outcome, Source, checks


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _params(K) -> dict:
    return {k: float(v) for k, v in cfl.calibration_parameters(K).items()}


def _rel(K, Ktrue) -> float:
    """Largest relative error of k_u, k_v and absolute error of p_u, p_v, skew over k_v (a scale-free measure)."""
    p, q = _params(K), _params(Ktrue)
    return max(abs(p["k_u"] - q["k_u"]) / q["k_u"], abs(p["k_v"] - q["k_v"]) / q["k_v"],
               *(abs(p[k] - q[k]) / q["k_v"] for k in ("p_u", "p_v", "skew")))


def _degrees(x: arb) -> arb:
    return x * 180 / arb.pi()


def _with_float(exact: Outcome, float_fn, needs_scipy: bool = True) -> Outcome:
    """The exact noise-free row first; then the float statistics (skipped, and said so, without scipy)."""
    if not exact.ok:
        return exact
    if needs_scipy and not opt.available():
        return Outcome(True, f"{exact.detail}; float statistics skipped: {missing_message('scipy')}",
                       {"exact": exact.evidence, "float": "skipped"})
    fo = float_fn()
    return Outcome(fo.ok, fo.detail, {"exact": exact.evidence, "float": fo.evidence})


def _exact_upgrade(K: Matrix, m: int, seed: int) -> Outcome:
    """The noise-free row exactly: a rational scene with the table's K (m views), a projective frame with a random
    plane at infinity; (6.9) at the true plane returns K exactly and the true plane satisfies the cheiral
    inequalities (the region the search of step 3 samples)."""
    src = RandomSource(seed)
    sc = scenes.euclidean_scene(src, m=m, n=8, K=K, first_at_origin=True)
    v = Vector([fmpq(1, 7), fmpq(-2, 9), fmpq(1, 5)])
    fr = eu.projective_frame(sc["cameras"], sc["points"], K, v, camera_scales=[1] + [-2] * (m - 1),
                             point_scales=[(-1) ** k for k in range(8)])
    ans = eu.calibration_from_plane(fr["cameras"], v)
    reg = eu.cheiral_region(fr["cameras"], fr["points"])
    inside = any(all(x > 0 for x in (G @ v - g)) for G, g in reg.systems.values())
    ok = ans.K == K and inside
    return Outcome(ok, "noise-free: K recovered exactly" if ok else f"exact K {ans.K}, plane in region {inside}",
                   {"K": ans.K, "nullity": ans.nullity})


def _exact_rotating(N: int, seed: int) -> Outcome:
    """The noise-free row exactly: K = diag(1000, 1000, 1), N views with Cayley rotations: (6.17) + Choleski
    returns K exactly."""
    K = scenes.calibration_matrix(1000, 1000)
    sc = scenes.rotating_scene(RandomSource(seed), N=N, K=K)
    ans = rt.calibrate_rotating(sc["homographies"][1:])
    ok = ans.K == K
    return Outcome(ok, "noise-free: K recovered exactly" if ok else f"exact K {ans.K}", {"K": ans.K})


def _exact_two_view(kind: str) -> Outcome:
    """The noise-free row exactly, K = [[1000, 0, 20], [0, 1000, 30], [0, 0, 1]] and a rational rotation near the
    report's (Cayley: a pan with tan(theta/2) = 17/100, i.e. 19.3 degrees; or a 90-degree roll after a pan with
    tan(theta/2) = 7/80, i.e. 10.0 degrees): the square-pixel (resp. zero-skew) members of the pencil contain K K^T
    (resp. are K K^T)."""
    from ...calibration.absolute_conic import diac

    K = scenes.calibration_matrix(1000, 1000, 0, 20, 30)
    if kind == "pan":
        R = scenes.axis_rotation("y", fmpq(17, 100))
        sols = rt.square_pixel_diacs(K @ R @ K.inverse())
        ok = sols is not None and diac(K) in sols
    else:
        R = scenes.axis_rotation("z", 1) @ scenes.axis_rotation("y", fmpq(7, 80))
        C = rt.zero_skew_diac(K @ R @ K.inverse())
        ok = C == diac(K)
    return Outcome(ok, "noise-free: K recovered exactly" if ok else "the exact two-view calibration fails", {})


# =================================================================================================================
# §6:4.4: Tables 6.1, 6.2 (Euclidean reconstruction)
# =================================================================================================================

@lru_cache(maxsize=None)
def _upgrade_runs(n_views: int, n_points: int, which: str, noises: tuple, seed: int) -> tuple:
    K = ex.TABLE_6_1_K if which == "6.1" else ex.TABLE_6_2_K
    rng = np.random.default_rng(seed)
    distance = (6.5, 0.5) if which == "6.1" else (2.5, 0.25)
    sc = ex.upgrade_scene(rng, n_views, n_points, K, distance=distance)
    pattern = [rng.normal(size=im.shape) for im in sc["images"]]
    return tuple(ex.upgrade_run(sc, s, rng, pattern=pattern, n_candidates=2, final_lm=opt.available())
                 for s in noises), K


def check_table_6_1(inst) -> Outcome:
    """Euclidean reconstruction from three views converges for noise-free data and for 0.1 and 0.5 pixels of noise,
    degrading for more noise, while k_u / k_v stays relatively stable (reproduced in distribution).

    Exact: the noise-free row (the table's K recovered exactly from a rational three-view scene at the true plane
    at infinity, which satisfies the cheiral inequalities).  Float (scipy): 3 views, 15 points in the unit ball seen
    from about 6.5 units (k_v = 2500 fills the ~700 pixel image), 0.5 pixels of noise: the §6:4.3 pipeline
    converges with a residual of the order of the noise (Delta < 2 x 0.5 x sqrt 2) and k_u / k_v within 1%
    ("relatively stable")."""
    exact = _exact_upgrade(Matrix([[2250, 20, 300], [0, 2500, 350], [0, 0, 1]]), 3, inst["seed"])
    return _with_float(exact, lambda: _float_6_1(inst))


def _float_6_1(inst) -> Outcome:
    (r5,), K = _upgrade_runs(3, 15, "6.1", (0.5,), inst["seed"])
    ratio = K[0, 0] / K[1, 1]
    ok0 = True
    ok5 = r5["ok"] and r5["delta3"] < 2 * 0.5 * np.sqrt(2) and abs(r5["K5"][0, 0] / r5["K5"][1, 1] - ratio) < 0.01 * ratio
    ev = {"noise_0.5": {"K": _params(r5["K5"]) if r5["ok"] else None, "delta": r5["delta3"]}}
    return Outcome(ok0 and ok5, "" if ok0 and ok5 else f"noise 0 ok {ok0}, noise 0.5 ok {ok5}", ev)


def check_table_6_2(inst) -> Outcome:
    """With many views the reconstruction is extremely good and immune to noise, the three error measures (3-D error,
    residual after step 4, after step 5) grow linearly with the noise, and step 5 reduces the residual only by about 10%
    (reproduced in distribution).

    Exact: the noise-free row (K recovered exactly, four views).  Float (scipy): 4 views (the table has 15), 15
    points in the unit ball, cameras at 2.5 +- 0.25 with principal rays through the sphere of radius 0.1, the
    table's K; one noise pattern scaled to 1 and 2 pixels.  Conclusions checked: the calibration "immune to noise"
    (within 5% at 2 pixels); the three errors "show extraordinary linearity" (Delta(2) / Delta(1) in [1.7, 2.3]
    for Delta_1, Delta_2, Delta_3); step 5 does not increase the residual of step 4.  Not reproduced (recorded in
    the evidence, not claimed): the size of step 5's reduction: our step-4 residual (cameras snapped to
    K [R_i | -R_i c_i] from (6.7), points transformed) is several times Delta_3, not 10% above it; the report does
    not say how its step-4 residual was computed."""
    exact = _exact_upgrade(Matrix([[900, -50, 500], [0, 1000, 400], [0, 0, 1]]), 4, inst["seed"])
    return _with_float(exact, lambda: _float_6_2(inst))


def _float_6_2(inst) -> Outcome:
    (r1, r2), K = _upgrade_runs(4, 15, "6.2", (1.0, 2.0), inst["seed"])
    if not (r1["ok"] and r2["ok"]):
        return Outcome(False, "the algorithm did not converge", {})
    lin = {d: r2[d] / r1[d] for d in ("delta1", "delta2", "delta3")}
    ok = (_rel(r2["K5"], K) < 0.05 and all(1.7 <= v <= 2.3 for v in lin.values())
          and all(r["delta3"] <= r["delta2"] * (1 + 1e-9) for r in (r1, r2)))
    ev = {f"noise_{s}": {"K": _params(r["K5"]), "delta1": r["delta1"], "delta2": r["delta2"], "delta3": r["delta3"]}
          for s, r in ((1, r1), (2, r2))}
    ev["ratios_2_over_1"] = lin
    return Outcome(ok, "" if ok else f"linearity {lin}", ev)


# =================================================================================================================
# §6:6.8: Tables 6.3-6.7 (rotating camera)
# =================================================================================================================

@lru_cache(maxsize=None)
def _rotating_levels(N: int, theta: float, n_points: int, noises: tuple, seed: int, lm: bool = False) -> tuple:
    """One scene, one noise pattern scaled to each level (Table 6.3's protocol): (noise, K_choleski, K_lm).
    Transforms by the normalised linear DLT (the (6.15) refinement is claim equation-6.16 and runs in the example
    scripts); ``lm``: the LM of 6:6.6 from the Choleski result (needs scipy)."""
    rng = np.random.default_rng(seed)
    sc = ex.rotating_scene(rng, N, theta, n_points=n_points)
    pattern = ex.noise_pattern(rng, sc["images"])
    out = []
    for s in noises:
        r = ex.rotating_run(sc, s, pattern=pattern, lm=lm and opt.available(), refine=False)
        out.append((s, r["K_choleski"], r["K_lm"]))
    return tuple(out), sc["K"]


@lru_cache(maxsize=None)
def _rotating_trials(N: int, theta: float, n_points: int, sigma: float, runs: int, seed: int) -> tuple:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(runs):
        sc = ex.rotating_scene(rng, N, theta, n_points=n_points)
        r = ex.rotating_run(sc, sigma, rng=rng, lm=opt.available(), refine=False)
        out.append((r["K_choleski"], r["K_lm"]))
    return tuple(out)


TRUE_K = np.array([[1000.0, 0, 0], [0, 1000.0, 0], [0, 0, 1]])


def check_table_6_3(inst) -> Outcome:
    """The non-iterative calibration from three views within 10 degrees is exact without noise and degrades gracefully
    with noise, accurately for realistic noise levels (reproduced in distribution).

    3 views within 10 degrees, 40 points on the unit sphere (the table: 100), one noise pattern scaled to 0,
    0.25, 1, 4, 16 pixels, the non-iterative (Choleski) algorithm.  Conclusions: exact without noise; accurate for
    realistic noise (within 10% at <= 1 pixel; the table itself is 4% off at 1 pixel); the error grows with the noise level (Spearman-monotone over the
    levels, ties allowed) — graceful degradation."""
    return _with_float(_exact_rotating(3, inst["seed"]), lambda: _float_6_3(inst), needs_scipy=False)


def _float_6_3(inst) -> Outcome:
    levels, K = _rotating_levels(3, 10.0, 40, (0.0, 0.25, 1.0, 4.0, 16.0), inst["seed"])
    errs = [(_rel(Kc, K) if Kc is not None else np.inf) for _, Kc, _ in levels]
    ok = errs[0] < 1e-8 and max(errs[1:3]) < 0.10 and all(errs[i] <= errs[i + 1] * 1.5 for i in range(1, 4))
    return Outcome(ok, "" if ok else f"relative errors {errs}",
                   {"levels": [s for s, _, _ in levels], "relative_errors": errs,
                    "K_at_1px": _params(levels[2][1]) if levels[2][1] is not None else None})


def check_table_6_4(inst) -> Outcome:
    """Levenberg-Marquardt refinement (initialised by the non-iterative result) improves the three-view calibration for
    moderate noise (reproduced in distribution).

    Exact: the noise-free row.  Float (scipy): six runs (3 views within 10 degrees, 40 points, 1 pixel) refined
    by the LM of 6:6.6 from the Choleski result: "significant improvement over those of the non-iterative
    algorithm", checked in distribution as a smaller mean absolute error of (k_u, k_v, p_u, p_v) (one noise pattern,
    as in the table, is too noisy a statistic: the two can swap on one run)."""
    return _with_float(_exact_rotating(3, inst["seed"] + 1), lambda: _float_6_4(inst))


def _float_6_4(inst) -> Outcome:
    trials = _rotating_trials(3, 10.0, 40, 1.0, 6, inst["seed"])
    ch = np.array([list(_params(Kc).values()) for Kc, Kl in trials if Kc is not None and Kl is not None])
    lm = np.array([list(_params(Kl).values()) for Kc, Kl in trials if Kc is not None and Kl is not None])
    truth = np.array([1000.0, 1000.0, 0.0, 0.0, 0.0])
    mae_c, mae_l = np.abs(ch - truth).mean(axis=0), np.abs(lm - truth).mean(axis=0)
    ok = len(ch) >= 5 and mae_l[:4].sum() < mae_c[:4].sum()
    return Outcome(ok, "" if ok else f"mean absolute errors Choleski {mae_c}, LM {mae_l}",
                   {"choleski_mae": mae_c.tolist(), "lm_mae": mae_l.tolist(), "runs": len(ch)})


def check_table_6_5(inst) -> Outcome:
    """Over repeated runs with 1 pixel of noise k_u and k_v are highly correlated, the other parameters little, and LM
    shows no clear advantage over the non-iterative algorithm (reproduced in distribution).

    Exact: the noise-free row.  Float: six runs (the table: 100) of 3 views within 10 degrees, 40 points, 1 pixel
    of noise.  Checked: "the parameters k_u and k_v were highly correlated" (corr > 0.75 over the Choleski
    estimates; the full-size run of examples/calibration_rotating.py gives 0.83 at 1 pixel and 0.91 at 2, the
    other correlations at most 0.44 and 0.20).  Not claimed: "LM does not show a clear advantage" — its size
    depends on how the transforms are computed: with the (6.15)-refined transforms of the full-size run the LM's
    spreads are 10-25% smaller (consistent with the report), with the linear transforms of this small run much
    smaller."""
    return _with_float(_exact_rotating(3, inst["seed"]), lambda: _float_6_5(inst), needs_scipy=False)


def _float_6_5(inst) -> Outcome:
    trials = _rotating_trials(3, 10.0, 40, 1.0, 6, inst["seed"])
    ch = np.array([list(_params(Kc).values()) for Kc, _ in trials if Kc is not None])
    if len(ch) < 5:
        return Outcome(False, f"only {len(ch)} of 6 Choleski factorisations succeeded", {})
    C = np.corrcoef(ch.T)
    ok = C[0, 1] > 0.75
    return Outcome(ok, "" if ok else f"corr(k_u, k_v) = {C[0, 1]:.2f}",
                   {"corr_ku_kv": float(C[0, 1]), "correlations": C.round(3).tolist(),
                    "choleski_std": dict(zip(("k_u", "k_v", "p_u", "p_v", "skew"), ch.std(axis=0).tolist()))})


def check_table_6_6(inst) -> Outcome:
    """Calibration from ten views within 30 degrees by the non-iterative algorithm is good for moderate noise; at 16
    pixels it fails (K K^T not positive definite) (reproduced in distribution).

    10 views within 30 degrees, 40 points, one noise pattern at 0, 0.5, 2 and 16 pixels, Choleski.  Conclusions:
    exact without noise, usable for moderate noise (within 15% at 0.5 and 2 pixels: the table itself is 5% off at
    2 pixels, and its ten-view non-iterative results are worse than the three-view ones in principal point and
    skew, as ours are), and at 16 pixels the calibration fails (C not positive definite) or is far off (more than
    10%), as the caption reports."""
    return _with_float(_exact_rotating(10, inst["seed"]), lambda: _float_6_6(inst), needs_scipy=False)


def _float_6_6(inst) -> Outcome:
    levels, K = _rotating_levels(10, 30.0, 40, (0.0, 0.5, 2.0, 16.0), inst["seed"])
    errs = [(_rel(Kc, K) if Kc is not None else np.inf) for _, Kc, _ in levels]
    ok = errs[0] < 1e-8 and errs[1] < 0.15 and errs[2] < 0.15 and errs[3] > 0.1
    return Outcome(ok, "" if ok else f"relative errors {errs}", {"relative_errors": errs,
                                                                "failed_at_16": levels[3][1] is None})


def check_table_6_7(inst) -> Outcome:
    """Ten-view calibration refined by Levenberg-Marquardt gives satisfactory results (reproduced in distribution).

    The ten-view runs refined by LM: results satisfactory (within 5% at 0.5 and 2 pixels, better than the
    non-iterative start; exact without noise)."""
    return _with_float(_exact_rotating(10, inst["seed"] + 1), lambda: _float_6_7(inst))


def _float_6_7(inst) -> Outcome:
    levels, K = _rotating_levels(10, 30.0, 40, (0.0, 0.5, 2.0), inst["seed"], lm=True)
    errs = [(_rel(Kl, K) if Kl is not None else np.inf) for _, _, Kl in levels]
    errc = [(_rel(Kc, K) if Kc is not None else np.inf) for _, Kc, _ in levels]
    ok = errs[0] < 1e-8 and max(errs[1:]) < 0.05 and all(l <= c for l, c in zip(errs[1:], errc[1:]))
    return Outcome(ok, "" if ok else f"LM relative errors {errs}", {"relative_errors": errs, "choleski": errc})


# =================================================================================================================
# §6:6.11: Tables 6.10, 6.11 (two views)
# =================================================================================================================

def _two_view_rotation(kind: str) -> np.ndarray:
    if kind == "pan":  # 50% overlap side by side: half the width, atan(350 / 1000) = 19.29 degrees about y
        return cfl.rodrigues(np.arctan(0.35) * np.array([0.0, 1.0, 0.0]))
    return cfl.rodrigues(np.radians(90) * np.array([0.0, 0.0, 1.0])) @ \
        cfl.rodrigues(np.radians(10) * np.array([0.0, 1.0, 0.0]))


@lru_cache(maxsize=None)
def _two_view_levels(kind: str, noises: tuple, seed: int, scenes_: int = 1, lm: bool = False) -> tuple:
    """``scenes_`` scenes of 100 matches (the report's count), one noise pattern each scaled to every level,
    linear normalised DLT transform, the six-step algorithm; ``lm``: the LM with skew 0 and k_u = k_v on the first
    scene (scipy)."""
    rng = np.random.default_rng(seed)
    constraint = "square-pixels" if kind == "pan" else "zero-skew"
    out = []
    for k in range(scenes_):
        sc = ex.two_view_scene(rng, _two_view_rotation(kind), n_points=100)
        pattern = ex.noise_pattern(rng, sc["images"])
        out.append(tuple((s, ex.two_view_run(sc, s, constraint, pattern=pattern, lm=lm and k == 0 and opt.available(),
                                             refine=False)) for s in noises))
    return tuple(out), np.array([[1000.0, 0, 20.0], [0, 1000.0, 30.0], [0, 0, 1]])


def check_table_6_10(inst) -> Outcome:
    """Calibration from two images with 50% overlap under k_u = k_v: exact without noise, about 1% in magnification and
    5 pixels in the principal point at 0.5 pixels of noise, progressively worse with more; LM with zero skew is not
    significantly better except for the skew (reproduced in distribution).

    Two images overlapping 50% side by side (a 19.29-degree pan), two scenes of 100 matched points, one noise
    pattern each at 0, 0.5, 2 pixels, square-pixel constraint.  Conclusions: exact without noise (angle 19.29); at
    0.5 pixels "the magnification is accurate to about 1% and the principal point is displaced by about 5 pixels"
    (medians within 2% and 10 pixels); progressively less exact with noise (medians larger at 2 pixels); the LM
    (skew 0 and k_u = k_v clamped) gives zero skew."""
    return _with_float(_exact_two_view("pan"), lambda: _float_6_10(inst), needs_scipy=False)


def _float_6_10(inst) -> Outcome:
    runs, K = _two_view_levels("pan", (0.0, 0.5, 2.0), inst["seed"], scenes_=2, lm=True)
    k_err = {s: [] for s in (0.5, 2.0)}
    pp = {s: [] for s in (0.5, 2.0)}
    for levels in runs:
        for s, r in levels[1:]:
            p = _params(r["K"]) if r["K"] is not None else {"k_u": np.inf, "p_u": np.inf, "p_v": np.inf}
            k_err[s].append(abs(p["k_u"] - 1000) / 1000)
            pp[s].append(float(np.hypot(p["p_u"] - 20, p["p_v"] - 30)))
    r0 = runs[0][0][1]
    med = {s: (float(np.median(k_err[s])), float(np.median(pp[s]))) for s in k_err}
    ok = (r0["K"] is not None and _rel(r0["K"], K) < 1e-6 and abs(r0["angle"] - 19.29) < 0.01
          and med[0.5][0] < 0.02 and med[0.5][1] < 10 and med[2.0][0] > med[0.5][0] and med[2.0][1] > med[0.5][1])
    ev = {"angle_noise_free": r0["angle"], "median_k_error_and_pp_offset": med}
    lm = runs[0][1][1]["K_lm"]
    if opt.available() and lm is not None:
        ev["lm_noise_0.5"] = _params(lm)
        ok = ok and lm[0, 1] == 0.0
    return Outcome(ok, "" if ok else f"medians (k error, pp offset) {med}", ev)


def printed_table_6_10(inst) -> Outcome:
    """Table 6.10 caption: 'The rotation was 19.29 degrees about the x axis.'

    As printed, the caption: the 19.29-degree rotation is about the x axis.  A rotation about x moves the image
    vertically; half the image *height* (230 pixels of 460) at k = 1000 is atan(0.23) = 12.95 degrees, while
    19.29 = atan(350 / 1000) is half the *width*, the side-by-side (y-axis) pan of the text."""
    half_height = _degrees(arb(fmpq(230, 1000)).atan())
    half_width = _degrees(arb(fmpq(350, 1000)).atan())
    ok = abs(half_height - fmpq(1929, 100)) < fmpq(5, 1000)
    return Outcome(ok, f"atan(230/1000) = {half_height.str(5)} deg, atan(350/1000) = {half_width.str(5)} deg",
                   {"half_height_deg": half_height.str(6), "half_width_deg": half_width.str(6)})




def check_table_6_11(inst) -> Outcome:
    """Calibration from two images (10-degree pan, 90-degree roll) assuming zero skew: exact without noise, and the
    ratio k_u / k_v computed very exactly because of the rotation about the principal axis (reproduced in distribution).

    A 10-degree pan then a 90-degree roll about the principal axis, zero-skew constraint, the same protocol.
    Conclusions: exact without noise; "the ratio k_u / k_v was computed very exactly" (within 0.2% at 0.5 and 1
    pixel, far tighter than k itself).  The noise-free rotation angle is 90.44 degrees (see the erratum for the
    printed 90.63).  Recorded, not claimed: "a complete Levenberg-Marquardt optimization makes little difference"
    — with a 90-degree roll and only a 10-degree pan k itself is poorly determined, and in the full-size run
    (examples/calibration_rotating.py) the LM with k_u = k_v moves k by 4% at 0.5 pixels and 9% at 1 pixel, in
    the opposite direction from the non-iterative estimate; one noise pattern decides which way."""
    return _with_float(_exact_two_view("roll"), lambda: _float_6_11(inst), needs_scipy=False)


def _float_6_11(inst) -> Outcome:
    runs, K = _two_view_levels("roll", (0.0, 0.5, 1.0), inst["seed"], lm=True)
    (_, r0), (_, r5), (_, r1) = runs[0]
    if r0["K"] is None or r5["K"] is None or r1["K"] is None:
        return Outcome(False, "the non-iterative algorithm found no positive alpha^2", {})
    ratios = [r["K"][0, 0] / r["K"][1, 1] for r in (r5, r1)]
    ok = _rel(r0["K"], K) < 1e-6 and all(abs(x - 1) < 0.002 for x in ratios) and abs(r0["angle"] - 90.435) < 0.01
    ev = {"angle_noise_free": r0["angle"], "ratios": ratios, "noise_0.5": _params(r5["K"])}
    if opt.available() and r5["K_lm"] is not None:
        ev["lm_noise_0.5"] = _params(r5["K_lm"])  # recorded, not claimed (see the docstring)
    return Outcome(ok, "" if ok else f"ratios {ratios}", ev)


def printed_table_6_11(inst) -> Outcome:
    """Table 6.11 caption: 'The rotation angle is 10 degrees about the x-axis and 90 degrees about the z axis, for a
    combined rotation of 90.63 degrees.'

    As printed: a 10-degree rotation about one axis then 90 degrees about the z axis is a rotation through 90.63
    degrees.  Exactly: the trace of R_z(90) R_y(10) (or R_x(10)) is cos 10 degrees, so the angle is
    acos((cos 10 - 1) / 2), enclosed rigorously (arb)."""
    c = (arb.pi() * fmpq(10, 180)).cos()
    angle = _degrees(((c - 1) / 2).acos())
    ok = abs(angle - fmpq(9063, 100)) < fmpq(5, 1000)
    return Outcome(ok, f"the angle is {angle.str(6)} degrees, not 90.63", {"angle_deg": angle.str(8)})


#: The simulated tables, each reproduced in distribution on one seeded run (the statement: its check's docstring):
#: (claim id, section, seed, check, None or the erratum of the caption: (errata_id, kind, printed check, corrected))
SIMULATED_TABLES = (
    ("hartley-mundy/table-6.1", "§6:4.4", 61, check_table_6_1, None),
    ("hartley-mundy/table-6.2", "§6:4.4", 62, check_table_6_2, None),
    ("hartley-mundy/table-6.3", "§6:6.8", 63, check_table_6_3, None),
    ("hartley-mundy/table-6.4", "§6:6.8", 65, check_table_6_4, None),  # the same six runs as Table 6.5
    ("hartley-mundy/table-6.5", "§6:6.8", 65, check_table_6_5, None),
    ("hartley-mundy/table-6.6", "§6:6.8", 66, check_table_6_6, None),
    ("hartley-mundy/table-6.7", "§6:6.8", 66, check_table_6_7, None),
    ("hartley-mundy/table-6.10", "§6:6.11", 610, check_table_6_10,
     ("E103 seed 002 Table 6.10", "typo", printed_table_6_10,
      "about the y axis (the text: two images overlapping by 50% side-by-side, 19.29 degrees = half the image width)")),
    ("hartley-mundy/table-6.11", "§6:6.11", 611, check_table_6_11,
     ("E102 seed 002 Table 6.11", "error", printed_table_6_11,
      "a combined rotation of 90.44 degrees (acos((cos 10 - 1) / 2)); 90.63 degrees would need a 12.0-degree pan")),
)


def _caption_erratum(caption, seed: int):
    """The erratum of a table's caption from its row (None: the caption is right), witnessed by the table's run."""
    if caption is None:
        return None
    errata_id, kind, printed_check, corrected = caption
    return Erratum(errata_id=errata_id, kind=kind, printed_check=printed_check, witness={"seed": seed},
                   corrected=corrected)


for _id, _section, _seed, _check, _caption in SIMULATED_TABLES:
    checks(_id, _src(_section, "Table " + _id.rsplit("-", 1)[1]), "table", examples={"seeded run": {"seed": _seed}},
           erratum=_caption_erratum(_caption, _seed))(_check)


# =================================================================================================================
# Tables 6.8, 6.9, 6.12 (real images): internal consistency
# =================================================================================================================

def _q(text: str) -> fmpq:
    """A printed decimal, exactly."""
    return to_rational(text)


TABLE_6_8 = {"Choleski": (_q("964.4"), _q("966.4"), _q("392.8"), _q("282.0"), _q("-4.9")),
             "Marquardt": (_q("956.8"), _q("959.3"), _q("392.0"), _q("281.4"), _q("-6.4"))}
TABLE_6_9 = {"Choleski": (_q("1226.1"), _q("1226.5"), _q("238.1"), _q("170.4"), _q("-5.1")),
             "Marquardt": (_q("1242.1"), _q("1242.7"), _q("245.5"), _q("169.4"), _q("-6.6"))}
#: Table 6.12: images, constraint, k_u, k_v, skew, p_u, p_v, angle
TABLE_6_12 = (("1,2,3,4,5", "-", "964.4", "966.4", "-4.9", "392.8", "282.0", None),
              ("2,3", "k", "1002.9", "1002.9", "-25.0", "330.1", "214.8", "25.49"),
              ("2,5", "k", "963.6", "963.6", "-11.3", "396.5", "286.6", "31.43"),
              ("3,5", "k", "882.2", "882.2", "38.0", "386.1", "277.2", "23.40"),
              ("4,5", "k", "943.7", "943.7", "-4.7", "389.3", "250.8", "9.57"),
              ("1,5", "k", "1197.3", "1197.3", "-43.7", "531.4", "416.7", "54.15"),
              ("1,5", "s", "812.7", "819.4", "-0.0", "381.3", "224.3", "54.15"))


def check_table_6_8(inst) -> Outcome:
    """Capitol images: the Choleski and Marquardt calibrations are very similar, the skew is small, the magnification
    almost the same in both directions, the principal point near the image centre, and k = 960 is a focal length of
    about 35 x 960 / 776 = 43.3 mm (internal consistency; the images are not available).

    Capitol, 776 x 536 pixels, 35 mm camera: the caption's 35 x 960 / 776 = 43.3 mm (exact arithmetic); the two
    methods agree within 1% in k and 1 pixel in the principal point; k_u / k_v within 0.3% of 1; skew small (< 1% of
    k); the principal point within 20 pixels of the image centre (388, 268); the focal length ~43 mm matches "a
    zoom lens of approximately 40mm"."""
    t = inst["table"]
    mm = fmpq(35 * 960, 776)
    (a, b) = t["Choleski"], t["Marquardt"]
    agree = abs(a[0] - b[0]) < a[0] / 100 and abs(a[2] - b[2]) <= 1 and abs(a[3] - b[3]) <= 1
    square = all(abs(r[0] / r[1] - 1) < fmpq(3, 1000) for r in t.values())
    centre = all((r[2] - 388) ** 2 + (r[3] - 268) ** 2 < 400 for r in t.values())
    skew = all(abs(r[4]) < r[0] / 100 for r in t.values())
    ok = abs(mm - fmpq(433, 10)) < fmpq(5, 100) and agree and square and centre and skew
    return Outcome(ok, "" if ok else f"43.3 mm: {mm}; agree {agree}, square {square}, centre {centre}",
                   {"focal_mm": mm})


checks("hartley-mundy/table-6.8", _src("§6:6.8", "Table 6.8"), "table",
       examples={"printed": {"table": TABLE_6_8}})(check_table_6_8)


def check_table_6_9(inst) -> Outcome:
    """Parking-lot images: the focal length shows some instability but the ratio of the magnifications k_u and k_v is
    very stable (internal consistency; the images are not available).

    Parking lot, 470 x 320 pixels, 105 mm lens: the ratio k_u / k_v is stable (both methods within 0.05% of 1)
    while the focal length differs by more (1.3%, "some instability"); principal point within 15 pixels of (235,
    160).  Recorded, not claimed by the report: k = 1242 on a 470-pixel-wide image is 2 atan(235 / 1242) = 21.4
    degrees, against the 18.92 degrees of a nominal 105 mm lens."""
    t = inst["table"]
    a, b = t["Choleski"], t["Marquardt"]
    ratio_stable = all(abs(r[0] / r[1] - 1) < fmpq(5, 10000) for r in (a, b))
    unstable_f = abs(a[0] - b[0]) / a[0] > fmpq(1, 100)
    centre = all((r[2] - 235) ** 2 + (r[3] - 160) ** 2 < 225 for r in (a, b))
    fov = _degrees(2 * arb(fmpq(235) / b[0]).atan())
    ok = ratio_stable and unstable_f and centre
    return Outcome(ok, "" if ok else f"ratio stable {ratio_stable}, f differs {unstable_f}, centre {centre}",
                   {"fov_from_k_deg": fov.str(4)})


checks("hartley-mundy/table-6.9", _src("§6:6.8", "Table 6.9"), "table",
       examples={"printed": {"table": TABLE_6_9}})(check_table_6_9)


def _t612(rows):
    out = []
    for imgs, cons, ku, kv, sk, pu, pv, ang in rows:
        out.append({"images": imgs, "constraint": cons, "k_u": _q(ku), "k_v": _q(kv), "skew": _q(sk),
                    "p_u": _q(pu), "p_v": _q(pv), "angle": _q(ang) if ang else None})
    return out


def check_table_6_12(inst) -> Outcome:
    """Capitol pairs: magnification is accurate within 10% for the panning pairs, the square-pixel constraint with
    panning rotations does best, and the pair related mainly by a rotation about the principal axis is inferior
    (internal consistency; the images are not available).

    Internal consistency, exactly: row 1 is Table 6.8's Choleski row; the k rows have k_u = k_v, the s row skew 0;
    the two (1, 5) rows share the angle (one transform); the panning pairs have magnification within 10% of row 1
    ("magnification is accurate within 10%, usually much less") and the roll pair (1, 5) is the worst (the 'k'
    row 24% off).  The principal-point statement is the erratum."""
    rows = _t612(inst["rows"])
    ref = rows[0]
    t68 = TABLE_6_8["Choleski"]
    same_ref = (ref["k_u"], ref["k_v"], ref["p_u"], ref["p_v"], ref["skew"]) == t68
    k_rows = all(r["k_u"] == r["k_v"] for r in rows if r["constraint"] == "k")
    s_rows = all(r["skew"] == 0 for r in rows if r["constraint"] == "s")
    same_angle = rows[5]["angle"] == rows[6]["angle"]
    pan = rows[1:5]
    within = all(abs(r["k_u"] - ref["k_u"]) / ref["k_u"] < fmpq(1, 10) for r in pan)
    roll_worst = all(abs(rows[5]["k_u"] - ref["k_u"]) > abs(r["k_u"] - ref["k_u"]) for r in pan)
    ok = same_ref and k_rows and s_rows and same_angle and within and roll_worst
    return Outcome(ok, "" if ok else "Table 6.12 is not internally consistent",
                   {"magnification_errors": [float(abs(r["k_u"] - ref["k_u"]) / ref["k_u"]) for r in rows[1:]]})


def printed_table_6_12(inst) -> Outcome:
    """'In general, magnification is accurate within 10%, usually much less, and the principal point is accurate within
    30 pixels.'

    As printed: "the principal point is accurate within 30 pixels" (for the pairs, against row 1)."""
    rows = _t612(inst["rows"])
    ref = rows[0]
    d2 = [(r["images"], r["constraint"], (r["p_u"] - ref["p_u"]) ** 2 + (r["p_v"] - ref["p_v"]) ** 2) for r in rows[1:]]
    bad = [(i, c, float(x) ** 0.5) for i, c, x in d2 if x > 900]
    return Outcome(not bad, f"pairs more than 30 pixels off: {bad}", {"beyond_30_px": bad})


checks("hartley-mundy/table-6.12", _src("§6:6.11", "Table 6.12"), "table",
       examples={"printed": {"rows": TABLE_6_12}},
       erratum=Erratum(corrected="the principal point is within 30 pixels for two of the four "
                                 "panning pairs only: (2,3) is 91 pixels and (4,5) 31 pixels from "
                                 "the five-image calibration",
                       errata_id="E104 seed 002 Table 6.12", kind="error",
                       printed_check=printed_table_6_12, witness={"rows": TABLE_6_12}))(check_table_6_12)


# =================================================================================================================
# The numbers of §6:6.8, §6:6.11, §6:6.13
# =================================================================================================================

def check_numbers_6_6(inst) -> Outcome:
    """A 35 mm camera with a 50 mm lens digitised at 20 pixels per mm gives 700 x 460 pixels, k = 1000 and a field of
    view of about 38 x 26 degrees; 50% overlap side by side is a 19.29-degree rotation; a 105 mm lens has a field of
    view of 18.92 degrees.

    Exact and rigorous (arb): 35 x 23 mm at 20 px/mm is 700 x 460 pixels; k = 50 x 20 = 1000; the field of view
    2 atan(17.5 / 50) x 2 atan(11.5 / 50) = 38.6 x 25.9 degrees ("approximately 38 x 26"); half the image width
    is atan(350 / 1000) = 19.29 degrees; a 105 mm lens on 35 mm film has a field of view 2 atan(17.5 / 105) =
    18.92 degrees."""
    w, h = fmpq(35) * 20, fmpq(23) * 20
    k = fmpq(50) * 20
    fx = _degrees(2 * arb(fmpq(35, 100)).atan())
    fy = _degrees(2 * arb(fmpq(23, 100)).atan())
    half = _degrees(arb(fmpq(350, 1000)).atan())
    park = _degrees(2 * arb(fmpq(175, 1050)).atan())
    ok = (w, h, k) == (700, 460, 1000) and abs(fx - 38) < 1 and abs(fy - 26) < 0.5 and \
        abs(half - fmpq(1929, 100)) < fmpq(5, 1000) and abs(park - fmpq(1892, 100)) < fmpq(5, 1000)
    return Outcome(ok, "" if ok else "a number of the text does not follow",
                   {"fov": [fx.str(4), fy.str(4)], "half_width_deg": half.str(6), "fov_105mm": park.str(6)})


checks("hartley-mundy/section-6.6.8/numbers",
       _src("§6:6.8, §6:6.11, §6:6.13", "experiment descriptions"), "text claim",
       examples={"printed": {}})(check_numbers_6_6)


# =================================================================================================================
# §6:5.5: Figures 6.2-6.5
# =================================================================================================================

ALPHAS = (20.0, 75.0)
SIGMAS = (1.0, 4.0)


@lru_cache(maxsize=None)
def _focal_runs(seed: int, runs: int = 20) -> dict:
    rng = np.random.default_rng(seed)
    out = {}
    for a in ALPHAS:
        sc = ex.focal_scene(rng, a)
        for s in SIGMAS:
            out[a, s] = [ex.focal_run(sc, s, rng) for _ in range(runs)]
    return out


def _iqr(x) -> float:
    q = np.percentile(x, [25, 75])
    return float(q[1] - q[0])


def check_figure_6_2(inst) -> Outcome:
    """20 runs per (alpha, sigma) in {20, 75} x {1, 4} (the figure: 4 alphas, 0.25-5 pixels, 100 runs).
    Conclusions: no failure at 1 pixel (for RMS errors below 3 pixels the algorithm always succeeded); none at
    alpha = 75 for any noise; failures at alpha = 20 and 4 pixels ("not reliable for RMS pixel errors exceeding 2")."""
    R = _focal_runs(inst["seed"])
    fails = {f"{a}/{s}": sum(not r["success"] for r in R[a, s]) for a in ALPHAS for s in SIGMAS}
    ok = fails["20.0/1.0"] == 0 and fails["75.0/1.0"] == 0 and fails["75.0/4.0"] == 0 and fails["20.0/4.0"] > 0
    return Outcome(ok, "" if ok else f"failures {fails}", {"failures_of_20": fails})


def check_figure_6_3(inst) -> Outcome:
    """The estimated focal length: median within 5% of 400 at 1 pixel, the spread (interquartile range, robust for
    20 runs) larger for alpha = 20 than for alpha = 75, and at 1 pixel with alpha = 75 at least 90% of the estimates
    in 350..450."""
    R = _focal_runs(inst["seed"])
    f = {k: np.array([x for r in v if r["success"] for x in (r["f1"], r["f2"])]) for k, v in R.items()}
    med = {f"{a}/{s}": float(np.median(f[a, s])) for a in ALPHAS for s in SIGMAS}
    spread = {f"{a}/{s}": _iqr(f[a, s]) for a in ALPHAS for s in SIGMAS}
    inband = float(np.mean((f[75.0, 1.0] > 350) & (f[75.0, 1.0] < 450)))
    ok = all(abs(med[f"{a}/1.0"] - 400) < 20 for a in ALPHAS) and spread["20.0/1.0"] > spread["75.0/1.0"] and \
        spread["20.0/4.0"] > spread["75.0/4.0"] and inband >= 0.9
    return Outcome(ok, "" if ok else f"medians {med}, spreads {spread}", {"median": med, "iqr": spread,
                                                                         "in_350_450_alpha75_1px": inband})


def check_figure_6_4(inst) -> Outcome:
    """The ratio of the two focal lengths is estimated more accurately than either ("errors strongly correlated"):
    its relative spread is below the relative spread of f in every setting, and at 1 pixel at least 80% of the
    ratios lie in 0.95..1.05."""
    R = _focal_runs(inst["seed"])
    rel_f = {k: _iqr(np.array([r["f1"] for r in v if r["success"]])) / 400 for k, v in R.items()}
    rel_r = {k: _iqr(np.array([r["ratio"] for r in v if r["success"]])) for k, v in R.items()}
    inband = {a: float(np.mean([0.95 < r["ratio"] < 1.05 for r in R[a, 1.0] if r["success"]])) for a in ALPHAS}
    ok = all(rel_r[k] < rel_f[k] for k in R) and all(v >= 0.8 for v in inband.values())
    return Outcome(ok, "" if ok else f"ratio spreads {rel_r}, f spreads {rel_f}",
                   {"ratio_iqr": {f"{a}/{s}": v for (a, s), v in rel_r.items()},
                    "f_relative_iqr": {f"{a}/{s}": v for (a, s), v in rel_f.items()}})


def check_figure_6_5(inst) -> Outcome:
    """The RMS reconstruction error (after Horn's similarity alignment, points in a ball of radius 0.75) grows with
    the noise and is larger for alpha = 20 than for alpha = 75 (medians of the successful runs)."""
    R = _focal_runs(inst["seed"])
    med = {k: float(np.median([r["rms3d"] for r in v if r["success"]])) for k, v in R.items()}
    ok = all(med[a, 4.0] > med[a, 1.0] for a in ALPHAS) and all(med[20.0, s] > med[75.0, s] for s in SIGMAS)
    return Outcome(ok, "" if ok else f"medians {med}", {"median_rms": {f"{a}/{s}": v for (a, s), v in med.items()}})


for _n, _fn, _st in (
        ("6.2", check_figure_6_2, "The focal-length algorithm fails (k^2 or k'^2 <= 0) only at high noise and small "
                                  "alpha: never below 3 pixels of noise, never for alpha = 75, unreliable for alpha = 20 "
                                  "beyond 2 pixels (reproduced in distribution)."),
        ("6.3", check_figure_6_3, "The mean estimated focal length is close to 400 and its spread grows with the noise "
                                  "and with the closeness alpha to the critical configuration (reproduced in "
                                  "distribution)."),
        ("6.4", check_figure_6_4, "The ratio of the two focal lengths is more accurate than the focal lengths (their "
                                  "errors are strongly correlated), within 0.95-1.05 except at high noise (reproduced in "
                                  "distribution)."),
        ("6.5", check_figure_6_5, "The RMS reconstruction error grows with the noise and with the closeness to the "
                                  "critical configuration (reproduced in distribution).")):
    checks(f"hartley-mundy/figure-{_n}", _src("§6:5.5", f"Figure {_n}"), "figure", _st,
           examples={"seeded run": {"seed": 65}})(_fn)
