"""Symbolic proof of seed 000 Lemma 9, both directions: for A = [R | t] with R in SO(3), t != 0, and
H^{-1} = [[I, 0], [v^T, delta]] (delta != 0), A H^{-1} is quasi-Euclidean iff v = 0 or v = -2 R^T t / ||t||^2.

Generic inputs over Z: R = (r_ij) (9 independent entries), t, v, c (3 each), delta, lambda (one each).  The
orthogonality of R is *not* built into the ring: every identity holds for all R, and the terms that vanish for
orthogonal R appear explicitly as multiples of R^T R - I or of t^T (I - R R^T) t.
"""

from exactchiral.polynomials import PolyContext, matmul, transpose

CLAIM = "chiral-domain/lemma-9"
STATEMENT = ("For A = [R | t] Euclidean with t != 0 and H^{-1} = [[I, 0], [v^T, delta]], delta != 0: "
             "A H^{-1} is quasi-Euclidean iff v = 0 or v = -2 R^T t / ||t||^2.")
ASSUMPTIONS = ["R real with R^T R = R R^T = I (R in SO(3); det R = 1 is not needed)", "t real, t != 0",
               "v real (the step 'v^T v > 0 for v != 0' fails over C)", "delta != 0 (it plays no role)"]
ARGUMENT = """
Write U = R + t v^T and c = -R^T t (the centre of A), M(v, c) = -v c^T - c v^T + (c^T c) v v^T.
(0) [R | t] H^{-1} = [R + t v^T | delta t] entrywise, so A H^{-1} = [U | delta t] and quasi-Euclidean means
U U^T = I, which for square real matrices is equivalent to U^T U = I (U^T is then a left, hence two-sided,
inverse).  (I) For all R, t, v: U^T U - I = (R^T R - I) + t^T (I - R R^T) t v v^T + M(v, -R^T t).  So for R
orthogonal (R^T R = R R^T = I), A H^{-1} is quasi-Euclidean iff M(v, c) = 0; and the scalar identity
(II) t^T t - c^T c = t^T (I - R R^T) t gives ||c|| = ||t|| != 0.
(III) For all v, c: M(v, c) v = kappa v - (v^T v) c with kappa = (c^T c)(v^T v) - c^T v — the printed (57).
(IV) For all lambda, c: M(lambda c, c) = lambda (lambda c^T c - 2) c c^T.
If direction: v = 0 gives M = 0.  v = -2 R^T t / ||t||^2 = 2 c / ||c||^2 (by (II)) is lambda c with
lambda c^T c = 2, so M = 0 by (IV).  Only-if direction: let M(v, c) = 0 and v != 0.  By (III), kappa v = (v^T v) c.
If kappa = 0 then (v^T v) c = 0 with v^T v > 0 (v real, nonzero), so c = 0, contradicting t != 0 (||c|| = ||t||).
Hence v = lambda c with lambda = v^T v / kappa != 0, and by (IV) 0 = lambda (lambda c^T c - 2) c c^T with
c c^T != 0, so lambda = 2 / c^T c, i.e. v = 2 c / ||c||^2 = -2 R^T t / ||t||^2.  So the solution set is exactly
{0, -2 R^T t / ||t||^2}, whatever delta.  (The proof in the seed writes "M v = (v^T v) c" when kappa = 0; by (III)
it is -(v^T v) c — a sign typo that does not affect the argument, which only needs M v != 0.)
"""


def _outer(a, b):
    return [[x * y for y in b] for x in a]


def _dot(a, b):
    return sum((a[k] * b[k] for k in range(1, len(a))), a[0] * b[0])


