"""The package's exceptions: one base, each subclass also inherits the matching builtin.

Catch by type, never by message text. Messages follow one template where it fits:
``"Input <name> must be <what>; instead received <value!r>."``
"""


class MaglocError(Exception):
    """Base of every error magloc raises on purpose."""


class InputError(MaglocError, ValueError):
    """Bad user input: a file, an option or a value that cannot be used."""


class ProtocolError(MaglocError, ValueError):
    """The device speaks something this host cannot accept (unknown major version, wrong map)."""


class DeviceError(MaglocError, OSError):
    """The serial port or the board failed: missing port, no answer, lost connection."""


class LocalizationError(MaglocError, RuntimeError):
    """The solver cannot run on this problem (for example fewer measurements than unknowns)."""


class OutputError(MaglocError, OSError):
    """An output file cannot be written (disk full, no permission, folder missing)."""


class MissingExtraError(MaglocError, ModuleNotFoundError):
    """An optional dependency is not installed; the message names the extra that brings it."""


class PermissionDeniedError(MaglocError, PermissionError):
    """The system refuses what was asked for (real-time priority for a user without the right)."""
