"""Seed 000 §7, "Proofs from Section 5.2": Definition 8 and the sign step, Lemma 9, the homographies (58)–(61),
Lemma 10, and the last rows of H_3, H_4 in the proof of Theorem 10 (erratum E24).  The independent decision and
the instances are in :mod:`._euclidean`.
"""

from __future__ import annotations

from flint import fmpq

from ...chirality.domain import decide_definition_1
from ...chirality.euclidean import (admissible_choices, homography_inverse, is_euclidean_camera, is_quasi_euclidean,
                                    is_rotation, lemma_9_vector, normalise, printed_choices, r_corrected, r_printed,
                                    sign_step)
from ...cones.cone import Cone
from ...geometry import Arrangement, Camera
from ...numbers import Matrix, Vector, identity
from ..base import Erratum, Outcome, checks
from ._common import iff, printed_holds, sources
from ._euclidean import (CAM_SAME, I4, _decide, cross_matrix, decide_all, gen_camera, gen_two_views, gen_views,
                         printed_58_61, quasi_euclidean_solutions, two_view)

source = sources("§7 (proofs from Section 5.2)")


# --- Definition 8 and the sign step -------------------------------------------------------------------------------

@checks("chiral-domain/definition-8", source("Definition 8 and the text after it"), "definition", generate=gen_views,
        default_instances=12)
def check_definition_8(inst) -> Outcome:
    """A = [U | t] is quasi-Euclidean if U U^T = I; multiplying each A_i of a chiral quasi-Euclidean reconstruction by
    sign(det U_i) gives a chiral Euclidean reconstruction.

    Definition 8 and the text after it: each admissible A_i H_j^{-1} is quasi-Euclidean (U U^T = I, so
    det U = ±1); multiplying A_i by sign(det U_i) gives exactly [R | t] with R in SO(3) and does not change the
    chiral domain: every point has the same Definition 1 verdict before and after (also for a random nonzero
    scale), so a chiral quasi-Euclidean reconstruction becomes a chiral Euclidean one."""
    rec = normalise(inst["reconstruction"]).reconstruction
    dets = []
    for ch in admissible_choices(rec):
        cams = [Camera(A.matrix @ ch.H_inv) for A in rec.cameras]
        if not all(is_quasi_euclidean(A) and A.det_G in (1, -1) for A in cams):
            return Outcome(False, f"{ch.name}: a transformed camera is not quasi-Euclidean")
        dets += [A.det_G for A in cams]
        fixed, signs = sign_step(cams)
        if not all(is_euclidean_camera(A) for A in fixed):
            return Outcome(False, f"{ch.name}: the sign step does not give Euclidean cameras")
        scaled = [A.scaled(fmpq(-3, 2)) for A in cams]
        pts = [ch.H @ q for q in rec.points]
        for arrs in (Arrangement(fixed), Arrangement(scaled)):
            for q in pts:
                if decide_definition_1(q, Arrangement(cams)).inside != decide_definition_1(q, arrs).inside:
                    return Outcome(False, f"{ch.name}: rescaling a camera changed chirality")
    return Outcome(True, "", {"det_U": sorted(set(dets))})



# --- Lemma 9 ------------------------------------------------------------------------------------------------------

def _proof_identities_hold(A, v) -> bool:
    """The displays of the printed proof of Lemma 9 at v: the expansion of U^T U for U = R + t v^T, and (57)."""
    R, t = A.G, A.t
    c = -(R.T @ t)
    U = R + Matrix.from_columns([t]) @ Matrix.from_rows([v])
    vt = Matrix.from_columns([v])
    rhs = identity(3) + vt @ Matrix.from_rows([R.T @ t]) + Matrix.from_columns([R.T @ t]) @ vt.T \
        + vt @ vt.T * t.dot(t)
    M = -(vt @ Matrix.from_rows([c])) - Matrix.from_columns([c]) @ vt.T + vt @ vt.T * c.dot(c)
    kappa = c.dot(c) * v.dot(v) - c.dot(v)
    return U.T @ U == rhs and M @ v == v * kappa - c * v.dot(v)


@checks("chiral-domain/lemma-9", source("Lemma 9"), "lemma", expected="proved",
        statement="For A = [R | t] Euclidean, t != 0, H^{-1} = [[I, 0], [v^T, delta]]: A H^{-1} is quasi-Euclidean "
                  "iff v = 0 or v = -2 R^T t / ||t||^2.",
        generate=gen_camera, proof="chiral_domain_lemma_9", default_instances=12, directions={"if": 3, "only_if": 3})
