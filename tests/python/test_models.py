"""Model files: the reference dock and vessel against their specification, and bad input.

The reference numbers below are copied from the specification (docs/reference_dock.md in this
repository), not from the loader's output: the file and the loader must reproduce them.
Values that pass through the unit conversion compare with rel=1e-12 (one or two float roundings
of a product); figures the specification itself rounds ("about") carry their own tolerance.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock.io import (
    DOCK_SCHEMA,
    VESSEL_SCHEMA,
    CheckValve,
    DockModel,
    ModelError,
    Pipe,
    Pump,
    Valve,
    VesselModel,
    load_dock,
    load_model,
    load_vessel,
)
from floatdock.io.schema import schema_keys

REPO = Path(__file__).resolve().parents[2]
DOCK_FILE = REPO / "data" / "docks" / "fd150.toml"
VESSEL_FILE = REPO / "data" / "vessels" / "rv115.toml"
VESSEL_MESH = REPO / "data" / "vessels" / "rv115.stl"
VESSEL_OFFSETS = REPO / "data" / "vessels" / "rv115_offsets.csv"
DOCS = REPO / "docs" / "models.md"

REL = 1e-12
TONNE = 1000.0

# ---- docs/reference_dock.md, "Dock FD150" --------------------------------------------------------
LENGTH, BREADTH, PONTOON_DEPTH, WALL_WIDTH, WALL_TOP = 150.0, 40.0, 4.5, 4.0, 16.0
CLEAR_BREADTH = 32.0
STRUCTURE_MASS, LCG, TCG, VCG = 7700 * TONNE, 75.0, 0.0, 6.0
CRANE_MASS, CRANE_PORT_X, CRANE_STARBOARD_X, CRANE_ABOVE_DECK = 150 * TONNE, 50.0, 100.0, 10.0
LIGHTSHIP_TOTAL = 8000 * TONNE
WORKING_DRAFT, LIFTING_CAPACITY, MAX_DRAFT, TOP_FREEBOARD = 2.7, 14000 * TONNE, 13.0, 3.0
PONTOON_PERMEABILITY, WALL_PERMEABILITY = 0.97, 0.95
COMPARTMENT = 18.75
BANDS = {"P": (7.0, 20.0), "C": (-7.0, 7.0), "S": (-20.0, -7.0)}
WALL_TANK_LENGTH, WALL_TANK_Z = 37.5, (4.5, 10.5)
WALL_BANDS = {"WP": (16.0, 20.0), "WS": (-20.0, -16.0)}
GROUPS = {
    "AP": ["P1P", "P2P", "P3P", "P4P", "P1C", "P2C", "WP1", "WP2"],
    "AS": ["P1S", "P2S", "P3S", "P4S", "P3C", "P4C", "WS1", "WS2"],
    "FP": ["P5P", "P6P", "P7P", "P8P", "P5C", "P6C", "WP3", "WP4"],
    "FS": ["P5S", "P6S", "P7S", "P8S", "P7C", "P8C", "WS3", "WS4"],
}
PUMP_SUCTION_Z = 0.5
MAIN_DIAMETER, MAIN_SEGMENT = 0.5, 18.75
BRANCH_DIAMETER, BRANCH_LENGTH, BRANCH_K = 0.3, 10.0, 1.5
DISCHARGE_DIAMETER, DISCHARGE_LENGTH, OUTLET_Z, SEA_CHEST_Z = 0.5, 20.0, 1.0, 0.3
CROSSOVER_DIAMETER = 0.4
CROSSOVERS = [{"AP", "AS"}, {"FP", "FS"}, {"AP", "FP"}, {"AS", "FS"}]
ROUGHNESS = 0.1e-3
RATED_FLOW, RATED_HEAD = 2400.0 / 3600.0, 12.0
VALVE_CURVE = {
    90: 0.24,
    80: 0.52,
    70: 1.54,
    60: 3.91,
    50: 10.8,
    45: 18.7,
    40: 32.6,
    30: 118,
    20: 751,
}
VALVE_TRAVEL, VALVE_TRAVEL_TIME = 90.0, 30.0
BLOCK_TOP, BLOCK_HEIGHT = 6.1, 1.6
KEEL_BLOCKS, KEEL_X, KEEL_SPACING = 45, (20.0, 130.0), 2.5
SIDE_BLOCKS, SIDE_Y, SIDE_X, SIDE_SPACING = 15, 4.5, (40.0, 110.0), 5.0
CAP, WOOD_LAYERS, WOOD_LAYER = (1.0, 1.2), 2, 0.15
BLOCK_STIFFNESS, CRUSHING_PRESSURE, CRUSHED_STIFFNESS, BLOCK_FRICTION = 1.5e9, 4e6, 0.3e9, 0.3
CHAIN_DIAMETER, CHAIN_MASS, CHAIN_EA = 0.076, 115.0, 4.93e8
FAIRLEAD_Z, LINE_LENGTH, ANCHOR_DISTANCE, ANCHOR_ANGLE, WATER_DEPTH = 14.0, 260.0, 240.0, 45.0, 22.0
YOUNGS_MODULUS, POISSON = 206e9, 0.3
# (thickness, width, orientation, count): bottom, pontoon deck, bulkheads, wall shells, top decks
PLATES = [
    (0.016, 40.0, "horizontal", 1),
    (0.014, 40.0, "horizontal", 1),
    (0.012, 4.5, "vertical", 2),
    (0.014, 11.5, "vertical", 4),
    (0.012, 4.0, "horizontal", 2),
]
GIRDER_EI, GIRDER_NEUTRAL_AXIS = 1.2e13, 5.0  # "about", "near"

# ---- docs/reference_dock.md, "Vessel RV115" ------------------------------------------------------
V_LENGTH, V_BREADTH, V_DEPTH = 115.0, 22.0, 10.0
V_MASS, V_LCG, V_KG, V_DRAFT, V_TRIM = 8000 * TONNE, 55.0, 7.5, 4.8, 1.0
ROPES_PER_SIDE, ROPE_DIAMETER, ROPE_EA, ROPE_PRETENSION = 4, 0.064, 2.0e7, 50e3


@pytest.fixture(scope="module")
def dock() -> DockModel:
    return load_dock(DOCK_FILE)


@pytest.fixture(scope="module")
def vessel() -> VesselModel:
    return load_vessel(VESSEL_FILE)


# ---- the reference dock ------------------------------------------------------------------


def test_dock_hull(dock: DockModel) -> None:
    hull = dock.hull_spec
    assert hull.type == "u_dock"
    assert (hull.length, hull.breadth, hull.pontoon_depth, hull.wall_width, hull.wall_top) == (
        LENGTH,
        BREADTH,
        PONTOON_DEPTH,
        WALL_WIDTH,
        WALL_TOP,
    )
    assert hull.clear_breadth == CLEAR_BREADTH
    assert dock.name == "FD150"
    assert dock.source == DOCK_FILE


def test_dock_hull_builds_the_u_section(dock: DockModel) -> None:
    hull = dock.hull()
    # closed form: pontoon box plus two wall boxes
    volume = LENGTH * (BREADTH * PONTOON_DEPTH + 2 * WALL_WIDTH * (WALL_TOP - PONTOON_DEPTH))
    assert hull.volume == pytest.approx(volume, rel=1e-12)
    np.testing.assert_allclose(hull.bounds, [[0, -20, 0], [150, 20, 16]], atol=1e-12)


def test_dock_lightship(dock: DockModel) -> None:
    ship = dock.lightship
    assert ship.mass == pytest.approx(STRUCTURE_MASS, rel=REL)
    assert (ship.lcg, ship.tcg, ship.vcg) == (LCG, TCG, VCG)
    assert (ship.distribution, ship.x_start, ship.x_end) == ("uniform", 0.0, LENGTH)
    cranes = {p.name: p for p in ship.point_masses}
    assert len(cranes) == 2
    port, starboard = cranes["crane_port"], cranes["crane_starboard"]
    for crane, x, side in ((port, CRANE_PORT_X, 1), (starboard, CRANE_STARBOARD_X, -1)):
        assert crane.mass == pytest.approx(CRANE_MASS, rel=REL)
        assert crane.position[0] == x
        # on the wall top of its side, centre of mass 10 m above the top deck
        assert BREADTH / 2 - WALL_WIDTH <= side * crane.position[1] <= BREADTH / 2
        assert crane.position[2] == WALL_TOP + CRANE_ABOVE_DECK
    assert ship.total_mass == pytest.approx(LIGHTSHIP_TOTAL, rel=REL)
    # centre of the total: moments by hand from the specification
    x = (STRUCTURE_MASS * LCG + CRANE_MASS * (CRANE_PORT_X + CRANE_STARBOARD_X)) / LIGHTSHIP_TOTAL
    z = (STRUCTURE_MASS * VCG + 2 * CRANE_MASS * (WALL_TOP + CRANE_ABOVE_DECK)) / LIGHTSHIP_TOTAL
    assert ship.centre_of_mass == pytest.approx((x, 0.0, z), rel=REL, abs=1e-12)


def test_dock_operating_figures(dock: DockModel) -> None:
    op = dock.operating
    assert op is not None
    assert op.working_draft == WORKING_DRAFT
    assert op.lifting_capacity == pytest.approx(LIFTING_CAPACITY, rel=REL)
    assert op.max_submerged_draft == MAX_DRAFT
    assert dock.hull_spec.wall_top - op.max_submerged_draft == TOP_FREEBOARD


def _spec_tanks() -> dict[str, tuple[tuple[float, float], ...]]:
    """Name → (x, y, z) intervals, from the specification's words."""
    tanks = {}
    for i in range(1, 9):
        x = ((i - 1) * COMPARTMENT, i * COMPARTMENT)
        for band, y in BANDS.items():
            tanks[f"P{i}{band}"] = (x, y, (0.0, PONTOON_DEPTH))
    for prefix, y in WALL_BANDS.items():
        for i in range(1, 5):
            x = ((i - 1) * WALL_TANK_LENGTH, i * WALL_TANK_LENGTH)
            tanks[f"{prefix}{i}"] = (x, y, WALL_TANK_Z)
    return tanks


