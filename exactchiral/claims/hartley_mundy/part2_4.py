"""Seed 002 (Hartley & Mundy) Part II, §2:4.1-§2:4.3: triangulation, the minimisation criterion (2.21)-(2.23), and
the optimal "Polynomial" method: the pencil of epipolar lines, s(t) (2.24), s'(t) (2.25), the sextic (2.26), the
local minima (Figs. 2.6, 2.7), t = oo, the degenerate configurations, and the method's projective invariance.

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


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _q(x) -> fmpq:
    return x if isinstance(x, fmpq) else fmpq(x)


def _small_rational(src, height: int = 6) -> fmpq:
    return fmpq(src.integer(-height, height), src.choice((1, 1, 2, 3, 4)))


# =================================================================================================================
# generators
# =================================================================================================================

def _point2(src, height: int = 8) -> Vector:
    return Vector([_small_rational(src, height), _small_rational(src, height), 1])


def _epipole(src, kind: str) -> Vector:
    if kind == "finite":
        return _point2(src, 6)
    if kind == "infinity":
        while True:
            v = Vector([src.integer(-4, 4), src.integer(-4, 4), 0])
            if not v.is_zero():
                return v
    return Vector([1, 0, 0])


def F_with_epipoles(src, e1: Vector, e2: Vector) -> Matrix:
    """A random rank-2 F with F e1 = 0 and e2^T F = 0: (e2 x s1)(e1 x r1)^T + (e2 x s2)(e1 x r2)^T."""
    while True:
        r1, r2, s1, s2 = (gen.integer_vector(src, 3, 4) for _ in range(4))
        a, b, c, d = e2.cross(s1), e1.cross(r1), e2.cross(s2), e1.cross(r2)
        F = Matrix([[a[i] * b[j] + c[i] * d[j] for j in range(3)] for i in range(3)])
        if F.rank() == 2:
            return F


def _camera(src) -> Camera:
    return gen.camera(src, 5, det_sign=src.choice((1, -1)))


def _two_cameras(src) -> tuple:
    while True:
        P1, P2 = _camera(src), _camera(src)
        if not fundamental_matrix(P1, P2).is_zero():
            return P1, P2


def _finite_image(P: Camera, X: Vector):
    u = P.matrix @ X
    return None if u[2] == 0 else u / u[2]


def _noise(src) -> fmpq:
    return fmpq(src.integer(-4, 4), 2 ** src.integer(0, 8))


def _on_line(src, l: Vector):
    """A random rational point (x, y, 1) on the finite line l (None for the line at infinity)."""
    if l[0] == 0 and l[1] == 0:
        return None
    if l[1] != 0:
        x = _small_rational(src)
        return Vector([x, -(l[0] * x + l[2]) / l[1], 1])
    y = _small_rational(src)
    return Vector([-l[2] / l[0], y, 1])


CORRESPONDENCE_KINDS = ("cameras-noisy", "cameras-noisy", "cameras-exact", "random", "random", "epipole-infinity",
                        "epipole-(1,0,0)", "at-epipole-1", "at-epipole-2", "both-epipoles", "near-epipole",
                        "perfect-match", "match-at-infinity", "normal-form", "normal-form", "constant")


def gen_correspondence(src, kind: str | None = None) -> dict:
    """One correspondence (F, u1, u2), of the kinds in :data:`CORRESPONDENCE_KINDS` (module docstring)."""
    kind = kind or src.choice(CORRESPONDENCE_KINDS)
    for _ in range(100):
        inst = _draw_correspondence(src, kind)
        if inst is not None:
            inst["kind"] = kind
            return inst
    raise gen.GenerationFailed(f"no correspondence of kind {kind}")


def _draw_correspondence(src, kind: str):
    if kind.startswith("cameras"):
        P1, P2 = _two_cameras(src)
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1])
        u1, u2 = _finite_image(P1, X), _finite_image(P2, X)
        if u1 is None or u2 is None:
            return None
        if kind == "cameras-noisy":
            u1 = u1 + Vector([_noise(src), _noise(src), 0])
            u2 = u2 + Vector([_noise(src), _noise(src), 0])
        return {"F": fundamental_matrix(P1, P2), "u1": u1, "u2": u2, "cameras": [P1, P2]}
    if kind == "normal-form":
        a, b, c, d = (src.integer(-4, 4) for _ in range(4))
        if a * d - b * c == 0:
            return None
        f, fp = src.choice((0, 1, 1, 2, fmpq(1, 2), -1, 3)), src.choice((0, 1, 1, 2, fmpq(1, 3), -2))
        return {"F": tri.special_form(a, b, c, d, f, fp), "u1": Vector([0, 0, 1]), "u2": Vector([0, 0, 1]),
                "normal_form": (a, b, c, d, _q(f), _q(fp))}
    if kind == "constant":
        k = src.choice((1, -2, 3))
        u = _point2(src, 5)
        return {"F": Matrix([[k, 0, 0], [0, k, 0], [0, 0, 0]]), "u1": u, "u2": u}
    k1 = "infinity" if kind == "epipole-infinity" and src.boolean() else (
        "e100" if kind == "epipole-(1,0,0)" else "finite")
    k2 = "infinity" if kind == "epipole-infinity" and (k1 != "infinity" or src.boolean()) else "finite"
    e1, e2 = _epipole(src, k1), _epipole(src, k2)
    F = F_with_epipoles(src, e1, e2)
    u1, u2 = _point2(src), _point2(src)
    if kind in ("at-epipole-1", "both-epipoles", "near-epipole"):
        u1 = e1 / e1[2]
        if kind == "near-epipole":
            h = fmpq(1, 2 ** src.integer(10, 40))
            u1 = u1 + Vector([h * src.integer(-2, 2), h * src.integer(-2, 2), 0])
    if kind in ("at-epipole-2", "both-epipoles"):
        u2 = e2 / e2[2]
    if kind == "perfect-match":
        u2 = _on_line(src, F @ u1)
    if kind == "match-at-infinity":
        pen = tri.epipolar_pencil(F)
        if pen.kind != "slope":
            return None
        u1 = _on_line(src, pen.line1(tri.INF))
        u2 = _on_line(src, pen.line2(tri.INF))
    if u1 is None or u2 is None:
        return None
    return {"F": F, "u1": u1, "u2": u2}


def _correction(inst) -> tri.OptimalCorrection:
    if "_oc" not in inst:
        inst["_oc"] = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
    return inst["_oc"]


def _float_cost(inst) -> FloatOutcome:
    """The float64 Polynomial method (numpy) against the certified minimum, relative 1e-9."""
    oc = _correction(inst)
    fc = tfl.optimal_correction(inst["F"].to_numpy(), [inst["u1"].to_numpy()[:2]], [inst["u2"].to_numpy()[:2]])
    exact = float(oc.cost[0])
    got = float(fc.cost[0])
    agree = abs(got - exact) <= 1e-9 * max(1.0, exact)
    return FloatOutcome(agree, f"float cost {got!r}, certified {exact!r} ({inst.get('kind')})")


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


@checks("hartley-mundy/equation-2.21", _src(S2, "(2.21)"), "text claim",
        "The rays of u (camera P) and u' (camera P') meet in space iff u'^T F u = 0.",
        generate=gen_rays, default_instances=30, directions={"if": 8, "only_if": 8})
def check_equation_2_21(inst) -> Outcome:
    """Left side: the rays {X : P X ~ u} and {X : P' X ~ u'} (the 2-dimensional null spaces of [u]_x P and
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


@checks("hartley-mundy/equation-2.23", _src(S3, "(2.22)-(2.23)"), "text claim",
        "The minimum of (2.22), d(u, x)^2 + d(u', x')^2 subject to x'^T F x = 0, equals the minimum of (2.23), "
        "d(u, lambda)^2 + d(u', lambda')^2 over corresponding epipolar lines, and is attained at the feet of the "
        "perpendiculars from u and u' to the optimal pair of lines.",
        generate=gen_correspondence, default_instances=20, expected="proved", proof="hartley_mundy_equation_2_23",
        float_check=_float_cost)
def check_equation_2_23(inst) -> Outcome:
    """On the certified optimum: (i) the corrected pair satisfies x2^T F x1 = 0 (exactly at a rational t; at an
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


@checks("hartley-mundy/equation-2.24", _src(S3, "(2.24)"), "text claim",
        "With u = u' = (0, 0, 1) and epipoles (1, 0, f), (1, 0, f'), F has the special form "
        "[[ff'd, -f'c, -f'd], [-fb, a, b], [-fd, c, d]]; lambda(t) = (0, t, 1) x (1, 0, f) = (tf, 1, -t), "
        "d(u, lambda(t))^2 = t^2 / (1 + (tf)^2), lambda'(t) = F (0, t, 1)^T = (-f'(ct+d), at+b, ct+d), and "
        "s(t) = t^2/(1 + f^2t^2) + (ct+d)^2/((at+b)^2 + f'^2(ct+d)^2).",
        generate=gen_normal_form, default_instances=20, expected="proved", proof="hartley_mundy_equation_2_24")
def check_equation_2_24(inst) -> Outcome:
    """A random rank-2 F with the two epipoles is the special form of its (F22, F23, F32, F33); the line through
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


@checks("hartley-mundy/equation-2.25", _src(S3, "(2.25)"), "text claim",
        "s'(t) = 2t/(1 + f^2t^2)^2 - 2(ad - bc)(at + b)(ct + d)/((at + b)^2 + f'^2(ct + d)^2)^2.",
        generate=gen_normal_form, default_instances=20, expected="proved", proof="hartley_mundy_equation_2_25")
def check_equation_2_25(inst) -> Outcome:
    """The derivative of (2.24), by the quotient rule on the exact polynomials, equals the printed (2.25) as a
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


@checks("hartley-mundy/equation-2.26", _src(S3, "(2.26)"), "text claim",
        "The critical points of s are the roots of f(t) = t((at+b)^2 + f'^2(ct+d)^2)^2 - (ad-bc)(1+f^2t^2)^2"
        "(at+b)(ct+d) (2.26), a polynomial of degree 6 (exactly 6 iff a c f (ad - bc) != 0; when it drops, t = oo "
        "is a critical point or a pole of s).",
        generate=gen_normal_form, default_instances=20, expected="proved", proof="hartley_mundy_equation_2_26",
        directions={"if": 5, "only_if": 5})
def check_equation_2_26(inst) -> Outcome:
    """2 f(t) is the numerator of s' over (Q1 Q2)^2 (equal to the critical polynomial computed from (2.24)); its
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
        "text claim",
        "A rigid transformation of each image places u and u' at the origin and the epipoles at (1, 0, f) and "
        "(1, 0, f'), without changing (2.22); the problem is then the minimisation of (2.24) for the special form.",
        generate=gen_rigid, default_instances=15)
