"""Instance files: JSON data, parsed exactly and without evaluating anything.

Schema ``exactchiral-instance/1`` (every key optional; each question says which it needs)::

    {"schema": "exactchiral-instance/1",
     "cameras": [3x4 matrix, ...],                   # rows of numbers
     "points": [homogeneous 4-vector, ...],
     "image_points": [[3-vector per camera], ...],   # one list per correspondence
     "pair": [i, j],                                  # 0-based camera indices
     "p1": homogeneous 3-vector,
     "F": 3x3 matrix,                                 # Hartley-Mundy convention u2^T F u1 = 0
     "K": 3x3 matrix, or [3x3 matrix per camera],     # calibration matrices
     "principal_points": [2-vector or homogeneous 3-vector per view],
     "lines": [[4-vector, 4-vector], ...],            # 3-D lines, each through two points
     "line_planes": [[4-vector, 4-vector], ...],      # 3-D lines, each the meet of two planes
     "image_lines": [[3-vector per view], ...],       # one list per line correspondence
     "certificate": {...},                            # written by `exactchiral search`; ignored on input
     "instance": {...}, "data": {...}, "draws": [...]} # search hit files: the typed instance, a claim's own
                                                      # keys, the generator's draw list (kept as data)

Numbers: JSON integers; strings ``"p/q"``, ``"-3"``, decimal strings ``"0.1"`` (= 1/10), ``"1e-3"``; JSON number
literals are read as the decimal they spell (``0.1`` is 1/10, not the binary double nearest to it); the exact
binary64 value of a double is written as a hex string (``"0x1.999999999999ap-4"``).  NaN, Infinity, booleans,
null and anything else are errors naming the field.  Limits against hostile files: numbers of at most
``MAX_NUMBER_CHARS`` characters, nesting of at most ``MAX_DEPTH`` levels, files of at most ``MAX_FILE_BYTES``.
"""

from __future__ import annotations

import json
from decimal import Decimal, InvalidOperation

from .errors import InputError
from .numbers import Matrix, Vector, to_rational

__all__ = ["SCHEMA", "InstanceError", "parse_instance", "load_instance", "dump_instance", "MAX_NUMBER_CHARS",
           "PointArray"]

SCHEMA = "exactchiral-instance/1"
MAX_NUMBER_CHARS = 2000
MAX_DEPTH = 16
MAX_FILE_BYTES = 500_000_000
KNOWN_KEYS = ("schema", "cameras", "points", "image_points", "pair", "p1", "F", "K", "principal_points", "lines",
              "line_planes", "image_lines", "certificate", "comment", "claim", "question", "instance", "data",
              "draws")


class InstanceError(InputError):
    """A malformed instance file; the message names the field and the problem."""


class _JSONDecimal(str):
    """A JSON number literal with a fraction or exponent, kept as its text (read as the decimal it spells)."""


class _JSONLongInt(str):
    """A JSON integer literal of more than MAX_NUMBER_CHARS characters, kept as text (rejected naming its field)."""


class _JSONConstant(str):
    """A NaN, Infinity or -Infinity literal, kept as text (rejected naming its field)."""


def _parse_int(text: str):
    return int(text) if len(text) <= MAX_NUMBER_CHARS else _JSONLongInt(text)


def _depth(obj, field: str, level: int = 0) -> None:
    """Nesting limit, and the literals rejected wherever they occur (NaN/Infinity, over-long integers)."""
    if level > MAX_DEPTH:
        raise InstanceError(f"{field}: nesting deeper than {MAX_DEPTH} levels")
    if isinstance(obj, _JSONConstant):
        raise InstanceError(f"{field}: {obj} is not a number exactchiral accepts (NaN and infinities are rejected)")
    if isinstance(obj, _JSONLongInt):
        raise InstanceError(f"{field}: integer of {len(obj)} characters exceeds {MAX_NUMBER_CHARS}")
    if isinstance(obj, dict):
        for k, v in obj.items():
            _depth(v, f"{field}.{k}", level + 1)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            _depth(v, f"{field}[{i}]", level + 1)


def _number(x, field: str):
    if isinstance(x, bool) or x is None:
        raise InstanceError(f"{field}: {json.dumps(x)} is not a number")
    if isinstance(x, int):
        return to_rational(x)
    if isinstance(x, _JSONDecimal):
        if len(x) > MAX_NUMBER_CHARS:
            raise InstanceError(f"{field}: number literal of {len(x)} characters exceeds {MAX_NUMBER_CHARS}")
        try:
            return to_rational(Decimal(str(x)))
        except (InvalidOperation, InputError) as e:
            raise InstanceError(f"{field}: {e}") from None
    if isinstance(x, str):
        if len(x) > MAX_NUMBER_CHARS:
            raise InstanceError(f"{field}: number string of {len(x)} characters exceeds {MAX_NUMBER_CHARS}")
        try:
            return to_rational(x)
        except InputError as e:
            raise InstanceError(f"{field}: {e}") from None
    raise InstanceError(f"{field}: expected a number (integer, \"p/q\" or decimal string), got {type(x).__name__}")


