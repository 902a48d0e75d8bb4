"""Seed 002 §2:3.4-2:3.6 (Hartley & Mundy): isotropic and non-isotropic scaling, the normalised 8-point algorithm
(with OpenCV FM_8POINT as float check), the permutation and conditioning of §2:3.5, (2.19)-(2.20), the iterative
linear method and its weights, Graph 2 at N = 8.  Conventions and extraction notes: see :mod:`.part2_3`.
"""

from __future__ import annotations

from flint import fmpq

from ... import generate as gen
from ...estimation import eight_point as e8
from ...estimation.linear_fundamental import solve_linear
from ...numbers import Matrix, Vector, identity, projectively_equal
from ...tensors import fundamental_matrix
from ...tensors.instances import draw_int, generic_cameras, images, world_point
from ..base import Erratum, FloatOutcome, Outcome, Source, checks


from ._part2_3_common import (S34, S35, S36, _fl, _matches, _pixel, _src, gen_identity, gen_scene)


# ---------------------------------------------------------------------------------------------------------------
# §2:3.4: normalising transformations
# ---------------------------------------------------------------------------------------------------------------

def gen_point_cloud(src) -> dict:
    """N in 3..12 finite image points: a general cloud, or (a third of the time) collinear points."""
    n = draw_int(src, 3, 12)
    if src.choice((0, 0, 1)):
        a, b = _pixel(src), _pixel(src)
        pts = [a * fmpq(draw_int(src, -5, 5), 4) + b * (1 - fmpq(draw_int(src, -5, 5), 4)) for _ in range(n)]
        pts = [p if p[2] != 0 else a for p in pts]
        return {"points": [p / p[2] for p in pts]}
    return {"points": [_pixel(src) for _ in range(n)]}


@checks("hartley-mundy/section-2.3.4/nonisotropic-scaling", _src(S34, "Non-isotropic Scaling"), "text claim",
        generate=gen_point_cloud, default_instances=24, directions={"if": 4, "only_if": 8},
        float_check=lambda inst: float_nonisotropic(inst))
def check_nonisotropic(inst) -> Outcome:
    """sum_i u_i u_i^T is symmetric positive definite, so sum u_i u_i^T = N K K^T with K upper triangular (Choleski);
    u^_i = K^{-1} u_i has sum u^ u^^T = N I: centroid at the origin, both principal moments 1; K^{-1} is upper
    triangular, hence affine.  (Positive definite iff the points are not collinear.)

    Exactly, through K = U D^{1/2} (:func:`choleski_form`, U unit upper triangular, D diagonal rational): the
    pivots D are all > 0 iff the points are not collinear (the 'if' direction: collinear points, a zero pivot);
    then D[2, 2] = 1 (K^{-1} = D^{-1/2} U^{-1} has last row (0, 0, 1)), the points U^{-1} u_i have centroid 0 and
    scatter N D (diagonal), so K^{-1} u_i = D^{-1/2} U^{-1} u_i have scatter N I."""
    from ...errors import InputError

    pts = inst["points"]
    collinear = Matrix([list(p) for p in pts]).rank() < 3
    try:
        U, D = e8.choleski_form(pts)
    except InputError:
        return Outcome(collinear, "" if collinear else "a zero pivot for points that are not collinear",
                       {"collinear": collinear}, direction="if")
    if collinear:
        return Outcome(False, "collinear points gave a positive definite moment matrix", direction="only_if")
    n = len(pts)
    ys = [U.inverse() @ p for p in pts]
    centroid = sum(ys, Vector([0, 0, 0])) / n
    scatter = Matrix.from_columns(ys) @ Matrix.from_columns(ys).T
    ok = (D[2, 2] == 1 and centroid == Vector([0, 0, 1]) and scatter == D * n
          and all(U[i, j] == 0 for i in range(3) for j in range(i)))
    return Outcome(ok, "" if ok else f"D = {D}, centroid {centroid}", {"D": [D[i, i] for i in range(3)], "U": U},
                   direction="only_if")


