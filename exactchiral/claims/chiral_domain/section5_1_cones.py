"""Seed 000 §5.1 in cone language: Theorem 7, Definition 7, Theorem 8, Hartley's Def. 21.3, Nistér's remark and
the explanation after Example 3 — each under the reading of "int" it states, on generators that reach
non-pointed cones K_{sigma C} (collinear centres with a middle camera of the opposite sign); errata E7, E8, E9."""

from __future__ import annotations

from functools import lru_cache
from itertools import product

from ...chirality.cheiral import make_chiral
from ...chirality.cone_conditions import quasi_affine_def_21_3, theorem_7_condition, theorem_8_condition
from ...chirality.reconstruction import sign_reconstruction
from ...chirality.scenes import reconstruction_from_scene, signed_reconstruction
from ...cones import feasible
from ...cones.cone import Cone
from ...generate import GenerationFailed, RandomSource
from ...numbers import Vector
from ..base import Erratum, Outcome, checks
from ._common import certified_make_chiral, iff, printed_holds, sources
from .section5_1 import example_3

source = sources("§5.1")


def gen_signed(src, families=("scene", "signed", "collinear-mixed", "collinear-mixed")) -> dict:
    """A signed reconstruction: from a chiral scene (re-signed), random sign patterns on any arrangement kind, or
    collinear centres with the middle camera's sign opposite to the others' (K_{sigma C} not pointed)."""
    family = src.choice(families)
    m = src.integer(2, 5) if family != "collinear-mixed" else src.integer(3, 5)
    n = src.integer(1, 6)
    for _ in range(20):
        try:
            if family == "scene":
                rec = sign_reconstruction(reconstruction_from_scene(src, m=m, n=n)).signed
            elif family == "signed":
                rec = signed_reconstruction(src, m=m, n=n, kind=src.choice(("generic", "collinear",
                                                                            "center-on-principal-plane")))
            else:
                sigma = [1] * m
                sigma[src.integer(1, m - 2)] = -1  # an interior centre (sorted along the line) flipped
                rec = signed_reconstruction(src, m=m, n=n, kind="collinear", sigma=sigma)
            return {"reconstruction": rec, "family": family}
        except GenerationFailed:
            continue
    raise GenerationFailed("no signed reconstruction")


def _pointed(rec) -> bool:
    return Cone([list(c * s) for c, s in zip(rec.cameras.centers, rec.signs())], ambient=4).is_pointed


# --- Theorems 7 and 8 ---------------------------------------------------------------------------------------------

@checks("chiral-domain/theorem-7", source("Theorem 7"), "theorem", generate=gen_signed, default_instances=40,
        directions={"if": 10, "only_if": 10})
def check_theorem_7(inst) -> Outcome:
    """A signed reconstruction can be made chiral iff K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) != {0} (int the
    interior of the dual cone, as the theorem states).

    Theorem 7 with "int" the interior (as its statement says): the certified solver (Theorem 6) makes the
    reconstruction chiral iff (19) holds.  The evidence records what the relative-interior reading would say."""
    rec = inst["reconstruction"]
    ans = certified_make_chiral(rec)
    t7 = theorem_7_condition(rec, "interior")
    rel = theorem_7_condition(rec, "relative-interior")
    return iff(ans.possible, t7["holds"], f"chiral {ans.possible} but (19) {t7['holds']}",
               {"chiral": ans.possible, "pointed_sigma_C": _pointed(rec), "relint_reading": rel["holds"]})


def theorem_8_printed(inst) -> Outcome:
    """Definition 7: H is strictly quasi-affine w.r.t. X if h in int K*_X ∪ int K*_{-X}, with 'int' the relative
    interior (the convention of §2); Theorem 8: chiral iff quasi-affine w.r.t. Q and strictly quasi-affine w.r.t. sigma
    C.

    Theorem 8 as printed, with Definition 7's "int" read by §2's convention (the relative interior), on one
    signed reconstruction: a chiral reconstruction exists (certified solver) iff some h is quasi-affine w.r.t. Q
    and in relint K*_{sigma C} ∪ relint K*_{-sigma C}."""
    rec = inst["reconstruction"]
    ans = certified_make_chiral(rec)
    c8 = theorem_8_condition(rec, "relative-interior")
    return printed_holds(c8["holds"] == ans.possible, f"the relative-interior condition says {c8['holds']}, "
                                                      f"the certified solver {ans.possible}",
                         {"h": c8.get("h"), "chiral": ans.possible, "certificate": ans.certificate})


