"""Seed 000 §5.1: projective reconstructions, signing, Theorem 6, Lemma 5, Theorem 9 and Example 3 (errata E2,
E3); the cone-language part of §5.1 (Theorems 7, 8, Definition 7, the text after Example 3) is in
:mod:`.section5_1_cones`, Lemma 4 in :mod:`.lemma4`."""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...chirality import certify
from ...chirality.cheiral import (check_reduction_at, complete_to_homography, in_printed_S, make_chiral,
                                  theorem_6_systems)
from ...chirality.domain import decide_definition_1, eps_for
from ...chirality.reconstruction import Reconstruction, check_signing_certificate, sign_reconstruction
from ...chirality.scenes import random_reconstruction, reconstruction_from_scene, signed_reconstruction
from ...cones import feasible
from ...cones.cone import Cone
from ...geometry import Arrangement, Camera
from ...numbers import Matrix, Vector
from ..base import Erratum, Outcome, checks
from ._common import certified_make_chiral, iff, printed_holds, sign_products_constant, sources

source = sources("§5.1")
KINDS = ("generic", "generic", "collinear", "center-on-principal-plane", "parallel-principal-planes")
FAMILIES = ("scene", "scene", "signed", "signed", "random")


# --- generators -------------------------------------------------------------------------------------------------

def gen_reconstruction(src, m_range=(2, 5), families=FAMILIES) -> dict:
    """A reconstruction of one of three families: from a chiral scene (random frame, point signs, camera
    scales; always equivalent to a chiral one), signed with a random sign pattern (often not), or random (usually
    unsignable); any arrangement kind, det G of both signs."""
    m = src.integer(*m_range)
    n = src.integer(1, 6)
    kind = src.choice(KINDS)
    family = src.choice(families)
    if family == "scene":
        rec = reconstruction_from_scene(src, m=m, n=n, kind=kind)
    elif family == "signed":
        rec = signed_reconstruction(src, m=m, n=n, kind=kind)
    else:
        rec = random_reconstruction(src, m=m, n=n, kind=kind)
    return {"reconstruction": rec, "family": family, "kind": kind}


def gen_signing(src) -> dict:
    """As :func:`gen_reconstruction` with the random (mostly unsignable) family as likely as the other two, so
    that both sides of Definition 6's "iff" are common."""
    return gen_reconstruction(src, families=("scene", "signed", "random", "random"))


def _mixed_products(rec) -> bool:
    n1, n2 = rec.cameras[0].principal_ray, rec.cameras[1].principal_ray
    return len({n1.dot(q) * n2.dot(q) > 0 for q in rec.points}) == 2


def gen_two_views(src) -> dict:
    """Two views: chiral scenes and signed reconstructions (for m = 2 always chiral-able, Theorem 9) in half of
    the draws, and in the other half random reconstructions of 2..6 points redrawn (bounded) until the products
    (n_1^T q_k)(n_2^T q_k) have both signs (never chiral-able): both directions of Theorem 9 are common."""
    if src.boolean():
        return gen_reconstruction(src, m_range=(2, 2), families=("scene", "signed"))
    for _ in range(10):
        kind = src.choice(KINDS)
        rec = random_reconstruction(src, m=2, n=src.integer(2, 6), kind=kind)
        if _mixed_products(rec):
            break
    return {"reconstruction": rec, "family": "random", "kind": kind}


# --- the text after Lemma 4, Definition 6, Lemma 5 ---------------------------------------------------------------

@checks("chiral-domain/section-5.1/depth-identity", source("text after Lemma 4"), "text claim",
        generate=gen_reconstruction)
def check_identity(inst) -> Outcome:
    """In a projective reconstruction, n_i^T q_k = det(G_i) w_ik, so no q_k lies on a principal plane.

    n_i^T q_k = det(G_i) w_ik with A_i q_k = w_ik p^_ik (text after Lemma 4); hence n_i^T q_k != 0."""
    rec = inst["reconstruction"]
    for i, A in enumerate(rec.cameras):
        for k, q in enumerate(rec.points):
            p = rec.image_point(i, k)
            if A.matrix @ q != p * rec.w(i, k) or p[2] != 1:
                return Outcome(False, f"A_{i + 1} q_{k + 1} != w p^ with p^_3 = 1")
            if A.principal_ray.dot(q) != A.det_G * rec.w(i, k) or A.principal_ray.dot(q) == 0:
                return Outcome(False, f"n_{i + 1}^T q_{k + 1} != det(G) w")
    return Outcome(True, "", {"sigma": rec.sigma_matrix()})


