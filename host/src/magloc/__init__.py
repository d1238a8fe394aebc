"""magloc: localize a small permanent magnet (5 DOF) from an array of MLX90393 Hall sensors.

SI units are used everywhere inside the package (m, T, A·m²). The command line and the CSV files
use mm, µT and degrees, and say so in their headers.

The names here are the library's entry points; everything else is reached through its module
(``magloc.wire``: the wire protocol and recordings, ``magloc.localize``: the field model and the fit,
``magloc.live``: the board-to-pose pipeline, ``magloc.device``: firmware and flashing,
``magloc.sim``, ``magloc.studies``, ``magloc.vboard``).
"""

from magloc.errors import (
    DeviceError,
    InputError,
    LocalizationError,
    MaglocError,
    ProtocolError,
)
from magloc.layout import Layout, load_layout
from magloc.localize.fit.solver import FrameResult, Solution
from magloc.localize.solving import solve
from magloc.localize.tracking.tracker import Tracker
from magloc.wire.framing import FrameDecoder


def __getattr__(name: str):
    # __version__ is read from the installed metadata (the one place is pyproject.toml), on first use:
    # importlib.metadata takes longer to import than the rest of this package.
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("magloc")
        except PackageNotFoundError:  # a source tree that was never installed
            return "0+unknown"
    raise AttributeError(f"module 'magloc' has no attribute {name!r}")


__all__ = [
    "DeviceError",
    "FrameDecoder",
    "FrameResult",
    "InputError",
    "Layout",
    "LocalizationError",
    "MaglocError",
    "ProtocolError",
    "Solution",
    "Tracker",
    "__version__",
    "load_layout",
    "solve",
]
