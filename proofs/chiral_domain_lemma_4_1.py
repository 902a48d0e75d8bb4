"""Symbolic proof of seed 000 Lemma 4 (1): q -> H q sends the plane h^T q = 0 onto the plane at infinity."""

from _homography import dot, generic

from exactchiral.polynomials import det

CLAIM = "chiral-domain/lemma-4/1"
STATEMENT = "Under q -> H q, the plane h^T q = 0 (h the last row of H) maps to the plane at infinity."
ASSUMPTIONS = ["det H != 0 (H in GL_4)", "h_4 != 0 (otherwise permute coordinates: the argument is symmetric)"]
ARGUMENT = """
For generic H with last row h, the vectors q_i = h_4 e_i - h_i e_4 (i = 1, 2, 3) span the plane h^T q = 0 when
h_4 != 0.  Identities (a): (H q_i)_4 = 0, so H maps the plane into L_inf = {x_4 = 0}.  Identity (b): the top
3x3 block of [H q_1, H q_2, H q_3] has determinant h_4^2 det H != 0, so the images are independent and span the
3-dimensional L_inf: the plane maps onto L_inf.  Conversely a point off the plane has (H q)_4 = h^T q != 0.
"""


def identities():
    P, A, H, q, adj, D, Ap = generic()
    h = H[3]
    zero, one = P.constant(0), P.constant(1)
    e = [[one if k == i else zero for k in range(4)] for i in range(4)]
    qs = [[h[3] * e[i][k] - h[i] * e[3][k] for k in range(4)] for i in range(3)]
    images = [[dot(H[r], qi) for r in range(4)] for qi in qs]
    for i, im in enumerate(images):
        yield (f"(a) (H q_{i + 1})_4 = 0", im[3], len(im[3]) + 2)
    top = [[images[j][r] for j in range(3)] for r in range(3)]
    d = det(top)
    rhs = h[3] * h[3] * D
    yield ("(b) det[H q_1, H q_2, H q_3]_{1..3} = h_4^2 det H", d - rhs, len(d) + len(rhs))
