"""A small declarative schema for TOML model files, and its validator.

A schema is a tree of :class:`Table` specifications whose :class:`Field` entries declare a key,
its kind (a quantity of some dimension, a name, a choice, a nested table, an array of tables,
...), whether it is required and its default. :func:`validate` checks a parsed TOML document
against it: unknown keys and tables (with the closest valid key, by difflib), missing required
keys, wrong types, units of the wrong dimension, non-finite numbers and out-of-range values are
:class:`ModelError` naming the file, the table path, the key, the value and the expectation::

    fd150.toml: [hull] length = "150 t": has units of mass; expected a positive length (m)

It returns :class:`Record` objects holding the values converted to SI, each of which remembers
where it came from so that the loaders' cross-checks (unique names, references, geometry) can
report errors the same way.
"""

from __future__ import annotations

import difflib
import json
import math
import re
import sys
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import Any

from floatdock.errors import ModelError, UnitError
from floatdock.io.units import Dimension, describe, to_si

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib


def toml_repr(value: object, limit: int = 100) -> str:
    """A value as it would be written in TOML, shortened to about ``limit`` characters."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, str):
        text = json.dumps(value, ensure_ascii=False)
    elif isinstance(value, float):
        text = repr(value) if math.isfinite(value) else str(value)
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(toml_repr(item, limit) for item in value) + "]"
    elif isinstance(value, dict):
        inner = ", ".join(f"{key} = {toml_repr(item, limit)}" for key, item in value.items())
        text = "{ " + inner + " }" if inner else "{}"
    else:
        text = str(value)
    return text if len(text) <= limit else text[: limit - 1] + "…"


@dataclass(frozen=True)
class Location:
    """Where a table is: the file name used in messages and the path of keys and indices.

    ``names`` runs parallel to ``path``: the name of an array element, where known.
    """

    file: str
    path: tuple[str | int, ...] = ()
    names: tuple[str | None, ...] = ()

    def child(self, key: str | int) -> Location:
        """The location of a sub-table or of an array element (an int index)."""
        return Location(self.file, (*self.path, key), (*self.names, None))

    def named(self, name: str) -> Location:
        """The same location, labelled with the name of the array element it is."""
        return Location(self.file, self.path, (*self.names[:-1], name))

    @property
    def label(self) -> str:
        """The table as in messages: ``""`` (root), ``"[hull]"``, ``"[[tank]] #3 (P1S)"``."""
        parts: list[str] = []
        keys: list[str] = []
        for key, name in zip(self.path, self.names, strict=True):
            if isinstance(key, int):
                parts.append(f"[[{'.'.join(keys)}]] #{key + 1}" + (f" ({name})" if name else ""))
                keys = []
            else:
                keys.append(key)
        if keys:
            parts.append(f"[{'.'.join(keys)}]")
        return " ".join(parts)

    def error(
        self, key: str | None, value: object, reason: str, *, show: bool = True
    ) -> ModelError:
        """A ModelError ``file: [table] key = value: reason`` (``show=False``: no value)."""
        parts = [self.label] if self.label else []
        if key is not None:
            parts.append(f"{key} = {toml_repr(value)}" if show else key)
        text = f"{self.file}: " + (" ".join(parts) + ": " if parts else "") + reason
        return ModelError(
            text, file=self.file, table=self.label, key=key, value=value, reason=reason
        )


def closest_name(name: str, candidates: Sequence[str]) -> str | None:
    """The candidate closest to ``name`` by difflib, if any is close enough."""
    matches = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.5)
    return matches[0] if matches else None


def closest(name: str, candidates: Sequence[str]) -> str:
    """``' (did you mean "x"?)'`` for the closest candidate by difflib, or ``""``."""
    match = closest_name(name, candidates)
    return f' (did you mean "{match}"?)' if match else ""


# ---------------------------------------------------------------------------------------------
# Kinds of values. Each converts a raw TOML value or raises UnitError with the reason.


@dataclass(frozen=True)
class Quantity:
    """A number of a dimension, in SI units, within bounds.

    ``bound``: 'any', 'positive', 'nonnegative', or a closed interval (low, high), with
    ``open_low`` to exclude the low end.
    """

    dimension: Dimension
    bound: str | tuple[float, float] = "any"
    open_low: bool = False

    def describe(self, *, plural: bool = False) -> str:
        """The expectation, e.g. 'a positive length (m)' (plural: 'positive lengths (m)')."""
        if isinstance(self.bound, tuple):
            low, high = self.bound
            text = describe(self.dimension, plural=plural)
            return f"{text} in {'(' if self.open_low else '['}{low:g}, {high:g}]"
        qualifier = "" if self.bound == "any" else self.bound
        return describe(self.dimension, qualifier, plural=plural)

    def convert(self, value: object) -> float:
        """The SI value; UnitError if the value is not a quantity within the bounds."""
        number = to_si(value, self.dimension, self.describe())
        if self.bound == "positive":
            ok = number > 0.0
        elif self.bound == "nonnegative":
            ok = number >= 0.0
        elif isinstance(self.bound, tuple):
            low, high = self.bound
            ok = (low < number if self.open_low else low <= number) and number <= high
        else:
            ok = True
        if not ok:
            raise UnitError(f"expected {self.describe()}")
        return number


@dataclass(frozen=True)
class Numbers:
    """An array of quantities.

    ``size`` fixes its length; ``ascending`` requires strictly ascending values
    (``size=2, ascending=True`` is an interval [min, max]).
    """

    element: Quantity
    size: int | None = None
    min_size: int = 1
    ascending: bool = False
    what: str = ""

    def describe(self) -> str:
        """The expectation, e.g. 'an interval [min, max] of lengths (m)'."""
        elements = self.element.describe(plural=True)
        if self.what:
            return f"{self.what} of {elements}"
        count = f"{self.size} " if self.size else ""
        order = " in ascending order" if self.ascending else ""
        return f"an array of {count}{elements}{order}"

    def convert(self, value: object) -> tuple[float, ...]:
        """The SI values as a tuple."""
        if not isinstance(value, list):
            raise UnitError(f"is not an array; expected {self.describe()}")
        if (self.size is not None and len(value) != self.size) or len(value) < self.min_size:
            raise UnitError(f"has {len(value)} elements; expected {self.describe()}")
        numbers = []
        for index, item in enumerate(value):
            try:
                numbers.append(self.element.convert(item))
            except UnitError as error:
                raise UnitError(f"element {index + 1} ({toml_repr(item)}) {error}") from None
        if self.ascending and any(a >= b for a, b in pairwise(numbers)):
            raise UnitError(f"is not strictly ascending; expected {self.describe()}")
        return tuple(numbers)


NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_.\-]*$")


@dataclass(frozen=True)
class Text:
    """A string; ``name=True`` requires an identifier: a letter, then letters, digits, _ . -."""

    name: bool = False
    what: str = "a string"

    def describe(self) -> str:
        """The expectation."""
        if self.name:
            return f"{self.what} (a letter, then letters, digits, '_', '.' or '-')"
        return self.what

    def convert(self, value: object) -> str:
        """The string."""
        if not isinstance(value, str):
            raise UnitError(f"is not a string; expected {self.describe()}")
        if self.name and not NAME_PATTERN.match(value):
            raise UnitError(f"is not a valid name; expected {self.describe()}")
        if not value.strip():
            raise UnitError(f"is empty; expected {self.describe()}")
        return value


@dataclass(frozen=True)
class Names:
    """An array of names (identifiers), each once."""

    what: str = "names"

    def describe(self) -> str:
        """The expectation."""
        return f"an array of {self.what}"

    def convert(self, value: object) -> tuple[str, ...]:
        """The names as a tuple."""
        if not isinstance(value, list) or not value:
            raise UnitError(f"is not a non-empty array; expected {self.describe()}")
        names = []
        for index, item in enumerate(value):
            if not isinstance(item, str) or not NAME_PATTERN.match(item):
                raise UnitError(f"element {index + 1} is not a name; expected {self.describe()}")
            if item in names:
                raise UnitError(f'lists "{item}" twice; expected {self.describe()}, each once')
            names.append(item)
        return tuple(names)


@dataclass(frozen=True)
class Choice:
    """One of a fixed set of strings."""

    options: tuple[str, ...]

    def describe(self) -> str:
        """The expectation."""
        return "one of " + ", ".join(f'"{option}"' for option in self.options)

    def convert(self, value: object) -> str:
        """The chosen string."""
        if not isinstance(value, str) or value not in self.options:
            hint = closest(value, self.options) if isinstance(value, str) else ""
            raise UnitError(f"is not a valid choice{hint}; expected {self.describe()}")
        return value


@dataclass(frozen=True)
class Integer:
    """An integer in [minimum, maximum]."""

    minimum: int = 0
    maximum: int = 10_000

    def describe(self) -> str:
        """The expectation."""
        return f"an integer in [{self.minimum}, {self.maximum}]"

    def convert(self, value: object) -> int:
        """The integer."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise UnitError(f"is not an integer; expected {self.describe()}")
        if not self.minimum <= value <= self.maximum:
            raise UnitError(f"expected {self.describe()}")
        return value


