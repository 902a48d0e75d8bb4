"""An independent checker for certified optimal triangulation answers (seed 002 §2:4.3; the
``optimal-triangulation`` check question).

It trusts nothing but Python's :class:`fractions.Fraction` and shares no code with the solver
(:mod:`.triangulation`, python-flint and Arb): from the question itself (F, u1, u2) it rebuilds the pencil by the
documented rule, the cost s(t) = N/D and the critical polynomial g, and then re-verifies the certificate:

1. the listed finite critical points are the real roots of g: a Sturm sequence of the squarefree part h of g
   counts the distinct real roots, each listed interval is checked to hold exactly one root of h (Sturm count 1,
   or h = 0 at a point interval), and the intervals are disjoint and ascending;
2. each kind (min / max / inflection / pole) is re-derived from the signs of g at rational separators and from
   the poles (a line of the pair is the line at infinity); the entry for t = oo likewise;
3. the cost at every non-pole critical point is re-evaluated by a Taylor-form interval enclosure of N/D over the
   isolating interval (bisected with exact signs of h when the enclosure is too wide) and must lie inside the
   reported interval;
4. the global minimizers' cost intervals lie strictly below every other local minimum's; a tie between global
   minimizers is re-verified exactly (both costs are roots of the squarefree part W of the resultant
   prod_{h(a) = 0} (N(a) - v D(a)); they are equal once the hull of their enclosures holds exactly one root of W,
   by a Sturm count); the reported cost interval contains the minimum and is as narrow as asked;
5. the reported t is the minimizer's interval, and the corrected points' coordinates are re-enclosed from it.

:func:`check_answer` returns ``(ok, reason)``; ``ok`` is False with the first failed step named.
"""

from __future__ import annotations

from fractions import Fraction

__all__ = ["check_answer", "REL_WIDTH"]

REL_WIDTH = Fraction(1, 10 ** 30)
MAX_BISECTIONS = 400


class _Reject(Exception):
    pass


# --- polynomials as coefficient lists (lowest degree first) over Fraction ----------------------------------------

def _trim(p):
    p = list(p)
    while p and p[-1] == 0:
        p.pop()
    return p


