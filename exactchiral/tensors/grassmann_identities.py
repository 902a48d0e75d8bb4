"""Table 1 of seed 001 (Triggs §9): the Grassmann identities between the matching tensors of two and three images.

Every row is written once, over any commutative ring (exact rationals, Python integers, flint polynomials, sympy
numbers), as a function of a :class:`TripleTensors` (F, G and epipoles of images 1, 2, 3 = 0, 1, 2 in code) and
an epipole accessor.  A row returns its residual tensor as a dict ``{free index tuple: value}``; the identity
holds iff every value is zero.

Conventions (seed 001, as printed): ``F_{A_iA_j}`` (§7.1, ``F_{A_2A_1} = F_{A_1A_2}`` i.e. F^{(ji)} = F^{(ij)T}),
``G_{A_i}^{A_jA_k}`` (§7.2 with the 1/2; antisymmetric in the upper pair), ``e_i^{A_j}`` the image of centre i in
image j with the §7.9 sign (``"stated"``).  Tables 1 and 2 are sign-consistent only with the opposite epipole
``\\hat e = -e`` (index j last in I, catalogue Gb18): ``printed(row)`` uses the stated e, ``corrected(row)`` uses
``\\hat e`` and, for T14, the repaired first term (``G_{A_1}^{B_2 B_3}``: the extraction repeats A_3 and drops
B_3) and the third term with + (the printed - fails once the first term is repaired).

Reading the rows (free indices on the zero; repeated upper/lower pairs are summed over 0..2; an index's image is
its subscript): ``G_{A_3}^{A_1C_2}`` is ``G^{(3;1,2)}[A_3][A_1][C_2]`` etc.
"""

from __future__ import annotations

from itertools import product

__all__ = ["TripleTensors", "ROWS", "LABELS", "FREE", "E_DEPENDENT", "printed", "corrected", "row_names",
           "t14_first_term_fixed"]

R3 = range(3)
EPS = [[[0] * 3 for _ in R3] for _ in R3]
for _a, _b, _c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    EPS[_a][_b][_c] = 1
    EPS[_a][_c][_b] = -1


def _d(a, b) -> int:
    return 1 if a == b else 0


class TripleTensors:
    """F, G and epipoles of three images as nested lists over one ring.

    ``F[(i, j)][A][B]`` for every ordered pair (``F[(j, i)]`` is the transpose), ``G[(i, j, k)][A][B][C]`` for every
    ordering (swapping j, k transposes and negates), ``e[(i, j)][A] = e_i^{A_j}`` (stated sign) and
    ``ehat[(i, j)] = -e[(i, j)]``; ``zero`` is the ring's 0."""

    __slots__ = ("F", "G", "e", "ehat", "zero")

    def __init__(self, F: dict, G: dict, e: dict, zero):
        self.zero = zero
        self.F = dict(F)
        for (i, j), M in list(F.items()):
            self.F[j, i] = [[M[B][A] for B in R3] for A in R3]
        self.G = dict(G)
        for (i, j, k), T in list(G.items()):
            self.G[i, k, j] = [[[-T[A][C][B] for C in R3] for B in R3] for A in R3]
        self.e = dict(e)
        self.ehat = {k: [-x for x in v] for k, v in e.items()}

    @classmethod
    def from_I(cls, Ifun, images=(0, 1, 2), zero=0) -> "TripleTensors":
        """Built by the paper's contractions from ``Ifun(((img, coord), ..))`` = I (or any fixed multiple of it):
        ``F = I^{(i,A+1)(i,A+2)(j,B+1)(j,B+2)}``, ``G = I^{(i,A+1)(i,A+2)(j,B)(k,C)}``,
        ``e_i^{A_j} = I^{(j,A)(i,0)(i,1)(i,2)}`` (images 0, 1, 2 of the result are ``images``)."""
        im = images
        F, G, e = {}, {}, {}
        for a, b in ((0, 1), (0, 2), (1, 2)):
            i, j = im[a], im[b]
            F[a, b] = [[Ifun(((i, (A + 1) % 3), (i, (A + 2) % 3), (j, (B + 1) % 3), (j, (B + 2) % 3)))
                        for B in R3] for A in R3]
        for a, b, c in ((0, 1, 2), (1, 0, 2), (2, 0, 1)):
            i, j, k = im[a], im[b], im[c]
            G[a, b, c] = [[[Ifun(((i, (A + 1) % 3), (i, (A + 2) % 3), (j, B), (k, C))) for C in R3] for B in R3]
                          for A in R3]
        for a in range(3):
            for b in range(3):
                if a != b:
                    i, j = im[a], im[b]
                    e[a, b] = [Ifun(((j, A), (i, 0), (i, 1), (i, 2))) for A in R3]
        return cls(F, G, e, zero)

    @classmethod
    def from_cameras(cls, cameras) -> "TripleTensors":
        """From three cameras through the tensors layer's reference recipes (literal epsilon sums of seed 001)."""
        from .fundamental import epipole, fundamental_triggs
        from .trifocal import trifocal_triggs

        P = list(cameras)
        if len(P) != 3:
            raise ValueError("Table 1 concerns three images")
        F = {(a, b): [[x for x in fundamental_triggs(P[a], P[b]).row(A)] for A in R3]
             for a, b in ((0, 1), (0, 2), (1, 2))}
        G = {}
        for a, b, c in ((0, 1, 2), (1, 0, 2), (2, 0, 1)):
            T = trifocal_triggs(P[a], P[b], P[c])
            G[a, b, c] = [[[T[A, B, C] for C in R3] for B in R3] for A in R3]
        e = {(a, b): list(epipole(image=P[b], of=P[a], convention="triggs")) for a in range(3) for b in range(3) if a != b}
        from flint import fmpq
        return cls(F, G, e, fmpq(0))


