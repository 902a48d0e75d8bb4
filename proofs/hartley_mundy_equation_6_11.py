"""Symbolic proof of seed 002 (6.11)-(6.13): the tangent points from the epipole to the IAC diag(1, 1, k^2), their
image lines under F in the form (6.10), and the value of k^2 forced by mu = 0."""

from exactchiral.polynomials import PolyContext, terms

CLAIM = "hartley-mundy/equation-6.11"
STATEMENT = ("For F = diag(f3, 1, -f1) [[a, b, a], [c, d, c], [a, b, a]] diag(e3, 1, -e1) (f = e') and "
             "u = (-k^2 e3, i k D, e1) with D^2 = e1^2 + k^2 e3^2: u lies on the conic diag(1, 1, k^2) and on the polar "
             "(e1, 0, k^2 e3) of e; F u = ((-a D^2 + b i k D) f3, -c D^2 + d i k D, (a D^2 - b i k D) f1) "
             "= D ((-a D + b i k) f3, -c D + d i k, (a D - b i k) f1); (-c D + d i k)(a D + b i k) = "
             "-a c D^2 - b d k^2 + i k (a d - b c) D, so the middle entry of F u normalised to (-f3, ., f1) is "
             "mu + i nu with mu = (-a c D^2 - b d k^2) / (a^2 D^2 + b^2 k^2); and mu = 0 gives "
             "k^2 = -a c e1^2 / (a c e3^2 + b d).")
ASSUMPTIONS = ["complex numbers are written as pairs (real part, coefficient of i); D is a variable and the relation "
               "D^2 = e1^2 + k^2 e3^2 is substituted where the statement uses it (identities marked 'mod D^2')",
               "a D - b i k != 0 (to normalise) and a c e3^2 + b d != 0 (for (6.13))"]
ARGUMENT = """
Identity (conic, mod D^2): u1^2 + u2^2 + k^2 u3^2 = k^4 e3^2 - k^2 D^2 + k^2 e1^2 = 0 after D^2 -> e1^2 + k^2 e3^2
(u2^2 = -k^2 D^2 is real); (polar): e1 u1 + k^2 e3 u3 = 0.  Identities (Fu-re, mod D^2) and (Fu-im): the real and
imaginary parts of F u equal those of the first display of (6.11) (the real part of F u is F (-k^2 e3, 0, e1)^T,
which the printed form writes with -a D^2 = a(-k^2 e3^2 - e1^2)).  Identities (factor D): D times the second
display is the first, componentwise, real and imaginary.  Identities (conjugate): (-c D + d i k)(a D + b i k) has
real part -a c D^2 - b d k^2 and imaginary part k (a d - b c) D, and (a D - b i k)(a D + b i k) = a^2 D^2 + b^2 k^2,
so dividing the middle entry by the common factor a D - b i k (the first and last entries become -f3 and f1) gives
mu + i nu as printed.  Identity (6.13): with x = -a c e1^2 / (a c e3^2 + b d), the numerator of mu at k^2 = x,
-a c (e1^2 + x e3^2) - b d x, times (a c e3^2 + b d) is 0: mu = 0 is linear in k^2 and (6.13) is its root.
"""


def identities():
    pc = PolyContext({"a": (1, 1), "b": (1, 1), "c": (1, 1), "d": (1, 1), "e": (3, 1), "f": (3, 1),
                      "k": (1, 1), "D": (1, 1)})
    a, b, c, d = (pc.matrix(n)[0][0] for n in "abcd")
    e1, _, e3 = pc.vector("e")
    f1, _, f3 = pc.vector("f")
    k, D = pc.matrix("k")[0][0], pc.matrix("D")[0][0]
    zero = pc.constant(0)
    D2 = e1 * e1 + k * k * e3 * e3

    def sub(p):  # D^2 -> e1^2 + k^2 e3^2
        return _reduce(p, D2)

    L = [[f3, zero, zero], [zero, pc.constant(1), zero], [zero, zero, -f1]]
    M = [[a, b, a], [c, d, c], [a, b, a]]
    R = [[e3, zero, zero], [zero, pc.constant(1), zero], [zero, zero, -e1]]
    F = _mul(_mul(L, M), R)
    u_re, u_im = [-k * k * e3, zero, e1], [zero, k * D, zero]
    yield "conic (mod D^2)", sub(u_re[0] ** 2 - u_im[1] ** 2 + k * k * u_re[2] ** 2), 6
    yield "polar", e1 * u_re[0] + k * k * e3 * u_re[2], 2
    Fre, Fim = _apply(F, u_re), _apply(F, u_im)
    first_re = [-a * D * D * f3, -c * D * D, a * D * D * f1]
    first_im = [b * k * D * f3, d * k * D, -b * k * D * f1]
    for i in range(3):
        yield f"Fu-re[{i}] (mod D^2)", sub(Fre[i] - first_re[i]), terms(Fre[i])
        yield f"Fu-im[{i}]", Fim[i] - first_im[i], terms(Fim[i])
    second_re = [-a * D * f3, -c * D, a * D * f1]
    second_im = [b * k * f3, d * k, -b * k * f1]
    for i in range(3):
        yield f"factor D re[{i}]", D * second_re[i] - first_re[i], 2
        yield f"factor D im[{i}]", D * second_im[i] - first_im[i], 2
    # (x + i y)(z + i w) = (x z - y w) + i (x w + y z)
    x, y, z, w = -c * D, d * k, a * D, b * k
    yield "conjugate re", (x * z - y * w) - (-a * c * D * D - b * d * k * k), 4
    yield "conjugate im", (x * w + y * z) - k * (a * d - b * c) * D, 4
    yield "modulus", (z * z + w * w) - (a * a * D * D + b * b * k * k), 4
    # first entry: (-a D + b i k) f3 = -f3 (a D - b i k); last: (a D - b i k) f1
    yield "first entry re", second_re[0] - (-f3) * (a * D), 2
    yield "first entry im", second_im[0] - (-f3) * (-b * k), 2
    yield "last entry re", second_re[2] - f1 * (a * D), 2
    yield "last entry im", second_im[2] - f1 * (-b * k), 2
    den = a * c * e3 * e3 + b * d
    num = -a * c * e1 * e1
    yield "(6.13)", -a * c * (e1 * e1 * den + num * e3 * e3) - b * d * num, 8


def _reduce(p, D2):
    """p with every D^2 replaced by D2 (p is a polynomial in D of degree <= 4 with polynomial coefficients)."""
    ctx = p.context()
    names = ctx.names()
    idx = names.index("D1")
    out = ctx.from_dict({})
    for exps, coeff in p.to_dict().items():
        e = list(exps)
        n = e[idx]
        e[idx] = n % 2
        out += ctx.from_dict({tuple(e): coeff}) * D2 ** (n // 2)
    return out


def _mul(A, B):
    return [[sum((A[i][k] * B[k][j] for k in range(3)), A[0][0] * 0) for j in range(3)] for i in range(3)]


def _apply(A, v):
    return [sum((A[i][k] * v[k] for k in range(3)), A[0][0] * 0) for i in range(3)]
