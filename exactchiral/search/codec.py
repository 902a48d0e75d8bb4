"""A typed, eval-free JSON encoding of generated instances, so that any claim's counterexample can be written to a
file and re-checked from the file alone.

Encoded types: ``None``, bool, int, str, ``fmpq`` / ``fmpz`` / ``Fraction`` (``{"Q": "p/q"}``), :class:`Vector`
(``{"Vector": [...]}``), :class:`Matrix`, :class:`Camera`, :class:`Arrangement`, :class:`Reconstruction`,
:class:`ProjectiveReconstruction` (any rank-3 cameras), and
lists, tuples and dicts of these (dict keys must be strings).  Anything else raises :class:`NotEncodable`: the
caller then records the generator's draw list instead (a replay re-creates the instance).
"""

from __future__ import annotations

from fractions import Fraction

from flint import fmpq, fmpz

from ..errors import InputError
from ..geometry import Arrangement, Camera
from ..numbers import Matrix, Vector

__all__ = ["NotEncodable", "encode", "decode"]


class NotEncodable(TypeError):
    """A value of a type the codec does not know."""


def _q(x) -> str:
    x = fmpq(x) if not isinstance(x, fmpq) else x
    return str(x.p) if x.q == 1 else f"{x.p}/{x.q}"


def _rows(M: Matrix) -> list:
    return [[_q(v) for v in r] for r in M.rows()]


def encode(v):
    """The JSON-able typed form of ``v`` (see the module docstring)."""
    from ..chirality.reconstruction import ProjectiveReconstruction, Reconstruction

    if v is None or isinstance(v, (bool, str)):
        return v
    if isinstance(v, int):
        return v
    if isinstance(v, (fmpq, fmpz, Fraction)):
        return {"Q": _q(fmpq(v.numerator, v.denominator) if isinstance(v, Fraction) else v)}
    if isinstance(v, Vector):
        return {"Vector": [_q(x) for x in v]}
    if isinstance(v, Matrix):
        return {"Matrix": _rows(v)}
    if isinstance(v, Camera):
        return {"Camera": _rows(v.matrix)}
    if isinstance(v, Arrangement):
        return {"Arrangement": [_rows(A.matrix) for A in v.cameras]}
    if isinstance(v, ProjectiveReconstruction):
        tag = "Reconstruction" if isinstance(v, Reconstruction) else "ProjectiveReconstruction"
        return {tag: {"cameras": [_rows(A.matrix) for A in v.cameras],
                      "points": [[_q(x) for x in q] for q in v.points]}}
    if isinstance(v, tuple):
        return {"tuple": [encode(x) for x in v]}
    if isinstance(v, list):
        return [encode(x) for x in v]
    if isinstance(v, dict):
        if not all(isinstance(k, str) for k in v):
            raise NotEncodable("dict keys must be strings")
        if len(v) == 1 and next(iter(v)) in _TAGS:
            return {"dict": {k: encode(x) for k, x in v.items()}}  # a plain dict that looks like a tag
        return {k: encode(x) for k, x in v.items()}
    raise NotEncodable(f"cannot encode a {type(v).__name__}")


def _num(s, where: str) -> fmpq:
    from ..numbers import to_rational

    if isinstance(s, bool) or not isinstance(s, (int, str)):
        raise InputError(f"{where}: expected a number string, got {type(s).__name__}")
    return to_rational(s)


def _matrix(rows, where: str) -> Matrix:
    if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
        raise InputError(f"{where}: expected a list of rows")
    return Matrix([[_num(x, where) for x in r] for r in rows])


def _decode_tag(tag: str, body, where: str):
    from ..chirality.reconstruction import ProjectiveReconstruction, Reconstruction

    if tag == "Q":
        return _num(body, where)
    if tag == "Vector":
        if not isinstance(body, list):
            raise InputError(f"{where}: expected a list")
        return Vector([_num(x, where) for x in body])
    if tag == "Matrix":
        return _matrix(body, where)
    if tag == "Camera":
        return Camera(_matrix(body, where))
    if tag == "Arrangement":
        return Arrangement([Camera(_matrix(r, where)) for r in body])
    if tag == "Reconstruction":
        return Reconstruction(Arrangement([Camera(_matrix(r, where)) for r in body["cameras"]]),
                              [Vector([_num(x, where) for x in q]) for q in body["points"]])
    if tag == "ProjectiveReconstruction":
        return ProjectiveReconstruction([Camera(_matrix(r, where)) for r in body["cameras"]],
                                        [Vector([_num(x, where) for x in q]) for q in body["points"]])
    if tag == "tuple":
        return tuple(decode(x, where) for x in body)
    if tag == "dict":
        return {k: decode(x, f"{where}.{k}") for k, x in body.items()}
    raise InputError(f"{where}: unknown tag {tag!r}")


_TAGS = ("Q", "Vector", "Matrix", "Camera", "Arrangement", "Reconstruction", "ProjectiveReconstruction", "tuple",
         "dict")


def decode(v, where: str = "instance"):
    """Inverse of :func:`encode`; malformed data raises :class:`~exactchiral.errors.InputError` naming the place."""
    if v is None or isinstance(v, (bool, str, int)):
        return v
    if isinstance(v, list):
        return [decode(x, f"{where}[{i}]") for i, x in enumerate(v)]
    if isinstance(v, dict):
        if len(v) == 1 and next(iter(v)) in _TAGS:
            tag, body = next(iter(v.items()))
            return _decode_tag(tag, body, where)
        return {k: decode(x, f"{where}.{k}") for k, x in v.items()}
    raise InputError(f"{where}: cannot decode a {type(v).__name__}")
