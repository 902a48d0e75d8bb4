"""The independent certificate checker.

This module imports nothing from exactchiral but the error types (no solver, not even :mod:`exactchiral.numbers`
or :mod:`exactchiral.parse`): it converts the user's original inputs itself, to ``int`` and
:class:`fractions.Fraction`, rebuilds the question from them and checks the certificate against it with exact
integer / rational arithmetic.  A certificate produced for a different question, or tampered with, fails.

Every ``check_*`` function returns ``True`` or ``False``; with ``explain=True`` it returns ``(ok, reason)``.  A
certificate (or question) of the wrong *type* — a bool, NaN or an infinity, a string where a number or a vector
belongs, a ragged or nested list, a number with more than :data:`MAX_BITS` bits, a vector of more than
:data:`MAX_ENTRIES` entries, an unknown certificate kind —
raises :class:`~exactchiral.errors.CertificateFormatError` at once (before any arithmetic on it); a well-formed
but wrong certificate (wrong signs, wrong lengths, zero strict part, another instance's multipliers) is rejected.

Questions are plain dicts with the keyword names of the solvers:

* LP: ``{"c", "A_ub", "b_ub", "A_eq", "b_eq", "bounds", "maximize"}`` (as for ``solve_lp``);
* systems: ``{"strict", "nonstrict", "equal", "strict_rhs", "nonstrict_rhs", "equal_rhs", "n"}`` (as for
  ``feasible``).

Results are read by attribute name only (``status``, ``x``, ``y_ub`` ...), so any object with those attributes
(or a dict, via :class:`types.SimpleNamespace`) can be checked.
"""

from __future__ import annotations

import math
import operator
import re
from decimal import Decimal
from fractions import Fraction

from ..errors import CertificateFormatError

__all__ = ["check_lp", "check_feasibility", "check_cone_membership", "check_dual_membership",
           "check_dual_strict", "check_remark1", "CertificateFormatError", "MAX_BITS", "MAX_ENTRIES"]

#: numbers with a numerator or denominator of more bits than this are refused unread (about 78,900 digits)
MAX_BITS = 1 << 18
_MAX_CHARS = 2 * int(MAX_BITS * 0.30103) + 16
#: vectors of more entries than this, and matrices of more rows, are refused unread: 2^24, room for the 10^6-row
#: LPs of benchmarks/lp.py (the check is linear in the entries: this bounds its time)
MAX_ENTRIES = 1 << 24


class _Fail(Exception):
    pass


# ---------------------------------------------------------------------------------------------------------------
# exact conversion (int where possible, Fraction otherwise)
# ---------------------------------------------------------------------------------------------------------------

def _small(n: int, x) -> int:
    if n.bit_length() > MAX_BITS:
        raise CertificateFormatError(f"a number of more than {MAX_BITS} bits is refused unread")
    return n


#: strings up to this long go to Fraction; Python refuses int() of more than 4300 digits
#: (``sys.get_int_max_str_digits()``), so longer ones, which the limits above admit, are read by :func:`_long_string`
_INT_DIGITS = 4000
_DECIMAL = re.compile(r"([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?")
_RATIO = re.compile(r"([+-]?\d+)/(\d+)")


def _digits(s: str) -> int:
    """int of a string of decimal digits of any length, in pieces of at most :data:`_INT_DIGITS` digits."""
    if len(s) <= _INT_DIGITS:
        return int(s)
    h = len(s) // 2
    return _digits(s[:h]) * 10 ** (len(s) - h) + _digits(s[h:])


def _long_string(t: str) -> Fraction:
    """A long number string as a Fraction: ``[+-]p/q`` or ``[+-]digits[.digits][e[+-]digits]`` (the forms of
    Fraction, without underscores); a ValueError otherwise."""
    m = _RATIO.fullmatch(t)
    if m:
        sign = -1 if m.group(1).startswith("-") else 1
        return Fraction(sign * _digits(m.group(1).lstrip("+-")), _digits(m.group(2)))
    m = _DECIMAL.fullmatch(t)
    if not m or not (m.group(2) or m.group(3)):
        raise ValueError(t)
    whole, frac, exp = m.group(2) or "0", m.group(3) or "", int(m.group(4) or 0)
    value = Fraction(_digits(whole + frac) if (whole + frac) else 0) * Fraction(10) ** (exp - len(frac))
    return -value if m.group(1) == "-" else value


