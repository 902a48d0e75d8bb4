"""Seed 001 (Triggs) §3 "Prelude in F", Appendix B and Note 1: two views, the joint image from a factorisation of
F, its freedom, and compatible projections (catalogue C1, C3-C5).
"""

from __future__ import annotations

from flint import fmpq

from ...numbers import Matrix, Vector
from ...tensors import factorisation as fz
from ...tensors import reconstruction_equations as rq
from ...tensors.joint_image import JointImage
from ..base import Erratum, Outcome, claim, register
from ._common import _src, invertible, rational, rig, vec, world_point


def gen_pair(src):
    r = rig(src, 2, ["generic", "scaled", "any"][src.integer(0, 2)])
    cams = r["cameras"]
    X = world_point(src, cams)
    return {"cameras": cams, "kind": r["kind"], "X": X, "x": vec(src), "t": vec(src)}


def _correspond(cams, x, xp) -> bool:
    """Whether some world point (not a centre) projects to x and x' (the basic system has a null vector with both
    scale factors nonzero)."""
    M = rq.basic_reconstruction_matrix(cams, [x, xp])
    return any(v[4] != 0 and v[5] != 0 for v in M.nullspace()) if M.nullspace() else False


def check_epipolar(inst) -> Outcome:
    """C1 (§3): with distinct centres F is rank 2; F_{AA'} e^A = 0 and F_{AA'} e^{A'} = 0 (e^A the image of the
    second centre in image 1); projections satisfy F x x' = 0; the epipolar line l_{A'} = F_{AA'} x^A passes through
    the epipole; and (corrected 'iff') a pair with F x x' = 0 corresponds to a world point whenever neither point
    is an epipole (x' drawn on the epipolar line of a random x)."""
    cams = inst["cameras"]
    J = JointImage(cams)
    if J.rank() < 4:
        return Outcome(True, "coincident centres (F = 0)", {}, vacuous=True)
    F = J.fundamental(0, 1)
    eA, eAp = J.epipole(1, 0), J.epipole(0, 1)
    x1, x2 = cams[0].matrix @ inst["X"], cams[1].matrix @ inst["X"]
    ok = F.rank() == 2 and F.det() == 0 and (F.T @ eA).is_zero() and (F @ eAp).is_zero()
    ok = ok and x1.dot(F @ x2) == 0 and _correspond(cams, x1, x2)
    x = inst["x"]
    line = F.T @ x
    ok = ok and line.dot(eAp) == 0
    if not line.is_zero():
        xp = line.cross(inst["t"])
        if not xp.is_zero() and not Matrix.from_rows([x, eA]).rank() == 1 and \
                not Matrix.from_rows([xp, eAp]).rank() == 1:
            ok = ok and x.dot(F @ xp) == 0 and _correspond(cams, x, xp)
    return Outcome(ok, "" if ok else "an epipolar fact failed", {"kind": inst["kind"]})


def epipolar_iff_evidence() -> Outcome:
    """x = e^A (the image of centre 2 in image 1) and any x' off the other epipole satisfy F x x' = 0, but no world
    point projects to both: the basic system's only null vector has lambda' = 0 (it is centre 2)."""
    cams = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3]]]
    J = JointImage(cams)
    F = J.fundamental(0, 1)
    x, xp = J.epipole(1, 0), Vector([1, 0, 0])
    M = rq.basic_reconstruction_matrix(cams, [x, xp])
    null = M.nullspace()
    ok = x.dot(F @ xp) == 0 and len(null) == 1 and null[0][5] == 0
    return Outcome(ok, "F x x' = 0 at x = e^A with x' arbitrary, but the only solution is centre 2 with "
                       "lambda' = 0", {"x": x, "x_prime": xp, "F_x_xp": x.dot(F @ xp), "null_vector": null})


register(claim(
    id="triggs/section-3/epipolar-geometry", source=_src("§3", "C1"), kind="text claim",
    statement="With distinct centres F_{AA'} is 3x3 of rank 2, l_{A'} ~ F_{AA'} x^A is the epipolar line, "
              "F_{AA'} e^A = F_{AA'} e^{A'} = 0, and two image points correspond (could be the projections of one "
              "world point) iff F_{AA'} x^A x^{A'} = 0.",
    check=check_epipolar, generate=gen_pair, default_instances=12, erratum=Erratum(
        printed="Two image points correspond in the sense that they could be the projections of a single world "
                "point if and only if each lies on the epipolar line of the other: F_{AA'} x^A x^{A'} = 0",
        corrected="the 'if' needs the points not to be epipoles (or both to be): x = e^A satisfies F x x' = 0 for "
                  "every x', but only x' = e^{A'} corresponds to it (its ray is the baseline; the centre it meets "
                  "projects to nothing in its own image, a lower stratum of FP^alpha, §4)",
        evidence=epipolar_iff_evidence, errata_id="E20 seed 001 §3: the epipolar 'iff' fails at the epipoles")))