def _vector(v, n: int, field: str) -> Vector:
    if not isinstance(v, list):
        raise InstanceError(f"{field}: expected a list of {n} numbers, got {type(v).__name__}")
    if len(v) != n:
        raise InstanceError(f"{field}: expected {n} numbers, got {len(v)}")
    return Vector([_number(x, f"{field}[{i}]") for i, x in enumerate(v)])


def _matrix(M, r: int, c: int, field: str) -> Matrix:
    if not isinstance(M, list) or len(M) != r:
        raise InstanceError(f"{field}: expected a {r}x{c} matrix (a list of {r} rows)")
    return Matrix([list(_vector(row, c, f"{field}[{i}]")) for i, row in enumerate(M)])


def _list_of(v, field: str, item) -> list:
    """A non-empty list, each element parsed by ``item(value, field_name)``."""
    if not isinstance(v, list) or not v:
        raise InstanceError(f"{field}: expected a non-empty list")
    return [item(x, f"{field}[{i}]") for i, x in enumerate(v)]


def _tuple_of(v, field: str, n: int | None, item) -> list:
    """A list of exactly n elements (at least 2 when n is None), each parsed by ``item``."""
    if not isinstance(v, list) or (n is not None and len(v) != n) or (n is None and len(v) < 2):
        raise InstanceError(f"{field}: expected a list of {n if n is not None else 'two or more'} entries")
    return [item(x, f"{field}[{i}]") for i, x in enumerate(v)]


def _image_point(v, field: str) -> Vector:
    """An image point as a 2-vector (x, y), read as (x, y, 1), or a homogeneous 3-vector."""
    if isinstance(v, list) and len(v) == 2:
        return Vector([_number(x, f"{field}[{i}]") for i, x in enumerate(v)] + [1])
    return _vector(v, 3, field)


def _calibration(v, m: int):
    """One 3x3 matrix K (shared), or a list of one per camera (as many as ``cameras`` when both are given)."""
    if isinstance(v, list) and v and isinstance(v[0], list) and v[0] and isinstance(v[0][0], list):
        Ks = [_matrix(M, 3, 3, f"K[{i}]") for i, M in enumerate(v)]
        if m and len(Ks) != m:
            raise InstanceError(f"K: {len(Ks)} matrices for {m} cameras (give one per camera, or one shared)")
        return Ks
    return _matrix(v, 3, 3, "K")


