"""Seed 002 (Hartley & Mundy) Part II, §2:4.2-§2:4.3, first part: triangulation, the minimisation criterion
(2.21)-(2.23), and the optimal "Polynomial" method's algebra: the pencil of epipolar lines, s(t) (2.24), s'(t)
(2.25), the sextic (2.26), the rigid normalisation.  The local minima (Figs. 2.6, 2.7), t = oo, the method
itself, the degenerate configurations and its projective invariance are in :mod:`.part2_4_3`.

Instances (:func:`gen_correspondence`): correspondences seen by random integer cameras (det G of both signs; exact
and perturbed), random rank-2 F with chosen epipoles (finite, at infinity, the point (1, 0, 0)), image points at
one or both epipoles and near them (2^-k), perfect matches (also on the line t = oo), the seed's normal form
(u = u' = 0, epipoles (1, 0, f), (1, 0, f') with f, f' = 0 allowed, a = 0 or c = 0 for the degree drops) and the
configuration whose cost is constant (F = diag(1, 1, 0), u1 = u2).  Every optimum is the certified one of
:mod:`exactchiral.estimation.triangulation` (exact real-root isolation, exact comparisons).

Text extraction: the printed "(1, 0, f')F = 0" is the left epipole condition e'^T F = 0; "sqared" is "squared";
(2.26) calls its polynomial f(t), as the scalar f: code calls it g.
"""

from __future__ import annotations

from flint import fmpq, fmpq_poly

from ... import generate as gen
from ...estimation import triangulation as tri
from ...estimation import triangulation_float as tfl
from ...estimation.real_roots import RealRoot, enclose
from ...geometry import Camera
from ...numbers import Matrix, Vector, projectively_equal
from ...optional import optional_module
from ...tensors import fundamental_matrix
from ...tensors.epsilon import skew
from ..base import Erratum, FloatOutcome, Outcome, Source, checks

S2 = "§2:4.2"
S3 = "§2:4.3"
from ._part2_4_common import (F_with_epipoles, S2, S3, _camera, _correction, _float_cost, _point2, _q, _small_rational, _src, gen_correspondence)


# =================================================================================================================
# §2:4.2 (2.21): the rays meet iff u'^T F u = 0
# =================================================================================================================

def _infinite_camera(src) -> Camera:
    while True:
        a, b = gen.integer_vector(src, 3, 4), gen.integer_vector(src, 3, 4)
        la, lb = src.integer(-2, 2), src.integer(-2, 2)
        rows = [list(a) + [src.integer(-4, 4)], list(b) + [src.integer(-4, 4)],
                list(a * la + b * lb) + [src.integer(-4, 4)]]
        M = Matrix(rows)
        if M.rank() == 3:
            return Camera(M)


def gen_rays(src) -> dict:
    """Two cameras (one possibly at infinity), X finite or at infinity, u1 = P1 X, and u2 = P2 X, a point of
    the epipolar line of u1, a random point, or (u1, u2) at the epipoles."""
    while True:
        P1 = _infinite_camera(src) if src.integer(0, 4) == 0 else _camera(src)
        P2 = _camera(src)
        F = fundamental_matrix(P1, P2)
        if F.is_zero():
            continue
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [src.choice((1, 1, 1, 0))])
        if X.is_zero():
            continue
        u1, u2 = P1.matrix @ X, P2.matrix @ X
        if u1.is_zero() or u2.is_zero():
            continue
        mode = src.choice(("image", "epipolar-line", "random", "random", "epipoles"))
        if mode == "epipolar-line":
            l = F @ u1
            if l.is_zero():
                continue
            m = gen.integer_vector(src, 3, 5)
            u2 = l.cross(m)
        elif mode == "random":
            u2 = gen.integer_vector(src, 3, 6)
        elif mode == "epipoles":
            u1, u2 = P1.matrix @ P2.cramer_center, P2.matrix @ P1.cramer_center
        if u2.is_zero() or u1.is_zero():
            continue
        return {"P1": P1, "P2": P2, "u1": u1, "u2": u2, "F": F, "mode": mode}


def _ray_system(P: Camera, u: Vector) -> Matrix:
    """[u]_x P: its null space is the ray {X : P X ~ u} (with the centre)."""
    return skew(u) @ P.matrix


@checks("hartley-mundy/equation-2.21", _src(S2, "(2.21)"), "text claim", generate=gen_rays, default_instances=30,
        directions={"if": 8, "only_if": 8})
