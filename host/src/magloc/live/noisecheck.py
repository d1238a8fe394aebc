"""Does the data's noise match the layout's? The chi²/dof of converged fits over a window of cycles.

With the layout's ``noise`` right and an adequate model, the chi² of a converged fit (the
noise-weighted sum of squared residuals) follows a chi² law with ``dof`` = 3 × valid sensors − 5
(− 3 more with a fitted background), so ``chi2 / dof`` ≈ 1. Over a window of N converged cycles::

    ratio = sqrt(median(chi2 / dof) / m),   m = (1 − 2 / (9 dof))³

estimates the data's noise divided by the layout's (``m`` is the median of chi²_k / k, by the
Wilson-Hilferty approximation, so a right noise gives 1.00). The median ignores the few cycles where
the magnet moved fast or a fit went astray. When ``|ratio − 1|`` exceeds ``tolerance`` (30 %), the
check reports it once. A ratio above 1 can also be model error instead of noise (an unsubtracted
background, a magnet closer than about 3 lengths where it is not a dipole, a magnet moving fast within
a cycle); a ratio below 1 means the layout's noise is too high, and the reported ± with it.
"""

from __future__ import annotations

import math

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout

__all__ = ["NoiseCheck"]


class NoiseCheck:
    """Accumulate converged fits; :meth:`add` returns a warning the first time a window disagrees.

    Parameters
    ----------
    layout : Layout
        The layout whose ``noise`` weighted the fits (named in the message).
    window : int
        Converged cycles per estimate (non-overlapping windows).
    tolerance : float
        Relative disagreement that triggers the warning (0.30 = 30 %).
    """

    def __init__(self, layout: Layout, window: int = 100, tolerance: float = 0.30):
        if window < 10:
            raise InputError(f"Input window must be at least 10 cycles; instead received {window!r}.")
        self.layout = layout
        self.window = int(window)
        self.tolerance = float(tolerance)
        self._red = np.empty(self.window)
        self._dof = np.empty(self.window)
        self._n = 0
        self.ratio: float | None = None  # the last window's estimate
        self.windows = 0
        self.warned = False

    def add(self, chi2: float, dof: float, converged: bool) -> str | None:
        """One fit; a message (once) when a full window's noise ratio is off by more than the tolerance."""
        if not converged or not dof > 0 or not math.isfinite(chi2):
            return None
        self._red[self._n] = chi2 / dof
        self._dof[self._n] = dof
        self._n += 1
        if self._n < self.window:
            return None
        self._n = 0
        self.windows += 1
        m = (1.0 - 2.0 / (9.0 * np.median(self._dof))) ** 3
        self.ratio = float(np.sqrt(np.median(self._red) / m))
        if self.warned or abs(self.ratio - 1.0) <= self.tolerance:
            return None
        self.warned = True
        return self.message()

    def summary(self) -> str:
        """One line for a run's summary: the last window's ratio, or why there is none."""
        if self.ratio is None:
            return f"noise check: fewer than {self.window} converged fits, no estimate"
        return (
            f"noise check: data's noise / layout's = {self.ratio:.2f} (sqrt median chi²/dof, last of "
            f"{self.windows} windows of {self.window} converged fits; warns beyond ±{self.tolerance:.0%})"
        )

    def message(self) -> str:
        """The warning for the last window's ratio."""
        n = self.layout.noise * 1e6
        stated = f"{np.median(n[:, :2]):.2f} µT X/Y, {np.median(n[:, 2]):.2f} µT Z"
        r = self.ratio
        if r > 1:
            why = (
                "the layout's noise is too low (or the model misses something: an unsubtracted background, "
                "a magnet closer than about 3 lengths, fast motion), so the reported ± are too small"
            )
        else:
            why = "the layout's noise is too high, so the reported ± are too large"
        return (
            f"the data's noise is {r:.2f} × the layout's ({stated}; chi²/dof of {self.window} converged fits): "
            f"{why}. Measure it with `magloc calibrate background` (its std, divided by √filter) and set each "
            "sensor's noise = [x, y, z] in the layout."
        )
