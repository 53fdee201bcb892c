"""floatdock's errors: every error of a bad input is an :class:`InputError`.

The hierarchy (``except floatdock.InputError`` catches every bad-input error; an
``InputError`` is a ``ValueError``, so ``except ValueError`` still does too)::

    ValueError
    └── InputError            the engine's (floatdock._core): invalid arguments or model data
        ├── MeshError         an invalid hull mesh (the engine's)
        ├── UnitError         a value that is not a quantity of the expected dimension
        ├── ModelError        an invalid model, scenario or sweep file (names file, table, key)
        └── EpanetInpError    an EPANET .inp file floatdock cannot read

``InputError`` and ``MeshError`` are the engine's classes, raised by C++ and Python alike; the
others are defined here. All are exported from :mod:`floatdock`.
"""

from __future__ import annotations

from floatdock._core import InputError, MeshError


class UnitError(InputError):
    """A value that is not a quantity of the expected dimension; the message says why."""


class ModelError(InputError):
    """An invalid model file; the message names the file, the table, the key and the value.

    The parts are also attributes: ``file``, ``table`` (e.g. ``"[hull]"``, ``"[[tank]] #3"``),
    ``key``, ``value`` (as written in the file) and ``reason``.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str = "",
        table: str = "",
        key: str | None = None,
        value: object = None,
        reason: str = "",
    ) -> None:
        super().__init__(message)
        self.file = file
        self.table = table
        self.key = key
        self.value = value
        self.reason = reason


class EpanetInpError(InputError):
    """An ``.inp`` file floatdock cannot read; the message names file, section, line, field."""


__all__ = ["EpanetInpError", "InputError", "MeshError", "ModelError", "UnitError"]