@dataclass(frozen=True)
class Field:
    """One key of a table: its kind, whether it is required, its default, and its meaning."""

    key: str
    kind: Any
    required: bool = True
    default: Any = None
    doc: str = ""


@dataclass(frozen=True)
class Table:
    """A TOML table: its fields, and optionally variants selected by one choice key.

    ``variant_key`` (e.g. ``"type"``) selects which entry of ``variants`` adds its fields.
    """

    fields: tuple[Field, ...]
    variant_key: str | None = None
    variants: Mapping[str, tuple[Field, ...]] = field(default_factory=dict)
    what: str = "a table"

    def describe(self) -> str:
        """The expectation."""
        return self.what

    def fields_for(self, variant: str | None) -> tuple[Field, ...]:
        """The fields that apply to one variant (all common fields, then the variant's)."""
        return self.fields + tuple(self.variants.get(variant, ())) if variant else self.fields


@dataclass(frozen=True)
class ArrayOf:
    """An array of tables (``[[key]]`` blocks or an inline array of inline tables)."""

    table: Table
    min_size: int = 0

    def describe(self) -> str:
        """The expectation."""
        return "an array of tables ([[...]] blocks or [{ ... }, ...])"


@dataclass(frozen=True)
class MapOf:
    """A table whose keys are names chosen by the user, each holding a value of one kind."""

    kind: Any
    min_size: int = 1

    def describe(self) -> str:
        """The expectation."""
        return "a table of named entries"


