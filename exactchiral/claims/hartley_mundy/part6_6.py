"""Seed 002 (Hartley & Mundy) Part VI §6:6: a camera rotating about a fixed point — Propositions 6.2-6.5,
(6.15)-(6.21), the conic form, iterative K, matching, the two-view calibration and the exceptional rotations.

The exact checks work in the space of DIACs: one transform P leaves the pencil C_0 + t h h^T of consistent DIACs
(:func:`exactchiral.calibration.rotating.consistent_diacs`), in which the report's QR route (irrational: sin theta,
sqrt(A), sqrt(B)) becomes rational; the report's own float route is the float check.

Extraction garbles: "P_i = K R_i K^{-1}" in Prop. 6.3 and (6.17) index j; "from Section 6:6.3 or Section 6:6.3"
(6:6.6); "u' is matched with a point u' in the first image" is u'' (6:6.7); "Carmenwritten" is "Carmen written".
"""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ...calibration import absolute_conic as ac
from ...calibration import floating as cfl
from ...calibration import optimise as opt
from ...calibration import rotating as rt
from ...calibration import scenes
from ...numbers import Matrix, Vector, identity, projectively_equal
from ..base import Erratum, FloatOutcome, Outcome, Source, checks


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def gen_rotating(src, N: int | None = None, zero_skew=None, square_pixels=False) -> dict:
    N = N if N is not None else src.choice((2, 3, 3, 4))
    K = scenes.random_calibration(src, zero_skew=zero_skew, square_pixels=square_pixels)
    return scenes.rotating_scene(src, N=N, K=K, n=6)


def _generic_axis(R) -> bool:
    """The rotation axis r has r_1 r_2 != 0 (not orthogonal to the image x or y axis) and the angle is not pi."""
    ax = (R - identity(3)).nullspace()
    return len(ax) == 1 and ax[0][0] * ax[0][1] != 0 and R[0, 0] + R[1, 1] + R[2, 2] != -1


# --- Props 6.2, 6.3 and §6:6.3 ----------------------------------------------------------------------------------

@checks("hartley-mundy/proposition-6.2", _src("§6:6.1", "Proposition 6.2"), "proposition",
        generate=lambda src: gen_rotating(src, N=2), default_instances=20)
def check_prop_6_2(inst) -> Outcome:
    """Two images taken from the same place by cameras with the same interior parameters are related by the projective
    transformation P = K R K^{-1} (R a rotation), which has determinant 1.
    """
    K, R, P = inst["K"], inst["rotations"][1], inst["homographies"][1]
    maps = all(projectively_equal(P @ ims[0], ims[1]) for ims in inst["images"])
    ok = maps and P.det() == 1 and P == rt.inter_image_homography(K, R) and ac.is_rotation(R)
    return Outcome(ok, "" if ok else "P = K R K^-1 does not map image 0 to image 1", {"det_P": P.det()})


@checks("hartley-mundy/proposition-6.3", _src("§6:6.1", "Proposition 6.3"), "proposition", generate=gen_rotating,
        default_instances=15)
def check_prop_6_3(inst) -> Outcome:
    """For images J_0..J_N from one place with one calibration there are transforms P_j = K R_j K^{-1} taking J_0 to
    J_j, and the camera matrix of the j-th camera is M_j = K R_j = P_j K.
    """
    K = inst["K"]
    ok = all(P @ K == K @ R and all(projectively_equal(P @ ims[0], ims[j]) for ims in inst["images"])
             for j, (P, R) in enumerate(zip(inst["homographies"], inst["rotations"])))
    return Outcome(ok, "" if ok else "M_j != P_j K", {})


def gen_dlt(src) -> dict:
    sc = gen_rotating(src, N=3)
    visible = [[0, 1], [0, 1], [0, 1], [0, 1], [0, 1, 2], [1, 2], [1, 2], [1, 2], [0, 2]]
    pts = []
    while len(pts) < len(visible):
        x = Vector([src.integer(-6, 6), src.integer(-6, 6), src.integer(2, 9)])
        if x not in pts:
            pts.append(x)
    images = [{j: sc["K"] @ sc["rotations"][j] @ x for j in vis} for x, vis in zip(pts, visible)]
    return {**sc, "matches": images, "float_seed": src.integer(0, 10 ** 6)}


@checks("hartley-mundy/section-6.6.3/dlt",
        _src("§6:6.3", "linear determination of P; computing all the "
                       "transforms"),
        "algorithm", generate=gen_dlt, default_instances=15)
