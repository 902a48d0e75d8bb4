"""Small statistics for the float experiments and tables (examples, claims that check statistics)."""

from __future__ import annotations

import math

__all__ = ["Z95", "wilson"]

#: the 97.5% quantile of the standard normal distribution (two-sided 95% intervals)
Z95 = 1.959963984540054


def wilson(k: int, N: int, z: float = Z95) -> tuple:
    """The Wilson score interval (lo, hi) for k successes in N trials ((0, 1) when N = 0)."""
    if N == 0:
        return (0.0, 1.0)
    p = k / N
    den = 1 + z * z / N
    centre = (p + z * z / (2 * N)) / den
    half = z * math.sqrt(p * (1 - p) / N + z * z / (4 * N * N)) / den
    return (max(0.0, centre - half), min(1.0, centre + half))
