"""The theory of the fundamental matrix, seed 002 §2:2 (exact, over Q).  Convention: ``u'^T F u = 0``, u in image
1 (camera P), u' in image 2 (camera P'); F's rows index image 2 (as :func:`exactchiral.tensors.fundamental_matrix`).

* (2.11) ``[t]_x`` (:func:`exactchiral.tensors.skew`, the standard matrix; the printed (2.11) is
  :func:`skew_as_printed`), ``t x M`` (columns) and ``M x t`` (rows) by actual cross products
  (:func:`cross_columns`, :func:`cross_rows`); the essential matrix ``Q = t x R`` (:func:`essential_matrix`);
* (2.12)-(2.13) for finite cameras ``P = [M | -M c]``, ``P' = [M' | -M' c']``: the epipolar line
  ``M'(c - c') x M' M^{-1} u`` and ``F = [M'(c - c')]_x M' M^{-1}`` (:func:`epipolar_line_212`,
  :func:`fundamental_213`); the epipoles (:func:`epipoles`);
* Proposition 2.2's three formulas and the cofactor identity ``M^* [t]_x = [M t]_x M`` (:func:`proposition_22_forms`,
  :func:`cofactor`);
* Proposition 2.3: ``(P, P')`` realises F iff ``P'^T F P`` is skew-symmetric (:func:`is_realisation`); the space
  of all such F (:func:`realisation_space`: dimension 1 for distinct centres, 3 for coincident ones);
* Proposition 2.4, the normal form ``P_0 H^{-1} = [I | 0]`` with every other centre finite (:func:`normal_form`,
  :func:`complete_to_homography`, :func:`plane_avoiding`);
* Proposition 2.5 ``F = t x M`` for ``([I | 0], [M | t])``, any M (:func:`fundamental_canonical`), and F of any two
  cameras through the normal form (:func:`fundamental_from_cameras`);
* the factorisation of F into cameras: the report's SVD recipe ``F = S M``, ``S = U Z U^T``,
  ``M = U E diag(r, s, alpha) V^T`` for an exact orthogonal U, V (:func:`svd_factorisation`), and a rational
  factorisation of any rank-2 F built on :func:`exactchiral.tensors.factorisation.factor_fundamental`
  (:func:`factor_into_cameras`);
* Lemma 2.6 with its scale (:func:`lemma_26_relation`) and Theorem 2.7's constructive H
  (:func:`relating_homography`);
* §2:2.3 point reconstruction ``M' u = beta u' - alpha t'``, ``x = (u; alpha)`` (:func:`reconstruct_point`).

Every "=" between homogeneous objects in the report holds up to a nonzero scale (§1:2); the functions here return
exact matrices with the scale the formula gives, and the relations between them (det M', det M, k, lambda) are
stated where they are known.
"""

from __future__ import annotations

from dataclasses import dataclass

from flint import fmpq, fmpq_mat

from ..errors import CameraError, InconsistentSystemError, InputError, PointError, ShapeError
from ..geometry import Camera, as_camera
from ..numbers import Matrix, Vector, as_matrix, as_vector, hstack, identity
from ..tensors import skew
from ..tensors.factorisation import factor_fundamental

__all__ = ["cross_columns", "cross_rows", "skew_as_printed", "essential_matrix", "cofactor", "epipolar_line_212",
           "fundamental_213", "proposition_22_forms", "epipoles", "is_skew", "is_realisation",
           "realisation_space", "complete_to_homography", "plane_avoiding", "plane_homography", "NormalForm",
           "normal_form", "canonical_pair", "fundamental_canonical", "fundamental_from_cameras", "E", "Z",
           "svd_factorisation", "vector_of_skew", "factor_into_cameras", "lemma_26_relation",
           "relating_homography", "reconstruct_point", "I0"]

#: [I | 0]
I0 = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
#: the matrices of the report's SVD factorisation (§2:2.2)
E = Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
Z = Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 0]])


# --- (2.11) and the cross-product notation ----------------------------------------------------------------

def cross_columns(t, M) -> Matrix:
    """``t x M``: the matrix whose columns are ``t x`` (the columns of M) (§2:2)."""
    t, M = as_vector(t), as_matrix(M, shape=(3, 3))
    return Matrix.from_columns([t.cross(M.col(j)) for j in range(3)])


