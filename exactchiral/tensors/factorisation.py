"""The two-view prelude (seed 001, Triggs §3, Appendix B, Note 1): factorising the fundamental matrix into a
joint image.

A rank-2 ``F_{AA'}`` (Triggs layout: rows image 1) factors, non-uniquely, as
``F_{AA'} = u_A v_{A'} - v_A u_{A'} = Det[[u_A, u_{A'}], [v_A, v_{A'}]]``; the two 6-covectors ``(u_A, u_{A'})``,
``(v_A, v_{A'})`` cut a 4-dimensional ``I^alpha`` out of ``H^alpha`` (:func:`joint_image_constraints`), whose points
satisfy ``F x x' = 0``; a pair can be rescaled into it iff ``Det[[u.x, u'.x'], [v.x, v'.x']] = F x x' = 0``.
Appendix B: every other factorisation is ``Lambda [[u, u'], [v, v']] diag(1/lambda, 1/lambda')`` and gives
``F_new = Det(Lambda) / (lambda lambda') F`` (:func:`refactor`, :func:`relate_factorisations`), and for compatible
cameras a constant rescaling ``(lambda P, lambda' P')`` makes the camera joint image coincide with ``I^alpha``
(:func:`compatible_rescaling`).
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq

from ..errors import InputError
from ..numbers import Matrix, Vector, as_matrix, as_vector

__all__ = ["Factorisation", "factor_fundamental", "joint_image_constraints", "rescaling_for_pair", "refactor",
           "relate_factorisations", "compatible_rescaling", "J2"]

#: the 2x2 matrix [[0, 1], [-1, 0]] of Appendix B
J2 = Matrix([[0, 1], [-1, 0]])


@dataclass
class Factorisation:
    """One rank-2 F in both factored forms of the seeds:

    * Triggs (seed 001 §3): ``F = u v'^T - v u'^T``, u, v covectors of image 1, u', v' of image 2 (``up``, ``vp``);
    * Hartley–Mundy (seed 002 Proposition 2.5, Lemma 2.6): ``F = [t]_x M`` with t spanning the left kernel of F
      and M non-singular, so ``([I | 0], [M | t])`` realises F (``t``, ``M``; None for a factorisation built from
      Triggs covectors alone, e.g. by :func:`refactor`).
    """

    u: Vector
    v: Vector
    up: Vector
    vp: Vector
    t: Vector | None = None
    M: Matrix | None = None

    def hartley_matrix(self, a) -> Matrix:
        """``M_0 + t a^T`` with ``M_0 = -[t]_x F / |t|^2`` (so ``[t]_x M_0 = F``): every M with ``[t]_x M = F``
        for this t (Lemma 2.6); singular for some a."""
        from .epsilon import skew

        t = self.t
        M0 = -(skew(t) @ self.F()) / t.dot(t)
        return M0 + t.column() @ as_vector(a).row()

    def F(self) -> Matrix:
        return self.u.column() @ self.vp.row() - self.v.column() @ self.up.row()

    def matrix(self) -> Matrix:
        """``[[u_A, u_{A'}], [v_A, v_{A'}]]`` as a 2x6 matrix."""
        return Matrix([list(self.u) + list(self.up), list(self.v) + list(self.vp)])


def factor_fundamental(F) -> Factorisation:
    """The rational factorisation of a rank-2 F, in both forms (one function for both seeds).

    Hartley–Mundy: t spans the left kernel of F (primitive integers), ``M = M_0 + t a^T`` with
    ``M_0 = -[t]_x F / |t|^2`` for the first a in e_1, e_2, e_3, e_1 + e_2 + e_3, (1, 2, 3) making M non-singular
    (``[t]_x M = F`` since ``[t]_x [t]_x = t t^T - |t|^2 I`` and ``t^T F = 0``).
    Triggs: with ``a ⊥ t`` (the first nonzero ``t x e_k``) and ``b = (t x a) / |a|^2`` (so ``a x b = t``),
    ``[t]_x = b a^T - a b^T``, hence ``F = b (M^T a)^T - a (M^T b)^T``: ``u = b, v' = M^T a, v = a, u' = M^T b``.
    Both identities are re-checked exactly."""
    from .epsilon import skew

    F = as_matrix(F, shape=(3, 3))
    if F.rank() != 2:
        raise InputError(f"a fundamental matrix has rank 2 (seed 001 §3, seed 002 §2:2), got rank {F.rank()}")
    t = F.T.nullspace()[0].primitive()
    M0 = -(skew(t) @ F) / t.dot(t)
    for av in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 2, 3]):
        M = M0 + t.column() @ Vector(av).row()
        if M.det() != 0:
            break
    else:  # pragma: no cover - M_0 has rank 2 and its kernel n has t . n != 0, so one of these a works
        raise AssertionError("unreachable: no a made M non-singular")
    a = next(w for w in (t.cross(Vector(e)) for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1])) if not w.is_zero())
    b = t.cross(a) / a.dot(a)
    fac = Factorisation(u=b, v=a, up=M.T @ b, vp=M.T @ a, t=t, M=M)
    if skew(t) @ M != F or fac.F() != F:  # pragma: no cover - the identities in the docstring
        raise AssertionError("factorisation identity failed")
    return fac


def joint_image_constraints(fac: Factorisation) -> Matrix:
    """The 2x6 matrix whose kernel is ``I^alpha`` (§3)."""
    return fac.matrix()


def rescaling_for_pair(fac: Factorisation, x, xp):
    """A nonzero ``(lambda, lambda')`` with ``(lambda x, lambda' x')`` in ``I^alpha``, or None; exists iff
    ``Det[[u.x, u'.x'], [v.x, v'.x']] = F x x' = 0``."""
    x, xp = as_vector(x), as_vector(xp)
    M = Matrix([[fac.u.dot(x), fac.up.dot(xp)], [fac.v.dot(x), fac.vp.dot(xp)]])
    null = M.nullspace()
    return None if not null else (null[0][0], null[0][1])


def refactor(fac: Factorisation, L, lam, lamp) -> Factorisation:
    """``Lambda [[u, u'], [v, v']] diag(1/lambda, 1/lambda')`` (Appendix B (1))."""
    L = as_matrix(L, shape=(2, 2))
    lam, lamp = fmpq(lam), fmpq(lamp)
    u = fac.u * L[0, 0] + fac.v * L[0, 1]
    v = fac.u * L[1, 0] + fac.v * L[1, 1]
    up = fac.up * L[0, 0] + fac.vp * L[0, 1]
    vp = fac.up * L[1, 0] + fac.vp * L[1, 1]
    return Factorisation(u / lam, v / lam, up / lamp, vp / lamp)


def relate_factorisations(a: Factorisation, b: Factorisation):
    """``(Lambda, lambda, lambda')`` with ``b = refactor(a, Lambda, lambda, lambda')``, or None if b is not of that
    form (the "most general redefinition" of Appendix B (1)); lambda is normalised to 1."""
    A1 = Matrix([list(a.u), list(a.v)])  # 2x3
    B1 = Matrix([list(b.u), list(b.v)])
    A2 = Matrix([list(a.up), list(a.vp)])
    B2 = Matrix([list(b.up), list(b.vp)])
    # B1 = L1 A1, B2 = L2 A2 (rows in the same 2D spans), then L2 = (lambda/lambda') L1
    L1 = _left_solve(A1, B1)
    L2 = _left_solve(A2, B2)
    if L1 is None or L2 is None:
        return None
    k = L2[0, 0] / L1[0, 0] if L1[0, 0] != 0 else (L2[0, 1] / L1[0, 1] if L1[0, 1] != 0 else None)
    if k is None or L2 != L1 * k:
        return None
    return L1, fmpq(1), 1 / k


def _left_solve(A: Matrix, B: Matrix):
    """L (2x2) with L A = B, or None."""
    for c1 in range(3):
        for c2 in range(c1 + 1, 3):
            sub = Matrix([[A[0, c1], A[0, c2]], [A[1, c1], A[1, c2]]])
            if sub.det() != 0:
                L = Matrix([[B[0, c1], B[0, c2]], [B[1, c1], B[1, c2]]]) @ sub.inverse()
                return L if L @ A == B else None
    return None


def compatible_rescaling(fac: Factorisation, P1, P2):
    """Appendix B (2): for cameras compatible with F (``F_{AA'} P^A_a P^{A'}_b x^a x^b = 0``), the ``(lambda,
    lambda')`` with ``lambda u_a + lambda' u'_a = 0`` and ``lambda v_a + lambda' v'_a = 0`` (pulled-back covectors),
    so that ``[lambda P; lambda' P']`` spans exactly ``I^alpha``; None if no such constant pair exists."""
    P1, P2 = as_matrix(P1), as_matrix(P2)
    ua, upa = P1.T @ fac.u, P2.T @ fac.up
    va, vpa = P1.T @ fac.v, P2.T @ fac.vp
    M = Matrix.from_columns([Vector(list(ua) + list(va)), Vector(list(upa) + list(vpa))])
    null = M.nullspace()
    if len(null) != 1:
        return None
    lam, lamp = null[0][0], null[0][1]
    if lam == 0 or lamp == 0:
        return None
    return lam, lamp
