"""Symbolic proof of seed 002 §4:6 (text after Prop. 4.17): P^3 is orientable and a projectivity h is
orientation-preserving on the whole of P^3 iff det(H) > 0; the P^2 contrast (the analogous transition Jacobians
and det J = det(H) / w^3 change sign with w)."""

from exactchiral.polynomials import PolyContext, det

CLAIM = "hartley-mundy/section-4.6/p3-orientable"
STATEMENT = ("In the atlas of P^3 by the four charts U_k = {x_k != 0}, psi_k(x) = (eps_k x_{j1}, x_{j2}, x_{j3}) / x_k "
             "(j1 < j2 < j3 the indices != k) with eps_k = (-1)^k, every transition map has Jacobian determinant "
             "1 / w^4 > 0 (w = x_l / x_k != 0 on U_k ∩ U_l), and psi_l o h o psi_k^{-1} has Jacobian determinant "
             "det(H) / w^4 (w = (H x)_l, x_k = 1) at every point of its domain; so h preserves the orientation at "
             "every point of P^3 iff det H > 0 (and reverses it everywhere iff det H < 0).  For P^2 with the "
             "natural charts the determinants are (-1)^(k+l) / w^3 and (-1)^(k+l) det(H) / w^3.")
ASSUMPTIONS = ["x in U_k (x_k != 0) and h(x) in U_l ((H x)_l != 0), i.e. w != 0: the domain of the chart map",
               "det H != 0 (a projectivity)"]
ARGUMENT = """
Chart k: psi_k(x) = num_k(x) / x_k with num_k(x) = (eps_k x_{j1}, x_{j2}, ..., x_{jn}); its inverse lifts y to the
representative x with x_k = 1 (x_{j1} = eps_k y_1, x_{jm} = y_m).  For generic H ((n+1)^2 variables) and generic y
(n variables) put z(y) = H psi_k^{-1}(y) (polynomial) and w = z_l.  The chart map psi_l o h o psi_k^{-1} is
y -> num_l(z) / w; by the quotient rule its Jacobian is N / w^2 with N_ij = d(num_l(z)_i)/dy_j w - num_l(z)_i dw/dy_j
(derivatives taken symbolically).  Identities (P3-H kl), all 16 ordered pairs including k = l:
det N - det(H) w^2 = 0 with eps = (-1, +1, -1, +1), so det J = det N / w^6 = det(H) / w^4, positive at every point
of the domain iff det H > 0 (w^4 > 0) -- every point of P^3 is in some U_k and its image in some U_l, so this
covers the whole of P^3, including the plane at infinity of R^3 and pi_inf = h^{-1}(L_inf) where Prop. 4.17 says
nothing.  Identities (P3-T kl), the 12 transitions (H = I): det N - w^2 = 0 with w = x_l (x_k = 1), so every
transition Jacobian is 1 / w^4 > 0 on U_k ∩ U_l: the atlas is oriented (this is the sign convention; with the
natural charts, eps = 1, the transitions with k + l odd have det = -1/w^4 < 0, which is why the signs are needed;
the general formula eps_k eps_l (-1)^(k+l) det(H) / w^(n+1) follows by multiplying rows/columns by eps).
Identities (P2-H kl) and (P2-T kl) for P^2, natural charts: det N - (-1)^(k+l) det(H) w = 0 and
det N - (-1)^(k+l) w = 0, so det J = (-1)^(k+l) det(H) / w^3 and the transition Jacobians are (-1)^(k+l) / w^3;
changing chart signs multiplies them by eps_k eps_l, a constant, while w = x_l / x_k takes both signs on U_k ∩ U_l:
no choice of chart signs orients this atlas (the instance check exhibits both signs), and det J = det(H) / w^3
changes sign with w (Prop. 4.18).  That no atlas at all orients P^2 is the topological fact the report quotes;
it is not what these identities prove.
"""


def _eps(k, n):
    return 1 if (k + n + 1) % 2 == 0 else -1


def _num(z, l, e):
    out = [z[j] for j in range(len(z)) if j != l - 1]
    out[0] = out[0] * e
    return out


def _lift(y, k, e, one):
    y = list(y)
    y[0] = y[0] * e
    return y[:k - 1] + [one] + y[k - 1:]


def _chart_det(H, y, names, k, l, ek, el, one):
    n = len(y)
    x = _lift(y, k, ek, one)
    z = [sum((H[i][j] * x[j] for j in range(1, n + 1)), H[i][0] * x[0]) for i in range(n + 1)]
    w = z[l - 1]
    f = _num(z, l, el)
    N = [[f[i].derivative(names[j]) * w - f[i] * w.derivative(names[j]) for j in range(n)] for i in range(n)]
    return det(N), w


def _identities(n, oriented):
    P = PolyContext({"h": (n + 1, n + 1), "y": (n, 1)})
    H, y = P.matrix("h"), P.vector("y")
    one = P.constant(1)
    zero = P.constant(0)
    I = [[one if i == j else zero for j in range(n + 1)] for i in range(n + 1)]
    names = [f"y{j + 1}" for j in range(n)]
    dH = det(H)
    tag = f"P{n}"
    for k in range(1, n + 2):
        for l in range(1, n + 2):
            ek, el = (_eps(k, n), _eps(l, n)) if oriented else (1, 1)
            # the claimed sign: +1 in the oriented atlas (not computed from eps: a wrong convention fails), and
            # (-1)^(k+l) for the natural charts
            s = 1 if oriented else (1 if (k + l) % 2 == 0 else -1)
            dN, w = _chart_det(H, y, names, k, l, ek, el, one)
            rhs = dH * w ** (n - 1) * s
            yield (f"({tag}-H {k}{l}) det N = {'' if s > 0 else '-'}det(H) w^{n - 1} for psi_{l} o h o psi_{k}^-1",
                   dN - rhs, len(dN) + len(rhs))
            if k != l:
                dT, wT = _chart_det(I, y, names, k, l, ek, el, one)
                rhsT = wT ** (n - 1) * s
                yield (f"({tag}-T {k}{l}) det N = {'' if s > 0 else '-'}w^{n - 1} for psi_{l} o psi_{k}^-1",
                       dT - rhsT, len(dT) + len(rhsT))


def identities():
    yield from _identities(3, oriented=True)
    yield from _identities(2, oriented=False)
