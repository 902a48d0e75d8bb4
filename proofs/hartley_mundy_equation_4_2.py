"""Symbolic proof of seed 002 (4.2): c_{P H^{-1}} = H c_P det H^{-1} (Definition 4.8's signed centre)."""

from _homography import cramer_identity, generic

CLAIM = "hartley-mundy/equation-4.2"
STATEMENT = "c_{P H^{-1}} = H c_P det H^{-1} for every 3x4 P and invertible H."
ASSUMPTIONS = ["det H != 0"]
ARGUMENT = """
Identity (I) componentwise: c(P adj H) = D^2 H c(P), D = det H, c the signed centre of Definition 4.8 (a
polynomial of degree 3 in the rows).  Since P H^{-1} = (P adj H) / D and c(lambda P) = lambda^3 c(P):
c(P H^{-1}) = D^{-3} D^2 H c(P) = H c_P det H^{-1}, which is (4.2) exactly, with its sign.
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    yield from cramer_identity(A, H, D, Ap)
