"""The layer order of the README's architecture guide, enforced on every import of the package, and every claim
module reached by the registry (issue 18)."""

from __future__ import annotations

import ast
import importlib
import pathlib
import sys

import pytest

PKG = pathlib.Path(__file__).resolve().parents[1] / "exactchiral"

#: rank of each top-level unit of the package: a unit imports only units of strictly lower rank (the README's
#: "Layout and architecture" section states the same order)
LAYERS = {
    "errors": 0, "optional": 0, "outcome": 1, "__version__": 0,
    "parse": 0.5, "numbers": 1, "polynomials": 1,
    "cones": 2, "geometry": 2, "io": 2, "floating": 2, "predicates": 2, "sfm": 2,
    "tensors": 3, "generate": 3,
    "chirality": 4, "estimation": 4,
    "invariants": 5, "calibration": 5,
    "claims": 6,
    "check": 7, "search": 7, "strategies": 7, "report": 7, "audit": 7, "interop": 7,
    "cli": 8, "__main__": 9,
}


def _unit(dotted: str) -> str:
    parts = dotted.split(".")
    return parts[1] if len(parts) > 1 and parts[1] != "__init__" else "exactchiral"


def _imports(path: pathlib.Path):
    """(line, imported dotted name) for every import of the package in one file, relative imports resolved."""
    rel = path.relative_to(PKG.parent).with_suffix("")
    mod = ".".join(rel.parts)
    pkg = mod[: -len(".__init__")] if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")[: len(pkg.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if not target.startswith("exactchiral"):
                continue
            if node.module:
                yield node.lineno, target if target != "exactchiral" else f"exactchiral.{node.names[0].name}"
            else:
                for a in node.names:
                    yield node.lineno, f"{target}.{a.name}"
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("exactchiral"):
                    yield node.lineno, a.name


def test_every_unit_has_a_layer():
    units = {p.stem if p.is_file() else p.name for p in PKG.iterdir()
             if (p.suffix == ".py" or (p.is_dir() and (p / "__init__.py").exists()))}
    units.discard("__init__")
    assert units <= set(LAYERS), f"units without a layer in LAYERS / the README: {sorted(units - set(LAYERS))}"


def test_no_import_climbs_the_layer_order():
    climbing = []
    for path in sorted(PKG.rglob("*.py")):
        src_unit = _unit(".".join(path.relative_to(PKG.parent).with_suffix("").parts))
        if src_unit == "exactchiral":  # the package's __init__ re-exports the basics
            continue
        for line, target in _imports(path):
            tgt_unit = _unit(target)
            if tgt_unit in (src_unit, "exactchiral"):
                continue
            if LAYERS[tgt_unit] >= LAYERS[src_unit]:
                climbing.append(f"{path.relative_to(PKG.parent)}:{line} ({src_unit}, layer {LAYERS[src_unit]}) "
                                f"imports {target} ({tgt_unit}, layer {LAYERS[tgt_unit]})")
    assert not climbing, "imports that climb or cross the layer order:\n" + "\n".join(climbing)


def test_the_layer_test_sees_a_climbing_import(tmp_path):
    """The checker itself: a file of the geometry layer importing the claims layer is reported."""
    bad = PKG / "geometry" / "_layer_probe_tmp.py"
    bad.write_text("from ..claims.base import Claim\n", encoding="utf-8")
    try:
        with pytest.raises(AssertionError, match="_layer_probe_tmp"):
            test_no_import_climbs_the_layer_order()
    finally:
        bad.unlink()


def test_every_claim_module_is_imported_by_the_registry():
    from exactchiral.claims import base

    base.all_claims()
    on_disk = set()
    for path in (PKG / "claims").rglob("*.py"):
        rel = path.relative_to(PKG.parent).with_suffix("")
        name = ".".join(rel.parts)
        if path.name == "__init__.py" or path.stem.startswith("_") or path.stem in base._NOT_CLAIMS:
            continue
        on_disk.add(name)
    assert on_disk == set(base.claim_modules())
    missing = sorted(n for n in on_disk if n not in sys.modules)
    assert not missing, f"claim modules never imported: {missing}"
    owners = {c.module for c in base.all_claims()}
    empty = sorted(on_disk - owners)
    assert not empty, f"claim modules that register no claim: {empty}"
