"""Seed 002 (Hartley & Mundy) Part VI §6:1-6:2: the absolute conic and the DIAC, Kruppa's equations (6.1)-(6.4) and
their special cases (§6:2.1), checked exactly on scenes K [R_i | -R_i c_i] with rational K, Cayley rotations and
rational centres (:mod:`exactchiral.calibration.scenes`).

Extraction garbles (not errata): "C = KK/tr" is K K^T; "As was shown in section 6:6.5" (6:2) refers to 6:1; the SVD
display of §6:2 is read as F = U diag(r, s, 1) E W V^T with W = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], the factor the
text then uses (A = W V^T).
"""

from __future__ import annotations

import numpy as np
from flint import fmpq, fmpq_mpoly_ctx

from ...calibration import absolute_conic as ac
from ...calibration import floating as cfl
from ...calibration import kruppa as kr
from ...calibration import scenes
from ...numbers import Matrix, Vector, identity, projectively_equal
from ...tensors import fundamental_matrix, skew
from ..base import Erratum, FloatOutcome, Outcome, Source, checks


def _src(section: str, number: str) -> Source:
    return Source("002", section, number)


def _pair(src, **kw) -> dict:
    sc = scenes.euclidean_scene(src, m=2, n=1, **kw)
    A, B = sc["cameras"]
    return {"K": sc["K"], "cameras": sc["cameras"], "F": fundamental_matrix(A, B)}


def _triple(src) -> dict:
    sc = scenes.euclidean_scene(src, m=3, n=1)
    A, B, C = sc["cameras"]
    return {"K": sc["K"], "cameras": sc["cameras"],
            "Fs": [fundamental_matrix(A, B), fundamental_matrix(A, C), fundamental_matrix(B, C)]}


def _perturbed(C) -> Matrix:
    return C + Matrix([[1, 1, 0], [1, 2, 1], [0, 1, 3]])


# --- §6:1 ------------------------------------------------------------------------------------------------------------

def gen_camera(src) -> dict:
    K = scenes.random_calibration(src)
    R = scenes.random_cayley(src)
    t = Vector([fmpq(src.integer(-6, 6), src.integer(1, 3)) for _ in range(3)])
    P = scenes.euclidean_camera(K, R, t)
    lam = fmpq(src.choice((-3, -1, 1, 2, 5)), src.integer(1, 3))
    R2 = scenes.random_cayley(src)
    return {"K": K, "P": P.matrix * lam, "P2": scenes.euclidean_camera(K, R2, -t).matrix}


@checks("hartley-mundy/section-6.1/iac", _src("§6:1", "the DIAC and calibration"), "definition", generate=gen_camera,
        default_instances=20)
def check_iac(inst) -> Outcome:
    """For P = K [R | -R t] a point (x, y, z, 0) of the absolute conic x^T x = 0 maps to u = K R x, and u lies on the
    conic K^{-T} K^{-1} (the IAC) iff x^T x = 0; the dual C = K K^T (the DIAC) depends only on K, not on R or t.

    (K R)^T omega (K R) = I for omega = K^{-T} K^{-1} (so u^T omega u = x^T x for u = K R x, any complex x), and
    M M^T for P = [M | m] (any scale) is a positive multiple of K K^T, the same for a second camera with the same K
    and another pose."""
    K, P, P2 = inst["K"], inst["P"], inst["P2"]
    omega = ac.iac(K)
    M = P[:, 0:3]
    G = M.T @ omega @ M
    lam2 = G[0, 0]
    pull_back = G == identity(3) * lam2 and lam2 > 0
    C = ac.diac(K)
    C1, C2 = ac.diac_of_camera(P), ac.diac_of_camera(P2)
    same = ac.normalised(C1) == ac.normalised(C) == ac.normalised(C2) and C1[2, 2] > 0
    ok = pull_back and same and omega == C.inverse()
    return Outcome(ok, "" if ok else f"M^T omega M = {G}, DIACs {C1}, {C2}, K K^T = {C}",
                   {"omega": omega, "C": C, "M_T_omega_M_scale": lam2})


def gen_symmetric(src) -> dict:
    kind = src.choice(("diac", "diac", "random"))
    if kind == "diac":
        return {"C": ac.diac(scenes.random_calibration(src)) * fmpq(src.integer(1, 5), src.integer(1, 3)),
                "kind": kind}
    a = [fmpq(src.integer(-9, 9), src.integer(1, 3)) for _ in range(6)]
    a[5] = abs(a[5]) + 1
    return {"C": ac.symmetric_from_entries(a), "kind": kind}


