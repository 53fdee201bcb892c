"""Materialising a sweep's cases: each case's scenario (and model) files, written and checked.

For each case the base scenario's TOML document is copied and the case's settings applied:
field paths are set in the scenario, or in copies of its dock or vessel model file
(``dock:...``, ``vessel:...``; the copy is written next to the case's scenario and the scenario
points to it); the **shortcuts** add an action to the phase of the sweep's ``[actions]`` table
(default: the first phase, at 0 s):

- ``failed_pump = "AP.pump"``: ``{ set = "pump_failed", targets = ["AP.pump"] }``;
- ``helper_pump = "AS.pump"``: with a ``failed_pump`` in the same case, opens the cross-over
  valve that joins the helper's pump group to the failed pump's group fully (90°)
  (:func:`floatdock.studies.helper_pumps`); a pump that is not an admissible helper is an error;
- ``open_valve = "AP-AS"``: ``{ set = "valve_opening", targets = ["AP-AS"], value = 90 }``.

The value ``"none"`` adds nothing. Pumps, valves and cross-overs are those of the base
scenario's dock. File paths in the copies (the scenario's ``dock`` and ``[vessel] file``, the
models' ``[hull] file`` and ``[hydrodynamics] file``) are made absolute, so that a case
directory can be anywhere; the scenario loader then validates every case's files.
"""

from __future__ import annotations

import copy
import sys
from pathlib import Path
from typing import Any

import tomli_w

from floatdock.io.scenario import Scenario, load_scenario
from floatdock.io.schema import Location, ModelError, closest, read_model_file, toml_repr
from floatdock.reference import reference_dock_path
from floatdock.studies import NONE, helper_pumps
from floatdock.sweep.paths import parse_path, set_value
from floatdock.sweep.spec import SHORTCUTS, Case, Setting, Sweep

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

#: Keys holding file paths, relative to their file's directory, per kind of file.
FILE_KEYS = {
    "scenario": (("dock",), ("vessel", "file")),
    "dock": (("hull", "file"), ("hydrodynamics", "file")),
    "vessel": (("hull", "file"), ("hydrodynamics", "file")),
}

#: The file names of a case's files in its directory.
CASE_FILES = {"scenario": "scenario.toml", "dock": "dock.toml", "vessel": "vessel.toml"}

#: The opening a helper's cross-over valve and ``open_valve`` set, deg.
FULLY_OPEN = 90.0


def _absolute(document: dict[str, Any], kind: str, directory: Path) -> None:
    """Make the document's file-path keys absolute (relative to ``directory``)."""
    for keys in FILE_KEYS[kind]:
        table: Any = document
        for key in keys[:-1]:
            table = table.get(key) if isinstance(table, dict) else None
        if isinstance(table, dict) and isinstance(table.get(keys[-1]), str):
            table[keys[-1]] = str((directory / table[keys[-1]]).resolve())


