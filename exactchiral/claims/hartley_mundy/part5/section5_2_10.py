"""Seed 002 (Hartley & Mundy) Part V §5:2.10 "Lines specified by several points": the least-squares line of several
image points, and its replacement in the line equations (5.6) by two weighted points (5.13).

Exact, in Q(sqrt(Delta)) (:mod:`exactchiral.estimation.line_fit`).  Extraction garble (not an erratum): the text
prints ``E - xi_0 J = V diag(r, 0, 0) V^T + V diag(s, 0, 0) V^T``; the second term is ``V diag(0, s, 0) V^T``, as the
next line (``r v_1 v_1^T + s v_2 v_2^T``) says.  J (not defined in the text) is diag(1, 1, 0), from the displayed
derivative ``2 E lambda - xi (2 lambda_1, 2 lambda_2, 0)^T``.  The printed "E is positive-definite" fails for exactly
collinear points (E121).
"""

from __future__ import annotations

from flint import fmpq

from ....errors import InputError
from ....estimation.line_fit import (QuadraticNumber, is_positive_definite, least_squares_line, scatter_matrix,
                                     sum_of_squares)
from ....numbers import Matrix, Vector
from ....tensors import trifocal_tensor
from ....tensors.instances import draw_int, generic_cameras
from ..._shapes import Parts, checks_under
from ...base import Erratum, FloatOutcome, Outcome
from ._common import _src

__all__ = ["gen_points", "check_line_from_points"]

KINDS = ("collinear", "near-collinear", "scattered", "two-points", "isotropic", "collinear-world-line")


def _rational(src, h=20):
    return fmpq(draw_int(src, -h, h), draw_int(src, 1, 4))


def gen_points(src):
    """Image points (u^3 = 1) of a drawn kind: exactly collinear (3-8 points on a random line), near-collinear
    (perturbed by small rationals), scattered, two points, isotropic (the corners of a square about a centre: a
    double root, no unique best line), or the exact images in view 1 of points of a world line (with the three
    cameras and the line's images in views 2, 3, for the equations (5.13))."""
    kind = KINDS[draw_int(src, 0, len(KINDS) - 1)]
    inst = {"kind": kind}
    if kind == "collinear-world-line":
        cams = generic_cameras(src, 3)
        while True:
            X = Vector([draw_int(src, -9, 9) for _ in range(3)] + [1])
            Y = Vector([draw_int(src, -9, 9) for _ in range(3)] + [1])
            ims = [[P.matrix @ Z for Z in (X, Y)] for P in cams]
            if all(a[2] != 0 and b[2] != 0 and not a.cross(b).is_zero() for a, b in ims):
                break
        pts = []
        for k in range(draw_int(src, 3, 6)):
            Z = X * (k + 1) + Y * draw_int(src, 1, 4)
            u = cams[0].matrix @ Z
            if u[2] != 0:
                pts.append(u / u[2])
        inst.update(cameras=cams, lines=[a.cross(b) for a, b in ims])
    elif kind == "isotropic":
        c = Vector([_rational(src), _rational(src), 1])
        a = fmpq(draw_int(src, 1, 5))
        pts = [c + Vector([a, a, 0]), c + Vector([-a, a, 0]), c + Vector([a, -a, 0]), c + Vector([-a, -a, 0])]
    elif kind == "scattered":
        pts = [Vector([_rational(src), _rational(src), 1]) for _ in range(draw_int(src, 3, 7))]
    else:
        p = Vector([_rational(src), _rational(src), 1])
        d = Vector([draw_int(src, -5, 5), draw_int(src, -5, 5), 0])
        while d.is_zero():
            d = Vector([draw_int(src, -5, 5), draw_int(src, -5, 5), 0])
        n = 2 if kind == "two-points" else draw_int(src, 3, 8)
        pts = [p + d * fmpq(draw_int(src, -6, 6), draw_int(src, 1, 3)) for _ in range(n)]
        if kind == "near-collinear":
            pts = [u + Vector([fmpq(draw_int(src, -3, 3), 50), fmpq(draw_int(src, -3, 3), 50), 0]) for u in pts]
    inst["points"] = pts
    return inst


def _unique_line(inst) -> bool:
    """The hypothesis: the points determine a unique best line (det(E - xi J) has a simple least root: the
    discriminant is positive; at least two distinct points)."""
    pts = inst["points"]
    if len({tuple(u) for u in pts}) < 2:
        return False
    try:
        least_squares_line(pts)
    except InputError:
        return False
    return True