def check_rigid_normalisation(inst) -> Outcome:
    """With rational rotations (Pythagorean directions from u_k to e_k): T_k u_k = 0, T_k e_k ~ (1, 0, f_k);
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


# =================================================================================================================
# local minima: at most three; Figs. 2.6 and 2.7
# =================================================================================================================

def _count(land) -> tuple:
    return len(land.minima), len(land.maxima)


def _cost_instance(inst) -> tri.CostFunction:
    if "normal_form" in inst:
        return tri.special_cost(*inst["normal_form"])
    return tri.cost_function(tri.epipolar_pencil(inst["F"]), inst["u1"], inst["u2"])


def _three_minima_example() -> dict:
    """A cost with three local minima: the printed structure with (a, b, c, d) = (2, 3, 3, 4), f = f' = 1."""
    p = (2, 3, 3, 4, fmpq(1), fmpq(1))
    return {"F": tri.special_form(*p), "u1": Vector([0, 0, 1]), "u2": Vector([0, 0, 1]), "normal_form": p,
            "witness_of_three": True}


def _landscape_of(inst):
    if "_land" not in inst:
        inst["_land"] = tri.landscape(_cost_instance(inst))
    return inst["_land"]


def _not_constant(inst) -> bool:
    return not _landscape_of(inst).constant


