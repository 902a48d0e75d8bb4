"""Seed 002 (Hartley & Mundy) §2:1: Levenberg-Marquardt minimisation -- Newton iteration and the normal equations
(§2:1.1), LM's augmented normal equations (§2:1.2), numerical derivatives and weights (§2:1.3), the sparse block
method (2.3)-(2.10) with its extensions (§2:1.4), projective reconstruction by LM with P_0 = [I | 0] (§2:1.5).

What is exact here is the algebra (:mod:`exactchiral.estimation.bundle_adjustment`): the Jacobian by the quotient
rule, the blocks (2.4), the elimination (2.5), the reduced system (2.6)/(2.8)/(2.9) and the back-substitution
(2.7)/(2.10) against the dense solve, all over Q; exact LM iterations on small problems.  The float runs (scipy's
``least_squares`` with the sparse Jacobian pattern; :mod:`exactchiral.estimation.bundle_adjustment_float`) are
float checks, skipped without scipy.

Instances (:func:`gen_problem`): P_0 = [I | 0] and one or two random integer cameras, 3-5 integer points, measured
points with rational noise, some observations missing (rows of J missing), sometimes a second camera fixed
(columns missing), sometimes a point seen in one camera only (V_j singular), optional 2 x 2 weights (diagonal or
full) and priors on a camera or a point.  Every unknown influences some residual (no zero diagonal entry of
J^T J: such a parameter is not determined at all, and no augmentation (1 + lambda) N_ii can change that).

Text extraction: the diagrams of J and of the normal equations (three cameras, four points) are lost.  The text
says "the back-substitution given by (2.10)" before displaying (2.10); it means (2.7), of which (2.10) is the
block form.  §2:1.5's "three degrees of freedom" is E66 (claim ``hartley-mundy/section-2.1.5/free-parameters``).
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ... import generate as gen
from ...errors import InputError
from ...estimation import bundle_adjustment as ba
from ...estimation import bundle_adjustment_float as bf
from ...estimation import fundamental_theory as ft
from ...estimation import gauge
from ...numbers import Matrix, Vector, identity
from ...optional import optional_module
from ..base import FloatOutcome, Outcome, Source, checks
from .._shapes import Parts, checks_under, iff, per_instance

S1, S2, S3, S4, S5 = "§2:1.1", "§2:1.2", "§2:1.3", "§2:1.4", "§2:1.5"
LAM = fmpq(1, 1000)


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


# =================================================================================================================
# instances
# =================================================================================================================

def _noise(src) -> fmpq:
    return fmpq(src.integer(-4, 4), 2 ** src.integer(1, 5))


def _spd(src) -> Matrix:
    a, c = fmpq(src.integer(1, 4)), fmpq(src.integer(1, 4))
    b = fmpq(0) if src.boolean() else fmpq(src.integer(-1, 1), 2)
    return Matrix([[a, b], [b, c]])


def gen_problem(src, m: int | None = None, n: int | None = None, extras: bool = True) -> dict:
    """A small reconstruction problem (module docstring)."""
    m = m or src.choice((2, 2, 3))
    n = n or src.integer(3, 5)
    for _ in range(100):
        cams = [ba.I0] + [gen.camera(src, 4).matrix for _ in range(m - 1)]
        pts = [gen.integer_vector(src, 3, 5, nonzero=False) for _ in range(n)]
        try:
            exact = {(i, j): ba.projection(P, x) for i, P in enumerate(cams) for j, x in enumerate(pts)}
        except InputError:
            continue
        obs = {}
        lonely = extras and src.integer(0, 3) == 0
        for (i, j), u in exact.items():
            if lonely and j == 0 and i > 0:
                continue                       # point 0 seen by P_0 only: V_0 is singular
            if extras and (i, j) != (0, j) and src.integer(0, 5) == 0:
                continue                       # a missing observation
            obs[(i, j)] = u + Vector([_noise(src), _noise(src)])
        fixed = (0, 1) if extras and m == 3 and src.integer(0, 3) == 0 else (0,)
        rec = ba.Reconstruction(cams, pts, obs, fixed)
        N, _ = ba.dense_normal_equations(rec)
        if any(N[k, k] == 0 for k in range(N.nrows)):
            continue                           # a parameter no residual depends on (augmentation cannot help)
        weights = None
        if extras and src.boolean():
            weights = {k: _spd(src) for k in rec.keys if src.boolean()}
        priors = None
        if extras and src.integer(0, 2) == 0:
            j = src.integer(0, n - 1)
            priors = {("point", j): (Matrix([[2, 0, 0], [0, 1, 0], [0, 0, 3]]),
                                     pts[j] + Vector([fmpq(1, 4), 0, fmpq(-1, 2)]))}
            if rec.free_cameras and src.boolean():
                i = rec.free_cameras[-1]
                priors[("camera", i)] = (identity(12) * fmpq(1, 10), Vector(cams[i].entries()))
        return {"rec": rec, "weights": weights, "priors": priors, "lonely": lonely}
    raise gen.GenerationFailed("no reconstruction problem")


def gen_plain(src) -> dict:
    """No weights, priors or singular V_j; observations may be missing."""
    inst = gen_problem(src)
    inst["weights"] = inst["priors"] = None
    return inst


@per_instance
def _solutions(inst) -> dict:
    """The blocks, the sparse solution and the dense augmented solution of one instance (shared by claims)."""
    rec, w, pr = inst["rec"], inst["weights"], inst["priors"]
    blocks = ba.normal_blocks(rec, LAM, w, pr)
    sparse = ba.sparse_solve(blocks)
    N, g = ba.dense_normal_equations(rec, w, pr)
    Na = ba.augment(N, LAM)
    return {"blocks": blocks, "sparse": sparse, "N": N, "g": g, "Na": Na, "dense": ba.dense_solve(Na, g)}


def _V_invertible(inst) -> bool:
    """Every V_j (unaugmented) is invertible."""
    return all(V.det() != 0 for V in ba.normal_blocks(inst["rec"], 0, inst["weights"], inst["priors"]).V.values())


# =================================================================================================================
# §2:1.1 - §2:1.3
# =================================================================================================================

def _other(src_seed, n: int) -> list:
    r = gen.RandomSource(src_seed)
    return [fmpq(r.integer(-3, 3), r.integer(1, 4)) for _ in range(n)]


@checks("hartley-mundy/section-2.1.1/normal-equations", _src(S1, "Newton iteration, normal equations"), "text claim",
        generate=gen_plain, default_instances=6)
def check_normal_equations(inst) -> Outcome:
    """The Delta minimising ||eps_0 - J Delta|| is where J Delta - eps_0 is orthogonal to the columns of J: the normal
    equations J^T J Delta = J^T eps_0.  (With §2:1.5's redundant parameters J^T J is singular; over a maximal set of
    independent columns it is not.)

    Exact, on the pivot columns of J (the rest held fixed): Delta solves the normal equations, J^T (J Delta -
    eps) = 0, and for another Delta' on the same columns ||eps - J Delta'||^2 = ||eps - J Delta||^2 +
    ||J (Delta' - Delta)||^2 (so Delta is the minimiser); on all columns J^T J has nullity n - rank J > 0."""
    rec = inst["rec"]
    J, e = ba.jacobian(rec), ba.residuals(rec)
    cols = ba.independent_columns(J)
    d = ba.gauss_newton_step(J, e, cols)
    r = J @ d - e
    p = Parts({"unknowns": J.ncols, "rank": len(cols)})
    p.add("J^T (J Delta - eps) = 0", (J.T @ r).is_zero())
    other = list(d)
    vals = _other(len(cols) * 7 + J.nrows, len(cols))
    for k, c in enumerate(cols):
        other[c] += vals[k]
    d2 = Vector(other)
    r2 = e - J @ d2
    dd = J @ (d2 - d)
    p.add("Pythagoras: ||eps - J Delta'||^2 = ||eps - J Delta||^2 + ||J (Delta' - Delta)||^2",
          r2.dot(r2) == r.dot(r) + dd.dot(dd))
    p.add("J^T J singular on all columns (redundant parameters)", (J.T @ J).det() == 0)
    return p.outcome()


#: the far start of :func:`gen_newton`'s example: a Newton step from it increases the error
NEWTON_CAMERA = [[1, 2, 0, 3], [0, 1, 1, -2], [2, 0, 1, 1]]


def _triangulation_problem(start, X=(1, 2, 3), noise=((fmpq(1, 10), 0), (0, fmpq(-1, 10)))) -> ba.Reconstruction:
    P1 = Matrix(NEWTON_CAMERA)
    X = Vector(list(X))
    obs = {(0, 0): ba.projection(ba.I0, X) + Vector(list(noise[0])),
           (1, 0): ba.projection(P1, X) + Vector(list(noise[1]))}
    return ba.Reconstruction([ba.I0, P1], [Vector(list(start))], obs, fixed=(0, 1))


def gen_newton(src) -> dict:
    """A point seen by two fixed cameras, started near its least-squares position."""
    while True:
        X = gen.integer_vector(src, 3, 4, nonzero=False) + Vector([0, 0, 5])
        start = X + Vector([fmpq(src.integer(-2, 2), 50) for _ in range(3)])
        try:
            rec = _triangulation_problem(start, X)
            ba.cost(rec)
        except InputError:
            continue                           # X or the start on a principal plane
        return {"rec": rec, "start": "near"}


@checks("hartley-mundy/section-2.1.1/newton-iteration", _src(S1, "Newton iteration"), "text claim", generate=gen_newton,
        default_instances=6, examples={"far start": {"rec": _triangulation_problem((-3, -2, 3)), "start": "far"}})
def check_newton(inst) -> Outcome:
    """Newton iteration x_{i+1} = x_i + Delta_i (Delta_i from the normal equations) refines an estimate near the
    solution, but the iteration may fail to converge and depends strongly on the initial estimate: from a far start a
    Newton step can increase the error (where an LM iteration decreases it).

    Exact costs (2.2): near starts, two Newton steps decrease the error each time; on the far start the Newton
    step increases it (4.29 -> 15.37) while one LM iteration (§2:1.2, lambda from 10^-3) decreases it."""
    rec = inst["rec"]
    c = [ba.cost(rec)]
    cur = rec
    steps = 2 if inst["start"] == "near" else 1
    for _ in range(steps):
        d = ba.gauss_newton_step(ba.jacobian(cur), ba.residuals(cur))
        cur = ba.apply_step(cur, d)
        c.append(ba.cost(cur))
    if inst["start"] == "near":
        ok = c[1] < c[0] and c[2] <= c[1]
        return Outcome(ok, "" if ok else f"Newton steps from a near start: costs {c}", {"costs": c})
    it = ba.lm_iteration(rec)
    ok = c[1] > c[0] and it.cost_after < c[0]
    return Outcome(ok, "" if ok else f"far start: Newton {c}, LM {it.cost_after}",
                   {"newton_costs": c, "lm_cost": it.cost_after, "lm_lambdas": it.tried})


def gen_lm(src) -> dict:
    return gen_problem(src, m=2, n=src.integer(3, 4))


@checks("hartley-mundy/section-2.1.2/levenberg-marquardt", _src(S2, "Levenberg-Marquardt iteration"), "algorithm",
        generate=gen_lm, default_instances=4)
def check_lm(inst) -> Outcome:
    """LM replaces N = J^T J by N' with N'_ii = (1 + lambda) N_ii; starting from lambda = 10^-3, lambda is divided by 10
    after a step that reduces the error and multiplied by 10 (and the equations solved again) after one that does not,
    until the error decreases: one LM iteration.

    Exact: N' is positive definite for lambda = 10^-3, 1, 10^3 although N is singular (redundant parameters,
    missing rows); the LM iteration (sparse solve) ends with a lower error, its accepted lambda is the last one
    tried, each retry multiplied lambda by 10, and the next lambda is the accepted one / 10."""
    rec, w = inst["rec"], inst["weights"]
    N, _ = ba.dense_normal_equations(rec, w)
    p = Parts()
    p.add("N singular", N.det() == 0)
    for lam in (LAM, fmpq(1), fmpq(1000)):
        p.add(f"N' positive definite at lambda = {lam}", ba.is_positive_definite(ba.augment(N, lam)))
    it = ba.lm_iteration(rec, LAM, weights=w)
    p.add("the error decreases", it.cost_after < it.cost_before)
    p.add("lambda schedule", it.tried[0] == LAM and all(b == a * 10 for a, b in zip(it.tried, it.tried[1:]))
          and it.lam == it.tried[-1] and it.next_lam == it.lam / 10)
    return p.outcome(tries=len(it.tried), cost_before=it.cost_before, cost_after=it.cost_after)


def _fd_relative_error(rec: ba.Reconstruction) -> float:
    cams = np.array([P.to_numpy() for P in rec.cameras])
    pts = np.array([x.to_numpy() for x in rec.points])
    cam = np.array([i for i, _ in rec.keys])
    pt = np.array([j for _, j in rec.keys])
    lay = bf.layout(len(cams), len(pts), rec.fixed)
    f = lambda q: bf.project(*bf.unpack(q, cams, lay), cam, pt).reshape(-1)  # noqa: E731
    Jn = bf.numerical_jacobian(f, bf.pack(cams, pts, lay))
    Je = ba.jacobian(rec).to_numpy()
    scale = np.maximum(np.max(np.abs(Je), axis=0), 1e-300)
    return float(np.max(np.abs(Jn - Je) / scale))


@checks("hartley-mundy/section-2.1.3/numerical-derivative", _src(S3, "numerical differentiation"), "text claim",
        generate=gen_plain, default_instances=6)
def check_numerical_derivative(inst) -> Outcome:
    """Incrementing each x_i to x_i + delta with delta = max(|10^-4 x_i|, 10^-6) and taking the ratio (a forward
    difference) gives a good approximation to the derivative: here, within 1% of each column's largest entry of the
    exact Jacobian.

    The forward-difference Jacobian (float64, §2:1.3's increment) against the exact Jacobian (rounded): the
    largest difference relative to each column's largest exact entry is below 10^-2.  (A statement about a float
    approximation: its verdict is a measured accuracy, reported in the evidence.)"""
    err = _fd_relative_error(inst["rec"])
    return Outcome(err < 1e-2, "" if err < 1e-2 else f"relative error {err:.3g}", {"relative_error": err})


def gen_weighted(src) -> dict:
    inst = gen_plain(src)
    rec = inst["rec"]
    inst["weights"] = {k: _spd(src) for k in rec.keys}
    return inst


@checks("hartley-mundy/section-2.1.3/weighted-normal-equations", _src(S3, "weights"), "text claim",
        generate=gen_weighted, default_instances=5)
def check_weighted(inst) -> Outcome:
    """With a weight matrix C^{-1} (diagonal, or the inverse covariance of y) the normal equations become J^T C^{-1} J
    Delta = J^T C^{-1} eps, whose solution minimises (eps - J Delta)^T C^{-1} (eps - J Delta).

    Exact, on the pivot columns of J: Delta solves the weighted normal equations and the weighted Pythagoras
    identity holds for another Delta' (C^{-1} block-diagonal, 2 x 2 blocks, symmetric positive definite)."""
    rec = inst["rec"]
    J, e = ba.jacobian(rec), ba.residuals(rec)
    Cinv = ba.weight_matrix(rec, inst["weights"])
    cols = ba.independent_columns(J)
    Js = Matrix([[J[r, c] for c in cols] for r in range(J.nrows)])
    d = (Js.T @ Cinv @ Js).solve(Js.T @ Cinv @ e)
    vals = _other(len(cols) + 3, len(cols))
    d2 = Vector([a + b for a, b in zip(d, vals)])
    r1, r2, dd = e - Js @ d, e - Js @ d2, Js @ (d2 - d)
    q = lambda v: v.dot(Cinv @ v)  # noqa: E731
    ok = (Js.T @ Cinv @ r1).is_zero() and q(r2) == q(r1) + q(dd)
    return Outcome(ok, "" if ok else "the weighted normal equations do not give the minimiser", {})


# =================================================================================================================
# §2:1.4: (2.3)-(2.10)
# =================================================================================================================

@checks("hartley-mundy/equation-2.4", _src(S4, "(2.3)-(2.4)"), "text claim", generate=gen_problem, default_instances=4)
def check_2_4(inst) -> Outcome:
    """The normal equations J^T J Delta = J^T eps have the block form [[U, W], [W^T, V]] (Delta(P); Delta(X)) = (eps(P);
    eps(X)) with U_i = sum_j D(u_j^i, P_i)^T D(u_j^i, P_i), V_j = sum_i D(u_j^i, x_j)^T D(u_j^i, x_j), W_ij = D(u_j^i,
    P_i)^T D(u_j^i, x_j), eps(P_i) = sum_j D(u_j^i, P_i)^T eps(u_j^i), eps(x_j) = sum_i D(u_j^i, x_j)^T eps(u_j^i) (sums
    over the observed pairs; fixed cameras have no block); with weights and priors the same with the weights inserted.

    Exact: the blocks (2.4), put together, are J^T C J and J^T C eps of the dense Jacobian (priors as rows),
    entry for entry; and the dense Jacobian agrees with §2:1.5's Jacobian of the gauge module (columns permuted)
    on the fully observed problem."""
    rec, w, pr = inst["rec"], inst["weights"], inst["priors"]
    N, g = ba.dense_normal_equations(rec, w, pr)
    Nb, gb = ba.assemble(ba.normal_blocks(rec, 0, w, pr))
    p = Parts()
    p.add("assembled blocks == J^T C J", Nb == N)
    p.add("assembled right side == J^T C eps", gb == g)
    if rec.fixed == (0,):
        full = ba.Reconstruction(rec.cameras, rec.points,
                                 {(i, j): ba.projection(P, x) for i, P in enumerate(rec.cameras)
                                  for j, x in enumerate(rec.points)})
        J, Jg = ba.jacobian(full), gauge.ba_jacobian(rec.cameras, rec.points)
        k = 12 * (len(rec.cameras) - 1)
        perm = [k + c for c in range(3 * len(rec.points))] + list(range(k))
        p.add("J agrees with gauge.ba_jacobian", all(J[r, perm[c]] == Jg[r, c]
                                                      for r in range(J.nrows) for c in range(J.ncols)))
    return p.outcome(unknowns=rec.n_unknowns)


def _dense_blocks(inst):
    """U, W, V, eps(P), eps(X) as dense matrices (from the assembled unaugmented (2.3))."""
    rec = inst["rec"]
    N, g = ba.assemble(ba.normal_blocks(rec, 0, inst["weights"], inst["priors"]))
    k = 12 * len(rec.free_cameras)
    n = N.nrows
    return N[0:k, 0:k], N[0:k, k:n], N[k:n, k:n], Vector(list(g)[:k]), Vector(list(g)[k:])


@checks_under("hartley-mundy/equation-2.5", _src(S4, "(2.5)"), "text claim", hypothesis=_V_invertible,
              generate=gen_problem, default_instances=5)
def check_2_5(inst) -> Outcome:
    """If V is invertible, multiplying (2.3) on the left by [[I, -W V^{-1}], [0, I]] gives [[U - W V^{-1} W^T, 0], [W^T,
    V]] (Delta(P); Delta(X)) = (eps(P) - W V^{-1} eps(X); eps(X)).

    Exact matrix products with the dense blocks (unaugmented)."""
    U, W, V, eP, eX = _dense_blocks(inst)
    Vi = V.inverse()
    k, n = U.nrows, V.nrows
    top = [list(U.row(r)) + list(W.row(r)) for r in range(k)]
    bot = [list(W.T.row(r)) + list(V.row(r)) for r in range(n)]
    N = Matrix(top + bot)
    E = Matrix([[int(r == c) for c in range(k)] + list((-(W @ Vi)).row(r)) for r in range(k)] +
               [[0] * k + [int(r == c) for c in range(n)] for r in range(n)])
    S = U - W @ Vi @ W.T
    want = Matrix([list(S.row(r)) + [0] * n for r in range(k)] + bot)
    g = Vector(list(eP) + list(eX))
    want_g = Vector(list(eP - W @ (Vi @ eX)) + list(eX))
    ok = E @ N == want and E @ g == want_g
    return Outcome(ok, "" if ok else "(2.5) does not follow", {"cameras_block": k, "points_block": n})


@checks("hartley-mundy/equation-2.6", _src(S4, "(2.6)-(2.7)"), "text claim", generate=gen_problem, default_instances=3)
def check_2_6(inst) -> Outcome:
    """(2.6) (U - W V^{-1} W^T) Delta(P) = eps(P) - W V^{-1} eps(X), then (2.7) Delta(X) = V^{-1}(eps(X) - W^T
    Delta(P)), solve the normal equations (2.3) (LM-augmented here: with §2:1.5's redundant parameters the unaugmented
    system is singular).

    Exact: the sparse solution equals the dense solution of the augmented (2.3) (lambda = 10^-3), weights and
    priors included; and it satisfies N' Delta = g."""
    s = _solutions(inst)
    d = s["sparse"].vector(inst["rec"])
    ok = d == s["dense"] and s["Na"] @ d == s["g"]
    return Outcome(ok, "" if ok else "the block solution differs from the dense one", {"counts": s["sparse"].counts})


@checks("hartley-mundy/equation-2.8", _src(S4, "(2.8)-(2.9)"), "text claim", generate=gen_problem, default_instances=3)
def check_2_8(inst) -> Outcome:
    """A = U - W V^{-1} W^T has blocks A_ik = delta_ik U_i - sum_j W_ij V_j^{-1} W_kj^T (2.8), and b = eps(P) - W V^{-1}
    eps(X) has blocks b_i = eps(P_i) - sum_j W_ij V_j^{-1} eps(x_j) (2.9): both computed from (2.4) without forming J or
    (2.3).

    Exact: the blockwise A and b (augmented blocks) equal the dense U' - W V'^{-1} W^T and eps(P) - W V'^{-1}
    eps(X) from the assembled augmented (2.3)."""
    s = _solutions(inst)
    rec = inst["rec"]
    N, g = s["Na"], s["g"]
    k, n = 12 * len(rec.free_cameras), N.nrows
    if k == 0:
        return Outcome(s["sparse"].A.nrows == 0, "", {"free_cameras": 0})
    U, W, V = N[0:k, 0:k], N[0:k, k:n], N[k:n, k:n]
    Vi = V.inverse()
    ok = s["sparse"].A == U - W @ Vi @ W.T and s["sparse"].b == Vector(list(g)[:k]) - W @ (Vi @ Vector(list(g)[k:]))
    return Outcome(ok, "" if ok else "(2.8)/(2.9) differ from the dense Schur complement", {})


@checks("hartley-mundy/equation-2.10", _src(S4, "(2.10)"), "text claim", generate=gen_problem, default_instances=3)
def check_2_10(inst) -> Outcome:
    """The back-substitution (2.7) is done point by point: Delta(x_j) = V_j^{-1}(eps(x_j) - sum_i W_ij^T Delta(P_i)).

    Exact: the blockwise Delta(x_j) equal V'^{-1}(eps(X) - W^T Delta(P)) computed densely."""
    s = _solutions(inst)
    rec = inst["rec"]
    N, g = s["Na"], s["g"]
    k, n = 12 * len(rec.free_cameras), N.nrows
    dP = Vector([x for i in rec.free_cameras for x in s["sparse"].dP[i]])
    V, W = N[k:n, k:n], N[0:k, k:n]
    dX = V.inverse() @ (Vector(list(g)[k:]) - (W.T @ dP if k else Vector([0] * (n - k))))
    ok = Vector([x for j in range(len(rec.points)) for x in s["sparse"].dX[j]]) == dX
    return Outcome(ok, "" if ok else "(2.10) differs from (2.7)", {})


def gen_augmentation(src) -> dict:
    """A problem with a point seen by P_0 only, no priors (a prior on that point would make V_j invertible)."""
    inst = gen_problem(src)
    while not inst["lonely"]:
        inst = gen_problem(src)
    inst["priors"] = None
    return inst


@checks("hartley-mundy/section-2.1.4/augmentation", _src(S4, "extension to LM"), "text claim",
        generate=gen_augmentation, default_instances=2)
def check_augmentation(inst) -> Outcome:
    """For LM one augments J^T J, which amounts to augmenting the U_i and V_j; this makes the V_j invertible even where
    V_j is singular, which is why over-parametrisation need not be avoided.

    Exact, on problems with a point seen by P_0 only (its V_j has rank <= 2): augmenting the assembled (2.3)
    equals assembling the augmented blocks; that V_j is singular and its augmented form invertible (every
    diagonal entry of V_j is positive); N is singular and N' positive definite, so the step is unique."""
    rec, w, pr = inst["rec"], inst["weights"], inst["priors"]
    b0 = ba.normal_blocks(rec, 0, w, pr)
    bl = ba.normal_blocks(rec, LAM, w, pr)
    N0, _ = ba.assemble(b0)
    Nl, _ = ba.assemble(bl)
    p = Parts()
    p.add("augment(N) == assembled augmented blocks", ba.augment(N0, LAM) == Nl)
    V0 = b0.V[0]
    p.add("the lonely point's V_j is singular", V0.det() == 0 and all(V0[k, k] > 0 for k in range(3)))
    p.add("its augmented V_j is invertible", bl.V[0].det() != 0)
    p.add("N singular, N' positive definite", N0.det() == 0 and ba.is_positive_definite(Nl))
    return p.outcome()


@checks("hartley-mundy/section-2.1.4/extensions", _src(S4, "extensions 1 and 2"), "text claim", generate=gen_problem,
        default_instances=5)
def check_extensions(inst) -> Outcome:
    """The method extends to (1) different weights for the measured points and (2) estimated values, with confidence
    weights, for individual camera or point parameters: the block formulas with the weights, and the priors' information
    added to U_i or V_j, still solve the normal equations.

    Exact: with the instance's weights and priors (generated on most instances), the sparse solution equals
    the dense augmented solution of J^T C J Delta = J^T C eps with the priors as extra rows."""
    s = _solutions(inst)
    ok = s["sparse"].vector(inst["rec"]) == s["dense"]
    return Outcome(ok, "" if ok else "weighted / prior block solution differs",
                   {"weighted": inst["weights"] is not None, "priors": list((inst["priors"] or {}).keys())})


def _duplicated(rec: ba.Reconstruction) -> ba.Reconstruction:
    n = len(rec.points)
    obs = dict(rec.observations)
    obs.update({(i, j + n): u for (i, j), u in rec.observations.items()})
    return ba.Reconstruction(rec.cameras, rec.points + rec.points, obs, rec.fixed)


@checks("hartley-mundy/section-2.1.4/linear-cost", _src(S4, "cost of the sparse method"), "text claim",
        generate=gen_plain, default_instances=3)
def check_linear_cost(inst) -> Outcome:
    """A and b are computed without J or (2.3), and the back-substitution point by point: the work is linear in the
    number of points and of observed points (the reduced system has the cameras' size only); with more than 5000 points
    the dense (2.3) would be larger than 15000 x 15000.

    Exact counts of block operations: n V_j inversions, sum_j c_j^2 products in (2.8) (c_j the free cameras
    observing x_j), sum_j c_j in (2.10); duplicating every point (and its observations) doubles each count and
    keeps the reduced dimension 12 (m - 1); the dense size is 3 n + 12 (m - 1) (checked on the instance, and so
    > 15000 for n > 5000)."""
    rec = inst["rec"]
    c = ba.sparse_solve(ba.normal_blocks(rec, LAM)).counts
    c2 = ba.sparse_solve(ba.normal_blocks(_duplicated(rec), LAM)).counts
    free = set(rec.free_cameras)
    cj = [sum(1 for (i, jj) in rec.keys if jj == j and i in free) for j in range(len(rec.points))]
    p = Parts({"counts": c, "doubled": c2})
    p.add("counts", c["V_inversions"] == len(rec.points) and c["reduced_products"] == sum(x * x for x in cj)
          and c["back_substitution_products"] == sum(cj))
    p.add("doubling the points doubles the work", all(c2[k] == 2 * c[k] for k in ("V_inversions", "reduced_products",
                                                                               "back_substitution_products")))
    p.add("reduced dimension unchanged", c2["reduced_dimension"] == c["reduced_dimension"] == 12 * len(free))
    p.add("dense size 3 n + 12 (m - 1)", ba.dense_normal_equations(rec)[0].nrows ==
          ba.unknown_count(len(rec.cameras), len(rec.points), len(rec.fixed)))
    p.add("> 15000 at 5001 points", ba.unknown_count(2, 5001) > 15000)
    return p.outcome()


# =================================================================================================================
# §2:1.5
# =================================================================================================================

def gen_first_camera(src) -> dict:
    inst = gen_plain(src)
    P0 = gen.camera(src, 4) if src.boolean() else _infinite_camera(src)
    inst["P0"] = P0.matrix
    return inst


def _infinite_camera(src):
    """A rank-3 camera [G | t] with det G = 0 (its centre at infinity): the third row of G is the sum of the
    first two."""
    from ...geometry import Camera

    while True:
        g1, g2 = gen.integer_vector(src, 3, 4), gen.integer_vector(src, 3, 4)
        t = gen.integer_vector(src, 3, 4, nonzero=False)
        M = Matrix([list(g1) + [t[0]], list(g2) + [t[1]], list(g1 + g2) + [t[2]]])
        if M.rank() == 3:
            return Camera(M)


def _moved(inst) -> tuple:
    """The instance with its first camera replaced by P0 (a reconstruction H^{-1}-related to a P_0 = [I | 0] one):
    (the reconstruction in the P0 frame, H with P0 H^{-1} ~ [I | 0])."""
    rec = inst["rec"]
    H = ft.complete_to_homography(inst["P0"])
    Hi = H.inverse()
    cams = [inst["P0"]] + [P @ H for P in rec.cameras[1:]]
    pts = [Hi @ Vector(list(x) + [1]) for x in rec.points]
    return cams, pts, H


def _finite_in_p0_frame(inst) -> bool:
    """Every point stays finite in the frame where the first camera is P0."""
    return all(x[3] != 0 for x in _moved(inst)[1])


@checks_under("hartley-mundy/section-2.1.5/first-camera", _src(S5, "P_0 = [I | 0] without loss of generality"),
              "text claim", hypothesis=_finite_in_p0_frame, generate=gen_first_camera, default_instances=5)
def check_first_camera(inst) -> Outcome:
    """Without loss of generality, and without changing the value of the error (2.2), the first camera may be taken to
    be P_0 = [I | 0]: (P_i, x_j) -> (P_i H^{-1}, H x_j) with P_0 H^{-1} = [I | 0].

    Exact: a reconstruction with an arbitrary rank-3 first camera P0 (finite or not) is moved by H (P0 = [I | 0]
    H up to scale, H completing P0) to one with P_0 = [I | 0]; the error (2.2) is the same rational number."""
    cams, pts, H = _moved(inst)
    rec = inst["rec"]
    moved = ba.Reconstruction(cams, pts, rec.observations, rec.fixed)
    back = [P @ H.inverse() for P in cams]
    ok = back[0] == ba.I0 and ba.cost(moved) == ba.cost(rec)
    return Outcome(ok, "" if ok else "the error changed", {"cost": ba.cost(rec), "P0_finite": inst["P0"][:, 0:3].det()
                                                          != 0})


def gen_projective_lm(src) -> dict:
    """m cameras and n points for the float scene (n >= 15, so that 2 m n exceeds the 3 n + 11 m - 15 degrees of
    freedom comfortably), and a seed."""
    return {"m": src.choice((2, 3)), "n": src.integer(15, 20), "seed": src.integer(0, 10 ** 6)}


def _float_scene(inst):
    """A seeded synthetic scene in the frame P_0 = [I | 0]: m cameras K [R | -R c] (K = diag(800, 800, 1)) looking
    at n points 6-10 units away, 1-pixel Gaussian noise."""
    rng = np.random.default_rng(inst["seed"])
    m, n = inst["m"], inst["n"]
    K = np.diag([800.0, 800.0, 1.0])
    cams = []
    for i in range(m):
        a = 0.15 * i
        R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
        c = np.array([2.0 * i, 0.3 * i, 0.0])
        cams.append(K @ np.hstack([R, -(R @ c)[:, None]]))
    X = rng.uniform([-2, -2, 6], [4, 2, 10], (n, 3))
    H = np.vstack([cams[0], [0, 0, 0, 1.0]])
    Hi = np.linalg.inv(H)
    camsP = np.array([C @ Hi for C in cams])
    Xh = np.hstack([X, np.ones((n, 1))]) @ H.T
    XP = Xh[:, :3] / Xh[:, 3:]
    cam, pt = np.repeat(np.arange(m), n), np.tile(np.arange(n), m)
    uv = bf.project(camsP, XP, cam, pt) + rng.normal(0, 1.0, (m * n, 2))
    return camsP, XP, cam, pt, uv, rng


def float_projective_lm(inst) -> FloatOutcome:
    """scipy's least_squares (trf, the sparse pattern, finite differences) from a start perturbed by 10^-4
    (relative) reaches a cost within a factor 3 of the expected sigma^2 (2 m n - (3 n + 11 m - 15)), and never
    above the cost at the true reconstruction."""
    if optional_module("scipy.optimize") is None:
        return FloatOutcome.skipped_for("scipy")
    camsP, XP, cam, pt, uv, rng = _float_scene(inst)
    c0 = camsP.copy()
    c0[1:] *= 1 + rng.normal(0, 1e-4, c0[1:].shape)
    x0 = XP * (1 + rng.normal(0, 1e-3, XP.shape))
    r = bf.projective_bundle_adjustment(c0, x0, cam, pt, uv, max_nfev=200)
    true_cost = float(np.sum(bf.residuals(camsP, XP, cam, pt, uv) ** 2))
    exp = bf.expected_cost(inst["m"], inst["n"], 1.0)
    ok = r.cost <= true_cost * (1 + 1e-9) and r.cost <= 3 * exp + 1e-9 and np.allclose(r.cameras[0], camsP[0])
    return FloatOutcome(bool(ok), f"cost {r.cost:.4g} (start {r.initial_cost:.4g}, truth {true_cost:.4g}, expected "
                                  f"{exp:.4g}), {r.nfev} evaluations, {r.jac_nonzeros} Jacobian nonzeros")


@checks("hartley-mundy/section-2.1.5/projective-lm", _src(S5, "projective reconstruction by LM"), "algorithm",
        generate=gen_projective_lm, default_instances=2, float_check=float_projective_lm)
def check_projective_lm(inst) -> Outcome:
    """Projective reconstruction by LM: the unknowns are the 3D points and the entries of P_i, i > 0, with P_0 = [I | 0]
    fixed; the remaining freedom (redundant parameters) is no problem for LM.

    Exact, on a small rational problem of the same shape (m cameras, P_0 = [I | 0], 8 points): the Jacobian has
    nullity 4 + (m - 1), spanned by the gauge directions (:mod:`exactchiral.estimation.gauge`), while every diagonal
    entry of J^T J is positive, so N' = J^T J + lambda diag(J^T J) is positive definite (x^T N' x = |J x|^2 +
    lambda sum N_ii x_i^2) and the augmented step is unique despite the redundancy; the float check runs the
    minimisation itself."""
    src = gen.RandomSource(inst["seed"])
    prob = gen_problem(src, m=inst["m"], n=8, extras=False)
    rec = prob["rec"]
    nz = gauge.ba_nullity(rec.cameras, rec.points)
    J = ba.jacobian(rec)
    p = Parts({"nullity": nz["nullity"]})
    p.add("nullity 4 + (m - 1), spanned by the gauge", nz["nullity"] == 4 + inst["m"] - 1
          and nz["gauge_spans_null_space"])
    p.add("every column of J is nonzero (diag(J^T J) > 0)", all(any(J[r, c] != 0 for r in range(J.nrows))
                                                               for c in range(J.ncols)))
    return p.outcome()


def gen_plane_check(src) -> dict:
    pts = []
    mode = src.choice(("generic", "through-centre", "collinear"))
    while len(pts) < 3:
        x = Vector(list(gen.integer_vector(src, 3, 4, nonzero=False)) + [src.choice((0, 1, 1, 2))])
        if x.is_zero() or (x[0] == x[1] == x[2] == 0):
            continue
        pts.append(x)
    if mode == "through-centre":
        pts[2] = pts[0] * src.integer(1, 3) + Vector([0, 0, 0, src.integer(-3, 3)])
    elif mode == "collinear":
        pts[2] = pts[0] * src.integer(-2, 2) + pts[1] * src.integer(1, 3)
    if any(x[0] == x[1] == x[2] == 0 for x in pts):
        pts[2] = pts[0] + pts[1] + Vector([1, 0, 0, 0])
    return {"points": pts, "mode": mode}


@checks("hartley-mundy/section-2.1.5/plane-at-infinity-check", _src(S5, "constraining the solution"), "text claim",
        generate=gen_plane_check, default_instances=12, directions={"if": 3, "only_if": 3})
def check_plane_check(inst) -> Outcome:
    """Three points (none the centre of P_0 = [I | 0]) are non-collinear and not coplanar with that centre iff their
    images in P_0 are not collinear -- the easy check the report gives before placing them on the plane at infinity.

    Exact ranks: left side rank[x1; x2; x3; C_0] = 4 (C_0 = (0, 0, 0, 1)), right side det[P_0 x1, P_0 x2,
    P_0 x3] != 0."""
    X = inst["points"]
    left = Matrix.from_rows(X + [Vector([0, 0, 0, 1])]).rank() == 4
    right = Matrix.from_rows([ba.I0 @ x for x in X]).det() != 0
    return iff(left, right, "non-collinear, plane missing C_0 vs images non-collinear", {"mode": inst["mode"]})
