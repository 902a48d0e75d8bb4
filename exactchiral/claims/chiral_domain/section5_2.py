"""Seed 000 §5.2 and its §7 proofs: Euclidean reconstructions, Definition 8, Lemma 9, the homographies (58)–(61),
Lemma 10, Theorems 10 and 11, the normalisation A_1 = [I | 0] and the claim that a Euclidean reconstruction need
not have a finite one.

Every statement is checked as printed against decisions that do not use it:

* **brute force over the admissible homographies** (:func:`brute_force`): for each camera A_i = [R_i | t_i]
  (i >= 2) the real solutions (v, mu) of (R_i + t_i v^T)^T (R_i + t_i v^T) = mu I — A_i H^{-1} a nonzero multiple
  of a quasi-Euclidean camera — are computed by a lex Gröbner basis in sympy (not from Lemma 9's formula); the
  admissible v are those common to every camera; for each v and delta in {1, -1, 2, -1/3}
  the transformed cameras are checked to be positive multiples of Euclidean cameras after the sign step, and
  chirality is decided by Definition 1 directly (:func:`~exactchiral.chirality.domain.decide_definition_1`);
* **Theorem 6 / 7** for each specific H_j (h_j in S_1 for delta_j > 0, S_2 for delta_j < 0, exactly as printed,
  :func:`~exactchiral.chirality.cheiral.in_printed_S`), and the projective solver
  :func:`~exactchiral.chirality.cheiral.make_chiral` (a Euclidean answer is in particular a projective one).

Instances: two views with sigma_1 = sigma_2 and sigma_1 != sigma_2, m = 3..5 views with equal and unequal signs,
points at infinity, points on the plane that H_3 sends to infinity, sign patterns of q_4 and of r^T q forced
uniform, mixed or free (:func:`~exactchiral.chirality.euclidean.euclidean_signed_reconstruction`).
"""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...chirality.cheiral import in_printed_S, make_chiral
from ...chirality.domain import decide_definition_1
from ...chirality.euclidean import (
    admissible_choices, check_euclidean_answer, euclidean_signed_reconstruction, homography_inverse,
    is_euclidean, is_euclidean_camera, is_euclidean_up_to_positive_scale, is_quasi_euclidean,
    is_rotation, lemma_9_vector, make_euclidean_chiral, normalise, printed_choices, r_corrected, r_printed,
    sign_step, theorem_10_corrected, theorem_10_exactly_one, theorem_10_printed, theorem_11_condition)
from ...chirality.reconstruction import Reconstruction
from ...cones.cone import Cone
from ...geometry import N_INF, Arrangement, Camera
from ...numbers import Matrix, Vector, identity
from ..base import Erratum, Outcome, Source, claim, register

S52 = "§5.2"
S7 = "§7 (proofs from Section 5.2)"
DELTAS = (fmpq(1), fmpq(-1), fmpq(2), fmpq(-1, 3))
I4 = identity(4)


def _src(section: str, number: str) -> Source:
    return Source("000", section, number)


# --- the independent decision: brute force over the admissible homographies -----------------------------------

def quasi_euclidean_solutions(A) -> list:
    """All real (v, mu) with (R + t v^T)^T (R + t v^T) = mu I, mu > 0, for A = [R | t]: a lex Gröbner basis in
    sympy, then its (finitely many) solutions.  Raises if a real solution is irrational or the set is infinite
    (neither happens when Lemma 9 holds; an exception is a failure of the check, never hidden)."""
    import sympy as sp

    R = sp.Matrix(A.G.to_sympy())
    t = sp.Matrix(A.t.to_sympy())
    v = sp.Matrix(sp.symbols("v1:4"))
    mu = sp.Symbol("mu")
    U = R + t * v.T
    eqs = list(U.T * U - mu * sp.eye(3))
    G = sp.groebner(eqs, *v, mu, order="lex")
    if list(G.exprs) == [1]:
        return []
    sols = sp.solve(list(G.exprs), list(v) + [mu], dict=True)
    out = []
    for s in sols:
        if len(s) < 4:
            raise ValueError(f"infinitely many solutions {s}")
        vals = [s[x] for x in list(v) + [mu]]
        if not all(x.is_real for x in vals):
            continue
        if not all(x.is_Rational for x in vals):
            raise ValueError(f"irrational real solution {vals}")
        if vals[3] > 0:
            out.append((Vector([fmpq(int(x.p), int(x.q)) for x in vals[:3]]), fmpq(int(vals[3].p), int(vals[3].q))))
    return out