def float_nonisotropic(inst) -> FloatOutcome | None:
    """The float transform (numpy Choleski of the reversed matrix) gives sum T u (T u)^T = N I, T affine, and equals
    D^{-1/2} U^{-1} from the exact factors."""
    import numpy as np

    from ...floating import eight_point as ep

    pts = inst["points"]
    if Matrix([list(p) for p in pts]).rank() < 3:
        return None
    u = np.array([[float(x) for x in p] for p in pts])
    T = ep.nonisotropic_transform(u)
    y = u @ T.T
    U, D = e8.choleski_form(pts)
    Te = np.diag([1 / np.sqrt(float(D[i, i])) for i in range(3)]) @ _fl(U.inverse())
    err = max(np.abs(y.T @ y - len(u) * np.eye(3)).max() / len(u), np.abs(T - Te).max() / np.abs(Te).max())
    return FloatOutcome(bool(err < 1e-8 and np.allclose(T[2], [0, 0, 1])), f"deviation {err:.2e}")


@checks("hartley-mundy/section-2.3.4/isotropic-scaling", _src(S34, "Isotropic Scaling"), "algorithm",
        generate=lambda src: {"points": [_pixel(src, 0, 512) for _ in range(draw_int(src, 3, 30))]},
        default_instances=15)
def check_isotropic(inst) -> Outcome:
    """The isotropic normalisation translates each image's points so that their centroid is at the origin and scales
    them (one factor for u and v) so that their average distance from the origin is sqrt 2.

    The float transform of :func:`~exactchiral.floating.eight_point.isotropic_transform` against the definition:
    its translation is -s c with c the exact centroid (rational, compared to 1e-12 relative), it scales u and v by
    the same s, and the transformed points have centroid 0 and mean distance sqrt 2 (to 1e-12)."""
    import numpy as np

    from ...floating import eight_point as ep

    pts = inst["points"]
    c = sum((p for p in pts), Vector([0, 0, 0])) / len(pts)
    u = np.array([[float(x) for x in p] for p in pts])
    T = ep.isotropic_transform(u)
    y = (u @ T.T)[:, :2]
    s = T[0, 0]
    checks_ = {"same scale": T[0, 0] == T[1, 1] and T[0, 1] == T[1, 0] == 0 and list(T[2]) == [0, 0, 1],
               "translation": np.allclose(T[:2, 2], -s * np.array([float(c[0]), float(c[1])]), rtol=1e-12, atol=1e-12),
               "centroid": np.abs(y.mean(axis=0)).max() < 1e-12 * max(1.0, s * 512),
               "mean distance": abs(np.mean(np.linalg.norm(y, axis=1)) - np.sqrt(2)) < 1e-12}
    ok = all(checks_.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in checks_.items() if not v]}",
                   {"scale": float(s), "centroid": c[:2]})


# ---------------------------------------------------------------------------------------------------------------
# §2:3.5: scaling in stage 2
# ---------------------------------------------------------------------------------------------------------------

PRINTED_219 = [[fmpq(1, 10 ** 4), fmpq(1, 10 ** 4), fmpq(1, 100)], [fmpq(1, 10 ** 4), fmpq(1, 10 ** 4), fmpq(1, 100)],
               [fmpq(1, 100), fmpq(1, 100), fmpq(1)]]


@checks("hartley-mundy/equation-2.19", _src(S35, "(2.19)"), "text claim",
        generate=lambda src: {"F": gen_identity(src)["F"], "s": draw_int(src, 2, 200)},
        examples={"printed (s = 100)": {"F": Matrix([[1, 1, 1], [1, 1, 1], [1, 1, 1]]), "s": 100}},
        default_instances=15)
def check_equation_2_19(inst) -> Outcome:
    """Scaling the coordinates of u_i and u'_i by 100 multiplies the first two rows and the first two columns of F by
    10^{-2} (the top-left 2 x 2 block by 10^{-4}); from normalised entries of magnitude 1 F has the orders of magnitude
    (2.19).

    F^ = T^{-T} F T^{-1} with T = diag(s, s, 1): entry (i, j) multiplied by w_i w_j, w = (1/s, 1/s, 1), exactly;
    for s = 100 and the all-ones F this is the printed (2.19)."""
    F, s = inst["F"], inst["s"]
    T = Matrix([[s, 0, 0], [0, s, 0], [0, 0, 1]])
    Fh = e8.transformed_fundamental(F, T, T)
    w = [fmpq(1, s), fmpq(1, s), fmpq(1)]
    ok = all(Fh[i, j] == F[i, j] * w[i] * w[j] for i in range(3) for j in range(3))
    if s == 100 and all(x == 1 for x in F.flint.entries()):
        ok = ok and all(Fh[i, j] == PRINTED_219[i][j] for i in range(3) for j in range(3))
    return Outcome(ok, "" if ok else f"F^ = {Fh}", {"F_scaled": Fh})