def check_equation_2_21(inst) -> Outcome:
    """The rays of u (camera P) and u' (camera P') meet in space iff u'^T F u = 0.

    Left side: the rays {X : P X ~ u} and {X : P' X ~ u'} (the 2-dimensional null spaces of [u]_x P and
    [u']_x P') share a point of P^3, i.e. the stacked 6 x 4 system has rank < 4 (exact); right side: u'^T F u = 0
    with F of (5.19) (u'^T F u = 0, seed 002 §2:2).  Both directions."""
    A = Matrix(_ray_system(inst["P1"], inst["u1"]).rows() + _ray_system(inst["P2"], inst["u2"]).rows())
    meet = A.rank() < 4
    res = inst["u2"].dot(inst["F"] @ inst["u1"])
    ok = meet == (res == 0)
    ev = {"rank": A.rank(), "u2_F_u1": res, "mode": inst["mode"]}
    if meet:
        ev["common_point"] = A.nullspace()[0]
    return Outcome(ok, "" if ok else f"rays meet = {meet} but u'^T F u = {res}", ev,
                   direction="only_if" if meet else "if")


# =================================================================================================================
# (2.22) = (2.23): the reformulation on the pencil
# =================================================================================================================

def _feasible_samples(inst, oc) -> list:
    """Rational feasible pairs: feet on lambda(t) for t on a grid and beside the optimum, and (e1, u2)."""
    pen = oc.pencil
    ts = [fmpq(k, 4) for k in range(-24, 25)] + [tri.INF]
    if isinstance(oc.t, RealRoot):
        for k in (10, 20, 40):
            ts += [oc.t.lo - fmpq(1, 10 ** k), oc.t.hi + fmpq(1, 10 ** k)]
    elif oc.t != tri.INF:
        ts += [oc.t + fmpq(1, 10 ** 6), oc.t - fmpq(1, 10 ** 6)]
    return ts


def _pair_cost(u1, u2, x1, x2) -> fmpq:
    return sum(((a - b) ** 2 for a, b in zip(list(u1[:2]) + list(u2[:2]), list(x1) + list(x2))), fmpq(0))


@checks("hartley-mundy/equation-2.23", _src(S3, "(2.22)-(2.23)"), "text claim", generate=gen_correspondence,
        default_instances=20, expected="proved", proof="hartley_mundy_equation_2_23", float_check=_float_cost)
def check_equation_2_23(inst) -> Outcome:
    """The minimum of (2.22), d(u, x)^2 + d(u', x')^2 subject to x'^T F x = 0, equals the minimum of (2.23), d(u,
    lambda)^2 + d(u', lambda')^2 over corresponding epipolar lines, and is attained at the feet of the perpendiculars
    from u and u' to the optimal pair of lines.

    On the certified optimum: (i) the corrected pair satisfies x2^T F x1 = 0 (exactly at a rational t; at an
    irrational t the polynomial x^2(t)^T F x^1(t) of the feet vanishes identically); (ii) the feet realise the
    line distances (|u - x^|^2 W^2 = W N identically); (iii) no rational feasible pair on a grid of lines, beside
    the optimum, at t = oo, or with x1 = e1 costs less than the certified lower bound."""
    oc = _correction(inst)
    pen, u1, u2 = oc.pencil, oc.u1, oc.u2
    X1 = tri.foot_polynomials(pen.L0, pen.L1, u1)
    X2 = tri.foot_polynomials(pen.M0, pen.M1, u2)
    F = oc.F
    constraint = sum((X2[i] * X1[j] * F[i, j] for i in range(3) for j in range(3)), fmpq_poly([0]))
    ok = constraint.is_zero()
    detail = "" if ok else "the feet do not satisfy the epipolar constraint identically"
    for (X, Y, W), (L0, L1, u) in ((X1, (pen.L0, pen.L1, u1)), (X2, (pen.M0, pen.M1, u2))):
        N, D = tri.line_cost_terms(L0, L1, u)
        dx, dy = fmpq_poly([u[0]]) * W - X, fmpq_poly([u[1]]) * W - Y
        if not (dx * dx + dy * dy - W * N).is_zero():
            ok, detail = False, "the feet do not realise the line distances"
    lo = oc.cost[0]
    worst = None
    for t in _feasible_samples(inst, oc):
        if oc.cost_function.is_pole(t):
            continue
        x1 = tri._foot_exact(pen.line1(t), u1)
        x2 = tri._foot_exact(pen.line2(t), u2)
        h1, h2 = Vector(list(x1) + [1]), Vector(list(x2) + [1])
        if h2.dot(F @ h1) != 0:
            ok, detail = False, f"the feet at t = {t} violate the constraint"
        c = _pair_cost(u1, u2, x1, x2)
        if c < lo:
            ok, detail = False, f"the feasible pair at t = {t} costs {c} < {lo}"
        worst = c if worst is None else min(worst, c)
    e1 = pen.e1
    if e1[2] != 0:
        x1 = e1[:2] / e1[2]
        c = _pair_cost(u1, u2, x1, u2[:2])
        if c < lo:
            ok, detail = False, f"(e1, u2) costs {c} < {lo}"
    return Outcome(ok, detail, {"cost": oc.cost, "t": oc.t_interval, "kind": inst.get("kind"),
                                "best_grid_cost": worst})


