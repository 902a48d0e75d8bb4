"""Seed 000 §5.1 in cone language: Theorem 7, Definition 7, Theorem 8, Hartley's Def. 21.3, Nistér's remark and
the explanation after Example 3 — each under the reading of "int" it states, on generators that reach
non-pointed cones K_{sigma C} (collinear centres with a middle camera of the opposite sign)."""

from __future__ import annotations

from ...chirality import certify
from ...chirality.cheiral import make_chiral
from ...chirality.cone_conditions import quasi_affine_def_21_3, theorem_7_condition, theorem_8_condition
from ...chirality.reconstruction import sign_reconstruction
from ...chirality.scenes import reconstruction_from_scene, signed_reconstruction
from ...cones import feasible
from ...cones.cone import Cone
from ...generate import GenerationFailed
from ...numbers import Vector
from ..base import Erratum, Outcome, Source, claim, register
from .section5_1 import example_3

S51 = "§5.1"


def _src(n):
    return Source("000", S51, n)


def gen_signed(src) -> dict:
    """A signed reconstruction: from a chiral scene (re-signed), random sign patterns on any arrangement kind, or
    collinear centres with the middle camera's sign opposite to the others' (K_{sigma C} not pointed)."""
    family = src.choice(("scene", "signed", "collinear-mixed", "collinear-mixed"))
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


def _solver(rec):
    ans = make_chiral(rec)
    ok = (certify.check_yes(rec.cameras, rec.points, ans.H) if ans.possible
          else certify.check_no(rec.cameras, rec.points, ans.certificate))
    if not ok:
        raise AssertionError("the cheiral solver's answer does not verify")
    return ans


def check_theorem_7(inst) -> Outcome:
    """Theorem 7 with "int" the interior (as its statement says): (19) holds iff the certified solver (Theorem 6)
    makes the reconstruction chiral.  The evidence records what the relative-interior reading would say."""
    rec = inst["reconstruction"]
    ans = _solver(rec)
    t7 = theorem_7_condition(rec, "interior")
    rel = theorem_7_condition(rec, "relative-interior")
    ok = t7["holds"] == ans.possible
    return Outcome(ok, "" if ok else f"(19) {t7['holds']} but chiral {ans.possible}",
                   {"chiral": ans.possible, "pointed_sigma_C": _pointed(rec), "relint_reading": rel["holds"]})


def check_theorem_8_interior(inst) -> Outcome:
    """Theorem 8 with strictly quasi-affine read with the interior (or the strict set, equal here): a chiral
    reconstruction exists iff some h is quasi-affine w.r.t. Q and strictly quasi-affine w.r.t. sigma C."""
    rec = inst["reconstruction"]
    ans = _solver(rec)
    ok = True
    for reading in ("interior", "strict"):
        ok = ok and theorem_8_condition(rec, reading)["holds"] == ans.possible
    return Outcome(ok, "", {"chiral": ans.possible, "pointed_sigma_C": _pointed(rec)})


def theorem_8_relint_evidence() -> Outcome:
    """Under §2's convention (int = relative interior) Definition 7's 'strictly quasi-affine' makes Theorem 8
    false: a signed three-camera reconstruction with collinear centres and the middle camera's sign flipped has
    an h in K_Q^* ∩ relint K*_{sigma C} (so H is quasi-affine w.r.t. Q and 'strictly quasi-affine' w.r.t.
    sigma C), but no chiral reconstruction (certified)."""
    from ...generate import RandomSource

    for seed in range(200):
        src = RandomSource(f"theorem-8-relint|{seed}")
        try:
            rec = signed_reconstruction(src, m=3, n=3, kind="collinear", sigma=[1, -1, 1])
        except GenerationFailed:
            continue
        c8 = theorem_8_condition(rec, "relative-interior")
        if not c8["holds"]:
            continue
        ans = make_chiral(rec)
        if not ans.possible and certify.check_no(rec.cameras, rec.points, ans.certificate):
            h = c8["h"]
            zero_centres = [i for i, c in enumerate(rec.cameras.centers) if h.dot(c) == 0]
            return Outcome(True, f"seed {seed}: h in K_Q^* ∩ relint K*_(±sigma C) but no chiral H",
                           {"reconstruction": rec, "h": h, "no_chiral_certificate": ans.certificate,
                            "centres_sent_to_infinity_by_h": zero_centres})
    return Outcome(False, "no counterexample found in 200 draws")