def _num(x):
    if isinstance(x, bool) or type(x).__name__ in ("bool_", "bool"):
        raise CertificateFormatError(f"boolean {x!r} is not a number")
    if isinstance(x, int):
        return _small(x, x)
    if isinstance(x, Fraction):
        _small(x.numerator, x)
        _small(x.denominator, x)
        return x if x.denominator != 1 else x.numerator
    if isinstance(x, float):
        if not math.isfinite(x):
            raise CertificateFormatError(f"{x!r} is not a finite number")
        return Fraction(x)
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise CertificateFormatError(f"{x!r} is not a finite number")
        if x and abs(x.adjusted()) > _MAX_CHARS:
            raise CertificateFormatError(f"{x!r} has an exponent too large to read")
        return _num(Fraction(x))
    if isinstance(x, str):
        t = x.strip()
        if len(t) > _MAX_CHARS:
            raise CertificateFormatError(f"a string of {len(t)} characters is refused unread")
        try:
            if t.lower().lstrip("+-").startswith("0x"):
                return _num(Fraction(float.fromhex(t)))
            too_large = "e" in t.lower() and abs(int(t.lower().split("e")[1])) > _MAX_CHARS
        except (ValueError, ZeroDivisionError, OverflowError, IndexError):
            raise CertificateFormatError(f"string {x!r} is not a number") from None
        if too_large:   # outside the try: a CertificateFormatError is a ValueError, and this message is the reason
            raise CertificateFormatError(f"string {x!r} has an exponent too large to read")
        try:
            v = Fraction(t) if len(t) <= _INT_DIGITS else _long_string(t)
        except (ValueError, ZeroDivisionError, OverflowError, IndexError):
            raise CertificateFormatError(f"string {x!r} is not a number") from None
        return _num(v)     # outside the try: the bit limit names itself
    if hasattr(x, "p") and hasattr(x, "q"):  # flint fmpq, sympy Rational
        return _num(Fraction(int(x.p), int(x.q)))
    mod = type(x).__module__ or ""
    if mod.startswith("numpy") and getattr(x, "ndim", 0) == 0:
        if "int" in type(x).__name__:
            return int(x)
        if "float" in type(x).__name__:
            return _num(float(x))
    if mod.startswith("flint") and hasattr(x, "__int__") and not hasattr(x, "nrows"):  # fmpz
        return _small(int(x), x)
    raise CertificateFormatError(f"{x!r} of type {type(x).__name__} is not a number")


def _sequence(v, name: str) -> list:
    """``v`` as a list (of numbers or rows); strings, mappings, sets and scalars are format errors."""
    if isinstance(v, (str, bytes, dict, set, frozenset, bool, int, float, Fraction, Decimal)) \
            or (hasattr(v, "p") and hasattr(v, "q")):
        raise CertificateFormatError(f"{name} must be a sequence, got {type(v).__name__}")
    if hasattr(v, "to_fractions"):
        return v.to_fractions()
    if hasattr(v, "tolist"):
        v = v.tolist()
        if not isinstance(v, list):
            raise CertificateFormatError(f"{name} must be a sequence, got a 0-dimensional array")
        return v
    try:
        return list(v)
    except TypeError:
        raise CertificateFormatError(f"{name} must be a sequence, got {type(v).__name__}") from None


def _vec(v, name: str, length: int | None = None) -> list:
    if v is None:
        if length is None:
            raise _Fail(f"{name} is missing")
        return [0] * length
    v = _sequence(v, name)
    if len(v) > MAX_ENTRIES:
        raise CertificateFormatError(f"{name} has {len(v)} entries (refused unread)")
    if v and isinstance(v[0], list) and all(isinstance(r, list) and len(r) == 1 for r in v):
        v = [r[0] for r in v]  # a column
    if any(isinstance(a, (list, tuple, dict, set)) for a in v):
        raise CertificateFormatError(f"{name} is nested or ragged: expected a flat list of numbers")
    out = v if all(type(a) is int for a in v) and all(a.bit_length() <= MAX_BITS for a in v) \
        else [_num(a) for a in v]  # plain (small) ints need no conversion
    if length is not None and len(out) != length:
        raise _Fail(f"{name} has length {len(out)}, expected {length}")
    return out


def _given_vec(v, name: str) -> list:
    """A vector that must be given (no length to default to): ``None`` is a format error naming it (the private
    :class:`_Fail` of :func:`_vec` is read inside a check only)."""
    try:
        return _vec(v, name)
    except _Fail as e:
        raise CertificateFormatError(str(e)) from None


