"""Scenario files: the shipped scenarios, selector expansion, conversions and bad input.

Expected names and capacities come from the specification of the reference dock
(docs/reference_dock.md: tank, group, valve and pump names; tank boxes and permeabilities), not
from the loader's output. Capacities are products of a few exact decimal factors, so they compare
with rel=1e-12.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import pytest

import floatdock as fd
from floatdock.hydraulics import Hole
from floatdock.io import ModelError
from floatdock.io.scenario import SCENARIO_SCHEMA, Scenario, load_scenario
from floatdock.io.schema import schema_keys
from floatdock.reference import reference_dock_path

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "data" / "scenarios"
DOCK_FILE = REPO / "data" / "docks" / "fd150.toml"
VESSEL_FILE = REPO / "data" / "vessels" / "rv115.toml"
DOCS = REPO / "docs" / "scenarios.md"
SHIPPED = sorted(SCENARIOS.glob("*.toml"))

REL = 1e-12

# ---- docs/reference_dock.md ----------------------------------------------------------------------
GROUPS = {
    "AP": ["P1P", "P2P", "P3P", "P4P", "P1C", "P2C", "WP1", "WP2"],
    "AS": ["P1S", "P2S", "P3S", "P4S", "P3C", "P4C", "WS1", "WS2"],
    "FP": ["P5P", "P6P", "P7P", "P8P", "P5C", "P6C", "WP3", "WP4"],
    "FS": ["P5S", "P6S", "P7S", "P8S", "P7C", "P8C", "WS3", "WS4"],
}
PONTOON_TANKS = [f"P{i}{band}" for i in range(1, 9) for band in "PCS"]
WALL_TANKS = [f"W{side}{i}" for side in "PS" for i in range(1, 5)]
ALL_TANKS = PONTOON_TANKS + WALL_TANKS
TANK_VALVES = {f"{tank}.valve" for tank in ALL_TANKS}
FLOODING_VALVES = {f"{group}.flood" for group in GROUPS}
CROSSOVER_VALVES = {"AP-AS", "FP-FS", "AP-FP", "AS-FS"}
PUMPS = {f"{group}.pump" for group in GROUPS}
COMPARTMENT = 18.75
BAND_WIDTH = {"P": 13.0, "C": 14.0, "S": 13.0}
PONTOON_DEPTH, PONTOON_PERMEABILITY = 4.5, 0.97
WALL_TANK_LENGTH, WALL_WIDTH, WALL_TANK_HEIGHT, WALL_PERMEABILITY = 37.5, 4.0, 6.0, 0.95
MOORING_WATER_DEPTH = 22.0
# RV115 (docs/reference_dock.md): 8000 t, LCG 55 m, KG 7.5 m; the rope and fender points of its file
# were laid out for its origin at dock (20, 0, 6.1) (the file's [mooring] docked_origin).
VESSEL_MASS, VESSEL_LCG, VESSEL_KG, DOCKED_X = 8.0e6, 55.0, 7.5, 20.0
VESSEL_SCENARIOS = ("vessel_docking", "vessel_docking_manual", "vessel_undocking")


def capacity(tank: str) -> float:
    """A tank's capacity from the specification: permeability × box volume, m³."""
    if tank.startswith("W"):
        return WALL_PERMEABILITY * WALL_TANK_LENGTH * WALL_WIDTH * WALL_TANK_HEIGHT
    return PONTOON_PERMEABILITY * COMPARTMENT * BAND_WIDTH[tank[-1]] * PONTOON_DEPTH


# ---- the shipped scenarios -------------------------------------------------------------------


def test_there_are_shipped_scenarios() -> None:
    assert {path.stem for path in SHIPPED} >= {
        "deballasting",
        "ballasting",
        "gravity_ballasting_maintenance",
        "free_decay_heave",
        "free_decay_roll",
        "free_decay_pitch",
        "gravity_flooding_fixed",
        "vessel_docking",
        "vessel_undocking",
    }


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_scenario_loads(path: Path) -> None:
    scenario = load_scenario(path)
    assert isinstance(scenario, Scenario)
    assert scenario.name == path.stem
    assert scenario.description
    assert scenario.source == path
    assert scenario.text == path.read_text(encoding="utf-8")
    assert scenario.text.startswith("#"), "each scenario file starts with a header comment"
    assert scenario.dock.name == "FD150"
    assert scenario.phases
    if path.stem in VESSEL_SCENARIOS:
        vessel = scenario.vessel
        assert vessel is not None
        assert vessel.model.name == "RV115"
        assert vessel.model.source.resolve() == VESSEL_FILE.resolve()
        assert vessel.x == DOCKED_X
        assert vessel.ropes == "winch"
        assert vessel.damping_ratio == (0.05,) * 6
        condition = vessel.model.docking_condition
        assert (condition.mass, condition.lcg, condition.vcg) == (
            VESSEL_MASS,
            VESSEL_LCG,
            VESSEL_KG,
        )
        assert scenario.initial.vessel_on_blocks is (path.stem == "vessel_undocking")
    else:
        assert scenario.vessel is None
        assert scenario.initial.vessel_on_blocks is False
        assert all(
            c.quantity != "block_load_fraction" for p in scenario.phases for c in p.stop_when
        )


def test_deballasting() -> None:
    scenario = load_scenario(SCENARIOS / "deballasting.toml")
    assert scenario.initial.ballast == "level"
    assert scenario.initial.draft == 13.0
    assert dict(scenario.initial.tank_volume) == {}
    assert scenario.solver.output_interval == 10.0
    (phase,) = scenario.phases
    assert phase.max_duration == 5 * 3600.0
    assert [(s.quantity, s.value) for s in phase.stop_when] == [("draft_mid", 2.7)]
    valves, pumps = phase.actions
    assert (valves.at, valves.set, valves.value) == (0.0, "valve_opening", 90.0)
    assert set(valves.targets) == TANK_VALVES and len(valves.targets) == 32
    assert (pumps.at, pumps.set, pumps.value) == (0.0, "pump_speed", 1.0)
    assert set(pumps.targets) == PUMPS


def test_ballasting_is_by_gravity() -> None:
    scenario = load_scenario(SCENARIOS / "ballasting.toml")
    assert (scenario.initial.ballast, scenario.initial.draft) == ("level", 2.7)
    assert dict(scenario.initial.pump_speed) == {}
    (phase,) = scenario.phases
    assert phase.max_duration == 6 * 3600.0
    assert [(s.quantity, s.value) for s in phase.stop_when] == [("draft_mid", 11.7)]
    (action,) = phase.actions
    assert action.set == "valve_opening" and action.value == 90.0
    assert set(action.targets) == TANK_VALVES | FLOODING_VALVES
    assert len(action.targets) == 36
    assert all(a.set != "pump_speed" for a in phase.actions)


