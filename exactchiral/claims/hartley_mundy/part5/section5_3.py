"""Seed 002 (Hartley & Mundy) Part V §5:3: the trilinear and quadrilinear relations and their counts (Tables 1-2
of Part V, the 27 trilinear relations, Propositions 5.2-5.6, Lemma 5.4), the two-view determinant (5.17)-(5.19),
the trifocal tensor (5.28)-(5.31) and Carlsson's invariant (5.22)-(5.23).

Counts are exact ranks over Q on generic instances (the hypothesis of the counting claims: all 4x4 minors of the
stacked cameras nonzero).
"""

from __future__ import annotations

from math import comb

from flint import fmpq

from ....geometry import Camera
from ....numbers import Matrix, Vector
from ....tensors import fundamental_matrix, quadrifocal_tensor, skew, trifocal_tensor
from ....tensors.constraints import (epipolar, line, point, quadrilinear, reconstruction_matrix, trilinear,
                                    trilinear_529)
from ....tensors.estimation import design_quadrifocal, design_trifocal
from ....tensors.instances import draw_int, images, world_point
from ....tensors.trifocal import trifocal_hm_528, trifocal_normal_form
from ..._shapes import checks_under
from ...base import Erratum, FloatOutcome, Outcome, checks
from ._common import _rig, _src, _vec, gen_correspondence, gen_table, generic_rig


# ---------------------------------------------------------------------------------------------------------------
# float hooks on sign-sensitive claims: the residual's sign at a non-matching correspondence, exact vs float64
# ---------------------------------------------------------------------------------------------------------------

def _sgn(x) -> int:
    return (x > 0) - (x < 0)


def float_5_18(inst):
    """(5.18): at the matching pair and at a non-matching one (u' + e_1), the sign of det X in float64
    (numpy.linalg.det of the 6x6 matrix) and of u'^T F u with the float F of (5.19) against the exact sign."""
    import numpy as np

    from ....floating import tensors as ft

    A, B = inst["cameras"][:2]
    u, u1 = inst["points"][0], inst["points"][1]
    Ff = ft.fundamental_matrix(A.to_numpy(), B.to_numpy())
    notes, agree = [], True
    for name, v in (("match", u1), ("non-match", u1 + Vector([1, 0, 0]))):
        exact = epipolar(fundamental_matrix(A, B), u, v)
        dX = float(np.linalg.det(reconstruction_matrix([A, B], [u, v]).to_numpy()))
        fF = float(v.to_numpy() @ Ff @ u.to_numpy())
        if name == "match":
            notes.append(f"match: exact 0, float det X {dX:.1e}, float u'Fu {fF:.1e}")
            continue
        a = _sgn(dX) == _sgn(exact) == _sgn(fF)
        agree = agree and a
        notes.append(f"non-match: exact sign {_sgn(exact)}, float det X {_sgn(dX)}, float u'Fu {_sgn(fF)}")
    return FloatOutcome(agree, "; ".join(notes))


def float_table_1(inst):
    """(5.29) at a non-matching triple (u'' + (1, -2, 3)): the signs of the 9 exact residual components against
    float64 (float T of (5.30), numpy contractions).  An exact zero component (possible: a component can vanish
    at a non-match) that float64 returns as a tiny nonzero counts as a disagreement: float cannot decide a zero."""
    from ....floating import tensors as ft

    cams, us = inst["cameras"], inst["points"]
    T = trifocal_tensor(*cams)
    Tf = ft.trifocal_tensor(*[P.to_numpy() for P in cams])
    w = us[2] + Vector([1, -2, 3])
    R = trilinear_529(T, us[0], us[1], w)
    Rf = ft.trilinear_529(Tf, us[0].to_numpy(), us[1].to_numpy(), w.to_numpy())
    bad = [(x, y) for x in range(3) for y in range(3) if _sgn(R[x, y]) != _sgn(float(Rf[x, y]))]
    zeros = sum(1 for x in range(3) for y in range(3) if R[x, y] == 0)
    return FloatOutcome(not bad, f"{9 - len(bad)}/9 residual signs agree ({zeros} exact zeros)" +
                        (f", differ at {bad}" if bad else ""))



# ---------------------------------------------------------------------------------------------------------------
# Tables 1 and 2 of Part V
# ---------------------------------------------------------------------------------------------------------------

