"""Symbolic proof of seed 001 (Triggs) Appendix B (1) / §3: the effect of refactoring F = u v' - v u', the 2x2
identity used in the proof, and the determinant form of the epipolar constraint."""

from exactchiral.polynomials import PolyContext, adjugate, det, matmul, transpose

CLAIM = "triggs/appendix-b/refactorisation"
STATEMENT = ("Lambda [[u, u'], [v, v']] diag(1/lambda, 1/lambda') gives F_new = Det(Lambda)/(lambda lambda') F; "
             "Lambda = -Det(Lambda) J Lambda^{-T} J; F x x' = Det[[u.x, u'.x'], [v.x, v'.x']].")
ASSUMPTIONS = ["Lambda nonsingular, lambda, lambda' nonzero (denominators cleared: lambda lambda' F_new and "
               "Det(Lambda) Lambda^{-T} = adj(Lambda)^T)",
               "that every factorisation is of this form (u~, v~ span the same epipolar pencil) is checked on "
               "instances"]
ARGUMENT = """
(a) With lambda = lambda' = 1 (the scalings factor out of the bilinear F as 1/(lambda lambda')), the refactored
u~ = L11 u + L12 v, v~ = L21 u + L22 v (and the same for the primes) give u~ v~'^T - v~ u~'^T = Det(L)(u v'^T - v u'^T)
entrywise.  (b) -J adj(L)^T J = L entrywise, i.e. L = -Det(L) J L^{-T} J.  (c) u_A v'_A' - v_A u'_A' contracted with
x^A x^A' equals (u.x)(v'.x') - (u'.x')(v.x).
"""


def identities():
    P = PolyContext({"u": (3, 1), "v": (3, 1), "e": (3, 1), "f": (3, 1), "l": (2, 2), "x": (3, 1), "y": (3, 1)})
    u, v, up, vp = P.vector("u"), P.vector("v"), P.vector("e"), P.vector("f")
    L, x, xp = P.matrix("l"), P.vector("x"), P.vector("y")
    F = [[u[a] * vp[b] - v[a] * up[b] for b in range(3)] for a in range(3)]
    un = [L[0][0] * u[a] + L[0][1] * v[a] for a in range(3)]
    vn = [L[1][0] * u[a] + L[1][1] * v[a] for a in range(3)]
    upn = [L[0][0] * up[a] + L[0][1] * vp[a] for a in range(3)]
    vpn = [L[1][0] * up[a] + L[1][1] * vp[a] for a in range(3)]
    D = det(L)
    for a in range(3):
        for b in range(3):
            lhs = un[a] * vpn[b] - vn[a] * upn[b]
            yield (f"(a) F_new[{a}][{b}] = Det(L) F[{a}][{b}]", lhs - D * F[a][b], len(lhs) + len(D * F[a][b]))
    J = [[P.constant(0), P.constant(1)], [P.constant(-1), P.constant(0)]]
    R = matmul(matmul(J, transpose(adjugate(L))), J)
    for i in range(2):
        for j in range(2):
            yield (f"(b) (-J adj(L)^T J)[{i}][{j}] = L[{i}][{j}]", -R[i][j] - L[i][j], len(R[i][j]) + 1)
    Fxx = sum((F[a][b] * x[a] * xp[b] for a in range(3) for b in range(3)), P.constant(0))
    dot = lambda p, q: sum((p[k] * q[k] for k in range(3)), P.constant(0))
    Dxx = dot(u, x) * dot(vp, xp) - dot(up, xp) * dot(v, x)
    yield ("(c) F x x' = Det[[u.x, u'.x'], [v.x, v'.x']]", Fxx - Dxx, len(Fxx) + len(Dxx))
