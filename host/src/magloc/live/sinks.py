"""Where live poses go: CSV or JSON lines (file or stdout) and UDP JSON datagrams.

Units at this edge: mm, unit axis, degrees, µT (stated in the CSV header comment and in every JSON
object's key names).
"""

from __future__ import annotations

import json
import math
import socket
import sys

from magloc.errors import InputError
from magloc.samples import POSE_COLUMNS

__all__ = ["LIVE_COLUMNS", "PoseSink", "UdpSink", "parse_udp", "pose_dict"]

LIVE_COLUMNS = ("seq", *POSE_COLUMNS, "t_us", "n_valid", "latency_ms")
_HEADER = (
    "# magloc live poses: seq cycle number; t [s] firmware time since restart; x,y,z [mm]; "
    "mx,my,mz unit axis south->north; sigma_pos [mm], sigma_angle [deg] 1-sigma RMS; residual_rms [uT]; "
    "moment [A m^2]; t_us raw firmware timestamp [us]; latency_ms frame arrival to pose [ms]; "
    "converged=0 rows have nan pose"
)


def _f(v, nd):
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def pose_dict(rec) -> dict:
    """A :class:`magloc.live.pipeline.PoseRecord` in edge units, keyed as ``LIVE_COLUMNS``."""
    sol = rec.solution
    ok = bool(sol.status[0] > 0)
    p = sol.position[0] * 1e3
    a = sol.axis[0]
    nan = float("nan")
    return {
        "seq": rec.seq,
        "t": round(rec.t, 6),
        "x": _f(p[0] if ok else nan, 5),
        "y": _f(p[1] if ok else nan, 5),
        "z": _f(p[2] if ok else nan, 5),
        "mx": _f(a[0] if ok else nan, 7),
        "my": _f(a[1] if ok else nan, 7),
        "mz": _f(a[2] if ok else nan, 7),
        "sigma_pos": _f(sol.sigma_position[0] * 1e3 if ok else nan, 5),
        "sigma_angle": _f(math.degrees(sol.sigma_angle[0]) if ok else nan, 5),
        "residual_rms": _f(sol.residual_rms[0] * 1e6, 5),
        "iterations": int(sol.iterations[0]),
        "converged": int(ok),
        "moment": _f(sol.moment[0], 9),
        "chi2": _f(sol.chi2[0], 4),
        "status": int(sol.status[0]),
        "t_us": rec.t_us,
        "n_valid": rec.n_valid,
        "latency_ms": _f(rec.latency * 1e3, 3),
    }


class PoseSink:
    """Write poses as CSV (``fmt='csv'``) or JSON lines (``fmt='jsonl'``) to a path or ``-``."""

    def __init__(self, dest: str = "-", fmt: str = "csv"):
        if fmt not in ("csv", "jsonl"):
            raise InputError(f"Input format must be one of ('csv', 'jsonl'); instead received {fmt!r}.")
        self.fmt = fmt
        if dest in (None, "-"):
            self._fh, self._close = sys.stdout, False
        else:
            try:
                self._fh, self._close = open(dest, "w", encoding="utf-8", newline=""), True
            except OSError as exc:
                raise InputError(f"{dest}: cannot write poses ({exc.strerror})") from exc
        self.rows = 0

    def write(self, d: dict) -> None:
        if self.rows == 0 and self.fmt == "csv":
            # The header comes with the first pose, so a run that fails at start writes nothing.
            self._fh.write(_HEADER + "\n" + ",".join(LIVE_COLUMNS) + "\n")
        if self.fmt == "csv":
            self._fh.write(",".join("nan" if d[c] is None else str(d[c]) for c in LIVE_COLUMNS) + "\n")
        else:
            self._fh.write(json.dumps(d) + "\n")
        self._fh.flush()
        self.rows += 1

    def close(self) -> None:
        if self._close:
            self._fh.close()


def parse_udp(spec: str) -> tuple[str, int]:
    """``HOST:PORT`` or ``PORT`` (host 127.0.0.1) to an address tuple."""
    host, _, port = spec.rpartition(":")
    host = host or "127.0.0.1"
    try:
        num = int(port)
        if not 0 < num < 65536:
            raise ValueError
    except ValueError:
        raise InputError(f"Input --udp must be HOST:PORT or PORT; instead received {spec!r}.") from None
    return host, num


class UdpSink:
    """Send each pose as one UDP datagram of JSON (for a control loop); never blocks, never raises."""

    def __init__(self, spec: str):
        self.addr = parse_udp(spec)
        try:
            info = socket.getaddrinfo(self.addr[0], self.addr[1], type=socket.SOCK_DGRAM)[0]
        except socket.gaierror as exc:
            raise InputError(f"Input --udp host {self.addr[0]!r} cannot be resolved: {exc}") from exc
        self._sock = socket.socket(info[0], socket.SOCK_DGRAM)
        self._sock.setblocking(False)
        self._target = info[4]
        self.sent = 0
        self.errors = 0

    def write(self, d: dict) -> None:
        try:
            self._sock.sendto(json.dumps(d).encode(), self._target)
            self.sent += 1
        except OSError:
            self.errors += 1  # nobody listening yet, or the buffer is full: a control loop wants fresh data

    def close(self) -> None:
        self._sock.close()