def _probe_lines(fit) -> list:
    """A few rational lines (not the best one) for comparisons."""
    return [Vector([1, 0, 0]), Vector([0, 1, 0]), Vector([1, 1, -3]), Vector([2, -1, 5]), Vector([-3, 4, 1])]


def printed_pd(inst) -> Outcome:
    """The matrix E = (sum_i u_i u_i^T) is positive-definite and symmetric.

    As printed: 'The matrix E = sum_i u_i u_i^T is positive-definite and symmetric' - Sylvester's criterion on the
    instance's E (exact)."""
    E = scatter_matrix(inst["points"])
    ok = E == E.T and is_positive_definite(E)
    return Outcome(ok, f"E = {E.to_strings()} is " + ("" if ok else "not ") + f"positive definite (det E = {E.det()})",
                   {"E": E, "det": E.det()})


def witness_pd() -> dict:
    """Three collinear points (0, 0), (1, 1), (2, 2)."""
    return {"kind": "collinear", "points": [Vector([0, 0, 1]), Vector([1, 1, 1]), Vector([2, 2, 1])]}


def float_line_fit(inst):
    """numpy: the eigen-decomposition E - xi_0 J = V diag(r, s, 0) V^T of the report; its xi_0 against the exact
    one, and the printed identity sum (u^T l)^2 = xi_0 + (sqrt(r) v_1^T l)^2 + (sqrt(s) v_2^T l)^2 at probe lines."""
    import numpy as np

    from ....floating.three_view import line_from_points

    if not _unique_line(inst):
        return None
    fit = least_squares_line(inst["points"])
    fl = line_from_points(np.array([[float(x) for x in u] for u in inst["points"]]))
    err = abs(fl["xi0"] - float(fit.xi0)) / max(1.0, abs(float(fit.xi0)))
    worst = 0.0
    for l in _probe_lines(fit):
        ln = np.array([float(x) for x in l]) / np.hypot(float(l[0]), float(l[1]))
        lhs = float(sum_of_squares(inst["points"], l))
        rhs = fl["xi0"] + float((fl["points"] @ ln) @ (fl["points"] @ ln))
        worst = max(worst, abs(lhs - rhs) / max(1.0, abs(lhs)))
    return FloatOutcome(err < 1e-9 and worst < 1e-9, f"xi_0 relative error {err:.1e}; printed identity with the "
                                                     f"eigenvectors: worst relative error {worst:.1e}")


@checks_under("hartley-mundy/section-5.2.10/line-from-points", _src("§5:2.10", "(5.13)"), "algorithm",
              generate=gen_points, hypothesis=_unique_line, default_instances=24, float_check=float_line_fit,
              erratum=Erratum(
                  corrected="E is symmetric and positive semi-definite; it is positive definite iff the points are "
                            "not all collinear (exactly collinear points, the noise-free case, give det E = 0 and "
                            "xi_0 = 0).  The rest of §5:2.10 holds for every point set with a unique best line.",
                  errata_id="E121 seed 002 §5:2.10: E is not positive definite for collinear points", kind="reading",
                  printed_check=printed_pd, witness=witness_pd))
