"""Parameter paths of a sweep file: which scenario or model field a parameter sets.

A path names one value in the TOML document of the base scenario, or of the dock or vessel
model file it uses::

    control.gain                          [control] gain of the scenario
    initial.draft                         [initial] draft
    phase.deballast.max_duration          the [[phase]] named "deballast", its max_duration
    phase[1].action[2].value              the first phase's second action (counting from 1)
    initial.valve_opening."AP-AS"         a key that is not a bare TOML key, quoted
    dock:lightship.mass                   [lightship] mass of the scenario's dock file
    vessel:docking_condition.lcg          [docking_condition] lcg of the scenario's vessel file

Segments are separated by dots; a segment is a bare key (letters, digits, ``_``, ``-``) or a
double-quoted key, followed by any number of ``[n]`` indices into arrays (1-based, as in the
loaders' messages: ``[[phase]] #1``). A key applied to an array of tables selects the element
whose ``name`` is that key. Setting a key that is missing from a table adds it (an optional key
left at its default in the base file); the loader then validates the modified file as usual.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from floatdock.errors import InputError
from floatdock.io.schema import closest

#: The model files a path can address besides the scenario (``dock:...``, ``vessel:...``).
PATH_FILES = ("scenario", "dock", "vessel")

_BARE = re.compile(r"[A-Za-z0-9_\-]+")
_QUOTED = re.compile(r'"((?:[^"\\]|\\.)*)"')
_INDEX = re.compile(r"\[(\d+)\]")
_PREFIX = re.compile(r"(dock|vessel):")


@dataclass(frozen=True)
class FieldPath:
    """A parsed parameter path: the file it addresses and its steps (keys, 0-based indices)."""

    file: str
    steps: tuple[str | int, ...]
    text: str

    @property
    def last_key(self) -> str:
        """The last key of the path (its default dimension name is the whole text)."""
        keys = [step for step in self.steps if isinstance(step, str)]
        return keys[-1] if keys else self.text


def parse_path(text: str) -> FieldPath:
    """Parse a parameter path; ValueError with the reason if it is not one.

    Parameters
    ----------
    text
        E.g. ``"control.gain"``, ``"phase.deballast.action[2].value"``,
        ``"dock:lightship.mass"``.
    """
    if not isinstance(text, str) or not text.strip():
        raise InputError("is not a path; expected a string such as \"control.gain\"")
    position, file = 0, "scenario"
    prefix = _PREFIX.match(text)
    if prefix:
        file, position = prefix.group(1), prefix.end()
    steps: list[str | int] = []
    while True:
        quoted = _QUOTED.match(text, position)
        bare = _BARE.match(text, position)
        if quoted:
            steps.append(quoted.group(1).replace('\\"', '"').replace("\\\\", "\\"))
            position = quoted.end()
        elif bare:
            steps.append(bare.group(0))
            position = bare.end()
        else:
            raise InputError(
                f"has no key at character {position + 1}; expected dot-separated keys (bare "
                'or "quoted"), each optionally followed by [n] indices, e.g. '
                '"phase.deballast.action[2].value"'
            )
        while index := _INDEX.match(text, position):
            number = int(index.group(1))
            if number < 1:
                raise InputError("has the index [0]; expected indices counting from [1]")
            steps.append(number - 1)
            position = index.end()
        if position == len(text):
            return FieldPath(file, tuple(steps), text)
        if text[position] != ".":
            raise InputError(
                f'has "{text[position]}" at character {position + 1}; expected "." between '
                "keys or [n] after a key"
            )
        position += 1


def _where(steps: tuple[str | int, ...]) -> str:
    parts: list[str] = []
    for step in steps:
        if isinstance(step, int):
            parts.append(f"[{step + 1}]")
        else:
            parts.append(("." if parts else "") + (step if _BARE.fullmatch(step) else f'"{step}"'))
    return "".join(parts) or "the top level"


def _child(container: Any, step: str | int, done: tuple[str | int, ...], create: bool) -> Any:
    """The element ``step`` of ``container`` (a table or an array); ValueError if none."""
    if isinstance(step, int):
        if not isinstance(container, list):
            raise InputError(f"{_where(done)} is not an array; expected no [n] after it")
        if step >= len(container):
            raise InputError(
                f"{_where(done)} has {len(container)} element{'s' if len(container) != 1 else ''}"
                f"; expected an index from [1] to [{len(container)}]"
            )
        return container[step]
    if isinstance(container, list):
        given = [item.get("name") for item in container if isinstance(item, dict)]
        names = [name for name in given if isinstance(name, str)]
        for item in container:
            if isinstance(item, dict) and item.get("name") == step:
                return item
        listing = ", ".join(f'"{name}"' for name in names) or "none"
        raise InputError(
            f'{_where(done)} has no element named "{step}"{closest(step, names)}; expected an '
            f"element name (the names: {listing}) or an index [n]"
        )
    if not isinstance(container, dict):
        raise InputError(f"{_where(done)} is a value, not a table; expected a shorter path")
    if step not in container:
        if not create:
            raise InputError(f'{_where(done)} has no key "{step}"')
        container[step] = {}
    return container[step]


def set_value(document: dict[str, Any], path: FieldPath, value: Any) -> None:
    """Set the value a path names in a parsed TOML document (in place).

    Missing tables on the way and a missing last key are created (the loader validates the
    result); a missing array element or array name is a ValueError with the reason.
    """
    container: Any = document
    for depth, step in enumerate(path.steps[:-1]):
        container = _child(container, step, path.steps[:depth], create=True)
    last = path.steps[-1]
    done = path.steps[:-1]
    if isinstance(last, int) or isinstance(container, list):
        if isinstance(last, str):
            raise InputError(
                f"{_where(path.steps)} is an element of an array of tables; expected a key "
                "after it (e.g. .value)"
            )
        _child(container, last, done, create=False)
        container[last] = value
        return
    if not isinstance(container, dict):
        raise InputError(f"{_where(done)} is a value, not a table; expected a shorter path")
    container[last] = value


__all__ = ["PATH_FILES", "FieldPath", "parse_path", "set_value"]