@checks("chiral-domain/definition-6", source("Definition 6"), "definition", generate=gen_signing,
        directions={"if": 7, "only_if": 7})
def check_definition_6(inst) -> Outcome:
    """A reconstruction can be signed iff the sign products sigma_ik sigma_jk are constant in k; signing changes only
    the signs of points.

    Definition 6: (A, Q) can be signed iff for each pair i, j the product sigma_ik sigma_jk is constant in k;
    the signed reconstruction changes only the signs of points (same cameras) and has constant sigma_i; an
    unsignable one comes with a certificate (four signs whose products differ) that is re-checked."""
    rec = inst["reconstruction"]
    const = sign_products_constant(rec.sigma_matrix())
    ans = sign_reconstruction(rec)
    if not ans.signable:
        return iff(False, const, f"not signable but products constant {const}", {"certificate": ans.certificate},
                   extra=check_signing_certificate(rec, ans.certificate))
    rs = ans.signed
    only_signs = rs.is_signed() and rs.cameras is rec.cameras and all(
        q2 == q or q2 == -q for q, q2 in zip(rec.points, rs.points))
    return iff(True, const, f"signable but products constant {const}", {"flips": ans.flips, "sigma": rs.signs()},
               extra=only_signs)


def _equivalent_to_chiral(inst) -> bool:
    """The hypothesis of Lemma 5: the reconstruction is projectively equivalent to a chiral one — by
    construction (a chiral scene in a random frame) or because the certified solver makes it chiral."""
    return inst["family"] == "scene" or certified_make_chiral(inst["reconstruction"]).possible


@checks("chiral-domain/lemma-5", source("Lemma 5"), "lemma", expected="verified",
        statement="A reconstruction projectively equivalent to a chiral one has sigma_ik sigma_jk constant in k and "
                  "can be signed.",
        generate=gen_reconstruction, hypothesis=_equivalent_to_chiral)
def check_lemma_5(inst) -> Outcome:
    """Lemma 5: a reconstruction projectively equivalent to a chiral one (the hypothesis: chiral scenes in a
    random frame, and any reconstruction the certified solver makes chiral) has sigma_ik sigma_jk constant in k
    and can be signed."""
    rec = inst["reconstruction"]
    S = rec.sigma_matrix()
    sa = sign_reconstruction(rec)
    ok = sign_products_constant(S) and sa.signable and sa.signed.is_signed()
    return Outcome(ok, "" if ok else "equivalent to a chiral reconstruction but not signable", {"sigma": S})


# --- Theorem 6 ----------------------------------------------------------------------------------------------------

def _chiral_after(rec: Reconstruction, H: Matrix) -> bool:
    """(A H^{-1}, H Q) is a chiral reconstruction: every A_i H^{-1} finite and every H q_k in D_{AH^{-1}}
    (Definition 1, decided directly)."""
    Hinv = H.inverse()
    cams = [A.matrix @ Hinv for A in rec.cameras]
    if any(M[:, 0:3].det() == 0 for M in cams):
        return False
    arr = Arrangement([Camera(M) for M in cams])
    return all(decide_definition_1(H @ q, arr).inside for q in rec.points)


def sampled_agreement(rec, Hs) -> tuple:
    """(number of chiral H, problem): at each sampled H, (A H^{-1}, H Q) is chiral iff h is in S_1 (delta > 0) or
    S_2 (delta < 0) as printed, and for a signed (A, Q) the linear reduction of S_1/S_2 holds at h; the problem
    is "" when every H agrees."""
    chiral_seen = 0
    for H in Hs:
        h, delta = H.row(3), 1 / H.det()
        chiral = _chiral_after(rec, H)
        if chiral != in_printed_S(rec, h, 1 if delta > 0 else 2):
            return chiral_seen, f"at H = {H}: chiral {chiral} but h in S_{1 if delta > 0 else 2} {not chiral}"
        chiral_seen += chiral
        if rec.is_signed() and not check_reduction_at(rec, h):
            return chiral_seen, "the linear reduction of S_1/S_2 fails at a sampled h"
    return chiral_seen, ""


def gen_theorem_6(src) -> dict:
    inst = gen_reconstruction(src)
    inst["random_H"] = [gen.homography(src, height=4) for _ in range(3)]
    inst["completion_rows"] = [[[src.integer(-4, 4) for _ in range(4)] for _ in range(3)] for _ in range(3)]
    return inst