def cross_rows(M, t) -> Matrix:
    """``M x t``: the matrix whose rows are (the rows of M) ``x t`` (§2:2)."""
    t, M = as_vector(t), as_matrix(M, shape=(3, 3))
    return Matrix.from_rows([M.row(i).cross(t) for i in range(3)])


def skew_as_printed(t) -> Matrix:
    """(2.11) as printed: ``[[0, -t_x, t_y], [t_x, 0, -t_z], [-t_y, t_z, 0]]`` (not the cross-product matrix;
    ERRATA E62)."""
    tx, ty, tz = as_vector(t)
    z = fmpq(0)
    return Matrix([[z, -tx, ty], [tx, z, -tz], [-ty, tz, z]])


def vector_of_skew(S) -> Vector:
    """t with ``S = [t]_x`` (S skew-symmetric), else an InputError."""
    S = as_matrix(S, shape=(3, 3))
    if S.T != -S:
        raise InputError("the matrix is not skew-symmetric, so it is no [t]_x")
    return Vector([S[2, 1], S[0, 2], S[1, 0]])


def essential_matrix(R, t) -> Matrix:
    """Longuet-Higgins' ``Q = t x R`` for ``[I | 0]`` and ``[R | t]`` (§2:2)."""
    return skew(t) @ as_matrix(R, shape=(3, 3))


def cofactor(M) -> Matrix:
    """The cofactor matrix ``M^*`` (entry (i, j) = (-1)^{i+j} times the (i, j) minor; ``= det(M) M^{-T}`` when M is
    invertible, the transpose of the adjugate), for any 3x3 M."""
    M = as_matrix(M, shape=(3, 3))
    out = []
    for i in range(3):
        for j in range(3):
            rows = [r for r in range(3) if r != i]
            cols = [c for c in range(3) if c != j]
            m = M[rows[0], cols[0]] * M[rows[1], cols[1]] - M[rows[0], cols[1]] * M[rows[1], cols[0]]
            out.append(m if (i + j) % 2 == 0 else -m)
    return Matrix._wrap(fmpq_mat(3, 3, out))


# --- (2.12)-(2.13) and Proposition 2.2 -----------------------------------------------------------------------

def _finite_blocks(P, what: str):
    P = as_camera(P)
    if not P.is_finite:
        raise CameraError(f"{what} is at infinity (det M = 0): (2.12)-(2.13) and Proposition 2.2 are derived for "
                          "finite cameras P = [M | -M c]")
    return P.G, P.center_affine


def epipolar_line_212(P, P2, u) -> Vector:
    """(2.12): ``M'(c - c') x M' M^{-1} u``, the line through the images in P' of the centre ``(c; 1)`` and of the
    point at infinity ``(M^{-1} u; 0)`` of the ray of u."""
    M, c = _finite_blocks(P, "P")
    M2, c2 = _finite_blocks(P2, "P'")
    return (M2 @ (c - c2)).cross(M2 @ (M.inverse() @ as_vector(u)))


def fundamental_213(P, P2) -> Matrix:
    """(2.13): ``F = [M'(c - c')]_x M' M^{-1}`` for finite cameras."""
    M, c = _finite_blocks(P, "P")
    M2, c2 = _finite_blocks(P2, "P'")
    return skew(M2 @ (c - c2)) @ M2 @ M.inverse()


def proposition_22_forms(P, P2) -> tuple:
    """Proposition 2.2's three formulas, ``[M'(c'-c)]_x M'M^{-1}``, ``M'^{-T} [c'-c]_x M^{-1}`` and
    ``(M'M^{-1})^{-T} [M(c'-c)]_x``.  They are equal up to scale: form 1 = det(M') form 2, form 3 = det(M) form 2
    (from ``M^* [t]_x = [M t]_x M``, M^* the cofactor matrix)."""
    M, c = _finite_blocks(P, "P")
    M2, c2 = _finite_blocks(P2, "P'")
    d = c2 - c
    Mi = M.inverse()
    f1 = skew(M2 @ d) @ M2 @ Mi
    f2 = M2.inverse().T @ skew(d) @ Mi
    f3 = (M2 @ Mi).inverse().T @ skew(M @ d)
    return f1, f2, f3


