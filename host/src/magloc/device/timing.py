"""How long one firmware scan cycle takes, from the bus traffic and the MLX90393 conversion time.

The model of ``benchmarks/firmware.py`` (which measures it on the virtual board) and of the
single-measurement scan loop in firmware/scanner.py (must match them):

1. SM pass: per channel one TCA9548A write (start, address, mask, stop: 20 clocks), per sensor an SM
   with its status byte (39 clocks);
2. wait until the conversion started by the *first* SM is done (the pass itself hides most of it);
   the RM pass may start ``19`` clocks early, the time its first address and command take;
3. RM pass: per channel one mux write, per sensor an RM of X, Y, Z with status (93 clocks).

Conversion time (MLX90393 datasheet Rev003, Table 7), X, Y and Z, no temperature::

    T_CONV = T_STBY + T_ACTIVE + 3 · (2 + 2**DIG_FILT) · 2**OSR · 64 µs,   T_STBY 500 µs, T_ACTIVE 8 µs

The firmware waits ``margin`` × T_CONV (default 1.10: the oscillator's ±5 % trim and ±5 % drift), so a
nominal chip's cycle is a little longer than the bare sum. Times in µs.
"""

from __future__ import annotations

from magloc.noise import conversion_units

__all__ = ["conversion_us", "cycle_us", "T_ACTIVE_US", "T_STBY_US", "WAIT_MARGIN"]

# Bus clocks per transaction (must match benchmarks/firmware.py's topology minimum).
_MUX_CLOCKS = 20
_SM_CLOCKS = 39
_RM_CLOCKS = 93
_RM_LEAD_CLOCKS = 19  # must match firmware/scanner.py rm_lead
T_STBY_US = 500.0  # datasheet Rev003 Table 7, IDLE -> STBY, nominal (400-600)
T_ACTIVE_US = 8.0
WAIT_MARGIN = 1.10


def conversion_us(osr: int, dig_filt: int, n_axes: int = 3) -> float:
    """Nominal single-measurement conversion time of ``n_axes`` magnetic axes, µs (datasheet Rev003, Table 7)."""
    return T_STBY_US + T_ACTIVE_US + n_axes * 64.0 * conversion_units(osr, dig_filt)


def cycle_us(
    n_sensors: int, n_channels: int, osr: int, dig_filt: int, *, freq: int = 400_000, margin: float = WAIT_MARGIN
) -> float:
    """One scan cycle, µs: SM pass, the conversion wait not hidden by it, RM pass (module docstring).

    >>> round(cycle_us(20, 5, 0, 2))  # the built-in 4x5 board: bus-bound, 140 cycles/s
    7100
    """
    clock = 1e6 / freq
    sm_pass = (n_channels * _MUX_CLOCKS + n_sensors * _SM_CLOCKS) * clock
    rm_pass = (n_channels * _MUX_CLOCKS + n_sensors * _RM_CLOCKS) * clock
    first_sm = (_MUX_CLOCKS + _SM_CLOCKS) * clock
    ready = first_sm + margin * conversion_us(osr, dig_filt) - _RM_LEAD_CLOCKS * clock
    return max(sm_pass, ready) + rm_pass
