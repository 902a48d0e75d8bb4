"""Seed 001 (Triggs) §2, §4, §5, §7.9, §9 and Appendix A: exterior algebra with the paper's normalisations, the
joint image and its Grassmannian, degrees of freedom, covariance, the Grassmann simplicity relations and the
linear bijection between the Grassmannian and the matching tensors (catalogue D3-D7, D9-D11, C6-C12, C35-C36).
"""

from __future__ import annotations

import random
from itertools import combinations, permutations, product
from math import comb, factorial

from flint import fmpq

from ...numbers import Matrix, Vector
from ...tensors import all_matching_tensors, epipole, fundamental_matrix, quadrifocal_tensor, trifocal_tensor
from ...tensors import exterior as ex
from ...tensors.epsilon import levi_civita
from ...tensors.instances import draw_int
from ...tensors.joint_image import (JointImage, component_pattern, degrees_of_freedom, grassmannian_from_tensors,
                                   jacobian_rank, tensors_from_grassmannian)
from ...tensors.tensor import Tensor
from .._shapes import Parts, checks_under, direction, per_instance
from ..base import Outcome, checks
from ._common import _src, distinct_centres, invertible, rational, rig, vec

PRIME = 2 ** 31 - 1


def _rand_tensor(src, n, k, h=5) -> Tensor:
    return Tensor.from_function((n,) * k, lambda *ix: draw_int(src, -h, h))


# ---------------------------------------------------------------------------------------------------------------
# Appendix A / §2: antisymmetrisation, determinants, duality
# ---------------------------------------------------------------------------------------------------------------

def gen_small(src):
    n = 2 + src.integer(0, 3)
    k = 1 + src.integer(0, n - 1)
    return {"n": n, "k": k, "T2": _rand_tensor(src, 3, 2), "T3": _rand_tensor(src, 3, 3),
            "T3_in_2": _rand_tensor(src, 2, 3),
            "M": Matrix([[draw_int(src, -5, 5) for _ in range(n)] for _ in range(n)]),
            "L": invertible(src, n), "alt": ex.random_antisymmetric(src, n, k)}


@checks("triggs/appendix-a/antisymmetrisation", _src("§2, App. A.1", "D3"), "definition", generate=gen_small,
        default_instances=6)
def check_antisym(inst) -> Outcome:
    """T^{[a b .. c]} is the average over all permutations with the sign of odd ones: T^{[ab]} = (T^{ab} - T^{ba})/2,
    T^{[abc]} = (1/3!)(T^{abc} - T^{bac} + T^{bca} - T^{cba} + T^{cab} - T^{acb}); (...) the same with all signs +.

    D3: T^{[ab]} = (T^{ab} - T^{ba})/2; the printed six-term expansion of T^{[abc]} (with 1/3!); antisymmetrising
    twice changes nothing; over more indices (3) than the dimension (2) it vanishes; symmetrisation likewise."""
    T2, T3 = inst["T2"], inst["T3"]
    A2 = ex.antisymmetrize(T2)
    ok = all(A2[a, b] == (T2[a, b] - T2[b, a]) / 2 for a in range(3) for b in range(3))
    A3 = ex.antisymmetrize(T3)
    six = all(A3[a, b, c] == (T3[a, b, c] - T3[b, a, c] + T3[b, c, a] - T3[c, b, a] + T3[c, a, b] - T3[a, c, b]) / 6
              for a, b, c in product(range(3), repeat=3))
    idem = ex.antisymmetrize(A3) == A3 and ex.symmetrize(ex.symmetrize(T3)) == ex.symmetrize(T3)
    sym2 = all(ex.symmetrize(T2)[a, b] == (T2[a, b] + T2[b, a]) / 2 for a in range(3) for b in range(3))
    vanish = ex.antisymmetrize(inst["T3_in_2"]).is_zero()
    ok = ok and six and idem and sym2 and vanish
    return Outcome(ok, "" if ok else f"2-index {ok}, six-term {six}, idempotent {idem}, vanishing {vanish}", {})


def _sq(src):
    n = 2 + src.integer(0, 2)
    return {"M": Matrix([[draw_int(src, -5, 5) for _ in range(n)] for _ in range(n)]), "L": invertible(src, n)}


@checks("triggs/appendix-a/determinant", _src("App. A.1", "D4"), "definition", generate=lambda src: _sq(src),
        default_instances=6)
def check_det_eps(inst) -> Outcome:
    """Det(T) = (1/n!) eps_{a_1..a_n} T^{a_1}_{b_1} .. T^{a_n}_{b_n} eps^{b_1..b_n}; the epsilon components rescale by
    the determinant under a change of basis.

    D4 (App. A.1): Det(T) = (1/n!) eps_{a_1..a_n} T^{a_1}_{b_1} .. T^{a_n}_{b_n} eps^{b_1..b_n}, summed
    literally; and eps_{a..} L^a_{b_1} .. L^a_{b_n} = Det(L) eps_{b..} (the components rescale by the determinant)."""
    M, L = inst["M"], inst["L"]
    n = M.nrows
    acc = fmpq(0)
    for a in permutations(range(n)):
        sa = levi_civita(*a)
        for b in permutations(range(n)):
            t = fmpq(sa * levi_civita(*b))
            for i in range(n):
                t *= M[a[i], b[i]]
            acc += t
    ok = acc / factorial(n) == M.det()
    for b in product(range(n), repeat=n):
        s = fmpq(0)
        for a in permutations(range(n)):
            t = fmpq(levi_civita(*a))
            for i in range(n):
                t *= L[a[i], b[i]]
            s += t
        if s != L.det() * levi_civita(*b):
            return Outcome(False, f"eps L..L != det(L) eps at {b}", {})
    return Outcome(ok, "" if ok else f"(1/n!) eps T..T eps = {acc / factorial(n)} != {M.det()}", {"n": n})