def brute_force(rec_n: Reconstruction) -> dict:
    """For a reconstruction with A_1 = [I | 0]: every admissible v (common real solutions of all cameras), every
    delta in DELTAS, whether (A H^{-1} (signed), H Q) is a chiral reconstruction with every camera a positive
    multiple of a Euclidean one (Definition 1 decided directly)."""
    sets = []
    mus = []
    for A in list(rec_n.cameras)[1:]:
        sols = quasi_euclidean_solutions(A)
        sets.append({v for v, _ in sols})
        mus += [m for _, m in sols]
    V = set.intersection(*sets) if sets else {Vector([0, 0, 0])}
    results = []
    for v in sorted(V, key=lambda x: [str(e) for e in x.to_strings()]):
        for d in DELTAS:
            Hi = homography_inverse(v, d)
            H = Hi.inverse()
            cams = []
            euclid = True
            for A in rec_n.cameras:
                M = A.matrix @ Hi
                G = M[:, 0:3]
                M = M * (1 if G.det() > 0 else -1)
                euclid = euclid and is_euclidean_up_to_positive_scale(M)
                cams.append(Camera(M))
            arr = Arrangement(cams)
            chiral = all(decide_definition_1(H @ q, arr).inside for q in rec_n.points)
            results.append({"v": v, "delta": d, "euclidean": euclid, "chiral": chiral})
    return {"V": sorted(V, key=lambda x: [str(e) for e in x.to_strings()]), "mu": mus, "results": results,
            "possible": any(r["chiral"] and r["euclidean"] for r in results)}


def _theorem_6_per_choice(rec_n: Reconstruction) -> dict:
    """Theorem 6 applied to each admissible H_j: chiral iff h_j in S_1 (delta_j > 0) / S_2 (delta_j < 0)."""
    return {ch.name: in_printed_S(rec_n, ch.h, 1 if ch.delta > 0 else 2) for ch in admissible_choices(rec_n)}


def _theorem_7_criterion(rec_n: Reconstruction) -> bool:
    """The criterion of the proofs of Theorems 10 and 11 (through Theorem 7): some admissible last row h_j lies
    in K_Q^* ∩ (int K*_{sigma C} ∪ int K*_{-sigma C}) — cones decided by the cone module."""
    sig, cs = rec_n.signs(), rec_n.cameras.centers
    Kq = Cone(list(rec_n.points))
    Kp, Km = Cone([c * s for c, s in zip(cs, sig)]), Cone([c * -s for c, s in zip(cs, sig)])
    return any(bool(Kq.dual_contains(ch.h)) and (bool(Kp.dual_interior_contains(ch.h))
                                                 or bool(Km.dual_interior_contains(ch.h)))
               for ch in admissible_choices(rec_n))


