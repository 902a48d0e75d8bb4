"""Seed 000 §5.1 for any rank-3 cameras (issue 17): cameras at infinity in the given frame.

Seed 000 states Lemma 4, Definition 6 and Theorem 6 for finite cameras, and those claims stay as printed
(:mod:`.lemma4`, :mod:`.section5_1`).  A projective reconstruction from a pipeline can have cameras with
det G = 0 in its frame; the question "which H makes it chiral?" needs finiteness of the result only.  The general
form is this module's own claims, not the seed's:

* ``chiral-domain/any-rank-3-cameras/lemma-4`` (proved): for any rank-3 camera, det G of A H^{-1} is
  delta h^T c (c the Cramer centre), A H^{-1} (H q) = A q and (H q)_4 = h^T q, so the depth sign of H q in
  A H^{-1} is sign(w delta (h^T c)(h^T q)) — Hartley's cheiral inequalities (seed 002 §4:7), with no det G != 0;
* ``chiral-domain/any-rank-3-cameras/definition-6``: signable iff sign(w_ik) sign(w_jk) is constant in k, the
  same answer as seed 000's Definition 6 on (A G^{-1}, G Q) for a change of frame G making every camera finite
  (the sign matrices differ by one sign per camera);
* ``chiral-domain/any-rank-3-cameras/theorem-6``: Theorem 6 with sigma_ik = e_i sign(w_ik) and the oriented
  centres o_i of :mod:`exactchiral.chirality.reconstruction` — some H makes (A H^{-1}, H Q) chiral iff S_1 or
  S_2 so read is nonempty; the certified answer is the finite frame's answer, and chiral homographies
  correspond (H for (A, Q) iff H G^{-1} for (A G^{-1}, G Q)).

Instances: the chiral-scene, signed and random families of §5.1 seen through a random frame that sends one to
three cameras (all of them when their centres are coplanar) to infinity, and affine cameras
(:mod:`exactchiral.chirality.general_cameras`).
"""

from __future__ import annotations

from ... import generate as gen
from ...chirality import certify
from ...chirality.cheiral import in_printed_S, make_chiral
from ...chirality.general_cameras import (FAMILIES, depth_sign_after, finite_frame, reconstruction_at_infinity,
                                          singular_camera)
from ...chirality.reconstruction import check_signing_certificate, sign_reconstruction
from ...geometry import Camera
from ...numbers import Matrix, Vector, sign
from ..base import Outcome, Source, checks
from ._common import iff, sign_products_constant
from .section5_1 import _chiral_after, sampled_agreement

SECTION = "§5.1 for any rank-3 cameras (issue 17)"
KINDS = ("generic", "generic", "collinear", "center-on-principal-plane", "parallel-principal-planes")


# --- Lemma 4 for any rank-3 camera --------------------------------------------------------------------------------

def gen_lemma_4(src) -> dict:
    """A rank-3 camera — finite (det G of either sign), det G = 0 with a finite principal plane, or affine (row 3 =
    (0, 0, 0, lambda)) — a homography H whose last row h is orthogonal to the Cramer centre in about a third of the
    draws (A H^{-1} then infinite), and a point q: finite, at infinity, on the principal plane, or the centre."""
    A = singular_camera(src) if src.integer(0, 2) else gen.camera(src, height=6, det_sign=src.choice((1, -1)))
    c = A.cramer_center
    if src.integer(0, 2) == 0:
        basis = Matrix([list(c)]).nullspace()
        h = basis[0] * src.integer(1, 3)
        for b in basis[1:]:
            h = h + b * src.integer(-3, 3)
        H = gen.homography(src, height=5, last_row=h.primitive(), det_sign=src.choice((1, -1)))
    else:
        H = gen.homography(src, height=5, det_sign=src.choice((1, -1)))
    kind = src.choice(("finite", "infinity", "on-principal-plane", "center"))
    if kind == "center":
        q = c
    elif kind == "on-principal-plane":
        basis = Matrix([list(A.principal_plane)]).nullspace()
        q = basis[0] * src.integer(1, 3) + basis[1] * src.integer(-3, 3) + basis[2] * src.integer(-3, 3)
    else:
        x = gen.integer_vector(src, 3, 6)
        q = Vector(list(x) + [0 if kind == "infinity" else src.choice((-2, -1, 1, 3))])
    return {"A": A, "H": H, "q": q, "point_kind": kind}


@checks("chiral-domain/any-rank-3-cameras/lemma-4",
        Source("000", SECTION, "Lemma 4 (2)-(3) for det G = 0; "
                            "seed 002 §4:7"),
        "lemma", generate=gen_lemma_4, default_instances=40, expected="proved",
        proof="chiral_domain_lemma_4_any_camera", directions={"if": 5, "only_if": 5})
