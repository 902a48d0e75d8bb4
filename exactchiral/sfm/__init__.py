"""Structure-from-motion models (layer 2, beside ``io``): readers for COLMAP (text and binary), Bundler and
VisualSFM NVM files into one numpy-backed :class:`~.model.SfMModel`, with exact values (see :mod:`.model` for the
pose conventions).  :func:`read_model` guesses the format when it is not given."""

from __future__ import annotations

from pathlib import Path

from .bundler import read_bundler, write_bundler
from .colmap import colmap_files, read_colmap, read_colmap_binary, read_colmap_text, write_colmap_binary, \
    write_colmap_text
from .model import ModelError, SfMModel, model_from_arrays
from .nvm import read_nvm, write_nvm

__all__ = ["FORMATS", "ModelError", "SfMModel", "model_from_arrays", "guess_format", "read_model", "read_colmap",
           "read_colmap_text", "read_colmap_binary", "read_bundler", "read_nvm", "write_colmap_text",
           "write_colmap_binary", "write_bundler", "write_nvm"]

FORMATS = ("colmap", "bundler", "nvm")


def guess_format(path) -> str:
    """"colmap" (a directory with cameras / images / points3D files), "bundler" (a .out file, or a directory with
    bundle.out or bundle/bundle.out), "nvm" (a .nvm file, or a file starting with NVM_V3)."""
    p = Path(path)
    if not p.exists():
        raise ModelError(f"{path}: no such file or directory")
    if p.is_dir():
        if any(colmap_files(p).values()):
            return "colmap"
        if (p / "bundle.out").is_file() or (p / "bundle" / "bundle.out").is_file():
            return "bundler"
        nvms = sorted(p.glob("*.nvm"))
        if len(nvms) == 1:
            return "nvm"
        raise ModelError(f"{path}: cannot tell the model format (no COLMAP cameras/images/points3D files, no "
                         "bundle.out, no single .nvm file); give --format")
    if p.suffix.lower() == ".nvm":
        return "nvm"
    if p.suffix.lower() == ".out":
        return "bundler"
    with open(p, "rb") as f:
        head = f.read(64)
    if head.startswith(b"NVM_V3"):
        return "nvm"
    if head.startswith(b"# Bundle file"):
        return "bundler"
    raise ModelError(f"{path}: cannot tell the model format from the file; give --format colmap|bundler|nvm")


def read_model(path, format: str | None = None) -> SfMModel:
    """Read a model of the given format (guessed when None)."""
    fmt = format or guess_format(path)
    if fmt not in FORMATS:
        raise ModelError(f"unknown model format {fmt!r}; formats: {', '.join(FORMATS)}")
    p = Path(path)
    if fmt == "colmap":
        if not p.is_dir():
            raise ModelError(f"{path}: a COLMAP model is a directory (cameras, images, points3D files)")
        return read_colmap(p)
    if fmt == "bundler":
        return read_bundler(p)
    if p.is_dir():
        nvms = sorted(p.glob("*.nvm"))
        if len(nvms) != 1:
            raise ModelError(f"{path}: expected one .nvm file in the directory, found {len(nvms)}")
        p = nvms[0]
    return read_nvm(p)