def gen_factor(src):
    r = rig(src, 2, ["generic", "scaled", "any"][src.integer(0, 2)])
    cams = r["cameras"]
    return {"cameras": cams, "kind": r["kind"], "X": world_point(src, cams), "x": vec(src), "xp": vec(src),
            "H": invertible(src, 4), "s": [rational(src), rational(src)], "k": rational(src),
            "L": invertible(src, 2), "N": Matrix([[src.integer(-4, 4) for _ in range(2)] for _ in range(3)]),
            "bad": vec(src, 4, 5)}


def check_factor(inst) -> Outcome:
    """C3 (§3, App. B (2)): for a factorisation F = u v' - v u' the covectors cut a 4-dimensional I^alpha whose
    points satisfy F x x' = 0; (lambda x, lambda' x') can be put in I^alpha with (lambda, lambda') != 0 iff
    F x x' = Det[[u.x, u'.x'], [v.x, v'.x']] = 0 (both directions); for any compatible rank-3 pair (the given
    cameras, transformed by a world homography and rescaled) P^T F P' is antisymmetric and one constant
    (lambda, lambda') makes [lambda P; lambda' P'] span exactly I^alpha; a non-compatible pair has a nonzero
    symmetric part."""
    cams = inst["cameras"]
    J = JointImage(cams)
    if J.rank() < 4:
        return Outcome(True, "coincident centres", {}, vacuous=True)
    F = J.fundamental(0, 1) * inst["k"]
    fac = fz.factor_fundamental(F)
    C = fz.joint_image_constraints(fac)
    ok = fac.F() == F and C.rank() == 2 and len(C.nullspace()) == 4
    ok = ok and all(Vector(list(v)[:3]).dot(F @ Vector(list(v)[3:])) == 0 for v in C.nullspace())
    x, xp = inst["x"], inst["xp"]
    det = Matrix([[fac.u.dot(x), fac.up.dot(xp)], [fac.v.dot(x), fac.vp.dot(xp)]]).det()
    ok = ok and det == x.dot(F @ xp)
    ok = ok and (fz.rescaling_for_pair(fac, x, xp) is not None) == (det == 0)
    x1, x2 = cams[0].matrix @ inst["X"], cams[1].matrix @ inst["X"]
    lam = fz.rescaling_for_pair(fac, x1, x2)
    ok = ok and lam is not None
    H, s = inst["H"], inst["s"]
    P1, P2 = cams[0].matrix @ H * s[0], cams[1].matrix @ H * s[1]
    Q = P1.T @ F @ P2
    ok = ok and all(v == 0 for v in (Q + Q.T).entries())          # compatible pair: P^T F P' antisymmetric
    r = fz.compatible_rescaling(fac, P1, P2)
    if r is None:
        return Outcome(False, "no constant rescaling for a compatible pair", {})
    Pj = Matrix.from_rows(list((P1 * r[0]).rows()) + list((P2 * r[1]).rows()))
    ok = ok and all(x == 0 for x in (C @ Pj).entries()) and Pj.rank() == 4
    # a perturbed second camera: compatible iff the symmetric part of P^T F P'_b vanishes; a non-compatible pair
    # admits no constant rescaling
    P2b = Matrix.from_rows([P2.row(0), P2.row(1), P2.row(2) + inst["bad"]])
    Qb = P1.T @ F @ P2b
    compatible_b = all(v == 0 for v in (Qb + Qb.T).entries())
    ok = ok and (compatible_b or fz.compatible_rescaling(fac, P1, P2b) is None)
    return Outcome(ok, "" if ok else "a factorisation property failed", {"kind": inst["kind"],
                                                                         "rescaling": list(r),
                                                                         "perturbed_pair_compatible": compatible_b})


register(claim(
    id="triggs/section-3/factorised-joint-image", source=_src("§3, App. B (2)", "C3"), kind="text claim",
    statement="A factorisation F_{AA'} = u_A v_{A'} - v_A u_{A'} defines a 4D I^alpha by u.x + u'.x' = v.x + v'.x' "
              "= 0; its points satisfy the epipolar constraint, a pair can be rescaled into it iff F x x' = 0, and "
              "for compatible nonsingular projections a constant rescaling (lambda P, lambda' P') makes the two "
              "joint images coincide (the symmetric part of F P P' vanishes).",
    check=check_factor, generate=gen_factor, default_instances=10))