# ---------------------------------------------------------------------------------------------
# Validation


class Record(Mapping[str, Any]):
    """A validated table: converted values (SI) by key, the raw values, and its location."""

    def __init__(self, values: dict[str, Any], raw: Mapping[str, Any], where: Location) -> None:
        self._values = values
        self.raw = raw
        self.where = where

    def __getitem__(self, key: str) -> Any:
        return self._values[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def given(self, key: str) -> bool:
        """Whether the key was written in the file (not a default)."""
        return key in self.raw

    def error(self, key: str | None, reason: str) -> ModelError:
        """A ModelError about one key of this table, quoting the value as written."""
        if key is None:
            return self.where.error(None, None, reason)
        found, value = _lookup(self.raw, key)
        return self.where.error(key, value, reason, show=found)


def _lookup(raw: Mapping[str, Any], key: str) -> tuple[bool, Any]:
    """The raw value of a key, or of a dotted key into inline tables (``bands.P``)."""
    value: Any = raw
    for part in key.split("."):
        if not isinstance(value, Mapping) or part not in value:
            return False, None
        value = value[part]
    return True, value


def validate(data: object, kind: Any, where: Location, key: str | None = None) -> Any:
    """Check and convert one value against its kind; ModelError naming where it went wrong."""
    if isinstance(kind, Table):
        return _validate_table(data, kind, where, key)
    if isinstance(kind, ArrayOf):
        if not isinstance(data, list) or not all(isinstance(item, dict) for item in data):
            raise where.error(key, data, f"expected {kind.describe()}")
        if len(data) < kind.min_size:
            raise where.error(key, data, f"expected at least {kind.min_size} entries")
        return tuple(
            _validate_table(item, kind.table, where.child(key).child(index), None)
            if key is not None
            else _validate_table(item, kind.table, where.child(index), None)
            for index, item in enumerate(data)
        )
    if isinstance(kind, MapOf):
        if not isinstance(data, dict) or len(data) < kind.min_size:
            raise where.error(key, data, f"expected {kind.describe()} (at least {kind.min_size})")
        result = {}
        for name, item in data.items():
            if not NAME_PATTERN.match(name):
                raise where.error(f"{key}.{name}", item, "the name is not a valid identifier")
            if isinstance(kind.kind, Table):
                table = where.child(key) if key is not None else where
                result[name] = validate(item, kind.kind, table.child(name))
            else:
                result[name] = validate(item, kind.kind, where, f"{key}.{name}")
        return result
    try:
        return kind.convert(data)
    except UnitError as error:
        raise where.error(key, data, str(error)) from None


def _validate_table(data: object, spec: Table, where: Location, key: str | None) -> Record:
    if not isinstance(data, dict):
        raise where.error(key, data, f"expected {spec.describe()}")
    if key is not None:
        where = where.child(key)
    if "name" in data and isinstance(data["name"], str) and where.path:
        if isinstance(where.path[-1], int):
            where = where.named(data["name"])
    variant = None
    if spec.variant_key is not None:
        if spec.variant_key not in data:
            typo = closest_name(spec.variant_key, [str(k) for k in data])
            found = f' (found the unknown key "{typo}")' if typo else ""
            raise where.error(
                spec.variant_key,
                None,
                f"missing{found}; expected {Choice(tuple(spec.variants)).describe()}",
                show=False,
            )
        variant = validate(
            data[spec.variant_key], Choice(tuple(spec.variants)), where, spec.variant_key
        )
    fields = spec.fields_for(variant)
    known = {f.key for f in fields}
    if spec.variant_key is not None:
        known.add(spec.variant_key)
    for name, value in data.items():
        if name not in known:
            reason = _unknown_reason(name, value, spec, variant, known)
            if _is_table(value):  # name the table as a header: [hull.tank]
                raise where.child(name).error(None, value, reason)
            raise where.error(name, value, reason)
    values: dict[str, Any] = {}
    if variant is not None:
        values[spec.variant_key] = variant  # type: ignore[index]
    for f in fields:
        if f.key in data:
            values[f.key] = validate(data[f.key], f.kind, where, f.key)
        elif f.required:
            raise where.error(f.key, None, f"missing; expected {f.kind.describe()}", show=False)
        else:
            values[f.key] = f.default
    return Record(values, data, where)


def _unknown_reason(
    name: str, value: object, spec: Table, variant: str | None, known: set[str]
) -> str:
    noun = "table" if _is_table(value) else "key"
    for other, other_fields in spec.variants.items():
        if other != variant and any(f.key == name for f in other_fields):
            return (
                f'unknown {noun} for {spec.variant_key} = "{variant}" (it belongs to '
                f'{spec.variant_key} = "{other}"); expected one of {_listing(known)}'
            )
    return f"unknown {noun}{closest(name, sorted(known))}; expected one of {_listing(known)}"


def _is_table(value: object) -> bool:
    return isinstance(value, dict) or (
        isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)
    )


