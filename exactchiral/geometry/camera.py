"""Projective cameras A = [G | t] over Q (seed 000 §2 and §7; seed 002 §1:3 and Def. 4.8).

Sign conventions, fixed here once:

* ``cramer_center`` c: c_i = (-1)^i det(A with column i deleted), i = 1..4 (seed 000 §7, "Cramer's rule
  center").  Then A c = 0, c_4 = det(G), and det([A; v^T]) = v^T c for every v (seed 002 Def. 4.8).  It flips
  sign (and scales by lambda^3) under A -> lambda A.
* ``center`` c_A = [-G^{-1} t; 1] (seed 000 §2), defined for finite cameras, unchanged by scaling A; it equals
  the Cramer centre divided by det(G).
* ``principal_ray`` n_A = det(G) A_{3,.}^T (seed 000 §2).  Under A -> lambda A it scales by lambda^4 > 0, so its
  orientation does not depend on the scale of A.
* ``depth_sign(q)``: the sign of depth(q; A) of seed 000 eq. (2), i.e. sign(n_A^T q) * sign(n_inf^T q).

No centre is ever taken from a generic nullspace routine: its sign would be arbitrary.
"""

from __future__ import annotations

from flint import fmpq

from ..errors import CameraError, PointError, ShapeError
from ..numbers import Matrix, Vector, as_matrix, as_vector, hstack, sign

__all__ = ["Camera", "N_INF", "as_camera", "as_point"]

#: n_inf = (0, 0, 0, 1)^T, the normal of the plane at infinity L_inf (seed 000 §2)
N_INF = Vector([0, 0, 0, 1])


def as_point(q, dim: int = 4, what: str = "point") -> Vector:
    """``q`` as a nonzero homogeneous vector of length ``dim`` (a point of P^{dim-1})."""
    v = as_vector(q)
    if len(v) != dim:
        raise ShapeError(f"a {what} of P^{dim - 1} has {dim} homogeneous coordinates, got {len(v)}")
    if v.is_zero():
        raise PointError(f"the zero vector is not a {what} of P^{dim - 1}")
    return v


class Camera:
    """A projective camera: a 3x4 rational matrix of rank 3 (seed 000 §2).

    >>> A = Camera([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    >>> A.is_finite, A.center, A.principal_ray
    (True, Vector([0, 0, 0, 1]), Vector([0, 0, 1, 0]))
    """

    __slots__ = ("_A", "_cache")

    def __init__(self, A):
        M = as_matrix(A) if not isinstance(A, Camera) else A.matrix
        if M.shape != (3, 4):
            raise ShapeError(f"a camera is a 3x4 matrix, got {M.nrows}x{M.ncols}")
        if M.rank() != 3:
            raise CameraError(f"a projective camera has rank 3 (seed 000 §2); this 3x4 matrix has rank {M.rank()}")
        self._A = M
        self._cache = {}

    # basic data
    @property
    def matrix(self) -> Matrix:
        """The 3x4 matrix A."""
        return self._A

    @property
    def G(self) -> Matrix:
        """The left 3x3 block G of A = [G | t]."""
        if "G" not in self._cache:
            self._cache["G"] = self._A[:, 0:3]
        return self._cache["G"]

    @property
    def t(self) -> Vector:
        """The last column t of A = [G | t]."""
        return self._A.col(3)

    @property
    def det_G(self) -> fmpq:
        if "detG" not in self._cache:
            self._cache["detG"] = self.G.det()
        return self._cache["detG"]

    @property
    def is_finite(self) -> bool:
        """det(G) != 0, equivalently the centre is a finite point (seed 000 §2)."""
        return self.det_G != 0

    def require_finite(self, why: str = "") -> None:
        if not self.is_finite:
            raise CameraError("the camera is not finite (det G = 0); " + (why or "seed 000 assumes finite cameras"))

    def row(self, i: int) -> Vector:
        return self._A.row(i)

    # centres
    @property
    def cramer_center(self) -> Vector:
        """The Cramer's rule centre c, c_i = (-1)^i det(A without column i) (seed 000 §7); c_4 = det(G)."""
        if "cc" not in self._cache:
            A = self._A
            c = []
            for i in range(4):
                cols = [j for j in range(4) if j != i]
                minor = Matrix([[A[r, j] for j in cols] for r in range(3)]).det()
                c.append(minor if (i + 1) % 2 == 0 else -minor)
            self._cache["cc"] = Vector(c)
        return self._cache["cc"]

    @property
    def center(self) -> Vector:
        """The normalised centre c_A = [-G^{-1} t; 1] of a finite camera (seed 000 §2)."""
        if "c" not in self._cache:
            self.require_finite("the normalised centre [-G^{-1} t; 1] needs det G != 0")
            self._cache["c"] = self.cramer_center / self.det_G
        return self._cache["c"]

    @property
    def center_affine(self) -> Vector:
        """The centre as a point of R^3: -G^{-1} t."""
        return self.center[0:3]

    # principal plane and ray
    @property
    def principal_plane(self) -> Vector:
        """A_{3,.}^T, the coefficient vector of the principal plane L_A = {q : A_{3,.} q = 0} (seed 000 §2)."""
        return self._A.row(2)

    @property
    def principal_ray(self) -> Vector:
        """n_A = det(G) A_{3,.}^T, the oriented normal of L_A (seed 000 §2)."""
        if "n" not in self._cache:
            self._cache["n"] = self.principal_plane * self.det_G
        return self._cache["n"]

    # images and depth
    def project(self, q) -> Vector:
        """A q, the image of q in P^2 (an error at the centre, where the map is undefined)."""
        q = as_point(q)
        p = self._A @ q
        if p.is_zero():
            raise PointError("q is the camera centre: A q = 0 is not a point of P^2 (seed 000 §2, footnote 1)")
        return p

    def depth_sign(self, q) -> int:
        """sign(depth(q; A)) of seed 000 eq. (2): +1 in front, -1 behind, 0 on the principal plane.

        Defined for finite q (q_4 != 0) and finite cameras; an error at infinity, where depth is undefined.
        Equal to sign(n_A^T q) * sign(q_4); independent of the scale of q and of A.
        """
        self.require_finite("depth (seed 000 eq. (2)) is defined for finite cameras")
        q = as_point(q)
        if q[3] == 0:
            raise PointError("depth (seed 000 eq. (2)) is undefined for points at infinity (q_4 = 0)")
        return sign(self.principal_ray.dot(q)) * sign(q[3])

    def chirality(self, q) -> int:
        """chi(q; A) = sign(depth(q; A)) in {-1, +1} (seed 000 §3): finite q off the principal plane only."""
        s = self.depth_sign(q)
        if s == 0:
            raise PointError("chi(q; A) is defined only off the principal plane (seed 000 §3); depth(q; A) = 0")
        return s

    def depth_expr(self, q):
        """The exact value of depth(q; A), seed 000 eq. (2), as a sympy expression (its norm is irrational)."""
        import sympy

        self.require_finite("depth (seed 000 eq. (2)) is defined for finite cameras")
        q = as_point(q)
        if q[3] == 0:
            raise PointError("depth (seed 000 eq. (2)) is undefined for points at infinity (q_4 = 0)")
        R = lambda x: sympy.Rational(int(x.p), int(x.q))  # noqa: E731
        norm = sympy.sqrt(sum(R(self._A[2, j]) ** 2 for j in range(3)))
        return R(self.principal_ray.dot(q)) / (abs(R(self.det_G)) * norm * R(q[3]))

    def depth_float(self, q) -> float:
        """depth(q; A) of seed 000 eq. (2) as a float (the exact value rounded; sign always correct)."""
        import sympy

        e = self.depth_expr(q)
        return float(sympy.N(e, 30))

    # homographies (seed 000 §5.1)
    def transformed(self, H) -> "Camera":
        """The camera A H^{-1} of the reconstruction (A H^{-1}, H Q) (seed 000 §5.1)."""
        H = as_matrix(H, shape=(4, 4))
        return Camera(self._A @ H.inverse())

    def scaled(self, lam) -> "Camera":
        """lambda A (same projective camera)."""
        from ..numbers import to_rational

        lam = to_rational(lam)
        if lam == 0:
            raise CameraError("scaling a camera by 0 does not give a camera")
        return Camera(self._A * lam)

    # conversions and dunders
    def to_numpy(self):
        return self._A.to_numpy()

    def to_strings(self) -> list:
        return self._A.to_strings()

    def __eq__(self, other) -> bool:
        return isinstance(other, Camera) and self._A == other._A

    def __hash__(self) -> int:
        return hash(self._A)

    def __repr__(self) -> str:
        return f"Camera({self._A.to_strings()})"