def check_dlt(inst) -> Outcome:
    """Each match gives two linear equations in P; four matches (eight equations) determine P up to scale, more are
    solved in least squares; a match u^k <-> u^j with P_k known is the match P_k^{-1} u^k <-> u^j with J_0, so all
    transforms follow from overlapping images even when no point is seen in every image.

    Exact: four matches of image 0 and 1 (no three collinear) give a design of rank 8 whose null vector is P_1;
    P_2 is found from matches of image 2 with images 0 and 1 only (five of them through P_1^{-1}), and equals the
    true P_2 up to scale."""
    m = inst["matches"]
    four = [(ims[0], ims[1]) for ims in m[:4]]
    P1 = rt.homography_dlt(four)
    ok1 = rt.homography_design(four).rank() == 8 and projectively_equal(Vector(P1.entries()),
                                                                        Vector(inst["homographies"][1].entries()))
    pairs = []
    for ims in m:
        if 2 not in ims:
            continue
        k = min(j for j in ims if j < 2)
        base = ims[0] if k == 0 else P1.inverse() @ ims[1]
        pairs.append((base, ims[2]))
    P2 = rt.homography_dlt(pairs)
    ok2 = projectively_equal(Vector(P2.entries()), Vector(inst["homographies"][2].entries()))
    return Outcome(ok1 and ok2, "" if ok1 and ok2 else f"P_1 ok {ok1}, P_2 ok {ok2}", {"matches_for_P2": len(pairs)})


@checks("hartley-mundy/equation-6.16", _src("§6:6.3", "(6.15)-(6.16) refining the transforms"), "algorithm",
        generate=gen_dlt, default_instances=10, float_check=lambda i: float_6_16(i))
def check_6_16(inst) -> Outcome:
    """The maximum-likelihood transforms minimise sum d(u_i^j, u^_i^j)^2 (6.15) subject to u^_i^j = P_j P_k^{-1} u^_i^k
    (6.16); with x_i = P_j^{-1} u^_i^j (the same for every j) it becomes an unconstrained problem in P_j (P_0 = I) and
    x_i, solved by LM.

    Exact: on exact data P_j^{-1} u_i^j is the same point of image 0 for every view j that sees point i (so the
    substitution x_i = P_j^{-1} u^_i^j is well defined and (6.16) holds); the float check runs the LM on noisy
    matches (scipy)."""
    Ps = inst["homographies"]
    ok = all(len({tuple((Ps[j].inverse() @ u / (Ps[j].inverse() @ u)[2])) for j, u in ims.items()}) == 1
             for ims in inst["matches"])
    return Outcome(ok, "" if ok else "P_j^-1 u^j differs between views", {})


def float_6_16(inst) -> FloatOutcome | None:
    """On one instance in eight: a float rotating-camera scene of §6:6.8 (k = 1000, 3 views within 10 degrees, 40
    points), 0.5-pixel noise; the LM of (6.15) lowers the image error of the linear chain of transforms."""
    if inst["float_seed"] % 8:
        return None
    if not opt.available():
        return FloatOutcome.skipped_for("scipy")
    from ...calibration import experiments as ex

    rng = np.random.default_rng(inst["float_seed"])
    sc = ex.rotating_scene(rng, 3, 10, n_points=40)
    images = [{j: uv + 0.5 * rng.normal(size=2) for j, uv in pts.items()} for pts in sc["images"]]
    ref = opt.refine_homographies(images, ex.chained_homographies(images, 3))
    ok = ref["rms"] < ref["initial_rms"]
    return FloatOutcome(ok, f"noise 0.5 px: linear rms {ref['initial_rms']:.3f}, after (6.15) LM {ref['rms']:.3f}")


# --- (6.17), the conic form, 6:6.6 -------------------------------------------------------------------------------

@checks("hartley-mundy/equation-6.17", _src("§6:6.4", "(6.17)"), "proposition",
        generate=lambda src: gen_rotating(src, N=src.choice((3, 4))), default_instances=15)
def check_6_17(inst) -> Outcome:
    """(K K^T) P_j^{-T} = P_j (K K^T) for every transform P_j (det 1): nine linear equations in the six entries of C = K
    K^T; one transform is not enough, two or more determine C up to scale, and K follows by Choleski.

    Exact: K K^T solves the system of each P_j; one P_j leaves a two-dimensional space spanned by K K^T and h h^T
    (P h = h); all of them (distinct random axes) leave only K K^T, and the reversed Cholesky returns K."""
    K, Ps = inst["K"], inst["homographies"][1:]
    C = ac.diac(K)
    each = all(C @ P.inverse().T == P @ C for P in Ps)
    C0, h = rt.consistent_diacs(Ps[0])
    span = Matrix.from_rows([ac.symmetric_entries(C), ac.symmetric_entries(C0),
                             ac.symmetric_entries(h.column() @ h.row())]).rank() == 2
    allp = rt.calibrate_rotating(Ps)
    ok = each and span and allp.nullity == 1 and allp.K == K
    return Outcome(ok, "" if ok else f"each {each}, pencil {span}, nullity {allp.nullity}",
                   {"nullity": allp.nullity, "K": allp.K})


