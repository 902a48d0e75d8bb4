"""Running the symbolic proofs in ``proofs/`` (beside the package, so an editable install is assumed).

A proof module defines ``CLAIM`` (the claim id), ``STATEMENT``, ``ASSUMPTIONS`` (list of str), ``ARGUMENT`` (how
the identities imply the claim) and ``identities()`` yielding ``(name, polynomial)`` pairs, each of which must
expand to the zero polynomial.  :func:`run_proof` expands them and records the time and the number of terms.
"""

from __future__ import annotations

import importlib.util
import sys
import time
from pathlib import Path

__all__ = ["proofs_dir", "load_proof", "run_proof", "available_proofs"]


def proofs_dir() -> Path:
    return Path(__file__).resolve().parents[2] / "proofs"


def load_proof(name: str):
    path = proofs_dir() / f"{name}.py"
    if not path.exists():
        raise FileNotFoundError(f"proof module {path} not found (proofs/ lives beside the package; install the "
                                "package editable from a checkout)")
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


def run_proof(name: str) -> dict:
    """Expand every identity of proof ``name``; ``ok`` iff each is the zero polynomial."""
    mod = load_proof(name)
    t0 = time.perf_counter()
    ids = []
    ok = True
    for ident_name, poly, expanded_terms in mod.identities():
        zero = poly.is_zero()
        ok = ok and zero
        ids.append({"identity": ident_name, "zero": zero, "terms_expanded": expanded_terms,
                    "terms_left": len(poly)})
    return {"proof": name, "claim": mod.CLAIM, "ok": ok, "identities": ids, "assumptions": list(mod.ASSUMPTIONS),
            "argument": " ".join(mod.ARGUMENT.split()), "seconds": round(time.perf_counter() - t0, 3),
            "detail": "" if ok else "an identity did not expand to zero"}