def identities():
    P = PolyContext({"r": (3, 3), "t": (3, 1), "v": (3, 1), "c": (3, 1), "d": (1, 1), "l": (1, 1)})
    R, t, v, c = P.matrix("r"), P.vector("t"), P.vector("v"), P.vector("c")
    delta, lam = P.vector("d")[0], P.vector("l")[0]
    zero, one = P.constant(0), P.constant(1)
    I3 = [[one if i == j else zero for j in range(3)] for i in range(3)]

    # (0) [R | t] [[I, 0], [v^T, delta]] = [R + t v^T | delta t]
    A = [R[i] + [t[i]] for i in range(3)]
    Hinv = [I3[i] + [zero] for i in range(3)] + [v + [delta]]
    AH = matmul(A, Hinv)
    U = [[R[i][j] + t[i] * v[j] for j in range(3)] for i in range(3)]
    for i in range(3):
        for j in range(3):
            p = AH[i][j] - U[i][j]
            yield (f"(0) (A H^-1)_{i + 1}{j + 1} = (R + t v^T)_{i + 1}{j + 1}", p, len(AH[i][j]) + len(U[i][j]))
        p = AH[i][3] - delta * t[i]
        yield (f"(0) (A H^-1)_{i + 1}4 = delta t_{i + 1}", p, len(AH[i][3]) + 1)

    # (I) U^T U - I = (R^T R - I) + t^T (I - R R^T) t v v^T + M(v, -R^T t)
    Rt = transpose(R)
    UtU = matmul(transpose(U), U)
    RtR = matmul(Rt, R)
    RRt = matmul(R, Rt)
    ctil = [-_dot(Rt[i], t) for i in range(3)]          # c~ = -R^T t
    w = [sum((((I3[i][j] - RRt[i][j]) * t[j]) for j in range(1, 3)), (I3[i][0] - RRt[i][0]) * t[0])
         for i in range(3)]
    tIRRt = _dot(t, w)                                     # t^T (I - R R^T) t
    cc = _dot(ctil, ctil)
    vc, cv, vv = _outer(v, ctil), _outer(ctil, v), _outer(v, v)
    for i in range(3):
        for j in range(3):
            M_ij = -vc[i][j] - cv[i][j] + cc * vv[i][j]
            rhs = (RtR[i][j] - I3[i][j]) + tIRRt * vv[i][j] + M_ij
            lhs = UtU[i][j] - I3[i][j]
            yield (f"(I) (U^T U - I)_{i + 1}{j + 1} = (R^T R - I) + t^T(I - R R^T)t v v^T + M(v, -R^T t)",
                   lhs - rhs, len(lhs) + len(rhs))

    # (II) t^T t - c~^T c~ = t^T (I - R R^T) t
    p = _dot(t, t) - cc - tIRRt
    yield ("(II) ||t||^2 - ||R^T t||^2 = t^T (I - R R^T) t", p, len(_dot(t, t)) + len(cc) + len(tIRRt))

    # (III) M(v, c) v = kappa v - (v^T v) c, kappa = (c^T c)(v^T v) - c^T v    [printed (56)-(57)]
    c_c, v_v, c_v = _dot(c, c), _dot(v, v), _dot(c, v)
    M = [[-v[i] * c[j] - c[i] * v[j] + c_c * v[i] * v[j] for j in range(3)] for i in range(3)]
    kappa = c_c * v_v - c_v
    for i in range(3):
        Mv = _dot(M[i], v)
        rhs = kappa * v[i] - v_v * c[i]
        yield (f"(III) (M v)_{i + 1} = kappa v_{i + 1} - (v^T v) c_{i + 1}", Mv - rhs, len(Mv) + len(rhs))

    # (IV) M(lambda c, c) = lambda (lambda c^T c - 2) c c^T
    lc = [lam * x for x in c]
    for i in range(3):
        for j in range(3):
            Mij = -lc[i] * c[j] - c[i] * lc[j] + c_c * lc[i] * lc[j]
            rhs = lam * (lam * c_c - 2) * c[i] * c[j]
            yield (f"(IV) M(lambda c, c)_{i + 1}{j + 1} = lambda (lambda c^T c - 2) c_{i + 1} c_{j + 1}",
                   Mij - rhs, len(Mij) + len(rhs))
