"""Transformational invariance of the seven triangulation methods (seed 002 §2:4.1, §2:4.4, §2:4.8), decided per
instance: is ``tau(u, u', P, P') = H^{-1} tau(u, u', P H^{-1}, P' H^{-1})`` (equality in P^3)?

:func:`invariance_verdict` answers for one method, one correspondence and one H, with how it knows:

* **Poly, Poly-Abs** (exact, for every t): F(P H^{-1}, P' H^{-1}) is a multiple of F(P, P'), so the pencil gives the
  same pair of lines for every t and both costs are the same functions of t (``N_k D_k^H = N_k^H D_k`` as
  polynomials) -- the same optimum -- and the triangulation polynomials satisfy ``X_H(t) ~ H X(t)`` identically
  (every 2 x 2 minor of [X_H(t), H X(t)] is the zero polynomial, :func:`.triangulation.triangulation_polynomials`).
* **Linear-LS, Mid-point** (exact): both answers are rational; compared projectively.
* **Iterative-LS** (exact): the iterates x_0 .. x_k (k = :data:`ITERATIONS`) of both frames are compared one by one
  (the weights agree whenever the iterates do: ``(p_3^T H^{-1})(H x) = p_3^T x``).
* **Linear-Eigen** (exact, over Q(lambda)): :func:`.triangulation_methods.linear_eigen_corresponds`.
* **Iterative-Eigen** (float evidence only): both frames in float64 (10 iterations at most, the report's rule), the
  answers back-transformed and compared; a relative difference above :data:`FLOAT_MARGIN` (float64 rounding of
  these small problems is ~1e-13) counts as "not invariant", below 1e-9 as "invariant"; in between undecided.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq_poly

from ..geometry import as_camera
from ..numbers import Matrix, projectively_equal
from ..tensors import fundamental_matrix
from . import triangulation as tri
from . import triangulation_abs as tabs
from . import triangulation_methods as tm
from . import triangulation_methods_float as tmf

__all__ = ["METHODS", "ITERATIONS", "FLOAT_MARGIN", "Verdict", "invariance_verdict", "transformed_cameras"]

METHODS = ("Poly", "Poly-Abs", "Linear-LS", "Linear-Eigen", "Iterative-LS", "Iterative-Eigen", "Mid-point")
#: the exact Iterative-LS iterates compared (x_0 = Linear-LS, then 3 re-weightings)
ITERATIONS = 3
FLOAT_MARGIN = 1e-6


@dataclass
class Verdict:
    """``invariant``: True / False (None: undecided, float only); ``exact``: decided in exact arithmetic;
    ``how``: the certificate in words."""

    method: str
    invariant: object
    exact: bool
    how: str


def transformed_cameras(P1, P2, H) -> tuple:
    """(P1 H^{-1}, P2 H^{-1})."""
    return as_camera(P1).transformed(H), as_camera(P2).transformed(H)


def _same_cost_functions(P1, P2, Q1, Q2, u1, u2, absolute: bool) -> bool:
    F, FH = fundamental_matrix(P1, P2), fundamental_matrix(Q1, Q2)
    if not projectively_equal(F.entries(), FH.entries()):
        return False
    pen, penH = tri.epipolar_pencil(F), tri.epipolar_pencil(FH)
    if absolute:
        c, cH = tabs.abs_cost(pen, u1, u2), tabs.abs_cost(penH, u1, u2)
        pairs = ((c.n1 * c.n1, c.D1, cH.n1 * cH.n1, cH.D1), (c.n2 * c.n2, c.D2, cH.n2 * cH.n2, cH.D2))
    else:
        c, cH = tri.cost_function(pen, u1, u2), tri.cost_function(penH, u1, u2)
        pairs = ((c.N1, c.D1, cH.N1, cH.D1), (c.N2, c.D2, cH.N2, cH.D2))
    return all((N * DH - D * NH).is_zero() for N, D, NH, DH in pairs)


def _triangulation_identity(P1, P2, Q1, Q2, u1, u2, H: Matrix) -> bool:
    F, FH = fundamental_matrix(P1, P2), fundamental_matrix(Q1, Q2)
    u1, u2 = tri.image_point(u1), tri.image_point(u2)
    X = tri.triangulation_polynomials(P1, P2, tri.epipolar_pencil(F), u1, u2)
    XH = tri.triangulation_polynomials(Q1, Q2, tri.epipolar_pencil(FH), u1, u2)
    HX = [sum((X[j] * H[i, j] for j in range(4)), fmpq_poly([0])) for i in range(4)]
    nonzero = any(not p.is_zero() for p in X)
    return nonzero and all((XH[i] * HX[j] - XH[j] * HX[i]).is_zero() for i in range(4) for j in range(i + 1, 4))


def _float_iterative_eigen(P1, P2, Q1, Q2, u1, u2, H: Matrix) -> Verdict:
    p1 = np.array([[float(u1[0] / u1[2]), float(u1[1] / u1[2])]])
    p2 = np.array([[float(u2[0] / u2[2]), float(u2[1] / u2[2])]])
    x = tmf.iterative_eigen(P1.to_numpy(), P2.to_numpy(), p1, p2).X[0]
    xH = tmf.iterative_eigen(Q1.to_numpy(), Q2.to_numpy(), p1, p2).X[0]
    back = np.linalg.solve(H.to_numpy(), xH)
    a, b = x / np.linalg.norm(x), back / np.linalg.norm(back)
    diff = min(np.linalg.norm(a - b), np.linalg.norm(a + b))
    inv = True if diff < 1e-9 else (False if diff > FLOAT_MARGIN else None)
    return Verdict("Iterative-Eigen", inv, False, f"float64: back-transformed answers differ by {diff:.3g} (unit "
                                                   "vectors)")


def invariance_verdict(method: str, P1, P2, u1, u2, H) -> Verdict:
    """Does ``method`` (one of :data:`METHODS`) satisfy the invariance equation for this correspondence and H?
    (module docstring); raises TriangulationError where the method is undefined in either frame."""
    P1, P2 = as_camera(P1), as_camera(P2)
    H = Matrix(H) if not isinstance(H, Matrix) else H
    Q1, Q2 = transformed_cameras(P1, P2, H)
    u1, u2 = tri.image_point(u1), tri.image_point(u2)
    if method in ("Poly", "Poly-Abs"):
        same = _same_cost_functions(P1, P2, Q1, Q2, u1, u2, method == "Poly-Abs")
        ident = same and _triangulation_identity(P1, P2, Q1, Q2, u1, u2, H)
        return Verdict(method, same and ident, True,
                       "F_H ~ F, the cost is the same function of t and X_H(t) ~ H X(t) identically" if ident else
                       "the cost functions or the triangulation polynomials differ")
    if method == "Linear-LS":
        x, xH = tm.linear_ls(P1, P2, u1, u2), tm.linear_ls(Q1, Q2, u1, u2)
        ok = tm.corresponds(x, xH, H)
        return Verdict(method, ok, True, "x_H " + ("=" if ok else "!=") + " H x exactly (rational)")
    if method == "Mid-point":
        x, xH = tm.mid_point(P1, P2, u1, u2), tm.mid_point(Q1, Q2, u1, u2)
        ok = tm.corresponds(x, xH, H)
        return Verdict(method, ok, True, "x_H " + ("=" if ok else "!=") + " H x exactly (rational)")
    if method == "Iterative-LS":
        it, itH = tm.iterative_ls(P1, P2, u1, u2, ITERATIONS), tm.iterative_ls(Q1, Q2, u1, u2, ITERATIONS)
        flags = [tm.corresponds(a, b, H) for a, b in zip(it.iterates, itH.iterates)]
        ok = all(flags)
        first = flags.index(False) if not ok else None
        return Verdict(method, ok, True, f"iterates x_0..x_{ITERATIONS} all correspond exactly" if ok else
                       f"iterate x_{first} does not correspond (exact)")
    if method == "Linear-Eigen":
        r = tm.linear_eigen_corresponds(P1, P2, u1, u2, H)
        return Verdict(method, r["corresponds"], True, r["reason"])
    if method == "Iterative-Eigen":
        return _float_iterative_eigen(P1, P2, Q1, Q2, u1, u2, H)
    raise ValueError(f"unknown method {method!r}; expected one of {METHODS}")
