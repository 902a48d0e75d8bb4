"""`exactchiral check FILE -q optimal-triangulation` (seed 002 §2:4.3): the answer's fields, its independent
re-check, the checker rejecting well-formed wrong certificates, bad inputs (exit 2, one line), and the regression
instances kept from the OpenCV cross-check."""

import copy
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from exactchiral import cli
from exactchiral.check import QUESTIONS, ask
from exactchiral.check import triangulation as qtri
from exactchiral.estimation import triangulation as tri
from exactchiral.estimation.triangulation_certificate import check_answer
from exactchiral.io import parse_instance
from exactchiral.optional import optional_module
from exactchiral.outcome import jsonable

ROOT = Path(__file__).resolve().parents[1]
EXE = str(Path(sys.executable).with_name("exactchiral"))
INSTANCES = ROOT / "examples" / "instances" / "triangulation"
P1 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
P2 = [[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0]]


def inst_text(**kw) -> str:
    return json.dumps({"schema": "exactchiral-instance/1", **kw})


def asked(**kw) -> dict:
    return ask(parse_instance(inst_text(**kw)), "optimal-triangulation")


def F_of_figure_2_6():
    return [[3, -4, -3], [-2, 3, 2], [-3, 4, 3]]


def test_question_is_registered_with_alternative_keys():
    q = QUESTIONS["optimal-triangulation"]
    assert q.needs == ("image_points", "F|cameras") and "Polynomial method" in q.description


def test_answer_fields_from_F():
    out = asked(F=F_of_figure_2_6(), image_points=[[[0, 0, 1], [0, 0, 1]], [[1, 2, 1], ["-1/2", "3/4", 1]]])
    assert out["checked"] is True and "parameterisation" in out
    a = out["answer"][0]
    assert set(a) >= {"cost", "local_minima", "t", "corrected", "global_minimizers", "degenerate"}
    assert "point" not in a and a["local_minima"] == 2 and a["global_minimizers"] == 1
    lo, hi = (Fraction(x) for x in a["cost"])
    assert lo <= hi and hi - lo <= Fraction(1, 10 ** 30) * max(1, hi)
    assert abs(float(lo) - 0.35964118045417903) < 1e-15
    assert isinstance(a["t"], list) and all(isinstance(x, str) for x in a["t"])
    assert len(a["corrected"]) == 2 and all(len(c) == 2 for c in a["corrected"])
    assert len(out["certificate"]) == 2 and out["certificate"][0]["pencil"] == "slope"


def test_answer_with_cameras_gives_the_point_and_its_chirality():
    X = np.array([1, 2, 5, 1])
    u1 = (np.array(P1) @ X)
    u2 = (np.array(P2) @ X)
    out = asked(cameras=[P1, P2], image_points=[[[int(u1[0]), int(u1[1]), int(u1[2])],
                                                 [int(u2[0]), int(u2[1]), int(u2[2])]],
                                                [[1, 2, 5], ["1/5", "2/5", 1]]])
    assert out["checked"] is True
    a, b = out["answer"]
    assert a["cost"] == [0, 0] and a["point"] == [[1, 1], [2, 2], [5, 5], [1, 1]] and a["in_front"] == [True, True]
    # u1 = u2 under a pure translation: parallel rays, the point at infinity (1, 2, 5, 0); chirality undefined
    assert b["cost"] == [0, 0] and b["point"] == [[1, 1], [2, 2], [5, 5], [0, 0]] and b["in_front"] == [None, None]
    # F given too: it must agree with the cameras up to scale (a mismatch is an input error: BAD below)
    assert asked(cameras=[P1, P2], F=[[0, 0, 0], [0, 0, -3], [0, 3, 0]], image_points=[[[0, 0, 1], [0, 0, 1]]])[
        "checked"]


def test_degenerate_and_infinity_answers_are_checked():
    F = [[1, 0, 0], [0, 1, 0], [0, 0, 0]]
    out = asked(F=F, image_points=[[["3/2", "-1/3", 1], ["3/2", "-1/3", 1]], [[0, 0, 1], [0, 0, 1]],
                                   [[0, 0, 1], [5, 1, 1]]])
    assert out["checked"] is True
    const, both, first = out["answer"]
    assert const["degenerate"] == "constant cost" and const["local_minima"] is None
    assert const["cost"] == ["85/36", "85/36"]  # (3/2)^2 + (1/3)^2
    assert both["degenerate"] == "both points at the epipoles" and both["cost"] == [0, 0]
    assert first["degenerate"] == "first point at the epipole" and first["cost"] == [0, 0]