PERMUTATIONS = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def _perm(p) -> Matrix:
    return Matrix([[1 if p[i] == j else 0 for j in range(3)] for i in range(3)])


@checks("hartley-mundy/section-2.3.5/permutation", _src(S35, "permuting homogeneous coordinates"), "text claim",
        generate=lambda src: {**gen_scene(src), "p": src.choice(PERMUTATIONS), "p2": src.choice(PERMUTATIONS)},
        default_instances=15)
def check_permutation(inst) -> Outcome:
    """Permuting the three homogeneous coordinates in either or both images gives another realizable set of matches,
    whose fundamental matrix is the original one with rows and/or columns permuted.

    P u <-> P' u' are the images of the same world points under the cameras P A, P' B (realizable), and
    F(P A, P' B) is P' F P^T up to scale (rows permuted by p', columns by p), exactly."""
    from ...geometry import Camera

    (A, B), pairs = inst["cameras"], inst["pairs"]
    P, P2 = _perm(inst["p"]), _perm(inst["p2"])
    F = fundamental_matrix(A, B)
    G = fundamental_matrix(Camera(P @ A.matrix), Camera(P2 @ B.matrix))
    permuted = P2 @ F @ P.T
    same = projectively_equal(list(G.flint.entries()), list(permuted.flint.entries()))
    k = next(g / q for g, q in zip(G.flint.entries(), permuted.flint.entries()) if q != 0)
    # realizable: each permuted match satisfies G exactly when the original satisfies F (the same residual, scaled)
    realizable = all(e8.epipolar_residual(G, P @ u, P2 @ u2) == k * e8.epipolar_residual(F, u, u2) for u, u2 in pairs)
    ok = same and realizable
    return Outcome(ok, "" if ok else "F of the permuted cameras is not P' F P^T", {"p": inst["p"], "p2": inst["p2"]})


@checks("hartley-mundy/section-2.3.5/most-important-entries", _src(S35, "the undesirable condition"), "text claim",
        generate=lambda src: {"seed": src.integer(0, 2 ** 31 - 1)}, default_instances=2)
def check_most_important_entries(inst) -> Outcome:
    """The most important entries in the fundamental matrix are precisely those that are subject to the largest relative
    perturbation when enforcing the singularity constraint without prior normalization; after normalization no entry is
    more important than another in computing epipolar lines.

    Float, on the house analogue (512 x 512, coordinates ~(256, 256, 1)), 8 subsets of 30 matches, the linear
    solution F (unit norm) and its closest singular matrix F': (1) the median relative change |F'_ij - F_ij| /
    |F_ij| of each top-left 2 x 2 entry (the entries multiplied by the largest coordinates) is at least 100 times the
    largest median relative change of the other five; (2) those four entries carry at least 99% of the change of the
    epipolar lines (sum over entries of |F'_ij - F_ij| mean|u_j|, the sensitivity of F u to F_ij being u_j);
    (3) after the isotropic normalisation the mean |u_j| of the three coordinates are within a factor 3 of each
    other (raw: more than 100; the house analogue's points are spread wider than high, which one isotropic scale
    cannot undo: measured 2.0-2.4), so every entry has about the same influence on F u."""
    import hashlib

    import numpy as np

    from ...estimation import eight_point_scenes as es
    from ...floating import eight_point as ep

    h = hashlib.sha256(f"{inst['seed']}|most-important".encode()).digest()
    rng = np.random.default_rng(int.from_bytes(h[:8], "little"))
    sc = es.scene("house", rng)
    a, b = es.observe(sc, rng)
    rel, contrib, balance = [], [], []
    for _ in range(8):
        idx = rng.choice(len(a), 30, replace=False)
        x, y = ep.homogeneous(a[idx]), ep.homogeneous(b[idx])
        F = ep.linear_solution(x, y)
        dF = np.abs(ep.closest_singular(F) - F)
        rel.append(dF / np.abs(F))
        contrib.append(dF * np.abs(x).mean(axis=0)[None, :])
        T = ep.isotropic_transform(x)
        m_raw, m_norm = np.abs(x).mean(axis=0), np.abs(x @ T.T).mean(axis=0)
        balance.append((m_raw.max() / m_raw.min(), m_norm.max() / m_norm.min()))
    med = np.median(rel, axis=0)
    block = np.zeros((3, 3), bool)
    block[:2, :2] = True
    ratio = med[block].min() / med[~block].max()
    share = float(np.mean([c[block].sum() / c.sum() for c in contrib]))
    raw_bal, norm_bal = np.max(balance, axis=0)
    tests = {"block perturbed most (relative)": bool(ratio >= 100), "block carries the line change": share >= 0.99,
             "normalised coordinates balanced": bool(norm_bal <= 3 and raw_bal > 100)}
    ok = all(tests.values())
    return Outcome(ok, "" if ok else f"fails: {[k for k, v in tests.items() if not v]}",
                   {"median_relative_change": med.round(6).tolist(), "block_over_others": float(ratio),
                    "block_share_of_line_change": share, "coordinate_balance_raw_normalised": [float(raw_bal),
                                                                                             float(norm_bal)],
                    "tests": tests})


