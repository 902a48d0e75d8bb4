"""Seed 002 (Hartley & Mundy) Part V §5:2: the trifocal tensor from the normalised cameras M = [I | 0], M', M'':
line transfer (5.5), the point x = (u; t) seen from view 1 and its depth (5.7), point transfer (5.9), and the
retrieval of the cameras from T (§5:2.6, (5.12)).

Extraction garbles (not errata): the text extraction prints the projection "by the usual formula" as
u'^i ≈ a_i^i x_j, meaning a^i_j x_j; the errata of the section are the denominator of (5.7) (E51) and the a^i_4 u^k
of the display before it (E140).
"""

from __future__ import annotations

from flint import fmpq

from ....geometry import Camera
from ....numbers import Matrix, Vector
from ....tensors import epipole, trifocal_tensor
from ....tensors.constraints import line_transfer, point_transfer
from ....tensors.estimation import cameras_from_trifocal, closed_form_512, epipoles_from_trifocal, projective_gauge
from ....tensors.instances import draw_int, images, world_point
from ....tensors.trifocal import trifocal_normal_form
from ..._shapes import checks_under
from ...base import Erratum, Outcome, checks, jsonable
from ._common import _rig, _src, _vec, gen_table


# ---------------------------------------------------------------------------------------------------------------
# transfer, retrieval, identities
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-5.5/line-transfer", _src("§5:2.3, §5:3.2", "(5.5), (5.34)"), "text claim",
        generate=gen_table(3), default_instances=20)
def check_line_transfer(inst) -> Outcome:
    """lambda_p ~ lambda'_q lambda''_r T_p^{qr} for corresponding lines (line transfer); (5.6) holds for the points of
    lambda.

    (5.5)/(5.34): l'_q l''_r T_p^{qr} is a nonzero multiple of the true image line l in view 1; (5.6) holds for
    points of l."""
    cams, us, ls = inst["cameras"], inst["points"], inst["lines"]
    T = trifocal_tensor(*cams[:3])
    t = line_transfer(T, ls[1], ls[2])
    ok = not t.is_zero() and t.cross(ls[0]).is_zero() and us[0].dot(t) == 0
    return Outcome(ok, "" if ok else f"transferred {t}, true {ls[0]}", {"transferred": t, "true": ls[0]})


@checks("hartley-mundy/equation-5.9/point-transfer", _src("§5:2.4", "(5.9)"), "text claim", generate=gen_table(3),
        default_instances=20)
def check_point_transfer(inst) -> Outcome:
    """u''^l ~ u^k (u'^i T_k^{jl} - u'^j T_k^{il}) for each pair i != j (point transfer).

    (5.9): for each pair i != j, u^k (u'^i T_k^{jl} - u'^j T_k^{il}) is a nonzero multiple of u''."""
    cams, us = inst["cameras"], inst["points"]
    T = trifocal_tensor(*cams[:3])
    out = {}
    for i, j in ((0, 1), (0, 2), (1, 2)):
        t = point_transfer(T, us[0], us[1], i, j)
        out[f"{i + 1}{j + 1}"] = t
        if t.is_zero() or not t.cross(us[2]).is_zero():
            return Outcome(False, f"pair ({i + 1}, {j + 1}) transfers to {t}, true {us[2]}", out)
    return Outcome(True, "all three pairs transfer to u''", out)



def gen_retrieval(src):
    inst = _rig(src, 3)
    cams = inst["cameras"]
    inst["points"] = [images(cams, world_point(src, cams)) for _ in range(7)]
    return inst


@checks("hartley-mundy/section-5.2.6/retrieval", _src("§5:2.6, §5:2.8", "camera retrieval"), "algorithm",
        generate=gen_retrieval, default_instances=8)
