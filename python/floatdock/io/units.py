"""Physical quantities in model files: SI numbers, or strings with a unit, checked by dimension.

A value in a model file is either a plain number in the SI unit of its key (m, kg, s, N, Pa,
m³/s; **degrees** for angles, docs/conventions.md) or a string ``"<number> <unit>"`` such as
``"8000 t"``, ``"2400 m3/h"`` or ``"1.5e9 N/m"``. A unit is a product of the symbols in
:data:`UNITS`, each with an optional integer power (``m3``, ``m^3``, ``m³``), separated by
spaces, ``*``, ``·`` or ``.``, with at most one ``/`` after which every symbol is in the
denominator (``kg/m3``, ``N.m/s``). There are no automatic SI prefixes: the table lists the
multiples that model files use.

>>> to_si("2400 m3/h", FLOW_RATE)
0.6666666666666666
>>> to_si(150, LENGTH)
150.0
"""

from __future__ import annotations

import math
import re
from typing import NamedTuple

from floatdock.errors import UnitError


class Dimension(NamedTuple):
    """Exponents of mass (kg), length (m), time (s) and angle (deg) in a physical dimension."""

    mass: int = 0
    length: int = 0
    time: int = 0
    angle: int = 0


def _power(a: Dimension, b: Dimension, exponent: int) -> Dimension:
    """The dimension a · b**exponent."""
    return Dimension(*(x + exponent * y for x, y in zip(a, b, strict=True)))


DIMENSIONLESS = Dimension()
MASS = Dimension(mass=1)
LENGTH = Dimension(length=1)
TIME = Dimension(time=1)
ANGLE = Dimension(angle=1)
AREA = Dimension(length=2)
VOLUME = Dimension(length=3)
VELOCITY = Dimension(length=1, time=-1)
ACCELERATION = Dimension(length=1, time=-2)
FLOW_RATE = Dimension(length=3, time=-1)
FORCE = Dimension(mass=1, length=1, time=-2)
PRESSURE = Dimension(mass=1, length=-1, time=-2)
STIFFNESS = Dimension(mass=1, time=-2)
MASS_PER_LENGTH = Dimension(mass=1, length=-1)
DENSITY = Dimension(mass=1, length=-3)
MOMENT = Dimension(mass=1, length=2, time=-2)

#: Each dimension's name and SI unit, for messages ("has units of mass; expected a length (m)").
DIMENSION_NAMES: dict[Dimension, tuple[str, str]] = {
    DIMENSIONLESS: ("plain number", "no unit"),
    MASS: ("mass", "kg"),
    LENGTH: ("length", "m"),
    TIME: ("time", "s"),
    ANGLE: ("angle", "deg"),
    AREA: ("area", "m²"),
    VOLUME: ("volume", "m³"),
    VELOCITY: ("speed", "m/s"),
    ACCELERATION: ("acceleration", "m/s²"),
    FLOW_RATE: ("volume flow rate", "m³/s"),
    FORCE: ("force", "N"),
    PRESSURE: ("pressure", "Pa"),
    STIFFNESS: ("stiffness", "N/m"),
    MASS_PER_LENGTH: ("mass per length", "kg/m"),
    DENSITY: ("density", "kg/m³"),
    MOMENT: ("moment", "N·m"),
}

#: Unit symbol → (factor to the SI unit of its dimension, dimension). Angles convert to degrees.
UNITS: dict[str, tuple[float, Dimension]] = {
    "m": (1.0, LENGTH),
    "mm": (1e-3, LENGTH),
    "cm": (1e-2, LENGTH),
    "km": (1e3, LENGTH),
    "kg": (1.0, MASS),
    "g": (1e-3, MASS),
    "t": (1e3, MASS),  # the metric tonne
    "s": (1.0, TIME),
    "min": (60.0, TIME),
    "h": (3600.0, TIME),
    "N": (1.0, FORCE),
    "kN": (1e3, FORCE),
    "MN": (1e6, FORCE),
    "GN": (1e9, FORCE),
    "Pa": (1.0, PRESSURE),
    "kPa": (1e3, PRESSURE),
    "MPa": (1e6, PRESSURE),
    "GPa": (1e9, PRESSURE),
    "bar": (1e5, PRESSURE),
    "L": (1e-3, VOLUME),  # litre
    "deg": (1.0, ANGLE),
    "°": (1.0, ANGLE),
    "rad": (180.0 / math.pi, ANGLE),
    "%": (1e-2, DIMENSIONLESS),
}

