"""Seed 001 (Triggs) §6 and §10, Table 2: reconstruction equations, scale factors and reconstruction in joint
image space (catalogue C13-C14, C45-C46, R1-R5).

Table 2 rows are claims ``triggs/table-2/R1`` .. ``R5`` with symbolic proofs (``proofs/triggs_table2_Rn.py``).
Errata: R1 and R2 hold only with the table epipole ``\\hat e = -e`` (the sign erratum of Table 1, ET1); R4 as
printed is false and holds with the signs of its lambda_3 and lambda_4 terms reversed (ET4).
"""

from __future__ import annotations

from flint import fmpq

from ...errors import PointError
from ...numbers import Matrix, Vector
from ...tensors import reconstruction_equations as rq
from ...tensors.instances import generic_cameras
from ...tensors.joint_image import JointImage
from ..base import Erratum, Outcome, claim, register
from ._common import _src, rig, scaled_images, vec, world_point
from .table1 import ERRATUM_SIGN, GOLDEN

GOLDEN4 = GOLDEN + [[[1, 1, 0, 0], [0, 1, 1, 1], [1, 0, 1, -2]]]
GOLDEN5 = GOLDEN4 + [[[2, 0, 1, 0], [0, 1, 0, -1], [1, 1, 1, 1]]]
ERRATUM_R4 = "E19 seed 001 Table 2 R4: the signs of the lambda_3 and lambda_4 terms"

_PRINTED = {
    "R1": "0_{A2} = (F_{A1A2} x^{A1}) lambda_1 + (eps_{A2B2C2} e_1^{B2} x^{C2}) lambda_2",
    "R2": "0^{A2A3} = (G_{A1}^{A2A3} x^{A1}) lambda_1 - (e_1^{A3} x^{A2}) lambda_2 + (e_1^{A2} x^{A3}) lambda_3",
    "R3": "0_{A1A2}^{A3} = (eps_{A1B1C1} G_{A2}^{B1A3} x^{C1}) lambda_1 + (eps_{A2B2C2} G_{A1}^{B2A3} x^{C2}) "
          "lambda_2 - (F_{A1A2} x^{A3}) lambda_3",
    "R4": "0_{A1}^{A2A3A4} = (eps_{A1B1C1} H^{B1A2A3A4} x^{C1}) lambda_1 + (G_{A1}^{A4A3} x^{A2}) lambda_2 - "
          "(G_{A1}^{A2A4} x^{A3}) lambda_3 + (G_{A1}^{A2A3} x^{A4}) lambda_4",
    "R5": "0^{A1A2A3A4A5} = (H^{A2A3A4A5} x^{A1}) lambda_1 - (H^{A1A3A4A5} x^{A2}) lambda_2 + (H^{A1A2A4A5} x^{A3}) "
          "lambda_3 - (H^{A1A2A3A5} x^{A4}) lambda_4 + (H^{A1A2A3A4} x^{A5}) lambda_5",
}


def gen_match(m: int, kind=None):
    def gen(src):
        r = rig(src, m, kind)
        cams = r["cameras"]
        X = world_point(src, cams)
        xs, s = scaled_images(src, cams, X)
        return {"cameras": cams, "kind": r["kind"], "X": X, "points": xs, "scales": s}
    return gen


def _zero(res: dict) -> list:
    return [(k, v) for k, v in res.items() if v != 0]


def make_row_check(name: str):
    k = rq.TABLE2_IMAGES[name]

    def check(inst) -> Outcome:
        cams, xs, s = inst["cameras"][:k], inst["points"][:k], inst["scales"][:k]
        t = rq.JointTensors.of(JointImage(cams))
        bad = _zero(rq.table2_residual(name, t, xs, s))
        ev = {"kind": inst["kind"]}
        if bad:
            return Outcome(False, f"{name} nonzero at {bad[0]} with the true scale factors", ev)
        # the row alone determines the scale factors up to one overall scale (generic rig and point)
        rows = rq.table2_lambda_system(name, t, xs)
        M = Matrix([v for v in rows.values()])
        null = M.nullspace()
        ev["rank_in_lambda"] = M.rank()
        if inst["kind"] == "generic":
            if len(null) != 1 or Matrix.from_rows([null[0], Vector(s)]).rank() != 1:
                return Outcome(False, f"{name}: the lambda system has null space {null}", ev)
        return Outcome(True, "", ev)
    return check


