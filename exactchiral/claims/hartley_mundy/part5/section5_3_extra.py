"""Seed 002 (Hartley & Mundy) Part V §5:3.1-5:3.2, the rest: the epsilon forms (5.20), (5.21) of the fundamental
matrix, the 9x7 matrix of three views (5.24) and its two types of 7x7 minor (5.25), (5.26)-(5.27), and the point
relation as a line relation (5.37).

Extraction garbles (not errata): (5.24) itself is missing from the extraction (only "This matrix, which as before we
will call X, has 9 rows and 7 columns" remains: it is ``[[A, u, 0, 0], [B, 0, u', 0], [C, 0, 0, u'']]`` by analogy
with (5.17)); the printed (5.26) has rows ``a^i, a^2, a^3`` with ``u^i, u^2, u^3`` (read ``a^1``, ``u^1``); (5.27)
prints ``det[a^i; a^m; b^q; c^r]`` with ``eps_{ilm}`` (read ``a^l``, as in (5.28), whose own subscripts are garbled
too); §5:3.2 names the lines of (5.37) ``lambda'_{11}, lambda'_{21}, lambda'_{31}`` (read ``lambda'_{.1}``,
``lambda'_{.2}``, ``lambda'_{.3}``: the second index is x).

Minors that are multilinear in (u, u', u'') are compared as polynomials: each is linear in each image point, so it
is determined by its values on the 27 triples of basis vectors, where both sides are evaluated exactly.
"""

from __future__ import annotations

from itertools import product

from flint import fmpq

from ....numbers import Matrix, Vector
from ....tensors import fundamental_matrix, trifocal_tensor
from ....tensors.constraints import epipolar, point_line_line, reconstruction_matrix, trilinear_529
from ....tensors.epsilon import camera_rows, det_rows, levi_civita
from ....tensors.instances import generic_cameras
from ....tensors.fundamental import fundamental_hm_520
from ....tensors.trifocal_extra import (contract_521, lines_through, minor_kind, minors_521, three_view_minors,
                                        trilinear_527, unit)
from ..._shapes import Parts
from ...base import Outcome, checks
from ._common import _src
from .section5_2_extra import gen_point_kinds

_BASIS = [unit(k) for k in range(3)]


def gen_pair(src):
    """Two cameras: generic (all 4x4 minors nonzero) in most draws, with a common centre (F = 0) in some."""
    cams = generic_cameras(src, 2)
    kind = "generic"
    if src.integer(0, 4) == 0:
        from ....tensors.instances import draw_int

        K = Matrix([[draw_int(src, -4, 4) for _ in range(3)] for _ in range(3)])
        if K.det() != 0:
            cams[1], kind = type(cams[0])(K @ cams[0].matrix), "common-centre"
    return {"cameras": cams, "kind": kind}


@checks("hartley-mundy/equation-5.20", _src("§5:3.1", "(5.20)"), "text claim", generate=gen_pair, default_instances=20)
def check_520(inst) -> Outcome:
    """F_{ji} = (1/4) eps_{ipq} eps_{jrs} det[a^p; a^q; b^r; b^s]: of the sum over p, q, r, s only 4 terms are nonzero,
    all equal to the single term (-1)^{i+j} det[~a^i; ~b^j] of (5.19).

    (5.20) summed literally over p, q, r, s equals F of (5.19) entrywise (exactly, not up to scale); for each
    (j, i) the nonzero products eps_{ipq} eps_{jrs} are exactly 4 and each of the 4 terms eps eps det equals
    (-1)^{i+j} det[~a^i; ~b^j]."""
    A, B = inst["cameras"]
    F = fundamental_matrix(A, B)
    a, b = camera_rows(A), camera_rows(B)
    parts = Parts({"kind": inst["kind"], "F": F})
    parts.add("(5.20) = (5.19)", fundamental_hm_520(A, B) == F)
    for j, i in product(range(3), range(3)):
        terms = [levi_civita(i, p, q) * levi_civita(j, r, s) * det_rows([a[p], a[q], b[r], b[s]])
                 for p, q, r, s in product(range(3), repeat=4) if levi_civita(i, p, q) * levi_civita(j, r, s)]
        parts.add(f"entry ({j + 1},{i + 1}): 4 nonzero epsilon products, each term = F_ji",
                  len(terms) == 4 and all(t == F[j, i] for t in terms))
    return parts.outcome()


