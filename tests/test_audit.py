"""exactchiral.audit and the cheiral question on observed pairs (issue 20 items 3-4): exact signs on points on and
one ulp from a principal plane in every format, a non-unit quaternion, a point behind one camera only, the float
comparison, per-point chiral domains, models that can and cannot be made chiral (each answer re-checked, and the
checkers shown to reject wrong certificates), rigs and panoramas, and the round trip to `exactchiral check`."""

from __future__ import annotations

from fractions import Fraction as Fr

import numpy as np
import pytest

from _sfm_models import (EXAMPLE_3_POINTS, EXAMPLE_3_POSES, as_bundler, as_nvm, exact_model, expected_sign,
                         mirrored, plane_scene)
from exactchiral.audit import audit, instance_of
from exactchiral.chirality import observed as ob
from exactchiral.sfm import read_model, write_bundler, write_colmap_binary, write_colmap_text, write_nvm


def write_all(tmp_path, poses, points, tracks):
    """The model in the four formats (text files with the exact decimals)."""
    m = exact_model("colmap", poses, points, tracks)
    write_colmap_text(tmp_path / "txt", m, exact=(poses, points))
    write_colmap_binary(tmp_path / "bin", m)
    bp = [as_bundler(p) for p in poses]
    write_bundler(tmp_path / "bundler" / "bundle.out", exact_model("bundler", bp, points, tracks), exact=(bp, points))
    npz = [as_nvm(p) for p in poses]
    write_nvm(tmp_path / "model.nvm", exact_model("nvm", npz, points, tracks), exact=(npz, points))
    return {"txt": tmp_path / "txt", "bin": tmp_path / "bin", "bundler": tmp_path / "bundler",
            "nvm": tmp_path / "model.nvm"}


@pytest.fixture(scope="module")
def plane_models(tmp_path_factory):
    poses, points, tracks, expected = plane_scene()
    return write_all(tmp_path_factory.mktemp("plane"), poses, points, tracks), expected


@pytest.mark.parametrize("kind", ["txt", "bin", "bundler", "nvm"])
def test_exact_signs_on_and_one_ulp_from_a_principal_plane(plane_models, kind):
    paths, expected = plane_models
    model = read_model(paths[kind])
    r = audit(model)
    pid = {int(v): k for k, v in enumerate(model.point_ids)}
    signs = {}
    for p, i in r["behind"]:
        signs[(pid[p], i)] = -1
    for p, i in r["on_principal_plane"]:
        signs[(pid[p], i)] = 0
    img = {int(v): k for k, v in enumerate(model.image_ids)}
    got = {(k, img[i]): s for (k, i), s in signs.items()}
    assert got == {key: s for key, s in expected.items() if s != 1}
    assert r["in_front"] == 15 - len(got) and r["chiral"] is False
    assert r["per_image"][str(int(model.image_ids[0]))] == {"in_front": 3, "behind": 1, "on_plane": 1}
    assert r["per_image"][str(int(model.image_ids[2]))] == {"in_front": 4, "behind": 1, "on_plane": 0}
    assert r["points_outside_chiral_domain"] == [int(model.point_ids[2]), int(model.point_ids[3])]
    assert r["points_on_boundary"] == [int(model.point_ids[0])] and r["boundary_checked"]
    # the float comparison counts exactly the float signs that differ from the exact ones
    fl = model.float_front_signs()
    ex = np.array([expected.get((int(k), int(i)), 1) for k, i in zip(model.obs_point, model.obs_image)])
    assert r["float_wrong"] == int((fl != ex).sum()) >= 1        # the on-plane point at least


def test_text_signs_use_the_decimals_binary_the_doubles(plane_models):
    """Stage accounting: the hard binary signs are settled by error-free transformations in floating point, the
    hard text signs (decimals are not doubles) by exact rationals; both agree with an independent exact
    evaluation of the file's own numbers."""
    paths, _ = plane_models
    poses, points, tracks, _ = plane_scene()
    for kind, stage in (("bin", "error_free"), ("txt", "exact_rational")):
        model = read_model(paths[kind])
        r = audit(model)
        assert r["signs_by_stage"][stage] >= 3
        for t in range(model.N):
            i, k = int(model.obs_image[t]), int(model.obs_point[t])
            want = expected_sign(model.exact_pose(i), model.exact_point(k)[:3])
            is_behind = [int(model.point_ids[k]), int(model.image_ids[i])] in r["behind"]
            on_plane = [int(model.point_ids[k]), int(model.image_ids[i])] in r["on_principal_plane"]
            assert (want == -1) == is_behind and (want == 0) == on_plane