# =================================================================================================================
# (2.24), (2.25), (2.26) in the seed's normal form
# =================================================================================================================

def gen_normal_form(src) -> dict:
    """(a, b, c, d, f, f') with ad - bc != 0 (F of rank 2); a = 0, c = 0, f = 0 or f' = 0 in some draws; a
    rational t."""
    while True:
        a, b, c, d = (src.integer(-5, 5) for _ in range(4))
        drop = src.choice(("none", "none", "a", "c", "f"))
        if drop == "a":
            a = 0
        if drop == "c":
            c = 0
        if a * d - b * c != 0:
            break
    f = 0 if drop == "f" else src.choice((1, 2, -1, fmpq(1, 2), 3, 0))
    fp = src.choice((1, -1, 2, fmpq(1, 3), 0))
    return {"abcd": (a, b, c, d), "f": _q(f), "fp": _q(fp), "t": _small_rational(src, 9), "drop": drop}


def _params(inst) -> tuple:
    a, b, c, d = inst["abcd"]
    return a, b, c, d, inst["f"], inst["fp"]


@checks("hartley-mundy/equation-2.24", _src(S3, "(2.24)"), "text claim", generate=gen_normal_form, default_instances=20,
        expected="proved", proof="hartley_mundy_equation_2_24")
def check_equation_2_24(inst) -> Outcome:
    """With u = u' = (0, 0, 1) and epipoles (1, 0, f), (1, 0, f'), F has the special form [[ff'd, -f'c, -f'd], [-fb, a,
    b], [-fd, c, d]]; lambda(t) = (0, t, 1) x (1, 0, f) = (tf, 1, -t), d(u, lambda(t))^2 = t^2 / (1 + (tf)^2),
    lambda'(t) = F (0, t, 1)^T = (-f'(ct+d), at+b, ct+d), and s(t) = t^2/(1 + f^2t^2) + (ct+d)^2/((at+b)^2 +
    f'^2(ct+d)^2).

    A random rank-2 F with the two epipoles is the special form of its (F22, F23, F32, F33); the line through
    (0, t, 1) and the epipole, F (0, t, 1)^T, the squared distances (from the exact feet of the perpendiculars)
    and their sum are the printed ones at the instance's t."""
    a, b, c, d, f, fp = _params(inst)
    src = gen.RandomSource(int(abs(inst["t"].p)) + 7 * int(inst["t"].q))
    e, ep = Vector([1, 0, f]), Vector([1, 0, fp])
    F = F_with_epipoles(src, e, ep)
    ok = F == tri.special_form(F[1, 1], F[1, 2], F[2, 1], F[2, 2], f, fp)
    S = tri.special_form(a, b, c, d, f, fp)
    ok = ok and (S @ e).is_zero() and (S.T @ ep).is_zero()
    t = inst["t"]
    lam = Vector([0, t, 1]).cross(e)
    lam2 = S @ Vector([0, t, 1])
    ok = ok and lam == Vector([t * f, 1, -t]) and lam2 == Vector([-fp * (c * t + d), a * t + b, c * t + d])
    origin = Vector([0, 0, 1])
    d1 = sum((x * x for x in tri._foot_exact(lam, origin)), fmpq(0))
    ok = ok and d1 == t * t / (1 + t * t * f * f)
    s = tri.special_cost(a, b, c, d, f, fp).value(t)
    if lam2[0] ** 2 + lam2[1] ** 2 != 0:
        d2 = sum((x * x for x in tri._foot_exact(lam2, origin)), fmpq(0))
        ok = ok and d2 == (c * t + d) ** 2 / ((a * t + b) ** 2 + fp * fp * (c * t + d) ** 2) and s == d1 + d2
    else:
        ok = ok and s is None  # lambda'(t) is the line at infinity: s = +oo
    return Outcome(ok, "" if ok else "a printed expression of §2:4.3 differs from the geometry",
                   {"s(t)": s, "t": t, "F_random": F})


