"""Seed 000 §7, "Proofs from Section 4": the restatement of b_ij, Lemmas 6–8 with the displays of their proofs,
Remark 7, and the displays (35)–(42) of the proof of Lemma 1 — with the errata E11 and E15.  Instances come from
:mod:`._joint_image`.
"""

from __future__ import annotations

from itertools import permutations

from flint import fmpq

from ... import generate as gen
from ...chirality import joint_image as ji
from ...geometry import Arrangement, Camera
from ...numbers import Matrix, Vector, projectively_equal, sign
from ..base import Erratum, Outcome, checks
from ._common import iff, on_line, printed_holds, sources
from ._joint_image import _q_kinds, any_arrangement, e_instance, example_2, gen_arr, image_of_point
from .section4 import baseline_directions_ok

source = sources("§7")


# --- the restatement of b_ij ----------------------------------------------------------------------------------

def _b_printed(arr, i, j) -> Vector:
    """b_ij as §7 restates it: G_i^{-1} t_i - G_i^{-1} t_j (the stray p_i of the extraction dropped)."""
    Gi = arr[i].G
    return Gi.solve(arr[i].t) - Gi.solve(arr[j].t)


def b_restated_printed(inst) -> Outcome:
    """b_ij = G_i^{-1} t_i - p_i G_i^{-1} t_j (the p_i is an extraction artefact; the index of the second G is i).

    The §7 restatement on one arrangement: G_i^{-1} t_i - G_i^{-1} t_j is a baseline direction for every pair
    (the test of Definition 4's b_ij, applied to the printed formula)."""
    arr = inst["arrangement"]
    ok = baseline_directions_ok(arr, _b_printed)
    return printed_holds(ok, "G_i^{-1} t_i - G_i^{-1} t_j is not c~_j - c~_i for some pair",
                         {"printed_b_12": _b_printed(arr, 0, 1), "b_12": ji.baseline_direction(arr, 0, 1)})


#: E15's cameras: G_1 != G_2, so the printed b_12 = (-1/2, -2, 0) is not parallel to c~_2 - c~_1 = (-1, -2, 0)
B_RESTATED_WITNESS = [[[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 0]]]


@checks("chiral-domain/section-7/b-ij-restatement", source("Proofs from Section 4, first sentence"), "text claim",
        generate=gen_arr, default_instances=5,
        erratum=Erratum(
            corrected="b_ij = G_i^{-1} t_i - G_j^{-1} t_j, as in Definition 4 (and as used in (25) and Lemma 8).",
            errata_id="E15 seed 000 §7: restatement of b_ij", kind="typo", printed_check=b_restated_printed,
            witness=lambda: {"arrangement": Arrangement([Camera(M) for M in B_RESTATED_WITNESS])}))
def check_b_restated_corrected(inst) -> Outcome:
    """Recall from Definition 4 that b_ij = G_i^{-1} t_i - G_i^{-1} t_j.

    The corrected restatement is Definition 4's b_ij = G_i^{-1} t_i - G_j^{-1} t_j = c~_j - c~_i (the check of
    chiral-domain/definition-4/b-ij)."""
    return Outcome(baseline_directions_ok(inst["arrangement"], ji.baseline_direction), "", {})


# --- Lemmas 6 and 7 -----------------------------------------------------------------------------------------------

def _pair_instance(src, baseline_share=True):
    """Two cameras of any kind, a point q (of any kind, on the baseline, or the baseline's point at infinity;
    never a centre) and scales lambda_i with A_i q = lambda_i p_i."""
    arr = any_arrangement(src, ("generic", "facing-generic", "collinear", "center-on-principal-plane",
                                "parallel-principal-planes", "e0", "planar", "named"), m=2)
    arr = Arrangement(list(arr)[:2])
    kind = src.choice(("q", "q", "q", "baseline", "baseline", "baseline-inf") if baseline_share else
                      ("q", "q", "q", "q", "q", "q", "q", "baseline", "baseline-inf"))
    if kind == "q":
        q = _q_kinds(src, arr)
    elif kind == "baseline":
        q = arr.centers[0] * src.choice((-3, -1, 1, 2)) + arr.centers[1] * src.choice((-2, -1, 1, 4))
    else:
        q = ji.baseline_points_at_infinity(arr)[(0, 1)] * src.choice((-2, 1, 3))
    if q.is_zero() or any(projectively_equal(q, c) for c in arr.centers):
        q = Vector([1, 2, 3, 0])
    lam = [fmpq(src.choice((-5, -2, -1, 1, 3)), src.integer(1, 3)) for _ in range(2)]
    return {"arrangement": arr, "q": q, "lambdas": lam}


