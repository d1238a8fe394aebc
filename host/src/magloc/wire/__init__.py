"""The wire between board and host: the framed msgpack protocol, cycle alignment, recordings.

* :mod:`magloc.wire.protocol`: frame types, status bits and encoders (must match protocol/SPEC.md).
* :mod:`magloc.wire.framing`: the byte-stream decoder (COBS, CRC, schema) with counted rejections.
* :mod:`magloc.wire.align`: one whole, correctly ordered cycle per frame; the first partial cycle dropped.
* :mod:`magloc.wire.recording`: the ``.mlrec`` file (every byte with its host receive time).
"""

from magloc._lazy import exports

_EXPORTS = {
    "FrameDecoder": "framing",
    "CycleAligner": "align",
    "Cycle": "align",
    "SensorMap": "align",
    "RecordingWriter": "recording",
    "iter_chunks": "recording",
    "is_recording": "recording",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
