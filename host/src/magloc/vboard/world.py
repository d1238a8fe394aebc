"""The host side of the virtual board's world map (the config's "vboard" key, firmware/README.md):
what the emulator, which runs under MicroPython without numpy, is given from the host's tables."""

from __future__ import annotations

import numpy as np

from magloc.noise import noise_table

__all__ = ["noise_table_nt", "with_datasheet_noise"]


def noise_table_nt() -> list:
    """The datasheet noise (:func:`magloc.noise.noise_table`) as int nT RMS, nested [OSR][DIG_FILT][axis]."""
    return np.rint(noise_table() * 1e9).astype(int).tolist()


def with_datasheet_noise(world: dict | None) -> dict:
    """A copy of ``world`` whose chips read with the datasheet's per-axis noise (key "noise_table_nt")."""
    w = dict(world or {})
    w["noise_table_nt"] = noise_table_nt()
    return w