def test_dock_tanks(dock: DockModel) -> None:
    spec = _spec_tanks()
    assert len(dock.tanks) == 32
    assert [t.name for t in dock.tanks] == list(spec)  # P1P, P1C, P1S, …, WP1…WP4, WS1…WS4
    for tank in dock.tanks:
        for got, want in zip((tank.x, tank.y, tank.z), spec[tank.name], strict=True):
            assert got == pytest.approx(want, rel=REL, abs=1e-12), tank.name
        wall = tank.name.startswith("W")
        assert tank.permeability == (WALL_PERMEABILITY if wall else PONTOON_PERMEABILITY)


def test_dock_tank_capacity_is_the_sum_over_the_specification(dock: DockModel) -> None:
    expected = 0.0
    for name, ((x0, x1), (y0, y1), (z0, z1)) in _spec_tanks().items():
        mu = WALL_PERMEABILITY if name.startswith("W") else PONTOON_PERMEABILITY
        expected += mu * (x1 - x0) * (y1 - y0) * (z1 - z0)
    assert sum(t.capacity for t in dock.tanks) == pytest.approx(expected, rel=1e-12)
    # and in closed form: the whole pontoon plus the walls up to z = 10.5
    closed = PONTOON_PERMEABILITY * LENGTH * BREADTH * PONTOON_DEPTH
    closed += WALL_PERMEABILITY * 2 * LENGTH * WALL_WIDTH * (10.5 - PONTOON_DEPTH)
    assert expected == pytest.approx(closed, rel=1e-12)
    assert dock.summary()["tank_capacity_m3"] == pytest.approx(closed, rel=1e-12)


def test_dock_pump_groups(dock: DockModel) -> None:
    assert {g.name: list(g.tanks) for g in dock.pump_groups} == GROUPS
    network = dock.network
    assert network is not None
    for group in dock.pump_groups:
        pump = network.link(group.pump)
        assert isinstance(pump, Pump)
        suction = network.node(pump.from_node)
        # in the wall at the group's midpoint, suction at z = 0.5 m
        xs = [x for name in group.tanks for x in dock.tank(name).x]
        assert suction.position[0] == pytest.approx(0.5 * (min(xs) + max(xs)), rel=REL)
        assert BREADTH / 2 - WALL_WIDTH <= abs(suction.position[1]) <= BREADTH / 2
        assert suction.position[2] == PUMP_SUCTION_Z


def test_dock_pumps_and_valve_models(dock: DockModel) -> None:
    network = dock.network
    assert network is not None
    assert len(network.pumps) == 4
    (model,) = network.pump_models.values()
    assert model.rated_flow == pytest.approx(RATED_FLOW, rel=REL)
    assert model.rated_head == RATED_HEAD
    h0, a1, a2 = model.coefficients
    for q in np.linspace(0.0, 0.9, 10):
        spec = 18.0 - 6.0 * (q / 0.6667) ** 2  # the specification rounds Q_r to 0.6667 m³/s
        assert h0 + a1 * q + a2 * q**2 == pytest.approx(spec, abs=2e-3)  # 6·2·(5e-5)·(Q/Q_r)²
    assert h0 + a1 * RATED_FLOW + a2 * RATED_FLOW**2 == pytest.approx(RATED_HEAD, rel=REL)
    (valve,) = network.valve_models.values()
    assert dict(zip(valve.opening, valve.loss_coefficient, strict=True)) == VALVE_CURVE
    assert (valve.travel, valve.travel_time) == (VALVE_TRAVEL, VALVE_TRAVEL_TIME)
    assert valve.rate == VALVE_TRAVEL / VALVE_TRAVEL_TIME