def _golden_match(k):
    cams = GOLDEN5[:k]
    X = Vector([1, 2, -1, 3])
    J = JointImage(cams)
    s = [fmpq(1), fmpq(2), fmpq(-3), fmpq(1, 2), fmpq(5)][:k]
    xs = [(J.cameras[i] @ X) / s[i] for i in range(k)]
    return J, xs, s


def make_row_evidence(name: str):
    def evidence() -> Outcome:
        from ..proofs import run_proof

        k = rq.TABLE2_IMAGES[name]
        J, xs, s = _golden_match(k)
        t = rq.JointTensors.of(J)
        bad = _zero(rq.table2_residual(name, t, xs, s, printed=True))
        ev = {"rig": "catalogue X1 rig (+ a fifth camera), X = (1, 2, -1, 3), lambdas (1, 2, -3, 1/2, 5)",
              "printed_nonzero": len(bad), "example": {"index": list(bad[0][0]), "value": bad[0][1]} if bad else None}
        if name == "R4":  # the second factor read as G^{A3A4} instead of G^{A4A3}: still false
            alt = rq._r4(t, xs, (-1, -1, 1))
            ev["printed_with_G^{A3A4}_nonzero"] = len(_zero({kk: sum((c * l for c, l in zip(v, s)), fmpq(0))
                                                              for kk, v in alt.items()}))
        pr = run_proof(f"triggs_table2_{name}")
        ev["corrected_form_proof"] = {kk: pr[kk] for kk in ("proof", "ok", "seconds", "identities")}
        ok = bool(bad) and pr["ok"] and (name != "R4" or ev["printed_with_G^{A3A4}_nonzero"] > 0)
        return Outcome(ok, f"{len(bad)} components of the printed row are nonzero at a true match", ev)
    return evidence


for _n in rq.TABLE2:
    _err = None
    if _n in ("R1", "R2"):
        _err = Erratum(printed=_PRINTED[_n] + "  (e as defined in §7.9)",
                       corrected=_PRINTED[_n] + "  with hat e = -e (image-j index last in I)", evidence=make_row_evidence(_n),
                       errata_id=ERRATUM_SIGN)
    elif _n == "R4":
        _err = Erratum(printed=_PRINTED["R4"],
                       corrected="0_{A1}^{A2A3A4} = (eps_{A1B1C1} H^{B1A2A3A4} x^{C1}) lambda_1 + (G_{A1}^{A4A3} x^{A2}) "
                                 "lambda_2 + (G_{A1}^{A2A4} x^{A3}) lambda_3 - (G_{A1}^{A2A3} x^{A4}) lambda_4, i.e. "
                                 "eps H x_1 lambda_1 = G^{A3A4} x_2 lambda_2 - G^{A2A4} x_3 lambda_3 + G^{A2A3} x_4 "
                                 "lambda_4", evidence=make_row_evidence("R4"), errata_id=ERRATUM_R4)
    register(claim(
        id=f"triggs/table-2/{_n}", source=_src("§10, Table 2", f"{_n} {rq.TABLE2_LABELS[_n]}"), kind="table",
        statement=f"Table 2 {_n} {rq.TABLE2_LABELS[_n]}: {_PRINTED[_n]}, for a matching set of image points with "
                  "lambda_i the scale factors placing sum_i lambda_i x^{A_i} in the joint image; the row determines "
                  "the lambdas up to scale.",
        check=make_row_check(_n), generate=gen_match(rq.TABLE2_IMAGES[_n]), proof=f"triggs_table2_{_n}",
        erratum=_err, expected="proved", default_instances=8))


# ---------------------------------------------------------------------------------------------------------------
# §10 text: scale factors from the joint image system; the R1 ratio
# ---------------------------------------------------------------------------------------------------------------

def gen_lambda(src):
    m = [2, 3, 4][src.integer(0, 2)] if hasattr(src, "integer") else 3
    return gen_match(m, "generic")(src)


def check_lambda(inst) -> Outcome:
    """§10: given I and a matching set of image points, the joint image reconstruction system
    I^{[alpha..} (sum lambda_i x_i)^{beta]} = 0 determines the lambdas up to one overall scale (they are the true
    scale factors), and the reconstructed point sum lambda_i x_i lies in the joint image.  The R1 formula
    lambda_2/lambda_1 = (F^T x_1).(e x x_2)/|e x x_2|^2 (stated e) gives the true ratio exactly."""
    cams, xs, s = inst["cameras"], inst["points"], inst["scales"]
    J = JointImage(cams)
    out = rq.reconstruct_in_joint_image(J, xs)
    if out is None:
        return Outcome(False, "the joint image system does not have a 1-dimensional null space", {})
    xa, lam = out
    ok = Matrix.from_rows([Vector(lam), Vector(s)]).rank() == 1 and J.contains(xa)
    ratio = rq.lambda_ratio_R1(J.fundamental(0, 1), J.epipole(0, 1), xs[0], xs[1])
    ok = ok and ratio == s[1] / s[0]
    return Outcome(ok, "" if ok else f"lambdas {lam} vs true {s}; R1 ratio {ratio}", {"m": len(cams),
                                                                                      "R1_ratio": ratio})


