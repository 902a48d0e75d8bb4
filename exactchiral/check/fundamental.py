"""``check FILE --question fundamental-matrix``: the fundamental matrix of two views (seed 002 §2:3, (2.14)).

From correspondences (``image_points``, the two views chosen by ``pair``, default [0, 1]; or ``cameras`` with
``points``, projected exactly), by the rank r of the 8-point equation matrix A (2.17):

* r = 8: the exact F (the null vector of A), certificate: the null vector and a nonzero 8 x 8 minor of A;
* r = 9 (inconsistent, e.g. measured data): the normalised 8-point least-squares estimate (§2:3.4, isotropic,
  float) with ``"exact": false`` and its residuals; certificate: a nonzero 9 x 9 minor;
* r < 8 with N >= 8, or N < 7: ``degenerate`` names the configuration (collinear points, one homography relating
  all matches, repeated matches, a critical configuration) with its witness, and ``solutions`` spans the family
  (a basis of the null space); when r = 7 the singular members of the pencil are listed as well;
* exactly 7 correspondences (r = 7): the real roots of the cubic det(F1 + x F2), each an exact rational or an
  isolating interval, with F = F1 + x F2 at it (the 7-point solutions).

From two ``cameras`` alone: F by seed 002 (5.19).  F is always in the Hartley-Mundy convention ``u2^T F u1 = 0``
(u1 in the first view of ``pair``), scaled so that its first nonzero entry (row-major) is 1.

``checked`` is True only when the independent checker below (plain ``fractions.Fraction`` arithmetic and its own
determinants, nothing from exactchiral's numbers) re-verified the answer against the instance: every null vector
satisfies every correspondence, the minor is nonzero, the counts add up to 9, the cubic is det(F1 + x F2) at four
points, and each root interval brackets a sign change, as many as the cubic has distinct real roots.
"""

from __future__ import annotations

from fractions import Fraction

from ..errors import InputError
from ..numbers import Matrix, as_vector
from . import question

__all__ = ["fundamental_matrix_answer", "check_answer"]


# ---------------------------------------------------------------------------------------------------------------
# the instance -> two views of correspondences
# ---------------------------------------------------------------------------------------------------------------

def _views(inst) -> tuple:
    i, j = inst.get("pair", (0, 1))
    return i, j


def _correspondences(inst) -> list | None:
    """[(u1, u2)] for the two views of ``pair``: from image_points, or the cameras' images of points; None when
    only cameras are given."""
    i, j = _views(inst)
    if "image_points" in inst:
        out = []
        for k, corr in enumerate(inst["image_points"]):
            if len(corr) <= max(i, j):
                raise InputError(f"image_points[{k}]: {len(corr)} views, but pair asks for views {i} and {j}")
            for v in (i, j):
                if corr[v].is_zero():
                    raise InputError(f"image_points[{k}][{v}]: the zero vector is not an image point")
            out.append((corr[i], corr[j]))
        return out
    cams = inst["cameras"]
    if len(cams) <= max(i, j):
        raise InputError(f"cameras: {len(cams)} cameras, but pair asks for cameras {i} and {j} (give pair, or two "
                         "cameras)")
    if "points" not in inst:
        return None
    out = []
    for k, X in enumerate(inst["points"]):
        u1, u2 = cams[i] @ X, cams[j] @ X
        if u1.is_zero() or u2.is_zero():
            raise InputError(f"points[{k}] is the centre of camera {i if u1.is_zero() else j}: it has no image")
        out.append((u1, u2))
    return out


# ---------------------------------------------------------------------------------------------------------------
# the answer
# ---------------------------------------------------------------------------------------------------------------

def _from_cameras(inst) -> dict:
    from ..geometry import Camera
    from ..estimation.linear_fundamental import normalised_first_nonzero
    from ..tensors import fundamental_matrix

    i, j = _views(inst)
    A, B = Camera(inst["cameras"][i]), Camera(inst["cameras"][j])
    F = fundamental_matrix(A, B)
    if F.is_zero():
        raise InputError(f"cameras {i} and {j} have the same centre: their fundamental matrix is zero")
    F = normalised_first_nonzero(F)
    return {"F": F, "F_rank": F.rank(), "rank": None, "exact": True, "degenerate": None, "solutions": [{"F": F}],
            "source": "cameras", "residual": None}


