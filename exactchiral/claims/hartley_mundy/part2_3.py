"""Seed 002 §2:3.1-2:3.5 (Hartley & Mundy): the 8-point algorithm, the transformation of its input, the condition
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

S31, S32, S33, S34, S35, S36 = "§2:3.1", "§2:3.2", "§2:3.3", "§2:3.4", "§2:3.5", "§2:3.6"


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _fl(M):
    import numpy as np

    return np.array(M.to_numpy(), dtype=float)


# ---------------------------------------------------------------------------------------------------------------
# instances
# ---------------------------------------------------------------------------------------------------------------

def _ivec(src, n: int, h: int = 9, nonzero=True) -> Vector:
    while True:
        v = Vector([draw_int(src, -h, h) for _ in range(n)])
        if not (nonzero and v.is_zero()):
            return v


def _pixel(src, lo: int = 1, hi: int = 200) -> Vector:
    return Vector([draw_int(src, lo, hi), draw_int(src, lo, hi), 1])


def _matches(src, cams, n: int, kind: str) -> list:
    """n exact matches of a two-camera scene: ``generic`` world points, ``coplanar`` (all on the plane z = 0), or
    ``noisy`` (generic, each image point moved by a small rational amount)."""
    out = []
    for _ in range(n):
        X = world_point(src, cams)
        if kind == "coplanar":
            X = Vector([X[0], X[1], 0, X[3] if X[3] != 0 else 1])
            if any(u.is_zero() for u in (cams[0].matrix @ X, cams[1].matrix @ X)):
                continue
        u1, u2 = images(cams, X)
        if kind == "noisy":
            u2 = u2 + Vector([fmpq(draw_int(src, -3, 3), 97), fmpq(draw_int(src, -3, 3), 89), 0])
        out.append((u1, u2))
    return out


def gen_scene(src) -> dict:
    """Two generic integer cameras and N in 8..14 matches of a kind (generic, coplanar, noisy)."""
    cams = generic_cameras(src, 2, height=6)
    kind = src.choice(("generic", "generic", "coplanar", "noisy"))
    n = draw_int(src, 8, 14)
    return {"cameras": cams, "kind": kind, "pairs": _matches(src, cams, n, kind)}


def gen_identity(src) -> dict:
    return {"u": _ivec(src, 3), "u2": _ivec(src, 3), "F": Matrix([list(_ivec(src, 3, nonzero=False))
                                                               for _ in range(3)])}


def gen_transform(src) -> dict:
    """An identity instance plus two invertible transformations T, T' (affine or projective)."""
    inst = gen_identity(src)
    for key in ("T", "T2"):
        M = gen.invertible_matrix(src, 3, height=6)
        if src.boolean():  # affine: last row (0, 0, 1)
            rows = M.rows()
            rows[2] = Vector([0, 0, 1])
            M = Matrix.from_rows(rows)
            if M.det() == 0:
                M = identity(3)
        inst[key] = M
    return inst


def _unit_point(src) -> Vector:
    """A point with coordinates of order 1 (tenths in [-2, 2]), like normalised image coordinates."""
    return Vector([fmpq(draw_int(src, -20, 20), 10), fmpq(draw_int(src, -20, 20), 10), 1])


def gen_noisy_scaled(src) -> dict:
    """Inconsistent matches (rank-9 A) with coordinates of order 1 and T = diag(s, s, 1), T' = diag(s', s', 1)."""
    n = draw_int(src, 9, 14)
    pairs = [(_unit_point(src), _unit_point(src)) for _ in range(n)]
    s, s2 = draw_int(src, 2, 12), draw_int(src, 2, 12)
    return {"pairs": pairs, "T": Matrix([[s, 0, 0], [0, s, 0], [0, 0, 1]]),
            "T2": Matrix([[s2, 0, 0], [0, s2, 0], [0, 0, 1]])}


# ---------------------------------------------------------------------------------------------------------------
# §2:3.1: the linear solution and the singularity constraint
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-2.15", _src(S31, "(2.15)-(2.16)"), "text claim",
        "The match (u, v, 1) <-> (u', v', 1) gives the equation uu'f11 + uv'f21 + uf31 + vu'f12 + vv'f22 + vf32 + "
        "u'f13 + v'f23 + f33 = 0 (2.15), i.e. the row (uu', uv', u, vu', vv', v, u', v', 1) (2.16) times the "
        "column-major vector of F is u'^T F u.",
        generate=gen_identity, default_instances=20)
