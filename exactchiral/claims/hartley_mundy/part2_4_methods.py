"""Seed 002 (Hartley & Mundy) §2:4.4 and §2:4.8: the other triangulation methods -- the linear equations (2.27),
Linear-LS, Linear-Eigen, Iterative-LS, Iterative-Eigen, Mid-point, Poly-Abs -- and which of them is invariant
under which transformations.

Every invariance verdict is exact (:mod:`exactchiral.estimation.triangulation_invariance`): rational answers
compared projectively, Linear-Eigen over Q(lambda), Poly and Poly-Abs by polynomial identities in the pencil
parameter; only Iterative-Eigen (algebraic iterates of growing degree) is judged in float64, with a margin.
Instances (:mod:`._triangulation_instances`): random integer cameras (det G of both signs), a random point, its
images with rational noise (u2^T F u1 != 0 where a claim is about noisy data), random exact homographies of each
class.

Text extraction: the display (2.27) is lost ("Eliminating w using the third equation, we arrive at" is followed
by nothing); the surrounding text fixes it as u p_3^T x - p_1^T x = 0, v p_3^T x - p_2^T x = 0.  "smallest
eigenvector" is the eigenvector of the smallest eigenvalue.  The sentence "Thus, in general the point x solving the
original problem." is truncated.  The second weight is printed w' = p_3^T x; the next paragraph has the evident
p'_3.  "s_2'(t) = = ..." has a doubled "=".  §2:4.8 says Iterative-LS is "similar in performance and properties to
Linear-Eigen" in a list that otherwise pairs it with Iterative-Eigen (left as printed; no claim rests on it).

Errata: Poly-Abs as printed evaluates s_2 only at the roots of the degree-8 polynomial (E130).
"""

from __future__ import annotations

import numpy as np
from flint import arb, fmpq

from ... import generate as gen
from ...errors import CameraError
from ...estimation import triangulation as tri
from ...estimation import triangulation_abs as tabs
from ...estimation import triangulation_invariance as ti
from ...estimation import triangulation_methods as tm
from ...estimation import triangulation_methods_float as tmf
from ...estimation.real_roots import working_precision
from ...numbers import Matrix, Vector, projectively_equal
from ..base import Erratum, FloatOutcome, Outcome, Source, checks
from .._shapes import Parts, checks_under, iff
from . import _triangulation_instances as ins

S4 = "§2:4.4"


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


# =================================================================================================================
# (2.27)
# =================================================================================================================

def gen_2_27(src) -> dict:
    inst = ins.two_views(src, noisy=False)
    inst["true"] = src.boolean()
    inst["x"] = inst["X"] * fmpq(src.choice((1, -2, 3))) if inst["true"] else \
        Vector(list(gen.integer_vector(src, 3, 6, nonzero=False)) + [src.choice((0, 1, 2))])
    if inst["x"].is_zero():
        inst["x"] = Vector([1, 0, 0, 0])
    inst["H"] = ins.homography(src, "projective")
    return inst


@checks("hartley-mundy/equation-2.27", _src(S4, "(2.27), Linear Triangulation"), "text claim", generate=gen_2_27,
        default_instances=16, directions={"if": 4, "only_if": 4})
def check_2_27(inst) -> Outcome:
    """Writing u = w (u, v, 1)^T = P x and eliminating w = p_3^T x gives u p_3^T x - p_1^T x = 0 and v p_3^T x - p_2^T x
    = 0; with the same for P', u' this is A x = 0 for a 4 x 4 matrix A, and x solves it iff P x ~ u and P' x ~ u' (or P
    x = 0, P' x = 0).  Under P -> P H^{-1} the matrix becomes A H^{-1}.

    Exact: A x = 0 iff (P x = 0 or P x ~ u) and (P' x = 0 or P' x ~ u') (the right side computed from the
    images, not from A); and A(P H^{-1}, P' H^{-1}) = A H^{-1} entry by entry."""
    P1, P2, u1, u2, x, H = (inst[k] for k in ("P1", "P2", "u1", "u2", "x", "H"))
    A = tm.linear_equations(P1, P2, u1, u2)
    left = (A @ x).is_zero()

    def sees(P, u):
        y = P.matrix @ x
        return y.is_zero() or projectively_equal(y, u)
    right = sees(P1, u1) and sees(P2, u2)
    out = iff(left, right, "A x = 0 vs the two projections", {"true_point": inst["true"]})
    Q1, Q2 = P1.transformed(H), P2.transformed(H)
    same = tm.linear_equations(Q1, Q2, u1, u2) == A @ H.inverse()
    if not same:
        return Outcome(False, "A(P H^-1, P' H^-1) != A H^-1", out.evidence, direction=out.direction)
    return out