@checks("hartley-mundy/equation-2.25", _src(S3, "(2.25)"), "text claim", generate=gen_normal_form, default_instances=20,
        expected="proved", proof="hartley_mundy_equation_2_25")
def check_equation_2_25(inst) -> Outcome:
    """s'(t) = 2t/(1 + f^2t^2)^2 - 2(ad - bc)(at + b)(ct + d)/((at + b)^2 + f'^2(ct + d)^2)^2.

    The derivative of (2.24), by the quotient rule on the exact polynomials, equals the printed (2.25) as a
    rational function (numerators cross-multiplied), and at the instance's t."""
    p = _params(inst)
    cost = tri.special_cost(*p)
    (n1, q1), (n2, q2) = tri.special_derivative(*p)
    ok = True
    for N, D, n, q in ((cost.N1, cost.D1, n1, q1), (cost.N2, cost.D2, n2, q2)):
        dn = N.derivative() * D - N * D.derivative()
        ok = ok and (dn * q - n * D * D).is_zero()
    t = inst["t"]
    if q1(t) != 0 and q2(t) != 0:
        num, den = cost.numerator, cost.denominator
        at_t = (num.derivative() * den - num * den.derivative())(t) / den(t) ** 2
        ok = ok and at_t == n1(t) / q1(t) + n2(t) / q2(t)
    return Outcome(ok, "" if ok else "(2.25) differs from the derivative of (2.24)", {"t": t})


@checks("hartley-mundy/equation-2.26", _src(S3, "(2.26)"), "text claim", generate=gen_normal_form, default_instances=20,
        expected="proved", proof="hartley_mundy_equation_2_26", directions={"if": 5, "only_if": 5})
def check_equation_2_26(inst) -> Outcome:
    """The critical points of s are the roots of f(t) = t((at+b)^2 + f'^2(ct+d)^2)^2 - (ad-bc)(1+f^2t^2)^2(at+b)(ct+d)
    (2.26), a polynomial of degree 6 (exactly 6 iff a c f (ad - bc) != 0; when it drops, t = oo is a critical point or a
    pole of s).

    2 f(t) is the numerator of s' over (Q1 Q2)^2 (equal to the critical polynomial computed from (2.24)); its
    degree is 6 iff a c f (ad - bc) != 0 (both directions); when lower, t = oo is listed as critical (or a pole)
    by the exact landscape."""
    a, b, c, d, f, fp = p = _params(inst)
    g = tri.polynomial_2_26(*p)
    cost = tri.special_cost(*p)
    ok = (cost.critical_polynomial() - 2 * g).is_zero()
    generic = a * c * f * (a * d - b * c) != 0
    ok = ok and (g.degree() == 6) == generic
    land = tri.landscape(cost)
    inf = [q for q in land.points if q.is_infinity]
    if not generic:
        ok = ok and bool(inf) and (inf[0].multiplicity > 0 or inf[0].kind == "pole")
    return Outcome(ok, "" if ok else f"degree {g.degree()}, a c f (ad - bc) = {a * c * f * (a * d - b * c)}",
                   {"degree": g.degree(), "coefficients": list(g.coeffs()), "infinity": [q.kind for q in inf]},
                   direction="only_if" if generic else "if")


# =================================================================================================================
# rigid normalisation of the two images
# =================================================================================================================

def _unit_direction(src) -> tuple:
    """A rational unit vector (c, s): ((m^2 - n^2), 2mn) / (m^2 + n^2), random signs and order."""
    while True:
        m, n = src.integer(-4, 4), src.integer(-4, 4)
        if m or n:
            break
    r = m * m + n * n
    c, s = fmpq(m * m - n * n, r), fmpq(2 * m * n, r)
    return (c, s) if src.boolean() else (s, c)