def _pair_instance_off(src):
    """Mostly q off the baseline (the hypothesis of Lemma 7), some on it (vacuous)."""
    for _ in range(3):
        inst = _pair_instance(src, baseline_share=False)
        if not _on_baseline(inst):
            return inst
    return inst


def _on_baseline(inst) -> bool:
    return on_line(inst["q"], *inst["arrangement"].centers[:2])


def _off_baseline(inst) -> bool:
    """The hypothesis of Lemma 7 (and Remark 7): q is not on the baseline l_12."""
    return not _on_baseline(inst)


def _pair_data(inst):
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]   # A_i q = lambda_i p_i
    return arr, q, lam, p, ji.a_vectors(arr, p), ji.baseline_direction(arr, 0, 1)


@checks("chiral-domain/lemma-6", source("Lemma 6"), "lemma", generate=_pair_instance, default_instances=25,
        directions={"if": 6, "only_if": 6})
def check_lemma_6(inst) -> Outcome:
    """a_1, a_2, b_12 are collinear in R^3 iff q is on the baseline l_12; then p_1 = e_12, p_2 = e_21.

    a_1, a_2, b_12 collinear in R^3 (rank [a_1 a_2 b_12] <= 1) iff q in l_12; then p_1 ~ e_12, p_2 ~ e_21."""
    arr, q, lam, p, a, b = _pair_data(inst)
    on = _on_baseline(inst)
    coll = Matrix.from_rows([a[0], a[1], b]).rank() <= 1
    epipoles = not on or (projectively_equal(p[0], arr.epipole(0, 1)) and projectively_equal(p[1], arr.epipole(1, 0)))
    return iff(coll, on, f"collinear {coll}, on baseline {on}", {"on_baseline": on}, extra=epipoles)


LEMMA_7 = {
    21: ("For q not on l_12: b_12^T (a_1 x a_2) = 0 (eq. (21)).", "(21) b^T (a_1 x a_2) = 0"),
    22: ("For q not on l_12: sign(lambda_1 q_4) = sign((a_1 x a_2)^T (b_12 x a_2)) (eq. (22)).",
         "(22) sign(lambda_1 q_4) = sign((a_1 x a_2)^T (b x a_2))"),
    23: ("For q not on l_12: sign(lambda_2 q_4) = sign((a_1 x a_2)^T (b_12 x a_1)) (eq. (23)).",
         "(23) sign(lambda_2 q_4) = sign((a_1 x a_2)^T (b x a_1))"),
    24: ("For q not on l_12: sign(lambda_1 lambda_2) = sign((b_12 x a_1)^T (b_12 x a_2)) (eq. (24)).",
         "(24) sign(lambda_1 lambda_2) = sign((b x a_1)^T (b x a_2))"),
}


def _lemma_7_value(which, lam, q4, a, b) -> tuple:
    """(value, holds) of Lemma 7's equation ``which`` on one instance."""
    x = a[0].cross(a[1])
    if which == 21:
        return b.dot(x), b.dot(x) == 0
    if which == 22:
        v = x.dot(b.cross(a[1]))
        return v, sign(lam[0] * q4) == sign(v)
    if which == 23:
        v = x.dot(b.cross(a[0]))
        return v, sign(lam[1] * q4) == sign(v)
    v = b.cross(a[0]).dot(b.cross(a[1]))
    return v, sign(lam[0] * lam[1]) == sign(v)


def check_lemma_7(which):
    def check(inst) -> Outcome:
        arr, q, lam, p, a, b = _pair_data(inst)
        v, ok = _lemma_7_value(which, lam, q[3], a, b)
        return Outcome(ok, "" if ok else f"eq. ({which}) fails", {"value": v, "q4": q[3], "lambdas": lam})
    check.__name__ = f"check_lemma_7_eq{which}"
    check.__doc__ = f"Lemma 7 {LEMMA_7[which][1]} for q off the baseline l_12 (the hypothesis), exactly."
    return check


