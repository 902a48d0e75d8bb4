"""Transversals of four lines and their cross-ratio invariants (seed 002 §3:1.2, Lemma 3.2, Theorem 3.3, (3.13)).

* **Lemma 3.2** — three lines in general position lie on a unique quadric.  :func:`quadric_through_lines` finds
  it by linear algebra (each line imposes three conditions on the ten coefficients; unique iff the nullspace is
  one-dimensional); :func:`lemma_3_2_construction` follows the proof: the planes p_i through x and l_i (3.8) as
  linear forms in x = (x, y, z, t), the four cubics det P^(j) (3.10), the quadric
  ``R = det P^(1)/x = -det P^(2)/y = det P^(3)/z = -det P^(4)/t`` (3.11)-(3.12), each division checked exact.
* **Theorem 3.3** — :func:`transversals`: restrict the quadric S of l_1, l_2, l_3 to l_4 (homogeneously,
  ``S(s a_4 + t b_4)``, a binary quadratic); its two roots x_1, x_2 (rational, or conjugate in Q(sqrt(D)), real or
  complex) are where the transversals cross l_4; the transversal through x_k is ``<x_k, l_1> ∩ <x_k, l_2>`` and
  meets l_i at the points computed in :class:`Transversal`.  Exactly two transversals iff the form is nonzero
  with nonzero discriminant.
* **Plücker cross-check** — :func:`plucker_transversals`: lines T with <T, L_i> = 0 (i = 1..4) form a pencil
  s K_0 + t K_1; <T, T> = 0 is a second binary quadratic whose roots are the same transversals.
* **Geometric invariants** — ``alpha_k`` = cr(l_1 ∩ t_k, l_2 ∩ t_k; l_3 ∩ t_k, l_4 ∩ t_k) (convention of
  :mod:`.brackets`), in Q or Q(sqrt(D)).
* **(3.13), corrected** — :func:`invariant_quadratic`: for I = (I_1, I_2, I_3) of (3.7),
  ``I ∝ (alpha beta, 1, (1 - alpha)(1 - beta))``, so the transversal invariants are the roots (u : v) of
  ``I_2 u^2 - (I_1 + I_2 - I_3) u v + I_1 v^2`` (ERRATA E90 for the printed form).
* **Independence** (the seed's proof) — :func:`lines_on_transversals` joins points a_i on t_1 and b_i on t_2
  chosen with prescribed cross ratios; :func:`points_with_cross_ratio` gives such parameters.
* **Completeness** (the seed's proof) — :func:`completeness_collineation`: for two configurations with rational
  transversals and the same invariants, the collineation ``B' diag(H_1, H_2) B^{-1}``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq, fmpq_mpoly_ctx

from ..numbers import Matrix, Vector, as_vector
from .brackets import PAIRS4, collinear_cross_ratio, det3, det4, meet_line_plane, plane_through
from .degenerate import DegenerateConfiguration
from .four_lines import as_lines
from .quadratic_field import QuadraticRoots, binary_quadratic_roots, isolating_intervals

__all__ = ["plucker", "reciprocal", "quadric_matrix_from_coefficients", "quadric_through_lines",
           "lemma_3_2_construction", "Lemma32", "bilinear", "restriction_to_line", "Transversal", "Transversals",
           "transversals", "plucker_transversals", "invariant_quadratic", "InvariantQuadratic",
           "points_with_cross_ratio", "lines_on_transversals", "completeness_collineation", "meets"]


# --- Plücker coordinates --------------------------------------------------------------------------------------

def plucker(a, b) -> tuple:
    """(l01, l02, l03, l12, l13, l23), l_kl = a_k b_l - a_l b_k."""
    return tuple(a[k] * b[l] - a[l] * b[k] for k, l in PAIRS4)


def reciprocal(L, M):
    """<L, M> = L01 M23 - L02 M13 + L03 M12 + L12 M03 - L13 M02 + L23 M01 (= det[a; b; c; d] for
    L = plucker(a, b), M = plucker(c, d)); <L, L> = 0 iff L is a line."""
    return L[0] * M[5] - L[1] * M[4] + L[2] * M[3] + L[3] * M[2] - L[4] * M[1] + L[5] * M[0]


# --- Lemma 3.2 ------------------------------------------------------------------------------------------------

_MONOMIALS = [(a, b) for a in range(4) for b in range(a, 4)]


def quadric_matrix_from_coefficients(q) -> Matrix:
    """The symmetric S with x^T S x = sum q_m x_a x_b (monomials a <= b in the order (00, 01, .., 33))."""
    S = [[fmpq(0)] * 4 for _ in range(4)]
    for c, (a, b) in zip(q, _MONOMIALS):
        if a == b:
            S[a][a] += c
        else:
            S[a][b] += c / 2
            S[b][a] += c / 2
    return Matrix(S)


def quadric_through_lines(lines) -> list:
    """A basis of the quadrics containing the lines (as symmetric matrices): each line (a, b) imposes
    Q(a) = Q(b) = Q(a + b) = 0 on the ten coefficients.  Three lines in general position: exactly one."""
    rows = []
    for a, b in lines:
        for p in (a, b, Vector([x + y for x, y in zip(a, b)])):
            rows.append([p[i] * p[j] for i, j in _MONOMIALS])
    return [quadric_matrix_from_coefficients(v) for v in Matrix(rows).nullspace()]


@dataclass
class Lemma32:
    """The proof's objects: ``planes`` the 3x4 matrix P of linear forms (3.8), ``minors`` det P^(j) (j = 1..4),
    ``R`` the quadric (3.12), ``exact`` whether every division det P^(j) / (±x_j) was exact and equal to R,
    ``contains`` whether each line lies on R = 0 (R(s a + t b) vanishes identically)."""

    ctx: object
    planes: list
    minors: list
    R: object
    exact: bool
    contains: list

    def matrix(self) -> Matrix:
        """R as a symmetric 4x4 matrix."""
        d = self.R.to_dict()
        q = []
        for a, b in _MONOMIALS:
            mono = [0] * 6
            mono[a] += 1
            mono[b] += 1
            q.append(fmpq(d.get(tuple(mono), 0)))
        return quadric_matrix_from_coefficients(q)


def lemma_3_2_construction(lines) -> Lemma32:
    """The proof of Lemma 3.2 run on three lines, with polynomial arithmetic in x, y, z, t (python-flint)."""
    ctx = fmpq_mpoly_ctx.get(("x", "y", "z", "t", "s", "u"), "lex")
    x = ctx.gens()[:4]
    s, u = ctx.gens()[4:]
    P = [plane_through(list(a), list(b), list(x)) for a, b in lines]
    minors = []
    for j in range(4):
        cols = [c for c in range(4) if c != j]
        minors.append(det3(*[[row[c] for c in cols] for row in P]))
    signs = (1, -1, 1, -1)
    exact = True
    R = None
    for j in range(4):
        try:
            q = minors[j] / (x[j] * signs[j])
        except Exception:  # flint raises when the division is not exact
            exact = False
            continue
        if R is None:
            R = q
        elif q != R:
            exact = False
    if R is None:
        raise DegenerateConfiguration("no det P^(j) is divisible by x_j: the lines are degenerate")
    contains = []
    for a, b in lines:
        pt = [ai * s + bi * u for ai, bi in zip(a, b)]
        contains.append(R.compose(*pt, *ctx.gens()[4:]).is_zero())
    return Lemma32(ctx, P, minors, R, exact, contains)


def bilinear(S: Matrix, p, q):
    """p^T S q for vectors over any ring (S rational)."""
    acc = None
    for i in range(4):
        for j in range(4):
            if S[i, j] != 0:
                term = p[i] * S[i, j] * q[j]
                acc = term if acc is None else acc + term
    return acc if acc is not None else fmpq(0)


def restriction_to_line(S: Matrix, line) -> tuple:
    """(A, B, C) with S(s a + t b) = A s^2 + B s t + C t^2."""
    a, b = line
    return bilinear(S, a, a), 2 * bilinear(S, a, b), bilinear(S, b, b)


# --- Theorem 3.3 ----------------------------------------------------------------------------------------------

def meets(p, q, line) -> bool:
    """Does the line through the points p, q meet ``line`` = (a, b)?  det[p; q; a; b] = 0 (over any field)."""
    return det4(p, q, line[0], line[1]) == 0


@dataclass
class Transversal:
    """One transversal: ``root`` = (s, t) on l_4, ``points[i]`` = l_i ∩ t (i = 0..3, entries in Q or Q(sqrt D)),
    ``cross_ratio`` = cr(points) or None."""

    root: tuple
    points: list
    cross_ratio: object

    def meets_all(self, lines) -> bool:
        p, q = self.points[0], self.points[1]
        return all(meets(p, q, l) for l in lines) and all(_on_line(self.points[i], lines[i]) for i in range(4))


def _on_line(p, line) -> bool:
    """p lies on the line (a, b): every 3x3 minor of [a; b; p] vanishes."""
    pl = plane_through(line[0], line[1], p)
    return all(c == 0 for c in pl)


def _scale(v, c):
    return [x * c for x in v]


def _add(u, v):
    return [x + y for x, y in zip(u, v)]


def _is_zero(v) -> bool:
    return all(c == 0 for c in v)


@dataclass
class Transversals:
    """Theorem 3.3 on four lines: ``quadric`` S of l_1, l_2, l_3 (Lemma 3.2), ``restriction`` (A, B, C) of S to
    l_4, ``roots`` (the binary quadratic's :class:`QuadraticRoots`), the two :class:`Transversal` objects,
    ``kind`` ("rational", "real", "complex", "double")."""

    quadric: Matrix
    restriction: tuple
    roots: QuadraticRoots
    members: list = field(default_factory=list)

    @property
    def kind(self) -> str:
        return self.roots.kind

    @property
    def cross_ratios(self) -> list:
        return [t.cross_ratio for t in self.members]


def transversals(lines) -> Transversals:
    """The two transversals of four lines in general position, by the proof of Theorem 3.3.  Raises
    :class:`DegenerateConfiguration` when l_1, l_2, l_3 do not lie on a unique quadric, when l_4 lies on it
    (infinitely many transversals), or when a transversal passes through a point of l_1 or l_2 on l_4."""
    ls = as_lines(lines)
    Ss = quadric_through_lines(ls[:3])
    if len(Ss) != 1:
        raise DegenerateConfiguration(f"lines 1, 2, 3 lie on a {len(Ss)}-dimensional family of quadrics, not a "
                                      "unique one (Lemma 3.2 needs three lines in general position)")
    S = Ss[0]
    A, B, C = restriction_to_line(S, ls[3])
    roots = binary_quadratic_roots(A, B, C)
    if roots.kind == "zero":
        raise DegenerateConfiguration("line 4 lies on the quadric of lines 1, 2, 3: every line of the other ruling "
                                      "is a transversal")
    K = roots.field
    lift = (lambda v: [K(c) for c in v]) if K is not None else (lambda v: list(v))
    L = [(lift(a), lift(b)) for a, b in ls]
    members = []
    for s, t in roots.roots:
        x = _add(_scale(L[3][0], s), _scale(L[3][1], t))
        p1 = plane_through(L[0][0], L[0][1], x)
        p2 = plane_through(L[1][0], L[1][1], x)
        if _is_zero(p1) or _is_zero(p2):
            raise DegenerateConfiguration("a point where a transversal meets line 4 lies on line 1 or line 2")
        q1 = meet_line_plane(L[0], p2)
        q2 = meet_line_plane(L[1], p1)
        q3 = meet_line_plane(L[2], p1)
        if _is_zero(q3):
            q3 = meet_line_plane(L[2], p2)
        pts = [q1, q2, q3, x]
        if any(_is_zero(p) for p in pts):
            raise DegenerateConfiguration("a transversal lies in the plane of two of the lines")
        try:
            cr = collinear_cross_ratio(*pts)
        except ValueError:
            cr = None
        members.append(Transversal((s, t), pts, cr))
    return Transversals(S, (A, B, C), roots, members)


def plucker_transversals(lines) -> QuadraticRoots:
    """The Plücker method: the 4 x 6 system <T, L_i> = 0, its kernel s K_0 + t K_1 and the roots of
    <T, T> / 2 = s^2 <K0, K0>/2 + s t <K0, K1> + t^2 <K1, K1>/2.  Raises DegenerateConfiguration if the kernel
    is not 2-dimensional (the Plücker vectors of the lines are dependent)."""
    ls = as_lines(lines)
    Ls = [plucker(a, b) for a, b in ls]
    # <T, L> as a linear form in T: coefficients of T01..T23
    rows = [[L[5], -L[4], L[3], L[2], -L[1], L[0]] for L in Ls]
    ker = Matrix(rows).nullspace()
    if len(ker) != 2:
        raise DegenerateConfiguration(f"the lines' Plücker vectors span a {6 - len(ker)}-dimensional space, "
                                      "not 4: the transversals form a family")
    K0, K1 = ker
    half = fmpq(1, 2)
    return binary_quadratic_roots(reciprocal(K0, K0) * half, reciprocal(K0, K1), reciprocal(K1, K1) * half)


# --- (3.13): the quadratic of the transversal invariants --------------------------------------------------------

@dataclass
class InvariantQuadratic:
    """``I_2 u^2 - (I_1 + I_2 - I_3) u v + I_1 v^2``: ``coefficients`` (I_2, -(I_1 + I_2 - I_3), I_1),
    ``roots`` (its :class:`QuadraticRoots`), ``intervals`` (isolating rational intervals when the roots are real,
    irrational and finite)."""

    coefficients: tuple
    roots: QuadraticRoots
    intervals: list

    @property
    def discriminant(self):
        return self.roots.discriminant

    def vanishes_at(self, alpha) -> bool:
        """Is alpha (rational or in Q(sqrt D), or None for infinity) a root?"""
        a, b, c = self.coefficients
        if alpha is None:
            return a == 0
        return a * alpha * alpha + b * alpha + c == 0


def invariant_quadratic(I) -> InvariantQuadratic:
    """The binary quadratic whose roots are the transversal invariants of lines with invariant vector I."""
    I1, I2, I3 = (fmpq(x) for x in as_vector(I))
    coeffs = (I2, -(I1 + I2 - I3), I1)
    roots = binary_quadratic_roots(*coeffs)
    intervals = []
    if I2 != 0 and roots.kind == "real":
        intervals = isolating_intervals(*coeffs)
    return InvariantQuadratic(coeffs, roots, intervals)


# --- independence and completeness (the seed's proofs) -----------------------------------------------------------

def points_with_cross_ratio(alpha) -> list:
    """Four parameters (s, t) on a line with cr = alpha: (0 : 1), (alpha : 1), (1 : 1), (1 : 0)."""
    one, zero = fmpq(1), fmpq(0)
    return [(zero, one), (fmpq(alpha), one), (one, one), (one, zero)]


def lines_on_transversals(tau1, tau2, params1, params2) -> list:
    """The lines a_i b_i with a_i = s_i p + t_i q on tau1 = (p, q) and b_i on tau2 likewise."""
    p, q = (as_vector(v) for v in tau1)
    r, w = (as_vector(v) for v in tau2)
    return [(p * s1 + q * t1, r * s2 + w * t2) for (s1, t1), (s2, t2) in zip(params1, params2)]


def _one_dim_map(src, dst) -> Matrix:
    """2x2 H with H src_i ≈ dst_i for i = 0, 1, 2 (three distinct points of P^1): the seed's H_j."""
    S = Matrix.from_columns([as_vector(src[0]), as_vector(src[1])])
    D = Matrix.from_columns([as_vector(dst[0]), as_vector(dst[1])])
    ls = S.solve(as_vector(src[2]))
    ld = D.solve(as_vector(dst[2]))
    Sn = Matrix([[S[0, 0] * ls[0], S[0, 1] * ls[1]], [S[1, 0] * ls[0], S[1, 1] * ls[1]]])
    Dn = Matrix([[D[0, 0] * ld[0], D[0, 1] * ld[1]], [D[1, 0] * ld[0], D[1, 1] * ld[1]]])
    return Dn @ Sn.inverse()


def completeness_collineation(lines1, lines2) -> Matrix | None:
    """The seed's completeness construction for two configurations whose transversals are rational: with
    B = [a_1, a_2, b_1, b_2] (two points on each transversal, columns) and likewise B', the collineation
    ``B' diag(H_1, H_2) B^{-1}`` where H_j is the 1-D homography matching the points on the j-th transversal
    (the transversal of lines2 with the same cross ratio).  None when the transversals are not rational or no
    transversal of lines2 has the matching cross ratio."""
    T1, T2 = transversals(lines1), transversals(lines2)
    if T1.roots.field is not None or T2.roots.field is not None:
        return None
    m1 = T1.members
    m2 = list(T2.members)
    if m1[0].cross_ratio != m2[0].cross_ratio:
        m2.reverse()
    if [t.cross_ratio for t in m1] != [t.cross_ratio for t in m2]:
        return None

    def basis(ms):
        pa, pb = ms[0].points, ms[1].points
        return Matrix.from_columns([Vector(pa[0]), Vector(pa[1]), Vector(pb[0]), Vector(pb[1])])

    B, Bp = basis(m1), basis(m2)
    if B.det() == 0 or Bp.det() == 0:
        return None
    blocks = []
    for k in range(2):
        src = [B.solve(Vector(p)) for p in m1[k].points]
        dst = [Bp.solve(Vector(p)) for p in m2[k].points]
        sl = slice(0, 2) if k == 0 else slice(2, 4)
        blocks.append(_one_dim_map([s[sl] for s in src], [d[sl] for d in dst]))
    H1, H2 = blocks
    D = Matrix([[H1[0, 0], H1[0, 1], 0, 0], [H1[1, 0], H1[1, 1], 0, 0],
                [0, 0, H2[0, 0], H2[0, 1]], [0, 0, H2[1, 0], H2[1, 1]]])
    return Bp @ D @ B.inverse()