def _group_of(node: str) -> str:
    return node.split(".")[0]


def test_dock_piping(dock: DockModel) -> None:
    network = dock.network
    assert network is not None
    names = [n.name for n in network.nodes] + [link.name for link in network.links]
    assert len(names) == len(set(names))
    links_to = {}
    for link in network.links:
        links_to.setdefault(link.to_node, []).append(link)
    assert all(p.roughness == ROUGHNESS for p in network.pipes)
    # every tank: one DN300 tank valve into its tank node, fed by a DN300 10 m branch (K = 1.5)
    # from its group's DN500 main
    owner = {tank: group for group, tanks in GROUPS.items() for tank in tanks}
    for tank in dock.tanks:
        node = network.node(tank.name)
        assert node.type == "tank"
        (valve,) = links_to[tank.name]
        assert isinstance(valve, Valve)
        assert (valve.role, valve.diameter, valve.model) == ("tank", BRANCH_DIAMETER, "butterfly")
        (branch,) = links_to[valve.from_node]
        assert isinstance(branch, Pipe)
        assert (branch.diameter, branch.length) == (BRANCH_DIAMETER, BRANCH_LENGTH)
        assert branch.loss_coefficient == BRANCH_K
        assert _group_of(branch.from_node) == owner[tank.name]
    for group in GROUPS:
        mains = [p for p in network.pipes if p.name.startswith(f"{group}.main")]
        assert all(p.diameter == MAIN_DIAMETER for p in mains)
        lengths = [p.length for p in mains]
        # 18.75 m segments between compartments; the middle one split at the pump tee
        assert lengths[0] == lengths[-1] == MAIN_SEGMENT
        assert sum(lengths[1:-1]) == MAIN_SEGMENT
        pump = network.link(f"{group}.pump")
        (check,) = [c for c in network.check_valves if c.from_node == pump.to_node]
        assert isinstance(check, CheckValve)
        (discharge,) = [p for p in network.pipes if p.from_node == check.to_node]
        assert (discharge.diameter, discharge.length) == (DISCHARGE_DIAMETER, DISCHARGE_LENGTH)
        outlet = network.node(discharge.to_node)
        assert outlet.type == "outlet"
        assert outlet.position[2] == OUTLET_Z
        assert abs(outlet.position[1]) == BREADTH / 2  # on the outer wall
        (flood,) = [
            v for v in network.valves if v.role == "flooding" and v.to_node == pump.from_node
        ]
        assert flood.diameter == MAIN_DIAMETER
        chest = network.node(flood.from_node)
        assert (chest.type, chest.position[2]) == ("sea_chest", SEA_CHEST_Z)
    crossovers = [v for v in network.valves if v.role == "crossover"]
    assert [{_group_of(v.from_node), _group_of(v.to_node)} for v in crossovers] == CROSSOVERS
    assert all(v.diameter == CROSSOVER_DIAMETER for v in crossovers)
    assert len(network.valves) == 32 + 4 + 4


def test_dock_blocks(dock: DockModel) -> None:
    blocks = dock.blocks
    assert blocks is not None
    assert blocks.top == BLOCK_TOP
    assert blocks.top - dock.hull_spec.pontoon_depth == pytest.approx(BLOCK_HEIGHT, rel=1e-12)
    assert (blocks.cap_length, blocks.cap_width) == CAP
    assert (blocks.wood_layers, blocks.wood_layer_thickness) == (WOOD_LAYERS, WOOD_LAYER)
    assert blocks.stiffness == BLOCK_STIFFNESS
    assert blocks.crushing_pressure == CRUSHING_PRESSURE
    assert blocks.crushed_stiffness == CRUSHED_STIFFNESS
    assert blocks.friction == BLOCK_FRICTION
    keel = [b for b in blocks.blocks if b.y == 0.0]
    assert len(keel) == KEEL_BLOCKS
    assert [b.x for b in keel] == [KEEL_X[0] + k * KEEL_SPACING for k in range(KEEL_BLOCKS)]
    assert keel[-1].x == KEEL_X[1]
    for side in (1, -1):
        row = [b for b in blocks.blocks if b.y == side * SIDE_Y]
        assert len(row) == SIDE_BLOCKS
        assert [b.x for b in row] == [SIDE_X[0] + k * SIDE_SPACING for k in range(SIDE_BLOCKS)]
        assert row[-1].x == SIDE_X[1]
    assert len(blocks.blocks) == KEEL_BLOCKS + 2 * SIDE_BLOCKS
    assert len({b.name for b in blocks.blocks}) == len(blocks.blocks)


def test_dock_mooring(dock: DockModel) -> None:
    mooring = dock.mooring
    assert mooring is not None
    assert mooring.water_depth == WATER_DEPTH
    assert len(mooring.lines) == 4
    corners = set()
    for line in mooring.lines:
        kind = mooring.line_types[line.line_type]
        assert "chain" in kind.material
        assert kind.diameter == pytest.approx(CHAIN_DIAMETER, rel=REL)
        assert (kind.mass_per_length, kind.axial_stiffness) == (CHAIN_MASS, CHAIN_EA)
        x, y, z = line.fairlead
        assert x in (0.0, LENGTH)
        assert abs(y) == BREADTH / 2  # on the outer wall
        assert z == FAIRLEAD_Z
        corners.add((x, y))
        assert (line.length, line.anchor_distance) == (LINE_LENGTH, ANCHOR_DISTANCE)
        # 45° to the dock axis, pointing away from the dock at its corner
        bearing = math.radians(line.anchor_bearing)
        direction = np.array([math.cos(bearing), math.sin(bearing)])
        assert abs(direction[0]) == pytest.approx(math.cos(math.radians(ANCHOR_ANGLE)), rel=REL)
        assert np.sign(direction[0]) == (1 if x == LENGTH else -1)
        assert np.sign(direction[1]) == np.sign(y)
    assert len(corners) == 4


def test_dock_girder(dock: DockModel) -> None:
    girder = dock.girder
    assert girder is not None
    assert (girder.youngs_modulus, girder.poisson_ratio) == (YOUNGS_MODULUS, POISSON)
    kinds = sorted((p.thickness, p.width, p.orientation) for p in girder.plates)
    expected = sorted((t, w, o) for t, w, o, n in PLATES for _ in range(n))
    assert kinds == expected
    # EI from the plates (parallel-axis theorem): the specification says about 1.2e13 N·m²
    # with the neutral axis near z = 5 m; it gives one significant figure, so 10 % and 0.5 m.
    area = sum(p.thickness * p.width for p in girder.plates)
    neutral = sum(p.thickness * p.width * p.z for p in girder.plates) / area
    inertia = 0.0
    for p in girder.plates:
        own = p.thickness * p.width**3 / 12 if p.orientation == "vertical" else 0.0
        inertia += own + p.thickness * p.width * (p.z - neutral) ** 2
    assert neutral == pytest.approx(GIRDER_NEUTRAL_AXIS, abs=0.5)
    assert girder.youngs_modulus * inertia == pytest.approx(GIRDER_EI, rel=0.10)


