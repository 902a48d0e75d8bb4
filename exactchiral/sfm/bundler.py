"""Bundler ``bundle.out`` (v0.3) files, with the image list file when present.

Format (Bundler's manual, "Output format and scene representation")::

    # Bundle file v0.3
    <num_cameras> <num_points>
    <camera>  x num_cameras:  f k1 k2 / R (three lines of three) / t
    <point>   x num_points:   X Y Z / R G B / <n> then n quadruplets <camera> <key> <x> <y>

The camera maps a world point X to P = R X + t and projects p = -P / P_z: *the camera looks down its -z axis*, so
X is in front iff (R X + t)_z < 0 (see :mod:`.model`).  A camera that Bundler did not reconstruct is written as
zeros (R = 0): it is not an image of the model, and a point that names it is an error.  Images are numbered by
their order in the file (0-based), points likewise; image names come from ``list.txt`` (one image per line,
optionally followed by "0 focal") in the directory of the bundle file or its parent, when present.  Numbers are
exact: the decimals as written.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._text import dec as _dec, exact_tokens, numeric_lines, read_file, runs, writing
from .model import ModelError, SfMModel

__all__ = ["read_bundler", "bundle_file", "write_bundler"]


def bundle_file(path) -> Path:
    """The bundle file of ``path``: the file itself, or DIR/bundle.out, or DIR/bundle/bundle.out."""
    p = Path(path)
    if p.is_file():
        return p
    for c in (p / "bundle.out", p / "bundle" / "bundle.out"):
        if c.is_file():
            return c
    raise ModelError(f"{path}: no Bundler file (expected a .out file, or bundle.out / bundle/bundle.out in it)")


def _list_names(bfile: Path, m: int, notes: list) -> list:
    for c in (bfile.parent / "list.txt", bfile.parent.parent / "list.txt"):
        if c.is_file():
            names = [ln.split()[0].decode("utf-8", "replace") for ln in read_file(c).split(b"\n") if ln.strip()]
            if len(names) != m:
                notes.append(f"{c} lists {len(names)} images for {m} cameras: names not used")
                break
            return names
    return [f"camera_{i}" for i in range(m)]


def read_bundler(path) -> SfMModel:
    """Read a Bundler model (a bundle.out file or a directory holding one)."""
    bfile = bundle_file(path)
    raw = read_file(bfile).split(b"\n")
    k = 0
    while k < len(raw) and (not raw[k].strip() or raw[k].lstrip().startswith(b"#")):
        k += 1
    if k == len(raw):
        raise ModelError(f"{bfile}: empty Bundler file")
    head = raw[k].split()
    try:
        m, n = int(head[0]), int(head[1])
        if len(head) != 2 or m < 0 or n < 0:
            raise ValueError
    except (ValueError, IndexError):
        raise ModelError(f"{bfile}:{k + 1}: expected '<num_cameras> <num_points>'") from None
    body = raw[k + 1:]
    while body and not body[-1].strip():
        body.pop()
    lines = [b.strip() for b in body]
    linenos = list(range(k + 2, k + 2 + len(lines)))
    if len(lines) < 5 * m + 3 * n:
        raise ModelError(f"{bfile}: {m} cameras and {n} points need {5 * m + 3 * n} lines after the header, the "
                         f"file has {len(lines)} (truncated file or wrong counts)")
    if len(lines) > 5 * m + 3 * n:
        raise ModelError(f"{bfile}:{linenos[5 * m + 3 * n]}: unexpected line after the {n} points "
                         "(wrong counts in the header)")
    vals, counts, starts = numeric_lines(bfile, lines, linenos)
    cam_bad = np.flatnonzero(counts[:5 * m] != 3)
    if len(cam_bad):
        i = int(cam_bad[0])
        raise ModelError(f"{bfile}:{linenos[i]}: camera {i // 5} line {i % 5 + 1} needs 3 numbers, got {counts[i]}")
    pc = counts[5 * m:]
    bad = np.flatnonzero((pc[0::3] != 3) | (pc[1::3] != 3))
    if len(bad):
        j = int(bad[0])
        i = 5 * m + 3 * j + (0 if pc[3 * j] != 3 else 1)
        raise ModelError(f"{bfile}:{linenos[i]}: point {j} needs 3 numbers on this line, got {counts[i]}")
    cams = vals[:15 * m].reshape(m, 15)
    vs = starts[5 * m + 2::3]
    nviews = vals[vs] if n else np.zeros(0)
    if n and (np.any(nviews != np.round(nviews)) or np.any(nviews < 0) or np.any(pc[2::3] != 1 + 4 * nviews)):
        j = int(np.argmax((nviews != np.round(nviews)) | (nviews < 0) | (pc[2::3] != 1 + 4 * nviews)))
        raise ModelError(f"{bfile}:{linenos[5 * m + 3 * j + 2]}: the view list of point {j} must be <n> and n "
                         f"quadruplets <camera> <key> <x> <y>, got {pc[3 * j + 2]} numbers")
    registered = np.any(cams[:, 3:12] != 0, axis=1)
    index = np.cumsum(registered) - 1
    nv = nviews.astype(np.int64)
    pos = runs(vs + 1, 4 * nv)
    quad = vals[pos].reshape(-1, 4)
    cam = quad[:, 0]
    obs_point = np.repeat(np.arange(n), nv)
    bad = (cam != np.round(cam)) | (cam < 0) | (cam >= m)
    if not bad.any() and len(cam):
        bad = ~registered[cam.astype(np.int64)]
    if bad.any():
        t = int(np.argmax(bad))
        j = int(obs_point[t])
        why = "is not a camera index" if not 0 <= cam[t] < m or cam[t] != round(cam[t]) else \
            "is a camera Bundler did not reconstruct (all zeros)"
        raise ModelError(f"{bfile}:{linenos[5 * m + 3 * j + 2]}: point {j} is seen by camera {float(cam[t]):g}, "
                         f"which {why}")
    keep = np.flatnonzero(registered)
    xyz = vals[np.stack([starts[5 * m::3] + c for c in range(3)], axis=1)] if n else np.zeros((0, 3))
    pose = np.concatenate([cams[keep, 3:12], cams[keep, 12:15]], axis=1)
    cam_line = {int(i): linenos[5 * i] for i in keep}

    def exact_pose(i, _keep=keep):
        c = int(_keep[i])
        R = [x for r in range(1, 4) for x in exact_tokens(bfile, linenos[5 * c + r], lines[5 * c + r], range(3))]
        return R + exact_tokens(bfile, linenos[5 * c + 4], lines[5 * c + 4], range(3))

    def exact_xyz(j, _x=xyz):
        i = 5 * m + 3 * j
        return exact_tokens(bfile, linenos[i], lines[i], range(3), _x[j])

    notes = []
    names = _list_names(bfile, m, notes)
    if (~registered).any():
        notes.append(f"{int((~registered).sum())} cameras were not reconstructed (all zeros) and are left out")
    intr = np.stack([cams[keep, 0], cams[keep, 0], np.zeros(len(keep)), np.zeros(len(keep))], axis=1)
    del cam_line
    return SfMModel("bundler", str(bfile), "bundler", keep.astype(np.int64), [names[i] for i in keep], pose,
                    exact_pose, np.arange(n, dtype=np.int64), np.ascontiguousarray(xyz), exact_xyz,
                    index[cam.astype(np.int64)].astype(np.int64), obs_point.astype(np.int64), intr,
                    ["bundler"] * len(keep), notes)


def write_bundler(path, model: SfMModel, exact=None, focal: float = 1000.0) -> None:
    """Write a Bundler-pose model (``pose_kind == "bundler"``) as bundle.out; ``exact``: optional (pose rows,
    point rows) of Fractions written as exact decimals where they have one."""
    poses, pts, porder, pstart = writing(path, model, exact)
    with open(path, "w") as f:
        f.write(f"# Bundle file v0.3\n{model.m} {model.n}\n")
        for i in range(model.m):
            r = [_dec(x) for x in poses[i]]
            f.write(f"{_dec(focal)} 0 0\n{r[0]} {r[1]} {r[2]}\n{r[3]} {r[4]} {r[5]}\n{r[6]} {r[7]} {r[8]}\n"
                    f"{r[9]} {r[10]} {r[11]}\n")
        for k in range(model.n):
            obs = porder[pstart[k]:pstart[k + 1]]
            f.write(" ".join(_dec(x) for x in pts[k]) + "\n128 128 128\n" + f"{len(obs)}" +
                    "".join(f" {int(model.obs_image[t])} {j} 0 0" for j, t in enumerate(obs)) + "\n")