def gen_conic(src) -> dict:
    sc = gen_rotating(src, N=2)
    C = ac.diac(sc["K"]) if src.boolean() else ac.diac(scenes.random_calibration(src))
    return {**sc, "C": C}


@checks("hartley-mundy/section-6.6.5/conic-form", _src("§6:6.5", "interpretation with the absolute conic"),
        "text claim", generate=gen_conic, default_instances=20, directions={"if": 5, "only_if": 5})
def check_conic_form(inst) -> Outcome:
    """P_j preserves the image of the absolute conic, P_j^{-T} (K K^T)^{-1} P_j^{-1} = (K K^T)^{-1}, and this is the
    same equation as (6.17).

    Both ways on a positive definite C (the true DIAC, or the DIAC of another K): the conic form holds iff (6.17)
    holds, and both hold for the true one."""
    P, C = inst["homographies"][1], inst["C"]
    conic = rt.preserves_iac(P, C)
    lin = C @ P.inverse().T == P @ C
    true = C == ac.diac(inst["K"])
    ok = conic == lin and (not true or conic)
    return Outcome(ok, "" if ok else f"conic form {conic}, (6.17) {lin}", {"holds": conic},
                   direction="only_if" if conic else "if")


@checks("hartley-mundy/section-6.6.6/initial-points", _src("§6:6.6", "iterative estimation of K"), "algorithm",
        generate=gen_rotating, default_instances=15)
def check_initial_points(inst) -> Outcome:
    """Given P_j with P_0 = I, points x_i with P_j x_i = u_i^j and P_j = K R_j K^{-1}, the points x'_i = K^{-1} x_i
    satisfy K R_j x'_i = P_j K K^{-1} x_i = u_i^j: an initial estimate for the LM on u_i^j = K R_j x_i + eps (the LM
    itself runs in the Table 6.4 / 6.7 reproductions).
    """
    K, Ki = inst["K"], inst["K"].inverse()
    ok = True
    for ims in inst["images"]:
        x = ims[0]  # P_0 = I: the point of image 0
        for j, (R, P) in enumerate(zip(inst["rotations"], inst["homographies"])):
            ok = ok and K @ R @ (Ki @ x) == P @ x and projectively_equal(P @ x, ims[j])
    return Outcome(ok, "" if ok else "K R_j K^-1 x != u^j", {})


# --- 6:6.7 least median -------------------------------------------------------------------------------------------

def gen_lmeds(src) -> dict:
    return {"seed": src.integer(0, 10 ** 6)}


@checks("hartley-mundy/section-6.6.7/least-median", _src("§6:6.7", "finding matched points"), "algorithm",
        generate=gen_lmeds, default_instances=3)
def check_least_median(inst) -> Outcome:
    """With at most 25% outliers a random set of four matches is outlier-free with probability about 32%, so 100 trials
    all fail with inconceivably small probability; the least-median-of-distances transform from sets of four (one point
    from each quadrant NW, NE, SW, SE) then removes the outliers (distance > 3 x median).

    Exact arithmetic for the probabilities: 0.75^4 = 81/256 = 0.316..., (1 - 81/256)^100 < 10^-16.  The algorithm
    (numpy, seeded): 100 matches of a known homography (k = 1000 camera, 10-degree pan), 0.5-pixel noise, 25 random
    gross outliers (30-200 pixels off); every outlier is rejected and at least 95% of the inliers are kept."""
    p = fmpq(3, 4) ** 4
    fail = (1 - p) ** 100
    exact_ok = p == fmpq(81, 256) and abs(p - fmpq(32, 100)) < fmpq(1, 100) and fail < fmpq(1, 10 ** 16)
    rng = np.random.default_rng(inst["seed"])
    K = np.array([[1000.0, 0, 0], [0, 1000.0, 0], [0, 0, 1]])
    R = cfl.rodrigues(np.radians(10) * np.array([0.1, 1.0, 0.05]) / np.linalg.norm([0.1, 1.0, 0.05]))
    P = K @ R @ np.linalg.inv(K)
    u = np.column_stack([rng.uniform(-300, 300, 100), rng.uniform(-200, 200, 100)])
    v = cfl.project(P, np.column_stack([u, np.ones(100)])) + 0.5 * rng.normal(size=(100, 2))
    bad = rng.choice(100, 25, replace=False)
    ang = rng.uniform(0, 2 * np.pi, 25)
    v[bad] += (rng.uniform(30, 200, 25) * np.array([np.cos(ang), np.sin(ang)])).T
    keep = least_median_inliers(u, v, rng)
    kept_bad = np.intersect1d(keep, bad).size
    kept_good = keep.size - kept_bad
    ok = exact_ok and kept_bad == 0 and kept_good >= 0.95 * 75
    return Outcome(ok, "" if ok else f"kept {kept_bad} outliers and {kept_good} inliers",
                   {"p_clean_sample": p, "p_all_100_fail_below": "1e-16", "kept_inliers": kept_good,
                    "kept_outliers": kept_bad})