@checks("chiral-domain/theorem-6", source("Theorem 6"), "theorem", generate=gen_theorem_6, default_instances=25,
        directions={"if": 6, "only_if": 6})
def check_theorem_6(inst) -> Outcome:
    """Some H makes (A H^{-1}, H Q) chiral iff S_1 (11) or S_2 (12) is nonempty.

    Theorem 6, checked three ways: (a) the solver's answer is certified independently (an H verified chiral
    from the instance, or a certificate rebuilt against it) and says whether S_1 or S_2 is nonempty (its h, or
    Motzkin certificates for both); (b) at sampled H (random, and random completions of the solver's h),
    (A H^{-1}, H Q) is chiral — decided by Definition 1 — iff h is in S_1 (delta > 0) or S_2 (delta < 0) exactly
    as printed in (11)/(12); (c) the reduction of S_1/S_2 to linear systems holds at every sampled h."""
    rec = inst["reconstruction"]
    ans = make_chiral(rec)
    if ans.possible:
        ok = certify.check_yes(rec.cameras, rec.points, ans.H) if ans.strict else _chiral_after(rec, ans.H)
        ok = ok and in_printed_S(rec, ans.h, 1 if ans.delta > 0 else 2) if ans.strict else ok
    else:
        ok = certify.check_no(rec.cameras, rec.points, ans.certificate)
    if not ok:
        return Outcome(False, "the solver's answer does not verify", {"possible": ans.possible},
                       direction="only_if" if ans.possible else "if")
    Hs = list(inst["random_H"])
    if ans.possible:
        for rows in inst["completion_rows"]:  # random completions of the solver's h, det sign of delta's
            H = Matrix(rows + [list(ans.h)])
            if H.det() == 0:
                continue
            if (H.det() > 0) != (ans.delta > 0):
                H = Matrix([[-x for x in rows[0]]] + rows[1:] + [list(ans.h)])
            Hs.append(H)
    agree_pos, problem = sampled_agreement(rec, Hs)
    return iff(ans.possible, ans.possible, problem, {"possible": ans.possible, "strict": ans.strict, "H": ans.H,
                                                    "sampled_H": len(Hs), "sampled_H_chiral": agree_pos},
               extra=not problem)


def gen_completion(src) -> dict:
    return {"h": gen.integer_vector(src, 4, 6), "delta": gen.rational(src, 7) or fmpq(1)}


@checks("chiral-domain/theorem-6/completion", source("proof of Theorem 6, last sentence"), "text claim",
        generate=gen_completion)
def check_completion(inst) -> Outcome:
    """Any (h, delta) completes to H in GL_4 with last row h and det(H^{-1}) = delta.

    Theorem 6, last sentence: any (h, delta) with h != 0, delta != 0 completes to H in GL_4 with last row h
    and det(H^{-1}) = delta."""
    h, delta = inst["h"], inst["delta"]
    H = complete_to_homography(h, delta)
    ok = H.row(3) == h and H.inverse().det() == delta
    return Outcome(ok, "", {"H": H})


def _solvable_systems(rec) -> dict:
    """For a signable reconstruction: its signed form and the feasible systems T_1 / T_2 of Theorem 6 (name ->
    (sign, witness))."""
    rs = sign_reconstruction(rec).signed
    systems = theorem_6_systems(rs)
    out = {}
    for name, sgn in (("T1", 1), ("T2", -1)):
        res = feasible(system=systems[name])
        if res.feasible:
            out[name] = (sgn, res.witness)
    return {"signed": rs, "feasible": out}


def _has_chiral_reconstruction(inst) -> bool:
    """The hypothesis of the remark after Theorem 8: P has a chiral reconstruction (signable, and T_1 or T_2 of
    Theorem 6 feasible)."""
    rec = inst["reconstruction"]
    return sign_reconstruction(rec).signable and bool(_solvable_systems(rec)["feasible"])


@checks("chiral-domain/theorem-8/remark-strict", source("remark after Theorem 8"), "remark",
        generate=gen_reconstruction, hypothesis=_has_chiral_reconstruction)