def check_equation_2_15(inst) -> Outcome:
    """(2.15) term by term, (2.16) as :func:`design_row` in column-major order, each equal to u'^T F u for the point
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


@checks("hartley-mundy/section-2.3.1/rank-of-A", _src(S31, "rank of A (2.17)"), "text claim",
        "For exact matches of a two-camera scene (N >= 8) A has rank at most 8 and F spans its null space; 'except "
        "for exceptional configurations' (here: coplanar scene points) the rank is exactly 8; with inaccurate "
        "matches A has rank 9 (no nonzero solution of A f = 0).",
        generate=gen_scene, default_instances=16)
def check_rank_of_A(inst) -> Outcome:
    """The exact rank of A (:func:`solve_linear`, certified by a nonzero minor and the null basis), against the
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
    """As printed: 'all its eigenvectors are real and positive, or zero'.  Orthonormal eigenvectors of X = A^T A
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
        "The f minimising ||A f|| subject to ||f|| = 1 is the unit eigenvector of A^T A for its least eigenvalue; "
        "A^T A is symmetric positive semi-definite, so its eigenvalues are real and non-negative.",
        generate=gen_noisy_scaled, default_instances=10, examples={"pixel-like": _printed_example},
        float_check=lambda inst: float_least_eigenvector(inst),
        erratum=Erratum(
            printed="'the solution to this problem is the unit eigenvector of A^T A corresponding to the smallest "
                    "eigenvalue of A. Note that since A^T A is positive semi-definite and symmetric, all its "
                    "eigenvectors are real and positive, or zero.'",
            corrected="the eigenvector of A^T A for the smallest eigenvalue of A^T A; all the eigenvalues of A^T A "
                      "are real and non-negative (its eigenvectors are real, not positive).",
            errata_id="E70 seed 002 §2:3.1: eigenvectors for eigenvalues", kind="typo",
            printed_check=_eigen_printed, witness=_printed_example))
def check_least_eigenvector(inst) -> Outcome:
    """Corrected form, exactly: the characteristic polynomial of X = A^T A has 9 real roots counted with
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
        "For F = U diag(r, s, t) V^T (SVD, r >= s >= t), F' = U diag(r, s, 0) V^T minimises ||F - F'|| (Frobenius) "
        "subject to det F' = 0 (Tsai and Huang).",
        generate=gen_svd, default_instances=20, float_check=lambda inst: float_closest_singular(inst))
def check_closest_singular(inst) -> Outcome:
    """On exact SVDs: det F' = 0, rank F' <= 2, ||F - F'||^2 = t^2, and ||F - G||^2 >= t^2 for the drawn singular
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
        "With u^ = T u, u^' = T' u' and F^ = T'^{-T} F T^{-1}: u^'^T F^ u^ = u'^T F u, and F = T'^T F^ T (step 3).",
        generate=gen_transform, default_instances=20, proof="hartley_mundy_section_2_3_2_residual",
        expected="proved")
def check_transformed_residual(inst) -> Outcome:
    """Both identities exactly on rational T, T' (affine and projective), F, u, u'."""
    u, u2, F, T, T2 = inst["u"], inst["u2"], inst["F"], inst["T"], inst["T2"]
    Fh = e8.transformed_fundamental(F, T, T2)
    lhs, rhs = e8.epipolar_residual(Fh, T @ u, T2 @ u2), e8.epipolar_residual(F, u, u2)
    ok = lhs == rhs and e8.denormalise(Fh, T, T2) == F
    return Outcome(ok, "" if ok else f"u^'^T F^ u^ = {lhs}, u'^T F u = {rhs}", {"residual": rhs})


@checks("hartley-mundy/section-2.3.2/equation-matrix", _src(S32, "A^ = A S"), "text claim",
        "Under u^ = T u, u^' = T' u' the equation matrix becomes A^ = A S with S a 9 x 9 matrix written in terms of "
        "T and T'; the map f^ -> S f^ is F^ -> T'^T F^ T.",
        generate=lambda src: {**gen_transform(src), **gen_scene(src)}, default_instances=15)
def check_equation_matrix(inst) -> Outcome:
    """S = kron(T', T)^T (row-major) and kron(T, T')^T (column-major, the order of (2.16)): A(T u, T' u') = A(u, u') S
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
        "For T = T' = diag(10, 10, 1), S = diag(10^2, 10^2, 10, 10^2, 10^2, 10, 10, 10, 1) (f row-major) and "
        "S^T S = diag(10^4, 10^4, 10^2, 10^4, 10^4, 10^2, 10^2, 10^2, 1).",
        examples={"printed": {"T": Matrix([[10, 0, 0], [0, 10, 0], [0, 0, 1]])}})