def check_retrieval(inst) -> Outcome:
    """The epipoles a_4, b_4 are the common perpendiculars of the left / right null spaces of T_1, T_2, T_3; the cameras
    M', M'' follow linearly from (5.4) with the gauge a_j^i a_4^i = 0, and the reconstruction is unique up to
    projectivity.

    §5:2.6: from T estimated linearly from 7 exact point triples, the epipoles are the common normals of the
    slices' null vectors, the cameras ([I|0], M', M'') solve (5.4) in the gauge a_j . a_4 = 0, the tensor
    recomputed from them by (5.30) equals T, and they equal the true cameras up to a world homography."""
    from ....tensors.estimation import estimate_trifocal

    cams = inst["cameras"]
    est = estimate_trifocal(inst["points"])
    T = est.tensor
    e2, e3 = epipoles_from_trifocal(T)
    epi_ok = e2.cross(epipole(image=cams[1], of=cams[0])).is_zero() and e3.cross(epipole(image=cams[2], of=cams[0])).is_zero()
    M = cameras_from_trifocal(T)
    recomputed = trifocal_tensor(*M)
    gauge = projective_gauge(cams, M)
    ok = epi_ok and recomputed == T and gauge is not None and est.rank == 26
    return Outcome(ok, "" if ok else f"epipoles {epi_ok}, recomputed equal {recomputed == T}, gauge {gauge}",
                   {"design_rank": est.rank, "epipoles": [e2, e3], "cameras": [P.matrix for P in M],
                    "world_homography": gauge[0] if gauge else None})



def gen_512(src):
    """Normal-form cameras whose epipoles a_4, b_4 are rational unit vectors (Pythagorean quadruples), and the
    scales (k, k') of the epipoles a reader of the printed (5.12) may find as "common perpendiculars" (any
    nonzero multiples; k = k' = 1 in about a third of the draws)."""
    units = [(2, 3, 6, 7), (1, 4, 8, 9), (2, 6, 9, 11), (6, 6, 7, 11), (3, 4, 12, 13), (2, 10, 11, 15)]

    def unit():
        a, b, c, d = units[draw_int(src, 0, len(units) - 1)]
        s = [1 if draw_int(src, 0, 1) else -1 for _ in range(3)]
        perm = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][draw_int(src, 0, 2)]
        v = [fmpq(s[0] * a, d), fmpq(s[1] * b, d), fmpq(s[2] * c, d)]
        return Vector([v[k] for k in perm])
    while True:
        a4, b4 = unit(), unit()
        B = Matrix([[draw_int(src, -9, 9) for _ in range(3)] + [a4[i]] for i in range(3)])
        C = Matrix([[draw_int(src, -9, 9) for _ in range(3)] + [b4[i]] for i in range(3)])
        if B.rank() == 3 and C.rank() == 3:
            scales = [fmpq(1), fmpq(1)] if draw_int(src, 0, 2) == 0 else \
                [fmpq(draw_int(src, 1, 9), draw_int(src, 1, 3)) * src.choice((1, -1)) for _ in range(2)]
            return {"B": Camera(B), "C": Camera(C), "a4": a4, "b4": b4, "scales": scales}


def _rebuilt(inst, a4, b4, rational=False):
    """(T, the tensor (5.4) of the cameras (5.12) retrieves from T with the epipoles a4, b4)."""
    T = trifocal_normal_form(inst["B"], inst["C"])
    M2, M3 = closed_form_512(T, a4, b4, rational=rational)
    return T, trifocal_normal_form(Camera(M2), Camera(M3))


def printed_512(inst) -> Outcome:
    """(5.12) as printed, with a_4, b_4 'found as common perpendiculars' (no scale fixed).

    As printed: (5.12) with the epipoles found as common perpendiculars, at the instance's scales k a_4,
    k' b_4 (no normalisation stated), retrieves cameras whose tensor is T (up to scale)."""
    k, kp = inst["scales"]
    T, T2 = _rebuilt(inst, inst["a4"] * k, inst["b4"] * kp)
    ok = T2.projectively_equal(T)
    return Outcome(ok, f"epipoles scaled by {k}, {kp}: the retrieved cameras' tensor is "
                       + ("proportional to T" if ok else "not proportional to T"), {"scales": [k, kp]})


def witness_512() -> dict:
    """The instance with epipoles of norm 7 and 5."""
    from ....generate import RandomSource

    return dict(gen_512(RandomSource(seed=512)), scales=[fmpq(7), fmpq(5)])