def check_strict_replacement(inst) -> Outcome:
    """An h on the boundary of K_Q^* can be replaced by one in its interior: if P has a chiral reconstruction it has one
    with all points finite and off every principal plane.

    Remark after Theorem 8 (hypothesis: a chiral reconstruction exists): if h solves the non-strict systems
    (h on the boundary of K_Q^*), then h + eps sigma_1 n_1 solves the strict ones for an explicit eps > 0, giving
    a chiral reconstruction with all points finite and off every principal plane (verified from the instance),
    for every feasible system."""
    rec = inst["reconstruction"]
    ss = _solvable_systems(rec)
    rs = ss["signed"]
    for name, (sgn, h0) in ss["feasible"].items():
        # g = sgn sigma_1 n_1 has sgn q_k^T g = |n_1^T q_k| > 0 (signed reconstruction): move h0 along it
        g = rs.cameras[0].principal_ray * (rs.signs()[0] * sgn)
        pairs = [(h0.dot(c * s), g.dot(c * s)) for c, s in zip(rs.cameras.centers, rs.signs())]
        pairs += [(sgn * h0.dot(q), sgn * g.dot(q)) for q in rs.points]
        eps = eps_for([a for a, _ in pairs], [b for _, b in pairs])
        h = h0 + g * eps
        if not certify.check_yes(rec.cameras, rec.points, complete_to_homography(h, fmpq(sgn))):
            return Outcome(False, f"the strict replacement of the {name} solution does not verify",
                           {"h0": h0, "h": h})
    return Outcome(True, "", {"systems": sorted(ss["feasible"])})


# --- Theorem 9 ----------------------------------------------------------------------------------------------------

def theorem_9_construction(rs: Reconstruction) -> tuple:
    """The h of the proof of Theorem 9 for a signed two-view reconstruction: g = sigma_1 n_1 lies in
    int K_Q^* and in K*_{sC} for s = sign((sigma_1 n_1)^T sigma_2 c_2) (s = +1 when it is 0); with w solving
    w^T (s sigma_i c_i) = 1 (i = 1, 2) and eps below every g^T q_k / |w^T q_k|, h = g + eps w is in int K_Q^* and
    int K*_{sC}; delta = s (s = +1: S_1, s = -1: S_2)."""
    s1, s2 = rs.signs()
    c1, c2 = rs.cameras.centers
    g = rs.cameras[0].principal_ray * s1
    s = -1 if g.dot(c2 * s2) < 0 else 1
    W = Matrix.from_rows([c1 * (s * s1), c2 * (s * s2)])
    w = W.solve(Vector([1, 1]))
    eps = fmpq(1)
    for q in rs.points:
        if w.dot(q) < 0:
            eps = min(eps, g.dot(q) / -w.dot(q) / 2)
    return g + w * eps, fmpq(s)


@checks("chiral-domain/theorem-9", source("Theorem 9"), "theorem", generate=gen_two_views, default_instances=40,
        directions={"if": 10, "only_if": 10})
def check_theorem_9(inst) -> Outcome:
    """A two-view reconstruction can be made chiral iff (n_1^T q_k)(n_2^T q_k) has the same sign for all k; the proof's
    h near sigma_1 n_1 works.

    Theorem 9 (two views, both directions): (A, Q) can be made chiral (the certified solver: a verified H, or
    a certificate that none exists) iff (n_1^T q_k)(n_2^T q_k) has the same sign for all k; when the sign
    condition holds, the proof's h = sigma_1 n_1 + eps w (w with w^T (±sigma_i c_i) = 1) is in S_1 or S_2 as
    printed and completes to a verified chiral H."""
    rec = inst["reconstruction"]
    n1, n2 = rec.cameras[0].principal_ray, rec.cameras[1].principal_ray
    condition = len({n1.dot(q) * n2.dot(q) > 0 for q in rec.points}) == 1
    ans = certified_make_chiral(rec)
    if not condition:
        return iff(ans.possible, condition, "the sign condition fails but the solver makes it chiral",
                   {"certificate": ans.certificate})
    h, delta = theorem_9_construction(sign_reconstruction(rec).signed)
    works = in_printed_S(rec, h, 1 if delta > 0 else 2) and certify.check_yes(
        rec.cameras, rec.points, complete_to_homography(h, delta))
    return iff(ans.possible, condition, "the sign condition holds but the solver says impossible",
               {"h": h, "delta": delta}, extra=works)


# --- Example 3 ----------------------------------------------------------------------------------------------------

EX3_CAMERAS = ([[0, 0, -1, -1], [0, 1, 0, 1], [1, 0, 0, 0]],
               [[1, 0, 0, 1], [0, 0, -1, 1], [0, 1, 0, 0]],
               [[1, 0, 0, 1], [0, 1, 0, -1], [0, 0, 1, 0]])
