"""MLX90393 sensitivity: µT per LSB by GAIN_SEL and RES (datasheet Rev003, Table 14, HALLCONF 0xC).

Beside :mod:`magloc.noise`: the two chip facts a layout needs for its default noise and the host needs
to scale counts, without the simulator. The base is 0.150 µT/LSB for X and Y and 0.242 for Z at
GAIN_SEL 7 (gain factor 1) and RES 0; each RES step doubles it. MUST match docs/hardware.md §5 and the
virtual board's emulator (:mod:`magloc.vboard`).
"""

from __future__ import annotations

import numpy as np

from magloc.validate import integer

__all__ = ["BASE_SENS_UT", "GAIN_FACTOR", "sensitivity_ut"]

BASE_SENS_UT = (0.150, 0.242)  # µT/LSB at GAIN_SEL 7 (1×), RES 0: (X and Y, Z)
GAIN_FACTOR = (5.0, 4.0, 3.0, 2.5, 2.0, 1.667, 1.333, 1.0)


def sensitivity_ut(gain_sel: int, res) -> np.ndarray:
    """µT/LSB for (X, Y, Z): ``base × GAIN_FACTOR[gain_sel] × 2**res``; shape (3,).

    >>> sensitivity_ut(7, 0).tolist()
    [0.15, 0.15, 0.242]
    """
    gain_sel = integer("gain_sel", gain_sel, 0, 7)
    res = np.broadcast_to(np.asarray(res, dtype=int), (3,))
    base = np.array([BASE_SENS_UT[0], BASE_SENS_UT[0], BASE_SENS_UT[1]])
    return base * GAIN_FACTOR[gain_sel] * 2.0**res
