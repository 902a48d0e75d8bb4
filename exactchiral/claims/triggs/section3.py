"""Seed 001 (Triggs) §3 "Prelude in F", Appendix B and Note 1: two views, the joint image from a factorisation of
F, its freedom, and compatible projections (catalogue C1, C3-C5).
"""

from __future__ import annotations

from ...numbers import Matrix, Vector
from ...tensors import factorisation as fz
from ...tensors import reconstruction_equations as rq
from ...tensors.joint_image import JointImage
from .._shapes import Parts, checks_under, direction, iff
from ..base import Erratum, Outcome
from ._common import GOLDEN, _src, distinct_centres, invertible, rational, rig, vec, world_point

PAIR_KINDS = ("match", "epipolar", "random", "random", "epipole", "both-epipoles")


def _epipolar_data(cams) -> tuple:
    """(F, e^A, e^{A'}): F_{AA'} with x^T F x' the constraint (x in image 1), e^A the image of centre 2 in image 1
    and e^{A'} the image of centre 1 in image 2."""
    J = JointImage(cams)
    return J.fundamental(0, 1), J.epipole(1, 0), J.epipole(0, 1)


def _on_line(src, line: Vector) -> Vector:
    """A random point of the image line ``line`` (nonzero)."""
    while True:
        p = line.cross(vec(src))
        if not p.is_zero():
            return p


def gen_pair(src):
    """Two cameras (generic, rescaled or any integer cameras), a world point, and a test pair (x, x') that is a
    match (the projections of X, rescaled), a point with a random point of its epipolar line, a random pair, the
    epipole e^A with a random x', or the two epipoles."""
    r = rig(src, 2, ["generic", "scaled", "any"][src.integer(0, 2)])
    cams = r["cameras"]
    X = world_point(src, cams)
    kind = PAIR_KINDS[src.integer(0, len(PAIR_KINDS) - 1)]
    F, eA, eAp = _epipolar_data(cams)
    if kind == "match":
        x, xp = cams[0].matrix @ X * rational(src), cams[1].matrix @ X * rational(src)
    elif kind == "epipolar":
        x = vec(src)
        xp = _on_line(src, F.T @ x) if not (F.T @ x).is_zero() else vec(src)
    elif kind == "random":
        x, xp = vec(src), vec(src)
    elif kind == "epipole":
        x, xp = eA * rational(src), vec(src)
    else:
        x, xp = eA * rational(src), eAp * rational(src)
    if x.is_zero():  # coincident centres: the epipoles vanish
        x = vec(src)
    return {"cameras": cams, "kind": r["kind"], "X": X, "x": vec(src), "pair": [x, xp], "pair_kind": kind}


def _correspond(cams, x, xp) -> bool:
    """Whether some world point (not a centre) projects to x and x': the basic system has a null vector with both
    scale factors nonzero (a null space not contained in {lambda = 0} nor in {lambda' = 0} has one)."""
    null = rq.basic_reconstruction_matrix(cams, [x, xp]).nullspace()
    return any(v[4] != 0 for v in null) and any(v[5] != 0 for v in null)


def _proportional(a: Vector, b: Vector) -> bool:
    return not a.is_zero() and Matrix.from_rows([a, b]).rank() == 1


def printed_epipolar(inst) -> Outcome:
    """Two image points correspond in the sense that they could be the projections of a single world point if and only
    if each lies on the epipolar line of the other: F_{AA'} x^A x^{A'} = 0

    As printed: the test pair corresponds iff F_{AA'} x^A x^{A'} = 0."""
    cams, (x, xp) = inst["cameras"], inst["pair"]
    F, _, _ = _epipolar_data(cams)
    return iff(_correspond(cams, x, xp), x.dot(F @ xp) == 0, "corresponds vs F x x' = 0",
               {"pair_kind": inst.get("pair_kind"), "F_x_xp": x.dot(F @ xp)})


EPIPOLE_WITNESS = {"cameras": GOLDEN[:2], "kind": "golden (catalogue X1)", "X": Vector([1, 2, -1, 3]),
                   "x": Vector([1, 1, 1]), "pair_kind": "epipole",
                   "pair": [JointImage(GOLDEN[:2]).epipole(1, 0), Vector([1, 0, 0])]}


