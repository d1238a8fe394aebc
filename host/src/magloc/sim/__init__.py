"""Simulator: magnet sources, paths, the MLX90393 measurement model and recordings.

See :mod:`magloc.sim.simulate` for the two entry points (`sensor_fields` for the virtual board,
`simulate` for recordings).
"""

from magloc.sim.magnet import Cylinder, PointDipole, source_from_layout
from magloc.sim.paths import MagnetPath, circle, from_truth_csv, grid, line, parse_path, random_volume, static
from magloc.sim.sensor import NoiseTable, SensorConfig, effective_noise_ut, moving_average, sensitivity_ut
from magloc.sim.simulate import (
    EARTH_FIELD,
    ErrorSizes,
    SensorErrors,
    Simulation,
    sensor_config,
    sensor_fields,
    simulate,
    write_simulation,
)

__all__ = [
    "EARTH_FIELD",
    "Cylinder",
    "ErrorSizes",
    "MagnetPath",
    "NoiseTable",
    "PointDipole",
    "SensorConfig",
    "SensorErrors",
    "Simulation",
    "circle",
    "sensor_config",
    "effective_noise_ut",
    "from_truth_csv",
    "grid",
    "line",
    "moving_average",
    "parse_path",
    "random_volume",
    "sensitivity_ut",
    "sensor_fields",
    "simulate",
    "source_from_layout",
    "static",
    "write_simulation",
]