# =================================================================================================================
# noise-free data: every method returns the true point
# =================================================================================================================

def _exact_points(inst) -> dict:
    P1, P2, u1, u2 = inst["P1"], inst["P2"], inst["u1"], inst["u2"]
    out = {"Linear-LS": tm.linear_ls(P1, P2, u1, u2) if inst["X"][3] != 0 else None,
           "Linear-Eigen": tm.linear_eigen(P1, P2, u1, u2).rational_vector,
           "Iterative-LS": tm.iterative_ls(P1, P2, u1, u2, 2).point if inst["X"][3] != 0 else None,
           "Mid-point": tm.mid_point(P1, P2, u1, u2) if inst["X"][3] != 0 else None}
    oc = tri.optimal_correction(inst["F"], u1, u2)
    tp = tri.triangulated_point(P1, P2, oc)
    out["Poly"] = Vector([lo for lo, hi in tp.point]) if tp.exact and tp.point else None
    m = tabs.abs_minimum_for(inst["F"], u1, u2)
    out["Poly-Abs (cost 0)"] = m.value.is_zero()
    return out


def gen_noise_free(src) -> dict:
    return ins.two_views(src, noisy=False, at_infinity=src.integer(0, 3) == 0)


def float_noise_free(inst) -> FloatOutcome:
    """The float mirror of every method returns the true point to 1e-8 (relative, projectively)."""
    P1, P2 = inst["P1"].to_numpy(), inst["P2"].to_numpy()
    p1, p2 = np.array([ins.floats(inst["u1"])]), np.array([ins.floats(inst["u2"])])
    X = inst["X"].to_numpy()
    X = X / np.linalg.norm(X)
    worst = {}
    for name, fn in tmf.METHODS.items():
        if inst["X"][3] == 0 and name in ("Linear-LS", "Iterative-LS", "Mid-point"):
            continue
        Y = fn(P1, P2, p1, p2)[0]
        Y = Y / np.linalg.norm(Y)
        worst[name] = float(min(np.linalg.norm(X - Y), np.linalg.norm(X + Y)))
    bad = {k: v for k, v in worst.items() if not v < 1e-8}
    return FloatOutcome(not bad, f"float methods off the true point: {bad}" if bad else
                        f"all float methods within {max(worst.values()):.1e}")


@checks("hartley-mundy/section-2.4/noise-free", _src("§2:4", "introduction"), "text claim", generate=gen_noise_free,
        default_instances=5, float_check=float_noise_free)
def check_noise_free(inst) -> Outcome:
    """In the absence of noise, triangulation is trivial: the two rays meet, and every method (Linear-LS, Linear-Eigen,
    Iterative-LS, Mid-point, Poly, Poly-Abs; Iterative-Eigen in float) returns the true point (Linear-LS, Iterative-LS
    and Mid-point only when it is finite: they write x = (x, y, z, 1)).

    Exact answers compared with the true X projectively; Poly's certified minimum is 0 with the triangulated
    point exactly X; Poly-Abs's certified minimum is 0."""
    pts = _exact_points(inst)
    p = Parts({"at_infinity": inst["X"][3] == 0})
    for name, x in pts.items():
        if name.startswith("Poly-Abs"):
            p.add(name, x)
        elif x is not None:
            p.add(name, projectively_equal(x, inst["X"]))
        elif name in ("Poly", "Linear-Eigen"):
            p.add(name + " returned no exact point", False)
    return p.outcome()


# =================================================================================================================
# Linear-LS and Linear-Eigen
# =================================================================================================================

def _verdicts(inst, methods) -> dict:
    return {m: ti.invariance_verdict(m, inst["P1"], inst["P2"], inst["u1"], inst["u2"], inst["H"])
            for m in methods}


def _verdict_outcome(inst, expected: dict) -> Outcome:
    vs = _verdicts(inst, expected)
    p = Parts({"class": inst["class"], "verdicts": {m: {"invariant": v.invariant, "exact": v.exact, "how": v.how}
                                                    for m, v in vs.items()}})
    for m, want in expected.items():
        p.add(f"{m} on a {inst['class']} H: invariant={vs[m].invariant} ({vs[m].how})", vs[m].invariant is want)
    return p.outcome()


def gen_affine(src) -> dict:
    return ins.with_homography(src, "affine")


def gen_affine_rotation(src) -> dict:
    inst = gen_affine(src)
    R = gen.rotation(src, 3)
    inst["O"] = Matrix([list(R.row(i) * 3) + [0] for i in range(3)] + [[0, 0, 0, 3]])
    return inst