@checks("hartley-mundy/equation-5.21", _src("§5:3.1", "(5.21)"), "text claim", generate=gen_pair, default_instances=20)
def check_521(inst) -> Outcome:
    """F_{ji} eps^{ipq} eps^{jrs} = det[a^p; a^q; b^r; b^s] for all p, q, r, s.

    (5.21) for all 81 index choices (p, q, r, s): the contraction of F (5.19) with the two epsilons equals the
    4x4 determinant of the rows a^p, a^q, b^r, b^s (zero when p = q or r = s on both sides)."""
    A, B = inst["cameras"]
    L, R = contract_521(fundamental_matrix(A, B)), minors_521(A, B)
    bad = [ix for ix in L.indices() if L[ix] != R[ix]]
    return Outcome(not bad, "all 81 components agree" if not bad else f"differs at (p, q, r, s) = {bad[0]}",
                   {"kind": inst["kind"], "differing": len(bad)})


# ---------------------------------------------------------------------------------------------------------------
# (5.24)-(5.27): the 9 x 7 matrix of three views
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-5.24", _src("§5:3.2", "(5.24)"), "text claim", generate=gen_point_kinds,
        default_instances=15)
def check_524(inst) -> Outcome:
    """For corresponding points the 9x7 matrix X = [[A, u, 0, 0], [B, 0, u', 0], [C, 0, 0, u'']] has the non-zero
    solution (x; -k; -k'; -k''), so its rank is at most 6 and every 7x7 minor vanishes; there are two types of 7x7
    minor: three rows from each of two cameras and one from the third, or three rows from one camera and two from each
    of the others.

    At the correspondence (image points P_v X exactly, so k = 1): X (x; -1; -1; -1) = 0, rank X = 6 (generic
    cameras: the null space is that one vector) and all 36 maximal minors vanish; they split into 9 of the first
    type (both omitted rows from one camera) and 27 of the second; at an arbitrary triple of image points some
    minor of the second type is nonzero (rank 7: no solution, the points do not correspond)."""
    cams, us, X = inst["cameras"], inst["points"], inst["X"]
    M = reconstruction_matrix(cams, us)
    null = Vector(list(X) + [-1, -1, -1])
    minors = three_view_minors(cams, us)
    kinds = [minor_kind(k)[0] for k in minors]
    parts = Parts({"kind": inst["kind"], "rank": M.rank()})
    parts.add("X (x; -k; -k'; -k'') = 0", (M @ null).is_zero())
    parts.add("rank 6 with that null vector only", M.rank() == 6)
    parts.add("all 36 minors vanish", all(v == 0 for v in minors.values()))
    parts.add("9 minors of the first type, 27 of the second", kinds.count("bilinear") == 9 and len(kinds) == 36)
    other = three_view_minors(cams, inst["other"])
    nonzero = [k for k, v in other.items() if v != 0]
    parts.add("an arbitrary triple: a minor of the second type is nonzero (rank 7)",
              reconstruction_matrix(cams, inst["other"]).rank() == 7
              and any(minor_kind(k)[0] != "bilinear" for k in nonzero))
    return parts.outcome()


def _basis_triples():
    return [(_BASIS[a], _BASIS[b], _BASIS[c]) for a, b, c in product(range(3), repeat=3)]


def gen_rig(src):
    return {"cameras": generic_cameras(src, 3)}