TABLE_1 = (("three points", ("point", "point", "point"), 4), ("two points, one line", ("point", "point", "line"), 2),
           ("one point, two lines", ("point", "line", "line"), 1), ("three lines", ("line", "line", "line"), 2))
TABLE_2 = (("4 points", 4, 16), ("3 points, 1 line", 3, 8), ("2 points, 2 lines", 2, 4), ("1 point, 3 lines", 1, 2),
           ("4 lines", 0, 1))



def _rows_as_printed(rows) -> Outcome:
    """A table of relations against its printed ranks: ``rows`` yields (row name, the relation's value at a true
    correspondence, the rank of its equations, the printed rank); ok iff every relation vanishes and every rank is
    the printed one (the first row that differs is the counterexample)."""
    ranks = {}
    for name, res, rank, printed in rows:
        zero = (res == 0) if isinstance(res, fmpq) else res.is_zero()
        ranks[name] = rank
        if not zero or rank != printed:
            return Outcome(False, f"row {name!r}: relation zero = {zero}, rank {rank}, printed {printed}",
                           {"ranks": ranks})
    return Outcome(True, f"all {len(ranks)} rows: relation holds, rank as printed", {"ranks": ranks})


@checks_under("hartley-mundy/table-5.1", _src("§5:3.2", "Table 1 (Trilinear Relations)"), "table",
              generate=gen_table(3), hypothesis=generic_rig, float_check=float_table_1, default_instances=20)
def check_table_1(inst) -> Outcome:
    """Three points / two points and a line / a point and two lines / three lines give 4 / 2 / 1 / 2 linearly
    independent equations in the entries of T_i^{qr}.

    Each row: the relation vanishes on the true T at a correspondence of that type (point on the 3-D line whose
    images are the lines), and its equations have exactly the printed rank in the 27 entries of T."""
    cams, us, ls = inst["cameras"], inst["points"], inst["lines"]
    T = trifocal_tensor(*cams)

    def rows():
        for name, kinds, printed in TABLE_1:
            items = [point(u) if k == "point" else line(l) for k, u, l in zip(kinds, us, ls)]
            yield name, trilinear(T, *items), design_trifocal([items]).rank(), printed
    return _rows_as_printed(rows())


@checks_under("hartley-mundy/table-5.2", _src("§5:3.3", "Table 2 (Quadrilinear Relations)"), "table",
              generate=gen_table(4), hypothesis=generic_rig, default_instances=10)
def check_table_2(inst) -> Outcome:
    """4 points / 3 points, 1 line / 2 points, 2 lines / 1 point, 3 lines / 4 lines give 16 / 8 / 4 / 2 / 1 linearly
    independent equations in the entries of Q^{pqrs}.

    Each row of Table 2 (points in the first views, lines in the rest): the relation vanishes on the true Q and
    has the printed rank in the 81 entries of Q."""
    cams, us, ls = inst["cameras"], inst["points"], inst["lines"]
    Q = quadrifocal_tensor(*cams)

    def rows():
        for name, npts, printed in TABLE_2:
            items = [point(u) for u in us[:npts]] + [line(l) for l in ls[npts:]]
            yield name, quadrilinear(Q, items), design_quadrifocal([items]).rank(), printed
    return _rows_as_printed(rows())



# ---------------------------------------------------------------------------------------------------------------
# Lemma 5.4, Propositions 5.3, 5.6: equal singular values, exactly
# ---------------------------------------------------------------------------------------------------------------

def gen_vector(src):
    return {"u": _vec(src)}


@checks("hartley-mundy/lemma-5.4", _src("§5:3.4", "Lemma 5.4"), "lemma", generate=gen_vector, default_instances=40)
def check_lemma_5_4(inst) -> Outcome:
    """A 3x3 skew-symmetric matrix (nonzero) has two equal non-zero singular values.

    S = [u]_x (u != 0): the characteristic polynomial of S S^T is x (x - |u|^2)^2, so the singular values are
    0, |u|, |u| (two equal nonzero ones)."""
    u = inst["u"]
    S = skew(u)
    cp = (S @ S.T).flint.charpoly()
    n = u.dot(u)
    expected = [fmpq(0), n * n, -2 * n, fmpq(1)]  # x^3 - 2n x^2 + n^2 x, low degree first
    coeffs = [cp.coeffs()[k] if k < len(cp.coeffs()) else 0 for k in range(4)]
    ok = coeffs == expected and S.T == -S and n != 0
    return Outcome(ok, "" if ok else f"charpoly coefficients {coeffs}, expected {expected}",
                   {"u": u, "norm_squared": n, "charpoly": coeffs})