@checks("triggs/section-2/duality", _src("§2, App. A.1", "D5"), "definition", generate=gen_small, default_instances=8)
def check_duality(inst) -> Outcome:
    """An antisymmetric k+1 index contravariant tensor dualises to (*T)_{a_{k+1}..a_d} = (1/(k+1)!) eps_{a_{k+1}..a_d
    b_0..b_k} T^{b_0..b_k}, and T^{a_0..a_k} = (1/(d-k)!) (*T)_{b_{k+1}..b_d} eps^{b_{k+1}..b_d a_0..a_k}, without
    losing information.

    D5 (§2, App. A.1): (*T)_{a_{k+1}..a_d} = (1/(k+1)!) eps_{a_{k+1}..a_d b_0..b_k} T^{b_0..b_k} and
    T = (1/(d-k)!) (*T)_{b..} eps^{b.. a..}, summed literally over full tensors, agree with hodge_dual /
    hodge_inverse; the round trip returns T exactly; both have C(n, k) independent components."""
    G = inst["alt"]
    n, k = G.n, G.k
    T = G.to_tensor()
    D = ex.hodge_dual(G)
    for J in product(range(n), repeat=n - k):
        s = fmpq(0)
        for b in product(range(n), repeat=k):
            e = levi_civita(*(J + b))
            if e:
                s += e * T[b]
        if s / factorial(k) != D[J]:
            return Outcome(False, f"dual component {J}: literal {s / factorial(k)} vs {D[J]}", {})
    back = ex.hodge_inverse(D)
    for I in product(range(n), repeat=k):
        s = fmpq(0)
        for b in product(range(n), repeat=n - k):
            e = levi_civita(*(b + I))
            if e:
                s += e * D[b]
        if s / factorial(n - k) != T[I]:
            return Outcome(False, f"inverse component {I}", {})
    ok = back == G and len(D.independent_components()) == comb(n, k) == len(G.independent_components())
    return Outcome(ok, "" if ok else "round trip failed", {"n": n, "k": k})


# ---------------------------------------------------------------------------------------------------------------
# Grassmann coordinates (§5, App. A.2)
# ---------------------------------------------------------------------------------------------------------------

def gen_span(src):
    n = 3 + src.integer(0, 3)
    k = 1 + src.integer(0, n - 2)
    while True:
        vs = [vec(src, n, 5) for _ in range(k)]
        if Matrix.from_rows(vs).rank() == k:
            break
    inside = _combination(src, vs)
    # the test vector y of "y lies in the span iff ...": in the span in half the draws, random otherwise
    test = _combination(src, vs) if src.boolean() else vec(src, n, 5)
    return {"vectors": vs, "L": invertible(src, k), "inside": inside, "test": test,
            "other": [vec(src, n, 5) for _ in range(k)]}


def _combination(src, vs) -> Vector:
    """A random integer combination of the vectors vs (the zero vector is possible: it lies in every span)."""
    return sum((v * draw_int(src, -4, 4) for v in vs), Vector([0] * len(vs[0])))


@checks("triggs/section-5/grassmann-coordinates", _src("§5, App. A.2", "D6"), "definition", generate=gen_span,
        default_instances=10, directions={"if": 2, "only_if": 2})
def check_grassmann_coords(inst) -> Outcome:
    """x^{a_0..a_k} = x_0^{[a_0} .. x_k^{a_k]} characterises the span: its components are, up to a constant, the
    (k+1)x(k+1) minors; a basis change rescales it by Det(Lambda); y lies in the span iff x^{[a_0..a_k} y^{a_{k+1}]} =
    0; the space of k-subspaces has dimension k(d-k).

    D6 (§5, App. A.2): the components of x_0^{[a_0} .. x_k^{a_k]} (antisymmetrised literally, full tensor) are the
    (k+1)-minors divided by (k+1)!; a basis change x_i -> L_i^j x_j multiplies the tensor by Det(L); y is in the
    span iff x^{[a_0..a_k} y^{b]} = 0 (both directions: the test vector y is in the span, decided by rank, in
    about half the draws); distinct subspaces have non-proportional tensors; the
    space of k-subspaces of an n-space has dimension k(n - k) (App. A.2 prints a garbled "k binom(d-k)(k)"):
    Jacobian rank of the Plucker map = k(n - k) + 1."""
    vs, L = inst["vectors"], inst["L"]
    n, k = len(vs[0]), len(vs)
    G = ex.grassmann_coordinates(vs)
    minors = ex.grassmann_coordinates(vs, normalised=False)
    parts = Parts({"n": n, "k": k})
    parts.add("components = minors / k!", all(G[I] * factorial(k) == minors[I] for I in combinations(range(n), k)))
    if n <= 4:
        prod_t = Tensor.from_function((n,) * k, lambda *ix: _prod(vs[j][ix[j]] for j in range(k)))
        parts.add("the literal antisymmetrisation", ex.AntisymmetricTensor.from_tensor(ex.antisymmetrize(prod_t)) == G)
    ws = [sum((vs[j] * L[i, j] for j in range(k)), Vector([0] * n)) for i in range(k)]
    parts.add("a basis change multiplies by Det(L)", ex.grassmann_coordinates(ws) == G * L.det())
    parts.add("a combination of the basis is in the span", ex.in_span(G, inst["inside"]))
    y = inst["test"]
    y_in = Matrix.from_rows(vs + [y]).rank() == k
    parts.add("y in the span iff x^{[a..} y^{b]} = 0", ex.in_span(G, y) == y_in)
    other = inst["other"]
    same = Matrix.from_rows(vs + other).rank() == k and Matrix.from_rows(other).rank() == k
    parts.add("proportional tensors iff the same subspace",
              G.projectively_equal(ex.grassmann_coordinates(other)) == same)
    dim = ex.plucker_jacobian_rank(vs) - 1
    parts.add("dimension k(n - k)", dim == ex.grassmannian_manifold_dimension(k, n) == k * (n - k))
    return parts.outcome(direction(y_in), dimension=dim, y_in_span=y_in)