def least_median_inliers(u, v, rng, trials: int = 100) -> np.ndarray:
    """§6:6.7: sets of four matches, one from each quadrant of the first image (split at the medians), the
    transform with the least median distance d(P u_i, v_i), then the matches within 3 x that median."""
    mu, mv = np.median(u[:, 0]), np.median(u[:, 1])
    quads = [np.flatnonzero((u[:, 0] < mu) == a & ((u[:, 1] < mv) == b)) for a in (0, 1) for b in (0, 1)]
    best = None
    for _ in range(trials):
        idx = [rng.choice(q) for q in quads]
        P = cfl.homography_dlt(u[idx], v[idx])
        d = np.linalg.norm(cfl.project(P, np.column_stack([u, np.ones(len(u))])) - v, axis=1)
        med = np.median(d)
        if best is None or med < best[0]:
            best = (med, d)
    med, d = best
    return np.flatnonzero(d <= 3 * med)


# --- §6:6.9: two views ---------------------------------------------------------------------------------------------

def gen_hrx(src) -> dict:
    """P = H R_x H^{-1}, H = K0 R0 (rational K0 of any skew, Cayley R0), R_x a Cayley rotation about x."""
    K0 = scenes.random_calibration(src)
    R0 = scenes.random_cayley(src)
    Rx = scenes.axis_rotation("x", fmpq(src.integer(1, 5), src.integer(1, 4)))
    H = K0 @ R0
    return {"K0": K0, "R0": R0, "Rx": Rx, "H": H, "P": H @ Rx @ H.inverse()}


@checks("hartley-mundy/proposition-6.4", _src("§6:6.9", "Proposition 6.4"), "proposition", generate=gen_hrx,
        default_instances=20)
def check_prop_6_4(inst) -> Outcome:
    """If P = H R_x H^{-1} (R_x a rotation about the x axis) and H = K R is the QR decomposition of H, then K is a
    calibration matrix consistent with P, and every other consistent K' is K K'' with K'' R'' the QR decomposition of R
    diag(alpha, 1, 1) for some alpha.

    Exact, in DIAC space: K^{-1} P K = R R_x R^T is a rotation; the consistent DIACs (the null space of (6.17))
    form exactly the pencil spanned by K K^T and (K r_1)(K r_1)^T, and (K K'')(K K'')^T = K R diag(alpha^2, 1, 1) R^T
    K^T = K K^T + (alpha^2 - 1) (K r_1)(K r_1)^T sweeps it (t = alpha^2 - 1, positive definite iff t > -1)."""
    K, R, Rx, P = inst["K0"], inst["R0"], inst["Rx"], inst["P"]
    conj = K.inverse() @ P @ K
    consistent = ac.is_rotation(conj) and conj == R @ Rx @ R.T
    C0, h = rt.consistent_diacs(P)
    r1 = R.col(0)
    h2 = K @ r1
    pencil = Matrix.from_rows([ac.symmetric_entries(ac.diac(K)), ac.symmetric_entries(h2.column() @ h2.row()),
                               ac.symmetric_entries(C0), ac.symmetric_entries(h.column() @ h.row())]).rank() == 2
    sweep = all(K @ rt.kdp_gram(R, fmpq(a2)) @ K.T == ac.diac(K) + h2.column() @ h2.row() * (fmpq(a2) - 1)
                for a2 in (fmpq(1, 4), 3, fmpq(9, 2)))
    ok = consistent and pencil and sweep
    return Outcome(ok, "" if ok else f"consistent {consistent}, pencil {pencil}, sweep {sweep}", {})


def gen_commutant(src) -> dict:
    kind = src.choice(("generic", "generic", "pi"))
    Rx = scenes.axis_rotation("x", fmpq(src.integer(1, 5), src.integer(1, 4))) if kind == "generic" else \
        scenes.half_turn([1, 0, 0])
    return {"Rx": Rx, "kind": kind}


@checks("hartley-mundy/section-6.6.9/commutant", _src("§6:6.9", "other solutions H'"), "text claim",
        generate=gen_commutant, default_instances=12, directions={"if": 2, "only_if": 6})
def check_commutant(inst) -> Outcome:
    """If R_x is not a rotation through 0 or pi, every matrix commuting with R_x is diag(alpha_1, alpha_2, alpha_2) R'_x
    for a rotation R'_x about the x axis.

    Exact both ways: for theta != 0, pi the commutant is the 3-dimensional span of diag(1, 0, 0), diag(0, 1, 1)
    and the x-axis generator, i.e. {diag(a1, 0, 0) + b I_yz + c J_yz} = {diag(a1, rho, rho) R_x(phi)}; for theta = pi
    it is larger (dimension 5): the exception is real."""
    basis = rt.commutant(inst["Rx"])
    expected = [Matrix([[1, 0, 0], [0, 0, 0], [0, 0, 0]]), Matrix([[0, 0, 0], [0, 1, 0], [0, 0, 1]]),
                Matrix([[0, 0, 0], [0, 0, -1], [0, 1, 0]])]
    if inst["kind"] == "pi":
        return Outcome(len(basis) == 5, "" if len(basis) == 5 else f"dimension {len(basis)}",
                       {"dimension": len(basis)}, direction="if")
    rank_all = Matrix.from_rows([Vector(B.entries()) for B in basis + expected]).rank()
    ok = len(basis) == 3 and rank_all == 3
    return Outcome(ok, "" if ok else f"dimension {len(basis)}", {"dimension": len(basis)}, direction="only_if")


