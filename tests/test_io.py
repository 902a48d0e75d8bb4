"""Instance files (exactchiral.io): exact numbers, shapes, and hostile or malformed input.

Every malformed file must give an InstanceError whose message names the offending field; nothing in a file is
ever evaluated (strings that look like code stay strings, and a sentinel payload proves it never ran); hostile
files (huge numbers, deep nesting, huge exponents) are rejected quickly.
"""

import json
import re
import time
from fractions import Fraction
from pathlib import Path

import pytest
from flint import fmpq
from hypothesis import given
from hypothesis import strategies as st

from exactchiral import io
from exactchiral.errors import InputError
from exactchiral.io import InstanceError, dump_instance, load_instance, parse_instance
from exactchiral.numbers import Matrix, Vector

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "instances"
CAM = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
BINARY64_0_1 = fmpq(3602879701896397, 36028797018963968)  # the double nearest to 0.1, exactly


def point_file(x: str) -> str:
    """An instance whose first point's first coordinate is the JSON text x."""
    return '{"points": [[%s, 0, 0, 1]]}' % x


def first(text: str):
    return parse_instance(text)["points"][0][0]


# ---------------------------------------------------------------------------------------------------------------
# exact numbers
# ---------------------------------------------------------------------------------------------------------------

def test_0_1_both_ways():
    # the JSON literal 0.1 is read as the decimal it spells ...
    assert first(point_file("0.1")) == fmpq(1, 10)
    # ... and the exact binary64 value is written as a hex string
    assert first(point_file('"0x1.999999999999ap-4"')) == BINARY64_0_1
    assert BINARY64_0_1 == fmpq(*Fraction(0.1).as_integer_ratio())  # independent: Python's own exact value
    assert BINARY64_0_1 != fmpq(1, 10)


@pytest.mark.parametrize("text, value", [
    ("7", fmpq(7)), ("-7", fmpq(-7)), ("0", fmpq(0)),
    ('"-2/7"', fmpq(-2, 7)), ('"6/4"', fmpq(3, 2)), ('"3/-4"', fmpq(-3, 4)), ('"-3"', fmpq(-3)),
    ('"0.125"', fmpq(1, 8)), ('"1e-3"', fmpq(1, 1000)), ('"-2.5E2"', fmpq(-250)),
    ("0.125", fmpq(1, 8)), ("1e-3", fmpq(1, 1000)), ("1.5e3", fmpq(1500)), ("-0.0", fmpq(0)), ("2.50", fmpq(5, 2)),
    ("1E400", fmpq(10 ** 400)), ('"1e400"', fmpq(10 ** 400)), ("1e-400", fmpq(1, 10 ** 400)),
    ("0.30000000000000004", fmpq(30000000000000004, 10 ** 17)),  # the decimal spelled, not a double
    ('"0x1p-1074"', fmpq(1, 2 ** 1074)), ('"-0x1.8p1"', fmpq(-3)),
])
def test_number_forms(text, value):
    assert first(point_file(text)) == value


def test_numbers_up_to_the_limit_are_exact():
    n = io.MAX_NUMBER_CHARS
    assert first(point_file("9" * n)) == 10 ** n - 1
    assert first(point_file('"%s"' % ("9" * n))) == 10 ** n - 1
    assert first(point_file("0." + "3" * (n - 2))) == fmpq(int("3" * (n - 2)), 10 ** (n - 2))


def test_example_files_parse_exactly():
    tt = load_instance(EXAMPLES / "train_track.json")
    assert tt["points"][0] == Vector([fmpq(1, 10), BINARY64_0_1, fmpq(1, 3), 1])
    assert tt["points"][1] == Vector([1, 0, 0, 0])
    assert tt["cameras"][1] == Matrix([[1, 0, 0, 0], [0, -1, 0, 1], [0, 0, -1, 0]])
    assert tt["comment"].startswith("seed 000 Fig. 4")
    for name in ("example3_printed.json", "example3_corrected.json"):
        inst = load_instance(EXAMPLES / name)
        raw = json.loads((EXAMPLES / name).read_text())
        assert inst["cameras"] == [Matrix(M) for M in raw["cameras"]]
        assert inst["points"] == [Vector(q) for q in raw["points"]]
        assert inst["schema"] == io.SCHEMA


