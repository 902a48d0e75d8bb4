"""Seed 000 §4, the chiral joint image, second part: Lemma 1 (X_A and J_A ∩ C_A), Lemma 2 (E_A ∩ C_A), Lemma 3
(E^{++}), the sets E^+, E^{++}, E^0 and the text around them, and Theorem 5 ((8), (9), (10)) — with the errata
E10, E12, E13 and E14.  Instances come from :mod:`._joint_image`; the closure of X_A is decided on its own
(:func:`exactchiral.chirality.joint_image.decide_chiral_closure`), never through C_A.
"""

from __future__ import annotations

from flint import fmpq

from ...chirality import domain as dom
from ...chirality import joint_image as ji
from ...numbers import Matrix, Vector
from ..base import Erratum, Outcome, checks
from ._common import is_point, printed_holds, sources
from ._joint_image import (ARR_KINDS, _rescale, any_arrangement, arrangement_empty_nonneg_centre,
                           arrangement_lemma_1_family, collinear_e_outside, e0_mixed, e_instance, e_instance_in,
                           e_point, example_2, image_of_point, lemma_1_counterexample, lemma_1_counterexample_e0,
                           planar_array, stereo_pair, train_track_plus)

source = sources("§4")


def _is_e(arr, p) -> bool:
    """p is the point of epipoles e (which exists for collinear centres)."""
    return is_point(p, ji.point_of_epipoles(arr))


# --- Lemma 1 ------------------------------------------------------------------------------------------------------

def _lemma_1_hypothesis(inst) -> bool:
    """Lemma 1 (6): D_A != {} and the centres not collinear."""
    arr = inst["arrangement"]
    return not arr.centers_collinear() and dom.nonempty(arr).nonempty


def gen_lemma_1(src, kinds=("generic", "facing-generic", "center-on-principal-plane", "facing-center-on-plane",
                            "e0", "planar", "lemma-1-family", "named", "parallel-principal-planes")):
    """m = 3..4 cameras of any kind and the image of a point of any kind; in a third of the draws the
    arrangement of the E10 family (q = (b_12, 0) with (n_1^T q)(n_2^T q) < 0 on every other principal plane, so
    D_A != {} and the centres are not collinear) with p = phi_A((b_12, 0)): the points where (6) as printed fails,
    drawn from scratch; in a quarter of the others the image of a baseline point at infinity."""
    if src.integer(0, 2) == 0:
        arr = arrangement_lemma_1_family(src, src.choice((3, 3, 4)))
        q = ji.baseline_points_at_infinity(arr)[(0, 1)] * src.choice((-2, 1, 3))
        return {"arrangement": arr, "p": _rescale(src, ji.phi(arr, q)), "q": q}
    arr = any_arrangement(src, kinds, m=src.integer(3, 4))
    if src.integer(0, 3) == 0:
        q = src.choice(list(ji.baseline_points_at_infinity(arr).values()))
        return {"arrangement": arr, "p": _rescale(src, ji.phi(arr, q)), "q": q}
    p, q = image_of_point(src, arr)
    return {"arrangement": arr, "p": p, "q": q}


def lemma_1_printed(inst) -> Outcome:
    """Let D_A be nonempty. If the centres of A are not collinear, then X_A = J_A ∩ C_A (6).

    Lemma 1 (6) as printed on one instance: under its hypotheses (D_A != {}, centres not collinear; otherwise
    it says nothing and holds), p is in X_A (decided independently, answer re-checked) iff p is in J_A ∩ C_A."""
    if not _lemma_1_hypothesis(inst):
        return printed_holds(True, "", {"hypothesis": False})
    arr, p = inst["arrangement"], inst["p"]
    x = ji.decide_chiral_joint_image(arr, p)
    rhs = x.joint.inside and ji.in_C(arr, p)[0]
    ok = x.inside == rhs and ji.check_chiral_answer(arr, p, x)
    return printed_holds(ok, f"p in X_A {x.inside} but p in J_A ∩ C_A {rhs}",
                         {"X_A": x.inside, "J_A_and_C_A": rhs, "X_A_certificate": x.certificate})


def lemma_1_evidence() -> Outcome:
    """Lemma 1 (6) as printed fails: for :func:`lemma_1_counterexample` (D_A != {}, centres not collinear), the
    point p = phi_A(q), q = (0,0,1,0), is in J_A and in C_A (every inequality of Definition 4 is 0 there) but not in
    X_A: its preimage is unique (rank M(p) = m + 3) and Definition 1 certifies q is not in D_A (n_1^T q = 1,
    n_2^T q = -1).  The proof's step (38)-(40) divides by lambda_k^2 and infers sign(lambda_i lambda_j) from
    inequalities carrying the factor p_k3, which is 0 here (q is on L_3); for q_4 = 0 the first family is 0 too."""
    arr = lemma_1_counterexample()
    q = Vector([0, 0, 1, 0])
    p = ji.phi(arr, q)
    x = ji.decide_chiral_joint_image(arr, p)
    terms = ji.definition_4_terms(arr, p)
    ok = (not arr.centers_collinear() and dom.nonempty(arr).nonempty and x.joint.inside
          and ji.in_C(arr, p)[0] and not x.inside and ji.check_chiral_answer(arr, p, x))
    return Outcome(ok, "phi_A((0,0,1,0)) is in J_A ∩ C_A but not in X_A",
                   {"cameras": arr, "q": q, "p": p, "definition_4_values": [t["value"] for t in terms],
                    "X_A_certificate": x.certificate})