def test_dock_summary(dock: DockModel) -> None:
    summary = dock.summary()
    assert summary["kind"] == "dock"
    assert (summary["length_m"], summary["breadth_m"], summary["depth_m"]) == (150, 40, 16)
    assert summary["lightship_mass_kg"] == pytest.approx(LIGHTSHIP_TOTAL, rel=REL)
    assert summary["tank_count"] == 32
    assert summary["top_deck_freeboard_at_max_submergence_m"] == TOP_FREEBOARD
    assert summary["block_count"] == 75
    assert summary["pump_count"] == 4


# ---- the reference vessel ----------------------------------------------------------------


def test_vessel(vessel: VesselModel) -> None:
    assert vessel.name == "RV115"
    assert vessel.hull_spec.type == "mesh"
    assert vessel.hull_spec.file == VESSEL_MESH  # resolved next to the TOML file
    (x0, y0, z0), (x1, y1, z1) = vessel.hull_spec.bounds
    assert (x1 - x0, y1 - y0, z1 - z0) == pytest.approx((V_LENGTH, V_BREADTH, V_DEPTH), rel=1e-6)
    condition = vessel.docking_condition
    assert condition.mass == pytest.approx(V_MASS, rel=REL)
    assert condition.centre_of_gravity == (V_LCG, 0.0, V_KG)
    assert (condition.expected_mean_draft, condition.expected_trim_by_stern) == (V_DRAFT, V_TRIM)
    assert vessel.hull().volume > 0.0
    summary = vessel.summary()
    assert summary["mass_kg"] == pytest.approx(V_MASS, rel=REL)
    assert summary["rope_count"] == 2 * ROPES_PER_SIDE


def test_vessel_ropes_and_fenders(vessel: VesselModel, dock: DockModel) -> None:
    mooring = vessel.mooring
    assert mooring is not None
    ropes = mooring.ropes
    assert sum(r.vessel_point[1] > 0 for r in ropes) == ROPES_PER_SIDE
    assert sum(r.vessel_point[1] < 0 for r in ropes) == ROPES_PER_SIDE
    inner = BREADTH / 2 - WALL_WIDTH
    for rope in ropes:
        kind = mooring.line_types[rope.line_type]
        assert kind.material == "polyester"
        assert kind.diameter == pytest.approx(ROPE_DIAMETER, rel=REL)
        assert kind.axial_stiffness == ROPE_EA
        assert rope.pretension == ROPE_PRETENSION
        assert rope.vessel_point[2] == V_DEPTH  # the deck edge
        assert rope.dock_point[2] == WALL_TOP  # the wall top
        assert inner <= abs(rope.dock_point[1]) <= BREADTH / 2
        assert np.sign(rope.dock_point[1]) == np.sign(rope.vessel_point[1])
    assert mooring.fenders
    for fender in mooring.fenders:
        assert abs(fender.position[1]) == inner  # the inner wall face
        assert dock.hull_spec.pontoon_depth < fender.position[2] <= WALL_TOP


def test_vessel_paths_are_relative_to_the_toml_file(tmp_path: Path, vessel: VesselModel) -> None:
    folder = tmp_path / "models"
    folder.mkdir()
    shutil.copy(VESSEL_FILE, folder / "rv115.toml")
    shutil.copy(VESSEL_MESH, folder / "rv115.stl")
    shutil.copy(VESSEL_FILE.with_name("rv115_hydrodynamics.nc"), folder)
    copy = load_vessel(folder / "rv115.toml")
    assert copy.hull_spec.file == (folder / "rv115.stl").resolve()
    assert copy.hull_spec.bounds == vessel.hull_spec.bounds


def test_vessel_from_offsets(tmp_path: Path, vessel: VesselModel) -> None:
    text = VESSEL_FILE.read_text().replace('type = "mesh"', 'type = "offsets"')
    text = text.replace('file = "rv115.stl"', f'file = "{VESSEL_OFFSETS.as_posix()}"')
    path = tmp_path / "rv115_offsets.toml"
    path.write_text(text)
    shutil.copy(VESSEL_FILE.with_name("rv115_hydrodynamics.nc"), tmp_path)
    offsets = load_vessel(path)  # an absolute path stays absolute
    assert offsets.hull_spec.type == "offsets"
    np.testing.assert_allclose(offsets.hull_spec.bounds, vessel.hull_spec.bounds, atol=1e-5)
    # the STL is the mesh of this table (make_rv115.py), stored in float32
    assert offsets.hull().volume == pytest.approx(vessel.hull().volume, rel=1e-5)


def test_load_model_dispatches_on_kind(dock: DockModel) -> None:
    assert isinstance(load_model(DOCK_FILE), DockModel)
    assert isinstance(load_model(VESSEL_FILE), VesselModel)


def test_models_are_frozen(dock: DockModel) -> None:
    with pytest.raises(AttributeError):
        dock.name = "other"  # type: ignore[misc]
    with pytest.raises(TypeError):
        dock.network.valve_models["x"] = None  # type: ignore[index,union-attr]


# ---- the documentation covers the schema ---------------------------------------------------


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


@pytest.mark.parametrize(("schema", "part"), [(DOCK_SCHEMA, "dock"), (VESSEL_SCHEMA, "vessel")])
def test_every_key_is_documented(schema, part: str) -> None:
    text = DOCS.read_text()
    dock_part = text[text.index("## Dock files") : text.index("## Vessel files")]
    vessel_part = text[text.index("## Vessel files") : text.index("## The reference models")]
    own, other = (dock_part, vessel_part) if part == "dock" else (vessel_part, dock_part)
    missing = []
    for table, field in schema_keys(schema):
        section = _doc_section(own, table) or _doc_section(other, table)
        if section is None or f"`{field.key}`" not in section:
            missing.append(f"[{table}] {field.key}")
    assert not missing, f"not documented in docs/models.md: {missing}"


# ---- bad input -----------------------------------------------------------------------------