def _equal_singular_values(A: Matrix, rank: int, c) -> tuple:
    """rank(A) == rank and (A A^T)^2 = c A A^T: every nonzero eigenvalue of A A^T is c (exact)."""
    AAt = A @ A.T
    return A.rank() == rank and AAt @ AAt == AAt * c, A.rank()


@checks_under("hartley-mundy/proposition-5.3", _src("§5:3.4", "Proposition 5.3"), "proposition",
              generate=gen_correspondence(4), hypothesis=generic_rig, default_instances=5, weight=0.5)
def check_prop_5_3(inst) -> Outcome:
    """One point correspondence in four views gives 81 equations (5.39) in Q of rank 16, whose 16 non-zero singular
    values are equal.

    The 81x81 matrix of (5.39) at one correspondence has rank 16 and (A A^T)^2 = c A A^T with
    c = |u|^2 |u'|^2 |u''|^2 |u'''|^2: its 16 nonzero singular values all equal |u||u'||u''||u'''|."""
    us = inst["points"]
    A = design_quadrifocal([us])
    c = fmpq(1)
    for u in us:
        c *= u.dot(u)
    ok, r = _equal_singular_values(A, 16, c)
    ok = ok and (A @ quadrifocal_tensor(*inst["cameras"]).flat()).is_zero()
    return Outcome(ok, "" if ok else f"rank {r}", {"rank": r, "singular_value_squared": c})


@checks_under("hartley-mundy/proposition-5.6", _src("§5:3.4", "Proposition 5.6"), "proposition",
              generate=gen_correspondence(3), hypothesis=generic_rig, default_instances=20)
def check_prop_5_6(inst) -> Outcome:
    """One point correspondence in three views gives 9 equations (5.29) in T of rank 4, with 4 equal non-zero singular
    values.

    The 9x27 matrix (5.48) has rank 4 and (A A^T)^2 = |u|^2 |u'|^2 |u''|^2 A A^T (4 equal singular values)."""
    us = inst["points"]
    A = design_trifocal([us])
    c = us[0].dot(us[0]) * us[1].dot(us[1]) * us[2].dot(us[2])
    ok, r = _equal_singular_values(A, 4, c)
    ok = ok and (A @ trifocal_tensor(*inst["cameras"]).flat()).is_zero()
    return Outcome(ok, "" if ok else f"rank {r}", {"rank": r, "singular_value_squared": c})


# ---------------------------------------------------------------------------------------------------------------
# Proposition 5.2 (5 points never suffice) and Proposition 5.5 (rank 16n - C(n, 2))
# ---------------------------------------------------------------------------------------------------------------

def gen_prop_5_2(src):
    inst = _rig(src, 4)
    while True:
        pts = [_vec(src, 4) for _ in range(5)]
        if all(Matrix.from_rows(list(q)).rank() == 4 for q in _quads(pts)):
            break
    inst["world_points"] = pts
    return inst


def _quads(pts):
    from itertools import combinations
    return combinations(pts, 4)


@checks_under("hartley-mundy/proposition-5.2", _src("§5:3.4", "Proposition 5.2"), "proposition", generate=gen_prop_5_2,
              hypothesis=generic_rig, default_instances=10)
