"""Seed 002 §2:3.1-2:3.3 (Hartley & Mundy): the 8-point algorithm, the transformation of its input, the condition
of its equations, normalising transformations and the scaling argument for stage 2 — the algebraic claims, checked
exactly over Q (the experiments of §2:3.6-2:3.7 are in :mod:`.part2_3_experiments`).

Conventions as in :mod:`exactchiral.estimation.eight_point`: (2.14) ``u'^T F u = 0``, F row-major
``(f11, f12, ..., f33)`` unless a claim says "column-major" (the printed (2.16)).

Extraction notes (not errata; the evident intended form is checked): in §2:3.3 the row
``r^T = (10^4, 10^4, 10^2, 10^4, 10^2, 10^2, 10^2, 1)`` and the diagonal "(10^8, 10^8, 10^4, 10^8, 10^4, 10^4,
10^4, 1)" each lost one repeated entry (8 entries for a 9 x 9 matrix; the same paragraph prints the 9-entry
diagonal correctly); footnote 3 explains the notation with "-9.766e-08" where (2.20) prints -9.796e-08.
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


from ._part2_3_common import (S31, S32, S33, _fl, _ivec, _pixel, _src, gen_identity, gen_noisy_scaled, gen_scene, gen_transform)


# ---------------------------------------------------------------------------------------------------------------
# §2:3.1: the linear solution and the singularity constraint
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-2.15", _src(S31, "(2.15)-(2.16)"), "text claim", generate=gen_identity,
        default_instances=20)
def check_equation_2_15(inst) -> Outcome:
    """The match (u, v, 1) <-> (u', v', 1) gives the equation uu'f11 + uv'f21 + uf31 + vu'f12 + vv'f22 + vf32 + u'f13 +
    v'f23 + f33 = 0 (2.15), i.e. the row (uu', uv', u, vu', vv', v, u', v', 1) (2.16) times the column-major vector of F
    is u'^T F u.

    (2.15) term by term, (2.16) as :func:`design_row` in column-major order, each equal to u'^T F u for the point
    normalised to w = w' = 1 (points at infinity are rescaled by 1 when w = 0: the homogeneous row kron(u, u')),
    and the row-major row kron(u', u) against vec(F) row-major."""
    u, u2, F = inst["u"], inst["u2"], inst["F"]
    f = lambda i, j: F[i - 1, j - 1]  # noqa: E731  (1-based, as printed)
    eps = e8.epipolar_residual(F, u, u2)
    a, b = (u / u[2], u2 / u2[2]) if u[2] != 0 and u2[2] != 0 else (u, u2)
    (x, y, _), (x2, y2, _) = a, b
    printed_215 = (x * x2 * f(1, 1) + x * y2 * f(2, 1) + x * f(3, 1) + y * x2 * f(1, 2) + y * y2 * f(2, 2)
                   + y * f(3, 2) + x2 * f(1, 3) + y2 * f(2, 3) + f(3, 3)) if a[2] == 1 else None
    row216 = e8.design_row(a, b, e8.COLUMN_MAJOR)
    printed_216 = Vector([x * x2, x * y2, x, y * x2, y * y2, y, x2, y2, 1]) if a[2] == 1 else row216
    scaled_eps = e8.epipolar_residual(F, a, b)
    ok = (row216 == printed_216 and row216.dot(e8.vec(F, e8.COLUMN_MAJOR)) == scaled_eps
          and (printed_215 is None or printed_215 == scaled_eps)
          and e8.design_row(u, u2, e8.ROW_MAJOR).dot(e8.vec(F)) == eps)
    return Outcome(ok, "" if ok else f"(2.15) {printed_215}, (2.16) row {row216}, u'^T F u = {scaled_eps}",
                   {"residual": eps, "row_2_16": row216})


@checks("hartley-mundy/section-2.3.1/rank-of-A", _src(S31, "rank of A (2.17)"), "text claim", generate=gen_scene,
        default_instances=16)
def check_rank_of_A(inst) -> Outcome:
    """For exact matches of a two-camera scene (N >= 8) A has rank at most 8 and F spans its null space; 'except for
    exceptional configurations' (here: coplanar scene points) the rank is exactly 8; with inaccurate matches A has rank
    9 (no nonzero solution of A f = 0).

    The exact rank of A (:func:`solve_linear`, certified by a nonzero minor and the null basis), against the
    statement for each kind: generic -> 8 and the null vector is the F of (5.19); coplanar -> < 8 with F in the
    null space; noisy (N >= 9) -> 9."""
    cams, pairs, kind = inst["cameras"], inst["pairs"], inst["kind"]
    sol = solve_linear(pairs)
    F = fundamental_matrix(*cams)
    in_null = all(e8.epipolar_residual(F, u, u2) == 0 for u, u2 in pairs)
    if kind == "generic":
        ok = sol.rank == 8 and projectively_equal(list(sol.basis[0].flint.entries()), list(F.flint.entries()))
    elif kind == "coplanar":
        ok = sol.rank < 8 and in_null
    else:
        ok = sol.rank == 9 and len(pairs) >= 9 or (len(pairs) == 8 and sol.rank == 8)
    return Outcome(ok, "" if ok else f"{kind} matches: rank {sol.rank} (N = {len(pairs)})",
                   {"kind": kind, "rank": sol.rank, "n": len(pairs)})


def _eigen_printed(inst) -> Outcome:
    """'the solution to this problem is the unit eigenvector of A^T A corresponding to the smallest eigenvalue of A.
    Note that since A^T A is positive semi-definite and symmetric, all its eigenvectors are real and positive, or zero.'

    As printed: 'all its eigenvectors are real and positive, or zero'.  Orthonormal eigenvectors of X = A^T A
    that were all entrywise >= 0 (up to sign) would have disjoint supports, so X would be diagonal with distinct
    eigenvalues; the printed statement holds exactly then."""
    A = e8.design_matrix(inst["pairs"])
    X = A.T @ A
    off = [(i, j) for i in range(9) for j in range(9) if i != j and X[i, j] != 0]
    diag = [X[i, i] for i in range(9)]
    ok = not off and len(set(diag)) == 9
    return Outcome(ok, "" if ok else f"A^T A has the nonzero off-diagonal entry X[{off[0][0]},{off[0][1]}] = "
                   f"{X[off[0]]}: two of its orthogonal eigenvectors have entries of both signs"
                   if off else "A^T A has a repeated eigenvalue", {"off_diagonal": off[:3]})


def _printed_example() -> dict:
    """Ten pixel-like matches in general position (no three of a kind collinear by construction)."""
    return {"pairs": [(Vector([100 + k, 103 - (k * k) % 11, 1]), Vector([98 + 3 * k, 101 + (k ** 3) % 13, 1]))
                      for k in range(10)]}


@checks("hartley-mundy/section-2.3.1/least-eigenvector", _src(S31, "least eigenvector"), "text claim",
        generate=gen_noisy_scaled, default_instances=10, examples={"pixel-like": _printed_example},
        float_check=lambda inst: float_least_eigenvector(inst),
        erratum=Erratum(
            corrected="the eigenvector of A^T A for the smallest eigenvalue of A^T A; all the eigenvalues of A^T A "
                      "are real and non-negative (its eigenvectors are real, not positive).",
            errata_id="E70 seed 002 §2:3.1: eigenvectors for eigenvalues", kind="typo", printed_check=_eigen_printed,
            witness=_printed_example))
def check_least_eigenvector(inst) -> Outcome:
    """The f minimising ||A f|| subject to ||f|| = 1 is the unit eigenvector of A^T A for its least eigenvalue; A^T A is
    symmetric positive semi-definite, so its eigenvalues are real and non-negative.

    Corrected form, exactly: the characteristic polynomial of X = A^T A has 9 real roots counted with
    multiplicity (Sturm: as many distinct real roots as the square-free part has degree) and none below 0."""
    from flint import fmpq_poly

    from ...estimation.real_roots import roots_above, sturm_count, cauchy_bound

    A = e8.design_matrix(inst["pairs"])
    cp = (A.T @ A).flint.charpoly()
    p = fmpq_poly(list(cp.coeffs()))
    sqfree = divmod(p, p.gcd(p.derivative()))[0]
    B = cauchy_bound(sqfree)
    real_distinct = sturm_count(sqfree, -B, B)
    negative = roots_above(fmpq_poly([c * (-1) ** k for k, c in enumerate(p.coeffs())]), 0)
    ok = real_distinct == sqfree.degree() and negative == 0
    return Outcome(ok, "" if ok else f"{real_distinct} distinct real roots of {sqfree.degree()}, {negative} negative",
                   {"distinct_real_eigenvalues": real_distinct, "negative_eigenvalues": negative})


def float_least_eigenvector(inst) -> FloatOutcome:
    """The SVD's last right singular vector (the float algorithm) gives ||A f|| no larger than 200 random unit
    vectors and equals numpy's least eigenvector of A^T A (up to sign)."""
    import numpy as np

    from ...floating import eight_point as ep

    A = _fl(e8.design_matrix(inst["pairs"]))
    A = A / np.linalg.norm(A, axis=1, keepdims=True)
    f = ep.least_eigenvector(A)
    w, V = np.linalg.eigh(A.T @ A)
    rnd = np.random.default_rng(0).normal(size=(200, 9))
    rnd /= np.linalg.norm(rnd, axis=1, keepdims=True)
    best = np.linalg.norm(A @ f)
    same = min(np.linalg.norm(f - V[:, 0]), np.linalg.norm(f + V[:, 0])) < 1e-6 or w[1] - w[0] < 1e-9 * w[-1]
    agree = best <= np.linalg.norm(A @ rnd.T, axis=0).min() + 1e-12 and same
    return FloatOutcome(bool(agree), f"||A f|| = {best:.3g}, least eigenvalue {w[0]:.3g}")


def gen_svd(src) -> dict:
    """F = U diag(r, s, t) V^T with exact rational rotations U, V (det of V flipped at random) and r >= s >= t >= 0,
    plus a singular G: a random matrix of rank <= 2 (two random rows and a combination), or F' (I + E) with E small."""
    U, V = gen.rotation(src), gen.rotation(src)
    if src.boolean():
        V = V @ Matrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]])
    sig = sorted((fmpq(draw_int(src, 0, 40), draw_int(src, 1, 9)) for _ in range(3)), reverse=True)
    r1, r2 = _ivec(src, 3), _ivec(src, 3)
    a, b = fmpq(draw_int(src, -4, 4), draw_int(src, 1, 4)), fmpq(draw_int(src, -4, 4), draw_int(src, 1, 4))
    G = Matrix.from_rows([r1, r2, r1 * a + r2 * b])
    if src.boolean():  # a singular matrix near the answer F', where the bound is nearly tight: F' (I + E)
        E = Matrix([[fmpq(draw_int(src, -2, 2), 50) for _ in range(3)] for _ in range(3)])
        G = e8.closest_singular_svd(U, sig, V) @ (identity(3) + E)
    return {"U": U, "V": V, "sigmas": sig, "G": G}


