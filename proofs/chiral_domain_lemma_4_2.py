"""Symbolic proof of seed 000 Lemma 4 (2): A H^{-1} is finite iff h^T c_A != 0, and then its centre is
c_{AH^{-1}} = H c_A / (h^T c_A)."""

from _homography import cramer_identity, generic

CLAIM = "chiral-domain/lemma-4/2"
STATEMENT = "A H^{-1} is finite iff h^T c_A != 0; its centre is then H c_A / (h^T c_A)."
ASSUMPTIONS = ["det H != 0 (H in GL_4)", "det G != 0 (A finite)"]
ARGUMENT = """
Identity (I): c(A adj H) = D^2 H c(A) componentwise, D = det H.  With A adj H = D (A H^{-1}) and
c(lambda M) = lambda^3 c(M): c(A H^{-1}) = D^{-1} H c(A) = delta H c(A).  Its 4th component is det of the left
3x3 block of A H^{-1}: det G_{AH^{-1}} = delta h^T c(A) = delta det(G) h^T c_A.  As delta != 0 and det G != 0,
this is nonzero iff h^T c_A != 0 (both directions of the 'iff').  When it is nonzero the normalised centre is
c(AH^{-1}) / c(AH^{-1})_4 = delta det(G) H c_A / (delta det(G) h^T c_A) = H c_A / (h^T c_A).
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    yield from cramer_identity(A, H, D, Ap)