def check_prop_5_2(inst) -> Outcome:
    """It is not possible to determine the positions of 4 (or any number of) cameras from the images of 5 points (each
    camera's 10 DLT equations leave a 1-parameter family).

    For 5 world points with no 4 coplanar, each camera's 10x12 DLT system (2 equations per point) has a
    2-dimensional null space containing a rank-3 camera not proportional to the true one: the cameras are not
    determined by the images of 5 points (in a fixed projective basis)."""
    pts = inst["world_points"]
    nullities = []
    for P in inst["cameras"]:
        rows = []
        for X in pts:
            u = P.matrix @ X
            S = skew(u)
            # u x (P X) = 0: three equations, rank 2, linear in the 12 entries of P
            for w in range(3):
                row = [fmpq(0)] * 12
                for q in range(3):
                    for a in range(4):
                        row[4 * q + a] += S[w, q] * X[a]
                rows.append(row)
        D = Matrix(rows)
        basis = D.nullspace()
        nullities.append(len(basis))
        true = Vector(P.matrix.entries())
        other = [b for b in basis if Matrix.from_rows([b, true]).rank() == 2]
        found = None
        for b in other:
            for t in (1, 2, -1, 3):
                v = true + b * t
                M = Matrix([list(v[4 * i:4 * i + 4]) for i in range(3)])
                if M.rank() == 3:
                    found = M
                    break
            if found is not None:
                break
        if D.rank() != 10 or len(basis) != 2 or found is None:
            return Outcome(False, f"DLT rank {D.rank()}, nullity {len(basis)}", {"nullities": nullities})
        if not all((found @ X).cross(P.matrix @ X).is_zero() for X in pts):
            return Outcome(False, "the alternative camera does not reproduce the images", {})
    return Outcome(True, "each camera has a 1-parameter family (null space dimension 2) of exact solutions",
                   {"nullities": nullities})


def gen_prop_5_5(src):
    inst = _rig(src, 4)
    cams = inst["cameras"]
    inst["exact"] = [images(cams, world_point(src, cams)) for _ in range(5)]
    inst["random"] = [[_vec(src, nonzero_entries=True) for _ in range(4)] for _ in range(5)]
    return inst


@checks_under("hartley-mundy/proposition-5.5", _src("§5:3.4", "Proposition 5.5"), "proposition", generate=gen_prop_5_5,
              hypothesis=generic_rig, default_instances=3, weight=0.3)
def check_prop_5_5(inst) -> Outcome:
    """The equations (5.39) from n general point correspondences across four views have rank 16n - C(n, 2) for n <= 5.

    For n = 1..5 (the whole range stated), the equations (5.39) of n general correspondences have rank
    16n - C(n, 2): for exact correspondences and for arbitrary (inconsistent) image points."""
    ranks = {"exact": [], "random": []}
    for kind in ("exact", "random"):
        for n in range(1, 6):
            r = design_quadrifocal(inst[kind][:n]).rank()
            ranks[kind].append(r)
            if r != 16 * n - comb(n, 2):
                return Outcome(False, f"{kind} n = {n}: rank {r} != {16 * n - comb(n, 2)}", {"ranks": ranks})
    return Outcome(True, "ranks 16, 31, 45, 58, 70", {"ranks": ranks})


def gen_prop_5_5_six(src):
    inst = _rig(src, 4)
    cams = inst["cameras"]
    inst["exact"] = [images(cams, world_point(src, cams)) for _ in range(8)]
    return inst


def printed_prop_5_5_six(inst) -> Outcome:
    """For n = 6 points, 16n - C(n, 2) = 81, and we have enough equations to solve for the 81 entries of Q^{pqrs}.

    As printed: n = 6 correspondences give 16n - C(n, 2) = 81 independent equations (rank 81), enough to solve
    for the 81 entries of Q."""
    D = design_quadrifocal(inst["exact"][:6])
    return Outcome(D.rank() == 16 * 6 - comb(6, 2), f"6 exact correspondences give rank {D.rank()}, the formula "
                                                    f"gives {16 * 6 - comb(6, 2)}", {"rank": D.rank()})


def witness_prop_5_5_six() -> dict:
    from ....generate import RandomSource

    return gen_prop_5_5_six(RandomSource(seed=55))


@checks_under("hartley-mundy/proposition-5.5/six-points", _src("§5:3.4", "text after Proposition 5.5"), "text claim",
              generate=gen_prop_5_5_six, hypothesis=generic_rig, default_instances=2, weight=0.2,
              erratum=Erratum(
                  corrected="For n >= 6 exact correspondences the rank is 80 = 81 - 1 (Q spans the null space), so 6 "
                            "points determine Q up to scale; the count 16n - C(n, 2) is not the rank beyond n = 5 (it "
                            "is 81 only for inconsistent, e.g. noisy, image points).",
                  errata_id="E5 seed 002 §5:3.4 text after Proposition 5.5: rank 80, not 81", kind="error",
                  printed_check=printed_prop_5_5_six, witness=witness_prop_5_5_six))