for _n, (_statement, _) in LEMMA_7.items():
    checks(f"chiral-domain/lemma-7/eq-{_n}", source(f"Lemma 7 ({_n})"), "lemma", _statement,
           generate=_pair_instance_off, hypothesis=_off_baseline, default_instances=20,
           proof=f"chiral_domain_lemma_7_eq{_n}")(check_lemma_7(_n))


@checks("chiral-domain/lemma-7/eq-25-28", source("proof of Lemma 7, (25)-(28)"), "lemma", generate=_pair_instance,
        default_instances=20, proof="chiral_domain_lemma_7_eq25")
def check_lemma_7_25_28(inst) -> Outcome:
    """lambda_1 a_1 - lambda_2 a_2 = q_4 b (25) and its cross products (26)-(28), as printed.

    (25) lambda_1 a_1 - lambda_2 a_2 = q_4 b; (26) -lambda_2 (a_2 x a_1) = q_4 (b x a_1); (27) lambda_1 (a_1 x a_2)
    = q_4 (b x a_2); (28) lambda_1 (b x a_1) = lambda_2 (b x a_2), exactly as printed (any q != c_1, c_2)."""
    arr, q, lam, p, a, b = _pair_data(inst)
    l1, l2, q4 = lam[0], lam[1], q[3]
    ok = (a[0] * l1 - a[1] * l2 == b * q4 and a[1].cross(a[0]) * (-l2) == b.cross(a[0]) * q4
          and a[0].cross(a[1]) * l1 == b.cross(a[1]) * q4 and b.cross(a[0]) * l1 == b.cross(a[1]) * l2)
    return Outcome(ok, "", {"on_baseline": _on_baseline(inst)})


# --- Remark 7 -----------------------------------------------------------------------------------------------------

def _remark_7_cameras(inst) -> Arrangement:
    G, t = inst["G"], inst["t"]
    return Arrangement([Camera(Matrix([list(G.row(r)) + [t[r]] for r in range(3)])),
                        Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])])


def _remark_7_off_baseline(inst) -> bool:
    """The hypothesis of the comparison with Lemma 7: q not on the baseline of A_1 = [G | t], A_2 = [I | 0]."""
    return not on_line(inst["q"], *_remark_7_cameras(inst).centers)


def gen_remark_7(src):
    """A_1 = [G | t] (det G of either sign), a point q (finite or at infinity) and scales lambda; in half of the
    draws a true chiral match (q finite, lambda_1 q_4, lambda_2 q_4 > 0), so both sides of the "iff" are common."""
    G = gen.invertible_matrix(src, 3, 5, det_sign=src.choice((1, -1)))
    t = gen.integer_vector(src, 3, 5)
    match = src.boolean()
    q = gen.point(src, "finite", None, 6) if match or src.boolean() else gen.point(src, "infinity", None, 6)
    lam = [fmpq(src.choice((-3, -1, 1, 2)), src.integer(1, 3)) for _ in range(2)]
    if match:
        lam = [abs(l) * (1 if q[3] > 0 else -1) for l in lam]
    return {"G": G, "t": t, "q": q, "lambdas": lam}


@checks("chiral-domain/remark-7", source("Remark 7"), "remark", generate=gen_remark_7,
        hypothesis=_remark_7_off_baseline, default_instances=20, directions={"if": 5, "only_if": 5})
