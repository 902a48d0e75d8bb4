"""Seed 000 §5.2: Euclidean reconstructions — Theorem 10 with its "equivalently" form (errata E23, E25),
Theorem 11, the normalisation A_1 = [I | 0] and the claim that a Euclidean reconstruction need not have a finite
one.  The proofs of §7 for this section (Definition 8, Lemma 9, (58)–(61), Lemma 10, the last rows of H_3, H_4)
are in :mod:`.proofs_section5_2`; the independent decision (brute force over the admissible homographies,
Theorem 6 per choice, the Theorem 7 criterion) in :mod:`._euclidean`.
"""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...chirality.domain import decide_definition_1
from ...chirality.euclidean import (check_euclidean_answer, euclidean_signed_reconstruction, homography_inverse,
                                    is_euclidean, lemma_9_vector, make_euclidean_chiral, normalise, r_corrected,
                                    r_printed, theorem_10_corrected, theorem_10_exactly_one, theorem_10_printed,
                                    theorem_11_condition)
from ...chirality.reconstruction import Reconstruction
from ...cones.cone import Cone
from ...geometry import N_INF, Arrangement, Camera
from ...numbers import Matrix, Vector
from ..base import Erratum, Outcome, checks
from ._common import iff, printed_holds, sources
from ._euclidean import (CAM_FACING, CAM_SAME, DELTAS, I34, _decide, brute_force, gen_multi, gen_two_views,
                         two_view)

source = sources("§5.2")


def _decided(rec) -> tuple:
    """(possible, evidence) of the independent decision; raises when its parts disagree (a failure of the
    check, never hidden)."""
    possible, ev, problem = _decide(rec)
    if problem:
        raise AssertionError(problem)
    return possible, ev


# --- Theorem 10 ---------------------------------------------------------------------------------------------------