def _prod(it):
    out = fmpq(1)
    for x in it:
        out *= x
    return out


def gen_relations(src):
    """A rig (m = 2, 3 of several kinds), a wedge of random vectors, and a test tensor: a random antisymmetric
    tensor (almost never simple) or, in half the draws, another wedge of random vectors."""
    r = rig(src, 2 + src.integer(0, 1), ["generic", "scaled", "collinear", "any"][src.integer(0, 3)])
    n, k = [(6, 3), (6, 4), (5, 2), (7, 3)][src.integer(0, 3)]
    wedge = lambda: ex.grassmann_coordinates([vec(src, n, 4) for _ in range(k)])  # noqa: E731
    test = wedge() if src.boolean() else ex.random_antisymmetric(src, n, k)
    return {"cameras": r["cameras"], "kind": r["kind"], "test": test, "simple": wedge()}


def _joint_image_nonzero(inst) -> bool:
    return not JointImage(inst["cameras"]).I.is_zero()


@checks_under("triggs/section-9/grassmann-relations", _src("§5, §9, App. A.2", "C12, N27"), "text claim",
              generate=gen_relations, hypothesis=_joint_image_nonzero, proof="triggs_grassmann_relations",
              expected="proved", default_instances=4, directions={"if": 1, "only_if": 1})
def check_relations(inst) -> Outcome:
    """The joint image Grassmannian satisfies the quadratic Grassmann simplicity relations 0 =
    I^{alpha_0..alpha_{d-1}[beta_0} I^{beta_1..beta_{d+1}]} = (1/(d+2)) sum_a (-1)^a I^{alpha_0..alpha_{d-1} beta_a}
    I^{beta_0..^beta_a..beta_{d+1}}; antisymmetric tensors satisfy them iff they are simple (dually:
    Sigma_{a_{k+1}..a_{d-1} c} Sigma^{c b_2..b_k} = 0).

    C12 (§5, §9, App. A.2): the joint image Grassmannian satisfies every Grassmann relation exactly (all of them
    for m = 2, those with alphas in images 1-2 for m = 3) and is simple; a wedge of vectors satisfies all of them;
    and, both directions, the test tensor satisfies every relation iff it is simple, simplicity decided apart from
    the relations (by :func:`exactchiral.tensors.exterior.simple_factors`: the Grassmann coordinates of vectors
    read off one nonzero component are proportional to it); when it is not simple, the violated relation of its
    certificate is re-evaluated, and the dual form (*T)_{A c} T^{c B} = 0 agrees."""
    J = JointImage(inst["cameras"])
    I = J.I
    parts = Parts({"kind": inst["kind"]})
    alphas = range(J.n) if J.m == 2 else range(6)
    bad = next(((al, be, v) for al, be, v in ex.grassmann_relations(I, alphas_from=alphas) if v != 0), None)
    parts.add(f"I satisfies the Grassmann relations{'' if bad is None else f' (relation {bad})'}", bad is None)
    parts.add("I is simple", ex.is_simple(I))
    S = inst["simple"]
    parts.add("a wedge satisfies every relation",
              ex.is_simple(S) and all(v == 0 for _, _, v in ex.grassmann_relations(S)))
    T = inst["test"]
    n, k = T.n, T.k
    simple = ex.simple_factors(T) is not None
    relations_hold = all(v == 0 for _, _, v in ex.grassmann_relations(T))
    parts.add("the test tensor satisfies the relations iff it is simple", relations_hold == simple)
    if not simple:
        cert = ex.simplicity_certificate(T)
        parts.add("the certificate's relation is violated", cert.relation is not None
                  and ex.grassmann_relation(T, *cert.relation[:2]) == cert.relation[2] != 0)
        parts.evidence["violated_relation"] = {"alphas": list(cert.relation[0]), "betas": list(cert.relation[1]),
                                               "value": cert.relation[2]} if cert.relation else None
    dual = [ex.dual_grassmann_relation(T, A, B) for A in combinations(range(n), n - k - 1)
            for B in combinations(range(n), k - 1)]
    parts.add("the dual relations vanish iff simple", all(x == 0 for x in dual) == simple)
    parts.add("the dual relations of the wedge vanish", all(ex.dual_grassmann_relation(S, A, B) == 0
                                                            for A in combinations(range(n), n - k - 1)
                                                            for B in combinations(range(n), k - 1)))
    if J.m == 2:
        parts.add("the dual relations of I vanish", all(ex.dual_grassmann_relation(I, A, B) == 0
                                                        for A in combinations(range(J.n), J.n - 5)
                                                        for B in combinations(range(J.n), 3)))
    return parts.outcome(direction(simple), test_simple=simple)