_NUMBER = re.compile(r"\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$")
_FACTOR = re.compile(r"([A-Za-z°%]+)(?:\^?([+-]?\d+)|([²³]))?$")
_SUPERSCRIPTS = {"²": 2, "³": 3}


def describe(dimension: Dimension, qualifier: str = "", *, plural: bool = False) -> str:
    """The expectation for a dimension: ``"a positive length (m)"``, ``"angles (deg)"``."""
    name, unit = DIMENSION_NAMES.get(dimension, ("quantity", si_unit(dimension)))
    noun = f"{qualifier} {name}" if qualifier else name
    if plural:
        return f"{noun}s ({unit})"
    article = "an" if noun[0] in "aeiou" else "a"
    return f"{article} {noun} ({unit})"


def si_unit(dimension: Dimension) -> str:
    """The SI unit of a dimension written out, e.g. ``"kg·m^-1·s^-2"``."""
    symbols = zip(("kg", "m", "s", "deg"), dimension, strict=True)
    parts = [s if e == 1 else f"{s}^{e}" for s, e in symbols if e != 0]
    return "·".join(parts) or "no unit"


def _dimension_name(dimension: Dimension) -> str:
    if dimension in DIMENSION_NAMES:
        return DIMENSION_NAMES[dimension][0]
    return si_unit(dimension)


def parse_unit(expression: str) -> tuple[float, Dimension]:
    """Factor to SI and dimension of a unit expression such as ``"m3/h"`` (empty: no unit)."""
    numerator, slash, denominator = expression.partition("/")
    if "/" in denominator:
        raise UnitError(f"unit '{expression}' has more than one '/'")
    if slash and not denominator.strip():
        raise UnitError(f"unit '{expression}' has nothing after '/'")
    factor, dimension = 1.0, DIMENSIONLESS
    for part, sign in ((numerator, 1), (denominator, -1)):
        for token in filter(None, re.split(r"[\s*·.]+", part)):
            if token == "1":
                continue
            match = _FACTOR.match(token)
            if match is None or match.group(1) not in UNITS:
                symbol = match.group(1) if match else token
                raise UnitError(f"unknown unit '{symbol}'")
            symbol, digits, superscript = match.groups()
            exponent = int(digits) if digits else _SUPERSCRIPTS.get(superscript, 1)
            unit_factor, unit_dimension = UNITS[symbol]
            factor *= unit_factor ** (sign * exponent)
            dimension = _power(dimension, unit_dimension, sign * exponent)
    return factor, dimension


def parse_quantity(text: str) -> tuple[float, Dimension]:
    """The SI value and dimension of a string quantity such as ``"4 MPa"`` → (4e6, PRESSURE)."""
    match = _NUMBER.match(text)
    if match is None:
        raise UnitError("is not a number followed by a unit")
    factor, dimension = parse_unit(match.group(2))
    return float(match.group(1)) * factor, dimension


def to_si(value: object, dimension: Dimension, expected: str | None = None) -> float:
    """A model-file value as a finite float in the SI unit of ``dimension``.

    Parameters
    ----------
    value
        A number (already SI; degrees for angles) or a string with a unit.
    dimension
        The dimension the key declares.
    expected
        The expectation to state in messages (default: the dimension, e.g. "a length (m)").

    Raises
    ------
    UnitError
        Booleans, other types, strings that do not parse, a wrong dimension, NaN or infinity;
        the message gives the reason and the expectation, to follow ``key = value:``.
    """
    expected = expected or describe(dimension)
    if isinstance(value, bool):
        raise UnitError(f"is a boolean; expected {expected}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        try:
            number, given = parse_quantity(value)
        except UnitError as error:
            raise UnitError(f"{error}; expected {expected}") from None
        if given != dimension:
            if given == DIMENSIONLESS:
                raise UnitError(f"has no unit; expected {expected}")
            raise UnitError(f"has units of {_dimension_name(given)}; expected {expected}")
    else:
        raise UnitError(f"is {_toml_type(value)}; expected {expected}")
    if not math.isfinite(number):
        raise UnitError(f"is not finite; expected {expected}")
    return number


def _toml_type(value: object) -> str:
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "an array"
    return f"a {type(value).__name__}"
