"""The sensors' thermal drift removed from live cycles (``magloc run``/``replay --thermal``).

Each cycle is corrected at every sensor's latest temperature the aligner holds (TEMP frames, SPEC §3.5,
every ``temp_every`` cycles; between two the last one holds: the board warms by hundredths of a degree in
that time). A chunk's cycles all get the temperatures after the chunk: at most one TEMP period newer.
"""

from __future__ import annotations

import numpy as np

from magloc.localize.calibration.thermal import ThermalDrift

__all__ = ["LiveThermal"]


class LiveThermal:
    """``thermal`` applied to one cycle at a time; counts the readings it could not fully correct.

    ``aligner`` (:class:`magloc.wire.align.CycleAligner`) is the source of the temperatures, set by the
    pipeline that owns it.
    """

    def __init__(self, thermal: ThermalDrift):
        self.thermal = thermal
        self.aligner = None
        self.cycles = 0
        self.missing = 0  # readings without a temperature yet (uncorrected: taken as t_ref)
        self.clamped = 0  # readings outside the fitted span (corrected at its end)

    def correct(self, field, index) -> np.ndarray:
        """(S, 3) ``field`` T (layout order) less the drift; ``index`` maps layout rows to the cycle's id order."""
        temp = None if self.aligner is None else self.aligner.temperature_c
        temp = np.full(len(index), np.nan) if temp is None or len(temp) != len(index) else temp[index]
        missing, clamped = self.thermal.outside(temp)
        self.cycles += 1
        self.missing += missing
        self.clamped += clamped
        return self.thermal.correct(field, temp)

    def summary(self) -> str:
        """One line for the end of a run."""
        th = self.thermal
        n = self.cycles * len(th.ids)
        parts = [
            f"thermal drift removed ({th.t_min:.2f}-{th.t_max:.2f} °C, 0 at {th.t_ref:.2f} °C) in {self.cycles} cycles"
        ]
        if self.missing:
            parts.append(f"{self.missing} of {n} readings before the sensor's first temperature (uncorrected)")
        if self.clamped:
            parts.append(f"{self.clamped} of {n} outside the fitted span (corrected at its end)")
        return "; ".join(parts)