@checks("hartley-mundy/section-2.4.3/at-most-three-minima", _src(S3, "Local Minima, first sentence"),
        "text claim",
        "Since f(t) has degree 6, s(t) has at most 6 real critical points, hence at most three minima (and three "
        "maxima); three minima do occur.",
        generate=gen_correspondence, default_instances=25, examples={"three minima": _three_minima_example},
        hypothesis=_not_constant)
def check_three_minima(inst) -> Outcome:
    """Over the projective line (t = oo included, poles counted as maxima) the number of local minima is <= 3
    and equals the number of maxima (they alternate around the circle); on the example with three minima it is
    exactly 3.  (A constant s, e.g. both points at the epipoles, has no strict extrema: outside the hypothesis.)"""
    land = _landscape_of(inst)
    nmin, nmax = _count(land)
    ok = 1 <= nmin <= 3 and nmin == nmax
    if inst.get("witness_of_three"):
        ok = ok and nmin == 3
    return Outcome(ok, "" if ok else f"{nmin} minima, {nmax} maxima",
                   {"minima": nmin, "maxima": nmax, "kind": inst.get("kind"),
                    "t": [str(p.t) if p.is_infinity else [p.t.lo, p.t.hi] for p in land.minima]})


def _printed_cost(num2: tuple, den2a: tuple) -> tri.CostFunction:
    """t^2/(1 + t^2) + (p t + q)^2 / ((r t + s)^2 + (p t + q)^2) from the printed coefficients."""
    t = fmpq_poly([0, 1])
    n = tri._lin(num2[1], num2[0])
    m = tri._lin(den2a[1], den2a[0])
    return tri.CostFunction(t * t, fmpq_poly([1, 0, 1]), n * n, m * m + n * n)


FIG_2_6 = {"F_printed": Matrix([[3, -4, -3], [-2, 3, 2], [-3, 4, 3]]), "params": (3, 2, 4, 3, fmpq(1), fmpq(1)),
           # s(t) = t^2/(1+t^2) + (4t+3)^2/((3t+2)^2 + (4t+3)^2), as printed
           "s_printed": ((4, 3), (3, 2))}


def _fig26_instance() -> dict:
    return dict(FIG_2_6)


def _fig_2_6_printed(inst) -> Outcome:
    """As printed: the function of Fig. 2.6 has three local minima."""
    land = tri.landscape(tri.special_cost(*inst["params"]))
    n = land.local_minima
    return Outcome(n == 3, f"the printed s(t) has {n} local minima over the projective line", {"local_minima": n})


def _fig_2_6_evidence() -> Outcome:
    """The corrected example (a, b, c, d) = (2, 3, 3, 4), f = f' = 1 has three minima (two of them tied: the
    global minimum is attained twice, proved by the exact comparison)."""
    ex = _three_minima_example()
    land = tri.landscape(tri.special_cost(*ex["normal_form"]))
    gm = tri.global_minimum(land)
    ok = land.local_minima == 3 and len(gm.minimizers) == 2
    return Outcome(ok, "(a, b, c, d) = (2, 3, 3, 4) gives 3 minima, the global one attained twice" if ok else
                   "the corrected example does not have three minima",
                   {"local_minima": land.local_minima, "global_minimizers": len(gm.minimizers),
                    "minimum_cost": gm.cost})