def _lemma_1_witness() -> dict:
    arr = lemma_1_counterexample()
    return {"arrangement": arr, "p": ji.phi(arr, Vector([0, 0, 1, 0]))}


@checks("chiral-domain/lemma-1", source("Lemma 1 (6)"), "lemma", generate=gen_lemma_1, hypothesis=_lemma_1_hypothesis,
        default_instances=20,
        erratum=Erratum(
            corrected="X_A = (J_A ∩ C_A) \\ B_A, B_A = {phi_A((b_ij, 0)) : i < j, (b_ij, 0) not in D_A}: the only "
                      "points of J_A ∩ C_A outside X_A are images of baseline points at infinity q = (b_ij, 0) with "
                      "(n_i^T q)(n_j^T q) < 0 that lie on L_k for every camera k with c_k off l_ij.",
            errata_id="E10 seed 000 Lemma 1 (6): J_A ∩ C_A is larger than X_A", kind="error",
            printed_check=lemma_1_printed, witness=_lemma_1_witness, evidence=lemma_1_evidence))
def check_lemma_1_corrected(inst) -> Outcome:
    """If D_A is nonempty and the centres are not collinear, X_A = J_A ∩ C_A.

    Corrected Lemma 1 (6) (hypothesis: D_A != {}, centres not collinear): X_A = (J_A ∩ C_A) \\ B_A with B_A the
    images of the baselines' points at infinity that are not in D_A.  Compared pointwise with the independent X_A
    decision (its answer re-checked)."""
    arr, p = inst["arrangement"], inst["p"]
    x = ji.decide_chiral_joint_image(arr, p)
    in_C = ji.in_C(arr, p)[0]
    in_B = ji.in_exceptional(arr, p)
    rhs = x.joint.inside and in_C and not in_B
    ok = x.inside == rhs and ji.check_chiral_answer(arr, p, x)
    return Outcome(ok, "" if ok else f"X_A {x.inside}, corrected (J ∩ C) \\ B {rhs}",
                   {"X_A": x.inside, "in_C": in_C, "in_B": in_B})


def _lemma_1_collinear_hypothesis(inst) -> bool:
    """Lemma 1 (7): D_A != {}, centres collinear, and p != e (the statement excludes e)."""
    arr = inst["arrangement"]
    return arr.centers_collinear() and dom.nonempty(arr).nonempty and not _is_e(arr, inst["p"])


def gen_lemma_1_collinear(src):
    from ... import generate as gen

    arr = any_arrangement(src, ("collinear", "facing-collinear", "named", "planar"), m=src.integer(2, 4))
    if not arr.centers_collinear():
        arr = gen.facing(src, gen.arrangement(src, m=src.integer(2, 4), kind="collinear", height=5), height=5)[0]
    p, q = image_of_point(src, arr)
    return {"arrangement": arr, "p": p, "q": q}


@checks("chiral-domain/lemma-1/collinear", source("Lemma 1 (7)"), "lemma", generate=gen_lemma_1_collinear,
        hypothesis=_lemma_1_collinear_hypothesis, default_instances=20)
def check_lemma_1_collinear(inst) -> Outcome:
    """If D_A is nonempty and the centres are collinear, X_A \\ {e} = (J_A ∩ C_A) \\ {e}.

    Lemma 1 (7) (hypothesis: D_A != {}, centres collinear, p != e): p in X_A iff p in J_A ∩ C_A (pointwise,
    the independent X_A decision re-checked)."""
    arr, p = inst["arrangement"], inst["p"]
    x = ji.decide_chiral_joint_image(arr, p)
    rhs = x.joint.inside and ji.in_C(arr, p)[0]
    ok = x.inside == rhs and ji.check_chiral_answer(arr, p, x)
    return Outcome(ok, "" if ok else f"X_A {x.inside}, J ∩ C {rhs}", {"X_A": x.inside})


def _in_closure_of_X(inst) -> bool:
    """The hypothesis of the last sentence of Lemma 1: p is in the closure of X_A (decided independently)."""
    return ji.decide_chiral_closure(inst["arrangement"], inst["p"]).inside


def gen_in_closure(src):
    arr = any_arrangement(src, ("facing-generic", "facing-collinear", "facing-center-on-plane", "e0", "planar",
                                "lemma-1-family", "named"))
    p = e_point(src, arr)[0] if src.boolean() else image_of_point(src, arr)[0]
    return {"arrangement": arr, "p": p}


@checks("chiral-domain/lemma-1/closure-in-C", source("Lemma 1, last sentence"), "lemma", generate=gen_in_closure,
        hypothesis=_in_closure_of_X, default_instances=20)
