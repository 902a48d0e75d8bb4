"""Reconstruction equations and scale factors (seed 001, Triggs §6 and §10, Table 2).

Given image points ``x^{A_i}`` that may be projections of one world point, the unknown **scale factors**
``lambda_i`` (§6; now called projective depths) satisfy ``P^{A_i}_a x^a = lambda_i x^{A_i}``:

* the **basic reconstruction equations** (§6): ``[P^alpha_a | diag(x^{A_1}, .., x^{A_m})] (x^a; -lambda_1; ..;
  -lambda_m) = 0``, a (D+m) x (d+1+m) system (:func:`basic_reconstruction_matrix`, any block sizes, so 1D cameras
  are included);
* the **reduced reconstruction equations** (§6): ``(x^{0_i} P^{A_i}_a - x^{A_i} P^{0_i}_a) x^a = 0`` for
  ``A_i = 1..D_i``, a D x (d+1) system assuming ``x^{0_i} != 0`` (:func:`reduced_reconstruction_matrix`, with an
  explicit relabelling option), and ``lambda_i = (P^{0_i}_a x^a) / x^{0_i}``;
* the **joint image reconstruction equations** (§6, §10): ``I^{[alpha_0 .. alpha_d} (sum_i lambda_i x^{A_i})^{beta]}
  = 0`` (the extraction drops the brackets), linear in the lambdas (:func:`joint_image_system`), solved exactly by
  :func:`reconstruct_in_joint_image` without any world basis;
* Table 2 (§10): the five basic types of these equations written with the matching tensors, rows R1-R5, each a
  function returning, for every free index, the coefficients of ``lambda_1 .. lambda_m`` (over any ring).  As
  printed, R1 and R2 hold only with the table epipole ``\\hat e = -e`` and R4 holds only with the signs of its
  ``lambda_3`` and ``lambda_4`` terms reversed (:data:`TABLE2_PRINTED` / :data:`TABLE2`).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations, product

from flint import fmpq

from ..errors import PointError, ShapeError
from ..numbers import Matrix, Vector, as_vector
from .grassmann_identities import EPS
from .joint_image import JointImage

__all__ = ["basic_reconstruction_matrix", "reduced_reconstruction_matrix", "reconstruct", "Reconstruction",
           "scale_factors_from_point", "joint_image_system", "reconstruct_in_joint_image", "JointTensors",
           "TABLE2", "TABLE2_PRINTED", "TABLE2_LABELS", "TABLE2_IMAGES", "table2_residual", "table2_lambda_system",
           "lambda_ratio_R1"]

R3 = range(3)
_Z = fmpq(0)


def _pts(J: JointImage, points) -> list:
    pts = [as_vector(x) for x in points]
    if len(pts) != J.m:
        raise ShapeError(f"{J.m} cameras but {len(pts)} image points")
    for i, (x, b) in enumerate(zip(pts, J.blocks)):
        if len(x) != b:
            raise ShapeError(f"image {i + 1} has {b} homogeneous coordinates, got {len(x)}")
        if x.is_zero():
            raise PointError(f"the zero vector is not an image point (image {i + 1})")
    return pts


def basic_reconstruction_matrix(cameras, points) -> Matrix:
    """``[P^alpha_a | diag(x^{A_1}, .., x^{A_m})]``, (D+m) x (d+1+m) (seed 001 §6); null vectors
    ``(x^a; -lambda_1; ..; -lambda_m)``."""
    J = cameras if isinstance(cameras, JointImage) else JointImage(cameras)
    pts = _pts(J, points)
    rows = []
    for i, x in enumerate(pts):
        for A in range(J.blocks[i]):
            rows.append(list(J.cameras[i].row(A)) + [x[A] if k == i else _Z for k in range(J.m)])
    return Matrix(rows)


def reduced_reconstruction_matrix(cameras, points, relabel: bool = False) -> Matrix:
    """``(x^{0_i} P^{A_i} - x^{A_i} P^{0_i})``, A_i = 1..D_i, stacked (D x (d+1), seed 001 §6).  The paper assumes
    ``x^{0_i} != 0``; with ``relabel=True`` the first nonzero coordinate of each point plays the role of 0 (the
    paper's "the coordinates can be relabelled"), otherwise a zero ``x^{0_i}`` is an error."""
    J = cameras if isinstance(cameras, JointImage) else JointImage(cameras)
    pts = _pts(J, points)
    rows = []
    for i, x in enumerate(pts):
        P = J.cameras[i]
        piv = 0
        if x[0] == 0:
            if not relabel:
                raise PointError(f"x^(0_{i + 1}) = 0: the reduced equations of seed 001 §6 assume x^0 != 0 "
                                 "(relabel the coordinates)")
            piv = next(A for A in range(len(x)) if x[A] != 0)
        for A in range(J.blocks[i]):
            if A != piv:
                rows.append(P.row(A) * x[piv] - P.row(piv) * x[A])
    return Matrix.from_rows(rows)


@dataclass
class Reconstruction:
    """A solution of the basic system: ``P_i X = lambda_i x_i`` exactly."""

    X: Vector
    lambdas: list


def reconstruct(cameras, points):
    """The unique (up to scale) solution ``(X, lambdas)`` of the basic reconstruction equations, or None when the
    null space is not one-dimensional (no solution: not matching; several: degenerate)."""
    M = basic_reconstruction_matrix(cameras, points)
    null = M.nullspace()
    if len(null) != 1:
        return None
    v = null[0]
    k = M.ncols - len(points)
    return Reconstruction(Vector(list(v)[:k]), [-v[k + i] for i in range(len(points))])


def scale_factors_from_point(cameras, points, X) -> list:
    """``lambda_i = (P^{0_i}_a x^a) / x^{0_i}`` (§6; the first nonzero coordinate if x^{0_i} = 0)."""
    J = cameras if isinstance(cameras, JointImage) else JointImage(cameras)
    pts = _pts(J, points)
    X = as_vector(X)
    out = []
    for P, x in zip(J.cameras, pts):
        piv = next(A for A in range(len(x)) if x[A] != 0)
        out.append(P.row(piv).dot(X) / x[piv])
    return out


def joint_image_system(J: JointImage, points) -> Matrix:
    """The joint image reconstruction equations ``I^{[alpha_0..alpha_d} (sum_i lambda_i x^{A_i})^{beta]} = 0``
    (§6, §10) as a matrix acting on ``(lambda_1, .., lambda_m)``: one row per sorted (d+2)-subset ``S`` of joint
    indices, coefficient of lambda_i ``(1/(d+2)) sum_{p: s_p in image i} (-1)^{d+1-p} I^{S \\ s_p} x_i^{s_p}``."""
    pts = _pts(J, points)
    I = J.I
    k = J.d + 1
    owner = [J.image_of(a) for a in range(J.n)]
    rows = []
    for S in combinations(range(J.n), k + 1):
        row = [_Z] * J.m
        nz = False
        for p, s in enumerate(S):
            i, A = owner[s]
            xa = pts[i][A]
            if xa == 0:
                continue
            v = I[S[:p] + S[p + 1:]]
            if v != 0:
                row[i] += v * xa if (k - p) % 2 == 0 else -(v * xa)
                nz = True
        if nz:
            rows.append([c / (k + 1) for c in row])
    return Matrix(rows) if rows else Matrix([[_Z] * J.m])


def reconstruct_in_joint_image(J: JointImage, points):
    """Reconstruction in joint image space, without a world basis (§10): the lambdas spanning the null space of
    :func:`joint_image_system`, and the joint image point ``x^alpha = sum_i lambda_i x^{A_i}``.  Returns
    ``(x_alpha, lambdas)`` or None when the null space is not one-dimensional."""
    M = joint_image_system(J, points)
    null = M.nullspace()
    if len(null) != 1:
        return None
    lam = list(null[0])
    return J.stack(points, lam), lam


# ---------------------------------------------------------------------------------------------------------------
# Table 2
# ---------------------------------------------------------------------------------------------------------------

class JointTensors:
    """F, G, H and epipoles of m images as nested lists over one ring, read off ``Ifun(((i, A), ..))`` (I or a
    fixed multiple of it) by the formulas of :mod:`.joint_image`; cached per image tuple, any order of images."""

    def __init__(self, Ifun, m: int, zero=_Z):
        self.I, self.m, self.zero = Ifun, m, zero
        self._c = {}

    def F(self, i, j):
        k = ("F", i, j)
        if k not in self._c:
            self._c[k] = [[self.I(((i, (A + 1) % 3), (i, (A + 2) % 3), (j, (B + 1) % 3), (j, (B + 2) % 3)))
                           for B in R3] for A in R3]
        return self._c[k]

    def G(self, i, j, k):
        key = ("G", i, j, k)
        if key not in self._c:
            self._c[key] = [[[self.I(((i, (A + 1) % 3), (i, (A + 2) % 3), (j, B), (k, C))) for C in R3]
                             for B in R3] for A in R3]
        return self._c[key]

    def H(self, i, j, k, l):
        key = ("H", i, j, k, l)
        if key not in self._c:
            self._c[key] = [[[[self.I(((i, A), (j, B), (k, C), (l, D))) for D in R3] for C in R3] for B in R3]
                            for A in R3]
        return self._c[key]

    def e(self, i, j):
        """e_i^{A_j} with the §7.9 sign."""
        key = ("e", i, j)
        if key not in self._c:
            self._c[key] = [self.I(((j, A), (i, 0), (i, 1), (i, 2))) for A in R3]
        return self._c[key]

    def ehat(self, i, j):
        return [-x for x in self.e(i, j)]

    @classmethod
    def of(cls, J: JointImage) -> "JointTensors":
        return cls(lambda ix: J.component(*ix), J.m)


def _s(it, z):
    return sum(it, z)


def R1(t, e, x):
    """0_{A2} = (F_{A1A2} x^{A1}) lambda_1 + (eps_{A2B2C2} e_1^{B2} x^{C2}) lambda_2   [11122]"""
    F, z, e12 = t.F(0, 1), t.zero, e(0, 1)
    return {(A2,): [_s((F[A1][A2] * x[0][A1] for A1 in R3), z),
                    _s((EPS[A2][B2][C2] * (e12[B2] * x[1][C2]) for B2 in R3 for C2 in R3 if EPS[A2][B2][C2]), z)]
            for A2 in R3}


def R2(t, e, x):
    """0^{A2A3} = (G_{A1}^{A2A3} x^{A1}) lambda_1 - (e_1^{A3} x^{A2}) lambda_2 + (e_1^{A2} x^{A3}) lambda_3
    [11123]"""
    G, z, e12, e13 = t.G(0, 1, 2), t.zero, e(0, 1), e(0, 2)
    return {(A2, A3): [_s((G[A1][A2][A3] * x[0][A1] for A1 in R3), z), -(e13[A3] * x[1][A2]), e12[A2] * x[2][A3]]
            for A2, A3 in product(R3, R3)}


def R3_(t, e, x):
    """0_{A1A2}^{A3} = (eps_{A1B1C1} G_{A2}^{B1A3} x^{C1}) lambda_1 + (eps_{A2B2C2} G_{A1}^{B2A3} x^{C2}) lambda_2
    - (F_{A1A2} x^{A3}) lambda_3   [11223]"""
    G2, G1, F, z = t.G(1, 0, 2), t.G(0, 1, 2), t.F(0, 1), t.zero
    out = {}
    for A1, A2, A3 in product(R3, R3, R3):
        a = _s((EPS[A1][B1][C1] * (G2[A2][B1][A3] * x[0][C1]) for B1 in R3 for C1 in R3 if EPS[A1][B1][C1]), z)
        b = _s((EPS[A2][B2][C2] * (G1[A1][B2][A3] * x[1][C2]) for B2 in R3 for C2 in R3 if EPS[A2][B2][C2]), z)
        out[A1, A2, A3] = [a, b, -(F[A1][A2] * x[2][A3])]
    return out


def _r4(t, x, signs):
    H, z = t.H(0, 1, 2, 3), t.zero
    G43, G24, G23 = t.G(0, 3, 2), t.G(0, 1, 3), t.G(0, 1, 2)
    out = {}
    for A1, A2, A3, A4 in product(R3, R3, R3, R3):
        a = _s((EPS[A1][B1][C1] * (H[B1][A2][A3][A4] * x[0][C1]) for B1 in R3 for C1 in R3 if EPS[A1][B1][C1]), z)
        b = G43[A1][A4][A3] * x[1][A2]
        c = G24[A1][A2][A4] * x[2][A3]
        d = G23[A1][A2][A3] * x[3][A4]
        out[A1, A2, A3, A4] = [a, b if signs[0] > 0 else -b, c if signs[1] > 0 else -c, d if signs[2] > 0 else -d]
    return out


def R4_printed(t, e, x):
    """0_{A1}^{A2A3A4} = (eps_{A1B1C1} H^{B1A2A3A4} x^{C1}) lambda_1 + (G_{A1}^{A4A3} x^{A2}) lambda_2
    - (G_{A1}^{A2A4} x^{A3}) lambda_3 + (G_{A1}^{A2A3} x^{A4}) lambda_4   [11234], as printed"""
    return _r4(t, x, (1, -1, 1))


def R4(t, e, x):
    """Corrected R4: the lambda_3 and lambda_4 terms with the opposite signs, i.e.
    eps H x_1 lambda_1 = G^{A3A4} x_2 lambda_2 - G^{A2A4} x_3 lambda_3 + G^{A2A3} x_4 lambda_4."""
    return _r4(t, x, (1, 1, -1))


def R5(t, e, x):
    """0^{A1..A5} = sum_i (-1)^{i-1} (H^{A_1 .. ^A_i .. A_5} x^{A_i}) lambda_i   [12345]"""
    quads = [tuple(j for j in range(5) if j != i) for i in range(5)]
    Hs = [t.H(*q) for q in quads]
    out = {}
    for ix in product(R3, repeat=5):
        row = []
        for i in range(5):
            rest = [ix[j] for j in quads[i]]
            v = Hs[i][rest[0]][rest[1]][rest[2]][rest[3]] * x[i][ix[i]]
            row.append(v if i % 2 == 0 else -v)
        out[ix] = row
    return out


TABLE2 = {"R1": R1, "R2": R2, "R3": R3_, "R4": R4, "R5": R5}
TABLE2_PRINTED = dict(TABLE2, R4=R4_printed)
TABLE2_LABELS = {"R1": "[11122]", "R2": "[11123]", "R3": "[11223]", "R4": "[11234]", "R5": "[12345]"}
#: how many images each row involves
TABLE2_IMAGES = {"R1": 2, "R2": 3, "R3": 3, "R4": 4, "R5": 5}
#: rows whose terms have different parities of epipole factors (sign-convention dependent)
TABLE2_E_DEPENDENT = ("R1", "R2")


def table2_lambda_system(name: str, t: JointTensors, points, printed: bool = False, hat: bool | None = None):
    """Row ``name`` as a dict ``{free index: [coefficient of lambda_1, ..]}``.  ``hat`` chooses the epipole
    (default: the stated e when ``printed``, \\hat e otherwise)."""
    use_hat = (not printed) if hat is None else hat
    e = t.ehat if use_hat else t.e
    f = (TABLE2_PRINTED if printed else TABLE2)[name]
    return f(t, e, points)


def table2_residual(name: str, t: JointTensors, points, lambdas, printed: bool = False) -> dict:
    """The row's value at the given lambdas (zero at a match with the true scale factors)."""
    rows = table2_lambda_system(name, t, points, printed=printed)
    return {k: _s((c * l for c, l in zip(v, lambdas)), t.zero) for k, v in rows.items()}


def lambda_ratio_R1(F, e12, x1, x2):
    """From R1 with the stated epipole (``lambda_1 F^T x_1 = lambda_2 (e_1^{(2)} x x_2)``):
    ``lambda_2 / lambda_1 = (F^T x_1).(e x x_2) / |e x x_2|^2`` (None if ``e x x_2 = 0``, i.e. x_2 is the epipole)."""
    x1, x2, e12 = as_vector(x1), as_vector(x2), as_vector(e12)
    a = F.T @ x1
    b = e12.cross(x2)
    nb = b.dot(b)
    if nb == 0:
        return None
    return a.dot(b) / nb