@checks("hartley-mundy/figure-2.6", _src(S3, "Fig. 2.6 and the text before it"), "figure",
        "With f = f' = 1 and F = [[3, -4, -3], [-2, 3, 2], [-3, 4, 3]], s(t) = t^2/(1+t^2) + (4t+3)^2/((3t+2)^2 + "
        "(4t+3)^2) has exactly two local minima over the projective line (at t ~ -0.7488, the global minimum "
        "s ~ 0.35964, and at t ~ 0.03263, s ~ 0.69115), not three.",
        examples={"printed": _fig26_instance},
        erratum=Erratum(
            printed="Setting f = f' = 1 and F = [[3, -4, -3], [-2, 3, 2], [-3, 4, 3]] gives a function s(t) = t^2/(1+t^2)"
                    " + (4t+3)^2/((3t+2)^2 + (4t+3)^2) with graph as shown in Fig 2.6. The three minima are clearly "
                    "shown. (Figure 2.6: Example of a cost function with three minima.)",
            corrected="This s(t) has two local minima (t ~ -0.74885, s ~ 0.35964; t ~ 0.032634, s ~ 0.69115) and two "
                      "maxima; t = oo is not critical.  Three minima occur, e.g., for (a, b, c, d) = (2, 3, 3, 4), "
                      "F = [[4, -3, -4], [-3, 2, 3], [-4, 3, 4]], f = f' = 1: minima at t = -2 (s = 8/5) and at two "
                      "irrational t with the same cost s ~ 0.63962.",
            errata_id="E81 seed 002 §2:4.3 Fig. 2.6", kind="error",
            printed_check=_fig_2_6_printed, witness=_fig26_instance, evidence=_fig_2_6_evidence))
def check_figure_2_6(inst) -> Outcome:
    """The printed F is the special form of (a, b, c, d) = (3, 2, 4, 3) with f = f' = 1 and the printed s(t) is
    its (2.24); the exact landscape has two minima, two maxima, oo not critical, the global minimum at the left
    minimum."""
    p = inst["params"]
    ok = inst["F_printed"] == tri.special_form(*p)
    cost = tri.special_cost(*p)
    pc = _printed_cost(*inst["s_printed"])
    ok = ok and (cost.N1, cost.D1, cost.N2, cost.D2) == (pc.N1, pc.D1, pc.N2, pc.D2)
    land = tri.landscape(cost)
    gm = tri.global_minimum(land)
    ok = ok and land.local_minima == 2 and len(land.maxima) == 2 and not any(q.is_infinity for q in land.points)
    ok = ok and gm.t is land.minima[0].t and len(gm.minimizers) == 1
    return Outcome(ok, "" if ok else "Fig. 2.6's function is not as corrected",
                   {"kinds": [q.kind for q in land.points], "t": [float(q.t) for q in land.points],
                    "minimum": gm.cost})


FIG_2_7 = {"F_printed": Matrix([[0, -1, 0], [1, 2, -1], [0, 1, 0]]), "params": (2, -1, 1, 0, fmpq(1), fmpq(1)),
           # s(t) = t^2/(t^2 + 1) + t^2/(t^2 + (2t - 1)^2), as printed
           "s_printed": ((1, 0), (2, -1))}


@checks("hartley-mundy/figure-2.7", _src(S3, "Fig. 2.7 and the text before it"), "figure",
        "With f = f' = 1 and F = [[0, -1, 0], [1, 2, -1], [0, 1, 0]], s(t) = t^2/(t^2+1) + t^2/(t^2 + (2t-1)^2); "
        "u'^T F u = 0 (a perfect match); s has the absolute minimum at t = 0 and a second local minimum at t = 1, "
        "so two minima.",
        examples={"printed": lambda: dict(FIG_2_7)})
def check_figure_2_7(inst) -> Outcome:
    """The printed F is the special form of (2, -1, 1, 0), f = f' = 1; the printed s(t) is its (2.24); u = u' = 0
    satisfy u'^T F u = F_33 = 0; exactly two local minima, at the rational roots t = 0 (s = 0, the global
    minimum) and t = 1 (s = 1)."""
    p = inst["params"]
    ok = inst["F_printed"] == tri.special_form(*p)
    cost = tri.special_cost(*p)
    pc = _printed_cost(*inst["s_printed"])
    ok = ok and (cost.N1, cost.D1, cost.N2, cost.D2) == (pc.N1, pc.D1, pc.N2, pc.D2)
    o = Vector([0, 0, 1])
    ok = ok and o.dot(inst["F_printed"] @ o) == 0
    land = tri.landscape(cost)
    mins = land.minima
    ok = ok and len(mins) == 2 and all(not m.is_infinity and m.t.is_rational for m in mins)
    if ok:
        ok = [m.t.value for m in mins] == [0, 1] and cost.value(0) == 0 and cost.value(1) == 1
        gm = tri.global_minimum(land)
        ok = ok and len(gm.minimizers) == 1 and gm.t.value == 0
    return Outcome(ok, "" if ok else "Fig. 2.7's function is not as printed",
                   {"minima_t": [m.t.value if not m.is_infinity and m.t.is_rational else str(m.t) for m in mins]})