def _decide(rec_n: Reconstruction) -> tuple:
    """(possible, evidence, problem): the brute force, the per-choice Theorem 6 test and the user-facing answer,
    cross-checked; ``problem`` is a string when they disagree."""
    bf = brute_force(rec_n)
    th6 = _theorem_6_per_choice(rec_n)
    ans = make_euclidean_chiral(rec_n, frame="normalised")
    per = {ch.name: decide_all(rec_n, ch.H_inv, ch.H) for ch in admissible_choices(rec_n)}
    ev = {"brute_force_V": bf["V"], "brute_force_possible": bf["possible"], "theorem_6": th6, "answer": ans.choice}
    if not all(r["euclidean"] for r in bf["results"]):
        return bf["possible"], ev, "an admissible v does not give Euclidean cameras"
    if per != th6:
        return bf["possible"], ev, f"Definition 1 per choice {per} != Theorem 6 per choice {th6}"
    t7 = _theorem_7_criterion(rec_n)
    ev["theorem_7_criterion"] = t7
    if t7 != bf["possible"]:
        return bf["possible"], ev, f"Theorem 7 criterion {t7} != brute force {bf['possible']}"
    if ans.possible != bf["possible"]:
        return bf["possible"], ev, f"make_euclidean_chiral {ans.possible} != brute force {bf['possible']}"
    if ans.possible and not check_euclidean_answer(rec_n, ans):
        return bf["possible"], ev, "the answer does not verify"
    for r in bf["results"]:  # |delta| = 1 is no loss (text after Lemma 9)
        same = [s for s in bf["results"] if s["v"] == r["v"] and (s["delta"] > 0) == (r["delta"] > 0)]
        if len({s["chiral"] for s in same}) != 1:
            return bf["possible"], ev, "chirality depends on |delta|"
    if bf["possible"]:
        proj = make_chiral(rec_n)
        if not proj.possible:
            return bf["possible"], ev, "Euclidean-chiral but the projective solver says impossible"
    return bf["possible"], ev, None


# --- generators -------------------------------------------------------------------------------------------------

def gen_two_views(src) -> dict:
    sig = src.choice(((1, 1), (-1, -1), (1, -1), (-1, 1)))
    rec = euclidean_signed_reconstruction(src, m=2, n=src.integer(1, 5), sigma=sig)
    return {"reconstruction": rec}


def gen_multi(src) -> dict:
    m = src.integer(3, 5)
    s0 = src.choice((1, -1))
    sig = [s0] * m if src.boolean() else None
    return {"reconstruction": euclidean_signed_reconstruction(src, m=m, n=src.integer(1, 4), sigma=sig)}


def gen_views(src) -> dict:
    return gen_two_views(src) if src.boolean() else gen_multi(src)


def gen_camera(src) -> dict:
    kind = src.choice(("random", "random", "identity-rotation", "axis-translation"))
    if kind == "identity-rotation":
        R = identity(3)
    else:
        R = gen.rotation(src)
    t = gen.rational_vector(src, 3, 5)
    if kind == "axis-translation":
        k = src.integer(0, 2)
        t = Vector([src.choice((-3, -1, 2, 5)) if i == k else 0 for i in range(3)])
    A = Camera(Matrix([list(R.row(i)) + [t[i]] for i in range(3)]))
    return {"camera": A, "delta": gen.rational(src, 5) or fmpq(1), "v_random": gen.rational_vector(src, 3, 4),
            "kind": kind}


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


# --- Definition 8 and the sign step -------------------------------------------------------------------------------