@checks("hartley-mundy/section-2.3.1/closest-singular-matrix", _src(S31, "constraint enforcement"), "text claim",
        generate=gen_svd, default_instances=20, float_check=lambda inst: float_closest_singular(inst))
def check_closest_singular(inst) -> Outcome:
    """For F = U diag(r, s, t) V^T (SVD, r >= s >= t), F' = U diag(r, s, 0) V^T minimises ||F - F'|| (Frobenius) subject
    to det F' = 0 (Tsai and Huang).

    On exact SVDs: det F' = 0, rank F' <= 2, ||F - F'||^2 = t^2, and ||F - G||^2 >= t^2 for the drawn singular
    G (a random rank-2 matrix, or F' plus a small singular perturbation)."""
    U, V, sig, G = inst["U"], inst["V"], inst["sigmas"], inst["G"]
    D = Matrix([[sig[i] if i == j else 0 for j in range(3)] for i in range(3)])
    F = U @ D @ V.T
    Fp = e8.closest_singular_svd(U, sig, V)
    dist = e8.frobenius_squared(F - Fp)
    other = e8.frobenius_squared(F - G)
    ok = Fp.det() == 0 and dist == sig[2] ** 2 and G.det() == 0 and other >= dist
    return Outcome(ok, "" if ok else f"||F - F'||^2 = {dist}, t^2 = {sig[2] ** 2}, ||F - G||^2 = {other}",
                   {"distance_squared": dist, "other_singular_distance_squared": other})