def _mat(M, name: str, ncols: int | None) -> list:
    if M is None:
        return []
    if hasattr(M, "to_fractions"):
        M = M.to_fractions()
    M = _sequence(M, name)
    if len(M) > MAX_ENTRIES:
        raise CertificateFormatError(f"{name} has {len(M)} rows (refused unread)")
    out = [_vec(r, f"{name} row {i}") for i, r in enumerate(M)]
    for i, r in enumerate(out):
        if ncols is not None and len(r) != ncols:
            raise CertificateFormatError(f"{name} row {i} has {len(r)} entries, expected {ncols}")
        if ncols is None and len(r) != len(out[0]):
            raise CertificateFormatError(f"{name} is ragged: row {i} has {len(r)} entries, row 0 {len(out[0])}")
    return out


def _bool(x, name: str) -> bool:
    if not isinstance(x, bool) and type(x).__name__ not in ("bool_", "bool"):
        raise CertificateFormatError(f"{name} must be True or False, got {x!r}")
    return bool(x)


def _index(i, name: str) -> int:
    if (isinstance(i, bool) or type(i).__name__ in ("bool_", "bool")
            or not (isinstance(i, int) or "int" in type(i).__name__)):
        raise CertificateFormatError(f"{name} must be an integer index, got {i!r}")
    try:
        return int(i)
    except (TypeError, ValueError):
        raise CertificateFormatError(f"{name} must be an integer index, got {i!r}") from None


def _dot(u, v):
    return sum(map(operator.mul, u, v))


def _scaled(x: list) -> tuple:
    """``(p, D)`` with integers ``p`` and ``D > 0`` and ``x = p / D``: dot products then stay in ``int``."""
    D = 1
    for a in x:
        if isinstance(a, Fraction):
            D = math.lcm(D, a.denominator)
    return [int(a * D) for a in x], D


def _result(fn, explain: bool):
    try:
        fn()
    except _Fail as e:
        return (False, str(e)) if explain else False
    return (True, "ok") if explain else True


def _get(obj, name):
    if isinstance(obj, dict):
        return obj.get(name)
    return getattr(obj, name, None)


# ---------------------------------------------------------------------------------------------------------------
# LP
# ---------------------------------------------------------------------------------------------------------------

def _bounds(bounds, n: int) -> tuple:
    def one(v):
        if v is None or (isinstance(v, float) and math.isinf(v)):
            return None
        return _num(v)

    if bounds is None:
        return [None] * n, [None] * n
    if isinstance(bounds, tuple) and len(bounds) == 2 and not isinstance(bounds[0], (list, tuple)):
        bounds = [bounds] * n
    bounds = list(bounds)
    if len(bounds) != n:
        raise CertificateFormatError(f"bounds has {len(bounds)} pairs, expected {n}")
    lo = [one(p[0]) if p is not None else None for p in bounds]
    hi = [one(p[1]) if p is not None else None for p in bounds]
    return lo, hi


def _question_vec(v, name: str, length: int) -> list:
    """A right-hand side of the question: one of the wrong length is a malformed question (a format error, not
    a rejected certificate)."""
    try:
        return _vec(v, name, length)
    except _Fail as e:
        raise CertificateFormatError(f"the question's {e}") from None


def _lp_question(q: dict) -> tuple:
    c = _vec(q["c"], "c")
    n = len(c)
    Aub, Aeq = _mat(q.get("A_ub"), "A_ub", n), _mat(q.get("A_eq"), "A_eq", n)
    # a right-hand side without its rows is malformed too (solve_lp and check_feasibility refuse it)
    bub = _question_vec(q.get("b_ub"), "b_ub", len(Aub))
    beq = _question_vec(q.get("b_eq"), "b_eq", len(Aeq))
    lo, hi = _bounds(q.get("bounds"), n)
    return c, Aub, bub, Aeq, beq, lo, hi, _bool(q.get("maximize", True), "maximize")


def _lp_feasible_point(x, Aub, bub, Aeq, beq, lo, hi):
    p, D = _scaled(x)
    for i, (r, bi) in enumerate(zip(Aub, bub)):
        if _dot(r, p) > bi * D:
            raise _Fail(f"x violates inequality row {i}")
    for i, (r, bi) in enumerate(zip(Aeq, beq)):
        if _dot(r, p) != bi * D:
            raise _Fail(f"x violates equality row {i}")
    for j, xj in enumerate(x):
        if lo[j] is not None and xj < lo[j]:
            raise _Fail(f"x_{j} is below its lower bound")
        if hi[j] is not None and xj > hi[j]:
            raise _Fail(f"x_{j} is above its upper bound")