def check_example_diag_10(inst) -> Outcome:
    """S computed from T, T' (:func:`transformation_matrix`) against the printed diagonals, in the printed row-major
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
        "For noisy matches (A of rank 9) and T = diag(s, s, 1), T' = diag(s', s', 1) not both the identity, "
        "S^{-1} f is not the least eigenvector of (AS)^T (AS) — in fact not an eigenvector at all — since "
        "(AS)^T AS S^{-1} f = lambda S^T S S^{-1} f; so normalising changes the 8-point solution.",
        generate=gen_noisy_scaled, default_instances=10,
        hypothesis=lambda inst: solve_linear(inst["pairs"]).rank == 9,
        float_check=lambda inst: float_non_invariance(inst))
def check_non_invariance(inst) -> Outcome:
    """For diagonal S, S^{-1} f is an eigenvector of S^T X S (X = A^T A, X f = lambda f, lambda > 0) iff S^2 f is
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
        "With X = A^T A, lambda_8(X) <= lambda_1(X_2) <= trace(X_2) (X_r the trailing r x r block, by interlacing) "
        "and lambda_1(X) >= max_i X_ii, so kappa = lambda_1 / lambda_8 >= max_i X_ii / trace(X_2); for the "
        "diagonal (10^8, 10^8, 10^4, 10^8, 10^8, 10^4, 10^4, 10^4, 1) that is 10^8 / (10^4 + 1).",
        generate=gen_image_200, default_instances=10,
        examples={"printed diagonal": {"diagonal": [10 ** 8, 10 ** 8, 10 ** 4, 10 ** 8, 10 ** 8, 10 ** 4, 10 ** 4,
                                                     10 ** 4, 1]}},
        float_check=lambda inst: float_condition(inst))
def check_condition_bound(inst) -> Outcome:
    """Exact: both inequalities certified by Descartes' rule on the characteristic polynomial of X (real-rooted):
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
    """As printed, theta = arctan(2 eps / d8): tan theta = t means eps = t d8 / 2; is the matrix diagonal after V?"""
    d8, t = inst["d8"], inst["t"]
    off = _off_diagonal_after(d8, t * d8 / 2, t)
    return Outcome(off == 0, "" if off == 0 else f"tan theta = {t}, eps = {t * d8 / 2}: off-diagonal (1+t^2) x "
                   f"entry = {off} != 0", {"off_diagonal_scaled": off})


@checks("hartley-mundy/section-2.3.3/perturbation-rotation", _src(S33, "theta = arctan(2 eps / d_8)"), "text claim",
        "The perturbed block [[d_8, eps], [eps, 0]] is restored to diagonal form by V^T . V with V the rotation by "
        "theta, tan 2 theta = 2 eps / d_8 (printed: theta = arctan(2 eps / d_8)).",
        generate=gen_rotation_tan, default_instances=20,
        erratum=Erratum(
            printed="'In order to restore this matrix to diagonal form we need to multiply left and right by V^T and "
                    "V, where V is a rotation through an angle theta = arctan(2 eps / d_8)'",
            corrected="theta = (1/2) arctan(2 eps / d_8), i.e. tan 2 theta = 2 eps / d_8 (the Jacobi rotation)",
            errata_id="E71 seed 002 §2:3.3: the Jacobi angle is half of arctan(2 eps/d_8)", kind="error",
            printed_check=_rotation_printed, witness={"d8": fmpq(1), "t": fmpq(1, 2)}))
def check_perturbation_rotation(inst) -> Outcome:
    """Corrected form, exactly, with t = tan theta rational: tan 2 theta = 2t/(1 - t^2) = 2 eps / d_8 gives
    eps = t d_8 / (1 - t^2), and the rotated off-diagonal entry vanishes; any other eps leaves it nonzero (the
    angle is unique in (-pi/4, pi/4))."""
    d8, t = inst["d8"], inst["t"]
    eps = t * d8 / (1 - t * t)
    off = _off_diagonal_after(d8, eps, t)
    other = _off_diagonal_after(d8, eps + 1, t)
    ok = off == 0 and other != 0
    return Outcome(ok, "" if ok else f"off-diagonal {off}", {"eps": eps, "tan_theta": t})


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
        "sum_i u_i u_i^T is symmetric positive definite, so sum u_i u_i^T = N K K^T with K upper triangular "
        "(Choleski); u^_i = K^{-1} u_i has sum u^ u^^T = N I: centroid at the origin, both principal moments 1; "
        "K^{-1} is upper triangular, hence affine.  (Positive definite iff the points are not collinear.)",
        generate=gen_point_cloud, default_instances=24, directions={"if": 4, "only_if": 8},
        float_check=lambda inst: float_nonisotropic(inst))
def check_nonisotropic(inst) -> Outcome:
    """Exactly, through K = U D^{1/2} (:func:`choleski_form`, U unit upper triangular, D diagonal rational): the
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
        "The isotropic normalisation translates each image's points so that their centroid is at the origin and "
        "scales them (one factor for u and v) so that their average distance from the origin is sqrt 2.",
        generate=lambda src: {"points": [_pixel(src, 0, 512) for _ in range(draw_int(src, 3, 30))]},
        default_instances=15)