def check_lemma_4_any_camera(inst) -> Outcome:
    """For any rank-3 camera A (det G = 0 allowed) with Cramer centre c, H in GL_4 with last row h, delta = det(H^{-1}),
    and q with w = (A q)_3: det G' of A H^{-1} is delta h^T c, A H^{-1} (H q) = A q and (H q)_4 = h^T q; so A H^{-1} is
    finite iff h^T c != 0, and then the depth sign of a finite H q in A H^{-1} (seed 000 eq. (2)) is sign(w delta (h^T
    c)(h^T q)).

    Computed directly from A' = A H^{-1}: its Cramer centre is delta H c (so det G' = delta h^T c), A'(H q) =
    A q, and A' is finite iff h^T c != 0 (both directions); where A' and H q are finite, the depth sign of H q in
    A' (Camera.depth_sign, seed 000 eq. (2)) equals sign(w delta (h^T c)(h^T q)) (:func:`depth_sign_after`)."""
    A, H, q = inst["A"], inst["H"], inst["q"]
    delta = 1 / H.det()
    c, h = A.cramer_center, H.row(3)
    Ap = Camera(A.matrix @ H.inverse())
    Hq = H @ q
    centre_ok = Ap.cramer_center == (H @ c) * delta and Ap.det_G == delta * h.dot(c)
    image_ok = Ap.matrix @ Hq == A.matrix @ q and Hq[3] == h.dot(q)
    direction = "only_if" if Ap.is_finite else "if"
    if not (centre_ok and image_ok) or Ap.is_finite != (h.dot(c) != 0):
        return Outcome(False, f"c(A H^-1) = delta H c: {centre_ok}; A H^-1 H q = A q: {image_ok}; "
                              f"finite {Ap.is_finite}, h^T c = {h.dot(c)}", {}, direction=direction)
    formula = depth_sign_after(A, q, H)
    if Ap.is_finite and Hq[3] != 0 and not Hq.is_zero():
        direct = Ap.depth_sign(Hq)
        if direct != formula:
            return Outcome(False, f"depth sign {direct} in A H^-1, formula {formula}", {}, direction=direction)
    elif formula != 0:
        return Outcome(False, f"the formula gives {formula} where A H^-1 or H q is not finite", {},
                       direction=direction)
    return Outcome(True, "", {"det_G": A.det_G, "h_dot_c": h.dot(c), "depth_sign": formula}, direction=direction)


# --- generators of reconstructions in frames with cameras at infinity ---------------------------------------------

def gen_any_frame(src, families=("scene", "signed", "signed", "random", "affine")) -> dict:
    """A reconstruction with at least one camera of det G = 0 (:func:`reconstruction_at_infinity`, m = 2..4
    cameras, 1..5 points; affine ones with up to 5 cameras, so that their strict systems are sometimes
    infeasible), and a change of frame G making every camera finite."""
    family = src.choice(families)
    m = src.integer(2, 5 if family == "affine" else 4)
    rec = reconstruction_at_infinity(src, m=m, n=src.integer(1, 5), family=family, kind=src.choice(KINDS))
    return {"reconstruction": rec, "family": family, "G": finite_frame(src, rec)}


def gen_signing_any_frame(src) -> dict:
    return gen_any_frame(src, families=("scene", "signed", "random", "random", "affine"))


def _finite_version(inst):
    """(A G^{-1}, G Q): seed 000's finite reconstruction of the same data."""
    return inst["reconstruction"].transformed(inst["G"]).as_finite()


@checks("chiral-domain/any-rank-3-cameras/definition-6", Source("000", SECTION, "Definition 6 / Lemma 5"), "definition",
        generate=gen_signing_any_frame, default_instances=25, directions={"if": 5, "only_if": 5})