def epipoles(F) -> tuple:
    """``(p, p')`` with ``F p = 0`` (image 1: the image of the second centre) and ``p'^T F = 0`` (image 2), as
    primitive integer vectors (their signs are arbitrary); F must have rank 2."""
    F = as_matrix(F, shape=(3, 3))
    if F.rank() != 2:
        raise InputError(f"a fundamental matrix has rank 2 (Proposition 2.1 (1)), this one has rank {F.rank()}")
    return F.nullspace()[0].primitive(), F.T.nullspace()[0].primitive()


# --- Proposition 2.3: realisations --------------------------------------------------------------------------

def is_skew(A) -> bool:
    A = as_matrix(A)
    return A.T == -A


def is_realisation(F, P, P2) -> bool:
    """Proposition 2.3: ``(P, P')`` is a realisation of F iff ``P'^T F P`` is skew-symmetric."""
    F = as_matrix(F, shape=(3, 3))
    return is_skew(as_camera(P2).matrix.T @ F @ as_camera(P).matrix)


def realisation_space(P, P2) -> list:
    """A basis of ``{F : P'^T F P skew-symmetric}`` (the linear system ``A + A^T = 0``, ``A = P'^T F P``, in the
    9 entries of F).  Dimension 1 when the centres differ, 3 when they coincide (§2:2.2)."""
    A, B = as_camera(P).matrix, as_camera(P2).matrix
    rows = []
    for a in range(4):
        for b in range(a, 4):
            rows.append([B[j, a] * A[i, b] + B[j, b] * A[i, a] for j in range(3) for i in range(3)])
    return [Matrix([[v[3 * j + i] for i in range(3)] for j in range(3)]) for v in Matrix(rows).nullspace()]


# --- Proposition 2.4: the normal form ----------------------------------------------------------------------

def complete_to_homography(P) -> Matrix:
    """``H = [P; r^T]`` non-singular, so that ``P H^{-1} = [I | 0]`` (proof of Proposition 2.4): ``det H = r^T c_P``
    (c_P the Cramer centre, seed 002 Def. 4.8), so r = e_4 for a finite camera, else the first e_k with
    ``(c_P)_k != 0``."""
    P = as_camera(P)
    c = P.cramer_center
    k = 3 if c[3] != 0 else next(i for i in range(4) if c[i] != 0)
    r = [1 if i == k else 0 for i in range(4)]
    return Matrix([list(P.row(i)) for i in range(3)] + [r])


def plane_avoiding(points) -> Vector:
    """A 3-vector v with ``(v^T, 1) x != 0`` for every given point x of P^3 (proof of Proposition 2.4).  The
    candidates ``v_k = (k, k^2, k^3)``, k = 0, 1, 2, ..., meet each point x != 0 in at most 3 values of k
    (``x_4 + x_1 k + x_2 k^2 + x_3 k^3`` is a nonzero polynomial), so the search ends within 3n + 1 tries."""
    pts = [as_vector(x) for x in points]
    for x in pts:
        if len(x) != 4 or x.is_zero():
            raise ShapeError("points of P^3 are nonzero 4-vectors")
    for k in range(3 * len(pts) + 1):
        v = Vector([k, k * k, k ** 3])
        h = Vector(list(v) + [1])
        if all(h.dot(x) != 0 for x in pts):
            return v
    raise AssertionError("unreachable: each point excludes at most 3 values of k")  # pragma: no cover


def plane_homography(v, k=1) -> Matrix:
    """``[[I, 0], [v^T, k]]`` (§2:2.2: it maps the plane ``(v^T, k)`` to infinity and fixes [I | 0] up to
    scale)."""
    v = as_vector(v)
    return Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(v) + [fmpq(k)]])


@dataclass(frozen=True)
class NormalForm:
    """Proposition 2.4's answer: ``H`` with ``cameras[0] H^{-1} = [I | 0]`` and every other centre finite;
    ``transformed`` are the ``P_i H^{-1}``; ``v`` the plane ``(v^T, 1)`` sent to infinity in the second step."""

    H: Matrix
    transformed: list
    v: Vector