def check_lemma_1_closure(inst) -> Outcome:
    """In both cases the closure of X_A is contained in C_A.

    Lemma 1, last sentence: a point of the closure of X_A (the hypothesis, decided independently) lies in
    C_A; the closure witness is re-checked."""
    arr, p = inst["arrangement"], inst["p"]
    cx = ji.decide_chiral_closure(arr, p)
    ok = ji.check_chiral_closure_witness(arr, p, cx.witness) and ji.in_C(arr, p)[0]
    return Outcome(ok, "" if ok else "a point of the closure violates C_A", {"route": cx.route})


# --- Lemma 2 ------------------------------------------------------------------------------------------------------

def gen_lemma_2(src):
    """A point of some E_j for an arrangement of any kind; in a quarter of the draws D_A = {} with c_1 of
    nonnegative depth in every camera and j = 1 (where the printed form, which lacks D_A != {}, fails)."""
    if src.integer(0, 3) == 0:
        return e_instance(src, arrangement_empty_nonneg_centre(src), 0)
    return e_instance(src, any_arrangement(src, ARR_KINDS))


def lemma_2_printed(inst) -> Outcome:
    """Let A be an arrangement of finite cameras. If the centres are not collinear then E_A ∩ C_A = E_A^+; otherwise E_A
    ∩ C_A = E_A^+ ∪ {e} (no hypothesis D_A != {}).

    Lemma 2 as printed (no hypothesis D_A != {}) on one point p of E_A: p in C_A iff p in E_A^+ (c_j in D_A
    for some j with p in E_j), or, for collinear centres, p = e."""
    arr, p = inst["arrangement"], inst["p"]
    es = ji.e_sets(arr)
    in_C = ji.in_C(arr, p)[0]
    rhs = any(j in es.plus for j in ji.E_indices(arr, p)) or (arr.centers_collinear() and _is_e(arr, p))
    return printed_holds(in_C == rhs, f"p in C_A {in_C} but the printed right side says {rhs}",
                         {"in_C": in_C, "E_plus": es.plus, "D_nonempty": es.domain_nonempty})


def lemma_2_evidence() -> Outcome:
    """Lemma 2 as printed (no hypothesis D_A != {}) fails for :func:`train_track_plus`: D_A = {} (Gordan
    certificate), so E^+ = {}, centres not collinear, yet p = (P, e_21, e_31) in E_1 lies in C_A for every P tried
    (c_1 has depth 0, 0, 5 >= 0)."""
    arr = train_track_plus()
    emp = dom.nonempty(arr)
    pts = [ji.E_point(arr, 0, u) for u in ([1, 2, 3], [0, 0, 1], [1, 0, 0], [-4, 1, 1])]
    ok = (not emp.nonempty and dom.check_emptiness_answer(arr, emp) and not arr.centers_collinear()
          and ji.e_sets(arr).plus == [] and all(ji.in_C(arr, p)[0] for p in pts))
    return Outcome(ok, "D_A = {}, E^+ = {}, but E_1 ∩ C_A != {}",
                   {"cameras": arr, "gordan": emp.certificate, "points_of_E_1_in_C": pts})


@checks("chiral-domain/lemma-2", source("Lemma 2"), "lemma", generate=gen_lemma_2, default_instances=25,
        erratum=Erratum(
            corrected="Replace E_A^+ by E_A^{>=} (the E_j with c_j of nonnegative depth in every camera); it equals "
                      "E_A^+ when D_A != {} (so Lemma 2 holds under Theorem 5's hypothesis D_A != {}).",
            errata_id="E12 seed 000 Lemma 2: needs D_A != {}", kind="error", printed_check=lemma_2_printed,
            witness=lambda: {"arrangement": train_track_plus(), "p": ji.E_point(train_track_plus(), 0, [1, 2, 3]),
                             "j": 0},
            evidence=lemma_2_evidence))
def check_lemma_2_corrected(inst) -> Outcome:
    """If the centres are not collinear, E_A ∩ C_A = E_A^+; otherwise E_A ∩ C_A = E_A^+ ∪ {e}.

    Corrected Lemma 2 (any arrangement, D_A possibly empty): for p in E_A, p in C_A iff p in E^{>=} (c_j of
    nonnegative depth in every camera, for some j with p in E_j) or (centres collinear and p = e).  When
    D_A != {}, E^{>=} = E^+ (so Lemma 2 as printed holds)."""
    arr, p = inst["arrangement"], inst["p"]
    es = ji.e_sets(arr)
    Ej = ji.E_indices(arr, p)
    is_e = _is_e(arr, p)
    inC = ji.in_C(arr, p)[0]
    rhs = any(j in es.nonneg for j in Ej) or is_e
    ok = inC == rhs and (not es.domain_nonempty or es.nonneg == es.plus)
    return Outcome(ok, "" if ok else f"in C {inC}, corrected rhs {rhs}",
                   {"E_indices": Ej, "E_nonneg": es.nonneg, "E_plus": es.plus, "p_is_e": is_e})


# --- Lemma 3 ------------------------------------------------------------------------------------------------------

def _in_E_plusplus(inst) -> bool:
    """The hypothesis of Lemma 3: c_j has positive depth in every other camera (j in E^{++})."""
    return inst["j"] in ji.e_sets(inst["arrangement"]).plusplus