def gen_projective(src) -> dict:
    return ins.with_homography(src, "projective")


@checks("hartley-mundy/section-2.4.4/linear-ls-affine-invariant", _src(S4, "Linear-LS, Discussion"), "text claim",
        generate=gen_affine, default_instances=10)
def check_linear_ls_affine(inst) -> Outcome:
    """Linear-LS is affine-invariant: for an affine H, x = (x, y, z, 1) and H x = (x', y', z', 1) give the same error
    ||A x|| = ||(A H^{-1})(H x)||, so the minimisers correspond.

    Exact: Linear-LS in the frame (P H^{-1}, P' H^{-1}) returns exactly H x (rational vectors)."""
    return _verdict_outcome(inst, {"Linear-LS": True})


@checks_under("hartley-mundy/section-2.4.4/linear-not-projective-invariant", _src(S4, "Linear-LS, Discussion"),
              "text claim", hypothesis=ins.noisy, generate=gen_projective, default_instances=8)
def check_linear_not_projective(inst) -> Outcome:
    """Neither linear method is projective-invariant: for noisy data and a projective H, neither ||x|| = 1
    (Linear-Eigen) nor x = (x, y, z, 1) (Linear-LS) is preserved, and the transformed problem's solution is not H x.

    Exact certificates: Linear-LS's rational answers differ projectively; for Linear-Eigen x is not an
    eigenvector of H^T H (a 2 x 2 minor nonzero in Q(lambda)), so H x is not an eigenvector of N_H."""
    return _verdict_outcome(inst, {"Linear-LS": False, "Linear-Eigen": False})


@checks_under("hartley-mundy/section-2.4.4/linear-eigen-not-affine-invariant", _src(S4, "Linear-LS, Discussion"),
              "text claim", hypothesis=ins.noisy, generate=gen_affine_rotation, default_instances=8)
def check_linear_eigen_affine(inst) -> Outcome:
    """Linear-Eigen is not affine-invariant (||x|| = 1 is not preserved by an affine H); it is invariant exactly when
    H^T H is a multiple of I (the answer is then H x), e.g. a rotation about the origin.

    Exact: on the generated affine H, x is not an eigenvector of H^T H; on a scaled rotation O = 3 [[R, 0], [0,
    1]] (O^T O = 9 I) the transformed least eigenvector is O x (a root of N_O's characteristic polynomial,
    isolated as its least root)."""
    out = _verdict_outcome(inst, {"Linear-Eigen": False})
    r = tm.linear_eigen_corresponds(inst["P1"], inst["P2"], inst["u1"], inst["u2"], inst["O"])
    if not r["corresponds"]:
        return Outcome(False, f"Linear-Eigen is not invariant under a scaled rotation: {r['reason']}", out.evidence)
    return out


def gen_infinity(src) -> dict:
    return ins.two_views(src, noisy=False, at_infinity=True)


@checks("hartley-mundy/section-2.4.4/linear-ls-points-at-infinity", _src(S4, "Linear-LS, Discussion"), "text claim",
        generate=gen_infinity, default_instances=8)
def check_points_at_infinity(inst) -> Outcome:
    """Linear-LS assumes the solution is not at infinity: for a point at infinity seen without noise, Linear-Eigen
    returns it exactly, while Linear-LS has no exact solution (A x = 0 has none with x_4 = 1) and not even a unique
    least-squares one (A_3 d = 0 for the point's direction d).

    Exact: A X = 0 for the true X = (d, 0) and the kernel of A is the line of X, so no (y, 1) solves A x = 0;
    A_3 d = 0, so A_3 has rank <= 2 and the least-squares solutions of A_3 y = -a_4 form a line or more; one of them
    (the normal equations solved with free variables 0) has a nonzero residual."""
    P1, P2, u1, u2, X = (inst[k] for k in ("P1", "P2", "u1", "u2", "X"))
    A = tm.linear_equations(P1, P2, u1, u2)
    A3, a4 = A[:, 0:3], A.col(3)
    ev = tm.linear_eigen(P1, P2, u1, u2)
    p = Parts()
    p.add("Linear-Eigen returns X", ev.is_rational and projectively_equal(ev.rational_vector, X))
    p.add("the kernel of A is the line of X", len(A.nullspace()) == 1 and (A @ X).is_zero())
    p.add("A_3 d = 0 (rank <= 2)", (A3 @ Vector(list(X)[:3])).is_zero() and A3.rank() <= 2)
    y = (A3.T @ A3).solve(-(A3.T @ a4))
    r = A3 @ y + a4
    p.add("a least-squares solution has a nonzero residual", not r.is_zero())
    try:
        tm.linear_ls(P1, P2, u1, u2)
        p.add("Linear-LS refuses (no unique solution)", False)
    except tri.TriangulationError:
        pass
    return p.outcome(rank_A3=A3.rank())


