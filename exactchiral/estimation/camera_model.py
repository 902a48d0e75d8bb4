"""The camera model of seed 002 Part I (§1:3): pinhole, CCD and projective calibration matrices, the camera
``u = K R [I | -c] x`` (1.6), the hierarchy of camera models as exact predicates, and their degrees of freedom as
tangent-space dimensions.

Formulas (report numbering):

* (1.1) basic pinhole: ``(x, y, z) -> (f x / z, f y / z)``, the point where the line from the centre (the origin)
  to ``x`` meets the focal plane ``z = f`` (:func:`basic_pinhole`, :func:`focal_plane_intersection`);
* (1.2) in homogeneous coordinates ``(x, y, z, 1) -> (f x, f y, z) = diag(f, f, 1) [I | 0] x``
  (:func:`basic_pinhole_matrix`);
* (1.3) principal point offset ``(x, y, z) -> (f x / z + p_u, f y / z + p_v)``, the matrix
  ``[[f, 0, p_u, 0], [0, f, p_v, 0], [0, 0, 1, 0]]`` (:func:`principal_offset_matrix`);
* world to camera frame ``x' = R (x - c)``, homogeneously ``[[R, -R c], [0, 1]]`` (:func:`world_to_camera`);
* (1.4)-(1.6) ``u = K R [I | -c] x`` with (1.5) ``K = [[f, 0, p_u], [0, f, p_v], [0, 0, 1]]``
  (:func:`pinhole_calibration`, :func:`camera_from_krc`);
* (1.7) CCD: ``diag(m_u, m_v, 1) K_(1.5) = [[k_u, 0, p_u], [0, k_v, p_v], [0, 0, 1]]``, ``k_u = f m_u``,
  ``k_v = f m_v`` (:func:`ccd_calibration`);
* (1.8) projective: ``K = [[k_u, s, p_u], [0, k_v, p_v], [0, 0, 1]]`` with skew s (:func:`calibration_matrix`);
* (1.9) the general projective camera: any 3x4 matrix of rank 3, defined up to scale (:class:`Camera`).

The hierarchy (§1:3, after (1.9)) as predicates on a camera matrix P (each invariant under P -> lambda P):
general projective (rank 3) ⊃ finite (det M != 0) ⊃ zero-skew (K of form (1.7)) ⊃ pinhole (zero skew and
k_u = k_v, K of form (1.5); the text says "of the form (1.4)", meaning the K of (1.4)-(1.5)) ⊃ calibrated
(``P = [R | -R c]`` up to scale, K = I).  K is the upper-triangular factor with positive diagonal of
``M M^T = K K^T`` (see :mod:`.kr`), so every predicate is a rational condition on ``A = M M^T`` (no square root):
zero skew iff ``A_12 A_33 = A_13 A_23``; then pinhole iff ``A_11 - A_13^2 / A_33 = A_22 - A_23^2 / A_33``;
calibrated iff ``A`` is a multiple of I.

Degrees of freedom (§1:3: pinhole 9 (1.6), CCD 10 (1.7), projective 11 (1.8)) are the dimensions of the image
of each parametrisation in P^11 (cameras up to scale): ``rank [J | vec P] - 1`` with J the exact Jacobian of
``theta -> vec P(theta)`` at a rational point (:func:`tangent_dimension`).  Rotations are parametrised by the
Cayley numerator ``(1 - w.w) I + 2 w w^T + 2 [w]_x = (1 + w.w) R(w)``, a polynomial, which changes P only by a
scale.  The rank at one point is a lower bound of the generic rank and the number of parameters an upper bound,
so a rank equal to the parameter count at one exact point proves the count.
"""

from __future__ import annotations

from flint import fmpq, fmpq_mat, fmpq_mpoly_ctx

from ..errors import CameraError, PointError, ShapeError
from ..geometry import Camera, as_camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, hstack, identity, to_rational

__all__ = ["basic_pinhole", "focal_plane_intersection", "basic_pinhole_matrix", "principal_offset",
           "principal_offset_matrix", "world_to_camera", "pinhole_calibration", "ccd_calibration",
           "calibration_matrix", "camera_from_krc", "gram", "is_general_projective", "is_finite_camera",
           "is_zero_skew", "is_pinhole", "is_calibrated", "camera_class", "HIERARCHY", "MODELS",
           "model_parameters", "model_camera", "jacobian", "tangent_dimension", "cayley_numerator",
           "cayley_rotation"]

