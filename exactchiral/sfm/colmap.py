"""COLMAP sparse models, text (``cameras.txt``, ``images.txt``, ``points3D.txt``) and binary (``*.bin``).

Layout (COLMAP's "Output Format" page; ``src/colmap/scene/reconstruction_io``; checked here against pycolmap,
which reads what these functions write): little-endian binary; ``cameras.bin``: uint64 count, then per camera
int32 CAMERA_ID, int32 MODEL_ID, uint64 WIDTH, uint64 HEIGHT, float64 PARAMS[model's count]; ``images.bin``:
uint64 count, per image int32 IMAGE_ID, float64 QW QX QY QZ, float64 TX TY TZ, int32 CAMERA_ID, the NAME as
bytes ending in a zero byte, uint64 count of POINTS2D, then per point2D float64 X, float64 Y, int64 POINT3D_ID
(-1: none); ``points3D.bin``: uint64 count, per point uint64 POINT3D_ID, float64 X Y Z, uint8 R G B, float64
ERROR, uint64 track length, per track element int32 IMAGE_ID, int32 POINT2D_IDX.  The text files hold the same
fields, one line per camera / point, two lines per image (the POINTS2D line may be empty); lines starting with
``#`` are comments.  COLMAP >= 3.12 adds ``rigs`` and ``frames`` files; every registered image's pose
(cam_from_world) is still written in ``images.*``, which is all the audit needs, so those files are not read.

The image pose is the world-to-camera quaternion (QW, QX, QY, QZ) and translation T: x_cam = R X + T (see
:mod:`.model`).  Readers are numpy-vectorised: binary ``images.bin`` loops once per image and ``points3D.bin``
once per point (the record lengths are sequential), never per observation; text files are tokenised in one
numpy call per file.  Hostile files get a :class:`~exactchiral.sfm.model.ModelError` naming the file and the
line (text) or the byte offset and record (binary): truncation, wrong counts, NaN, ids that do not exist, a
track that disagrees with the images' POINTS2D.
"""

from __future__ import annotations

import struct
from fractions import Fraction
from pathlib import Path

import numpy as np

from ._text import dec as _dec, exact_tokens, numeric_lines, read_file, runs
from .model import ModelError, SfMModel

__all__ = ["CAMERA_MODELS", "read_colmap", "read_colmap_text", "read_colmap_binary", "write_colmap_text",
           "write_colmap_binary", "colmap_files"]

#: model id -> (name, number of parameters); COLMAP's camera_models.h
CAMERA_MODELS = {0: ("SIMPLE_PINHOLE", 3), 1: ("PINHOLE", 4), 2: ("SIMPLE_RADIAL", 4), 3: ("RADIAL", 5),
                 4: ("OPENCV", 8), 5: ("OPENCV_FISHEYE", 8), 6: ("FULL_OPENCV", 12), 7: ("FOV", 5),
                 8: ("SIMPLE_RADIAL_FISHEYE", 4), 9: ("RADIAL_FISHEYE", 5), 10: ("THIN_PRISM_FISHEYE", 12),
                 11: ("RAD_TAN_THIN_PRISM_FISHEYE", 16), 12: ("SIMPLE_DIVISION", 4), 13: ("DIVISION", 5),
                 14: ("SIMPLE_FISHEYE", 3), 15: ("FISHEYE", 4), 16: ("EUCM", 6), 17: ("EQUIRECTANGULAR", 2)}
_BY_NAME = {name: (mid, k) for mid, (name, k) in CAMERA_MODELS.items()}
#: models whose first parameter is one focal length f (fx = fy = f), the others start with fx, fy
_ONE_FOCAL = {"SIMPLE_PINHOLE", "SIMPLE_RADIAL", "RADIAL", "SIMPLE_RADIAL_FISHEYE", "RADIAL_FISHEYE",
              "SIMPLE_DIVISION", "SIMPLE_FISHEYE"}
_NONPERSPECTIVE = {"EQUIRECTANGULAR"}
_POINT_HEAD = np.dtype([("id", "<u8"), ("xyz", "<f8", 3), ("rgb", "u1", 3), ("error", "<f8")])  # 43 bytes
_P2D = np.dtype([("xy", "<f8", 2), ("pid", "<i8")])                                                 # 24 bytes
_IMAGE_HEAD = struct.Struct("<i7di")                                                                # 64 bytes


