"""Symbolic proof of seed 002 §2:4.3 up to (2.24): the special form of F, the pencil lambda(t), its partner
lambda'(t) = F (0, t, 1)^T, and the two squared distances that make s(t)."""

from _triangulation import cross, dot, matvec, scalars, special_form, terms

CLAIM = "hartley-mundy/equation-2.24"
STATEMENT = ("With u = u' = (0, 0, 1) and epipoles (1, 0, f), (1, 0, f'), F has the printed special form, "
             "lambda(t) = (0, t, 1) x (1, 0, f) = (tf, 1, -t), lambda'(t) = F (0, t, 1)^T = (-f'(ct+d), at+b, ct+d), "
             "and s(t) = t^2/(1 + f^2 t^2) + (ct+d)^2/((at+b)^2 + f'^2 (ct+d)^2) (2.24).")
ASSUMPTIONS = ["F (1, 0, f)^T = 0 and (1, 0, f') F = 0", "the distance from the origin to the line l is "
               "l3^2 / (l1^2 + l2^2) (equation-2.23, identity (e) with u = 0)"]
ARGUMENT = """
(a) For a generic 3x3 F and scalars f, f': F - S(F22, F23, F32, F33) is, entry by entry, a combination of the
entries of F e and e'^T F (e = (1, 0, f), e' = (1, 0, f')), so F e = 0 = e'^T F forces the printed special
form S(a, b, c, d) with a = F22, b = F23, c = F32, d = F33; (b) S e = 0 and e'^T S = 0, so every S is such an F.
(c) (0, t, 1) x (1, 0, f) = (tf, 1, -t) and (d) S (0, t, 1)^T = (-f'(ct+d), at+b, ct+d): lambda'(t) is the
epipolar line of the point (0, t, 1) of lambda(t), hence of every point of lambda(t) but e (equation-2.23 (a)).
(e) the squared distances from the origin are (-t)^2 / ((tf)^2 + 1) and (ct+d)^2 / ((-f'(ct+d))^2 + (at+b)^2):
the numerator and denominator identities below; their sum is (2.24).
"""


def identities():
    names = [f"F{i}{j}" for i in range(1, 4) for j in range(1, 4)] + ["f", "g"]
    _, G = scalars(*names)
    F = [[G[f"F{i}{j}"] for j in range(1, 4)] for i in range(1, 4)]
    f, fp = G["f"], G["g"]
    one, zero = f ** 0, f * 0
    e, ep = [one, zero, f], [one, zero, fp]
    Fe = matvec(F, e)
    epF = [dot(ep, [F[i][j] for i in range(3)]) for j in range(3)]
    S = special_form(F[1][1], F[1][2], F[2][1], F[2][2], f, fp)
    combos = {(0, 0): Fe[0] - f * epF[2], (0, 1): epF[1], (0, 2): epF[2], (1, 0): Fe[1], (2, 0): Fe[2]}
    for i in range(3):
        for j in range(3):
            lhs, rhs = F[i][j] - S[i][j], combos.get((i, j), zero)
            yield (f"(a) F{i + 1}{j + 1} - S{i + 1}{j + 1} in (F e, e'^T F)", lhs - rhs, terms(lhs, rhs))
    _, G = scalars("a", "b", "c", "d", "f", "g", "t")
    a, b, c, d, f, fp, t = (G[k] for k in "abcdfgt")
    one, zero = a ** 0, a * 0
    S = special_form(a, b, c, d, f, fp)
    Se = matvec(S, [one, zero, f])
    eS = [dot([one, zero, fp], [S[i][j] for i in range(3)]) for j in range(3)]
    for k in range(3):
        yield (f"(b) S e, component {k + 1}", Se[k], terms(S[k][0], S[k][2] * f))
        yield (f"(b) e'^T S, component {k + 1}", eS[k], terms(S[0][k], S[2][k] * fp))
    lam = cross([zero, t, one], [one, zero, f])
    for k, want in enumerate([t * f, one, -t]):
        yield (f"(c) lambda(t), component {k + 1}", lam[k] - want, terms(lam[k], want))
    lam2 = matvec(S, [zero, t, one])
    for k, want in enumerate([-fp * (c * t + d), a * t + b, c * t + d]):
        yield (f"(d) S (0, t, 1)^T, component {k + 1}", lam2[k] - want, terms(lam2[k], want))
    pairs = (("numerator 1", lam[2] ** 2, t * t), ("denominator 1", lam[0] ** 2 + lam[1] ** 2, 1 + f * f * t * t),
             ("numerator 2", lam2[2] ** 2, (c * t + d) ** 2),
             ("denominator 2", lam2[0] ** 2 + lam2[1] ** 2, (a * t + b) ** 2 + fp * fp * (c * t + d) ** 2))
    for name, lhs, rhs in pairs:
        yield (f"(e) {name} of (2.24)", lhs - rhs, terms(lhs, rhs))
