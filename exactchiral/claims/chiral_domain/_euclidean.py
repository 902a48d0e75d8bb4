"""The independent decision behind the seed-000 §5.2 claims and their §7 proofs (private: registers no claim).

Every statement of §5.2 is checked as printed against decisions that do not use it:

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
from ...chirality.euclidean import (admissible_choices, check_euclidean_answer, euclidean_signed_reconstruction,
                                    homography_inverse, is_euclidean_up_to_positive_scale, lemma_9_vector,
                                    make_euclidean_chiral, sign_step)
from ...chirality.reconstruction import Reconstruction
from ...cones.cone import Cone
from ...geometry import Arrangement, Camera
from ...numbers import Matrix, Vector, identity

DELTAS = (fmpq(1), fmpq(-1), fmpq(2), fmpq(-1, 3))
I4 = identity(4)
CAM_SAME = [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]]      # R = I, t = (1, 0, 0): sigma_1 = sigma_2 always
CAM_FACING = [[-1, 0, 0, 1], [0, 1, 0, 0], [0, 0, -1, 0]]  # R = diag(-1, 1, -1): facing camera 1, sigma_2 = -sigma_1
I34 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


def two_view(cam2, pts) -> Reconstruction:
    """({[I | 0], A_2}, Q) from printed matrices and points."""
    return Reconstruction([Camera(I34), Camera(cam2)], [Vector(q) for q in pts])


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


def decide_all(rec_n, Hinv, H) -> bool:
    """(A H^{-1} after the sign step, H Q) is chiral: every H q_k in the chiral domain (Definition 1)."""
    cams, _ = sign_step([Camera(A.matrix @ Hinv) for A in rec_n.cameras])
    arr = Arrangement(cams)
    return all(decide_definition_1(H @ q, arr).inside for q in rec_n.points)


def printed_58_61(A2) -> dict:
    """H_j^{-1} (58)-(59) and H_j (60)-(61) built from the printed block formulas, v = -2 R^T t / ||t||^2."""
    v = lemma_9_vector(A2)

    def block(row, d):
        return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(row) + [d]])
    z = [0, 0, 0]
    Hinv = {"H_1": block(z, 1), "H_2": block(z, -1), "H_3": block(v, 1), "H_4": block(v, -1)}
    H = {"H_1": block(z, 1), "H_2": block(z, -1), "H_3": block(-v, 1), "H_4": block(v, -1)}
    return {"v": v, "H_inv": Hinv, "H": H}


def cross_matrix(t: Vector) -> Matrix:
    """[t]_x, the matrix of x -> t x x."""
    return Matrix([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]])


# --- generators -------------------------------------------------------------------------------------------------

def gen_two_views(src) -> dict:
    """A signed two-view Euclidean reconstruction (A_1 = [I | 0]) with each sign pattern sigma equally likely and
    the sign modes of q_4, r^T q, r'^T q drawn (uniform, mixed or free); in a third of the draws the form that
    decides Theorem 10 (q_4 when sigma_1 = sigma_2, r'^T q otherwise) is forced to change sign over 2..5 points,
    so that reconstructions that cannot be made chiral are common too."""
    sig = src.choice(((1, 1), (-1, -1), (1, -1), (-1, 1)))
    if src.integer(0, 2) == 0:
        modes = {"q4" if sig[0] == sig[1] else "r'": "mixed"}
        rec = euclidean_signed_reconstruction(src, m=2, n=src.integer(2, 5), sigma=sig, modes=modes)
    else:
        rec = euclidean_signed_reconstruction(src, m=2, n=src.integer(1, 5), sigma=sig)
    return {"reconstruction": rec}


def gen_multi(src) -> dict:
    """m = 3..5 views, all sigma_i equal in half of the draws."""
    m = src.integer(3, 5)
    s0 = src.choice((1, -1))
    sig = [s0] * m if src.boolean() else None
    return {"reconstruction": euclidean_signed_reconstruction(src, m=m, n=src.integer(1, 4), sigma=sig)}


def gen_views(src) -> dict:
    return gen_two_views(src) if src.boolean() else gen_multi(src)


def gen_camera(src) -> dict:
    """One Euclidean camera [R | t] (random, R = I, or t along an axis), a delta, a random v and the instance's v:
    0, Lemma 9's v* or the random one (so both sides of Lemma 9's "iff" are common)."""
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
    v_random = gen.rational_vector(src, 3, 4)
    v = src.choice((Vector([0, 0, 0]), lemma_9_vector(A), v_random, v_random))
    return {"camera": A, "delta": gen.rational(src, 5) or fmpq(1), "v_random": v_random, "v": v, "kind": kind}