def colmap_files(path) -> dict:
    """{"text": bool, "binary": bool} for a directory: which complete COLMAP file sets it holds."""
    p = Path(path)
    return {kind: all((p / f"{n}.{ext}").is_file() for n in ("cameras", "images", "points3D"))
            for kind, ext in (("text", "txt"), ("binary", "bin"))}


def read_colmap(path) -> SfMModel:
    """Read a COLMAP sparse model directory (binary when both kinds are present, as COLMAP does)."""
    have = colmap_files(path)
    if have["binary"]:
        return read_colmap_binary(path)
    if have["text"]:
        return read_colmap_text(path)
    raise ModelError(f"{path}: not a COLMAP model directory (needs cameras, images and points3D, .bin or .txt)")


# --- shared: camera intrinsics, ids, the model ----------------------------------------------------------------

def _intrinsics(model: str, params) -> tuple:
    if model in _NONPERSPECTIVE or len(params) < 3:
        return (np.nan,) * 4
    if model in _ONE_FOCAL:
        return (params[0], params[0], params[1], params[2])
    return (params[0], params[1], params[2], params[3])


def _index_of(ids: np.ndarray, wanted: np.ndarray):
    """(index of each wanted id in ids, mask of the wanted ids that exist); ids must be unique."""
    order = np.argsort(ids, kind="stable")
    pos = np.searchsorted(ids[order], wanted)
    pos = np.minimum(pos, len(ids) - 1) if len(ids) else np.zeros_like(pos)
    found = (ids[order][pos] == wanted) if len(ids) else np.zeros(len(wanted), dtype=bool)
    return order[pos], found


def _duplicate(ids: np.ndarray):
    if len(ids) < 2:
        return None
    s = np.sort(ids)
    d = np.flatnonzero(s[1:] == s[:-1])
    return int(s[d[0]]) if len(d) else None


def _assemble(fmt, source, image_ids, names, cam_of_image, cameras, poses_f, exact_pose, p2d_counts, p2d_pid,
              point_ids, xyz, exact_xyz, track_len, track, where_point, where_image, where_camera) -> SfMModel:
    """Check ids and cross references, build the model.  ``where_*(k)``: how an error names record k."""
    image_ids = np.asarray(image_ids, dtype=np.int64)
    point_ids = np.asarray(point_ids, dtype=np.int64)
    dup = _duplicate(image_ids)
    if dup is not None:
        raise ModelError(f"{where_image(int(np.flatnonzero(image_ids == dup)[1]))}: image id {dup} appears twice")
    dup = _duplicate(point_ids)
    if dup is not None:
        raise ModelError(f"{where_point(int(np.flatnonzero(point_ids == dup)[1]))}: point id {dup} appears twice")
    models, intr = [], []
    for i, cid in enumerate(cam_of_image):
        if cid not in cameras:
            raise ModelError(f"{where_image(i)}: image {int(image_ids[i])} uses camera {cid}, which the cameras "
                             f"file does not have")
        models.append(cameras[cid][0])
        intr.append(_intrinsics(*cameras[cid]))
    for i, q in enumerate(poses_f[:, :4]):
        if not np.any(q):
            raise ModelError(f"{where_image(i)}: image {int(image_ids[i])} has the zero quaternion (no rotation)")
    track_len = np.asarray(track_len, dtype=np.int64)
    obs_point = np.repeat(np.arange(len(point_ids)), track_len)
    obs_image, found = _index_of(image_ids, track[:, 0].astype(np.int64)) if len(track) else (
        np.zeros(0, dtype=np.int64), np.zeros(0, dtype=bool))
    if not found.all():
        t = int(np.argmin(found))
        raise ModelError(f"{where_point(int(obs_point[t]))}: point {int(point_ids[obs_point[t]])} is observed by "
                         f"image {int(track[t, 0])}, which the images file does not have")
    idx = track[:, 1].astype(np.int64)
    counts = np.asarray(p2d_counts, dtype=np.int64)
    bad = (idx < 0) | (idx >= counts[obs_image])
    if bad.any():
        t = int(np.argmax(bad))
        raise ModelError(f"{where_point(int(obs_point[t]))}: point {int(point_ids[obs_point[t]])} is observed as "
                         f"point2D {int(idx[t])} of image {int(track[t, 0])}, which has {int(counts[obs_image[t]])} "
                         "points2D")
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    flat = offsets[obs_image] + idx
    mismatch = p2d_pid[flat] != point_ids[obs_point]
    if mismatch.any():
        t = int(np.argmax(mismatch))
        raise ModelError(f"{where_point(int(obs_point[t]))}: point {int(point_ids[obs_point[t]])} lists point2D "
                         f"{int(idx[t])} of image {int(track[t, 0])}, but the images file gives that point2D to "
                         f"point {int(p2d_pid[flat[t]])}")
    claimed = np.flatnonzero(p2d_pid != -1)
    if len(claimed) != len(flat):
        seen = np.zeros(len(p2d_pid), dtype=bool)
        seen[flat] = True
        loose = claimed[~seen[claimed]]
        if len(loose):
            f = int(loose[0])
            i = int(np.searchsorted(offsets, f, side="right") - 1)
            raise ModelError(f"{where_image(i)}: point2D {f - int(offsets[i])} of image {int(image_ids[i])} refers "
                             f"to point {int(p2d_pid[f])}, whose track does not list it")
        raise ModelError(f"{source}: an image point2D appears in two tracks")
    notes = []
    if any(m in _NONPERSPECTIVE for m in models):
        notes.append("some cameras are not perspective (EQUIRECTANGULAR): 'in front' is still read as z_cam > 0")
    return SfMModel(fmt, str(source), "colmap", image_ids, names, poses_f, exact_pose, point_ids, xyz, exact_xyz,
                    obs_image.astype(np.int64), obs_point.astype(np.int64), np.array(intr, dtype=np.float64)
                    if intr else np.zeros((0, 4)), models, notes)