@checks_under("triggs/section-3/epipolar-geometry", _src("§3", "C1"), "text claim", generate=gen_pair,
              hypothesis=distinct_centres, default_instances=12, directions={"if": 3, "only_if": 3},
              erratum=Erratum(
                  corrected="the 'if' needs the points not to be epipoles (or both to be): x = e^A satisfies F x x' = "
                            "0 for every x', but only x' = e^{A'} corresponds to it (its ray is the baseline; the "
                            "centre it meets projects to nothing in its own image, a lower stratum of FP^alpha, §4)",
                  errata_id="E20 seed 001 §3: the epipolar 'iff' fails at the epipoles", kind="error",
                  printed_check=printed_epipolar, witness=EPIPOLE_WITNESS))
def check_epipolar(inst) -> Outcome:
    """With distinct centres F_{AA'} is 3x3 of rank 2, l_{A'} ~ F_{AA'} x^A is the epipolar line, F_{AA'} e^A = F_{AA'}
    e^{A'} = 0, and two image points correspond (could be the projections of one world point) iff F_{AA'} x^A x^{A'} =
    0.

    C1 (§3): with distinct centres F is rank 2; F_{AA'} e^A = 0 and F_{AA'} e^{A'} = 0 (e^A the image of the
    second centre in image 1); projections satisfy F x x' = 0; the epipolar line l_{A'} = F_{AA'} x^A passes through
    the epipole; and (corrected 'iff') the test pair corresponds iff F x x' = 0 when neither point is an epipole or
    both are (a match or a point of the epipolar line exercises "only if", a random pair "if"), while exactly one
    epipole satisfies F x x' = 0 without corresponding."""
    cams = inst["cameras"]
    F, eA, eAp = _epipolar_data(cams)
    x1, x2 = cams[0].matrix @ inst["X"], cams[1].matrix @ inst["X"]
    parts = Parts({"kind": inst["kind"], "pair_kind": inst["pair_kind"]})
    parts.add("rank F = 2", F.rank() == 2 and F.det() == 0)
    parts.add("F annihilates the epipoles", (F.T @ eA).is_zero() and (F @ eAp).is_zero())
    parts.add("the projections of X satisfy F x x' = 0 and correspond",
              x1.dot(F @ x2) == 0 and _correspond(cams, x1, x2))
    parts.add("the epipolar line passes through the epipole", (F.T @ inst["x"]).dot(eAp) == 0)
    x, xp = inst["pair"]
    at_epipole = [_proportional(x, eA), _proportional(xp, eAp)]
    corr, on = _correspond(cams, x, xp), x.dot(F @ xp) == 0
    if at_epipole[0] != at_epipole[1]:
        parts.add("exactly one epipole: F x x' = 0 and no correspondence", on and not corr)
        return parts.outcome(correspond=corr, epipolar=on, exactly_one_epipole=True)
    parts.add("corresponds iff F x x' = 0", corr == on)
    return parts.outcome(direction(corr), correspond=corr, epipolar=on)


def gen_factor(src):
    """Two cameras, a world point, rescalings, a world homography, and a pair (x, x') whose second point lies on
    the epipolar line of the first in half the draws."""
    r = rig(src, 2, ["generic", "scaled", "any"][src.integer(0, 2)])
    cams = r["cameras"]
    x, xp = vec(src), vec(src)
    F = JointImage(cams).fundamental(0, 1)
    on_line = src.boolean() and not (F.T @ x).is_zero()
    if on_line:
        xp = _on_line(src, F.T @ x)
    return {"cameras": cams, "kind": r["kind"], "X": world_point(src, cams), "x": x, "xp": xp,
            "xp_on_epipolar_line": on_line, "H": invertible(src, 4), "s": [rational(src), rational(src)],
            "k": rational(src), "L": invertible(src, 2), "N": Matrix([[src.integer(-4, 4) for _ in range(2)]
                                                                      for _ in range(3)]),
            "bad": vec(src, 4, 5)}


@checks_under("triggs/section-3/factorised-joint-image", _src("§3, App. B (2)", "C3"), "text claim",
              generate=gen_factor, hypothesis=distinct_centres, default_instances=10,
              directions={"if": 2, "only_if": 2})