@checks("hartley-mundy/equation-5.25", _src("§5:3.2", "(5.25)"), "text claim", generate=gen_rig, default_instances=3)
def check_525(inst) -> Outcome:
    """A 7x7 minor with three rows from each of two cameras and one row c^i from the third equals u''^i times the 6x6
    determinant of the other two views, which is the bilinear relation of the fundamental matrix.

    As polynomials in (u, u', u'') (the 27 basis triples): each of the 9 first-type minors (both omitted rows
    from view v, row w of view v kept) equals u_v^w det(6x6 of the other two views) = u_v^w (u_b^T F_ab u_a), with
    F_ab of (5.19) for the two other views a < b, and sign +1 (the rows kept in their order)."""
    cams = inst["cameras"]
    Fs = {(a, b): fundamental_matrix(cams[a], cams[b]) for a, b in ((0, 1), (0, 2), (1, 2))}
    bad = []
    for us in _basis_triples():
        for om, val in three_view_minors(cams, us).items():
            kind = minor_kind(om)
            if kind[0] != "bilinear":
                continue
            v, kept = kind[1], kind[2]
            a, b = (w for w in range(3) if w != v)
            six = reconstruction_matrix([cams[a], cams[b]], [us[a], us[b]]).det()
            ref = us[v][kept] * epipolar(Fs[a, b], us[a], us[b])
            if not (val == us[v][kept] * six == ref):
                bad.append((om, val, ref))
    return Outcome(not bad, "the 9 first-type minors are u^w times the bilinear relation" if not bad else
                   f"omitting rows {bad[0][0]}: minor {bad[0][1]}, u^w u_b^T F u_a = {bad[0][2]}",
                   {"failures": len(bad)})


def _other_sign(distinguished: int, x: int, y: int) -> int:
    """The sign s with minor = s R_xy: (-1)^{x+y+1} when view 1 or view 3 gives all three rows, (-1)^{x+y} when
    view 2 does (its rows moved to the front: an even permutation; its image column moved before u: odd)."""
    s = -1 if (x + y) % 2 == 0 else 1
    return -s if distinguished == 1 else s


@checks("hartley-mundy/equation-5.27", _src("§5:3.2", "(5.26), (5.27), (5.29)"), "text claim", generate=gen_rig,
        default_instances=3)
def check_527(inst) -> Outcome:
    """The 7x7 minor with all rows of A and the rows of B and C other than x and y is det X = +-(1/2) u^i u'^j u''^k
    eps_{ilm} eps_{jqx} eps_{kry} det[a^l; a^m; b^q; c^r], i.e. +- u^i u'^j u''^k eps_{jqx} eps_{kry} T_i^{qr} (5.29).

    As polynomials in (u, u', u'') (the 27 basis triples): the minor (5.26) omitting row x of B and row y of C
    equals (-1)^{x+y+1} times (5.27) summed literally, which equals (5.29) with T of (5.30); and the 18 other
    second-type minors (all rows of B, or of C) are the same signed relations (5.29) of the trifocal tensor with
    that view distinguished (sign (-1)^{x+y} for B, (-1)^{x+y+1} for C): the 27 trilinear relations of §5:3.2."""
    A, B, C = cams = inst["cameras"]
    Ts = {d: trifocal_tensor(*(cams[v] for v in [d] + [w for w in range(3) if w != d])) for d in range(3)}
    parts = Parts()
    bad_527, bad_other = [], []
    for us in _basis_triples():
        lit = trilinear_527(A, B, C, *us)
        Rs = {d: trilinear_529(Ts[d], us[d], *(us[w] for w in range(3) if w != d)) for d in range(3)}
        if lit != Rs[0]:
            bad_527.append(("(5.27) literal != (5.29)", us))
        for om, val in three_view_minors(cams, us).items():
            kind = minor_kind(om)
            if kind[0] == "trilinear":
                x, y = kind[1], kind[2]
                if val != _other_sign(0, x, y) * lit[x, y]:
                    bad_527.append((om, val, lit[x, y]))
            elif kind[0] == "trilinear-other":
                (vr, vs), (x, y) = kind[1], kind[2]
                d = ({0, 1, 2} - {vr, vs}).pop()
                if val != _other_sign(d, x, y) * Rs[d][x, y]:
                    bad_other.append((om, val, Rs[d][x, y]))
    parts.add("(5.26) = (-1)^{x+y+1} (5.27) = (-1)^{x+y+1} (5.29)", not bad_527)
    parts.add("the other 18 second-type minors are the signed (5.29) of the other two tensors", not bad_other)
    return parts.outcome(first_failures=[str(b[:1]) for b in (bad_527 + bad_other)[:2]])