def check_definition_8(inst) -> Outcome:
    """Definition 8 and the text after it: each admissible A_i H_j^{-1} is quasi-Euclidean (U U^T = I, so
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

def check_lemma_9(inst) -> Outcome:
    """Lemma 9 both ways on one camera: (if) v = 0 and v = -2 R^T t / ||t||^2 make [R + t v^T | delta t]
    quasi-Euclidean for the given delta; (only if) the real solution set of (R + t v^T)^T (R + t v^T) = mu I,
    computed by a Gröbner basis with mu free, is exactly {0, -2 R^T t/||t||^2} (and mu = 1); a random other v
    fails; the identities of the printed proof (the expansion of U^T U and (57)) hold on the instance."""
    A, delta = inst["camera"], inst["delta"]
    R, t = A.G, A.t
    vstar = (R.T @ t) * (fmpq(-2) / t.dot(t))
    for v in (Vector([0, 0, 0]), vstar):
        if not is_quasi_euclidean(Camera(A.matrix @ homography_inverse(v, delta))):
            return Outcome(False, f"v = {v} does not give a quasi-Euclidean camera")
    sols = quasi_euclidean_solutions(A)
    got = {v for v, _ in sols}
    if got != {Vector([0, 0, 0]), vstar} or any(mu != 1 for _, mu in sols):
        return Outcome(False, f"solution set {sols} != {{0, v*}}", {"solutions": sols, "v_star": vstar})
    w = inst["v_random"]
    if w not in got and is_quasi_euclidean(Camera(A.matrix @ homography_inverse(w, delta))):
        return Outcome(False, f"v = {w} outside {{0, v*}} gives a quasi-Euclidean camera")
    c = -(R.T @ t)
    for v in (w, vstar):
        U = R + Matrix.from_columns([t]) @ Matrix.from_rows([v])
        lhs = U.T @ U
        vt = Matrix.from_columns([v])
        rhs = identity(3) + vt @ Matrix.from_rows([R.T @ t]) + Matrix.from_columns([R.T @ t]) @ vt.T \
            + vt @ vt.T * t.dot(t)
        M = -(vt @ Matrix.from_rows([c])) - Matrix.from_columns([c]) @ vt.T + vt @ vt.T * c.dot(c)
        kappa = c.dot(c) * v.dot(v) - c.dot(v)
        if lhs != rhs or M @ v != v * kappa - c * v.dot(v):
            return Outcome(False, "an identity of the printed proof fails on the instance")
    return Outcome(True, "", {"v_star": vstar, "solutions": sols})


# --- the homographies (58)-(61) -----------------------------------------------------------------------------------

def printed_58_61(A2) -> dict:
    """H_j^{-1} (58)-(59) and H_j (60)-(61) built from the printed block formulas, v = -2 R^T t / ||t||^2."""
    v = lemma_9_vector(A2)

    def block(row, d):
        return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(row) + [d]])
    z = [0, 0, 0]
    Hinv = {"H_1": block(z, 1), "H_2": block(z, -1), "H_3": block(v, 1), "H_4": block(v, -1)}
    H = {"H_1": block(z, 1), "H_2": block(z, -1), "H_3": block(-v, 1), "H_4": block(v, -1)}
    return {"v": v, "H_inv": Hinv, "H": H}


def _cross(t: Vector) -> Matrix:
    return Matrix([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]])


def check_homographies(inst) -> Outcome:
    """(58)-(61) as printed: H_j H_j^{-1} = I; det H_j^{-1} = ±1 (1, -1, 1, -1); A_1 H_j^{-1} = [I | 0] and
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
    E = _cross(t) @ R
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
        Ep = _cross(tp) @ Rp
        if Ep != E and Ep != -E:
            return Outcome(False, f"{name}: essential matrix changed beyond sign")
    lib = {ch.name: (ch.H_inv, ch.H) for ch in printed_choices(A2)}
    if any(lib[k] != (P["H_inv"][k], P["H"][k]) for k in lib):
        return Outcome(False, "the library's choices differ from the printed (58)-(61)")
    possible, ev, problem = _decide(rec)
    if problem:
        return Outcome(False, problem, ev)
    four = any(decide_all(rec, P["H_inv"][k], P["H"][k]) for k in P["H"])
    return Outcome(four == possible, "" if four == possible else "four choices vs brute force", ev)


def decide_all(rec_n, Hinv, H) -> bool:
    cams, _ = sign_step([Camera(A.matrix @ Hinv) for A in rec_n.cameras])
    arr = Arrangement(cams)
    return all(decide_definition_1(H @ q, arr).inside for q in rec_n.points)


# --- Lemma 10 -----------------------------------------------------------------------------------------------------