def check_hartley_21_3(inst) -> Outcome:
    """Hartley's Def. 21.3 as restated: for X with last coordinates 1, no point of conv(X) is sent to infinity by
    H iff h in int K*_X ∪ int K*_{-X} (both sides decided exactly; h drawn random, or through a point of X)."""
    X, h = inst["X"], inst["h"]
    r = quasi_affine_def_21_3(X, h)
    ok = r["hull_avoids_plane"] == r["h_in_int_dual"]
    return Outcome(ok, "", r)


def gen_21_3(src) -> dict:
    from ... import generate as gen

    n = src.integer(1, 6)
    X = [Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1]) for _ in range(n)]
    h = gen.integer_vector(src, 4, 6)
    if src.boolean():  # put the plane through a point of X (the boundary case)
        x = src.choice(X)
        h = Vector(list(h[0:3]) + [-(h[0] * x[0] + h[1] * x[1] + h[2] * x[2])])
        if h.is_zero():
            h = Vector([0, 0, 0, 1])
    return {"X": X, "h": h}


def check_nister(inst) -> Outcome:
    """Remark after Theorem 8 (Nistér): quasi-affineness with respect to the camera centres is necessary for
    chirality — the last row h of every chiral H found has sign(h^T sigma_i c_i) constant and nonzero — and it is
    not sufficient (Example 3 with the corrected A_2: some h has h^T c_i > 0 for all i, yet no chiral H)."""
    rec = inst["reconstruction"]
    ans = _solver(rec)
    if not ans.possible:
        return Outcome(True, "no chiral H", vacuous=True)
    vals = [ans.h.dot(c * s) for c, s in zip(rec.cameras.centers, rec.signs())]
    ok = all(v > 0 for v in vals) or all(v < 0 for v in vals)
    ex3 = example_3(corrected=True)
    r = feasible(strict=[list(c) for c in ex3.cameras.centers], n=4)
    ok = ok and r.feasible and not make_chiral(ex3).possible
    return Outcome(ok, "", {"h_dot_sigma_c": vals, "example_3_h_quasi_affine_on_centres": r.witness})


def _sign_region(h, rec):
    return tuple((v > 0) - (v < 0) for v in (h.dot(c * s) for c, s in zip(rec.cameras.centers, rec.signs())))


def check_sigma_n_argument(inst) -> Outcome:
    """Text after Example 3: K_{sigma N} ⊆ K_Q^* for any signed reconstruction, and 'the argument [of Theorem 9]
    works for any number of cameras if K_{sigma N} meets K*_{sigma C} or K*_{-sigma C}' — checked when
    K_{sigma C} is pointed (where the perturbation into the interior exists)."""
    rec = inst["reconstruction"]
    sN = [n * s for n, s in zip(rec.cameras.rays, rec.signs())]
    inside = all(g.dot(q) > 0 for g in sN for q in rec.points)
    meets = _sigma_n_meets(rec)
    if not _pointed(rec) or meets is None:
        return Outcome(inside, "hypothesis not met", {"K_sigmaN_in_KQ*": inside}, vacuous=True)
    ans = _solver(rec)
    ok = inside and ans.possible
    return Outcome(ok, "" if ok else "K_sigmaN meets K*_(±sigma C) but no chiral H",
                   {"K_sigmaN_in_KQ*": inside, "meeting_point": meets})