EX3_POINTS = ((1, 1, 2, -6), (1, 1, 2, 6))
EX3_M_PLUS = [[0, 1, -1, 1, 1], [-1, 0, 1, 1, 1], [-1, 1, 0, 2, 2], [1, 1, 1, -6, 6]]
EX3_M_MINUS = [[0, -1, 1, 1, 1], [1, 0, -1, 1, 1], [1, -1, 0, 2, 2], [-1, -1, -1, -6, 6]]
EX3_V_PLUS = (11, 1, 6, 4, 1)
EX3_V_MINUS = (1, 11, 6, 1, 4)
#: A_2 with t_1 = -1: the camera whose centre (1, 0, 1, 1) is the second column of the printed M^+
EX3_A2_CORRECTED = [[1, 0, 0, -1], [0, 0, -1, 1], [0, 1, 0, 0]]


def example_3(corrected: bool = False) -> Reconstruction:
    cams = list(EX3_CAMERAS)
    if corrected:
        cams[1] = EX3_A2_CORRECTED
    return Reconstruction([Camera(A) for A in cams], EX3_POINTS)


def _m_matrices(rec: Reconstruction) -> tuple:
    cs = rec.cameras.centers
    plus = Matrix.from_columns(cs + list(rec.points))
    minus = Matrix.from_columns([-c for c in cs] + list(rec.points))
    return plus, minus


def example_3_printed(inst) -> Outcome:
    """(A, Q) with A_2 = [[1,0,0,1],[0,0,-1,1],[0,1,0,0]] (and A_1, A_3, q_1, q_2 as printed) is not projectively
    equivalent to a chiral reconstruction; M^± have columns c_1, c_2, c_3 with c_2 = (1, 0, 1, 1).

    Example 3's claim as printed, on a reconstruction: it is not projectively equivalent to a chiral one (the
    certified solver finds no H)."""
    ans = certified_make_chiral(inst["reconstruction"])
    return printed_holds(not ans.possible, "a verified H makes the reconstruction chiral", {"H": ans.H})


def example_3_evidence() -> Outcome:
    """As printed, Example 3 can be made chiral: an explicit H (verified from the printed data by the independent
    checker: finite cameras, every H q_k finite with positive depth in every camera).  The printed M^± do not
    match the printed cameras: their second column is (1, 0, 1, 1) = c_2 of A_2 with t_1 = -1, while the printed
    A_2 has centre (-1, 0, 1, 1)."""
    rec = example_3()
    ans = make_chiral(rec)
    ok = ans.possible and certify.check_yes(rec.cameras, rec.points, ans.H)
    plus, minus = _m_matrices(rec)
    mismatch = plus != Matrix(EX3_M_PLUS) and minus != Matrix(EX3_M_MINUS)
    c2 = rec.cameras.centers[1]
    return Outcome(ok and mismatch and c2 == Vector([-1, 0, 1, 1]),
                   "the printed reconstruction is projectively equivalent to a chiral one",
                   {"H": ans.H, "transformed_cameras": ans.transformed.cameras if ans.possible else None,
                    "transformed_points": ans.transformed.points if ans.possible else None,
                    "centre_c2_of_printed_A2": c2, "M_plus_from_printed_cameras": plus})


@checks("chiral-domain/example-3", source("Example 3"), "example",
        examples={"corrected A_2": lambda: {"reconstruction": example_3(corrected=True)}},
        erratum=Erratum(corrected="With A_2 = [[1,0,0,-1],[0,0,-1,1],[0,1,0,0]] (centre (1, 0, 1, 1), matching the "
                                  "printed M^±) the reconstruction is signed, not chiral, and not projectively "
                                  "equivalent to a chiral one.",
                        errata_id="E2 seed 000 Example 3: the printed A_2 does not match M^±", kind="error",
                        printed_check=example_3_printed, witness=lambda: {"reconstruction": example_3()},
                        evidence=example_3_evidence))
def check_example_3_corrected(inst) -> Outcome:
    """The printed three-camera signed reconstruction is not projectively equivalent to a chiral one.

    Example 3 with A_2 corrected: signed with sigma = (1, 1, 1); q_1 not in D_A ((n_inf^T q_1)(n_i^T q_1) < 0
    for all i); M^± built from the cameras equal the printed M^±, and the printed v^± > 0 are in their kernels
    (their rank is 3, not full: erratum E3); the solver's certificate that no H exists verifies against the
    instance."""
    rec = inst["reconstruction"]
    plus, minus = _m_matrices(rec)
    q1 = rec.points[0]
    ok = (rec.is_signed() and rec.signs() == [1, 1, 1]
          and not decide_definition_1(q1, rec.cameras).inside
          and all(q1[3] * n.dot(q1) < 0 for n in rec.cameras.rays)
          and plus == Matrix(EX3_M_PLUS) and minus == Matrix(EX3_M_MINUS)
          and (plus @ Vector(EX3_V_PLUS)).is_zero() and (minus @ Vector(EX3_V_MINUS)).is_zero())
    ans = certified_make_chiral(rec)
    return Outcome(ok and not ans.possible, "", {"certificate": ans.certificate})