def gen_lemma_3(src):
    """A point of E_j with j in E^{++} of a facing, E^0 or named arrangement (Example 2's E_1 as a fallback)."""
    return e_instance_in(src, ("facing-generic", "facing-collinear", "e0", "named", "facing-center-on-plane"),
                         "plusplus", example_2, 0)


@checks("chiral-domain/lemma-3", source("Lemma 3"), "lemma", generate=gen_lemma_3, hypothesis=_in_E_plusplus,
        default_instances=12)
def check_lemma_3(inst) -> Outcome:
    """E_A^{++} is contained in the closure of X_A.

    E^{++} ⊆ closure of X_A: for p in E_j with c_j of positive depth in every other camera (the hypothesis),
    the independent closure decision says inside with a witness that re-checks; and the proof's curve
    v(s) = (s G_j^{-1} p_j, 0) + c_j is in D_A for small s of one sign (checked at s = +-2^-20 by Definition 1)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    cx = ji.decide_chiral_closure(arr, p)
    ok = cx.inside and ji.check_chiral_closure_witness(arr, p, cx.witness)
    a = arr[j].G.solve(ji.image_tuple(arr, p)[j])
    curve = [Vector(list(a * s) + [0]) + arr.centers[j] for s in (fmpq(1, 2 ** 20), fmpq(-1, 2 ** 20))]
    some = any(dom.decide_definition_1(v, arr).inside for v in curve)
    return Outcome(ok and some, "" if ok and some else "E^{++} point not in the closure",
                   {"route": cx.route, "curve_in_D": some})


# --- the sets E^+, E^{++}, E^0 and the text around Theorem 5 ----------------------------------------------------------

@checks("chiral-domain/section-4/E-sets", source("text before Theorem 5"), "text claim",
        generate=lambda src: {"arrangement": any_arrangement(src)}, default_instances=20)
def check_e_sets(inst) -> Outcome:
    """E^+ is divided into E^{++} and E^0.

    §4: E^{++} ⊆ E^+ (positive depth in every other camera puts c_j in D_A), and when D_A != {}:
    E^+ = E^{++} ∪ E^0 (disjoint as index sets), with c_j in D_A iff c_j has nonnegative depth in every camera."""
    es = ji.e_sets(inst["arrangement"])
    ok = set(es.plusplus) <= set(es.plus)
    if es.domain_nonempty:
        ok = ok and set(es.plus) == set(es.plusplus) | set(es.zero) and not set(es.plusplus) & set(es.zero)
        ok = ok and es.plus == es.nonneg
    return Outcome(ok, "", {"E_plus": es.plus, "E_plusplus": es.plusplus, "E_zero": es.zero,
                            "D_nonempty": es.domain_nonempty})


def _in_E_zero(inst) -> bool:
    """The statements about E^0 concern points of E_j with j in E^0."""
    return inst["j"] in ji.e_sets(inst["arrangement"]).zero


def gen_e0_points(src):
    """A point of E_j with j in E^0 of an E^0, planar or named arrangement (the stereo pair's E_2 as a
    fallback)."""
    return e_instance_in(src, ("e0", "planar", "named"), "zero", stereo_pair, 1)


@checks("chiral-domain/section-4/E0-in-C", source("text before Theorem 5"), "text claim", generate=gen_e0_points,
        hypothesis=_in_E_zero, default_instances=15)
def check_e0_in_C(inst) -> Outcome:
    """E^0_A is always contained in C_A.

    §4: E^0 is always contained in C_A (points of E_j, j in E^0)."""
    return Outcome(ji.in_C(inst["arrangement"], inst["p"])[0], "", {"j": inst["j"]})


def _restricted_forms(arr, j):
    """The active forms at c_j restricted to R^3: n_i[1:3] for the i with c_j on L_i (j included)."""
    c = arr.centers[j]
    return [Vector(list(n[0:3])) for n in arr.rays if n.dot(c) == 0]


def _positively_proportional(fs) -> bool:
    return all(f.cross(fs[0]).is_zero() and f.dot(fs[0]) > 0 for f in fs)


def _mixed_sign_point(arr, j, fs):
    """A point of E_j whose sign rule has both signs: p_j = G_j a with f0.a = 1, g.a = -1 (f0, g the first two
    restricted forms that are not positive multiples of one another; a = f0 if g = -k f0)."""
    f0 = fs[0]
    g = next(f for f in fs if not (f.cross(f0).is_zero() and f.dot(f0) > 0))
    M = Matrix.from_rows([f0, g])
    a = M.solve(Vector([1, -1])) if M.rank() == 2 else f0
    return ji.E_point(arr, j, arr[j].G @ a)


def gen_e0_refined(src):
    inst = gen_e0_points(src)
    return e_instance(src, e0_mixed(), 1) if src.integer(0, 2) == 0 else inst


def e0_closure_printed(inst) -> Outcome:
    """E^0 may intersect (but not be contained in) the closure of X_A; ... only parts of E^0 are included in the closed
    set ... particularly relevant for ... the stereo pair and the planar camera array.

    The §4 text as printed on one instance: E^0 "may intersect (but not be contained in)" the closure of X_A,
    i.e. for j in E^0 the set E_j is not contained in it.  Decided by the sign rule of the closure theorem
    (:mod:`exactchiral.chirality.joint_image`): E_j ⊆ closure(X_A) iff the restricted active forms at c_j are
    positive multiples of one another; when they are not, the point built with mixed signs is certified outside
    the closure (the printed form holds), when they are, the instance's own point is in the closure with a
    re-checked witness (the printed form fails: all of E_j is in the closure)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    if j not in ji.e_sets(arr).zero:
        return printed_holds(True, "", {"j_in_E0": False})
    fs = _restricted_forms(arr, j)
    if _positively_proportional(fs):
        cx = ji.decide_chiral_closure(arr, p)
        contained = cx.inside and ji.check_chiral_closure_witness(arr, p, cx.witness)
        return printed_holds(not contained, f"E_{j + 1} ⊆ closure(X_A): the active forms at c_{j + 1} are "
                                            "positive multiples of one another", {"forms": fs})
    pm = _mixed_sign_point(arr, j, fs)
    cm = ji.decide_chiral_closure(arr, pm)
    outside = not cm.inside and ji.check_chiral_closure_certificate(arr, pm, cm.certificate)
    return printed_holds(outside, "the mixed-sign point is not certified outside the closure", {"point": pm})