def _first_collinear_mixed(label: str, seeds: int, points: int, wanted):
    """(seed, reconstruction) of the first seeded draw of three collinear centres with sigma = (1, -1, 1)
    (K_{sigma C} not pointed) on which ``wanted(rec)`` holds, or None after ``seeds`` draws."""
    for seed in range(seeds):
        try:
            rec = signed_reconstruction(RandomSource(f"{label}|{seed}"), m=3, n=points, kind="collinear",
                                        sigma=[1, -1, 1])
        except GenerationFailed:
            continue
        if wanted(rec):
            return seed, rec
    return None


@lru_cache(maxsize=1)
def _theorem_8_relint_counterexample():
    """The E7 instance: the relative-interior condition holds, no chiral reconstruction exists (checked
    with a certificate by the evidence)."""
    return _first_collinear_mixed("theorem-8-relint", 200, 3, lambda rec: theorem_8_condition(
        rec, "relative-interior")["holds"] and not make_chiral(rec).possible)


def theorem_8_relint_evidence() -> Outcome:
    """Under §2's convention (int = relative interior) Definition 7's 'strictly quasi-affine' makes Theorem 8
    false: a signed three-camera reconstruction with collinear centres and the middle camera's sign flipped has
    an h in K_Q^* ∩ relint K*_{sigma C} (so H is quasi-affine w.r.t. Q and 'strictly quasi-affine' w.r.t.
    sigma C), but no chiral reconstruction (certified)."""
    found = _theorem_8_relint_counterexample()
    if found is None:
        return Outcome(False, "no counterexample found in 200 draws")
    seed, rec = found
    h = theorem_8_condition(rec, "relative-interior")["h"]
    ans = certified_make_chiral(rec)
    zero_centres = [i for i, c in enumerate(rec.cameras.centers) if h.dot(c) == 0]
    return Outcome(not ans.possible, f"seed {seed}: h in K_Q^* ∩ relint K*_(±sigma C) but no chiral H",
                   {"reconstruction": rec, "h": h, "no_chiral_certificate": ans.certificate,
                    "centres_sent_to_infinity_by_h": zero_centres})


@checks("chiral-domain/theorem-8", source("Theorem 8 with Definition 7"), "theorem", generate=gen_signed,
        default_instances=40, directions={"if": 10, "only_if": 10},
        erratum=Erratum(
            corrected="Theorem 8 holds when 'int' in Definition 7 is the interior of the dual cone (equivalently the "
                      "strict set {h : h^T x > 0 for all x in X}), as in Theorem 7; with the relative interior it "
                      "fails when K_{sigma C} is not pointed (collinear centres with mixed signs).",
            errata_id="E7 seed 000 Definition 7 / Theorem 8: 'int' must be the interior, not the relative interior",
            kind="error", printed_check=theorem_8_printed,
            witness=lambda: {"reconstruction": _theorem_8_relint_counterexample()[1]},
            evidence=theorem_8_relint_evidence))
def check_theorem_8_interior(inst) -> Outcome:
    """A signed reconstruction has a chiral one iff some H is quasi-affine w.r.t. Q and strictly quasi-affine w.r.t.
    sigma C (Definition 7).

    Theorem 8 with strictly quasi-affine read with the interior (or the strict set, equal here): a chiral
    reconstruction exists (certified solver) iff some h is quasi-affine w.r.t. Q and strictly quasi-affine w.r.t.
    sigma C, under both readings."""
    rec = inst["reconstruction"]
    ans = certified_make_chiral(rec)
    conds = {reading: theorem_8_condition(rec, reading)["holds"] for reading in ("interior", "strict")}
    return iff(ans.possible, conds["interior"], f"chiral {ans.possible} but condition {conds}",
               {"chiral": ans.possible, "pointed_sigma_C": _pointed(rec)}, extra=conds["strict"] == conds["interior"])


