"""Counting invariants (seed 002 §3:1, (3.1)) and the isotropy of four lines.

(3.1): ``#invariants >= 3 #points + 4 #lines - 15`` — a point of P^3 has 3 parameters, a line 4, PGL(4) has 15
dimensions.  The actual number of (locally independent) invariants of a configuration is its dimension minus the
dimension of its generic orbit, and the orbit's dimension is the rank of the orbit map's Jacobian at the
identity: the derivative along each of the 16 matrices E_rc of gl(4) of the configuration's chart coordinates
(:func:`orbit_jacobian`, exact, by dual numbers).  The rank at one rational configuration is a lower bound for
the generic rank; since the scalars act trivially the rank is at most 15, so a rank of 15 at one configuration
proves the generic count ``dim - 15``.  For four lines the rank is 14 everywhere: the collineations
diag(k_1, k_1, k_2, k_2) (transversal frame) fix them — the isotropy (:func:`orbit_rank` vs
:func:`.equivalence.stabilizer_dimension`).

Charts: a point x with first nonzero coordinate k -> (x_i / x_k)_{i != k}; a line [a; b] with a nonzero 2x2
minor on columns (p, q) -> the other two columns of [a; b]_{pq}^{-1} [a; b] (4 numbers).  The same code counts
invariants of points in P^2 (2 parameters each, PGL(3) of dimension 8: five points have 2).
"""

from __future__ import annotations

from itertools import combinations

from flint import fmpq

from ..numbers import Matrix, Vector, as_vector
from .brackets import det2
from .dual import Dual

__all__ = ["lower_bound", "SEED_TABLE", "minimal_configurations", "orbit_jacobian", "orbit_jacobian_dual", "orbit_rank",
           "invariant_count", "configuration_dimension"]

#: the configurations of (3.1)'s text: "6 points, 4 points + a line, 3 points + 2 lines, 2 points + 3 lines or
#: 4 lines", as (points, lines)
SEED_TABLE = ((6, 0), (4, 1), (3, 2), (2, 3), (0, 4))


def lower_bound(points: int, lines: int, n: int = 3) -> int:
    """(3.1) in P^n: n #points + 2(n-1) #lines - ((n+1)^2 - 1); n = 3 gives 3p + 4l - 15."""
    return n * points + 2 * (n - 1) * lines - ((n + 1) ** 2 - 1)


def minimal_configurations(max_points: int = 8, max_lines: int = 6) -> list:
    """The (points, lines) with a positive bound (3.1) none of whose proper sub-configurations has one."""
    pos = {(p, l) for p in range(max_points + 1) for l in range(max_lines + 1) if lower_bound(p, l) > 0}
    return sorted(((p, l) for p, l in pos if (p - 1, l) not in pos and (p, l - 1) not in pos),
                  key=lambda c: (-c[0], c[1]))


def configuration_dimension(points, lines, n: int = 3) -> int:
    return n * len(points) + 2 * (n - 1) * len(lines)


def _point_chart(x, k: int) -> list:
    return [x[i] / x[k] for i in range(len(x)) if i != k]


def _line_pivots(a, b) -> tuple:
    for p, q in combinations(range(len(a)), 2):
        if det2(a[p], a[q], b[p], b[q]) != 0:
            return p, q
    raise ValueError("the two vectors of a line are dependent")


def _line_chart(a, b, pq: tuple) -> list:
    p, q = pq
    d = det2(a[p], a[q], b[p], b[q])
    r0 = [(b[q] * a[c] - a[q] * b[c]) / d for c in range(len(a))]
    r1 = [(a[p] * b[c] - b[p] * a[c]) / d for c in range(len(a))]
    rest = [c for c in range(len(a)) if c not in pq]
    return [r0[c] for c in rest] + [r1[c] for c in rest]


def _apply(H, v) -> list:
    n = len(v)
    return [sum((H[r][c] * v[c] for c in range(1, n)), H[r][0] * v[0]) for r in range(n)]