def test_a_non_unit_quaternion_is_the_rotation_of_its_normalisation():
    """q, 3q and -q/7 give the same signs, exactly; the float evaluation normalises first."""
    poses, points, tracks, expected = plane_scene()
    rs = []
    for f in (1, 3, Fr(-1, 7)):
        ps = [[Fr(v) * f for v in p[:4]] + list(p[4:]) for p in poses]
        r = audit(exact_model("colmap", ps, points, tracks))
        rs.append((r["behind"], r["on_principal_plane"]))
    assert rs[0] == rs[1] == rs[2]


def test_a_point_behind_one_camera_only(plane_models):
    paths, _ = plane_models
    model = read_model(paths["bin"])
    r = audit(model)
    assert [p for p, i in r["behind"] if p == 4] == [4] and [i for p, i in r["behind"] if p == 4] == [3]
    assert r["mirrored_images"] == []


# --- can it be made chiral? -------------------------------------------------------------------------------------

def _answer(model):
    return audit(model, projective=True, certificates=True)


def test_a_twisted_pair_can_be_made_chiral_projectively_and_euclideanly():
    """Two cameras on the z axis (centres z = 0 and z = 4), points between the first camera and the bisector plane
    z = 2: in front of camera 1, behind camera 2 — the classical twisted pair.  A homography fixes it, and so does
    the twisted-pair choice of seed 000 (59) (the bisector plane goes to infinity)."""
    poses = [[1, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, -4]]
    pts = [[0, 0, 1], [1, 0, Fr(3, 2)], [0, 1, Fr(1, 2)], [1, 1, Fr(3, 2)], [-1, 2, 1]]
    m = exact_model("colmap", poses, pts, [[0, 1]] * 5)
    r = _answer(m)
    assert not r["chiral"] and r["behind_count"] == 5
    p = r["projective"]
    assert p["possible"] is True and p["checked"] is True
    assert p["H"] != [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    e = r["euclidean"]
    assert e["possible"] is True and e["checked"] is True and e["choice"] in ("H_3", "H_4")


def test_a_mirrored_model_is_fixed_by_the_reflection():
    poses, points, _, _ = plane_scene()
    mp, mx = mirrored(poses[1:], [points[4], [1, 1, 1]])       # in front of cameras 2, 3 before mirroring
    m = exact_model("colmap", mp, mx, [[0, 1], [0, 1]])
    r = _answer(m)
    assert r["behind_count"] == 4 and sorted(r["mirrored_images"]) == [1, 2]
    assert r["projective"]["possible"] and r["projective"]["checked"]
    assert r["euclidean"]["possible"] and r["euclidean"]["choice"] == "H_2" and r["euclidean"]["checked"]


def test_an_odd_cycle_certificate():
    """Camera 1 sees points 1, 2 in front; camera 2 sees point 1 in front and point 2 behind: the cycle
    c1 p1 c2 p2 c1 has sign product -1, so no homography works."""
    poses = [[1, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, -4]]
    pts = [[0, 0, 5], [0, 0, 1]]
    m = exact_model("colmap", poses, pts, [[0, 1], [0, 1]])
    r = _answer(m)
    c = r["projective"]["certificate"]
    assert r["projective"]["possible"] is False and r["projective"]["checked"] and c["kind"] == "odd_cycle"
    cams = [m.camera_matrix(i) for i in range(2)]
    qs = [m.exact_point(k) for k in range(2)]
    assert ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, c)
    bad = dict(c, pairs=c["pairs"][:-1])                         # not closed
    assert not ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, bad)
    ok_model = exact_model("colmap", poses, [[0, 0, 5], [0, 0, 6]], [[0, 1], [0, 1]])
    cams2 = [ok_model.camera_matrix(i) for i in range(2)]
    qs2 = [ok_model.exact_point(k) for k in range(2)]
    assert not ob.check_observed_no(cams2, qs2, ok_model.obs_image, ok_model.obs_point, c)   # product +1 there