def test_gravity_ballasting_maintenance_floods_only_the_forward_tanks() -> None:
    scenario = load_scenario(SCENARIOS / "gravity_ballasting_maintenance.toml")
    assert scenario.initial.ballast == "volumes"
    assert scenario.initial.draft is None
    assert set(scenario.initial.tank_volume) == set(ALL_TANKS)
    assert all(volume == 0.0 for volume in scenario.initial.tank_volume.values())
    (phase,) = scenario.phases
    assert phase.max_duration == 3 * 3600.0
    assert [(s.quantity, s.value) for s in phase.stop_when] == [("draft_aft", -0.2)]
    (action,) = phase.actions
    forward = {f"P{i}{band}.valve" for i in (6, 7, 8) for band in "PCS"}
    assert set(action.targets) == forward | {"FP.flood", "FS.flood"}
    assert action.value == 90.0
    assert all(a.set != "pump_speed" for a in phase.actions)


@pytest.mark.parametrize(
    ("case", "offset"),
    [("heave", ("heave", 0.3)), ("roll", ("heel", 1.0)), ("pitch", ("trim", 0.2))],
)
def test_free_decay(case: str, offset: tuple[str, float]) -> None:
    scenario = load_scenario(SCENARIOS / f"free_decay_{case}.toml")
    initial = scenario.initial
    assert scenario.mooring is False
    assert scenario.dock_motion == "free"
    for key in ("heave", "heel", "trim"):
        assert getattr(initial, key) == (offset[1] if key == offset[0] else 0.0)
    assert dict(initial.valve_opening) == {} and dict(initial.pump_speed) == {}
    empty = set(WALL_TANKS) | {"P1C", "P8C"}
    for tank in ALL_TANKS:
        expected = 0.0 if tank in empty else capacity(tank)
        assert initial.tank_volume[tank] == pytest.approx(expected, rel=REL), tank
    assert scenario.damping_ratio == (0.02,) * 6
    assert scenario.solver.output_interval == 0.5
    (phase,) = scenario.phases
    assert (phase.name, phase.max_duration, phase.stop_when, phase.actions) == (
        "decay",
        300.0,
        (),
        (),
    )


def test_free_decay_draught_is_about_eight_metres() -> None:
    """The header's 'about 8.4 m': equilibrium of the lightship plus the full tanks' water."""
    scenario = load_scenario(SCENARIOS / "free_decay_heave.toml")
    dock = scenario.dock
    mass = dock.lightship.total_mass
    moment = [mass * c for c in dock.lightship.centre_of_mass]
    for tank in dock.tanks:
        water = scenario.initial.tank_volume[tank.name] * scenario.rho
        mass += water
        moment = [m + water * c for m, c in zip(moment, tank.centroid, strict=True)]
    cog = [m / mass for m in moment]
    result = fd.equilibrium(dock.hull(), mass, cog, rho=scenario.rho)
    assert 7.5 < result.draft < 9.0
    assert abs(result.heel) < 1e-6 and abs(result.trim) < 1e-6  # symmetric loading


def test_gravity_flooding_fixed() -> None:
    scenario = load_scenario(SCENARIOS / "gravity_flooding_fixed.toml")
    assert scenario.dock_motion == "fixed"
    assert (scenario.initial.ballast, scenario.initial.draft) == ("volumes", 8.0)
    assert all(volume == 0.0 for volume in scenario.initial.tank_volume.values())
    assert scenario.solver.output_interval == 5.0
    (phase,) = scenario.phases
    assert (phase.max_duration, phase.stop_when) == (2 * 3600.0, ())
    (action,) = phase.actions
    assert action.targets == ("P4C.valve", "AS.flood")  # network file order
    assert "P4C" in GROUPS["AS"]


def test_vessel_docking() -> None:
    scenario = load_scenario(SCENARIOS / "vessel_docking.toml")
    assert (scenario.initial.ballast, scenario.initial.draft) == ("level", 12.5)
    assert scenario.dock_motion == "free" and scenario.mooring is True
    assert scenario.solver.output_interval == 10.0
    touch, critical, working = scenario.phases
    assert (touch.name, touch.max_duration) == ("deballast_to_touch", 3 * 3600.0)
    assert [(s.quantity, s.value) for s in touch.stop_when] == [("block_load_fraction", 0.001)]
    valves, pumps = touch.actions
    assert (valves.set, valves.value, set(valves.targets)) == ("valve_opening", 90.0, TANK_VALVES)
    assert (pumps.set, pumps.value, set(pumps.targets)) == ("pump_speed", 1.0, PUMPS)
    assert (critical.name, critical.max_duration, critical.actions) == (
        "critical_period",
        2 * 3600.0,
        (),
    )
    assert [(s.quantity, s.value) for s in critical.stop_when] == [("block_load_fraction", 0.999)]
    assert (working.name, working.max_duration, working.actions) == (
        "to_working_draught",
        4 * 3600.0,
        (),
    )
    assert [(s.quantity, s.value) for s in working.stop_when] == [("draft_mid", 2.7)]


def test_vessel_undocking() -> None:
    scenario = load_scenario(SCENARIOS / "vessel_undocking.toml")
    assert (scenario.initial.ballast, scenario.initial.draft) == ("level", 2.7)
    assert scenario.initial.vessel_on_blocks is True
    assert dict(scenario.initial.pump_speed) == {}
    float_off, docking_draught = scenario.phases
    assert (float_off.name, float_off.max_duration) == ("ballast_to_float_off", 4 * 3600.0)
    assert [(s.quantity, s.value) for s in float_off.stop_when] == [("block_load_fraction", 0.001)]
    (action,) = float_off.actions
    assert action.set == "valve_opening" and action.value == 90.0
    assert set(action.targets) == TANK_VALVES | FLOODING_VALVES
    assert all(a.set != "pump_speed" for p in scenario.phases for a in p.actions)
    assert (docking_draught.name, docking_draught.max_duration) == (
        "to_docking_draught",
        4 * 3600.0,
    )
    assert [(s.quantity, s.value) for s in docking_draught.stop_when] == [("draft_mid", 12.5)]


# ---- a small scenario on FD150 for the rest --------------------------------------------------

