"""Background field: the per-sensor mean of a no-magnet recording, and its TOML file.

Background file (``BG.toml``, written by ``magloc calibrate background``)::

    format = "magloc-background"
    version = 1
    frames = 500                  # rows averaged
    [[sensor]]
    id = 0
    field = [12.3, -4.5, 40.1]    # µT, sensor axes: subtracted from every sample
    std = [0.21, 0.20, 0.22]      # µT, row-to-row standard deviation (informational)

It holds whatever the sensors read without the magnet: the Earth's and nearby iron's field and the
sensor offsets together. A background estimated jointly with the pose instead is the solver option
``fit_background`` (a uniform field, 3 unknowns per frame).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc import toml
from magloc.atomicio import write_text_atomic
from magloc.errors import InputError
from magloc.layout import Layout
from magloc.tables import Samples

__all__ = ["Background", "dump_background", "load_background", "mean_background"]


@dataclass(frozen=True, eq=False)
class Background:
    """Per-sensor background: ``ids`` (S,), ``field`` and ``std`` (S, 3) in T, ``frames`` averaged."""

    ids: np.ndarray
    field: np.ndarray
    std: np.ndarray
    frames: int


def mean_background(samples: Samples, *, source: str = "samples") -> Background:
    """Mean of a no-magnet recording per sensor and axis (missing values skipped)."""
    n = samples.valid.sum(axis=0)
    if samples.field.shape[0] == 0 or np.any(n == 0):
        empty = samples.ids[n == 0].tolist() if samples.field.shape[0] else samples.ids.tolist()
        raise InputError(f"{source}: no valid rows for sensor(s) {empty}; cannot average a background.")
    with np.errstate(invalid="ignore"):
        mean = np.nanmean(samples.field, axis=0)
        std = np.nanstd(samples.field, axis=0)
    return Background(ids=samples.ids.copy(), field=mean, std=std, frames=int(samples.field.shape[0]))


# A background row-to-row std this many times the layout's noise means the field changed while it
# was recorded (a magnet moving near the array), not noise.
MOVING_FACTOR = 5.0


def background_moving(bg: Background, layout: Layout) -> str | None:
    """A warning if the field varied far beyond the layout's noise during the recording, else None."""
    noise = np.asarray(layout.noise, float)
    noise = noise[:, None] if noise.ndim == 1 else noise  # (S,) or per axis (S, 3)
    ratio = (bg.std / noise).max(axis=1)  # (S,) worst axis per sensor, in units of its noise
    bad = np.flatnonzero(ratio > MOVING_FACTOR)
    if bad.size == 0:
        return None
    worst = int(bad[np.argmax(ratio[bad])])
    return (
        f"the field changed while the background was recorded: {bad.size} of {layout.n_sensors} sensors vary "
        f"by up to {bg.std[worst].max() * 1e6:.1f} µT RMS ({ratio[worst]:.0f}x the layout's noise, sensor id "
        f"{int(layout.ids[worst])}); was a magnet moving near the array? The background includes it."
    )


def dump_background(bg: Background, path) -> None:
    """Write ``bg`` in the format of the module docstring."""
    lines = ['format = "magloc-background"', "version = 1", f"frames = {bg.frames}"]
    for k, sid in enumerate(bg.ids):
        lines += toml.sensor_table(
            sid,
            f"field = {toml.format_value(np.round(bg.field[k] * 1e6, 5))}  # uT",
            f"std = {toml.format_value(np.round(bg.std[k] * 1e6, 5))}  # uT",
        )
    write_text_atomic(path, "\n".join(lines) + "\n")


def sensor_vectors(path, doc, layout: Layout, key: str, default=None, scale=1.0, size=3):
    """(S, size) array of ``[[sensor]] key`` in layout order; sensors absent from the file get ``default``."""
    out = np.full((layout.n_sensors, size), np.nan if default is None else default, dtype=float)
    seen = set()
    for n, s in enumerate(doc.get("sensor", [])):
        sid = s.get("id")
        if sid not in set(layout.ids.tolist()):
            raise InputError(f"{path}: sensor[{n}].id {sid!r} is not in the layout (ids {layout.ids.tolist()}).")
        v = s.get(key, default if default is None else list(np.broadcast_to(default, size)))
        ok = (
            isinstance(v, list)
            and len(v) == size
            and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)
        )
        if not ok or not np.all(np.isfinite(v)):
            raise InputError(
                f"{path}: input sensor id {sid} {key} must be a list of {size} finite numbers; instead received {v!r}."
            )
        out[layout.index_of(sid)] = np.asarray(v, float) * scale
        seen.add(sid)
    missing = [int(i) for i in layout.ids if int(i) not in seen]
    if missing and default is None:
        raise InputError(f"{path}: no {key} for sensor id(s) {missing} of the layout.")
    return out


def load_background(path, layout: Layout) -> Background:
    """Read a background file; its per-sensor fields in the order of ``layout.ids``."""
    doc = toml.load_versioned(path, "background")
    field = sensor_vectors(path, doc, layout, "field", scale=1e-6)
    std = sensor_vectors(path, doc, layout, "std", default=0.0, scale=1e-6)
    return Background(ids=layout.ids.copy(), field=field, std=std, frames=int(doc.get("frames", 0)))