# ---------------------------------------------------------------------------------------------------------------
# (5.37): the point relation as a line relation
# ---------------------------------------------------------------------------------------------------------------

@checks("hartley-mundy/equation-5.37", _src("§5:3.2", "(5.37)"), "text claim", generate=gen_point_kinds,
        default_instances=20)
def check_537(inst) -> Outcome:
    """With lambda'_{qx} = u'^j eps_{jqx} and lambda''_{ry} = u''^k eps_{kry}, (5.29) becomes u^i lambda'_{qx}
    lambda''_{ry} T_i^{qr} = 0_{xy}; each lambda'_{.x} is a line through u' (x = 1 parallel with the first coordinate
    axis, x = 2 with the second, x = 3 through the origin); any lines lambda', lambda'' through u', u'' give u^i
    lambda'_j lambda''_k T_i^{jk} = 0 (5.33), and two lines through each point give four independent relations.

    lines_through(u') = (u'^j eps_{jqx}) has columns (0, -u'^3, u'^2), (u'^3, 0, -u'^1), (-u'^2, u'^1, 0): each
    contains u', the first the point at infinity (1, 0, 0) of the first axis, the second (0, 1, 0), the third the
    origin (0, 0, 1); u^i lambda'_{qx} lambda''_{ry} T_i^{qr} equals (5.29) entrywise (at the correspondence and
    at an arbitrary triple: an identity); at the correspondence (5.33) vanishes for two random lines through u'
    and two through u'', and those four equations have rank 4 as linear forms in T."""
    cams, us = inst["cameras"], inst["points"]
    T = trifocal_tensor(*cams)
    parts = Parts({"kind": inst["kind"]})
    for name, (u, u1, u2) in (("correspondence", us), ("arbitrary triple", inst["other"])):
        L1, L2 = lines_through(u1), lines_through(u2)
        parts.add(f"{name}: the columns are (0, -u3, u2), (u3, 0, -u1), (-u2, u1, 0)",
                  [list(L1.col(x)) for x in range(3)] == [[0, -u1[2], u1[1]], [u1[2], 0, -u1[0]], [-u1[1], u1[0], 0]])
        parts.add(f"{name}: each lambda'_.x passes through u' and through e_x",
                  all(L1.col(x).dot(u1) == 0 and L1.col(x).dot(unit(x)) == 0 for x in range(3)))
        R537 = Matrix([[point_line_line(T, u, L1.col(x), L2.col(y)) if not (L1.col(x).is_zero() or
                        L2.col(y).is_zero()) else fmpq(0) for y in range(3)] for x in range(3)])
        parts.add(f"{name}: (5.37) = (5.29)", R537 == trilinear_529(T, u, u1, u2))
    u, u1, u2 = us
    k = [fmpq(1), fmpq(-2), fmpq(3), fmpq(5)]
    l1 = [u1.cross(Vector([1, k[0], k[1]])), u1.cross(Vector([k[2], -1, k[3]]))]
    l2 = [u2.cross(Vector([k[1], 1, k[2]])), u2.cross(Vector([1, k[3], -1]))]
    if all(not l.is_zero() for l in l1 + l2) and Matrix.from_rows(l1).rank() == 2 and Matrix.from_rows(l2).rank() == 2:
        parts.add("(5.33) vanishes for lines through u', u''",
                  all(point_line_line(T, u, a, b) == 0 for a in l1 for b in l2))
        rows = Matrix.from_rows([Vector([u[i] * a[q] * b[r] for i in range(3) for q in range(3) for r in range(3)])
                                 for a in l1 for b in l2])
        parts.add("two lines through each point: four independent relations", rows.rank() == 4)
    return parts.outcome()