def normal_form(cameras) -> NormalForm:
    """Proposition 2.4 by its proof: ``H_1 = [P_0; r]``, then ``H' = [[I, 0], [v^T, 1]]`` with ``(v^T, 1) c'_i != 0``
    for the centres c'_i of ``P_i H_1^{-1}`` (i >= 1); ``H = H' H_1``."""
    cams = [as_camera(P) for P in cameras]
    if not cams:
        raise InputError("Proposition 2.4 needs at least one camera")
    H1 = complete_to_homography(cams[0])
    H1i = H1.inverse()
    first = [Camera(P.matrix @ H1i) for P in cams]
    v = plane_avoiding([P.cramer_center for P in first[1:]]) if len(first) > 1 else Vector([0, 0, 0])
    H = plane_homography(v) @ H1
    Hi = H.inverse()
    return NormalForm(H, [Camera(P.matrix @ Hi) for P in cams], v)


# --- Proposition 2.5 and F of any two cameras ------------------------------------------------------------

def canonical_pair(M, t) -> tuple:
    """``([I | 0], [M | t])`` (Proposition 2.5; a CameraError if [M | t] has rank < 3)."""
    M, t = as_matrix(M, shape=(3, 3)), as_vector(t)
    return Camera(I0), Camera(hstack([M, t]))


def fundamental_canonical(M, t) -> Matrix:
    """Proposition 2.5: ``F = t x M = [t]_x M`` for ``P = [I | 0]``, ``P' = [M | t]`` (M possibly singular)."""
    return skew(as_vector(t)) @ as_matrix(M, shape=(3, 3))


def fundamental_from_cameras(P, P2) -> Matrix:
    """F of any two cameras (finite or not) by the route of §2:2.2: ``H = [P; r]`` gives ``P H^{-1} = [I | 0]``,
    ``P' H^{-1} = [M | t]`` and ``F = [t]_x M`` (Proposition 2.5); image points, hence F, are unchanged by H."""
    H = complete_to_homography(P)
    B = as_camera(P2).matrix @ H.inverse()
    return fundamental_canonical(B[:, 0:3], B.col(3))


# --- the factorisation of F into cameras ---------------------------------------------------------------------

def svd_factorisation(U, r, s, V, alpha) -> tuple:
    """The report's factorisation (§2:2.2) for ``F = U diag(r, s, 0) V^T``: ``S = U Z U^T``,
    ``M = U E diag(r, s, alpha) V^T``; returns ``(F, S, M)``.  U, V must be exactly orthogonal (rational ones:
    :func:`exactchiral.generate.rotation`, possibly times -1); then ``S M = F``, ``S = [t]_x`` with
    ``t = -det(U) u_3`` (u_3 the third column of U), and M is singular iff alpha = 0."""
    U, V = as_matrix(U, shape=(3, 3)), as_matrix(V, shape=(3, 3))
    if U @ U.T != identity(3) or V @ V.T != identity(3):
        raise InputError("the SVD factorisation needs orthogonal U and V (U U^T = V V^T = I exactly)")
    D0 = Matrix([[fmpq(r), 0, 0], [0, fmpq(s), 0], [0, 0, 0]])
    Da = Matrix([[fmpq(r), 0, 0], [0, fmpq(s), 0], [0, 0, fmpq(alpha)]])
    return U @ D0 @ V.T, U @ Z @ U.T, U @ E @ Da @ V.T


def factor_into_cameras(F, a=None) -> tuple:
    """``(t, M)`` with ``F = [t]_x M`` exactly (Proposition 2.5): the Hartley–Mundy form of the package's one
    factorisation, :func:`exactchiral.tensors.factorisation.factor_fundamental` (t primitive, spanning the left
    kernel; M non-singular, so ``P' = [M | t]`` has a finite centre).  With ``a``, ``M = M_0 + t a^T``,
    ``M_0 = -[t]_x F / |t|^2``: every M for this t (Lemma 2.6); it may be singular (a camera at infinity)."""
    fac = factor_fundamental(as_matrix(F, shape=(3, 3)))
    return (fac.t, fac.M) if a is None else (fac.t, fac.hartley_matrix(a))