def check_isotropic(inst) -> Outcome:
    """The float transform of :func:`~exactchiral.floating.eight_point.isotropic_transform` against the definition:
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
        "Scaling the coordinates of u_i and u'_i by 100 multiplies the first two rows and the first two columns of F "
        "by 10^{-2} (the top-left 2 x 2 block by 10^{-4}); from normalised entries of magnitude 1 F has the orders "
        "of magnitude (2.19).",
        generate=lambda src: {"F": gen_identity(src)["F"], "s": draw_int(src, 2, 200)},
        examples={"printed (s = 100)": {"F": Matrix([[1, 1, 1], [1, 1, 1], [1, 1, 1]]), "s": 100}},
        default_instances=15)
def check_equation_2_19(inst) -> Outcome:
    """F^ = T^{-T} F T^{-1} with T = diag(s, s, 1): entry (i, j) multiplied by w_i w_j, w = (1/s, 1/s, 1), exactly;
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
        "Permuting the three homogeneous coordinates in either or both images gives another realizable set of "
        "matches, whose fundamental matrix is the original one with rows and/or columns permuted.",
        generate=lambda src: {**gen_scene(src), "p": src.choice(PERMUTATIONS), "p2": src.choice(PERMUTATIONS)},
        default_instances=15)
def check_permutation(inst) -> Outcome:
    """P u <-> P' u' are the images of the same world points under the cameras P A, P' B (realizable), and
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
        "The most important entries in the fundamental matrix are precisely those that are subject to the largest "
        "relative perturbation when enforcing the singularity constraint without prior normalization; after "
        "normalization no entry is more important than another in computing epipolar lines.",
        generate=lambda src: {"seed": src.integer(0, 2 ** 31 - 1)}, default_instances=2)
def check_most_important_entries(inst) -> Outcome:
    """Float, on the house analogue (512 x 512, coordinates ~(256, 256, 1)), 8 subsets of 30 matches, the linear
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
        "The house images' fundamental matrix (2.20), printed to 4 digits, is singular to printing precision, more "
        "unbalanced than (2.19) predicts (the image is 512 x 512), and its epipoles are a long way from the image "
        "centre (Fig. 2.1).",
        examples={"printed": {"F": PRINTED_220}})
