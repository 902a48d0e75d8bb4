"""Seed 000 §4, the chiral joint image, first part: Definitions 2–4, Theorems 3–4, Remark 6, the multiview
constraints and Example 2 (Figs. 6–7).  Lemmas 1–3 and Theorem 5 are in :mod:`.section4_theorem5`, the §7 proofs
from Section 4 in :mod:`.proofs_section4`, the instances in :mod:`._joint_image`.

The closure of X_A is decided on its own (:func:`exactchiral.chirality.joint_image.decide_chiral_closure`, through
preimages, Definition 1 and a tangent-cone LP at the centres), never through C_A, so that the statements that
relate the two compare independent computations.
"""

from __future__ import annotations

from itertools import permutations

from flint import fmpq

from ... import generate as gen
from ...chirality import domain as dom
from ...chirality import joint_image as ji
from ...geometry import Arrangement
from ...numbers import Matrix, Vector, projectively_equal
from ..base import Outcome, checks
from ._common import sources
from ._joint_image import (any_arrangement, any_point, e_instance, example_2, gen_arr, gen_point_instance,
                           image_of_point)

source = sources("§4")


# --- Definitions 2 and 3 ------------------------------------------------------------------------------------------

def gen_definition_2(src):
    arr = any_arrangement(src)
    if src.boolean():
        p, q = image_of_point(src, arr)
        return {"arrangement": arr, "p": p, "q": q}
    return {"arrangement": arr, "p": any_point(src, arr)[0]}


@checks("chiral-domain/definition-2", source("Definition 2"), "definition", generate=gen_definition_2,
        default_instances=20)
def check_definition_2(inst) -> Outcome:
    """X_A = phi_A(D_A), decided exactly with a preimage in D_A or a certificate.

    X_A = phi_A(D_A): the exact decision carries a witness (a non-centre preimage with a Definition 1 witness) or
    a certificate, both re-checked; for images of points q the answer agrees with q in D_A where q is the unique
    preimage."""
    arr, p = inst["arrangement"], inst["p"]
    a = ji.decide_chiral_joint_image(arr, p)
    ok = ji.check_chiral_answer(arr, p, a)
    q = inst.get("q")
    if ok and q is not None and len(a.joint.fibre) == 1:
        ok = a.inside == dom.decide_definition_1(q, arr).inside
    return Outcome(ok, "" if ok else "answer not certified / disagrees with the preimage",
                   {"inside": a.inside, "preimage": a.preimage, "certificate": a.certificate})


def gen_definition_3(src):
    return e_instance(src, any_arrangement(src))


@checks("chiral-domain/definition-3", source("Definition 3"), "definition", generate=gen_definition_3,
        default_instances=15)