def test_every_key_parses():
    text = json.dumps({"schema": io.SCHEMA, "cameras": [CAM, [[1, 0, 0, "1/2"], [0, 1, 0, 0], [0, 0, 1, 0]]],
                       "points": [[0, 0, 1, 1]], "image_points": [[[0, 0, 1], ["1/2", 0, 1]]], "pair": [1, 0],
                       "p1": [1, 2, 3], "comment": "c", "claim": "x/y", "question": "signed",
                       "certificate": {"any": ["thing", 1]}})
    inst = parse_instance(text)
    assert inst["cameras"][1][0, 3] == fmpq(1, 2)
    assert inst["image_points"] == [[Vector([0, 0, 1]), Vector([fmpq(1, 2), 0, 1])]]
    assert inst["pair"] == (1, 0) and inst["p1"] == Vector([1, 2, 3])
    assert inst["certificate"] == {"any": ["thing", 1]} and inst["claim"] == "x/y"
    assert parse_instance("{}") == {"schema": io.SCHEMA}  # every key is optional


@given(st.lists(st.lists(st.fractions(max_denominator=10 ** 6).filter(lambda f: abs(f) < 10 ** 30),
                         min_size=4, max_size=4), min_size=1, max_size=4),
       st.lists(st.lists(st.integers(-10 ** 40, 10 ** 40), min_size=4, max_size=4), min_size=3, max_size=3))
def test_dump_then_parse_is_the_identity(points, cam):
    pts = [Vector([fmpq(f.numerator, f.denominator) for f in q]) for q in points]
    M = Matrix(cam)
    text = dump_instance(cameras=[M], points=pts, comment="round trip")
    raw = json.loads(text)
    # numbers are written as integers or "p/q" strings, never floats
    flat = [x for q in raw["points"] for x in q] + [x for row in raw["cameras"][0] for x in row]
    assert all(isinstance(x, int) or (isinstance(x, str) and "/" in x) for x in flat)
    inst = parse_instance(text)
    assert inst["points"] == pts and inst["cameras"] == [M] and inst["comment"] == "round trip"


def test_dump_accepts_camera_objects():
    from exactchiral.geometry import Camera

    text = dump_instance(cameras=[Camera(CAM)], points=[[1, 2, 3, 4]])
    assert parse_instance(text)["cameras"] == [Matrix(CAM)]


# ---------------------------------------------------------------------------------------------------------------
# malformed and hostile files: an InstanceError naming the field
# ---------------------------------------------------------------------------------------------------------------

CODE_STRINGS = ["__import__('os').system('x')", "1+1", "lambda: 0", "2**10", "(1).__class__", "Rational(1, 2)",
                "sqrt(2)", "exec('1')", "1/3 + 1", "oo", "nan", "inf", "-Infinity", "1_000", "0b101", "1j", "",
                " ", "1/", "/2", "1/2/3", "0x", "1e", "e5", "..1", "١"]


@pytest.mark.parametrize("s", CODE_STRINGS)
def test_strings_that_are_not_numbers_are_rejected_not_evaluated(s):
    with pytest.raises(InstanceError, match=r"points\[0\]\[0\]"):
        parse_instance(point_file(json.dumps(s)))