def check_refactor(inst) -> Outcome:
    """C4 (App. B (1)): Lambda [[u, u'], [v, v']] diag(1/lambda, 1/lambda') leaves I^alpha's location unchanged
    for lambda = lambda' and gives F_new = Det(Lambda)/(lambda lambda') F; an independently obtained factorisation of
    a multiple of F (another rank factorisation) is of this form (the 'most general' claim); and the 2x2 identity
    Lambda = -Det(Lambda) J Lambda^{-T} J holds."""
    cams = inst["cameras"]
    J = JointImage(cams)
    if J.rank() < 4:
        return Outcome(True, "coincident centres", {}, vacuous=True)
    F = J.fundamental(0, 1)
    a = fz.factor_fundamental(F)
    L, (lam, lamp) = inst["L"], inst["s"]
    b = fz.refactor(a, L, lam, lamp)
    ok = b.F() == F * (L.det() / (lam * lamp))
    same = fz.refactor(a, L, 1, 1)
    ok = ok and Matrix.from_rows(fz.joint_image_constraints(same).nullspace()).rank() == 4 and all(
        v == 0 for v in (fz.joint_image_constraints(a) @ Matrix.from_columns(
            fz.joint_image_constraints(same).nullspace())).entries())
    # an independent factorisation of k F: columns C' = (kF) N, R' from two independent rows
    kF = F * inst["k"]
    Cp = kF @ inst["N"]
    if Cp.rank() == 2:
        for r1 in range(3):
            for r2 in range(r1 + 1, 3):
                sub = Matrix([list(Cp.row(r1)), list(Cp.row(r2))])
                if sub.det() != 0:
                    R = sub.inverse() @ Matrix([list(kF.row(r1)), list(kF.row(r2))])
                    c = fz.Factorisation(Cp.col(0), Cp.col(1), -R.row(1), R.row(0))
                    if c.F() == kF:
                        rel = fz.relate_factorisations(a, c)
                        ok = ok and rel is not None and fz.refactor(a, *rel).F() == kF
                    break
            else:
                continue
            break
    ok = ok and L == -(fz.J2 @ L.inverse().T @ fz.J2) * L.det()
    return Outcome(ok, "" if ok else "refactorisation failed", {"kind": inst["kind"]})


register(claim(
    id="triggs/appendix-b/refactorisation", source=_src("§3, App. B (1)", "C4"), kind="theorem",
    statement="The most general redefinition of the u's and v's leaving F unchanged up to scale is "
              "Lambda [[u_A, u_A'], [v_A, v_A']] diag(1/lambda, 1/lambda'); Lambda mixes the constraints without "
              "moving I^alpha, lambda and lambda' rescale the images; Lambda = -Det(Lambda) J Lambda^{-T} J.",
    check=check_refactor, generate=gen_factor, proof="triggs_appendix_b", expected="proved", default_instances=10))


def check_note1(inst) -> Outcome:
    """C5 (Note 1): u_A e^A = v_A e^A = 0 (u, v are epipolar lines), and for x on u, F_{AA'} x^A =
    -(v.x) u_{A'} ~ u_{A'}: u and u' correspond."""
    cams = inst["cameras"]
    J = JointImage(cams)
    if J.rank() < 4:
        return Outcome(True, "coincident centres", {}, vacuous=True)
    F = J.fundamental(0, 1)
    fac = fz.factor_fundamental(F * inst["k"])
    e = J.epipole(1, 0)
    ok = fac.u.dot(e) == 0 and fac.v.dot(e) == 0
    x = fac.u.cross(inst["x"])
    if not x.is_zero():
        ok = ok and (F * inst["k"]).T @ x == fac.up * (-fac.v.dot(x))
    return Outcome(ok, "" if ok else "Note 1 failed", {})


register(claim(
    id="triggs/note-1/epipolar-line-pairs", source=_src("§3, Note 1", "C5"), kind="text claim",
    statement="In F = u v' - v u', u_A and v_A are epipolar lines (u.e = v.e = 0, from F e = 0 and the independence "
              "of u', v'), and u <-> u', v <-> v' are pairs of corresponding epipolar lines.",
    check=check_note1, generate=gen_factor, default_instances=10))