# --- Hartley's Def. 21.3 and Nistér's remark ----------------------------------------------------------------------

def gen_21_3(src) -> dict:
    from ... import generate as gen

    n = src.integer(1, 6)
    X = [Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1]) for _ in range(n)]
    h = gen.integer_vector(src, 4, 6)
    k = src.integer(0, 2)
    if k == 0:  # put the plane through a point of X (the boundary case)
        x = src.choice(X)
        h = Vector(list(h[0:3]) + [-(h[0] * x[0] + h[1] * x[1] + h[2] * x[2])])
        if h.is_zero():
            h = Vector([0, 0, 0, 1])
    elif k == 1:  # a plane missing conv X (|h_4| beyond every |h_1:3 . x|), either orientation
        reach = max(abs(h[0] * x[0] + h[1] * x[1] + h[2] * x[2]) for x in X)
        h = Vector(list(h[0:3]) + [(reach + src.integer(0, 3)) * src.choice((1, -1))])
    return {"X": X, "h": h}


@checks("chiral-domain/section-5.1.1/hartley-definition-21.3", source("text before Definition 7"), "text claim",
        generate=gen_21_3, directions={"if": 7, "only_if": 7})
def check_hartley_21_3(inst) -> Outcome:
    """For X with last coordinates 1, H is quasi-affine w.r.t. X (no point of conv X sent to infinity) iff h lies in int
    K*_X or int K*_{-X}.

    Hartley's Def. 21.3 as restated: for X with last coordinates 1, no point of conv(X) is sent to infinity by
    H iff h in int K*_X ∪ int K*_{-X} (both sides decided exactly; h drawn random, or through a point of X)."""
    r = quasi_affine_def_21_3(inst["X"], inst["h"])
    return iff(r["hull_avoids_plane"], r["h_in_int_dual"], "", r)


def _chiral_H_exists(inst) -> bool:
    """The hypothesis of the necessity statement: a chiral H exists (certified solver)."""
    return certified_make_chiral(inst["reconstruction"]).possible


def gen_nister(src) -> dict:
    """Signed reconstructions weighted towards those that can be made chiral (the hypothesis): chiral scenes
    twice, random sign patterns and the non-pointed collinear family once each."""
    return gen_signed(src, families=("scene", "scene", "signed", "collinear-mixed"))


@checks("chiral-domain/theorem-8/nister", source("remark after Theorem 8"), "remark", generate=gen_nister,
        hypothesis=_chiral_H_exists)
def check_nister(inst) -> Outcome:
    """Quasi-affineness with respect to the camera centres is a necessary condition for chirality (and not sufficient).

    Remark after Theorem 8 (Nistér): quasi-affineness with respect to the camera centres is necessary for
    chirality — the last row h of the chiral H found (the hypothesis: one exists) has sign(h^T sigma_i c_i)
    constant and nonzero — and it is not sufficient (Example 3 with the corrected A_2: some h has h^T c_i > 0
    for all i, yet no chiral H)."""
    rec = inst["reconstruction"]
    ans = certified_make_chiral(rec)
    vals = [ans.h.dot(c * s) for c, s in zip(rec.cameras.centers, rec.signs())]
    ok = all(v > 0 for v in vals) or all(v < 0 for v in vals)
    ex3 = example_3(corrected=True)
    r = feasible(strict=[list(c) for c in ex3.cameras.centers], n=4)
    ok = ok and r.feasible and not make_chiral(ex3).possible
    return Outcome(ok, "", {"h_dot_sigma_c": vals, "example_3_h_quasi_affine_on_centres": r.witness})


# --- the text after Example 3 -------------------------------------------------------------------------------------

def _sigma_n(rec) -> list:
    return [n * s for n, s in zip(rec.cameras.rays, rec.signs())]