PRINTED_220 = [["-9.796e-08", "1.473e-06", "-6.660e-04"], ["-6.346e-07", "1.049e-08", "7.536e-03"],
               ["8.107e-04", "-7.739e-03", "-2.364e-02"]]


def _half_ulp(s: str) -> fmpq:
    """Half a unit in the last printed digit of a number printed as d.ddde-XX."""
    mant, exp = s.split("e")
    digits = len(mant.split(".")[1])
    return fmpq(1, 2) * fmpq(10) ** (int(exp) - digits)


@checks("hartley-mundy/equation-2.20", _src(S35, "(2.20) and Fig. 2.1"), "example",
        examples={"printed": {"F": PRINTED_220}})
def check_equation_2_20(inst) -> Outcome:
    """The house images' fundamental matrix (2.20), printed to 4 digits, is singular to printing precision, more
    unbalanced than (2.19) predicts (the image is 512 x 512), and its epipoles are a long way from the image centre
    (Fig. 2.1).

    Exact: (1) det is affine in each entry, so over the box of the rounding intervals (each entry +- half a unit in
    its last printed digit) its extremes are at the 512 vertices: their min <= 0 <= max means a singular matrix
    rounds to (2.20); (2) the geometric-mean magnitude of the top-left 2 x 2 block divided by |F_33| is below the
    10^{-4} of (2.19); (3) the null vectors of the row pairs / column pairs (the epipoles of (2.20) taken as rank 2)
    are all more than 8 image widths (4096 px) from the centre (256, 256) of the 512 x 512 image."""
    from itertools import product
    from math import log, prod

    from ...numbers import to_rational

    F = Matrix([[to_rational(x) for x in row] for row in inst["F"]])
    halves = [[_half_ulp(x) for x in row] for row in inst["F"]]
    dets = []
    for signs in product((-1, 1), repeat=9):
        M = Matrix([[F[i, j] + signs[3 * i + j] * halves[i][j] for j in range(3)] for i in range(3)])
        dets.append(M.det())
    singular = min(dets) <= 0 <= max(dets)
    block = [abs(float(F[i, j])) for i in range(2) for j in range(2)]
    gmean = prod(block) ** 0.25
    imbalance = gmean / abs(float(F[2, 2]))
    far = []
    for M in (F, F.T):
        for a, b in ((0, 1), (0, 2), (1, 2)):
            e = M.row(a).cross(M.row(b))
            x, y = e[0] / e[2], e[1] / e[2]
            far.append(((x - 256) ** 2 + (y - 256) ** 2) > 4096 ** 2)
    ok = singular and imbalance < 1e-4 and all(far)
    return Outcome(ok, "" if ok else f"singular in the box {singular}, imbalance {imbalance:.3g}, far {far}",
                   {"det_range": [min(dets), max(dets)], "block_over_F33": imbalance,
                    "log10_imbalance": log(imbalance, 10)})


# ---------------------------------------------------------------------------------------------------------------
# §2:3.6: the epipolar distance and Beardsley-Zisserman's weights (exact algebra)
# ---------------------------------------------------------------------------------------------------------------

