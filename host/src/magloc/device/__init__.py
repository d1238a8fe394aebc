"""The board itself: the firmware files, flashing them with their configuration, and the cycle's timing.

* :mod:`magloc.device.firmware`: where the firmware is (the checkout or the wheel) and its .mpy build.
* :mod:`magloc.device.flash`: the board's config from a layout, ``mpremote`` copy, HELLO checks.
* :mod:`magloc.device.timing`: conversion and cycle times from the MLX90393's datasheet formula (µs).
"""

from magloc._lazy import exports

_EXPORTS = {
    "firmware_dir": "firmware",
    "firmware_files": "firmware",
    "flash": "flash",
    "check_board": "flash",
    "firmware_config": "flash",
    "FlashResult": "flash",
    "conversion_us": "timing",
    "cycle_us": "timing",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
