"""Symbolic proof of seed 002 (3.9)-(3.12): the quadric through three lines (the proof of Lemma 3.2)."""

from exactchiral.polynomials import PolyContext, det

CLAIM = "hartley-mundy/equation-3.12"
STATEMENT = ("For generic lines l_i = (a_i, b_i) (i = 1, 2, 3) and x = (x, y, z, t): with p_ij = (-1)^j times the "
             "minor of [a_i; b_i; x] without column j (3.8), x . p_i = 0 (3.9); y det P^(1) = -x det P^(2), "
             "z det P^(1) = x det P^(3), t det P^(1) = -x det P^(4) ((3.11) and its analogues), so "
             "R = det P^(1)/x is a quadric with det P^(j) = (-1)^(j+1) x_j R (3.12), and R vanishes on the lines.")
ASSUMPTIONS = ["a_i, b_i span a line (the identities hold for all entries; the quadric is nonzero for lines in "
               "general position, checked on instances)"]
ARGUMENT = """
(3.9) is the expansion of det[a_i; b_i; x; x] = 0 along its last row.  The three cross-multiplied relations are
expanded to zero; since x, y, z, t are coprime in the polynomial ring, x divides det P^(1) — the division is
carried out exactly and det P^(1) - x R = 0 is expanded — and det P^(j) = (-1)^(j+1) x_j R follows from the
relations.  On a line l_i, x = s a_i + u b_i makes the row p_i vanish, so det P^(1)(s a_i + u b_i) = 0 (expanded),
hence x R = 0 there and R = 0 on the line (x is not identically zero on it).
"""


def _planes(a, b, x):
    out = []
    for j in range(4):
        cols = [c for c in range(4) if c != j]
        m = det([[r[c] for c in cols] for r in (a, b, x)])
        out.append(m if (j + 1) % 2 == 0 else -m)
    return out


def _minors(A, B, x):
    P = [_planes(A[i], B[i], x) for i in range(3)]
    return P, [det([[row[c] for c in range(4) if c != j] for row in P]) for j in range(4)]


def identities():
    ctx = PolyContext({"a": (3, 4), "b": (3, 4), "x": (4, 1), "s": (2, 1)})
    A, B, x, (s, u) = ctx.matrix("a"), ctx.matrix("b"), ctx.vector("x"), ctx.vector("s")
    P, m = _minors(A, B, x)
    for i in range(3):
        e = sum((x[k] * P[i][k] for k in range(1, 4)), x[0] * P[i][0])
        yield (f"(3.9) x . p_{i + 1} = 0", e, 4 * 6)
    yield ("(3.11') y det P^(1) + x det P^(2) = 0", x[1] * m[0] + x[0] * m[1], len(m[0]) + len(m[1]))
    yield ("(3.11') z det P^(1) - x det P^(3) = 0", x[2] * m[0] - x[0] * m[2], len(m[0]) + len(m[2]))
    yield ("(3.11) t det P^(1) + x det P^(4) = 0", x[3] * m[0] + x[0] * m[3], len(m[0]) + len(m[3]))
    q, r = divmod(m[0], x[0])
    yield ("(3.12) det P^(1) = x R (exact division)", m[0] - x[0] * q, len(m[0]) + len(q))
    for i in range(3):
        xi = [A[i][k] * s + B[i][k] * u for k in range(4)]
        _, mi = _minors(A, B, xi)
        yield (f"R on l_{i + 1}: det P^(1)(s a_{i + 1} + u b_{i + 1}) = 0", mi[0], 1296)