def float_closest_singular(inst) -> FloatOutcome:
    import numpy as np

    from ...floating import eight_point as ep

    U, V, sig = inst["U"], inst["V"], inst["sigmas"]
    D = Matrix([[sig[i] if i == j else 0 for j in range(3)] for i in range(3)])
    F = _fl(U @ D @ V.T)
    exact = _fl(e8.closest_singular_svd(U, sig, V))
    got = ep.closest_singular(F)
    err = np.abs(got - exact).max()
    tied = sig[1] == sig[2]  # then the nearest singular matrix is not unique
    return FloatOutcome(bool(tied or err < 1e-9 * max(1.0, np.abs(F).max())), f"max deviation {err:.2e}")


# ---------------------------------------------------------------------------------------------------------------
# §2:3.2: transformation of the input
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/section-2.3.2/transformed-residual", _src(S32, "u^'^T F^ u^ = u'^T F u"), "text claim",
        generate=gen_transform, default_instances=20, proof="hartley_mundy_section_2_3_2_residual", expected="proved")
def check_transformed_residual(inst) -> Outcome:
    """With u^ = T u, u^' = T' u' and F^ = T'^{-T} F T^{-1}: u^'^T F^ u^ = u'^T F u, and F = T'^T F^ T (step 3).

    Both identities exactly on rational T, T' (affine and projective), F, u, u'."""
    u, u2, F, T, T2 = inst["u"], inst["u2"], inst["F"], inst["T"], inst["T2"]
    Fh = e8.transformed_fundamental(F, T, T2)
    lhs, rhs = e8.epipolar_residual(Fh, T @ u, T2 @ u2), e8.epipolar_residual(F, u, u2)
    ok = lhs == rhs and e8.denormalise(Fh, T, T2) == F
    return Outcome(ok, "" if ok else f"u^'^T F^ u^ = {lhs}, u'^T F u = {rhs}", {"residual": rhs})


