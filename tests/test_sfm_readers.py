"""The SfM readers (issue 20 item 2): exact values as written, the three formats' conventions, pycolmap reading the
same cameras and points, and hostile files refused with the file and the line (text) or byte offset (binary)."""

from __future__ import annotations

import shutil
import struct
from fractions import Fraction as Fr

import numpy as np
import pytest

from _sfm_models import as_bundler, as_nvm, exact_model, plane_scene
from exactchiral.optional import optional_module
from exactchiral.sfm import (ModelError, guess_format, read_model, write_bundler, write_colmap_binary,
                             write_colmap_text, write_nvm)


def colmap_model():
    poses, points, tracks, _ = plane_scene()
    return exact_model("colmap", poses, points, tracks), poses, points


@pytest.fixture
def models(tmp_path):
    """The plane scene written as COLMAP text and binary, Bundler and NVM."""
    m, poses, points = colmap_model()
    out = {}
    write_colmap_text(tmp_path / "txt", m, exact=(poses, points))
    write_colmap_binary(tmp_path / "bin", m)
    bposes = [as_bundler(p) for p in poses]
    write_bundler(tmp_path / "b" / "bundle.out", exact_model("bundler", bposes, points, plane_scene()[2]),
                  exact=(bposes, points))
    nposes = [as_nvm(p) for p in poses]
    write_nvm(tmp_path / "m.nvm", exact_model("nvm", nposes, points, plane_scene()[2]), exact=(nposes, points))
    out.update(txt=tmp_path / "txt", bin=tmp_path / "bin", bundler=tmp_path / "b", nvm=tmp_path / "m.nvm")
    return out, poses, points


def test_formats_are_guessed(models):
    paths, _, _ = models
    assert [guess_format(paths[k]) for k in ("txt", "bin", "bundler", "nvm")] == ["colmap"] * 2 + ["bundler", "nvm"]


def test_text_reads_the_decimals_as_written_binary_the_doubles(models):
    paths, poses, points = models
    t, b = read_model(paths["txt"]), read_model(paths["bin"])
    assert t.format == "colmap-text" and b.format == "colmap-binary"
    for k in range(len(points)):
        assert list(t.exact_point(k)[:3]) == [Fr(v) for v in points[k]] or k in (1, 2)
        assert list(b.exact_point(k)[:3]) == [Fr(float(Fr(v))) for v in points[k]]
    # the decimal written for 3 + 2^-51 is shorter than the double: text keeps the decimal, exactly
    y_text = t.exact_point(1)[1]
    assert y_text == Fr("3.0000000000000004") != Fr(3.0000000000000004)
    assert b.exact_point(1)[1] == Fr(3.0000000000000004)
    for i in range(3):
        assert t.exact_pose(i) == [Fr(v) for v in poses[i]] == b.exact_pose(i)


def test_the_three_conventions_give_the_same_depth_forms(models):
    """COLMAP (q, t), Bundler (R, t, looking down -z) and NVM (q, centre C) of the same cameras: depth forms that are
    positive multiples of each other, exactly."""
    paths, _, _ = models
    ms = {k: read_model(paths[k]) for k in ("txt", "bundler", "nvm")}
    for i in range(3):
        ref = ms["txt"].depth_form(i)
        for k in ("bundler", "nvm"):
            f = ms[k].depth_form(i)
            ratio = {a / b for a, b in zip(f, ref) if b != 0}
            assert len(ratio) == 1 and next(iter(ratio)) > 0 and all((a == 0) == (b == 0) for a, b in zip(f, ref))
        assert all(m.det_G(i) > 0 for m in ms.values())


def test_bundler_looks_down_minus_z(tmp_path):
    """R = I, t = 0 in Bundler: a point at z = -5 is in front, one at z = +5 behind."""
    m = exact_model("bundler", [[1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]], [[0, 0, -5], [0, 0, 5]], [[0], [0]])
    write_bundler(tmp_path / "bundle.out", m)
    r = read_model(tmp_path / "bundle.out")
    l = r.depth_form(0)
    assert sum(a * b for a, b in zip(l, (0, 0, -5, 1))) > 0 > sum(a * b for a, b in zip(l, (0, 0, 5, 1)))
    assert r.float_front_signs().tolist() == [1, -1]


def test_nvm_stores_the_centre(tmp_path):
    """NVM q = 1, C = (0, 0, -10): x_cam = X - C, so z = -9 is in front (z_cam = 1) and z = -11 behind."""
    m = exact_model("nvm", [[1, 0, 0, 0, 0, 0, -10]], [[0, 0, -9], [0, 0, -11]], [[0], [0]])
    write_nvm(tmp_path / "a.nvm", m)
    r = read_model(tmp_path / "a.nvm")
    assert r.float_front_signs().tolist() == [1, -1]
    assert r.camera(0)[1] == [0, 0, 10]