def test_nothing_is_evaluated(tmp_path, monkeypatch):
    """A payload that would create a file if any string were evaluated (eval, exec, sympify ...): it never runs."""
    import builtins

    sentinel = tmp_path / "evaluated"
    payloads = [f"__import__('pathlib').Path({str(sentinel)!r}).touch()",
                f"open({str(sentinel)!r}, 'w')",
                f"(lambda: __import__('pathlib').Path({str(sentinel)!r}).touch())()"]

    def forbidden(*a, **k):
        raise AssertionError("the parser called eval/exec")

    monkeypatch.setattr(builtins, "eval", forbidden)
    monkeypatch.setattr(builtins, "exec", forbidden)
    for p in payloads:
        for text in (point_file(json.dumps(p)),
                     json.dumps({"cameras": [[[p, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]}),
                     json.dumps({"p1": [1, p, 1]}), json.dumps({"pair": [p, 1]})):
            with pytest.raises(InstanceError):
                parse_instance(text)
    assert not sentinel.exists()


MALFORMED = [  # (file text, field named in the message, the problem named in the message)
    # huge numbers
    (point_file("1" * 10 ** 6), r"points\[0\]\[0\]", "exceeds"),
    (point_file("-" + "1" * 5000), r"points\[0\]\[0\]", "exceeds"),
    (point_file('"%s"' % ("1" * 10 ** 6)), r"points\[0\]\[0\]", "exceeds"),
    (point_file('"1/%s"' % ("7" * 3000)), r"points\[0\]\[0\]", "exceeds"),
    (point_file("0." + "1" * 10 ** 6), r"points\[0\]\[0\]", "exceeds"),
    (point_file("1e999999"), r"points\[0\]\[0\]", "exponent"),
    (point_file('"1e999999"'), r"points\[0\]\[0\]", "exponent"),
    (point_file("1e-999999"), r"points\[0\]\[0\]", "exponent"),
    (point_file('"1e-999999999999999999999"'), r"points\[0\]\[0\]", "exponent"),
    (point_file('"0x1p999999999"'), r"points\[0\]\[0\]", "exponent"),
    # non-numbers
    (point_file("NaN"), r"points\[0\]\[0\]", "NaN"),
    (point_file("Infinity"), r"points\[0\]\[0\]", "Infinity"),
    (point_file("-Infinity"), r"points\[0\]\[0\]", "Infinity"),
    (point_file("true"), r"points\[0\]\[0\]", "not a number"),
    (point_file("false"), r"points\[0\]\[0\]", "not a number"),
    (point_file("null"), r"points\[0\]\[0\]", "not a number"),
    (point_file("[1]"), r"points\[0\]\[0\]", "list"),
    (point_file('{"p": 1, "q": 2}'), r"points\[0\]\[0\]", "dict"),
    (point_file('"1/0"'), r"points\[0\]\[0\]", "zero"),
    ('{"cameras": [[[1, 0, 0, 0], [0, NaN, 0, 0], [0, 0, 1, 0]]]}', r"cameras\[0\]\[1\]\[1\]", "NaN"),
    ('{"p1": [1, Infinity, 1]}', r"p1\[1\]", "Infinity"),
    ('{"comment": NaN}', "comment", "NaN"),
    ('{"certificate": {"y": [1, -Infinity]}}', r"certificate\.y\[1\]", "Infinity"),
    # deep nesting
    ('{"points": ' + "[" * 50 + "]" * 50 + "}", "points", "nesting"),
    ('{"certificate": ' + '{"a": ' * 40 + "1" + "}" * 40 + "}", "certificate", "nesting"),
    # wrong shapes
    ('{"points": [[1, 2, 3]]}', r"points\[0\]", "expected 4 numbers, got 3"),
    ('{"points": [[1, 2, 3, 4, 5]]}', r"points\[0\]", "expected 4 numbers, got 5"),
    ('{"points": [1, 2, 3, 4]}', r"points\[0\]", "list"),
    ('{"points": [[[1, 2, 3, 4]]]}', r"points\[0\]", "got 1"),
    ('{"points": []}', "points", "non-empty"),
    ('{"points": {"0": [1, 2, 3, 4]}}', "points", "list"),
    ('{"points": "[[1, 2, 3, 4]]"}', "points", "list"),
    ('{"cameras": []}', "cameras", "non-empty"),
    ('{"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0]]]}', r"cameras\[0\]", "3x4"),
    ('{"cameras": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]}', r"cameras\[0\]\[0\]", "expected 4 numbers, got 3"),
    ('{"cameras": [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]]}', r"cameras\[0\]", "3x4"),
    ('{"cameras": "P = [I | 0]"}', "cameras", "list"),
    (json.dumps({"cameras": [CAM, CAM], "image_points": [[[0, 0, 1]]]}), r"image_points\[0\]", "per camera"),
    (json.dumps({"cameras": [CAM], "image_points": [[[0, 0]]]}), r"image_points\[0\]\[0\]", "3 numbers"),
    (json.dumps({"image_points": []}), "image_points", "non-empty"),
    ('{"p1": [1, 2]}', "p1", "expected 3 numbers"),
    ('{"p1": 5}', "p1", "list"),
    ('{"pair": [0]}', "pair", "two camera indices"),
    ('{"pair": [0, 1, 2]}', "pair", "two camera indices"),
    ('{"pair": [true, false]}', "pair", "two camera indices"),
    ('{"pair": [0, 1.0]}', "pair", "two camera indices"),
    ('{"pair": ["0", 1]}', "pair", "two camera indices"),
    ('{"pair": [1, 1]}', "pair", "distinct"),
    (json.dumps({"cameras": [CAM, CAM], "pair": [0, 2]}), "pair", r"0\.\.1"),
    (json.dumps({"cameras": [CAM, CAM], "pair": [-1, 0]}), "pair", r"0\.\.1"),
    # the file as a whole
    ("[1, 2]", "instance", "JSON object"),
    ('"points"', "instance", "JSON object"),
    ('{"points": [[1, 0, 0, 1]],}', "JSON", "valid JSON"),
    ("", "JSON", "valid JSON"),
    ('{"pointz": [[1, 0, 0, 1]]}', "pointz", "unknown key"),
    ('{"schema": "exactchiral-instance/2"}', "schema", "exactchiral-instance/1"),
    ('{"schema": 1}', "schema", "exactchiral-instance/1"),
]


def _short(text: str) -> str:
    return text if len(text) <= 50 else f"{text[:30]}...[{len(text)} chars]"


@pytest.mark.parametrize("text, field, problem", MALFORMED, ids=[_short(t) for t, _, _ in MALFORMED])
def test_malformed_files_name_the_field(text, field, problem):
    t0 = time.perf_counter()
    with pytest.raises(InstanceError) as ei:
        parse_instance(text)
    assert time.perf_counter() - t0 < 2, "a hostile file must be rejected quickly"
    msg = str(ei.value)
    assert re.search(field, msg), (field, msg)
    assert re.search(problem, msg), (problem, msg)
    assert len(msg) < 1000  # a clear message, not a dump of the input


def test_instance_error_is_an_input_error():
    assert issubclass(InstanceError, InputError) and issubclass(InstanceError, ValueError)


def test_extremely_deep_nesting_is_a_clear_error():
    for text in ('{"points": ' + "[" * 100_000 + "]" * 100_000 + "}",
                 '{"a": ' * 100_000 + "1" + "}" * 100_000):
        t0 = time.perf_counter()
        with pytest.raises(InstanceError, match="nest|deep|unknown key"):
            parse_instance(text)
        assert time.perf_counter() - t0 < 2


def test_file_size_limit(monkeypatch):
    monkeypatch.setattr(io, "MAX_FILE_BYTES", 100)
    with pytest.raises(InstanceError, match="larger than 100 bytes"):
        parse_instance(json.dumps({"comment": "x" * 200}))
    parse_instance(json.dumps({"comment": "x" * 50}))


def test_limits_are_the_documented_ones():
    assert io.MAX_NUMBER_CHARS >= 100 and io.MAX_DEPTH >= 8
    assert first(point_file("1" * io.MAX_NUMBER_CHARS)) > 0
    with pytest.raises(InstanceError, match="exceeds"):
        first(point_file("1" * (io.MAX_NUMBER_CHARS + 1)))


def test_load_instance_reads_a_file(tmp_path):
    p = tmp_path / "i.json"
    p.write_text(point_file("0.1"), encoding="utf-8")
    assert load_instance(p)["points"][0][0] == fmpq(1, 10)
    with pytest.raises(OSError):
        load_instance(tmp_path / "missing.json")
