"""From a board's bytes to poses, live or from a recording: ``magloc run``, ``record``, ``replay``.

* :mod:`magloc.live.serialport`: finding and opening the board, the reader thread.
* :mod:`magloc.live.pipeline`: decode → align → localize (the :class:`Localizer`) for each cycle.
* :mod:`magloc.live.sinks`: where poses go (CSV/JSON lines, the terminal, UDP).
* :mod:`magloc.live.loop`: the run and record loops, their signals and summaries.
* :mod:`magloc.live.replay`, :mod:`magloc.live.collect`: recordings through the same pipeline.
* :mod:`magloc.live.report`, :mod:`magloc.live.noisecheck`: what the summary says about the board.
* :mod:`magloc.live.thermal`: the sensors' temperature drift removed as each cycle lands (`--thermal`).
"""

from magloc._lazy import exports

_EXPORTS = {
    "Pipeline": "pipeline",
    "Localizer": "pipeline",
    "PoseRecord": "pipeline",
    "PoseSink": "sinks",
    "UdpSink": "sinks",
    "run_live": "loop",
    "record_live": "loop",
    "LiveStats": "loop",
    "replay": "replay",
    "samples_from_recording": "collect",
    "samples_from_live": "collect",
    "open_port": "serialport",
    "find_board": "serialport",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