@checks("hartley-mundy/section-2.3.2/equation-matrix", _src(S32, "A^ = A S"), "text claim",
        generate=lambda src: {**gen_transform(src), **gen_scene(src)}, default_instances=15)
def check_equation_matrix(inst) -> Outcome:
    """Under u^ = T u, u^' = T' u' the equation matrix becomes A^ = A S with S a 9 x 9 matrix written in terms of T and
    T'; the map f^ -> S f^ is F^ -> T'^T F^ T.

    S = kron(T', T)^T (row-major) and kron(T, T')^T (column-major, the order of (2.16)): A(T u, T' u') = A(u, u') S
    exactly in both orders, and S vec(F^) = vec(T'^T F^ T)."""
    pairs, T, T2, F = inst["pairs"], inst["T"], inst["T2"], inst["F"]
    out = {}
    for order in (e8.ROW_MAJOR, e8.COLUMN_MAJOR):
        S = e8.transformation_matrix(T, T2, order)
        A = e8.design_matrix(pairs, order)
        Ah = e8.design_matrix([(T @ u, T2 @ u2) for u, u2 in pairs], order)
        if Ah != A @ S or S @ e8.vec(F, order) != e8.vec(e8.denormalise(F, T, T2), order):
            return Outcome(False, f"{order}: A^ != A S or S f^ != vec(T'^T F^ T)")
        out[order] = "A^ = A S"
    return Outcome(True, "", out)