def e0_text_evidence() -> Outcome:
    """§4 says E^0 "may intersect (but not be contained in)" the closure of X_A, and that for the stereo pair and
    the planar camera array only parts of E^0 are in it.  For the stereo pair [I|0], [I|(-1,0,0)] (and the planar
    array of :func:`planar_array`), E^0 = E_A and E^0 ⊆ closure(X_A): at c_j the active forms are
    n_i = (0,0,1,0) for all i, so d = s (G_j^{-1} p_j, 0) with s = sign(p_j3) (any s if p_j3 = 0) satisfies
    n_i^T d = s p_j3 >= 0 for every active i: the sign rule holds for every p_j.  Checked (witness re-checked) on
    a grid of p_j including p_j3 = 0 and p_j = epipoles; and for these arrangements (8) holds: closure(J) ∩ C_A =
    closure(X_A) on every point tested."""
    ok = True
    ev = {}
    grid = [[1, 2, 3], [0, 0, 1], [1, 0, 0], [3, -1, -2], [0, 1, 0], [-5, 2, 1], [2, 2, -1]]
    for name, arr in (("stereo pair", stereo_pair()), ("planar array", planar_array())):
        es = ji.e_sets(arr)
        ok = ok and es.zero == list(range(arr.m))
        for j in es.zero:
            fs = _restricted_forms(arr, j)
            ok = ok and all(f == fs[0] for f in fs)
            for u in grid + [arr.epipole(j, (j + 1) % arr.m)]:
                p = ji.E_point(arr, j, u)
                cx = ji.decide_chiral_closure(arr, p)
                ok = ok and cx.inside and ji.check_chiral_closure_witness(arr, p, cx.witness)
                ok = ok and ji.in_C(arr, p)[0]
        ev[name] = {"cameras": arr, "E0": es.zero}
    return Outcome(ok, "for the stereo pair and the planar array E^0 is contained in the closure of X_A", ev)


@checks("chiral-domain/section-4/E0-closure", source("text before and after Theorem 5"), "text claim",
        generate=gen_e0_refined, hypothesis=_in_E_zero, default_instances=12,
        erratum=Erratum(
            corrected="For j in E^0, p in E_j is in the closure of X_A iff the signs of n_i^T (G_j^{-1} p_j, 0) over "
                      "the cameras i with c_j on L_i (j included) are not both +1 and -1; E_j ⊆ closure iff these "
                      "restricted forms are positive multiples of one another — true for the stereo pair and planar "
                      "camera arrays with a common principal plane, for which E^0 ⊆ closure(X_A) and (8) holds.",
            errata_id="E14 seed 000 §4: E^0 for the stereo pair and planar arrays", kind="reading",
            printed_check=e0_closure_printed,
            witness=lambda: {"arrangement": stereo_pair(), "p": ji.E_point(stereo_pair(), 1, [1, 2, 3]), "j": 1},
            evidence=e0_text_evidence))