def gen_distance(src) -> dict:
    """F (random integer), u, u' finite points with integer coordinates, F u and F^T u' not at infinity."""
    while True:
        inst = {"F": gen_identity(src)["F"], "u": _pixel(src, -20, 20), "u2": _pixel(src, -20, 20)}
        l, l2 = inst["F"] @ inst["u"], inst["F"].T @ inst["u2"]
        if (l[0], l[1]) != (0, 0) and (l2[0], l2[1]) != (0, 0) and l[2] != 0:
            return inst


def _foot_distance_squared(l: Vector, p: Vector) -> fmpq:
    """|p - q|^2 for q the foot of the perpendicular from the finite point p to the line l (q on l, p - q normal)."""
    p = p / p[2]
    n2 = l[0] ** 2 + l[1] ** 2
    k = l.dot(p) / n2
    q = Vector([p[0] - k * l[0], p[1] - k * l[1], 1])
    assert l.dot(q) == 0
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


def _distance_printed(inst) -> Outcome:
    """'Writing F u_i = (lambda, mu, nu)^T, the distance d(u'_i, F u_i) is equal to u'_i^T F u_i / sqrt(lambda^2 +
    nu^2). Thus, weighting the equation u'_i^T F u_i = 0 by the weight sqrt(lambda^2 + nu^2), where lambda and mu are
    computed from the current estimate of F, one measures the distance'

    As printed: d(u', F u) = u'^T F u / sqrt(lambda^2 + nu^2) (squared, for u' with w' = 1)."""
    F, u, u2 = inst["F"], inst["u"], inst["u2"]
    l = F @ u
    printed = e8.epipolar_residual(F, u, u2 / u2[2]) ** 2 / (l[0] ** 2 + l[2] ** 2)
    true = _foot_distance_squared(l, u2)
    return Outcome(printed == true, "" if printed == true else f"printed d^2 = {printed}, true d^2 = {true}",
                   {"printed_d2": printed, "true_d2": true})


@checks("hartley-mundy/section-2.3.6/epipolar-distance", _src(S36, "Iterative Linear: d(u', F u)"), "text claim",
        generate=gen_distance, default_instances=20,
        erratum=Erratum(
            corrected="d(u'_i, F u_i) = |u'_i^T F u_i| / sqrt(lambda^2 + mu^2), and the weight is 1 / sqrt(lambda^2 + "
                      "mu^2) (as the symmetric weight w_i printed next implies)",
            errata_id="E72 seed 002 §2:3.6: the point-line distance divides by sqrt(lambda^2 + mu^2)", kind="typo",
            printed_check=_distance_printed,
            witness={"F": Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), "u": Vector([1, 2, 1]), "u2": Vector([3, 1, 1])}))
def check_epipolar_distance(inst) -> Outcome:
    """With F u = (lambda, mu, nu), the distance of u' (w' = 1) from the epipolar line F u is |u'^T F u| / sqrt(lambda^2
    + mu^2); weighting the equation u'^T F u = 0 by 1 / sqrt(lambda^2 + mu^2) makes it measure that distance.

    Corrected form: d^2 = (u'^T F u)^2 / (lambda^2 + mu^2) equals |u' - q|^2 for the foot q of the perpendicular
    from u' to F u (computed independently), and the weighted residual squared (u'^T F u)^2 / (lambda^2 + mu^2) is
    that d^2."""
    F, u, u2 = inst["F"], inst["u"], inst["u2"]
    d2 = e8.epipolar_distance_squared(F, u, u2)
    foot = _foot_distance_squared(F @ u, u2)
    ok = d2 == foot
    return Outcome(ok, "" if ok else f"formula {d2}, foot of the perpendicular {foot}", {"d2": d2})


@checks("hartley-mundy/section-2.3.6/iterative-linear-weight", _src(S36, "Iterative Linear: w_i"), "text claim",
        generate=gen_distance, default_instances=20, float_check=lambda inst: float_bz_weight(inst))
def check_iterative_linear_weight(inst) -> Outcome:
    """Multiplying u'_i^T F u_i = 0 by w_i = ((lambda^2 + mu^2 + lambda'^2 + mu'^2) / ((lambda^2 + mu^2)(lambda'^2 +
    mu'^2)))^{1/2} (F u = (lambda, mu, nu), F^T u' = (lambda', mu', nu')) makes it measure sqrt(d(u'_i, F u_i)^2 +
    d(u_i, F^T u'_i)^2).

    Exactly, squared: w_i^2 (u'^T F u)^2 = d(u', F u)^2 + d(u, F^T u')^2, the distances from the foot of the
    perpendicular (points with w = 1)."""
    F, u, u2 = inst["F"], inst["u"], inst["u2"]
    eps = e8.epipolar_residual(F, u / u[2], u2 / u2[2])
    lhs = e8.symmetric_weight_squared(F, u, u2) * eps ** 2
    rhs = _foot_distance_squared(F @ u, u2) + _foot_distance_squared(F.T @ u2, u)
    return Outcome(lhs == rhs, "" if lhs == rhs else f"w^2 eps^2 = {lhs}, d1^2 + d2^2 = {rhs}", {"w2": lhs})


