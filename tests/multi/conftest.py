"""Fixtures for tests/multi (several magnets at once)."""