# --- the danger of iterative minimisation ----------------------------------------------------------------------

def gen_trap(src) -> dict:
    kind = src.choice(("normal-form", "normal-form", "perfect-match", "cameras-exact", "random", "cameras-noisy"))
    return gen_correspondence(src, kind)


def _trap(inst):
    """(cost, landscape, global minimum, a finite non-global local minimum, its two neighbours) or None."""
    if "_trap" not in inst:
        inst["_trap"] = _find_trap(inst)
    return inst["_trap"]


def _find_trap(inst):
    cost = _cost_instance(inst)
    land = tri.landscape(cost)
    if land.constant or land.local_minima < 2:
        return None
    gm = tri.global_minimum(land)
    glob = {id(m) for m in gm.minimizers}
    pts = land.points
    for k, p in enumerate(pts):
        if p.kind != "min" or p.is_infinity or id(p) in glob:
            continue
        left, right = pts[k - 1], pts[(k + 1) % len(pts)]
        return cost, land, gm, p, left, right
    return None


def _trap_hypothesis(inst) -> bool:
    return _trap(inst) is not None


def _max_cost(cost, q, bits=128):
    if q.kind == "pole":
        return None
    if q.is_infinity:
        return cost.value(tri.INF)
    return enclose(cost.numerator, cost.denominator, q.t, bits)[0]


def _start_point(inst) -> tuple:
    """A rational t0 beside the local minimum, inside its basin: between the minimum and its right neighbour
    (left when the right one is oo or a wrap-around), with s(t0) below both neighbouring maxima."""
    cost, land, gm, p, left, right = _trap(inst)
    r = p.t
    lows = [v for v in (_max_cost(cost, left), _max_cost(cost, right)) if v is not None]
    bound = min(lows) if lows else None
    # to the right of the minimum: up to the next finite critical point, or (none: oo or wrap-around) any gap
    gap = right.t.lo - r.hi if not right.is_infinity and right.t.lo > r.hi else fmpq(1)
    for k in range(6, 200):  # 1/64 of the way to the next critical point, or nearer
        t0 = r.hi + gap / 2 ** k
        v = cost.value(t0)
        if v is not None and (bound is None or v < bound):
            return t0, v, bound, cost, land, gm, p
    raise RuntimeError("no start point found in the basin")


@checks("hartley-mundy/section-2.4.3/local-minimum-trap", _src(S3, "Local Minima, last paragraph"), "text claim",
        "An algorithm that minimises (2.22) (equivalently (2.23)) by an iterative search from an arbitrary initial "
        "point is in danger of finding a local minimum, even in the case of perfect point matches.",
        generate=gen_trap, default_instances=12, hypothesis=_trap_hypothesis,
        examples={"figure 2.7": lambda: {"F": FIG_2_7["F_printed"], "u1": Vector([0, 0, 1]),
                                         "u2": Vector([0, 0, 1]), "normal_form": FIG_2_7["params"]}},
        float_check=lambda inst: float_trap(inst))
def check_local_minimum_trap(inst) -> Outcome:
    """For a local minimum that is not global, a rational start t0 is constructed with s(t0) below both
    neighbouring maxima (poles count as +oo) and no critical point between t0 and the minimum: the component of
    {s <= s(t0)} containing t0 then holds only that minimum, so a descent from t0 ends there, at a cost strictly
    above the global minimum (exact)."""
    t0, v, bound, cost, land, gm, p = _start_point(inst)
    lo_min = enclose(cost.numerator, cost.denominator, p.t, 128)[0]
    ok = lo_min > gm.cost[1] and (bound is None or v < bound)
    between = [q for q in land.points if not q.is_infinity and q is not p
               and min(t0, p.t.lo) <= q.t.hi and q.t.lo <= max(t0, p.t.hi)]
    ok = ok and not between
    return Outcome(ok, "" if ok else "the start point is not in the local minimum's basin",
                   {"t0": t0, "s_t0": v, "local_min_t": [p.t.lo, p.t.hi], "global_min": gm.cost,
                    "perfect_match": gm.cost == (0, 0), "kind": inst.get("kind")})