def _lp_combination(res, names, n, Aub, Aeq, lo, hi, sign):
    """Read the multipliers, check their signs (``sign`` = +1: max convention) and return
    ``(A^T y, b-part evaluator inputs)``."""
    y_ub = _vec(_get(res, names[0]), names[0], len(Aub))
    y_eq = _vec(_get(res, names[1]), names[1], len(Aeq))
    ylo = _vec(_get(res, names[2]), names[2], n)
    yhi = _vec(_get(res, names[3]), names[3], n)
    if any(sign * v < 0 for v in y_ub):
        raise _Fail("an inequality multiplier has the wrong sign")
    for j in range(n):
        if (lo[j] is None and ylo[j] != 0) or sign * ylo[j] > 0:
            raise _Fail(f"lower-bound multiplier {j} is wrong (sign, or the bound does not exist)")
        if (hi[j] is None and yhi[j] != 0) or sign * yhi[j] < 0:
            raise _Fail(f"upper-bound multiplier {j} is wrong (sign, or the bound does not exist)")
    comb = [ylo[j] + yhi[j] for j in range(n)]
    for r, v in zip(Aub, y_ub):
        if v:
            for j in range(n):
                comb[j] += v * r[j]
    for r, v in zip(Aeq, y_eq):
        if v:
            for j in range(n):
                comb[j] += v * r[j]
    return comb, (y_ub, y_eq, ylo, yhi)


def _lp_dual_value(ys, bub, beq, lo, hi):
    y_ub, y_eq, ylo, yhi = ys
    return (_dot(y_ub, bub) + _dot(y_eq, beq) + sum(l * v for l, v in zip(lo, ylo) if l is not None)
            + sum(h * v for h, v in zip(hi, yhi) if h is not None))


def check_lp(question: dict, result, explain: bool = False):
    """Check an LP result (optimal: primal feasibility, dual feasibility and equal objective values;
    infeasible: the Farkas vector; unbounded: feasible point and improving ray) against the original question."""
    c, Aub, bub, Aeq, beq, lo, hi, maximize = _lp_question(question)
    n = len(c)

    st = _get(result, "status")
    if st not in ("optimal", "infeasible", "unbounded"):
        raise CertificateFormatError(f"unknown LP status {st!r} (expected optimal, infeasible or unbounded)")

    def run():
        if st == "optimal":
            x = _vec(_get(result, "x"), "x", n)
            _lp_feasible_point(x, Aub, bub, Aeq, beq, lo, hi)
            comb, ys = _lp_combination(result, ("y_ub", "y_eq", "y_lower", "y_upper"), n, Aub, Aeq, lo, hi,
                                       1 if maximize else -1)
            if comb != c:
                raise _Fail("the duals do not combine the constraints into c")
            val = _dot(c, x)
            if _lp_dual_value(ys, bub, beq, lo, hi) != val:
                raise _Fail("primal and dual objective values differ")
            if _get(result, "value") is not None and _num(_get(result, "value")) != val:
                raise _Fail("the reported value is not c^T x")
        elif st == "infeasible":
            f = _get(result, "farkas")
            if f is None:
                raise _Fail("no Farkas certificate")
            comb, ys = _lp_combination(f, ("y_ub", "y_eq", "y_lower", "y_upper"), n, Aub, Aeq, lo, hi, 1)
            if any(comb):
                raise _Fail("the Farkas combination of the constraint rows is not zero")
            if not _lp_dual_value(ys, bub, beq, lo, hi) < 0:
                raise _Fail("the Farkas combination of the right-hand sides is not negative")
        elif st == "unbounded":
            x = _vec(_get(result, "x"), "x", n)
            d = _vec(_get(result, "ray"), "ray", n)
            _lp_feasible_point(x, Aub, bub, Aeq, beq, lo, hi)
            for i, r in enumerate(Aub):
                if _dot(r, d) > 0:
                    raise _Fail(f"the ray leaves inequality row {i}")
            for i, r in enumerate(Aeq):
                if _dot(r, d) != 0:
                    raise _Fail(f"the ray leaves equality row {i}")
            for j in range(n):
                if (lo[j] is not None and d[j] < 0) or (hi[j] is not None and d[j] > 0):
                    raise _Fail(f"the ray leaves the bounds of x_{j}")
            cd = _dot(c, d)
            if (cd <= 0) if maximize else (cd >= 0):
                raise _Fail("the ray does not improve the objective")

    return _result(run, explain)


