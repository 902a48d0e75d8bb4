"""Focal lengths of two pinhole cameras from F (seed 002 §6:5, (6.10)-(6.14)), exactly, with the failure cases.

Cameras K = [[k, 0, p_u], [0, k, p_v], [0, 0, 1]] and K' likewise (zero skew, square pixels, known principal
points p, p'); F in the Hartley-Mundy convention ``u'^T F u = 0``.  The algorithm of §6:5.3, over Q:

1. translate the principal points to the origin: ``F_0 = T'^T F T`` with T = [[1, 0, p_u], [0, 1, p_v], [0, 0, 1]];
2. epipoles e (F_0 e = 0) and e' (F_0^T e' = 0);
3. the report rotates each image so that its epipole lies on the u-axis; a rotation is irrational in general, so
   the rational similarity ``S = [[e_1, e_2, 0], [-e_2, e_1, 0], [0, 0, 1]]`` (= rho times a rotation about the
   origin, rho^2 = e_1^2 + e_2^2) is used instead: it sends e to (rho^2, 0, e_3) and multiplies the focal length by
   rho (``S diag(k, k, 1) = diag(rho k, rho k, 1) R``), which is divided out at the end;
4. the decomposition (6.10) ``F_n = diag(e'_3, 1, -e'_1) [[a, b, a], [c, d, c], [a, b, a]] diag(e_3, 1, -e_1)`` of
   ``F_n = S'^{-T} F_0 S^{-1}``: ``a = F_33 / (e_1 e'_1)``, ``b = -F_32 / e'_1``, ``c = -F_23 / e_1``, ``d = F_22``
   (1-based), and the product is re-checked entry by entry;
5. (6.13) ``k^2 = -a c e_1^2 / (a c e_3^2 + b d)`` and (6.14) ``k'^2 = -a b e'_1^2 / (a b e'_3^2 + c d)``.

Failure cases (§6:5.4), reported in ``degenerate`` with the reason: an epipole at the principal point (one camera
on the other's principal ray: step 3 impossible); the principal rays meet (F_0 has (3,3) entry 0, so a = 0, and
for consistent data d = 0: (6.13) is 0/0, k and k' are not determined, only related); b = c = 0 (the other
critical configuration: 0/0 again); k^2 or k'^2 <= 0 or infinite (no solution: F does not come from two cameras
with the assumed calibration).

Evaluation: :func:`focal_lengths` runs steps 2-5 in closed form (:func:`closed_form_6_13`: a, b, c, d and
(6.13)-(6.14) as polynomials in the entries of the centred F and its epipoles) on Python ints, with the failure
cases decided on the same quantities; :func:`focal_lengths_stepwise` forms the products with S, S' and re-checks
(6.10) as printed, and is the reference the tests compare it with.

Independent checks: :func:`focal_lengths_by_kruppa` solves the classical Kruppa equations
``F (x I~ + p p^T) F^T = lambda [e']_x (y I~ + p' p'^T) [e']_x^T`` (I~ = diag(1, 1, 0); the DIACs are
``K K^T = k^2 I~ + p p^T``) as a linear system in (x, lambda, lambda y): its unique solution (x, y) = (k^2, k'^2)
never uses (6.10)-(6.14); and the Kruppa equations (6.2) in the report's form hold with the recovered K, K'
(:func:`kruppa_confirms`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd, lcm

from flint import fmpq, fmpz

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, as_vector
from ..tensors import skew
from .absolute_conic import rational_sqrt
from .kruppa import kruppa_holds

__all__ = ["FocalLengths", "translation", "centred_fundamental", "normalising_similarity", "form_6_10",
           "product_6_10", "closed_form_6_13", "focal_lengths", "focal_lengths_stepwise", "focal_lengths_by_kruppa", "kruppa_confirms", "sqrt_interval",
           "pinhole_diac", "meeting_relation", "I_TILDE"]

I_TILDE = Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 0]])
_ZERO = fmpq(0)


def _point(p, what: str) -> Vector:
    if isinstance(p, tuple) and len(p) == 2 and all(isinstance(x, int) and not isinstance(x, bool) for x in p):
        return Vector._raw((fmpq(p[0]), fmpq(p[1]), fmpq(1)))
    p = as_vector(p)
    if len(p) == 2:
        p = Vector(list(p) + [1])
    if len(p) != 3 or p[2] == 0:
        raise InputError(f"{what}: a principal point is a finite image point (x, y) or (x, y, w) with w != 0")
    return p / p[2]


def translation(p) -> Matrix:
    """T = [[1, 0, p_u], [0, 1, p_v], [0, 0, 1]]: pixel coordinates u = T u_0 of centred coordinates u_0."""
    p = _point(p, "principal point")
    return Matrix([[1, 0, p[0]], [0, 1, p[1]], [0, 0, 1]])


def centred_fundamental(F, p1=None, p2=None) -> Matrix:
    """F_0 = T'^T F T: the fundamental matrix in coordinates centred at the principal points (step 1)."""
    F = as_matrix(F, (3, 3))
    T = translation(p1 if p1 is not None else (0, 0))
    T2 = translation(p2 if p2 is not None else (0, 0))
    return T2.T @ F @ T


