"""Generic symbolic matrices over Z[x_1, ..., x_N] (python-flint ``fmpz_mpoly``) for polynomial-identity proofs.

A proof in ``proofs/`` builds generic inputs (a camera with 12 independent entries, a homography with 16), forms
both sides of an identity and expands their difference to zero exactly.  Rational functions are avoided by
clearing denominators explicitly (adjugates instead of inverses), and each proof says which factor it cleared.
"""

from __future__ import annotations

from itertools import permutations

from flint import fmpz_mpoly_ctx

__all__ = ["PolyContext", "det", "adjugate", "matmul", "transpose", "terms"]


class PolyContext:
    """Named generic matrices in one polynomial ring: ``PolyContext({"a": (3, 4)}).matrix("a")`` has entries
    a11 ... a34 (a1_11 ... with an underscore once a dimension exceeds 9).  Every entry is its own variable: names
    that would coincide (``a`` 11 x 11 without the underscore, or blocks ``a`` and ``a1`` both naming ``a11``) are
    refused, since identifying two variables would prove an identity only on a subvariety."""

    def __init__(self, blocks: dict):
        names = []
        self.shapes = dict(blocks)
        self._names = {}  # prefix -> row-major entry names
        for prefix, (r, c) in blocks.items():
            sep = "_" if max(r, c) > 9 else ""
            self._names[prefix] = [f"{prefix}{i + 1}{sep}{j + 1}" if c > 1 else f"{prefix}{i + 1}" for i in range(r)
                                   for j in range(c)]
            names += self._names[prefix]
        if len(set(names)) != len(names):
            dup = sorted({n for n in names if names.count(n) > 1})
            raise ValueError(f"PolyContext: variable names {dup[:5]} would denote more than one entry; choose "
                             "prefixes that are not prefixes of one another")
        self.ctx = fmpz_mpoly_ctx.get(tuple(names), "degrevlex")
        gens = self.ctx.gens()
        self._gens = dict(zip(names, gens))

    def matrix(self, prefix: str) -> list:
        r, c = self.shapes[prefix]
        names = self._names[prefix]
        return [[self._gens[names[i * c + j]] for j in range(c)] for i in range(r)]

    def vector(self, prefix: str) -> list:
        return [row[0] for row in self.matrix(prefix)]

    def constant(self, k: int):
        return self.ctx.from_dict({}) + k

    @property
    def nvars(self) -> int:
        return len(self._gens)


def _perm_sign(p) -> int:
    s, seen = 1, [False] * len(p)
    for i in range(len(p)):
        if not seen[i]:
            j, L = i, 0
            while not seen[j]:
                seen[j] = True
                j = p[j]
                L += 1
            if L % 2 == 0:
                s = -s
    return s


def det(M: list):
    """The determinant by the Leibniz formula (n <= 5 in practice) or cofactor expansion."""
    n = len(M)
    if n == 1:
        return M[0][0]
    if n <= 4:
        total = None
        for p in permutations(range(n)):
            term = M[0][p[0]]
            for i in range(1, n):
                term = term * M[i][p[i]]
            term = term if _perm_sign(p) > 0 else -term
            total = term if total is None else total + term
        return total
    total = None
    for j in range(n):
        minor = [row[:j] + row[j + 1:] for row in M[1:]]
        term = M[0][j] * det(minor)
        term = term if j % 2 == 0 else -term
        total = term if total is None else total + term
    return total


def adjugate(M: list) -> list:
    """adj(M), with M adj(M) = det(M) I."""
    n = len(M)
    adj = [[None] * n for _ in range(n)]
    for i in range(n):
        for j in range(n):
            minor = [row[:j] + row[j + 1:] for k, row in enumerate(M) if k != i]
            d = det(minor)
            adj[j][i] = d if (i + j) % 2 == 0 else -d
    return adj


def matmul(A: list, B: list) -> list:
    return [[sum((A[i][k] * B[k][j] for k in range(1, len(B))), A[i][0] * B[0][j]) for j in range(len(B[0]))]
            for i in range(len(A))]


def transpose(A: list) -> list:
    return [list(r) for r in zip(*A)]


def terms(p) -> int:
    """Number of terms of a polynomial (the size of what was expanded)."""
    return len(p)


def cramer_center(A: list) -> list:
    """The Cramer's rule centre of a 3x4 matrix: c_i = (-1)^i det(A without column i), i = 1..4
    (seed 000 §7; same convention as :attr:`exactchiral.geometry.Camera.cramer_center`)."""
    c = []
    for i in range(4):
        minor = [[row[j] for j in range(4) if j != i] for row in A]
        d = det(minor)
        c.append(d if (i + 1) % 2 == 0 else -d)
    return c
