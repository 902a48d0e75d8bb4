"""Symbolic proof of seed 001 (Triggs) §9 / C12: the joint image Grassmannian satisfies every quadratic Grassmann
simplicity relation 0 = (1/(d+2)) sum_a (-1)^a I^{alpha_0 alpha_1 alpha_2 beta_a} I^{beta_0 .. ^beta_a .. beta_4}."""

from itertools import combinations

from exactchiral.polynomials import PolyContext, det

CLAIM = "triggs/section-9/grassmann-relations"
STATEMENT = ("For every (D+m) x 4 joint projection matrix, I = det(rows)/24 satisfies all Grassmann relations "
             "with 3 alphas and 5 betas (d = 3).")
ASSUMPTIONS = ["d = 3 (four columns); any number of rows, any rank",
               "the converse (the relations hold only for simple tensors) is checked on instances with certificates"]
ARGUMENT = """
A relation involves at most 8 distinct joint indices (3 alphas, 5 betas), and I restricted to rows S is the I of the
submatrix of rows S, so it suffices to prove the relations for a generic 8 x 4 matrix with entries m_ij and every
sorted choice of alphas (3 of 8) and betas (5 of 8) (unsorted choices differ by a sign; repeated indices give
relations that are sums of these or vanish).  The relation is homogeneous of degree 2 in I, so it is proved for
24 I = det.  For each alpha triple the 56 relations are combined with distinct fresh variables w_beta (linearly
independent monomials), and the combination expands to the zero polynomial.
"""


def identities():
    P = PolyContext({"m": (8, 4), "w": (56, 1)})
    M, w = P.matrix("m"), P.vector("w")
    dets = {ix: det([M[i] for i in ix]) for ix in combinations(range(8), 4)}

    def I(ix):
        s, srt = 1, sorted(ix)
        if len(set(ix)) < 4:
            return None
        pos = [srt.index(x) for x in ix]
        for a in range(4):
            for b in range(a + 1, 4):
                if pos[a] > pos[b]:
                    s = -s
        d = dets[tuple(srt)]
        return d if s > 0 else -d

    betas = list(combinations(range(8), 5))
    for al in combinations(range(8), 3):
        total = P.constant(0)
        expanded = 0
        for k, be in enumerate(betas):
            rel = P.constant(0)
            for a in range(5):
                x = I(al + (be[a],))
                if x is None:
                    continue
                y = I(be[:a] + be[a + 1:])
                t = x * y
                expanded += len(t)
                rel = rel + t if a % 2 == 0 else rel - t
            total = total + rel * w[k]
        yield (f"sum over betas of w_beta * relation(alphas={al}, beta) for a generic 8x4 matrix", total, expanded)
