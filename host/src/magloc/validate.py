"""Validation of command-line values, with the package's one message template."""

from __future__ import annotations

import argparse
import difflib
import math

import numpy as np

from magloc.errors import InputError

__all__ = ["floats", "integer", "nearest", "positive_int", "positive_seconds", "show"]


def integer(name: str, value, lo: int, hi: int) -> int:
    """``value`` as an int in ``lo..hi`` (an int or numpy integer, not a bool or a float such as 3.0), or an
    InputError naming ``name`` and the value."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not lo <= int(value) <= hi:
        raise InputError(f"Input {name} must be an integer {lo}..{hi}; instead received {show(value)}.")
    return int(value)


def nearest(name: str, known) -> str:
    """`` (did you mean 'x'?)`` for the closest of ``known`` to ``name``, or an empty string."""
    near = difflib.get_close_matches(str(name), [str(k) for k in known], n=1, cutoff=0.6)
    return f" (did you mean {near[0]!r}?)" if near else ""


def floats(text: str, n: int, name: str, form: str = "") -> np.ndarray:
    """``n`` comma-separated finite numbers from ``text``, or an InputError naming ``name``.

    ``form`` describes the expected value in the message (default: "n comma-separated numbers").
    """
    try:
        v = [float(x) for x in str(text).split(",")]
    except ValueError:
        v = []
    if len(v) != n or not all(math.isfinite(x) for x in v):
        what = form or f"{n} comma-separated numbers"
        raise InputError(f"Input {name} must be {what}; instead received {text!r}.")
    return np.array(v)


def positive_seconds(text: str) -> float:
    """argparse type: a finite duration > 0 s (``--seconds -1`` or ``nan`` would never stop, or stop at once)."""
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds; instead received {text}")
    return v


def positive_int(text: str) -> int:
    """argparse type: an integer ≥ 1 (``--cycles 0``)."""
    try:
        v = int(text)
    except ValueError:
        v = 0
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be a whole number ≥ 1; instead received {text}")
    return v


def show(value) -> str:
    """A value as the user wrote it (no Python or numpy reprs in messages)."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(show(v) for v in value) + "]"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, dict):
        return "a table"
    return "nothing" if value is None else str(value)