def test_bundler_list_file_and_unreconstructed_cameras(tmp_path):
    text = ("# Bundle file v0.3\n3 1\n"
            "500 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n"
            "0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n"
            "500 0 0\n1 0 0\n0 -1 0\n0 0 -1\n0 0 0\n"
            "0 0 -4\n255 0 0\n2 0 7 1.5 2.5 2 9 0 0\n")
    (tmp_path / "bundle").mkdir()
    (tmp_path / "bundle" / "bundle.out").write_text(text)
    (tmp_path / "list.txt").write_text("a.jpg 0 500\nb.jpg\nc.jpg\n")
    r = read_model(tmp_path)
    assert r.image_ids.tolist() == [0, 2] and r.image_names == ["a.jpg", "c.jpg"]
    assert r.obs_image.tolist() == [0, 1] and r.float_front_signs().tolist() == [1, -1]
    assert any("not reconstructed" in n for n in r.notes)


@pytest.mark.skipif(optional_module("pycolmap") is None, reason="pycolmap not installed (extra 'colmap')")
@pytest.mark.parametrize("kind", ["txt", "bin"])
def test_pycolmap_reads_the_same_cameras_and_points(models, kind):
    pycolmap = optional_module("pycolmap")
    paths, _, _ = models
    mine = read_model(paths[kind])
    rec = pycolmap.Reconstruction(str(paths[kind]))
    assert rec.num_reg_images() == mine.m and rec.num_points3D() == mine.n
    for i, iid in enumerate(mine.image_ids.tolist()):
        pose = rec.image(iid).cam_from_world()
        qw, qx, qy, qz = mine.pose_params[i, :4]
        assert np.array_equal(pose.rotation.quat, [qx, qy, qz, qw])         # pycolmap stores x, y, z, w
        assert np.array_equal(pose.translation, mine.pose_params[i, 4:7])
        if qw * qw + qx * qx + qy * qy + qz * qz == 1:                         # pycolmap does not normalise q
            R = np.array([[float(v) for v in row] for row in mine.rotation(i)[0]])
            assert np.allclose(pose.rotation.matrix(), R, rtol=0, atol=1e-15)
    for k, pid in enumerate(mine.point_ids.tolist()):
        p = rec.point3D(pid)
        assert np.array_equal(p.xyz, mine.xyz[k])
        theirs = sorted(e.image_id for e in p.track.elements)
        assert theirs == sorted(mine.image_ids[mine.obs_image[mine.obs_point == k]].tolist())


@pytest.mark.skipif(optional_module("pycolmap") is None, reason="pycolmap not installed (extra 'colmap')")
def test_we_read_what_pycolmap_writes(tmp_path):
    pycolmap = optional_module("pycolmap")
    opt = pycolmap.SyntheticDatasetOptions()
    opt.num_rigs, opt.num_cameras_per_rig, opt.num_frames_per_rig, opt.num_points3D = 1, 1, 4, 30
    rec = pycolmap.synthesize_dataset(opt)
    for kind in ("txt", "bin"):
        d = tmp_path / kind
        d.mkdir()
        (rec.write_text if kind == "txt" else rec.write_binary)(str(d))
        m = read_model(d)
        assert m.m == rec.num_reg_images() and m.n == rec.num_points3D() and m.N == rec.compute_num_observations()
        for k, pid in enumerate(m.point_ids.tolist()):
            assert np.array_equal(rec.point3D(pid).xyz, m.xyz[k]) if kind == "bin" else \
                np.allclose(rec.point3D(pid).xyz, m.xyz[k], rtol=0, atol=1e-15)


# --- hostile files ----------------------------------------------------------------------------------------------

def _expect(path, match):
    with pytest.raises(ModelError, match=match):
        read_model(path)


def test_truncated_binary_files_name_the_byte(models, tmp_path):
    paths, _, _ = models
    for name in ("images.bin", "points3D.bin", "cameras.bin"):
        for cut in (5, 40, -3):
            d = tmp_path / f"cut_{name}_{cut}"
            shutil.copytree(paths["bin"], d)
            data = (d / name).read_bytes()
            (d / name).write_bytes(data[:cut] if cut > 0 else data[:cut])
            with pytest.raises(ModelError) as e:
                read_model(d)
            msg = str(e.value)
            assert name in msg and ("byte" in msg or "truncated" in msg), msg


def test_binary_wrong_counts_and_trailing_bytes(models, tmp_path):
    paths, _, _ = models
    d = tmp_path / "count"
    shutil.copytree(paths["bin"], d)
    data = bytearray((d / "points3D.bin").read_bytes())
    data[0:8] = struct.pack("<Q", 4)              # one point fewer than written: bytes left over
    (d / "points3D.bin").write_bytes(bytes(data))
    _expect(d, r"points3D.bin: .*unexpected bytes after the last record")
    data[0:8] = struct.pack("<Q", 10 ** 12)        # an absurd count
    (d / "points3D.bin").write_bytes(bytes(data))
    _expect(d, r"points3D.bin: byte 0: the number of points = 1000000000000")


