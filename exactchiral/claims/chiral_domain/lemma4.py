"""Seed 000 Lemma 4 (§5.1, proved in §7): the effect of a homography H on finiteness, centre and principal ray."""

from __future__ import annotations

import numpy as np
from flint import fmpq

from ... import generate as gen
from ...floating import geometry as fgeo
from ...geometry import Camera, last_row
from ...numbers import Matrix, Vector, sign
from ..base import FloatOutcome, Outcome, Source, checks

SECTION = "§5.1 (proof in §7)"


def _instance(src) -> dict:
    """A finite camera (det G of either sign), a homography H (det of either sign) whose last row h is
    orthogonal to c_A in about a third of the draws (so A H^{-1} is then not finite), and a point q that is
    finite, at infinity, on the principal plane of A, or the centre of A."""
    A = gen.camera(src, height=6, det_sign=src.choice((1, -1)))
    c = A.center
    if src.integer(0, 2) == 0:
        h = [fmpq(src.integer(-5, 5)) for _ in range(3)]
        h.append(-(h[0] * c[0] + h[1] * c[1] + h[2] * c[2]))  # h^T c_A = 0
        H = gen.homography(src, height=5, last_row=Vector(h), det_sign=src.choice((1, -1))) \
            if any(x != 0 for x in h) else gen.homography(src, height=5)
    else:
        H = gen.homography(src, height=5, det_sign=src.choice((1, -1)))
    kind = src.choice(("finite", "infinity", "on-principal-plane", "center"))
    from ...geometry import Arrangement

    q = gen.point(src, kind=kind, arrangement=Arrangement([A]), height=8)
    return {"A": A, "H": H, "q": q, "point_kind": kind}


#: every part is proved symbolically and checked on the same instances
COMMON = dict(generate=_instance, default_instances=40, expected="proved")


def _transformed_matrix(A: Camera, H: Matrix) -> Matrix:
    return A.matrix @ H.inverse()


@checks("chiral-domain/lemma-4/1", Source("000", SECTION, "Lemma 4 (1)"), "lemma", proof="chiral_domain_lemma_4_1",
        **COMMON)
def check_part1(inst) -> Outcome:
    """Under q -> H q, the plane h^T q = 0 (h the last row of H) maps to the plane at infinity.

    (1) q -> H q sends the plane h^T q = 0 onto the plane at infinity: a basis of the plane maps into L_inf and
    spans it (rank 3), and a point off the plane maps to a finite point."""
    H, q = inst["H"], inst["q"]
    h = last_row(H)
    basis = Matrix([list(h)]).nullspace()
    images = [H @ b for b in basis]
    into = all(im[3] == 0 for im in images)
    onto = Matrix.from_rows(images).rank() == 3
    off = (H @ q)[3] != 0 if h.dot(q) != 0 else (H @ q)[3] == 0
    ok = into and onto and off
    return Outcome(ok, "" if ok else f"into={into} onto={onto} off-plane point finite={off}",
                   {"h": h, "images_of_plane_basis": images})


@checks("chiral-domain/lemma-4/2", Source("000", SECTION, "Lemma 4 (2)"), "lemma", proof="chiral_domain_lemma_4_2",
        directions={"if": 5, "only_if": 5}, **COMMON)
def check_part2(inst) -> Outcome:
    """A H^{-1} is finite iff h^T c_A != 0, and then its centre is H c_A / (h^T c_A).

    (2) A H^{-1} is finite iff h^T c_A != 0 (both directions), and then c_{AH^{-1}} = H c_A / (h^T c_A)."""
    A, H = inst["A"], inst["H"]
    h = last_row(H)
    hc = h.dot(A.center)
    AH = Camera(_transformed_matrix(A, H))
    direction = "only_if" if AH.is_finite else "if"
    if AH.is_finite != (hc != 0):
        return Outcome(False, f"A H^-1 finite = {AH.is_finite} but h^T c_A = {hc}", {"h_dot_cA": hc},
                       direction=direction)
    if not AH.is_finite:
        return Outcome(True, "h^T c_A = 0 and A H^-1 is not finite", {"h_dot_cA": hc, "finite": False},
                       direction=direction)
    predicted = (H @ A.center) / hc
    ok = AH.center == predicted
    return Outcome(ok, "" if ok else f"centre {AH.center} != H c_A / h^T c_A = {predicted}",
                   {"h_dot_cA": hc, "center": AH.center, "finite": True}, direction=direction)


@checks("chiral-domain/lemma-4/3", Source("000", SECTION, "Lemma 4 (3)"), "lemma", proof="chiral_domain_lemma_4_3",
        float_check=lambda inst: float_part3(inst), **COMMON)
def check_part3(inst) -> Outcome:
    """n_{AH^{-1}} = delta (h^T c_A) H^{-T} n_A with delta = det(H^{-1}), hence n_{AH^{-1}}^T (H q) = delta (h^T
    c_A)(n_A^T q) for all q.

    (3) n_{AH^{-1}} = delta (h^T c_A) H^{-T} n_A and n_{AH^{-1}}^T (H q) = delta (h^T c_A)(n_A^T q), with the
    principal ray n = det(G) A_{3,.}^T computed directly from A H^{-1} (zero when A H^{-1} is not finite)."""
    A, H, q = inst["A"], inst["H"], inst["q"]
    Hinv = H.inverse()
    delta = 1 / H.det()
    hc = last_row(H).dot(A.center)
    M = A.matrix @ Hinv
    n_new = M.row(2) * M[:, 0:3].det()
    predicted = (Hinv.T @ A.principal_ray) * (delta * hc)
    lhs = n_new.dot(H @ q)
    rhs = delta * hc * A.principal_ray.dot(q)
    ok = n_new == predicted and lhs == rhs
    return Outcome(ok, "" if ok else f"n' = {n_new}, predicted {predicted}; n'^T Hq = {lhs}, predicted {rhs}",
                   {"n_AHinv": n_new, "delta": delta, "h_dot_cA": hc, "n_dot_Hq": lhs})


def float_part3(inst) -> FloatOutcome:
    """Sign of n_{AH^{-1}}^T (H q) computed in float64 through the float backend vs the exact sign."""
    A, H, q = inst["A"], inst["H"], inst["q"]
    exact = check_part3(inst).evidence["n_dot_Hq"]
    Hf, qf = H.to_numpy(), q.to_numpy()
    val = float(fgeo.principal_ray(fgeo.transformed(A.to_numpy(), Hf)) @ (Hf @ qf))
    fs = int(np.sign(val))
    return FloatOutcome(fs == sign(exact), f"float {val!r} vs exact {exact}")