def check_line_from_points(inst) -> Outcome:
    """For points u_i (u^3 = 1) and lines with lambda_1^2 + lambda_2^2 = 1, the sum of squared distances is lambda^T E
    lambda, E = sum u_i u_i^T positive-definite and symmetric; the best line is the null vector of E - xi_0 J for the
    minimum root xi_0 of det(E - xi J) = 0; E - xi_0 J = V diag(r, s, 0) V^T with r, s > 0, so sum (u_i^T lambda)^2 =
    xi_0 + (sqrt(r) v_1^T lambda)^2 + (sqrt(s) v_2^T lambda)^2 and the line equations (5.6) may use the two weighted
    points (5.13).

    Exactly, in Q(sqrt(Delta)): xi_0 = (-c_1 - sqrt(Delta)) / (2 c_2) is a root of det(E - xi J) and the smaller
    one; R = E - xi_0 J has trace > 0, e_2 > 0, det 0 (positive semi-definite of rank 2: r, s > 0); its null vector
    lambda_0 attains lambda_0^T E lambda_0 = xi_0 lambda_0^T J lambda_0 and every probe line has a larger sum of
    squared distances (the minimum); R = d_1 l_1 l_1^T + d_2 l_2 l_2^T with d_1, d_2 > 0, so for every line
    sum (u_i^T lambda)^2 = xi_0 lambda^T J lambda + d_1 (l_1^T lambda)^2 + d_2 (l_2^T lambda)^2 (the reduction (5.13)
    to two weighted points; the report's orthogonal V is another factorisation of the same R); E is positive definite
    iff the points are not all collinear (corrected statement); for the images of a world line xi_0 = 0, the weighted
    points lie on the line, and their equations (5.13) u (x) l' (x) l'' vanish on T."""
    pts = inst["points"]
    fit = least_squares_line(pts)
    c2, c1, c0 = fit.coefficients
    d = fit.discriminant
    xi = fit.xi0
    parts = Parts({"kind": inst["kind"], "points": len(pts), "xi0": xi, "discriminant": d})
    parts.add("xi_0 is a root of det(E - xi J)", (c2 * xi * xi + c1 * xi + c0).is_zero())
    other = (QuadraticNumber(-c1, 0, d) + QuadraticNumber(0, 1, d)) / (2 * c2)
    parts.add("xi_0 is the least root", (other - xi).sign() > 0)
    tr, e2, det = fit.invariants
    parts.add("E - xi_0 J positive semi-definite of rank 2 (trace > 0, e_2 > 0, det = 0: r, s > 0)",
              tr.sign() > 0 and e2.sign() > 0 and det.is_zero())
    lam = fit.line
    E = fit.E
    qE = sum((lam[i] * E[i, j] * lam[j] for i in range(3) for j in range(3)), QuadraticNumber(0, 0, d))
    qJ = lam[0] * lam[0] + lam[1] * lam[1]
    parts.add("the null vector attains the minimum xi_0", (qE - xi * qJ).is_zero() and qJ.sign() > 0)
    probes = _probe_lines(fit)
    parts.add("every probe line has a sum of squares >= xi_0",
              all((QuadraticNumber(sum_of_squares(pts, l), 0, d) - xi).sign() >= 0 for l in probes))
    (d1, l1), (d2, l2) = fit.weighted_points
    recon = all((fit.R[i][j] - d1 * l1[i] * l1[j] - d2 * l2[i] * l2[j]).is_zero() for i in range(3) for j in range(3))
    parts.add("E - xi_0 J = d_1 l_1 l_1^T + d_2 l_2 l_2^T with d_1, d_2 > 0", recon and d1.sign() > 0 and d2.sign() > 0)
    ok_id = True
    for l in probes:
        lhs = sum((u.dot(l) ** 2 for u in pts), fmpq(0))
        a = sum((l1[k] * l[k] for k in range(3)), QuadraticNumber(0, 0, d))
        b = sum((l2[k] * l[k] for k in range(3)), QuadraticNumber(0, 0, d))
        ok_id = ok_id and (xi * (l[0] * l[0] + l[1] * l[1]) + d1 * a * a + d2 * b * b - lhs).is_zero()
    parts.add("sum (u^T l)^2 = xi_0 l^T J l + d_1 (l_1^T l)^2 + d_2 (l_2^T l)^2 (two weighted points)", ok_id)
    collinear = Matrix.from_rows(pts).rank() <= 2
    parts.add("E positive definite iff the points are not all collinear", is_positive_definite(E) == (not collinear))
    if inst["kind"] == "collinear-world-line":
        parts.add("collinear: xi_0 = 0", xi.is_zero())
        true_line = pts[0].cross(pts[1])
        on = all(sum((lk[k] * true_line[k] for k in range(3)), QuadraticNumber(0, 0, d)).is_zero() for _, lk in
                 fit.weighted_points)
        parts.add("the weighted points lie on the line", on)
        T = trifocal_tensor(*inst["cameras"])
        _, l2v, l3v = inst["lines"]
        eqs = [sum((lk[i] * l2v[q] * l3v[r] * T[i, q, r] for i in range(3) for q in range(3) for r in range(3)),
                   QuadraticNumber(0, 0, d)) for _, lk in fit.weighted_points]
        parts.add("the equations (5.13) (5.6 at the weighted points) vanish on T", all(e.is_zero() for e in eqs))
    return parts.outcome()