def _printed_m_and_v() -> dict:
    return {"M_plus": Matrix(EX3_M_PLUS), "M_minus": Matrix(EX3_M_MINUS), "v_plus": Vector(EX3_V_PLUS),
            "v_minus": Vector(EX3_V_MINUS)}


def example_3_kernel_printed(inst) -> Outcome:
    """As M^+ has full rank, y = h^T M^+ != 0; so {h : h != 0, h^T M^± >= 0} is infeasible.

    The printed argument on matrices M^±: "M^+ has full rank, so {h != 0 : h^T M^± >= 0} is infeasible" —
    holds iff both have rank 4 and both cones {h : h^T M >= 0} are {0} (no generator, no lineality)."""
    out = {}
    for name in ("M_plus", "M_minus"):
        M = inst[name]
        cone = Cone([list(c) for c in M.cols()], ambient=4).dual()
        out[name] = {"rank": M.rank(), "nonzero_h": [list(g) for g in cone.generators][:1]}
    ok = all(v["rank"] == 4 and not v["nonzero_h"] for v in out.values())
    return printed_holds(ok, f"ranks {[v['rank'] for v in out.values()]}; h != 0 with h^T M^± >= 0: "
                             f"{[v['nonzero_h'] for v in out.values()]}", out)


def example_3_kernel_evidence() -> Outcome:
    """The printed argument says "As M^+ has full rank, y != 0": the printed M^± have rank 3, and
    h = (1, 1, -1, 0) != 0 has h^T M^+ = h^T M^- = 0 >= 0, so {h != 0 : h^T M^± >= 0} is not empty."""
    P, M = Matrix(EX3_M_PLUS), Matrix(EX3_M_MINUS)
    h = Vector([1, 1, -1, 0])
    ok = P.rank() == 3 and M.rank() == 3 and (P.T @ h).is_zero() and (M.T @ h).is_zero()
    return Outcome(ok, "rank M^+ = rank M^- = 3; h = (1, 1, -1, 0) solves h^T M^± = 0",
                   {"rank_M_plus": P.rank(), "rank_M_minus": M.rank(), "h": h})


@checks("chiral-domain/example-3/kernel-argument", source("Example 3"), "example",
        examples={"printed M and v": _printed_m_and_v},
        erratum=Erratum(corrected="M^± have rank 3 and the sets {h != 0 : h^T M^± >= 0} contain h = (1, 1, -1, 0); "
                                  "what the example needs, and what holds, is that no h has h^T M^± >= 0 with h^T "
                                  "(±c_i) > 0 (strictly), because then y != 0 and y^T v^± > 0.",
                        errata_id="E3 seed 000 Example 3: M^± do not have full rank", kind="error",
                        printed_check=example_3_kernel_printed, witness=_printed_m_and_v,
                        evidence=example_3_kernel_evidence))
def check_example_3_kernel_corrected(inst) -> Outcome:
    """M^± have strictly positive kernel vectors v^± and full rank, so {h != 0 : h^T M^± >= 0} is empty, hence K_Q^* ∩
    int K*_{±C} = {}.

    Corrected argument: M^± v^± = 0 with v^± > 0 (as printed), so no h has h^T M^± >= 0 with its first three
    entries (h^T (±c_i)) strictly positive — y = h^T M^± would be nonzero with y^T v^± > 0 — i.e.
    K_Q^* ∩ int K*_{±C} = {} for the corrected cameras; the strict systems' infeasibility is re-derived by the
    exact solver (Motzkin certificates checked)."""
    pairs = ((inst["M_plus"], inst["v_plus"]), (inst["M_minus"], inst["v_minus"]))
    ok = all((X @ v).is_zero() and all(x > 0 for x in v) for X, v in pairs)
    for X, _ in pairs:
        cols = X.cols()
        res = feasible(strict=[list(c) for c in cols[:3]], nonstrict=[list(c) for c in cols[3:]], n=4)
        ok = ok and not res.feasible
    return Outcome(ok, "")
