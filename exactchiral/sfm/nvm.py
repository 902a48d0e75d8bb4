"""VisualSFM ``.nvm`` files (NVM_V3).

Format (VisualSFM's documentation, "NVM file format"; the reader of Multicore Bundle Adjustment, ``LoadNVM``)::

    NVM_V3 [FixedK fx cx fy cy]
    <number of cameras>
    <file name> <focal length> <quaternion WXYZ> <camera centre XYZ> <radial distortion> 0     (one per camera)
    <number of 3D points>
    <XYZ> <RGB> <number of measurements> (<image index> <feature index> <x> <y>)*               (one per point)
    [further models: <number of cameras> ... ; a count of 0 ends the file]

The quaternion is the world-to-camera rotation R and the *centre* C is stored, not t: x_cam = R (X - C), in
front iff z_cam > 0 (see :mod:`.model`).  Images and points are numbered by their order (0-based).  Only the
first model of a file is read (the others are counted in the model's notes).  The ``NVM_V3_R9T`` variant
(rotation matrices instead of quaternions) is refused with that reason.  Numbers are exact: the decimals as
written.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._text import dec as _dec, exact_tokens, numeric_lines, read_file, runs, writing
from .model import ModelError, SfMModel

__all__ = ["read_nvm", "write_nvm"]


def _count(path, lines, k: int, what: str) -> tuple:
    while k < len(lines) and not lines[k].strip():
        k += 1
    if k == len(lines):
        raise ModelError(f"{path}: the file ends where {what} should be (truncated)")
    try:
        n = int(lines[k].split()[0])
        if n < 0 or len(lines[k].split()) != 1:
            raise ValueError
    except (ValueError, IndexError):
        raise ModelError(f"{path}:{k + 1}: expected {what}, got {lines[k][:40].decode('utf-8', 'replace')!r}") \
            from None
    return n, k + 1


def read_nvm(path) -> SfMModel:
    """Read the first model of an NVM_V3 file."""
    path = Path(path)
    lines = [ln.strip() for ln in read_file(path).split(b"\n")]
    if not lines or not lines[0].startswith(b"NVM_V3"):
        raise ModelError(f"{path}:1: not an NVM file (the first line must start with NVM_V3)")
    tag = lines[0].split()[0]
    if tag != b"NVM_V3":
        raise ModelError(f"{path}:1: {tag.decode('ascii', 'replace')} is not supported (only NVM_V3 with "
                         "quaternions)")
    m, k = _count(path, lines, 1, "the number of cameras")
    if k + m > len(lines):
        raise ModelError(f"{path}: {m} cameras announced at line {k}, the file has {len(lines) - k} lines left "
                         "(truncated file or wrong count)")
    names, rest, cam_ln = [], [], []
    for i in range(m):
        parts = lines[k + i].split(None, 1)
        if len(parts) != 2:
            raise ModelError(f"{path}:{k + i + 1}: a camera line is <file name> <focal length> <quaternion WXYZ> "
                             "<camera centre> <radial distortion> 0")
        names.append(parts[0].decode("utf-8", "replace"))
        rest.append(parts[1])
        cam_ln.append(k + i + 1)
    cv, cc, cs = numeric_lines(path, rest, cam_ln)
    bad = np.flatnonzero((cc != 9) & (cc != 10))
    if len(bad):
        i = int(bad[0])
        raise ModelError(f"{path}:{cam_ln[i]}: a camera line has 9 or 10 numbers after the name, got {cc[i]}")
    cam = np.stack([cv[cs + j] for j in range(9)], axis=1) if m else np.zeros((0, 9))
    zero_q = np.flatnonzero(~np.any(cam[:, 1:5] != 0, axis=1))
    if len(zero_q):
        raise ModelError(f"{path}:{cam_ln[int(zero_q[0])]}: the quaternion is zero")
    n, k = _count(path, lines, k + m, "the number of 3D points")
    if k + n > len(lines):
        raise ModelError(f"{path}: {n} points announced at line {k}, the file has {len(lines) - k} lines left "
                         "(truncated file or wrong count)")
    plines = lines[k:k + n]
    pln = list(range(k + 1, k + n + 1))
    pv, pc, ps = numeric_lines(path, plines, pln)
    bad = pc < 7
    nm = np.where(bad, 0, pv[np.minimum(ps + 6, max(len(pv) - 1, 0))]) if n else np.zeros(0)
    bad |= (nm != np.round(nm)) | (nm < 0) | (pc != 7 + 4 * nm)
    if n and bad.any():
        j = int(np.argmax(bad))
        raise ModelError(f"{path}:{pln[j]}: a point line is <XYZ> <RGB> <n> and n measurements <image index> "
                         f"<feature index> <x> <y>, got {pc[j]} numbers")
    nm = nm.astype(np.int64)
    pos = runs(ps + 7, 4 * nm)
    meas = pv[pos].reshape(-1, 4)
    img = meas[:, 0]
    obs_point = np.repeat(np.arange(n), nm)
    bad = (img != np.round(img)) | (img < 0) | (img >= m)
    if bad.any():
        t = int(np.argmax(bad))
        raise ModelError(f"{path}:{pln[int(obs_point[t])]}: point {int(obs_point[t])} is measured in image "
                         f"{float(img[t]):g}, which is not an index of the {m} cameras")
    xyz = np.stack([pv[ps + j] for j in range(3)], axis=1) if n else np.zeros((0, 3))
    notes = []
    more = [ln for ln in lines[k + n:] if ln]
    if more and more[0] != b"0":
        notes.append("the file holds further models after the first; only the first is read")

    def exact_pose(i):
        return exact_tokens(path, cam_ln[i], rest[i], range(1, 8))

    def exact_xyz(j, _x=xyz):
        return exact_tokens(path, pln[j], plines[j], range(3), _x[j])

    pose = cam[:, 1:8].copy()
    intr = np.stack([cam[:, 0], cam[:, 0], np.zeros(m), np.zeros(m)], axis=1)
    return SfMModel("nvm", str(path), "nvm", np.arange(m, dtype=np.int64), names, pose, exact_pose,
                    np.arange(n, dtype=np.int64), np.ascontiguousarray(xyz), exact_xyz, img.astype(np.int64),
                    obs_point.astype(np.int64), intr, ["nvm"] * m, notes)


def write_nvm(path, model: SfMModel, exact=None, focal: float = 1000.0) -> None:
    """Write an NVM-pose model (``pose_kind == "nvm"``: q and the centre C); ``exact``: optional (pose rows, point
    rows) of Fractions written as exact decimals where they have one."""
    poses, pts, porder, pstart = writing(path, model, exact)
    with open(path, "w") as f:
        f.write(f"NVM_V3\n\n{model.m}\n")
        for i in range(model.m):
            f.write(f"{model.image_names[i]} {_dec(focal)} " + " ".join(_dec(x) for x in poses[i]) + " 0 0\n")
        f.write(f"\n{model.n}\n")
        for k in range(model.n):
            obs = porder[pstart[k]:pstart[k + 1]]
            f.write(" ".join(_dec(x) for x in pts[k]) + f" 128 128 128 {len(obs)}" +
                    "".join(f" {int(model.obs_image[t])} {j} 0 0" for j, t in enumerate(obs)) + "\n")
        f.write("\n0\n")