def _s(it, zero):
    return sum(it, zero)


# ---------------------------------------------------------------------------------------------------------------
# the rows (images 1, 2, 3 = 0, 1, 2)
# ---------------------------------------------------------------------------------------------------------------

def T1(t, e):
    """0_{A1} = F_{A1A2} e_1^{A2}   [111, 11122]"""
    F, z = t.F[0, 1], t.zero
    return {(A1,): _s((F[A1][A2] * e[0, 1][A2] for A2 in R3), z) for A1 in R3}


def T2(t, e):
    """0_{A1A2} = F_{B1B2} F_{C1C2} eps^{B1C1A1} eps^{B2C2A2} + 2 e_2^{A1} e_1^{A2}   [112, 11222]"""
    F, z = t.F[0, 1], t.zero
    out = {}
    for A1, A2 in product(R3, R3):
        acc = z
        for B1, C1 in product(R3, R3):
            s1 = EPS[B1][C1][A1]
            if not s1:
                continue
            for B2, C2 in product(R3, R3):
                s2 = EPS[B2][C2][A2]
                if s2:
                    acc = acc + s1 * s2 * (F[B1][B2] * F[C1][C2])
        out[A1, A2] = acc + 2 * (e[1, 0][A1] * e[0, 1][A2])
    return out


def T3(t, e):
    """0_{A3} = F_{A2A3} e_1^{A2} - eps_{A3B3C3} e_1^{B3} e_2^{C3}   [111, 22233]"""
    F, z = t.F[1, 2], t.zero
    out = {}
    for A3 in R3:
        a = _s((F[A2][A3] * e[0, 1][A2] for A2 in R3), z)
        b = _s((EPS[A3][B3][C3] * (e[0, 2][B3] * e[1, 2][C3]) for B3 in R3 for C3 in R3 if EPS[A3][B3][C3]), z)
        out[A3,] = a - b
    return out


def T4(t, e):
    """0_{A1A2}^{A3} = eps_{A2B2C2} e_1^{B2} G_{A1}^{C2A3} + e_1^{A3} F_{A1A2}   [111, 11223]"""
    G, F, z = t.G[0, 1, 2], t.F[0, 1], t.zero
    out = {}
    for A1, A2, A3 in product(R3, R3, R3):
        a = _s((EPS[A2][B2][C2] * (e[0, 1][B2] * G[A1][C2][A3]) for B2 in R3 for C2 in R3 if EPS[A2][B2][C2]), z)
        out[A1, A2, A3] = a + e[0, 2][A3] * F[A1][A2]
    return out