def test_a_signed_model_that_cannot_be_made_chiral_gordan_certificates():
    """Seed 000 Example 3 (A_2 corrected, ERRATA E2) as an SfM model: consistent signs, no homography."""
    m = exact_model("colmap", EXAMPLE_3_POSES, EXAMPLE_3_POINTS, [[0, 1, 2], [0, 1, 2]])
    r = _answer(m)
    p = r["projective"]
    assert p["possible"] is False and p["checked"] and p["certificate_kind"] == "gordan"
    cams = [m.camera_matrix(i) for i in range(3)]
    qs = [m.exact_point(k) for k in range(2)]
    cert = ob.observed_cheirality(cams, qs, m.obs_image, m.obs_point).certificate
    assert ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, cert)

    def tamper(f):
        import copy
        c = copy.deepcopy(cert)
        f(c)
        return ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, c)

    assert not tamper(lambda c: c["systems"][0].update(gordan=[[k, 0] for k, _ in c["systems"][0]["gordan"]]))
    assert not tamper(lambda c: c["systems"][0]["gordan"][0].__setitem__(1, -c["systems"][0]["gordan"][0][1]))
    assert not tamper(lambda c: c["systems"].pop())                         # delta = -1 not covered
    assert not tamper(lambda c: c["labels"]["points"].__setitem__(0, -c["labels"]["points"][0]))
    assert not tamper(lambda c: c["systems"][1]["gordan"].pop())            # no longer sums to zero
    assert r["euclidean"]["possible"] is False and r["euclidean"]["checked"]


def test_a_point_on_a_principal_plane_is_a_certificate_by_itself(plane_models):
    paths, _ = plane_models
    m = read_model(paths["bin"])
    r = _answer(m)
    c = r["projective"]["certificate"]
    assert c == {"kind": "principal_plane", "pair": [0, 0]} and r["projective"]["checked"]
    cams = [m.camera_matrix(i) for i in range(m.m)]
    qs = [m.exact_point(k) for k in range(m.n)]
    assert not ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, {"kind": "principal_plane", "pair": [0, 1]})


def test_the_yes_checker_rejects_wrong_homographies():
    poses = [[1, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, -4]]
    pts = [[0, 0, 1], [1, 0, Fr(3, 2)], [0, 1, Fr(1, 2)]]
    m = exact_model("colmap", poses, pts, [[0, 1]] * 3)
    cams = [m.camera_matrix(i) for i in range(2)]
    qs = [m.exact_point(k) for k in range(3)]
    a = ob.observed_cheirality(cams, qs, m.obs_image, m.obs_point)
    assert a.possible and ob.check_observed_yes(cams, qs, m.obs_image, m.obs_point, a.H)
    I = [[Fr(int(r == c)) for c in range(4)] for r in range(4)]
    assert not ob.check_observed_yes(cams, qs, m.obs_image, m.obs_point, I)
    neg = [row[:] for row in a.H]
    neg[3] = [-v for v in neg[3]]                                # h -> -h flips delta and every h^T q
    assert not ob.check_observed_yes(cams, qs, m.obs_image, m.obs_point, neg)
    sing = [row[:] for row in a.H]
    sing[0] = sing[1][:]
    assert not ob.check_observed_yes(cams, qs, m.obs_image, m.obs_point, sing)


# --- rigs and panoramas -----------------------------------------------------------------------------------------