def check_lemma_9(inst) -> Outcome:
    """Lemma 9 at the instance's v (0, v* = -2 R^T t / ||t||^2 or a random v): [R + t v^T | delta t] is
    quasi-Euclidean (computed directly) iff v is 0 or v* (the direction the instance exercises); on every
    instance also both ways in full: v = 0 and v* give quasi-Euclidean cameras for the given delta, and the real
    solution set of (R + t v^T)^T (R + t v^T) = mu I, computed by a Gröbner basis with mu free, is exactly
    {0, v*} (with mu = 1); the identities of the printed proof (the expansion of U^T U and (57)) hold at the
    random v and at v*."""
    A, delta, v = inst["camera"], inst["delta"], inst["v"]
    vstar = lemma_9_vector(A)
    left = is_quasi_euclidean(Camera(A.matrix @ homography_inverse(v, delta)))
    both = all(is_quasi_euclidean(Camera(A.matrix @ homography_inverse(u, delta))) for u in (Vector([0, 0, 0]), vstar))
    sols = quasi_euclidean_solutions(A)
    solution_set = {u for u, _ in sols} == {Vector([0, 0, 0]), vstar} and all(mu == 1 for _, mu in sols)
    identities = all(_proof_identities_hold(A, u) for u in (inst["v_random"], vstar))
    problem = ("v = 0 or v* does not give a quasi-Euclidean camera" if not both else
               f"solution set {sols} != {{0, v*}}" if not solution_set else
               "an identity of the printed proof fails on the instance" if not identities else "")
    return iff(left, v in (Vector([0, 0, 0]), vstar), problem or f"v = {v}: quasi-Euclidean {left}",
               {"v": v, "v_star": vstar, "solutions": sols}, extra=not problem)


# --- the homographies (58)-(61) -----------------------------------------------------------------------------------

@checks("chiral-domain/section-5.2/homographies-58-61", source("(58)-(61) and the text after them"), "text claim",
        generate=gen_two_views, default_instances=10, directions={"if": 2, "only_if": 2})
def check_homographies(inst) -> Outcome:
    """(60)-(61) are the inverses of (58)-(59); they keep A_1 = [I | 0] and make A_2 quasi-Euclidean (identity,
    reflection, the twisted pairs); a two-view Euclidean reconstruction can be made chiral iff one of (A H_i^{-1}, H_i
    Q) is chiral (|delta| = 1 without loss).

    (58)-(61) as printed: H_j H_j^{-1} = I; det H_j^{-1} = ±1 (1, -1, 1, -1); A_1 H_j^{-1} = [I | 0] and
    A_2 H_j^{-1} quasi-Euclidean; after the sign step camera 2 is [R' | t'] with [t']_x R' = ±[t]_x R, and the four
    (R', t') are (R, t), (R, -t), (R_a R, -t), (R_a R, t) with R_a = 2 t t^T/||t||^2 - I (the twisted pairs);
    the text after (61): the reconstruction can be made chiral by an admissible homography iff one of the four
    (A H_j^{-1}, H_j Q) is chiral (brute force over all admissible v and several delta)."""
    rec = normalise(inst["reconstruction"]).reconstruction
    A1, A2 = rec.cameras
    P = printed_58_61(A2)
    R, t = A2.G, A2.t
    Ra = Matrix.from_columns([t]) @ Matrix.from_rows([t]) * (fmpq(2) / t.dot(t)) - identity(3)
    expected = {"H_1": (R, t), "H_2": (R, -t), "H_3": (Ra @ R, -t), "H_4": (Ra @ R, t)}
    E = cross_matrix(t) @ R
    for name in ("H_1", "H_2", "H_3", "H_4"):
        Hi, H = P["H_inv"][name], P["H"][name]
        if H @ Hi != I4 or Hi.det() != (1 if name in ("H_1", "H_3") else -1):
            return Outcome(False, f"{name}: (60)-(61) is not the inverse of (58)-(59), or det H^-1 wrong")
        if A1.matrix @ Hi != A1.matrix:
            return Outcome(False, f"{name}: A_1 H^-1 != [I | 0]")
        C2 = Camera(A2.matrix @ Hi)
        if not is_quasi_euclidean(C2):
            return Outcome(False, f"{name}: A_2 H^-1 is not quasi-Euclidean")
        (F2,), _ = sign_step([C2])
        Rp, tp = F2.G, F2.t
        if not is_rotation(Rp) or (Rp, tp) != expected[name]:
            return Outcome(False, f"{name}: camera 2 becomes {F2}, not the twisted-pair form {expected[name]}")
        Ep = cross_matrix(tp) @ Rp
        if Ep != E and Ep != -E:
            return Outcome(False, f"{name}: essential matrix changed beyond sign")
    lib = {ch.name: (ch.H_inv, ch.H) for ch in printed_choices(A2)}
    if any(lib[k] != (P["H_inv"][k], P["H"][k]) for k in lib):
        return Outcome(False, "the library's choices differ from the printed (58)-(61)")
    possible, ev, problem = _decide(rec)
    four = any(decide_all(rec, P["H_inv"][k], P["H"][k]) for k in P["H"])
    return iff(possible, four, problem or "four choices vs brute force", ev, extra=not problem)



