"""Camera arrangements A = {A_1, ..., A_m}: ordered finite cameras with distinct centres (seed 000 §2)."""

from __future__ import annotations

from ..errors import ArrangementError, field_name
from ..numbers import Matrix, Vector, projectively_equal
from .camera import N_INF, Camera, as_camera, as_point

__all__ = ["Arrangement", "epipole"]


#: the two centre representatives an epipole can be built from (DESIGN.md: each formula names its own)
CENTRES = ("normalised", "cramer")


def epipole(*, image, of, centre: str = "normalised") -> Vector:
    """The epipole in the image of camera ``image``: the image ``image.matrix @ c`` of the centre c of camera
    ``of``.  ``centre="normalised"``: c = [-G^{-1} t; 1], seed 000 §2's e_ij = A_i c_j (scaling ``of`` does not
    change it; scaling ``image`` scales it); ``centre="cramer"``: c = the Cramer's-rule centre (c_4 = det G), the
    VGG / Hartley–Mundy convention e_2 = P_2 C_1 (it also scales with ``of``, cubed).  Keyword-only, so the call
    says which image and which centre.  An error if the centres coincide."""
    if centre not in CENTRES:
        raise ValueError(f"centre must be one of {CENTRES}, got {centre!r}")
    image, of = as_camera(image), as_camera(of)
    e = image.matrix @ (of.center if centre == "normalised" else of.cramer_center)
    if e.is_zero():
        raise ArrangementError("the two cameras have the same centre, so the epipole is undefined")
    return e


class Arrangement:
    """An ordered arrangement of finite cameras with pairwise distinct centres (seed 000 §2).

    ``rays`` are the principal rays n_1..n_m, ``N`` the 4 x (m+1) matrix [n_1 ... n_m n_inf] of Theorem 2.
    """

    __slots__ = ("cameras",)

    def __init__(self, cameras):
        cams = [as_camera(A) for A in cameras]
        if not cams:
            raise ArrangementError("an arrangement has at least one camera")
        for i, A in enumerate(cams):
            if not A.is_finite:
                raise ArrangementError(f"{field_name('cameras', i, 'A')} is not finite (det G = 0); seed 000 assumes "
                                       "finite cameras")
        for i in range(len(cams)):
            for j in range(i):
                if projectively_equal(cams[i].center, cams[j].center):
                    raise ArrangementError(f"{field_name('cameras', j, 'A')} and {field_name('cameras', i, 'A')} "
                                           "have the same centre; seed 000 §2 assumes distinct centres")
        self.cameras = tuple(cams)

    def __len__(self) -> int:
        return len(self.cameras)

    def __iter__(self):
        return iter(self.cameras)

    def __getitem__(self, i) -> Camera:
        return self.cameras[i]

    @property
    def m(self) -> int:
        return len(self.cameras)

    @property
    def centers(self) -> list:
        """Normalised centres c_i = [-G_i^{-1} t_i; 1]."""
        return [A.center for A in self.cameras]

    @property
    def rays(self) -> list:
        """Principal rays n_i = det(G_i) (A_i)_{3,.}^T."""
        return [A.principal_ray for A in self.cameras]

    @property
    def N(self) -> Matrix:
        """N = [n_1 ... n_m n_inf], 4 x (m+1) (seed 000 Theorem 2)."""
        return Matrix.from_columns(self.rays + [N_INF])

    def epipole(self, i: int, j: int) -> Vector:
        """e_ij = A_i c_j (0-based indices)."""
        return epipole(image=self.cameras[i], of=self.cameras[j])

    def project(self, q) -> list:
        """phi_A(q) = (A_1 q, ..., A_m q) (seed 000 eq. (4)); an error at a centre."""
        q = as_point(q)
        return [A.project(q) for A in self.cameras]

    def centers_collinear(self) -> bool:
        """True iff all centres lie on one line (always true for m <= 2)."""
        return Matrix.from_rows(self.centers).rank() <= 2

    def transformed(self, H) -> "Arrangement":
        """A H^{-1} = {A_1 H^{-1}, ..., A_m H^{-1}} (seed 000 §5.1); an error if a camera becomes infinite."""
        return Arrangement([A.transformed(H) for A in self.cameras])

    def to_strings(self) -> list:
        """The camera matrices, entries as integers or "p/q" strings."""
        return [A.to_strings() for A in self.cameras]

    def __repr__(self) -> str:
        return "Arrangement([" + ", ".join(repr(A) for A in self.cameras) + "])"
