"""Print the frames of a serial capture or a recording as JSON lines.

FILE is either a raw byte capture of the serial line or a recording made by `magloc record` /
`magloc run --record` (protocol/SPEC.md §8); the format is detected from the file's first bytes.

Each accepted frame is printed as one JSON object (DATA raw counts as integers; add --cycles to
print the aligned cycles instead, with the field in µT in sensor-id order). --summary prints only
the counts: frames by type, rejections by cause (SPEC §2.3) and the alignment counters (SPEC §6:
gaps, duplicates, restarts, ...). A file in which no frame is found is an error (exit 1) that gives
the rejection counts.
"""

from __future__ import annotations

import json
import sys

from magloc.errors import InputError
from magloc.live.loop import counts_text
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder, frame_to_dict
from magloc.wire.recording import is_recording, iter_chunks


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help="raw serial capture or .mlrec recording")
    parser.add_argument(
        "--to-device",
        action="store_true",
        help="the capture holds host-to-device commands (SPEC §4) instead of device output",
    )
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--summary", action="store_true", help="print only the counts, as one JSON object")
    mode.add_argument(
        "--cycles", action="store_true", help="print aligned cycles (field in µT, sensor-id order) instead of frames"
    )


def summarize(dec: FrameDecoder, aligner: CycleAligner, fmt: str) -> dict:
    return {
        "format": fmt,
        "bytes": dec.bytes_in,
        "frames": {P.TYPE_NAMES.get(k, str(k)): v for k, v in sorted(dec.accepted.items())},
        "rejections": dict(dec.rejections),
        "alignment": dict(aligner.counters),
        "buffered_at_end": dec.buffered,
    }


def run(args) -> int:
    try:
        fmt = "recording" if is_recording(args.file) else "raw"
    except OSError as exc:
        raise InputError(f"cannot open {args.file}: {exc.strerror}") from exc
    dec = FrameDecoder(accept=P.COMMAND_TYPES if args.to_device else None)
    aligner = CycleAligner()
    out = sys.stdout

    def warn(msg):
        print(f"magloc: warning: {msg}", file=sys.stderr)

    for t_ns, chunk in iter_chunks(args.file, report=warn):
        frames = dec.feed(chunk)
        t_host = t_ns * 1e-9 if t_ns is not None else float("nan")
        batches = aligner.push(frames, t_host)
        if args.summary:
            continue
        if args.cycles:
            for batch in batches:
                for c in batch:
                    out.write(
                        json.dumps(
                            {
                                "seq": c.seq,
                                "t": round(c.t, 6),
                                "t_host": None if t_ns is None else round(c.t_host, 6),
                                "ids": c.ids.tolist(),
                                "valid": c.valid.tolist(),
                                "status": c.status.tolist(),
                                "field_ut": c.field_ut.round(4).tolist(),
                            }
                        )
                        + "\n"
                    )
        else:
            for fr in frames:
                d = frame_to_dict(fr)
                if t_ns is not None:
                    d["t_host"] = round(t_host, 6)
                out.write(json.dumps(d) + "\n")
    if args.summary:
        out.write(json.dumps(summarize(dec, aligner, fmt)) + "\n")
    if aligner.mismatch:
        warn(aligner.mismatch)
    if dec.version_problem():
        warn(dec.version_problem())
    if not dec.accepted:
        # Empty or garbage: an error, not an empty listing and exit 0 that reads as "all is well".
        rej = {k: v for k, v in dec.rejections.items() if v}
        raise InputError(
            f"{args.file}: no frame found in {dec.bytes_in} bytes ({fmt}); rejected: {counts_text(rej)}"
            + (" (a host-to-device capture? add --to-device)" if not args.to_device and rej.get("type") else "")
        )
    return 0
