"""Rail cranes in the input files: the dock's ``rail`` keys and the scenario's crane actions.

Bad input gets a ``ModelError`` naming the file, the table, the key, the value as written and
what was expected.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import floatdock as fd
from floatdock.io.dock import CRANE_ACCELERATION, CRANE_ROLLING_RESISTANCE, CRANE_TRAVEL_SPEED
from floatdock.io.schema import ModelError

REPO = Path(__file__).resolve().parents[2]
DOCK = REPO / "data" / "docks" / "fd150.toml"
PORT = 'name = "crane_port"\nmass = "150 t"\nposition = [50.0, 18.0, 26.0]'


def test_fd150_cranes_run_on_the_wall_tops() -> None:
    dock = fd.load_dock(DOCK)
    rails = {p.name: p.rail for p in dock.lightship.point_masses}
    for rail in rails.values():
        assert (rail.x_min, rail.x_max) == (8.0, 142.0)
        assert rail.rolling_resistance == CRANE_ROLLING_RESISTANCE
        assert rail.travel_speed == CRANE_TRAVEL_SPEED
        assert rail.acceleration == CRANE_ACCELERATION


def _dock_with(tmp_path: Path, crane_text: str) -> Path:
    text = DOCK.read_text()
    start = text.index(PORT)
    end = text.index("[[lightship.point_mass]]", start)
    path = tmp_path / "dock.toml"
    path.write_text(text[:start] + crane_text + "\n\n" + text[end:])
    table = DOCK.with_name("fd150_hydrodynamics.nc")
    (tmp_path / table.name).write_bytes(table.read_bytes())
    return path


def test_rail_keys_are_read_with_units(tmp_path: Path) -> None:
    path = _dock_with(
        tmp_path,
        PORT + '\nrail = ["10 m", "140 m"]\nrolling_resistance = 0.005\n'
        'travel_speed = "20 m/min"\nacceleration = "0.2 m/s2"',
    )
    rail = fd.load_dock(path).lightship.point_masses[0].rail
    assert (rail.x_min, rail.x_max, rail.rolling_resistance) == (10.0, 140.0, 0.005)
    assert rail.travel_speed == pytest.approx(20.0 / 60.0, rel=1e-12)
    assert rail.acceleration == 0.2


BAD_RAILS = {
    "position off the rail": (
        PORT.replace("50.0", "150.0") + '\nrail = ["8 m", "142 m"]',
        "position = [150.0, 18.0, 26.0]",
        "off its rail [8, 142] m; expected x on the rail",
    ),
    "rail not ascending": (
        PORT + '\nrail = ["142 m", "8 m"]',
        'rail = ["142 m", "8 m"]',
        "not strictly ascending",
    ),
    "rail key without a rail": (
        PORT + '\ntravel_speed = "0.5 m/s"',
        'travel_speed = "0.5 m/s"',
        "expected it with a 'rail'",
    ),
    "negative speed": (
        PORT + '\nrail = ["8 m", "142 m"]\ntravel_speed = "-1 m/s"',
        'travel_speed = "-1 m/s"',
        "expected a positive",
    ),
    "resistance out of range": (
        PORT + '\nrail = ["8 m", "142 m"]\nrolling_resistance = 0.9',
        "rolling_resistance = 0.9",
        "[0, 0.5]",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_RAILS))
def test_bad_rail_keys(tmp_path: Path, case: str) -> None:
    crane_text, where, reason = BAD_RAILS[case]
    path = _dock_with(tmp_path, crane_text)
    with pytest.raises(ModelError) as caught:
        fd.load_dock(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: "), message
    assert where in message and reason in message and "expected" in message, message


SCENARIO = f"""
kind = "scenario"
name = "crane_actions"
dock = "{DOCK.as_posix()}"
[initial]
ballast = "level"
draft = "3.0 m"
[[phase]]
name = "travel"
max_duration = "1 min"
[[phase.action]]
at = "0 s"
"""


def _scenario(tmp_path: Path, action: str) -> Path:
    path = tmp_path / "scenario.toml"
    path.write_text(SCENARIO + action + "\n")
    return path


def test_crane_actions_resolve_names_and_selectors(tmp_path: Path) -> None:
    path = _scenario(tmp_path, 'set = "crane_target"\ntargets = ["cranes"]\nvalue = "120 m"')
    action = fd.load_scenario(path).phases[0].actions[0]
    assert action.targets == ("crane_port", "crane_starboard")
    assert action.value == 120.0
    path = _scenario(tmp_path, 'set = "crane_brake"\ntargets = "crane_port"\nvalue = "released"')
    action = fd.load_scenario(path).phases[0].actions[0]
    assert (action.set, action.targets, action.value) == ("crane_brake", ("crane_port",), 1.0)


@pytest.mark.parametrize(
    ("action", "reason"),
    [
        (
            'set = "crane_target"\ntargets = ["crane_prot"]\nvalue = "120 m"',
            '"crane_prot" is not a crane (did you mean "crane_port"?)',
        ),
        (
            'set = "crane_brake"\ntargets = ["cranes"]\nvalue = "loose"',
            "expected one of",
        ),
        (
            'set = "crane_target"\ntargets = ["P1P.valve"]\nvalue = "120 m"',
            '"P1P.valve" is a valve, not a crane',
        ),
    ],
)
def test_bad_crane_actions(tmp_path: Path, action: str, reason: str) -> None:
    path = _scenario(tmp_path, action)
    with pytest.raises(ModelError) as caught:
        fd.load_scenario(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: "), message
    assert reason in message and "expected" in message, message