#: the camera models of §1:3 from the most general to the most special
HIERARCHY = ("general projective", "finite", "zero-skew", "pinhole", "calibrated")


def _q(x) -> fmpq:
    return to_rational(x)


# --- (1.1)-(1.3): central projection ------------------------------------------------------------------------

def basic_pinhole(f, x) -> Vector:
    """(1.1): ``(x, y, z) -> (f x / z, f y / z)`` (a non-homogeneous 3-vector x with z != 0)."""
    f, x = _q(f), as_vector(x)
    if len(x) != 3:
        raise ShapeError(f"(1.1) maps a point (x, y, z) of R^3, got length {len(x)}")
    if x[2] == 0:
        raise PointError("(1.1) is undefined for z = 0 (the point lies in the plane of the centre)")
    return Vector([f * x[0] / x[2], f * x[1] / x[2]])


def focal_plane_intersection(f, x) -> Vector:
    """The point ``lambda x`` where the line from the centre (the origin) through x meets the focal plane z = f
    (Fig. 1.1): the plane equation ``e_3 . (lambda x) = f`` gives ``lambda = f / x_3``."""
    f, x = _q(f), as_vector(x)
    if len(x) != 3:
        raise ShapeError(f"a point of R^3 has 3 coordinates, got {len(x)}")
    if x[2] == 0:
        raise PointError("the line through the centre and x is parallel to the focal plane (z = 0)")
    return x * (f / x[2])


def basic_pinhole_matrix(f) -> Matrix:
    """(1.2): ``diag(f, f, 1) [I | 0]`` (the text's own factorisation of the garbled printed matrix)."""
    f = _q(f)
    return Matrix([[f, 0, 0, 0], [0, f, 0, 0], [0, 0, 1, 0]])


def principal_offset(f, p_u, p_v, x) -> Vector:
    """(1.3), inhomogeneous: ``(x, y, z) -> (f x / z + p_u, f y / z + p_v)``."""
    b = basic_pinhole(f, x)
    return Vector([b[0] + _q(p_u), b[1] + _q(p_v)])


def principal_offset_matrix(f, p_u, p_v) -> Matrix:
    """(1.3), homogeneous: ``[[f, 0, p_u, 0], [0, f, p_v, 0], [0, 0, 1, 0]]`` (blank entries of the print are 0)."""
    f, p_u, p_v = _q(f), _q(p_u), _q(p_v)
    return Matrix([[f, 0, p_u, 0], [0, f, p_v, 0], [0, 0, 1, 0]])


def world_to_camera(R, c) -> Matrix:
    """``[[R, -R c], [0, 1]]`` (4x4): ``x' = R (x - c)`` in homogeneous coordinates (§1:3)."""
    R, c = as_matrix(R, shape=(3, 3)), as_vector(c)
    t = -(R @ c)
    return Matrix([list(R.row(i)) + [t[i]] for i in range(3)] + [[0, 0, 0, 1]])


# --- (1.5)-(1.8): calibration matrices and the camera K R [I | -c] ----------------------------------------

def pinhole_calibration(f, p_u, p_v) -> Matrix:
    """(1.5): ``K = [[f, 0, p_u], [0, f, p_v], [0, 0, 1]]``."""
    return calibration_matrix(f, f, p_u, p_v, 0)


def ccd_calibration(f, m_u, m_v, p_u, p_v) -> Matrix:
    """(1.7): ``diag(m_u, m_v, 1) K_(1.5)``: ``k_u = f m_u``, ``k_v = f m_v``, principal point ``(m_u p_u, m_v p_v)``
    in pixels (the report renames these p_u, p_v)."""
    D = Matrix([[_q(m_u), 0, 0], [0, _q(m_v), 0], [0, 0, 1]])
    return D @ pinhole_calibration(f, p_u, p_v)


def calibration_matrix(k_u, k_v, p_u, p_v, s=0) -> Matrix:
    """(1.8): ``K = [[k_u, s, p_u], [0, k_v, p_v], [0, 0, 1]]``."""
    return Matrix([[_q(k_u), _q(s), _q(p_u)], [0, _q(k_v), _q(p_v)], [0, 0, 1]])


