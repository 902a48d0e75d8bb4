"""Independent checker for answers of the cheiral-inequality solver (:mod:`.cheiral`).

It uses only :class:`fractions.Fraction` and its own determinant and centre code, and rebuilds everything from
the user's instance (cameras and points): it shares no code with the solver or with the geometry layer.

* "yes" (:func:`check_yes`): H is invertible, every A_i H^{-1} is finite, and every H q_k is finite with
  positive depth in every new camera (strict answers), so (A H^{-1}, H Q) is a finite chiral reconstruction.
  Nothing is assumed of the given cameras beyond rank 3 (det G_i = 0 is fine: only the new ones must be finite).
* "no" (:func:`check_no`): either two sign products sigma_ik sigma_jk != sigma_il sigma_jl (no signing exists,
  Lemma 5), or Motzkin multipliers proving both linear systems T_1 and T_2 of the signed reconstruction
  infeasible (the reduction of Theorem 6 in :mod:`.cheiral`).  For any rank-3 cameras the signs and rows are
  rebuilt here from w_ik = (A_i q_k)_3 and the Cramer centre c_i (c_i4 = det G_i): sigma_ik = e_i sign(w_ik)
  with e_i = sign(det G_i), or +1 when det G_i = 0, and the strict row of camera i is
  sign(w_ik^s) c_i / |det G_i| (the normalised centre times sigma_i, seed 000's row, for a finite camera), or
  sign(w_ik^s) c_i when det G_i = 0 (q^s the signed points) — the certificate format of :mod:`.reconstruction`.
* signing answers (:func:`check_signed`, :func:`check_unsignable`, the ``signed`` question): the signed points are
  +-q_k and, for every camera, sign(w_ik) = sign((A_i q_k^s)_3) is the same for all k (Definition 6 read for any
  rank-3 camera: e_i sign(w_ik) is constant iff sign(w_ik) is); or four indices (i, j, k, l) with
  sign(w_ik w_jk) != sign(w_il w_jl), a product no choice of representatives changes (Lemma 5).

A camera of rank < 3 (Cramer centre 0) or a point on a principal plane (w_ik = 0) makes the instance no projective
reconstruction: every answer about it is rejected (False).

A certificate of the wrong type (a bool, NaN, a string that is not a number, a ragged or wrongly shaped matrix, a
number of more than :data:`MAX_BITS` bits, a certificate that is not a mapping) raises
:class:`~exactchiral.errors.CertificateFormatError` at once; a well-formed but wrong one is rejected (False).
Floats are read as the binary value they hold (``0.1`` is 3602879701896397/2^55), as everywhere in the package.
"""

from __future__ import annotations

import math
from fractions import Fraction

from ..errors import CertificateFormatError

__all__ = ["check_yes", "check_no", "check_signed", "check_unsignable", "MAX_BITS"]

#: numbers with a numerator or denominator of more bits than this are refused unread (about 78,900 digits)
MAX_BITS = 1 << 18


def _small(n: int) -> int:
    if n.bit_length() > MAX_BITS:
        raise CertificateFormatError(f"a number of more than {MAX_BITS} bits is refused unread")
    return n


def _F(x) -> Fraction:
    """The exact rational ``x`` denotes (int, Fraction, finite float, numeric string, fmpq / sympy Rational,
    numpy scalar), or a :class:`CertificateFormatError`."""
    if isinstance(x, bool) or type(x).__name__ in ("bool_", "bool"):
        raise CertificateFormatError(f"boolean {x!r} is not a number")
    if isinstance(x, Fraction):
        _small(x.numerator)
        _small(x.denominator)
        return x
    if isinstance(x, int):
        return Fraction(_small(x))
    if isinstance(x, float) or (type(x).__module__ == "numpy" and "float" in type(x).__name__):
        x = float(x)
        if not math.isfinite(x):
            raise CertificateFormatError(f"{x!r} is not a finite number")
        return Fraction(x)
    if type(x).__module__ == "numpy" and "int" in type(x).__name__:
        return Fraction(int(x))
    if hasattr(x, "p") and hasattr(x, "q") and not isinstance(x, str):  # flint fmpq, sympy Rational
        return Fraction(_small(int(x.p)), _small(int(x.q)))
    if type(x).__module__.startswith("flint") and hasattr(x, "__int__") and not hasattr(x, "nrows"):  # fmpz
        return Fraction(_small(int(x)))
    if isinstance(x, str):
        if len(x) > MAX_BITS // 3:
            raise CertificateFormatError(f"a string of {len(x)} characters is refused unread")
        try:
            t = x.strip().lower()
            if "x" in t or ("e" in t and abs(int(t.split("e", 1)[1])) > 10_000):
                raise ValueError  # hexadecimal, or an exponent that would build an astronomically large integer
            return _F(Fraction(t))
        except (ValueError, ZeroDivisionError):
            raise CertificateFormatError(f"string {x!r} is not a rational number ('3', '-2/7', '0.125')") from None
    raise CertificateFormatError(f"{x!r} of type {type(x).__name__} is not a number")