def gen_join_meet(src):
    """Four independent vectors of Q^5 and a fifth completing them to a basis (so that span(v0, v1, v2) and
    span(v0, v3, v4) meet minimally, in span(v0))."""
    n = 5
    while True:
        vs = [vec(src, n, 4) for _ in range(5)]
        if Matrix.from_rows(vs).rank() == 5:
            return {"vectors": vs[:4], "extra": vs[4]}


@checks("triggs/appendix-a/union-intersection", _src("App. A.2", "D6 (union, intersection)"), "text claim",
        generate=gen_join_meet, default_instances=8)
def check_join_meet(inst) -> Outcome:
    """The union of two independent subspaces is Sigma^{[a_1..a_k} Gamma^{b_1..b_l]} and the intersection of two
    minimally intersecting subspaces is Sigma_{[a_1..a_k} Gamma_{b_1..b_l]} (the extraction garbles the brackets).

    App. A.2: the union of independent subspaces is Sigma^{[a..} Gamma^{b..]} (proportional to the Grassmann
    coordinates of the joined bases); the intersection of minimally intersecting subspaces is
    Sigma_{[a..} Gamma_{b..]} in dual coordinates (proportional to the Grassmann coordinates of the intersection)."""
    v = inst["vectors"]
    S, T = ex.grassmann_coordinates(v[:2]), ex.grassmann_coordinates(v[2:3])
    ok = ex.join(S, T).projectively_equal(ex.grassmann_coordinates(v[:3]))
    # in 5D: span(v0, v1, v2) and span(v0, v3, v4) (dimensions 3 + 3 - 5 = 1) meet in span(v0)
    extra = inst["extra"]
    A = ex.grassmann_coordinates([v[0], v[1], v[2]])
    B = ex.grassmann_coordinates([v[0], v[3], extra])
    ok = ok and ex.meet(A, B).projectively_equal(ex.grassmann_coordinates([v[0]]))
    return Outcome(ok, "" if ok else "join or meet is not the expected subspace", {})


def gen_lines(src):
    """Four independent points P0..P3 of P^3, a test pair of lines P0P1 and P2Q with Q = P3 (skew lines) or, in
    half the draws, Q a combination of P0, P1, P2 (coplanar lines, which meet), a point m, a plane p and two
    lines u, v of P^2."""
    while True:
        pts = [vec(src, 4, 6) for _ in range(4)]
        if Matrix.from_rows(pts).rank() == 4:
            break
    q = pts[3] if src.boolean() else sum((p * draw_int(src, 1, 4) for p in pts[:3]), Vector([0] * 4))
    return {"pts": pts, "q": q, "p": vec(src, 4, 6), "u": vec(src, 3, 6), "v": vec(src, 3, 6), "m": vec(src, 4, 6)}


def _covariant_line(X, Y):
    """x_{ab} = (1/2) eps_{abcd} X^c Y^d ... as the Hodge dual of X^{[c} Y^{d]}."""
    return ex.hodge_dual(ex.grassmann_coordinates([X, Y]))


@checks("triggs/appendix-a/projective-subspaces", _src("App. A.3, §7.1, §7.6", "D7"), "text claim", generate=gen_lines,
        default_instances=10, directions={"if": 2, "only_if": 2})
def check_projective(inst) -> Outcome:
    """Lines, planes and points as Grassmann tensors: lines x_{[ab]}, y_{[ab]} meet iff x_{ab} y_{cd} eps^{abcd} = 0; a
    plane meets a line at p_a L_{bc} eps^{abcd}; in 2D x^a = u_b v_c eps^{abc} is the intersection of the lines u and v.

    D7 (App. A.3, §7.1, §7.6): two 3D lines x_{[ab]}, y_{[ab]} meet iff x_{ab} y_{cd} eps^{abcd} = 0 (both
    directions: the test pair P0P1, P2Q meets, decided by the rank of its four points, in about half the draws;
    and two lines through the point m meet); a plane p and a (covariant) line L meet at X^d ~ p_a L_{bc} eps^{abcd};
    in 2D the lines u, v meet at x^a = u_b v_c eps^{abc} = u x v."""
    P, Q = inst["pts"], inst["q"]

    def meet_test(L1, L2):
        return sum((L1[a, b] * L2[c, d] * levi_civita(a, b, c, d) for a, b, c, d in permutations(range(4))),
                   fmpq(0))
    meet = Matrix.from_rows([P[0], P[1], P[2], Q]).rank() < 4
    value = meet_test(_covariant_line(P[0], P[1]), _covariant_line(P[2], Q))
    parts = Parts({"test_pair_meets": meet, "test_value": value})
    parts.add("the test lines meet iff x_{ab} y_{cd} eps^{abcd} = 0", meet == (value == 0))
    M = inst["m"]
    parts.add("two lines through m meet", meet_test(_covariant_line(M, P[0]), _covariant_line(M, P[2])) == 0)
    p = inst["p"]
    L = _covariant_line(P[0], P[1])
    Xd = Vector([sum((p[a] * L[b, c] * levi_civita(a, b, c, d) for a, b, c in permutations([x for x in range(4)
                                                                                           if x != d], 3)),
                     fmpq(0)) for d in range(4)])
    parts.add("p_a L_{bc} eps^{abcd} is a point of the line and of the plane", not Xd.is_zero()
              and Matrix.from_rows([P[0], P[1], Xd]).rank() == 2 and p.dot(Xd) == 0)
    u, v = inst["u"], inst["v"]
    x = Vector([sum((u[b] * v[c] * levi_civita(a, b, c) for b in range(3) for c in range(3)), fmpq(0))
                for a in range(3)])
    parts.add("u_b v_c eps^{abc} = u x v", x == u.cross(v))
    return parts.outcome(direction(meet))