MINI = """\
kind = "dock"
name = "mini"

[hull]
type = "u_dock"
length = 150.0
breadth = 40.0
pontoon_depth = 4.5
wall_width = 4.0
wall_top = 16.0

[lightship]
mass = "7700 t"
lcg = 75.0
tcg = 0.0
vcg = 6.0

[operating]
working_draft = 2.7
lifting_capacity = "14000 t"
max_submerged_draft = 13.0

[[tank]]
name = "T1"
x = [0.0, 18.75]
y = [7.0, 20.0]
z = [0.0, 4.5]
permeability = 0.97

[[tank]]
name = "T2"
x = [18.75, 37.5]
y = [7.0, 20.0]
z = [0.0, 4.5]

[[tank_grid]]
name = "W{i}"
x = [0.0, 150.0]
divisions = 2
y = [16.0, 20.0]
z = [4.5, 10.5]

[[pump_group]]
name = "G"
tanks = ["T1", "T2"]
pump = "G.pump"

[network.valve_model.butterfly]
opening = [20, 90]
loss_coefficient = [751, 0.24]
travel_time = "30 s"

[network.pump_model.ballast]
rated_flow = "2400 m3/h"
rated_head = "12 m"
shutoff_head = "18 m"

[network]
roughness = "0.1 mm"
node = [
  { name = "J1", type = "junction", position = [9.375, 18.0, 0.5] },
  { name = "J2", type = "junction", position = [28.125, 18.0, 0.5] },
  { name = "T1", type = "tank" },
  { name = "T2", type = "tank" },
  { name = "OUT", type = "outlet", position = [20.0, 20.0, 1.0] },
]
link = [
  { name = "M1", type = "pipe", from = "J1", to = "J2", diameter = "500 mm", length = "18.75 m" },
  { name = "V1", type = "valve", from = "J1", to = "T1", diameter = 0.3, model = "butterfly" },
  { name = "V2", type = "valve", from = "J2", to = "T2", diameter = 0.3, model = "butterfly" },
  { name = "G.pump", type = "pump", from = "J2", to = "OUT", model = "ballast" },
]

[blocks]
top = "6.1 m"
cap_length = 1.0
cap_width = 1.2
stiffness = "1.5e9 N/m"
friction = 0.3

[[blocks.row]]
name = "K"
y = 0.0
x_start = 20.0
x_end = 130.0
spacing = 2.5

[mooring]
water_depth = 22.0

[mooring.line_type.chain]
material = "studless chain"
diameter = "76 mm"
mass_per_length = "115 kg/m"
axial_stiffness = "4.93e8 N"

[[mooring.line]]
name = "L1"
line_type = "chain"
fairlead = [0.0, 20.0, 14.0]
length = 260.0
anchor_distance = 240.0
anchor_bearing = 135.0

[girder]
youngs_modulus = "206 GPa"
poisson_ratio = 0.3

[[girder.plate]]
name = "bottom"
thickness = "16 mm"
width = "40 m"
orientation = "horizontal"
y = 0.0
z = 0.0
"""


def _mutate(old: str, new: str) -> str:
    assert MINI.count(old) == 1, old
    return MINI.replace(old, new)


def test_the_mini_dock_is_valid(tmp_path: Path) -> None:
    path = tmp_path / "mini.toml"
    path.write_text(MINI)
    model = load_dock(path)
    assert [t.name for t in model.tanks] == ["W1", "W2", "T1", "T2"]  # grids first


def _assert_error(error: ModelError, path: Path, where: str, reason: str) -> None:
    """The message is ``file: [table] key = value: reason``, the reason states the expectation.

    ``where`` is ``[table] key = value`` as written in the file (``[table] key`` for a missing
    key); the exception's ``table`` and ``key`` attributes must agree with it.
    """
    message = str(error)
    prefix = f"{path}: {where}: " if where else f"{path}: "
    assert message.startswith(prefix), f"{message!r} does not start with {prefix!r}"
    assert reason in message, message
    assert "expected" in message, message
    assert isinstance(error, fd.InputError)
    assert isinstance(error, ValueError)
    assert error.file == str(path)
    assert where.startswith(error.table)
    if error.key is not None:
        assert where[len(error.table) :].lstrip().split(" = ")[0] == error.key


