"""``K, R, c`` of a finite camera, exactly (seed 002 §1:3, "Finite Projective Camera").

The report: a finite camera is ``P = [M | -M c]`` with M non-singular, and "using the QR decomposition M can be
decomposed as M = K R, where R is a rotation and K is an upper triangular matrix with positive diagonal entries,
called the calibration matrix" (it is the RQ decomposition: the triangular factor on the left).

Exactness.  ``K K^T = M M^T`` (R R^T = I), so K is the upper-triangular "Cholesky" factor of ``A = M M^T``, which
involves square roots.  With K normalised to ``K_33 = 1`` (P is defined up to scale) and ``A' = A / A_33``::

    K = [[sqrt(d1), b12 / sqrt(d2), p_u],          p_u = A'_13,  p_v = A'_23,
         [0,        sqrt(d2),       p_v],          d2 = A'_22 - p_v^2,  b12 = A'_12 - p_u p_v,
         [0,        0,              1  ]]          d1 = A'_11 - b12^2 / d2 - p_u^2

so ``k_u^2 = d1``, ``k_v^2 = d2``, the skew ``s = b12 / sqrt(d2)`` and the principal point ``(p_u, p_v)`` is
rational.  With ``U = [[d1, b12, p_u], [0, d2, p_v], [0, 0, 1]]`` and ``D = diag(d1, d2, 1)``, ``K = U D^{-1/2}``
and the rational identity ``U D^{-1} U^T = A'`` (d1, d2 > 0) certifies ``K K^T = A'``.  Then
``M = lambda K R`` with ``lambda = sigma sqrt(A_33)``, ``sigma = sign(det M)``, and
``R = D^{1/2} U^{-1} M / lambda``: row i of R is ``sigma sqrt(d_i / A_33)`` times row i of the rational matrix
``Q = U^{-1} M`` (d_3 = 1), and ``R R^T = I`` is the rational identity ``(d_i / A_33) Q_i . Q_j = delta_ij``.

The sign (not in the report).  ``det K > 0`` and ``det R = +1`` force ``det(K R) > 0``, so for ``det M < 0`` no
such factorisation of M exists; P and -P are the same camera, and the decomposition is of ``-P``: ``lambda < 0``
(``sigma = -1``).  :class:`KRDecomposition` records sigma; ``P = lambda K R [I | -c]`` holds with its sign.

Everything exact is rational plus the three square roots sqrt(d1), sqrt(d2), sqrt(A_33); :meth:`K`, :meth:`R`,
:meth:`scale` give them as sympy algebraic numbers and :meth:`symbolic_check` verifies ``lambda K R = M``,
``R R^T = I``, ``det R = 1``, ``K K^T = A'`` symbolically.  The float version (numpy RQ) is
:func:`exactchiral.floating.kr.kr_decomposition`.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq

from ..errors import CameraError
from ..geometry import as_camera
from ..numbers import Matrix, Vector, sign

__all__ = ["KRDecomposition", "kr_decomposition"]


@dataclass(frozen=True)
class KRDecomposition:
    """``P = lambda K R [I | -c]`` with K upper triangular, positive diagonal, ``K_33 = 1``, R a rotation.

    Rational data: ``sigma = sign(det M)``, ``a33 = (M M^T)_33 = lambda^2``, ``d1 = k_u^2``, ``d2 = k_v^2``,
    ``b12 = s k_v``, the principal point ``p = (p_u, p_v)``, ``Q = U^{-1} M`` (R's rows up to the factors
    ``sigma sqrt(d_i / a33)``) and the centre ``c`` (3-vector, ``-M^{-1} p_4``).
    """

    M: Matrix
    sigma: int
    a33: fmpq
    d1: fmpq
    d2: fmpq
    b12: fmpq
    p: Vector
    Q: Matrix
    c: Vector

    # --- rational certificate ----------------------------------------------------------------------------
    @property
    def U(self) -> Matrix:
        return Matrix([[self.d1, self.b12, self.p[0]], [0, self.d2, self.p[1]], [0, 0, 1]])

    @property
    def D(self) -> Matrix:
        return Matrix([[self.d1, 0, 0], [0, self.d2, 0], [0, 0, 1]])

    @property
    def skew_squared(self) -> fmpq:
        """``s^2 = b12^2 / d2``; ``sign(s) = sign(b12)``."""
        return self.b12 * self.b12 / self.d2

    def certificate_holds(self) -> bool:
        """The rational identities that make K, R a valid decomposition of M (no square root taken):
        d1, d2, a33 > 0; ``U D^{-1} U^T = M M^T / a33`` (so ``K K^T = A'``); ``Q = U^{-1} M``;
        ``(d_i / a33) Q_i . Q_j = delta_ij`` (so ``R R^T = I``); ``sigma det Q > 0`` (so ``det R = +1``); and
        ``M c = -p_4`` is checked by :func:`kr_decomposition`'s caller through :meth:`camera_matches`."""
        if not (self.d1 > 0 and self.d2 > 0 and self.a33 > 0 and self.sigma in (1, -1)):
            return False
        A = self.M @ self.M.T
        if self.U @ self.D.inverse() @ self.U.T != A / self.a33:
            return False
        if self.U @ self.Q != self.M:
            return False
        d = (self.d1, self.d2, fmpq(1))
        for i in range(3):
            for j in range(3):
                if d[i] * self.Q.row(i).dot(self.Q.row(j)) / self.a33 != (1 if i == j else 0):
                    return False
        return self.sigma * self.Q.det() > 0

    def camera_matches(self, P) -> bool:
        """``P = [M | -M c]`` for the recorded M and c."""
        A = as_camera(P).matrix
        return A[:, 0:3] == self.M and A.col(3) == -(self.M @ self.c)

    # --- exact algebraic values (sympy) -----------------------------------------------------------------
    def K(self):
        """K (sympy Matrix over Q(sqrt d1, sqrt d2)), K_33 = 1."""
        import sympy

        q = _sym
        r1, r2 = sympy.sqrt(q(self.d1)), sympy.sqrt(q(self.d2))
        return sympy.Matrix([[r1, q(self.b12) / r2, q(self.p[0])], [0, r2, q(self.p[1])], [0, 0, 1]])

    def scale(self):
        """``lambda = sigma sqrt(a33)`` (sympy)."""
        import sympy

        return self.sigma * sympy.sqrt(_sym(self.a33))

    def R(self):
        """R (sympy Matrix): row i is ``sigma sqrt(d_i / a33) Q_i``."""
        import sympy

        d = (self.d1, self.d2, fmpq(1))
        rows = []
        for i in range(3):
            f = self.sigma * sympy.sqrt(_sym(d[i]) / _sym(self.a33))
            rows.append([f * _sym(x) for x in self.Q.row(i)])
        return sympy.Matrix(rows)

    def symbolic_check(self) -> dict:
        """sympy verification: ``lambda K R = M``, ``R R^T = I``, ``det R = 1``, ``K K^T = M M^T / a33``, K upper
        triangular with positive diagonal.  Returns each condition's truth value."""
        import sympy

        K, R, lam = self.K(), self.R(), self.scale()
        Ms = sympy.Matrix([[_sym(x) for x in row] for row in self.M.rows()])
        zero = lambda E: all(sympy.expand(e) == 0 for e in E)  # noqa: E731  (Q(sqrt) canonical after expand)
        return {"lambda K R = M": zero(lam * K * R - Ms),
                "R R^T = I": zero(R * R.T - sympy.eye(3)),
                "det R = 1": sympy.expand(R.det()) == 1,
                "K K^T = M M^T / a33": zero(K * K.T - Ms * Ms.T / _sym(self.a33)),
                "K upper triangular, positive diagonal": all(K[i, j] == 0 for i in range(3) for j in range(i))
                and all(bool(K[i, i] > 0) for i in range(3))}

    def to_json(self) -> dict:
        return {"sigma": self.sigma, "lambda_squared": self.a33, "k_u_squared": self.d1, "k_v_squared": self.d2,
                "skew_squared": self.skew_squared, "skew_sign": sign(self.b12), "principal_point": self.p,
                "centre": self.c}


def _sym(x):
    import sympy

    x = fmpq(x)
    return sympy.Rational(int(x.p), int(x.q))


def kr_decomposition(P) -> KRDecomposition:
    """The exact decomposition ``P = lambda K R [I | -c]`` of a finite camera (see the module docstring; for
    ``det M < 0`` it is the decomposition of -P, ``lambda < 0``).  A CameraError for a camera at infinity: "there
    is no natural way to define the calibration matrix of a camera at infinity" (§1:3)."""
    P = as_camera(P)
    if not P.is_finite:
        raise CameraError("the camera is at infinity (det M = 0): §1:3 defines K, R only for finite cameras "
                          "('there is no natural way to define the calibration matrix of a camera at infinity')")
    M = P.G
    A = M @ M.T
    a33 = A[2, 2]
    Ap = A / a33
    pu, pv = Ap[0, 2], Ap[1, 2]
    d2 = Ap[1, 1] - pv * pv
    b12 = Ap[0, 1] - pu * pv
    d1 = Ap[0, 0] - b12 * b12 / d2 - pu * pu
    U = Matrix([[d1, b12, pu], [0, d2, pv], [0, 0, 1]])
    Q = U.inverse() @ M
    c = P.center_affine
    return KRDecomposition(M=M, sigma=sign(P.det_G), a33=a33, d1=d1, d2=d2, b12=b12, p=Vector([pu, pv]), Q=Q, c=c)
