"""Symbolic proof of seed 002 (4.3): chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c_P) / w."""

from _homography import cramer_identity, dot, generic

CLAIM = "hartley-mundy/equation-4.3"
STATEMENT = "chi(H x; P H^{-1}) ≐ delta (h_4^T x)(h_4^T c_P) / w, delta = sign det H, w = (P x)_3."
ASSUMPTIONS = ["det H != 0", "w = (P x)_3 != 0 (x off the principal plane, where chi is finite)"]
ARGUMENT = """
By (4.1) (the sign form of Definition 4.2, Definition 4.8's c_4 = det M), for any camera Q and point y,
chi(y; Q) ≐ (e_4^T y)(e_4^T c_Q) / (Q y)_3, and this sign does not depend on the representative of Q or y
(scaling Q by lambda multiplies c_4 by lambda^3 and (Q y)_3 by lambda).  Take Q = P adj H = D (P H^{-1}) and
y = H x.  Identity (I)_4 (from (4.2)): e_4^T c(P adj H) = D^2 (h_4^T c_P).  Identity (II): (P adj H)(H x) =
D (P x), so its third coordinate is D w.  Then chi(H x; P H^{-1}) ≐ (h_4^T x) D^2 (h_4^T c_P) / (D w)
≐ sign(D) (h_4^T x)(h_4^T c_P) / w.
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    yield from list(cramer_identity(A, H, D, Ap))[3:]
    Hq = [dot(H[i], q) for i in range(4)]
    for r in range(3):
        lhs = dot(Ap[r], Hq)
        rhs = D * dot(A[r], q)
        yield (f"(II) ((P adj H)(H x))_{r + 1} = det(H) (P x)_{r + 1}", lhs - rhs, len(lhs) + len(rhs))