def as_camera(A) -> Camera:
    return A if isinstance(A, Camera) else Camera(A)


def camera_from_blocks(G, t) -> Camera:
    """The camera [G | t]."""
    return Camera(hstack([as_matrix(G, shape=(3, 3)), as_vector(t)]))


def camera_from_ray(n, center) -> Camera:
    """A finite camera whose principal ray is exactly ``n`` and whose centre is the finite point ``center``
    (a 3-vector, or a 4-vector with nonzero last entry).

    Construction: G = [e_a / D; e_b; n_{1:3}] with e_a, e_b standard basis rows such that
    D = det([e_a; e_b; n_{1:3}]) != 0, so det G = 1 and n_A = det(G) A_{3,.}^T = (n_{1:3}, t_3); t = -G c~.
    The last entry of n_A is then -n_{1:3}.c~, so the construction needs n^T (c~, 1) = 0 (the centre lies on its
    own principal plane, seed 000 §2); otherwise a CameraError.
    """
    from ..numbers import Matrix

    n = as_vector(n)
    if len(n) != 4:
        raise ShapeError(f"a principal ray is a 4-vector, got length {len(n)}")
    c = as_vector(center)
    if len(c) == 4:
        if c[3] == 0:
            raise CameraError("a finite camera has a finite centre")
        c = c[0:3] / c[3]
    if len(c) != 3:
        raise ShapeError("the centre is a 3-vector or a homogeneous 4-vector")
    if all(x == 0 for x in n[0:3]):
        raise CameraError("a principal ray of a finite camera has (n_1, n_2, n_3) != 0")
    if n.dot(Vector(list(c) + [1])) != 0:
        raise CameraError("the centre must lie on the principal plane: n^T (c, 1) = 0 (seed 000 §2)")
    e = [Vector([1 if k == i else 0 for k in range(3)]) for i in range(3)]
    for a in range(3):
        for b in range(3):
            if a == b:
                continue
            D = Matrix.from_rows([e[a], e[b], n[0:3]]).det()
            if D != 0:
                G = Matrix.from_rows([e[a] / D, e[b], n[0:3]])
                return Camera(hstack([G, -(G @ c)]))
    raise AssertionError("unreachable: some pair of basis rows completes n_{1:3} to a basis")