def check_definition_6_any_cameras(inst) -> Outcome:
    """A reconstruction with any rank-3 cameras can be signed iff sign(w_ik) sign(w_jk) is constant in k; this is seed
    000's Definition 6 on (A G^{-1}, G Q) for any G making every camera finite, the two sign matrices differing by one
    sign per camera.

    The general signing (sigma_ik = e_i sign(w_ik)) answers as the sign-product rule says (an unsignable answer's
    four indices re-checked), and as Definition 6 on the finite frame (A G^{-1}, G Q), whose signs are
    sign(n'_i^T G q_k) = sign(delta_G g^T c_i) sign(w_ik) (Lemma 4): the sign matrices differ by the camera signs
    s_i = e_i sign(delta_G g^T c_i), and the signed points are the same up to one global sign."""
    rec = inst["reconstruction"]
    fin = _finite_version(inst)
    S, Sf = rec.sigma_matrix(), fin.sigma_matrix()
    G = inst["G"]
    s = [sign(G.det()) * sign(G.row(3).dot(A.cramer_center)) * (sign(A.det_G) or 1) for A in rec.cameras]
    per_camera = all(Sf[i][k] == s[i] * S[i][k] for i in range(rec.m) for k in range(rec.n))
    ans, ans_f = sign_reconstruction(rec), sign_reconstruction(fin)
    const = sign_products_constant([[sign(rec.w(i, k)) for k in range(rec.n)] for i in range(rec.m)])
    if not ans.signable:
        return iff(False, const, "not signable but sign(w_ik w_jk) constant", {"certificate": ans.certificate},
                   extra=per_camera and not ans_f.signable and check_signing_certificate(rec, ans.certificate))
    same = set(ans.flips) == set(ans_f.flips) or set(ans.flips) == set(range(rec.n)) - set(ans_f.flips)
    signed = ans.signed.is_signed() and ans_f.signable and same
    return iff(True, const, f"signable; products constant {const}, camera signs {per_camera}, finite frame "
                            f"agrees {signed}", {"flips": ans.flips, "sigma": ans.signed.signs(),
                                                 "infinite_cameras": rec.infinite_cameras},
               extra=per_camera and signed)


def gen_theorem_6_any_frame(src) -> dict:
    inst = gen_any_frame(src)
    inst["random_H"] = [gen.homography(src, height=4) for _ in range(3)]
    return inst


@checks("chiral-domain/any-rank-3-cameras/theorem-6", Source("000", SECTION, "Theorem 6; seed 002 §4:7"), "theorem",
        generate=gen_theorem_6_any_frame, default_instances=20, directions={"if": 5, "only_if": 5})
def check_theorem_6_any_cameras(inst) -> Outcome:
    """For a reconstruction with any rank-3 cameras, some H makes (A H^{-1}, H Q) chiral iff S_1 (11) or S_2 (12), read
    with sigma_ik = e_i sign(w_ik) and the oriented centres o_i, is nonempty; the answer is the one of (A G^{-1}, G Q)
    for any G making every camera finite, and H works for (A, Q) iff H G^{-1} works there.

    (a) The solver's answer on the general reconstruction is re-checked by the independent checker from the
    instance (a chiral H, or the Motzkin / unsignability certificate); (b) it equals the answer on the finite
    frame (A G^{-1}, G Q), also re-checked, and the homographies correspond: H G^{-1} makes the finite version
    chiral and H_f G makes the general one chiral; (c) at sampled H (random, and the solver's), (A H^{-1}, H Q) is
    chiral — decided by Definition 1 on the finite cameras A H^{-1} — iff h is in S_1 (delta > 0) or S_2
    (delta < 0) read as above, and the linear reduction of S_1/S_2 holds there when (A, Q) is signed."""
    rec = inst["reconstruction"]
    fin = _finite_version(inst)
    G = inst["G"]
    ans, ans_f = make_chiral(rec), make_chiral(fin)
    if ans.possible:
        ok = certify.check_yes(rec.cameras, rec.points, ans.H)
    else:
        ok = certify.check_no(rec.cameras, rec.points, ans.certificate)
    ok_f = (certify.check_yes(fin.cameras, fin.points, ans_f.H) if ans_f.possible
            else certify.check_no(fin.cameras, fin.points, ans_f.certificate))
    direction = "only_if" if ans.possible else "if"
    if not (ok and ok_f) or ans.possible != ans_f.possible:
        return Outcome(False, f"certified {ok}, finite frame certified {ok_f}; answers {ans.possible} (general) "
                              f"and {ans_f.possible} (finite frame)", {}, direction=direction)
    if ans.possible and not (certify.check_yes(fin.cameras, fin.points, ans.H @ G.inverse())
                             and certify.check_yes(rec.cameras, rec.points, ans_f.H @ G)):
        return Outcome(False, "the chiral homographies do not correspond under the change of frame", {},
                       direction=direction)
    Hs = list(inst["random_H"]) + ([ans.H] if ans.possible else [])
    in_S = not ans.possible or (_chiral_after(rec, ans.H) and in_printed_S(rec, ans.h, 1 if ans.delta > 0 else 2))
    chiral_seen, problem = (sampled_agreement(rec, Hs) if in_S else
                            (0, "the solver's H is not chiral, or its h not in S_1/S_2 as read"))
    return iff(ans.possible, ans_f.possible, problem,
               {"possible": ans.possible, "H": ans.H, "infinite_cameras": rec.infinite_cameras,
                "sampled_H": len(Hs), "sampled_H_chiral": chiral_seen}, extra=not problem)


__all__ = ["FAMILIES", "gen_lemma_4", "gen_any_frame", "check_lemma_4_any_camera", "check_definition_6_any_cameras",
           "check_theorem_6_any_cameras"]