def theorem_10_part(instances: int) -> dict:
    """The declaration shared by the two sentences of Theorem 10: signed two-view instances, each decided by the
    brute force, and a quarter of the run asked of each direction of the "iff"."""
    return dict(generate=gen_two_views, default_instances=instances,
                directions={"if": instances // 4, "only_if": instances // 4})


THEOREM_10_COUNTEREXAMPLES = {
    "E-a1 sigma_1 != sigma_2, printed r misses a chiral reconstruction":
        (CAM_FACING, [(0, 0, 1, 1), (-1, 0, 1, -1)], False, True),
    "E-a2 sigma_1 != sigma_2, printed r claims one that does not exist":
        (CAM_FACING, [(0, 0, 1, 1), (1, 0, 1, -1)], True, False),
    "E-b sigma_1 = sigma_2, the r alternative (printed or corrected) holds but no chiral reconstruction":
        (CAM_SAME, [(1, 0, 1, 1), (1, 0, 1, -1)], True, False),
    "E-c sigma_1 != sigma_2, the n_inf alternative holds but no chiral reconstruction":
        (CAM_FACING, [(0, 0, 1, 1), (2, 0, 1, 1), (-2, 0, 1, 1)], True, False),
}


def theorem_10_printed_check(inst) -> Outcome:
    """There exists a chiral Euclidean reconstruction iff n_inf in K_Q^* ∪ K_{-Q}^* or r := [-2/||t||^2 R^T t; 1] in
    K_Q^* ∪ K_{-Q}^*.

    Theorem 10 as printed on one signed two-view reconstruction: a chiral Euclidean reconstruction exists
    (the independent decision) iff n_inf or r = [-2 R^T t/||t||^2; 1] lies in K_Q^* ∪ K_{-Q}^*."""
    rec = inst["reconstruction"]
    possible, _ = _decided(rec)
    pr = theorem_10_printed(rec)
    return printed_holds(pr == possible, f"the printed condition says {pr}, the decision {possible}",
                         {"printed_condition": pr, "chiral_euclidean_exists": possible, "sigma": rec.signs(),
                          "r_printed": r_printed(rec.cameras[1])})


def theorem_10_evidence() -> Outcome:
    """On each counterexample the printed condition and the decision disagree; each decision is backed by the
    brute force, by Theorem 6 per H_j, and by a verified answer (yes) or per-choice Definition 1 certificates
    (no); the corrected condition agrees."""
    ev = {}
    ok = True
    for name, (cam2, pts, printed_expect, truth_expect) in THEOREM_10_COUNTEREXAMPLES.items():
        rec = two_view(cam2, pts)
        possible, e, problem = _decide(rec)
        ans = make_euclidean_chiral(rec)
        pr, cor = theorem_10_printed(rec), theorem_10_corrected(rec)
        good = (problem is None and rec.is_signed() and is_euclidean(rec) and pr == printed_expect
                and possible == truth_expect and pr != possible and cor == possible)
        ok = ok and good
        ev[name] = {"printed_condition": pr, "chiral_euclidean_exists": possible, "corrected_condition": cor,
                    "sigma": rec.signs(), "r_printed": r_printed(rec.cameras[1]),
                    "r_corrected": r_corrected(rec.cameras[1]), "choice": ans.choice,
                    "H": ans.H if ans.possible else None,
                    "transformed_cameras": ans.transformed.cameras if ans.possible else None,
                    "no_certificate": ans.certificate, "problem": problem}
    return Outcome(ok, "printed Theorem 10 disagrees with the exact decision on 4 instances", ev)


def _counterexample(name: str) -> dict:
    cam2, pts, _, _ = THEOREM_10_COUNTEREXAMPLES[name]
    return {"reconstruction": two_view(cam2, pts)}


@checks("chiral-domain/theorem-10", source("Theorem 10"), "theorem", **theorem_10_part(12),
        erratum=Erratum(
            corrected="With r' := [2/||t||^2 R^T t; 1] (the last row of H_3, eq. (61)): if sigma_1 = sigma_2, a "
                      "chiral Euclidean reconstruction exists iff n_inf in K_Q^* ∪ K_{-Q}^* (q_k4 of one sign, zeros "
                      "allowed); if sigma_1 != sigma_2, iff r' in K_Q^* ∪ K_{-Q}^*.",
            errata_id="E23 seed 000 Theorem 10: wrong sign in r, and the sigma_1 = sigma_2 / sigma_1 != sigma_2 case "
                      "split is missing",
            kind="error", printed_check=theorem_10_printed_check,
            witness=lambda: _counterexample("E-a1 sigma_1 != sigma_2, printed r misses a chiral reconstruction"),
            evidence=theorem_10_evidence))
def check_theorem_10_corrected(inst) -> Outcome:
    """A signed two-view Euclidean reconstruction (A_1 = [I | 0], distinct centres) can be made chiral Euclidean iff
    n_inf in K_Q^* ∪ K_{-Q}^* or r = [-2 R^T t/||t||^2; 1] in K_Q^* ∪ K_{-Q}^*.

    Corrected Theorem 10 against the brute force (and Theorem 6 per H_j, the user-facing answer and the
    projective solver): chiral Euclidean iff [sigma_1 = sigma_2 and n_inf in K_Q^* ∪ K_{-Q}^*] or
    [sigma_1 != sigma_2 and r' in K_Q^* ∪ K_{-Q}^*], r' = [2 R^T t/||t||^2; 1].  Records the printed verdict."""
    rec = inst["reconstruction"]
    possible, ev, problem = _decide(rec)
    cor = theorem_10_corrected(rec)
    ev.update(corrected=cor, printed=theorem_10_printed(rec), sigma=rec.signs())
    return iff(possible, cor, problem or f"corrected {cor}, brute force {possible}", ev, extra=not problem)


EXACTLY_ONE_COUNTEREXAMPLES = {
    "two of the four hold (q_4 > 0 and r^T q > 0), chiral by H_1": (CAM_SAME, [(0, 0, 1, 1), (0, 1, 2, 1)]),
    "all points at infinity: q_4 >= 0 and q_4 <= 0 both hold, chiral by H_1": (CAM_SAME, [(0, 0, 1, 0), (1, 0, 1, 0)]),
}


def exactly_one_printed(inst) -> Outcome:
    """Equivalently, if exactly one of the following holds for all q_i: q_i4 >= 0 or q_i4 <= 0 or r^T q_i >= 0 or r^T
    q_i <= 0.

    The "Equivalently" sentence as printed on one reconstruction: a chiral Euclidean reconstruction exists
    (the independent decision) iff exactly one of 'q_i4 >= 0 for all i', 'q_i4 <= 0 for all i', 'r^T q_i >= 0 for
    all i', 'r^T q_i <= 0 for all i' holds (r printed)."""
    rec = inst["reconstruction"]
    possible, _ = _decided(rec)
    lit = theorem_10_exactly_one(rec)
    return printed_holds(lit["exactly_one"] == possible, f"{lit['count']} of the four statements hold, the "
                                                         f"decision says {possible}", {"literal": lit})


def exactly_one_evidence() -> Outcome:
    """Instances where a chiral Euclidean reconstruction exists (verified answer) but more than one of the four
    printed statements holds (so "exactly one" is false); and in every instance each point satisfies at least two
    of the four per-point inequalities, so the per-point reading ("for all q_i, exactly one holds") is never true."""
    ok, ev = True, {}
    for name, (cam2, pts) in EXACTLY_ONE_COUNTEREXAMPLES.items():
        rec = two_view(cam2, pts)
        ans = make_euclidean_chiral(rec)
        lit = theorem_10_exactly_one(rec)
        possible, e, problem = _decide(rec)
        good = (problem is None and ans.possible and check_euclidean_answer(rec, ans) and possible
                and not lit["exactly_one"] and not lit["per_point_exactly_one"])
        ok = ok and good
        ev[name] = {"literal": lit, "choice": ans.choice, "H": ans.H, "problem": problem}
    return Outcome(ok, "'exactly one' is false on instances that can be made chiral", ev)


@checks("chiral-domain/theorem-10/equivalently", source("Theorem 10, second sentence"), "theorem",
        **theorem_10_part(10),
        erratum=Erratum(corrected="If sigma_1 = sigma_2: iff at least one of 'q_i4 >= 0 for all i', 'q_i4 <= 0 for "
                                  "all i' holds; if sigma_1 != sigma_2: iff at least one of 'r'^T q_i >= 0 for all "
                                  "i', 'r'^T q_i <= 0 for all i' holds, r' = [2/||t||^2 R^T t; 1].",
                        errata_id="E25 seed 000 Theorem 10: 'exactly one of the following holds' should be 'at least "
                                  "one'",
                        kind="error", printed_check=exactly_one_printed,
                        witness=lambda: {"reconstruction": two_view(*EXACTLY_ONE_COUNTEREXAMPLES[
                            "two of the four hold (q_4 > 0 and r^T q > 0), chiral by H_1"])},
                        evidence=exactly_one_evidence))
def check_exactly_one_corrected(inst) -> Outcome:
    """Equivalently, a chiral Euclidean reconstruction exists iff exactly one of 'q_i4 >= 0 for all i', 'q_i4 <= 0 for
    all i', 'r^T q_i >= 0 for all i', 'r^T q_i <= 0 for all i' holds.

    Corrected "equivalently" form: a chiral Euclidean reconstruction exists iff at least one of
    q_k4 >= 0 (all k), q_k4 <= 0 (all k) holds when sigma_1 = sigma_2, resp. at least one of r'^T q_k >= 0,
    r'^T q_k <= 0 (all k) when sigma_1 != sigma_2 — against the brute force; also records the literal count of the
    printed four statements."""
    rec = inst["reconstruction"]
    possible, ev, problem = _decide(rec)
    s1, s2 = rec.signs()
    P = theorem_10_exactly_one(rec, r=r_corrected(rec.cameras[1]))["P"]
    cor = (P[0] or P[1]) if s1 == s2 else (P[2] or P[3])
    ev.update(literal=theorem_10_exactly_one(rec))
    return iff(possible, cor, problem or f"corrected {cor}, brute force {possible}", ev, extra=not problem)


# --- Theorem 11 ---------------------------------------------------------------------------------------------------

@checks("chiral-domain/theorem-11", source("Theorem 11"), "theorem", generate=gen_multi, default_instances=10,
        directions={"if": 2, "only_if": 2})
def check_theorem_11(inst) -> Outcome:
    """A signed Euclidean reconstruction with m > 2 cameras, distinct centres and A_1 = [I | 0] can be made chiral
    Euclidean iff all sigma_i are equal and q_i4 >= 0 for all i or q_i4 <= 0 for all i.

    Theorem 11 (m > 2, A_1 = [I | 0], distinct centres) against the brute force (common solutions of all
    cameras), Theorem 6 per H_j and the answer; and the proof's step: the v_i = -2 R_i^T t_i/||t_i||^2 are pairwise
    distinct, so the brute force's common set is {0}; ±n_inf is in int K*_{sigma C} ∪ int K*_{-sigma C} iff all
    sigma_i are equal."""
    rec = inst["reconstruction"]
    vs = [lemma_9_vector(A) for A in list(rec.cameras)[1:]]
    possible, ev, problem = _decide(rec)
    cond = theorem_11_condition(rec)
    ev.update(condition=cond, sigma=rec.signs())
    if len(set(vs)) != len(vs):
        problem = "two cameras share v_i although their centres differ"
    elif ev["brute_force_V"] != [Vector([0, 0, 0])]:
        problem = problem or f"admissible v's {ev['brute_force_V']} != {{0}}"
    sig, cs = rec.signs(), rec.cameras.centers
    Kp, Km = Cone([c * s for c, s in zip(cs, sig)]), Cone([c * -s for c, s in zip(cs, sig)])
    for h in (N_INF, -N_INF):  # the proof: ±n_inf in int K*_{sigma C} ∪ int K*_{-sigma C} iff all sigma_i equal
        if (bool(Kp.dual_interior_contains(h)) or bool(Km.dual_interior_contains(h))) != (len(set(sig)) == 1):
            problem = problem or "±n_inf membership in int K*_{±sigma C} is not 'all sigma_i equal'"
    return iff(possible, cond, problem or f"condition {cond}, brute force {possible}", ev, extra=not problem)


# --- no finite Euclidean reconstruction, normalisation --------------------------------------------------------------

# --- no finite Euclidean reconstruction ---------------------------------------------------------------------------

def _no_finite(rec: Reconstruction, k: int) -> tuple:
    """Every Euclidean reconstruction projectively equivalent to ``rec`` by a Euclidean-preserving homography has
    point k at infinity: such an H is (positive similarity) x H_j x S (S normalising, affine), and every
    admissible H_j found by the brute force sends the normalised q_k to infinity."""
    nrm = normalise(rec)
    rn = nrm.reconstruction
    if nrm.S.row(3) != N_INF:
        return False, "normalisation is not affine"
    bf = brute_force(rn)
    q = rn.points[k]
    hs = []
    for v in bf["V"]:
        for d in DELTAS:
            H = homography_inverse(v, d).inverse()
            hs.append((H @ q)[3])
    return all(x == 0 for x in hs), {"admissible_v": bf["V"], "last_coordinates": hs}


NO_FINITE_EXAMPLES = {
    "three views, a point at infinity": {
        "cameras": [I34, [[0, -1, 0, 1], [1, 0, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 1]]],
        "points": [(0, 0, 1, 1), (1, 1, 1, 0)], "infinite": 1},
    "two views, a point at infinity orthogonal to the baseline": {
        "cameras": [I34, CAM_SAME], "points": [(0, 0, 1, 1), (0, 1, 1, 0)], "infinite": 1},
}


def _finite_making(rec: Reconstruction):
    """A homography H = [[I, 0], [h^T]] (h_4 = 1) with h^T q_k != 0 and h^T c_i != 0: the projective reconstruction
    (A H^{-1}, H Q) is finite with finite cameras (seed 000 §5.1, [9]); small integer search."""
    from itertools import product

    for a, b, c in product(range(-3, 4), repeat=3):
        h = Vector([a, b, c, 1])
        if all(h.dot(q) != 0 for q in rec.points) and all(h.dot(x) != 0 for x in rec.cameras.centers):
            return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(h)])
    return None