def check_factor(inst) -> Outcome:
    """A factorisation F_{AA'} = u_A v_{A'} - v_A u_{A'} defines a 4D I^alpha by u.x + u'.x' = v.x + v'.x' = 0; its
    points satisfy the epipolar constraint, a pair can be rescaled into it iff F x x' = 0, and for compatible
    nonsingular projections a constant rescaling (lambda P, lambda' P') makes the two joint images coincide (the
    symmetric part of F P P' vanishes).

    C3 (§3, App. B (2)): for a factorisation F = u v' - v u' the covectors cut a 4-dimensional I^alpha whose
    points satisfy F x x' = 0; (lambda x, lambda' x') can be put in I^alpha with (lambda, lambda') != 0 iff
    F x x' = Det[[u.x, u'.x'], [v.x, v'.x']] = 0 (both directions: x' on the epipolar line of x, or not); for any
    compatible rank-3 pair (the given cameras, transformed by a world homography and rescaled) P^T F P' is
    antisymmetric and one constant (lambda, lambda') makes [lambda P; lambda' P'] span exactly I^alpha; a
    non-compatible pair has a nonzero symmetric part."""
    cams = inst["cameras"]
    F = JointImage(cams).fundamental(0, 1) * inst["k"]
    fac = fz.factor_fundamental(F)
    C = fz.joint_image_constraints(fac)
    parts = Parts({"kind": inst["kind"]})
    parts.add("F = u v' - v u' and I^alpha is 4-dimensional", fac.F() == F and C.rank() == 2
              and len(C.nullspace()) == 4)
    parts.add("points of I^alpha satisfy F x x' = 0",
              all(Vector(list(v)[:3]).dot(F @ Vector(list(v)[3:])) == 0 for v in C.nullspace()))
    x, xp = inst["x"], inst["xp"]
    det = Matrix([[fac.u.dot(x), fac.up.dot(xp)], [fac.v.dot(x), fac.vp.dot(xp)]]).det()
    parts.add("F x x' = Det[[u.x, u'.x'], [v.x, v'.x']]", det == x.dot(F @ xp))
    rescalable = fz.rescaling_for_pair(fac, x, xp) is not None
    parts.add("(x, x') can be rescaled into I^alpha iff F x x' = 0", rescalable == (x.dot(F @ xp) == 0))
    x1, x2 = cams[0].matrix @ inst["X"], cams[1].matrix @ inst["X"]
    parts.add("the projections of X can be rescaled into I^alpha", fz.rescaling_for_pair(fac, x1, x2) is not None)
    H, s = inst["H"], inst["s"]
    P1, P2 = cams[0].matrix @ H * s[0], cams[1].matrix @ H * s[1]
    Q = P1.T @ F @ P2
    parts.add("P^T F P' is antisymmetric for a compatible pair", all(v == 0 for v in (Q + Q.T).entries()))
    r = fz.compatible_rescaling(fac, P1, P2)
    if parts.add("a compatible pair has a constant rescaling", r is not None):
        Pj = Matrix.from_rows(list((P1 * r[0]).rows()) + list((P2 * r[1]).rows()))
        parts.add("[lambda P; lambda' P'] spans I^alpha", all(v == 0 for v in (C @ Pj).entries()) and Pj.rank() == 4)
    # a perturbed second camera: compatible iff the symmetric part of P^T F P'_b vanishes; a non-compatible pair
    # admits no constant rescaling
    P2b = Matrix.from_rows([P2.row(0), P2.row(1), P2.row(2) + inst["bad"]])
    Qb = P1.T @ F @ P2b
    compatible_b = all(v == 0 for v in (Qb + Qb.T).entries())
    parts.add("a non-compatible pair has no constant rescaling",
              compatible_b or fz.compatible_rescaling(fac, P1, P2b) is None)
    return parts.outcome(direction(rescalable), rescaling=list(r) if r is not None else None,
                         perturbed_pair_compatible=compatible_b)