def check_lemma_10(inst) -> Outcome:
    """Lemma 10 with h_j the last rows of the printed (60)-(61): the values (62)-(65) of h_j^T sigma_i c_i exactly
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


# --- Theorem 10 ---------------------------------------------------------------------------------------------------

def check_theorem_10_corrected(inst) -> Outcome:
    """Corrected Theorem 10 against the brute force (and Theorem 6 per H_j, the user-facing answer and the
    projective solver): chiral Euclidean iff [sigma_1 = sigma_2 and n_inf in K_Q^* ∪ K_{-Q}^*] or
    [sigma_1 != sigma_2 and r' in K_Q^* ∪ K_{-Q}^*], r' = [2 R^T t/||t||^2; 1].  Records the printed verdict."""
    rec = inst["reconstruction"]
    possible, ev, problem = _decide(rec)
    if problem:
        return Outcome(False, problem, ev)
    cor = theorem_10_corrected(rec)
    ev.update(corrected=cor, printed=theorem_10_printed(rec), sigma=rec.signs())
    return Outcome(cor == possible, "" if cor == possible else f"corrected {cor}, brute force {possible}", ev)


CAM_SAME = [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]]      # R = I, t = (1, 0, 0): sigma_1 = sigma_2 always
CAM_FACING = [[-1, 0, 0, 1], [0, 1, 0, 0], [0, 0, -1, 0]]  # R = diag(-1, 1, -1): facing camera 1, sigma_2 = -sigma_1
I34 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]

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


def _instance(cam2, pts) -> Reconstruction:
    return Reconstruction([Camera(I34), Camera(cam2)], [Vector(q) for q in pts])


def theorem_10_evidence() -> Outcome:
    """On each counterexample the printed condition and the decision disagree; each decision is backed by the
    brute force, by Theorem 6 per H_j, and by a verified answer (yes) or per-choice Definition 1 certificates
    (no); the corrected condition agrees."""
    ev = {}
    ok = True
    for name, (cam2, pts, printed_expect, truth_expect) in THEOREM_10_COUNTEREXAMPLES.items():
        rec = _instance(cam2, pts)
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


def check_h3_rows(inst) -> Outcome:
    """Corrected proof of Theorem 10: the last rows of the printed H_3, H_4 (61) are r' = (-v, 1) =
    [2 R^T t/||t||^2; 1] and -r' (so the plane sent to infinity is the perpendicular bisector of the centres:
    r'^T (c_1 + c_2)/2 = 0), and (64)-(65) evaluate with them."""
    rec = normalise(inst["reconstruction"]).reconstruction
    A2 = rec.cameras[1]
    P = printed_58_61(A2)
    rp = r_corrected(A2)
    c1, c2 = rec.cameras.centers
    mid = (c1 + c2) * fmpq(1, 2)
    ok = P["H"]["H_3"].row(3) == rp and P["H"]["H_4"].row(3) == -rp and rp.dot(mid) == 0
    return Outcome(ok, "", {"h_3": rp})


def h3_rows_evidence() -> Outcome:
    """The proof's h_3 = [-2 R^T t/||t||^2; 1] (= r) and h_4 = -r are not the last rows of (61) whenever t != 0:
    e.g. for A_2 = [I | (1, 0, 0)], r = (-2, 0, 0, 1) but the last row of H_3 is (2, 0, 0, 1); with r in place of h_3,
    (64) would read r^T sigma_2 c_2 = 3 sigma_2, not -sigma_2."""
    A2 = Camera(CAM_SAME)
    P = printed_58_61(A2)
    r = r_printed(A2)
    c2 = A2.center
    ok = (P["H"]["H_3"].row(3) != r and P["H"]["H_4"].row(3) != -r and r.dot(c2) == 3
          and P["H"]["H_3"].row(3).dot(c2) == -1)
    return Outcome(ok, "h_3 = (2, 0, 0, 1) != r = (-2, 0, 0, 1)",
                   {"r": r, "last_row_H3": P["H"]["H_3"].row(3), "last_row_H4": P["H"]["H_4"].row(3),
                    "r_dot_c2": r.dot(c2)})


EXACTLY_ONE_COUNTEREXAMPLES = {
    "two of the four hold (q_4 > 0 and r^T q > 0), chiral by H_1": (CAM_SAME, [(0, 0, 1, 1), (0, 1, 2, 1)]),
    "all points at infinity: q_4 >= 0 and q_4 <= 0 both hold, chiral by H_1": (CAM_SAME, [(0, 0, 1, 0), (1, 0, 1, 0)]),
}


def check_exactly_one_corrected(inst) -> Outcome:
    """Corrected "equivalently" form: a chiral Euclidean reconstruction exists iff at least one of
    q_k4 >= 0 (all k), q_k4 <= 0 (all k) holds when sigma_1 = sigma_2, resp. at least one of r'^T q_k >= 0,
    r'^T q_k <= 0 (all k) when sigma_1 != sigma_2 — against the brute force; also records the literal count of the
    printed four statements."""
    rec = inst["reconstruction"]
    possible, ev, problem = _decide(rec)
    if problem:
        return Outcome(False, problem, ev)
    s1, s2 = rec.signs()
    lit = theorem_10_exactly_one(rec, r=r_corrected(rec.cameras[1]))
    P = lit["P"]
    cor = (P[0] or P[1]) if s1 == s2 else (P[2] or P[3])
    ev.update(literal=theorem_10_exactly_one(rec))
    return Outcome(cor == possible, "" if cor == possible else f"corrected {cor}, brute force {possible}", ev)


def exactly_one_evidence() -> Outcome:
    """Instances where a chiral Euclidean reconstruction exists (verified answer) but more than one of the four
    printed statements holds (so "exactly one" is false); and in every instance each point satisfies at least two
    of the four per-point inequalities, so the per-point reading ("for all q_i, exactly one holds") is never true."""
    ok, ev = True, {}
    for name, (cam2, pts) in EXACTLY_ONE_COUNTEREXAMPLES.items():
        rec = _instance(cam2, pts)
        ans = make_euclidean_chiral(rec)
        lit = theorem_10_exactly_one(rec)
        possible, e, problem = _decide(rec)
        good = (problem is None and ans.possible and check_euclidean_answer(rec, ans) and possible
                and not lit["exactly_one"] and not lit["per_point_exactly_one"])
        ok = ok and good
        ev[name] = {"literal": lit, "choice": ans.choice, "H": ans.H, "problem": problem}
    return Outcome(ok, "'exactly one' is false on instances that can be made chiral", ev)


# --- Theorem 11 ---------------------------------------------------------------------------------------------------

def check_theorem_11(inst) -> Outcome:
    """Theorem 11 (m > 2, A_1 = [I | 0], distinct centres) against the brute force (common solutions of all
    cameras), Theorem 6 per H_j and the answer; and the proof's step: the v_i = -2 R_i^T t_i/||t_i||^2 are pairwise
    distinct, so the brute force's common set is {0}."""
    rec = inst["reconstruction"]
    vs = [lemma_9_vector(A) for A in list(rec.cameras)[1:]]
    if len(set(vs)) != len(vs):
        return Outcome(False, "two cameras share v_i although their centres differ")
    possible, ev, problem = _decide(rec)
    if problem:
        return Outcome(False, problem, ev)
    if ev["brute_force_V"] != [Vector([0, 0, 0])]:
        return Outcome(False, f"admissible v's {ev['brute_force_V']} != {{0}}", ev)
    sig, cs = rec.signs(), rec.cameras.centers
    Kp, Km = Cone([c * s for c, s in zip(cs, sig)]), Cone([c * -s for c, s in zip(cs, sig)])
    for h in (N_INF, -N_INF):  # the proof: ±n_inf in int K*_{sigma C} ∪ int K*_{-sigma C} iff all sigma_i equal
        if (bool(Kp.dual_interior_contains(h)) or bool(Km.dual_interior_contains(h))) != (len(set(sig)) == 1):
            return Outcome(False, "±n_inf membership in int K*_{±sigma C} is not 'all sigma_i equal'", ev)
    cond = theorem_11_condition(rec)
    ev.update(condition=cond, sigma=rec.signs())
    return Outcome(cond == possible, "" if cond == possible else f"condition {cond}, brute force {possible}", ev)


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


def check_no_finite(inst) -> Outcome:
    """The text's claim: a Euclidean reconstruction need not have a finite one.  On the instance: a Euclidean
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


# --- normalisation ------------------------------------------------------------------------------------------------

def check_normalisation(inst) -> Outcome:
    """Proposition 10 of [6] as §5.2 uses it: the similarity S = [[s R_1, s t_1], [0, 1]] (s > 0) gives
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


# --- registration -------------------------------------------------------------------------------------------------

register(claim(
    id="chiral-domain/definition-8", source=_src(S7, "Definition 8 and the text after it"), kind="definition",
    statement="A = [U | t] is quasi-Euclidean if U U^T = I; multiplying each A_i of a chiral quasi-Euclidean "
              "reconstruction by sign(det U_i) gives a chiral Euclidean reconstruction.",
    check=check_definition_8, generate=gen_views, default_instances=12))

register(claim(
    id="chiral-domain/lemma-9", source=_src(S7, "Lemma 9"), kind="lemma", expected="proved",
    statement="For A = [R | t] Euclidean, t != 0, H^{-1} = [[I, 0], [v^T, delta]]: A H^{-1} is quasi-Euclidean "
              "iff v = 0 or v = -2 R^T t / ||t||^2.",
    check=check_lemma_9, generate=gen_camera, proof="chiral_domain_lemma_9", default_instances=12))

register(claim(
    id="chiral-domain/section-5.2/homographies-58-61", source=_src(S7, "(58)-(61) and the text after them"),
    kind="text claim",
    statement="(60)-(61) are the inverses of (58)-(59); they keep A_1 = [I | 0] and make A_2 quasi-Euclidean "
              "(identity, reflection, the twisted pairs); a two-view Euclidean reconstruction can be made chiral "
              "iff one of (A H_i^{-1}, H_i Q) is chiral (|delta| = 1 without loss).",
    check=check_homographies, generate=gen_two_views, default_instances=10))

register(claim(
    id="chiral-domain/lemma-10", source=_src(S7, "Lemma 10"), kind="lemma",
    statement="sigma_1 = sigma_2: h_1, h_2 in int K*_{sigma C} ∪ int K*_{-sigma C} and h_3, h_4 not; "
              "sigma_1 != sigma_2: the reverse; with the values (62)-(65).",
    check=check_lemma_10, generate=gen_two_views, default_instances=20))

register(claim(
    id="chiral-domain/theorem-10", source=_src(S52, "Theorem 10"), kind="theorem",
    statement="A signed two-view Euclidean reconstruction (A_1 = [I | 0], distinct centres) can be made chiral "
              "Euclidean iff n_inf in K_Q^* ∪ K_{-Q}^* or r = [-2 R^T t/||t||^2; 1] in K_Q^* ∪ K_{-Q}^*.",
    check=check_theorem_10_corrected, generate=gen_two_views, default_instances=12,
    erratum=Erratum(
        printed="There exists a chiral Euclidean reconstruction iff n_inf in K_Q^* ∪ K_{-Q}^* or "
                "r := [-2/||t||^2 R^T t; 1] in K_Q^* ∪ K_{-Q}^*.",
        corrected="With r' := [2/||t||^2 R^T t; 1] (the last row of H_3, eq. (61)): if sigma_1 = sigma_2, a chiral "
                  "Euclidean reconstruction exists iff n_inf in K_Q^* ∪ K_{-Q}^* (q_k4 of one sign, zeros "
                  "allowed); if sigma_1 != sigma_2, iff r' in K_Q^* ∪ K_{-Q}^*.",
        evidence=theorem_10_evidence,
        errata_id="E23 seed 000 Theorem 10: wrong sign in r, and the sigma_1 = sigma_2 / sigma_1 != sigma_2 case split "
                  "is missing")))

register(claim(
    id="chiral-domain/theorem-10/proof-last-rows", source=_src(S7, "proof of Theorem 10"), kind="text claim",
    statement="In the proof of Theorem 10, h_3 = [-2/||t||^2 R^T t; 1] and h_4 = -h_3 are the last rows of H_3, H_4.",
    check=check_h3_rows, generate=gen_two_views, default_instances=10,
    erratum=Erratum(
        printed="h_3 = [-2/||t||^2 R^T t; 1] and h_4 = -[-2/||t||^2 R^T t; 1] (the last rows of H_3, H_4).",
        corrected="By (61) the last rows are h_3 = (-v, 1) = [2/||t||^2 R^T t; 1] and h_4 = (v, -1) = -h_3; the "
                  "printed vector is the last row of H_3^{-1}.  h_3^T x = 0 is the perpendicular bisector plane of "
                  "the two centres.",
        evidence=h3_rows_evidence,
        errata_id="E24 seed 000 proof of Theorem 10: h_3, h_4 are the last rows of H_3^{-1}, H_4^{-1}, not of H_3, H_4")))

register(claim(
    id="chiral-domain/theorem-10/equivalently", source=_src(S52, "Theorem 10, second sentence"), kind="theorem",
    statement="Equivalently, a chiral Euclidean reconstruction exists iff exactly one of 'q_i4 >= 0 for all i', "
              "'q_i4 <= 0 for all i', 'r^T q_i >= 0 for all i', 'r^T q_i <= 0 for all i' holds.",
    check=check_exactly_one_corrected, generate=gen_two_views, default_instances=10,
    erratum=Erratum(
        printed="Equivalently, if exactly one of the following holds for all q_i: q_i4 >= 0 or q_i4 <= 0 or "
                "r^T q_i >= 0 or r^T q_i <= 0.",
        corrected="If sigma_1 = sigma_2: iff at least one of 'q_i4 >= 0 for all i', 'q_i4 <= 0 for all i' holds; "
                  "if sigma_1 != sigma_2: iff at least one of 'r'^T q_i >= 0 for all i', 'r'^T q_i <= 0 for all i' "
                  "holds, r' = [2/||t||^2 R^T t; 1].",
        evidence=exactly_one_evidence,
        errata_id="E25 seed 000 Theorem 10: 'exactly one of the following holds' should be 'at least one'")))

register(claim(
    id="chiral-domain/theorem-11", source=_src(S52, "Theorem 11"), kind="theorem",
    statement="A signed Euclidean reconstruction with m > 2 cameras, distinct centres and A_1 = [I | 0] can be made "
              "chiral Euclidean iff all sigma_i are equal and q_i4 >= 0 for all i or q_i4 <= 0 for all i.",
    check=check_theorem_11, generate=gen_multi, default_instances=10))

register(claim(
    id="chiral-domain/section-5.2/no-finite-reconstruction", source=_src(S52, "text before Theorem 10"),
    kind="text claim",
    statement="Unlike for projective reconstructions, a Euclidean reconstruction need not have a finite one.",
    check=check_no_finite, generate=gen_no_finite, examples=NO_FINITE_EXAMPLES, default_instances=6))

register(claim(
    id="chiral-domain/section-5.2/normalisation", source=_src(S52, "text before Theorem 10 (Proposition 10 of [6])"),
    kind="text claim",
    statement="A similarity makes A_1 = [I | 0] without affecting chirality.",
    check=check_normalisation, generate=gen_general, default_instances=15))