def gen_no_finite(src) -> dict:
    """Random instances: m = 3 (any point at infinity) or m = 2 with the point at infinity orthogonal to
    R^T t (the direction of the baseline in camera 1's frame)."""
    for _ in range(100):
        m = src.choice((2, 3))
        rec = euclidean_signed_reconstruction(src, m=m, n=1, modes={"q4": "pos", "r": "free", "r'": "free"},
                                              infinite=False)
        arr = rec.cameras
        d = gen.integer_vector(src, 3, 5)
        if m == 2:
            b = arr[1].G.T @ arr[1].t
            d = d - b * (d.dot(b) / b.dot(b))
            if all(x == 0 for x in d):
                continue
        q = Vector(list(d) + [0])
        if all(A.principal_plane.dot(q) != 0 for A in arr):
            return {"cameras": [A.matrix.to_strings() for A in arr],
                    "points": [p.to_strings() for p in rec.points] + [q.to_strings()], "infinite": 1}
    raise gen.GenerationFailed("no admissible point at infinity")


@checks("chiral-domain/section-5.2/no-finite-reconstruction", source("text before Theorem 10"), "text claim",
        generate=gen_no_finite, examples=NO_FINITE_EXAMPLES, default_instances=6)
def check_no_finite(inst) -> Outcome:
    """Unlike for projective reconstructions, a Euclidean reconstruction need not have a finite one.

    The text's claim: a Euclidean reconstruction need not have a finite one.  On the instance: a Euclidean
    reconstruction (of its own image data) with a point at infinity such that every Euclidean reconstruction
    projectively equivalent to it (Lemma 9 / brute force) keeps that point at infinity — while some projective
    homography makes it finite (the projective statement [9])."""
    rec = Reconstruction([Camera(A) for A in inst["cameras"]], [Vector(q) for q in inst["points"]])
    k = inst["infinite"]
    if not is_euclidean(rec) or rec.points[k][3] != 0:
        return Outcome(False, "not a Euclidean reconstruction with an infinite point")
    ok, ev = _no_finite(rec, k)
    H = _finite_making(rec)
    finite_proj = H is not None and all((H @ q)[3] != 0 for q in rec.points) and all(
        A.transformed(H).is_finite for A in rec.cameras)
    return Outcome(ok is True and finite_proj, "", {"evidence": ev, "projective_H_making_it_finite": H})