def float_bz_weight(inst) -> FloatOutcome:
    import numpy as np

    from ...floating import eight_point as ep

    F, u, u2 = _fl(inst["F"]), np.array([[float(x) for x in inst["u"]]]), np.array([[float(x) for x in inst["u2"]]])
    w = ep.bz_weights(F, u, u2)[0]
    d2, d1 = ep.epipolar_distances(F, u, u2)
    eps = abs(float((u2 @ F @ u.T)[0, 0]))
    got, want = w * eps, np.hypot(d2[0], d1[0])
    return FloatOutcome(bool(abs(got - want) <= 1e-9 * max(1.0, want)),
                        f"w |eps| = {got:.6g}, sqrt(d1^2+d2^2) = {want:.6g}")


# ---------------------------------------------------------------------------------------------------------------
# §2:3.4 and §2:3.6: the normalised 8-point algorithm; N = 8
# ---------------------------------------------------------------------------------------------------------------

def gen_exact_matches(src) -> dict:
    """Two generic integer cameras and N in 8..30 exact matches (generic world points)."""
    cams = generic_cameras(src, 2, height=6)
    return {"cameras": cams, "pairs": _matches(src, cams, draw_int(src, 8, 30), "generic")}


def _float_pairs(pairs):
    import numpy as np

    a = np.array([[float(x) for x in (u / u[2])] for u, _ in pairs])
    b = np.array([[float(x) for x in (v / v[2])] for _, v in pairs])
    return a, b


@checks("hartley-mundy/section-2.3.4/normalised-8-point", _src(S34, "the normalized 8-point algorithm"), "algorithm",
        generate=gen_exact_matches, default_instances=12,
        hypothesis=lambda inst: all(
u[2] != 0 and v[2] != 0 for u, v in inst["pairs"]),
        float_check=lambda inst: float_opencv(inst))
def check_normalised_8_point(inst) -> Outcome:
    """The normalized 8-point algorithm (Normalization, Solution, Constraint enforcement, Denormalization) returns a
    rank-2 matrix, and from exact matches of a scene it returns the scene's fundamental matrix.

    The float algorithm (:func:`~exactchiral.floating.eight_point.eight_point`, isotropic, both stages) on the
    exact matches converted to float: its F is within 1e-8 (projective distance of unit-norm matrices) of the
    exact F of (5.19), and its smallest singular value is below 1e-12 of the largest."""
    import numpy as np

    from ...floating import eight_point as ep

    a, b = _float_pairs(inst["pairs"])
    F = ep.eight_point(a, b, "isotropic")
    d = ep.projective_distance(F, _fl(fundamental_matrix(*inst["cameras"])))
    s = np.linalg.svd(F, compute_uv=False)
    ok = d < 1e-8 and s[2] < 1e-12 * s[0]
    return Outcome(ok, "" if ok else f"distance from the exact F {d:.3g}, s3/s1 {s[2] / s[0]:.3g}",
                   {"distance_from_exact": d})


#: agreement asked of OpenCV's FM_8POINT with ours (unit-norm matrices, up to sign).  OpenCV normalises the same
#: way (centroid to the origin, mean distance sqrt 2), takes the least eigenvector from an eigen decomposition of
#: the 9 x 9 normal matrix A^T A, enforces rank 2 by the SVD and scales F so that F_33 = 1; and it converts the
#: points to float32 first.  On the float32-rounded points ours and OpenCV's agree to ~1e-16; on the float64 points
#: they differ by the effect of that rounding (1e-10 .. 1e-6 here), which the check reports beside.
OPENCV_TOLERANCE = 1e-9