MINI = f"""\
kind = "scenario"
name = "mini"
dock = "{DOCK_FILE.as_posix()}"

[initial]
ballast = "level"
draft = "8.0 m"

[solver]
output_interval = "10 s"

[[phase]]
name = "first"
max_duration = "1 h"
stop_when = {{ draft_mid = "2.7 m" }}

[[phase.action]]
at = "0 s"
set = "valve_opening"
targets = ["tank_valves"]
value = "90 deg"

[[phase.action]]
at = "10 s"
set = "pump_speed"
targets = ["pumps"]
value = 1.0
"""


def _write(tmp_path: Path, text: str, name: str = "scenario.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _mutate(old: str, new: str) -> str:
    assert MINI.count(old) == 1, old
    return MINI.replace(old, new)


def _targets(
    tmp_path: Path, targets: str, kind: str = "valve_opening", value: str = "90"
) -> tuple[str, ...]:
    """The resolved targets of the first action, set to ``kind`` with these targets."""
    text = _mutate(
        'set = "valve_opening"\ntargets = ["tank_valves"]\nvalue = "90 deg"',
        f'set = "{kind}"\ntargets = {targets}\nvalue = {value}',
    )
    return load_scenario(_write(tmp_path, text)).phases[0].actions[0].targets


def test_the_mini_scenario_is_valid(tmp_path: Path) -> None:
    scenario = load_scenario(_write(tmp_path, MINI))
    assert [a.at for a in scenario.phases[0].actions] == [0.0, 10.0]


@pytest.mark.parametrize(
    ("targets", "expected"),
    [
        ('["tank_valves"]', TANK_VALVES),
        ('"tank_valves"', TANK_VALVES),
        ('["tank_valves:AP"]', {f"{t}.valve" for t in GROUPS["AP"]}),
        ('["tank_valves:FS"]', {f"{t}.valve" for t in GROUPS["FS"]}),
        ('["flooding_valves"]', FLOODING_VALVES),
        ('["flooding_valves:AS"]', {"AS.flood"}),
        ('["crossover_valves"]', CROSSOVER_VALVES),
        ('["valves"]', TANK_VALVES | FLOODING_VALVES | CROSSOVER_VALVES),
        ('["P4C.valve", "AS.flood"]', {"P4C.valve", "AS.flood"}),
        ('["tank_valves:AP", "P1P.valve", "tank_valves", "P1P.valve"]', TANK_VALVES),
    ],
)
def test_valve_selectors(tmp_path: Path, targets: str, expected: set[str]) -> None:
    names = _targets(tmp_path, targets)
    assert set(names) == expected
    assert len(names) == len(expected), "duplicates are removed"
    order = [v.name for v in load_scenario(_write(tmp_path, MINI)).dock.network.valves]
    assert list(names) == [name for name in order if name in expected], "network file order"


def test_selector_counts_on_fd150(tmp_path: Path) -> None:
    assert len(_targets(tmp_path, '["tank_valves"]')) == 32
    assert len(_targets(tmp_path, '["flooding_valves"]')) == 4
    assert len(_targets(tmp_path, '["crossover_valves"]')) == 4
    assert len(_targets(tmp_path, '["tank_valves:AP"]')) == 8
    assert len(_targets(tmp_path, '["pumps"]', "pump_speed", "1.0")) == 4


@pytest.mark.parametrize(
    ("targets", "expected"),
    [
        ('["pumps"]', PUMPS),
        ('["pumps:FP"]', {"FP.pump"}),
        ('["AS.pump", "pumps:AS"]', {"AS.pump"}),
    ],
)
def test_pump_selectors(tmp_path: Path, targets: str, expected: set[str]) -> None:
    names = _targets(tmp_path, targets, "pump_speed", "0.5")
    assert set(names) == expected and len(names) == len(expected)


def test_defaults(tmp_path: Path) -> None:
    text = MINI.replace(f'dock = "{DOCK_FILE.as_posix()}"\n', "").replace(
        '[solver]\noutput_interval = "10 s"\n', ""
    )
    scenario = load_scenario(_write(tmp_path, text))
    assert scenario.dock.source == reference_dock_path()
    assert (scenario.rho, scenario.g) == (1025.0, 9.80665)
    assert scenario.water_depth == MOORING_WATER_DEPTH  # the dock's [mooring]
    assert scenario.dock_motion == "free"
    assert scenario.mooring is True  # FD150 has mooring lines
    assert scenario.damping_ratio == (0.05,) * 6
    assert scenario.holes == ()
    solver = scenario.solver
    assert (solver.output_interval, solver.relative_tolerance) == (10.0, 1e-6)
    assert (solver.absolute_tolerance_scale, solver.max_step, solver.linear_solver) == (
        1.0,
        0.0,
        "klu",
    )
    assert (scenario.limits.capsize_heel, scenario.limits.capsize_trim) == (15.0, 5.0)
    initial = scenario.initial
    assert (initial.heel, initial.trim, initial.heave) == (0.0, 0.0, 0.0)
    assert dict(initial.valve_opening) == {} and dict(initial.pump_speed) == {}


def test_every_setting_converts(tmp_path: Path) -> None:
    text = MINI.replace(
        'kind = "scenario"\n', 'kind = "scenario"\ndock_motion = "fixed"\nmooring = false\n'
    ).replace(
        "[solver]\n",
        """[environment]
rho = "1000 kg/m3"
g = 9.81
water_depth = "30 m"

[hydrodynamics]
damping_ratio = [0.1, 0.2, 0.3, "4 %", 0.5, 0.6]

[limits]
capsize_heel = "10 deg"
capsize_trim = "0.05 rad"

[solver]
relative_tolerance = 1e-5
absolute_tolerance_scale = 2.0
max_step = "1 min"
linear_solver = "dense"
""",
    )
    scenario = load_scenario(_write(tmp_path, text))
    assert (scenario.rho, scenario.g, scenario.water_depth) == (1000.0, 9.81, 30.0)
    assert (scenario.dock_motion, scenario.mooring) == ("fixed", False)
    assert scenario.damping_ratio == pytest.approx((0.1, 0.2, 0.3, 0.04, 0.5, 0.6), rel=REL)
    assert scenario.limits.capsize_heel == 10.0
    assert scenario.limits.capsize_trim == pytest.approx(math.degrees(0.05), rel=REL)
    solver = scenario.solver
    assert (solver.relative_tolerance, solver.absolute_tolerance_scale) == (1e-5, 2.0)
    assert (solver.max_step, solver.linear_solver) == (60.0, "dense")


VOLUMES = """\
[initial]
ballast = "volumes"
"""


def _volumes(tmp_path: Path, tables: str) -> Scenario:
    text = _mutate('[initial]\nballast = "level"\ndraft = "8.0 m"\n', VOLUMES + tables)
    return load_scenario(_write(tmp_path, text))


def test_fractions_convert_to_capacity_times_fraction(tmp_path: Path) -> None:
    scenario = _volumes(
        tmp_path,
        """[initial.tank_fill]
P3P = 0.25
"tanks:FS" = "50 %"
WP1 = 1.0

[initial.tank_volume]
P1C = "1000 m3"
WS1 = 100
""",
    )
    volume = scenario.initial.tank_volume
    assert set(volume) == set(ALL_TANKS), "every tank, 0 where not named"
    assert volume["P3P"] == pytest.approx(0.25 * capacity("P3P"), rel=REL)
    assert volume["WP1"] == pytest.approx(capacity("WP1"), rel=REL)
    for tank in GROUPS["FS"]:
        assert volume[tank] == pytest.approx(0.5 * capacity(tank), rel=REL), tank
    assert (volume["P1C"], volume["WS1"]) == (1000.0, 100.0)
    named = {"P3P", "WP1", "P1C", "WS1", *GROUPS["FS"]}
    assert all(volume[tank] == 0.0 for tank in ALL_TANKS if tank not in named)


def test_more_specific_entries_override_selectors(tmp_path: Path) -> None:
    scenario = _volumes(
        tmp_path,
        """[initial.tank_fill]
P1P = "50 %"
"tanks:AP" = 0.0
tanks = 1.0
""",
    )
    volume = scenario.initial.tank_volume
    assert volume["P1P"] == pytest.approx(0.5 * capacity("P1P"), rel=REL)
    assert all(volume[t] == 0.0 for t in GROUPS["AP"] if t != "P1P")
    others = [t for t in ALL_TANKS if t not in GROUPS["AP"]]
    assert all(volume[t] == pytest.approx(capacity(t), rel=REL) for t in others)


def test_initial_valves_and_pumps(tmp_path: Path) -> None:
    text = _mutate(
        'draft = "8.0 m"\n',
        """draft = "8.0 m"

[initial.valve_opening]
tank_valves = "45 deg"
"tank_valves:AP" = 90
P1P.valve = 0
"AS.flood" = 30

[initial.pump_speed]
pumps = 1.0
"pumps:AP" = 0.0
""",
    )
    initial = load_scenario(_write(tmp_path, text)).initial
    opening = dict(initial.valve_opening)
    assert set(opening) == TANK_VALVES | {"AS.flood"}
    assert opening["P1P.valve"] == 0.0
    assert all(opening[f"{t}.valve"] == 90.0 for t in GROUPS["AP"] if t != "P1P")
    assert all(opening[f"{t}.valve"] == 45.0 for g in ("AS", "FP", "FS") for t in GROUPS[g])
    assert opening["AS.flood"] == 30.0
    speeds = {"AP.pump": 0.0, "AS.pump": 1.0, "FP.pump": 1.0, "FS.pump": 1.0}
    assert dict(initial.pump_speed) == speeds


def test_holes_and_malfunction_actions(tmp_path: Path) -> None:
    text = MINI.replace(
        "[solver]\n",
        """[[hole]]
name = "crack"
tank = "P4C"
area = "0.01 m2"
position = [70.0, 0.0, 0.0]

[[hole]]
name = "pit"
tank = "P1P"
area = "20 cm2"
discharge_coefficient = 0.8

[solver]
""",
    ) + (
        """
[[phase.action]]
at = "20 min"
set = "hole_area"
targets = "holes"
value = "0.005 m2"

[[phase.action]]
at = "5 s"
set = "power_loss"

[[phase.action]]
at = "5 s"
set = "pump_failed"
targets = ["pumps:AS"]
value = false

[[phase.action]]
at = "30 s"
set = "valve_stuck"
targets = ["AP-AS"]
value = "45 deg"
"""
    )
    scenario = load_scenario(_write(tmp_path, text))
    crack, pit = scenario.holes
    assert crack == Hole("crack", "P4C", 0.01, 0.61, (70.0, 0.0, 0.0))
    assert (pit.name, pit.tank, pit.discharge_coefficient, pit.position) == (
        "pit",
        "P1P",
        0.8,
        None,
    )
    assert pit.area == pytest.approx(20e-4, rel=REL)
    actions = scenario.phases[0].actions
    # sorted by at; stable: the two actions at 5 s keep their file order
    assert [(a.at, a.set) for a in actions] == [
        (0.0, "valve_opening"),
        (5.0, "power_loss"),
        (5.0, "pump_failed"),
        (10.0, "pump_speed"),
        (30.0, "valve_stuck"),
        (1200.0, "hole_area"),
    ]
    by_set = {a.set: a for a in actions}
    assert (by_set["power_loss"].targets, by_set["power_loss"].value) == ((), 1.0)
    assert (by_set["pump_failed"].targets, by_set["pump_failed"].value) == (("AS.pump",), 0.0)
    assert (by_set["valve_stuck"].targets, by_set["valve_stuck"].value) == (("AP-AS",), 45.0)
    assert by_set["hole_area"].targets == ("crack", "pit")
    assert by_set["hole_area"].value == pytest.approx(0.005, rel=REL)


def test_stop_conditions_keep_their_order(tmp_path: Path) -> None:
    text = _mutate(
        'stop_when = { draft_mid = "2.7 m" }',
        'stop_when = { trim = "-1 deg", draft_fwd = "-20 cm", heel = 2.0 }',
    )
    (phase,) = load_scenario(_write(tmp_path, text)).phases
    assert [(s.quantity, s.value) for s in phase.stop_when] == [
        ("trim", -1.0),
        ("draft_fwd", pytest.approx(-0.2, rel=REL)),
        ("heel", 2.0),
    ]


VESSEL_TABLE = f"""[vessel]
file = "{VESSEL_FILE.as_posix()}"

"""


def _with_vessel(table: str = VESSEL_TABLE) -> str:
    return MINI.replace("[solver]\n", table + "[solver]\n")


def test_a_vessel_table_with_its_defaults(tmp_path: Path) -> None:
    scenario = load_scenario(_write(tmp_path, _with_vessel()))
    vessel = scenario.vessel
    assert vessel is not None and vessel.model.name == "RV115"
    assert vessel.x == DOCKED_X  # the vessel file's [mooring] docked_origin
    assert (vessel.ropes, vessel.damping_ratio) == ("winch", (0.05,) * 6)
    assert scenario.initial.vessel_on_blocks is False


def test_every_vessel_setting_converts(tmp_path: Path) -> None:
    table = (
        f'[vessel]\nfile = "{VESSEL_FILE.as_posix()}"\nx = "2150 cm"\nropes = "elastic"\n'
        'damping_ratio = [0.1, 0.2, "3 %", 0.4, 0.5, 0.6]\n\n'
    )
    text = _with_vessel(table).replace(
        'draft = "8.0 m"\n', 'draft = "8.0 m"\nvessel_on_blocks = true\n'
    )
    text = text.replace(
        'stop_when = { draft_mid = "2.7 m" }',
        'stop_when = { block_load_fraction = "0.1 %", freeboard_pontoon_cl = "30 cm" }',
    )
    scenario = load_scenario(_write(tmp_path, text))
    vessel = scenario.vessel
    assert vessel.x == pytest.approx(21.5, rel=REL)
    assert vessel.ropes == "elastic"
    assert vessel.damping_ratio == pytest.approx((0.1, 0.2, 0.03, 0.4, 0.5, 0.6), rel=REL)
    assert scenario.initial.vessel_on_blocks is True
    (phase,) = scenario.phases
    assert [(s.quantity, s.value) for s in phase.stop_when] == [
        ("block_load_fraction", pytest.approx(0.001, rel=REL)),
        ("freeboard_pontoon_cl", pytest.approx(0.3, rel=REL)),
    ]


def test_the_vessel_path_is_relative_to_the_scenario_file(tmp_path: Path) -> None:
    vessels = tmp_path / "vessels"
    vessels.mkdir()
    for name in ("rv115.toml", "rv115.stl", "rv115_hydrodynamics.nc"):
        shutil.copy(VESSEL_FILE.parent / name, vessels / name)
    (tmp_path / "scenarios").mkdir()
    text = _with_vessel('[vessel]\nfile = "../vessels/rv115.toml"\n\n')
    scenario = load_scenario(_write(tmp_path / "scenarios", text))
    assert scenario.vessel.model.source.resolve() == (vessels / "rv115.toml").resolve()


def test_several_phases(tmp_path: Path) -> None:
    text = MINI + '\n[[phase]]\nname = "second"\nmax_duration = "30 min"\n'
    scenario = load_scenario(_write(tmp_path, text))
    assert [p.name for p in scenario.phases] == ["first", "second"]
    assert scenario.max_duration == 3600.0 + 1800.0
    assert scenario.phase("second").stop_when == ()
    assert scenario.summary()["phase_count"] == 2


def test_the_dock_path_is_relative_to_the_scenario_file(tmp_path: Path) -> None:
    (tmp_path / "docks").mkdir()
    (tmp_path / "scenarios").mkdir()
    shutil.copy(DOCK_FILE, tmp_path / "docks" / "fd150.toml")
    shutil.copy(DOCK_FILE.with_name("fd150_hydrodynamics.nc"), tmp_path / "docks")
    text = MINI.replace(DOCK_FILE.as_posix(), "../docks/fd150.toml")
    scenario = load_scenario(_write(tmp_path / "scenarios", text))
    assert scenario.dock.source.resolve() == (tmp_path / "docks" / "fd150.toml").resolve()


def test_scenarios_are_frozen(tmp_path: Path) -> None:
    scenario = load_scenario(_write(tmp_path, MINI))
    with pytest.raises(AttributeError):
        scenario.name = "other"  # type: ignore[misc]
    with pytest.raises(TypeError):
        scenario.initial.valve_opening["x"] = 1.0  # type: ignore[index]


# ---- the documentation covers the schema -----------------------------------------------------


def _doc_section(text: str, table: str) -> str | None:
    """The text under the heading that names the table (`[x]` or `[[x]]`), if any."""
    lines = text.splitlines()
    tokens = (f"`[{table}]`", f"`[[{table}]]`") if table else ("Top-level keys",)
    for index, line in enumerate(lines):
        if line.startswith("#") and any(t in line for t in tokens):
            level = len(line) - len(line.lstrip("#"))
            end = next(
                (
                    j
                    for j in range(index + 1, len(lines))
                    if lines[j].startswith("#")
                    and len(lines[j]) - len(lines[j].lstrip("#")) <= level
                ),
                len(lines),
            )
            return "\n".join(lines[index:end])
    return None


def test_every_key_is_documented() -> None:
    text = DOCS.read_text(encoding="utf-8")
    missing = []
    for table, field in schema_keys(SCENARIO_SCHEMA):
        section = _doc_section(text, table)
        if section is None or f"`{field.key}`" not in section:
            missing.append(f"[{table}] {field.key}")
    assert not missing, f"not documented in docs/scenarios.md: {missing}"


def test_every_shipped_scenario_is_documented() -> None:
    text = DOCS.read_text(encoding="utf-8")
    for path in SHIPPED:
        assert f"`{path.name}`" in text, path.name


# ---- bad input -------------------------------------------------------------------------------


def _assert_error(error: ModelError, path: Path, where: str, reason: str) -> None:
    """The message is ``file: [table] key = value: reason``, the reason states the expectation."""
    message = str(error)
    prefix = f"{path}: {where}: " if where else f"{path}: "
    assert message.startswith(prefix), f"{message!r} does not start with {prefix!r}"
    assert reason in message, message
    assert "expected" in message, message
    assert error.file == str(path)
    assert isinstance(error, fd.InputError)
    assert isinstance(error, ValueError)


ACTION_1 = "[[phase]] #1 (first) [[action]] #1"
ACTION_2 = "[[phase]] #1 (first) [[action]] #2"
LEVEL = '[initial]\nballast = "level"\ndraft = "8.0 m"\n'
TARGETS = 'targets = ["tank_valves"]'

#: case: ((old, new) text replacement in MINI, "[table] key = value" as written, reason)
BAD_SCENARIOS: dict[str, tuple[tuple[str, str], str, str]] = {
    "unknown key with a suggestion": (
        ('output_interval = "10 s"', 'output_intervall = "10 s"'),
        '[solver] output_intervall = "10 s"',
        'unknown key (did you mean "output_interval"?)',
    ),
    "unknown table with a suggestion": (
        ("[solver]\n", "[solvers]\n"),
        "[solvers]",
        'unknown table (did you mean "solver"?)',
    ),
    "wrong unit dimension": (
        ('draft = "8.0 m"', 'draft = "8.0 s"'),
        '[initial] draft = "8.0 s"',
        "has units of time; expected a positive length (m)",
    ),
    "angle with a length unit": (
        ('value = "90 deg"', 'value = "90 m"'),
        f'{ACTION_1} value = "90 m"',
        "has units of length; expected an angle (deg) in [0, 90]",
    ),
    "negative output interval": (
        ('output_interval = "10 s"', 'output_interval = "-10 s"'),
        '[solver] output_interval = "-10 s"',
        "expected a positive time (s)",
    ),
    "relative tolerance too large": (
        ('output_interval = "10 s"', "relative_tolerance = 0.1"),
        "[solver] relative_tolerance = 0.1",
        "expected a plain number (no unit) in (0, 0.1)",
    ),
    "unknown linear solver": (
        ('output_interval = "10 s"', 'linear_solver = "kul"'),
        '[solver] linear_solver = "kul"',
        'did you mean "klu"?',
    ),
    "unknown stop quantity": (
        ('stop_when = { draft_mid = "2.7 m" }', 'stop_when = { draft_middle = "2.7 m" }'),
        '[[phase]] #1 (first) [stop_when] draft_middle = "2.7 m"',
        'unknown key (did you mean "draft_mid"?); expected one of block_load_fraction, '
        "draft_aft, draft_fwd, draft_mid, freeboard_pontoon_cl, heel, trim",
    ),
    "block load fraction above one": (
        ('stop_when = { draft_mid = "2.7 m" }', "stop_when = { block_load_fraction = 1.5 }"),
        "[[phase]] #1 (first) [stop_when] block_load_fraction = 1.5",
        "expected a plain number (no unit) in [0, 1]",
    ),
    "pontoon freeboard with a time unit": (
        ('stop_when = { draft_mid = "2.7 m" }', 'stop_when = { freeboard_pontoon_cl = "0.3 s" }'),
        '[[phase]] #1 (first) [stop_when] freeboard_pontoon_cl = "0.3 s"',
        "has units of time; expected a length (m)",
    ),
    "stop heel beyond the capsize limit": (
        ('stop_when = { draft_mid = "2.7 m" }', 'stop_when = { heel = "20 deg" }'),
        '[[phase]] #1 (first) [stop_when] heel = "20 deg"',
        "expected |heel| < [limits] capsize_heel (15 deg)",
    ),
    "unknown target with a suggestion": (
        (TARGETS, 'targets = ["P1P.valv"]'),
        f'{ACTION_1} targets = ["P1P.valv"]',
        '"P1P.valv" is not a valve (did you mean "P1P.valve"?); expected valve names',
    ),
    "unknown selector with a suggestion": (
        (TARGETS, 'targets = ["tank_valve"]'),
        f'{ACTION_1} targets = ["tank_valve"]',
        '"tank_valve" is not a valve (did you mean "tank_valves"?)',
    ),
    "unknown group": (
        (TARGETS, 'targets = ["tank_valves:XP"]'),
        f'{ACTION_1} targets = ["tank_valves:XP"]',
        'dock FD150 has no pump group "XP" (did you mean "FP"?)',
    ),
    "a group on a selector without groups": (
        (TARGETS, 'targets = ["crossover_valves:AP"]'),
        f'{ACTION_1} targets = ["crossover_valves:AP"]',
        '"crossover_valves" takes no group',
    ),
    "a pump targeted by valve_opening": (
        (TARGETS, 'targets = ["tank_valves", "AP.pump"]'),
        f'{ACTION_1} targets = ["tank_valves", "AP.pump"]',
        '"AP.pump" is a pump, not a valve; expected valve names or the selectors',
    ),
    "the pump selector targeted by valve_opening": (
        (TARGETS, 'targets = ["pumps"]'),
        f'{ACTION_1} targets = ["pumps"]',
        '"pumps" is a pump selector, not a valve',
    ),
    "a pipe targeted by valve_opening": (
        (TARGETS, 'targets = ["AP.main1"]'),
        f'{ACTION_1} targets = ["AP.main1"]',
        '"AP.main1" is a pipe link, not a valve',
    ),
    "a tank targeted by valve_opening": (
        (TARGETS, 'targets = ["P4C"]'),
        f'{ACTION_1} targets = ["P4C"]',
        '"P4C" is a tank, not a valve (did you mean "P4C.valve"?)',
    ),
    "a valve targeted by pump_speed": (
        ('targets = ["pumps"]', 'targets = ["AP.flood"]'),
        f'{ACTION_2} targets = ["AP.flood"]',
        '"AP.flood" is a valve, not a pump',
    ),
    "an empty target list": (
        (TARGETS, "targets = []"),
        f"{ACTION_1} targets = []",
        "expected a string or a non-empty array of strings",
    ),
    "an unknown hole": (
        (
            'set = "pump_speed"\ntargets = ["pumps"]\nvalue = 1.0',
            'set = "hole_area"\ntargets = ["crack"]\nvalue = "0.1 m2"',
        ),
        f'{ACTION_2} targets = ["crack"]',
        '"crack": the scenario has no [[hole]]',
    ),
    "targets for power_loss": (
        ('set = "pump_speed"', 'set = "power_loss"'),
        f'{ACTION_2} targets = ["pumps"]',
        'unknown key for set = "power_loss"',
    ),
    "pump_failed with a number": (
        ('set = "pump_speed"', 'set = "pump_failed"'),
        f"{ACTION_2} value = 1.0",
        "is not a boolean; expected a boolean (true or false)",
    ),
    "unknown action": (
        ('set = "pump_speed"', 'set = "pump_sped"'),
        f'{ACTION_2} set = "pump_sped"',
        'is not a valid choice (did you mean "pump_speed"?)',
    ),
    "valve opening above 90 deg": (
        ('value = "90 deg"', 'value = "95 deg"'),
        f'{ACTION_1} value = "95 deg"',
        "expected an angle (deg) in [0, 90]",
    ),
    "negative pump speed": (
        ("value = 1.0", "value = -1.0"),
        f"{ACTION_2} value = -1.0",
        "expected a nonnegative plain number",
    ),
    "action after the phase's max duration": (
        ('at = "10 s"', 'at = "2 h"'),
        f'{ACTION_2} at = "2 h"',
        "is not before the phase's max_duration (3600 s); expected 0 ≤ at < max_duration",
    ),
    "action at the phase's max duration": (
        ('at = "10 s"', 'at = "60 min"'),
        f'{ACTION_2} at = "60 min"',
        "expected 0 ≤ at < max_duration",
    ),
    "negative action time": (
        ('at = "10 s"', 'at = "-1 s"'),
        f'{ACTION_2} at = "-1 s"',
        "expected a nonnegative time (s)",
    ),
    "zero max duration": (
        ('max_duration = "1 h"', "max_duration = 0"),
        "[[phase]] #1 (first) max_duration = 0",
        "expected a positive time (s)",
    ),
    "missing dock file": (
        (f'dock = "{DOCK_FILE.as_posix()}"', 'dock = "fd151.toml"'),
        'dock = "fd151.toml"',
        "no such file (",
    ),
    "no phase": (
        (MINI[MINI.index("[[phase]]") :], ""),
        "phase",
        "missing; expected an array of tables",
    ),
    "duplicate phase names": (
        (MINI[MINI.index("[[phase]]") :], MINI[MINI.index("[[phase]]") :] * 2),
        '[[phase]] #2 (first) name = "first"',
        "also names [[phase]] #1 (first); expected unique phase names",
    ),
    "level without draft": (
        (LEVEL, '[initial]\nballast = "level"\n'),
        "[initial] draft",
        'missing; with ballast = "level" expected the draught',
    ),
    "fixed without draft": (
        (LEVEL, '[initial]\nballast = "volumes"\n'),
        "[initial] draft",
        'missing; with dock_motion = "fixed" expected the draught',
    ),
    "draft with volumes on a free dock": (
        (LEVEL, '[initial]\nballast = "volumes"\ndraft = "8.0 m"\n'),
        '[initial] draft = "8.0 m"',
        'is used only with ballast = "level" or dock_motion = "fixed"',
    ),
    "draft above the hull": (
        ('draft = "8.0 m"', 'draft = "16 m"'),
        '[initial] draft = "16 m"',
        "expected less than the hull's depth (16 m)",
    ),
    "missing ballast mode": (
        ('ballast = "level"\n', ""),
        "[initial] ballast",
        'missing; expected one of "level", "volumes"',
    ),
    "tank volumes with level ballast": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\n[initial.tank_volume]\nP1P = 10\n'),
        "[initial] tank_volume = { P1P = 10 }",
        'is used only with ballast = "volumes"',
    ),
    "volume above capacity": (
        (LEVEL, VOLUMES + '[initial.tank_volume]\nP3P = "1250 m3"\n'),
        '[initial.tank_volume] P3P = "1250 m3"',
        'tank "P3P": volume 1250 m³ exceeds its capacity 1063.97 m³; expected at most',
    ),
    "volume above capacity through a selector": (
        (LEVEL, VOLUMES + '[initial.tank_volume]\n"tanks:AP" = "1100 m3"\n'),
        '[initial.tank_volume] "tanks:AP" = "1100 m3"',
        'tank "P1P": volume 1100 m³ exceeds its capacity',
    ),
    "fill fraction above one": (
        (LEVEL, VOLUMES + "[initial.tank_fill]\nP3P = 1.5\n"),
        "[initial.tank_fill] P3P = 1.5",
        "expected a plain number (no unit) in [0, 1]",
    ),
    "unknown tank with a suggestion": (
        (LEVEL, VOLUMES + "[initial.tank_fill]\nP3PP = 0.5\n"),
        "[initial.tank_fill] P3PP = 0.5",
        '"P3PP" is not a tank (did you mean "P3P"?); expected tank names or the selectors',
    ),
    "volume and fill for one tank": (
        (LEVEL, VOLUMES + "[initial.tank_fill]\nP3P = 0.5\n[initial.tank_volume]\nP3P = 100\n"),
        "[initial.tank_fill] P3P = 0.5",
        'sets tank "P3P", which [initial.tank_volume] P3P sets too',
    ),
    "initial valve opening out of range": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\n[initial.valve_opening]\nP1P.valve = 95\n'),
        "[initial.valve_opening] P1P.valve = 95",
        "expected an angle (deg) in [0, 90]",
    ),
    "initial pump speed on a valve": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\n[initial.pump_speed]\n"tank_valves:AP" = 1\n'),
        '[initial.pump_speed] "tank_valves:AP" = 1',
        '"tank_valves:AP" is a valve selector, not a pump',
    ),
    "initial heel beyond the capsize limit": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\nheel = "20 deg"\n'),
        '[initial] heel = "20 deg"',
        "expected |heel| < [limits] capsize_heel (15 deg)",
    ),
    "initial trim at the capsize limit": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\ntrim = "5 deg"\n'),
        '[initial] trim = "5 deg"',
        "expected |trim| < [limits] capsize_trim (5 deg)",
    ),
    "heave on a fixed dock": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\nheave = 0.3\n'),
        "[initial] heave = 0.3",
        'with dock_motion = "fixed" the held draught is draft; expected heave = 0',
    ),
    "water shallower than the draught": (
        ("[solver]\n", '[environment]\nwater_depth = "8 m"\n\n[solver]\n'),
        '[environment] water_depth = "8 m"',
        "expected more than [initial] draft (8 m)",
    ),
    "six damping ratios": (
        ("[solver]\n", "[hydrodynamics]\ndamping_ratio = [0.05, 0.05]\n\n[solver]\n"),
        "[hydrodynamics] damping_ratio = [0.05, 0.05]",
        "has 2 elements; expected an array [surge, sway, heave, roll, pitch, yaw]",
    ),
    "mooring not a boolean": (
        ('name = "mini"\n', 'name = "mini"\nmooring = 1\n'),
        "mooring = 1",
        "is not a boolean; expected a boolean (true or false)",
    ),
    "a vessel given as a string": (
        ('name = "mini"\n', 'name = "mini"\nvessel = "rv115.toml"\n'),
        'vessel = "rv115.toml"',
        "expected a [vessel] table",
    ),
    "missing vessel file": (
        ("[solver]\n", '[vessel]\nfile = "rv116.toml"\n\n[solver]\n'),
        '[vessel] file = "rv116.toml"',
        "no such file (",
    ),
    "vessel without a file": (
        ("[solver]\n", '[vessel]\nx = "20 m"\n\n[solver]\n'),
        "[vessel] file",
        "missing; expected a vessel model file path",
    ),
    "unknown vessel key": (
        ("[solver]\n", VESSEL_TABLE.replace("\n\n", "\nposition = 20.0\n\n") + "[solver]\n"),
        "[vessel] position = 20.0",
        "expected one of block_friction, damping_ratio, file, lcg, mass, ropes, tcg, vcg, x",
    ),
    "wrong ropes choice": (
        ("[solver]\n", VESSEL_TABLE.replace("\n\n", '\nropes = "winches"\n\n') + "[solver]\n"),
        '[vessel] ropes = "winches"',
        'is not a valid choice (did you mean "winch"?); expected one of "winch", "elastic"',
    ),
    "vessel x with a time unit": (
        ("[solver]\n", VESSEL_TABLE.replace("\n\n", '\nx = "20 s"\n\n') + "[solver]\n"),
        '[vessel] x = "20 s"',
        "has units of time; expected a length (m)",
    ),
    "five vessel damping ratios": (
        (
            "[solver]\n",
            VESSEL_TABLE.replace("\n\n", "\ndamping_ratio = [0.1, 0.1, 0.1, 0.1, 0.1]\n\n")
            + "[solver]\n",
        ),
        "[vessel] damping_ratio = [0.1, 0.1, 0.1, 0.1, 0.1]",
        "has 5 elements; expected an array [surge, sway, heave, roll, pitch, yaw]",
    ),
    "block_load_fraction without a vessel": (
        ('stop_when = { draft_mid = "2.7 m" }', "stop_when = { block_load_fraction = 0.5 }"),
        "[[phase]] #1 (first) stop_when = { block_load_fraction = 0.5 }",
        "block_load_fraction needs a [vessel]; expected another quantity",
    ),
    "vessel_on_blocks without a vessel": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\nvessel_on_blocks = true\n'),
        "[initial] vessel_on_blocks = true",
        "needs a [vessel] and a dock with [blocks]; expected false",
    ),
    "vessel_on_blocks not a boolean": (
        ('draft = "8.0 m"\n', 'draft = "8.0 m"\nvessel_on_blocks = 1\n'),
        "[initial] vessel_on_blocks = 1",
        "is not a boolean; expected a boolean (true or false)",
    ),
    "hole in an unknown tank": (
        ("[solver]\n", '[[hole]]\nname = "crack"\ntank = "P4X"\narea = 0.01\n\n[solver]\n'),
        '[[hole]] #1 (crack) tank = "P4X"',
        "is not a tank of dock FD150 (did you mean",
    ),
    "hole named as a network link": (
        ("[solver]\n", '[[hole]]\nname = "AP.pump"\ntank = "P4C"\narea = 0.01\n\n[solver]\n'),
        '[[hole]] #1 (AP.pump) name = "AP.pump"',
        '"AP.pump" is already a network link of dock FD150; expected a name unused',
    ),
    "hole outside its tank": (
        (
            "[solver]\n",
            '[[hole]]\nname = "crack"\ntank = "P4C"\narea = 0.01\n'
            "position = [0.0, 0.0, 0.0]\n\n[solver]\n",
        ),
        "[[hole]] #1 (crack) position = [0.0, 0.0, 0.0]",
        'expected a point on or inside tank "P4C"',
    ),
    "hole area with a volume unit": (
        ("[solver]\n", '[[hole]]\nname = "crack"\ntank = "P4C"\narea = "1 m3"\n\n[solver]\n'),
        '[[hole]] #1 (crack) area = "1 m3"',
        "has units of volume; expected a positive area (m²)",
    ),
}


