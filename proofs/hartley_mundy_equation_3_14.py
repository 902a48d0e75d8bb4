"""Symbolic proof of seed 002 (3.14) with its constant: |l_i l_j| = -u'_ij^T F u_ij for F by (5.19)."""

from exactchiral.polynomials import PolyContext, det

CLAIM = "hartley-mundy/equation-3.14"
STATEMENT = ("For cameras P, P' (generic 3x4), image lines l_i, l_j (view 1) and l'_i, l'_j (view 2), with the 3-D "
             "lines given by their back-projected planes (P^T l_i, P'^T l'_i) as in (3.3): "
             "det[P^T l_i; P'^T l'_i; P^T l_j; P'^T l'_j] = -(l'_i x l'_j)^T F (l_i x l_j), "
             "F_ji = (-1)^(i+j) det[P without row i; P' without row j] (5.19).")
ASSUMPTIONS = ["none: a polynomial identity in the entries of P, P' and the four image lines"]
ARGUMENT = """
Both sides are expanded as polynomials in the 24 camera entries and the 12 line coordinates and their sum is
zero.  So (3.14) holds with k = -1 for this F and this representation of the lines; any other scaling of F or of
the lines multiplies every |l_i l_j| by factors that cancel in (3.7).
"""


def _cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def _pull(P, l):
    return [sum((P[r][c] * l[r] for r in range(1, 3)), P[0][c] * l[0]) for c in range(4)]


def identities():
    ctx = PolyContext({"p": (3, 4), "q": (3, 4), "l": (3, 1), "m": (3, 1), "n": (3, 1), "o": (3, 1)})
    P, Q = ctx.matrix("p"), ctx.matrix("q")
    li, lj, lpi, lpj = ctx.vector("l"), ctx.vector("m"), ctx.vector("n"), ctx.vector("o")
    lhs = det([_pull(P, li), _pull(Q, lpi), _pull(P, lj), _pull(Q, lpj)])
    F = [[None] * 3 for _ in range(3)]
    for j in range(3):
        for i in range(3):
            rows = [P[r] for r in range(3) if r != i] + [Q[r] for r in range(3) if r != j]
            d = det(rows)
            F[j][i] = d if (i + j) % 2 == 0 else -d
    u, up = _cross(li, lj), _cross(lpi, lpj)
    rhs = sum((up[j] * F[j][i] * u[i] for j in range(3) for i in range(3) if (i, j) != (0, 0)), up[0] * F[0][0] * u[0])
    yield ("(3.14) |l_i l_j| + u'_ij^T F u_ij = 0", lhs + rhs, len(lhs) + len(rhs))