def _as_id(v: float, what: str, where: str, lo: int = 0, hi: int = 2 ** 53) -> int:
    if v != int(v) or not lo <= v < hi:
        raise ModelError(f"{where}: {what} {v!r} is not an integer id in [{lo}, {hi})")
    return int(v)


# --- text -----------------------------------------------------------------------------------------------------

def _content_lines(data: bytes):
    """(line number, line) of the non-empty, non-comment lines."""
    for k, raw in enumerate(data.split(b"\n"), start=1):
        s = raw.strip()
        if s and not s.startswith(b"#"):
            yield k, s


def _read_cameras_text(path) -> dict:
    cams = {}
    for ln, line in _content_lines(read_file(path)):
        tok = line.split()
        where = f"{path}:{ln}"
        if len(tok) < 4:
            raise ModelError(f"{where}: a camera line has CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]")
        try:
            cid, w, h = int(tok[0]), int(tok[2]), int(tok[3])
            params = [float(x) for x in tok[4:]]
        except ValueError:
            raise ModelError(f"{where}: CAMERA_ID, WIDTH, HEIGHT must be integers and PARAMS numbers") from None
        model = tok[1].decode("ascii", "replace")
        if model.isdigit() and int(model) in CAMERA_MODELS:
            model = CAMERA_MODELS[int(model)][0]
        if model not in _BY_NAME:
            raise ModelError(f"{where}: unknown camera model {model!r}")
        if len(params) != _BY_NAME[model][1]:
            raise ModelError(f"{where}: camera model {model} has {_BY_NAME[model][1]} parameters, got {len(params)}")
        if not all(np.isfinite(params)):
            raise ModelError(f"{where}: a camera parameter is not finite")
        if cid in cams:
            raise ModelError(f"{where}: camera id {cid} appears twice")
        cams[cid] = (model, params)
        del w, h
    return cams


