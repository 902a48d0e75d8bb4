"""A plain ``pip install -e .`` (no extras) runs the main job: ``exactchiral verify`` exits 0 with every optional
package hidden, and a float comparison that needs a missing package says so (issue 16)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

from exactchiral.optional import EXTRAS, MissingOptional, missing_message, optional_module, require

EXE = shutil.which("exactchiral")
HIDE = ",".join(sorted(EXTRAS))


def test_hidden_packages_are_missing(monkeypatch):
    monkeypatch.setenv("EXACTCHIRAL_HIDE_OPTIONAL", "scipy")
    assert optional_module("scipy.optimize") is None and optional_module("json") is not None
    try:
        require("scipy.optimize")
    except MissingOptional as e:
        assert str(e) == missing_message("scipy") == "scipy not installed (pip install -e '.[float]')"
    else:
        raise AssertionError("require did not raise for a hidden package")


def test_verify_passes_with_every_optional_package_hidden():
    """The whole catalogue under a plain install's view of the world: exit 0, and the float comparisons that need
    scipy are reported as skipped, not failed."""
    env = dict(os.environ, EXACTCHIRAL_HIDE_OPTIONAL=HIDE)
    p = subprocess.run([EXE, "verify", "--json"], capture_output=True, text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    rep = json.loads(p.stdout)
    lp = next(r for r in rep["claims"] if r["id"] == "hartley-mundy/section-4.7/linear-program")
    assert lp["float"]["skipped"] > 0 and "scipy not installed" in lp["float"]["skipped_reason"]
    assert lp["status"] in ("verified", "proved")
    skipped = [r for r in rep["claims"] if r["status"] == "skipped"]
    assert [r["id"] for r in skipped] == ["hartley-mundy/section-2.3.6/graph-6"]
    assert all("scipy not installed" in r["detail"] and r["checked"] == 0 for r in skipped)


def test_a_claim_that_needs_a_present_package_runs(monkeypatch):
    """``needs`` skips only when the package is missing: with scipy present Graph 6 is checked (and must pass)."""
    from exactchiral.claims import get_claim
    from exactchiral.claims.runner import run_claim

    c = get_claim("hartley-mundy/section-2.3.6/graph-6")
    assert c.needs == ("scipy",)
    assert run_claim(c)["status"] == "verified"
    monkeypatch.setenv("EXACTCHIRAL_HIDE_OPTIONAL", "scipy")
    rec = run_claim(c)
    assert rec["status"] == "skipped" and rec["checked"] == 0 and "pip install -e '.[float]'" in rec["detail"]


def test_needs_must_name_an_optional_package():
    import pytest

    from exactchiral.claims.base import Source, claim
    from exactchiral.outcome import Outcome

    with pytest.raises(ValueError, match="not optional extras"):
        claim(id="toy/needs", source=Source("000", "x", "1"), kind="remark", statement="s",
              check=lambda i: Outcome(True), examples={"e": {}}, needs=("sympy",))


def test_hiding_really_hides_in_a_fresh_interpreter():
    env = dict(os.environ, EXACTCHIRAL_HIDE_OPTIONAL=HIDE)
    code = "from exactchiral.optional import optional_module as o; print(o('scipy'), o('cv2'), o('matplotlib'))"
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert p.stdout.split() == ["None", "None", "None"]


def test_optional_packages_are_imported_only_through_exactchiral_optional():
    """Hiding a package (above) only means something if no module imports it directly."""
    import ast
    import pathlib

    pkg = pathlib.Path(__file__).resolve().parents[1] / "exactchiral"
    direct = []
    for path in pkg.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else [])
            direct += [f"{path.relative_to(pkg)}:{node.lineno} {n}" for n in names if n.split(".")[0] in EXTRAS]
    assert not direct, "import these through exactchiral.optional:\n" + "\n".join(direct)