def camera_from_krc(K, R, c) -> Camera:
    """(1.6): ``P = K R [I | -c]`` (K 3x3, R 3x3, c a point of R^3).  A CameraError if K R is singular."""
    K, R, c = as_matrix(K, shape=(3, 3)), as_matrix(R, shape=(3, 3)), as_vector(c)
    if len(c) != 3:
        raise ShapeError(f"the centre c is a point of R^3 (3 coordinates), got {len(c)}")
    M = K @ R
    return Camera(hstack([M, -(M @ c)]))


# --- the hierarchy, decided exactly on A = M M^T --------------------------------------------------------------

def gram(P) -> Matrix:
    """``A = M M^T`` of ``P = [M | p_4]`` (= K K^T up to the scale of P, see :mod:`.kr`)."""
    M = as_camera(P).G
    return M @ M.T


def is_general_projective(P) -> bool:
    """(1.9): a 3x4 matrix of rank 3."""
    if isinstance(P, Camera):
        return True
    M = as_matrix(P)
    return M.shape == (3, 4) and M.rank() == 3


def is_finite_camera(P) -> bool:
    """Finite projective camera: ``P = [M | -M c]`` with M non-singular (centre not at infinity)."""
    return is_general_projective(P) and as_camera(P).is_finite


def is_zero_skew(P) -> bool:
    """Zero-skew: finite and K of the form (1.7): ``K_12 = 0`` iff ``A_12 A_33 = A_13 A_23`` (A = M M^T)."""
    if not is_finite_camera(P):
        return False
    A = gram(P)
    return A[0, 1] * A[2, 2] == A[0, 2] * A[1, 2]


def is_pinhole(P) -> bool:
    """Pinhole: zero skew and ``k_u = k_v`` (K of the form (1.5)): ``k_u^2 = A_11 - A_13^2/A_33`` and
    ``k_v^2 = A_22 - A_23^2/A_33`` (times the positive scale 1/A_33, the same for both)."""
    if not is_zero_skew(P):
        return False
    A = gram(P)
    return A[0, 0] - A[0, 2] ** 2 / A[2, 2] == A[1, 1] - A[1, 2] ** 2 / A[2, 2]


def is_calibrated(P) -> bool:
    """Calibrated: ``P = lambda [R | -R c]`` with R a rotation, i.e. K = I: ``M M^T`` is a multiple of I."""
    if not is_finite_camera(P):
        return False
    A = gram(P)
    return A == identity(3) * A[0, 0]


def camera_class(P) -> str:
    """The most special class of :data:`HIERARCHY` that P belongs to (a CameraError if rank P < 3)."""
    if not is_general_projective(P):
        raise CameraError("not a projective camera: a general projective camera is a 3x4 matrix of rank 3 (1.9)")
    tests = (is_finite_camera, is_zero_skew, is_pinhole, is_calibrated)
    name = HIERARCHY[0]
    for cls, test in zip(HIERARCHY[1:], tests):
        if not test(P):
            break
        name = cls
    return name


# --- degrees of freedom as tangent-space dimensions ----------------------------------------------------------

_ROT = ("w1", "w2", "w3")
_CEN = ("c1", "c2", "c3")
#: model -> parameter names (the rotation as Cayley parameters w, the centre c)
MODELS = {
    "pinhole": ("f", "pu", "pv") + _ROT + _CEN,                     # (1.5)-(1.6): 9 parameters
    "ccd": ("ku", "kv", "pu", "pv") + _ROT + _CEN,                  # (1.7): 10
    "projective": ("ku", "kv", "s", "pu", "pv") + _ROT + _CEN,      # (1.8): 11
    "calibrated": _ROT + _CEN,                                      # K = I: 6
    "finite": tuple(f"m{i}{j}" for i in range(1, 4) for j in range(1, 4)) + _CEN,   # [M | -M c]: 12
    "general": tuple(f"p{i}{j}" for i in range(1, 4) for j in range(1, 5)),        # (1.9): 12 entries
}


def model_parameters(model: str) -> tuple:
    if model not in MODELS:
        raise ValueError(f"unknown camera model {model!r}; expected one of {tuple(MODELS)}")
    return MODELS[model]


