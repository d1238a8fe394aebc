"""The MLX90393 as it measures: sensitivity, noise, quantization, saturation, and the firmware filter.

Everything here works on fields in µT in each sensor's own axes and on integer counts.

Sensitivity (docs/hardware.md §5, closed form shared by the driver and the emulator)::

    sens = base × gain_factor[GAIN_SEL] × 2**RES      µT/LSB
    base = 0.150 (X, Y), 0.242 (Z); gain_factor = 5, 4, 3, 2.5, 2, 1.667, 1.333, 1

Only HALLCONF = 0xC is modelled.

Output encoding and saturation (docs/hardware.md §6, protocol/SPEC.md §3.2.2): the chip's 16-bit word is
two's complement for RES 0 and 1, ``count + 32768`` for RES 2 and ``count + 16384`` for RES 3. The
count saturates at the rails [-32768, 32767] for RES 0 and 1, and at the usable range of the datasheet
(Rev003 Table 18) for RES 2 (+-22000) and RES 3 (+-11000); these rails MUST match firmware/mlx90393.py
``RAIL_*`` and the virtual board's emulator, magloc/vboard/mp/emu.py. Rounding is to the nearest count,
halves up, as the emulator does.

Noise: :class:`NoiseTable`, indexed by (OSR, DIG_FILT), X/Y and Z separately. Its default is
:meth:`NoiseTable.datasheet`, the one table of :mod:`magloc.noise` (MLX90393 datasheet Rev003,
Figures 2 and 3, read off the plots; about 3.0 / 4.6 µT XY / Z at OSR 0 / DIG_FILT 2 and 0.6 / 0.9 µT
at DIG_FILT 7). :meth:`NoiseTable.constant` replaces it (``magloc simulate --noise``).
Quantization is applied on top (rounding to the nearest count) and is not part of the table.

Firmware moving average (SPEC §3.2.2): the filtered count is the mean of the last W decoded counts
rounded half up, ``(sum + W // 2) // W``; while the window fills it is the mean of the n samples so
far (``(sum + n // 2) // n``, status FILLING).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from magloc.errors import InputError
from magloc.noise import FIGURE_SOURCE, average_noise, noise_table
from magloc.sensitivity import BASE_SENS_UT, GAIN_FACTOR, sensitivity_ut
from magloc.validate import integer

__all__ = [
    "BASE_SENS_UT",
    "GAIN_FACTOR",
    "NoiseTable",
    "SensorConfig",
    "count_limits",
    "decode_word",
    "effective_noise_ut",
    "encode_word",
    "measure",
    "moving_average",
    "quantize",
    "sensitivity_ut",
    "to_field_ut",
]


# (OSR, DIG_FILT) pairs refused by driver practice, not listed in the datasheet (docs/hardware.md §7).
_FORBIDDEN = {(0, 0), (0, 1), (1, 0)}


@dataclass(frozen=True)
class NoiseTable:
    """RMS noise per axis in µT, by OSR (rows 0..3) and DIG_FILT (columns 0..7).

    Parameters
    ----------
    xy, z : ndarray, shape (4, 8)
        RMS noise in µT of the X/Y and of the Z channel (before quantization).
    source : str
        Where the numbers come from, printed in study reports.
    """

    xy: np.ndarray
    z: np.ndarray
    source: str = FIGURE_SOURCE

    @classmethod
    def datasheet(cls) -> NoiseTable:
        """The MLX90393 datasheet Rev003, Figures 2 and 3 table (:func:`magloc.noise.noise_table`), µT."""
        t = noise_table() * 1e6
        return cls(t[:, :, 0], t[:, :, 2], FIGURE_SOURCE)

    @classmethod
    def constant(cls, xy_ut: float, z_ut: float | None = None) -> NoiseTable:
        """The same RMS noise at every setting (``z_ut`` defaults to ``xy_ut``)."""
        z_ut = xy_ut if z_ut is None else z_ut
        return cls(
            np.full((4, 8), float(xy_ut)), np.full((4, 8), float(z_ut)), f"constant {xy_ut:g} µT XY / {z_ut:g} µT Z"
        )

    def sigma_ut(self, osr: int, dig_filt: int) -> np.ndarray:
        """RMS noise (X, Y, Z) in µT, shape (3,)."""
        s_xy, s_z = float(self.xy[osr][dig_filt]), float(self.z[osr][dig_filt])
        return np.array([s_xy, s_xy, s_z])


@dataclass(frozen=True)
class SensorConfig:
    """MLX90393 settings that shape a measurement (HALLCONF = 0xC, TCMP_EN = 0).

    Parameters
    ----------
    gain_sel : int 0..7
    res : tuple of 3 int 0..3
        RES_X, RES_Y, RES_Z.
    osr, dig_filt : int
        OSR 0..3 and DIG_FILT 0..7; the pairs (0, 0), (0, 1), (1, 0) are refused like the chip does.
    noise : NoiseTable
    """

    gain_sel: int = 7
    res: tuple[int, int, int] = (0, 0, 0)
    osr: int = 0
    dig_filt: int = 7
    noise: NoiseTable = field(default_factory=NoiseTable.datasheet)

    def __post_init__(self) -> None:
        integer("gain_sel", self.gain_sel, 0, 7)
        res = self.res
        if isinstance(res, int | np.integer):
            res = (int(res),) * 3
            object.__setattr__(self, "res", res)
        if not isinstance(res, tuple | list | np.ndarray) or len(res) != 3:
            msg = f"Input res must be an int or 3 ints 0..3; instead received {self.res!r}."
            raise InputError(msg)
        object.__setattr__(self, "res", tuple(integer("res", r, 0, 3) for r in res))
        integer("osr", self.osr, 0, 3)
        integer("dig_filt", self.dig_filt, 0, 7)
        if (self.osr, self.dig_filt) in _FORBIDDEN:
            msg = (
                f"Input (osr, dig_filt) must not be one of {sorted(_FORBIDDEN)} (the chip refuses "
                f"them); instead received {(self.osr, self.dig_filt)!r}."
            )
            raise InputError(msg)

    @property
    def sensitivity(self) -> np.ndarray:
        """µT per LSB for X, Y, Z, shape (3,)."""
        return sensitivity_ut(self.gain_sel, self.res)

    @property
    def sigma_ut(self) -> np.ndarray:
        """RMS analog noise (X, Y, Z) in µT from the noise table, shape (3,)."""
        return self.noise.sigma_ut(self.osr, self.dig_filt)


def count_limits(res) -> tuple[np.ndarray, np.ndarray]:
    """Lowest and highest decoded count per axis for the RES setting(s); each shape (3,)."""
    res = np.broadcast_to(np.asarray(res, dtype=int), (3,))
    lo = np.select([res == 2, res == 3], [-22000, -11000], -32768)
    hi = np.select([res == 2, res == 3], [22000, 11000], 32767)
    return lo, hi


def encode_word(counts: np.ndarray, res) -> np.ndarray:
    """The chip's saturated 16-bit output word (uint16 as int64) for signed counts ``(..., 3)``."""
    res = np.broadcast_to(np.asarray(res, dtype=int), (3,))
    c = np.asarray(counts, dtype=np.int64)
    signed = res <= 1
    offset = np.where(res == 2, 32768, np.where(res == 3, 16384, 0))
    lo, hi = count_limits(res)
    word_signed = np.clip(c, -32768, 32767) & 0xFFFF
    word_offset = np.clip(c, lo, hi) + offset
    return np.where(signed, word_signed, word_offset)


