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
from ...tensors.joint_image import JointImage
from .._shapes import iff, nonzero, proof_evidence, residual_outcome
from ..base import Erratum, Outcome, checks
from ._common import GOLDEN5, _src, rig, scaled_images, vec, world_point
from .table1 import ERRATUM_SIGN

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


def _row_tensors(name: str, inst):
    k = rq.TABLE2_IMAGES[name]
    cams, xs, s = inst["cameras"][:k], inst["points"][:k], inst["scales"][:k]
    return rq.JointTensors.of(JointImage(cams)), xs, s


def make_row_check(name: str):
    def check(inst) -> Outcome:
        """The corrected row vanishes at the match with the true scale factors, and on a generic rig the row
        alone determines the scale factors up to one overall scale."""
        t, xs, s = _row_tensors(name, inst)
        out = residual_outcome(f"{name} with the true scale factors", rq.table2_residual(name, t, xs, s),
                               {"kind": inst["kind"]})
        if not out.ok:
            return out
        M = Matrix([v for v in rq.table2_lambda_system(name, t, xs).values()])
        null = M.nullspace()
        out.evidence["rank_in_lambda"] = M.rank()
        if inst["kind"] == "generic" and (len(null) != 1 or Matrix.from_rows([null[0], Vector(s)]).rank() != 1):
            return Outcome(False, f"{name}: the lambda system has null space {null}", out.evidence)
        return out
    check.__name__ = f"check_{name}"
    return check


def make_row_printed_check(name: str):
    def printed_check(inst) -> Outcome:
        """The row as printed (e as defined in §7.9; R4 with its printed signs) vanishes at the match with the true
        scale factors."""
        t, xs, s = _row_tensors(name, inst)
        return residual_outcome(f"{name} as printed", rq.table2_residual(name, t, xs, s, printed=True),
                                {"kind": inst["kind"]})
    return printed_check


def golden_match(k: int) -> dict:
    """The witness of the printed rows: the catalogue's golden rig X1 (with a fourth and fifth camera),
    X = (1, 2, -1, 3) and the scale factors (1, 2, -3, 1/2, 5)."""
    cams = GOLDEN5[:k]
    X = Vector([1, 2, -1, 3])
    s = [fmpq(1), fmpq(2), fmpq(-3), fmpq(1, 2), fmpq(5)][:k]
    J = JointImage(cams)
    return {"cameras": cams, "kind": "golden (catalogue X1 + two cameras)", "X": X,
            "points": [(J.cameras[i] @ X) / s[i] for i in range(k)], "scales": s}


def r4_evidence() -> Outcome:
    """R4: besides the printed row (the witness), the reading with the second factor G^{A3A4} instead of
    G^{A4A3} is false too, and the corrected row is proved symbolically."""
    inst = golden_match(4)
    t, xs, s = _row_tensors("R4", inst)
    alt = rq._r4(t, xs, (-1, -1, 1))
    bad = nonzero({k: sum((c * l for c, l in zip(v, s)), fmpq(0)) for k, v in alt.items()})
    pr = proof_evidence("triggs_table2_R4")()
    return Outcome(bool(bad) and pr.ok, f"read with G^{{A3A4}} the printed R4 has {len(bad)} nonzero components; "
                                        + pr.detail, dict(pr.evidence, **{"printed_with_G^{A3A4}_nonzero": len(bad)}))


def _row_erratum(name: str):
    if name in ("R1", "R2"):
        return Erratum(printed=_PRINTED[name] + "  (e as defined in §7.9)",
                       corrected=_PRINTED[name] + "  with hat e = -e (image-j index last in I)",
                       errata_id=ERRATUM_SIGN, kind="error", printed_check=make_row_printed_check(name),
                       witness=lambda: golden_match(rq.TABLE2_IMAGES[name]),
                       evidence=proof_evidence(f"triggs_table2_{name}"))
    if name == "R4":
        return Erratum(printed=_PRINTED["R4"],
                       corrected="0_{A1}^{A2A3A4} = (eps_{A1B1C1} H^{B1A2A3A4} x^{C1}) lambda_1 + (G_{A1}^{A4A3} "
                                 "x^{A2}) lambda_2 + (G_{A1}^{A2A4} x^{A3}) lambda_3 - (G_{A1}^{A2A3} x^{A4}) "
                                 "lambda_4, i.e. eps H x_1 lambda_1 = G^{A3A4} x_2 lambda_2 - G^{A2A4} x_3 lambda_3 + "
                                 "G^{A2A3} x_4 lambda_4",
                       errata_id=ERRATUM_R4, kind="error", printed_check=make_row_printed_check("R4"),
                       witness=lambda: golden_match(4), evidence=r4_evidence)
    return None


for _n in rq.TABLE2:
    checks(f"triggs/table-2/{_n}", _src("§10, Table 2", f"{_n} {rq.TABLE2_LABELS[_n]}"), "table",
           f"Table 2 {_n} {rq.TABLE2_LABELS[_n]}: {_PRINTED[_n]}, for a matching set of image points with lambda_i "
           "the scale factors placing sum_i lambda_i x^{A_i} in the joint image; the row determines the lambdas up "
           "to scale.",
           generate=gen_match(rq.TABLE2_IMAGES[_n]), proof=f"triggs_table2_{_n}", erratum=_row_erratum(_n),
           expected="proved", default_instances=8)(make_row_check(_n))


# ---------------------------------------------------------------------------------------------------------------
# §10 text: scale factors from the joint image system; the R1 ratio
# ---------------------------------------------------------------------------------------------------------------