def check_definition_3(inst) -> Outcome:
    """E_j = e_1j x .. P^2_j .. x e_mj with e_ij = A_i c_j, E_A = union of the E_j; E_A lies in the closure of J_A.

    E_j = e_1j x .. P^2_j .. x e_mj with e_ij = A_i c_j: the point built is in E_j (and the closure of J_A
    contains it, kernel vector (c_j, lambda) with lambda_j = 0); E_A is the union (E_indices lists j)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    ok = ji.in_E(arr, p, j) and j in ji.E_indices(arr, p)
    ok = ok and all(projectively_equal(arr.epipole(i, j), arr[i].matrix @ arr.centers[j]) for i in range(arr.m)
                    if i != j)
    cl = ji.decide_joint_image_closure(arr, p)
    ok = ok and cl.inside and j in cl.E
    return Outcome(ok, "", {"j": j, "E": cl.E})


# --- Theorems 3 and 4, the multiview constraints -------------------------------------------------------------------

def _curve_limit_ok(arr, p, j) -> bool:
    """Theorem 4's proof: v(s) = (s G_j^{-1} p_j, 0) + c_j; A_i v(s) = s G_i G_j^{-1} p_j + e_ij (i != j) and
    A_j v(s) = s p_j, as polynomial identities in s (coefficients compared); so phi_A(v(s)) -> p as s -> 0."""
    p = ji.image_tuple(arr, p)
    Gj = arr[j].G
    a = Vector(list(Gj.solve(p[j])) + [0])
    c = arr.centers[j]
    ok = True
    for i, A in enumerate(arr):
        const, lin = A.matrix @ c, A.matrix @ a
        if i == j:
            ok = ok and const.is_zero() and lin == p[j]
        else:
            ok = ok and const == arr.epipole(i, j) and lin == arr[i].G @ Gj.solve(p[j])
            ok = ok and not const.is_zero() and projectively_equal(const, p[i])
    return ok


@checks("chiral-domain/theorem-3", source("Theorem 3"), "theorem", generate=gen_point_instance, default_instances=20)
def check_theorem_3(inst) -> Outcome:
    """For distinct centres, the Zariski closure of J_A is J_A ∪ E_A.

    J_A ∪ E_A is the Zariski closure: (i) it is the zero set V of the maximal minors of M(p) (ker M(p) != 0 iff
    p in J_A or p in some E_j, decided with a preimage / kernel vector or a left-inverse certificate), and it
    equals the zero set of the epipolar and trifocal constraints (both directions); (ii) each point of E_j is a
    limit of J_A points along the curve of Theorem 4's proof (exact).  V is Zariski closed and contains J_A,
    (ii) puts E_A in the closure of J_A, so the closure is J_A ∪ E_A."""
    arr, p = inst["arrangement"], inst["p"]
    cl = ji.decide_joint_image_closure(arr, p)
    if cl.inside:
        ok = (cl.in_J or bool(cl.E)) and ji.check_joint_image_answer(arr, p, cl.joint)
    else:
        ok = ji.check_closure_certificate(arr, p, cl.certificate) and not ji.E_indices(arr, p)
    res = ji.MultiviewConstraints(arr).residuals(p)
    ok = ok and (not res) == cl.inside and all(_curve_limit_ok(arr, p, j) for j in cl.E)
    return Outcome(ok, "" if ok else f"rank decision {cl.inside} vs constraints {not res}",
                   {"in_closure": cl.inside, "in_J": cl.in_J, "E": cl.E, "nonzero_constraints": sorted(res),
                    "label": inst.get("label")})


def gen_multiview(src):
    arr = any_arrangement(src, ("generic", "facing-generic", "collinear", "planar", "e0", "named"), m=src.integer(3, 4))
    p, label = any_point(src, arr)
    if src.integer(0, 2) == 0 and arr.m >= 3 and not arr.centers_collinear():
        p, label = any_point(src, arr)
    return {"arrangement": arr, "p": p, "label": label}


@checks("chiral-domain/section-4/multiview-constraints", source("text before Definition 3"), "text claim",
        generate=gen_multiview, default_instances=15)
def check_multiview_text(inst) -> Outcome:
    """The epipolar and trifocal constraints cut out the joint image variety.

    §4: "the epipolar and trifocal constraints cut out the joint image variety": the constraint decision
    equals the rank decision (the check of Theorem 3).  The evidence marks the points built on a trifocal plane
    that satisfy every epipolar constraint and are still off the variety (only a trifocal constraint excludes
    them; by the equality just checked, one of them is nonzero)."""
    out = check_theorem_3(inst)
    if out.ok and inst.get("label") == "epipolar-only":
        arr, p = inst["arrangement"], inst["p"]
        mv = ji.MultiviewConstraints(arr)
        if mv.epipolar_only(p) and not mv.contains(p):
            out.evidence["epipolar_satisfied_but_off_variety"] = True
    return out


@checks("chiral-domain/theorem-4", source("Theorem 4"), "theorem", generate=gen_definition_3, default_instances=15)
def check_theorem_4(inst) -> Outcome:
    """The Euclidean closure of J_A equals its Zariski closure J_A ∪ E_A (the proof's curve v(s)).

    Theorem 4's proof, displayed formulas exactly: for p in E_j, A_i v(s) = s G_i G_j^{-1} p_j + e_ij and
    A_j v(s) = s p_j, hence p is a limit of points of J_A (v(s) is not a centre for small s != 0)."""
    arr, p, j = inst["arrangement"], inst["p"], inst["j"]
    ok = _curve_limit_ok(arr, p, j)
    a = arr[j].G.solve(ji.image_tuple(arr, p)[j])
    for s in (fmpq(1, 1000), fmpq(-1, 10 ** 6)):
        v = Vector(list(a * s) + [0]) + arr.centers[j]
        ok = ok and not any(projectively_equal(v, c) for c in arr.centers)
        ok = ok and ji.decide_joint_image(arr, ji.phi(arr, v)).inside
    return Outcome(ok, "", {"j": j})


# --- Remark 6 -----------------------------------------------------------------------------------------------------

@checks("chiral-domain/remark-6", source("Remark 6"), "remark", examples={"printed map": {}})
def check_remark_6(inst) -> Outcome:
    """(a:b) -> (a^3+ab^2 : a^2b+b^3 : a^3) has image on y^2 z = x^2 (x - z), which has an isolated real point (0:0:1)
    not in the closure of the image.

    (a:b) -> (a^3 + a b^2 : a^2 b + b^3 : a^3): the image lies on y^2 z = x^2 (x - z) (polynomial identity); the
    cubic is irreducible over Q; (0:0:1) lies on it and is an isolated real point (on the chart z = 1,
    y^2 = x^2 (x - 1) <= 0 for x < 1, so only x = y = 0 near the origin); it is not in the real image (x = 0 forces
    a = 0 over R, then z = 0) nor in its closure (on z != 0 the image has x/z = (a^2 + b^2)/a^2 >= 1); over C it is
    the image of (1 : i)."""
    import sympy as sp

    a, b, x, y, z = sp.symbols("a b x y z")
    X, Y, Z = a ** 3 + a * b ** 2, a ** 2 * b + b ** 3, a ** 3
    curve = y ** 2 * z - x ** 2 * (x - z)
    ok = sp.expand(curve.subs({x: X, y: Y, z: Z}, simultaneous=True)) == 0
    fl = sp.factor_list(sp.Poly(curve, x, y, z))
    ok = ok and len(fl[1]) == 1 and fl[1][0][1] == 1
    ok = ok and curve.subs({x: 0, y: 0, z: 1}) == 0
    ok = ok and sp.expand(X / Z - (a ** 2 + b ** 2) / a ** 2) == 0
    ok = ok and sp.simplify(sp.Matrix([X, Y, Z]).subs({a: 1, b: sp.I})) == sp.Matrix([0, 0, 1])
    # isolated: on z = 1, y^2 = x^2 (x - 1); for |x| < 1, x^2 (x - 1) <= 0 with equality only at x = 0
    ok = ok and sp.solve_univariate_inequality(x ** 2 * (x - 1) >= 0, x, relational=False) == \
        sp.Union(sp.FiniteSet(0), sp.Interval(1, sp.oo))
    return Outcome(ok, "", {"curve": str(curve), "factorisation": str(fl)})


# --- Definition 4 -------------------------------------------------------------------------------------------------

def gen_def4_scaled(src):
    inst = gen_point_instance(src)
    inst["mu"] = [fmpq(src.choice((-7, -3, -1, 2, 5)), src.integer(1, 4)) for _ in range(inst["arrangement"].m)]
    return inst


@checks("chiral-domain/definition-4/well-defined", source("Definition 4, text after"), "definition",
        generate=gen_def4_scaled, default_instances=20)
def check_def4_well_defined(inst) -> Outcome:
    """The inequalities of C_A are well defined on (P^2)^m (even degree in every factor).

    Each polynomial of Definition 4 has even degree in every P^2 factor: under p_k -> mu_k p_k its value is
    multiplied by mu_i^2 mu_j^2 (exactly), so its sign is well defined on (P^2)^m."""
    arr, p, mu = inst["arrangement"], inst["p"], inst["mu"]
    t0 = ji.definition_4_terms(arr, p)
    t1 = ji.definition_4_terms(arr, [u * k for u, k in zip(p, mu)])
    ok = all(b["value"] == a["value"] * mu[a["i"]] ** 2 * mu[a["j"]] ** 2 for a, b in zip(t0, t1))
    return Outcome(ok, "", {"mu": mu})


@checks("chiral-domain/definition-4/degree", source("Definition 4, text after"), "definition", generate=gen_arr,
        default_instances=4)
def check_def4_degree(inst) -> Outcome:
    """The inequalities of C_A are biquadratic: of degree (2, 2).

    With p_i, p_j symbolic and the cameras fixed, each inequality polynomial is bihomogeneous of degree (2, 2)
    in (p_i, p_j) (every monomial checked), and is not identically zero (so the degree is attained)."""
    import sympy as sp

    arr = inst["arrangement"]
    i, j = 0, 1
    P = [sp.Matrix(sp.symbols(f"x{k}_1:4")) for k in (i, j)]
    Gs = [arr[k].G.to_sympy() for k in (i, j)]
    ts = [arr[k].t.to_sympy() for k in (i, j)]
    dets = [sp.Rational(str(arr[k].det_G)) for k in (i, j)]
    a = [Gs[0].LUsolve(P[0]), Gs[1].LUsolve(P[1])]
    b = Gs[0].LUsolve(ts[0]) - Gs[1].LUsolve(ts[1])
    polys = [dets[0] * P[0][2] * a[0].cross(a[1]).dot(b.cross(a[1])),
             dets[1] * P[1][2] * a[1].cross(a[0]).dot((-b).cross(a[0])),
             dets[0] * dets[1] * P[0][2] * P[1][2] * b.cross(a[0]).dot(b.cross(a[1]))]
    ok, degs = True, []
    for f in polys:
        poly = sp.Poly(sp.expand(f), *P[0], *P[1])
        ok = ok and not poly.is_zero and all((sum(mon[:3]), sum(mon[3:])) == (2, 2) for mon in poly.monoms())
        degs.append("(2, 2)" if ok else "?")
    return Outcome(ok, "", {"degrees": degs})


def gen_def4_perm(src):
    inst = gen_point_instance(src)
    perms = list(permutations(range(inst["arrangement"].m)))
    inst["perm"] = list(src.choice(perms[1:]))
    return inst


@checks("chiral-domain/definition-4/order-independent", source("Definition 4, text after"), "definition",
        generate=gen_def4_perm, default_instances=15)
def check_def4_order(inst) -> Outcome:
    """The sign conditions do not depend on the order of the cameras (relabelling permutes them).

    Relabelling the cameras by a permutation pi permutes the inequalities: C_{pi A} = pi(C_A), and every
    inequality value of (pi A, pi p) equals the value of the corresponding (relabelled) inequality of (A, p)."""
    arr, p, perm = inst["arrangement"], inst["p"], inst["perm"]
    arr2 = Arrangement([arr[k] for k in perm])
    p2 = [p[k] for k in perm]
    v1 = {(t["family"], t["i"], t["j"]): t["value"] for t in ji.definition_4_terms(arr, p)}
    ok = True
    for t in ji.definition_4_terms(arr2, p2):
        i, j = perm[t["i"]], perm[t["j"]]
        key = (t["family"], i, j) if t["family"] == "first" else ("second", min(i, j), max(i, j))
        ok = ok and v1[key] == t["value"]
    ok = ok and ji.in_C(arr, p)[0] == ji.in_C(arr2, p2)[0]
    return Outcome(ok, "", {"perm": perm})


def baseline_directions_ok(arr, b_ij) -> bool:
    """For every ordered pair i != j: b_ij(arr, i, j) is a baseline direction — b_ij = c~_j - c~_i, b_ji = -b_ij,
    and (b_ij, 0) lies on span(c_i, c_j) (the baseline's point at infinity, Lemma 6's proof)."""
    for i in range(arr.m):
        for j in range(arr.m):
            if i == j:
                continue
            b = b_ij(arr, i, j)
            if not (b == arr[j].center_affine - arr[i].center_affine and b_ij(arr, j, i) == -b
                    and Matrix.from_rows([Vector(list(b) + [0]), arr.centers[i], arr.centers[j]]).rank() == 2):
                return False
    return True


@checks("chiral-domain/definition-4/b-ij", source("Definition 4"), "definition", generate=gen_arr, default_instances=15)
def check_def4_baseline(inst) -> Outcome:
    """b_ij = G_i^{-1} t_i - G_j^{-1} t_j is a direction of the baseline connecting c_i and c_j.

    b_ij = G_i^{-1} t_i - G_j^{-1} t_j = c~_j - c~_i: a direction of the baseline (Definition 4); b_ji = -b_ij;
    (b_ij, 0) is the baseline's point at infinity (Lemma 6's proof: it lies on span(c_i, c_j))."""
    return Outcome(baseline_directions_ok(inst["arrangement"], ji.baseline_direction), "", {})


# --- Example 2, Figs. 6-7 -----------------------------------------------------------------------------------------

def gen_example_2(src):
    k = src.integer(0, 2)
    if k == 0:
        return {"p1": Vector([-4, 0, 1])}
    if k == 1:
        return {"p1": Vector([fmpq(src.integer(-12, 12), 2), 0, 1])}
    for _ in range(20):
        p1 = gen.integer_vector(src, 3, 6)
        if not projectively_equal(p1, Vector([-1, -1, -1])):
            return {"p1": p1}
    return {"p1": Vector([1, 0, 0])}


@checks("chiral-domain/example-2", source("Example 2, Figs. 6-7"), "example", generate=gen_example_2,
        default_instances=8, examples={"p_1 = (-4, 0, 1)": {"p1": Vector([-4, 0, 1])}})
def check_example_2(inst) -> Outcome:
    """For A_1 = [I | 0], A_2 = [I | (1,1,1)], the inequalities of C_A clip the epipolar line of p_1 to the chiral
    segment; with p_23 = 1 one inequality is quadratic in p_2 and two are linear.

    Example 2 / Figs. 6-7 (printed cameras): for p_1 on the documented line (u, 0, 1) and random p_1, the
    epipolar segment computed from Definition 4's inequalities (sympy roots) equals the one computed from D_A
    (preimage ray and Definition 1) up to the epipole e_21, and with p_1 fixed and p_23 = 1 the three
    inequalities have degrees 2, 1, 1 in (p_21, p_22) ("one quadratic and two linear", said of any fixed p_1);
    for p_1 = (-4, 0, 1) the closure is the closed segment from e_21 = (1, 1, 1) to (-4, 0, 1) (the vanishing
    point of the ray).  The degree statement is made of the figures' finite p_1 (p_13 != 0): for p_1 at infinity
    one inequality vanishes identically (degrees [-1, 1, -1], found by the counterexample search), which the
    evidence records; the consistency of the two routes is checked for every p_1."""
    from ...chirality import epipolar_segment as es

    arr = example_2()
    p1 = inst["p1"]
    seg = es.chiral_epipolar_segment(arr[0], arr[1], p1)
    degrees = es.degrees_on_chart(arr[0], arr[1], p1)
    ok = seg.consistent and (degrees == [2, 1, 1] or p1[2] == 0)
    ev = {"p1": p1, "closure": seg.to_json()["closure"], "degrees_on_p23=1": degrees}
    if list(p1) == [-4, 0, 1]:
        arcs = seg.closure
        ok = ok and len(arcs) == 1 and arcs[0].closed == (True, True)
        ends = {tuple(arcs[0].start.point_list()), tuple(arcs[0].end.point_list())}
        ok = ok and ends == {(1, 1, 1), (-4, 0, 1)}
    return Outcome(ok, "" if ok else "C_A route and D_A route disagree / printed picture not reproduced", ev)