@pytest.mark.parametrize("case", list(BAD_SCENARIOS), ids=list(BAD_SCENARIOS))
def test_bad_scenario_files(tmp_path: Path, case: str) -> None:
    (old, new), where, reason = BAD_SCENARIOS[case]
    text = _mutate(old, new)
    if case in ("fixed without draft", "heave on a fixed dock"):
        text = text.replace('kind = "scenario"\n', 'kind = "scenario"\ndock_motion = "fixed"\n')
    path = _write(tmp_path, text, "bad.toml")
    with pytest.raises(ModelError) as caught:
        load_scenario(path)
    _assert_error(caught.value, path, where, reason)


@pytest.mark.parametrize(
    ("case", "table", "key", "value"),
    [
        ("unknown key with a suggestion", "[solver]", "output_intervall", "10 s"),
        ("wrong unit dimension", "[initial]", "draft", "8.0 s"),
        ("a pump targeted by valve_opening", ACTION_1, "targets", ["tank_valves", "AP.pump"]),
        ("volume above capacity", "[initial.tank_volume]", "P3P", "1250 m3"),
        ("action after the phase's max duration", ACTION_2, "at", "2 h"),
        ("missing dock file", "", "dock", "fd151.toml"),
        ("level without draft", "[initial]", "draft", None),
        ("missing vessel file", "[vessel]", "file", "rv116.toml"),
        ("wrong ropes choice", "[vessel]", "ropes", "winches"),
        ("vessel_on_blocks without a vessel", "[initial]", "vessel_on_blocks", True),
    ],
)
def test_error_attributes(tmp_path: Path, case: str, table: str, key: str, value: object) -> None:
    (old, new), _, _ = BAD_SCENARIOS[case]
    path = _write(tmp_path, _mutate(old, new), "bad.toml")
    with pytest.raises(ModelError) as caught:
        load_scenario(path)
    error = caught.value
    assert (error.file, error.table, error.key, error.value) == (str(path), table, key, value)