PRINTED_S = [100, 100, 10, 100, 100, 10, 10, 10, 1]
PRINTED_STS = [10 ** 4, 10 ** 4, 10 ** 2, 10 ** 4, 10 ** 4, 10 ** 2, 10 ** 2, 10 ** 2, 1]


@checks("hartley-mundy/section-2.3.2/example-diag-10", _src(S32, "T = T' = diag(10, 10, 1)"), "example",
        examples={"printed": {"T": Matrix([[10, 0, 0], [0, 10, 0], [0, 0, 1]])}})
def check_example_diag_10(inst) -> Outcome:
    """For T = T' = diag(10, 10, 1), S = diag(10^2, 10^2, 10, 10^2, 10^2, 10, 10, 10, 1) (f row-major) and S^T S =
    diag(10^4, 10^4, 10^2, 10^4, 10^4, 10^2, 10^2, 10^2, 1).

    S computed from T, T' (:func:`transformation_matrix`) against the printed diagonals, in the printed row-major
    order and in the column-major order of (2.16) (the same diagonal: S is symmetric under i <-> j here)."""
    T = inst["T"]
    res = {}
    for order in (e8.ROW_MAJOR, e8.COLUMN_MAJOR):
        S = e8.transformation_matrix(T, T, order)
        StS = S.T @ S
        diag_ok = all(S[i, j] == (PRINTED_S[i] if i == j else 0) for i in range(9) for j in range(9))
        sts_ok = all(StS[i, j] == (PRINTED_STS[i] if i == j else 0) for i in range(9) for j in range(9))
        if not (diag_ok and sts_ok):
            return Outcome(False, f"{order}: S diagonal {[S[i, i] for i in range(9)]}, "
                                  f"S^T S {[StS[i, i] for i in range(9)]}")
        res[order] = [S[i, i] for i in range(9)]
    return Outcome(True, "", {"S_diagonal": res})


def _groups(S: Matrix) -> list:
    """Index sets on which the diagonal S^T S is constant (its eigenspaces are the coordinate subspaces)."""
    d = [S[i, i] ** 2 for i in range(9)]
    return [[i for i in range(9) if d[i] == v] for v in sorted(set(d))]


@checks("hartley-mundy/section-2.3.2/non-invariance", _src(S32, "S^{-1} f is not an eigenvector"), "text claim",
        generate=gen_noisy_scaled, default_instances=10, hypothesis=lambda inst: solve_linear(inst["pairs"]).rank == 9,
        float_check=lambda inst: float_non_invariance(inst))
def check_non_invariance(inst) -> Outcome:
    """For noisy matches (A of rank 9) and T = diag(s, s, 1), T' = diag(s', s', 1) not both the identity, S^{-1} f is
    not the least eigenvector of (AS)^T (AS) — in fact not an eigenvector at all — since (AS)^T AS S^{-1} f = lambda S^T
    S S^{-1} f; so normalising changes the 8-point solution.

    For diagonal S, S^{-1} f is an eigenvector of S^T X S (X = A^T A, X f = lambda f, lambda > 0) iff S^2 f is
    parallel to f iff f lies in one eigenspace of S^T S, a coordinate subspace span(e_g).  No eigenvector of X lies
    in one: for each group g the block X[not g, g] has full column rank (exact), so X f_g = lambda f_g forces
    f_g = 0.  Also checked: the identity S^T X S S^{-1} v = S^T X v for the rational v = e_1 (the derivation's
    first step)."""
    A = e8.design_matrix(inst["pairs"])
    S = e8.transformation_matrix(inst["T"], inst["T2"])
    X = A.T @ A
    groups = _groups(S)
    if len(groups) == 1:
        return Outcome(False, "S^T S is a multiple of I: the claim needs T, T' not both scalings of I")
    ranks = {}
    for g in groups:
        rest = [i for i in range(9) if i not in g]
        block = Matrix([[X[i, j] for j in g] for i in rest])
        ranks[str(g)] = block.rank()
        if block.rank() != len(g):
            return Outcome(False, f"an eigenvector of A^T A may lie in span(e_{g}): block rank {block.rank()}",
                           {"block_ranks": ranks})
    v = Vector([1, 0, 0, 0, 0, 0, 0, 0, 0])
    ident = S.T @ X @ S @ S.inverse() @ v == S.T @ X @ v
    return Outcome(ident, "", {"groups": groups, "block_ranks": ranks})