def float_opencv(inst) -> FloatOutcome | None:
    """Cross-check: ``cv2.findFundamentalMat(points1, points2, cv2.FM_8POINT)`` (x2^T F x1 = 0, our convention) on
    the matches with Gaussian noise of 0.5 (seeded), against ours on the same points rounded to float32 (as
    OpenCV reads them), to :data:`OPENCV_TOLERANCE`."""
    import numpy as np

    from ...floating import eight_point as ep
    from ...optional import optional_module

    cv2 = optional_module("cv2")
    if cv2 is None:
        return FloatOutcome.skipped_for("cv2")
    a, b = _float_pairs(inst["pairs"])
    rng = np.random.default_rng(len(a))
    a2, b2 = a[:, :2] + rng.normal(0, 0.5, (len(a), 2)), b[:, :2] + rng.normal(0, 0.5, (len(a), 2))
    Fcv, _ = cv2.findFundamentalMat(a2, b2, cv2.FM_8POINT)
    if Fcv is None:
        return FloatOutcome(False, "OpenCV returned no F")
    a32, b32 = a2.astype(np.float32).astype(float), b2.astype(np.float32).astype(float)
    d = ep.projective_distance(Fcv[:3, :3], ep.eight_point(a32, b32, "isotropic"))
    d64 = ep.projective_distance(Fcv[:3, :3], ep.eight_point(a2, b2, "isotropic"))
    return FloatOutcome(bool(d < OPENCV_TOLERANCE), f"OpenCV {cv2.__version__}: distance {d:.1e} on float32 points "
                        f"({d64:.1e} against ours on the float64 points)")


def gen_eight_noisy(src) -> dict:
    """Eight noisy matches of a scene (A of rank 8) and two rational affine normalising maps T, T' (a translation by
    minus the centroid and a rational scale)."""
    cams = generic_cameras(src, 2, height=6)
    pairs = _matches(src, cams, 8, "noisy")
    out = {"cameras": cams, "pairs": pairs}
    for key, view in (("T", 0), ("T2", 1)):
        pts = [p[view] / p[view][2] for p in pairs]
        c = sum(pts, Vector([0, 0, 0])) / 8
        s = fmpq(draw_int(src, 1, 9), draw_int(src, 1, 9))
        out[key] = Matrix([[s, 0, -s * c[0]], [0, s, -s * c[1]], [0, 0, 1]])
    return out


@checks("hartley-mundy/section-2.3.6/graph-2/n-8", _src(S36, "Graph 2, N = 8"), "text claim", generate=gen_eight_noisy,
        default_instances=10, hypothesis=lambda inst: solve_linear(inst["pairs"]).rank == 8,
        float_check=lambda inst: float_n_8(inst))
def check_graph_2_n_8(inst) -> Outcome:
    """For N = 8 normalization has no effect on stage 1 (the equations are solved, not a least-squares problem): the
    unnormalised and stage-1-normalised algorithms give the same F, and so do the stage-2 and both-stage ones.

    Exactly: A has rank 8, so its null vector f is unique, and the null vector of A S (the transformed equations,
    S from T, T') is S^{-1} f: denormalising the transformed solution, T'^T F^ T, gives F up to scale — the
    Solution step commutes with the normalisation.  (The float methods then differ only in Constraint
    enforcement: methods 0 = 1 and 2 = 3.)"""
    pairs, T, T2 = inst["pairs"], inst["T"], inst["T2"]
    F = solve_linear(pairs).basis[0]
    Fh = solve_linear([(T @ u, T2 @ u2) for u, u2 in pairs]).basis[0]
    back = e8.denormalise(Fh, T, T2)
    ok = projectively_equal(list(back.flint.entries()), list(F.flint.entries()))
    return Outcome(ok, "" if ok else "T'^T F^ T is not the untransformed solution", {"F": F})


def float_n_8(inst) -> FloatOutcome:
    """Float methods 0 and 1, and 2 and 3, on the eight matches: equal to 1e-7 (projective distance)."""
    from ...floating import eight_point as ep

    a, b = _float_pairs(inst["pairs"])
    m = {k: ep.eight_point(a, b, "isotropic", stages=st) for k, st in ep.METHODS.items()}
    d01, d23 = ep.projective_distance(m[0], m[1]), ep.projective_distance(m[2], m[3])
    return FloatOutcome(bool(d01 < 1e-7 and d23 < 1e-7), f"methods 0/1 differ by {d01:.1e}, 2/3 by {d23:.1e}")