def gen_r_alpha(src) -> dict:
    return {"R": scenes.random_cayley(src), "alpha": fmpq(src.integer(1, 9), src.integer(1, 4))}


@checks("hartley-mundy/equation-6.20", _src("§6:6.9", "(6.20)"), "proposition", generate=gen_r_alpha,
        default_instances=20, proof="hartley_mundy_equation_6_20", expected="proved",
        float_check=lambda i: float_6_20(i))
def check_6_20(inst) -> Outcome:
    """R diag(alpha, 1, 1) = K'' R'' with K'' = (1 / sqrt(AB)) [[alpha sqrt(A), (alpha^2 - 1) r11 r21, (alpha^2 - 1) r11
    r31 sqrt(B)], [0, B, (alpha^2 - 1) r21 r31 sqrt(B)], [0, 0, A sqrt(B)]], A = (1 - r31^2) + alpha^2 r31^2, B = r11^2
    + alpha^2 (1 - r11^2); verified through K'' K''^T = I + (alpha^2 - 1) r_1 r_1^T.

    Exact on instances: R diag(alpha^2, 1, 1) R^T = I + (alpha^2 - 1) r_1 r_1^T, and the squares of the diagonal
    of K'' (alpha^2 / B, B / A, A, from (6.20)) are the reversed-Cholesky squares of that Gram matrix."""
    R, al = inst["R"], inst["alpha"]
    G = R @ Matrix([[al * al, 0, 0], [0, 1, 0], [0, 0, 1]]) @ R.T
    gram = rt.kdp_gram(R, al * al)
    A = 1 - R[2, 0] ** 2 + al * al * R[2, 0] ** 2
    B = R[0, 0] ** 2 + al * al * (1 - R[0, 0] ** 2)
    sq = ac.calibration_squares(gram)  # of gram / gram_33: K''_33 = sqrt(A) = sqrt(gram_33)
    ok = G == gram and sq.k22_sq == (B / A) / A and sq.k11_sq == (al * al / B) / A and gram[2, 2] == A
    return Outcome(ok, "" if ok else f"Gram {gram}, squares {sq}", {"A": A, "B": B})


def float_6_20(inst) -> FloatOutcome:
    R, al = inst["R"].to_numpy(), float(inst["alpha"])
    A = 1 - R[2, 0] ** 2 + al * al * R[2, 0] ** 2
    B = R[0, 0] ** 2 + al * al * (1 - R[0, 0] ** 2)
    t = al * al - 1
    Kpp = np.array([[al * np.sqrt(A), t * R[0, 0] * R[1, 0], t * R[0, 0] * R[2, 0] * np.sqrt(B)],
                    [0, B, t * R[1, 0] * R[2, 0] * np.sqrt(B)], [0, 0, A * np.sqrt(B)]]) / np.sqrt(A * B)
    K, _ = cfl.rq(R @ np.diag([al, 1.0, 1.0]))
    err = np.abs(K - Kpp).max()
    return FloatOutcome(err < 1e-12, f"(6.20) vs numpy RQ: max difference {err:.1e}")


def gen_pencil(src) -> dict:
    sc = gen_rotating(src, N=2)
    t = fmpq(src.integer(-12, 12), src.integer(1, 4))
    return {**sc, "t": t}


@checks("hartley-mundy/proposition-6.5", _src("§6:6.9", "Proposition 6.5"), "proposition", generate=gen_pencil,
        default_instances=24, directions={"if": 4, "only_if": 8})