# =================================================================================================================
# the iterative methods
# =================================================================================================================

@checks("hartley-mundy/section-2.4.4/iterative-ls-affine-invariant", _src(S4, "Iterative Linear Methods"), "text claim",
        generate=gen_affine, default_instances=8)
def check_iterative_ls_affine(inst) -> Outcome:
    """Iterative-LS is affine-invariant, just as Linear-LS is: the weights w = p_3^T x are unchanged ((p_3^T H^{-1})(H
    x) = p_3^T x) and each weighted step is Linear-LS.

    Exact: the iterates x_0 .. x_3 of both frames correspond one by one, and so do the weights."""
    out = _verdict_outcome(inst, {"Iterative-LS": True})
    P1, P2, u1, u2, H = (inst[k] for k in ("P1", "P2", "u1", "u2", "H"))
    it = tm.iterative_ls(P1, P2, u1, u2, 2)
    itH = tm.iterative_ls(P1.transformed(H), P2.transformed(H), u1, u2, 2)
    if it.weights != itH.weights:
        return Outcome(False, "the weights differ between the frames", out.evidence)
    return out


@checks_under("hartley-mundy/section-2.4.4/iterative-not-projective-invariant", _src(S4, "Iterative Linear Methods"),
              "text claim", hypothesis=ins.noisy, generate=gen_projective, default_instances=8)
def check_iterative_projective(inst) -> Outcome:
    """Iterative-LS and Iterative-Eigen are not projective-invariant.

    Iterative-LS exactly (an iterate does not correspond); Iterative-Eigen in float64 (the back-transformed
    answers differ by more than 1e-6, rounding being ~1e-13)."""
    return _verdict_outcome(inst, {"Iterative-LS": False, "Iterative-Eigen": False})


def gen_weights(src) -> dict:
    inst = ins.two_views(src)
    inst["x"] = Vector(list(gen.rational_vector(src, 3, 6, nonzero=False)) + [1])
    return inst


def _off_principal_planes(inst) -> bool:
    """x is on neither principal plane (both weights are nonzero)."""
    return all(w != 0 for w in tm.view_weights(inst["P1"], inst["P2"], inst["x"]))


@checks_under("hartley-mundy/section-2.4.4/iterative-weights", _src(S4, "Iterative Linear Methods"), "text claim",
              hypothesis=_off_principal_planes, generate=gen_weights, default_instances=10)
def check_iterative_weights(inst) -> Outcome:
    """Dividing the equations (2.27) of view k by w_k = p_3^(k)T x turns their residuals at x into the image errors: (u
    p_3^T x - p_1^T x) / w = -(p_1^T x / p_3^T x - u); so at a fixed point of the iteration the weighted error is
    precisely the image error of (2.22).

    Exact: the weighted A, evaluated at x with the weights of x, equals minus the reprojection residuals, and
    its squared norm is d(u, P x)^2 + d(u', P' x)^2."""
    P1, P2, u1, u2, x = (inst[k] for k in ("P1", "P2", "u1", "u2", "x"))
    w = tm.view_weights(P1, P2, x)
    r = tm.linear_equations(P1, P2, u1, u2, w) @ x
    expect = []
    for P, u in ((P1, u1), (P2, u2)):
        y = P.matrix @ x
        expect += [u[0] - y[0] / y[2], u[1] - y[1] / y[2]]
    ok = list(r) == expect and r.dot(r) == sum(tm.reprojection_residuals(P1, P2, u1, u2, x))
    return Outcome(ok, "" if ok else "the weighted residual is not the image error", {"weights": w})


def _ball(lo, hi) -> arb:
    return arb((lo + hi) / 2, (hi - lo) / 2)


def _poly_point_ball(inst):
    oc = tri.optimal_correction(inst["F"], inst["u1"], inst["u2"])
    tp = tri.triangulated_point(inst["P1"], inst["P2"], oc)
    if tp.point is None or tp.at_infinity:
        return None
    return [_ball(lo, hi) for lo, hi in tp.point]