def _seq(v, what: str) -> list:
    if isinstance(v, (str, bytes, dict, set, frozenset, int, float, Fraction)) or v is None \
            or (hasattr(v, "p") and hasattr(v, "q")):
        raise CertificateFormatError(f"{what} must be a sequence, got {type(v).__name__}")
    if hasattr(v, "to_strings"):
        v = v.to_strings()
    elif hasattr(v, "tolist"):
        v = v.tolist()
    try:
        return list(v)
    except TypeError:
        raise CertificateFormatError(f"{what} must be a sequence, got {type(v).__name__}") from None


def _vec(v, what: str) -> list:
    items = _seq(v, what)
    if any(isinstance(x, (list, tuple)) for x in items):
        raise CertificateFormatError(f"{what} is nested: expected a flat list of numbers")
    return [_F(x) for x in items]


def _mat(M, what: str = "matrix", shape: tuple | None = None) -> list:
    rows = [_vec(r, f"{what} row {i}") for i, r in enumerate(_seq(M, what))]
    if rows and any(len(r) != len(rows[0]) for r in rows):
        raise CertificateFormatError(f"{what} is ragged")
    if shape is not None and (len(rows), len(rows[0]) if rows else 0) != shape:
        raise CertificateFormatError(f"{what} must be {shape[0]}x{shape[1]}")
    return rows


def _cameras(cameras) -> list:
    return [_mat(A.matrix if hasattr(A, "matrix") else A, f"camera {i + 1}", (3, 4)) for i, A in enumerate(cameras)]


def _points(points) -> list:
    out = []
    for k, q in enumerate(points):
        v = _vec(q, f"point {k + 1}")
        if len(v) != 4:
            raise CertificateFormatError(f"point {k + 1} must have 4 coordinates")
        out.append(v)
    return out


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


def _cramer(A: list) -> list:
    """The Cramer centre: c_i = (-1)^i det(A without column i) (i = 1..4), so c_4 = det G."""
    c = []
    for i in range(4):
        minor = _det([[row[j] for j in range(4) if j != i] for row in A])
        c.append(minor if (i + 1) % 2 == 0 else -minor)
    return c


def _orientation(A: list) -> int:
    """e = sign(det G), or +1 when det G = 0."""
    return _sign(_det([row[:3] for row in A])) or 1


def _row_centre(A: list) -> list:
    """c / |det G| ([-G^{-1} t; 1] up to the sign of det G), or the Cramer centre c itself when det G = 0."""
    c = _cramer(A)
    return [x / abs(c[3]) for x in c] if c[3] != 0 else c


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def check_yes(cameras, points, H) -> bool:
    """(A H^{-1}, H Q) has finite cameras and every H q_k finite with positive depth in every camera."""
    As, qs = _cameras(cameras), _points(points)
    Hm = _mat(H, "H", (4, 4))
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


def _field(cert, name: str):
    if isinstance(cert, dict):
        if name not in cert:
            raise CertificateFormatError(f"the Motzkin certificate has no {name!r}")
        return cert[name]
    if not hasattr(cert, name):
        raise CertificateFormatError(f"a Motzkin certificate (y_strict, y_nonstrict, y_equal) is expected, got "
                                     f"{type(cert).__name__}")
    return getattr(cert, name)


def _motzkin_ok(strict_rows, nonstrict_rows, cert) -> bool:
    """y_S >= 0, y_B >= 0, y_S != 0, S^T y_S + B^T y_B = 0 (homogeneous Gordan-type certificate)."""
    yS = _vec(_field(cert, "y_strict"), "y_strict")
    yB = _vec(_field(cert, "y_nonstrict"), "y_nonstrict")
    yC = _vec(_field(cert, "y_equal"), "y_equal")
    if len(yS) != len(strict_rows) or len(yB) != len(nonstrict_rows) or yC:
        return False
    if any(v < 0 for v in yS + yB) or all(v == 0 for v in yS):
        return False
    total = [sum(y * r[k] for y, r in zip(yS, strict_rows)) + sum(y * r[k] for y, r in zip(yB, nonstrict_rows))
             for k in range(4)]
    return all(t == 0 for t in total)