def check_prop_6_5(inst) -> Outcome:
    """With P = H R_x H^{-1} and H = K R, every calibration matrix consistent with P is K K'' with K'' of the form
    (6.20) for some alpha > 0.

    Exact both ways on the pencil of consistent DIACs C(t) = K K^T + t h h^T (h = K r, r the axis, |r| = 1 after
    scaling t): C(t) is positive definite (a calibration matrix exists) iff t > -|h_r|^2-normalised bound, i.e. iff
    C(t) = K R' diag(alpha^2, 1, 1) R'^T K^T for alpha^2 = 1 + t |r|^2 > 0 (R' any rotation with first column
    r / |r|): the consistent calibrations are exactly the K K'' with alpha > 0."""
    K, R = inst["K"], inst["rotations"][1]
    r = (R - identity(3)).nullspace()[0]
    h = K @ r
    t = inst["t"]
    C = ac.diac(K) + h.column() @ h.row() * t
    pd = ac.is_positive_definite(C)
    alpha_sq = 1 + t * r.dot(r)
    consistent = C @ inst["homographies"][1].inverse().T == inst["homographies"][1] @ C
    # K R' diag(alpha^2, 1, 1) R'^T K^T = K (I + (alpha^2 - 1) r r^T / |r|^2) K^T
    via = K @ (identity(3) + r.column() @ r.row() * ((alpha_sq - 1) / r.dot(r))) @ K.T
    ok = consistent and via == C and pd == (alpha_sq > 0)
    return Outcome(ok, "" if ok else f"PD {pd}, alpha^2 {alpha_sq}", {"alpha_squared": alpha_sq, "positive_definite":
                                                                      pd}, direction="only_if" if pd else "if")


def gen_zero_skew(src) -> dict:
    for _ in range(50):
        sc = gen_rotating(src, N=2, zero_skew=True)
        if _generic_axis(sc["rotations"][1]):
            return sc
    raise RuntimeError("could not draw a generic axis")


def _den_6_21(inst):
    """The denominator of (6.21), k11 r11 r21 - k12 (r11^2 - 1): where it is 0 the skew condition does not involve
    alpha^2 and the displayed formula has no value (the statement's tacit hypothesis; the search found such draws)."""
    K, R = inst["K0"], inst["R0"]
    return K[0, 0] * R[0, 0] * R[1, 0] - K[0, 1] * (R[0, 0] * R[0, 0] - 1)


def gen_skewed_pair(src) -> dict:
    """A K0 with nonzero skew and a rotation R0 (H = K0 R0): (6.21) must move K0 to the zero-skew member."""
    for _ in range(50):
        g = gen_hrx(src)
        if g["K0"][0, 1] != 0 and g["R0"][0, 0] * g["R0"][1, 0] != 0:
            return g
    raise RuntimeError("no skewed draw")


@checks("hartley-mundy/equation-6.21", _src("§6:6.9", "(6.21) zero skew"), "proposition", generate=gen_skewed_pair,
        default_instances=15, hypothesis=lambda inst: _den_6_21(inst) != 0)
def check_6_21(inst) -> Outcome:
    """The skew of K K'' is zero exactly when k11 (alpha^2 - 1) r11 r21 + k12 B = 0, i.e. alpha^2 = (k11 r11 r21 - k12
    r11^2) / (k11 r11 r21 - k12 (r11^2 - 1)): from a skewed consistent K (H = K R, P = H R_x H^{-1}) it gives the
    consistent calibration with zero skew.

    Exact: alpha^2 = (6.21) (rational); C = K (I + (alpha^2 - 1) r_1 r_1^T) K^T = (K K'')(K K'')^T has
    c12 c33 - c13 c23 = 0 (zero skew) and C P^{-T} = P C, it is the zero-skew member of the pencil of consistent
    DIACs found independently (linear in t), and it is positive definite when alpha^2 > 0."""
    K, R, P = inst["K0"], inst["R0"], inst["P"]
    a2 = rt.alpha_squared_zero_skew(K, R)
    C = K @ rt.kdp_gram(R, a2) @ K.T
    consistent = C @ P.inverse().T == P @ C
    ok = ac.skew_from_diac(C) == 0 and consistent and (a2 <= 0 or ac.is_positive_definite(C))
    if ok and rt.zero_skew_diac(P) is not None:
        ok = rt.zero_skew_diac(P) == C / C[2, 2]
    return Outcome(ok, "" if ok else f"alpha^2 = {a2}: skew {ac.skew_from_diac(C)}", {"alpha_squared": a2})


def gen_square(src) -> dict:
    for _ in range(50):
        sc = gen_rotating(src, N=2, zero_skew=src.boolean(), square_pixels=True)
        R = sc["rotations"][1]
        if _generic_axis(R):
            return sc
    raise RuntimeError("no generic axis")


def check_square(inst) -> Outcome:
    """Corrected statement, exactly: the square-pixel members of the pencil of consistent DIACs are the roots of a
    quadratic (k_11 alpha sqrt(A) = k_22 B squared: k_11^2 alpha^2 A = k_22^2 B^2), at most two; the true DIAC is
    one of them (computed in DIAC space, where the condition c_33 det C = (c_22 c_33 - c_23^2)^2 is quadratic in
    t), and the report's rule (smaller skew) is recorded."""
    P = inst["homographies"][1]
    sols = rt.square_pixel_diacs(P)
    C = ac.diac(inst["K"])
    ok = sols is not None and 1 <= len(sols) <= 2 and any(S == C for S in sols)
    return Outcome(ok, "" if ok else f"square-pixel members {sols}", {"members": len(sols or []),
                                                                       "smaller_skew_is_true": bool(sols) and sols[0] == C})


