"""Shared for the seed 002 §2:2 proofs: [t]_x, the cofactor matrix and F of (5.19) over polynomial rings."""

from exactchiral.polynomials import det


def skew(t):
    """[t]_x (t x v = [t]_x v)."""
    z = t[0] - t[0]
    return [[z, -t[2], t[1]], [t[2], z, -t[0]], [-t[1], t[0], z]]


def cofactor(M):
    """M^*: entry (i, j) is (-1)^{i+j} times the (i, j) minor (= det(M) M^{-T})."""
    out = []
    for i in range(3):
        row = []
        for j in range(3):
            minor = [[M[r][c] for c in range(3) if c != j] for r in range(3) if r != i]
            d = det(minor)
            row.append(d if (i + j) % 2 == 0 else -d)
        out.append(row)
    return out


def fundamental_519(A, B):
    """(5.19): F[j][i] = (-1)^{i+j} det[~a^i; ~b^j] (A view 1, B view 2)."""
    F = [[None] * 3 for _ in range(3)]
    for j in range(3):
        for i in range(3):
            rows = [A[r] for r in range(3) if r != i] + [B[r] for r in range(3) if r != j]
            d = det(rows)
            F[j][i] = d if (i + j) % 2 == 0 else -d
    return F


def entries_zero(name, L, R):
    """(name_ij, L_ij - R_ij, terms) for every entry of two equal-shaped matrices."""
    for i, (lr, rr) in enumerate(zip(L, R)):
        for j, (a, b) in enumerate(zip(lr, rr)):
            yield (f"{name} entry ({i + 1},{j + 1})", a - b, len(a) + len(b))