def _listing(keys: set[str]) -> str:
    return ", ".join(sorted(keys))


MODEL_KINDS = ("dock", "vessel", "scenario")


def read_model_file(path: str | Path, kind: str | None) -> tuple[dict[str, Any], Location]:
    """Parse a TOML model file and check its top-level ``kind`` (unless None).

    ModelError if the file cannot be read, is not TOML, or is a model of another kind.
    """
    location = Location(str(path))
    try:
        with Path(path).open("rb") as stream:
            data = tomllib.load(stream)
    except OSError as error:
        raise location.error(None, None, f"cannot open: {error.strerror or error}") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
        raise location.error(None, None, f"not valid TOML: {error}") from None
    given = data.get("kind")
    if kind is not None and given != kind and given in MODEL_KINDS:
        raise location.error(
            "kind", given, f'this is a {given} model; expected kind = "{kind}" (use load_{given})'
        )
    return data, location


def schema_keys(spec: Table, path: str = "") -> Iterator[tuple[str, Field]]:
    """Every (table path, field) of a schema, depth first; for docs and tests."""
    fields = list(spec.fields)
    for variant_fields in spec.variants.values():
        fields += [f for f in variant_fields if f not in fields]
    if spec.variant_key is not None:
        choice = Choice(tuple(spec.variants))
        yield path, Field(spec.variant_key, choice)
    for f in fields:
        yield path, f
        inner = f.kind
        if isinstance(inner, ArrayOf):
            inner = inner.table
        if isinstance(inner, MapOf) and isinstance(inner.kind, Table):
            yield from schema_keys(inner.kind, f"{path}.{f.key}.NAME".lstrip("."))
        elif isinstance(inner, Table):
            yield from schema_keys(inner, f"{path}.{f.key}".lstrip("."))


__all__ = [
    "MODEL_KINDS",
    "ArrayOf",
    "Choice",
    "Field",
    "Integer",
    "Location",
    "MapOf",
    "ModelError",
    "Names",
    "Numbers",
    "Quantity",
    "Record",
    "Table",
    "Text",
    "closest",
    "read_model_file",
    "schema_keys",
    "toml_repr",
    "validate",
]
