"""`exactchiral check -q six-point-invariants / four-line-invariants`: answers on the example files and on random
scenes, degenerate configurations named, bad input as one line with exit 2, and `checked` false for a wrong
answer."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from exactchiral import cli
from exactchiral.check import ask
from exactchiral.claims.hartley_mundy import _part3_instances as gi
from exactchiral.errors import InputError
from exactchiral.generate import RandomSource
from exactchiral.invariants import four_lines as fl
from exactchiral.invariants import six_points as sp
from exactchiral.io import load_instance, parse_instance
from exactchiral.tensors import fundamental_matrix

EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "instances"


def is_exact(obj) -> bool:
    if isinstance(obj, float):
        return False
    if isinstance(obj, dict):
        return all(is_exact(v) for v in obj.values())
    if isinstance(obj, list):
        return all(is_exact(v) for v in obj)
    return True


def asked(inst, q):
    out = ask(inst, q)
    assert set(out) == {"question", "answer", "witness", "certificate", "checked"}
    assert is_exact(json.loads(json.dumps(out)))
    return out


def test_six_points_from_points_and_from_two_views_agree():
    a = asked(load_instance(EXAMPLES / "six_points.json"), "six-point-invariants")
    b = asked(load_instance(EXAMPLES / "six_points_two_views.json"), "six-point-invariants")
    assert a["checked"] and b["checked"]
    for k in ("frame_coordinates", "cross_ratios", "twisted_cubic_parameters"):
        assert a["answer"][k] == b["answer"][k]
    assert a["answer"]["degenerate"] is None and len(a["answer"]["cross_ratios"]) == 15
    pts = load_instance(EXAMPLES / "six_points.json")["points"]
    assert a["answer"]["frame_coordinates"] == sp.frame_coordinates(pts).to_strings()


def test_four_lines_from_points_and_from_two_views_agree():
    a = asked(load_instance(EXAMPLES / "four_lines.json"), "four-line-invariants")
    b = asked(load_instance(EXAMPLES / "four_lines_two_views.json"), "four-line-invariants")
    assert a["checked"] and b["checked"]
    assert a["answer"]["I"] == b["answer"]["I"] and a["answer"]["I"][0] == 1
    tv = a["answer"]["transversal_invariants"]
    assert tv["kind"] == "real" and len(tv["intervals"]) == 2 and len(tv["exact_roots"]) == 2


def test_degenerate_answers_are_named_and_checked():
    c = asked(load_instance(EXAMPLES / "four_lines_concurrent.json"), "four-line-invariants")
    assert c["answer"]["I"] is None and "one point" in c["answer"]["degenerate"] and c["checked"]
    d = asked(load_instance(EXAMPLES / "six_points_collinear.json"), "six-point-invariants")
    assert "collinear" in d["answer"]["degenerate"] and d["answer"]["frame_coordinates"] == [1, 1, 1, 3]
    assert d["checked"] and d["witness"]["dependent_points"] == [4, 5, 6]
    # collinear frame points: no frame, a clear reason
    inst = parse_instance(json.dumps({"points": [[1, 0, 0, 0], [0, 1, 0, 0], [1, 1, 0, 0], [0, 0, 0, 1],
                                                 [1, 1, 1, 1], [1, 2, 3, 4]]}))
    e = asked(inst, "six-point-invariants")
    assert e["answer"]["frame_coordinates"] is None and "points 1, 2, 3 are collinear" in e["answer"]["degenerate"]
    assert e["checked"]


def test_random_scenes_and_rational_transversals():
    for k in range(3):
        src = RandomSource(f"check-inv-{k}")
        cfg = gi.transversal_configuration(src)
        inst = parse_instance(json.dumps({"lines": [[a.to_strings(), b.to_strings()] for a, b in cfg["lines"]]}))
        out = asked(inst, "four-line-invariants")
        tv = out["answer"]["transversal_invariants"]
        assert out["checked"] and tv["kind"] == "rational"
        assert {str(x) for x in tv["roots"]} == {str(cfg["alpha"]), str(cfg["beta"])}
        planes = parse_instance(json.dumps({"line_planes": [[p.to_strings() for p in fl.dual_line(l)]
                                                            for l in cfg["lines"]]}))
        assert asked(planes, "four-line-invariants")["answer"]["I"] == out["answer"]["I"]


def _write(tmp_path, data, name="bad.json"):
    p = tmp_path / name
    p.write_text(json.dumps(data))
    return str(p)


def test_bad_inputs_exit_2_with_one_line(tmp_path, capsys):
    six = json.loads((EXAMPLES / "six_points_two_views.json").read_text())
    six["image_points"][2][1][0] = "11/3"
    lines = json.loads((EXAMPLES / "four_lines.json").read_text())
    cases = [
        ("six-point-invariants", six, r"image_points\[2\]: u2\^T F u1"),
        ("six-point-invariants", {"points": [[1, 0, 0, 0]] * 5}, "exactly 6 points"),
        ("six-point-invariants", {"F": six["F"]}, "image_points: needed with F"),
        ("six-point-invariants", {"F": six["F"], "image_points": six["image_points"][:5]}, "expected 6 entries"),
        ("six-point-invariants", {"points": [[0, 0, 0, 0]] + [[1, 2, 3, 4]] * 5}, r"points\[0\]: the zero vector"),
        ("four-line-invariants", {"lines": lines["lines"][:3]}, "exactly 4 lines"),
        ("four-line-invariants", {"lines": lines["lines"][:3] + [[[1, 2, 3, 4], [2, 4, 6, 8]]]},
         r"lines\[3\]: its two vectors are dependent"),
        ("four-line-invariants", {"F": six["F"], "image_lines": [[[1, 0, 0]]] * 4}, r"image_lines\[0\]: expected"),
        ("four-line-invariants", {"F": six["F"], "image_lines": [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]] * 4},
         r"image_lines\[0\]: expected two 3-vectors"),
        ("four-line-invariants", {"F": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                                  "image_lines": [[[1, 0, 0], [0, 1, 0]]] * 4}, "F: a fundamental matrix has rank 2"),
    ]
    import re

    for q, data, pattern in cases:
        path = _write(tmp_path, data)
        assert cli.main(["check", path, "-q", q]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "Traceback" not in err[0], err
        assert re.search(pattern, err[0]), (pattern, err[0])


def test_a_wrong_answer_is_not_checked(monkeypatch):
    """Solver results replaced by well-formed wrong ones: the independent re-check refuses them."""
    from exactchiral.invariants import six_points, transversals

    inst = load_instance(EXAMPLES / "six_points.json")
    real = six_points.pencil_cross_ratios

    def shifted(points):
        d = real(points)
        k = next(iter(d))
        d[k] = d[k] + 1
        return d
    monkeypatch.setattr(six_points, "pencil_cross_ratios", shifted)
    assert ask(inst, "six-point-invariants")["checked"] is False
    monkeypatch.undo()
    real_q = transversals.invariant_quadratic

    def wrong_quadratic(I):
        Q = real_q(I)
        a, b, c = Q.coefficients
        return transversals.InvariantQuadratic((a, b, c + 1), Q.roots, Q.intervals)
    monkeypatch.setattr(transversals, "invariant_quadratic", wrong_quadratic)
    assert ask(load_instance(EXAMPLES / "four_lines.json"), "four-line-invariants")["checked"] is False


def test_check_list_shows_the_questions(capsys):
    assert cli.main(["check", "--list"]) == 0
    out = capsys.readouterr().out
    assert "six-point-invariants" in out and "four-line-invariants" in out and "points or F" in out


def test_missing_keys():
    with pytest.raises(InputError, match="needs the instance key"):
        ask(parse_instance("{}"), "four-line-invariants")


def test_six_points_from_a_random_two_view_scene():
    src = RandomSource("check-views")
    A, B = gi.two_cameras(src)
    pts = gi.points(src, 6)
    F = fundamental_matrix(A, B)
    inst = parse_instance(json.dumps({"F": F.to_strings(), "image_points": [
        [(A.matrix @ x).to_strings(), (B.matrix @ x).to_strings()] for x in pts]}))
    out = asked(inst, "six-point-invariants")
    assert out["checked"] and out["answer"]["frame_coordinates"] == sp.frame_coordinates(pts).to_strings()


def test_from_cameras_and_image_data():
    """The third input: cameras with the image points / image lines (three views here), triangulated exactly."""
    src = RandomSource("check-cams")
    cams = [gi.camera(src) for _ in range(3)]
    pts = gi.points(src, 6)
    lines = gi.skew_lines(src, 4)
    data = {"cameras": [P.matrix.to_strings() for P in cams],
            "image_points": [[(P.matrix @ x).to_strings() for P in cams] for x in pts],
            "image_lines": [[((P.matrix @ a).cross(P.matrix @ b)).to_strings() for P in cams] for a, b in lines]}
    inst = parse_instance(json.dumps(data))
    six = asked(inst, "six-point-invariants")
    assert six["checked"] and six["answer"]["frame_coordinates"] == sp.frame_coordinates(pts).to_strings()
    four = asked(inst, "four-line-invariants")
    assert four["checked"] and four["answer"]["I"] == fl.normalised(fl.invariant_vector(lines)).to_strings()
    bad = dict(data)
    bad["image_points"] = [list(c) for c in data["image_points"]]
    bad["image_points"][1] = [data["image_points"][1][0], data["image_points"][2][1], data["image_points"][1][2]]
    with pytest.raises(InputError, match=r"image_points\[1\]: no point of P\^3 projects"):
        ask(parse_instance(json.dumps(bad)), "six-point-invariants")
    bad = dict(data)
    bad["image_lines"] = [list(c) for c in data["image_lines"]]
    bad["image_lines"][2] = [data["image_lines"][2][0], data["image_lines"][3][1], data["image_lines"][2][2]]
    with pytest.raises(InputError, match=r"image_lines\[2\]: the back-projected planes"):
        ask(parse_instance(json.dumps(bad)), "four-line-invariants")