# case: ((old text, new text), '[table] key = value' as in the message, part of the reason)
BAD_DOCKS = {
    "unknown key with suggestion": (
        ("wall_width = 4.0", "wall_widht = 4.0"),
        "[hull] wall_widht = 4.0",
        'unknown key (did you mean "wall_width"?)',
    ),
    "unknown key in an array of tables": (
        ("anchor_bearing = 135.0", "anchor_baring = 135.0"),
        "[[mooring.line]] #1 (L1) anchor_baring = 135.0",
        'did you mean "anchor_bearing"',
    ),
    "key of another hull type": (
        ("wall_top = 16.0", 'wall_top = 16.0\nfile = "dock.stl"'),
        '[hull] file = "dock.stl"',
        'it belongs to type = "mesh"',
    ),
    "wrong unit dimension": (
        ("length = 150.0", 'length = "150 t"'),
        '[hull] length = "150 t"',
        "has units of mass; expected a positive length (m)",
    ),
    "wrong unit dimension in an array": (
        ("x = [0.0, 18.75]", 'x = [0.0, "18.75 kg"]'),
        '[[tank]] #1 (T1) x = [0.0, "18.75 kg"]',
        'element 2 ("18.75 kg") has units of mass',
    ),
    "wrong dimension: a pressure for a stiffness": (
        ('stiffness = "1.5e9 N/m"', 'stiffness = "4 MPa"'),
        '[blocks] stiffness = "4 MPa"',
        "has units of pressure; expected a positive stiffness",
    ),
    "string that is not a number": (
        ("breadth = 40.0", 'breadth = "forty"'),
        '[hull] breadth = "forty"',
        "is not a number followed by a unit",
    ),
    "unknown unit": (
        ("breadth = 40.0", 'breadth = "40 meters"'),
        '[hull] breadth = "40 meters"',
        "unknown unit 'meters'",
    ),
    "string without a unit": (
        ("breadth = 40.0", 'breadth = "40"'),
        '[hull] breadth = "40"',
        "has no unit; expected a positive length (m)",
    ),
    "boolean for a number": (
        ("friction = 0.3", "friction = true"),
        "[blocks] friction = true",
        "is a boolean; expected a nonnegative plain number",
    ),
    "array for a number": (
        ("vcg = 6.0", "vcg = [6.0]"),
        "[lightship] vcg = [6.0]",
        "is an array; expected a length (m)",
    ),
    "NaN": (("vcg = 6.0", "vcg = nan"), "[lightship] vcg = nan", "is not finite"),
    "infinity": (
        ("cap_width = 1.2", "cap_width = inf"),
        "[blocks] cap_width = inf",
        "is not finite",
    ),
    "negative length": (
        ("wall_width = 4.0", "wall_width = -4.0"),
        "[hull] wall_width = -4.0",
        "expected a positive length (m)",
    ),
    "negative mass": (
        ('mass = "7700 t"', 'mass = "-7700 t"'),
        '[lightship] mass = "-7700 t"',
        "expected a positive mass (kg)",
    ),
    "permeability above 1": (
        ("permeability = 0.97", "permeability = 1.5"),
        "[[tank]] #1 (T1) permeability = 1.5",
        "expected a plain number (no unit) in (0, 1]",
    ),
    "missing key": (
        ("pontoon_depth = 4.5\n", ""),
        "[hull] pontoon_depth",
        "missing; expected a positive length (m)",
    ),
    "not a choice": (
        ('type = "u_dock"', 'type = "udock"'),
        '[hull] type = "udock"',
        'is not a valid choice (did you mean "u_dock"?)',
    ),
    "misspelt variant key": (
        ('type = "u_dock"', 'typ = "u_dock"'),
        "[hull] type",
        'missing (found the unknown key "typ"); expected one of "u_dock", "box"',
    ),
    "walls wider than the half breadth": (
        ("wall_width = 4.0", "wall_width = 20.0"),
        "[hull] wall_width = 20.0",
        "expected less than half the breadth (20 m)",
    ),
    "wrong kind": (
        ('kind = "dock"', 'kind = "vessel"'),
        'kind = "vessel"',
        'this is a vessel model; expected kind = "dock"',
    ),
    "inconsistent lcg": (
        ("lcg = 75.0", "lcg = 70.0"),
        "[lightship] lcg = 70.0",
        "has its centre at x = 75 m; expected lcg = 75 m",
    ),
    "total mass mismatch": (
        ("vcg = 6.0", 'vcg = 6.0\ntotal_mass = "8000 t"'),
        '[lightship] total_mass = "8000 t"',
        "expected them to agree within 0.1 %",
    ),
    "submerged draught beyond the depth": (
        ("max_submerged_draft = 13.0", "max_submerged_draft = 16.5"),
        "[operating] max_submerged_draft = 16.5",
        "expected less than the hull's depth",
    ),
    "duplicate tank name": (
        ('[[tank]]\nname = "T2"', '[[tank]]\nname = "T1"'),
        '[[tank]] #2 (T1) name = "T1"',
        'tank "T1" is defined twice',
    ),
    "tank outside the hull": (
        ("x = [18.75, 37.5]\ny = [7.0, 20.0]", "x = [18.75, 37.5]\ny = [7.0, 21.0]"),
        "[[tank]] #2 (T2) y = [7.0, 21.0]",
        'tank "T2" spans y ∈ [7, 21] m but the hull spans y ∈ [-20, 20] m; expected a box inside',
    ),
    "tank above the pontoon deck between the walls": (
        (
            "y = [7.0, 20.0]\nz = [0.0, 4.5]\n\n[[tank_grid]]",
            "y = [7.0, 20.0]\nz = [0.0, 8.0]\n\n[[tank_grid]]",
        ),
        "[[tank]] #2 (T2) z = [0.0, 8.0]",
        "the hull has only the wing walls",
    ),
    "overlapping tanks": (
        ("x = [18.75, 37.5]", "x = [10.0, 37.5]"),
        "[[tank]] #2 (T2) x = [10.0, 37.5]",
        'tank "T2" overlaps tank "T1"',
    ),
    "grid tank overlapping": (
        ("z = [4.5, 10.5]", "z = [4.0, 10.5]"),
        "[[tank]] #1 (T1) z = [0.0, 4.5]",
        'tank "T1" overlaps tank "W1"',
    ),
    "reversed interval": (
        ("x = [0.0, 18.75]", "x = [18.75, 0.0]"),
        "[[tank]] #1 (T1) x = [18.75, 0.0]",
        "is not strictly ascending",
    ),
    "grid template without {i}": (
        ('name = "W{i}"', 'name = "W"'),
        '[[tank_grid]] #1 (W) name = "W"',
        "expected a template with {i}",
    ),
    "grid template with a format specification": (
        ('name = "W{i}"', 'name = "W{i:>9}"'),
        '[[tank_grid]] #1 (W{i:>9}) name = "W{i:>9}"',
        "no format specification",
    ),
    "too many grid divisions": (
        ("divisions = 2", "divisions = 100000"),
        "[[tank_grid]] #1 (W{i}) divisions = 100000",
        "expected an integer in [1, 1000]",
    ),
    "fractional grid divisions": (
        ("divisions = 2", "divisions = 2.5"),
        "[[tank_grid]] #1 (W{i}) divisions = 2.5",
        "is not an integer",
    ),
    "block row of too many blocks": (
        ("spacing = 2.5", "spacing = 0.001"),
        "[[blocks.row]] #1 (K) spacing = 0.001",
        "gives 110000 spacings over 110 m; expected at most 10000 blocks per row",
    ),
    "link to an unknown node": (
        ('to = "J2", diameter = "500 mm"', 'to = "J3", diameter = "500 mm"'),
        '[[network.link]] #1 (M1) to = "J3"',
        'is not a node (did you mean "J',
    ),
    "link to itself": (
        ('to = "J2", diameter = "500 mm"', 'to = "J1", diameter = "500 mm"'),
        '[[network.link]] #1 (M1) to = "J1"',
        "is the same node as from",
    ),
    "negative diameter": (
        ('diameter = "500 mm"', 'diameter = "-500 mm"'),
        '[[network.link]] #1 (M1) diameter = "-500 mm"',
        "expected a positive length (m)",
    ),
    "zero pipe length": (
        ('length = "18.75 m"', 'length = "0 m"'),
        '[[network.link]] #1 (M1) length = "0 m"',
        "expected a positive length (m)",
    ),
    "duplicate node name": (
        ('{ name = "J2", type = "junction"', '{ name = "J1", type = "junction"'),
        '[[network.node]] #2 (J1) name = "J1"',
        "also names [[network.node]] #1 (J1)",
    ),
    "tank node of an unknown tank": (
        ('{ name = "T2", type = "tank" }', '{ name = "T3", type = "tank" }'),
        '[[network.node]] #4 (T3) name = "T3"',
        'is not a tank (did you mean "T',
    ),
    "unconnected node": (
        (
            '{ name = "OUT", type = "outlet"',
            '{ name = "X", type = "junction", position = [1, 0, 1] },\n'
            '  { name = "OUT", type = "outlet"',
        ),
        '[[network.node]] #5 (X) name = "X"',
        "no link connects this node",
    ),
    "node outside the hull": (
        ("position = [20.0, 20.0, 1.0]", "position = [20.0, 20.5, 1.0]"),
        "[[network.node]] #5 (OUT) position = [20.0, 20.5, 1.0]",
        "expected a point within",
    ),
    "unknown valve model": (
        (
            'to = "T1", diameter = 0.3, model = "butterfly"',
            'to = "T1", diameter = 0.3, model = "buterfly"',
        ),
        '[[network.link]] #2 (V1) model = "buterfly"',
        'is not a model (did you mean "butterfly"?)',
    ),
    "valve table of unequal lengths": (
        ("loss_coefficient = [751, 0.24]", "loss_coefficient = [751, 0.5, 0.24]"),
        "[network.valve_model.butterfly] loss_coefficient = [751, 0.5, 0.24]",
        "expected one per opening",
    ),
    "valve K rising with opening": (
        ("loss_coefficient = [751, 0.24]", "loss_coefficient = [0.24, 751]"),
        "[network.valve_model.butterfly] loss_coefficient = [0.24, 751]",
        "expected values that do not increase",
    ),
    "valve table short of fully open": (
        ("opening = [20, 90]", "opening = [20, 80]"),
        "[network.valve_model.butterfly] opening = [20, 80]",
        "ends at 80 deg; expected the table to reach 90 deg (fully open)",
    ),
    "pump run-out below its rated flow": (
        ('shutoff_head = "18 m"', 'shutoff_head = "18 m"\nmax_flow = "2000 m3/h"'),
        '[network.pump_model.ballast] max_flow = "2000 m3/h"',
        "expected a run-out flow above rated_flow",
    ),
    "negative exit loss": (
        (
            "position = [20.0, 20.0, 1.0] }",
            "position = [20.0, 20.0, 1.0], exit_loss_coefficient = -1 }",
        ),
        "[[network.node]] #5 (OUT) exit_loss_coefficient = -1",
        "expected a nonnegative",
    ),
    "vapour pressure above the atmosphere's": (
        ('roughness = "0.1 mm"', 'roughness = "0.1 mm"\nvapour_pressure = "2 bar"'),
        '[network] vapour_pressure = "2 bar"',
        "expected less than atmospheric_pressure",
    ),
    "pump curve without head rise": (
        ('shutoff_head = "18 m"', 'shutoff_head = "10 m"'),
        '[network.pump_model.ballast] shutoff_head = "10 m"',
        "expected more than rated_head",
    ),
    "pump group with an unknown tank": (
        ('tanks = ["T1", "T2"]', 'tanks = ["T1", "T9"]'),
        '[[pump_group]] #1 (G) tanks = ["T1", "T9"]',
        '"T9" is not a tank (did you mean "T',
    ),
    "pump group whose pump is a pipe": (
        ('pump = "G.pump"', 'pump = "M1"'),
        '[[pump_group]] #1 (G) pump = "M1"',
        "is not a pump link",
    ),
    "block spacing that does not divide the row": (
        ("spacing = 2.5", "spacing = 2.4"),
        "[[blocks.row]] #1 (K) spacing = 2.4",
        "expected x_start ≤ x_end and a whole number",
    ),
    "block off the deck between the walls": (
        ("y = 0.0\nx_start = 20.0", "y = 15.8\nx_start = 20.0"),
        "[[blocks.row]] #1 (K) y = 15.8",
        "expected |y| + cap_width/2 ≤ 16 m",
    ),
    "block top below the pontoon deck": (
        ('top = "6.1 m"', 'top = "4 m"'),
        '[blocks] top = "4 m"',
        "expected above the pontoon deck (z = 4.5 m)",
    ),
    "mooring line type without weight": (
        ('mass_per_length = "115 kg/m"\n', ""),
        '[[mooring.line]] #1 (L1) line_type = "chain"',
        "has no mass_per_length",
    ),
    "unknown line type": (
        ('line_type = "chain"', 'line_type = "chian"'),
        '[[mooring.line]] #1 (L1) line_type = "chian"',
        'did you mean "chain"',
    ),
    "fairlead off the hull": (
        ("fairlead = [0.0, 20.0, 14.0]", "fairlead = [0.0, 20.0, 17.0]"),
        "[[mooring.line]] #1 (L1) fairlead = [0.0, 20.0, 17.0]",
        "expected a point on the hull",
    ),
    "plate outside the section": (
        ('width = "40 m"', 'width = "44 m"'),
        "[[girder.plate]] #1 (bottom) y = 0.0",
        "the plate spans y ∈ [-22, 22] m",
    ),
    "poisson ratio out of range": (
        ("poisson_ratio = 0.3", "poisson_ratio = 0.7"),
        "[girder] poisson_ratio = 0.7",
        "expected a plain number (no unit) in (-1, 0.5]",
    ),
}