@checks("hartley-mundy/equation-5.12", _src("§5:2.6", "(5.12) closed form"), "text claim", generate=gen_512,
        default_instances=10,
        erratum=Erratum(corrected="(5.12) holds when |a_4| = |b_4| = 1 (the unit vectors an SVD returns); for other "
                                  "scales divide the a_4 a_4^T term and b_j by |a_4|^2 and a_j by |b_4|^2.",
                        errata_id="E6 seed 002 (5.12): unstated normalisation |a_4| = |b_4| = 1", kind="reading",
                        printed_check=printed_512, witness=witness_512))
def check_512_corrected(inst) -> Outcome:
    """(5.12) a_j^i = sum_l (T_j^{il} - a_4^i a_4^k T_j^{kl}) b_4^l, b_j^i = -sum_k T_j^{ki} a_4^k retrieves cameras of
    T, provided |a_4| = |b_4| = 1.

    (5.12) with |a_4| = |b_4| = 1 returns cameras whose tensor (5.4) is exactly T; the scale-free variant
    (divide by |a_4|^2, |b_4|^2) does so for any scale of the epipoles (the instance's, and (3, -2))."""
    a4, b4 = inst["a4"], inst["b4"]
    k, kp = inst["scales"]
    ok = all(T == T2 for T, T2 in (_rebuilt(inst, a4, b4), _rebuilt(inst, a4 * 3, b4 * -2, rational=True),
                                   _rebuilt(inst, a4 * k, b4 * kp, rational=True)))
    return Outcome(ok, "" if ok else "closed form does not reproduce T", {"a4": a4, "b4": b4})


# ---------------------------------------------------------------------------------------------------------------
# (5.7): the depth t of x = (u; t) for M = [I | 0]  (issue 9 follow-up)
# ---------------------------------------------------------------------------------------------------------------

_PAIRS = ((0, 1), (0, 2), (1, 2))


def _t57(B: Matrix, u: Vector, u1: Vector, i: int, j: int, printed: bool):
    """(5.7) t = u^k (u'^i a^j_k - u'^j a^i_k) / den with den = u'^j a^i_4 - u'^i a^j_4 (corrected) or the printed
    u'^j a^j_4 - u'^i a^j_4; returns (numerator, denominator)."""
    num = sum((u[k] * (u1[i] * B[j, k] - u1[j] * B[i, k]) for k in range(3)), fmpq(0))
    den = (u1[j] * B[j, 3] - u1[i] * B[j, 3]) if printed else (u1[j] * B[i, 3] - u1[i] * B[j, 3])
    return num, den


def gen_5_7(src):
    """M = [I | 0], M' = B random; x = (u; t) with t = X_4 scaled like u: X finite, at infinity (t = 0), or on a
    line where one pair's denominator vanishes (u' on the line through the epipole a_4 and a coordinate vertex);
    X is redrawn when it is a centre or when every pair's denominator vanishes (no estimate: the hypothesis)."""
    while True:
        B = Matrix([[draw_int(src, -9, 9) for _ in range(4)] for _ in range(3)])
        if B.rank() == 3 and Matrix([[B[r, c] for c in range(3)] for r in range(3)]).det() != 0:
            break
    kind = ("finite", "infinity", "zero-denominator")[draw_int(src, 0, 2)]
    while True:
        if kind == "zero-denominator":
            k = draw_int(src, 0, 2)
            G = Matrix([[B[r, c] for c in range(3)] for r in range(3)])
            v = G.inverse() @ Vector([1 if r == k else 0 for r in range(3)]) * fmpq(draw_int(src, 1, 5))
            X = Vector(list(v) + [fmpq(1)])            # B X = a_4 + s e_k
        else:
            X = _vec(src, 4)
            if kind == "infinity":
                X = Vector(list(X)[:3] + [0])
        s = fmpq(draw_int(src, 1, 4)) * (1 if draw_int(src, 0, 1) else -1)
        u = Vector(list(X)[:3]) * s                     # u = [I|0] X scaled: then x = (u; t) with t = s X_4
        inst = {"B": B, "X": X, "u": u, "u1": B @ X, "t": s * X[3], "kind": kind}
        if _has_estimate(inst):
            return inst


def _seen(inst) -> bool:
    """X is no centre: its images u, u' are nonzero."""
    return not inst["u"].is_zero() and not inst["u1"].is_zero()