def T5(t, e):
    """0_{A2A3}^{A1} = eps_{A2B2C2} e_1^{B2} G_{A3}^{A1C2} + eps_{A3B3C3} e_1^{B3} G_{A2}^{A1C3}   [111, 12233]"""
    G3, G2, z = t.G[2, 0, 1], t.G[1, 0, 2], t.zero
    out = {}
    for A1, A2, A3 in product(R3, R3, R3):
        a = _s((EPS[A2][B2][C2] * (e[0, 1][B2] * G3[A3][A1][C2]) for B2 in R3 for C2 in R3 if EPS[A2][B2][C2]), z)
        b = _s((EPS[A3][B3][C3] * (e[0, 2][B3] * G2[A2][A1][C3]) for B3 in R3 for C3 in R3 if EPS[A3][B3][C3]), z)
        out[A1, A2, A3] = a + b
    return out


def T6(t, e):
    """0_{B2}^{A1A2A3} = F_{B1B2} G_{C1}^{A2A3} eps^{B1C1A1} - e_1^{A2} G_{B2}^{A1A3}
    + delta^{A2}_{B2} e_1^{C2} G_{C2}^{A1A3}   [112, 11223]"""
    F, G1, G2, z = t.F[0, 1], t.G[0, 1, 2], t.G[1, 0, 2], t.zero
    out = {}
    for B2, A1, A2, A3 in product(R3, R3, R3, R3):
        a = _s((EPS[B1][C1][A1] * (F[B1][B2] * G1[C1][A2][A3]) for B1 in R3 for C1 in R3 if EPS[B1][C1][A1]), z)
        b = e[0, 1][A2] * G2[B2][A1][A3]
        c = _s((e[0, 1][C2] * G2[C2][A1][A3] for C2 in R3), z) if A2 == B2 else z
        out[B2, A1, A2, A3] = a - b + c
    return out


def T7(t, e):
    """0_{A1B1A3}^{A2B2} = eps_{A3B3C3} G_{A1}^{A2B3} G_{B1}^{B2C3} - e_1^{A2} eps_{A1B1C1} G_{A3}^{C1B2}
    - F_{A1C2} eps^{C2A2B2} F_{B1A3}   [112, 11233]"""
    G1, G3, F12, F13, z = t.G[0, 1, 2], t.G[2, 0, 1], t.F[0, 1], t.F[0, 2], t.zero
    out = {}
    for A1, B1, A3, A2, B2 in product(R3, R3, R3, R3, R3):
        a = _s((EPS[A3][B3][C3] * (G1[A1][A2][B3] * G1[B1][B2][C3]) for B3 in R3 for C3 in R3
                if EPS[A3][B3][C3]), z)
        b = e[0, 1][A2] * _s((EPS[A1][B1][C1] * G3[A3][C1][B2] for C1 in R3 if EPS[A1][B1][C1]), z)
        c = _s((EPS[C2][A2][B2] * (F12[A1][C2] * F13[B1][A3]) for C2 in R3 if EPS[C2][A2][B2]), z)
        out[A1, B1, A3, A2, B2] = a - b - c
    return out


def T8(t, e):
    """0_{A1B1}^{A2} = F_{A1A3} G_{B1}^{A2A3} + eps_{A1B1C1} e_3^{C1} e_1^{A2}   [112, 11333]"""
    F, G, z = t.F[0, 2], t.G[0, 1, 2], t.zero
    out = {}
    for A1, B1, A2 in product(R3, R3, R3):
        a = _s((F[A1][A3] * G[B1][A2][A3] for A3 in R3), z)
        b = _s((EPS[A1][B1][C1] * (e[2, 0][C1] * e[0, 1][A2]) for C1 in R3 if EPS[A1][B1][C1]), z)
        out[A1, B1, A2] = a + b
    return out


def T9(t, e):
    """0_{A1A2A3}^{B1B2} = eps_{A3B3C3} G_{A1}^{B2B3} G_{A2}^{B1C3} - F_{A1A2} G_{A3}^{B1B2}
    + delta^{B2}_{A2} F_{A1C2} G_{A3}^{B1C2} + delta^{B1}_{A1} e_1^{B2} F_{A2A3}   [112, 12233]"""
    G1, G2, G3, F12, F23, z = t.G[0, 1, 2], t.G[1, 0, 2], t.G[2, 0, 1], t.F[0, 1], t.F[1, 2], t.zero
    out = {}
    for A1, A2, A3, B1, B2 in product(R3, R3, R3, R3, R3):
        a = _s((EPS[A3][B3][C3] * (G1[A1][B2][B3] * G2[A2][B1][C3]) for B3 in R3 for C3 in R3
                if EPS[A3][B3][C3]), z)
        b = F12[A1][A2] * G3[A3][B1][B2]
        c = _s((F12[A1][C2] * G3[A3][B1][C2] for C2 in R3), z) if B2 == A2 else z
        d = e[0, 1][B2] * F23[A2][A3] if B1 == A1 else z
        out[A1, A2, A3, B1, B2] = a - b + c + d
    return out