def check_e0_refined(inst) -> Outcome:
    """E^0_A may intersect (but not be contained in) the closure of X_A; for the stereo pair and the planar camera array
    only parts of E^0_A are in the closure.

    Corrected text claim (E^0 decided exactly; hypothesis j in E^0): E_j ⊆ closure(X_A) iff the restricted
    active forms n_i[1:3] (i with c_j on L_i) are positive multiples of one vector; otherwise an explicit point of
    E_j with mixed signs (built here) is certified outside the closure, and it lies in C_A.  The instance's own
    closure answer is re-checked (witness / Motzkin certificate)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    fs = _restricted_forms(arr, j)
    prop = _positively_proportional(fs)
    cx = ji.decide_chiral_closure(arr, p)
    ok = (ji.check_chiral_closure_witness(arr, p, cx.witness) if cx.inside
          else ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    if prop:
        ok = ok and cx.inside
    else:
        pm = _mixed_sign_point(arr, j, fs)
        cm = ji.decide_chiral_closure(arr, pm)
        ok = ok and not cm.inside and ji.check_chiral_closure_certificate(arr, pm, cm.certificate)
        ok = ok and ji.in_C(arr, pm)[0]
    return Outcome(ok, "", {"positively_proportional": prop, "inside": cx.inside})


# --- Theorem 5 ----------------------------------------------------------------------------------------------------

#: the hypotheses of the parts of Theorem 5 (D_A != {} throughout); "8-collinear" is (8) for collinear centres,
#: the part of (8) as printed that the reading "general position = centres not collinear" excludes (E13)
T5_CASES = {8: "E^0_A = {}, centres not collinear", "8-collinear": "E^0_A = {}, centres collinear",
            9: "E^0_A != {}, centres not collinear", 10: "centres collinear"}


def _t5_holds(arr, es, case) -> bool:
    if not es.domain_nonempty:
        return False
    coll = arr.centers_collinear()
    if case == 8:
        return not es.zero and not coll
    if case == "8-collinear":
        return not es.zero and coll
    if case == 9:
        return bool(es.zero) and not coll
    return coll


def t5_hypothesis(case):
    def hypothesis(inst) -> bool:
        arr = inst["arrangement"]
        return _t5_holds(arr, ji.e_sets(arr), case)
    hypothesis.__doc__ = f"Theorem 5, case {case}: D_A != {{}}, {T5_CASES[case]}."
    return hypothesis


def theorem_5_part(case, instances: int = 24) -> dict:
    """The declaration shared by the parts of Theorem 5: the generator and the hypothesis of the case, and the
    instance count (each instance costs two closure decisions, hence weight 1/2)."""
    return dict(generate=gen_theorem_5(case), hypothesis=t5_hypothesis(case), default_instances=instances,
                weight=0.5)


def _theorem_5_sides(inst) -> dict:
    """Both sides of Theorem 5 on one point, each decided independently: closure(J_A) ∩ C_A (rank of M(p) and
    Definition 4), closure(X_A) (with its witness or certificate re-checked: ``certified``), X_A, and membership in
    E^+, E^0, {e}, B_A."""
    arr, p = inst["arrangement"], inst["p"]
    cx = ji.decide_chiral_closure(arr, p)
    es = ji.e_sets(arr)
    Ej = ji.E_indices(arr, p)
    return {"lhs": ji.decide_joint_image_closure(arr, p).inside and ji.in_C(arr, p)[0],
            "closure_X": cx.inside,
            "certified": (ji.check_chiral_closure_witness(arr, p, cx.witness) if cx.inside
                          else ji.check_chiral_closure_certificate(arr, p, cx.certificate)),
            "X": ji.decide_chiral_joint_image(arr, p).inside,
            "in_plus": any(j in es.plus for j in Ej), "in_zero": any(j in es.zero for j in Ej),
            "is_e": _is_e(arr, p), "in_B": ji.in_exceptional(arr, p), "label": inst.get("label")}


def _theorem_5_outcome(s: dict, lhs: bool, rhs: tuple) -> Outcome:
    ok = all(lhs == r for r in rhs) and s["certified"]
    return Outcome(ok, "" if ok else f"lhs (closure of J ∩ C) {lhs}, rhs {rhs}",
                   {"lhs": lhs, "rhs": rhs, "closure_X": s["closure_X"], "label": s["label"]})


def gen_theorem_5(case):
    kinds = {8: ("facing-generic", "lemma-1-family", "facing-center-on-plane", "named"),
             "8-collinear": ("facing-collinear", "facing-collinear", "named", "collinear-e-outside"),
             9: ("e0", "planar", "named", "facing-center-on-plane", "lemma-1-family-e0"),
             10: ("facing-collinear", "planar", "named", "e0")}[case]
    point_kinds = ("image", "E", "E", "e", "Binf", "image") if case != "8-collinear" else \
        ("image", "E", "e", "e", "Binf", "image")

    def generate(src):
        for _ in range(40):
            kind = src.choice(kinds)
            if kind == "collinear-e-outside":
                arr = collinear_e_outside()
            else:
                arr = any_arrangement(src, (kind,), m=2 if case in (10, "8-collinear") and src.boolean() else None)
            es = ji.e_sets(arr)
            if _t5_holds(arr, es, case):
                break
        kind = src.choice(point_kinds)
        if kind == "E":
            js = es.zero if (es.zero and src.boolean()) else list(range(arr.m))
            p = e_point(src, arr, src.choice(js))[0]
        elif kind == "e" and ji.point_of_epipoles(arr) is not None:
            p = _rescale(src, ji.point_of_epipoles(arr))
        elif kind == "Binf":  # a baseline point at infinity, l_12's in half of the draws (the E10 family's)
            pts = ji.baseline_points_at_infinity(arr)
            q = pts[(0, 1)] if src.boolean() else src.choice(list(pts.values()))
            p = _rescale(src, ji.phi(arr, q))
        else:
            p = image_of_point(src, arr)[0]
        return {"arrangement": arr, "p": p, "label": kind}
    return generate


def theorem_5_eq8_printed(inst) -> Outcome:
    """If the camera centres are in general position, i.e. E^0_A = {}, then closure(J_A) ∩ C_A = closure(X_A) (8).

    (8) as printed, for noncollinear centres (the reading of "general position" that E13's first part keeps;
    the collinear part is chiral-domain/theorem-5/eq-8/collinear): with D_A != {} and E^0 = {},
    p in closure(J_A) ∩ C_A iff p in closure(X_A)."""
    if not t5_hypothesis(8)(inst):
        return printed_holds(True, "", {"hypothesis": False})
    s = _theorem_5_sides(inst)
    return printed_holds(s["lhs"] == s["closure_X"] and s["certified"],
                         f"closure(J) ∩ C_A {s['lhs']} but closure(X_A) {s['closure_X']}", s)


def theorem_5_eq8_evidence() -> Outcome:
    """(8) as printed fails for noncollinear centres: :func:`lemma_1_counterexample` has D_A != {}, E^0 = {},
    centres not collinear; p = phi_A((0,0,1,0)) is in the closure of J_A and in C_A but not in the closure of X_A
    (certificate re-checked)."""
    arr = lemma_1_counterexample()
    p = ji.phi(arr, Vector([0, 0, 1, 0]))
    return _eq8_point_evidence(arr, p, "phi_A((0,0,1,0)) is in closure(J) ∩ C_A but not in closure(X_A)")


def _eq8_point_evidence(arr, p, detail) -> Outcome:
    es = ji.e_sets(arr)
    cx = ji.decide_chiral_closure(arr, p)
    ok = (es.domain_nonempty and not es.zero and ji.decide_joint_image_closure(arr, p).inside
          and ji.in_C(arr, p)[0] and not cx.inside and ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    return Outcome(ok, detail, {"cameras": arr, "p": p, "closure_X_certificate": cx.certificate})


def _lemma_1_point(arr) -> dict:
    return {"arrangement": arr, "p": ji.phi(arr, Vector([0, 0, 1, 0]))}


@checks("chiral-domain/theorem-5/eq-8", source("Theorem 5 (8)"), "theorem", **theorem_5_part(8),
        erratum=Erratum(corrected="If E^0_A = {} and the centres are not collinear: (closure(J_A) ∩ C_A) \\ B_A = "
                                  "closure(X_A) (B_A of corrected Lemma 1).",
                        errata_id="E13 seed 000 Theorem 5 (8), (9): the points B_A", kind="error",
                        printed_check=theorem_5_eq8_printed, witness=lambda: _lemma_1_point(lemma_1_counterexample()),
                        evidence=theorem_5_eq8_evidence))
def check_theorem_5_eq8(inst) -> Outcome:
    """D_A nonempty, E^0_A empty (and the centres not collinear): closure(J_A) ∩ C_A = closure(X_A).

    Corrected (8) (hypothesis D_A != {}, E^0 = {}, centres not collinear): p in (closure(J) ∩ C_A) \\ B_A iff p
    in closure(X_A), both sides decided independently."""
    s = _theorem_5_sides(inst)
    return _theorem_5_outcome(s, s["lhs"] and not s["in_B"], (s["closure_X"],))


def theorem_5_eq8_collinear_printed(inst) -> Outcome:
    """If the camera centres are in general position, i.e. E^0_A = {}, then closure(J_A) ∩ C_A = closure(X_A) (8) — read
    for collinear centres too (nothing in (8) excludes them; any two cameras have collinear centres).

    (8) as printed applied to collinear centres (two cameras always qualify): with D_A != {} and E^0 = {},
    p in closure(J_A) ∩ C_A iff p in closure(X_A)."""
    if not t5_hypothesis("8-collinear")(inst):
        return printed_holds(True, "", {"hypothesis": False})
    s = _theorem_5_sides(inst)
    return printed_holds(s["lhs"] == s["closure_X"] and s["certified"],
                         f"closure(J) ∩ C_A {s['lhs']} but closure(X_A) {s['closure_X']} (p = e: {s['is_e']})", s)


def theorem_5_eq8_collinear_evidence() -> Outcome:
    """(8) as printed states no noncollinearity hypothesis: for :func:`collinear_e_outside` (m = 2, D_A != {},
    E^0 = E^+ = {}) the point of epipoles e is in the closure of J_A and in C_A (all inequalities 0) but not in the
    closure of X_A (certificate re-checked); (10), which covers collinear centres, adds {e}."""
    arr = collinear_e_outside()
    return _eq8_point_evidence(arr, ji.point_of_epipoles(arr), "e is in closure(J) ∩ C_A but not in closure(X_A)")


@checks("chiral-domain/theorem-5/eq-8/collinear", source("Theorem 5 (8), collinear centres"), "theorem",
        **theorem_5_part("8-collinear", 16),
        erratum=Erratum(
            corrected="(8) is meant for centres in general position, not collinear; for collinear centres (10) "
                      "applies, which with E^0 = {} reads closure(J_A) ∩ C_A = closure(X_A) ∪ {e} (e may lie outside "
                      "closure(X_A)).",
            errata_id="E13 seed 000 Theorem 5 (8), two cameras: (8) needs noncollinear centres", kind="reading",
            printed_check=theorem_5_eq8_collinear_printed,
            witness=lambda: {"arrangement": collinear_e_outside(),
                             "p": ji.point_of_epipoles(collinear_e_outside())},
            evidence=theorem_5_eq8_collinear_evidence))
def check_theorem_5_eq8_collinear(inst) -> Outcome:
    """D_A nonempty, E^0_A empty and the centres collinear (for instance two cameras): closure(J_A) ∩ C_A = closure(X_A)
    ∪ {e}.

    (8) for collinear centres read as (10) (hypothesis D_A != {}, E^0 = {}, centres collinear): p in
    closure(J) ∩ C_A iff p in closure(X_A) or p = e, both sides decided independently."""
    s = _theorem_5_sides(inst)
    return _theorem_5_outcome(s, s["lhs"], (s["closure_X"] or s["is_e"],))


def theorem_5_eq9_printed(inst) -> Outcome:
    """closure(J_A) ∩ C_A = X_A ∪ E_A^+ = closure(X_A) ∪ E_A^0 (9).

    (9) as printed on one point: with D_A != {}, E^0 != {} and the centres not collinear,
    p in closure(J_A) ∩ C_A iff p in X_A ∪ E^+ iff p in closure(X_A) ∪ E^0."""
    if not t5_hypothesis(9)(inst):
        return printed_holds(True, "", {"hypothesis": False})
    s = _theorem_5_sides(inst)
    rhs = (s["X"] or s["in_plus"], s["closure_X"] or s["in_zero"])
    return printed_holds(all(s["lhs"] == r for r in rhs) and s["certified"],
                         f"closure(J) ∩ C_A {s['lhs']} but X ∪ E^+, closure(X) ∪ E^0: {rhs}", s)


def theorem_5_eq9_evidence() -> Outcome:
    """(9) as printed fails for :func:`lemma_1_counterexample_e0` (E^0 = E_3 != {}, centres not collinear):
    p = phi_A((0,0,1,0)) is in the closure of J_A and in C_A, but not in X_A ∪ E^+ (unique preimage outside D_A,
    p in no E_j) nor in the closure of X_A ∪ E^0."""
    arr = lemma_1_counterexample_e0()
    p = ji.phi(arr, Vector([0, 0, 1, 0]))
    es = ji.e_sets(arr)
    cx = ji.decide_chiral_closure(arr, p)
    ok = (es.domain_nonempty and es.zero and not arr.centers_collinear() and ji.in_C(arr, p)[0]
          and ji.decide_joint_image_closure(arr, p).inside and not ji.decide_chiral_joint_image(arr, p).inside
          and not ji.E_indices(arr, p) and not cx.inside
          and ji.check_chiral_closure_certificate(arr, p, cx.certificate))
    return Outcome(ok, "a point of (closure J) ∩ C_A outside X_A ∪ E^+", {"cameras": arr, "p": p, "E0": es.zero})


@checks("chiral-domain/theorem-5/eq-9", source("Theorem 5 (9)"), "theorem", **theorem_5_part(9),
        erratum=Erratum(corrected="(closure(J_A) ∩ C_A) \\ B_A = X_A ∪ E_A^+ = closure(X_A) ∪ E_A^0 (the second "
                                  "equality holds as printed); closure(X_A) itself is decided exactly by the sign "
                                  "rule on E^0.",
                        errata_id="E13 seed 000 Theorem 5 (8), (9): the points B_A", kind="error",
                        printed_check=theorem_5_eq9_printed,
                        witness=lambda: _lemma_1_point(lemma_1_counterexample_e0()), evidence=theorem_5_eq9_evidence))
def check_theorem_5_eq9(inst) -> Outcome:
    """D_A nonempty, E^0_A nonempty, centres not collinear: closure(J_A) ∩ C_A = X_A ∪ E^+_A = closure(X_A) ∪ E^0_A.

    Corrected (9) (hypothesis D_A != {}, E^0 != {}, centres not collinear): p in (closure(J) ∩ C_A) \\ B_A iff
    p in X_A ∪ E^+ iff p in closure(X_A) ∪ E^0, all decided independently."""
    s = _theorem_5_sides(inst)
    rhs = (s["X"] or s["in_plus"], s["closure_X"] or s["in_zero"])
    return _theorem_5_outcome(s, s["lhs"] and not s["in_B"], rhs)


@checks("chiral-domain/theorem-5/eq-10", source("Theorem 5 (10)"), "theorem", **theorem_5_part(10))
def check_theorem_5_eq10(inst) -> Outcome:
    """D_A nonempty, centres collinear: closure(J_A) ∩ C_A = X_A ∪ E^+_A ∪ {e} = closure(X_A) ∪ E^0_A ∪ {e}.

    (10) as printed (hypothesis D_A != {}, centres collinear): p in closure(J) ∩ C_A iff p in X_A ∪ E^+ ∪ {e}
    iff p in closure(X_A) ∪ E^0 ∪ {e}, all decided independently."""
    s = _theorem_5_sides(inst)
    return _theorem_5_outcome(s, s["lhs"], (s["X"] or s["in_plus"] or s["is_e"],
                                            s["closure_X"] or s["in_zero"] or s["is_e"]))