@checks("hartley-mundy/section-6.1/choleski", _src("§6:1", "Choleski factorization of C"), "text claim",
        generate=gen_symmetric, default_instances=30, directions={"if": 5, "only_if": 5})
def check_choleski(inst) -> Outcome:
    """A symmetric 3x3 matrix C factors as K K^T with K upper triangular with positive diagonal entries iff it is
    positive definite, and then the factor (normalised K_33 = 1) is unique; for C = K K^T it returns K.

    Exact: the entries of the reversed Cholesky factor are forced (k13 = c13, k23 = c23, k22^2, k12 k22, k11^2
    rational functions of C / c33), they rebuild C / c33 exactly, and both squares are positive iff C is positive
    definite (Sylvester); for a DIAC of a rational K the factor is K itself."""
    C = inst["C"]
    pd = ac.is_positive_definite(C)
    if C[2, 2] <= 0:
        return Outcome(not pd, "c33 <= 0 and C is not positive definite" if not pd else "c33 <= 0 but PD?",
                       {"positive_definite": pd}, direction="if")
    if C[1, 1] * C[2, 2] - C[1, 2] ** 2 <= 0:
        return Outcome(not pd, "" if not pd else "a 2x2 leading minor <= 0 but PD?", {"positive_definite": pd},
                       direction="if")
    sq = ac.calibration_squares(C)
    Cn = ac.normalised(C)
    k12_sq = sq.skew_sq
    rebuilt = ac.symmetric_from_entries([sq.k11_sq + k12_sq + sq.k13 ** 2, sq.k12_k22 + sq.k13 * sq.k23, sq.k13,
                                         sq.k22_sq + sq.k23 ** 2, sq.k23, 1])
    factor_exists = sq.k11_sq > 0 and sq.k22_sq > 0
    ok = rebuilt == Cn and factor_exists == pd
    if ok and inst["kind"] == "diac":
        K = ac.calibration_from_diac(C)
        ok = K is not None and ac.diac(K) == Cn
    return Outcome(ok, "" if ok else f"squares {sq}, positive definite {pd}",
                   {"k11_sq": sq.k11_sq, "k22_sq": sq.k22_sq, "positive_definite": pd},
                   direction="only_if" if pd else "if")


# --- §6:2 ------------------------------------------------------------------------------------------------------------

def gen_image_point(src) -> dict:
    return {"u": Vector([src.integer(-9, 9) for _ in range(2)] + [src.integer(-3, 3)]), "up":
            Vector([src.integer(-9, 9) for _ in range(2)] + [src.integer(-3, 3)])}


@checks("hartley-mundy/equation-6.1", _src("§6:2", "(6.1)"), "definition", generate=gen_image_point,
        default_instances=20)
def check_6_1(inst) -> Outcome:
    """E = [[0, -1, 0], [1, 0, 0], [0, 0, 0]] is a fundamental matrix whose two epipoles are at the origin and whose
    corresponding epipolar lines are identical: the epipolar line E u of u is the line through u and the origin.
    """
    E, u, up = kr.E_SPECIAL, inst["u"], inst["up"]
    o = Vector([0, 0, 1])
    epipoles = (E @ o).is_zero() and (E.T @ o).is_zero() and E.rank() == 2
    line2 = E @ u
    line1 = u.cross(o)
    same = (line2.is_zero() and line1.is_zero()) or projectively_equal(line2, line1)
    back = E.T @ up
    same_back = (back.is_zero() and up.cross(o).is_zero()) or projectively_equal(back, up.cross(o))
    ok = epipoles and same and same_back
    return Outcome(ok, "" if ok else f"E u = {line2}, u x o = {line1}", {"Eu": line2})


@checks("hartley-mundy/equation-6.2", _src("§6:2", "(6.2) Kruppa's equations"), "theorem", generate=_pair,
        default_instances=25)