def _has_estimate(inst) -> bool:
    """The hypothesis of (5.7): X is no centre and some pair's (corrected) denominator is nonzero."""
    return _seen(inst) and any(_t57(inst["B"], inst["u"], inst["u1"], i, j, printed=False)[1] != 0
                               for i, j in _PAIRS)


def printed_5_7(inst) -> Outcome:
    """t = u^k (u'^i a^j_k - u'^j a^i_k) / (u'^j a^j_4 - u'^i a^j_4)   (5.7)

    (5.7) as printed, as the equations t (u'^j a^j_4 - u'^i a^j_4) = u^k (u'^i a^j_k - u'^j a^i_k) for the
    three pairs i < j: ok iff the instance's true t satisfies all three."""
    B, u, u1, t = inst["B"], inst["u"], inst["u1"], inst["t"]
    bad = []
    for i, j in _PAIRS:
        num, den = _t57(B, u, u1, i, j, printed=True)
        if num != t * den:
            bad.append({"pair": [i + 1, j + 1], "printed_denominator": den, "numerator": num, "t": t,
                        "printed_t": num / den if den else None})
    return Outcome(not bad, "the true t satisfies the printed (5.7) for every pair" if not bad else
                   f"pair {bad[0]['pair']}: printed t = {bad[0]['printed_t']}, true t = {t}", {"failing_pairs": bad})


def witness_5_7() -> dict:
    """B = [[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]] and X = (1, 2, 3, 5): u = (1, 2, 3), t = 5."""
    B = Matrix([[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]])
    X = Vector([1, 2, 3, 5])
    return {"B": B, "X": X, "u": Vector([1, 2, 3]), "u1": B @ X, "t": fmpq(5), "kind": "finite"}


def evidence_5_7() -> Outcome:
    """The printed denominator u'^j a^j_4 - u'^i a^j_4 gives a wrong t on the witness (exact values)."""
    out = printed_5_7(witness_5_7())
    return Outcome(not out.ok, out.detail, out.evidence)


@checks_under("hartley-mundy/equation-5.7", _src("§5:2.4", "(5.7)"), "text claim", generate=gen_5_7,
              hypothesis=_has_estimate, default_instances=30,
              erratum=Erratum(corrected="t = u^k (u'^i a^j_k - u'^j a^i_k) / (u'^j a^i_4 - u'^i a^j_4), as in the "
                                        "display after (5.7); a pair whose denominator vanishes gives no estimate "
                                        "(its equation is 0 = 0)",
                              errata_id="E51 seed 002 (5.7): the denominator of t", kind="typo",
                              printed_check=printed_5_7, witness=witness_5_7))
def check_5_7(inst) -> Outcome:
    """For M = [I | 0] and x = (u; t): t = u^k (u'^i a^j_k - u'^j a^i_k) / (u'^j a^i_4 - u'^i a^j_4), one estimate per
    pair i != j, and x ~ ((u'^j a^i_4 - u'^i a^j_4) u ; u^k (u'^i a^j_k - u'^j a^i_k)).

    §5:2.4 corrected (5.7): for each pair i != j with u'^j a^i_4 - u'^i a^j_4 != 0, t = u^k (u'^i a^j_k -
    u'^j a^i_k) / (u'^j a^i_4 - u'^i a^j_4) is the 4th coordinate of x = (u; t) (all pairs agree: 'three separate
    estimates'); where the denominator is 0 the equation reads 0 = 0 (numerator 0 too); x is the next display
    ((u'^j a^i_4 - u'^i a^j_4) u ; u^k (u'^i a^j_k - u'^j a^i_k)) ~ X; and x projects to u' in view 2."""
    B, u, u1, t, X = inst["B"], inst["u"], inst["u1"], inst["t"], inst["X"]
    used, zero_den = [], []
    for i, j in _PAIRS:
        num, den = _t57(B, u, u1, i, j, printed=False)
        if den == 0:
            if num != 0:
                return Outcome(False, f"pair ({i + 1},{j + 1}): 0 * t = {num}", {})
            zero_den.append((i + 1, j + 1))
            continue
        if num / den != t:
            return Outcome(False, f"pair ({i + 1},{j + 1}): t = {num / den}, true {t}", {"B": B, "X": X})
        x = Vector([den * c for c in u] + [num])
        if Matrix.from_rows([x, X]).rank() != 1:
            return Outcome(False, "the displayed x is not ~ X", {})
        used.append((i + 1, j + 1))
    ok = (B @ Vector(list(u) + [t])).cross(u1).is_zero()
    return Outcome(ok, "" if ok else "(u; t) does not project to u'", {"kind": inst["kind"], "pairs": used,
                                                                       "zero_denominator": zero_den, "t": t})