register(claim(
    id="triggs/section-10/scale-factors", source=_src("§10", "C45"), kind="text claim",
    statement="Given the Grassmannian and matching image points, the joint image reconstruction system (redundant, "
              "linear in the lambda_i) recovers the scale factors up to one overall scale and places "
              "sum_i lambda_i x^{A_i} in the joint image; m - 1 equations suffice (R1: one ratio).",
    check=check_lambda, generate=gen_lambda, default_instances=6))


def gen_joint_equations(src):
    m = 2 + src.integer(0, 2)
    r = rig(src, m, ["generic", "scaled", "collinear"][src.integer(0, 2)])
    cams = r["cameras"]
    X = world_point(src, cams)
    xs, s = scaled_images(src, cams, X)
    bad = list(xs)
    bad[-1] = vec(src)
    return {"cameras": cams, "kind": r["kind"], "points": xs, "scales": s, "X": X, "nonmatch": bad}


def check_joint_equations(inst) -> Outcome:
    """§6/§10 (C46): the joint image equations have a nonzero solution iff the basic system does (both
    directions: at a match and at a perturbed tuple), and their solution is P^alpha X (up to scale)."""
    cams = inst["cameras"]
    J = JointImage(cams)
    res = []
    for pts in (inst["points"], inst["nonmatch"]):
        basic = rq.reconstruct(cams, pts)
        joint = rq.reconstruct_in_joint_image(J, pts)
        nb = len(rq.basic_reconstruction_matrix(cams, pts).nullspace())
        nj = len(rq.joint_image_system(J, pts).nullspace())
        if (nb == 0) != (nj == 0):
            return Outcome(False, f"basic null space {nb}, joint image null space {nj}", {})
        if basic is not None and joint is not None:
            PX = J.P @ basic.X
            if Matrix.from_rows([PX, joint[0]]).rank() != 1:
                return Outcome(False, "the joint image solution is not P X", {})
        res.append((nb, nj))
    ok = res[0][0] >= 1
    return Outcome(ok, "" if ok else "no solution at a match", {"null_dims": res, "kind": inst["kind"]})


register(claim(
    id="triggs/section-6/joint-image-equations", source=_src("§6, §10", "D15, C46"), kind="text claim",
    statement="The basic reconstruction system is equivalent to the joint image reconstruction equations "
              "I^{[alpha..gamma} (sum_i lambda_i x^{A_i})^{delta]} = 0: the span of the image vectors meets I^alpha "
              "exactly at the reconstruction.",
    check=check_joint_equations, generate=gen_joint_equations, default_instances=8))


# ---------------------------------------------------------------------------------------------------------------
# §6: basic and reduced systems
# ---------------------------------------------------------------------------------------------------------------

def gen_basic(src):
    m = 2 + src.integer(0, 2)
    r = rig(src, m, "generic")
    cams = r["cameras"]
    X = world_point(src, cams)
    xs, s = scaled_images(src, cams, X)
    return {"cameras": cams, "X": X, "points": xs, "scales": s, "random": [vec(src) for _ in cams],
            "same_centre": rig(src, m, "same-centre")["cameras"]}


def check_basic(inst) -> Outcome:
    """C13: at a match the (3m) x (m+4) basic system has rank m+3 and its null vector is (X; -lambda) with the
    true scale factors; at random points it has full rank m+4 (no solution: matching constraints violated); with
    one camera (D = 2 < d = 3) the solution is not unique; with all centres equal (rank P^alpha = 3 < d+1) the
    null space is at least 2-dimensional."""
    cams, xs, s, X = inst["cameras"], inst["points"], inst["scales"], inst["X"]
    m = len(cams)
    M = rq.basic_reconstruction_matrix(cams, xs)
    rec = rq.reconstruct(cams, xs)
    ok = M.rank() == m + 3 and rec is not None
    ok = ok and Matrix.from_rows([Vector(list(rec.X) + rec.lambdas), Vector(list(X) + s)]).rank() == 1
    rnd = rq.basic_reconstruction_matrix(cams, inst["random"]).rank()
    one = len(rq.basic_reconstruction_matrix(cams[:1], xs[:1]).nullspace())
    same = inst["same_centre"]
    Xs = world_point_from(same)
    ys = [P.matrix @ Xs for P in same]
    deg = len(rq.basic_reconstruction_matrix(same, ys).nullspace())
    ok = ok and rnd == m + 4 and one >= 2 and deg >= 2 and JointImage(same).rank() == 3
    return Outcome(ok, "" if ok else f"ranks {M.rank()}, random {rnd}, one-camera null {one}, same-centre null {deg}",
                   {"m": m, "rank_match": M.rank(), "rank_random": rnd, "null_one_camera": one,
                    "null_same_centre": deg})


