"""magloc: localize a small permanent magnet (5 DOF) from an array of MLX90393 Hall sensors.

SI units are used everywhere inside the package (m, T, A·m²). The command line and the CSV files
use mm, µT and degrees, and say so in their headers.
"""

from magloc.errors import (
    DeviceError,
    InputError,
    LocalizationError,
    MaglocError,
    ProtocolError,
)

__version__ = "0.1.0"

__all__ = [
    "DeviceError",
    "InputError",
    "LocalizationError",
    "MaglocError",
    "ProtocolError",
    "__version__",
]