def fixed_point_certificates(inst) -> dict:
    """At the certified minimiser x^ of (2.22) (what LM converges to when it finds the global minimum), in Arb
    (256 bits): ``ls``: the normal-equation residual A_3^T W^2 A x^ of Iterative-LS's weighted step, W from x^
    (zero iff x^ is a fixed point); ``eigen``: the 2 x 2 minors of [x^, N x^], N = (W A)^T (W A) (all zero if x^
    is a fixed point of Iterative-Eigen).  Each entry: True when some component is certainly nonzero."""
    with working_precision(256):
        x = _poly_point_ball(inst)
        if x is None:
            return {"ls": None, "eigen": None}
        A = tm.linear_equations(inst["P1"], inst["P2"], inst["u1"], inst["u2"])
        w = [sum((arb(P.row(2)[k]) * x[k] for k in range(4)), arb(0)) for P in (inst["P1"], inst["P2"])]
        WA = [[arb(A[r, c]) / w[r // 2] for c in range(4)] for r in range(4)]
        Ax = [sum((WA[r][c] * x[c] for c in range(4)), arb(0)) for r in range(4)]
        ls = [sum((WA[r][c] * Ax[r] for r in range(4)), arb(0)) for c in range(3)]
        Nx = [sum((WA[r][c] * Ax[r] for r in range(4)), arb(0)) for c in range(4)]
        minors = [x[i] * Nx[j] - x[j] * Nx[i] for i in range(4) for j in range(i + 1, 4)]
        return {"ls": any(not v.contains(0) for v in ls), "eigen": any(not v.contains(0) for v in minors)}


def _float_fixed_points(inst) -> float:
    P1, P2 = inst["P1"].to_numpy(), inst["P2"].to_numpy()
    p1, p2 = np.array([ins.floats(inst["u1"])]), np.array([ins.floats(inst["u2"])])
    a = tmf.iterative_ls(P1, P2, p1, p2, max_iter=50, tol=1e-14)
    b = tmf.iterative_eigen(P1, P2, p1, p2, max_iter=50, tol=1e-14)
    if not (a.converged[0] and b.converged[0]):
        return float("nan")
    x, y = a.X[0] / np.linalg.norm(a.X[0]), b.X[0] / np.linalg.norm(b.X[0])
    return float(min(np.linalg.norm(x - y), np.linalg.norm(x + y)))


def float_distinct(inst) -> FloatOutcome:
    """The converged fixed points of Iterative-LS and Iterative-Eigen (float64, 50 iterations, tol 1e-14) differ by
    more than 1e-9 (unit vectors)."""
    d = _float_fixed_points(inst)
    if d != d:
        return FloatOutcome(True, "an iteration did not converge in 50 steps (no comparison)")
    return FloatOutcome(d > 1e-9, f"fixed points differ by {d:.3g}")


def _finite_optimum(inst) -> bool:
    """Noisy data whose optimal triangulated point (Poly) is finite and off both principal planes."""
    if not ins.noisy(inst):
        return False
    with working_precision(256):
        x = _poly_point_ball(inst)
        if x is None:
            return False
        return all(not sum((arb(P.row(2)[k]) * x[k] for k in range(4)), arb(0)).contains(0)
                   for P in (inst["P1"], inst["P2"]))


def gen_distinct(src) -> dict:
    return ins.two_views(src)


@checks_under("hartley-mundy/section-2.4.4/iterative-methods-distinct", _src(S4, "Iterative Linear Methods"),
              "text claim", hypothesis=_finite_optimum, generate=gen_distinct, default_instances=5,
              float_check=float_distinct)
def check_distinct(inst) -> Outcome:
    """Iterative-LS, Iterative-Eigen and LM (direct minimisation of (2.22)) are three distinct methods: the minimiser of
    (2.22) is a fixed point of neither iteration.

    Certified (Arb intervals around the exactly certified optimum of (2.22)): Iterative-LS's weighted normal
    equations and Iterative-Eigen's eigenvector condition both fail at the optimum (:func:`fixed_point_certificates`);
    the float check compares the two iterations' fixed points."""
    c = fixed_point_certificates(inst)
    p = Parts({"certificates": c})
    p.add("the (2.22) optimum is not an Iterative-LS fixed point", c["ls"])
    p.add("the (2.22) optimum is not an Iterative-Eigen fixed point", c["eigen"])
    return p.outcome()


# =================================================================================================================
# Mid-point
# =================================================================================================================

def gen_mid_point(src) -> dict:
    inst = ins.two_views(src)
    inst["alphas"] = (gen.rational(src, 6), gen.rational(src, 6))
    return inst


@checks("hartley-mundy/section-2.4.4/mid-point-common-perpendicular", _src(S4, "Mid-point method"), "text claim",
        generate=gen_mid_point, default_instances=10)
def check_mid_point(inst) -> Outcome:
    """Writing P = [M | -M c], the ray of u is c + alpha M^{-1} u; the least-squares solution of alpha M^{-1} u - alpha'
    M'^{-1} u' = c' - c minimises the squared distance between the two rays, so its two points are the feet of the
    common perpendicular, whose mid-point the method returns.

    Exact: every point of the ray projects to u (P (c + alpha d; 1) = alpha u); q' - q is orthogonal to both
    directions; and for other (alpha, alpha') the squared distance is larger by exactly |(alpha - a) d -
    (alpha' - a') d'|^2 (the least-squares Pythagoras identity)."""
    P1, P2, u1, u2 = (inst[k] for k in ("P1", "P2", "u1", "u2"))
    a1, a2, q1, q2 = tm.closest_points(P1, P2, u1, u2)
    (c1, d1), (c2, d2) = tm.ray(P1, u1), tm.ray(P2, u2)
    p = Parts()
    for P, c, d, u in ((P1, c1, d1, u1), (P2, c2, d2, u2)):
        y = P.matrix @ Vector(list(c + d * 3) + [1])
        p.add("the ray projects to u", y == tri.image_point(u) * 3)
    g = q2 - q1
    p.add("q' - q is perpendicular to both rays", g.dot(d1) == 0 and g.dot(d2) == 0)
    b1, b2 = inst["alphas"]
    h = (c2 + d2 * b2) - (c1 + d1 * b1)
    delta = d1 * (b1 - a1) - d2 * (b2 - a2)
    p.add("least squares: |h|^2 = |q' - q|^2 + |delta|^2", h.dot(h) == g.dot(g) + delta.dot(delta))
    m = tm.mid_point(P1, P2, u1, u2)
    p.add("the mid-point", Vector(list(m)[:3]) == (q1 + q2) / 2)
    return p.outcome(alpha=a1, alpha2=a2)


def gen_mid_point_invariance(src) -> dict:
    return ins.with_homography(src, src.choice(("affine", "projective")))


def _mid_point_defined(inst) -> bool:
    """Noisy data, and both transformed cameras are finite (P = [M | -M c] needs det M != 0)."""
    if not ins.noisy(inst):
        return False
    return all(P.transformed(inst["H"]).is_finite for P in (inst["P1"], inst["P2"]))


@checks_under("hartley-mundy/section-2.4.4/mid-point-not-invariant", _src(S4, "Mid-point method"), "text claim",
              hypothesis=_mid_point_defined, generate=gen_mid_point_invariance, default_instances=8)
def check_mid_point_not_invariant(inst) -> Outcome:
    """The Mid-point method is neither affine nor projective invariant (perpendicular and mid-point are not affine
    concepts).

    Exact: the rational mid-points of the two frames do not correspond (H affine or projective)."""
    try:
        return _verdict_outcome(inst, {"Mid-point": False})
    except CameraError as e:  # unreachable under the hypothesis
        return Outcome(False, str(e))


# =================================================================================================================
# Poly-Abs
# =================================================================================================================

def gen_abs_normal_form(src) -> dict:
    vals = [fmpq(src.integer(-5, 5), src.choice((1, 1, 2, 3))) for _ in range(4)]
    f, fp = (fmpq(src.integer(-3, 3), src.choice((1, 2))) for _ in range(2))
    if src.integer(0, 5) == 0:
        vals[0] = fmpq(0)  # a = 0: the degree drops
    return dict(zip("abcd", vals), f=f, fp=fp)


@checks("hartley-mundy/section-2.4.4/poly-abs-derivative", _src(S4, "Poly-Abs, s_2'(t)"), "text claim",
        generate=gen_abs_normal_form, default_instances=10, expected="proved",
        proof="hartley_mundy_section_2_4_4_poly_abs_derivative")
def check_abs_derivative(inst) -> Outcome:
    """For s_2(t) = |t| / sqrt(1 + f^2 t^2) + |ct + d| / sqrt((at + b)^2 + f'^2 (ct + d)^2), away from t = 0 and ct + d
    = 0: s_2'(t) = omega_1 / (1 + f^2 t^2)^(3/2) - omega_2 (ad - bc)(at + b) / ((at + b)^2 + f'^2 (ct + d)^2)^(3/2),
    omega_1, omega_2 the signs of t and ct + d.

    On the instance: the printed bases are D_1 = 1 + f^2 t^2 and D_2, and the printed numerators are the
    general B_k = n_k' D_k - n_k D_k'/2 (:mod:`~exactchiral.estimation.triangulation_abs`) of the normal form, where
    n_1 = -t (so omega_1 = sign(t) = -sign(n_1) and the printed 1 is -B_1 = 1) and n_2 = ct + d.  The derivative
    identity itself is the proof's."""
    a, b, c, d, f, fp = (inst[k] for k in ("a", "b", "c", "d", "f", "fp"))
    cost = tabs.special_abs_cost(a, b, c, d, f, fp)
    (n1, q1), (n2, q2) = tabs.special_abs_derivative(a, b, c, d, f, fp)
    ok = (q1 - cost.D1).is_zero() and (q2 - cost.D2).is_zero()
    ok = ok and (cost.B1 + n1).is_zero() and (cost.B2 - n2).is_zero()  # n_1 = -t: omega_1 = sign(t) = -sign(n_1)
    return Outcome(ok, "" if ok else "the printed numerators are not n' D - n D'/2", {"B1": cost.B1, "B2": cost.B2})


@checks("hartley-mundy/section-2.4.4/poly-abs-octic", _src(S4, "Poly-Abs, the squared equation"), "text claim",
        generate=gen_abs_normal_form, default_instances=10, expected="proved",
        proof="hartley_mundy_section_2_4_4_poly_abs_octic")
def check_abs_octic(inst) -> Outcome:
    """Setting s_2' = 0, separating the terms and squaring gives 1/(1 + f^2 t^2)^3 = (ad - bc)^2 (at + b)^2 / ((at +
    b)^2 + f'^2 (ct + d)^2)^3, i.e. the polynomial ((at+b)^2 + f'^2 (ct+d)^2)^3 - (ad-bc)^2 (at+b)^2 (1 + f^2 t^2)^3 of
    degree 8 (exactly 8 iff a f (ad - bc) != 0; leading coefficient -a^2 f^6 (ad - bc)^2), which is B_1^2 D_2^3 - B_2^2
    D_1^3 of the general pencil.

    On the instance: the printed octic equals B_1^2 D_2^3 - B_2^2 D_1^3 of the normal form's s_2; its t^8
    coefficient is -a^2 f^6 (ad - bc)^2 and its degree is 8 iff a f (ad - bc) != 0."""
    a, b, c, d, f, fp = (inst[k] for k in ("a", "b", "c", "d", "f", "fp"))
    g = tabs.special_octic(a, b, c, d, f, fp)
    cost = tabs.special_abs_cost(a, b, c, d, f, fp)
    det = a * d - b * c
    ok = (g - tabs.octic(cost)).is_zero()
    lead = g.coeffs()[8] if g.degree() >= 8 else fmpq(0)
    ok = ok and lead == -a * a * f ** 6 * det * det
    ok = ok and ((g.degree() == 8) == (a * f * det != 0))
    return Outcome(ok, "" if ok else "the printed octic does not match", {"degree": g.degree()})


def gen_abs(src) -> dict:
    if src.boolean():
        return {"normal_form": gen_abs_normal_form(src)}
    inst = ins.two_views(src, noisy=src.integer(0, 4) > 0)
    return {"F": inst["F"], "u1": inst["u1"], "u2": inst["u2"]}


def _abs_cost(inst) -> tabs.AbsCost:
    if "normal_form" in inst:
        n = inst["normal_form"]
        return tabs.special_abs_cost(n["a"], n["b"], n["c"], n["d"], n["f"], n["fp"])
    return tabs.abs_cost(tri.epipolar_pencil(inst["F"]), inst["u1"], inst["u2"])


def _printed_abs(inst) -> Outcome:
    """We evaluate s_2(t) at the roots of this polynomial to find the global minimum of s_2(t).

    As printed: the global minimum of s_2 is its least value at the real roots of the octic."""
    cost = _abs_cost(inst)
    m = tabs.abs_minimum(cost)
    roots = [c for c in m.candidates if c.kind == "root"]
    if any(c.kind == "root" for c in m.best) or cost.is_constant():
        return Outcome(True, "the minimum is at a root of the octic", {"where": m.kind})
    bits = max(m.bits, 64)
    with working_precision(bits):
        vals = [tabs.s2_ball(cost, c, bits) for c in roots]
    above = all(v > m.value for v in vals)
    return Outcome(not above, "" if not above else
                   f"min s_2 = {m.value.mid()} at a {m.kind} (t = {m.t}), but s_2 at the {len(roots)} real root(s) of "
                   f"the octic is at least {min((float(v.lower()) for v in vals), default=float('inf')):.6g}",
                   {"where": m.kind, "t": m.t if m.t == tri.INF else str(m.t), "minimum": float(m.value.mid()),
                    "root_values": [float(v.mid()) for v in vals]})


@checks("hartley-mundy/section-2.4.4/poly-abs-algorithm", _src(S4, "Poly-Abs, last sentence"), "algorithm",
        generate=gen_abs, default_instances=14,
        erratum=Erratum(corrected="Evaluate s_2 at the real roots of the degree-8 polynomial, at t = 0 and t = -d/c "
                                  "(where s_2 is not differentiable) and at t = oo; the least of these is the global "
                                  "minimum (it is usually at t = 0 or t = -d/c)",
                        errata_id="E130 seed 002 §2:4.4 Poly-Abs", kind="error", printed_check=_printed_abs,
                        witness={"normal_form": {"a": fmpq(3), "b": fmpq(2), "c": fmpq(4), "d": fmpq(3), "f": fmpq(1),
                                                 "fp": fmpq(1)}}))
def check_abs_algorithm(inst) -> Outcome:
    """The global minimum of s_2 over the projective line of t is its least value at the real roots of the octic, at the
    points where s_2 is not differentiable (t = 0 and t = -d/c: u or u' on the epipolar line, a correction that leaves
    one point where it is) and at t = oo.

    The certified minimum over the candidates (roots, kinks, oo; Arb enclosures, exact comparison of kinks) is
    not above s_2 anywhere on a rational grid of 61 points (enclosures), and s_2 is monotone between consecutive
    candidates because s_2' vanishes only at roots of the octic (the argument in
    :mod:`exactchiral.estimation.triangulation_abs`)."""
    cost = _abs_cost(inst)
    m = tabs.abs_minimum(cost)
    if m.tied:
        return Outcome(False, "the certified minimum could not separate the candidates", {})
    with working_precision(128):
        below = []
        for k in range(-30, 31):
            t = fmpq(k, 3)
            terms = cost.squared_terms(t)
            if any(x is None for x in terms):
                continue
            v = arb(terms[0]).sqrt() + arb(terms[1]).sqrt()
            if v < m.value:
                below.append(t)
    ok = not below
    return Outcome(ok, "" if ok else f"s_2 below the certified minimum at t = {below[0]}",
                   {"where": m.kind, "minimum": float(m.value.mid()), "candidates": len(m.candidates)})


# =================================================================================================================
# §2:4.8: the invariance table
# =================================================================================================================

#: §2:4.8's conclusions (and §2:4.4's): True = invariant, False = not; for the report's "Euclidean"
#: transformations (similarities) the seed states nothing: the entries are what this module finds
PRINTED = {"projective": {"Poly": True, "Poly-Abs": True, "Linear-LS": False, "Linear-Eigen": False,
                          "Iterative-LS": False, "Iterative-Eigen": False, "Mid-point": False},
           "affine": {"Poly": True, "Poly-Abs": True, "Linear-LS": True, "Linear-Eigen": False, "Iterative-LS": True,
                      "Iterative-Eigen": False, "Mid-point": False},
           "euclidean": {"Poly": True, "Poly-Abs": True, "Linear-LS": True, "Linear-Eigen": False,
                         "Iterative-LS": True, "Iterative-Eigen": False, "Mid-point": True}}


def gen_table(src) -> dict:
    inst = ins.two_views(src)
    inst["Hs"] = {cls: ins.homography(src, cls) for cls in ins.CLASSES}
    return inst


def _table_defined(inst) -> bool:
    """Noisy data; the transformed cameras are finite (Mid-point) for each class."""
    return ins.noisy(inst) and all(P.transformed(H).is_finite for H in inst["Hs"].values()
                                   for P in (inst["P1"], inst["P2"]))


@checks_under("hartley-mundy/section-2.4.8/invariance", _src("§2:4.8", "summary of the methods"), "text claim",
              hypothesis=_table_defined, generate=gen_table, default_instances=3)
def check_table(inst) -> Outcome:
    """Poly and Poly-Abs are affine- and projective-invariant; Linear-LS and Iterative-LS are affine- but not
    projective-invariant; Linear-Eigen, Iterative-Eigen and Mid-point are neither.  (Not in the seed: under the report's
    Euclidean transformations -- similarities -- all are invariant except Linear-Eigen and Iterative-Eigen.)

    Each of the 21 (class, method) cells on one noisy instance with a random H of each class, by
    :func:`~exactchiral.estimation.triangulation_invariance.invariance_verdict` (exact but Iterative-Eigen)."""
    p = Parts()
    table = {}
    for cls, H in inst["Hs"].items():
        row = {}
        for m, want in PRINTED[cls].items():
            v = ti.invariance_verdict(m, inst["P1"], inst["P2"], inst["u1"], inst["u2"], H)
            row[m] = v.invariant
            p.add(f"{m} under a {cls} H: {v.how}", v.invariant is want)
        table[cls] = row
    return p.outcome(table=table)