def check_remark_7(inst) -> Outcome:
    """w p_1 = G p_2 + rho t with w, rho > 0 iff lambda_1 p_1 = lambda_2 G p_2 + q_4 t with lambda_1 q_4, lambda_2 q_4,
    lambda_1 lambda_2 > 0; the signs come from the image data (Lemma 7).

    [22, Thm 4]: w p_1 = G p_2 + rho t with w, rho > 0 (an exact LP with a Motzkin certificate when infeasible)
    iff lambda_1 p_1 = lambda_2 G p_2 + q_4 t with lambda_1 q_4, lambda_2 q_4, lambda_1 lambda_2 > 0; for
    A_1 = [G | t], A_2 = [I | 0] this is (25), and by Lemma 7 the three signs are those of (22)-(24), computed from
    the image data.  Compared: LP feasibility vs. the three signs of Lemma 7 vs. the true signs (q off the
    baseline, the hypothesis)."""
    from ...cones import feasible

    G, t, q, lam = inst["G"], inst["t"], inst["q"], inst["lambdas"]
    arr = _remark_7_cameras(inst)
    p1, p2 = (arr[0].matrix @ q) / lam[0], (arr[1].matrix @ q) / lam[1]
    Gp2 = G @ p2
    # unknowns (w, rho): w p_1 - rho t = G p_2
    res = feasible(strict=[[1, 0], [0, 1]], equal=[[p1[r], -t[r]] for r in range(3)], equal_rhs=list(Gp2), n=2)
    a = ji.a_vectors(arr, [p1, p2])
    b = ji.baseline_direction(arr, 0, 1)
    x = a[0].cross(a[1])
    s22, s23, s24 = sign(x.dot(b.cross(a[1]))), sign(x.dot(b.cross(a[0]))), sign(b.cross(a[0]).dot(b.cross(a[1])))
    signs_ok = s22 > 0 and s23 > 0 and s24 > 0
    truth = lam[0] * q[3] > 0 and lam[1] * q[3] > 0 and lam[0] * lam[1] > 0
    witness_ok = True
    if res.feasible:
        w, rho = res.witness
        witness_ok = w > 0 and rho > 0 and p1 * w == Gp2 + t * rho
    return iff(res.feasible, truth, f"LP {res.feasible}, Lemma 7 signs {signs_ok}, truth {truth}",
               {"lp_feasible": res.feasible, "signs_22_23_24": [s22, s23, s24]},
               extra=signs_ok == truth and witness_ok)


# --- the displays of the proof of Lemma 1 ------------------------------------------------------------------------

def gen_eq_37(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "e0", "planar", "named"))
    for _ in range(30):
        q = _q_kinds(src, arr)
        if not q.is_zero() and not any(projectively_equal(q, c) for c in arr.centers):
            break
    lam = [fmpq(src.choice((-3, -1, 1, 2)), src.integer(1, 3)) for _ in range(arr.m)]
    return {"arrangement": arr, "q": q, "lambdas": lam}


def _admissible_pairs(inst) -> list:
    """The ordered pairs (i, j), i != j, with q off the baseline l_ij (where (37) speaks)."""
    arr, q = inst["arrangement"], inst["q"]
    return [(i, j) for i, j in permutations(range(arr.m), 2) if not on_line(q, arr.centers[i], arr.centers[j])]


def _some_pair_off_baseline(inst) -> bool:
    """The hypothesis of (37): q is off the baseline of at least one pair of cameras."""
    return bool(_admissible_pairs(inst))


def _eq_37_signs(inst, cross_with: str) -> list:
    """For each admissible (i, j): (sign(lambda_i q_4), sign((a_i x a_j)^T (b_ij x a_k))) with a_k = a_j
    (Definition 4 / Lemma 7 (22)) or a_k = a_i (as printed in (35), (37))."""
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    a = ji.a_vectors(arr, p)
    out = []
    for i, j in _admissible_pairs(inst):
        b = ji.baseline_direction(arr, i, j)
        ak = a[j] if cross_with == "a_j" else a[i]
        out.append(((i, j), sign(lam[i] * q[3]), sign(a[i].cross(a[j]).dot(b.cross(ak)))))
    return out


def eq_37_printed(inst) -> Outcome:
    """(35)/(37)/(41)-(42) use (a_i x a_j)^T (b_ij x a_i); Definition 4 has (b_ij x a_j).

    (37) as printed on one instance: sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_i)) for every ordered pair
    with q off l_ij; the evidence has (35)'s values next to Definition 4's."""
    bad = [(ij, s, v) for ij, s, v in _eq_37_signs(inst, "a_i") if s != v]
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    detail = f"pair {bad[0][0]}: sign(lambda_i q_4) = {bad[0][1]}, the printed expression has sign {bad[0][2]}" \
        if bad else ""
    return printed_holds(not bad, detail,
                         {"eq_35_values": [t["value"] for t in ji.definition_4_terms(arr, p, first_cross="a_i")],
                          "definition_4_values": [t["value"] for t in ji.definition_4_terms(arr, p)]})


