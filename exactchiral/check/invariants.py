"""Seed 002 Part III's questions: projective invariants of six points and of four lines, from the 3-D
configuration or from two views and F (:mod:`exactchiral.invariants`).

* ``six-point-invariants`` — ``points`` (six homogeneous 4-vectors), or ``F`` and ``image_points`` (six
  correspondences [u1, u2] with u2^T F u1 = 0 exactly; the points are then reconstructed, §3:1's strategy), or
  ``cameras`` (two or more) and ``image_points`` (triangulated exactly in those cameras);
* ``four-line-invariants`` — ``lines`` (each by two points), ``line_planes`` (each by two planes), or ``F`` and
  ``image_lines`` (four lines, each [l1, l2] in the two views), or ``cameras`` and ``image_lines`` (one image
  line per camera; the back-projected planes P_i^T l_i must meet in a line).

Degenerate configurations get an answer whose ``degenerate`` field names the failure; malformed input (a wrong
count, dependent vectors, a correspondence violating the epipolar constraint) is an InputError naming the field.
``checked`` is true only when the answer was re-verified by a different computation (see each question).
"""

from __future__ import annotations

from itertools import combinations

from ..errors import InputError
from ..numbers import Matrix, Vector, projectively_equal
from . import question

SIX_CONVENTION = ("frame_coordinates: the sixth point in the frame where points 1..5 are e1, e2, e3, e4, (1,1,1,1), "
                  "scaled so that its first nonzero coordinate is 1; cross_ratios['ij|klmn'] (1-based, k<l<m<n the "
                  "other points): the cross ratio of the planes through the line x_i x_j and x_k, x_l, x_m, x_n, "
                  "[ijkl][ijmn] / ([ijkm][ijln]) with [abcd] = det[x_a; x_b; x_c; x_d] (null where the denominator "
                  "is 0); twisted_cubic_parameters: points 1, 2, 3 at 0, 1, infinity")
LINE_CONVENTION = ("I = (|12||34|, |13||24|, |14||23|) (3.7), |ij| = det[a_i; b_i; a_j; b_j], scaled so that its "
                   "first nonzero entry is 1; the transversal invariants alpha, beta (cross ratios "
                   "[p1p2][p3p4] / ([p1p3][p2p4]) of the points where lines 1..4 meet a transversal) are the roots of "
                   "quadratic[0] z^2 + quadratic[1] z + quadratic[2] = I2 z^2 - (I1 + I2 - I3) z + I1 (ERRATA E90)")


# --- six points ----------------------------------------------------------------------------------------------------

def _correspondences(inst, key: str, count: int, views: int = 2, with_what: str = "F") -> list:
    """The ``count`` entries of ``key``, each a list of ``views`` nonzero 3-vectors (InputError naming the field)."""
    if key not in inst:
        raise InputError(f"{key}: needed with {with_what} ({count} entries, each one 3-vector per view)")
    items = inst[key]
    if len(items) != count:
        raise InputError(f"{key}: expected {count} entries, got {len(items)}")
    for k, it in enumerate(items):
        if len(it) != views:
            raise InputError(f"{key}[{k}]: expected {'two' if views == 2 else views} 3-vectors (one per view), got "
                             f"{len(it)}")
        for v, vec in enumerate(it):
            if vec.is_zero():
                raise InputError(f"{key}[{k}][{v}]: the zero vector is not an image {'point' if 'point' in key else 'line'}")
    return items


def _pairs(items) -> tuple:
    return [it[0] for it in items], [it[1] for it in items]


def _cameras(inst) -> list:
    cams = inst["cameras"]
    if len(cams) < 2:
        raise InputError(f"cameras: two or more views are needed, got {len(cams)}")
    for k, M in enumerate(cams):
        if M.rank() != 3:
            raise InputError(f"cameras[{k}]: a camera has rank 3, this one has rank {M.rank()}")
    return cams


def _triangulate_all(cams, us, k: int) -> Vector:
    """The point seen as us[i] by cams[i]: the nullspace of the stacked [u_i]_x P_i."""
    from ..invariants.degenerate import DegenerateConfiguration
    from ..tensors import skew

    A = Matrix.from_rows([r for P, u in zip(cams, us) for r in (skew(u) @ P).rows()])
    ker = A.nullspace()
    if not ker:
        raise InputError(f"image_points[{k}]: no point of P^3 projects to these image points in the given cameras")
    if len(ker) > 1:
        raise DegenerateConfiguration(f"correspondence {k + 1}: its rays coincide (a point on the baseline), so the "
                                      "views do not determine it")
    return ker[0]


