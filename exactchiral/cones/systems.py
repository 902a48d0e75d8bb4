"""Mixed systems of strict and non-strict linear inequalities and equations, decided exactly.

The question is whether ``P = {x in Q^n : S x > s, B x >= b, C x = c}`` is non-empty (homogeneous when the
right-hand sides are omitted).  :func:`feasible` answers with a witness point, or with a certificate from
**Motzkin's transposition theorem** in the following inhomogeneous form (proved in the docstring of
:class:`Motzkin`): ``P`` is empty if and only if there are ``y_S >= 0``, ``y_B >= 0`` and ``y_C`` free with

    ``S^T y_S + B^T y_B + C^T y_C = 0``  and, with ``sigma = s.y_S + b.y_B + c.y_C``,
    either ``sigma > 0``, or ``sigma >= 0`` and ``y_S != 0``.

Special cases: Gordan (``S x > 0`` only: ``y_S >= 0, y_S != 0, S^T y_S = 0``), Farkas (``B x >= b`` only:
``y_B >= 0, B^T y_B = 0, b.y_B > 0``), Stiemke (``B x >= 0`` with ``B x != 0`` is a different question and is
asked here as ``B x >= 0, u^T B x > 0`` for the user's choice of ``u``).

**Strictness is exact** (no epsilon): homogenise with ``x0`` and maximise a slack ``t`` over a box,

    ``max t  s.t.  S x - s x0 >= t 1,  B x - b x0 >= 0,  C x - c x0 = 0,  x0 >= t,  -1 <= x_j <= 1,  x0 <= 1``

(homogeneous systems drop ``x0`` and its two rows; without strict rows they have the solution 0).  The LP is
feasible (0) and bounded (``t <= x0 <= 1``, resp. ``t <= S_1 x``), and apart from the box it is invariant under
scaling ``(x, x0, t)`` by ``lambda > 0``; so its optimum is positive iff ``P`` is non-empty (scale a point of ``P``
into the box).  At a positive optimum the witness is ``x / x0`` (``x0 >= t > 0``; ``x`` when homogeneous).  At
optimum 0 the point ``(x, x0, t) = 0`` is optimal and leaves every box row slack, so by complementary slackness
every optimal dual vanishes on the box rows (checked); the remaining dual equations read
``S^T y_S + B^T y_B - C^T y_E = 0``, ``s.y_S + b.y_B - c.y_E = y_0`` and ``sum(y_S) + y_0 = 1``, so with
``y_C = -y_E``: ``sigma = y_0 >= 0`` and ``y_S != 0`` whenever ``sigma = 0`` — a Motzkin certificate (for the
homogeneous form: ``sum(y_S) = 1``, ``sigma = 0``).

The box is what makes the LP fast: the simplex starts from a dual feasible basis known in closed form (one strict
row and one box row per coordinate, resp. ``t <= x0``, ``x0 <= 1`` and ``x_j <= 1``), so it needs no phase 1, and
the box removes the degeneracy of the cone's apex (without it every vertex of the LP sits at ``x = 0``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd, lcm

from flint import fmpq, fmpq_mat

from ..errors import ShapeError
from ..numbers import Vector
from ._linalg import ONE, ZERO, dot, from_rows, parse_matrix, parse_vector, rows, vec
from .lp import _solve_general

__all__ = ["LinearSystem", "Motzkin", "FeasibilityResult", "feasible", "as_system"]


@dataclass(frozen=True)
class LinearSystem:
    """``S x > s, B x >= b, C x = c`` in ``n`` variables (rows as tuples of ``fmpq``)."""

    n: int
    S: tuple
    s: tuple
    B: tuple
    b: tuple
    C: tuple
    c: tuple

    @property
    def is_homogeneous(self) -> bool:
        return all(v == 0 for v in (*self.s, *self.b, *self.c))

    def violated(self, x) -> list:
        """Descriptions of the constraints that the exact point ``x`` violates (empty list: ``x`` is in P)."""
        x = parse_vector(x, "point", self.n)
        out = []
        for name, M, r, ok in (("strict", self.S, self.s, lambda v, t: v > t),
                               ("nonstrict", self.B, self.b, lambda v, t: v >= t),
                               ("equal", self.C, self.c, lambda v, t: v == t)):
            for i, (row, ri) in enumerate(zip(M, r)):
                if not ok(dot(row, x), ri):
                    out.append((name, i))
        return out


def as_system(strict=None, nonstrict=None, equal=None, strict_rhs=None, nonstrict_rhs=None, equal_rhs=None,
              n=None) -> LinearSystem:
    """Parse the three blocks (any input :mod:`exactchiral.numbers` accepts) into a :class:`LinearSystem`."""
    blocks = {"strict": strict, "nonstrict": nonstrict, "equal": equal}
    if n is None:
        for name, M in blocks.items():
            if M is not None and not (isinstance(M, (list, tuple)) and len(M) == 0):
                n = parse_matrix(M, name).ncols()
                break
        else:
            raise ShapeError("cannot tell the number of variables: give a non-empty block or n=")
    if not isinstance(n, int) or isinstance(n, bool) or n < 0:
        raise ShapeError(f"n must be a nonnegative int, got {n!r}")
    mats = {k: parse_matrix(M, k, n) for k, M in blocks.items()}
    rhs = {}
    for k, r in (("strict", strict_rhs), ("nonstrict", nonstrict_rhs), ("equal", equal_rhs)):
        rhs[k] = parse_vector(r, f"{k}_rhs", mats[k].nrows(), default_zero=True)
    return LinearSystem(n, *(x for k in blocks for x in (tuple(map(tuple, rows(mats[k]))), tuple(rhs[k]))))


@dataclass(frozen=True)
class Motzkin:
    """Motzkin transposition certificate that ``S x > s, B x >= b, C x = c`` has no solution.

    Conditions: ``y_strict >= 0``, ``y_nonstrict >= 0``, ``S^T y_strict + B^T y_nonstrict + C^T y_equal = 0``
    and, with ``sigma = s.y_strict + b.y_nonstrict + c.y_equal``: ``sigma > 0``, or ``sigma >= 0`` and
    ``y_strict != 0``.  Proof of validity: for a solution ``x``,
    ``0 = (S^T y_S + B^T y_B + C^T y_C).x = y_S.(S x) + y_B.(B x) + y_C.(C x) >= sigma``, with strict inequality
    when ``y_S != 0`` (as ``S x > s`` and ``y_S >= 0``); both alternatives contradict it.  Conversely such
    multipliers exist whenever the system is empty (Motzkin 1936; here constructively from LP duality, see the
    module docstring).
    """

    y_strict: Vector
    y_nonstrict: Vector
    y_equal: Vector

    @property
    def kind(self) -> str:
        """``"gordan"`` (only strict multipliers), ``"farkas"`` (no strict multiplier) or ``"motzkin"``."""
        if not any(self.y_strict):
            return "farkas"
        if not any(self.y_nonstrict) and not any(self.y_equal):
            return "gordan"
        return "motzkin"


@dataclass
class FeasibilityResult:
    """``feasible`` with either ``witness`` (an exact point of P) or ``certificate`` (a :class:`Motzkin`)."""

    feasible: bool
    witness: Vector | None = None
    certificate: Motzkin | None = None
    system: LinearSystem | None = field(default=None, repr=False)
    stats: dict = field(default_factory=dict, repr=False)


def _primitive(vs: list) -> list:
    """The vectors scaled by one positive factor so that all entries are coprime integers (not all zero)."""
    flat = [v for vv in vs for v in vv]
    if not any(flat):
        return vs
    den = 1
    for v in flat:
        den = lcm(den, int(v.q))
    g = 0
    for v in flat:
        g = gcd(g, int(v.p) * (den // int(v.q)))
    k = fmpq(den, g)
    return [[v * k for v in vv] for vv in vs]


def feasible(strict=None, nonstrict=None, equal=None, strict_rhs=None, nonstrict_rhs=None, equal_rhs=None,
             n=None, system: LinearSystem | None = None, hint="auto") -> FeasibilityResult:
    """Decide ``{x : strict x > strict_rhs, nonstrict x >= nonstrict_rhs, equal x = equal_rhs} != {}`` exactly.

    Returns a :class:`FeasibilityResult` with a witness point or a :class:`Motzkin` certificate.  A
    ready :class:`LinearSystem` may be passed as ``system=``.
    """
    sy = system if system is not None else as_system(strict, nonstrict, equal, strict_rhs, nonstrict_rhs,
                                                     equal_rhs, n)
    n = sy.n
    p, q, k = len(sy.S), len(sy.B), len(sy.C)
    homogeneous = sy.is_homogeneous
    if homogeneous and p == 0:  # 0 is a solution
        return FeasibilityResult(True, witness=vec([ZERO] * n), system=sy, stats={"trivial": True})
    # variables (x, t) when homogeneous, (x, x0, t) otherwise; the box |x_j| <= 1 (and x0 <= 1) bounds the LP.
    # Rows of A_ub: strict, nonstrict, [t <= x0], then the box rows -x_j <= 1 (j < n), x_j <= 1 (j < n), [x0 <= 1].
    h = 0 if homogeneous else 1
    N = n + h + 1
    ub = [x for r, si in zip(sy.S, sy.s) for x in (*(-a for a in r), *((si,) * h), ONE)]
    ub += [x for r, bi in zip(sy.B, sy.b) for x in (*(-a for a in r), *((bi,) * h), ZERO)]
    if h:
        ub += [ZERO] * n + [-ONE, ONE]
    m_sys = len(ub) // N
    box = [(-ONE if k == j else ZERO) for j in range(n) for k in range(N)]
    box += [(ONE if k == j else ZERO) for j in range(n + h) for k in range(N)]
    m_ub = m_sys + 2 * n + h
    bub = [ZERO] * m_sys + [ONE] * (2 * n + h)
    eq = [list(r) + [-ci] * h + [ZERO] for r, ci in zip(sy.C, sy.c)]
    cobj = [ZERO] * (N - 1) + [ONE]
    # a dual feasible starting basis (checked exactly by the simplex):
    if homogeneous:  # strict row i0 with multiplier 1, box rows x_j <= 1 / -x_j <= 1 cancelling -S_i0
        i0 = _start_row(sy.S)
        start = [i0] + [m_sys + j if sy.S[i0][j] < 0 else m_sys + n + j for j in range(n)]
    else:  # t <= x0 and x0 <= 1 with multiplier 1, the rows x_j <= 1 with multiplier 0
        start = [m_sys - 1, m_ub - 1] + [m_sys + n + j for j in range(n)]
    stats: dict = {}
    raw = _solve_general(fmpq_mat(m_ub, N, ub + box), bub, from_rows(eq, N), [ZERO] * k, [None] * N, [None] * N,
                         cobj, hint, stats, start=start)
    if raw["status"] != "optimal":  # the LP is feasible (0) and bounded (the box and t <= x0 / t <= S_i x)
        raise AssertionError(f"internal error: the slack LP came back {raw['status']}")
    x = raw["x"]
    if x[N - 1] > 0:
        w = x[:n] if homogeneous else [xi / x[n] for xi in x[:n]]
        return FeasibilityResult(True, witness=vec(w), system=sy, stats=stats)
    # optimum t = 0: (x, x0, t) = 0 is optimal and leaves every box row slack, so by complementary slackness
    # every optimal dual vanishes on the box rows; the rest is the Motzkin certificate of the module docstring.
    if any(v != 0 for v in raw["y"][m_sys:]):
        raise AssertionError("internal error: a box multiplier is nonzero at optimum 0")
    y = raw["y"]
    yS, yB = y[:p], y[p:p + q]
    yC = [-v for v in raw["y_eq"]]
    yS, yB, yC = _primitive([yS, yB, yC])
    return FeasibilityResult(False, certificate=Motzkin(vec(yS), vec(yB), vec(yC)), system=sy, stats=stats)


def _start_row(S: tuple) -> int:
    """The strict row with the smallest l1 norm among the first few (its start vertex bounds t most tightly)."""
    best, arg = None, 0
    for i, r in enumerate(S[:16]):
        v = sum(abs(a) for a in r)
        if v != 0 and (best is None or v < best):
            best, arg = v, i
    return arg