def test_network_limits_defaults_and_overrides(tmp_path: Path) -> None:
    """The network's limits: the documented defaults (docs/models.md) and the overrides.

    The boundary nodes' entrance/exit K, the pumps' run-out and NPSH required and the pump's
    position.
    """
    path = tmp_path / "mini.toml"
    path.write_text(MINI)
    network = load_dock(path).network
    assert network is not None
    for node in network.nodes:
        expected = (0.0, 0.0) if node.type == "junction" else (0.5, 1.0)
        assert (node.entrance_loss_coefficient, node.exit_loss_coefficient) == expected
    (model,) = network.pump_models.values()
    assert model.max_flow == pytest.approx(1.2 * 2400.0 / 3600.0, rel=1e-15)
    npsh = (1450.0 * math.sqrt(2400.0 / 3600.0) / 165.0) ** (4.0 / 3.0)
    assert model.npsh_required == pytest.approx(npsh, rel=1e-12)
    assert network.pump_models["ballast"].npsh_required == pytest.approx(13.8, abs=0.05)
    assert network.link("G.pump").position == network.node("J2").position
    assert (network.atmospheric_pressure, network.vapour_pressure) == (101325.0, 1700.0)
    text = (
        MINI.replace('roughness = "0.1 mm"', 'roughness = "0.1 mm"\nexit_loss_coefficient = 0.9')
        .replace('shutoff_head = "18 m"', 'shutoff_head = "18 m"\nmax_flow = "3000 m3/h"\n'
                 'npsh_required = "4.5 m"')
        .replace('{ name = "T1", type = "tank" }',
                 '{ name = "T1", type = "tank", entrance_loss_coefficient = 0.04 }')
        .replace('to = "OUT", model = "ballast" }',
                 'to = "OUT", model = "ballast", position = [28.0, 18.0, 0.2] }')
    )
    path.write_text(text)
    network = load_dock(path).network
    assert network is not None
    assert network.node("T1").entrance_loss_coefficient == 0.04
    assert network.node("T1").exit_loss_coefficient == 0.9
    assert network.node("OUT").entrance_loss_coefficient == 0.5
    (model,) = network.pump_models.values()
    assert (model.max_flow, model.npsh_required) == (pytest.approx(3000.0 / 3600.0), 4.5)
    assert network.link("G.pump").position == (28.0, 18.0, 0.2)


@pytest.mark.parametrize("case", list(BAD_DOCKS), ids=list(BAD_DOCKS))
def test_bad_dock_files(tmp_path: Path, case: str) -> None:
    (old, new), where, reason = BAD_DOCKS[case]
    path = tmp_path / "bad.toml"
    path.write_text(_mutate(old, new))
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    _assert_error(caught.value, path, where, reason)


