"""`check --question in-chiral-domain` on large files (issue 16 item 9): exact batch verdicts read from the decimal
text as written, re-checked by exact integer signs; per-point certificates only with --certificates."""

from __future__ import annotations

import json
import random
import shutil
import subprocess
from pathlib import Path

import numpy as np

from exactchiral.check import ask
from exactchiral.io import PointArray, load_instance, parse_instance

ROOT = Path(__file__).resolve().parents[1]
EXE = shutil.which("exactchiral")
#: A_2's principal plane x + y + z = 2.281 holds the point (0.619, 0.486, 1.176) exactly; in doubles the sum is off
CAMERAS = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 0], [0, 1, 0, 0], [1000, 1000, 1000, -2281]]]
TIE = "[0.619, 0.486, 1.176, 1]"


def _file(tmp_path, points_text: str) -> Path:
    f = tmp_path / "big.json"
    f.write_text('{"cameras": %s, "points": %s}' % (json.dumps(CAMERAS), points_text))
    return f


def test_a_tie_given_in_decimals_is_decided_exactly(tmp_path):
    """On the principal plane exactly (as written), off it in doubles: the batch answer is the exact one."""
    text = '{"cameras": %s, "points": [%s, [0.619, 0.486, 1.177, 1], [0.619, 0.486, 1.175, 1]]}' % (
        json.dumps(CAMERAS), TIE)
    assert 0.619 + 0.486 + 1.176 - 2.281 != 0  # the doubles do not lie on the plane
    batch = ask(parse_instance(text, points_as_array=True), "in-chiral-domain")
    cert = ask(parse_instance(text), "in-chiral-domain", certificates=True)
    assert batch["answer"] == cert["answer"] == [True, True, False]
    assert batch["checked"] and cert["checked"] and batch["exact"] is True
    assert batch["signs_by_stage"]["exact_rational"] >= 1  # the tie went past the float filter to exact rationals


def test_batch_equals_certificates_on_mixed_number_forms(tmp_path):
    """Decimals, exponents, "p/q" and hex strings, points at infinity and on the planes: the batch verdicts equal
    Definition 1's, and PointArray's exact values are the numbers as written."""
    rng = random.Random(7)
    rows = []
    for k in range(300):
        kind = k % 6
        if kind == 0:
            rows.append([round(rng.uniform(-3, 3), 3) for _ in range(3)] + [1])
        elif kind == 1:
            rows.append([f"{rng.randint(-9, 9)}/{rng.randint(1, 9)}", "0x1.8p-1", rng.randint(-5, 5), 1])
        elif kind == 2:
            rows.append([rng.randint(-5, 5) for _ in range(3)] + [0])  # at infinity
        elif kind == 3:
            rows.append([0.619, 0.486, 1.176, 1])
        elif kind == 4:
            rows.append([1.5e-3, -2.5e2, 3, "1e0"])
        else:
            rows.append([rng.randint(-9, 9), rng.randint(-9, 9), 0, rng.choice((1, -1))])  # on A_1's plane
    rows = [r for r in rows if any(x not in (0, "0") for x in r)]
    text = json.dumps({"cameras": CAMERAS, "points": rows})
    fast = parse_instance(text, points_as_array=True)
    assert isinstance(fast["points"], PointArray)
    slow = parse_instance(text)
    assert list(fast["points"]) == slow["points"]
    batch = ask(fast, "in-chiral-domain")
    cert = ask(slow, "in-chiral-domain", certificates=True)
    assert batch["answer"] == cert["answer"] and batch["checked"] and cert["checked"]
    assert set(batch["answer"]) == {True, False}


def test_the_recheck_rejects_a_wrong_batch_verdict(tmp_path, monkeypatch):
    from exactchiral.chirality import membership

    text = '{"cameras": %s, "points": [%s, [0, 0, -1, 1]]}' % (json.dumps(CAMERAS), TIE)
    real = membership.members

    def flipped(*a, **kw):
        b = real(*a, **kw)
        b.inside = ~b.inside
        return b
    monkeypatch.setattr(membership, "members", flipped)
    out = ask(parse_instance(text, points_as_array=True), "in-chiral-domain")
    assert out["checked"] is False


def test_the_command_line_batch_and_certificates(tmp_path):
    rng = random.Random(1)
    pts = ",".join(json.dumps([round(rng.uniform(-9, 9), 6) for _ in range(3)] + [1]) for _ in range(20_000))
    f = _file(tmp_path, f"[{TIE},{pts}]")
    p = subprocess.run([EXE, "check", f, "-q", "in-chiral-domain", "--json"], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["checked"] and out["exact"] and out["method"] == "batch" and len(out["answer"]) == 20_001
    assert out["answer"][0] is True
    small = _file(tmp_path, f"[{TIE}, [1, 2, 3, 1]]")
    p = subprocess.run([EXE, "check", small, "-q", "in-chiral-domain", "--certificates", "--json"],
                       capture_output=True, text=True, timeout=120)
    out = json.loads(p.stdout)
    assert p.returncode == 0 and out["method"] == "definition-1" and out["checked"]
    assert out["answer"] == [True, True] and len(out["witness"]) == 2
    p = subprocess.run([EXE, "check", small, "-q", "signed", "--certificates"], capture_output=True, text=True)
    assert p.returncode == 2 and "no such option" in p.stderr


def test_hostile_large_files_still_get_one_line(tmp_path):
    for body, words in (("[[1, 2, 3]]", "expected a list of 4 numbers"), ('[[1, 2, "x", 1]]', r"points\[0\]\[2\]"),
                        ("[[0, 0, 0, 0]]", "zero vector"), ("[[1e999, 0, 0, 1]]", "overflows")):
        f = _file(tmp_path, body)
        p = subprocess.run([EXE, "check", f, "-q", "in-chiral-domain"], capture_output=True, text=True)
        assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, (body, p.stderr)
        import re

        assert re.search(words, p.stderr), (body, p.stderr)


def test_point_array_values_are_correctly_rounded():
    inst = parse_instance('{"points": [[0.1, "1/3", "0x1.8p-1", 12345678901234567890]]}', points_as_array=True)
    pa = inst["points"]
    assert np.array_equal(pa.values[0], np.array([0.1, 1 / 3, 0.75, 12345678901234567890.0]))
    from fractions import Fraction

    assert pa.exact(0) == (Fraction(1, 10), Fraction(1, 3), Fraction(3, 4), Fraction(12345678901234567890))