def gen_rigid(src) -> dict:
    """u1, u2 random; e_k = u_k + rho_k (c_k, s_k) with rational unit (c_k, s_k) (or the point at infinity in
    that direction); F random with these epipoles."""
    frame = []
    eps = []
    for _ in range(2):
        u = _point2(src)
        c, s = _unit_direction(src)
        if src.integer(0, 4) == 0:
            e = Vector([c, s, 0])
        else:
            rho = fmpq(src.integer(1, 9), src.choice((1, 2, 3)))
            e = Vector([u[0] + rho * c, u[1] + rho * s, 1])
        frame.append((u, c, s))
        eps.append(e)
    F = F_with_epipoles(src, eps[0], eps[1])
    return {"F": F, "u1": frame[0][0], "u2": frame[1][0], "frames": frame, "e": eps}


def _rigid(u: Vector, c, s) -> Matrix:
    """R(-theta) T(-u): u -> origin, the direction (c, s) -> (1, 0)."""
    R = Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    T = Matrix([[1, 0, -u[0]], [0, 1, -u[1]], [0, 0, 1]])
    return R @ T


def _substitute(N: fmpq_poly, P: fmpq_poly, Q: fmpq_poly) -> fmpq_poly:
    """Q^2 N(P / Q) for N of degree <= 2."""
    c = list(N.coeffs()) + [fmpq(0)] * 3
    return Q * Q * c[0] + P * Q * c[1] + P * P * c[2]


@checks("hartley-mundy/section-2.4.3/rigid-normalisation", _src(S3, "Details of Minimization, paragraph 2"),
        "text claim", generate=gen_rigid, default_instances=15)
def check_rigid_normalisation(inst) -> Outcome:
    """A rigid transformation of each image places u and u' at the origin and the epipoles at (1, 0, f) and (1, 0, f'),
    without changing (2.22); the problem is then the minimisation of (2.24) for the special form.

    With rational rotations (Pythagorean directions from u_k to e_k): T_k u_k = 0, T_k e_k ~ (1, 0, f_k);
    F' = T2^{-T} F T1^{-1} is (a multiple of) the special form; and the cost of the pencil of F (this package's
    parameterisation) equals, term by term, (2.24) composed with the Moebius map t -> tau(t) sending lambda(t) to
    (0, tau, 1) x (1, 0, f): an identity of rational functions, so both have the same minimum and the same
    number of local minima."""
    (u1, c1, s1), (u2, c2, s2) = inst["frames"]
    T1, T2 = _rigid(u1, c1, s1), _rigid(u2, c2, s2)
    F = inst["F"]
    e1, e2 = (T1 @ inst["e"][0]), (T2 @ inst["e"][1])
    ok = (T1 @ u1) == Vector([0, 0, 1]) and (T2 @ u2) == Vector([0, 0, 1]) and e1[1] == 0 and e2[1] == 0
    f, fp = e1[2] / e1[0], e2[2] / e2[0]
    Fp = T2.inverse().T @ F @ T1.inverse()
    ok = ok and Fp == tri.special_form(Fp[1, 1], Fp[1, 2], Fp[2, 1], Fp[2, 2], f, fp)
    a, b, c, d = Fp[1, 1], Fp[1, 2], Fp[2, 1], Fp[2, 2]
    special = tri.special_cost(a, b, c, d, f, fp)
    pen = tri.epipolar_pencil(F)
    general = tri.cost_function(pen, u1, u2)
    # tau(t) = -(T1^{-T} lambda(t))_3 / (T1^{-T} lambda(t))_2 (the special pencil is (tau f, 1, -tau))
    Ti = T1.inverse().T
    l0, l1 = Ti @ pen.L0, Ti @ pen.L1
    P, Q = tri._lin(-l0[2], -l1[2]), tri._lin(l0[1], l1[1])
    for (Ng, Dg), (Ns, Ds) in (((general.N1, general.D1), (special.N1, special.D1)),
                               ((general.N2, general.D2), (special.N2, special.D2))):
        ok = ok and (Ng * _substitute(Ds, P, Q) - Dg * _substitute(Ns, P, Q)).is_zero()
    lg, ls = tri.landscape(general), tri.landscape(special)
    ok = ok and lg.local_minima == ls.local_minima
    return Outcome(ok, "" if ok else "the normalised problem differs from the original",
                   {"f": f, "f_prime": fp, "abcd": [a, b, c, d], "local_minima": lg.local_minima})


