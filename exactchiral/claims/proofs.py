"""Running the symbolic proofs in ``proofs/`` (beside the package, so an editable install is assumed).

A proof module defines ``CLAIM`` (the claim id), ``STATEMENT``, ``ASSUMPTIONS`` (list of str), ``ARGUMENT`` (how
the identities imply the claim) and ``identities()`` yielding ``(name, polynomial, terms_expanded)`` triples (the
number of terms expanded, for the record); each polynomial must expand to the zero polynomial.  :func:`run_proof`
expands them and records the time and the number of terms.
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
import time
from pathlib import Path

__all__ = ["proofs_dir", "load_proof", "run_proof", "available_proofs"]


def proofs_dir() -> Path:
    return Path(__file__).resolve().parents[2] / "proofs"


def _proof_path(name: str) -> Path:
    path = proofs_dir() / f"{name}.py"
    if not path.exists():
        raise FileNotFoundError(f"proof module {path} not found (proofs/ lives beside the package; install the "
                                "package editable from a checkout)")
    return path


def load_proof(name: str):
    path = _proof_path(name)
    d = str(proofs_dir())
    if d not in sys.path:  # proof modules may share helpers (proofs/_*.py)
        sys.path.insert(0, d)
    spec = importlib.util.spec_from_file_location(f"exactchiral_proofs.{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def available_proofs() -> list:
    d = proofs_dir()
    return sorted(p.stem for p in d.glob("*.py") if not p.stem.startswith("_")) if d.exists() else []


def _cache_key(name: str) -> str:
    """sha256 of the proof file, the shared proof helpers, the polynomial toolkit and the package version."""
    import hashlib

    from .. import __version__

    h = hashlib.sha256(__version__.encode())
    files = [_proof_path(name)] + sorted(proofs_dir().glob("_*.py"))
    files.append(Path(__file__).resolve().parents[1] / "polynomials.py")
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()


def _cache_file() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "exactchiral" / "proofs.json"


def run_proof(name: str, use_cache: bool = True) -> dict:
    """The result of proof ``name``, reused from the cache when recorded for the same proof files and package
    version (set EXACTCHIRAL_NO_PROOF_CACHE=1 to always expand)."""
    use_cache = use_cache and not os.environ.get("EXACTCHIRAL_NO_PROOF_CACHE")
    key = _cache_key(name)
    cache = {}
    if use_cache:
        try:
            cache = json.loads(_cache_file().read_text())
        except (OSError, ValueError):
            cache = {}
        hit = cache.get(name)
        if hit and hit.get("key") == key and hit["result"]["ok"]:
            return {**hit["result"], "cached": True}
    res = expand_proof(name)
    if use_cache and res["ok"]:
        try:
            cache[name] = {"key": key, "result": res}
            _cache_file().parent.mkdir(parents=True, exist_ok=True)
            _cache_file().write_text(json.dumps(cache))
        except OSError:
            pass
    return {**res, "cached": False}


def expand_proof(name: str) -> dict:
    """Expand every identity of proof ``name``; ``ok`` iff each is the zero polynomial."""
    mod = load_proof(name)
    t0 = time.perf_counter()
    ids = []
    ok = True
    for ident_name, poly, expanded_terms in mod.identities():
        zero = len(poly) == 0
        ok = ok and zero
        ids.append({"identity": ident_name, "zero": zero, "terms_expanded": expanded_terms,
                    "terms_left": len(poly)})
    return {"proof": name, "claim": mod.CLAIM, "ok": ok, "identities": ids, "assumptions": list(mod.ASSUMPTIONS),
            "argument": " ".join(mod.ARGUMENT.split()), "seconds": round(time.perf_counter() - t0, 3),
            "detail": "" if ok else "an identity did not expand to zero"}