def _independent_factorisation(kF: Matrix, N: Matrix):
    """Another rank factorisation of kF, found independently: columns C' = (kF) N and R' solved from two
    independent rows of C' (None when kF N has rank < 2)."""
    Cp = kF @ N
    if Cp.rank() != 2:
        return None
    for r1 in range(3):
        for r2 in range(r1 + 1, 3):
            sub = Matrix([list(Cp.row(r1)), list(Cp.row(r2))])
            if sub.det() != 0:
                R = sub.inverse() @ Matrix([list(kF.row(r1)), list(kF.row(r2))])
                return fz.Factorisation(Cp.col(0), Cp.col(1), -R.row(1), R.row(0))
    return None


@checks_under("triggs/appendix-b/refactorisation", _src("§3, App. B (1)", "C4"), "theorem", generate=gen_factor,
              hypothesis=distinct_centres, proof="triggs_appendix_b", expected="proved", default_instances=10)
def check_refactor(inst) -> Outcome:
    """The most general redefinition of the u's and v's leaving F unchanged up to scale is Lambda [[u_A, u_A'], [v_A,
    v_A']] diag(1/lambda, 1/lambda'); Lambda mixes the constraints without moving I^alpha, lambda and lambda' rescale
    the images; Lambda = -Det(Lambda) J Lambda^{-T} J.

    C4 (App. B (1)): Lambda [[u, u'], [v, v']] diag(1/lambda, 1/lambda') leaves I^alpha's location unchanged
    for lambda = lambda' and gives F_new = Det(Lambda)/(lambda lambda') F; an independently obtained factorisation of
    a multiple of F (another rank factorisation) is of this form (the 'most general' claim); and the 2x2 identity
    Lambda = -Det(Lambda) J Lambda^{-T} J holds."""
    F = JointImage(inst["cameras"]).fundamental(0, 1)
    a = fz.factor_fundamental(F)
    L, (lam, lamp) = inst["L"], inst["s"]
    parts = Parts({"kind": inst["kind"]})
    parts.add("F_new = Det(Lambda)/(lambda lambda') F",
              fz.refactor(a, L, lam, lamp).F() == F * (L.det() / (lam * lamp)))
    same = fz.refactor(a, L, 1, 1)
    parts.add("Lambda does not move I^alpha", Matrix.from_rows(fz.joint_image_constraints(same).nullspace()).rank() == 4
              and all(v == 0 for v in (fz.joint_image_constraints(a) @ Matrix.from_columns(
                  fz.joint_image_constraints(same).nullspace())).entries()))
    kF = F * inst["k"]
    c = _independent_factorisation(kF, inst["N"])
    if c is not None and c.F() == kF:
        rel = fz.relate_factorisations(a, c)
        parts.add("an independent factorisation is a refactorisation", rel is not None
                  and fz.refactor(a, *rel).F() == kF)
    parts.add("Lambda = -Det(Lambda) J Lambda^{-T} J", L == -(fz.J2 @ L.inverse().T @ fz.J2) * L.det())
    return parts.outcome(independent_factorisation=c is not None)


@checks_under("triggs/note-1/epipolar-line-pairs", _src("§3, Note 1", "C5"), "text claim", generate=gen_factor,
              hypothesis=distinct_centres, default_instances=10)
def check_note1(inst) -> Outcome:
    """In F = u v' - v u', u_A and v_A are epipolar lines (u.e = v.e = 0, from F e = 0 and the independence of u', v'),
    and u <-> u', v <-> v' are pairs of corresponding epipolar lines.

    C5 (Note 1): u_A e^A = v_A e^A = 0 (u, v are epipolar lines), and for x on u, F_{AA'} x^A =
    -(v.x) u_{A'} ~ u_{A'}: u and u' correspond."""
    J = JointImage(inst["cameras"])
    kF = J.fundamental(0, 1) * inst["k"]
    fac = fz.factor_fundamental(kF)
    e = J.epipole(1, 0)
    parts = Parts()
    parts.add("u.e = v.e = 0", fac.u.dot(e) == 0 and fac.v.dot(e) == 0)
    x = fac.u.cross(inst["x"])
    if not x.is_zero():
        parts.add("F^T x = -(v.x) u' for x on u", kF.T @ x == fac.up * (-fac.v.dot(x)))
    return parts.outcome()