def check_prop_5_5_six_corrected(inst) -> Outcome:
    """For n = 6 exact correspondences the rank is 80 (Q is determined up to scale), not 16n - C(n, 2) = 81; it stays 80
    for n = 7, 8.

    Corrected text after Prop. 5.5: for n = 6, 7, 8 exact correspondences the rank is 80 (Q spans the null
    space), not 16n - C(n, 2) = 81, 91, 100."""
    Q = quadrifocal_tensor(*inst["cameras"])
    ranks = []
    for n in (6, 7, 8):
        D = design_quadrifocal(inst["exact"][:n])
        ranks.append(D.rank())
        if D.rank() != 80 or not (D @ Q.flat()).is_zero():
            return Outcome(False, f"n = {n}: rank {D.rank()}", {"ranks": ranks})
    return Outcome(True, "rank 80 for n = 6, 7, 8", {"ranks": ranks})


# ---------------------------------------------------------------------------------------------------------------
# "27 trilinear relations, 12 linearly independent" (5:3.2)
# ---------------------------------------------------------------------------------------------------------------

_TRIPLES = ((0, 1, 2), (1, 2, 0), (2, 0, 1))


def _polynomial_span(cams) -> dict:
    """Exact dimensions of the spans of the trilinear relations as polynomials in (u, u', u'') (cameras fixed):
    each relation is multilinear, so its coefficient vector is its values on the 27 triples of basis vectors."""
    basis = [Vector([1 if k == a else 0 for k in range(3)]) for a in range(3)]
    from itertools import product

    rows_all, rows_one, rows_bil = [], [], []
    tensors = {t: trifocal_tensor(*(cams[k] for k in t)) for t in _TRIPLES}
    Fs = {(a, b): fundamental_matrix(cams[a], cams[b]) for a, b in ((0, 1), (0, 2), (1, 2))}
    cols = list(product(basis, repeat=3))
    for t in _TRIPLES:
        for x in range(3):
            for y in range(3):
                row = [trilinear_529(tensors[t], *(trip[k] for k in t))[x, y] for trip in cols]
                rows_all.append(row)
                if t == _TRIPLES[0]:
                    rows_one.append(row)
    for (a, b), F in Fs.items():
        c = 3 - a - b
        for q in range(3):
            rows_bil.append([epipolar(F, trip[a], trip[b]) * trip[c][q] for trip in cols])
    return {"one_tensor": Matrix(rows_one).rank(), "all_27": Matrix(rows_all).rank(),
            "bilinear_products": Matrix(rows_bil).rank(), "trilinear_and_bilinear": Matrix(rows_all + rows_bil).rank()}


@checks_under("hartley-mundy/section-5.3.2/27-trilinear-relations", _src("§5:3.2", "27 relations, 12 independent"),
              "text claim", generate=gen_correspondence(3), hypothesis=generic_rig, default_instances=5, weight=0.5)
def check_27(inst) -> Outcome:
    """There are 27 trilinear relations (3 choices of the camera giving 3 rows x 9 choices of rows omitted), of which 12
    are linearly independent (4 per trifocal tensor) - as linear equations in the tensor entries at a given
    correspondence.

    At a fixed generic correspondence, the 27 relations (3 distinguished views x 9 choices of omitted rows) are
    linear equations in the 81 entries of the three trifocal tensors with rank 12 (4 per tensor).  The evidence also
    records the other reading, as polynomials in the image coordinates, where the spans are smaller."""
    cams, us = inst["cameras"], inst["points"]
    blocks = []
    for t in _TRIPLES:
        D = design_trifocal([[us[k] for k in t]])
        blocks.append(D)
    rows = []
    for b, D in enumerate(blocks):
        for i in range(D.nrows):
            rows.append([fmpq(0)] * (27 * b) + list(D.row(i)) + [fmpq(0)] * (27 * (2 - b)))
    M = Matrix(rows)
    per = [D.rank() for D in blocks]
    ok = M.rank() == 12 and per == [4, 4, 4] and M.nrows == 27
    return Outcome(ok, "" if ok else f"rank {M.rank()}, per tensor {per}",
                   {"rank_27_relations": M.rank(), "per_tensor": per, "polynomial_span": _polynomial_span(cams)})



@checks("hartley-mundy/equation-5.18", _src("§5:3.1", "(5.17)-(5.19)"), "text claim", generate=gen_table(2),
        float_check=float_5_18, default_instances=20)