def _sigma_n_meets(rec):
    """A nonzero point of K_{sigma N} ∩ K*_{±sigma C}, or None (exact LP in the weights lambda >= 0)."""
    sN = _sigma_n(rec)
    m = len(sN)
    for sgn in (1, -1):
        cs = [c * (s * sgn) for c, s in zip(rec.cameras.centers, rec.signs())]
        # lambda >= 0, sum lambda = 1, (sum lambda_i sN_i)^T c_j >= 0 for all j
        rows = [[sN[i].dot(c) for i in range(m)] for c in cs]
        r = feasible(nonstrict=rows + [[int(i == j) for j in range(m)] for i in range(m)], equal=[[1] * m],
                     equal_rhs=[1], n=m)
        if r.feasible:
            y = Vector([0, 0, 0, 0])
            for li, g in zip(r.witness, sN):
                y = y + g * li
            if not y.is_zero():
                return {"sign": sgn, "point": y}
    return None


def _sigma_n_hypothesis(inst) -> bool:
    """The hypotheses of the corrected statement: K_{sigma C} pointed and K_{sigma N} meets K*_{±sigma C}."""
    rec = inst["reconstruction"]
    return _pointed(rec) and _sigma_n_meets(rec) is not None


def gen_sigma_n(src) -> dict:
    """Signed reconstructions whose K_{sigma C} is pointed (chiral scenes, random sign patterns) twice as often
    as collinear ones with the middle sign flipped (not pointed: where the printed form fails)."""
    return gen_signed(src, families=("scene", "signed", "signed", "scene", "collinear-mixed", "collinear-mixed"))


def sigma_n_printed(inst) -> Outcome:
    """This argument works for any number of cameras if K_{sigma N} intersects K*_{sigma C} or K*_{-sigma C}.

    The printed sentence on one signed reconstruction: if K_{sigma N} meets K*_{sigma C} or K*_{-sigma C}
    (exact LP), the reconstruction can be made chiral (certified solver)."""
    rec = inst["reconstruction"]
    meets = _sigma_n_meets(rec)
    if meets is None:
        return printed_holds(True, "", {"meets": None})
    ans = certified_make_chiral(rec)
    return printed_holds(ans.possible, "K_sigmaN meets K*_(±sigma C) but no chiral H (certified)",
                         {"meeting_point": meets, "certificate": ans.certificate})


@lru_cache(maxsize=1)
def _sigma_n_nonpointed_counterexample():
    """The E8 instance: K_{sigma N} meets K*_{sigma C}, no chiral H exists (certified by the evidence)."""
    return _first_collinear_mixed("sigma-n", 300, 2, lambda rec: _sigma_n_meets(rec) is not None
                                  and not make_chiral(rec).possible)


def sigma_n_nonpointed_evidence() -> Outcome:
    """For m > 2 the argument needs K_{sigma C} pointed: with collinear centres and the middle sign flipped,
    K_{sigma N} can meet K*_{sigma C} while no chiral H exists (search over seeded draws; certificate checked)."""
    found = _sigma_n_nonpointed_counterexample()
    if found is None:
        return Outcome(False, "no instance found")
    seed, rec = found
    ans = certified_make_chiral(rec)
    return Outcome(not ans.possible, f"seed {seed}: K_sigmaN meets K*_(sigma C) (non-pointed) but no chiral H",
                   {"reconstruction": rec, "meeting_point": _sigma_n_meets(rec), "certificate": ans.certificate})


@checks("chiral-domain/example-3/sigma-n-argument", source("text after Example 3"), "text claim", generate=gen_sigma_n,
        hypothesis=_sigma_n_hypothesis, default_instances=40,
        erratum=Erratum(
            corrected="It works when moreover K_{sigma C} is pointed (so K*_{±sigma C} has an interior to perturb "
                      "into), which is automatic for two distinct centres but fails for collinear centres with mixed "
                      "signs.",
            errata_id="E8 seed 000 after Example 3: the K_σN argument needs K_σC pointed", kind="error",
            printed_check=sigma_n_printed, witness=lambda: {"reconstruction": _sigma_n_nonpointed_counterexample()[1]},
            evidence=sigma_n_nonpointed_evidence))
