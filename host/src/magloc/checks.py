"""Validation of command-line values, with the package's one message template."""

from __future__ import annotations

import math

import numpy as np

from magloc.errors import InputError

__all__ = ["floats"]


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