def check_5_18(inst) -> Outcome:
    """det of the 6x6 matrix X of (5.17) equals u'^T F u with F_{ji} = (-1)^{i+j} det[~a^i; ~b^j].

    (5.17)-(5.18): det X = u'^T F u as a polynomial identity in (u, u') (checked on all 9 pairs of basis
    vectors, which suffices since det X is bilinear), with F from (5.19)."""
    A, B = inst["cameras"][:2]
    F = fundamental_matrix(A, B)
    basis = [Vector([1 if k == a else 0 for k in range(3)]) for a in range(3)]
    bad = [(a, b) for a in range(3) for b in range(3)
           if reconstruction_matrix([A, B], [basis[a], basis[b]]).det() != epipolar(F, basis[a], basis[b])]
    return Outcome(not bad, "" if not bad else f"differs at basis pairs {bad}", {"F": F})



@checks("hartley-mundy/equation-5.30", _src("§5:3.2", "(5.28), (5.30), (5.31)"), "definition", generate=gen_table(3),
        default_instances=20)
def check_5_30(inst) -> Outcome:
    """(5.28) = (5.30); for A = [I | 0], (5.30) = (5.31) T_i^{qr} = b_i^q c_4^r - b_4^q c_i^r.

    (5.28) = (5.30) entrywise; with A moved to [I | 0] by a world homography, (5.30) = (5.31) = (5.4)."""
    A, B, C = inst["cameras"][:3]
    T = trifocal_tensor(A, B, C)
    if T != trifocal_hm_528(A, B, C):
        return Outcome(False, "(5.28) != (5.30)", {})
    H = None
    for extra in ([0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]):
        H = Matrix.from_rows(list(A.matrix.rows()) + [Vector(extra)])
        if H.det() != 0:
            break
    Hi = H.inverse()
    A0, B0, C0 = (Camera(P.matrix @ Hi) for P in (A, B, C))
    T0 = trifocal_tensor(A0, B0, C0)
    ok = T0 == trifocal_normal_form(B0, C0) and T0 == T / H.det()
    return Outcome(ok, "" if ok else "(5.31) differs", {"T": T})



# ---------------------------------------------------------------------------------------------------------------
# (5.22)-(5.23): Carlsson's invariant of four lines from two views
# ---------------------------------------------------------------------------------------------------------------

def _carlsson(A, B, lam, lam1, via_F: bool):
    """I_ij = det[A^T l_i, A^T l_j, B^T l'_i, B^T l'_j] (5.22 right) or (l'_i x l'_j)^T F (l_i x l_j) (left);
    returns (I_12 I_34, I_13 I_24, I_14 I_23)."""
    F = fundamental_matrix(A, B)

    def I(i, j):
        if via_F:
            return lam1[i].cross(lam1[j]).dot(F @ lam[i].cross(lam[j]))
        return Matrix.from_columns([A.matrix.T @ lam[i], A.matrix.T @ lam[j], B.matrix.T @ lam1[i],
                                    B.matrix.T @ lam1[j]]).det()
    return Vector([I(0, 1) * I(2, 3), I(0, 2) * I(1, 3), I(0, 3) * I(1, 2)])


def _line_images(A, B, L) -> tuple:
    """The images in the two views of the world lines L (pairs of points)."""
    return ([(A.matrix @ X).cross(A.matrix @ Y) for X, Y in L], [(B.matrix @ X).cross(B.matrix @ Y) for X, Y in L])


def _invariant_defined(inst) -> bool:
    """The hypothesis of (5.23): I = (I_12 I_34, I_13 I_24, I_14 I_23) is not the zero vector (a projective point)."""
    A, B = inst["cameras"]
    return not _carlsson(A, B, *_line_images(A, B, inst["lines3d"]), via_F=False).is_zero()