def test_binary_nan_and_missing_ids(models, tmp_path):
    paths, _, _ = models
    d = tmp_path / "nan"
    shutil.copytree(paths["bin"], d)
    data = bytearray((d / "points3D.bin").read_bytes())
    data[8 + 8:8 + 16] = struct.pack("<d", float("nan"))   # X of the first point
    (d / "points3D.bin").write_bytes(bytes(data))
    _expect(d, r"points3D.bin: byte 8 \(point record 1 of 5\): X Y Z has a NaN")
    d = tmp_path / "ids"
    shutil.copytree(paths["bin"], d)
    data = bytearray((d / "points3D.bin").read_bytes())
    data[8 + 51:8 + 55] = struct.pack("<i", 99)            # first track element: image 99
    (d / "points3D.bin").write_bytes(bytes(data))
    _expect(d, r"point record 1 of 5\): point 1 is observed by image 99, which the images file does not have")


def _edit(path, old, new):
    t = path.read_text()
    assert old in t
    path.write_text(t.replace(old, new, 1))


def test_text_errors_name_the_line(models, tmp_path):
    paths, _, _ = models
    cases = [("points3D.txt", "5 0.25 0.5 1", "5 nan 0.5 1", r"points3D.txt:7: nan is not a finite number"),
             ("points3D.txt", "5 0.25 0.5 1", "5 0.25 abc 1", r"points3D.txt:7: 'abc' is not a number"),
             ("points3D.txt", "4 1 2 30 128 128 128 0 1 3", "4 1 2 30 128 128 128 0 7 3",
              r"points3D.txt:6: point 4 is observed by image 7, which the images file does not have"),
             ("points3D.txt", "4 1 2 30 128 128 128 0 1 3", "4 1 2 30 128 128 128 0 1 9",
              r"points3D.txt:6: point 4 is observed as point2D 9 of image 1, which has 5 points2D"),
             ("points3D.txt", "4 1 2 30 128 128 128 0 1 3 2 3", "4 1 2 30 128 128 128 0 1 3 2",
              r"points3D.txt:6: a point line has"),
             ("images.txt", " 1 im0.jpg", " 7 im0.jpg", r"images.txt:4: image 1 uses camera 7"),
             ("images.txt", "2 1 0 0 0 0 0 10", "2 1 0 0 0 0 0 1e999", r"images.txt:6: a pose number is beyond"),
             ("cameras.txt", "SIMPLE_PINHOLE 1000 1000 1000 500 500", "SIMPLE_PINHOLE 1000 1000 1000 500",
              r"cameras.txt:3: camera model SIMPLE_PINHOLE has 3 parameters, got 2")]
    for k, (f, old, new, match) in enumerate(cases):
        d = tmp_path / f"t{k}"
        shutil.copytree(paths["txt"], d)
        _edit(d / f, old, new)
        _expect(d, match)


def test_zero_quaternion_and_track_disagreement(models, tmp_path):
    paths, _, _ = models
    d = tmp_path / "q0"
    shutil.copytree(paths["txt"], d)
    _edit(d / "images.txt", "1 2 1 0 0 0 0 0", "1 0 0 0 0 0 0 0")
    _expect(d, r"images.txt:4: image 1 has the zero quaternion")
    d = tmp_path / "p2d"
    shutil.copytree(paths["txt"], d)
    _edit(d / "images.txt", "0 0 1 0 0 2", "0 0 2 0 0 1")
    _expect(d, r"lists point2D 0 of image 1, but the images file gives that point2D to point 2")


def test_bundler_and_nvm_wrong_counts(models, tmp_path):
    paths, _, _ = models
    b = (paths["bundler"] / "bundle.out").read_text().splitlines()
    (tmp_path / "short.out").write_text("\n".join(b[:-2]) + "\n")
    _expect(tmp_path / "short.out", r"short.out: 3 cameras and 5 points need 30 lines after the header, the file "
                                    r"has 28")
    bad = list(b)
    bad[-1] = "3 0 0 0 0 1 1 0 0"                  # 3 views announced, 2 given
    (tmp_path / "views.out").write_text("\n".join(bad) + "\n")
    _expect(tmp_path / "views.out", r"views.out:32: the view list of point 4")
    bad[-1] = "1 5 0 0 0"                           # camera 5 of 3
    (tmp_path / "cam.out").write_text("\n".join(bad) + "\n")
    _expect(tmp_path / "cam.out", r"cam.out:32: point 4 is seen by camera 5, which is not a camera index")
    n = paths["nvm"].read_text().splitlines()
    n[2] = "4"
    (tmp_path / "c.nvm").write_text("\n".join(n) + "\n")
    _expect(tmp_path / "c.nvm", r"c.nvm:8: expected the number of 3D points|c.nvm:7: a camera line")
    n = paths["nvm"].read_text().splitlines()
    assert n[-3].endswith(" 2 2 0 0")
    n[-3] = n[-3][:-len(" 2 2 0 0")] + " 9 2 0 0"
    (tmp_path / "i.nvm").write_text("\n".join(n) + "\n")
    _expect(tmp_path / "i.nvm", r"i.nvm:\d+: point 4 is measured in image 9,")
    (tmp_path / "r9t.nvm").write_text("NVM_V3_R9T\n0\n0\n")
    _expect(tmp_path / "r9t.nvm", r"NVM_V3_R9T is not supported")