def float_trap(inst):
    """scipy.optimize.least_squares on the two signed distances, started at t0: it converges to the local
    minimum (agree) rather than to the global one."""
    if _trap(inst) is None:
        return None
    opt = optional_module("scipy.optimize")
    if opt is None:
        return FloatOutcome.skipped_for("scipy")
    import numpy as np

    t0, v, bound, cost, land, gm, p = _start_point(inst)
    def coeffs(P):
        return np.array([float(c) for c in P.coeffs()] + [0.0] * 3)[:3]

    def linear(N):  # N = (n0 + n1 t)^2
        n1 = np.sqrt(N[2])
        return (N[1] / (2 * n1), n1) if n1 > 0 else (np.sqrt(N[0]), 0.0)

    terms = [(linear(coeffs(N)), coeffs(D)) for N, D in ((cost.N1, cost.D1), (cost.N2, cost.D2))]

    def residuals(x):
        t = x[0]
        return np.array([(n0 + n1 * t) / np.sqrt(D[0] + D[1] * t + D[2] * t * t) for (n0, n1), D in terms])

    res = opt.least_squares(residuals, x0=[float(t0)], method="trf", xtol=1e-14, ftol=1e-14, gtol=1e-14)
    tf = float(res.x[0])
    target = float(p.t)
    agree = abs(tf - target) <= 1e-5 * max(1.0, abs(target))  # a flat minimum: t is found to ~sqrt(eps)
    return FloatOutcome(agree, f"least_squares from t0 = {float(t0)!r} ended at {tf!r}; local minimum {target!r}, "
                               f"global minimum cost {float(gm.cost[0])!r}")


# =================================================================================================================
# t = oo
# =================================================================================================================

def _printed_line_at_infinity(inst) -> Outcome:
    """As printed: t = oo corresponds to the epipolar line -f u = 1, i.e. the line vector (-f, 0, -1)."""
    a, b, c, d, f, fp = _params(inst)
    printed = Vector([-f, 0, -1])
    lam_inf = Vector([f, 0, -1])
    e = Vector([1, 0, f])
    ok = projectively_equal(printed, lam_inf)
    return Outcome(ok, f"-f u = 1 is (-f, 0, -1); lambda(oo) = (f, 0, -1); the printed line "
                       f"{'passes' if printed.dot(e) == 0 else 'does not pass'} through the epipole (1, 0, f) "
                       f"(f = {f})", {"printed_line": printed, "lambda_infinity": lam_inf, "through_epipole":
                                      printed.dot(e) == 0})


def _has_f(inst) -> bool:
    return inst["f"] != 0


@checks("hartley-mundy/section-2.4.3/t-infinity", _src(S3, "after (2.26)"), "text claim",
        "One must also check s at t = oo, which corresponds to the epipolar line f u = 1 of the first image "
        "(lambda(t)/t -> (f, 0, -1)); its partner is (-f'c, a, c) and s(oo) = 1/f^2 + c^2/(a^2 + f'^2 c^2).",
        generate=gen_normal_form, default_instances=15, hypothesis=_has_f,
        erratum=Erratum(printed="One should also check the asymptotic value of s(t) as t -> oo to see if the minimum "
                                "distance occurs when t = oo, corresponding to an epipolar line -fu = 1 in the first "
                                "image.",
                        corrected="... corresponding to the epipolar line f u = 1 (the line through the epipole "
                                  "(1/f, 0) parallel to the v axis), the limit of lambda(t) = (tf, 1, -t).",
                        errata_id="E80 seed 002 §2:4.3", kind="typo",
                        printed_check=_printed_line_at_infinity,
                        witness=lambda: {"abcd": (3, 2, 4, 3), "f": fmpq(1), "fp": fmpq(1), "t": fmpq(0)}))
def check_t_infinity(inst) -> Outcome:
    """lambda(t) = t (f, 0, -1) + (0, 1, 0), so lambda(oo) = (f, 0, -1), through (1, 0, f); F (0, 1, 0)^T =
    (-f'c, a, c) = lambda'(oo); s(oo) (the limit of (2.24)) equals the printed asymptote and the cost of that pair
    of lines computed geometrically (feet of the perpendiculars from the origin)."""
    a, b, c, d, f, fp = p = _params(inst)
    e = Vector([1, 0, f])
    # lambda(t) = (0, t, 1) x e = (0, 0, 1) x e + t (0, 1, 0) x e: its direction as t -> oo is (0, 1, 0) x e
    lam_inf = Vector([0, 1, 0]).cross(e)
    ok = Vector([0, 0, 1]).cross(e) + lam_inf * 7 == Vector([0, 7, 1]).cross(e)
    ok = ok and lam_inf == Vector([f, 0, -1]) and lam_inf.dot(e) == 0
    S = tri.special_form(*p)
    lam2 = S @ Vector([0, 1, 0])
    ok = ok and lam2 == Vector([-fp * c, a, c])
    v = tri.special_cost(*p).value(tri.INF)
    ok = ok and v == tri.special_cost_at_infinity(*p)
    if lam2[0] ** 2 + lam2[1] ** 2 != 0:
        o = Vector([0, 0, 1])
        geo = sum((x * x for x in tri._foot_exact(lam_inf, o)), fmpq(0)) + \
            sum((x * x for x in tri._foot_exact(lam2, o)), fmpq(0))
        ok = ok and v == geo
    else:
        ok = ok and v is None
    return Outcome(ok, "" if ok else "t = oo is not as corrected", {"s_infinity": v, "lambda_infinity": lam_inf})


# =================================================================================================================
# the Polynomial method finds the global minimum
# =================================================================================================================