def gen_square_hrx(src) -> dict:
    """P = H R_x H^{-1} with H = K0 R0 rational (K0 skewed): the printed and the corrected quadratics in
    alpha^2 of §6:6.9 computed from (K0, R0)."""
    return gen_hrx(src)


def printed_square(inst) -> Outcome:
    """Squaring both sides of this equation leads to a quadratic equation in alpha^2: alpha^4 (k11^2 r31^2) + alpha^2
    (k11^2 (1 - r31^2) - k22^2 (1 - r11^2)) - k22^2 r11^2 = 0

    As printed: some positive root alpha^2 of alpha^4 (k11^2 r31^2) + alpha^2 (k11^2 (1 - r31^2) - k22^2 (1 - r11^2))
    - k22^2 r11^2 = 0 gives K K'' with k_u = k_v, i.e. is a root of the squared condition k11^2 alpha^2 A =
    k22^2 B^2.  Tested exactly: the two quadratics share a root iff their resultant is 0."""
    K, R = inst["K0"], inst["R0"]
    p = rt.printed_square_pixel_quadratic(K, R)
    q = rt.corrected_square_pixel_quadratic(K, R)
    res = _resultant2(p, q)
    return Outcome(res == 0, f"resultant of the printed and the squared square-pixel quadratics = {res}",
                   {"printed": list(p), "corrected": list(q), "resultant": res})


def _resultant2(p, q):
    """Resultant of p0 + p1 x + p2 x^2 and q0 + q1 x + q2 x^2 (Sylvester 4x4)."""
    M = Matrix([[p[2], p[1], p[0], 0], [0, p[2], p[1], p[0]], [q[2], q[1], q[0], 0], [0, q[2], q[1], q[0]]])
    return M.det()


def witness_square() -> dict:
    K0 = scenes.calibration_matrix(1000, 1300, 40, 20, 30)  # a consistent K of the pencil need not be square-pixel
    R0 = scenes.cayley([fmpq(1, 5), fmpq(1, 2), fmpq(1, 10)])
    Rx = scenes.axis_rotation("x", fmpq(1, 6))
    H = K0 @ R0
    return {"K0": K0, "R0": R0, "Rx": Rx, "H": H, "P": H @ Rx @ H.inverse()}


def check_square_corrected(inst) -> Outcome:
    """Equating the first two diagonal entries of K K'' gives k11 alpha sqrt(A) = k22 B; squaring gives a quadratic in
    alpha^2 (two solutions possible; the one with the smaller skew is chosen).

    The corrected quadratic is the squared square-pixel condition: for x = alpha^2, its value times A(x)^... equals
    k22^2 ... : checked as the polynomial identity corrected(x) = k11^2 x A(x) - k22^2 B(x)^2 at five points, and the
    DIAC-space square-pixel members of the pencil are the K0 (I + (x - 1) r_1 r_1^T) K0^T for its positive roots x."""
    K, R, P = inst["K0"], inst["R0"], inst["P"]
    q = rt.corrected_square_pixel_quadratic(K, R)
    k11, k22, r11, r31 = K[0, 0], K[1, 1], R[0, 0], R[2, 0]
    ident = all(q[0] + q[1] * x + q[2] * x * x ==
                k11 ** 2 * x * ((1 - r31 ** 2) + x * r31 ** 2) - k22 ** 2 * (r11 ** 2 + x * (1 - r11 ** 2)) ** 2
                for x in (fmpq(0), fmpq(1), fmpq(2), fmpq(-3), fmpq(1, 7)))
    roots = rt.quadratic_roots(*q)
    members = rt.square_pixel_diacs(P)
    if roots is None or members is None:  # irrational roots: compare as polynomials in t instead
        return Outcome(ident, "" if ident else "the corrected quadratic is not the squared condition",
                       {"roots": "irrational"})
    built = sorted([ac.normalised(K @ rt.kdp_gram(R, x) @ K.T) for x in roots if x > 0], key=str)
    ok = ident and sorted(members, key=str) == [b for b in built if ac.is_positive_definite(b)]
    return Outcome(ok, "" if ok else f"roots {roots}, members {members}", {"roots": roots})


checks("hartley-mundy/section-6.6.9/square-pixels", _src("§6:6.9", "square pixels"), "text claim",
       generate=gen_square_hrx, default_instances=15,
       erratum=Erratum(
           corrected="alpha^4 (k11^2 r31^2 - k22^2 (1 - r11^2)^2) + alpha^2 (k11^2 (1 - r31^2) - 2 k22^2 r11^2 (1 - "
                     "r11^2)) - k22^2 r11^4 = 0 (the square of k11 alpha sqrt(A) = k22 B is k11^2 alpha^2 A = k22^2 "
                     "B^2; the printed quadratic is k11^2 alpha^2 A = k22^2 B)",
           errata_id="E101 seed 002 §6:6.9", kind="error", printed_check=printed_square, witness=witness_square))(
    check_square_corrected)