def _pencil_solutions(pencil) -> list:
    import numpy as np

    from ..estimation.linear_fundamental import normalised_first_nonzero

    F1, F2 = pencil.F1.to_numpy(), pencil.F2.to_numpy()
    out = []
    for r in pencil.roots:
        x = r.exact if r.exact is not None else (r.interval[0] + r.interval[1]) / 2
        approx = F1 + float(x) * F2
        out.append({"cubic": list(pencil.cubic), "root": r.to_strings(), "combination": {"F1": 1, "F2": "x"},
                    "F": normalised_first_nonzero(pencil.member(r.exact)) if r.exact is not None else None,
                    "F_approx": (approx / np.abs(approx).max()).tolist()})
    if pencil.at_infinity and not pencil.all_singular:
        out.append({"cubic": list(pencil.cubic), "root": "infinity", "combination": {"F1": 0, "F2": 1},
                    "F": pencil.F2, "F_approx": pencil.F2.to_numpy().tolist()})
    return out


def _least_squares(pairs) -> dict:
    """The normalised 8-point estimate (float) of inconsistent correspondences, as exact rationals of its doubles."""
    import numpy as np

    from ..estimation.linear_fundamental import normalised_first_nonzero
    from ..floating import eight_point as ep

    for k, (u1, u2) in enumerate(pairs):
        if u1[2] == 0 or u2[2] == 0:
            raise InputError(f"correspondence {k}: a point at infinity; the normalised 8-point estimate (rank 9) needs "
                             "finite image points")
    a = np.array([[float(x) for x in u1] for u1, _ in pairs])
    b = np.array([[float(x) for x in u2] for _, u2 in pairs])
    Ff = ep.eight_point(a, b, "isotropic")
    F = normalised_first_nonzero(Matrix(Ff.tolist()))
    A = ep.design_matrix(a / a[:, 2:3], b / b[:, 2:3])
    fu = Ff.ravel() / np.linalg.norm(Ff)
    s = np.linalg.svd(A, compute_uv=False)
    return {"F": F, "residual": {
        "algebraic": float(np.linalg.norm(A @ fu)),
        "algebraic_note": "||A f|| with ||f|| = 1 and points scaled to w = 1",
        "least_singular_value": float(s[-1]),
        "sum_of_squares_exact": sum((_epsilon(F, u1, u2) ** 2 for u1, u2 in pairs), Fraction(0)),
        "mean_epipolar_distance_px": ep.mean_epipolar_distance(Ff, a, b)}}


def _epsilon(F, u1, u2) -> Fraction:
    f = [[Fraction(str(x)) for x in row] for row in F.to_strings()]
    a = [Fraction(str(x)) for x in as_vector(u1).to_strings()]
    b = [Fraction(str(x)) for x in as_vector(u2).to_strings()]
    return sum(b[r] * f[r][c] * a[c] for r in range(3) for c in range(3))


def fundamental_matrix_answer(inst) -> dict:
    """The answer dict of the question (module doc), with ``witness`` and ``certificate``."""
    from ..estimation.linear_fundamental import degeneracy, solve_linear
    from ..estimation.seven_point import singular_members

    pairs = _correspondences(inst)
    if pairs is None:
        return {"answer": _from_cameras(inst), "witness": None, "certificate": None}
    sol = solve_linear(pairs)
    n, r = len(pairs), sol.rank
    cert = {"null_vectors": list(sol.basis), "minor": {"rows": list(sol.minor_rows), "cols": list(sol.minor_cols)}}
    ans = {"F": None, "F_rank": None, "rank": r, "exact": True, "degenerate": None, "solutions": [],
           "source": "image_points" if "image_points" in inst else "cameras+points", "residual": None, "n": n}
    witness = None
    deg = degeneracy(pairs, r)
    if r == 9:
        ls = _least_squares(pairs)
        ans.update(F=ls["F"], F_rank=2, exact=False, residual=ls["residual"], solutions=[{"F": ls["F"]}])
        ans["F_rank_note"] = "the float estimate has rank 2 in floating point; its exact rational value need not"
        return {"answer": ans, "witness": None, "certificate": cert}
    if deg is not None:
        ans["degenerate"] = deg.reason
        ans["degenerate_kind"] = deg.kind
        witness = {"degenerate": deg.kind, "witness": deg.witness}
        ans["solutions"] = [{"F": F} for F in sol.basis]
    if r == 8:
        F = sol.basis[0]
        ans.update(F=F, F_rank=F.rank(), solutions=[{"F": F}])
        if F.rank() == 3:
            ans["note"] = ("the unique solution of A f = 0 is not singular: no fundamental matrix (rank 2) satisfies "
                           "all correspondences exactly")
    if r == 7:
        pencil = singular_members(sol.basis[0], sol.basis[1])
        sols = _pencil_solutions(pencil)
        ans["pencil"] = {"F1": pencil.F1, "F2": pencil.F2, "cubic": list(pencil.cubic),
                         "all_singular": pencil.all_singular}
        if deg is None:
            ans["solutions"] = sols
        else:
            ans["singular_solutions"] = sols
        if len(sols) == 1 and sols[0]["F"] is not None:
            ans["F"] = sols[0]["F"]
            ans["F_rank"] = ans["F"].rank()
    if "cameras" in inst and ans["F"] is not None:
        from ..numbers import projectively_equal

        cams = _from_cameras(inst)["F"]
        ans["agrees_with_cameras"] = projectively_equal(list(cams.flint.entries()), list(ans["F"].flint.entries()))
    return {"answer": ans, "witness": witness, "certificate": cert}