# --- Lemma 10 -----------------------------------------------------------------------------------------------------

@checks("chiral-domain/lemma-10", source("Lemma 10"), "lemma", generate=gen_two_views, default_instances=20)
def check_lemma_10(inst) -> Outcome:
    """sigma_1 = sigma_2: h_1, h_2 in int K*_{sigma C} ∪ int K*_{-sigma C} and h_3, h_4 not; sigma_1 != sigma_2: the
    reverse; with the values (62)-(65).

    Lemma 10 with h_j the last rows of the printed (60)-(61): the values (62)-(65) of h_j^T sigma_i c_i exactly
    as printed (c_i the normalised centres), and (1) sigma_1 = sigma_2: h_1, h_2 in int K*_{sigma C} ∪
    int K*_{-sigma C}, h_3, h_4 not; (2) sigma_1 != sigma_2: the reverse — membership decided by the cone
    module (K_{sigma C} pointed, interior of the dual)."""
    rec = normalise(inst["reconstruction"]).reconstruction
    A2 = rec.cameras[1]
    s1, s2 = rec.signs()
    c1, c2 = rec.cameras.centers
    P = printed_58_61(A2)
    h = {k: P["H"][k].row(3) for k in P["H"]}
    printed = {"H_1": (s1, s2), "H_2": (-s1, -s2), "H_3": (s1, -s2), "H_4": (-s1, s2)}
    for k, (a, b) in printed.items():
        if (h[k].dot(c1 * s1), h[k].dot(c2 * s2)) != (a, b):
            return Outcome(False, f"(62)-(65) fail for {k}: {(h[k].dot(c1 * s1), h[k].dot(c2 * s2))} != {(a, b)}")
    Kp, Km = Cone([c1 * s1, c2 * s2]), Cone([c1 * -s1, c2 * -s2])
    member = {k: bool(Kp.dual_interior_contains(h[k])) or bool(Km.dual_interior_contains(h[k])) for k in h}
    want = {"H_1": s1 == s2, "H_2": s1 == s2, "H_3": s1 != s2, "H_4": s1 != s2}
    return Outcome(member == want, "" if member == want else f"membership {member} != Lemma 10 {want}",
                   {"sigma": (s1, s2), "member": member})



# --- the last rows of H_3, H_4 in the proof of Theorem 10 ---------------------------------------------------------

def h3_rows_printed(inst) -> Outcome:
    """h_3 = [-2/||t||^2 R^T t; 1] and h_4 = -[-2/||t||^2 R^T t; 1] (the last rows of H_3, H_4).

    The proof's h_3 = [-2/||t||^2 R^T t; 1] = (v, 1) and h_4 = -h_3 = (-v, -1), on one reconstruction: are
    they the last rows of H_3 and H_4 of (61)?"""
    A2 = normalise(inst["reconstruction"]).reconstruction.cameras[1]
    P = printed_58_61(A2)
    h3 = r_printed(A2)
    rows = {"H_3": P["H"]["H_3"].row(3), "H_4": P["H"]["H_4"].row(3)}
    ok = rows["H_3"] == h3 and rows["H_4"] == -h3
    return printed_holds(ok, f"printed h_3 = {h3.to_strings()}, h_4 = {(-h3).to_strings()}; last rows of H_3, H_4: "
                             f"{rows['H_3'].to_strings()}, {rows['H_4'].to_strings()}",
                         {"printed_h3": h3, "printed_h4": -h3, "last_rows": rows})