def test_an_empty_phase_array(tmp_path: Path) -> None:
    text = MINI[: MINI.index("[[phase]]")].replace('name = "mini"\n', 'name = "mini"\nphase = []\n')
    path = _write(tmp_path, text, "bad.toml")
    with pytest.raises(ModelError) as caught:
        load_scenario(path)
    _assert_error(caught.value, path, "phase = []", "expected at least 1 entries")


def test_missing_dock_file_names_the_resolved_path(tmp_path: Path) -> None:
    (old, new), _, _ = BAD_SCENARIOS["missing dock file"]
    path = _write(tmp_path, _mutate(old, new), "bad.toml")
    with pytest.raises(ModelError, match=re.escape(str(tmp_path / "fd151.toml"))):
        load_scenario(path)


def test_an_invalid_dock_file_raises_its_own_error(tmp_path: Path) -> None:
    dock = tmp_path / "dock.toml"
    dock.write_text(DOCK_FILE.read_text().replace('length = "150 m"', 'length = "150 t"'))
    path = _write(tmp_path, MINI.replace(DOCK_FILE.as_posix(), "dock.toml"))
    with pytest.raises(ModelError, match=re.escape(f'{dock}: [hull] length = "150 t"')):
        load_scenario(path)


def test_a_dock_file_is_not_a_scenario() -> None:
    with pytest.raises(ModelError) as caught:
        load_scenario(DOCK_FILE)
    _assert_error(caught.value, DOCK_FILE, 'kind = "dock"', 'expected kind = "scenario"')


def test_missing_scenario_file(tmp_path: Path) -> None:
    path = tmp_path / "absent.toml"
    with pytest.raises(ModelError, match=re.escape(f"{path}: cannot open")):
        load_scenario(path)


def test_not_toml(tmp_path: Path) -> None:
    path = _write(tmp_path, MINI + "\nx = = 1\n", "bad.toml")
    with pytest.raises(ModelError, match=re.escape(f"{path}: not valid TOML")):
        load_scenario(path)