def check_6_2(inst) -> Outcome:
    """For two cameras with the same calibration (DIAC C) and any non-singular A, A' with F = A'^T E A, the conics D = A
    C A^T and D' = A' C A'^T satisfy d_11 / d'_11 = d_12 / d'_12 = d_22 / d'_22.

    Exact, for the rational factorisation of F and for a second factorisation (A, A') -> (G A, G'^{-T}... ) obtained
    by the symmetries of E (A -> diag(l, l, m) Rot A, A' -> diag(l', l', m') Rot A' with l l' = 1); the 2 x 3 matrix
    [[d11, d12, d22], [d'11, d'12, d'22]] has rank 1 (its minors vanish).  A perturbed C fails (the check can fail)."""
    F, C = inst["F"], ac.diac(inst["K"])
    A, Ap = kr.rational_factorisation(F)
    S = Matrix([[3, -4, 0], [4, 3, 0], [0, 0, 7]]) * fmpq(1, 5)   # (3/5, 4/5) rotation in the first two rows,
    Sp = Matrix([[3, -4, 0], [4, 3, 0], [0, 0, 2]]) * fmpq(1, 5)  # scaled: S'^T E S = E
    assert Sp.T @ kr.E_SPECIAL @ S == kr.E_SPECIAL
    fac2 = (S @ A, Sp @ Ap)
    r1 = kr.kruppa_residuals(F, C, factorisation=(A, Ap))
    r2 = kr.kruppa_residuals(F, C, factorisation=fac2)
    wrong = kr.kruppa_residuals(F, _perturbed(C), factorisation=(A, Ap))
    ok = all(x == 0 for x in r1 + r2) and any(x != 0 for x in wrong) and fac2[1].T @ kr.E_SPECIAL @ fac2[0] == F
    return Outcome(ok, "" if ok else f"residuals {r1}, {r2}; perturbed C {wrong}",
                   {"kruppa_matrix": kr.kruppa_matrix(F, C, factorisation=(A, Ap)), "perturbed_residuals": wrong})


@checks("hartley-mundy/equation-6.3", _src("§6:2", "(6.3)"), "theorem", generate=_pair, default_instances=20)
def check_6_3(inst) -> Outcome:
    """A maps the conic envelope C to A C A^T (a line l is tangent to C iff A^{-T} l is tangent to A C A^T), so d_ij =
    a_i^T C a_j for the rows a_i of A, and Kruppa's equations read a_1^T C a_1 / a'_1^T C a'_1 = a_1^T C a_2 / a'_1^T C
    a'_2 = a_2^T C a_2 / a'_2^T C a'_2.
    """
    F, C = inst["F"], ac.diac(inst["K"])
    A, Ap = kr.rational_factorisation(F)
    rows, rowsp = A.rows(), Ap.rows()
    num = [rows[0].dot(C @ rows[0]), rows[0].dot(C @ rows[1]), rows[1].dot(C @ rows[1])]
    den = [rowsp[0].dot(C @ rowsp[0]), rowsp[0].dot(C @ rowsp[1]), rowsp[1].dot(C @ rowsp[1])]
    cross = [num[i] * den[j] - num[j] * den[i] for i, j in ((0, 1), (0, 2), (1, 2))]
    D = A @ C @ A.T
    l = Vector([1, -2, 3])
    envelope = l.dot(C @ l) == (A.inverse().T @ l).dot(D @ (A.inverse().T @ l))
    ok = all(x == 0 for x in cross) and D[0, 1] == num[1] and envelope and all(d != 0 for d in den[0::2])
    return Outcome(ok, "" if ok else f"cross products {cross}", {"numerators": num, "denominators": den})


def gen_svd(src) -> dict:
    """An exact SVD: F = U diag(r, s, 0) V^T with Cayley U, V and rational r >= s > 0."""
    U, V = scenes.random_cayley(src), scenes.random_cayley(src)
    s = fmpq(src.integer(1, 9), src.integer(1, 3))
    r = s + fmpq(src.integer(0, 9), src.integer(1, 3))
    return {"U": U, "V": V, "r": r, "s": s, "F": U @ Matrix([[r, 0, 0], [0, s, 0], [0, 0, 0]]) @ V.T,
            "scene": _pair(src)}


@checks("hartley-mundy/equation-6.4", _src("§6:2", "(6.4)"), "theorem", generate=gen_svd, default_instances=15,
        float_check=lambda inst: float_6_4(inst))