def float_non_invariance(inst) -> FloatOutcome:
    """In float: g = S^{-1} f (f the least eigenvector of A^T A) is far from every eigenvector of M = (AS)^T AS:
    1 - max_i |v_i . g| over M's unit eigenvectors v_i exceeds 1e-6 (for an eigenvector it is ~1e-16).

    "Far" depends on the data: with coordinates of order 1 (these instances) it is; with pixel coordinates
    (~256) f is dominated by f_33 and the residual lambda S^T S f^ is tiny against the eigengap of M, so
    S^{-1} f is within ~1e-7 rad of the least eigenvector of (AS)^T AS for T = diag(10, 10, 1) — not an
    eigenvector, as the exact check shows, but not 'very far' either (measured on the house analogue)."""
    import numpy as np

    from ...floating import eight_point as ep

    A = _fl(e8.design_matrix(inst["pairs"]))
    S = _fl(e8.transformation_matrix(inst["T"], inst["T2"]))
    g = np.linalg.solve(S, ep.least_eigenvector(A))
    g /= np.linalg.norm(g)
    _, V = np.linalg.eigh((A @ S).T @ (A @ S))
    gap = 1 - np.abs(V.T @ g).max()
    return FloatOutcome(bool(gap > 1e-6), f"1 - max |v_i . S^-1 f| = {gap:.3g}")


# ---------------------------------------------------------------------------------------------------------------
# §2:3.3: the condition of the system
# ---------------------------------------------------------------------------------------------------------------

def gen_image_200(src) -> dict:
    """N in 8..20 matches in a 200 x 200 image, points 'of the form (100, 100, 1)': integer pixels in [60, 140]."""
    n = draw_int(src, 8, 20)
    return {"pairs": [(_pixel(src, 60, 140), _pixel(src, 60, 140)) for _ in range(n)]}


@checks("hartley-mundy/section-2.3.3/condition-bound", _src(S33, "interlacing bound"), "text claim",
        generate=gen_image_200, default_instances=10,
        examples={"printed diagonal": {"diagonal": [10 ** 8, 10 ** 8, 10 ** 4, 10 ** 8, 10 ** 8, 10 ** 4, 10 ** 4,
                                                     10 ** 4, 1]}},
        float_check=lambda inst: float_condition(inst))
def check_condition_bound(inst) -> Outcome:
    """With X = A^T A, lambda_8(X) <= lambda_1(X_2) <= trace(X_2) (X_r the trailing r x r block, by interlacing) and
    lambda_1(X) >= max_i X_ii, so kappa = lambda_1 / lambda_8 >= max_i X_ii / trace(X_2); for the diagonal (10^8, 10^8,
    10^4, 10^8, 10^8, 10^4, 10^4, 10^4, 1) that is 10^8 / (10^4 + 1).

    Exact: both inequalities certified by Descartes' rule on the characteristic polynomial of X (real-rooted):
    at least one eigenvalue >= max X_ii and at most 7 > trace(X_2).  The printed example: the bound of its diagonal
    is 10^8 / (10^4 + 1) exactly."""
    if "diagonal" in inst:
        d = [fmpq(x) for x in inst["diagonal"]]
        b = max(d) / (d[7] + d[8])
        ok = b == fmpq(10 ** 8, 10 ** 4 + 1)
        return Outcome(ok, "" if ok else f"bound {b}", {"bound": b})
    cb = e8.condition_bound(e8.design_matrix(inst["pairs"]))
    return Outcome(cb.certified, "" if cb.certified else f"counts {cb.above_max_diagonal}, {cb.above_trace}",
                   {"bound": cb.bound, "eigenvalues_at_least_max_diagonal": cb.above_max_diagonal,
                    "eigenvalues_above_trace_X2": cb.above_trace})