def _add(p, q):
    n = max(len(p), len(q))
    return _trim([(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(n)])


def _neg(p):
    return [-c for c in p]


def _mul(p, q):
    if not p or not q:
        return []
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        if a:
            for j, b in enumerate(q):
                out[i + j] += a * b
    return _trim(out)


def _deriv(p):
    return _trim([i * p[i] for i in range(1, len(p))])


def _ev(p, x):
    acc = Fraction(0)
    for c in reversed(p):
        acc = acc * x + c
    return acc


def _divmod(p, q):
    p, q = _trim(p), _trim(q)
    quo = [Fraction(0)] * max(0, len(p) - len(q) + 1)
    r = list(p)
    while len(r) >= len(q) and r:
        k = len(r) - len(q)
        c = r[-1] / q[-1]
        quo[k] = c
        for i, b in enumerate(q):
            r[i + k] -= c * b
        r = _trim(r[:-1]) if r[-1] == 0 else _trim(r)
    return _trim(quo), r


def _gcd(p, q):
    p, q = _trim(p), _trim(q)
    while q:
        p, q = q, _divmod(p, q)[1]
    return [c / p[-1] for c in p] if p else p


def _sgn(x) -> int:
    return (x > 0) - (x < 0)


def _sturm(h):
    seq = [h, _deriv(h)]
    while seq[-1]:
        r = _divmod(seq[-2], seq[-1])[1]
        if not r:
            break
        seq.append(_neg(r))
    return [p for p in seq if p]


def _variations(signs) -> int:
    s = [x for x in signs if x != 0]
    return sum(1 for a, b in zip(s, s[1:]) if a != b)


def _V(seq, x) -> int:
    return _variations([_sgn(_ev(p, x)) for p in seq])


def _V_inf(seq, positive: bool) -> int:
    return _variations([_sgn(p[-1]) * (1 if positive or (len(p) - 1) % 2 == 0 else -1) for p in seq])


# --- interval enclosures --------------------------------------------------------------------------------------

def _taylor(p, lo, hi):
    """[min, max] enclosure of p over [lo, hi]: exact Taylor coefficients at the midpoint, |c_k| r^k bounds."""
    if lo == hi:
        v = _ev(p, lo)
        return v, v
    m, r = (lo + hi) / 2, (hi - lo) / 2
    coeffs = list(p)
    shifted = []
    for _ in range(len(coeffs)):  # repeated synthetic division by (t - m): the Taylor coefficients at m
        acc, out = Fraction(0), []
        for c in reversed(coeffs):
            acc = acc * m + c
            out.append(acc)
        shifted.append(out[-1])
        coeffs = list(reversed(out[:-1]))
    c0 = shifted[0] if shifted else Fraction(0)
    bound = sum((abs(c) * r ** k for k, c in enumerate(shifted) if k > 0), Fraction(0))
    return c0 - bound, c0 + bound


def _ratio(num, den, lo, hi):
    a, b = _taylor(num, lo, hi)
    c, d = _taylor(den, lo, hi)
    if c <= 0 <= d:
        return None
    qs = [a / c, a / d, b / c, b / d]
    return min(qs), max(qs)


# --- the question rebuilt -------------------------------------------------------------------------------------

def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot(a, b):
    return sum((x * y for x, y in zip(a, b)), Fraction(0))


def _null(rows):
    for i in range(3):
        for j in range(i + 1, 3):
            c = _cross(rows[i], rows[j])
            if any(c):
                return c
    raise _Reject("F has rank < 2")


def _det3(F):
    return _dot(F[0], _cross(F[1], F[2]))


def _pencil(F):
    if _det3(F) != 0:
        raise _Reject("det F != 0")
    e1 = _null(F)
    e2 = _null([[F[i][j] for i in range(3)] for j in range(3)])
    if e1[2] != 0:
        p, q, kind = [1, 0, 0], [0, 1, 0], "slope"
    elif e1[1] != 0:
        p, q, kind = [0, 0, 1], [1, 0, 0], "x-axis"
    else:
        p, q, kind = [0, 0, 1], [0, 1, 0], "y-axis"
    p, q = [Fraction(x) for x in p], [Fraction(x) for x in q]
    L0, L1 = _cross(e1, p), _cross(e1, q)
    M0 = [_dot(F[i], p) for i in range(3)]
    M1 = [_dot(F[i], q) for i in range(3)]
    return kind, e1, e2, (L0, L1), (M0, M1)


def _terms(L, u):
    L0, L1 = L
    n = _trim([_dot(L0, u), _dot(L1, u)])
    a, b = _trim([L0[0], L1[0]]), _trim([L0[1], L1[1]])
    return _mul(n, n), _add(_mul(a, a), _mul(b, b))


def _foot(L, u):
    L0, L1 = L
    l1, l2, l3 = (_trim([L0[i], L1[i]]) for i in range(3))
    x, y = u[0], u[1]
    X = _add(_add(_mul(_mul(l2, l2), [x]), _neg(_mul(_mul(l1, l2), [y]))), _neg(_mul(l1, l3)))
    Y = _add(_add(_mul(_mul(l1, l1), [y]), _neg(_mul(_mul(l1, l2), [x]))), _neg(_mul(l2, l3)))
    W = _add(_mul(l1, l1), _mul(l2, l2))
    return X, Y, W


def _limit(N, D):
    if not N:
        return Fraction(0)
    if len(N) > len(D):
        return None
    if len(N) < len(D):
        return Fraction(0)
    return N[-1] / D[-1]


def _F(x) -> Fraction:
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return Fraction(x)
    if isinstance(x, str) and x != "inf":
        return Fraction(x)
    raise _Reject(f"not an exact rational: {x!r}")


def _interval(v):
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise _Reject(f"not an interval: {v!r}")
    lo, hi = _F(v[0]), _F(v[1])
    if lo > hi:
        raise _Reject(f"empty interval {v!r}")
    return lo, hi


class _Root:
    """An isolating interval of a root of the squarefree h, bisected on demand."""

    def __init__(self, h, lo, hi):
        self.h, self.lo, self.hi = h, lo, hi

    def bisect(self):
        if self.lo == self.hi:
            return
        m = (self.lo + self.hi) / 2
        sm = _sgn(_ev(self.h, m))
        if sm == 0:
            self.lo = self.hi = m
        elif sm == _sgn(_ev(self.h, self.lo)):
            self.lo = m
        else:
            self.hi = m


def _inside(num, den, root: _Root, target):
    """Enclose num/den at the root until the enclosure lies inside ``target`` (bisecting the root interval)."""
    lo_t, hi_t = target
    for _ in range(MAX_BISECTIONS):
        e = _ratio(num, den, root.lo, root.hi)
        if e is not None and lo_t <= e[0] and e[1] <= hi_t:
            return e
        if e is not None and (e[1] < lo_t or e[0] > hi_t):
            raise _Reject(f"the value at t in [{float(root.lo)}, {float(root.hi)}] is not in the reported "
                          f"interval [{float(lo_t)}, {float(hi_t)}]")
        if root.lo == root.hi:
            raise _Reject("the value at a rational critical point is not in the reported interval")
        root.bisect()
    raise _Reject("the enclosure could not be narrowed into the reported interval")


def _resultant(p, q):
    """Res(p, q) by the Euclidean recursion Res(p, q) = (-1)^{mn} lc(q)^{m-k} Res(q, p mod q)."""
    p, q = _trim(p), _trim(q)
    if not p or not q:
        return Fraction(0)
    m, n = len(p) - 1, len(q) - 1
    if n == 0:
        return q[0] ** m
    if m == 0:
        return p[0] ** n
    r = _divmod(p, q)[1]
    if not r:
        return Fraction(0)
    k = len(r) - 1
    return (-1) ** (m * n) * q[-1] ** (m - k) * _resultant(q, r)


def _value_polynomial(h, N, D):
    """Pi(v) = prod over the roots a of h of (N(a) - v D(a)) = Res(h, N - v D) / lc(h)^deg(N - v D), by
    interpolation at v = 0, ..., deg h."""
    n = len(h) - 1
    xs = [Fraction(k) for k in range(n + 1)]
    ys = []
    for v in xs:
        q = _add(N, _neg(_mul(D, [v])))
        ys.append(_resultant(h, q) / h[-1] ** (len(q) - 1) if q else Fraction(0))
    out = []
    for k, (xk, yk) in enumerate(zip(xs, ys)):
        term = [yk]
        for j, xj in enumerate(xs):
            if j != k:
                term = _mul(term, [-xj / (xk - xj), 1 / (xk - xj)])
        out = _add(out, term)
    return out


def _equal_costs(pts, i, j, roots, finite, h, N, D, s_at, v_inf) -> bool:
    """s at critical point i == s at critical point j, exactly: both values are roots of the squarefree part W of
    Pi(v); they are equal once the hull of their enclosures holds exactly one root of W (Sturm count)."""
    def value_or_root(k):
        if pts[k]["t"] == "inf":
            return v_inf, None
        r = roots[finite.index(pts[k])]
        return (s_at(r.lo), None) if r.lo == r.hi else (None, r)

    (a, ra), (b, rb) = value_or_root(i), value_or_root(j)
    if ra is None and rb is None:
        return a == b
    W = _value_polynomial(h, N, D)
    W = _divmod(W, _gcd(W, _deriv(W)))[0]
    seq = _sturm(W)
    for _ in range(MAX_BISECTIONS):
        encl = []
        for v, r in ((a, ra), (b, rb)):
            e = (v, v) if r is None else _ratio(N, D, r.lo, r.hi)
            if e is None:
                break
            encl.append(e)
        if len(encl) == 2:
            if encl[0][1] < encl[1][0] or encl[1][1] < encl[0][0]:
                return False  # disjoint enclosures: the values differ
            lo, hi = min(encl[0][0], encl[1][0]), max(encl[0][1], encl[1][1])
            if lo == hi:
                return True
            if _ev(W, lo) != 0 and _ev(W, hi) != 0 and _V(seq, lo) - _V(seq, hi) == 1:
                return True
        for r in (ra, rb):
            if r is not None:
                r.bisect()
    return False


def _kind(left, right):
    if left < 0 < right:
        return "min"
    if left > 0 > right:
        return "max"
    return "inflection"


def check_answer(F, u1, u2, entry: dict, certificate: dict, rel_width=REL_WIDTH) -> tuple:
    """Re-verify one answer of the ``optimal-triangulation`` question (module docstring).  ``F``: 3x3 numbers,
    ``u1``, ``u2``: (x, y) or (x, y, w); ``entry`` / ``certificate``: the JSON-able answer and certificate."""
    try:
        return _check(F, u1, u2, entry, certificate, rel_width)
    except _Reject as e:
        return False, str(e)
    except (TypeError, ValueError, KeyError, ZeroDivisionError) as e:
        return False, f"malformed answer or certificate: {type(e).__name__}: {e}"


def _point(u):
    u = [_F(x) for x in u]
    if len(u) == 3:
        if u[2] == 0:
            raise _Reject("an image point at infinity")
        u = [u[0] / u[2], u[1] / u[2]]
    return [u[0], u[1], Fraction(1)]


def _check(F, u1, u2, entry, cert, rel_width):
    F = [[_F(x) for x in row] for row in F]
    u1, u2 = _point(u1), _point(u2)
    kind, e1, e2, L, M = _pencil(F)
    if cert.get("pencil") != kind:
        raise _Reject(f"pencil rule: expected {kind!r}, the certificate says {cert.get('pencil')!r}")
    N1, D1 = _terms(L, u1)
    N2, D2 = _terms(M, u2)
    N = _add(_mul(N1, D2), _mul(N2, D1))
    D = _mul(D1, D2)
    A1 = _add(_mul(_deriv(N1), D1), _neg(_mul(N1, _deriv(D1))))
    A2 = _add(_mul(_deriv(N2), D2), _neg(_mul(N2, _deriv(D2))))
    g = _add(_mul(A1, _mul(D2, D2)), _mul(A2, _mul(D1, D1)))

    def s_at(t):
        d = _ev(D, t)
        return None if d == 0 else _ev(N, t) / d

    def s_inf():
        a, b = _limit(N1, D1), _limit(N2, D2)
        return None if a is None or b is None else a + b

    cost = _interval(entry["cost"])
    if not g:  # s constant
        if entry.get("local_minima") is not None:
            raise _Reject("s is constant but a number of local minima is reported")
        t = entry["t"]
        v = s_inf() if t == "inf" else s_at(_interval(t)[0])
        if v is None or not (cost[0] <= v <= cost[1]):
            raise _Reject("constant cost not in the reported interval")
        return True, "s is constant"
    h = _divmod(g, _gcd(g, _deriv(g)))[0]
    seq = _sturm(h)
    n_real = _V_inf(seq, False) - _V_inf(seq, True)
    pts = cert["critical_points"]
    finite = [p for p in pts if p["t"] != "inf"]
    infs = [p for p in pts if p["t"] == "inf"]
    if len(finite) != n_real:
        raise _Reject(f"g has {n_real} distinct real roots, the certificate lists {len(finite)}")
    roots = []
    for p in finite:
        lo, hi = _interval(p["t"])
        if lo == hi:
            if _ev(h, lo) != 0:
                raise _Reject(f"t = {lo} is not a root of g")
        elif _ev(h, lo) == 0 or _ev(h, hi) == 0 or _V(seq, lo) - _V(seq, hi) != 1:
            raise _Reject(f"[{lo}, {hi}] does not isolate one root of g")
        if roots and not roots[-1].hi < lo:
            raise _Reject("critical intervals not disjoint and ascending")
        roots.append(_Root(h, lo, hi))
    seps = ([roots[0].lo - 1] + [(a.hi + b.lo) / 2 for a, b in zip(roots, roots[1:])] + [roots[-1].hi + 1]
            if roots else [Fraction(0)])
    sg = [_sgn(_ev(g, s)) for s in seps]
    kinds = []
    for k, (p, r) in enumerate(zip(finite, roots)):
        pole = r.lo == r.hi and (_ev(D1, r.lo) == 0 or _ev(D2, r.lo) == 0)
        want = "pole" if pole else _kind(sg[k], sg[k + 1])
        if p["kind"] != want:
            raise _Reject(f"critical point {k}: kind {p['kind']!r}, the signs of g say {want!r}")
        kinds.append(want)
        if not pole:
            _inside(N, D, r, _interval(p["cost"]))
    v_inf = s_inf()
    mult_inf = 6 - (len(g) - 1)
    want_inf = "pole" if v_inf is None else _kind(sg[-1], sg[0])
    listed = v_inf is None or want_inf != "inflection" or mult_inf > 0
    if listed != bool(infs) or (infs and infs[0]["kind"] != want_inf):
        raise _Reject(f"t = oo: expected {'kind ' + want_inf if listed else 'no entry'}")
    if infs and v_inf is not None:
        lo, hi = _interval(infs[0]["cost"])
        if not lo <= v_inf <= hi:
            raise _Reject("s(oo) is not in its reported interval")
    all_kinds = kinds + ([want_inf] if listed else [])
    n_min = all_kinds.count("min")
    if entry.get("local_minima") != n_min:
        raise _Reject(f"local_minima: reported {entry.get('local_minima')}, counted {n_min}")
    mins = [i for i, k in enumerate(all_kinds) if k == "min"]
    chosen = cert["minimizers"]
    if not chosen or any(i not in mins for i in chosen):
        raise _Reject("a reported global minimizer is not a local minimum")
    intervals = {i: _interval(pts[i]["cost"]) for i in mins}
    for i in mins:
        if i in chosen:
            continue
        for j in chosen:
            if not intervals[j][1] < intervals[i][0]:
                raise _Reject(f"critical point {i} is not shown to cost more than the reported minimizer {j}")
    if len(chosen) > 1:  # a tie: every tied cost equals the first one, exactly
        first = chosen[0]
        for j in chosen[1:]:
            if not _equal_costs(pts, first, j, roots, finite, h, N, D, s_at, v_inf):
                raise _Reject(f"the tied minimizers {first} and {j} are not shown to have equal costs")
    # the reported cost contains the minimum, narrow enough
    j = chosen[0]
    if pts[j]["t"] == "inf":
        if not cost[0] <= v_inf <= cost[1]:
            raise _Reject("the minimum s(oo) is not in the reported cost interval")
        tj = None
    else:
        tj = roots[finite.index(pts[j])]
        _inside(N, D, tj, cost)
    if cost[1] - cost[0] > rel_width * max(Fraction(1), abs(cost[0]), abs(cost[1])):
        raise _Reject("the cost interval is wider than asked")
    if entry["t"] != pts[j]["t"]:
        raise _Reject("the reported t is not the minimizer's interval")
    # corrected points
    corr = entry["corrected"]
    for img, (Lk, u) in enumerate(((L, u1), (M, u2))):
        X, Y, W = _foot(Lk, u)
        for c, P in enumerate((X, Y)):
            target = _interval(corr[img][c])
            if tj is None:
                if len(W) != 3:
                    raise _Reject("t = oo gives the line at infinity: no corrected point")
                v = (P[2] if len(P) > 2 else Fraction(0)) / W[2]
                if not target[0] <= v <= target[1]:
                    raise _Reject(f"corrected point {img + 1}, coordinate {c}: wrong at t = oo")
            else:
                _inside(P, W, _Root(h, tj.lo, tj.hi), target)
    return True, "re-verified"
