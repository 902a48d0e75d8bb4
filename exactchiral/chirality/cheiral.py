"""The cheiral-inequality solver: can a projective reconstruction be made chiral, and by which H?
(seed 000 Theorem 6, Lemma 5, Theorem 7 and the remarks after Theorem 8; Hartley's cheiral inequalities,
seed 002 §4:7.)  This is the project's one solver for these inequalities.

**Reduction of Theorem 6 to linear systems.**  S_1 (11) and S_2 (12) are quadratic in h.  Let h be in S_1 or S_2.
The second family with k fixed says sign(h^T c_i) sigma_ik = sign(h^T c_j) sigma_jk =: tau_k for all i, j (and
h^T c_i != 0, taking i = j).  Comparing two k's, sigma_ik tau_k = sign(h^T c_i) is independent of k, so
sigma_ik sigma_jk is constant in k (Lemma 5).  If (A, Q) is signed (sigma_ik = sigma_i), tau_k = tau is
constant, and the first family reads tau (h^T q_k) >= 0 (S_1) or <= 0 (S_2).  Replacing h by tau h (both sets
are symmetric under h -> -h), for a signed reconstruction

    S_1 != {}  iff  T_1 = {h : sigma_i c_i^T h > 0 (all i), q_k^T h >= 0 (all k)} != {},
    S_2 != {}  iff  T_2 = {h : sigma_i c_i^T h > 0 (all i), q_k^T h <= 0 (all k)} != {},

and every h of T_1 (T_2) lies in S_1 (S_2).  Conversely each h in S_j gives tau h in T_j.  An unsigned but
signable reconstruction is first signed (flipping representatives changes neither S_j nor chirality); an
unsignable one has S_1 = S_2 = {} (Lemma 5).  ``check_reduction_at`` verifies the pointwise statement
"h in S_j (printed, quadratic) iff tau h in T_j" on any h.

**Any rank-3 cameras** (issue 17).  Everything above holds verbatim with the signs sigma_ik = e_i sign(w_ik) and
the oriented centres o_i of :mod:`.reconstruction` in place of sign(n_i^T q_k) and c_i: by Lemma 4 (Cramer centre
of A_i H^{-1} = delta H c_i) the depth sign of H q_k in A_i H^{-1} is sign(delta sigma_ik (h^T o_i)(h^T q_k)), and
A_i H^{-1} is finite iff h^T o_i != 0, so (11)/(12) read with (sigma, o) say exactly "(A H^{-1}, H Q) is chiral";
no det G_i != 0 is used.  On finite cameras (sigma, o) are seed 000's (sign(n_i^T q_k), c_i), so the systems, the
solver's H and its certificates are those of the finite construction.

**Completion.**  Given h != 0 and delta != 0, :func:`complete_to_homography` returns H with last row h and
det(H^{-1}) = delta (Theorem 6's last sentence): rows e_a, e_b, e_c completing h to a basis, the first scaled.

**Strictly in front.**  If T_1 (say) is feasible, so is its strict version (q_k^T h > 0): for h_0 in T_1 and
g = sigma_1 e_1 (A_1)_{3,.} (a positive multiple of sigma_1 n_1 for a finite camera;
g^T q_k = |w_1k| > 0 for a signed reconstruction), h_0 + eps g is strict for small
eps > 0.  Then every H q_k is finite (h^T q_k != 0) and off every principal plane (Lemma 4 (3):
n'^T H q_k = delta (h^T c_i)(n_i^T q_k) != 0, and in general det G'_i w_ik != 0) — the remark after Theorem 8.  The solver tries the strict
systems first and reports which kind of answer it found.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from flint import fmpq

from ..cones import feasible
from ..cones.systems import as_system
from ..numbers import Matrix, Vector
from .reconstruction import ProjectiveReconstruction, Reconstruction, sign_reconstruction

__all__ = ["ChiralAnswer", "theorem_6_systems", "complete_to_homography", "make_chiral", "in_printed_S",
           "check_reduction_at"]


def theorem_6_systems(rec: ProjectiveReconstruction, strict_points: bool = False) -> dict:
    """The linear systems T_1 (delta > 0) and T_2 (delta < 0) of a *signed* reconstruction, in h in R^4:
    strict rows sigma_i o_i (o_i = c_i for finite cameras), and rows q_k (T_1) or -q_k (T_2), non-strict unless
    ``strict_points``."""
    sig = rec.signs()
    cs = [list(c * s) for c, s in zip(rec.oriented_centers, sig)]
    out = {}
    for name, sgn in (("T1", 1), ("T2", -1)):
        qs = [list(q * sgn) for q in rec.points]
        if strict_points:
            out[name] = as_system(strict=cs + qs, n=4)
        else:
            out[name] = as_system(strict=cs, nonstrict=qs, n=4)
    return out


def complete_to_homography(h, delta) -> Matrix:
    """H in GL_4 with last row h and det(H^{-1}) = delta (so det H = 1/delta)."""
    h = Vector(h)
    delta = fmpq(delta) if not isinstance(delta, fmpq) else delta
    if h.is_zero() or delta == 0:
        raise ValueError("h must be nonzero and delta nonzero")
    e = [Vector([int(i == j) for j in range(4)]) for i in range(4)]
    k = next(i for i in range(4) if h[i] != 0)
    rows = [e[j] for j in range(4) if j != k] + [h]
    d = Matrix.from_rows(rows).det()
    rows[0] = rows[0] * (1 / (delta * d))
    H = Matrix.from_rows(rows)
    assert H.det() * delta == 1
    return H


@dataclass
class ChiralAnswer:
    """Answer of :func:`make_chiral`.

    possible: some H makes (A H^{-1}, H Q) chiral.  Then ``H`` (last row ``h``, det(H^{-1}) = ``delta``),
    ``transformed`` = (A H^{-1}, H Q) (a finite :class:`Reconstruction`, whatever the given cameras), ``strict`` (every H q_k finite and off every principal plane), and
    ``system`` ("T1" or "T2").  Otherwise ``certificate``: ``{"unsignable": (i, j, k, l)}`` (Lemma 5), or
    ``{"flips": [...], "T1": Motzkin, "T2": Motzkin}`` — multipliers proving the (non-strict) systems T_1, T_2 of
    the signed reconstruction infeasible.
    """

    possible: bool
    H: Matrix | None = None
    h: Vector | None = None
    delta: fmpq | None = None
    transformed: Reconstruction | None = None
    strict: bool = False
    system: str | None = None
    certificate: dict | None = None
    signed: ProjectiveReconstruction | None = field(default=None, repr=False)


def make_chiral(rec: ProjectiveReconstruction) -> ChiralAnswer:
    """Decide whether (A, Q) is projectively equivalent to a chiral reconstruction (Theorem 6), and build H.
    Any rank-3 cameras (module docstring); the strict rows sigma_i o_i^T h > 0 make every A_i H^{-1} finite."""
    sa = sign_reconstruction(rec)
    if not sa.signable:
        return ChiralAnswer(False, certificate={"unsignable": sa.certificate})
    rs = sa.signed
    for strict in (True, False):
        systems = theorem_6_systems(rs, strict_points=strict)
        for name, delta in (("T1", fmpq(1)), ("T2", fmpq(-1))):
            res = feasible(system=systems[name])
            if res.feasible:
                h = res.witness
                H = complete_to_homography(h, delta)
                return ChiralAnswer(True, H=H, h=h, delta=delta, transformed=rec.transformed(H).as_finite(),
                                    strict=strict,
                                    system=name, signed=rs)
        if not strict:
            return ChiralAnswer(False, certificate={
                "flips": list(sa.flips), "T1": feasible(system=systems["T1"]).certificate,
                "T2": feasible(system=systems["T2"]).certificate}, signed=rs)
    raise AssertionError("unreachable")


def in_printed_S(rec: ProjectiveReconstruction, h, which: int) -> bool:
    """h in S_1 (which = 1, eq. (11)) or S_2 (which = 2, eq. (12)) exactly as printed: for all i, j, k,
    (h^T q_k)(h^T c_i) sigma_ik >= 0 (resp. <= 0) and (h^T c_i)(h^T c_j) sigma_ik sigma_jk > 0 (for cameras
    with det G = 0: the general reading, c_i -> o_i, sigma_ik = e_i sign(w_ik))."""
    h = Vector(h)
    cs = rec.oriented_centers
    hq = [h.dot(q) for q in rec.points]
    hc = [h.dot(c) for c in cs]
    S = rec.sigma_matrix()
    for k in range(rec.n):
        for i in range(rec.m):
            v = hq[k] * hc[i] * S[i][k]
            if (which == 1 and v < 0) or (which == 2 and v > 0):
                return False
            for j in range(rec.m):
                if not hc[i] * hc[j] * S[i][k] * S[j][k] > 0:
                    return False
    return True


def check_reduction_at(rec: ProjectiveReconstruction, h) -> bool:
    """The reduction of the module docstring at one h, for a signed reconstruction: h in S_j (printed) iff
    tau h in T_j with tau = sign(h^T sigma_1 o_1) (and h^T o_i != 0 for all i)."""
    h = Vector(h)
    sig = rec.signs()
    cs = rec.oriented_centers
    t = h.dot(cs[0]) * sig[0]
    if t == 0:
        return not in_printed_S(rec, h, 1) and not in_printed_S(rec, h, 2)
    th = h if t > 0 else -h
    for which, systems_sign in ((1, 1), (2, -1)):
        in_T = (all(th.dot(c) * s > 0 for c, s in zip(cs, sig))
                and all(systems_sign * th.dot(q) >= 0 for q in rec.points))
        if in_printed_S(rec, h, which) != in_T:
            return False
    return True
