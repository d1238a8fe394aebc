"""The virtual board: the real firmware under the MicroPython unix port on emulated chips, behind a pty.

Two runtimes, two places: this package (``board``: the :class:`~magloc.vboard.board.VirtualBoard` and
its pty, ``world``: the emulated world from the host's tables, ``rp2040_figures``: the CPU cost model's
factor) is CPython; :mod:`magloc.vboard.mp` holds what runs under MicroPython (the chip emulators and
the runner). Never flashed to a board.
"""

from magloc._lazy import exports

_EXPORTS = {
    "VirtualBoard": "board",
    "write_fields": "board",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
