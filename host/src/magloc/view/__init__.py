"""The live browser view: ``magloc view`` and ``--view`` on run, replay and demo.

- :mod:`magloc.view.slot`: the latest-value slot the pipeline overwrites (its only hook).
- :mod:`magloc.view.messages`: what the page is sent (the array once, then display frames; K magnets).
- :mod:`magloc.view.server`: the aiohttp server in its own thread (read-only, same-origin, capped).
- :mod:`magloc.view.launch`: the command-line options and starting the server beside a pipeline.
- ``static/``: the page; ``three.bundle.js`` is built from host/web (``make view-bundle``), committed.
"""

from magloc._lazy import exports

_EXPORTS = {
    "ViewServer": "server",
    "LatestSlot": "slot",
    "start_view": "launch",
    "TruthTrack": "messages",
    "frame_message": "messages",
    "layout_message": "messages",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