def _sigma_n_meets(rec):
    """A nonzero point of K_{sigma N} ∩ K*_{±sigma C}, or None (exact LP in the weights lambda >= 0)."""
    sN = [n * s for n, s in zip(rec.cameras.rays, rec.signs())]
    m = len(sN)
    for sgn in (1, -1):
        cs = [c * (s * sgn) for c, s in zip(rec.cameras.centers, rec.signs())]
        # lambda >= 0, sum lambda = 1, (sum lambda_i sN_i)^T c_j >= 0 for all j
        rows = [[sN[i].dot(c) for i in range(m)] for c in cs]
        r = feasible(nonstrict=rows + [[int(i == j) for j in range(m)] for i in range(m)], equal=[[1] * m],
                     equal_rhs=[1], n=m)
        if r.feasible:
            lam = r.witness
            y = Vector([0, 0, 0, 0])
            for li, g in zip(lam, sN):
                y = y + g * li
            if not y.is_zero():
                return {"sign": sgn, "point": y}
    return None


def sigma_n_nonpointed_evidence() -> Outcome:
    """For m > 2 the argument needs K_{sigma C} pointed: with collinear centres and the middle sign flipped,
    K_{sigma N} can meet K*_{sigma C} while no chiral H exists (search over seeded draws)."""
    from ...generate import RandomSource

    for seed in range(300):
        src = RandomSource(f"sigma-n|{seed}")
        try:
            rec = signed_reconstruction(src, m=3, n=2, kind="collinear", sigma=[1, -1, 1])
        except GenerationFailed:
            continue
        meets = _sigma_n_meets(rec)
        if meets is None:
            continue
        ans = make_chiral(rec)
        if not ans.possible and certify.check_no(rec.cameras, rec.points, ans.certificate):
            return Outcome(True, f"seed {seed}: K_sigmaN meets K*_(sigma C) (non-pointed) but no chiral H",
                           {"reconstruction": rec, "meeting_point": meets, "certificate": ans.certificate})
    return Outcome(False, "no instance found")


def check_example_3_regions(inst) -> Outcome:
    """Explanation after Example 3 (corrected A_2): K_Q^* avoids the open all-plus and all-minus regions of the
    hyperplanes with normals sigma_i c_i (certified: the strict systems are infeasible), while it meets two
    different mixed-sign regions — h = (1, -1, 0, 0) and -h, both in K_Q^* — and contains h = (1, 1, -1, 0) on all
    three hyperplanes; so K_Q^* does not lie 'entirely in a region of mixed signs' but in the closure of their
    union, which is what the argument needs.  K_{sigma N} lies in one mixed region."""
    rec = example_3(corrected=True)
    Q = [list(q) for q in rec.points]
    cs = [list(c) for c in rec.cameras.centers]
    avoid = all(not feasible(strict=[[s * x for x in c] for c in cs], nonstrict=Q, n=4).feasible for s in (1, -1))
    h1, h0 = Vector([1, -1, 0, 0]), Vector([1, 1, -1, 0])
    in_KQ = all(h.dot(q) >= 0 for h in (h1, -h1, h0) for q in rec.points)
    regions = {_sign_region(h1, rec), _sign_region(-h1, rec)}
    mixed = all(len(set(r)) > 1 and 0 not in r for r in regions) and len(regions) == 2
    zero = _sign_region(h0, rec) == (0, 0, 0)
    sN_regions = {_sign_region(n, rec) for n in rec.cameras.rays}
    ok = avoid and in_KQ and mixed and zero
    return Outcome(ok, "", {"regions_met_by_KQ*": sorted(regions), "sigmaN_regions": sorted(sN_regions)})


register(claim(
    id="chiral-domain/theorem-7", source=_src("Theorem 7"), kind="theorem",
    statement="A signed reconstruction can be made chiral iff K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) != {0} "
              "(int the interior of the dual cone, as the theorem states).",
    check=check_theorem_7, generate=gen_signed, default_instances=40))