def check_6_4(inst) -> Outcome:
    """With the SVD F = U diag(r, s, 0) V^T, A' = diag(r, s, 1) U^T (rows r u_1^T, s u_2^T, u_3^T) and A = W V^T (rows
    v_2^T, -v_1^T, v_3^T) factor F = A'^T E A, and Kruppa's equations become v_2^T C v_2 / (r^2 u_1^T C u_1) = -v_2^T C
    v_1 / (r s u_1^T C u_2) = v_1^T C v_1 / (s^2 u_2^T C u_2).

    Exact on an exact SVD (Cayley U, V): U diag(r, s, 1) E W V^T = F, the rows of A' and A are as printed, and
    (6.4) is (6.3) for this factorisation (so (6.2) holds whenever it holds for any factorisation: checked on the
    scene's F through the rational factorisation).  The SVD of a true F is irrational: the float check runs (6.4)
    with numpy's SVD."""
    U, V, r, s, F = inst["U"], inst["V"], inst["r"], inst["s"], inst["F"]
    Ap = Matrix([[r, 0, 0], [0, s, 0], [0, 0, 1]]) @ U.T
    A = kr.W_SVD @ V.T
    display = U @ Matrix([[r, 0, 0], [0, s, 0], [0, 0, 1]]) @ kr.E_SPECIAL @ kr.W_SVD @ V.T
    rows_ok = (Ap.row(0) == U.col(0) * r and Ap.row(1) == U.col(1) * s and Ap.row(2) == U.col(2)
               and A.row(0) == V.col(1) and A.row(1) == -V.col(0) and A.row(2) == V.col(2))
    sc = inst["scene"]
    ok = display == F and Ap.T @ kr.E_SPECIAL @ A == F and rows_ok and kr.kruppa_holds(sc["F"], ac.diac(sc["K"]))
    return Outcome(ok, "" if ok else "the SVD factorisation of (6.4) does not reproduce F", {"A": A, "A_prime": Ap})


def float_6_4(inst) -> FloatOutcome:
    sc = inst["scene"]
    ratios = cfl.kruppa_svd_ratios(sc["F"].to_numpy(), ac.diac(sc["K"]).to_numpy())
    spread = float(np.ptp(ratios) / np.abs(ratios).max())
    return FloatOutcome(spread < 1e-8, f"(6.4) ratios {ratios.tolist()} (relative spread {spread:.1e})")


@checks("hartley-mundy/section-6.2.1/two-quadratics", _src("§6:2.1", "consequences of Kruppa's equations"),
        "text claim", generate=_pair, default_instances=20)
def check_two_quadratics(inst) -> Outcome:
    """Numerator and denominator of (6.3) are linear in C, so Kruppa's equations are quadratic in C; one pair of views
    gives two independent quadratic equations, not enough for the five degrees of freedom of C.

    The residuals are homogeneous of degree 2 in C (r(2C) = 4 r(C) on a random symmetric C), and their Jacobian
    with respect to the six entries of C at the true C has rank exactly 2 (two independent equations)."""
    F, C = inst["F"], ac.diac(inst["K"])
    Z = ac.symmetric_from_entries([1, 2, -1, 3, 1, 2])
    r1, r2 = kr.kruppa_residuals(F, Z), kr.kruppa_residuals(F, Z * 2)
    rank = kr.kruppa_jacobian([F], C).rank()
    ok = r2 == [x * 4 for x in r1] and any(x != 0 for x in r1) and rank == 2
    return Outcome(ok, "" if ok else f"Jacobian rank {rank}", {"jacobian_rank": rank})


@checks("hartley-mundy/section-6.2.1/three-views", _src("§6:2.1", "three views (Luong, empirically)"), "text claim",
        generate=_triple, default_instances=15)
def check_three_views(inst) -> Outcome:
    """From three views (three fundamental matrices) one obtains six quadratic equations in the five degrees of freedom
    of C, sufficient (with noise-free data) to determine C, at least locally.

    Exact: all nine residuals vanish at the true C and their Jacobian there has rank 5 (the maximum: C is only
    defined up to scale), so the true C is an isolated solution up to scale (locally unique, the Maybank-Faugeras
    statement; the global count of solutions is not claimed)."""
    C = ac.diac(inst["K"])
    holds = all(kr.kruppa_holds(F, C) for F in inst["Fs"])
    rank = kr.kruppa_jacobian(inst["Fs"], C).rank()
    ok = holds and rank == 5
    return Outcome(ok, "" if ok else f"Kruppa holds {holds}, Jacobian rank {rank}", {"jacobian_rank": rank})


def gen_calibrated(src) -> dict:
    if src.boolean():
        sc = scenes.euclidean_scene(src, m=2, n=1, K=identity(3))
        F = fundamental_matrix(*sc["cameras"]) * fmpq(src.integer(1, 5), src.integer(1, 5))
        return {"F": F, "kind": "essential"}
    sc = scenes.euclidean_scene(src, m=2, n=1)
    return {"F": fundamental_matrix(*sc["cameras"]), "kind": "uncalibrated"}