def _indices(t, what: str, length: int | None = None) -> list:
    items = _seq(t, what)
    if any(isinstance(i, bool) or not isinstance(i, int) for i in items):
        raise CertificateFormatError(f"{what} must list integer indices, got {t!r}")
    if length is not None and len(items) != length:
        raise CertificateFormatError(f"{what} must have {length} indices, got {len(items)}")
    return items


def _is_reconstruction(As: list, qs: list) -> bool:
    """Every camera of rank 3 (a nonzero Cramer centre) and no point on a principal plane (w_ik != 0)."""
    return (all(any(x != 0 for x in _cramer(A)) for A in As)
            and all(_dot(A[2], q) != 0 for A in As for q in qs))


def check_signed(cameras, points, signed_points) -> bool:
    """A "yes, signable" answer: ``signed_points`` are +-q_k (k-th of the instance's points), and for every camera
    sign((A_i q_k^s)_3) is the same for all k (Definition 6 for any rank-3 camera)."""
    As, qs = _cameras(cameras), _points(points)
    ss = _points(signed_points)
    if not _is_reconstruction(As, qs) or len(ss) != len(qs):
        return False
    if any(s != q and s != [-x for x in q] for s, q in zip(ss, qs)):
        return False
    return all(len({_sign(_dot(A[2], s)) for s in ss}) == 1 for A in As)


def check_unsignable(cameras, points, ijkl) -> bool:
    """A "no signing exists" answer: (i, j, k, l) with sign(w_ik w_jk) != sign(w_il w_jl) (Lemma 5; each point
    appears twice, so the representatives do not matter, nor do the camera orientations)."""
    As, qs = _cameras(cameras), _points(points)
    i, j, k, l = _indices(ijkl, "the signing certificate", 4)
    if not _is_reconstruction(As, qs):
        return False
    if not (0 <= i < len(As) and 0 <= j < len(As) and 0 <= k < len(qs) and 0 <= l < len(qs)):
        return False  # indices of another instance
    w = [[_sign(_dot(A[2], q)) for q in qs] for A in As]
    return w[i][k] * w[j][k] != w[i][l] * w[j][l]


def check_no(cameras, points, certificate: dict) -> bool:
    """Re-check a "no chiral H exists" certificate against the instance itself."""
    As, qs = _cameras(cameras), _points(points)
    if not isinstance(certificate, dict):
        raise CertificateFormatError(f"a 'no' certificate is a mapping, got {type(certificate).__name__}")
    if not _is_reconstruction(As, qs):
        return False  # a rank-2 camera would give a zero strict row (a trivial Motzkin certificate)
    # sigma_ik = e_i sign((A_i q_k)_3): sign(n_i^T q_k) for a finite camera (n_i = det G_i A_3), any rank-3 camera
    rows3 = [A[2] for A in As]
    orient = [_orientation(A) for A in As]
    sig = [[e * _sign(_dot(r, q)) for q in qs] for r, e in zip(rows3, orient)]
    if any(s == 0 for row in sig for s in row):
        return False  # not a projective reconstruction (a point on a principal plane)
    if "unsignable" in certificate:
        i, j, k, l = _indices(certificate["unsignable"], "unsignable", 4)
        m, n = len(As), len(qs)
        if not (0 <= i < m and 0 <= j < m and 0 <= k < n and 0 <= l < n):
            return False  # indices of another instance
        return sig[i][k] * sig[j][k] != sig[i][l] * sig[j][l]
    if not {"T1", "T2"} <= set(certificate):
        raise CertificateFormatError("a 'no' certificate has 'unsignable', or 'flips', 'T1' and 'T2'")
    signed = [[x * sig[0][k] for x in q] for k, q in enumerate(qs)]
    flips = sorted(k for k in range(len(qs)) if sig[0][k] < 0)
    if sorted(_indices(certificate.get("flips", []), "flips")) != flips:
        return False
    wsig = [_sign(_dot(r, signed[0])) for r in rows3]
    if any(_sign(_dot(r, q)) != s for r, s in zip(rows3, wsig) for q in signed):
        return False  # the certificate presumes a signed reconstruction
    cs = [[s * x for x in _row_centre(A)] for A, s in zip(As, wsig)]
    return (_motzkin_ok(cs, signed, certificate["T1"])
            and _motzkin_ok(cs, [[-x for x in q] for q in signed], certificate["T2"]))
