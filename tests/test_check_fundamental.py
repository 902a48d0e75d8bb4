"""``exactchiral check FILE --question fundamental-matrix``: the four cases of the 8-point equation matrix's rank,
F from cameras, the independent checker rejecting well-formed wrong answers, and bad inputs (exit 2, one line).

Answers are re-derived here with sympy from the instance alone: the rank of the design matrix, the F of the
cameras, the roots of det(F1 + x F2)."""

from __future__ import annotations

import copy
import json
import random
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from exactchiral import cli
from exactchiral.check import QUESTIONS, ask
from exactchiral.check import fundamental as fm
from exactchiral.io import load_instance, parse_instance
from exactchiral.outcome import jsonable
from exactchiral.tensors.instances import generic_cameras, images, world_point

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "instances"
CLI = [sys.executable, "-m", "exactchiral.cli"]   # the installed command, without needing it on PATH


def Q(x) -> sp.Rational:
    assert not isinstance(x, float), f"not exact: {x!r}"
    return sp.Rational(str(x))


def design(inst) -> sp.Matrix:
    """The design matrix (rows kron(u2, u1), F row-major) of views 0 and 1, from the JSON instance."""
    rows = []
    for corr in inst["image_points"]:
        u, v = [Q(x) for x in corr[0]], [Q(x) for x in corr[1]]
        rows.append([v[r] * u[c] for r in range(3) for c in range(3)])
    return sp.Matrix(rows)


def sympy_F(cams) -> sp.Matrix:
    """F of two cameras from their centres: F = [e']_x P' P^+ (sympy), for comparison up to scale."""
    A, B = (sp.Matrix([[Q(x) for x in row] for row in M]) for M in cams)
    c = A.nullspace()[0]
    e2 = B * c
    ex = sp.Matrix([[0, -e2[2], e2[1]], [e2[2], 0, -e2[0]], [-e2[1], e2[0], 0]])
    return ex * B * A.pinv()


def proportional(a, b) -> bool:
    a, b = sp.Matrix(a), sp.Matrix(b)
    return sp.Matrix.hstack(a.reshape(9, 1), b.reshape(9, 1)).rank() == 1


def ask_json(path) -> dict:
    return json.loads(json.dumps(ask(load_instance(path), "fundamental-matrix")))


def write(tmp_path, name, data) -> Path:
    p = tmp_path / f"{name}.json"
    p.write_text(json.dumps(data))
    return p


def scene(seed, n, noise=False):
    r = random.Random(seed)
    A, B = generic_cameras(r, 2, height=5)
    corrs = [[u.to_strings() for u in images([A, B], world_point(r, [A, B]))] for _ in range(n)]
    if noise:
        corrs[0][1][0] = str(Q(corrs[0][1][0]) + sp.Rational(1, 3))
    return {"image_points": corrs}, [A.matrix.to_strings(), B.matrix.to_strings()]


# ---------------------------------------------------------------------------------------------------------------
# the four cases and the cameras
# ---------------------------------------------------------------------------------------------------------------

def test_rank_8_exact_F():
    inst = json.loads((EXAMPLES / "fundamental_exact.json").read_text())
    out = ask_json(EXAMPLES / "fundamental_exact.json")
    a = out["answer"]
    assert out["checked"] and a["rank"] == 8 == design(inst).rank() and a["exact"] is True and a["F_rank"] == 2
    F = sp.Matrix([[Q(x) for x in row] for row in a["F"]])
    assert F[0, 0] == 1 and design(inst) * F.reshape(9, 1) == sp.zeros(len(inst["image_points"]), 1)
    assert a["degenerate"] is None and len(a["solutions"]) == 1 and len(out["certificate"]["null_vectors"]) == 1


def test_rank_8_from_cameras_and_points_agrees_with_the_cameras(tmp_path):
    r = random.Random(3)
    A, B = generic_cameras(r, 2, height=5)
    pts = [world_point(r, [A, B]).to_strings() for _ in range(9)]
    cams = [A.matrix.to_strings(), B.matrix.to_strings()]
    out = ask_json(write(tmp_path, "cp", {"cameras": cams, "points": pts}))
    a = out["answer"]
    assert out["checked"] and a["agrees_with_cameras"] is True and a["source"] == "cameras+points"
    assert proportional([[Q(x) for x in row] for row in out["answer"]["F"]], sympy_F(cams))


def test_f_from_two_cameras_alone(tmp_path):
    _, cams = scene(4, 0)
    out = ask_json(write(tmp_path, "c", {"cameras": cams}))
    a = out["answer"]
    assert out["checked"] and a["rank"] is None and a["source"] == "cameras" and a["F_rank"] == 2
    assert proportional([[Q(x) for x in row] for row in a["F"]], sympy_F(cams))
    # pair selects the views (and reverses the convention: F of (1, 0) is the transpose)
    rev = ask_json(write(tmp_path, "c2", {"cameras": cams, "pair": [1, 0]}))["answer"]["F"]
    assert proportional(sp.Matrix([[Q(x) for x in row] for row in rev]).T, sympy_F(cams))