@pytest.mark.parametrize("path", sorted(INSTANCES.glob("*.json")), ids=lambda p: p.name)
def test_regression_instances(path, capsys):
    assert cli.main(["check", str(path), "-q", "optimal-triangulation", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["checked"] is True
    inst = json.loads(path.read_text())
    if path.name.startswith("opencv_") and optional_module("cv2") is not None:
        from exactchiral.estimation import triangulation_float as tfl
        from exactchiral.numbers import to_rational

        F = np.array([[float(Fraction(str(x))) for x in row] for row in inst["F"]])
        u1, u2 = ([float(to_rational(x)) for x in p[:2]] for p in inst["image_points"][0])
        lo = Fraction(str(out["answer"][0]["cost"][0]))
        try:
            c1, c2 = tfl.opencv_correct_matches(F, [u1], [u2])
        except Exception:
            return  # OpenCV refuses this one (recorded in the file's comment)
        if np.all(np.isfinite(c1)) and np.all(np.isfinite(c2)):
            got = sum((Fraction(float(a)) - Fraction(float(b))) ** 2 for a, b in zip([*c1[0], *c2[0]], [*u1, *u2]))
            assert got >= lo * (1 - Fraction(1, 10 ** 6))  # OpenCV's pair is not better (up to its residual)


# ---------------------------------------------------------------------------------------------------------------
# the independent checker rejects well-formed wrong certificates
# ---------------------------------------------------------------------------------------------------------------

def _genuine(F, u1, u2):
    oc = tri.optimal_correction(parse_instance(inst_text(F=F))["F"], u1, u2)
    entry, cert = qtri.answer_entry(oc)
    return jsonable(entry), jsonable(cert)


def _shift(iv, by):
    return [str(Fraction(str(iv[0])) + by), str(Fraction(str(iv[1])) + by)]


def test_checker_accepts_the_genuine_and_rejects_tampered_certificates():
    F, u = F_of_figure_2_6(), [0, 0]
    entry, cert = _genuine(F, u, u)
    assert check_answer(F, u, u, entry, cert) == (True, "re-verified")

    def rejected(e, c, why):
        ok, reason = check_answer(F, u, u, e, c)
        assert not ok and why in reason, reason

    mins = [i for i, p in enumerate(cert["critical_points"]) if p["kind"] == "min"]
    other = [i for i in mins if i not in cert["minimizers"]][0]
    # a critical point left out
    c = copy.deepcopy(cert)
    del c["critical_points"][1]
    rejected(entry, c, "distinct real roots")
    # an interval moved off its root (same width), and a point interval at a non-root
    c = copy.deepcopy(cert)
    c["critical_points"][0]["t"] = _shift(c["critical_points"][0]["t"], Fraction(1, 1000))
    rejected(entry, c, "does not isolate")
    c = copy.deepcopy(cert)
    c["critical_points"][0]["t"] = ["-3/4", "-3/4"]
    rejected(entry, c, "is not a root")
    # a maximum called a minimum
    c = copy.deepcopy(cert)
    mx = next(i for i, p in enumerate(cert["critical_points"]) if p["kind"] == "max")
    c["critical_points"][mx]["kind"] = "min"
    rejected(entry, c, "the signs of g say")
    # the other (local, not global) minimum reported as the global one
    c = copy.deepcopy(cert)
    c["minimizers"] = [other]
    e = dict(entry, t=cert["critical_points"][other]["t"], cost=cert["critical_points"][other]["cost"])
    rejected(e, c, "not shown to cost more")
    # cost intervals: shifted off the value, zero width at a wrong value, too wide, a critical cost wrong
    rejected(dict(entry, cost=_shift(entry["cost"], Fraction(1, 10 ** 25))), cert, "not in the reported")
    lo = entry["cost"][0]
    rejected(dict(entry, cost=[lo, lo]), cert, "")
    rejected(dict(entry, cost=[str(Fraction(str(lo)) - Fraction(1, 10 ** 20)), entry["cost"][1]]), cert, "wider")
    c = copy.deepcopy(cert)
    c["critical_points"][mx]["cost"] = _shift(c["critical_points"][mx]["cost"], Fraction(1, 10 ** 9))
    rejected(entry, c, "not in the reported")
    # t, corrected points, counts, the pencil rule, malformed data
    rejected(dict(entry, t=cert["critical_points"][other]["t"]), cert, "reported t")
    e = copy.deepcopy(entry)
    e["corrected"][1][0] = _shift(e["corrected"][1][0], Fraction(1, 10 ** 12))
    rejected(e, cert, "not in the reported")
    rejected(dict(entry, local_minima=3), cert, "local_minima")
    rejected(entry, dict(cert, pencil="x-axis"), "pencil rule")
    rejected(dict(entry, cost=["abc", "1"]), cert, "malformed")
    # a tie claimed between the two (unequal) local minima
    c = dict(copy.deepcopy(cert), minimizers=sorted(mins))
    rejected(dict(entry, global_minimizers=2), c, "not shown to have equal costs")
    # a zero F or a full-rank F is not a fundamental matrix
    ok, reason = check_answer([[1, 0, 0], [0, 1, 0], [0, 0, 1]], u, u, entry, cert)
    assert not ok and "det F" in reason


def test_a_tie_between_irrational_costs_is_reverified():
    out = asked(F=[[4, -3, -4], [-3, 2, 3], [-4, 3, 4]], image_points=[[[0, 0, 1], [0, 0, 1]]])
    a = out["answer"][0]
    assert out["checked"] is True and a["global_minimizers"] == 2 and a["local_minima"] == 3
    entry, cert = _genuine([[4, -3, -4], [-3, 2, 3], [-4, 3, 4]], [0, 0], [0, 0])
    assert len(cert["minimizers"]) == 2
    c = dict(copy.deepcopy(cert), minimizers=cert["minimizers"][:1])  # one of the two dropped: not separated
    ok, reason = check_answer([[4, -3, -4], [-3, 2, 3], [-4, 3, 4]], [0, 0], [0, 0], entry, c)
    assert not ok and "not shown to cost more" in reason


def test_checker_catches_a_wrong_solver(monkeypatch, tmp_path):
    """A solver that reports the second local minimum as the global one: the question says checked = false and
    the command exits 1."""
    real = tri.optimal_correction

    def wrong(F, u1, u2, rel_width=tri.REL_WIDTH):
        oc = real(F, u1, u2, rel_width)
        land = oc.landscape
        other = [m for m in land.minima if m not in oc.minimum.minimizers][0]
        oc.minimum = tri.GlobalMinimum([other], tuple(rr_enclose(oc, other)), oc.minimum.bits)
        oc.t, oc.minimizers, oc.cost = other.t, [other.t], oc.minimum.cost
        return oc

    def rr_enclose(oc, p):
        from exactchiral.estimation.real_roots import enclose

        return enclose(oc.cost_function.numerator, oc.cost_function.denominator, p.t, 256)

    monkeypatch.setattr(tri, "optimal_correction", wrong)
    path = tmp_path / "i.json"
    path.write_text(inst_text(F=F_of_figure_2_6(), image_points=[[[0, 0, 1], [0, 0, 1]]]))
    out = ask(parse_instance(path.read_text()), "optimal-triangulation")
    assert out["checked"] is False and out["check_failures"][0]["correspondence"] == 0
    assert cli.main(["check", str(path), "-q", "optimal-triangulation"]) == 1


# ---------------------------------------------------------------------------------------------------------------
# bad inputs: exit 2 and one line naming the field
# ---------------------------------------------------------------------------------------------------------------

BAD = [
    ({"F": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "image_points": [[[0, 0, 1], [0, 0, 1]]]}, "F: a fundamental matrix"),
    ({"F": [[1, 0], [0, 1]], "image_points": [[[0, 0, 1], [0, 0, 1]]]}, "F: expected a 3x3 matrix"),
    ({"F": F_of_figure_2_6(), "image_points": [[[0, 0, 0], [0, 0, 1]]]}, "image_points[0][0]: a point at infinity"),
    ({"F": F_of_figure_2_6(), "image_points": [[[0, 0, 1]]]}, "image_points[0]: a correspondence of two views"),
    ({"F": F_of_figure_2_6()}, "needs the instance key(s) ['image_points']"),
    ({"image_points": [[[0, 0, 1], [0, 0, 1]]]}, "needs the instance key(s) ['F or cameras']"),
    ({"cameras": [P1, P2, P1], "image_points": [[[0, 0, 1], [0, 0, 1], [0, 0, 1]]]}, "exactly two cameras"),
    ({"cameras": [P1, P1], "image_points": [[[0, 0, 1], [0, 0, 1]]]}, "the same centre"),
    ({"cameras": [P1, P2], "F": F_of_figure_2_6(), "image_points": [[[0, 0, 1], [0, 0, 1]]]},
     "F: does not match the F of the two cameras"),
]


@pytest.mark.parametrize("data, message", BAD, ids=[m for _, m in BAD])
def test_bad_inputs_exit_2_with_one_line(data, message, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(inst_text(**data))
    p = subprocess.run([EXE, "check", str(path), "-q", "optimal-triangulation"], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    first = p.stderr.strip().splitlines()
    assert message in first[0] and "Traceback" not in p.stderr