# ---------------------------------------------------------------------------------------------------------------
# the joint image (§3, §4, §5)
# ---------------------------------------------------------------------------------------------------------------

def gen_rank(src):
    kind = ["generic", "shared-centre", "same-centre", "same-centre", "collinear", "scaled"][src.integer(0, 5)]
    r = rig(src, 2 + src.integer(0, 2), kind)
    return {"cameras": r["cameras"], "kind": kind, "X": vec(src, 4, 6)}


@checks("triggs/section-4/joint-image-dimension", _src("§3, §4, §6", "C2, C6"), "text claim", generate=gen_rank,
        default_instances=12, directions={"if": 3, "only_if": 3})
def check_rank(inst) -> Outcome:
    """If P^alpha has rank d+1 the homogeneous joint image is (d+1)-dimensional and P^alpha a bijection onto it; for 2D
    images of 3D space the rank is 4 as soon as two centres are distinct; the projection of the joint image to each
    image deletes coordinates.

    C2, C6 (§3, §4, §6): rank P^alpha = 4 iff at least two centres are distinct (each camera rank 3), and then
    P^alpha is injective (a bijection onto the 4-dimensional joint image), I != 0, and the projection of I^alpha to
    each image deletes coordinates; if all centres coincide rank P^alpha = 3, I = 0 and every component of every
    matching tensor vanishes."""
    cams = inst["cameras"]
    J = JointImage(cams)
    centres = [P.cramer_center for P in cams]
    distinct = Matrix.from_rows(centres).rank() >= 2
    rank = J.rank()
    parts = Parts({"kind": inst["kind"], "rank": rank, "distinct_centres": distinct})
    parts.add("rank P^alpha = 4 iff two centres are distinct", (rank == 4) == distinct)
    parts.add("I = 0 iff rank P^alpha < 4", J.I.is_zero() == (rank < 4))
    if rank == 4:
        x = J.P @ inst["X"]
        parts.add("P^alpha is injective", not x.is_zero() and len(J.P.nullspace()) == 0)
        parts.add("the projection to each image deletes coordinates", J.contains(x) and all(
            Vector(list(x)[3 * i:3 * i + 3]) == cams[i].matrix @ inst["X"] for i in range(len(cams))))
    return parts.outcome(direction(distinct))


def gen_def(src):
    r = rig(src, 2 + src.integer(0, 1), ["generic", "scaled", "any"][src.integer(0, 2)])
    m = len(r["cameras"])
    # the test point y of "x is in the joint image iff ...": P^alpha X' in half the draws, random otherwise
    y = JointImage(r["cameras"]).P @ vec(src, 4, 6) if src.boolean() else vec(src, 3 * m, 5)
    return {"cameras": r["cameras"], "kind": r["kind"], "X": vec(src, 4, 6), "y": y, "L": invertible(src, 4)}


@checks_under("triggs/section-5/joint-image-grassmannian", _src("§5", "D10, D11, N4"), "definition", generate=gen_def,
              hypothesis=distinct_centres, default_instances=8, directions={"if": 2, "only_if": 2})
