"""Fixtures for the firmware tests; they live in tests/helpers/firmware.py (import helpers from there, never from
``conftest``, whose module name clashes with other test directories)."""

from helpers.firmware import inproc, mpy32_dir, mpy_dir, vboard  # noqa: F401