def decode_word(word: np.ndarray, res) -> np.ndarray:
    """Firmware decoding of output words to signed counts clamped to int16 (SPEC §3.2.2)."""
    res = np.broadcast_to(np.asarray(res, dtype=int), (3,))
    w = np.asarray(word, dtype=np.int64)
    twos = np.where(w >= 32768, w - 65536, w)
    off = w - np.where(res == 2, 32768, 16384)
    return np.clip(np.where(res <= 1, twos, off), -32768, 32767)


def quantize(field_ut: np.ndarray, config: SensorConfig) -> np.ndarray:
    """Noise-free field (µT, sensor axes, shape (..., 3)) to decoded, saturated counts (int64).

    Rounds to the nearest count (halves up), saturates at the rails, encodes the output word and
    decodes it the way the firmware does.
    """
    counts = np.floor(np.asarray(field_ut, dtype=float) / config.sensitivity + 0.5)
    lo, hi = count_limits(config.res)
    counts = np.clip(counts, lo, hi).astype(np.int64)
    return decode_word(encode_word(counts, config.res), config.res)


def measure(field_ut: np.ndarray, config: SensorConfig, rng: np.random.Generator | None) -> np.ndarray:
    """One conversion per sample: field (µT, sensor axes, shape (..., 3)) + noise -> counts (int64).

    ``rng=None`` gives the noise-free quantized reading.
    """
    b = np.asarray(field_ut, dtype=float)
    if rng is not None:
        b = b + rng.standard_normal(b.shape) * config.sigma_ut
    return quantize(b, config)


def to_field_ut(counts: np.ndarray, config: SensorConfig) -> np.ndarray:
    """Counts (..., 3) to µT, the way the host converts (SPEC §3.2: count × lsb_ut)."""
    return np.asarray(counts, dtype=float) * config.sensitivity


def moving_average(counts: np.ndarray, window: int) -> np.ndarray:
    """The firmware moving average along axis 0: ``(sum + W // 2) // W`` of the last W counts (int64).

    Rounded half up, as the firmware does (protocol/SPEC.md §3.2.2). While fewer than W samples
    exist (FILLING), the result is ``(sum + n // 2) // n`` of the n samples so far.
    ``window = 1`` returns the input unchanged.
    """
    window = integer("window", window, 1, 64)
    c = np.asarray(counts, dtype=np.int64)
    csum = np.cumsum(c, axis=0)
    prev = np.zeros_like(csum)
    if len(c) > window:
        prev[window:] = csum[:-window]
    n = np.minimum(np.arange(1, len(c) + 1), window).reshape((-1,) + (1,) * (c.ndim - 1))
    return (csum - prev + n // 2) // n


def effective_noise_ut(config: SensorConfig, window: int = 1) -> np.ndarray:
    """RMS error (X, Y, Z) in µT of one filtered reading: noise, quantization and the rounding of the mean.

    :func:`magloc.noise.average_noise` of the table's noise and the LSB (its docstring gives the rule).
    """
    return average_noise(config.sigma_ut, config.sensitivity, window)