class CaseBuilder:
    """Builds the files of a sweep's cases from its base scenario.

    Parameters
    ----------
    sweep
        A loaded sweep (:func:`floatdock.sweep.spec.load_sweep`).

    Raises
    ------
    ModelError
        If the base scenario is invalid (its own loader's error), or the sweep's ``[actions]``
        phase is not one of its phases.
    """

    def __init__(self, sweep: Sweep) -> None:
        self.sweep = sweep
        self.where = Location(str(sweep.source))
        self.base_scenario: Scenario = load_scenario(sweep.scenario)
        self.base, _ = read_model_file(sweep.scenario, "scenario")
        self.directory = sweep.scenario.parent
        self.dock = self.base_scenario.dock
        phases = [p.get("name") for p in self.base.get("phase", [])]
        if sweep.action_phase is None:
            self.action_phase = 0
        elif sweep.action_phase in phases:
            self.action_phase = phases.index(sweep.action_phase)
        else:
            listing = ", ".join(f'"{p}"' for p in phases)
            raise self.where.child("actions").error(
                "phase",
                sweep.action_phase,
                f"is not a phase of the base scenario{closest(sweep.action_phase, phases)}; "
                f"expected one of {listing}",
            )
        self._models: dict[Path, dict[str, Any]] = {}

    # --- the documents of a case ---------------------------------------------------------

    def documents(self, case: Case) -> dict[str, dict[str, Any]]:
        """The TOML documents of a case: ``scenario`` and, when modified, ``dock``/``vessel``.

        Raises
        ------
        ModelError
            Naming the sweep file and the setting, for a path that does not fit the base
            scenario or a shortcut value that is not a pump or valve of its dock.
        """
        scenario = copy.deepcopy(self.base)
        documents: dict[str, dict[str, Any]] = {"scenario": scenario}
        shortcuts: dict[str, Setting] = {}
        by_file: dict[str, list[Setting]] = {"scenario": [], "dock": [], "vessel": []}
        for setting in case.settings:
            if setting.path in SHORTCUTS:
                shortcuts[setting.path] = setting
            else:
                by_file[parse_path(setting.path).file].append(setting)
        for setting in by_file["scenario"]:
            self._set(scenario, setting)
        _absolute(scenario, "scenario", self.directory)
        for kind in ("dock", "vessel"):
            if by_file[kind]:
                model = self._model_document(scenario, kind, by_file[kind][0])
                for setting in by_file[kind]:
                    self._set(model, setting)
                documents[kind] = model
                if kind == "dock":
                    scenario["dock"] = CASE_FILES["dock"]
                else:
                    scenario["vessel"]["file"] = CASE_FILES["vessel"]
        self._add_shortcut_actions(scenario, shortcuts)
        return documents

    def texts(self, case: Case) -> dict[str, str]:
        """The case's files: file name → TOML text (:data:`CASE_FILES`)."""
        header = (
            f"# {case.key} of sweep {self.sweep.name} ({self.sweep.source}): {case.label}\n"
            f"# written by floatdock sweep from {self.sweep.scenario}\n"
        )
        return {
            CASE_FILES[kind]: header + tomli_w.dumps(document)
            for kind, document in self.documents(case).items()
        }

    def write(self, case: Case, directory: Path) -> Path:
        """Write the case's files into ``directory`` (created); returns its scenario file."""
        directory.mkdir(parents=True, exist_ok=True)
        for name, text in self.texts(case).items():
            (directory / name).write_text(text, encoding="utf-8")
        return directory / CASE_FILES["scenario"]

    def check(self, case: Case, scenario_file: Path) -> Scenario:
        """Load a written case's scenario; a ModelError names the sweep file and the case."""
        try:
            return load_scenario(scenario_file)
        except ModelError as error:
            sets = "; ".join(
                f"{s.where.label} {s.key} = {toml_repr(s.value)}" for s in case.settings
            )
            raise self.where.error(
                None,
                None,
                f"{case.key} ({case.label}) is not a valid scenario: {error} (the case sets "
                f"{sets})",
            ) from None

    # --- helpers -------------------------------------------------------------------------

    def _set(self, document: dict[str, Any], setting: Setting) -> None:
        try:
            set_value(document, parse_path(setting.path), setting.value)
        except ValueError as error:
            kind = parse_path(setting.path).file
            raise setting.path_error(
                f'path "{setting.path}" does not fit the base {kind} file: {error}'
            ) from None

    def _model_document(
        self, scenario: dict[str, Any], kind: str, setting: Setting
    ) -> dict[str, Any]:
        if kind == "dock":
            path = Path(scenario["dock"]) if "dock" in scenario else reference_dock_path()
        else:
            vessel = scenario.get("vessel")
            if not isinstance(vessel, dict) or "file" not in vessel:
                raise setting.path_error(
                    f'path "{setting.path}" sets the vessel model, but the base scenario has no '
                    "[vessel]; expected a scenario with a [vessel] file"
                )
            path = Path(vessel["file"])
        path = path.resolve()
        if path not in self._models:
            with path.open("rb") as stream:
                document = tomllib.load(stream)
            _absolute(document, kind, path.parent)
            self._models[path] = document
        return copy.deepcopy(self._models[path])

    def _add_shortcut_actions(
        self, scenario: dict[str, Any], shortcuts: dict[str, Setting]
    ) -> None:
        network = self.dock.network
        pumps = [p.name for p in network.pumps] if network is not None else []
        valves = [v.name for v in network.valves] if network is not None else []
        actions: list[dict[str, Any]] = []
        at = self.sweep.action_at
        failed = shortcuts.get("failed_pump")
        failed_pump = self._name(failed, pumps, "pump") if failed is not None else None
        if failed_pump is not None:
            actions.append({"at": at, "set": "pump_failed", "targets": [failed_pump]})
        helper = shortcuts.get("helper_pump")
        helper_pump = self._name(helper, pumps, "pump") if helper is not None else None
        if helper is not None and helper_pump is not None:
            if failed_pump is None:
                raise helper.error(
                    'needs a failed_pump other than "none" in the same case; expected "none" '
                    "when no pump fails"
                )
            admissible = helper_pumps(self.dock, failed_pump)
            if helper_pump not in admissible:
                listing = ", ".join(f'"{p}" (through {v})' for p, v in admissible.items())
                raise helper.error(
                    f'is not joined to {failed_pump}\'s pump group by a cross-over valve of dock '
                    f'{self.dock.name}; expected "none" or one of {listing or "none"}'
                )
            actions.append(
                {
                    "at": at,
                    "set": "valve_opening",
                    "targets": [admissible[helper_pump]],
                    "value": FULLY_OPEN,
                }
            )
        opened = shortcuts.get("open_valve")
        valve = self._name(opened, valves, "valve") if opened is not None else None
        if valve is not None:
            actions.append(
                {"at": at, "set": "valve_opening", "targets": [valve], "value": FULLY_OPEN}
            )
        if actions:
            phase = scenario["phase"][self.action_phase]
            phase["action"] = [*phase.get("action", []), *actions]

    def _name(self, setting: Setting, names: list[str], kind: str) -> str | None:
        """The pump or valve a shortcut names, or None for ``"none"``."""
        value = setting.value
        if value == NONE:
            return None
        if isinstance(value, str) and value in names:
            return value
        listing = ", ".join(f'"{n}"' for n in names) or "none"
        hint = closest(value, names) if isinstance(value, str) else ""
        raise setting.error(
            f"is not a {kind} of dock {self.dock.name}{hint}; expected \"none\" or one of "
            f"{listing}"
        )


__all__ = ["CASE_FILES", "FILE_KEYS", "FULLY_OPEN", "CaseBuilder"]