def gen_lambda(src):
    return gen_match((2, 3, 4)[src.integer(0, 2)], "generic")(src)


@checks("triggs/section-10/scale-factors", _src("§10", "C45"), "text claim", generate=gen_lambda, default_instances=6)
def check_lambda(inst) -> Outcome:
    """Given the Grassmannian and matching image points, the joint image reconstruction system (redundant, linear in the
    lambda_i) recovers the scale factors up to one overall scale and places sum_i lambda_i x^{A_i} in the joint image; m
    - 1 equations suffice (R1: one ratio).

    §10: given I and a matching set of image points, the joint image reconstruction system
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


def gen_joint_equations(src):
    """m = 2..4 cameras (generic, rescaled or with collinear centres) and an image tuple that is a match (the
    projections of a world point, rescaled) or, in half the draws, the match with its last point replaced by a
    random one."""
    m = 2 + src.integer(0, 2)
    r = rig(src, m, ("generic", "scaled", "collinear")[src.integer(0, 2)])
    cams = r["cameras"]
    X = world_point(src, cams)
    xs, s = scaled_images(src, cams, X)
    tuple_kind = ("match", "perturbed")[src.integer(0, 1)]
    if tuple_kind == "perturbed":
        xs = xs[:-1] + [vec(src)]
    return {"cameras": cams, "kind": r["kind"], "points": xs, "scales": s, "X": X, "tuple": tuple_kind}


@checks("triggs/section-6/joint-image-equations", _src("§6, §10", "D15, C46"), "text claim",
        generate=gen_joint_equations, default_instances=8, directions={"if": 2, "only_if": 2})
def check_joint_equations(inst) -> Outcome:
    """The basic reconstruction system is equivalent to the joint image reconstruction equations I^{[alpha..gamma}
    (sum_i lambda_i x^{A_i})^{delta]} = 0: the span of the image vectors meets I^alpha exactly at the reconstruction.

    §6/§10 (C46), both directions: the basic system has a nonzero solution iff the joint image equations do
    (a match exercises "only if", a perturbed tuple "if"), a match always has one, and the joint image solution is
    P^alpha X (up to scale) for the X of the basic system."""
    cams, pts = inst["cameras"], inst["points"]
    J = JointImage(cams)
    nb = len(rq.basic_reconstruction_matrix(cams, pts).nullspace())
    nj = len(rq.joint_image_system(J, pts).nullspace())
    out = iff(nb > 0, nj > 0, "basic system solvable vs joint image equations solvable",
              {"null_dims": [nb, nj], "kind": inst["kind"], "tuple": inst["tuple"]})
    if out.ok and inst["tuple"] == "match" and nb == 0:
        return Outcome(False, "no solution at a match", out.evidence, direction=out.direction)
    basic, joint = rq.reconstruct(cams, pts), rq.reconstruct_in_joint_image(J, pts)
    if out.ok and basic is not None and joint is not None and Matrix.from_rows([J.P @ basic.X, joint[0]]).rank() != 1:
        return Outcome(False, "the joint image solution is not P X", out.evidence, direction=out.direction)
    return out


# ---------------------------------------------------------------------------------------------------------------
# §6: basic and reduced systems
# ---------------------------------------------------------------------------------------------------------------

def gen_basic(src):
    m = 2 + src.integer(0, 2)
    r = rig(src, m, "generic")
    cams = r["cameras"]
    X = world_point(src, cams)
    xs, s = scaled_images(src, cams, X)
    same = rig(src, m, "same-centre")["cameras"]
    return {"cameras": cams, "X": X, "points": xs, "scales": s, "random": [vec(src) for _ in cams],
            "same_centre": same, "same_centre_X": world_point(src, same)}


@checks("triggs/section-6/basic-reconstruction", _src("§6", "C13, N8"), "text claim", generate=gen_basic,
        default_instances=8)
def check_basic(inst) -> Outcome:
    """Any nonzero solution of the (D+m) x (d+1+m) basic reconstruction equations gives the world point and the scale
    factors; D < d or rank P^alpha < d+1 rules out a unique solution, and D > d overdetermines the system (a solution
    exists only when the matching constraints hold).

    C13: at a match the (3m) x (m+4) basic system has rank m+3 and its null vector is (X; -lambda) with the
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
    ys = [P.matrix @ inst["same_centre_X"] for P in same]
    deg = len(rq.basic_reconstruction_matrix(same, ys).nullspace())
    ok = ok and rnd == m + 4 and one >= 2 and deg >= 2 and JointImage(same).rank() == 3
    return Outcome(ok, "" if ok else f"ranks {M.rank()}, random {rnd}, one-camera null {one}, same-centre null {deg}",
                   {"m": m, "rank_match": M.rank(), "rank_random": rnd, "null_one_camera": one,
                    "null_same_centre": deg})


def gen_reduced(src):
    m = 2 + src.integer(0, 2)
    cams = rig(src, m, "generic")["cameras"]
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


@checks("triggs/section-6/reduced-reconstruction", _src("§6", "C14, N9"), "text claim", generate=gen_reduced,
        default_instances=10)
def check_reduced(inst) -> Outcome:
    """With x^{0_i} != 0, lambda_i = (P^{A_i}_a x^a)/x^{0_i} and the D x (d+1) reduced equations (x^{0_i} P^{A_i}_a -
    x^{A_i} P^{0_i}_a) x^a = 0 are equivalent to the basic ones (from x^{[A_i} P^{B_i]}_a x^a = 0 with B_i = 0_i).

    C14: the 2m x 4 reduced system has rank 3 at a match (unique X) and rank 4 at random points; when every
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