def gen_5_23(src):
    """Two generic cameras, four random world lines (redrawn until I != 0 and every image is a line), a world
    projectivity H, image homographies K and rescalings."""
    inst = _rig(src, 2)
    A, B = inst["cameras"]
    while True:
        lines3d = []
        while len(lines3d) < 4:
            X, Y = world_point(src, [A, B]), world_point(src, [A, B])
            la, lb = (A.matrix @ X).cross(A.matrix @ Y), (B.matrix @ X).cross(B.matrix @ Y)
            if not la.is_zero() and not lb.is_zero():
                lines3d.append((X, Y))
        if _invariant_defined(dict(inst, lines3d=lines3d)):
            break
    H = Matrix([[draw_int(src, -4, 4) for _ in range(4)] for _ in range(4)])
    while H.det() == 0:
        H = Matrix([[draw_int(src, -4, 4) for _ in range(4)] for _ in range(4)])
    K = [Matrix([[draw_int(src, -4, 4) for _ in range(3)] for _ in range(3)]) for _ in range(2)]
    while any(k.det() == 0 for k in K):
        K = [Matrix([[draw_int(src, -4, 4) for _ in range(3)] for _ in range(3)]) for _ in range(2)]
    inst.update(lines3d=lines3d, H=H, K=K, scales=[fmpq(draw_int(src, 1, 5), draw_int(src, 1, 5)) *
                                                     (1 if draw_int(src, 0, 1) else -1) for _ in range(10)])
    return inst


@checks_under("hartley-mundy/equation-5.23", _src("§5:3.1", "(5.22), (5.23)"), "text claim", generate=gen_5_23,
              hypothesis=_invariant_defined, default_instances=10)
def check_5_23(inst) -> Outcome:
    """I_ij = det[A^T l_i, A^T l_j, B^T l'_i, B^T l'_j] = (l'_i x l'_j)^T F (l_i x l_j), and I = (I_12 I_34, I_13 I_24,
    I_14 I_23) is a projective invariant of the four world lines (Carlsson).

    (5.22) exactly: (l'_i x l'_j)^T F (l_i x l_j) = det[A^T l_i, A^T l_j, B^T l'_i, B^T l'_j] for the printed F
    (5.19); (5.23) I = (I_12 I_34, I_13 I_24, I_14 I_23) is unchanged as a homogeneous vector (compared
    projectively) under a 3-D projectivity (A -> A H^{-1}, B -> B H^{-1}, the same world lines moved by H), under
    independent image homographies (A -> K A, lines -> K^{-T} l), under rescaling of the cameras and of each image
    line, and under the choice of the two points spanning each world line; a second, random 4-line configuration
    gives a different I (the invariant is not constant).  Completeness ('complete projective invariant', [25]) is
    not checked."""
    A, B = inst["cameras"]
    L = inst["lines3d"]
    lam, lam1 = _line_images(A, B, L)
    I0 = _carlsson(A, B, lam, lam1, via_F=False)
    if _carlsson(A, B, lam, lam1, via_F=True) != I0:
        return Outcome(False, "(5.22): the F form differs from the determinant form", {})
    same = []
    H = inst["H"]
    Hi = H.inverse()
    A2, B2 = Camera(A.matrix @ Hi), Camera(B.matrix @ Hi)
    LH = [(H @ X, H @ Y) for X, Y in L]
    same.append(("world projectivity", _carlsson(A2, B2, *_line_images(A2, B2, LH), via_F=False)))
    K1, K2 = inst["K"]
    A3, B3 = Camera(K1 @ A.matrix), Camera(K2 @ B.matrix)
    l3 = [K1.inverse().T @ l for l in lam]
    l3b = [K2.inverse().T @ l for l in lam1]
    same.append(("image homographies", _carlsson(A3, B3, l3, l3b, via_F=True)))
    s = inst["scales"]
    A4, B4 = Camera(A.matrix * s[0]), Camera(B.matrix * s[1])
    same.append(("rescaling", _carlsson(A4, B4, [l * k for l, k in zip(lam, s[2:6])],
                                        [l * k for l, k in zip(lam1, s[6:10])], via_F=True)))
    L5 = [(X * 2 + Y, X - Y * 3) for X, Y in L]
    same.append(("other spanning points", _carlsson(A, B, *_line_images(A, B, L5), via_F=False)))
    bad = [n for n, v in same if Matrix.from_rows([v, I0]).rank() != 1]
    if bad:
        return Outcome(False, f"I changed under {bad}", {"I": I0})
    Lr = [(X + Vector([1, 0, 0, 0]) * k, Y) for k, (X, Y) in enumerate(L)]
    Ir = _carlsson(A, B, *_line_images(A, B, Lr), via_F=False)
    varies = Matrix.from_rows([Ir, I0]).rank() == 2 or Ir.is_zero()
    return Outcome(varies, "" if varies else "a moved configuration has the same I (not conclusive: draw again)",
                   {"I": I0, "moved_configuration_I": Ir})
