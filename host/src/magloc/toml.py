"""The package's TOML files (layout, background, calibration): reading with clear errors, writing.

Reading uses :mod:`tomllib`; values are formatted here by hand (tomllib only reads), for the types
those files hold. Write the files with :func:`magloc.atomicio.write_text_atomic`.
"""

from __future__ import annotations

import tomllib

import numpy as np

from magloc.errors import InputError

__all__ = ["format_value", "load", "load_versioned", "sensor_table"]


def load(path, kind: str) -> dict:
    """The TOML document in ``path``; an InputError naming the file and the ``kind`` of file otherwise."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise InputError(f"{path}: cannot read {kind} file ({exc.strerror}).") from exc
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:  # tomllib would raise it bare (a traceback for random bytes)
        line = raw.count(b"\n", 0, exc.start) + 1
        raise InputError(f"{path}: line {line}: not a text file (byte 0x{raw[exc.start]:02x} is not UTF-8).") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: not valid TOML ({exc}).") from exc


def load_versioned(path, kind: str) -> dict:
    """Like :func:`load`, for files that start ``format = "magloc-<kind>"`` and ``version = 1``."""
    doc = load(path, kind)
    fmt = f"magloc-{kind}"
    if doc.get("format") != fmt:
        raise InputError(f'{path}: input format must be "{fmt}"; instead received {doc.get("format")!r}.')
    if doc.get("version") != 1:
        raise InputError(f"{path}: input version must be 1; instead received {doc.get('version')!r}.")
    return doc


def format_value(v) -> str:
    """A TOML value: bool, int, float (12 decimals), str, or a (nested) list/array of those."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(round(float(v), 12))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(format_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {v!r} to TOML")


def sensor_table(sensor_id, *entries: str) -> list[str]:
    """The lines of one ``[[sensor]]`` table (after a blank line): its ``id``, then ``entries`` as given.

    The layout, background and calibration files all key their per-sensor tables by ``id`` this way.
    """
    return ["", "[[sensor]]", f"id = {int(sensor_id)}", *entries]