def check_sigma_n_argument(inst) -> Outcome:
    """K_{sigma N} ⊆ K_Q^* for any signed reconstruction, and the two-view argument works for any number of cameras if
    K_{sigma N} meets K*_{sigma C} or K*_{-sigma C}.

    Text after Example 3: K_{sigma N} ⊆ K_Q^* (sigma_i n_i^T q_k > 0 for all i, k), and, under the
    hypotheses of the corrected statement (K_{sigma C} pointed, K_{sigma N} meets K*_{sigma C} or K*_{-sigma C}),
    the reconstruction can be made chiral (certified solver)."""
    rec = inst["reconstruction"]
    inside = all(g.dot(q) > 0 for g in _sigma_n(rec) for q in rec.points)
    ans = certified_make_chiral(rec)
    ok = inside and ans.possible
    return Outcome(ok, "" if ok else "K_sigmaN not in K_Q^*, or it meets K*_(±sigma C) but no chiral H",
                   {"K_sigmaN_in_KQ*": inside, "meeting_point": _sigma_n_meets(rec)})


SIGN_PATTERNS = [s for s in product((-1, 0, 1), repeat=3) if any(s)]


def _regions_met(rec, cone: str) -> list:
    """The sign vectors (sign of h^T sigma_i c_i, i = 1..3; all-zero excluded) of the points h of a cone:
    ``"KQ*"`` = K_Q^* = {h : h^T q_k >= 0} or ``"KsigmaN"`` = cone(sigma_i n_i), each decided by an exact
    feasibility problem (strict rows for the nonzero signs, equations for the zeros)."""
    sc = [c * s for c, s in zip(rec.cameras.centers, rec.signs())]
    sN = _sigma_n(rec)
    met = []
    for pat in SIGN_PATTERNS:
        if cone == "KQ*":  # unknown h in R^4
            rows = [list(c) for c in sc]
            base = {"nonstrict": [list(q) for q in rec.points], "n": 4}
        else:  # unknown lambda >= 0, h = sum lambda_i sigma_i n_i
            rows = [[g.dot(c) for g in sN] for c in sc]
            base = {"nonstrict": [[int(i == j) for j in range(len(sN))] for i in range(len(sN))], "n": len(sN)}
        strict = [[x * s for x in r] for s, r in zip(pat, rows) if s]
        equal = [r for s, r in zip(pat, rows) if not s]
        if feasible(strict=strict, equal=equal or None, equal_rhs=[0] * len(equal) if equal else None,
                    **base).feasible:
            met.append(pat)
    return met


def _sign_region(h, rec):
    return tuple((v > 0) - (v < 0) for v in (h.dot(c * s) for c, s in zip(rec.cameras.centers, rec.signs())))


def example_3_regions_printed(inst) -> Outcome:
    """For m > 2 cameras, it can be that K_sigmaN, and even all of K_Q^*, lies in a region of mixed signs of the
    hyperplane arrangement with oriented normals sigma_i c_i, as in Example 3.

    The printed sentence on a signed three-camera reconstruction: K_{sigma N}, and even all of K_Q^*, lies in
    one region of mixed signs of the hyperplanes with normals sigma_i c_i — every nonzero point of K_Q^* has the
    same sign vector, with no zero and both signs (the sign vectors met are decided exactly)."""
    rec = inst["reconstruction"]
    kq = _regions_met(rec, "KQ*")
    ok = len(kq) == 1 and 0 not in kq[0] and len(set(kq[0])) == 2
    return printed_holds(ok, f"K_Q^* meets the sign vectors {kq}", {"regions_met_by_KQ*": kq,
                                                                     "regions_met_by_KsigmaN": _regions_met(rec,
                                                                                                            "KsigmaN")})


