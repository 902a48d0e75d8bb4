"""Shared generic data for the Lemma 7 proofs (seed 000 §7).

Two levels, both over Z[...] with python-flint ``fmpz_mpoly``:

* camera level — generic G_1, G_2 (9 entries each), t_1, t_2, q = (r, q_4): with D_i = det G_i and
  u_i := adj(G_i) (A_i q) = adj(G_i) (G_i r + q_4 t_i), identity (C_i): u_i = D_i r + q_4 w_i, w_i := adj(G_i) t_i;
  and beta := D_2 w_1 - D_1 w_2 = D_1 D_2 b_12 (b_12 = G_1^{-1} t_1 - G_2^{-1} t_2, G^{-1} = adj(G) / det G).
* free level — D_1, D_2, r, q_4, w_1, w_2 independent symbols, u_i := D_i r + q_4 w_i, beta := D_2 w_1 - D_1 w_2.
  An identity proved for independent symbols holds for every specialisation, in particular the camera level.

Translation to the lemma: A_i q = lambda_i p_i, so a_i = G_i^{-1} p_i = u_i / (D_i lambda_i) and b = beta / (D_1 D_2)
(D_i != 0: finite cameras; lambda_i != 0: q is not a centre).
"""

from exactchiral.polynomials import PolyContext, adjugate, det, matmul


def dot(u, v):
    return sum((u[k] * v[k] for k in range(1, len(u))), u[0] * v[0])


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def sub(u, v):
    return [a - b for a, b in zip(u, v)]


def scale(k, u):
    return [k * a for a in u]


def free():
    """(D1, D2, q4, u1, u2, beta) at the free level."""
    P = PolyContext({"d": (2, 1), "r": (3, 1), "z": (1, 1), "w": (3, 1), "v": (3, 1)})
    D1, D2 = P.vector("d")
    r, q4 = P.vector("r"), P.vector("z")[0]
    w1, w2 = P.vector("w"), P.vector("v")
    u1 = [D1 * r[k] + q4 * w1[k] for k in range(3)]
    u2 = [D2 * r[k] + q4 * w2[k] for k in range(3)]
    beta = [D2 * w1[k] - D1 * w2[k] for k in range(3)]
    return D1, D2, q4, u1, u2, beta


def camera_level():
    """Identities (C_1), (C_2): adj(G_i) (G_i r + q_4 t_i) = det(G_i) r + q_4 adj(G_i) t_i, componentwise."""
    P = PolyContext({"g": (3, 3), "h": (3, 3), "s": (3, 1), "t": (3, 1), "r": (3, 1), "z": (1, 1)})
    r, q4 = P.vector("r"), P.vector("z")[0]
    out = []
    for name, G, t in (("1", P.matrix("g"), P.vector("s")), ("2", P.matrix("h"), P.vector("t"))):
        adj, D = adjugate(G), det(G)
        Aq = [dot(G[k], r) + q4 * t[k] for k in range(3)]
        u = [dot(adj[k], Aq) for k in range(3)]
        w = [dot(adj[k], t) for k in range(3)]
        for k in range(3):
            rhs = D * r[k] + q4 * w[k]
            out.append((f"(C_{name}) [adj(G_{name}) A_{name} q]_{k + 1} = det(G_{name}) r_{k + 1} + q_4 "
                        f"[adj(G_{name}) t_{name}]_{k + 1}", u[k] - rhs, len(u[k]) + len(rhs)))
    return out


def terms(*ps):
    return sum(len(p) for p in ps)