def check_definition(inst) -> Outcome:
    """I^{alpha_0..alpha_d} = (1/(d+1)!) P^{alpha_0}_{a_0} .. P^{alpha_d}_{a_d} eps^{a_0..a_d} ~ P_0^{[alpha_0} ..
    P_d^{alpha_d]}: an intrinsic, antisymmetric tensor with C(D+m, d+1) components characterising the joint image; the
    columns of P^alpha and their sum form a projective basis of it.

    D11 (§5): I^{alpha_0..alpha_3} = (1/4!) P P P P eps (summed literally) equals P_0^{[alpha_0} .. P_3^{alpha_3]}
    (equal, not only proportional); C(3m, 4) independent components; x is in the joint image iff
    I^{[alpha_0..alpha_3} x^{beta]} = 0 (both directions: the test point y is in the joint image, decided by
    rank, in about half the draws); I depends only on the span (P Lambda gives
    Det(Lambda) I); the columns and their sum are a projective basis of PI^alpha (every 4 of the 5 independent)."""
    cams = inst["cameras"]
    J = JointImage(cams)
    P = J.P
    if J.m == 2:
        for al in combinations(range(J.n), 4):
            s = fmpq(0)
            for a in permutations(range(4)):
                t = fmpq(levi_civita(*a))
                for r, c in zip(al, a):
                    t *= P[r, c]
                s += t
            if s / 24 != J.I[al]:
                return Outcome(False, f"component {al}: literal {s / 24} vs {J.I[al]}", {})
    parts = Parts({"m": J.m, "kind": inst["kind"]})
    parts.add("I = P_0^{[alpha_0} .. P_3^{alpha_3]} with C(3m, 4) components", J.I == ex.grassmann_coordinates(
        P.cols()) and len(J.I.independent_components()) == comb(3 * J.m, 4))
    parts.add("P^alpha X is in the joint image", J.contains(P @ inst["X"]))
    y = inst["y"]
    y_in = Matrix.from_columns(P.cols() + [y]).rank() == 4
    parts.add("y is in the joint image iff I^{[alpha..} y^{beta]} = 0", J.contains(y) == y_in)
    L = inst["L"]
    parts.add("P Lambda gives Det(Lambda) I", JointImage([M @ L for M in J.cameras]).I == J.I * L.det())
    cols = P.cols() + [sum(P.cols(), Vector([0] * J.n))]
    parts.add("the columns and their sum are a projective basis",
              all(Matrix.from_columns([cols[i] for i in S]).rank() == 4 for S in combinations(range(5), 4)))
    return parts.outcome(direction(y_in), y_in_joint_image=y_in)


def gen_cov(src):
    r = rig(src, 3, ["generic", "scaled", "collinear"][src.integer(0, 2)])
    return {"cameras": r["cameras"], "kind": r["kind"], "L": invertible(src, 4),
            "T": [invertible(src, 3) for _ in range(3)], "s": [rational(src) for _ in range(3)]}


@checks("triggs/section-5/covariance", _src("§4, §5", "C7, C8, C9"), "text claim", generate=gen_cov,
        default_instances=8)