@checks("chiral-domain/lemma-1/eq-35", source("proof of Lemma 1, (35), (37), (41)-(42)"), "lemma", generate=gen_eq_37,
        hypothesis=_some_pair_off_baseline, default_instances=15,
        erratum=Erratum(
            corrected="sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_j)) (Lemma 7 (22)); (a_i x a_j)^T (b_ij x "
                      "a_i) has the sign of lambda_j q_4 (Lemma 7 (23)). (35) should read as Definition 4.",
            errata_id="E11 seed 000 Lemma 1 proof (35)/(37): a_i for a_j", kind="error", printed_check=eq_37_printed,
            witness=lambda: {"arrangement": example_2(), "q": Vector([1, 0, 1, 1]), "lambdas": [fmpq(1), fmpq(-1)]}))
def check_eq_37_corrected(inst) -> Outcome:
    """(37): for q not on l_ij, sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_i)); (35) is Definition 4's first
    inequality.

    Corrected (35)/(37)/(42): sign(lambda_i q_4) = sign((a_i x a_j)^T (b_ij x a_j)) (Lemma 7 (22), the first
    family of Definition 4), for every ordered pair with q off l_ij (the hypothesis: at least one such pair)."""
    bad = [(ij, s, v) for ij, s, v in _eq_37_signs(inst, "a_j") if s != v]
    return Outcome(not bad, "" if not bad else f"pair {bad[0][0]}: signs {bad[0][1:]}",
                   {"pairs": len(_admissible_pairs(inst))})


def _triples(inst) -> list:
    """The ordered triples (i, j, k) of distinct cameras with q off l_ik and l_jk."""
    arr, q = inst["arrangement"], inst["q"]
    return [(i, j, k) for i, j, k in permutations(range(arr.m), 3)
            if not any(on_line(q, arr.centers[x], arr.centers[y]) for x, y in ((i, k), (j, k)))]


def gen_eq_38(src):
    inst = gen_eq_37(src)
    if inst["arrangement"].m < 3:
        arr = any_arrangement(src, ("generic", "facing-generic", "e0", "planar"), m=3)
        inst = {"arrangement": arr, "q": image_of_point(src, arr)[1],
                "lambdas": [fmpq(src.choice((-3, -1, 1, 2))) for _ in range(3)]}
    return inst


@checks("chiral-domain/lemma-1/eq-38-40", source("proof of Lemma 1, (38)-(40)"), "lemma", generate=gen_eq_38,
        hypothesis=lambda inst: bool(_triples(inst)), default_instances=12)
def check_eq_38_40(inst) -> Outcome:
    """For q off l_ik and l_jk: sign(lambda_i lambda_j) = sign((b_ik x a_i)^T (b_ik x a_k)) * sign((b_jk x a_j)^T (b_jk
    x a_k)).

    (38)-(40): for q off l_ik and l_jk (the hypothesis: m >= 3 and at least one such triple),
    sign(lambda_i lambda_j) = sign((b_ik x a_i)^T (b_ik x a_k)) * sign((b_jk x a_j)^T (b_jk x a_k)), every triple."""
    arr, q, lam = inst["arrangement"], inst["q"], inst["lambdas"]
    p = [(A.matrix @ q) / l for A, l in zip(arr, lam)]
    a = ji.a_vectors(arr, p)
    ok = True
    for i, j, k in _triples(inst):
        b1, b2 = ji.baseline_direction(arr, i, k), ji.baseline_direction(arr, j, k)
        rhs = sign(b1.cross(a[i]).dot(b1.cross(a[k]))) * sign(b2.cross(a[j]).dot(b2.cross(a[k])))
        ok = ok and sign(lam[i] * lam[j]) == rhs
    return Outcome(ok, "", {"triples": len(_triples(inst))})


# --- Lemma 8 ------------------------------------------------------------------------------------------------------

def gen_lemma_8(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "center-on-principal-plane", "e0", "planar", "named"),
                          m=2)
    return e_instance(src, Arrangement(list(arr)[:2]))