# ---------------------------------------------------------------------------------------------------------------
# mixed systems (Motzkin)
# ---------------------------------------------------------------------------------------------------------------

def _system_question(q: dict) -> tuple:
    n = q.get("n")
    blocks = []
    for k in ("strict", "nonstrict", "equal"):
        M = q.get(k)
        rows_ = _mat(M, k, None)
        if rows_ and n is None:
            n = len(rows_[0])
        blocks.append(rows_)
    if n is None:
        raise CertificateFormatError("cannot tell the number of variables")
    n = _index(n, "n")
    for k, rows_ in zip(("strict", "nonstrict", "equal"), blocks):
        for i, r in enumerate(rows_):
            if len(r) != n:
                raise CertificateFormatError(f"{k} row {i} has {len(r)} entries, expected {n}")
    rhs = [_question_vec(q.get(k + "_rhs"), k + "_rhs", len(b))
           for k, b in zip(("strict", "nonstrict", "equal"), blocks)]
    return n, blocks, rhs


def check_feasibility(question: dict, result, explain: bool = False):
    """Check a ``feasible`` answer: the witness satisfies every constraint, or the certificate satisfies the
    inhomogeneous Motzkin conditions (y_S, y_B >= 0; S^T y_S + B^T y_B + C^T y_C = 0; sigma > 0, or sigma >= 0
    with y_S != 0) for the question rebuilt from its inputs."""
    n, (S, B, C), (s, b, c) = _system_question(question)
    is_feasible = _bool(_get(result, "feasible"), "feasible")

    def run():
        if is_feasible:
            x = _vec(_get(result, "witness"), "witness", n)
            p, D = _scaled(x)
            for i, (r, v) in enumerate(zip(S, s)):
                if not _dot(r, p) > v * D:
                    raise _Fail(f"witness violates strict row {i}")
            for i, (r, v) in enumerate(zip(B, b)):
                if not _dot(r, p) >= v * D:
                    raise _Fail(f"witness violates nonstrict row {i}")
            for i, (r, v) in enumerate(zip(C, c)):
                if _dot(r, p) != v * D:
                    raise _Fail(f"witness violates equation {i}")
            return
        cert = _get(result, "certificate")
        if cert is None:
            raise _Fail("infeasible answer without a certificate")
        yS = _vec(_get(cert, "y_strict"), "y_strict", len(S))
        yB = _vec(_get(cert, "y_nonstrict"), "y_nonstrict", len(B))
        yC = _vec(_get(cert, "y_equal"), "y_equal", len(C))
        if any(v < 0 for v in yS) or any(v < 0 for v in yB):
            raise _Fail("an inequality multiplier is negative")
        comb = [0] * n
        for M, y in ((S, yS), (B, yB), (C, yC)):
            for r, v in zip(M, y):
                if v:
                    for j in range(n):
                        comb[j] += v * r[j]
        if any(comb):
            raise _Fail("the multipliers do not combine the rows into 0")
        sigma = _dot(yS, s) + _dot(yB, b) + _dot(yC, c)
        if not (sigma > 0 or (sigma >= 0 and any(yS))):
            raise _Fail("neither sigma > 0 nor (sigma >= 0 and y_strict != 0)")

    return _result(run, explain)


# ---------------------------------------------------------------------------------------------------------------
# cones K = cone(u_1, ..., u_l) and K* = {y : y^T u_i >= 0}
# ---------------------------------------------------------------------------------------------------------------

def _gens(generators) -> list:
    G = _mat(generators, "generators", None)
    if G and any(len(g) != len(G[0]) for g in G):
        raise CertificateFormatError("generators have different lengths")
    return G


def _kind(certificate) -> tuple:
    """``(kind, data)`` of a membership certificate; kind is "in" or "out" (anything else is a format error)."""
    if not isinstance(certificate, (tuple, list)) or len(certificate) != 2:
        raise CertificateFormatError(f"a membership certificate is a pair (kind, data), got {certificate!r}")
    kind, data = certificate
    if kind not in ("in", "out"):
        raise CertificateFormatError(f"unknown certificate kind {kind!r} (expected 'in' or 'out')")
    return kind, data


