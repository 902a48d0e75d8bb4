"""Shared generic data for the Lemma 4 proofs: a generic camera A, a generic H, and the Cramer-centre identity."""

from exactchiral.polynomials import PolyContext, adjugate, cramer_center, det, matmul


def dot(u, v):
    return sum((u[k] * v[k] for k in range(1, len(u))), u[0] * v[0])


def generic():
    """(P, A, H, q, adj H, det H, A adj H) over Z[a, h, q]."""
    P = PolyContext({"a": (3, 4), "h": (4, 4), "q": (4, 1)})
    A, H, q = P.matrix("a"), P.matrix("h"), P.vector("q")
    adj = adjugate(H)
    return P, A, H, q, adj, det(H), matmul(A, adj)


def cramer_identity(A, H, D, Ap):
    """Identity (I): c(A adj H) = det(H)^2 H c(A), componentwise (Hartley's fact c(A H^{-1}) = delta H c(A),
    with the denominators cleared: A adj H = det(H) A H^{-1} and c scales by lambda^3)."""
    c = cramer_center(A)
    cp = cramer_center(Ap)
    D2 = D * D
    for i in range(4):
        rhs = D2 * dot(H[i], c)
        yield (f"(I) c(A adj H)_{i + 1} = det(H)^2 (H c(A))_{i + 1}", cp[i] - rhs, len(cp[i]) + len(rhs))
