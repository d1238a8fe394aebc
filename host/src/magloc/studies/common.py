"""Pieces the studies share: statistics, the bound at a pose, and plotting setup."""

from __future__ import annotations

import math

import numpy as np

from magloc.errors import MissingExtraError

__all__ = ["bound_mean_norm", "mean_ci", "pyplot", "small_value_probability"]


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (no display needed).

    Raises MissingExtraError when matplotlib is not installed (it comes with ``magloc[plot]``).
    """
    try:
        import matplotlib
    except ModuleNotFoundError as exc:
        raise MissingExtraError(
            "the figures need matplotlib, which is not installed: pip install 'magloc[plot]'"
        ) from exc

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def mean_ci(x: np.ndarray, level: float = 0.95) -> tuple[float, float, float]:
    """Mean and its two-sided Student-t confidence interval ``(mean, lo, hi)``; NaN if < 2 values."""
    from scipy import stats

    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if x.size < 2:
        m = float(x.mean()) if x.size else math.nan
        return m, math.nan, math.nan
    m = float(x.mean())
    half = float(stats.t.ppf(0.5 + level / 2, x.size - 1) * x.std(ddof=1) / math.sqrt(x.size))
    return m, m - half, m + half


def bound_mean_norm(cov: np.ndarray, n: int = 20000, seed: int = 12345) -> float:
    """``E‖e‖`` for ``e ~ N(0, cov)``: the mean error of an efficient unbiased estimator.

    Comparable with a *mean* error (paper eqs. 10 and 12), which is smaller than the RMS bound
    ``sqrt(trace cov)`` (by about 0.92 for an isotropic 3-D error, 0.89 in 2-D).
    """
    cov = np.asarray(cov, float)
    if not np.all(np.isfinite(cov)):
        return math.inf
    w, v = np.linalg.eigh(cov)
    z = np.random.default_rng(seed).standard_normal((n, len(w))) * np.sqrt(np.clip(w, 0, None))
    return float(np.linalg.norm(z @ v.T, axis=1).mean())


def small_value_probability(cov: np.ndarray, radius: float, trials: int) -> float:
    """Probability that at least one of ``trials`` errors ``e ~ N(0, cov)`` has ``‖e‖ < radius``.

    Uses the density at zero times the ball volume (exact as ``radius → 0``).
    """
    cov = np.asarray(cov, float)
    k = cov.shape[0]
    det = float(np.linalg.det(cov))
    if not np.isfinite(det) or det <= 0:
        return math.nan
    ball = math.pi ** (k / 2) / math.gamma(k / 2 + 1) * radius**k
    p1 = min(1.0, ball / math.sqrt((2 * math.pi) ** k * det))
    return 1.0 - (1.0 - p1) ** trials
