"""Whitespace-separated numbers of many text lines, parsed in one numpy call (no Python object per number), with
errors that name the file and the line; and the exact decimals of single lines on demand."""

from __future__ import annotations

import os
import warnings
from fractions import Fraction

import numpy as np
from pathlib import Path

from .model import ModelError

__all__ = ["read_file", "numeric_lines", "exact_tokens", "MAX_MODEL_BYTES", "dec", "writing", "runs"]

#: model files larger than this are refused (a hostile size field or a wrong file)
MAX_MODEL_BYTES = 16 * 2 ** 30
_WS = np.zeros(256, dtype=bool)
_WS[[9, 10, 11, 12, 13, 32]] = True


def read_file(path) -> bytes:
    """The bytes of a model file (an OSError if it cannot be read; a ModelError if it is absurdly large)."""
    size = os.stat(path).st_size
    if size > MAX_MODEL_BYTES:
        raise ModelError(f"{path}: {size} bytes is larger than the limit of {MAX_MODEL_BYTES}")
    with open(path, "rb") as f:
        return f.read()


def _token_counts(buf: bytes, nlines: int) -> np.ndarray:
    """Tokens per line of ``buf`` (lines joined by b'\\n')."""
    a = np.frombuffer(buf, dtype=np.uint8)
    ws = _WS[a]
    start = ~ws
    start[1:] &= ws[:-1]
    line = np.cumsum(a == 10)
    return np.bincount(line[start], minlength=nlines).astype(np.int64)


def _bad_token_line(path, lines, linenos) -> str:
    for ln, text in zip(linenos, lines):
        for tok in text.split():
            try:
                float(tok)
            except ValueError:
                return f"{path}:{ln}: {tok.decode('utf-8', 'replace')[:40]!r} is not a number"
    return f"{path}: a token is not a number"


def numeric_lines(path, lines: list, linenos: list) -> tuple:
    """(values, counts, starts): every token of the given lines (bytes, without newlines) as float64, the number of
    tokens per line and the index of each line's first token.  A token that is not a number, NaN or an infinity
    is an error naming ``path:line``."""
    if not lines:
        return np.zeros(0), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    buf = b"\n".join(lines)
    counts = _token_counts(buf, len(lines))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            vals = np.fromstring(buf.decode("ascii", "replace"), dtype=np.float64, sep=" ")
        except (ValueError, DeprecationWarning):
            vals = None
    if vals is None or len(vals) != counts.sum():
        raise ModelError(_bad_token_line(path, lines, linenos))
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    bad = ~np.isfinite(vals)
    if bad.any():
        t = int(np.argmax(bad))
        li = int(np.searchsorted(starts, t, side="right") - 1)
        raise ModelError(f"{path}:{linenos[li]}: {vals[t]} is not a finite number (NaN and infinities are "
                         "refused)")
    return vals, counts, starts


def exact_tokens(path, lineno: int, text: bytes, idx: range, doubles=None) -> list:
    """The tokens ``idx`` of one line as exact Fractions (the decimals as written); ``doubles``: the values numpy
    read for them, which must be their correctly rounded doubles (checked)."""
    toks = text.split()
    out = []
    for j, i in enumerate(idx):
        try:
            x = Fraction(toks[i].decode("ascii"))
        except (ValueError, IndexError, UnicodeDecodeError, ZeroDivisionError):
            raise ModelError(f"{path}:{lineno}: token {i + 1} is not a decimal number") from None
        if doubles is not None and float(x) != doubles[j]:
            raise ModelError(f"{path}:{lineno}: token {i + 1} ({toks[i].decode()!r}) was read as {doubles[j]!r}, "
                             "not as its nearest double")
        out.append(x)
    return out


def dec(x) -> str:
    """A number as text: an exact decimal when the value has one (denominator 2^a 5^b), else repr of the double."""
    if isinstance(x, Fraction):
        d = x.denominator
        a = b = 0
        while d % 2 == 0:
            d //= 2
            a += 1
        while d % 5 == 0:
            d //= 5
            b += 1
        if d == 1:
            k = max(a, b)
            num = x.numerator * (10 ** k // x.denominator)
            s = str(abs(num)).rjust(k + 1, "0")
            out = (s[:-k] + "." + s[-k:]).rstrip("0").rstrip(".") if k else s
            return ("-" if num < 0 else "") + out
        return repr(float(x))
    if isinstance(x, (int, np.integer)) or float(x).is_integer() and abs(float(x)) < 2 ** 53:
        return str(int(x))
    return repr(float(x))



def writing(path, model, exact) -> tuple:
    """(poses, points, order, start) for a writer: the exact rows when given, else the doubles; the observations
    sorted by point; the parent directory of ``path`` created."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    order, start = model.point_tracks()
    return (exact[0] if exact else model.pose_params), (exact[1] if exact else model.xyz), order, start


def runs(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The concatenated index ranges [starts[j], starts[j] + lengths[j]) (vectorised; lengths >= 0)."""
    lengths = np.asarray(lengths, dtype=np.int64)
    total = int(lengths.sum())
    return np.repeat(np.asarray(starts, dtype=np.int64), lengths) + (
        np.arange(total) - np.repeat(np.cumsum(lengths) - lengths, lengths))