def check_covariance(inst) -> Outcome:
    """Under a world basis change P -> P Lambda the joint image does not move and I -> Det(Lambda) I; rescaling the
    projections P_i -> lambda_i P_i moves the joint image bodily (I scales by the product of the lambdas of its
    indices); image coordinate changes act tensorially.

    C7-C9 (§4, §5): P -> P Lambda multiplies I and every matching tensor by Det(Lambda); P_i -> s_i P_i
    multiplies I^{alpha_0..alpha_3} by prod s_{image(alpha_t)}, hence F^{(ij)} by s_i^2 s_j^2, G^{(i;j,k)} by
    s_i^2 s_j s_k and e_i^{(j)} by s_i^3 s_j; P_i -> T_i P_i pushes I forward by diag(T_i) (Cauchy-Binet) and gives
    F' = det T_i det T_j T_i^{-T} F T_j^{-1}, G' with det T_i T_i^{-T} on the covariant slot and T_j, T_k on the
    others, e_i^{(j)}' = det(T_i) T_j e_i^{(j)}."""
    cams, L, Ts, s = inst["cameras"], inst["L"], inst["T"], inst["s"]
    J = JointImage(cams)
    W = J.world_transformed(L)
    ok = W.I == J.I * L.det()
    S = J.rescaled(s)
    for ix, v in J.I.items():
        w = v
        for a in ix:
            w *= s[a // 3]
        if S.I[ix] != w:
            return Outcome(False, f"rescaled component {ix}", {})
    ok = ok and S.fundamental(0, 1) == J.fundamental(0, 1) * (s[0] ** 2 * s[1] ** 2)
    ok = ok and S.trifocal(0, 1, 2) == J.trifocal(0, 1, 2) * (s[0] ** 2 * s[1] * s[2])
    ok = ok and S.epipole(0, 1) == J.epipole(0, 1) * (s[0] ** 3 * s[1])
    H = J.image_transformed(Ts)
    ok = ok and H.I == J.transformed_grassmannian(Ts)
    d0, d1 = Ts[0].det(), Ts[1].det()
    ok = ok and H.fundamental(0, 1) == Ts[0].inverse().T @ J.fundamental(0, 1) @ Ts[1].inverse() * (d0 * d1)
    G = J.trifocal(0, 1, 2)
    Gp = G.apply(Ts[0].inverse().T * d0, Ts[1], Ts[2])
    ok = ok and H.trifocal(0, 1, 2) == Gp and H.epipole(0, 1) == Ts[1] @ J.epipole(0, 1) * d0
    return Outcome(ok, "" if ok else "a covariance rule failed", {"kind": inst["kind"]})


_DOF_CASES = [("2D images of 3D", 3, 3, [2, 3, 4]), ("planar (d = 2)", 3, 2, [2, 3]),
              ("1D cameras in 2D", 2, 2, [3, 4]), ("1D cameras in 3D", 2, 3, [4, 5])]


def gen_dof(src):
    label, rows, d, ms = _DOF_CASES[src.integer(0, len(_DOF_CASES) - 1)]
    m = ms[src.integer(0, len(ms) - 1)]
    while True:
        cams = [Matrix([[draw_int(src, -6, 6) for _ in range(d + 1)] for _ in range(rows)]) for _ in range(m)]
        if all(C.rank() == rows for C in cams):
            return {"case": label, "cameras": cams, "d": d}


@per_instance
def _jacobian_rank(inst) -> int:
    return jacobian_rank(inst["cameras"])


def _generic_jacobian(inst) -> bool:
    """The rig lies in the open set where the Jacobian of P -> I has (at least) its generic rank."""
    f = degrees_of_freedom([C.nrows for C in inst["cameras"]], inst["d"])
    return _jacobian_rank(inst) >= f["grassmannian"] + 1


@checks_under("triggs/section-5/degrees-of-freedom", _src("§5", "C10, N5, N6"), "text claim", generate=gen_dof,
              hypothesis=_generic_jacobian, default_instances=8)
def check_dof(inst) -> Outcome:
    """The projective geometry of m cameras has sum_i ((D_i+1)(d+1)-1) - ((d+1)^2-1) = (D+m-d-1)(d+1) - m + 1 degrees of
    freedom (11m - 15 for 2D cameras in 3D): the dimension (D+m-d-1)(d+1) of the space of joint image locations minus
    the m - 1 relative image scales.

    C10 (§5): sum_i ((D_i+1)(d+1) - 1) - ((d+1)^2 - 1) = (D+m-d-1)(d+1) - m + 1 (11m - 15 for 2D images of 3D
    space); the exact Jacobian rank of P -> I is the Grassmannian dimension (D+m-d-1)(d+1) plus 1 (overall
    scale), and subtracting the m image scalings (inside the span) leaves the physical count.  Hypothesis: the
    rig is generic enough, i.e. the Jacobian rank is at least the generic value (it is maximal on an open set);
    the check then finds it is not larger."""
    cams, d = inst["cameras"], inst["d"]
    blocks = [C.nrows for C in cams]
    f = degrees_of_freedom(blocks, d)
    rank = _jacobian_rank(inst)
    ev = {"case": inst["case"], "m": len(cams), "jacobian_rank": rank, **f}
    if f["by_cameras"] != f["closed_form"]:
        return Outcome(False, "the two counts differ", ev)
    ok = rank == f["grassmannian"] + 1 and rank - len(cams) == f["closed_form"]
    if blocks == [3] * len(cams) and d == 3:
        ok = ok and f["closed_form"] == 11 * len(cams) - 15
    return Outcome(ok, "" if ok else f"Jacobian rank {rank}", ev)


@checks("triggs/section-5/linear-independence", _src("§5, §7.2, §7.9", "C11, C22"), "text claim",
        examples={"m = 2": {"m": 2, "seed": 11}, "m = 3": {"m": 3, "seed": 12},
                   "m = 4": {"m": 4, "seed": 13}})
def check_linear_independence(inst) -> Outcome:
    """The antisymmetric Grassmann tensor I^{alpha_0..alpha_d} has C(D+m, d+1) linearly independent components (the
    quadratic Grassmann relations cut the algebraically independent ones down).

    C11, C22 (§5, §7.2): I has C(3m, 4) linearly independent components, i.e. no linear relation holds on
    every rig: the vectors I(P) of C(3m,4) + 5 random rigs span the whole space (rank over GF(2^31 - 1), a lower
    bound for the rank over Q, reaches C(3m, 4)); hence no linear relation among the epipole, F, G, H components."""
    from itertools import combinations as _comb

    from ...tensors.joint_image import _all_minors

    m = inst["m"]
    r = random.Random(inst["seed"])
    N = comb(3 * m, 4)
    keys = list(_comb(range(3 * m), 4))
    vecs = []
    for _ in range(N + 5):
        # integer cameras: the 4x4 minors of the stacked rows are 24 I^{...} (sorted indices), the same scale for
        # every rig, so the rank is that of the I vectors
        # (any integer rows: a rig of rank < 3 cameras only adds a vector, it cannot raise the rank wrongly)
        rows = [tuple(r.randint(-5, 5) for _ in range(4)) for _ in range(3 * m)]
        mi = _all_minors(rows, 4)
        vecs.extend(mi.get(k, 0) % PRIME for k in keys)
    from flint import nmod_mat

    rank = nmod_mat(N + 5, N, vecs, PRIME).rank()   # rank mod p <= rank over Q <= N
    return Outcome(rank == N, "" if rank == N else f"rank {rank} < {N}", {"m": m, "rank_mod_p": rank,
                                                                         "components": N})


# ---------------------------------------------------------------------------------------------------------------
# §7.9: epipoles and the linear bijection
# ---------------------------------------------------------------------------------------------------------------

def gen_epi(src):
    r = rig(src, 3 + src.integer(0, 1), ["generic", "scaled", "collinear"][src.integer(0, 2)])
    return {"cameras": r["cameras"], "kind": r["kind"]}


@checks("triggs/section-7.9/epipoles", _src("§7.9, §3", "D8, C35"), "definition", generate=gen_epi, default_instances=6)
def check_epipoles(inst) -> Outcome:
    """e_i^{A_j} = (1/d!) eps_{A_i B_i .. C_i} I^{A_j A_i B_i .. C_i}, I^{A_j A_i B_i .. C_i} = e_i^{A_j} eps^{A_i B_i
    .. C_i}; the centre is the vector of d x d minors; the joint image meets {x^{A_i} = 0} at the joint image epipole
    (e_i^{A_1}, .., 0, .., e_i^{A_m}).

    C35 (§7.9, §3): e_i^{A_j} = (1/3!) eps I^{A_j A_i B_i C_i} (summed literally) = I^{A_j 0_i 1_i 2_i}
    = P_j c_i / 24 with c_i^a = eps^{abcd} P^0_b P^1_c P^2_d (the §7.9 centre eps P P P eps equals 3! c_i);
    I^{A_j A_i B_i C_i} = e_i^{A_j} eps^{A_i B_i C_i} for all index values; the joint epipole lies in the joint
    image and in {x^{A_i} = 0} (the centre's lower stratum of FP^alpha); §3: e^A = P^A e^{a'} is e_2^{(1)} up to
    scale, the null vector of F on the image-1 side."""
    cams = inst["cameras"]
    J = JointImage(cams)
    m = J.m
    for i in range(m):
        Pi = cams[i].matrix
        c = Vector([sum((levi_civita(a, b, cc, dd) * Pi[0, b] * Pi[1, cc] * Pi[2, dd]
                         for b in range(4) for cc in range(4) for dd in range(4)), fmpq(0)) for a in range(4)])
        c6 = Vector([sum((levi_civita(A, B, C) * levi_civita(a, a1, a2, a3) * Pi[A, a1] * Pi[B, a2] * Pi[C, a3]
                          for A, B, C in permutations(range(3)) for a1, a2, a3 in permutations(
                              [x for x in range(4) if x != a])), fmpq(0)) for a in range(4)])
        if c6 != c * 6 or not (Pi @ c).is_zero():
            return Outcome(False, f"centre formula, camera {i + 1}", {})
        for j in range(m):
            if i == j:
                continue
            e = J.epipole(i, j)
            if e != J.epipole_literal(i, j) or e != cams[j].matrix @ c / 24:
                return Outcome(False, f"epipole ({i + 1} in {j + 1})", {})
            for Aj in range(3):
                for A, B, C in product(range(3), repeat=3):
                    if J.component((j, Aj), (i, A), (i, B), (i, C)) != e[Aj] * levi_civita(A, B, C):
                        return Outcome(False, "I^{A_j A_i B_i C_i} != e eps", {})
        ej = J.joint_epipole(i)
        if not J.contains(ej) or any(ej[3 * i + A] != 0 for A in range(3)):
            return Outcome(False, f"joint epipole {i + 1}", {})
        if Matrix.from_rows([ej, J.P @ c]).rank() != 1:
            return Outcome(False, "the joint epipole is not P^alpha c_i", {})
    F = J.fundamental(0, 1)
    ok = (F.T @ J.epipole(1, 0)).is_zero() and (F @ J.epipole(0, 1)).is_zero()
    return Outcome(ok, "" if ok else "F does not annihilate the epipoles", {"kind": inst["kind"]})


@checks("triggs/section-7.9/grassmannian-tensor-bijection", _src("§7.9, §5", "C36, N20"), "text claim",
        generate=gen_epi, default_instances=6)
def check_bijection(inst) -> Outcome:
    """C(3m,4) = 81 C(m,4) + 27*3 C(m,3) + 9 C(m,2) + 3 m(m-1): the quadrilinear, trilinear, bilinear and epipole
    components are linearly equivalent to the components of I, so the joint image Grassmannian is reconstructed linearly
    from the (appropriately scaled) matching tensors, and they from it.

    C36 (§7.9): the components of I split by image pattern into epipoles (3,1), F (2,2), G (2,1,1), H (1,1,1,1),
    3m(m-1) + 9 C(m,2) + 81 C(m,3) + 81 C(m,4) = C(3m, 4); the tensors read off I equal those of the tensors layer
    (reference recipes, Triggs convention), and I is rebuilt linearly from them (both directions, exactly)."""
    cams = inst["cameras"]
    J = JointImage(cams)
    m = J.m
    pats = {}
    for ix in combinations(range(3 * m), 4):
        p = component_pattern(ix)
        pats[p] = pats.get(p, 0) + 1
    counts = {(3, 1): 3 * m * (m - 1), (2, 2): 9 * comb(m, 2), (2, 1, 1): 81 * comb(m, 3),
              (1, 1, 1, 1): 81 * comb(m, 4)}
    ok = all(pats.get(k, 0) == v for k, v in counts.items()) and sum(counts.values()) == comb(3 * m, 4)
    T = tensors_from_grassmannian(J)
    ref = all_matching_tensors(cams, "triggs")
    ok = ok and T == ref
    # spot-check against the per-tensor reference recipes
    ok = ok and T["F", 0, 1] == fundamental_matrix(cams[0], cams[1], "triggs")
    ok = ok and T["T", 1, 0, 2] == trifocal_tensor(cams[1], cams[0], cams[2], "triggs")
    ok = ok and T["e", 2, 0] == epipole(image=cams[0], of=cams[2], convention="triggs")
    if m >= 4:
        ok = ok and T["Q", 0, 1, 2, 3] == quadrifocal_tensor(*cams[:4], convention="triggs")
    back = grassmannian_from_tensors(ref, m)
    ok = ok and back == J.I
    # linearity: the map from tensors to I is linear (tensors of a sum of two I's)
    half = {k: v * fmpq(1, 2) for k, v in ref.items()}
    ok = ok and grassmannian_from_tensors(half, m) == J.I * fmpq(1, 2)
    return Outcome(ok, "" if ok else "the bijection failed", {"m": m, "kind": inst["kind"], "patterns": {
        ",".join(map(str, k)): v for k, v in pats.items()}})


