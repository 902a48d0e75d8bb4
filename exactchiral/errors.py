"""The package's error types.

Every error exactchiral raises on bad input is a subclass of :class:`ExactChiralError`, and of the built-in
exception a Python user would expect (``ValueError`` or ``TypeError``), so that ``except ValueError`` keeps
working.  Errors name the condition that failed and, where there is one, the paper's assumption it breaks.
"""


class ExactChiralError(Exception):
    """Base class of every error raised by exactchiral."""


class InputError(ExactChiralError, ValueError):
    """An input is malformed: wrong shape, not a number, not finite, ..."""


class NotANumberError(InputError, TypeError):
    """A value is not an exact-convertible real number (NaN, infinity, complex, bool, arbitrary object)."""


class ShapeError(InputError):
    """A vector or matrix has the wrong shape, or a nested list is ragged."""


class SingularMatrixError(InputError):
    """A square matrix that must be invertible has determinant zero."""


class InconsistentSystemError(InputError):
    """A linear system A x = b has no solution."""


class CameraError(InputError):
    """A camera violates an assumption of the papers (rank 3, finite, ...)."""


class ArrangementError(InputError):
    """An arrangement violates an assumption of the papers (distinct centres, finite cameras, ...)."""


class PointError(InputError):
    """A point of P^3 or P^2 is unusable for the question asked (the zero vector, at infinity where a finite point
    is required, a camera centre where the projection is undefined, ...)."""


def field_name(key: str, index: int, symbol: str | None = None) -> str:
    """How messages name the element ``index`` (0-based, as in the instance file) of the list ``key``, with the
    paper's 1-based name beside it: ``field_name("cameras", 1, "A")`` is ``"cameras[1] (A_2)"``."""
    return f"{key}[{index}]" + (f" ({symbol}_{index + 1})" if symbol else "")

class CertificateFormatError(InputError):
    """A certificate handed to a checker is malformed: a bool, NaN, a string where a number or a vector belongs, a
    ragged list, a number too large to read (more bits than :data:`exactchiral.parse.MAX_CERTIFICATE_BITS`).  A
    well-formed but wrong certificate is not an error: the checker rejects it (returns False)."""