def _all_candidates(cost, land) -> list:
    """Enclosures of s at every real root of g that is not a pole, and at oo when finite."""
    out = []
    for q in land.points:
        if q.kind == "pole":
            continue
        if q.is_infinity:
            v = cost.value(tri.INF)
            out.append((v, v))
        else:
            out.append(enclose(cost.numerator, cost.denominator, q.t, 128))
    return out


def float_opencv(inst):
    """OpenCV ``correctMatches`` (the same method in floating point): its cost, read exactly, within 1e-9 relative
    of the certified minimum."""
    if optional_module("cv2") is None:
        return FloatOutcome.skipped_for("cv2")
    oc = _correction(inst)
    u1, u2 = inst["u1"].to_numpy()[:2], inst["u2"].to_numpy()[:2]
    try:
        c1, c2 = tfl.opencv_correct_matches(inst["F"].to_numpy(), [u1], [u2])
    except Exception as exc:  # cv2.error: OpenCV's solvePoly refuses a sextic whose leading coefficient is ~0
        return FloatOutcome(False, f"OpenCV raised {type(exc).__name__}: {str(exc).strip().splitlines()[-1]} "
                                   f"({inst.get('kind')})")
    from ...numbers import to_rational

    import numpy as np

    if not (np.all(np.isfinite(c1)) and np.all(np.isfinite(c2))):
        return FloatOutcome(False, f"OpenCV returned non-finite points ({inst.get('kind')})")
    got = sum(((to_rational(float(a)) - to_rational(float(b))) ** 2
               for a, b in zip(list(c1[0]) + list(c2[0]), list(u1) + list(u2))), fmpq(0))
    lo = oc.cost[0]
    agree = got - lo <= fmpq(1, 10 ** 9) * max(lo, fmpq(1, 10 ** 12))
    return FloatOutcome(bool(agree), f"OpenCV cost {float(got)!r}, certified {float(lo)!r} ({inst.get('kind')})")


@checks("hartley-mundy/section-2.4.3/polynomial-method", _src(S3, "after (2.26)"), "algorithm",
        "The absolute minimum of s(t) is found by evaluating s at the real roots of (2.26) and at t = oo; "
        "equivalently (more simply) at the real part of every root, real or complex, and at t = oo.",
        generate=gen_correspondence, default_instances=20, float_check=float_opencv)
def check_polynomial_method(inst) -> Outcome:
    """The certified global minimum (from the classified local minima only) is the least of the enclosures of s
    at all real roots of g and at oo; s at the real part of each complex root (Arb enclosure) is not below it;
    s on a rational grid (and at oo) is not below it; and the global minimum is attained at a local minimum."""
    from flint import fmpz_poly

    from ...estimation.real_roots import _horner_arb, working_precision

    oc = _correction(inst)
    if oc.landscape.constant:
        v = oc.cost_function.value(0)
        ok = oc.cost == (v, v) and all(oc.cost_function.value(fmpq(k, 3)) in (v, None) for k in range(-9, 10))
        return Outcome(ok, "", {"constant": v, "kind": inst.get("kind")})
    cost, land = oc.cost_function, oc.landscape
    cands = _all_candidates(cost, land)
    lo, hi = oc.cost
    ok = min(c[0] for c in cands) <= hi and all(c[1] >= lo for c in cands)
    gi = fmpz_poly(land.g.numer())
    num, den = cost.numerator, cost.denominator
    with working_precision(128):
        for z, _ in gi.complex_roots():
            d = _horner_arb(den, z.real)
            if d.contains(0):
                continue
            ok = ok and not (_horner_arb(num, z.real) / d < lo)
    for k in range(-40, 41):
        v = cost.value(fmpq(k, 5))
        ok = ok and (v is None or v >= lo)
    vinf = cost.value(tri.INF)
    ok = ok and (vinf is None or vinf >= lo)
    ok = ok and all(m.kind == "min" for m in oc.minimum.minimizers)
    return Outcome(ok, "" if ok else "a candidate is below the certified minimum",
                   {"cost": oc.cost, "candidates": len(cands), "kind": inst.get("kind")})


# =================================================================================================================
# degenerate configurations: image points at the epipoles
# =================================================================================================================

def gen_degenerate(src) -> dict:
    while True:
        P1, P2 = _two_cameras(src)
        e1, e2 = P1.matrix @ P2.cramer_center, P2.matrix @ P1.cramer_center
        if e1[2] == 0 or e2[2] == 0:
            continue
        X = Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [1])
        a, b = _finite_image(P1, X), _finite_image(P2, X)
        if a is None or b is None:
            continue
        mode = src.choice(("both", "first", "second"))
        u1 = e1 / e1[2] if mode in ("both", "first") else a
        u2 = e2 / e2[2] if mode in ("both", "second") else b
        if mode != "both" and (u1 == e1 / e1[2]) and (u2 == e2 / e2[2]):
            continue
        return {"P1": P1, "P2": P2, "u1": u1, "u2": u2, "mode": mode}