@question("fundamental-matrix", ("image_points|cameras",),
          "The fundamental matrix u2^T F u1 = 0 of two views (seed 002 §2:3): exact from correspondences of rank 8 "
          "(null-space certificate), the normalised 8-point estimate when inconsistent (rank 9, exact: false), the "
          "family and its cause when degenerate, the real solutions of the cubic for 7 correspondences; or from two "
          "cameras by (5.19)", optional=("pair", "points"))
def _fundamental(inst):
    out = fundamental_matrix_answer(inst)
    pairs = _correspondences(inst)
    out["checked"] = check_answer(inst, out, pairs)
    return out


# ---------------------------------------------------------------------------------------------------------------
# the independent checker: Fractions only
# ---------------------------------------------------------------------------------------------------------------

def _fr(x) -> Fraction:
    return Fraction(str(x))


def _vec(v) -> list:
    return [_fr(x) for x in (v.to_strings() if hasattr(v, "to_strings") else v)]


def _mat(M) -> list:
    return [[_fr(x) for x in row] for row in (M.to_strings() if hasattr(M, "to_strings") else M)]


def _eliminate(rows: list) -> tuple:
    """Gaussian elimination over Fraction: (rank, the product of the pivots with the sign of the row swaps)."""
    M = [list(r) for r in rows]
    rank, col, ncols, det = 0, 0, len(M[0]) if M else 0, Fraction(1)
    while rank < len(M) and col < ncols:
        piv = next((i for i in range(rank, len(M)) if M[i][col] != 0), None)
        if piv is None:
            col += 1
            continue
        if piv != rank:
            M[rank], M[piv] = M[piv], M[rank]
            det = -det
        det *= M[rank][col]
        for i in range(rank + 1, len(M)):
            f = M[i][col] / M[rank][col]
            if f:
                M[i] = [x - f * y for x, y in zip(M[i], M[rank])]
        rank += 1
        col += 1
    return rank, det


def _rank(rows: list) -> int:
    return _eliminate(rows)[0]


def _det(M: list) -> Fraction:
    rank, det = _eliminate(M)
    return det if rank == len(M) else Fraction(0)


def _row(u1, u2) -> list:
    a, b = _vec(u1), _vec(u2)
    return [b[r] * a[c] for r in range(3) for c in range(3)]   # coefficient of F[r][c] in u2^T F u1


def _residual(F: list, u1, u2) -> Fraction:
    return sum(x * y for x, y in zip(_row(u1, u2), [F[r][c] for r in range(3) for c in range(3)]))


def _det3_pencil(F1: list, F2: list, x: Fraction) -> Fraction:
    return _det([[F1[i][j] + x * F2[i][j] for j in range(3)] for i in range(3)])


def _poly(coeffs: list, x: Fraction) -> Fraction:
    return sum(c * x ** k for k, c in enumerate(coeffs))


def _distinct_real_roots(c: list) -> int:
    """Distinct real roots of the polynomial with coefficients c (degree <= 3), independently of the solver."""
    while c and c[-1] == 0:
        c = c[:-1]
    deg = len(c) - 1
    if deg <= 0:
        return 0
    if deg == 1:
        return 1
    if deg == 2:
        disc = c[1] ** 2 - 4 * c[2] * c[0]
        return 2 if disc > 0 else 1 if disc == 0 else 0
    d, cc, b, a = c
    disc = 18 * a * b * cc * d - 4 * b ** 3 * d + b * b * cc * cc - 4 * a * cc ** 3 - 27 * a * a * d * d
    if disc != 0:
        return 3 if disc > 0 else 1
    # a repeated root: three equal (p' and p'' share it) or one double and one simple
    return 1 if b * b == 3 * a * cc else 2


