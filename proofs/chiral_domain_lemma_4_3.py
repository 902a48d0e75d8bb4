"""Symbolic proof of seed 000 Lemma 4 (3): n_{AH^{-1}} = delta (h^T c_A) H^{-T} n_A, and
n_{AH^{-1}}^T (H q) = delta (h^T c_A) (n_A^T q).

Generic inputs: a camera A = (a_ij) (12 independent entries), H = (h_ij) (16 entries), q (4 entries);
D = det H, delta = 1/D, adj(H) = D H^{-1}.  Denominators are cleared by working with A' = A adj(H) = D (A H^{-1}).
"""

from _homography import cramer_identity, dot, generic

from exactchiral.polynomials import cramer_center

CLAIM = "chiral-domain/lemma-4/3"
STATEMENT = "For a finite camera A and H in GL_4 with last row h: n_{AH^{-1}} = delta (h^T c_A) H^{-T} n_A."
ASSUMPTIONS = ["det H != 0 (H in GL_4)", "det G != 0 (A finite), used only to write c_A = c / det G"]
ARGUMENT = """
Identity (I), componentwise: c(A adj H) = D^2 H c(A), where c is the Cramer's rule centre (a polynomial in the
entries).  Its 4th component reads det G' = D^2 h^T c(A) with G' the left 3x3 block of A adj H.  Since
c(lambda M) = lambda^3 c(M) and n_{lambda M} = lambda^4 n_M, with A H^{-1} = A' / D:
n_{AH^{-1}} = D^{-4} det(G') (A_3 adj H)^T = D^{-4} D^2 (h^T c) adj(H)^T A_3^T = D^{-1} (h^T c) (D^{-1} adj(H)^T) A_3^T
= delta (h^T c_A) H^{-T} (det G A_3^T) = delta (h^T c_A) H^{-T} n_A, using c = det(G) c_A and n_A = det(G) A_3^T.
The second display of (3) follows by multiplying with H q, since (H^{-T} n_A)^T H q = n_A^T q.  Identity (II)
checks that product form directly, with the factor D^{-4} cleared:
det(G') (A_3 adj(H)) (H q) = D^3 (h^T c) (A_3 q).
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    yield from cramer_identity(A, H, D, Ap)
    detGp = cramer_center(Ap)[3]
    Hq = [dot(H[i], q) for i in range(4)]
    lhs = detGp * dot(Ap[2], Hq)
    rhs = D * D * D * dot(H[3], cramer_center(A)) * dot(A[2], q)
    yield ("(II) det(G') (A_3 adj H)(H q) = det(H)^3 (h^T c)(A_3 q)", lhs - rhs, len(lhs) + len(rhs))