# ---------------------------------------------------------------------------------------------------------------
# the display before (5.7): x = (u; t) projected into the second view (E140)
# ---------------------------------------------------------------------------------------------------------------

def printed_projection(inst) -> Outcome:
    """u'^i ~ a^i_k u^k + a^i_4 u^k   (the display before (5.7))

    The display before (5.7) as printed, u'^i ~ a^i_k u^k + a^i_4 u^k: its second term read with the repeated
    index k summed as in the first (the only way the printed expression is a 3-vector), i.e. u' ~ M' (u; sum_k u^k);
    ok iff that is proportional to the instance's u'."""
    B, u, u1 = inst["B"], inst["u"], inst["u1"]
    s = sum(u, fmpq(0))
    v = Vector([sum((B[i, k] * u[k] for k in range(3)), fmpq(0)) + B[i, 3] * s for i in range(3)])
    ok = not v.is_zero() and v.cross(u1).is_zero()
    show = lambda w: "(" + ", ".join(str(x) for x in jsonable(w)) + ")"  # noqa: E731
    return Outcome(ok, f"a^i_k u^k + a^i_4 u^k = {show(v)} is " + ("" if ok else "not ")
                   + f"proportional to u' = {show(u1)}",
                   {"printed_projection": v, "u_prime": u1, "sum_u": s, "t": inst["t"]})


@checks_under("hartley-mundy/section-5.2.4/projection-into-view-2", _src("§5:2.4", "display before (5.7)"),
              "text claim", generate=gen_5_7, hypothesis=_seen, default_instances=20,
              erratum=Erratum(corrected="u'^i ~ a^i_k u^k + a^i_4 t, as the next display (u'^i (a^j_k u^k + a^j_4 t) "
                                        "= u'^j (a^i_k u^k + a^i_4 t)) and x = (u; t) require",
                              errata_id="E140 seed 002 §5:2.4: the display before (5.7) has a^i_4 u^k for a^i_4 t",
                              kind="typo", printed_check=printed_projection, witness=witness_5_7))
def check_projection(inst) -> Outcome:
    """Projecting x = (u; t) into the second image by u'^i ~ a^i_j x_j gives u'^i ~ a^i_k u^k + a^i_4 t; eliminating the
    scale, u'^i (a^j_k u^k + a^j_4 t) = u'^j (a^i_k u^k + a^i_4 t) for each choice of i, j, and of the three resulting
    equations only two are independent.

    The corrected display before (5.7): M' (u; t) = a^i_k u^k + a^i_4 t is a nonzero multiple of u'; the
    eliminated equations u'^i (a^j_k u^k + a^j_4 t) = u'^j (a^i_k u^k + a^i_4 t) hold for every i, j; and the three
    equations (i < j), as linear forms in x = (u; t), have rank 2 (only two independent)."""
    B, u, u1, t = inst["B"], inst["u"], inst["u1"], inst["t"]
    x = Vector(list(u) + [t])
    Mx = B @ x
    proj = not Mx.is_zero() and Mx.cross(u1).is_zero()
    elim = all(u1[i] * Mx[j] == u1[j] * Mx[i] for i in range(3) for j in range(3))
    forms = Matrix([list(B.row(j) * u1[i] - B.row(i) * u1[j]) for i, j in _PAIRS])
    ok = proj and elim and forms.rank() == 2
    return Outcome(ok, "" if ok else f"projection {proj}, eliminated equations {elim}, rank {forms.rank()}",
                   {"kind": inst["kind"], "rank_of_the_three_equations": forms.rank()})