def _check_pencil(pencil: dict, solutions: list) -> bool:
    F1, F2, cubic = _mat(pencil["F1"]), _mat(pencil["F2"]), [_fr(x) for x in pencil["cubic"]]
    pts = [Fraction(0), Fraction(1), Fraction(-1), Fraction(2)]
    vals = [_det3_pencil(F1, F2, x) for x in pts]
    cub = [_poly(cubic, x) for x in pts]
    if pencil["all_singular"]:
        return all(v == 0 for v in vals)
    ratios = {c / v for c, v in zip(cub, vals) if v != 0}
    if any((v == 0) != (c == 0) for c, v in zip(cub, vals)) or len(ratios) != 1 or next(iter(ratios)) <= 0:
        return False
    finite_roots = [s for s in solutions if s["root"] != "infinity"]
    intervals = []
    for s in finite_roots:
        lo, hi = _fr(s["root"]["interval"][0]), _fr(s["root"]["interval"][1])
        if s["root"]["exact"] is not None:
            r = _fr(s["root"]["exact"])
            if not (lo == hi == r and _poly(cubic, r) == 0 and _det3_pencil(F1, F2, r) == 0):
                return False
        elif not (lo < hi and _poly(cubic, lo) * _poly(cubic, hi) < 0):
            return False
        intervals.append((lo, hi))
    intervals.sort()
    if any(a[1] >= b[0] for a, b in zip(intervals, intervals[1:])):
        return False
    # a sign change brackets an odd number of roots; disjoint intervals as many as the distinct real roots
    if len(intervals) != _distinct_real_roots(cubic):
        return False
    at_inf = any(s["root"] == "infinity" for s in solutions)
    return at_inf == (cubic[3] == 0) and (not at_inf or _det(F2) == 0)


def _camera_check(inst, F: list) -> bool:
    """F from two cameras: rank 2, both epipoles (images of the Cramer centres) in its null spaces, and
    u2^T F u1 = 0 on the images of five points in general position."""
    i, j = _views(inst)
    A, B = _mat(inst["cameras"][i]), _mat(inst["cameras"][j])

    def centre(P):
        return [(-1) ** (k + 1) * _det([[P[r][c] for c in range(4) if c != k] for r in range(3)]) for k in range(4)]

    def image(P, X):
        return [sum(P[r][c] * X[c] for c in range(4)) for r in range(3)]

    e1, e2 = image(A, centre(B)), image(B, centre(A))
    Fe = [sum(F[r][c] * e1[c] for c in range(3)) for r in range(3)]
    eF = [sum(e2[r] * F[r][c] for r in range(3)) for c in range(3)]
    five = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, 1, 1, 1]]
    ok = all(_residual(F, image(A, X), image(B, X)) == 0 for X in five)
    return _rank(F) == 2 and not any(Fe) and not any(eF) and ok


def check_answer(inst, out: dict, pairs) -> bool:
    """Re-verify an answer of :func:`fundamental_matrix_answer` from the instance alone (module doc)."""
    ans, cert = out["answer"], out.get("certificate")
    if pairs is None:
        return _camera_check(inst, _mat(ans["F"]))
    rows = [_row(u1, u2) for u1, u2 in pairs]
    nulls = [_mat(F) for F in cert["null_vectors"]]
    flat = [[F[r][c] for r in range(3) for c in range(3)] for F in nulls]
    if any(not any(f) for f in flat) or (flat and _rank(flat) != len(flat)):
        return False
    if any(_residual(F, u1, u2) != 0 for F in nulls for u1, u2 in pairs):
        return False
    mr, mc = cert["minor"]["rows"], cert["minor"]["cols"]
    r = ans["rank"]
    if len(mr) != r or len(mc) != r or len(flat) != 9 - r:
        return False
    if r and _det([[rows[i][j] for j in mc] for i in mr]) == 0:
        return False
    if r == 9:
        F = _mat(ans["F"])
        return _fr(ans["residual"]["sum_of_squares_exact"]) == sum((_residual(F, u1, u2) ** 2 for u1, u2 in pairs),
                                                                   Fraction(0))
    if r == 8:
        F = [[x for x in row] for row in _mat(ans["F"])]
        if _rank([[F[a][b] for a in range(3) for b in range(3)], flat[0]]) != 1:
            return False
        return ans["F_rank"] == _rank(F)
    if r == 7:
        sols = ans.get("solutions") if ans["degenerate"] is None else ans.get("singular_solutions")
        pencil = ans["pencil"]
        return _mat(pencil["F1"]) == nulls[0] and _mat(pencil["F2"]) == nulls[1] and _check_pencil(pencil, sols)
    return ans["degenerate"] is not None and len(ans["solutions"]) == 9 - r