def _each(fn, firsts, seconds) -> tuple:
    """[fn(k, x_k, y_k)] with None where the configuration is degenerate, and the first such reason."""
    from ..invariants.degenerate import DegenerateConfiguration

    out, why = [], None
    for k, (x, y) in enumerate(zip(firsts, seconds)):
        try:
            out.append(fn(k, x, y))
        except DegenerateConfiguration as e:
            why = why or e.reason
            out.append(None)
    return out, why


def _six_from(inst) -> dict:
    """The six points: given, or reconstructed from F and the correspondences."""
    from ..invariants.two_views import check_correspondences, realization, triangulate

    if "points" in inst:
        pts = inst["points"]
        if len(pts) != 6:
            raise InputError(f"points: six-point-invariants needs exactly 6 points, got {len(pts)}")
        for k, p in enumerate(pts):
            if p.is_zero():
                raise InputError(f"points[{k}]: the zero vector is not a point")
        return {"points": pts, "source": "points"}
    if "F" not in inst:
        cams = _cameras(inst)
        items = _correspondences(inst, "image_points", 6, len(cams), "cameras")
        pts, why = _each(lambda k, us, _: _triangulate_all(cams, us, k), items, items)
        return {"points": pts, "source": "cameras", "cameras": cams, "images": items, "undetermined": why}
    us, vs = _pairs(_correspondences(inst, "image_points", 6))
    F = check_correspondences(inst["F"], us, vs, "image_points")
    P, P2 = realization(F)
    pts, why = _each(lambda k, u, v: triangulate(P, P2, u, v, k), us, vs)
    return {"points": pts, "source": "F", "F": F, "P": P, "P2": P2, "us": us, "vs": vs, "undetermined": why}


def _candidate_lines() -> list:
    """Fixed lines used to re-check pencil cross ratios (the first one skew to the axis is used)."""
    vs = [Vector(v) for v in ([1, 2, 3, 5], [7, -1, 2, 3], [2, -3, 5, 1], [-4, 1, 6, 9], [3, 8, -2, 7],
                              [5, 5, -7, 2])]
    return [(vs[i], vs[j]) for i, j in combinations(range(len(vs)), 2)]


def _recheck_pencils(pts, crs: dict) -> bool:
    """Each cross ratio again, as the seed defines it: the points where a line skew to the axis meets the four
    planes; a null one by its denominator, a product of two determinants (fmpq_mat)."""
    from ..invariants.six_points import pencil_cross_ratio_via_line

    lines = _candidate_lines()
    for key, val in crs.items():
        base, rest = key.split("|")
        i, j = int(base[0]) - 1, int(base[1]) - 1
        ks = [int(c) - 1 for c in rest]
        if val is None:
            d1 = Matrix.from_rows([pts[i], pts[j], pts[ks[0]], pts[ks[2]]]).det()
            d2 = Matrix.from_rows([pts[i], pts[j], pts[ks[1]], pts[ks[3]]]).det()
            if d1 * d2 != 0:
                return False
            continue
        ln = next((l for l in lines if Matrix.from_rows([pts[i], pts[j], l[0], l[1]]).det() != 0), None)
        if ln is None or pencil_cross_ratio_via_line(pts, i, j, ks, ln) != val:
            return False
    return True


def _frame_recheck(pts, B, y) -> bool:
    e = [Vector([int(r == c) for r in range(4)]) for c in range(4)] + [Vector([1, 1, 1, 1]), y]
    return B.det() != 0 and all(projectively_equal(B @ v, p) for v, p in zip(e, pts))


@question("six-point-invariants", ("points|F|cameras",),
          "Projective invariants of six points of P^3 (seed 002 §3:1.1): the sixth point's frame coordinates, the 15 "
          "pencil-of-planes cross ratios and the twisted-cubic parameters; from `points`, or from `F` and six "
          "`image_points` correspondences (reconstructed exactly), or from `cameras` and six `image_points`; "
          "degenerate configurations are named",
          optional=("image_points",))