def T10(t, e):
    """0_{A1}^{B1A2B2} = G_{C3}^{B1B2} G_{A1}^{A2C3} + e_3^{B1} F_{A1C2} eps^{C2A2B2}
    + delta^{B1}_{A1} e_1^{A2} e_3^{B2}   [112, 12333]"""
    G3, G1, F, z = t.G[2, 0, 1], t.G[0, 1, 2], t.F[0, 1], t.zero
    out = {}
    for A1, B1, A2, B2 in product(R3, R3, R3, R3):
        a = _s((G3[C3][B1][B2] * G1[A1][A2][C3] for C3 in R3), z)
        b = e[2, 0][B1] * _s((EPS[C2][A2][B2] * F[A1][C2] for C2 in R3 if EPS[C2][A2][B2]), z)
        c = e[0, 1][A2] * e[2, 1][B2] if B1 == A1 else z
        out[A1, B1, A2, B2] = a + b + c
    return out


def T11(t, e):
    """0_{A1A3}^{A2} = eps_{A3B3C3} e_2^{B3} G_{A1}^{A2C3} - F_{A1B2} F_{C2A3} eps^{B2C2A2}   [112, 22233]"""
    G, F12, F23, z = t.G[0, 1, 2], t.F[0, 1], t.F[1, 2], t.zero
    out = {}
    for A1, A3, A2 in product(R3, R3, R3):
        a = _s((EPS[A3][B3][C3] * (e[1, 2][B3] * G[A1][A2][C3]) for B3 in R3 for C3 in R3 if EPS[A3][B3][C3]), z)
        b = _s((EPS[B2][C2][A2] * (F12[A1][B2] * F23[C2][A3]) for B2 in R3 for C2 in R3 if EPS[B2][C2][A2]), z)
        out[A1, A3, A2] = a - b
    return out


def T12(t, e):
    """0_{A1A2}^{B2} = F_{A2A3} G_{A1}^{B2A3} + F_{A1A2} e_3^{B2} - delta^{B2}_{A2} F_{A1C2} e_3^{C2}
    [112, 22333]"""
    G, F12, F23, z = t.G[0, 1, 2], t.F[0, 1], t.F[1, 2], t.zero
    out = {}
    for A1, A2, B2 in product(R3, R3, R3):
        a = _s((F23[A2][A3] * G[A1][B2][A3] for A3 in R3), z)
        b = F12[A1][A2] * e[2, 1][B2]
        c = _s((F12[A1][C2] * e[2, 1][C2] for C2 in R3), z) if B2 == A2 else z
        out[A1, A2, B2] = a + b - c
    return out


def T13(t, e):
    """0^{A1A2B2A3B3} = G_{B1}^{A2A3} G_{C1}^{B2B3} eps^{B1C1A1} - G_{C2}^{A1A3} eps^{C2A2B2} e_1^{B3}
    - G_{C3}^{A1A2} eps^{C3A3B3} e_1^{B2}   [123, 11123]  (free indices printed lower: read upper, Gb12)"""
    G1, G2, G3, z = t.G[0, 1, 2], t.G[1, 0, 2], t.G[2, 0, 1], t.zero
    out = {}
    for A1, A2, B2, A3, B3 in product(R3, R3, R3, R3, R3):
        a = _s((EPS[B1][C1][A1] * (G1[B1][A2][A3] * G1[C1][B2][B3]) for B1 in R3 for C1 in R3
                if EPS[B1][C1][A1]), z)
        b = e[0, 2][B3] * _s((EPS[C2][A2][B2] * G2[C2][A1][A3] for C2 in R3 if EPS[C2][A2][B2]), z)
        c = e[0, 1][B2] * _s((EPS[C3][A3][B3] * G3[C3][A1][A2] for C3 in R3 if EPS[C3][A3][B3]), z)
        out[A1, A2, B2, A3, B3] = a - b - c
    return out