def test_rank_9_least_squares_estimate():
    inst = json.loads((EXAMPLES / "fundamental_measured.json").read_text())
    out = ask_json(EXAMPLES / "fundamental_measured.json")
    a = out["answer"]
    assert out["checked"] and a["rank"] == 9 == design(inst).rank() and a["exact"] is False
    res = a["residual"]
    F = sp.Matrix([[Q(x) for x in row] for row in a["F"]])
    rows = design(inst)
    assert sum(x ** 2 for x in rows * F.reshape(9, 1)) == Q(res["sum_of_squares_exact"])
    assert 0 < res["mean_epipolar_distance_px"] < 0.01 and res["algebraic"] > 0


def test_degenerate_coplanar_family():
    inst = load_instance(EXAMPLES / "fundamental_coplanar.json")
    out = json.loads(json.dumps(ask(inst, "fundamental-matrix")))
    a = out["answer"]
    assert out["checked"] and a["rank"] == 6 and a["degenerate_kind"] == "homography" and len(a["solutions"]) == 3
    H = sp.Matrix([[Q(x) for x in row] for row in out["witness"]["witness"]])
    for X in inst["points"]:
        u, v = (sp.Matrix([[Q(x) for x in row] for row in inst["cameras"][k].to_strings()])
                * sp.Matrix([Q(x) for x in X.to_strings()]) for k in (0, 1))
        assert sp.Matrix.hstack(v, H * u).rank() == 1
    # every member of the family satisfies every match
    for s in a["solutions"]:
        F = sp.Matrix([[Q(x) for x in row] for row in s["F"]])
        for X in inst["points"]:
            u, v = (sp.Matrix([[Q(x) for x in row] for row in inst["cameras"][k].to_strings()])
                    * sp.Matrix([Q(x) for x in X.to_strings()]) for k in (0, 1))
            assert (v.T * F * u)[0] == 0


def test_seven_correspondences_cubic_roots():
    inst = json.loads((EXAMPLES / "fundamental_seven.json").read_text())
    out = ask_json(EXAMPLES / "fundamental_seven.json")
    a = out["answer"]
    assert out["checked"] and a["rank"] == 7 and a["degenerate"] is None
    F1, F2 = (sp.Matrix([[Q(x) for x in row] for row in a["pencil"][k]]) for k in ("F1", "F2"))
    x = sp.symbols("x")
    p = sp.Poly((F1 + x * F2).det(), x)
    real = sp.real_roots(p)
    assert len(a["solutions"]) == len(real) == 3
    for s, r in zip(sorted(a["solutions"], key=lambda s: Q(s["root"]["interval"][0])), sorted(real)):
        lo, hi = Q(s["root"]["interval"][0]), Q(s["root"]["interval"][1])
        assert lo <= r <= hi and s["combination"] == {"F1": 1, "F2": "x"}
        assert s["cubic"] == a["pencil"]["cubic"]
    exact = [s for s in a["solutions"] if s["root"]["exact"] is not None]
    assert exact and all(design(inst) * sp.Matrix([[Q(x) for x in row] for row in s["F"]]).reshape(9, 1)
                         == sp.zeros(7, 1) for s in exact)


def test_too_few_and_repeated(tmp_path):
    inst, _ = scene(5, 5)
    a = ask_json(write(tmp_path, "five", inst))
    assert a["checked"] and a["answer"]["degenerate_kind"] == "too-few" and len(a["answer"]["solutions"]) == 4
    rep = {"image_points": [[[1, 2, 1], [3, 4, 1]]] * 9}
    a = ask_json(write(tmp_path, "rep", rep))
    assert a["checked"] and a["answer"]["degenerate_kind"] == "repeated" and a["answer"]["rank"] == 1


def test_question_is_listed():
    q = QUESTIONS["fundamental-matrix"]
    assert q.needs == ("image_points|cameras",) and "pair" in q.optional


# ---------------------------------------------------------------------------------------------------------------
# the checker rejects well-formed wrong answers
# ---------------------------------------------------------------------------------------------------------------

def _out_and_pairs(path):
    """The instance, the answer as JSON data (what a user sees; the checker reads it as well) and the matches."""
    inst = load_instance(path)
    out = json.loads(json.dumps(jsonable(fm.fundamental_matrix_answer(inst))))
    return inst, out, fm._correspondences(inst)


def _add(M, i, j, x="1"):
    """M (a JSON matrix of strings) with entry (i, j) increased by x."""
    M = copy.deepcopy(M)
    M[i][j] = str(Q(M[i][j]) + Q(x))
    return M