def test_unknown_table_with_suggestion(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(MINI + "\n[hul]\nlength = 1.0\n")
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    message = str(caught.value)
    assert message.startswith(f'{path}: [hul]: unknown table (did you mean "hull"?); expected')
    assert caught.value.table == "[hul]"


def test_unknown_sub_table(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(MINI.replace("[blocks]\n", "[blocks.extra]\nx = 1\n\n[blocks]\n"))
    with pytest.raises(ModelError, match=re.escape(f"{path}: [blocks.extra]: unknown table")):
        load_dock(path)


def test_missing_model_file(tmp_path: Path) -> None:
    path = tmp_path / "absent.toml"
    with pytest.raises(ModelError, match=re.escape(f"{path}: cannot open")):
        load_dock(path)


def test_not_toml(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(MINI + "\nx = = 1\n")
    with pytest.raises(ModelError, match=re.escape(f"{path}: not valid TOML")):
        load_dock(path)


def test_load_model_needs_a_kind(tmp_path: Path) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(MINI.replace('kind = "dock"\n', ""))
    with pytest.raises(ModelError) as caught:
        load_model(path)
    _assert_error(caught.value, path, "kind", 'missing; expected kind = "dock" or')


# ---- bad mesh hulls ---------------------------------------------------------------------------

MESH_HULL = """\
[hull]
type = "mesh"
file = "dock.stl"
"""


def _mesh_dock(tmp_path: Path, hull_table: str) -> Path:
    start, end = MINI.index("[hull]"), MINI.index("[lightship]")
    text = MINI[:start] + hull_table + "\n" + MINI[end:]
    # a mesh dock has no known pontoon deck: keep only what a box can hold
    text = text[: text.index("[[tank]]")]
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path


def test_mesh_hull_is_read_relative_to_the_toml_file(tmp_path: Path) -> None:
    fd.Hull.box(150.0, 40.0, 16.0).to_file(tmp_path / "dock.stl")
    model = load_dock(_mesh_dock(tmp_path, MESH_HULL + "length = 150\nbreadth = 40\ndepth = 16\n"))
    assert model.hull_spec.file == (tmp_path / "dock.stl").resolve()
    np.testing.assert_allclose(model.hull_spec.bounds, [[0, -20, 0], [150, 20, 16]])
    assert model.hull().volume == pytest.approx(150 * 40 * 16, rel=1e-6)


def test_missing_mesh_file(tmp_path: Path) -> None:
    path = _mesh_dock(tmp_path, MESH_HULL)
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    _assert_error(caught.value, path, '[hull] file = "dock.stl"', "no such file")
    assert str(tmp_path / "dock.stl") in str(caught.value)


def test_mesh_that_disagrees_with_the_stated_length(tmp_path: Path) -> None:
    fd.Hull.box(150.0, 40.0, 16.0).to_file(tmp_path / "dock.stl")
    path = _mesh_dock(tmp_path, MESH_HULL + "length = 160.0\n")
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    _assert_error(caught.value, path, "[hull] length = 160.0", "the hull file measures 150 m")


def test_mesh_off_the_body_frame_origin(tmp_path: Path) -> None:
    box = fd.Hull.box(150.0, 40.0, 16.0)
    fd.Hull(box.vertices + np.array([10.0, 0.0, 0.0]), box.triangles).to_file(tmp_path / "dock.stl")
    path = _mesh_dock(tmp_path, MESH_HULL)
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    _assert_error(caught.value, path, '[hull] file = "dock.stl"', "start at x = 10 m")


def test_broken_mesh_file(tmp_path: Path) -> None:
    (tmp_path / "dock.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\n")
    path = _mesh_dock(tmp_path, MESH_HULL.replace("dock.stl", "dock.obj"))
    with pytest.raises(ModelError) as caught:
        load_dock(path)
    _assert_error(caught.value, path, '[hull] file = "dock.obj"', "open surface")


# ---- bad vessel files ------------------------------------------------------------------------

VESSEL = """\
kind = "vessel"
name = "barge"

[hull]
type = "box"
length = 100.0
breadth = 20.0
depth = 8.0

[docking_condition]
mass = "5000 t"
lcg = 50.0
tcg = 0.0
vcg = 5.0

[mooring.line_type.rope]
material = "polyester"
diameter = "64 mm"
axial_stiffness = "2.0e7 N"

[[mooring.rope]]
name = "r1"
line_type = "rope"
vessel_point = [20.0, 10.0, 8.0]
dock_point = [25.0, 17.0, 16.0]
pretension = "50 kN"

[[mooring.fender]]
name = "f1"
position = [45.0, 16.0, 12.0]
thickness = "1 m"
stiffness = "1e6 N/m"
"""

BAD_VESSELS = {
    "unknown key": (
        ("vcg = 5.0", "vgc = 5.0"),
        "[docking_condition] vgc = 5.0",
        'unknown key (did you mean "vcg"?)',
    ),
    "centre of gravity outside the hull": (
        ("vcg = 5.0", "vcg = 9.0"),
        "[docking_condition] vcg = 9.0",
        "expected a centre of gravity within the hull",
    ),
    "wrong unit for the pretension": (
        ('pretension = "50 kN"', 'pretension = "50 kg"'),
        '[[mooring.rope]] #1 (r1) pretension = "50 kg"',
        "has units of mass",
    ),
    "rope point off the vessel": (
        ("vessel_point = [20.0, 10.0, 8.0]", "vessel_point = [20.0, 11.0, 8.0]"),
        "[[mooring.rope]] #1 (r1) vessel_point = [20.0, 11.0, 8.0]",
        "expected a point on",
    ),
    "unknown rope type": (
        ('line_type = "rope"', 'line_type = "ropes"'),
        '[[mooring.rope]] #1 (r1) line_type = "ropes"',
        'did you mean "rope"',
    ),
    "fender on the centreline": (
        ("position = [45.0, 16.0, 12.0]", "position = [45.0, 0.0, 12.0]"),
        "[[mooring.fender]] #1 (f1) position = [45.0, 0.0, 12.0]",
        "expected a point on a",
    ),
    "negative fender thickness": (
        ('thickness = "1 m"', 'thickness = "-1 m"'),
        '[[mooring.fender]] #1 (f1) thickness = "-1 m"',
        "expected a positive length",
    ),
}


def test_the_box_vessel_is_valid(tmp_path: Path) -> None:
    path = tmp_path / "barge.toml"
    path.write_text(VESSEL)
    model = load_vessel(path)
    assert model.hull().volume == pytest.approx(100 * 20 * 8, rel=1e-12)
    assert model.mooring is not None
    assert model.mooring.ropes[0].pretension == 50e3


@pytest.mark.parametrize("case", list(BAD_VESSELS), ids=list(BAD_VESSELS))
def test_bad_vessel_files(tmp_path: Path, case: str) -> None:
    (old, new), where, reason = BAD_VESSELS[case]
    assert VESSEL.count(old) == 1, old
    path = tmp_path / "bad.toml"
    path.write_text(VESSEL.replace(old, new))
    with pytest.raises(ModelError) as caught:
        load_vessel(path)
    _assert_error(caught.value, path, where, reason)