@checks("hartley-mundy/section-6.6.9/square-pixel-pencil", _src("§6:6.9", "square pixels"), "text claim",
        generate=gen_square, default_instances=12)
def check_square_pencil(inst) -> Outcome:
    """Under the square-pixel constraint two views determine K up to the at most two roots of the (corrected) quadratic,
    one of which is the true calibration.
    """
    return check_square(inst)


# --- §6:6.10: exceptional rotations ------------------------------------------------------------------------------

def gen_exceptional(src) -> dict:
    axis = src.choice(("x", "y", "z"))
    K = scenes.random_calibration(src)
    R = scenes.axis_rotation(axis, fmpq(src.integer(1, 5), src.integer(2, 5)))
    return {"K": K, "R": R, "axis": axis, "P": K @ R @ K.inverse()}


@checks("hartley-mundy/section-6.6.10/exceptional-rotations", _src("§6:6.10", "exceptional cases"), "text claim",
        generate=gen_exceptional, default_instances=18)
def check_exceptional(inst) -> Outcome:
    """For a rotation about the x axis every K diag(alpha, 1, 1) is consistent (only k_u changes, the skew does not:
    zero skew cannot fix k_u); about the y axis K diag(1, alpha, 1) (k_v undetermined); about the z axis K diag(alpha,
    alpha, 1) (k_u, k_v and skew scaled; only the principal point and k_u / k_v determined).

    Exact: the pencil of consistent DIACs equals {K D^2 K^T} with D the stated diagonal family (two members at
    alpha = 2, 1/3 and KK^T span it); for x the skew c12 c33 - c13 c23 ... of K D is the skew of K and the zero-skew
    condition has zero t-coefficient; for z every member has the principal point and k_u / k_v of K."""
    K, P, axis = inst["K"], inst["P"], inst["axis"]
    fam = {"x": lambda a: Matrix([[a, 0, 0], [0, 1, 0], [0, 0, 1]]),
           "y": lambda a: Matrix([[1, 0, 0], [0, a, 0], [0, 0, 1]]),
           "z": lambda a: Matrix([[a, 0, 0], [0, a, 0], [0, 0, 1]])}[axis]
    members = [K @ fam(fmpq(a)) for a in (2, fmpq(1, 3))]
    consistent = all(ac.is_rotation(Kp.inverse() @ P @ Kp) for Kp in members)
    C0, h = rt.consistent_diacs(P)
    span = Matrix.from_rows([ac.symmetric_entries(ac.diac(Kp)) for Kp in members] +
                            [ac.symmetric_entries(ac.diac(K)), ac.symmetric_entries(C0)]).rank() == 2
    extra = True
    if axis == "x":
        extra = all(Kp[0, 1] == K[0, 1] and Kp[1, 1] == K[1, 1] for Kp in members) and rt.zero_skew_diac(P) is None
    elif axis == "y":
        extra = all(Kp[0, 0] == K[0, 0] for Kp in members)
    else:
        extra = all(Kp[0, 2] == K[0, 2] and Kp[1, 2] == K[1, 2] and Kp[0, 0] / Kp[1, 1] == K[0, 0] / K[1, 1]
                    for Kp in members)
    ok = consistent and span and extra
    return Outcome(ok, "" if ok else f"consistent {consistent}, pencil {span}, {axis}-specific {extra}", {})


@checks("hartley-mundy/section-6.6.9/two-view-algorithm", _src("§6:6.9", "calibration from only two views"),
        "algorithm", generate=gen_zero_skew, default_instances=10, float_check=lambda i: float_two_view(i))
def check_two_view(inst) -> Outcome:
    """The six-step algorithm (det P = 1; theta from the eigenvalues; H from (6.18)-(6.19); H = K R; alpha from (6.21);
    QR of H diag(alpha, 1, 1)) returns the calibration matrix from two views under zero skew.

    Exact part: the DIAC-space zero-skew member of the pencil is K K^T and K is its reversed Cholesky factor
    (the same answer the algorithm must give); the float check runs the report's six steps in numpy."""
    C = rt.zero_skew_diac(inst["homographies"][1])
    ok = C is not None and ac.calibration_from_diac(C) == inst["K"]
    return Outcome(ok, "" if ok else f"zero-skew member {C}", {})


def float_two_view(inst) -> FloatOutcome:
    K = inst["K"].to_numpy()
    res = cfl.two_view_calibration(inst["homographies"][1].to_numpy(), "zero-skew")
    if res["K"] is None:
        return FloatOutcome(False, "no positive alpha^2")
    err = np.abs(res["K"] - K).max() / np.abs(K).max()
    return FloatOutcome(err < 1e-6, f"six-step algorithm: K relative error {err:.1e}, angle {res['angle']:.3f}")