class PointArray:
    """The ``points`` of a large instance, parsed for batch questions without an exact object per number.

    ``values``: float64 (n, 4), each entry the correctly rounded double of the number as written (exact for
    integers below 2^53 and for hex literals); ``integer_rows()``: each point times a positive factor as integers
    (exact: a decimal m 10^e is kept as (m, e) and every row is scaled by 10^-min(e)); ``exact(k)``: the four exact
    coordinates of point k as Fractions.  Indexing and iteration give exact :class:`Vector` s, so every question
    can still read it (slowly).  Built by ``parse_instance(text, points_as_array=True)``."""

    def __init__(self, values, tokens, field: str = "points"):
        self.values = values
        self._tokens = tokens
        self._field = field

    def __len__(self) -> int:
        return len(self._tokens)

    def exact(self, k: int) -> tuple:
        from fractions import Fraction

        return tuple(Fraction(int(x.p), int(x.q)) for x in self[k])

    def __getitem__(self, k):
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(len(self)))]
        return _vector(self._tokens[k], 4, f"{self._field}[{k}]")

    def __iter__(self):
        return (self[k] for k in range(len(self)))

    def integer_rows(self) -> list:
        """Each point scaled by a positive factor to integers (the same projective point, the same signs)."""
        out = []
        for k, row in enumerate(self._tokens):
            parts = [_decimal_parts(x) for x in row]
            if None not in parts:
                e0 = min(parts[0][1], parts[1][1], parts[2][1], parts[3][1])
                out.append([m if e == e0 else m * 10 ** (e - e0) for m, e in parts])
            else:  # "p/q" or hex strings: the exact rationals, times the lcm of their denominators
                from math import lcm

                v = self[k]
                d = 1
                for x in v:
                    d = lcm(d, int(x.q))
                out.append([int(x.p) * (d // int(x.q)) for x in v])
        return out


def _decimal_parts(x):
    """(m, e) with x = m 10^e exactly, for a JSON integer or a JSON decimal literal; None for other strings."""
    t = type(x)
    if t is int:
        return x, 0
    if t is not _JSONDecimal:
        return None
    if "e" in x or "E" in x:
        mant, _, ex = x.lower().partition("e")
        e = int(ex)
    else:
        mant, e = x, 0
    i = mant.find(".")
    if i < 0:
        return int(mant), e
    return int(mant[:i] + mant[i + 1:]), e - (len(mant) - i - 1)


def _float_of_token(x, field: str) -> float:
    if isinstance(x, bool) or x is None:
        raise InstanceError(f"{field}: {json.dumps(x)} is not a number")
    if isinstance(x, int):
        return float(x)
    if isinstance(x, _JSONDecimal):
        if len(x) > MAX_NUMBER_CHARS:
            raise InstanceError(f"{field}: number literal of {len(x)} characters exceeds {MAX_NUMBER_CHARS}")
        return float(str(x))  # correctly rounded (Python's float() of a decimal string)
    v = _number(x, field)  # other strings: exact first (validates), then correctly rounded
    from fractions import Fraction

    return float(Fraction(int(v.p), int(v.q)))


def _point_array(pts) -> PointArray:
    """Validate the points of a large file and convert them to correctly rounded doubles in one pass (no exact
    object per number; :class:`PointArray` keeps the tokens for the exact values)."""
    import numpy as np

    if not isinstance(pts, list) or not pts:
        raise InstanceError("points: expected a non-empty list of homogeneous 4-vectors")
    flat = []
    push = flat.append
    dec = _JSONDecimal
    for k, row in enumerate(pts):
        if type(row) is not list or len(row) != 4:
            _depth(row, f"points[{k}]", 2)  # hostile nesting is named as such
            raise InstanceError(f"points[{k}]: expected a list of 4 numbers")
        for j, x in enumerate(row):
            t = type(x)
            if t is int or (t is dec and len(x) <= MAX_NUMBER_CHARS):
                push(float(x))  # float() of a decimal string is correctly rounded; of an int, exact below 2^53
            else:
                push(_float_of_token(x, f"points[{k}][{j}]"))
    vals = np.array(flat, dtype=float).reshape(len(pts), 4)
    if not np.all(np.isfinite(vals)):
        k = int(np.flatnonzero(~np.all(np.isfinite(vals), axis=1))[0])
        raise InstanceError(f"points[{k}]: a coordinate overflows float64; the batch question needs "
                            "coordinates below 1.8e308 (--certificates decides such points one by one)")
    for k in np.flatnonzero(~vals.any(axis=1)).tolist():  # rounding may reach 0.0: decide those exactly
        if _vector(pts[k], 4, f"points[{k}]").is_zero():
            raise InstanceError(f"points[{k}]: the zero vector is not a point of P^3")
    return PointArray(vals, pts)


def _no_duplicates(pairs):
    keys = [k for k, _ in pairs]
    dup = sorted({k for k in keys if keys.count(k) > 1})
    if dup:
        raise InstanceError(f"duplicate key(s) {dup} in a JSON object")
    return dict(pairs)


def parse_instance(text: str, points_as_array: bool = False) -> dict:
    """Parse an instance from JSON text: exact numbers, checked shapes, clear errors, nothing evaluated.
    ``points_as_array``: ``points`` becomes a :class:`PointArray` (for batch questions on large files)."""
    if len(text) > MAX_FILE_BYTES:
        raise InstanceError(f"instance file larger than {MAX_FILE_BYTES} bytes")
    try:
        raw = json.loads(text, parse_float=_JSONDecimal, parse_int=_parse_int, parse_constant=_JSONConstant, object_pairs_hook=_no_duplicates)
    except RecursionError:
        raise InstanceError("instance file nested too deeply") from None
    except ValueError as e:  # JSONDecodeError and int-too-long
        raise InstanceError(f"not valid JSON: {e}") from None
    if not isinstance(raw, dict):
        raise InstanceError("an instance file is a JSON object")
    for k, v in raw.items():
        if k == "points" and points_as_array and isinstance(v, list):
            continue  # validated entry by entry by _point_array (no nesting beyond a 4-vector is accepted)
        _depth(v, k, 1)
    unknown = [k for k in raw if k not in KNOWN_KEYS]
    if unknown:
        raise InstanceError(f"unknown key(s) {unknown}; known keys: {list(KNOWN_KEYS)}")
    schema = raw.get("schema", SCHEMA)
    if schema != SCHEMA:
        raise InstanceError(f"schema: expected {SCHEMA!r}, got {schema!r}")
    out: dict = {"schema": SCHEMA}
    if "cameras" in raw:
        cams = raw["cameras"]
        if not isinstance(cams, list) or not cams:
            raise InstanceError("cameras: expected a non-empty list of 3x4 matrices")
        out["cameras"] = [_matrix(M, 3, 4, f"cameras[{i}]") for i, M in enumerate(cams)]
    if "points" in raw and points_as_array:
        out["points"] = _point_array(raw["points"])
    elif "points" in raw:
        pts = raw["points"]
        if not isinstance(pts, list) or not pts:
            raise InstanceError("points: expected a non-empty list of homogeneous 4-vectors")
        out["points"] = [_vector(q, 4, f"points[{k}]") for k, q in enumerate(pts)]
    if "image_points" in raw:
        ips = raw["image_points"]
        m = len(out.get("cameras", [])) or None
        if not isinstance(ips, list) or not ips:
            raise InstanceError("image_points: expected a non-empty list of correspondences")
        parsed = []
        for k, corr in enumerate(ips):
            if not isinstance(corr, list) or (m is not None and len(corr) != m):
                raise InstanceError(f"image_points[{k}]: expected one 3-vector per camera ({m})")
            parsed.append([_vector(p, 3, f"image_points[{k}][{i}]") for i, p in enumerate(corr)])
        out["image_points"] = parsed
    if "pair" in raw:
        pr = raw["pair"]
        if (not isinstance(pr, list) or len(pr) != 2 or any(isinstance(x, bool) or not isinstance(x, int)
                                                             for x in pr)):
            raise InstanceError("pair: expected two camera indices [i, j]")
        m = len(out.get("cameras", []))
        if m and not all(0 <= x < m for x in pr) or pr[0] == pr[1]:
            raise InstanceError("pair: indices must be distinct" + (f" and in 0..{m - 1}" if m else ""))
        out["pair"] = tuple(pr)
    if "p1" in raw:
        out["p1"] = _vector(raw["p1"], 3, "p1")
    if "F" in raw:
        out["F"] = _matrix(raw["F"], 3, 3, "F")
    if "K" in raw:
        out["K"] = _calibration(raw["K"], len(out.get("cameras", [])))
    if "principal_points" in raw:
        out["principal_points"] = _list_of(raw["principal_points"], "principal_points", _image_point)
    if "lines" in raw:
        out["lines"] = _list_of(raw["lines"], "lines",
                                lambda v, f: _tuple_of(v, f, 2, lambda x, g: _vector(x, 4, g)))
    if "line_planes" in raw:
        out["line_planes"] = _list_of(raw["line_planes"], "line_planes",
                                      lambda v, f: _tuple_of(v, f, 2, lambda x, g: _vector(x, 4, g)))
    if "image_lines" in raw:
        out["image_lines"] = _list_of(raw["image_lines"], "image_lines",
                                      lambda v, f: _tuple_of(v, f, None, lambda x, g: _vector(x, 3, g)))
    for k in ("certificate", "comment", "claim", "question", "instance", "data", "draws"):
        if k in raw:  # kept as data: hit files of `exactchiral search` (decoded by exactchiral.search)
            out[k] = raw[k]
    return out


def load_instance(path, points_as_array: bool = False) -> dict:
    """Read and parse an instance file: a file that cannot be read raises the ``OSError``; one that is too
    large, not UTF-8 or malformed an :class:`InstanceError` naming the file."""
    import os

    size = os.stat(path).st_size
    if size > MAX_FILE_BYTES:
        raise InstanceError(f"{path}: instance file of {size} bytes is larger than the limit of "
                            f"{MAX_FILE_BYTES} bytes")
    with open(path, "rb") as f:
        data = f.read()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InstanceError(f"{path}: not UTF-8 text (byte 0x{data[e.start]:02x} at offset {e.start}); instance "
                            "files are JSON in UTF-8") from None
    try:
        return parse_instance(text, points_as_array=points_as_array)
    except InstanceError as e:
        raise InstanceError(f"{path}: {e}") from None


def _num_out(x):
    return int(x.p) if x.q == 1 else f"{x.p}/{x.q}"


def dump_instance(cameras=None, points=None, **extra) -> str:
    """Instance JSON text (numbers as integers or "p/q" strings)."""
    d: dict = {"schema": SCHEMA}
    if cameras is not None:
        d["cameras"] = [[[_num_out(x) for x in row] for row in (A.matrix if hasattr(A, "matrix") else Matrix(A)).rows()]
                        for A in cameras]
    if points is not None:
        d["points"] = [[_num_out(x) for x in Vector(q)] for q in points]
    d.update(extra)
    return json.dumps(d, indent=1)