def normalising_similarity(e) -> Matrix:
    """S = [[e_1, e_2, 0], [-e_2, e_1, 0], [0, 0, 1]]: S e = (e_1^2 + e_2^2, 0, e_3) (step 3, rational)."""
    e = as_vector(e)
    return Matrix([[e[0], e[1], 0], [-e[1], e[0], 0], [0, 0, 1]])


def product_6_10(a, b, c, d, e, e2) -> Matrix:
    """The right side of (6.10) for epipoles e = (e_1, 0, e_3), e' = (e'_1, 0, e'_3)."""
    L = Matrix([[e2[2], 0, 0], [0, 1, 0], [0, 0, -e2[0]]])
    R = Matrix([[e[2], 0, 0], [0, 1, 0], [0, 0, -e[0]]])
    return L @ Matrix([[a, b, a], [c, d, c], [a, b, a]]) @ R


def form_6_10(Fn, e, e2) -> tuple:
    """(a, b, c, d) of (6.10) for F_n (a Matrix or nested lists) with epipoles e = (e_1, 0, e_3),
    e' = (e'_1, 0, e'_3), e_1 e'_1 != 0."""
    g = (lambda i, j: Fn[i, j]) if isinstance(Fn, Matrix) else (lambda i, j: Fn[i][j])
    a = g(2, 2) / (e[0] * e2[0])
    b = -g(2, 1) / e2[0]
    c = -g(1, 2) / e[0]
    d = g(1, 1)
    return a, b, c, d


@dataclass
class FocalLengths:
    """Result of :func:`focal_lengths`.  ``f1_squared`` = k^2 and ``f2_squared`` = k'^2 (exact rationals, None
    when not determined); ``degenerate``: None or the reason; ``abcd``: (a, b, c, d) of (6.10); ``epipoles``
    (centred, normalised); ``rho_squared``: (rho^2, rho'^2) of the similarities; ``raw``: the values of (6.13),
    (6.14) before dividing by rho^2 (None when 0/0)."""

    f1_squared: fmpq | None
    f2_squared: fmpq | None
    degenerate: str | None
    abcd: tuple | None = None
    epipoles: tuple | None = None
    rho_squared: tuple | None = None
    raw: tuple | None = None
    notes: list = field(default_factory=list)


def _ratio(num, den):
    """num / den, 'inf' for x / 0 with x != 0, None for 0 / 0."""
    if den == 0:
        return None if num == 0 else "inf"
    return num / den


def _mul3(A, B):
    return [[A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] for j in range(3)] for i in range(3)]