@checks("hartley-mundy/section-2.4.3/degenerate-epipoles", _src(S3, "Details of Minimization, first paragraph"),
        "text claim",
        "If both image points are the epipoles, the space point lies on the line joining the camera centres and "
        "cannot be determined; if only one is at an epipole, the space point is the other camera centre.",
        generate=gen_degenerate, default_instances=15)
def check_degenerate_epipoles(inst) -> Outcome:
    """The points X with P X ~ u and P' X ~ u' (X may be a centre, where P X = 0) are the null space of
    [[u]_x P; [u']_x P']: for both at the epipoles it is the span of the two Cramer centres (the baseline); for u
    at the epipole of image 1 it is spanned by the centre of the second camera (and conversely).  The certified
    optimum then has cost 0, and the triangulated point is that centre (or undetermined)."""
    P1, P2, u1, u2, mode = inst["P1"], inst["P2"], inst["u1"], inst["u2"], inst["mode"]
    A = Matrix(_ray_system(P1, u1).rows() + _ray_system(P2, u2).rows())
    ns = A.nullspace()
    c1, c2 = P1.cramer_center, P2.cramer_center
    if mode == "both":
        ok = len(ns) == 2 and Matrix.from_rows(ns + [c1]).rank() == 2 and Matrix.from_rows(ns + [c2]).rank() == 2
    else:
        other = c2 if mode == "first" else c1
        ok = len(ns) == 1 and projectively_equal(ns[0], other)
    F = fundamental_matrix(P1, P2)
    oc = tri.optimal_correction(F, u1, u2)
    ok = ok and oc.cost == (0, 0)
    tp = tri.triangulated_point(P1, P2, oc)
    if mode == "both":
        ok = ok and tp.point is None and oc.degenerate == "both points at the epipoles"
    else:
        other = c2 if mode == "first" else c1
        ok = ok and tp.exact and projectively_equal(Vector([x for x, _ in tp.point]), other)
        own = 1 if mode == "first" else 0  # the camera whose centre the point is: its chirality is undefined
        ok = ok and tp.in_front[own] is None
    return Outcome(ok, "" if ok else f"degenerate configuration '{mode}' not as stated",
                   {"mode": mode, "null_space_dimension": len(ns), "degenerate": oc.degenerate})


# =================================================================================================================
# §2:4.1 transformational invariance of the Polynomial method
# =================================================================================================================

def gen_invariance(src) -> dict:
    inst = gen_correspondence(src, src.choice(("cameras-noisy", "cameras-exact")))
    inst["H"] = gen.homography(src, height=4, det_sign=src.choice((1, -1)))
    return inst


@checks("hartley-mundy/section-2.4.1/polynomial-method-invariant", _src("§2:4.1, §2:4 intro",
                                                                       "transformational invariance"),
        "text claim",
        "The Polynomial method is invariant under projective transformations: tau(u, u', P, P') = "
        "H^{-1} tau(u, u', P H^{-1}, P' H^{-1}), so it is equally valid for affine and projective reconstruction.",
        generate=gen_invariance, default_instances=12)
def check_invariance(inst) -> Outcome:
    """F(P H^{-1}, P' H^{-1}) is a multiple of F(P, P'), so the pencil and s(t) are the same and so is the
    optimum t; the triangulation polynomials satisfy X_H(t) ~ H X(t) identically (every 2x2 minor of
    [X_H(t), H X(t)] is the zero polynomial), so the triangulated points correspond for every t, the optimum
    included (exact)."""
    (P1, P2), H = inst["cameras"], inst["H"]
    Q1, Q2 = P1.transformed(H), P2.transformed(H)
    F, FH = fundamental_matrix(P1, P2), fundamental_matrix(Q1, Q2)
    ok = projectively_equal(F.entries(), FH.entries())
    pen, penH = tri.epipolar_pencil(F), tri.epipolar_pencil(FH)
    u1, u2 = tri.image_point(inst["u1"]), tri.image_point(inst["u2"])
    c, cH = tri.cost_function(pen, u1, u2), tri.cost_function(penH, u1, u2)
    ok = ok and (c.N1 * cH.D1 - c.D1 * cH.N1).is_zero() and (c.N2 * cH.D2 - c.D2 * cH.N2).is_zero()
    X = tri.triangulation_polynomials(P1, P2, pen, u1, u2)
    XH = tri.triangulation_polynomials(Q1, Q2, penH, u1, u2)
    HX = [sum((X[j] * H[i, j] for j in range(4)), fmpq_poly([0])) for i in range(4)]
    ok = ok and all((XH[i] * HX[j] - XH[j] * HX[i]).is_zero() for i in range(4) for j in range(i + 1, 4))
    ok = ok and any(not p.is_zero() for p in X)
    oc = _correction(inst)
    tp = tri.triangulated_point(P1, P2, oc)
    return Outcome(ok, "" if ok else "the Polynomial method is not invariant on this instance",
                   {"t": oc.t_interval, "cost": oc.cost, "point_exact": tp.exact})


__all__ = ["gen_correspondence", "CORRESPONDENCE_KINDS", "F_with_epipoles", "gen_rays", "gen_normal_form",
           "gen_rigid", "gen_trap", "gen_degenerate", "gen_invariance"]
