"""The one place for what differs between MicroPython and CPython (host tests, virtual board).

``const``: MicroPython's compiler folds ``_NAME = const(x)`` by the bare name ``const`` wherever it
comes from, so ``from compat import const`` keeps that on a board; CPython gets the identity.
"""

try:
    from micropython import const
except ImportError:  # CPython

    def const(x):
        return x
