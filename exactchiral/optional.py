"""Optional packages: one rule for every float comparison or cross-check that needs a package the plain install
does not have (issue 16).

A plain ``pip install -e .`` must run ``exactchiral verify`` to exit 0.  Code that needs an optional package asks
:func:`optional_module`; when it is missing, a float comparison returns :func:`skipped` ("float check skipped:
scipy not installed") and the claim keeps its exact status; a command that cannot work without it raises
:class:`MissingOptional`, whose message names the package and the extra that installs it.
"""

from __future__ import annotations

import importlib
import os

__all__ = ["EXTRAS", "MissingOptional", "optional_module", "require", "missing_message", "hidden"]

#: optional import name -> the pyproject extra that installs it
EXTRAS = {"scipy": "float", "cv2": "crosscheck", "pycolmap": "colmap", "matplotlib": "plot", "dask": "dask",
          "distributed": "dask", "cloudpickle": "dask"}


class MissingOptional(ImportError):
    """An optional package is needed and not installed."""


def hidden() -> set:
    """Packages treated as missing even when installed: ``EXACTCHIRAL_HIDE_OPTIONAL=scipy,cv2`` (for tests that
    check what a plain install does)."""
    return {x.strip() for x in os.environ.get("EXACTCHIRAL_HIDE_OPTIONAL", "").split(",") if x.strip()}


def missing_message(name: str) -> str:
    extra = EXTRAS.get(name)
    how = f"pip install -e '.[{extra}]'" if extra else f"pip install {name}"
    return f"{name} not installed ({how})"


def optional_module(name: str):
    """The module ``name`` (dotted names allowed, e.g. ``scipy.optimize``), or None when its package is missing
    (or hidden)."""
    if name.split(".")[0] in hidden():
        return None
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


def require(name: str):
    """The module ``name``, or :class:`MissingOptional` naming the package and its extra."""
    mod = optional_module(name)
    if mod is None:
        raise MissingOptional(missing_message(name.split(".")[0]))
    return mod