def world_point_from(cams) -> Vector:
    import random

    return world_point(random.Random(0), cams)


register(claim(
    id="triggs/section-6/basic-reconstruction", source=_src("§6", "C13, N8"), kind="text claim",
    statement="Any nonzero solution of the (D+m) x (d+1+m) basic reconstruction equations gives the world point and "
              "the scale factors; D < d or rank P^alpha < d+1 rules out a unique solution, and D > d overdetermines "
              "the system (a solution exists only when the matching constraints hold).",
    check=check_basic, generate=gen_basic, default_instances=8))


def gen_reduced(src):
    m = 2 + src.integer(0, 2)
    cams = generic_cameras(src, m)
    # about a third of the time, choose X with x^{0_1} = 0 (P_1^0 X = 0), to reach the relabelling case
    if src.integer(0, 2) == 0:
        basis = Matrix([list(cams[0].matrix.row(0))]).nullspace()
        while True:
            c = [src.integer(-4, 4) for _ in range(3)]
            X = sum((b * k for b, k in zip(basis, c)), Vector([0, 0, 0, 0]))
            if all(not (P.matrix @ X).is_zero() for P in cams):
                break
    else:
        X = world_point(src, cams)
    xs, s = scaled_images(src, cams, X)
    return {"cameras": cams, "X": X, "points": xs, "scales": s, "random": [vec(src) for _ in cams]}


def check_reduced(inst) -> Outcome:
    """C14: the 2m x 4 reduced system has rank 3 at a match (unique X) and rank 4 at random points; when every
    x^{0_i} != 0 it is equivalent to the basic system (same X; lambda_i = P^{0_i} X / x^{0_i} are the true scale
    factors), and x^{[A} P^{B]} X = 0 holds for every pair (A, B).  With some x^{0_i} = 0 the literal system is
    refused (the paper's assumption) and the relabelled one is used."""
    cams, xs, s, X = inst["cameras"], inst["points"], inst["scales"], inst["X"]
    zero0 = any(x[0] == 0 for x in xs)
    if zero0:
        try:
            rq.reduced_reconstruction_matrix(cams, xs)
            return Outcome(False, "x^0 = 0 was not refused", {})
        except PointError:
            pass
    R = rq.reduced_reconstruction_matrix(cams, xs, relabel=True)
    null = R.nullspace()
    ok = R.rank() == 3 and len(null) == 1 and Matrix.from_rows([null[0], X]).rank() == 1
    lam = rq.scale_factors_from_point(cams, xs, X)
    ok = ok and lam == s
    pairs = all(x[A] * P.matrix.row(B).dot(X) - x[B] * P.matrix.row(A).dot(X) == 0
                for P, x in zip(cams, xs) for A in range(3) for B in range(3))
    rnd = rq.reduced_reconstruction_matrix(cams, inst["random"], relabel=True).rank()
    ok = ok and pairs and rnd == 4
    return Outcome(ok, "" if ok else f"rank {R.rank()}, random {rnd}, lambdas {lam} vs {s}",
                   {"x0_zero": zero0, "rank_match": R.rank(), "rank_random": rnd})


register(claim(
    id="triggs/section-6/reduced-reconstruction", source=_src("§6", "C14, N9"), kind="text claim",
    statement="With x^{0_i} != 0, lambda_i = (P^{A_i}_a x^a)/x^{0_i} and the D x (d+1) reduced equations "
              "(x^{0_i} P^{A_i}_a - x^{A_i} P^{0_i}_a) x^a = 0 are equivalent to the basic ones (from "
              "x^{[A_i} P^{B_i]}_a x^a = 0 with B_i = 0_i).",
    check=check_reduced, generate=gen_reduced, default_instances=10))
