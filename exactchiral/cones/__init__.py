"""Exact linear feasibility over Q (layer ``cones`` of DESIGN.md).

* :mod:`.lp` — exact simplex with optimality / Farkas / unboundedness certificates (:func:`solve_lp`);
* :mod:`.systems` — mixed strict / non-strict / equality systems with Motzkin certificates (:func:`feasible`);
* :mod:`.fourier_motzkin` — Fourier–Motzkin elimination, an independent decision procedure;
* :mod:`.cone` — polyhedral cones, duals, lineality, relative interior / interior / strict set (seed 000 §2);
* :mod:`.certificates` — the independent checker (plain ``fractions.Fraction``; imports no solver).
"""

from .lp import Farkas, LPResult, solve_lp
from .systems import FeasibilityResult, feasible

__all__ = ["solve_lp", "LPResult", "Farkas", "feasible", "FeasibilityResult"]