def read_colmap_text(path) -> SfMModel:
    """Read ``cameras.txt``, ``images.txt``, ``points3D.txt`` of the directory ``path``."""
    d = Path(path)
    cameras = _read_cameras_text(d / "cameras.txt")
    ipath, ppath = d / "images.txt", d / "points3D.txt"
    lines = read_file(ipath).split(b"\n")
    heads, head_ln, p2d_lines, p2d_ln = [], [], [], []
    k = 0
    while k < len(lines):
        s = lines[k].strip()
        k += 1
        if not s or s.startswith(b"#"):
            continue
        heads.append(s)
        head_ln.append(k)
        if k < len(lines):
            p2d_lines.append(lines[k].strip())
            k += 1
        else:
            p2d_lines.append(b"")
        p2d_ln.append(k)
    image_ids, names, cam_of, poses = [], [], [], []
    for ln, s in zip(head_ln, heads):
        tok = s.split()
        where = f"{ipath}:{ln}"
        if len(tok) < 10:
            raise ModelError(f"{where}: an image line has IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME")
        try:
            image_ids.append(int(tok[0]))
            cam_of.append(int(tok[8]))
        except ValueError:
            raise ModelError(f"{where}: IMAGE_ID and CAMERA_ID must be integers") from None
        poses.append(exact_tokens(ipath, ln, s, range(1, 8)))
        names.append(b" ".join(tok[9:]).decode("utf-8", "replace"))
    try:
        poses_f = np.array([[float(x) for x in p] for p in poses], dtype=np.float64).reshape(-1, 7)
    except OverflowError:
        i = next(i for i, p in enumerate(poses) if any(abs(x) > 2 ** 1024 for x in p))
        raise ModelError(f"{ipath}:{head_ln[i]}: a pose number is beyond the double range") from None
    vals, counts, starts = numeric_lines(ipath, p2d_lines, p2d_ln)
    bad = counts % 3 != 0
    if bad.any():
        i = int(np.argmax(bad))
        raise ModelError(f"{ipath}:{p2d_ln[i]}: a POINTS2D line holds triples X Y POINT3D_ID, got {counts[i]} "
                         "numbers")
    p2d_pid = vals.reshape(-1, 3)[:, 2] if len(vals) else np.zeros(0)
    if len(p2d_pid) and (np.any(p2d_pid != np.round(p2d_pid)) or np.any(p2d_pid < -1)):
        f = int(np.argmax((p2d_pid != np.round(p2d_pid)) | (p2d_pid < -1)))
        i = int(np.searchsorted(np.cumsum(counts // 3), f, side="right"))
        raise ModelError(f"{ipath}:{p2d_ln[i]}: POINT3D_ID {p2d_pid[f]!r} is not -1 or an id")
    plines = list(_content_lines(read_file(ppath)))
    pln = [a for a, _ in plines]
    ptext = [b for _, b in plines]
    pv, pc, ps = numeric_lines(ppath, ptext, pln)
    bad = (pc < 8) | ((pc - 8) % 2 != 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise ModelError(f"{ppath}:{pln[i]}: a point line has POINT3D_ID X Y Z R G B ERROR and (IMAGE_ID "
                         f"POINT2D_IDX) pairs, got {pc[i]} numbers")
    ids_f = pv[ps] if len(ps) else np.zeros(0)
    if len(ids_f) and (np.any(ids_f != np.round(ids_f)) or np.any(ids_f < 0) or np.any(ids_f >= 2 ** 53)):
        i = int(np.argmax((ids_f != np.round(ids_f)) | (ids_f < 0) | (ids_f >= 2 ** 53)))
        raise ModelError(f"{ppath}:{pln[i]}: POINT3D_ID {ids_f[i]!r} is not an integer id")
    xyz = np.stack([pv[ps + 1], pv[ps + 2], pv[ps + 3]], axis=1) if len(ps) else np.zeros((0, 3))
    tl = (pc - 8) // 2
    pos = runs(ps + 8, 2 * tl)
    track = pv[pos].reshape(-1, 2) if len(pos) else np.zeros((0, 2))
    if len(track) and (np.any(track != np.round(track)) or np.any(track < 0) or np.any(track >= 2 ** 32)):
        t = int(np.argmax(np.any((track != np.round(track)) | (track < 0) | (track >= 2 ** 32), axis=1)))
        k = int(np.repeat(np.arange(len(tl)), tl)[t])
        raise ModelError(f"{ppath}:{pln[k]}: track element {track[t].tolist()} is not (IMAGE_ID, POINT2D_IDX)")

    def exact_xyz(k, _x=xyz):
        return exact_tokens(ppath, pln[k], ptext[k], range(1, 4), _x[k])

    return _assemble("colmap-text", d, image_ids, names, cam_of, cameras, poses_f, lambda i: poses[i],
                     counts // 3, p2d_pid.astype(np.int64), ids_f.astype(np.int64), xyz, exact_xyz, tl,
                     track.astype(np.int64), lambda k: f"{ppath}:{pln[k]}", lambda i: f"{ipath}:{head_ln[i]}",
                     None)


# --- binary ---------------------------------------------------------------------------------------------------

class _Reader:
    """Bounds-checked little-endian reads from one file's bytes, errors naming the byte offset and record."""

    def __init__(self, path, data: bytes):
        self.path, self.data, self.off = path, data, 0

    def need(self, n: int, what: str) -> None:
        if n < 0 or self.off + n > len(self.data):
            raise ModelError(f"{self.path}: truncated at byte {self.off}: {what} needs {n} bytes, "
                             f"{len(self.data) - self.off} left")

    def take(self, st: struct.Struct, what: str) -> tuple:
        self.need(st.size, what)
        v = st.unpack_from(self.data, self.off)
        self.off += st.size
        return v

    def count(self, what: str, per_item: int) -> int:
        (n,) = self.take(_U64, what)
        if n * per_item > len(self.data) - self.off:
            raise ModelError(f"{self.path}: byte {self.off - 8}: {what} = {n} records of at least {per_item} bytes, "
                             f"but only {len(self.data) - self.off} bytes follow (truncated file or wrong count)")
        return n

    def end(self) -> None:
        if self.off != len(self.data):
            raise ModelError(f"{self.path}: {len(self.data) - self.off} unexpected bytes after the last record "
                             f"(byte {self.off}): wrong count or not a COLMAP file")


_U64 = struct.Struct("<Q")
_CAM_HEAD = struct.Struct("<iiQQ")


def _read_cameras_binary(path) -> dict:
    r = _Reader(path, read_file(path))
    n = r.count("the number of cameras", 24)
    cams = {}
    for k in range(n):
        at = r.off
        cid, mid, w, h = r.take(_CAM_HEAD, f"camera record {k + 1} of {n}")
        if mid not in CAMERA_MODELS:
            raise ModelError(f"{path}: byte {at} (camera record {k + 1} of {n}): unknown camera model id {mid}")
        name, np_ = CAMERA_MODELS[mid]
        params = r.take(struct.Struct(f"<{np_}d"), f"the parameters of camera record {k + 1} of {n}")
        if not all(np.isfinite(params)):
            raise ModelError(f"{path}: byte {at} (camera record {k + 1} of {n}): a parameter is not finite")
        if cid in cams:
            raise ModelError(f"{path}: byte {at} (camera record {k + 1} of {n}): camera id {cid} appears twice")
        cams[cid] = (name, list(params))
        del w, h
    r.end()
    return cams


def read_colmap_binary(path) -> SfMModel:
    """Read ``cameras.bin``, ``images.bin``, ``points3D.bin`` of the directory ``path``."""
    d = Path(path)
    cameras = _read_cameras_binary(d / "cameras.bin")
    ipath, ppath = d / "images.bin", d / "points3D.bin"
    r = _Reader(ipath, read_file(ipath))
    m = r.count("the number of images", 64 + 1 + 8)
    image_ids, names, cam_of, poses, counts, blocks, at_image = [], [], [], [], [], [], []
    buf = r.data
    for k in range(m):
        at_image.append(r.off)
        what = f"image record {k + 1} of {m}"
        v = r.take(_IMAGE_HEAD, what)
        end = buf.find(b"\0", r.off)
        if end < 0:
            raise ModelError(f"{ipath}: byte {r.off} ({what}): the image name has no terminating zero byte "
                             "(truncated file)")
        names.append(buf[r.off:end].decode("utf-8", "replace"))
        r.off = end + 1
        (c,) = r.take(_U64, f"the POINTS2D count of {what}")
        r.need(24 * c, f"the {c} POINTS2D of {what}")
        blocks.append(np.frombuffer(buf, dtype=_P2D, count=c, offset=r.off)["pid"] if c else np.zeros(0, np.int64))
        r.off += 24 * c
        image_ids.append(v[0])
        poses.append(v[1:8])
        cam_of.append(v[8])
        counts.append(c)
    r.end()
    poses_f = np.array(poses, dtype=np.float64).reshape(-1, 7)
    bad = ~np.isfinite(poses_f).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise ModelError(f"{ipath}: byte {at_image[i]} (image record {i + 1} of {m}): the pose has a NaN or an "
                         "infinity")
    p2d_pid = np.concatenate(blocks) if blocks else np.zeros(0, np.int64)
    heads, tracks, lens, at_point = _points_binary(ppath)
    if len(heads) and not np.isfinite(heads["xyz"]).all():
        k = int(np.argmax(~np.isfinite(heads["xyz"]).all(axis=1)))
        raise ModelError(f"{ppath}: byte {at_point[k]} (point record {k + 1} of {len(heads)}): X Y Z has a NaN or "
                         "an infinity")
    ids = heads["id"].astype(np.uint64) if len(heads) else np.zeros(0, np.uint64)
    if len(ids) and ids.max() >= 2 ** 63:
        k = int(np.argmax(ids >= 2 ** 63))
        raise ModelError(f"{ppath}: byte {at_point[k]} (point record {k + 1}): point id {int(ids[k])} is too large")
    track = tracks.astype(np.int64)
    if len(track) and (track < 0).any():
        t = int(np.argmax((track < 0).any(axis=1)))
        k = int(np.repeat(np.arange(len(lens)), lens)[t])
        raise ModelError(f"{ppath}: byte {at_point[k]} (point record {k + 1}): negative id in track element "
                         f"{track[t].tolist()}")
    xyz = np.ascontiguousarray(heads["xyz"]) if len(heads) else np.zeros((0, 3))
    return _assemble("colmap-binary", d, image_ids, names, cam_of, cameras, poses_f,
                     lambda i: [Fraction(x) for x in poses_f[i]], counts, p2d_pid, ids.astype(np.int64), xyz, None,
                     lens, track, lambda k: f"{ppath}: byte {at_point[k]} (point record {k + 1} of {len(heads)})",
                     lambda i: f"{ipath}: byte {at_image[i]} (image record {i + 1} of {m})", None)


def _points_binary(path) -> tuple:
    """(headers (n,) structured, track (N, 2) int32, track lengths (n,), byte offset of each record): one Python
    iteration per point (records have variable length), none per observation."""
    r = _Reader(path, read_file(path))
    n = r.count("the number of points", 51)
    buf = r.data
    size = len(buf)
    unpack = _U64.unpack_from
    heads, tracks, lens, at = [], [], [], []
    off = r.off
    for k in range(n):
        if off + 51 > size:
            raise ModelError(f"{path}: truncated at byte {off}: point record {k + 1} of {n} needs 51 bytes, "
                             f"{size - off} left")
        L = unpack(buf, off + 43)[0]
        end = off + 51 + 8 * L
        if end > size:
            raise ModelError(f"{path}: truncated at byte {off + 51}: point record {k + 1} of {n} has a track of {L} "
                             f"elements ({8 * L} bytes), {size - off - 51} bytes left")
        at.append(off)
        heads.append(buf[off:off + 43])
        tracks.append(buf[off + 51:end])
        lens.append(L)
        off = end
    r.off = off
    r.end()
    H = np.frombuffer(b"".join(heads), dtype=_POINT_HEAD) if n else np.zeros(0, dtype=_POINT_HEAD)
    T = np.frombuffer(b"".join(tracks), dtype="<i4").reshape(-1, 2)
    return H, T, np.array(lens, dtype=np.int64), at


# --- writers (tests, examples, benchmarks) --------------------------------------------------------------------

def _points2d(model: SfMModel) -> tuple:
    """Per image the (point index, position) of its observations: POINT2D_IDX = order within the image."""
    order = np.argsort(model.obs_image, kind="stable")
    counts = np.bincount(model.obs_image, minlength=model.m)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    idx = np.empty(model.N, dtype=np.int64)
    idx[order] = np.arange(model.N) - np.repeat(starts, counts)
    return order, counts, starts, idx


def write_colmap_text(path, model: SfMModel, exact=None, camera=("SIMPLE_PINHOLE", [1000.0, 500.0, 500.0])) -> None:
    """Write a COLMAP-pose model as text.  ``exact``: optional (pose rows, point rows) of Fractions written as exact
    decimals where they have one (so a point can sit exactly on a plane); otherwise the doubles' repr."""
    d = Path(path)
    d.mkdir(parents=True, exist_ok=True)
    order, counts, starts, idx = _points2d(model)
    poses = exact[0] if exact else model.pose_params
    pts = exact[1] if exact else model.xyz
    with open(d / "cameras.txt", "w") as f:
        f.write("# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n")
        f.write(f"1 {camera[0]} 1000 1000 " + " ".join(_dec(p) for p in camera[1]) + "\n")
    with open(d / "images.txt", "w") as f:
        f.write("# Image list with two lines of data per image:\n#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, "
                "NAME\n#   POINTS2D[] as (X, Y, POINT3D_ID)\n")
        for i in range(model.m):
            f.write(f"{int(model.image_ids[i])} " + " ".join(_dec(x) for x in poses[i]) +
                    f" 1 {model.image_names[i]}\n")
            obs = order[starts[i]:starts[i] + counts[i]]
            f.write(" ".join(f"0 0 {int(model.point_ids[model.obs_point[t]])}" for t in obs) + "\n")
    with open(d / "points3D.txt", "w") as f:
        f.write("# 3D point list with one line of data per point:\n#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] "
                "as (IMAGE_ID, POINT2D_IDX)\n")
        porder, pstart = model.point_tracks()
        for k in range(model.n):
            obs = porder[pstart[k]:pstart[k + 1]]
            tr = " ".join(f"{int(model.image_ids[model.obs_image[t]])} {int(idx[t])}" for t in obs)
            f.write(f"{int(model.point_ids[k])} " + " ".join(_dec(x) for x in pts[k]) + " 128 128 128 0 " + tr
                    + "\n")


def write_colmap_binary(path, model: SfMModel, camera=(0, [1000.0, 500.0, 500.0])) -> None:
    """Write a COLMAP-pose model as binary (vectorised over points2D and tracks)."""
    d = Path(path)
    d.mkdir(parents=True, exist_ok=True)
    order, counts, starts, idx = _points2d(model)
    with open(d / "cameras.bin", "wb") as f:
        f.write(_U64.pack(1) + _CAM_HEAD.pack(1, camera[0], 1000, 1000) + struct.pack(f"<{len(camera[1])}d",
                                                                                       *camera[1]))
    with open(d / "images.bin", "wb") as f:
        f.write(_U64.pack(model.m))
        for i in range(model.m):
            obs = order[starts[i]:starts[i] + counts[i]]
            p2 = np.zeros(len(obs), dtype=_P2D)
            p2["pid"] = model.point_ids[model.obs_point[obs]]
            f.write(_IMAGE_HEAD.pack(int(model.image_ids[i]), *map(float, model.pose_params[i]), 1))
            f.write(model.image_names[i].encode() + b"\0" + _U64.pack(len(obs)) + p2.tobytes())
    porder = np.argsort(model.obs_point, kind="stable")
    lens = np.bincount(model.obs_point, minlength=model.n)
    tr = np.empty((model.N, 2), dtype="<i4")
    tr[:, 0] = model.image_ids[model.obs_image[porder]]
    tr[:, 1] = idx[porder]
    head = np.zeros(model.n, dtype=np.dtype(_POINT_HEAD.descr + [("len", "<u8")]))
    head["id"] = model.point_ids
    head["xyz"] = model.xyz
    head["rgb"] = 128
    head["len"] = lens
    hb = head.tobytes()
    tb = tr.tobytes()
    ends = np.cumsum(lens) * 8
    with open(d / "points3D.bin", "wb") as f:
        f.write(_U64.pack(model.n))
        parts, lo = [], 0
        for k in range(model.n):
            parts.append(hb[51 * k:51 * k + 51])
            hi = int(ends[k])
            parts.append(tb[lo:hi])
            lo = hi
            if len(parts) >= 200_000:
                f.write(b"".join(parts))
                parts = []
        f.write(b"".join(parts))
