"""Seed 002 (Hartley & Mundy) Part VI §6:3-6:4: direct LM (§6:3.1), the upgrade from projective to Euclidean
(6.5)-(6.9), affine constraints (§6:4.1), the cheiral bound on the plane at infinity (§6:4.2) and the common-axis
remark of §6:4.4.

Instances are exact Euclidean scenes K [R_i | -R_i c_i] (camera 0 = K [I | 0], points in front of every camera) seen
in a projective frame P_i = P^E_i H with H = [[K^{-1}, 0], [v^T, 1]] for a random rational v, and random nonzero
scales of both signs on the cameras and the points (as a reconstruction algorithm returns them).  The
optimisations are float (scipy least_squares through exactchiral.optional): their part is the float check, reported
as skipped without scipy.

Extraction garbles: "P_0 = [A_0 | -A_i t_i]" (§6:4) is -A_0 t_0; "Table 1", "Table 2" are Tables 6.1, 6.2.
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ...calibration import absolute_conic as ac
from ...calibration import euclidean_upgrade as eu
from ...calibration import optimise as opt
from ...calibration import scenes
from ...errors import InputError
from ...numbers import Matrix, Vector, identity, projectively_equal
from ..base import FloatOutcome, Outcome, Source, checks


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _rand_v(src) -> Vector:
    return Vector([fmpq(src.integer(-4, 4), src.integer(3, 9)) for _ in range(3)])


def gen_frame(src, m: int | None = None, n: int = 6) -> dict:
    m = m if m is not None else src.choice((3, 3, 4))
    sc = scenes.euclidean_scene(src, m=m, n=n, first_at_origin=True)
    v = _rand_v(src)
    cs = [1] + [fmpq(src.choice((-3, -2, -1, 1, 2, 5)), src.integer(1, 3)) for _ in range(m - 1)]
    ps = [fmpq(src.choice((-2, -1, 1, 3)), src.integer(1, 2)) for _ in range(n)]
    fr = eu.projective_frame(sc["cameras"], sc["points"], sc["K"], v, camera_scales=cs, point_scales=ps)
    return {**sc, "v": v, "frame": fr, "proj_cameras": fr["cameras"], "proj_points": fr["points"]}


# --- §6:3.1 ------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/section-6.3.1/direct-lm", _src("§6:3.1", "direct Levenberg-Marquardt"), "algorithm",
        generate=lambda src: {**gen_frame(src, m=3, n=6), "float_run": src.integer(0, 1) == 0}, default_instances=4,
        float_check=lambda i: float_direct_lm(i))
def check_direct_lm(inst) -> Outcome:
    """Euclidean reconstruction as y = f(x): the parameters are K, the rotations R_i (three incremental Eulerian angles
    each, R_i = X_i Delta) and the points; the true parameters reproduce the images, LM converges from a close initial
    estimate, and from random guesses it usually fails: it refines, it cannot be used alone.

    Exact part: the model K R_i (x_j - c_i) with R_i = X_i Delta(0, 0, 0) = X_i reproduces every image point of
    the Euclidean scene (projectively equal to P_i x_j), and the problem has 5 + 3 (m - 1) + 3 n unknowns (with
    camera 0 fixed) against 2 m n measurements."""
    K, Rs, cs, pts = inst["K"], inst["rotations"], inst["centres"], inst["points"]
    ok = True
    for A, R, c in zip(inst["cameras"], Rs, cs):
        for x in pts:
            model = K @ R @ (x[0:3] - c)
            ok = ok and projectively_equal(model, A.project(x))
    m, n = len(Rs), len(pts)
    unknowns, measurements = 5 + 3 * (m - 1) + 3 * n, 2 * m * n
    return Outcome(ok and measurements > unknowns, "" if ok else "the model does not reproduce the images",
                   {"unknowns": unknowns, "measurements": measurements})


def float_direct_lm(inst) -> FloatOutcome:
    """From the truth perturbed by 1% the LM of §6:3.1 returns a zero residual; from random guesses (random K near
    identity scale, random rotations and points) it mostly does not."""
    if not inst["float_run"]:
        return None  # one instance in two (the LMs are the slow part of verify)
    if not opt.available():
        return FloatOutcome.skipped_for("scipy")
    rng = np.random.default_rng(len(inst["points"]) * 7919 + int(inst["v"][0].p) + 1000)
    K = inst["K"].to_numpy()
    Rs = [R.to_numpy() for R in inst["rotations"]]
    cs = [c.to_numpy() for c in inst["centres"]]
    X = np.array([x.to_numpy()[:3] for x in inst["points"]])
    ims = [[(K @ R @ (x - c))[:2] / (K @ R @ (x - c))[2] for x in X] for R, c in zip(Rs, cs)]
    K1, R1 = K * 1.01, Rs
    c1 = [cs[0]] + [c * 1.01 for c in cs[1:]]
    c1[1][0] = cs[1][0]
    start = opt.direct_euclidean_lm(ims, K1, R1, c1, X * 1.01, passes=1, max_nfev=1)
    near = opt.direct_euclidean_lm(ims, K1, R1, c1, X * 1.01, passes=2, max_nfev=100)
    from ...calibration.floating import rodrigues
    R0 = [Rs[0]] + [rodrigues(rng.normal(size=3)) for _ in Rs[1:]]
    c0 = [cs[0]] + [rng.normal(size=3) * 5 for _ in cs[1:]]
    c0[1][0] = cs[1][0]
    far = opt.direct_euclidean_lm(ims, np.diag([K[0, 0], K[0, 0], 1.0]), R0, c0, rng.normal(size=X.shape), passes=1,
                                  max_nfev=40)
    ok = near["rms"] < 1e-3 * start["rms"]
    return FloatOutcome(ok, f"from 1% off the truth the image rms falls from {start['rms']:.2e} to {near['rms']:.2e}; "
                            f"from a random guess it ends at {far['rms']:.2e}")


# --- (6.5)-(6.9) -------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-6.5", _src("§6:4", "(6.5)"), "definition", generate=gen_frame, default_instances=15)
def check_6_5(inst) -> Outcome:
    """Two reconstructions with first camera [I | 0] (projective) and K [I | 0] (Euclidean) differ by H^{-1} = [[K, 0],
    [v^T, alpha]], which with alpha = 1 is [[K, 0], [-v^T K, 1]] = [[I, 0], [-v^T, 1]] [[K, 0], [0, 1]]; H = [[K^{-1},
    0], [0, 1]] [[I, 0], [v^T, 1]] and (v^T, 1) is the plane H sends to infinity.

    Exact: the product form of (6.5), H H^{-1} = I, the first projective camera [I | 0], every point of the plane
    (v^T, 1) x = 0 (a basis of it) maps to infinity, and every Euclidean camera is P_i H^{-1} up to its scale."""
    K, v, fr = inst["K"], inst["v"], inst["frame"]
    Hi = eu.upgrade_inverse(K, v)
    prod = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(-v) + [1]]) @ \
        Matrix([list(K.row(0)) + [0], list(K.row(1)) + [0], list(K.row(2)) + [0], [0, 0, 0, 1]])
    H = eu.upgrade_homography(K, v)
    plane = Vector(list(v) + [1])
    to_inf = all((H @ b)[3] == 0 for b in Matrix([list(plane)]).nullspace())
    back = all(projectively_equal(Vector((P.matrix @ Hi).entries()), Vector(E.matrix.entries()))
               for P, E in zip(fr["cameras"], inst["cameras"]))
    ok = Hi == prod and H @ Hi == identity(4) and to_inf and back and H.row(3) == plane
    return Outcome(ok, "" if ok else "(6.5) fails", {"H_inverse": Hi})


@checks("hartley-mundy/equation-6.6", _src("§6:4", "(6.6)"), "proposition", generate=gen_frame, default_instances=15)
def check_6_6(inst) -> Outcome:
    """Writing the projective cameras P_i = [A_i | -A_i t_i], the upgrade requires A_i (I + t_i v^T) K ~ K R_i with R_i
    a rotation, for every i.

    Exact at the true (K, v): K^{-1} A_i (I + t_i v^T) K = lambda_i R_i with R_i R_i^T = I, det R_i = 1 (lambda_i
    rational, of either sign with the camera's scale); and the rotation is the scene's R_i."""
    K, v = inst["K"], inst["v"]
    Ki = K.inverse()
    lams = []
    for P, R in zip(inst["proj_cameras"], inst["rotations"]):
        X = Ki @ eu.conjugate_of_rotation(P, K, v)
        lam = eu.scaled_rotation_factor(X)
        if lam is None or X / lam != R:
            return Outcome(False, f"K^-1 A (I + t v^T) K = {X} is not a multiple of R = {R}", {})
        lams.append(lam)
    return Outcome(True, "", {"lambdas": lams})


@checks("hartley-mundy/equation-6.8", _src("§6:4", "(6.7)-(6.8)"), "algorithm", generate=gen_frame,
        default_instances=12, float_check=lambda i: float_6_8(i))
def check_6_8(inst) -> Outcome:
    """With A_i (I + t_i v^T) K = K'_i R_i (QR) and X_i = K^{-1} K'_i, alpha_i X_i normalised (squared diagonal summing
    to 3, positive determinant), the 8-parameter cost sum_{i>0} ||alpha_i X_i - I||^2 over the 6(N - 1) entries of the
    upper triangles vanishes at the true (K, v) and LM minimises it from a good initial guess.

    Exact at the truth: A_i (I + t_i v^T) K = lambda_i K R_i, so the RQ factor is K'_i = |lambda_i| K (unique with
    positive diagonal), X_i = |lambda_i| I, alpha_i = 1 / |lambda_i| and alpha_i X_i - I = 0; the residual vector
    has 6 (N - 1) entries."""
    K, v = inst["K"], inst["v"]
    Ki = K.inverse()
    res = []
    for P in inst["proj_cameras"][1:]:
        M = eu.conjugate_of_rotation(P, K, v)
        lam = eu.scaled_rotation_factor(Ki @ M)
        Kp = K * abs(lam)
        R = Kp.inverse() @ M  # the orthogonal factor, det = sign(lambda)
        if not (R @ R.T == identity(3)) or lam is None:
            return Outcome(False, "the QR factor at the truth is not |lambda| K", {})
        X = Ki @ Kp
        diag2 = sum(X[k, k] ** 2 for k in range(3))
        alpha = 1 / abs(lam)
        assert alpha ** 2 * diag2 == 3
        E = X * alpha - identity(3)
        res.extend(E[r, c] for r in range(3) for c in range(r, 3))
    ok = all(x == 0 for x in res) and len(res) == 6 * (len(inst["proj_cameras"]) - 1)
    return Outcome(ok, "" if ok else f"residuals {res}", {"residuals": len(res)})


def float_6_8(inst) -> FloatOutcome:
    if not opt.available():
        return FloatOutcome.skipped_for("scipy")
    cams = [P.matrix.to_numpy() for P in inst["proj_cameras"]]
    K, v = inst["K"].to_numpy(), inst["v"].to_numpy()
    r0 = opt.upgrade_residuals(np.concatenate([opt.k_params(K), v]), cams)
    start = K @ np.array([[1.02, 0.01, 0.02], [0, 0.98, -0.01], [0, 0, 1]])
    fit = opt.upgrade_lm(cams, start, v + 0.01 * np.abs(v).max() + 0.001)
    err = np.abs(fit["K"] - K).max() / np.abs(K).max()
    ok = np.abs(r0).max() < 1e-9 and err < 1e-6
    return FloatOutcome(ok, f"float residual at the truth {np.abs(r0).max():.1e}; LM from 2% off: K error {err:.1e}")


@checks("hartley-mundy/equation-6.9", _src("§6:4.1", "(6.9)"), "proposition", generate=gen_frame, default_instances=15)
def check_6_9(inst) -> Outcome:
    """With B_i = alpha_i A_i (I + t_i v^T) (det B_i = 1), (K K^T) B_i^{-T} = B_i (K K^T): nine linear equations in the
    six entries of C = K K^T per view, not enough for one B_i, enough (C up to scale) for two or more; K is then the
    Choleski factor of C.

    Exact: KK^T solves the system of every B_i; for one B_i the null space has dimension 2 (spanned by KK^T and
    (K r)(K r)^T, r the rotation axis); for all the B_i (distinct axes) it is one-dimensional and its element with
    c_33 = 1 is KK^T, whose reversed Cholesky factor is K exactly."""
    K, v, cams = inst["K"], inst["v"], inst["proj_cameras"]
    try:
        Bs = eu.b_matrices(cams, v)
    except InputError as e:
        return Outcome(False, f"B_i not a rational multiple of a conjugate of a rotation: {e}", {})
    C = ac.diac(K)
    X = ac.diac_invariance_system(Bs)
    solves = (X @ ac.symmetric_entries(C)).is_zero() and all(B.det() == 1 for B in Bs)
    one = eu.calibration_from_conjugates(Bs[:1])
    axis = (inst["rotations"][1] - identity(3)).nullspace()[0]
    h = K @ axis
    hh = ac.symmetric_entries(h.column() @ h.row())
    span_ok = one.nullity == 2 and Matrix.from_rows([ac.symmetric_entries(b) for b in one.basis] + [hh]).rank() == 2
    allb = eu.calibration_from_conjugates(Bs)
    ok = solves and span_ok and allb.nullity == 1 and allb.C == C and allb.K == K
    return Outcome(ok, "" if ok else f"one B: nullity {one.nullity}; all: nullity {allb.nullity}, K {allb.K}",
                   {"nullity_one_view": one.nullity, "nullity_all": allb.nullity, "K": allb.K, "rows": X.nrows})


# --- §6:4.1: affine constraints -------------------------------------------------------------------------------

def check_affine(inst) -> Outcome:
    """Three independent pairs of parallel lines determine the plane at infinity of a projective reconstruction (the
    points where they meet lie on it), as does a known ratio OA / OB = a / b of collinear points (the point of parameter
    infinity when O, A, B get 0, a, b).

    Exact in the projective frame: three pairs of parallel scene lines (through random scene points, three
    independent directions) meet in three points that span the plane (v^T, 1); and for collinear O, A, B with
    known OA / OB = a / b, the point of parameter infinity of the projective parametrisation with O, A, B at 0, a, b
    lies on (v^T, 1) too."""
    H = inst["frame"]["H"]
    Hi = H.inverse()
    plane = Vector(list(inst["v"]) + [1])
    dirs = [Vector([1, 0, 2]), Vector([0, 1, -1]), Vector([2, -1, 1])]
    pts = [Vector([1, 2, 3]), Vector([-2, 1, 0]), Vector([0, -3, 1]), Vector([3, 3, -2])]
    meets = []
    for d in dirs:
        lines = []
        for p in pts[:2]:
            q1, q2 = Vector(list(p) + [1]), Vector(list(p + d) + [1])
            lines.append((Hi @ q1, Hi @ q2))  # the line in the projective frame, through two of its points
        meets.append(_meet(*lines[0], *lines[1]))
        pts = pts[1:] + pts[:1]
    span_ok = all(m is not None and plane.dot(m) == 0 for m in meets) and Matrix.from_rows(meets).rank() == 3
    a, b = fmpq(2), fmpq(5)
    O, D = Vector([1, -1, 2]), Vector([3, 1, -2])
    o, pa, pb = (Hi @ Vector(list(O + D * s) + [1]) for s in (fmpq(0), a, b))
    inf = _point_at_parameter_infinity(o, pa, pb, a, b)
    ok = span_ok and plane.dot(inf) == 0
    return Outcome(ok, "" if ok else f"meets {meets}, point at infinity {inf}", {"meets": meets, "infinity": inf})


def _meet(p1, p2, q1, q2):
    """The intersection of the coplanar lines p1p2 and q1q2 of P^3 (exactly), or None."""
    M = Matrix.from_columns([p1, p2, -q1, -q2])
    ns = M.nullspace()
    if len(ns) != 1:
        return None
    s = ns[0]
    return p1 * s[0] + p2 * s[1]


def _point_at_parameter_infinity(o, pa, pb, a, b):
    """The point with parameter infinity on the line through o, pa, pb when O, A, B have parameters 0, a, b: in the
    basis (o, pa) write pb = l o + m pa; the projective map t -> (c1 (t - a) : c2 t) sends 0, a, b to o, pa, pb
    when c1 / c2 = l b / (m (b - a)); t = infinity gives c1 o + c2 pa."""
    M = Matrix.from_columns([o, pa])
    coef = (M.T @ M).solve(M.T @ pb)
    l, m = coef
    assert M @ coef == pb
    c1, c2 = l * b / (m * (b - a)), fmpq(1)
    return o * c1 + pa * c2


checks("hartley-mundy/section-6.4.1/affine-constraints",
       _src("§6:4.1", "Euclidean reconstruction from affine "
                      "constraints"),
       "text claim", generate=gen_frame, default_instances=10)(check_affine)


# --- §6:4.2: the plane at infinity from cheirality ------------------------------------------------------------

@checks("hartley-mundy/section-6.4.2/cheiral-bound", _src("§6:4.2-6:4.3", "quasi-affine reconstruction"), "text claim",
        generate=lambda src: gen_frame(src, n=7), default_instances=10)
def check_cheiral_bound(inst) -> Outcome:
    """The true plane at infinity (v^T, 1) satisfies the cheiral inequalities of the projective reconstruction (§4:7):
    it lies in the convex region of v they define, which the LP of step 2 finds a point of and which bounds the entries
    of v.

    Exact, with the Part IV solver: signed reconstruction -> strict systems T_1 / T_2 in h, rewritten in v with
    h_4 fixed by the first camera; the true v satisfies every inequality of one of them strictly, the solver's h
    gives a v satisfying one of them, and the exact LP bounds on v_j over that region (where they are finite)
    contain the true v_j."""
    cams, pts, v = inst["proj_cameras"], inst["proj_points"], inst["v"]
    reg = eu.cheiral_region(cams, pts)
    containing = [name for name, (G, g) in reg.systems.items() if all(x > 0 for x in (G @ v - g))]
    v_lp = eu.plane_from_cheirality(cams, pts)
    lp_in = any(all(x > 0 for x in (G @ v_lp - g)) for G, g in reg.systems.values())
    if not containing:
        return Outcome(False, "the true plane at infinity violates the cheiral inequalities", {"systems":
                                                                                                 list(reg.systems)})
    G, g = reg.systems[containing[0]]
    bounds = eu.plane_at_infinity_bounds(G, g)
    inside = all((lo is None or lo <= v[j]) and (hi is None or v[j] <= hi) for j, (lo, hi) in enumerate(bounds))
    ok = lp_in and inside
    return Outcome(ok, "" if ok else f"LP v in region {lp_in}; bounds {bounds} for v = {v}",
                   {"system": containing[0], "bounds": bounds, "v_true": v, "v_lp": v_lp})


# --- §6:4.4: rotations about a common axis -------------------------------------------------------------------

def gen_common_axis(src) -> dict:
    common = src.boolean()
    K = scenes.random_calibration(src)
    axis = Vector([src.integer(-2, 2), src.integer(-2, 2), src.integer(1, 3)])
    rots = [identity(3)]
    for _ in range(2):
        rots.append(scenes.cayley(axis * fmpq(src.integer(1, 5), src.integer(2, 7))) if common
                    else scenes.random_cayley(src))
    v = _rand_v(src)
    cams = []
    for R in rots:
        c = Vector([fmpq(src.integer(-4, 4), 2) for _ in range(3)]) if len(cams) else Vector([0, 0, 0])
        cams.append(scenes.euclidean_camera(K, R, c))
    H = eu.upgrade_homography(K, v)
    proj = [A.matrix @ H for A in cams]
    return {"K": K, "v": v, "common": common, "rotations": rots, "proj_cameras": proj}


@checks("hartley-mundy/section-6.4.4/common-axis", _src("§6:4.4", "solution with real data"), "text claim",
        generate=gen_common_axis, default_instances=16, directions={"if": 5, "only_if": 5})
def check_common_axis(inst) -> Outcome:
    """When all the camera rotations are about a common axis the problem is not well posed (the scene may be expanded
    along the axis): (6.9) then leaves a pencil K K^T + t (K r)(K r)^T of solutions, while rotations about different
    axes determine C.

    Exact both ways (three views): the null space of (6.9) at the true v has dimension 2 iff the two rotations
    share their axis r, and then it is spanned by K K^T and (K r)(K r)^T (dimension 1 otherwise)."""
    Bs = eu.b_matrices(inst["proj_cameras"], inst["v"])
    ans = eu.calibration_from_conjugates(Bs)
    axes = [(R - identity(3)).nullspace()[0] for R in inst["rotations"][1:]]
    shared = Matrix.from_rows(axes).rank() == 1
    if shared:
        h = inst["K"] @ axes[0]
        span = [ac.symmetric_entries(ac.diac(inst["K"])), ac.symmetric_entries(h.column() @ h.row())]
        ok = ans.nullity == 2 and Matrix.from_rows([ac.symmetric_entries(b) for b in ans.basis] + span).rank() == 2
    else:
        ok = ans.nullity == 1
    return Outcome(ok, "" if ok else f"shared axis {shared}, nullity {ans.nullity}", {"nullity": ans.nullity},
                   direction="only_if" if shared else "if")
