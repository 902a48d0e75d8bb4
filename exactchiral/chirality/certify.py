"""Independent checker for answers of the cheiral-inequality solver (:mod:`.cheiral`).

It uses only :class:`fractions.Fraction` and its own determinant and centre code, and rebuilds everything from
the user's instance (cameras and points): it shares no code with the solver or with the geometry layer.

* "yes" (:func:`check_yes`): H is invertible, every A_i H^{-1} is finite, and every H q_k is finite with
  positive depth in every new camera (strict answers), so (A H^{-1}, H Q) is a finite chiral reconstruction.
* "no" (:func:`check_no`): either two sign products sigma_ik sigma_jk != sigma_il sigma_jl (no signing exists,
  Lemma 5), or Motzkin multipliers proving both linear systems T_1 and T_2 of the signed reconstruction
  infeasible (the reduction of Theorem 6 in :mod:`.cheiral`).
"""

from __future__ import annotations

from fractions import Fraction

__all__ = ["check_yes", "check_no"]


def _F(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    s = str(x)
    return Fraction(s)


def _mat(M) -> list:
    return [[_F(x) for x in row] for row in (M.to_strings() if hasattr(M, "to_strings") else M)]


def _det(M: list) -> Fraction:
    M = [row[:] for row in M]
    n, d = len(M), Fraction(1)
    for c in range(n):
        p = next((r for r in range(c, n) if M[r][c] != 0), None)
        if p is None:
            return Fraction(0)
        if p != c:
            M[c], M[p] = M[p], M[c]
            d = -d
        d *= M[c][c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            M[r] = [a - f * b for a, b in zip(M[r], M[c])]
    return d


def _inverse(M: list) -> list:
    n = len(M)
    A = [row[:] + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(M)]
    for c in range(n):
        p = next(r for r in range(c, n) if A[r][c] != 0)
        A[c], A[p] = A[p], A[c]
        piv = A[c][c]
        A[c] = [a / piv for a in A[c]]
        for r in range(n):
            if r != c and A[r][c] != 0:
                f = A[r][c]
                A[r] = [a - f * b for a, b in zip(A[r], A[c])]
    return [row[n:] for row in A]


def _mul(A: list, B: list) -> list:
    return [[sum(a * b for a, b in zip(row, col)) for col in zip(*B)] for row in A]


def _dot(u, v) -> Fraction:
    return sum(a * b for a, b in zip(u, v))


def _ray(A: list) -> list:
    """n_A = det(G) A_{3,.}."""
    d = _det([row[:3] for row in A])
    return [d * x for x in A[2]]


def _center(A: list) -> list:
    """[-G^{-1} t; 1] by Cramer's rule: c_i = (-1)^i det(A without column i), divided by c_4 = det G."""
    c = []
    for i in range(4):
        minor = _det([[row[j] for j in range(4) if j != i] for row in A])
        c.append(minor if (i + 1) % 2 == 0 else -minor)
    return [x / c[3] for x in c]


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def check_yes(cameras, points, H) -> bool:
    """(A H^{-1}, H Q) has finite cameras and every H q_k finite with positive depth in every camera."""
    As = [_mat(A.matrix if hasattr(A, "matrix") else A) for A in cameras]
    qs = [[_F(x) for x in (q.to_strings() if hasattr(q, "to_strings") else q)] for q in points]
    Hm = _mat(H)
    if _det(Hm) == 0:
        return False
    Hinv = _inverse(Hm)
    new_cams = [_mul(A, Hinv) for A in As]
    new_pts = [[_dot(row, q) for row in Hm] for q in qs]
    for A in new_cams:
        if _det([row[:3] for row in A]) == 0:
            return False
    for p in new_pts:
        if p[3] == 0:
            return False
        for A in new_cams:
            if _sign(_dot(_ray(A), p)) * _sign(p[3]) != 1:
                return False
    return True


def _motzkin_ok(strict_rows, nonstrict_rows, cert) -> bool:
    """y_S >= 0, y_B >= 0, y_S != 0, S^T y_S + B^T y_B = 0 (homogeneous Gordan-type certificate)."""
    yS = [_F(x) for x in cert.y_strict.to_strings()]
    yB = [_F(x) for x in cert.y_nonstrict.to_strings()]
    if len(yS) != len(strict_rows) or len(yB) != len(nonstrict_rows) or list(cert.y_equal):
        return False
    if any(v < 0 for v in yS + yB) or all(v == 0 for v in yS):
        return False
    total = [sum(y * r[k] for y, r in zip(yS, strict_rows)) + sum(y * r[k] for y, r in zip(yB, nonstrict_rows))
             for k in range(4)]
    return all(t == 0 for t in total)


def check_no(cameras, points, certificate: dict) -> bool:
    """Re-check a "no chiral H exists" certificate against the instance itself."""
    As = [_mat(A.matrix if hasattr(A, "matrix") else A) for A in cameras]
    qs = [[_F(x) for x in (q.to_strings() if hasattr(q, "to_strings") else q)] for q in points]
    rays = [_ray(A) for A in As]
    sig = [[_sign(_dot(n, q)) for q in qs] for n in rays]
    if any(s == 0 for row in sig for s in row):
        return False  # not a projective reconstruction
    if "unsignable" in certificate:
        i, j, k, l = certificate["unsignable"]
        return sig[i][k] * sig[j][k] != sig[i][l] * sig[j][l]
    signed = [[x * sig[0][k] for x in q] for k, q in enumerate(qs)]
    flips = sorted(k for k in range(len(qs)) if sig[0][k] < 0)
    if sorted(certificate.get("flips", [])) != flips:
        return False
    sigma = [_sign(_dot(n, signed[0])) for n in rays]
    if any(_sign(_dot(n, q)) != s for n, s in zip(rays, sigma) for q in signed):
        return False  # the certificate presumes a signed reconstruction
    cs = [[s * x for x in _center(A)] for A, s in zip(As, sigma)]
    return (_motzkin_ok(cs, signed, certificate["T1"])
            and _motzkin_ok(cs, [[-x for x in q] for q in signed], certificate["T2"]))
