"""The certified argmin of optimal triangulation (seed 002 §2:4.3) for many float64 correspondences: a float64
filter with a rigorous error bound, exact (:func:`.triangulation.optimal_correction`) only where the bound
cannot decide -- in the style of filtered predicates (Shewchuk; CGAL).

The correspondences are float64 arrays read *exactly*; F is read exactly and its pencil (:mod:`.triangulation`,
the same parameterisation) is computed over Q once.  Then, vectorised over the correspondences:

1. **Interval arithmetic with outward rounding.**  Every quantity is a pair of float64 arrays (lo, hi); each
   operation is done in round-to-nearest (error <= 1/2 ulp, gradual underflow included) and widened by at least
   one ulp on each side (Rump's successor and predecessor, :data:`PHI`), so the exact value always lies inside.  Elementwise numpy operations only
   (no BLAS, no fused multiply-add).  The coefficients of N_k, D_k and of the critical sextic g are enclosed.
2. **Known factors.**  The pencil alone fixes the formal degree of g (6; 5 when the line at t = oo of one image
   is the line at infinity, i.e. D_k is constant; 1 when both are) and the finite poles (t where a line of the
   pair is the line at infinity: rational double roots of D_k, point-independent), each a simple root of g; the
   vanishing top coefficients are dropped and g is divided by (t - t0) for each pole, exactly in interval form.
   What remains, q of degree d, has the genuine critical points as its real roots.
3. **Rigorous root inclusion (Smith's theorem).**  Approximate roots z_1..z_d of the midpoint of q come from
   batched companion-matrix eigenvalues, with one Newton step; near-real ones are put on the real axis.  For
   every polynomial q of the coefficient box, all roots lie in the union of the discs |z - z_i| <= d |q(z_i)| /
   (|a_d| prod_{j != i} |z_i - z_j|), and a connected component of k discs holds exactly k roots (B. T. Smith,
   "Error bounds for zeros of a polynomial based upon Gerschgorin's theorems", J. ACM 17 (1970)).  Upper bounds
   of |q(z_i)| (complex interval Horner) and lower bounds of |a_d| and of the products make the radii rigorous.
   A real-centred disc disjoint from all others holds exactly one root, and it is real (its conjugate lies in the
   same disc); a disc that misses the real axis holds only non-real roots.  When every disc is one of these two
   kinds, the real critical points are exactly the real-centred discs, each isolated by a real interval.
4. **Certified comparison.**  s is enclosed on each real root interval (and at t = oo unless it is a pole) by
   interval arithmetic, intersected with the mean-value form s(z) + s'(T)[-rho, rho] (s' = g / (D1 D2)^2, so
   the width is O(rho^2) at a critical point); the argmin is certified when its upper bound is below every other
   candidate's lower bound.

Everything that fails a step (a leading coefficient not bounded away from 0, overlapping discs, a disc touching
the real axis off-centre, a pole, a denominator interval containing 0, two candidate costs too close, a
non-finite value) goes to the exact path.  The result says which correspondences did.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..numbers import Matrix, to_rational
from .real_roots import RealRoot
from .triangulation import INF, epipolar_pencil, optimal_correction

__all__ = ["BatchCorrection", "certified_argmin", "SNAP_IMAG"]

#: a root whose imaginary part is below SNAP_IMAG * max(1, |z|) is tried as a real root (the disc test decides)
SNAP_IMAG = 1e-7
_INF = np.inf


# --- interval arithmetic on float64 arrays ----------------------------------------------------------------------

#: outward rounding by Rump's successor (Rump, Zimmermann, Boldo, Melquiond, "Computing predecessor and successor
#: in rounding to nearest", BIT 49 (2009)): fl(x + fl(PHI |x| + ETA)) >= succ(x) for PHI >= 2^-53 (1 + 2^-52) in
#: round-to-nearest; we take PHI = 2^-52, and ETA = 2^-1074 covers gradual underflow
PHI = 2.0 ** -52
ETA = 2.0 ** -1074


def _dn(x):
    return x - (PHI * np.abs(x) + ETA)


def _up(x):
    return x + (PHI * np.abs(x) + ETA)


class I:
    """An interval array [lo, hi] (float64, broadcastable shapes)."""

    __slots__ = ("lo", "hi")

    def __init__(self, lo, hi=None):
        self.lo = np.asarray(lo, dtype=float)
        self.hi = self.lo if hi is None else np.asarray(hi, dtype=float)

    def __add__(self, o):
        o = _as_I(o)
        return I(_dn(self.lo + o.lo), _up(self.hi + o.hi))

    __radd__ = __add__

    def __neg__(self):
        return I(-self.hi, -self.lo)

    def __sub__(self, o):
        return self + (-_as_I(o))

    def __rsub__(self, o):
        return _as_I(o) - self

    def __mul__(self, o):
        o = _as_I(o)
        p = (self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi)
        lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
        hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
        return I(_dn(lo), _up(hi))

    __rmul__ = __mul__

    def sqr(self):
        a, b = self.lo * self.lo, self.hi * self.hi
        lo = np.where((self.lo <= 0) & (self.hi >= 0), 0.0, _dn(np.minimum(a, b)))
        return I(lo, _up(np.maximum(a, b)))

    def div_positive(self, d):
        """self / d for d with d.lo > 0 (elsewhere NaN)."""
        d = _as_I(d)
        ok = d.lo > 0
        dl, dh = np.where(ok, d.lo, np.nan), np.where(ok, d.hi, np.nan)
        p = (self.lo / dl, self.lo / dh, self.hi / dl, self.hi / dh)
        lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
        hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
        return I(_dn(lo), _up(hi))

    def __getitem__(self, k):
        return I(self.lo[k], self.hi[k])

    def absmax(self):
        return np.maximum(np.abs(self.lo), np.abs(self.hi))


def _as_I(x) -> I:
    return x if isinstance(x, I) else I(x)


def _enclose_rational(q) -> tuple:
    """[lo, hi] float64 enclosure of an exact rational (exact when representable)."""
    f = float(Fraction(int(q.p), int(q.q)))
    exact = Fraction(f) == Fraction(int(q.p), int(q.q))
    return (f, f) if exact else (float(np.nextafter(f, -_INF)), float(np.nextafter(f, _INF)))


def _vec_I(v) -> list:
    return [I(*_enclose_rational(x)) for x in v]


def _poly_mul(a: list, b: list) -> list:
    """Product of polynomials given as lists of interval coefficients (lowest first)."""
    out = [None] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] = x * y if out[i + j] is None else out[i + j] + x * y
    return out


def _poly_add(a: list, b: list) -> list:
    n = max(len(a), len(b))
    return [a[i] + b[i] if i < len(a) and i < len(b) else (a[i] if i < len(a) else b[i]) for i in range(n)]


def _poly_eval(c: list, t: I) -> I:
    acc = c[-1]
    for k in range(len(c) - 2, -1, -1):
        acc = acc * t + c[k]
    return acc


# --- complex interval Horner for |g(z)| ------------------------------------------------------------------------

def _abs_upper(coeffs: list, zr, zi):
    """An upper bound of |g(z)| over the coefficient box, z = zr + i zi (exact float arrays)."""
    re, im = coeffs[-1], I(np.zeros_like(zr))
    Zr, Zi = I(zr), I(zi)
    for k in range(len(coeffs) - 2, -1, -1):
        re, im = re * Zr - im * Zi + coeffs[k], re * Zi + im * Zr
    m = re.sqr() + im.sqr()
    return _up(np.sqrt(m.hi))


def _abs_lower_diff(ar, ai, br, bi):
    """A lower bound of |a - b| for exact float complex a, b."""
    dr, di = I(ar) - I(br), I(ai) - I(bi)
    m = dr.sqr() + di.sqr()
    return _dn(np.sqrt(np.maximum(m.lo, 0.0)))


@dataclass
class BatchCorrection:
    """Per correspondence (arrays of length n): ``t_lo``, ``t_hi`` an interval containing the optimal pencil
    parameter (``t_inf`` True where it is t = oo); ``cost_lo``, ``cost_hi`` a float64 interval containing the
    minimum of (2.22); ``corrected1``, ``corrected2`` (n, 2) the corrected points in float64 (at the interval's
    midpoint); ``exact`` True where the exact path decided.  ``pencil_kind``: the pencil rule used."""

    t_lo: np.ndarray
    t_hi: np.ndarray
    t_inf: np.ndarray
    cost_lo: np.ndarray
    cost_hi: np.ndarray
    corrected1: np.ndarray
    corrected2: np.ndarray
    exact: np.ndarray
    pencil_kind: str

    @property
    def fallbacks(self) -> int:
        return int(np.count_nonzero(self.exact))


def _newton(c, z):
    """One Newton step of the polynomials c (n, d + 1) at z (n, d) (complex)."""
    p = np.zeros_like(z)
    dp = np.zeros_like(z)
    for k in range(c.shape[1] - 1, -1, -1):
        dp = dp * z + p
        p = p * z + c[:, k:k + 1]
    with np.errstate(all="ignore"):
        step = p / dp
    return np.where(np.isfinite(step), z - step, z)


def _feet(l0, l1, t, pts, at_inf):
    tt = np.where(at_inf, 0.0, t)
    l = l0[None, :] + tt[:, None] * l1[None, :]
    l = np.where(at_inf[:, None], l1[None, :], l)
    with np.errstate(all="ignore"):
        k = (np.sum(l[:, :2] * pts, axis=1) + l[:, 2]) / (l[:, 0] ** 2 + l[:, 1] ** 2)
    return pts - k[:, None] * l[:, :2]


def _structure(pen) -> tuple:
    """(formal degree of g, finite poles) of the pencil, exactly.  D_k = l1(t)^2 + l2(t)^2 has degree 2, or is a
    constant when the line at t = oo is the line at infinity (then A_k = N_k' D_k has degree 1); so deg g <= 6, 5
    (one such D_k) or 1 (both), and those bounds are identities.  The finite poles are the real (double, rational)
    roots of D1 and D2: there g = (t - t0) q with q(t0) != 0 unless both lines are at infinity at once."""
    from .triangulation import line_cost_terms
    from ..numbers import Vector
    from .real_roots import real_roots

    ds = []
    poles = []
    for A0, A1 in ((pen.L0, pen.L1), (pen.M0, pen.M1)):
        _, D = line_cost_terms(A0, A1, Vector([0, 0, 1]))
        ds.append(D.degree())
        if D.degree() == 2:
            for r, _ in real_roots(D):
                if r.value not in poles:
                    poles.append(r.value)
    deg = {(2, 2): 6, (0, 2): 5, (2, 0): 5, (0, 0): 1}[tuple(ds)]
    return deg, poles


def _deflate(c: list, t0: I) -> list:
    """The quotient of c (coefficients lowest first) by (t - t0), the remainder (known to be 0) dropped."""
    d = len(c) - 1
    out = [None] * d
    acc = c[d]
    out[d - 1] = acc
    for k in range(d - 1, 0, -1):
        acc = c[k] + acc * t0
        out[k - 1] = acc
    return out


def _isolate(qlo, qhi, fail) -> tuple:
    """Approximate roots (companion eigenvalues and a Newton step) of the midpoint polynomials and Smith's radii
    valid for every polynomial of the coefficient box: (zr, zi, rho), each (n, d); fail is updated in place."""
    n, d = qlo.shape[0], qlo.shape[1] - 1
    if d == 0:
        return np.zeros((n, 0)), np.zeros((n, 0)), np.zeros((n, 0))
    qmid = (qlo + qhi) / 2
    fail |= (qlo[:, d] <= 0) & (qhi[:, d] >= 0)
    lead_lo = np.minimum(np.abs(qlo[:, d]), np.abs(qhi[:, d]))
    lead = np.where(fail, 1.0, qmid[:, d])
    comp = np.zeros((n, d, d))
    if d > 1:
        comp[:, 1:, :d - 1] = np.eye(d - 1)
    comp[:, :, d - 1] = -(np.where(fail[:, None], 0.0, qmid[:, :d]) / lead[:, None])
    with np.errstate(all="ignore"):
        z = np.linalg.eigvals(comp)
        z = _newton(np.where(fail[:, None], 0.0, qmid), z)
    near_real = np.abs(z.imag) <= SNAP_IMAG * np.maximum(1.0, np.abs(z))
    zr = z.real.copy()
    zi = np.where(near_real, 0.0, z.imag)
    fail |= ~np.all(np.isfinite(zr) & np.isfinite(zi), axis=1)
    zr, zi = np.where(fail[:, None], 0.0, zr), np.where(fail[:, None], 0.0, zi)
    qabs = _abs_upper([I(qlo[:, k:k + 1], qhi[:, k:k + 1]) for k in range(d + 1)], zr, zi)
    prod = np.ones((n, d))
    for j in range(d):  # prod_i = prod_{j != i} |z_i - z_j|, rounded down
        dj = _abs_lower_diff(zr, zi, zr[:, j:j + 1], zi[:, j:j + 1])
        prod = np.where(np.arange(d)[None, :] == j, prod, _dn(prod * dj))
    with np.errstate(all="ignore"):
        rho = (float(d) * qabs) / (lead_lo[:, None] * prod) * (1 + 2.0 ** -48)
    return zr, zi, rho


def certified_argmin(F, pts1, pts2) -> BatchCorrection:
    """The certified global minimizer of (2.22) for each correspondence (module docstring).  ``F``: a 3x3 array
    or exact matrix (read exactly), ``pts1``, ``pts2``: (n, 2) float64 image points."""
    with np.errstate(all="ignore"):  # non-finite intermediate values only mark rows for the exact path
        return _certified_argmin(F, pts1, pts2)


def _certified_argmin(F, pts1, pts2) -> BatchCorrection:
    Fq = Matrix([[to_rational(x) for x in row] for row in (F.rows() if isinstance(F, Matrix) else np.asarray(F))])
    pen = epipolar_pencil(Fq)
    P1, P2 = np.asarray(pts1, dtype=float), np.asarray(pts2, dtype=float)
    n = len(P1)
    if not (np.all(np.isfinite(P1)) and np.all(np.isfinite(P2))):
        raise ValueError("image points must be finite numbers")
    L0, L1, M0, M1 = (_vec_I(v) for v in (pen.L0, pen.L1, pen.M0, pen.M1))
    ones = I(np.ones(n))

    def terms(A0, A1, pts):
        x, y = I(pts[:, 0]), I(pts[:, 1])
        a = A0[0] * x + A0[1] * y + A0[2]
        b = A1[0] * x + A1[1] * y + A1[2]
        N = [a.sqr(), (a * b) * 2.0, b.sqr()]
        D = [A0[0].sqr() + A0[1].sqr(), (A0[0] * A1[0] + A0[1] * A1[1]) * 2.0, A1[0].sqr() + A1[1].sqr()]
        D = [d * ones for d in D]
        return N, D

    N1, D1 = terms(L0, L1, P1)
    N2, D2 = terms(M0, M1, P2)

    def A(N, D):  # N' D - N D' (degree <= 2; the t^3 terms cancel exactly and are dropped)
        return [N[1] * D[0] - N[0] * D[1], (N[2] * D[0] - N[0] * D[2]) * 2.0, N[2] * D[1] - N[1] * D[2]]

    g = _poly_add(_poly_mul(A(N1, D1), _poly_mul(D2, D2)), _poly_mul(A(N2, D2), _poly_mul(D1, D1)))
    deg, poles = _structure(pen)
    g = g[:deg + 1]  # the coefficients above the formal degree vanish identically (module docstring)
    q = g
    for t0 in poles:  # g = (t - t0) q at every pole t0 (a line at infinity): deflate exactly known factors
        q = _deflate(q, I(*_enclose_rational(t0)))
    d = len(q) - 1
    qlo = np.stack([c.lo * np.ones(n) for c in q], axis=1)
    qhi = np.stack([c.hi * np.ones(n) for c in q], axis=1)
    fail = ~(np.all(np.isfinite(qlo), axis=1) & np.all(np.isfinite(qhi), axis=1))
    zr, zi, rho = _isolate(qlo, qhi, fail)
    fail |= ~np.all(np.isfinite(rho), axis=1)
    real = zi == 0
    # disjointness of each real-centred disc from all others; the other discs must miss the real axis
    dist = _abs_lower_diff(zr[:, :, None], zi[:, :, None], zr[:, None, :], zi[:, None, :])  # (n, d, d)
    apart = dist > _up(rho[:, :, None] + rho[:, None, :])
    apart |= np.eye(d, dtype=bool)[None, :, :]
    fail |= np.any(real & ~np.all(apart, axis=2), axis=1)
    fail |= np.any(~real & ~(np.abs(zi) > rho), axis=1)
    glo = np.stack([c.lo * np.ones(n) for c in g], axis=1)
    ghi = np.stack([c.hi * np.ones(n) for c in g], axis=1)
    # costs on the real root intervals, and at oo
    t_lo, t_hi = _dn(zr - rho), _up(zr + rho)
    T = I(np.where(real, t_lo, 0.0), np.where(real, t_hi, 0.0))
    ex = (slice(None), None)

    def s_on(Tint):
        out = None
        for N, D in ((N1, D1), (N2, D2)):
            Nc = [I(c.lo[ex], c.hi[ex]) for c in N]
            Dc = [I(c.lo[ex], c.hi[ex]) for c in D]
            term = _poly_eval(Nc, Tint).div_positive(_poly_eval(Dc, Tint))
            out = term if out is None else out + term
        return out

    S = s_on(T)
    # the mean-value form s(T) in s(m) + s'(T) [-rho, rho], s' = g / (D1 D2)^2: width O(rho^2) at a root of g
    gc = [I(glo[:, k:k + 1], ghi[:, k:k + 1]) for k in range(glo.shape[1])]
    DD = (_poly_eval([I(c.lo[ex], c.hi[ex]) for c in D1], T) * _poly_eval([I(c.lo[ex], c.hi[ex]) for c in D2], T))
    slope = _poly_eval(gc, T).div_positive(DD.sqr())
    mv = s_on(I(np.where(real, zr, 0.0))) + slope * I(-rho, rho)
    with np.errstate(invalid="ignore"):
        S = I(np.fmax(S.lo, mv.lo), np.fmin(S.hi, mv.hi))
    s_lo = np.where(real, S.lo, _INF)
    s_hi = np.where(real, S.hi, _INF)
    bad = real & ~(np.isfinite(S.lo) & np.isfinite(S.hi))
    fail |= np.any(bad, axis=1)
    inf_ok = (pen.L1[0] != 0 or pen.L1[1] != 0) and (pen.M1[0] != 0 or pen.M1[1] != 0)
    if inf_ok:
        Sinf = N1[2].div_positive(D1[2]) + N2[2].div_positive(D2[2])
        s_lo = np.concatenate([s_lo, Sinf.lo[:, None]], axis=1)
        s_hi = np.concatenate([s_hi, Sinf.hi[:, None]], axis=1)
        fail |= ~(np.isfinite(Sinf.lo) & np.isfinite(Sinf.hi))
    k = np.argmin(s_hi, axis=1)
    rows = np.arange(n)
    best_hi = s_hi[rows, k]
    others = s_lo.copy()
    others[rows, k] = _INF
    fail |= ~(best_hi < np.min(others, axis=1))
    fail |= ~np.isfinite(best_hi)
    at_inf = k == d
    kk = np.minimum(k, max(d - 1, 0))
    out_tlo = np.where(at_inf, _INF, t_lo[rows, kk])
    out_thi = np.where(at_inf, _INF, t_hi[rows, kk])
    cost_lo, cost_hi = s_lo[rows, k], s_hi[rows, k]
    tmid = np.where(at_inf, 0.0, zr[rows, kk])
    l0 = [float(Fraction(int(x.p), int(x.q))) for x in pen.L0]
    l1 = [float(Fraction(int(x.p), int(x.q))) for x in pen.L1]
    m0 = [float(Fraction(int(x.p), int(x.q))) for x in pen.M0]
    m1 = [float(Fraction(int(x.p), int(x.q))) for x in pen.M1]
    c1 = _feet(np.array(l0), np.array(l1), tmid, P1, at_inf)
    c2 = _feet(np.array(m0), np.array(m1), tmid, P2, at_inf)
    for i in np.nonzero(fail)[0]:
        _exact_row(Fq, P1[i], P2[i], i, out_tlo, out_thi, at_inf, cost_lo, cost_hi, c1, c2)
    return BatchCorrection(out_tlo, out_thi, at_inf, cost_lo, cost_hi, c1, c2, fail, pen.kind)


def _f(q) -> float:
    return float(Fraction(int(q.p), int(q.q)))


def _exact_row(Fq, u1, u2, i, tlo, thi, at_inf, clo, chi, c1, c2) -> None:
    oc = optimal_correction(Fq, [to_rational(u1[0]), to_rational(u1[1])], [to_rational(u2[0]), to_rational(u2[1])],
                            rel_width=None)
    if oc.t == INF:
        tlo[i] = thi[i] = np.inf
        at_inf[i] = True
    else:
        a, b = (oc.t.lo, oc.t.hi) if isinstance(oc.t, RealRoot) else (oc.t, oc.t)
        tlo[i], thi[i] = float(np.nextafter(_f(a), -np.inf)), float(np.nextafter(_f(b), np.inf))
        at_inf[i] = False
    clo[i] = float(np.nextafter(_f(oc.cost[0]), -np.inf))
    chi[i] = float(np.nextafter(_f(oc.cost[1]), np.inf))
    (x1, y1), (x2, y2) = oc.corrected
    c1[i] = [_f((x1[0] + x1[1]) / 2), _f((y1[0] + y1[1]) / 2)]
    c2[i] = [_f((x2[0] + x2[1]) / 2), _f((y2[0] + y2[1]) / 2)]