def test_a_rig_with_coincident_centres():
    """Three cameras at the origin (a panorama rig), turned about x and y; no Arrangement is needed."""
    poses = [[1, 0, 0, 0, 0, 0, 0], [1, 1, 0, 0, 0, 0, 0], [1, 0, 1, 0, 0, 0, 0]]   # z_cam = Z, Y, -X
    pts = [[0, 0, 5], [0, 5, 1], [-5, 0, 1], [-1, 1, 5]]
    m = exact_model("colmap", poses, pts, [[0], [1], [2], [0, 1, 2]])
    r = _answer(m)
    assert r["chiral"] and r["behind_count"] == 0
    assert r["projective"]["possible"] and r["euclidean"]["possible"] and r["euclidean"]["checked"]
    back = exact_model("colmap", poses, [[-v for v in p] for p in pts], [[0], [1], [2], [0, 1, 2]])
    rb = _answer(back)                                           # every point behind: a panorama mirrored
    assert rb["behind_count"] == 6 and rb["euclidean"]["possible"] and rb["euclidean"]["checked"]
    assert rb["euclidean"]["choice"] == "panorama"
    mixed = exact_model("colmap", poses, [[0, 0, 5], [0, 5, 1], [-5, 0, 1], [1, 1, 5]], [[0], [1], [2], [0, 1, 2]])
    rm = _answer(mixed)                                          # point 4: in front of 2 cameras, behind camera 3
    assert rm["euclidean"]["possible"] is False and rm["euclidean"]["certificate_kind"] == "panorama_point"
    assert rm["euclidean"]["checked"] and rm["projective"]["checked"]


# --- the round trip to `exactchiral check` ----------------------------------------------------------------------

def test_round_trip_colmap_audit_instance_check(tmp_path):
    """COLMAP -> audit -> instance file -> check: with every point seen by every camera, the audit's per-point
    verdicts are `in-chiral-domain`'s and its projective verdict is `chiral-reconstruction`'s."""
    import json

    from exactchiral.check import ask
    from exactchiral.io import parse_instance

    poses, points, _, _ = plane_scene()
    pts = [points[3], points[4], [2, -1, 3], [0, 0, 20]]
    m = exact_model("colmap", poses, pts, [[0, 1, 2]] * len(pts))
    write_colmap_binary(tmp_path / "m", m)
    model = read_model(tmp_path / "m")
    r = audit(model, projective=True)
    inst = parse_instance(json.dumps(instance_of(model)))
    dom = ask(inst, "in-chiral-domain")
    assert dom["checked"]
    outside = [int(model.point_ids[k]) for k, inside in enumerate(dom["answer"]) if not inside]
    assert outside == r["points_outside_chiral_domain"] and outside
    rec = ask(inst, "chiral-reconstruction")
    assert rec["checked"] and rec["answer"] == r["projective"]["possible"]


def test_several_components_flip_patterns_and_the_bound():
    """Two disjoint copies of Example 3: the observation graph has 2 components, so 2 flip patterns per delta; every
    one is infeasible (a complete "no", re-checked with the components' connectivity); with the bound set to one
    pattern the answer is "undecided", and said so."""
    m = exact_model("colmap", EXAMPLE_3_POSES * 2, EXAMPLE_3_POINTS * 2, [[0, 1, 2], [0, 1, 2], [3, 4, 5], [3, 4, 5]])
    cams = [m.camera_matrix(i) for i in range(m.m)]
    qs = [m.exact_point(k) for k in range(m.n)]
    a = ob.observed_cheirality(cams, qs, m.obs_image, m.obs_point)
    assert a.possible is False and a.components == 2 and a.patterns_tried == 4
    assert ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, a.certificate)
    # claim one component (the flips then have one entry): everything else checks, but the part is not connected
    merged = dict(a.certificate, systems=[dict(c, flips=[1]) for c in a.certificate["systems"] if c["flips"] == [1, 1]])
    merged["labels"] = dict(a.certificate["labels"], components={
        "cameras": {i: 0 for i in a.certificate["labels"]["cameras"]},
        "points": {k: 0 for k in a.certificate["labels"]["points"]}})
    assert not ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, merged)
    connected = dict(merged, labels=dict(merged["labels"], components=a.certificate["labels"]["components"]))
    assert not ob.check_observed_no(cams, qs, m.obs_image, m.obs_point, connected)  # and 2 parts need 2 flips
    u = ob.observed_cheirality(cams, qs, m.obs_image, m.obs_point, max_patterns=1)
    assert u.possible is None and "2 components" in u.reason