def _t14(t, first_fixed: bool, third_sign: int):
    G1, G2, G3, F, z = t.G[0, 1, 2], t.G[1, 0, 2], t.G[2, 0, 1], t.F[0, 1], t.zero
    out = {}
    for A1, A2, B1, B2, A3, B3 in product(R3, R3, R3, R3, R3, R3):
        # term 1 as printed: G_{A2}^{B1A3} G_{A1}^{B2A3} (A3 twice, B3 absent); repaired: G_{A1}^{B2B3}
        a = G2[A2][B1][A3] * (G1[A1][B2][B3] if first_fixed else G1[A1][B2][A3])
        b = G2[A2][B1][B3] * G1[A1][B2][A3]
        c = F[A1][A2] * _s((EPS[C3][A3][B3] * G3[C3][B1][B2] for C3 in R3 if EPS[C3][A3][B3]), z)
        d = _s((G2[C2][B1][A3] * G1[A1][C2][B3] for C2 in R3), z) if B2 == A2 else z
        f = _s((G2[A2][C1][B3] * G1[C1][B2][A3] for C1 in R3), z) if B1 == A1 else z
        out[A1, A2, B1, B2, A3, B3] = a - b + (c if third_sign > 0 else -c) - d + f
    return out


def T14_printed(t, e):
    """0_{A1A2}^{B1B2A3B3} = G_{A2}^{B1A3} G_{A1}^{B2A3} - G_{A2}^{B1B3} G_{A1}^{B2A3}
    - F_{A1A2} G_{C3}^{B1B2} eps^{C3A3B3} - delta^{B2}_{A2} G_{C2}^{B1A3} G_{A1}^{C2B3}
    + delta^{B1}_{A1} G_{A2}^{C1B3} G_{C1}^{B2A3}   [123, 11223], read literally (the repeated A3 not summed)"""
    return _t14(t, first_fixed=False, third_sign=-1)


def t14_first_term_fixed(t, e):
    """T14 with only the garbled first term repaired (G_{A1}^{B2B3}); the printed - on the third term kept."""
    return _t14(t, first_fixed=True, third_sign=-1)


def T14_corrected(t, e):
    """0_{A1A2}^{B1B2A3B3} = G_{A2}^{B1A3} G_{A1}^{B2B3} - G_{A2}^{B1B3} G_{A1}^{B2A3}
    + F_{A1A2} G_{C3}^{B1B2} eps^{C3A3B3} - delta^{B2}_{A2} G_{C2}^{B1A3} G_{A1}^{C2B3}
    + delta^{B1}_{A1} G_{A2}^{C1B3} G_{C1}^{B2A3}"""
    return _t14(t, first_fixed=True, third_sign=1)


ROWS = {"T1": T1, "T2": T2, "T3": T3, "T4": T4, "T5": T5, "T6": T6, "T7": T7, "T8": T8, "T9": T9, "T10": T10,
        "T11": T11, "T12": T12, "T13": T13, "T14": T14_corrected}
PRINTED = dict(ROWS, T14=T14_printed)
LABELS = {"T1": "[111, 11122]", "T2": "[112, 11222]", "T3": "[111, 22233]", "T4": "[111, 11223]",
          "T5": "[111, 12233]", "T6": "[112, 11223]", "T7": "[112, 11233]", "T8": "[112, 11333]",
          "T9": "[112, 12233]", "T10": "[112, 12333]", "T11": "[112, 22233]", "T12": "[112, 22333]",
          "T13": "[123, 11123]", "T14": "[123, 11223]"}
FREE = {"T1": "A1", "T2": "A1 A2", "T3": "A3", "T4": "A1 A2 A3", "T5": "A1 A2 A3", "T6": "B2 A1 A2 A3",
        "T7": "A1 B1 A3 A2 B2", "T8": "A1 B1 A2", "T9": "A1 A2 A3 B1 B2", "T10": "A1 B1 A2 B2", "T11": "A1 A3 A2",
        "T12": "A1 A2 B2", "T13": "A1 A2 B2 A3 B3", "T14": "A1 A2 B1 B2 A3 B3"}
#: rows with a term containing an odd number of epipoles next to a term with an even number: their truth depends
#: on the epipole's sign convention (the others are unchanged, or change by an overall sign)
E_DEPENDENT = ("T3", "T6", "T7", "T9", "T10", "T11", "T12", "T13")


def row_names() -> list:
    return list(ROWS)


def printed(name: str, t: TripleTensors) -> dict:
    """The row as printed, with the paper's stated epipole e (§7.9) and T14 read literally."""
    return PRINTED[name](t, t.e)


