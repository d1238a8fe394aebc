"""The virtual board: register-level MLX90393/TCA9548A emulators and a runner.

The modules in this directory are written in the MicroPython ∩ CPython subset and import
each other *flatly* (put this directory on sys.path), because ``vboard_main.py`` runs them
under the ``micropython`` unix port next to the real firmware. Never flashed to a board.
"""