def check_cone_membership(generators, x, certificate, explain: bool = False):
    """``certificate = ("in", lambdas)``: lambdas >= 0 with sum lambda_i u_i = x;
    ``("out", y)``: y^T u_i >= 0 for all i and y^T x < 0 (y in K* separates x from K)."""
    G = _gens(generators)
    xv = _given_vec(x, "x")
    kind, data = _kind(certificate)
    vec = _given_vec(data, "lambdas" if kind == "in" else "y")

    def run():
        if kind == "in":
            lam = vec
            if len(lam) != len(G):
                raise _Fail(f"lambdas has length {len(lam)}, expected {len(G)}")
            if any(v < 0 for v in lam):
                raise _Fail("a coefficient is negative")
            if [sum(l * g[j] for l, g in zip(lam, G)) for j in range(len(xv))] != xv:
                raise _Fail("the combination is not x")
            return
        y = vec
        if len(y) != len(xv):
            raise _Fail(f"y has length {len(y)}, expected {len(xv)}")
        if any(_dot(y, g) < 0 for g in G):
            raise _Fail("y is not in the dual cone")
        if not _dot(y, xv) < 0:
            raise _Fail("y does not separate x")

    return _result(run, explain)


def _check_dual(generators, y, certificate, strict: bool, explain: bool):
    """K^* (``strict=False``: y^T u_i >= 0) or its strict set (``strict=True``: y^T u_i > 0) for every i:
    ``("in", None)``; ``("out", i)`` names a generator where it fails."""
    G = _gens(generators)
    yv = _given_vec(y, "y")
    kind, data = _kind(certificate)
    i = _index(data, "the named generator") if kind == "out" else None
    if G and len(yv) != len(G[0]):
        raise CertificateFormatError(f"y has length {len(yv)}, the generators {len(G[0])}")

    def holds(g) -> bool:
        v = _dot(yv, g)
        return v > 0 if strict else v >= 0

    def run():
        if kind == "in":
            if not all(holds(g) for g in G):
                raise _Fail("y^T u_i " + ("<= 0" if strict else "< 0") + " for some generator")
        elif not (0 <= i < len(G) and not holds(G[i])):
            raise _Fail("the named generator does not have y^T u_i " + ("<= 0" if strict else "< 0"))

    return _result(run, explain)


def check_dual_membership(generators, y, certificate, explain: bool = False):
    """``("in", None)``: y^T u_i >= 0 for every generator; ``("out", i)``: y^T u_i < 0."""
    return _check_dual(generators, y, certificate, False, explain)


def check_dual_strict(generators, y, certificate, explain: bool = False):
    """The strict set {y : y^T u_i > 0 for all i}: ``("in", None)`` or ``("out", i)`` with y^T u_i <= 0."""
    return _check_dual(generators, y, certificate, True, explain)


def check_remark1(A, W, result, explain: bool = False):
    """Remark 1's LP ``max{eps : A y = 0, eps <= 1, y^T w_j >= eps}``: ``result.y`` is feasible with
    ``min(1, min_j y^T w_j) >= result.value``, and ``result.certificate`` (a dual ``(mu, z)``, mu >= 0 over the
    w_j, sum mu <= 1 when value < 1) bounds the optimum: ``sum_j mu_j w_j + A^T z = 0`` and ``sum mu_j = 1``
    gives value <= 0; the value 1 needs no bound."""
    Am = _mat(A, "A", None)
    Wm = _gens(W)
    if Am and Wm and len(Am[0]) != len(Wm[0]):
        raise CertificateFormatError(f"A has {len(Am[0])} columns but the w_j have {len(Wm[0])} entries")
    y = _given_vec(_get(result, "y"), "y")
    val = _num(_get(result, "value"))
    d = len(Wm[0]) if Wm else len(Am[0]) if Am else len(y)

    def run():
        if len(y) != d:
            raise _Fail(f"y has length {len(y)}, expected {d}")
        for i, r in enumerate(Am):
            if _dot(r, y) != 0:
                raise _Fail(f"A y != 0 in row {i}")
        if val > 1 or any(_dot(y, w) < val for w in Wm):
            raise _Fail("y does not attain the value")
        if val == 1:
            return
        mu = _vec(_get(result, "mu"), "mu", len(Wm))
        z = _vec(_get(result, "z"), "z", len(Am))
        if any(v < 0 for v in mu) or sum(mu) != 1:
            raise _Fail("mu is not a probability vector")
        comb = [sum(m * w[j] for m, w in zip(mu, Wm)) + sum(zz * r[j] for zz, r in zip(z, Am)) for j in range(d)]
        if any(comb):
            raise _Fail("sum mu_j w_j + A^T z != 0")
        if val != 0:
            raise _Fail("the dual proves value <= 0 but the reported value is not 0")

    return _result(run, explain)