def corrected(name: str, t: TripleTensors) -> dict:
    """The row with the table-consistent epipole ``\\hat e = -e`` (and T14 repaired)."""
    return ROWS[name](t, t.ehat)


# ---------------------------------------------------------------------------------------------------------------
# all image triples at once: the rows compiled to one sparse quadratic map (issue 10 benchmark)
# ---------------------------------------------------------------------------------------------------------------
#
# Every row is a polynomial of degree 2 in the 126 entries of F^(12), F^(13), F^(23), G^(1;23), G^(2;13),
# G^(3;12) and the six epipoles (the inputs of TripleTensors.from_I).  compile_rows() runs the very row functions
# above once over a polynomial ring (flint fmpz_mpoly) in those 126 variables, so the compiled form is the rows'
# own expansion, not a second transcription; evaluate_batch() then evaluates it exactly (Python integers in
# numpy object arrays) for every triple at once: W = X[:, u] * X[:, v] over the distinct monomials, and each
# component is a small integer combination of the columns of W.

#: the 126 input variables, in the order of TripleTensors.from_I: (kind, positions, coordinates of the 4 I indices)
def _input_variables() -> list:
    out = []
    for a, b in ((0, 1), (0, 2), (1, 2)):
        for A in R3:
            for B in R3:
                out.append((("F", a, b, A, B), ((a, (A + 1) % 3), (a, (A + 2) % 3), (b, (B + 1) % 3),
                                                 (b, (B + 2) % 3))))
    for a, b, c in ((0, 1, 2), (1, 0, 2), (2, 0, 1)):
        for A in R3:
            for B in R3:
                for C in R3:
                    out.append((("G", a, b, c, A, B, C), ((a, (A + 1) % 3), (a, (A + 2) % 3), (b, B), (c, C))))
    for a in range(3):
        for b in range(3):
            if a != b:
                for A in R3:
                    out.append((("e", a, b, A), ((b, A), (a, 0), (a, 1), (a, 2))))
    return out


class CompiledRows:
    """The rows as one sparse quadratic map in the 126 input variables.

    ``components``: (row name, free index tuple) of every component that is not the zero polynomial;
    ``zero_components``: the number of components whose expansion is identically 0 (true for every input);
    ``u, v``: the variable indices of the distinct monomials x_u x_v; ``k, coef, starts``: component c is
    ``sum(coef[t] * W[k[t]] for t in starts[c]:starts[c+1])``; it is evaluated as sums of gathered columns of
    ``W`` and of ``c W[:, ks]`` for the monomials ``ks`` that occur with a coefficient ``c != 1``."""

    def __init__(self, names, which):
        import numpy as np
        from flint import fmpz_mpoly_ctx

        self.names, self.which = tuple(names), which
        self.variables = _input_variables()
        ctx = fmpz_mpoly_ctx.get(tuple(f"x{i}" for i in range(len(self.variables))), "lex")
        gens = ctx.gens()
        pos = {key: n for n, (key, _) in enumerate(self.variables)}
        F = {(a, b): [[gens[pos["F", a, b, A, B]] for B in R3] for A in R3] for a, b in ((0, 1), (0, 2), (1, 2))}
        G = {(a, b, c): [[[gens[pos["G", a, b, c, A, B, C]] for C in R3] for B in R3] for A in R3]
             for a, b, c in ((0, 1, 2), (1, 0, 2), (2, 0, 1))}
        e = {(a, b): [gens[pos["e", a, b, A]] for A in R3] for a in range(3) for b in range(3) if a != b}
        t = TripleTensors(F, G, e, gens[0] * 0)
        fn = corrected if which == "corrected" else printed
        mono, self.components, k, coef, starts = {}, [], [], [], []
        self.zero_components = 0
        for name in self.names:
            for free, p in fn(name, t).items():
                if p == 0:
                    self.zero_components += 1
                    continue
                starts.append(len(k))
                self.components.append((name, free))
                for ex, c in zip(p.monoms(), p.coeffs()):
                    vs = [i for i, d in enumerate(ex) for _ in range(d)]
                    if len(vs) != 2:
                        raise ValueError(f"row {name} is not quadratic in the tensors")
                    k.append(mono.setdefault(tuple(vs), len(mono)))
                    coef.append(int(c))
        pairs = list(mono)
        self.u = np.array([p[0] for p in pairs], dtype=np.intp)
        self.v = np.array([p[1] for p in pairs], dtype=np.intp)
        self.k = np.array(k, dtype=np.intp)
        self.coef = np.array(coef, dtype=object)
        self.starts = np.array(starts, dtype=np.intp)
        # evaluation without multiplying by the coefficients: the distinct coefficients c_1..c_r, and each term
        # as a column of [c_1 W | c_2 W | ... | c_r W] (a gather, no arithmetic); c = 1 costs nothing
        scaled = sorted({(c, kk) for kk, c in zip(k, coef) if c != 1})
        self.scaled = {}                      # c -> monomial indices needed with coefficient c
        for c, kk in scaled:
            self.scaled.setdefault(c, []).append(kk)
        col, base = {}, len(pairs)
        for c, ks in self.scaled.items():
            for kk in ks:
                col[c, kk] = base
                base += 1
        self.scaled = {c: np.array(ks, dtype=np.intp) for c, ks in self.scaled.items()}
        self.gather = np.array([kk if c == 1 else col[c, kk] for kk, c in zip(k, coef)], dtype=np.intp)

    @property
    def n_terms(self) -> int:
        return len(self.k)

    def evaluate(self, X):
        """X: object array (n, 126) of ring elements (one row per triple) -> object array (n, components)."""
        import numpy as np

        XT = np.ascontiguousarray(np.asarray(X, dtype=object).T)      # (126, n): each op runs over all triples
        W = XT[self.u] * XT[self.v]
        Ws = np.concatenate([W] + [-W[ks] if c == -1 else W[ks] * c for c, ks in self.scaled.items()], axis=0)
        return np.add.reduceat(Ws[self.gather], self.starts, axis=0).T