def cayley_numerator(w) -> list:
    """``(1 - w.w) I + 2 w w^T + 2 [w]_x`` as nested lists over any ring (= (1 + w.w) R(w), R(w) the Cayley
    rotation ``(I + [w]_x)(I - [w]_x)^{-1}``)."""
    w1, w2, w3 = w
    n = w1 * w1 + w2 * w2 + w3 * w3
    one = n - n + 1
    S = [[0 * w1, -w3, w2], [w3, 0 * w1, -w1], [-w2, w1, 0 * w1]]
    return [[(one - n if i == j else 0 * w1) + 2 * w[i] * w[j] + 2 * S[i][j] for j in range(3)] for i in range(3)]


def cayley_rotation(w) -> Matrix:
    """The exact rational rotation ``R(w) = cayley_numerator(w) / (1 + w.w)`` (R R^T = I, det R = 1)."""
    w = as_vector(w)
    if len(w) != 3:
        raise ShapeError(f"Cayley parameters are a 3-vector, got length {len(w)}")
    return Matrix(cayley_numerator(list(w))) / (1 + w.dot(w))


def _mat_mul(A, B):
    return [[sum((A[i][k] * B[k][j] for k in range(1, len(B))), A[i][0] * B[0][j]) for j in range(len(B[0]))]
            for i in range(len(A))]


def model_camera(model: str, values: dict):
    """The camera matrix (nested lists, 3x4) of ``model`` at ``values`` (name -> ring element): the same
    formula serves exact rationals and polynomials."""
    names = model_parameters(model)
    v = [values[n] for n in names]
    z = v[0] - v[0]
    one = z + 1
    if model == "general":
        return [v[4 * i:4 * i + 4] for i in range(3)]
    c = [values[n] for n in _CEN]
    if model == "finite":
        M = [v[3 * i:3 * i + 3] for i in range(3)]
    else:
        R = cayley_numerator([values[n] for n in _ROT])
        if model == "calibrated":
            K = [[one, z, z], [z, one, z], [z, z, one]]
        elif model == "pinhole":
            f, pu, pv = (values[n] for n in ("f", "pu", "pv"))
            K = [[f, z, pu], [z, f, pv], [z, z, one]]
        elif model == "ccd":
            ku, kv, pu, pv = (values[n] for n in ("ku", "kv", "pu", "pv"))
            K = [[ku, z, pu], [z, kv, pv], [z, z, one]]
        else:
            ku, kv, s, pu, pv = (values[n] for n in ("ku", "kv", "s", "pu", "pv"))
            K = [[ku, s, pu], [z, kv, pv], [z, z, one]]
        M = _mat_mul(K, R)
    t = [-(M[i][0] * c[0] + M[i][1] * c[1] + M[i][2] * c[2]) for i in range(3)]
    return [M[i] + [t[i]] for i in range(3)]


def jacobian(model: str, point: dict) -> tuple:
    """``(J, P)``: the exact 12 x n Jacobian of ``theta -> vec P(theta)`` (row-major vec) at the rational point
    ``point`` (name -> number), from polynomial derivatives, and ``P(point)`` (3x4 Matrix)."""
    names = model_parameters(model)
    ctx = fmpq_mpoly_ctx.get(names, "lex")
    gens = dict(zip(names, ctx.gens()))
    P = model_camera(model, gens)
    at = [to_rational(point[n]) for n in names]
    entries = [P[i][j] for i in range(3) for j in range(4)]
    J = Matrix._wrap(fmpq_mat(12, len(names), [e.derivative(n)(*at) for e in entries for n in names]))
    P0 = Matrix([[P[i][j](*at) for j in range(4)] for i in range(3)])
    return J, P0


def tangent_dimension(model: str, point: dict) -> dict:
    """The dimension of the image of the model's parametrisation in P^11 at ``point``:
    ``rank [J | vec P] - 1`` (the tangent space of the cameras up to scale), with the data that proves it."""
    J, P0 = jacobian(model, point)
    vecP = Matrix([[x] for x in P0.entries()])
    aug = hstack([J, vecP])
    r = aug.rank()
    return {"model": model, "parameters": len(model_parameters(model)), "rank_J": J.rank(),
            "rank_J_with_P": r, "dimension": r - 1, "camera": P0}