def float_condition(inst) -> FloatOutcome | None:
    """'Usually lambda_8 will be much smaller than 10^4 + 1 and the condition number far greater': the float kappa
    is above the exact bound."""
    if "pairs" not in inst:
        return None
    from ...floating import eight_point as ep

    A = e8.design_matrix(inst["pairs"])
    kappa = ep.condition_number(_fl(A))
    bound = float(e8.condition_bound(A).bound)
    return FloatOutcome(kappa >= bound * (1 - 1e-9), f"kappa {kappa:.3g} >= bound {bound:.3g}")


def gen_rotation_tan(src) -> dict:
    """d_8 > 0 and a rational tan(theta) = t (0 < |t| < 1), theta the rotation angle."""
    d = fmpq(draw_int(src, 1, 50), draw_int(src, 1, 9))
    while True:
        t = fmpq(draw_int(src, -8, 8), 9)
        if t != 0:
            return {"d8": d, "t": t}


def _off_diagonal_after(d8, eps, t) -> fmpq:
    """(1 + t^2) times the off-diagonal entry of V^T [[d8, eps], [eps, 0]] V for the rotation V by theta,
    tan theta = t (cos^2 = 1/(1+t^2), cos sin = t/(1+t^2), cos^2 - sin^2 = (1-t^2)/(1+t^2))."""
    return -t * d8 + (1 - t * t) * eps


def _rotation_printed(inst) -> Outcome:
    """'In order to restore this matrix to diagonal form we need to multiply left and right by V^T and V, where V is a
    rotation through an angle theta = arctan(2 eps / d_8)'

    As printed, theta = arctan(2 eps / d8): tan theta = t means eps = t d8 / 2; is the matrix diagonal after V?"""
    d8, t = inst["d8"], inst["t"]
    off = _off_diagonal_after(d8, t * d8 / 2, t)
    return Outcome(off == 0, "" if off == 0 else f"tan theta = {t}, eps = {t * d8 / 2}: off-diagonal (1+t^2) x "
                   f"entry = {off} != 0", {"off_diagonal_scaled": off})


@checks("hartley-mundy/section-2.3.3/perturbation-rotation", _src(S33, "theta = arctan(2 eps / d_8)"), "text claim",
        generate=gen_rotation_tan, default_instances=20,
        erratum=Erratum(corrected="theta = (1/2) arctan(2 eps / d_8), i.e. tan 2 theta = 2 eps / d_8 (the Jacobi "
                                  "rotation)",
                        errata_id="E71 seed 002 §2:3.3: the Jacobi angle is half of arctan(2 eps/d_8)", kind="error",
                        printed_check=_rotation_printed, witness={"d8": fmpq(1), "t": fmpq(1, 2)}))
def check_perturbation_rotation(inst) -> Outcome:
    """The perturbed block [[d_8, eps], [eps, 0]] is restored to diagonal form by V^T . V with V the rotation by theta,
    tan 2 theta = 2 eps / d_8 (printed: theta = arctan(2 eps / d_8)).

    Corrected form, exactly, with t = tan theta rational: tan 2 theta = 2t/(1 - t^2) = 2 eps / d_8 gives
    eps = t d_8 / (1 - t^2), and the rotated off-diagonal entry vanishes; any other eps leaves it nonzero (the
    angle is unique in (-pi/4, pi/4))."""
    d8, t = inst["d8"], inst["t"]
    eps = t * d8 / (1 - t * t)
    off = _off_diagonal_after(d8, eps, t)
    other = _off_diagonal_after(d8, eps + 1, t)
    ok = off == 0 and other != 0
    return Outcome(ok, "" if ok else f"off-diagonal {off}", {"eps": eps, "tan_theta": t})