_COMPILED: dict = {}


def compile_rows(names=None, which: str = "corrected") -> CompiledRows:
    """The rows ``names`` (all 14 by default) as printed or corrected, compiled once (cached)."""
    if which not in ("corrected", "printed"):
        raise ValueError("which is 'corrected' or 'printed'")
    key = (tuple(names or row_names()), which)
    if key not in _COMPILED:
        _COMPILED[key] = CompiledRows(key[0], which)
    return _COMPILED[key]


def batch_inputs(Ifun, triples):
    """Object array (len(triples), 126): the inputs of TripleTensors.from_I(Ifun, images=tri) for every triple."""
    import numpy as np

    var = _input_variables()
    X = np.empty((len(triples), len(var)), dtype=object)
    for n, tri in enumerate(triples):
        X[n, :] = [Ifun(tuple((tri[p], c) for p, c in ix)) for _, ix in var]
    return X


def batch_inputs_from_minors(minors: dict, triples, n_rows: int | None = None):
    """As :func:`batch_inputs` for ``Ifun`` = the signed 4x4 minor of the stacked integer camera rows (24 I):
    ``minors`` maps sorted global row 4-tuples (row 3 i + A of image i) to their determinant (absent = 0);
    ``n_rows`` = 3m (default: from the triples).  Sorting and the permutation signs are vectorised (numpy
    integers); the values are gathered from object arrays of the minors and of their negatives (no arithmetic)."""
    import numpy as np

    var = _input_variables()
    T = np.asarray(triples, dtype=np.intp).reshape(-1, 3)
    N = n_rows if n_rows is not None else 3 * (int(T.max()) + 1)
    pos = np.array([[p for p, _ in ix] for _, ix in var], dtype=np.intp)        # (126, 4)
    crd = np.array([[c for _, c in ix] for _, ix in var], dtype=np.intp)
    r = 3 * T[:, pos] + crd                                                    # (n, 126, 4) global rows
    inv = np.zeros(r.shape[:2], dtype=np.intp)
    for a in range(4):
        for b in range(a + 1, 4):
            inv += r[..., a] > r[..., b]
    rs = np.sort(r, axis=-1)
    code = ((rs[..., 0] * N + rs[..., 1]) * N + rs[..., 2]) * N + rs[..., 3]
    plus = np.zeros(N ** 4, dtype=object)
    minus = np.zeros(N ** 4, dtype=object)
    for key, v in minors.items():
        c = ((key[0] * N + key[1]) * N + key[2]) * N + key[3]
        plus[c], minus[c] = v, -v
    return np.where(inv % 2 == 0, plus[code], minus[code])


def evaluate_batch(X, names=None, which: str = "corrected"):
    """Residuals of the rows for every triple: object array (n, components) (see :class:`CompiledRows`)."""
    return compile_rows(names, which).evaluate(X)