def example_3_regions_evidence() -> Outcome:
    """As printed ("K_sigmaN, and even all of K_Q^*, lies in a region of mixed signs ..., as in Example 3"): in
    Example 3 (corrected A_2), K_Q^* contains h = (1, -1, 0, 0) with signs (+, +, -) and -h with (-, -, +) — two
    different regions — and (1, 1, -1, 0) on all three hyperplanes; K_sigmaN's generators lie on hyperplanes."""
    rec = example_3(corrected=True)
    h1, h0 = Vector([1, -1, 0, 0]), Vector([1, 1, -1, 0])
    in_KQ = all(h.dot(q) >= 0 for h in (h1, -h1, h0) for q in rec.points)
    regions = {_sign_region(h1, rec), _sign_region(-h1, rec)}
    on_planes = [_sign_region(g, rec) for g in _sigma_n(rec)]
    ok = in_KQ and len(regions) == 2 and _sign_region(h0, rec) == (0, 0, 0) and all(0 in r for r in on_planes)
    return Outcome(ok, "K_Q^* meets two different mixed-sign regions",
                   {"regions_met_by_KQ*": sorted(regions), "sigmaN_generator_signs": on_planes})


@checks("chiral-domain/example-3/regions", source("text after Example 3"), "text claim",
        examples={"Example 3, corrected A_2": lambda: {"reconstruction": example_3(corrected=True)}},
        erratum=Erratum(
            corrected="In Example 3, K_Q^* avoids the open all-plus and all-minus regions (so it meets neither int "
                      "K*_(sigma C) nor int K*_(-sigma C)), and K_sigmaN meets neither K*_(sigma C) nor K*_(-sigma C) "
                      "(so the two-view argument has nothing to start from); neither lies in one region: K_Q^* meets "
                      "the regions (+,+,-), (-,-,+), (-,+,+), ... and the common line of the hyperplanes, K_sigmaN "
                      "the regions (-,+,+) and (-,+,-).",
            errata_id="E9 seed 000 after Example 3: K_Q^* is not in one mixed-sign region", kind="reading",
            printed_check=example_3_regions_printed, witness=lambda: {"reconstruction": example_3(corrected=True)},
            evidence=example_3_regions_evidence))
def check_example_3_regions(inst) -> Outcome:
    """In Example 3, K_{sigma N} and even all of K_Q^* lie in a region of mixed signs of the hyperplanes with normals
    sigma_i c_i, forcing K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) = {}.

    Explanation after Example 3 (corrected A_2), read as "in the closure of the mixed-sign regions": K_Q^*
    avoids the open all-plus and all-minus regions of the hyperplanes with normals sigma_i c_i (certified: the
    strict systems are infeasible), while it meets two different mixed-sign regions — h = (1, -1, 0, 0) and -h,
    both in K_Q^* — and contains h = (1, 1, -1, 0) on all three hyperplanes.  K_{sigma N}, the other half of the
    sentence, meets neither K*_{sigma C} nor K*_{-sigma C} (exact LP): exactly why the two-view argument fails
    here.  The sign vectors met by both cones are decided exactly and enter the verdict: none is (+,+,+) or
    (-,-,-), and none of K_{sigma N}'s is >= 0 or <= 0 throughout."""
    rec = inst["reconstruction"]
    Q = [list(q) for q in rec.points]
    cs = [list(c) for c in rec.cameras.centers]
    avoid = all(not feasible(strict=[[s * x for x in c] for c in cs], nonstrict=Q, n=4).feasible for s in (1, -1))
    h1, h0 = Vector([1, -1, 0, 0]), Vector([1, 1, -1, 0])
    in_KQ = all(h.dot(q) >= 0 for h in (h1, -h1, h0) for q in rec.points)
    regions = {_sign_region(h1, rec), _sign_region(-h1, rec)}
    mixed = all(len(set(r)) > 1 and 0 not in r for r in regions) and len(regions) == 2
    kq, kn = _regions_met(rec, "KQ*"), _regions_met(rec, "KsigmaN")
    no_sign_constant = all(not (all(x >= 0 for x in r) or all(x <= 0 for x in r)) for r in kn)
    ok = (avoid and in_KQ and mixed and _sign_region(h0, rec) == (0, 0, 0) and _sigma_n_meets(rec) is None
          and (1, 1, 1) not in kq and (-1, -1, -1) not in kq and no_sign_constant)
    return Outcome(ok, "", {"regions_met_by_KQ*": kq, "regions_met_by_KsigmaN": kn})
