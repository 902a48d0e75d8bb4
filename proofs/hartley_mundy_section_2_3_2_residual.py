"""Symbolic proof of seed 002 §2:3.2: u^'^T F^ u^ = u'^T F u for u^ = T u, u^' = T' u', F^ = T'^{-T} F T^{-1}, and
F = T'^T F^ T."""

from exactchiral.polynomials import PolyContext, adjugate, det, matmul, transpose

CLAIM = "hartley-mundy/section-2.3.2/transformed-residual"
STATEMENT = ("For invertible T, T': (T' u')^T (T'^{-T} F T^{-1}) (T u) = u'^T F u, and T'^T (T'^{-T} F T^{-1}) T = F, "
             "for every F, u, u'.")
ASSUMPTIONS = ["det T != 0", "det T' != 0"]
ARGUMENT = """
With the denominators cleared: T^{-1} = adj(T) / det T, so F^ = adj(T')^T F adj(T) / (det T det T').
(I) (T'u')^T adj(T')^T F adj(T) (T u) = det T det T' u'^T F u (as polynomials in the 33 entries of T, T', F, u,
u'), which divided by det T det T' is the first statement.  (II) T'^T adj(T')^T F adj(T) T = det T' det T F entry
by entry (adj(M) M = M adj(M) = det(M) I), which divided by det T det T' is the second.
"""


def _mv(M, v):
    return [sum((M[i][k] * v[k] for k in range(1, len(v))), M[i][0] * v[0]) for i in range(len(M))]


def _dot(u, v):
    return sum((u[k] * v[k] for k in range(1, len(u))), u[0] * v[0])


def identities():
    P = PolyContext({"t": (3, 3), "s": (3, 3), "f": (3, 3), "u": (3, 1), "v": (3, 1)})
    T, T2, F, u, u2 = P.matrix("t"), P.matrix("s"), P.matrix("f"), P.vector("u"), P.vector("v")
    Fh = matmul(matmul(transpose(adjugate(T2)), F), adjugate(T))       # det T det T' F^
    D = det(T) * det(T2)
    lhs = _dot(_mv(T2, u2), _mv(Fh, _mv(T, u)))
    rhs = D * _dot(u2, _mv(F, u))
    yield "(I) (T'u')^T adj(T')^T F adj(T) (T u) = det T det T' u'^T F u", lhs - rhs, len(lhs) + len(rhs)
    back = matmul(matmul(transpose(T2), Fh), T)
    for i in range(3):
        for j in range(3):
            d = back[i][j] - D * F[i][j]
            yield f"(II) (T'^T adj(T')^T F adj(T) T)_{i + 1}{j + 1} = det T det T' F_{i + 1}{j + 1}", d, len(back[i][j])