@checks("hartley-mundy/section-6.2.1/calibrated", _src("§6:2.1", "calibrated cameras"), "text claim",
        generate=gen_calibrated, default_instances=20, directions={"if": 5, "only_if": 5})
def check_calibrated(inst) -> Outcome:
    """With K = I (C = I) Kruppa's equations reduce to 1/r^2 = 0/0 = 1/s^2, i.e. r = s: a fundamental matrix satisfies
    Kruppa's equations with C = I iff its two nonzero singular values are equal (Faugeras-Huang).

    Exact both ways: Kruppa with C = I (rational factorisation) holds iff (F F^T)^2 = (tr F F^T / 2) F F^T
    (equal singular values); for F of two cameras with K = I both hold."""
    F = inst["F"]
    kr_ok = kr.kruppa_holds(F, identity(3))
    equal = kr.equal_singular_values(F)
    ok = kr_ok == equal and (inst["kind"] != "essential" or equal)
    return Outcome(ok, "" if ok else f"Kruppa(C = I) {kr_ok}, equal singular values {equal}",
                   {"kruppa_identity": kr_ok, "equal_singular_values": equal, "kind": inst["kind"]},
                   direction="only_if" if equal else "if")


def gen_known_pp(src) -> dict:
    ku, kv = fmpq(src.integer(1, 12), src.integer(1, 3)), fmpq(src.integer(1, 12), src.integer(1, 3))
    K = scenes.calibration_matrix(ku, kv)
    return {**_pair(src, K=K), "ku": ku, "kv": kv}


def _pp_polys(F):
    """The three Kruppa minors as polynomials in x = k_u^2, y = k_v^2 (C = diag(x, y, 1))."""
    ctx = fmpq_mpoly_ctx.get(("x", "y"), "lex")
    x, y = ctx.gens()
    L, Lp = kr.kruppa_linear_forms(F)
    c = [x, ctx.from_dict({}), ctx.from_dict({}), y, ctx.from_dict({}), ctx.from_dict({}) + 1]
    d = [sum((L[i, k] * c[k] for k in range(6)), ctx.from_dict({})) for i in range(3)]
    dp = [sum((Lp[i, k] * c[k] for k in range(6)), ctx.from_dict({})) for i in range(3)]
    return [d[i] * dp[j] - d[j] * dp[i] for i, j in ((0, 1), (0, 2), (1, 2))]


def _pp_generic(inst) -> bool:
    """The two-variable count is about a generic pair: some two of the Kruppa minors have a nonzero resultant (no
    common factor; otherwise the equations share a curve of solutions and 'up to four' does not apply)."""
    polys = _pp_polys(inst["F"])
    return any(not p.resultant(q, "y").is_zero() for p, q in ((polys[0], polys[1]), (polys[0], polys[2]),
                                                               (polys[1], polys[2])))


def check_known_pp(inst) -> Outcome:
    """With known principal point (moved to the origin) and zero skew, K = diag(k_u, k_v, 1), C = diag(k_u^2, k_v^2, 1)
    and Kruppa's equations are two quadratics in k_u^2, k_v^2 with at most four common solutions.

    Corrected statement: C = diag(k_u^2, k_v^2, 1) (the DIAC K K^T), the Kruppa equations are quadratic in
    (x, y) = (k_u^2, k_v^2) with the true (x, y) a common root, and (Bezout) a pair of them has at most four common
    roots: the resultant in y has degree <= 4 in x and the true x among its roots."""
    F, ku, kv = inst["F"], inst["ku"], inst["kv"]
    polys = _pp_polys(F)
    x0, y0 = ku * ku, kv * kv
    at_truth = [p.subs({"x": x0, "y": y0}) for p in polys]
    degrees_ok = all(p.total_degree() <= 2 for p in polys)
    res = next((p.resultant(q, "y") for p, q in ((polys[0], polys[1]), (polys[0], polys[2]), (polys[1], polys[2]))
                if not p.resultant(q, "y").is_zero()), None)
    bez = res is not None and res.degrees()[0] <= 4 and res.subs({"x": x0}).is_zero() if res is not None else False
    ok = all(v == 0 for v in at_truth) and degrees_ok and bez and ac.diac(inst["K"]) == \
        Matrix([[x0, 0, 0], [0, y0, 0], [0, 0, 1]])
    return Outcome(ok, "" if ok else f"residuals at the truth {at_truth}, resultant {res}",
                   {"resultant_degree": res.degrees()[0] if res is not None else None})