def orbit_jacobian(points=(), lines=(), n: int = 3) -> Matrix:
    """The Jacobian of g -> g . configuration at g = I: one column per E_rc (r, c = 0..n), rows the chart
    coordinates of the points, then of the lines.  Closed forms of the derivatives along E_rc (x -> x + eps x_c e_r):
    a point's chart x_i / x_k moves by (delta_ir x_k - delta_kr x_i) x_c / x_k^2; a line's chart N = S^{-1} M
    (S the pivot columns of M = [a; b]) moves by S^{-1} (dM - dS N) with dM = [a_c e_r; b_c e_r].
    :func:`orbit_jacobian_dual` computes the same matrix with dual numbers."""
    pts = [as_vector(x) for x in points]
    lns = [(as_vector(a), as_vector(b)) for a, b in lines]
    N1 = n + 1
    zero = fmpq(0)
    cols = []
    charts = []
    for a, b in lns:
        p, q = _line_pivots(a, b)
        d = det2(a[p], a[q], b[p], b[q])
        Si = ((b[q] / d, -a[q] / d), (-b[p] / d, a[p] / d))
        Nm = [[Si[r][0] * a[c] + Si[r][1] * b[c] for c in range(N1)] for r in range(2)]
        charts.append(((p, q), Si, Nm, [c for c in range(N1) if c not in (p, q)]))
    pk = [next(i for i, c in enumerate(x) if c != 0) for x in pts]
    for r in range(N1):
        for c in range(N1):
            col = []
            for x, k in zip(pts, pk):
                xk2 = x[k] * x[k]
                for i in range(N1):
                    if i != k:
                        v = (x[k] if i == r else zero) - (x[i] if k == r else zero)
                        col.append(v * x[c] / xk2 if v != 0 else zero)
            for (a, b), ((p, q), Si, Nm, rest) in zip(lns, charts):
                # dM has a single nonzero column r: (a_c, b_c); dS = its entries in the pivot columns
                dm = (a[c], b[c])
                for rr in range(2):
                    for cc in rest:
                        acc = zero
                        for t in range(2):
                            e = (dm[t] if cc == r else zero)
                            if r == p:
                                e -= dm[t] * Nm[0][cc]
                            elif r == q:
                                e -= dm[t] * Nm[1][cc]
                            acc += Si[rr][t] * e
                        col.append(acc)
            cols.append(Vector._raw(tuple(col)))
    return Matrix.from_columns(cols)


def orbit_jacobian_dual(points=(), lines=(), n: int = 3) -> Matrix:
    """:func:`orbit_jacobian` by dual numbers (one evaluation of the charts per E_rc; slower, for cross-checks)."""
    pts = [as_vector(x) for x in points]
    lns = [(as_vector(a), as_vector(b)) for a, b in lines]
    pk = [next(i for i, c in enumerate(x) if c != 0) for x in pts]
    lq = [_line_pivots(a, b) for a, b in lns]
    N = n + 1
    cols = []
    for r in range(N):
        for c in range(N):
            H = [[Dual(fmpq(int(i == j)), fmpq(int((i, j) == (r, c)))) for j in range(N)] for i in range(N)]
            out = []
            for x, k in zip(pts, pk):
                out += _point_chart(_apply(H, list(x)), k)
            for (a, b), pq in zip(lns, lq):
                out += _line_chart(_apply(H, list(a)), _apply(H, list(b)), pq)
            cols.append([o.b for o in out])
    return Matrix.from_columns([Vector(c) for c in cols])


def orbit_rank(points=(), lines=(), n: int = 3) -> int:
    """The dimension of the orbit of the configuration (rank of :func:`orbit_jacobian`)."""
    return orbit_jacobian(points, lines, n).rank()


def invariant_count(points=(), lines=(), n: int = 3) -> int:
    """dim(configuration space) - dim(orbit): the number of independent invariants near this configuration (for
    a random configuration, the generic number)."""
    return configuration_dimension(points, lines, n) - orbit_rank(points, lines, n)
