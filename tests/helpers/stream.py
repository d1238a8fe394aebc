"""A recording of a simulated path, as `magloc run --record` writes it, without the virtual board.

The bytes are the protocol's (SPEC §3): a HELLO of the layout's settings (wiring, MLX90393 settings,
filter) and one DATA frame per cycle with the simulated field plus white noise of the layout's σ,
quantized to the chip's LSB. Seconds to make instead of minutes, so replay tests can use paths long
enough for the motion filter and the smoother to matter.
"""

from __future__ import annotations

import numpy as np

from magloc.device.flash import firmware_config, validate_config
from magloc.localize.fit.superposition import predict_joint
from magloc.wire import protocol as P
from magloc.wire.recording import RecordingWriter

LSB_UT = (0.15, 0.242)  # X/Y and Z at gain_sel 7, res 0 (as the firmware's HELLO says)


def hello(layout) -> bytes:
    cfg = validate_config(firmware_config(layout))
    info = {
        "proto": [1, 2],
        "fw": "test",
        "board": "test",
        "sensors": [[s["id"], s["mux"], s["channel"], s["address"]] for s in firmware_config(layout)["sensors"]],
        "mlx": {**cfg["mlx"], "hallconf": 12},
        "lsb_ut": list(LSB_UT),
        "filter": cfg["filter"],
        "period_us": cfg["period_us"],
        "tconv_us": 2000,
        "ticks_bits": 30,
    }
    return P.frame(P.encode_hello(info))


def write_recording(path, layout, position, axis, rng, period_us: int = 7100, layout_name=None):
    """Write ``position``, ``axis`` (F, K, 3) m / unit, one row per cycle every ``period_us``, as a
    recording at ``path``; returns the cycles' firmware times (F,) s. Noise: the layout's σ per axis."""
    F, K = position.shape[:2]
    field = predict_joint(layout, position, axis, np.broadcast_to(layout.moments, (F, K)))  # T, sensor axes
    field = field + rng.normal(size=field.shape) * layout.noise
    scan = [int(s["id"]) for s in firmware_config(layout)["sensors"]]  # the firmware's scan order
    row = {int(i): k for k, i in enumerate(layout.ids)}
    lsb = np.array([LSB_UT[0], LSB_UT[0], LSB_UT[1]])
    raw = np.clip(np.round(field[:, [row[i] for i in scan]] * 1e6 / lsb), -32768, 32767).astype("<i2")
    status = bytes(len(scan))
    out = [hello(layout)]
    for f in range(F):
        out.append(P.frame(P.encode_data(f, f * period_us, 5000, 0, status, raw[f].tobytes())))
    with RecordingWriter(path, layout=layout_name) as w:
        w.write(b"".join(out))
    return np.arange(F) * period_us * 1e-6
