"""Symbolic proof of seed 002 Proposition 4.22 in the exact form sign(chi'(x1) - chi'(x2)) = sign(det H)
sign(chi(x1) - chi(x2)) for two points x_k = a_k c_P + b_k d on a line through the centre."""

from _homography import dot

from exactchiral.polynomials import PolyContext, cramer_center

CLAIM = "hartley-mundy/proposition-4.22"
STATEMENT = ("For x_1, x_2 on a line through the centre of P (same image), chi'(x) = chi(H x; P H^{-1}): "
             "sign(chi'(x1) - chi'(x2)) = sign(det H) sign(chi(x1) - chi(x2)).")
ASSUMPTIONS = ["c_4 = det M != 0 and h^T c_P != 0 (the centre finite before and after H)",
               "b_k != 0 and p_3^T d != 0 (neither point is the centre; w != 0)", "det H != 0"]
ARGUMENT = """
Write x_k = a_k c + b_k d with c = c_P (Definition 4.8), d any point, p_3 the last row of P.  Work with
chi_value(x; Q) = c_4(Q) t / (Q x)_3 (the quantity of (4.1)): for a fixed matrix Q it is |c_4|^{2/3} chi, a positive
multiple, and it scales by lambda^2 > 0 when Q -> lambda Q; so differences of chi_value have the sign of
differences of chi.  Identity (a): w_k = p_3^T x_k = b_k (p_3^T d) (p_3^T c = 0, Def. 4.8).  Identity (b):
c_4 (t_1 w_2 - t_2 w_1) = c_4^2 (p_3^T d)(a_1 b_2 - a_2 b_1) with t_k = e_4^T x_k, so
chi_value(x_1) - chi_value(x_2) = c_4^2 (a_1 b_2 - a_2 b_1) / (b_1 b_2 p_3^T d).  For Q = P adj H = D P H^{-1}
(D = det H) and the points H x_k, identities (I) and (II) of the (4.3) proof give e_4^T c_Q = D^2 (h^T c),
(Q H x_k)_3 = D w_k and e_4^T H x_k = h^T x_k; identity (c): D^2 (h^T c) (h^T x_1 D w_2 - h^T x_2 D w_1) =
D^3 (h^T c)^2 (p_3^T d)(a_1 b_2 - a_2 b_1) (h a generic 4-vector, D a symbol).  So chi'_value(x_1) -
chi'_value(x_2) = D (h^T c)^2 (a_1 b_2 - a_2 b_1) / (b_1 b_2 p_3^T d): the ratio of the two differences is
D (h^T c)^2 / c_4^2, of the sign of det H.  chi_value is affine in the projective parameter a/b of the line, so
chi is monotone along the ray (Fig. 4.10), and in the true frame the point nearer the front (both in front:
smaller depth w of x^ for the normalised camera) has the greater chi; the proposition follows.
"""


def identities():
    P = PolyContext({"a": (3, 4), "d": (4, 1), "h": (4, 1), "s": (5, 1)})
    A, d, h = P.matrix("a"), P.vector("d"), P.vector("h")
    a1, b1, a2, b2, D = P.vector("s")
    c = cramer_center(A)
    x1 = [a1 * c[i] + b1 * d[i] for i in range(4)]
    x2 = [a2 * c[i] + b2 * d[i] for i in range(4)]
    p3d = dot(A[2], d)
    w1, w2 = dot(A[2], x1), dot(A[2], x2)
    for k, (w, b) in enumerate(((w1, b1), (w2, b2))):
        e = w - b * p3d
        yield (f"(a) w_{k + 1} = b_{k + 1} p_3^T d", e, len(w))
    det2 = a1 * b2 - a2 * b1
    lhs = c[3] * (x1[3] * w2 - x2[3] * w1)
    rhs = c[3] * c[3] * p3d * det2
    yield ("(b) c_4 (t_1 w_2 - t_2 w_1) = c_4^2 (p_3^T d)(a_1 b_2 - a_2 b_1)", lhs - rhs, len(lhs) + len(rhs))
    hc = dot(h, c)
    lhs2 = D * D * hc * (dot(h, x1) * D * w2 - dot(h, x2) * D * w1)
    rhs2 = D * D * D * hc * hc * p3d * det2
    yield ("(c) transformed difference = D^3 (h^T c)^2 (p_3^T d)(a_1 b_2 - a_2 b_1)", lhs2 - rhs2,
           len(lhs2) + len(rhs2))
