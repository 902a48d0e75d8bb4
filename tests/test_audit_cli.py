"""`exactchiral audit` on the command line (issue 20 items 1, 3, 4): text and JSON output, --limit, --format,
--write-instance and the round trip through `exactchiral check`, and bad input as one line with exit 2."""

from __future__ import annotations

import json
import shutil

import pytest

from _sfm_models import as_bundler, exact_model, plane_scene
from exactchiral.cli import main
from exactchiral.sfm import write_bundler, write_colmap_binary, write_colmap_text


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    poses, points, tracks, _ = plane_scene()
    d = tmp_path_factory.mktemp("cli")
    m = exact_model("colmap", poses, points, tracks)
    write_colmap_binary(d / "bin", m)
    write_colmap_text(d / "txt", m, exact=(poses, points))
    bp = [as_bundler(p) for p in poses]
    write_bundler(d / "b" / "bundle.out", exact_model("bundler", bp, points, tracks), exact=(bp, points))
    return d


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_text_output(model_dir, capsys):
    code, out, err = run(capsys, "audit", model_dir / "bin")
    assert code == 0 and not err
    assert "3 images, 5 points, 15 observations" in out
    assert "12 in front, 2 behind, 1 on a principal plane" in out
    assert "chiral (every point in front of every camera that observes it): no" in out
    assert "first (point, image) pairs behind: (3, 1), (4, 3)" in out
    assert "first (point, image) pairs on the principal plane: (1, 1)" in out
    assert "plain float64 evaluation (as COLMAP / OpenCV code computes it): 2 of 15 signs wrong" in out


def test_limit_and_projective_text(model_dir, capsys):
    code, out, _ = run(capsys, "audit", model_dir / "txt", "--limit", "1", "--projective")
    assert code == 0
    assert "first (point, image) pairs behind: (3, 1)\n" in out
    assert "can a homography make it chiral on the observed pairs: no (checked: True); certificate: principal_plane" \
        in out


def test_json_report_shape(model_dir, capsys):
    code, out, _ = run(capsys, "audit", model_dir / "b", "--json", "--projective", "--certificates")
    r = json.loads(out)
    assert code == 0
    for key in ("images", "points", "observations", "behind", "on_principal_plane", "per_image",
                "points_outside_chiral_domain", "chiral", "float_wrong", "projective", "euclidean"):
        assert key in r
    assert r["format"] == "bundler" and r["images"] == 3 and r["chiral"] is False
    assert r["behind"] == [[2, 0], [3, 2]] and r["on_principal_plane"] == [[0, 0]]   # Bundler ids are 0-based
    assert set(r["per_image"]) == {"0", "1", "2"} and r["per_image"]["0"] == {"in_front": 3, "behind": 1,
                                                                                "on_plane": 1}
    assert r["projective"]["certificate"] == {"kind": "principal_plane", "pair": [0, 0]}
    assert r["euclidean"]["possible"] is None and "not exactly a rotation" in r["euclidean"]["reason"] or \
        r["euclidean"]["checked"]


def test_write_instance_round_trip_through_check(model_dir, tmp_path, capsys):
    inst = tmp_path / "inst.json"
    code, out, _ = run(capsys, "audit", model_dir / "bin", "--json", "--write-instance", inst)
    r = json.loads(out)
    code2, out2, _ = run(capsys, "check", inst, "--question", "in-chiral-domain", "--json")
    c = json.loads(out2)
    assert code == 0 and code2 == 0 and c["checked"]
    # every point is seen by every camera in this model: the verdicts coincide
    outside = [k + 1 for k, inside in enumerate(c["answer"]) if not inside]
    assert outside == r["points_outside_chiral_domain"] == [3, 4]


@pytest.mark.parametrize("argv,needle", [
    (["audit", "/nonexistent/model"], "/nonexistent/model: no such file or directory"),
    (["audit", "{bin}", "--format", "bundler"], "no Bundler file"),
    (["audit", "{bin}", "--format", "nvm"], "expected one .nvm file in the directory, found 0"),
    (["audit", "{bin}", "--limit", "-1"], "--limit must be >= 0"),
    (["audit", "{bin}", "--write-instance", "/nonexistent/dir/x.json"], "directory '/nonexistent/dir' does not exist"),
])
def test_bad_input_is_one_line_exit_2(model_dir, capsys, argv, needle):
    argv = [a.format(bin=model_dir / "bin") for a in argv]
    code, out, err = run(capsys, *argv)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1, err


def test_hostile_file_is_one_line_exit_2_with_json(model_dir, tmp_path, capsys):
    d = tmp_path / "broken"
    shutil.copytree(model_dir / "bin", d)
    data = (d / "images.bin").read_bytes()
    (d / "images.bin").write_bytes(data[:100])
    code, out, err = run(capsys, "audit", d, "--json")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "images.bin: byte 0" in err and "truncated" in err
    assert "images.bin" in json.loads(out)["error"]
    (d / "images.bin").write_bytes(data)
    t = tmp_path / "txt"
    shutil.copytree(model_dir / "txt", t)
    (t / "points3D.txt").write_text((t / "points3D.txt").read_text().replace("5 0.25 0.5 1", "5 0.25 NaN 1"))
    code, out, err = run(capsys, "audit", t)
    assert code == 2 and "points3D.txt:7: nan is not a finite number" in err


def test_the_readme_worked_example_is_what_the_example_writes_and_audit_prints(tmp_path, capsys):
    """examples/audit_example.py writes the committed examples/audit_model/ byte for byte, and the README block is
    the audit's output on it (the model path and the seconds line aside)."""
    import importlib.util
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    spec = importlib.util.spec_from_file_location("audit_example", root / "examples" / "audit_example.py")
    ex = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ex)
    ex.write(tmp_path / "audit_model")
    for f in ("cameras.txt", "images.txt", "points3D.txt"):
        assert (tmp_path / "audit_model" / f).read_bytes() == (root / "examples" / "audit_model" / f).read_bytes()
    code, out, _ = run(capsys, "audit", tmp_path / "audit_model", "--projective")
    readme = (root / "README.md").read_text()
    block = re.search(r"```\n\$ exactchiral audit examples/audit_model --projective\n(.*?)```", readme, re.S).group(1)
    got = [ln.replace(str(tmp_path / "audit_model"), "examples/audit_model") for ln in out.splitlines()
           if not ln.startswith("seconds:")]
    assert code == 0 and got == block.rstrip("\n").splitlines()
