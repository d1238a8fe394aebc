"""The simulator: a layout, a magnet and a path in; fields, MLX90393 counts and host samples out.

Two levels:

- :func:`sensor_fields` gives the *true* field each sensor sees at every time step, in T and in the
  sensor's own axes, shape (T, S, 3). It includes the Earth field and per-sensor placement, gain
  and offset errors, but no noise or quantization. This is the entry point for the virtual board:
  its emulator encodes these fields into counts itself.
- :func:`simulate` adds the MLX90393 measurement (:mod:`magloc.sim.sensor`: noise by OSR and
  DIG_FILT, quantization by GAIN_SEL and RES, int16 saturation) and the firmware moving average,
  and returns a :class:`Simulation` with the counts, the host-side samples in µT and the truth.
  :func:`write_simulation` writes the samples and truth CSVs with :mod:`magloc.tables`.

Units: SI in the API (m, T, s); the CSV files use mm and µT (the engine's formats). The same seed
gives the same output, bit for bit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.localize.fit.dipole import to_sensor_frame
from magloc.sim.magnet import Source, source_from_layout
from magloc.sim.paths import MagnetPath
from magloc.sim.sensor import SensorConfig, count_limits, measure, moving_average, to_field_ut

__all__ = [
    "EARTH_FIELD",
    "ErrorSizes",
    "SensorErrors",
    "Simulation",
    "sensor_config",
    "rotation_matrices",
    "sensor_fields",
    "simulate",
    "write_simulation",
]

# A mid-latitude Earth field in the array frame, T (about 48 µT, 65° inclination). An example
# value, not a location's; pass your own vector.
EARTH_FIELD = np.array([0.0, 20e-6, -44e-6])


def rotation_matrices(angles: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) from rotation vectors (n, 3) in rad (Rodrigues)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(np.asarray(angles, float).reshape(-1, 3)).as_matrix()


@dataclass(frozen=True)
class ErrorSizes:
    """How wrong a simulated set-up is: the RMS sizes the error models draw from, in the units of the
    ``magloc simulate`` options named below. :meth:`SensorErrors.random` uses the first four,
    :meth:`magloc.sim.tracked.SetupErrors.random` all of them."""

    offset_ut: float = 0.0  # per-sensor offset per axis, µT RMS (--offset)
    gain: float = 0.0  # per-sensor gain per axis, relative RMS (--gain-error)
    position_mm: float = 0.0  # per-sensor placement per coordinate, mm RMS (--placement)
    misalignment_deg: float = 0.0  # per-sensor mounting rotation, degrees RMS of its angle (--tilt)
    cross_axis: float = 0.0  # per-sensor cross-axis sensitivity, relative RMS (--cross-axis)
    registration_deg: float = 0.0  # rotation between the array and the tracker, degrees (--registration)
    registration_mm: float = 0.0  # translation between them, mm
    along_mm: float = 0.0  # tracked point ahead of the magnet centre, mm (--tool-offset)
    across_mm: float = 0.0  # tracked point off the magnet's axis, mm (--tool-across)
    tilt_deg: float = 0.0  # magnetic axis tilted from the tracked axis, degrees (--tool-tilt)
    moment: float = 0.0  # true moment / layout moment − 1 (--moment-error)
    drift_ut: float = 0.0  # slow drift each sensor group shares, µT RMS (--drift)


@dataclass(frozen=True)
class SensorErrors:
    """What the real array does differently from its layout file.

    Attributes
    ----------
    offset : ndarray, shape (S, 3)
        Additive offset per sensor axis, T (sensor axes).
    gain : ndarray, shape (S, 3)
        Multiplicative gain per sensor axis (1 = exact).
    position : ndarray, shape (S, 3)
        Placement error, m: the sensor really sits at ``layout.positions + position``.
    rotation : ndarray, shape (S, 3, 3)
        Mounting error: the sensor really measures ``rotation[s] @ (nominal sensor-frame field)``.
    """

    offset: np.ndarray
    gain: np.ndarray
    position: np.ndarray
    rotation: np.ndarray

    @classmethod
    def none(cls, n_sensors: int) -> SensorErrors:
        """No errors."""
        z = np.zeros((n_sensors, 3))
        return cls(z, np.ones((n_sensors, 3)), z.copy(), np.broadcast_to(np.eye(3), (n_sensors, 3, 3)).copy())

    @classmethod
    def random(cls, n_sensors: int, rng: np.random.Generator, sizes: ErrorSizes) -> SensorErrors:
        """Errors drawn as independent Gaussians of the per-sensor ``sizes`` (offset, gain and placement
        per component; the mounting rotation's vector isotropic, its angle of the given RMS)."""
        S = n_sensors
        return cls(
            rng.standard_normal((S, 3)) * sizes.offset_ut * 1e-6,
            1.0 + rng.standard_normal((S, 3)) * sizes.gain,
            rng.standard_normal((S, 3)) * sizes.position_mm * 1e-3,
            rotation_matrices(rng.standard_normal((S, 3)) * np.radians(sizes.misalignment_deg) / np.sqrt(3)),
        )


def sensor_fields(
    layout,
    path: MagnetPath | Sequence[MagnetPath],
    source: Source | Sequence[Source] | None = None,
    *,
    errors: SensorErrors | None = None,
    earth: np.ndarray | None = None,
) -> np.ndarray:
    """True field at each sensor for every pose of the path, in each sensor's own axes.

    This is the per-time-step API for the virtual board.

    Parameters
    ----------
    layout : magloc.layout.Layout
        The array (positions, rotations, moment).
    path : MagnetPath, or a sequence of K of them
        T poses (m, unit axis); with K paths (one per magnet, same T) the fields are summed.
    source : PointDipole, Cylinder or FiniteMagnet, or a sequence of K of them, optional
        Default: each magnet of the layout with its own model.
    errors : SensorErrors, optional
        Placement, mounting, gain and offset errors (default none).
    earth : ndarray, shape (3,), optional
        Uniform background field in the array frame, T (default none).

    Returns
    -------
    ndarray, shape (T, S, 3)
        Flux density in T, sensor axes, ``(gain · R_err · R_s · B_array) + offset``.

    Examples
    --------
    >>> from magloc.layout import Layout
    >>> from magloc.sim.paths import static
    >>> B = sensor_fields(Layout.grid(4, 5, 0.030), static([0, 0, 0.03], n=2))
    >>> B.shape
    (2, 20, 3)
    """
    paths = [path] if isinstance(path, MagnetPath) else list(path)
    if source is None:
        sources = [source_from_layout(layout.single(k), "layout") for k in range(min(len(paths), layout.n_magnets))]
    else:
        sources = list(source) if isinstance(source, (list, tuple)) else [source]
    if len(sources) != len(paths) or len({p.position.shape for p in paths}) != 1:
        msg = f"Input paths and sources must pair up with equal lengths; instead received {len(paths)} paths, "
        raise InputError(msg + f"{len(sources)} sources.")
    S = layout.n_sensors
    pos = np.asarray(layout.positions, float)
    if errors is not None:
        pos = pos + errors.position
    B = sum(src.field(pos, p.position, p.axis) for src, p in zip(sources, paths, strict=True))  # (T, S, 3)
    if earth is not None:
        B = B + np.asarray(earth, float).reshape(3)
    B = to_sensor_frame(B, layout.rotations)
    if errors is not None:
        if errors.offset.shape != (S, 3):
            msg = f"Input errors must be for {S} sensors; instead received shape {errors.offset.shape!r}."
            raise InputError(msg)
        B = np.einsum("sij,tsj->tsi", errors.rotation, B) * errors.gain + errors.offset
    return B


def sensor_config(layout, noise=None) -> SensorConfig:
    """The MLX90393 settings of a layout's ``[array.mlx]`` table as a :class:`SensorConfig`."""
    mlx = (layout.array or {}).get("mlx", {})
    kw = {k: mlx[k] for k in ("gain_sel", "res", "osr", "dig_filt") if mlx.get(k) is not None}
    if noise is not None:
        kw["noise"] = noise
    return SensorConfig(**kw)


@dataclass(frozen=True)
class Simulation:
    """What :func:`simulate` produced.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time, s.
    counts : ndarray, shape (T, S, 3), int64
        Decoded, saturated, moving-average-filtered counts as the firmware sends them (sensor axes).
    field_ut : ndarray, shape (T, S, 3)
        The host's samples: ``counts × lsb``, µT, sensor axes.
    saturated : ndarray, shape (T, S), bool
        An axis of the latest conversion sat at its rail (status SATURATED).
    truth : MagnetPath, or a list of K
        The poses (as ``path`` was given).
    config : SensorConfig
    window : int
        Moving-average window W.
    """

    t: np.ndarray
    counts: np.ndarray
    field_ut: np.ndarray
    saturated: np.ndarray
    truth: MagnetPath
    config: SensorConfig
    window: int


def simulate(
    layout,
    path: MagnetPath | Sequence[MagnetPath],
    source: Source | str = "layout",
    *,
    config: SensorConfig | None = None,
    window: int = 1,
    errors: SensorErrors | None = None,
    earth: np.ndarray | None = None,
    seed: int | None = 0,
) -> Simulation:
    """Simulate a recording: true fields, one noisy MLX90393 conversion per step, firmware filter.

    Parameters
    ----------
    layout : magloc.layout.Layout
    path : MagnetPath, or a sequence of K (one per magnet of the layout, in its order)
        One pose per sample period.
    source : PointDipole, Cylinder, FiniteMagnet, a sequence of K of them, or {'dipole', 'cylinder', 'layout'}
        The magnet(s) (strings build them from the layout's magnet tables; 'layout' takes each one's model).
    config : SensorConfig, optional
        Default: the layout's ``[array.mlx]`` settings with the default noise table.
    window : int
        Firmware moving-average window W (1 = off).
    errors, earth
        As in :func:`sensor_fields`.
    seed : int or None
        Noise seed; ``None`` gives a noise-free (quantized only) simulation.

    Returns
    -------
    Simulation
    """
    if isinstance(source, str):
        if isinstance(path, MagnetPath):
            source = source_from_layout(layout, source)
        else:
            source = [source_from_layout(layout.single(k), source) for k in range(len(path))]
    config = sensor_config(layout) if config is None else config
    B = sensor_fields(layout, path, source, errors=errors, earth=earth)
    rng = None if seed is None else np.random.default_rng(seed)
    raw = measure(B * 1e6, config, rng)
    lo, hi = count_limits(config.res)
    saturated = np.any((raw <= lo) | (raw >= hi), axis=-1)
    counts = moving_average(raw, window)
    t = path.t if isinstance(path, MagnetPath) else path[0].t
    truth = path if isinstance(path, MagnetPath) else list(path)
    return Simulation(t, counts, to_field_ut(counts, config), saturated, truth, config, window)


def write_simulation(sim: Simulation, layout, samples_path, truth_path=None) -> None:
    """Write the samples CSV (µT) and, if asked, the truth CSV (mm) in the engine's formats."""
    from magloc import tables  # the project's one CSV reader/writer

    tables.write_samples(samples_path, sim.t, sim.field_ut * 1e-6, layout.ids)
    if truth_path is not None:
        if isinstance(sim.truth, MagnetPath):
            labels = None if layout.magnet_labels == ("0",) else layout.magnet_labels[:1]
            pos, ax = sim.truth.position, sim.truth.axis
            if labels is not None:
                pos, ax = pos[:, None], ax[:, None]
        else:
            labels = layout.magnet_labels[: len(sim.truth)]
            pos = np.stack([p.position for p in sim.truth], axis=1)
            ax = np.stack([p.axis for p in sim.truth], axis=1)
        tables.write_truth(truth_path, sim.t, pos, ax, labels)
