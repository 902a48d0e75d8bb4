"""Symbolic proof of seed 000 Lemma 4 (2)-(3) read for any rank-3 camera (det G = 0 allowed; issue 17): the depth
sign of H q in A H^{-1} is sign(w delta (h^T c)(h^T q)), c the Cramer centre of A, w = (A q)_3."""

from _homography import cramer_identity, dot, generic

from exactchiral.polynomials import cramer_center

CLAIM = "chiral-domain/any-rank-3-cameras/lemma-4"
STATEMENT = ("For any 3x4 A and H in GL_4 with last row h: det G' of A H^{-1} is delta h^T c(A), A H^{-1} (H q) = A q, "
             "and det(G') ((A H^{-1}) H q)_3 (H q)_4 = delta (h^T c(A)) (A q)_3 (h^T q).")
ASSUMPTIONS = ["det H != 0 (H in GL_4); nothing is assumed of A (det G = 0 allowed, the identities hold for every "
               "3x4 matrix)"]
ARGUMENT = """
Identity (I): c(A adj H) = D^2 H c(A) componentwise (D = det H, c the Cramer centre, c_4 = det of the left 3x3
block).  Identity (II): (A adj H)(H q) = D A q.  Identity (III): det G(A adj H) ((A adj H) H q)_3 (H q)_4 =
D^3 (h^T c(A)) (A q)_3 (h^T q), with (H q)_4 = h^T q by definition of h.  With A H^{-1} = (A adj H) / D,
c(lambda M) = lambda^3 c(M) and (lambda M x)_3 = lambda (M x)_3: det G' = D^{-3} D^2 h^T c(A) = delta h^T c(A)
(so A H^{-1} is finite iff h^T c(A) != 0), A H^{-1} H q = A q, and det(G') w' q'_4 = D^{-4} D^3 (h^T c) w (h^T q)
= delta (h^T c) w (h^T q).  The depth sign of a finite point q' in a finite camera A' is sign(det(G') w' q'_4)
(seed 000 eq. (2): depth = sign(det G) w / (||m_3|| q_4) up to a positive factor), hence the claim.  No step
divides by det G, so it holds for cameras at infinity.
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    yield from cramer_identity(A, H, D, Ap)
    Hq = [dot(H[i], q) for i in range(4)]
    for r in range(3):
        lhs = dot(Ap[r], Hq)
        rhs = D * dot(A[r], q)
        yield (f"(II) ((A adj H)(H q))_{r + 1} = det(H) (A q)_{r + 1}", lhs - rhs, len(lhs) + len(rhs))
    detGp = cramer_center(Ap)[3]
    lhs = detGp * dot(Ap[2], Hq) * Hq[3]
    rhs = D * D * D * dot(H[3], cramer_center(A)) * dot(A[2], q) * dot(H[3], q)
    yield ("(III) det G(A adj H) (A adj H H q)_3 (H q)_4 = det(H)^3 (h^T c)(A q)_3 (h^T q)", lhs - rhs,
           len(lhs) + len(rhs))