def _cross_rows(rows):
    for i, j in ((0, 1), (0, 2), (1, 2)):
        a, b = rows[i], rows[j]
        yield [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _null_of_rank2(rows):
    """A nonzero null vector of a rank-2 3x3 matrix (rows as lists): the cross product of two independent rows."""
    for v in _cross_rows(rows):
        if any(x != 0 for x in v):
            return v
    raise InputError("F has rank < 2")


def _similarity_adjugate(e, transpose: bool):
    """adj(S) = rho^2 S^{-1} (or its transpose) for S = [[e1, e2, 0], [-e2, e1, 0], [0, 0, 1]]."""
    adj = [[e[0], -e[1], 0], [e[1], e[0], 0], [0, 0, e[0] * e[0] + e[1] * e[1]]]
    return [list(r) for r in zip(*adj)] if transpose else adj


def _primitive(v):
    """An integer vector divided by the gcd of its entries (the same projective point, same sign)."""
    from math import gcd

    g = gcd(*v) or 1
    return [x // g for x in v]


def _integer_point(p, what: str):
    """(u, v, w) integers with w > 0 and p = (u / w, v / w) (p None: the origin)."""
    if p is None:
        return 0, 0, 1
    if type(p) is tuple and len(p) == 2 and type(p[0]) is int and type(p[1]) is int:
        return p[0], p[1], 1
    q = _point(p, what)
    w = lcm(int(q[0].q), int(q[1].q))
    return int(q[0].p) * (w // int(q[0].q)), int(q[1].p) * (w // int(q[1].q)), w


def _verdict(abcd, raw) -> tuple:
    """(reasons, notes, usable) for (a, b, c, d) of (6.10) and the raw values (k_n^2, k_n'^2) of (6.13)-(6.14)
    (an fmpq, None for 0/0, "inf" for x/0): the failure cases of §6:5.4 (module docstring); ``usable[i]`` says
    whether raw[i] is a focal length squared (finite, positive, not a critical configuration)."""
    a, b, c, d = abcd
    reasons, notes, usable = [], [], [False, False]
    if a == 0 and d == 0:
        reasons.append("the principal rays meet (F_33 = 0 in centred coordinates, so a = 0, and d = 0): k and k' "
                       "are not determined by F, only related by b^2 (e'_1^2/k'^2 + e'_3^2) = c^2 (e_1^2/k^2 + e_3^2) "
                       "(§6:5.4)")
    elif b == 0 and c == 0:
        reasons.append("b = c = 0 (§6:5.4 'Other configurations'): mu = 0 for every k, so k and k' are not "
                       "determined by F")
    else:
        for slot, (val, name) in enumerate(zip(raw, ("k^2 (6.13)", "k'^2 (6.14)"))):
            if val is None:
                reasons.append(f"{name} is 0/0: not determined by F")
            elif val == "inf":
                reasons.append(f"{name} is infinite (zero denominator): no finite focal length fits F")
            elif val <= 0:
                reasons.append(f"{name} = {val} <= 0: no solution, F does not come from two cameras with zero "
                               "skew, square pixels and these principal points (inconsistent data, §6:5.4)")
            else:
                usable[slot] = True
        if a == 0:
            notes.append("the principal rays meet (a = 0) but d != 0: the data are inconsistent")
    return reasons, notes, usable


def _epipole_ints(r0, r1, r2):
    """The primitive null vector of the rank-2 integer matrix with rows r0, r1, r2: the first nonzero cross product
    of rows (0, 1), (0, 2), (1, 2), divided by the gcd of its entries (same order and sign as
    :func:`_null_of_rank2`); None when every cross product vanishes (rank < 2)."""
    for a, b in ((r0, r1), (r0, r2), (r1, r2)):
        x, y, z = a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
        if x or y or z:
            g = gcd(x, y, z)
            return (x // g, y // g, z // g) if g != 1 else (x, y, z)
    return None


def closed_form_6_13(m, e, e2) -> tuple:
    """(a, b, c, d, rho^2, rho'^2, n, n_d, n', n'_d): (6.10)-(6.14) in closed form, k^2 = n / n_d, k'^2 = n' / n'_d.

    ``m`` = F_0 (9 entries, row-major, 0-based m_ij), ``e`` = (e_1, e_2, e_3) and ``e2`` = e' its epipoles
    (F_0 e = 0, F_0^T e' = 0), entries of any commutative ring (Python ints in :func:`focal_lengths`, sympy symbols
    in the tests).  With S, S' the rational similarities of step 3 (rho^2 = e_1^2 + e_2^2, rho'^2 likewise), the
    entries of F_n = S'^{-T} F_0 S^{-1} that (6.10) reads off give

        a = m_22,   b = e_2 m_20 - e_1 m_21,   c = e'_2 m_02 - e'_1 m_12,
        d = (-e'_2, e'_1) [[m_00, m_01], [m_10, m_11]] (-e_2, e_1)^T,

    and (6.13)-(6.14) divided by rho^2 (k_n = rho k) are k^2 = -a c rho^2 / (a c e_3^2 + b d) and
    k'^2 = -a b rho'^2 / (a b e'_3^2 + c d)."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    e0, e1, e3 = e
    d0, d1, d3 = e2
    b = e1 * m20 - e0 * m21
    c = d1 * m02 - d0 * m12
    d = d1 * (e1 * m00 - e0 * m01) - d0 * (e1 * m10 - e0 * m11)
    rho2, rho22 = e0 * e0 + e1 * e1, d0 * d0 + d1 * d1
    ac, ab = m22 * c, m22 * b
    return m22, b, c, d, rho2, rho22, -ac * rho2, ac * e3 * e3 + b * d, -ab * rho22, ab * d3 * d3 + c * d


def _times_translation(f: tuple, p, what: str) -> tuple:
    """M T for M given by its 9 entries (row-major ints) and T = [[w, 0, u], [0, w, v], [0, 0, w]], p = (u / w, v / w)
    (the translation of step 1 times w > 0)."""
    u, v, w = _integer_point(p, what)
    f00, f01, f02, f10, f11, f12, f20, f21, f22 = f
    if w == 1:
        return f00, f01, u * f00 + v * f01 + f02, f10, f11, u * f10 + v * f11 + f12, f20, f21, u * f20 + v * f21 + f22
    return (w * f00, w * f01, u * f00 + v * f01 + w * f02, w * f10, w * f11, u * f10 + v * f11 + w * f12,
            w * f20, w * f21, u * f20 + v * f21 + w * f22)


def _transpose(f: tuple) -> tuple:
    """The transpose of a 3 x 3 matrix given by its 9 entries, row-major."""
    return f[0], f[3], f[6], f[1], f[4], f[7], f[2], f[5], f[8]


def focal_lengths(F, p1=None, p2=None) -> FocalLengths:
    """k^2 and k'^2 from F by (6.10)-(6.14) (module docstring); principal points default to the image origins.

    The steps of §6:5.3 in closed form (:func:`closed_form_6_13`; the products with the similarities are never
    formed), evaluated in Python ints on F_0 scaled to primitive integers, one fmpq per result.  The same answers,
    fields and failure cases as :func:`focal_lengths_stepwise`, which forms the products and re-checks (6.10)
    (tests/test_calibration_focal_fast.py checks the closed form against the steps symbolically, and the two
    functions against each other on random, near-critical and critical F)."""
    if type(F) is Matrix and F._m.nrows() == 3 and F._m.ncols() == 3:
        N = F._m.numer_denom()[0]
    else:
        N = as_matrix(F, (3, 3))._m.numer_denom()[0]
    # F_0 ~ T'^T F T (step 1) as primitive Python ints: (F T)^T T' = F_0^T, a positive factor of the true one
    m_t = _times_translation(_transpose(_times_translation(tuple(map(int, N.entries())), p1, "principal point 1")),
                             p2, "principal point 2")
    g = gcd(*m_t)
    if g > 1:
        m_t = tuple(x // g for x in m_t)
    m = _transpose(m_t)
    e = _epipole_ints(m[0:3], m[3:6], m[6:9])
    if e is None or m[6] * e[0] + m[7] * e[1] + m[8] * e[2] != 0:
        F = F if isinstance(F, Matrix) else as_matrix(F, (3, 3))
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    e2 = _epipole_ints(m_t[0:3], m_t[3:6], m_t[6:9])
    if (e[0] == 0 and e[1] == 0) or (e2[0] == 0 and e2[1] == 0):
        name = "first" if e[0] == 0 and e[1] == 0 else "second"
        return FocalLengths(None, None, f"the epipole in the {name} image is at its principal point: one camera "
                                        "lies on the principal ray of the other (§6:5.2 assumes it does not)",
                            epipoles=(Vector._raw(tuple(fmpq(x) for x in e)), Vector._raw(tuple(fmpq(x) for x in e2))))
    a, b, c, d, rho2, rho22, n1, m1, n2, m2 = closed_form_6_13(m, e, e2)
    f1, k_raw = _quotients(n1, m1, rho2)         # (6.13): k^2 and k_n^2 = rho^2 k^2
    f2, k2_raw = _quotients(n2, m2, rho22)       # (6.14): k'^2 and k_n'^2
    if a and (b or c) and type(k_raw) is fmpq and type(k2_raw) is fmpq and k_raw > 0 and k2_raw > 0:
        reasons, notes, usable = (), [], (True, True)     # the generic case: what _verdict returns for it
    else:
        reasons, notes, usable = _verdict((a, b, c, d), (k_raw, k2_raw))
    q_rho2, q_rho22 = fmpq(rho2), fmpq(rho22)
    return FocalLengths(f1 if usable[0] else None, f2 if usable[1] else None,
                        "; ".join(reasons) if reasons else None, (fmpq(a), fmpq(b), fmpq(c), fmpq(d)),
                        (Vector._raw((q_rho2, _ZERO, fmpq(e[2]))), Vector._raw((q_rho22, _ZERO, fmpq(e2[2])))),
                        (q_rho2, q_rho22), (k_raw, k2_raw), notes)


def _quotients(n: int, m: int, rho2: int) -> tuple:
    """(n / m, rho2 n / m) as fmpq, reduced in Python ints first (building an fmpz from a Python int of more than
    64 bits is the slow step, and the reduced answers are small); (None, None) for 0/0, ("inf", "inf") for x/0."""
    if not m:
        r = None if n == 0 else "inf"
        return r, r
    g = gcd(n, m)
    if m < 0:
        g = -g
    n, m = n // g, m // g
    h = gcd(rho2, m)
    return fmpq(n, m), fmpq(n * (rho2 // h), m // h)


def focal_lengths_stepwise(F, p1=None, p2=None) -> FocalLengths:
    """k^2 and k'^2 from F by the steps of §6:5.3 as printed (module docstring): the products with the similarities
    S, S', the decomposition (6.10) re-checked entry by entry, then (6.13)-(6.14).  The same answers as
    :func:`focal_lengths` (tests/test_calibration_focal_fast.py compares them); kept as its step-by-step reference."""
    F = F if isinstance(F, Matrix) and F.shape == (3, 3) else as_matrix(F, (3, 3))
    f = [int(x) for x in F.flint.numer_denom()[0].entries()]
    g = gcd(*f) or 1
    M = [[x // g for x in f[i:i + 3]] for i in (0, 3, 6)]  # F times a positive factor, primitive Python ints
    det = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
           + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    if det != 0 or all(x == 0 for v in _cross_rows(M) for x in v):
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    # F_0 ~ T'^T F T (step 1), with T = [[w, 0, u], [0, w, v], [0, 0, w]] for p = (u / w, v / w): a positive factor
    (u1, v1, w1), (u2, v2, w2) = _integer_point(p1, "principal point 1"), _integer_point(p2, "principal point 2")
    M = [[w1 * r[0], w1 * r[1], u1 * r[0] + v1 * r[1] + w1 * r[2]] for r in M]
    M = [[w2 * x for x in M[0]], [w2 * x for x in M[1]], [u2 * M[0][k] + v2 * M[1][k] + w2 * M[2][k] for k in range(3)]]
    g = gcd(*(x for r in M for x in r)) or 1
    M = [[x // g for x in r] for r in M]
    e = _primitive(_null_of_rank2(M))
    e2 = _primitive(_null_of_rank2([list(c) for c in zip(*M)]))
    ev, e2v = Vector._raw(tuple(fmpq(x) for x in e)), Vector._raw(tuple(fmpq(x) for x in e2))
    # the integer core runs on Python ints (faster than fmpz for numbers of this size)
    for v, name in ((e, "first"), (e2, "second")):
        if v[0] == 0 and v[1] == 0:
            return FocalLengths(None, None, f"the epipole in the {name} image is at its principal point: one camera "
                                            "lies on the principal ray of the other (§6:5.2 assumes it does not)",
                                epipoles=(ev, e2v))
    # F_n ~ adj(S')^T F_0 adj(S) (S^{-1} = adj(S) / rho^2; the factor rho^2 rho'^2 > 0 does not change k^2)
    Fn = _mul3(_mul3(_similarity_adjugate(e2, True), M), _similarity_adjugate(e, False))
    en = [e[0] * e[0] + e[1] * e[1], 0, e[2]]
    en2 = [e2[0] * e2[0] + e2[1] * e2[1], 0, e2[2]]
    E = en[0] * en2[0]
    # (6.10) times e_1 e'_1: F_ij e_1 e'_1 = L_i R_j m_ij with m = (a, b, c, d) e_1 e'_1, checked in integers
    m = {"a": Fn[2][2], "b": -Fn[2][1] * en[0], "c": -Fn[1][2] * en2[0], "d": Fn[1][1] * E}
    mid = (("a", "b", "a"), ("c", "d", "c"), ("a", "b", "a"))
    L, R = (en2[2], 1, -en2[0]), (en[2], 1, -en[0])
    if any(L[i] * m[mid[i][j]] * R[j] != Fn[i][j] * E for i in range(3) for j in range(3)):
        raise AssertionError("(6.10) does not reproduce F_n")
    a, b, c, d = (fmpq(m[k], E) for k in "abcd")
    en, en2 = [fmpq(x) for x in en], [fmpq(x) for x in en2]
    rho2, rho22 = en[0], en2[0]
    k_raw = _ratio(-a * c * en[0] ** 2, a * c * en[2] ** 2 + b * d)
    k2_raw = _ratio(-a * b * en2[0] ** 2, a * b * en2[2] ** 2 + c * d)
    out = FocalLengths(None, None, None, (a, b, c, d), (Vector._raw(tuple(en)), Vector._raw(tuple(en2))),
                       (rho2, rho22), (k_raw, k2_raw))
    reasons, out.notes, usable = _verdict((a, b, c, d), (k_raw, k2_raw))
    out.f1_squared = k_raw / rho2 if usable[0] else None
    out.f2_squared = k2_raw / rho22 if usable[1] else None
    out.degenerate = "; ".join(reasons) if reasons else None
    return out


def pinhole_diac(k_sq, p=None) -> Matrix:
    """K K^T = k^2 I~ + p p^T for K = [[k, 0, p_u], [0, k, p_v], [0, 0, 1]] (p defaults to the origin)."""
    pp = _point(p if p is not None else (0, 0), "principal point")
    return I_TILDE * k_sq + pp.column() @ pp.row()


def focal_lengths_by_kruppa(F, p1=None, p2=None) -> tuple | None:
    """(k^2, k'^2) from the classical Kruppa equations, linear in (x, lambda, mu = lambda y) (module docstring),
    or None when their solution is not unique (the critical configurations) or the system is inconsistent.
    Never uses (6.10)-(6.14)."""
    F = as_matrix(F, (3, 3))
    q1 = _point(p1 if p1 is not None else (0, 0), "principal point 1")
    q2 = _point(p2 if p2 is not None else (0, 0), "principal point 2")
    S = skew(F.T.nullspace()[0])
    cols = [F @ I_TILDE @ F.T, -(S @ q2.column() @ q2.row() @ S.T), -(S @ I_TILDE @ S.T)]
    rhs = -(F @ q1.column() @ q1.row() @ F.T)
    idx = [(i, j) for i in range(3) for j in range(i, 3)]
    A = Matrix([[M[i, j] for M in cols] for i, j in idx])
    bvec = Vector([rhs[i, j] for i, j in idx])
    if A.rank() != 3:
        return None
    aug = Matrix([list(A.row(k)) + [bvec[k]] for k in range(len(idx))])
    if aug.rank() != 3:
        return None
    sol = (A.T @ A).solve(A.T @ bvec)
    x, lam, mu = sol
    if lam == 0:
        return None
    return x, mu / lam


def kruppa_confirms(F, f1_sq, f2_sq, p1=None, p2=None) -> bool:
    """The Kruppa equations (6.2) (report's form, exact rational factorisation) and their classical form hold for
    the DIACs of the recovered K, K'."""
    from .kruppa import classical_kruppa_holds

    C1, C2 = pinhole_diac(f1_sq, p1), pinhole_diac(f2_sq, p2)
    return kruppa_holds(F, C1, C2) and classical_kruppa_holds(F, C1, C2)


def meeting_relation(res: FocalLengths, k_sq, k2_sq) -> fmpq:
    """b^2 (e'_1^2 / k_n'^2 + e'_3^2) - c^2 (e_1^2 / k_n^2 + e_3^2) in the normalised coordinates of ``res`` for
    candidate (k^2, k'^2) (k_n^2 = rho^2 k^2): the relation of §6:5.4 that the focal lengths still satisfy when the
    principal rays meet (the printed b^2 (1 + k'^{-2}) = c^2 (1 + k^{-2}) is its case e = e' = (1, 0, 1))."""
    a, b, c, d = res.abcd
    e, e2 = res.epipoles
    kn, kn2 = k_sq * res.rho_squared[0], k2_sq * res.rho_squared[1]
    return b * b * (e2[0] ** 2 / kn2 + e2[2] ** 2) - c * c * (e[0] ** 2 / kn + e[2] ** 2)


def sqrt_interval(q, bits: int = 40) -> list:
    """[lo, hi], rationals with lo <= sqrt(q) <= hi and hi - lo <= 2^-bits (lo = hi when sqrt(q) is rational),
    for q > 0: an isolating interval of the positive square root."""
    q = fmpq(q) if not isinstance(q, fmpq) else q
    if q <= 0:
        raise ValueError("sqrt_interval needs q > 0")
    r = rational_sqrt(q)
    if r is not None:
        return [r, r]
    scale = fmpz(4) ** bits
    n = (fmpz(q.p) * scale) // fmpz(q.q)
    s = n.isqrt()
    den = fmpz(2) ** bits
    return [fmpq(s, den), fmpq(s + 1, den)]