def h3_rows_evidence() -> Outcome:
    """The proof's h_3 = [-2 R^T t/||t||^2; 1] = (v, 1) and h_4 = -h_3 = (-v, -1) are not the last rows of (61)
    whenever t != 0: for A_2 = [I | (1, 0, 0)] (v = (-2, 0, 0)), the last rows of H_3 and H_4 are (2, 0, 0, 1) and
    (-2, 0, 0, -1); with the printed h_3 in place of H_3's, (64) would read h_3^T sigma_2 c_2 = 3 sigma_2, not
    -sigma_2.  The printed h_3 is the last row of H_3^{-1}; the printed h_4 is the last row of neither H_4 nor
    H_4^{-1}: H_4 is an involution (H_4 = H_4^{-1}), with last row (v, -1)."""
    A2 = Camera(CAM_SAME)
    P = printed_58_61(A2)
    h3 = r_printed(A2)
    v = P["v"]
    c2 = A2.center
    H3, H4, H3inv, H4inv = P["H"]["H_3"], P["H"]["H_4"], P["H_inv"]["H_3"], P["H_inv"]["H_4"]
    vm1 = Vector(list(v) + [-1])
    ok = (H3.row(3) != h3 and H4.row(3) != -h3 and h3.dot(c2) == 3 and H3.row(3).dot(c2) == -1
          and H3inv.row(3) == h3 and H4 == H4inv and H4 @ H4 == I4 and H4inv.row(3) == vm1 and vm1 != -h3)
    return Outcome(ok, "h_3 = (2, 0, 0, 1) != (-2, 0, 0, 1) (the last row of H_3^{-1}); h_4 = (-2, 0, 0, -1) != "
                       "(2, 0, 0, -1) (the last row of H_4 = H_4^{-1})",
                   {"printed_h3": h3, "printed_h4": -h3, "last_row_H3": H3.row(3), "last_row_H4": H4.row(3),
                    "last_row_H3_inverse": H3inv.row(3), "last_row_H4_inverse": H4inv.row(3),
                    "h3_dot_c2": h3.dot(c2)})


@checks("chiral-domain/theorem-10/proof-last-rows", source("proof of Theorem 10"), "text claim", generate=gen_two_views,
        default_instances=10,
        erratum=Erratum(
            corrected="By (61) the last rows are h_3 = (-v, 1) = [2/||t||^2 R^T t; 1] and h_4 = (v, -1) = -h_3.  The "
                      "printed h_3 = (v, 1) is the last row of H_3^{-1}; the printed h_4 = (-v, -1) is the last row "
                      "of neither H_4 nor H_4^{-1} (H_4 = H_4^{-1}, last row (v, -1)).  h_3^T x = 0 is the "
                      "perpendicular bisector plane of the two centres.",
            errata_id="E24 seed 000 proof of Theorem 10: the printed h_3, h_4 are not the last rows of H_3, H_4",
            kind="error", printed_check=h3_rows_printed,
            witness=lambda: {"reconstruction": two_view(CAM_SAME, [(0, 0, 1, 1), (0, 1, 2, 1)])},
            evidence=h3_rows_evidence))
def check_h3_rows(inst) -> Outcome:
    """In the proof of Theorem 10, h_3 = [-2/||t||^2 R^T t; 1] and h_4 = -h_3 are the last rows of H_3, H_4.

    Corrected proof of Theorem 10: the last rows of the printed H_3, H_4 (61) are r' = (-v, 1) =
    [2 R^T t/||t||^2; 1] and -r' (so the plane sent to infinity is the perpendicular bisector of the centres:
    r'^T (c_1 + c_2)/2 = 0)."""
    rec = normalise(inst["reconstruction"]).reconstruction
    A2 = rec.cameras[1]
    P = printed_58_61(A2)
    rp = r_corrected(A2)
    c1, c2 = rec.cameras.centers
    mid = (c1 + c2) * fmpq(1, 2)
    ok = P["H"]["H_3"].row(3) == rp and P["H"]["H_4"].row(3) == -rp and rp.dot(mid) == 0
    return Outcome(ok, "", {"h_3": rp})
