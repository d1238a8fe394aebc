"""The one hook between the pipeline and the view: a latest-value slot the pipeline overwrites.

``put`` is a single attribute store (atomic under the GIL): no lock, no queue, no copy, so the
tracker never waits for the view, however slow or absent the browser. The view reads the newest item
at its display rate and skips whatever was overwritten in between.
"""

from __future__ import annotations

__all__ = ["LatestSlot"]


class LatestSlot:
    """Holds the newest item put and how many were put (the reader sees whether it is new)."""

    __slots__ = ("_latest",)

    def __init__(self):
        self._latest = (0, None)

    def put(self, item) -> None:
        """Overwrite the slot (called by the pipeline for every solved cycle)."""
        n, _ = self._latest
        self._latest = (n + 1, item)

    def latest(self) -> tuple[int, object]:
        """``(count, item)``: the number of puts so far and the newest item (None before the first)."""
        return self._latest