register(claim(
    id="chiral-domain/theorem-8", source=_src("Theorem 8 with Definition 7"), kind="theorem",
    statement="A signed reconstruction has a chiral one iff some H is quasi-affine w.r.t. Q and strictly "
              "quasi-affine w.r.t. sigma C (Definition 7).",
    check=check_theorem_8_interior, generate=gen_signed, default_instances=40,
    erratum=Erratum(
        printed="Definition 7: H is strictly quasi-affine w.r.t. X if h in int K*_X ∪ int K*_{-X}, with 'int' the "
                "relative interior (the convention of §2); Theorem 8: chiral iff quasi-affine w.r.t. Q and "
                "strictly quasi-affine w.r.t. sigma C.",
        corrected="Theorem 8 holds when 'int' in Definition 7 is the interior of the dual cone (equivalently the "
                  "strict set {h : h^T x > 0 for all x in X}), as in Theorem 7; with the relative interior it fails "
                  "when K_{sigma C} is not pointed (collinear centres with mixed signs).",
        evidence=theorem_8_relint_evidence,
        errata_id="E7 seed 000 Definition 7 / Theorem 8: 'int' must be the interior, not the relative interior")))

register(claim(
    id="chiral-domain/section-5.1.1/hartley-definition-21.3", source=_src("text before Definition 7"),
    kind="text claim",
    statement="For X with last coordinates 1, H is quasi-affine w.r.t. X (no point of conv X sent to infinity) "
              "iff h lies in int K*_X or int K*_{-X}.",
    check=check_hartley_21_3, generate=gen_21_3))

register(claim(
    id="chiral-domain/theorem-8/nister", source=_src("remark after Theorem 8"), kind="remark",
    statement="Quasi-affineness with respect to the camera centres is a necessary condition for chirality (and not "
              "sufficient).",
    check=check_nister, generate=gen_signed))

register(claim(
    id="chiral-domain/example-3/sigma-n-argument", source=_src("text after Example 3"), kind="text claim",
    statement="K_{sigma N} ⊆ K_Q^* for any signed reconstruction, and the two-view argument works for any number of "
              "cameras if K_{sigma N} meets K*_{sigma C} or K*_{-sigma C}.",
    check=check_sigma_n_argument, generate=gen_signed, default_instances=40,
    erratum=Erratum(
        printed="This argument works for any number of cameras if K_{sigma N} intersects K*_{sigma C} or "
                "K*_{-sigma C}.",
        corrected="It works when moreover K_{sigma C} is pointed (so K*_{±sigma C} has an interior to perturb "
                  "into), which is automatic for two distinct centres but fails for collinear centres with mixed "
                  "signs.",
        evidence=sigma_n_nonpointed_evidence,
        errata_id="E8 seed 000 after Example 3: the K_σN argument needs K_σC pointed")))

def example_3_regions_evidence() -> Outcome:
    """As printed ("K_sigmaN, and even all of K_Q^*, lies in a region of mixed signs ..., as in Example 3"): in
    Example 3 (corrected A_2), K_Q^* contains h = (1, -1, 0, 0) with signs (+, +, -) and -h with (-, -, +) — two
    different regions — and (1, 1, -1, 0) on all three hyperplanes; K_sigmaN's generators lie on hyperplanes."""
    out = check_example_3_regions({})
    regions = out.evidence["regions_met_by_KQ*"]
    return Outcome(out.ok and len(regions) == 2, "K_Q^* meets two different mixed-sign regions", out.evidence)


register(claim(
    id="chiral-domain/example-3/regions", source=_src("text after Example 3"), kind="text claim",
    statement="In Example 3, K_{sigma N} and even all of K_Q^* lie in a region of mixed signs of the hyperplanes "
              "with normals sigma_i c_i, forcing K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) = {}.",
    check=check_example_3_regions, examples={"Example 3, corrected A_2": {}},
    erratum=Erratum(
        printed="For m > 2 cameras, it can be that K_sigmaN, and even all of K_Q^*, lies in a region of mixed "
                "signs of the hyperplane arrangement with oriented normals sigma_i c_i, as in Example 3.",
        corrected="In Example 3, K_Q^* avoids the open all-plus and all-minus regions (so it meets neither "
                  "int K*_(sigma C) nor int K*_(-sigma C)); it is not inside one region: it meets the regions "
                  "(+,+,-) and (-,-,+) and the common line of the hyperplanes.",
        evidence=example_3_regions_evidence,
        errata_id="E9 seed 000 after Example 3: K_Q^* is not in one mixed-sign region")))