def check_equation_2_20(inst) -> Outcome:
    """Exact: (1) det is affine in each entry, so over the box of the rounding intervals (each entry +- half a unit in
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
    """As printed: d(u', F u) = u'^T F u / sqrt(lambda^2 + nu^2) (squared, for u' with w' = 1)."""
    F, u, u2 = inst["F"], inst["u"], inst["u2"]
    l = F @ u
    printed = e8.epipolar_residual(F, u, u2 / u2[2]) ** 2 / (l[0] ** 2 + l[2] ** 2)
    true = _foot_distance_squared(l, u2)
    return Outcome(printed == true, "" if printed == true else f"printed d^2 = {printed}, true d^2 = {true}",
                   {"printed_d2": printed, "true_d2": true})


@checks("hartley-mundy/section-2.3.6/epipolar-distance", _src(S36, "Iterative Linear: d(u', F u)"), "text claim",
        "With F u = (lambda, mu, nu), the distance of u' (w' = 1) from the epipolar line F u is "
        "|u'^T F u| / sqrt(lambda^2 + mu^2); weighting the equation u'^T F u = 0 by 1 / sqrt(lambda^2 + mu^2) makes "
        "it measure that distance.",
        generate=gen_distance, default_instances=20,
        erratum=Erratum(
            printed="'Writing F u_i = (lambda, mu, nu)^T, the distance d(u'_i, F u_i) is equal to u'_i^T F u_i / "
                    "sqrt(lambda^2 + nu^2). Thus, weighting the equation u'_i^T F u_i = 0 by the weight "
                    "sqrt(lambda^2 + nu^2), where lambda and mu are computed from the current estimate of F, one "
                    "measures the distance'",
            corrected="d(u'_i, F u_i) = |u'_i^T F u_i| / sqrt(lambda^2 + mu^2), and the weight is "
                      "1 / sqrt(lambda^2 + mu^2) (as the symmetric weight w_i printed next implies)",
            errata_id="E72 seed 002 §2:3.6: the point-line distance divides by sqrt(lambda^2 + mu^2)", kind="typo",
            printed_check=_distance_printed,
            witness={"F": Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), "u": Vector([1, 2, 1]), "u2": Vector([3, 1, 1])}))
def check_epipolar_distance(inst) -> Outcome:
    """Corrected form: d^2 = (u'^T F u)^2 / (lambda^2 + mu^2) equals |u' - q|^2 for the foot q of the perpendicular
    from u' to F u (computed independently), and the weighted residual squared (u'^T F u)^2 / (lambda^2 + mu^2) is
    that d^2."""
    F, u, u2 = inst["F"], inst["u"], inst["u2"]
    d2 = e8.epipolar_distance_squared(F, u, u2)
    foot = _foot_distance_squared(F @ u, u2)
    ok = d2 == foot
    return Outcome(ok, "" if ok else f"formula {d2}, foot of the perpendicular {foot}", {"d2": d2})


@checks("hartley-mundy/section-2.3.6/iterative-linear-weight", _src(S36, "Iterative Linear: w_i"), "text claim",
        "Multiplying u'_i^T F u_i = 0 by w_i = ((lambda^2 + mu^2 + lambda'^2 + mu'^2) / ((lambda^2 + mu^2)"
        "(lambda'^2 + mu'^2)))^{1/2} (F u = (lambda, mu, nu), F^T u' = (lambda', mu', nu')) makes it measure "
        "sqrt(d(u'_i, F u_i)^2 + d(u_i, F^T u'_i)^2).",
        generate=gen_distance, default_instances=20, float_check=lambda inst: float_bz_weight(inst))
def check_iterative_linear_weight(inst) -> Outcome:
    """Exactly, squared: w_i^2 (u'^T F u)^2 = d(u', F u)^2 + d(u, F^T u')^2, the distances from the foot of the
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
        "The normalized 8-point algorithm (Normalization, Solution, Constraint enforcement, Denormalization) "
        "returns a rank-2 matrix, and from exact matches of a scene it returns the scene's fundamental matrix.",
        generate=gen_exact_matches, default_instances=12, hypothesis=lambda inst: all(
            u[2] != 0 and v[2] != 0 for u, v in inst["pairs"]),
        float_check=lambda inst: float_opencv(inst))
def check_normalised_8_point(inst) -> Outcome:
    """The float algorithm (:func:`~exactchiral.floating.eight_point.eight_point`, isotropic, both stages) on the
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


@checks("hartley-mundy/section-2.3.6/graph-2/n-8", _src(S36, "Graph 2, N = 8"), "text claim",
        "For N = 8 normalization has no effect on stage 1 (the equations are solved, not a least-squares "
        "problem): the unnormalised and stage-1-normalised algorithms give the same F, and so do the stage-2 and "
        "both-stage ones.",
        generate=gen_eight_noisy, default_instances=10, hypothesis=lambda inst: solve_linear(inst["pairs"]).rank == 8,
        float_check=lambda inst: float_n_8(inst))
def check_graph_2_n_8(inst) -> Outcome:
    """Exactly: A has rank 8, so its null vector f is unique, and the null vector of A S (the transformed equations,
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
