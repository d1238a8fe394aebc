"""Tracking: one magnet frame by frame (:class:`Tracker`), K magnets with their identities kept
(:class:`MultiTracker`, :func:`track`), and the constant-velocity motion filter (``motion``)."""

from magloc._lazy import exports

_EXPORTS = {
    "Tracker": "tracker",
    "track_one_magnet": "tracker",
    "MultiTracker": "multi",
    "TrackStats": "multi",
    "track": "multi",
    "MotionModel": "motion",
    "CVFilter": "motion",
    "posterior_bound": "motion",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
