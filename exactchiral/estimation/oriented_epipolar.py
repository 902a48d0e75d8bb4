"""The oriented epipolar constraint: the chirality form of F (seed 002 (2.12)-(2.13) read with signs; Part IV's
sign condition w_i w'_i of Proposition 4.14 / Theorem 4.16).

For any two cameras P, P' (finite or not), with F the fundamental matrix of (5.19)
(:func:`exactchiral.tensors.fundamental_matrix`, ``u'^T F u = 0``) and ``e' = P' c_P`` the image in P' of the
Cramer centre of P (c_4 = det M; :func:`exactchiral.tensors.epipole`), the 3x4 identity

    ``F P = kappa [e']_x P'``   with   ``kappa = -1``                                  (proof module
                                                                                         hartley_mundy_equation_2_13_oriented)

holds for every pair (for finite cameras it is (2.13) with its sign: ``F_(2.13) P = [M'(c - c')]_x P'`` and
``F_(5.19) = -det(M) F_(2.13)``).  So for a space point x with ``P x = w u`` and ``P' x = w' u'``,
``F u = kappa (w' / w) (e' x u')`` and

    ``s(u, u') = sign((e' x u') . F u) = kappa sign(w w')``                (u' not the epipole).

With both cameras normalised (det M > 0, Def. 4.1) and finite image points scaled to last coordinate 1, ``w w' > 0``
exactly when x lies in front of both cameras or behind both (Prop. 4.14): the oriented epipolar constraint says
that correspondences from points in front of both cameras all have ``s = kappa``.  From F alone (any scale, any
sign) and ``e'`` from its left kernel (any sign), only the sign *relative to a reference correspondence* is
defined: ``s_k s_ref = sign(w_k w'_k) sign(w_ref w'_ref)`` — so correspondences agreeing with the reference are
those that can belong to one strong realization with it (Theorem 4.16).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from ..geometry import as_camera
from ..numbers import Vector, as_matrix, as_vector, sign
from ..tensors import epipole, fundamental_matrix, skew
from ..tensors.reconstruction_equations import reconstruct

__all__ = ["oriented_sign", "left_epipole", "camera_kappa", "KAPPA", "OrientedCorrespondence",
           "oriented_relative_to_reference", "relative_to_reference", "oriented_with_cameras"]

#: the constant of ``F P = kappa [P' c_P]_x P'`` for F of (5.19) and the Cramer centre c_P
KAPPA = -1


def oriented_sign(F, e2, u, u2) -> int:
    """``sign((e' x u') . F u)`` (0 when u' is the epipole, when F u = 0, or when the pair is not epipolar
    consistent in an oriented way)."""
    F, e2, u, u2 = as_matrix(F, shape=(3, 3)), as_vector(e2), as_vector(u), as_vector(u2)
    return sign(e2.cross(u2).dot(F @ u))


def left_epipole(F) -> Vector:
    """A nonzero e' with ``e'^T F = 0`` (its sign is arbitrary); F must have rank 2."""
    F = as_matrix(F, shape=(3, 3))
    if F.rank() != 2:
        raise InputError(f"F: a fundamental matrix has rank 2, this one has rank {F.rank()}")
    return F.T.nullspace()[0].primitive()


def camera_kappa(P, P2):
    """``(kappa, F, e')``: F of (5.19), ``e' = P' c_P`` and the scalar kappa with ``F P = kappa [e']_x P'``, found
    and verified entry by entry (a CameraError if the centres coincide; an AssertionError if no scalar works)."""
    P, P2 = as_camera(P), as_camera(P2)
    F = fundamental_matrix(P, P2)
    e2 = epipole(image=P2, of=P)
    L, R = F @ P.matrix, skew(e2) @ P2.matrix
    k = next(L[i, j] / R[i, j] for i in range(3) for j in range(4) if R[i, j] != 0)
    if L != R * k:
        raise AssertionError("F P is not a multiple of [e']_x P'")  # pragma: no cover
    return k, F, e2


@dataclass(frozen=True)
class OrientedCorrespondence:
    """One correspondence: ``s = sign((e' x u') . F u)``; ``residual = u'^T F u``; with cameras, ``x`` the
    triangulated point (P x = w u, P' x = w' u', exactly), ``w``, ``w2`` and the chirality signs
    ``chi = sign(x_4 det M / w)`` (seed 002 Def. 4.2; 0 at infinity or for a camera at infinity, None on the
    principal plane where chi is infinite)."""

    s: int
    residual: object
    x: Vector | None = None
    w: object = None
    w2: object = None
    chi: tuple | None = None

    @property
    def depth_product_sign(self):
        return None if self.w is None else sign(self.w * self.w2)


def oriented_relative_to_reference(F, correspondences) -> dict:
    """From F alone: e' from the left kernel of F, ``s_k`` per correspondence, the reference (the first with
    ``s != 0`` among those with zero residual) and ``same_as_reference[k]`` (None where ``s_k = 0`` or the pair is
    not a match)."""
    F = as_matrix(F, shape=(3, 3))
    e2 = left_epipole(F)
    rows = []
    for k, (u, u2) in enumerate(correspondences):
        u, u2 = as_vector(u), as_vector(u2)
        rows.append(OrientedCorrespondence(oriented_sign(F, e2, u, u2), u2.dot(F @ u)))
    ref, same = relative_to_reference(rows)
    return {"epipole": e2, "rows": rows, "reference": ref, "same_as_reference": same}


def relative_to_reference(rows) -> tuple:
    """``(reference, same)``: the index of the first correspondence with zero residual and ``s != 0`` (None if
    there is none), and per correspondence whether its s equals the reference's (None where s = 0 or the residual
    is nonzero)."""
    ref = next((k for k, r in enumerate(rows) if r.residual == 0 and r.s != 0), None)
    same = [None if (ref is None or r.residual != 0 or r.s == 0) else r.s == rows[ref].s for r in rows]
    return ref, same


def _chi(P, x, w):
    """sign of chi(x; P) = x_4 det M / w (Def. 4.2), with ``w = (P x)_3``."""
    d = P.det_G
    if x[3] == 0 or d == 0:
        return 0
    if w == 0:  # x on the principal plane: chi is infinite (its image is on the line at infinity)
        return None
    return sign(x[3]) * sign(d) * sign(w)


def oriented_with_cameras(P, P2, correspondences) -> dict:
    """With cameras: F, e' and kappa from :func:`camera_kappa`; per correspondence s, the exact triangulated x
    (the one-dimensional null space of the basic reconstruction equations, seed 001 §6, which also gives
    ``P x = w u``, ``P' x = w' u'``), the depth product sign and the chirality signs of x; ``agrees[k]`` is
    ``s == kappa sign(w w')`` (None when x is not determined: on the baseline, or not a match)."""
    P, P2 = as_camera(P), as_camera(P2)
    kappa, F, e2 = camera_kappa(P, P2)
    rows, agrees = [], []
    for k, (u, u2) in enumerate(correspondences):
        u, u2 = as_vector(u), as_vector(u2)
        s, res = oriented_sign(F, e2, u, u2), u2.dot(F @ u)
        rec = reconstruct([P.matrix, P2.matrix], [u, u2])
        if rec is None or rec.lambdas[0] == 0 or rec.lambdas[1] == 0:
            rows.append(OrientedCorrespondence(s, res))
            agrees.append(None)
            continue
        x, (w, w2) = rec.X, rec.lambdas
        chi = (_chi(P, x, (P.matrix @ x)[2]), _chi(P2, x, (P2.matrix @ x)[2]))
        rows.append(OrientedCorrespondence(s, res, x, w, w2, chi))
        agrees.append(s == kappa * sign(w * w2))
    return {"F": F, "epipole": e2, "kappa": kappa, "rows": rows, "agrees": agrees}