def printed_known_pp(inst) -> Outcome:
    """K = diag(k_u, k_v, 1). In this case, C = diag(k_u^{-2}, k_v^{-2}, 1) and the kruppa equations (6.4) are quadratic
    in the variables k_u^{-2} and k_v^{-2}

    As printed: C = diag(k_u^{-2}, k_v^{-2}, 1) satisfies Kruppa's equations."""
    ku, kv = inst["ku"], inst["kv"]
    C = Matrix([[1 / ku ** 2, 0, 0], [0, 1 / kv ** 2, 0], [0, 0, 1]])
    res = kr.kruppa_residuals(inst["F"], C)
    ok = all(r == 0 for r in res)
    return Outcome(ok, f"Kruppa residuals with the printed C: {res}", {"residuals": res})


def witness_known_pp() -> dict:
    K = scenes.calibration_matrix(2, 3)
    R = scenes.cayley([fmpq(1, 2), 0, fmpq(1, 3)])
    A = scenes.euclidean_camera(K, identity(3), [0, 0, 0])
    B = scenes.euclidean_camera(K, R, [1, 2, -1])
    return {"K": K, "cameras": [A, B], "F": fundamental_matrix(A, B), "ku": fmpq(2), "kv": fmpq(3)}


checks("hartley-mundy/section-6.2.1/known-principal-point",
       _src("§6:2.1", "camera with known principal point"), "text claim", generate=gen_known_pp,
       default_instances=10, hypothesis=_pp_generic,
       erratum=Erratum(corrected="C = K K^T = diag(k_u^2, k_v^2, 1) (the DIAC; diag(k_u^{-2}, "
                                 "k_v^{-2}, 1) is the IAC), and the equations are quadratic in k_u^2 "
                                 "and k_v^2",
                       errata_id="E100 seed 002 §6:2.1", kind="typo", printed_check=printed_known_pp,
                       witness=witness_known_pp))(check_known_pp)


def gen_translation(src) -> dict:
    K = scenes.random_calibration(src)
    t = Vector([fmpq(src.integer(-5, 5), src.integer(1, 3)) for _ in range(3)])
    if t.is_zero():
        t = Vector([1, 0, 0])
    A = scenes.euclidean_camera(K, identity(3), [0, 0, 0])
    B = Matrix([list((K @ identity(3)).row(i)) + [(K @ t)[i]] for i in range(3)])  # K [I | t]
    return {"K": K, "t": t, "A": A, "B": B, "C": ac.diac(scenes.random_calibration(src))}


@checks("hartley-mundy/section-6.2.1/translation", _src("§6:2.1", "translatory motion"), "text claim",
        generate=gen_translation, default_instances=20)
def check_translation(inst) -> Outcome:
    """For cameras K [I | 0], K [I | t] the fundamental matrix F = K^{-T} [t]_x K^{-1} is skew-symmetric, it factors as
    F = A^T E A with A' = A, Kruppa's equations become 1 = 1 = 1 and impose no constraint on the calibration.

    Exact: the project's F of the two cameras is a multiple of K^{-T}[t]_x K^{-1} (Prop. 2.2) and skew; with
    a_1, a_2 such that a_1 x a_2 = f ([t]_x-vector of F) the same A serves as A and A'; the linear forms of D and D'
    in C coincide, so every C (here a random positive definite one) satisfies (6.2)."""
    K, t = inst["K"], inst["t"]
    F = fundamental_matrix(inst["A"], inst["B"])
    Ki = K.inverse()
    F22 = Ki.T @ skew(t) @ Ki
    skew_ok = F.T == -F and projectively_equal(Vector(F.entries()), Vector(F22.entries()))
    f = Vector([F[2, 1], F[0, 2], F[1, 0]])  # F = [f]_x
    a1 = next(v for v in (Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([0, 0, 1])) if f.cross(v) != Vector([0, 0, 0]))
    a1 = f.cross(a1)
    a2 = f.cross(a1) / a1.dot(a1)  # a1 x a2 = f for a1 orthogonal to f
    A = Matrix.from_rows([a1, a2, a1.cross(a2)])
    same = A.T @ kr.E_SPECIAL @ A == F and a1.cross(a2) == f
    L, Lp = kr.kruppa_linear_forms(F, factorisation=(A, A))
    ok = skew_ok and same and L == Lp and kr.kruppa_holds(F, inst["C"])
    return Outcome(ok, "" if ok else f"skew {skew_ok}, A = A' factorisation {same}, L == L' {L == Lp}",
                   {"F": F})