def lemma_26_relation(t, M, t2, M2):
    """Lemma 2.6 with its scale: if ``[t]_x M = [t2]_x M2`` (rank 2), then ``t2 = k t`` and
    ``M2 = (M + t a^T) / k``; returns ``(k, a)``, or None if the two are not factorisations of one rank-2 F."""
    t, t2 = as_vector(t), as_vector(t2)
    M, M2 = as_matrix(M, shape=(3, 3)), as_matrix(M2, shape=(3, 3))
    F = skew(t) @ M
    if F.rank() != 2 or skew(t2) @ M2 != F:
        return None
    i = next(j for j in range(3) if t[j] != 0)
    k = t2[i] / t[i]
    if t2 != t * k:
        return None
    D = M2 * k - M
    a = D.row(i) / t[i]
    return (k, a) if D == t.column() @ a.row() else None


def relating_homography(pair1, pair2):
    """Theorem 2.7, constructively: for two camera pairs with proportional F, a non-singular H with
    ``P_1 H^{-1} = P_2`` exactly and ``P'_1 H^{-1} = rho P'_2``; returns ``(H, rho)``, or None when the F differ.

    Both pairs are first taken to ``[I | 0]`` by ``H_i = [P_i; r_i]`` (``P'_i H_i^{-1} = [M_i | t_i]``).  If
    ``[t_2]_x M_2 = lambda [t_1]_x M_1`` then ``t_2 = mu t_1`` and ``mu M_2 = lambda M_1 + t_1 a^T`` (Lemma 2.6 with
    its scales), and ``G = [[I, 0], [a^T / lambda, mu^2 / lambda]]`` gives ``[I | 0] G = [I | 0]`` and
    ``[M_1 | t_1] G = (mu / lambda) [M_2 | t_2]``; ``H^{-1} = H_1^{-1} G H_2``.  (The printed proof takes
    lambda = mu = 1.)"""
    (P1, Q1), (P2, Q2) = [(as_camera(a), as_camera(b)) for a, b in (pair1, pair2)]
    H1, H2 = complete_to_homography(P1), complete_to_homography(P2)
    B1, B2 = Q1.matrix @ H1.inverse(), Q2.matrix @ H2.inverse()
    M1, t1, M2, t2 = B1[:, 0:3], B1.col(3), B2[:, 0:3], B2.col(3)
    F1, F2 = skew(t1) @ M1, skew(t2) @ M2
    if F1.rank() != 2 or F2.rank() != 2:
        return None
    i, j = next((i, j) for i in range(3) for j in range(3) if F1[i, j] != 0)
    lam = F2[i, j] / F1[i, j]
    if F2 != F1 * lam:
        return None
    rel = lemma_26_relation(t1, M1 * lam, t2, M2)
    if rel is None:
        return None
    mu, a = rel
    G = Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], list(a / lam) + [mu * mu / lam]])
    Hinv = H1.inverse() @ G @ H2
    return Hinv.inverse(), mu / lam


# --- §2:2.3 point reconstruction ----------------------------------------------------------------------------

def reconstruct_point(M2, t2, u, u2) -> tuple:
    """§2:2.3: for ``P = [I | 0]``, ``P' = [M' | t']`` and a match ``u <-> u'`` (``u'^T [t']_x M' u = 0``), solve
    ``M' u = beta u' - alpha t'`` and return ``(x, alpha, beta)`` with ``x = (u; alpha)``: ``P x = u`` and
    ``P' x = beta u'``.  PointError when u' is the epipole t' (alpha, beta not unique), when the pair violates the
    epipolar constraint, or when beta = 0 (u is the image-1 epipole: x would be the centre of P', which P'
    does not image)."""
    M2, t2, u, u2 = as_matrix(M2, shape=(3, 3)), as_vector(t2), as_vector(u), as_vector(u2)
    A = Matrix.from_columns([u2, -t2])
    if A.rank() < 2:
        raise PointError("u' is the epipole of image 2 (u' ~ t'): M' u = beta u' - alpha t' does not determine "
                         "alpha, beta (the match may come from any point of the baseline)")
    rhs = M2 @ u
    try:
        sol = A.solve(rhs)
    except InconsistentSystemError:
        raise PointError("the pair violates the epipolar constraint u'^T F u = 0, so u', M'u, t' are "
                         "independent") from None
    beta, alpha = sol[0], sol[1]
    if beta == 0:
        raise PointError("u is the epipole of image 1 (M' u ~ t'): x = (u; alpha) is the centre of P' and P' x = 0")
    return Vector(list(u) + [alpha]), alpha, beta
