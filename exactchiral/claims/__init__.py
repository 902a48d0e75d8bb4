"""The catalogue of the seeds' claims.  See :mod:`exactchiral.claims.base` for the registry API."""

from .base import Claim, Erratum, FloatOutcome, Outcome, Source, all_claims, claim, get_claim, register

__all__ = ["Claim", "Erratum", "FloatOutcome", "Outcome", "Source", "all_claims", "claim", "get_claim", "register"]