def gen_general(src) -> dict:
    """An un-normalised Euclidean reconstruction (any points off the principal planes, some at infinity; not
    necessarily signed or chiral) and a positive scale."""
    m = src.integer(2, 4)
    for _ in range(50):
        try:
            arr = Arrangement([gen.euclidean_camera(src, 4) for _ in range(m)])
        except Exception:
            continue
        pts = []
        while len(pts) < src.integer(1, 5) or not pts:
            q = gen.integer_vector(src, 4, 5)
            if src.integer(0, 3) == 0:
                q = Vector(list(q[0:3]) + [0])
            if not q.is_zero() and all(A.principal_plane.dot(q) != 0 for A in arr):
                pts.append(q)
        return {"reconstruction": Reconstruction(arr, pts), "scale": fmpq(src.integer(1, 5), src.integer(1, 5))}
    raise gen.GenerationFailed("no Euclidean arrangement")


@checks("chiral-domain/section-5.2/normalisation", source("text before Theorem 10 (Proposition 10 of [6])"),
        "text claim", generate=gen_general, default_instances=15)
def check_normalisation(inst) -> Outcome:
    """A similarity makes A_1 = [I | 0] without affecting chirality.

    Proposition 10 of [6] as §5.2 uses it: the similarity S = [[s R_1, s t_1], [0, 1]] (s > 0) gives
    A_1 S^{-1} s = [I | 0] exactly, keeps every camera exactly Euclidean, and changes no chirality: every point's
    Definition 1 verdict, every sigma_ik and every sign of q_k4 are unchanged (points at infinity included).
    Contrast: composing with the reflection diag(1, 1, -1, 1) (det < 0) reverses the verdict of every finite point
    that is in front of all cameras."""
    rec, s = inst["reconstruction"], inst["scale"]
    nrm = normalise(rec, s)
    rn = nrm.reconstruction
    if rn.cameras[0].matrix != Matrix(I34) or not is_euclidean(rn):
        return Outcome(False, "normalised cameras are not [I | 0] and Euclidean")
    for k, (q, qn) in enumerate(zip(rec.points, rn.points)):
        if decide_definition_1(q, rec.cameras).inside != decide_definition_1(qn, rn.cameras).inside:
            return Outcome(False, f"point {k} changed chirality", {"S": nrm.S})
        if q[3] * qn[3] < 0 or (q[3] == 0) != (qn[3] == 0):
            return Outcome(False, "a sign of q_4 changed")
    if rec.sigma_matrix() != rn.sigma_matrix():
        return Outcome(False, "sigma changed")
    F = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]])
    arrF = rec.cameras.transformed(F)
    for q in rec.points:
        if q[3] != 0 and all(A.depth_sign(q) == 1 for A in rec.cameras):
            if decide_definition_1(F @ q, arrF).inside:
                return Outcome(False, "a negative-determinant similarity preserved chirality")
    return Outcome(True, "", {"S": nrm.S})