def test_checker_rejects_tampered_rank_8_answers():
    inst, out, pairs = _out_and_pairs(EXAMPLES / "fundamental_exact.json")
    assert fm.check_answer(inst, out, pairs)
    F = out["certificate"]["null_vectors"][0]
    bad = copy.deepcopy(out)
    bad["certificate"]["null_vectors"] = [_add(F, 2, 2)]                                      # not a null vector
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["certificate"]["null_vectors"] = [[[0, 0, 0]] * 3]                                    # the zero vector
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    rows = bad["certificate"]["minor"]["rows"]
    bad["certificate"]["minor"]["rows"] = [rows[0]] + rows[:-1]                               # a zero minor
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["rank"] = 7                                                                 # counts do not add up
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["F"] = _add(F, 0, 0)                                                        # F not the null vector
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["F_rank"] = 3
    assert not fm.check_answer(inst, bad, pairs)


def test_checker_rejects_tampered_seven_point_answers():
    inst, out, pairs = _out_and_pairs(EXAMPLES / "fundamental_seven.json")
    assert fm.check_answer(inst, out, pairs)
    sols = out["answer"]["solutions"]
    irr = next(i for i, s in enumerate(sols) if s["root"]["exact"] is None)
    bad = copy.deepcopy(out)
    lo, hi = (Q(x) for x in sols[irr]["root"]["interval"])
    w = hi - lo
    bad["answer"]["solutions"][irr]["root"]["interval"] = [str(hi + w), str(hi + 2 * w)]     # no sign change
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["solutions"] = bad["answer"]["solutions"][:-1]                               # a root missing
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["pencil"]["cubic"] = [str(-Q(c)) for c in bad["answer"]["pencil"]["cubic"]]  # negative multiple
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    p = bad["answer"]["pencil"]
    p["F1"], p["F2"] = p["F2"], p["F1"]                                                        # swapped basis
    assert not fm.check_answer(inst, bad, pairs)
    bad = copy.deepcopy(out)
    ex = next(i for i, s in enumerate(sols) if s["root"]["exact"] is not None)
    r = bad["answer"]["solutions"][ex]["root"]
    r["exact"] = str(Q(r["exact"]) + sp.Rational(1, 10 ** 6))                                 # not a root
    r["interval"] = [r["exact"], r["exact"]]
    assert not fm.check_answer(inst, bad, pairs)


def test_checker_rejects_a_wrong_camera_F(tmp_path):
    _, cams = scene(6, 0)
    inst = parse_instance(json.dumps({"cameras": cams}))
    out = json.loads(json.dumps(jsonable(fm.fundamental_matrix_answer(inst))))
    assert fm.check_answer(inst, out, None)
    bad = copy.deepcopy(out)
    bad["answer"]["F"] = [list(r) for r in zip(*out["answer"]["F"])]                        # the transpose
    assert not fm.check_answer(inst, bad, None)
    bad["answer"]["F"] = [[0, 0, 0], [0, 0, 1], [0, -1, 0]]                                   # rank 2, wrong
    assert not fm.check_answer(inst, bad, None)


def test_checker_rejects_a_wrong_residual():
    inst, out, pairs = _out_and_pairs(EXAMPLES / "fundamental_measured.json")
    assert fm.check_answer(inst, out, pairs)
    bad = copy.deepcopy(out)
    bad["answer"]["residual"]["sum_of_squares_exact"] = str(2 * Q(out["answer"]["residual"]["sum_of_squares_exact"]))
    assert not fm.check_answer(inst, bad, pairs)


# ---------------------------------------------------------------------------------------------------------------
# bad input: exit 2, one line naming the problem
# ---------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("data, needle", [
    ({"points": [[1, 2, 3, 1]]}, "needs the instance key"),
    ({"image_points": [[[1, 2, 1], [3, 4, 1]]], "pair": [0, 2]}, "image_points[0]: 2 views"),
    ({"image_points": [[[0, 0, 0], [3, 4, 1]]] * 8}, "zero vector"),
    ({"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]]}, "cameras: 1 cameras"),
    ({"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0]]]},
     "same centre"),
    ({"cameras": [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]]],
      "points": [[0, 0, 0, 1]]}, "centre of camera"),
])
def test_bad_inputs_exit_2_with_one_line(tmp_path, capsys, data, needle):
    path = write(tmp_path, "bad", data)
    assert cli.main(["check", str(path), "-q", "fundamental-matrix"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and "Traceback" not in err[0]


def test_points_at_infinity_in_the_least_squares_case(tmp_path, capsys):
    inst, _ = scene(7, 10, noise=True)
    inst["image_points"][3][0][2] = "0"
    path = write(tmp_path, "inf", inst)
    assert cli.main(["check", str(path), "-q", "fundamental-matrix"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "infinity" in err[0]


def test_cli_json_output_and_the_question_list():
    p = subprocess.run([*CLI, "check", str(EXAMPLES / "fundamental_exact.json"), "-q", "fundamental-matrix", "--json"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and json.loads(p.stdout)["checked"] is True
    p = subprocess.run([*CLI, "check", str(EXAMPLES / "fundamental_exact.json"), "-q", "no-such-question"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "fundamental-matrix" in p.stderr
