"""Synthetic recordings of the built-in 4x5 board while it warms up (no firmware: HELLO, DATA and TEMP frames
built with the host's encoders), with each sensor's offset drifting by known coefficients.

The drift is ``c1 (T - 25) + c2 (T - 25)**2`` per sensor and axis (T/°C, T/°C²); the temperature rises
linearly from ``t0`` to ``t1`` over the frames (each sensor a fixed fraction of a degree apart, as chips on
one board are) and is sent every ``temp_every`` cycles as the firmware does (SPEC §3.5: after the DATA of
the cycle that measured it, 0.01 °C).
"""

from __future__ import annotations

import numpy as np

from magloc.device.flash import DEFAULT_LAYOUT, firmware_config, validate_config
from magloc.layout import load_layout
from magloc.localize.fit.unknowns import predict
from magloc.wire import protocol as P
from magloc.wire.recording import RecordingWriter

LAYOUT = load_layout(DEFAULT_LAYOUT)
WIRING = firmware_config(LAYOUT)["sensors"]  # scan order
CFG = validate_config(firmware_config(LAYOUT))
N = LAYOUT.n_sensors
LSB_UT = (0.15, 0.242)  # GAIN 7, RES 0
PERIOD_US = 7100
T_REF = 25.0
EARTH = np.array([20e-6, -5e-6, 40e-6])  # T, uniform (array frame)


def drift_coefficients(seed: int, scale_ut: float = 2.5):
    """(S, 3, 2) T/°C^k: c1 up to ``scale_ut`` µT/°C, c2 up to a tenth of it per °C², uniform, seeded."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-1, 1, (N, 3, 2)) * scale_ut * 1e-6
    c[..., 1] *= 0.1
    return c


def temperatures(frames: int, t0: float, t1: float, seed: int) -> np.ndarray:
    """(F, S) °C: a linear warm-up, each sensor up to 0.3 °C off the board's mean."""
    spread = np.random.default_rng(seed + 7).uniform(-0.3, 0.3, N)
    return np.linspace(t0, t1, frames)[:, None] + spread[None, :]


def field(frames: int, temp, coef, *, poses=None, seed: int = 0, noise: float = 1.0):
    """(F, S, 3) T as the sensors read it: Earth + drift(T) (+ the magnet at ``poses`` = (position, axis)) + noise
    (``noise`` times the layout's)."""
    rng = np.random.default_rng(seed + 11)
    x = temp - T_REF
    drift = coef[..., 0][None] * x[..., None] + coef[..., 1][None] * (x**2)[..., None]
    B = np.broadcast_to(EARTH, (frames, N, 3)) + drift
    if poses is not None:
        pos, axis = poses
        B = B + predict(LAYOUT.positions, LAYOUT.rotations, pos, axis, LAYOUT.moment)
    return B + rng.normal(size=B.shape) * LAYOUT.noise * noise


def magnet_poses(frames: int, seed: int):
    """(position (F, 3) m, axis (F, 3) unit): over the array at z 20–50 mm."""
    rng = np.random.default_rng(seed + 3)
    xy = np.abs(LAYOUT.positions[:, :2]).max(axis=0)
    pos = np.column_stack(
        [rng.uniform(-xy[0], xy[0], frames), rng.uniform(-xy[1], xy[1], frames), rng.uniform(0.02, 0.05, frames)]
    )
    axis = rng.normal(size=(frames, 3))
    return pos, axis / np.linalg.norm(axis, axis=1, keepdims=True)


def hello(temp_every: int) -> bytes:
    info = {
        "proto": [1, 3],
        "fw": "t",
        "board": "b",
        "sensors": [[s["id"], s["mux"], s["channel"], s["address"]] for s in WIRING],
        "mlx": {**CFG["mlx"], "hallconf": 12},
        "lsb_ut": list(LSB_UT),
        "filter": CFG["filter"],
        "period_us": CFG["period_us"],
        "tconv_us": 2000,
        "ticks_bits": 30,
        "temp_every": temp_every,
    }
    return P.frame(P.encode_hello(info))


def write_recording(path, B, temp, temp_every: int = 10) -> None:
    """A .mlrec of the cycles ``B`` (F, S, 3) T in layout order, with TEMP frames of ``temp`` (F, S) °C."""
    order = [LAYOUT.index_of(s["id"]) for s in WIRING]  # scan order → layout rows
    lsb = np.array([LSB_UT[0], LSB_UT[0], LSB_UT[1]])
    counts = np.clip(np.round(B[:, order, :] * 1e6 / lsb), -32768, 32767).astype("<i2")
    with RecordingWriter(path, port="synthetic", force=True) as rec:
        rec.write(hello(temp_every), t_ns=0)
        for k in range(len(B)):
            chunk = P.frame(P.encode_data(k, k * PERIOD_US, 5000, 0, bytes(N), counts[k].tobytes()))
            if temp_every and k % temp_every == 0:
                chunk += P.frame(P.encode_temp(k, np.round(temp[k, order] * 100).astype(int)))
            rec.write(chunk, t_ns=(k + 1) * PERIOD_US * 1000)