def _six_point_invariants(inst):
    from ..invariants.degenerate import dependent_subset, general_position_failure, rank_of
    from ..invariants.normal_curves import rational_normal_curve
    from ..invariants.six_points import frame_failure, frame_matrix, normalise_first_nonzero, pencil_cross_ratios
    from ..invariants.degenerate import DegenerateConfiguration

    data = _six_from(inst)
    pts = data["points"]
    witness = {"points": pts if data["source"] != "points" else None}
    if data["source"] == "F":
        witness["cameras"] = [data["P"], data["P2"]]
    if data.get("undetermined"):
        ans = {"frame_coordinates": None, "cross_ratios": None, "twisted_cubic_parameters": None,
               "degenerate": data["undetermined"], "convention": SIX_CONVENTION}
        return {"answer": ans, "witness": witness, "checked": False}
    degenerate = general_position_failure(pts)
    why_frame = frame_failure(pts)
    y = B = None
    if why_frame is None:
        B = frame_matrix(pts)
        y = normalise_first_nonzero(B.solve(pts[5]))
    crs = pencil_cross_ratios(pts)
    try:
        curve = rational_normal_curve(pts)
        tc = {str(k + 1): v for k, v in curve.parameters().items()}
    except DegenerateConfiguration:
        curve, tc = None, None
    witness["frame_matrix"] = B
    checked = _recheck_pencils(pts, crs)
    if y is not None:
        checked = checked and _frame_recheck(pts, B, y)
    else:
        d = dependent_subset(pts[:5])
        checked = checked and d is not None and rank_of([pts[k] for k in d[0]]) < d[1]
    if degenerate is not None:
        d = dependent_subset(pts)
        checked = checked and d is not None and rank_of([pts[k] for k in d[0]]) < d[1]
        witness["dependent_points"] = [k + 1 for k in d[0]] if d else None
    if curve is not None:
        checked = checked and all(curve.on_curve())
    if data["source"] == "F":
        from ..tensors import fundamental_matrix

        Fr = fundamental_matrix(data["P"], data["P2"])
        checked = checked and projectively_equal(Vector(Fr.entries()), Vector(data["F"].entries())) and all(
            projectively_equal(data["P"] @ x, u) and projectively_equal(data["P2"] @ x, v)
            for x, u, v in zip(pts, data["us"], data["vs"]))
    if data["source"] == "cameras":
        checked = checked and all(projectively_equal(P @ x, u) for x, us in zip(pts, data["images"])
                                  for P, u in zip(data["cameras"], us))
    ans = {"frame_coordinates": y, "cross_ratios": crs, "twisted_cubic_parameters": tc, "degenerate": degenerate,
           "convention": SIX_CONVENTION}
    return {"answer": ans, "witness": witness, "checked": bool(checked)}


# --- four lines ----------------------------------------------------------------------------------------------------

def _lines_from(inst) -> dict:
    from ..invariants.degenerate import rank_of
    from ..invariants.two_views import line_from_two_views, realization

    for key, kind in (("lines", "points"), ("line_planes", "planes")):
        if key in inst:
            ls = inst[key]
            if len(ls) != 4:
                raise InputError(f"{key}: four-line-invariants needs exactly 4 lines, got {len(ls)}")
            for k, (a, b) in enumerate(ls):
                if rank_of([a, b]) < 2:
                    raise InputError(f"{key}[{k}]: its two vectors are dependent, so they span no line")
            return {"lines": [tuple(l) for l in ls], "kind": kind}
    if "F" not in inst:
        cams = _cameras(inst)
        items = _correspondences(inst, "image_lines", 4, len(cams), "cameras")
        out, why = _each(lambda k, ls, _: _line_from_views(cams, ls, k), items, items)
        return {"lines": out, "kind": "planes", "cameras": cams, "undetermined": why}
    l1, l2 = _pairs(_correspondences(inst, "image_lines", 4))
    F = inst["F"]
    if F.rank() != 2:
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    P, P2 = realization(F)
    out, why = _each(lambda k, a, b: line_from_two_views(P, a, P2, b, k), l1, l2)
    return {"lines": out, "kind": "planes", "F": F, "P": P, "P2": P2, "l1": l1, "l2": l2, "undetermined": why}


def _line_from_views(cams, ls, k: int) -> tuple:
    """Lemma 3.1 in every view: the planes P_i^T l_i meet in the 3-D line (rank 2); two of them represent it."""
    from ..invariants.degenerate import DegenerateConfiguration, rank_of

    planes = [P.T @ l for P, l in zip(cams, ls)]
    r = rank_of(planes)
    if r > 2:
        raise InputError(f"image_lines[{k}]: the back-projected planes P_i^T l_i do not meet in a line (rank {r}): "
                         "the image lines do not correspond")
    if r < 2:
        raise DegenerateConfiguration(f"line {k + 1}: its back-projected planes coincide (the line lies in a plane "
                                      "through the camera centres), so the views do not determine it")
    a = planes[0]
    b = next(p for p in planes[1:] if rank_of([a, p]) == 2)
    return a, b