@checks("chiral-domain/lemma-8", source("Lemma 8"), "lemma", generate=gen_lemma_8, default_instances=25)
def check_lemma_8(inst) -> Outcome:
    """For two cameras: if c_j has nonnegative depth in the other camera, E_j ⊆ C_A; otherwise (e_12, e_21) is the only
    point of E_j in C_A.

    Two cameras: if depth(c_j; A_i) >= 0 then E_j ⊆ C_A, otherwise (e_12, e_21) is the only point of E_j in
    C_A (tested pointwise on E_j points of every kind)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    nonneg = arr.rays[1 - j].dot(arr.centers[j]) >= 0
    inC = ji.in_C(arr, p)[0]
    is_e = projectively_equal(p[0], arr.epipole(0, 1)) and projectively_equal(p[1], arr.epipole(1, 0))
    ok = inC if nonneg else (inC == is_e)
    return Outcome(ok, "" if ok else f"depth >= 0: {nonneg}, in C: {inC}, p = e: {is_e}",
                   {"depth_nonneg": nonneg, "in_C": inC, "p_is_e": is_e})


def gen_lemma_8_proof(src):
    inst = gen_lemma_8(src)
    arr = inst["arrangement"]
    inst["p"] = ji.E_point(arr, 1, gen.integer_vector(src, 3, 6) if src.boolean() else arr.epipole(1, 0))
    inst["lambda1"] = fmpq(src.choice((-3, -1, 2, 5)), src.integer(1, 3))
    return inst


@checks("chiral-domain/lemma-8/proof", source("proof of Lemma 8, (43)-(48)"), "lemma", generate=gen_lemma_8_proof,
        default_instances=10)
def check_lemma_8_proof(inst) -> Outcome:
    """s_1 = G_1 b = e_12, s_2 = -G_2 b = e_21; (43)-(46); (47); (48) depth(c_2; A_1) = det(G_1) s_13 / (|det G_1|
    |G_1,3.|).

    The displays of Lemma 8's proof (j = 2): s_1 = G_1 c~_2 + t_1 = G_1 b = e_12, s_2 = G_2 c~_1 + t_2 = -G_2 b =
    e_21; at p_1 = lambda_1 s_1 only (43) is not identically 0 and equals det(G_1) lambda_1^2 s_13 |b x a_2|^2
    ((44)-(45)); (47) b x a_2 = 0 iff p_2 ~ e_21; (48) depth(c_2; A_1) = det(G_1) s_13 / (|det G_1| |G_1,3.|)."""
    import sympy as sp

    arr, p = inst["arrangement"], inst["p"]
    lam1 = inst["lambda1"]
    A1, A2 = arr
    b = A2.center_affine - A1.center_affine
    s1 = A1.G @ A2.center_affine + A1.t
    s2 = A2.G @ A1.center_affine + A2.t
    ok = s1 == A1.G @ b and s1 == arr.epipole(0, 1) and s2 == -(A2.G @ b) and s2 == arr.epipole(1, 0)
    p = [s1 * lam1, ji.image_tuple(arr, p)[1]]
    a = ji.a_vectors(arr, p)
    ok = ok and a[0] == b * lam1 and b.cross(a[0]).is_zero()
    terms = {(t["family"], t["i"], t["j"]): t["value"] for t in ji.definition_4_terms(arr, p)}
    bx = b.cross(a[1])
    ok = ok and terms[("first", 1, 0)] == 0 and terms[("second", 0, 1)] == 0
    ok = ok and terms[("first", 0, 1)] == A1.det_G * lam1 ** 2 * s1[2] * bx.dot(bx)
    ok = ok and bx.is_zero() == projectively_equal(p[1], arr.epipole(1, 0))
    depth = A1.depth_expr(arr.centers[1])
    R = lambda x: sp.Rational(int(x.p), int(x.q))  # noqa: E731
    norm = sp.sqrt(sum(R(A1.G[2, k]) ** 2 for k in range(3)))
    ok = ok and sp.simplify(depth - R(A1.det_G) * R(s1[2]) / (abs(R(A1.det_G)) * norm)) == 0
    return Outcome(ok, "", {"s1": s1, "s2": s2})