def _plucker_I(point_lines) -> Vector:
    """(3.7) through Plücker coordinates and the reciprocal product (not through 4x4 determinants)."""
    from ..invariants.transversals import plucker, reciprocal

    L = [plucker(a, b) for a, b in point_lines]
    r = {(i, j): reciprocal(L[i], L[j]) for i, j in combinations(range(4), 2)}
    return Vector([r[0, 1] * r[2, 3], r[0, 2] * r[1, 3], r[0, 3] * r[1, 2]])


def _root_json(root):
    u, v = root
    if v == 0:
        return "infinity"
    return u / v


def _transversal_answer(In) -> dict:
    from ..invariants.transversals import invariant_quadratic

    Q = invariant_quadratic(In)
    rj = {"quadratic": list(Q.coefficients), "discriminant": Q.discriminant, "kind": Q.roots.kind}
    if Q.roots.kind in ("rational", "double"):
        rj["roots"] = [_root_json(r) for r in Q.roots.roots]
    elif Q.roots.kind in ("real", "complex"):
        rj["roots"] = None
        rj["exact_roots"] = [{"a": (r[0] / r[1]).a, "b": (r[0] / r[1]).b, "D": Q.roots.field.D, "form": "a + b sqrt(D)"}
                             for r in Q.roots.roots]
        rj["intervals"] = [[lo, hi] for lo, hi in Q.intervals] if Q.intervals else None
    return rj, Q


@question("four-line-invariants", ("lines|line_planes|F|cameras",),
          "Invariants of four lines of P^3 (seed 002 §3:1.2): the vector I of (3.7) normalised, I1, I2, I3, the "
          "meeting pairs, the degenerate case (I = 0) named, and the quadratic whose roots are the transversal "
          "cross ratios (exact roots, a + b sqrt(D) forms, isolating intervals); from `lines` (point pairs), "
          "`line_planes` (plane pairs), `F` with four `image_lines` [l1, l2], or `cameras` with four `image_lines`",
          optional=("image_lines",))
def _four_line_invariants(inst):
    from ..invariants import four_lines as fl
    from ..invariants.degenerate import DegenerateConfiguration
    from ..invariants.transversals import transversals

    data = _lines_from(inst)
    if data.get("undetermined"):
        ans = {"I": None, "degenerate": data["undetermined"], "convention": LINE_CONVENTION}
        return {"answer": ans, "witness": None, "checked": False}
    ls = data["lines"]
    point_lines = ls if data["kind"] == "points" else [fl.dual_line(l) for l in ls]
    I = fl.invariant_vector(ls)
    In = fl.normalised(I)
    meet = [[i + 1, j + 1] for i, j in fl.meeting_pairs(ls)]
    ans = {"I": In, "I1": fl.I1(ls), "I2": fl.I2(ls), "I3": fl.I3(ls), "meeting_pairs": meet,
           "degenerate": None, "transversal_invariants": None, "convention": LINE_CONVENTION}
    witness = {"lines_as_points": point_lines if data["kind"] == "planes" else None}
    if data.get("F") is not None:
        witness["cameras"] = [data["P"], data["P2"]]
    Ip = _plucker_I(point_lines)
    checked = projectively_equal(Ip, I) if In is not None else Ip.is_zero()
    if In is None:
        ans["degenerate"] = fl.degeneracy(point_lines)
    else:
        tj, Q = _transversal_answer(In)
        ans["transversal_invariants"] = tj
        try:
            T = transversals(point_lines)
            checked = checked and all(Q.vanishes_at(m.cross_ratio) for m in T.members if m.cross_ratio is not None) \
                and all(m.meets_all(point_lines) for m in T.members)
            witness["transversal_kind"] = T.kind
        except DegenerateConfiguration as e:  # meeting lines: the transversal construction does not apply
            witness["transversals"] = f"not computed: {e.reason}"
    if data.get("F") is not None:
        from ..invariants.double_algebra import image_invariant_vector

        Ii = image_invariant_vector(data["F"], data["l1"], data["l2"])
        checked = checked and (projectively_equal(Ii, I) if In is not None else Ii.is_zero())
    return {"answer": ans, "witness": witness, "checked": bool(checked)}
