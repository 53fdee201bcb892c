"""A flexible vessel on a flexible dock: the engine against an independent two-beam solution.

Case: RV115 resting on FD150's blocks (``data/scenarios/vessel_undocking.toml``'s start,
``[initial] vessel_on_blocks``: the dock ballasted "level" to 2.7 m with the vessel's weight),
in a copy written to the test's directory with ``[girder] coupling = "two_way"`` and the
flexible vessel (the default ``vessel = "flexible"``), without the dock's mooring and without
the vessel's ropes and fenders (its file copied without ``[mooring]``), every valve closed and
the pumps off: one phase that only holds, until the motions have died out. The dock and the
loads are symmetric about the centreline (the two cranes at ±18 m), so nothing heels.

Reference: ``tests/validation/two_beam_reference.py`` (its accuracy against closed forms is in
``tests/validation/test_two_beam_reference.py``), solved for the same inputs, taken from the
assembled engine model and the files — not from the engine's outputs:

- the dock: a free–free Timoshenko beam over its length (the section's EI and G A_s of the
  engine's girder model), its lightship per slab (kg/m, the girder model's), the two cranes as
  point masses at their x, each tank's water as the engine distributes it (its mass and
  x-centroid at the final pose from ``floatdock._core.tank_states``, a linear density over the
  tank's length, a triangle when the centroid is within a sixth of the length from an end:
  ``cpp/src/simulation/girder_coupling.cpp``, ``assemble_loads``), and its buoyancy: the
  pontoon box is 40 m wide and floats at about 2.7 m, inside its 4.5 m depth, so the buoyancy
  is ρ g B (T_ref − W(x)) exactly: the load at the reference draught T_ref = 2.7 m and a
  Winkler foundation k_D = ρ g B on the total deflection W (the buoyancy is linear in the
  immersion; the small-angle error cos θ − 1 is ~1e-9 here);
- the vessel: a free–free Timoshenko beam on its length with the engine's vessel girder (EI,
  G A_s, the mass per length per slab), out of the water (its keel 3.4 m above it: no buoyancy,
  checked);
- the blocks: a spring per block between the dock's x_i and the vessel's s_i = x_i − x_S (x_S
  the vessel origin's dock x at the end) with the engine's law of each block
  (``floatdock.assembly.docking_blocks``: k = 1.5e9 N/m up to the crushing force 4 MPa × 1.2 m²
  = 4.8 MN, k_c = 0.3e9 N/m beyond, the C¹ knee over ±5 % of its penetration; the Hunt–Crossley
  damping vanishes at rest) — the flexible vessel does crush blocks: its weight overhangs the
  flat bottom, and K07–K09 under its aft end carry 5.4–8.0 MN, K39–K41 forward 4.8–6.7 MN, K39
  inside the knee's band; the gap g_i is the vessel bottom's height above its keel plane at
  (s_i, y_i) from the engine's height map (``assemble_vessel``), with the vessel's reference
  position its keel plane on the block tops: δ_i = W_D(x_i) − W_S(s_i) − g_i, the contact set
  iterated.

Compared at the end of the hold (the engine's last output): each block's reaction, the dock's
deflection relative to the chord through its ends (``deflection``), the vessel's
(``vessel_deflection``), both bending moments, at the engine's own stations (the reference has
nodes there). **Norm:** each curve's largest absolute error over its stations divided by the
largest absolute value of the reference curve; the reactions' largest error divided by the
largest reaction. A relative error per station would be meaningless where a curve crosses
zero (the moment at the free ends, the deflection at the chord's ends); the peak is the
quantity a designer reads, and an error of 1 % of it anywhere along the curve is what the
issue asks for.

Why 1 % holds when both solve the same continuous problem: the reference's discretisation
error is below 1e-4 of the peaks here (h = 0.25 m elements; ``test_the_reference_is_converged``
and its closed-form tests), the engine's Timoshenko elements are exact at their nodes for the
beam's own equations and its loads are exact per element; what differs is (a) the engine's slab
buoyancy, which follows the deflection interpolated linearly between the dock's slab stations
rather than the beam's own curve (h² W''/12 on average over a slab of length h, W'' = M/EI:
below 0.1 mm over the 18.75 m end slabs, where M is small); (b) the residual motion (the
velocities are checked below 1e-6, the accelerations' loads are then < 1e-6 of the weight);
(c) the engine's contact point (midway between cap and hull, a shift of a fraction of a
millimetre along x) and its small-angle geometry (trims below 0.02°); each far below 1e-2 of
the peaks — and (d), which is not: the vessel's deflection at a block that is not at one of its
stations.

**(d) The vessel's bottom inside its elements.** With the engine's own vessel mesh
(``assemble_vessel``: stations every 5 m, the keel blocks every 2.5 m, so every other keel block
meets the vessel in the middle of an element) the deflection at a block is the element's
shape-function interpolation of its nodal displacements plus the element's own bending under its
loads (``structure::ClampedElementDeflection``: the weight, q l²/8GA + q l⁴/384EI = 0.16 mm for
RV115's 0.71 MN/m over 5 m, almost all of it shear, and the blocks' own forces, about −0.05 mm
for 0.5 MN), against block compressions of 0.3–0.5 mm. Without that term the engine missed the
reference by 2.5 % on the reactions and 1.7 % on the vessel's deflection; with it, measured:
reactions 2.5e-4 of the largest (K41), the dock's deflection 1.5e-4 and moment 2.5e-4, the
vessel's deflection 1.1e-3 and moment 6.6e-4. The same engine with a vessel station under every
block (``station_at_every_block``, stations every 2.5 m) agrees to 1.2e-4 (reactions), 1.2e-4
and 1.6e-4 (the dock's), 5.8e-4 and 3.0e-4 (the vessel's); halving once more (1.25 m) changes
them by less than 1e-4.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock import assembly as assembly_module
from floatdock.results import results_dataset

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
DOCK = ROOT / "data" / "docks" / "fd150.toml"
VESSEL = ROOT / "data" / "vessels" / "rv115.toml"
HOLD = 400.0  # s: the dock's heave and pitch (periods ~10 s, 5 % damping) decay to < 1e-6
TOLERANCE = 0.01


def _reference() -> Any:  # the sibling module, by path (pytest runs with --import-mode=importlib)
    name = "two_beam_reference"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
        assert spec is not None and spec.loader is not None
        sys.modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules[name])
    return sys.modules[name]


def _write_case(tmp: Path) -> Path:
    """The scenario and the vessel file without [mooring] (absolute paths), in ``tmp``."""
    text = VESSEL.read_text()
    text = text[: re.search(r"^\[mooring\]", text, flags=re.M).start()]
    stl = (VESSEL.parent / "rv115.stl").as_posix()
    text = re.sub(r'^file = "rv115.stl"', f'file = "{stl}"', text, flags=re.M)
    vessel = tmp / "rv115_no_mooring.toml"
    vessel.write_text(text)
    scenario = tmp / "flexible_vessel_on_blocks.toml"
    scenario.write_text(
        f"""kind = "scenario"
name = "flexible_vessel_on_blocks"
dock = "{DOCK.as_posix()}"
mooring = false

[vessel]
file = "{vessel.as_posix()}"
x = "20 m"

[initial]
ballast = "level"
draft = "2.7 m"
vessel_on_blocks = true

[girder]
coupling = "two_way"
vessel = "flexible"

[solver]
output_interval = "{HOLD:g} s"

[[phase]]
name = "hold"
max_duration = "{HOLD:g} s"
"""
    )
    return scenario


#: The vessel's slab stations: the engine's default (assemble_vessel: knuckles and every 5 m, so
#: that the keel blocks at 2.5 m spacing alternate between a station and an element's middle),
#: and the default with a station under every block (every 2.5 m from the vessel's origin, which
#: rests at dock x = 20 m: the blocks' x − 20 m).
MESHES = ("default", "station_at_every_block")


def _assemble_vessel_with_block_stations(original: Any) -> Any:
    def assemble(vessel: Any, **kwargs: Any) -> Any:
        built = original(vessel, **kwargs)
        hull = vessel.hull()
        (x0, _, _), (x1, _, _) = hull.bounds
        stations = sorted(set(built.sections.stations) | set(np.arange(x0, x1, 2.5).tolist()))
        sections = _core.HullSections(hull, stations)
        body = built.model.body
        body.sections = sections
        built.model.body = body
        built.sections = sections
        return built

    return assemble


@pytest.fixture(scope="module", params=MESHES)
def case(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
) -> dict[str, Any]:
    scenario = fd.load_scenario(_write_case(tmp_path_factory.mktemp("flexible_vessel")))
    with pytest.MonkeyPatch.context() as patch:
        if request.param == "station_at_every_block":
            patch.setattr(
                assembly_module,
                "assemble_vessel",
                _assemble_vessel_with_block_stations(assembly_module.assemble_vessel),
            )
        sim, assembly, phases, status, message = fd.run_scenario(scenario)
    assert status == "completed", message
    ds = results_dataset(sim, scenario, phases, status, message)
    return {"scenario": scenario, "assembly": assembly, "ds": ds, "mesh": request.param}


def _rotation(ds: Any, body: str) -> np.ndarray:
    return np.asarray(
        _core.rotation_from_heel_trim_yaw(
            *(float(ds[f"{body}_{a}"].values[-1]) for a in ("heel", "trim", "yaw"))
        )
    )


def _linear_density(
    mass: float, xc: float, a: float, b: float
) -> tuple[float, float, float, float]:
    """The engine's distribution of a tank's water (girder_coupling.cpp): (lo, hi, λ_lo, λ_hi)."""
    length = b - a
    xc = min(max(xc, a), b)
    lo, hi = a, b
    if xc < a + length / 3.0:
        hi = a + 3.0 * (xc - a)
    elif xc > b - length / 3.0:
        lo = b - 3.0 * (b - xc)
    span, middle = hi - lo, 0.5 * (lo + hi)
    c0 = mass / span
    c1 = 12.0 * mass * (xc - middle) / span**3
    return lo, hi, c0 - 0.5 * c1 * span, c0 + 0.5 * c1 * span


def _reference_solution(case: dict[str, Any], h: float = 0.25) -> dict[str, Any]:
    ref = _reference()
    scenario, assembly, ds = case["scenario"], case["assembly"], case["ds"]
    rho, g = scenario.rho, scenario.g
    # --- the dock
    girder = assembly.model.girder
    x = np.asarray(assembly.sections.stations, dtype=float)
    section = girder.sections[0]
    assert len(girder.sections) == 1
    ei = section.youngs_modulus * section.second_moment
    ga = section.shear_modulus * section.shear_area
    loads = [
        (x[e], x[e + 1], -mu * g, -mu * g)
        for e, mu in enumerate(np.asarray(girder.lightship_mass_per_length))
    ]
    points = [
        (float(px), -float(pm) * g)
        for px, pm in zip(girder.point_mass_x, girder.point_mass, strict=True)
    ]
    points += [(float(c.position[0]), -float(c.mass) * g) for c in _cranes(assembly)]
    volumes = np.asarray(ds["tank_volume"].values[-1], dtype=float)
    heel, trim = float(ds["dock_heel"].values[-1]), float(ds["dock_trim"].values[-1])
    draft = float(ds["dock_draft_mid"].values[-1])
    water = _core.tank_states(
        assembly.tanks, volumes, hull=assembly.sections, draft=draft, heel=heel, trim=trim
    )
    for tank, w in zip(assembly.tanks.tanks, water, strict=True):
        if not w.mass > 0.0:
            continue
        (a, _, _), (b, _, _) = np.asarray(tank.bounds)
        a, b = max(a, x[0]), min(b, x[-1])
        lo, hi, q_lo, q_hi = _linear_density(w.mass, float(np.asarray(w.centroid_body)[0]), a, b)
        loads.append((lo, hi, -q_lo * g, -q_hi * g))
    breadth, t_ref = assembly.breadth, 2.7
    k_d = rho * g * breadth
    loads.append((x[0], x[-1], k_d * t_ref, k_d * t_ref))
    dock = ref.Beam(
        x[0],
        x[-1],
        sections=[(x[0], x[-1], ei, ga)],
        foundation=[(x[0], x[-1], k_d)],
        loads=loads,
        points=points,
        outputs=list(x),
    )
    # --- the vessel
    vessel_asm = assembly.vessel
    vg = vessel_asm.model.girder
    s = np.asarray(vessel_asm.sections.stations, dtype=float)
    v_sections = [
        (s[e], s[e + 1], p.youngs_modulus * p.second_moment, p.shear_modulus * p.shear_area)
        for e, p in enumerate(
            vg.sections if len(vg.sections) > 1 else [vg.sections[0]] * (len(s) - 1)
        )
    ]
    v_loads = [
        (s[e], s[e + 1], -mu * g, -mu * g)
        for e, mu in enumerate(np.asarray(vg.lightship_mass_per_length))
    ]
    vessel = ref.Beam(s[0], s[-1], sections=v_sections, loads=v_loads, outputs=list(s))
    # --- the blocks
    r_wd = _rotation(ds, "dock")
    p_wd = np.asarray(ds["dock_position"].values[-1])
    p_ws = np.asarray(ds["vessel_position"].values[-1])
    x_s = float((r_wd.T @ (p_ws - p_wd))[0])  # the vessel origin's dock x
    blocks = scenario.dock.blocks
    laws = assembly_module.docking_blocks(blocks).laws  # the engine's law of each block
    bottom = vessel_asm.model.bottom
    springs, index = [], []
    for i, (b, law) in enumerate(zip(blocks.blocks, laws, strict=True)):
        gap = float(bottom.height_at(b.x - x_s, b.y))
        if not np.isfinite(gap):  # outside the hull's footprint
            continue
        springs.append(
            ref.Spring(
                b.x,
                b.x - x_s,
                law.stiffness,
                gap,
                law.crushed_stiffness,
                law.crushing_force,
                knee_half_width=law.knee_half_width,
            )
        )
        index.append(i)
    solution = ref.solve(dock, vessel, springs, h=h)
    force = np.zeros(len(blocks.blocks))
    force[index] = solution.spring_force
    return {"solution": solution, "x": x, "s": s, "force": force, "x_s": x_s}


def _cranes(assembly: Any) -> list[Any]:
    return list(assembly.model.cranes)


@pytest.fixture(scope="module")
def reference(case: dict[str, Any]) -> dict[str, Any]:
    return _reference_solution(case)


def _relative_error(engine: np.ndarray, expected: np.ndarray) -> tuple[float, int]:
    """The largest |engine − expected| over the largest |expected|, and where it is."""
    error = np.abs(np.asarray(engine, dtype=float) - expected)
    return float(error.max() / np.abs(expected).max()), int(error.argmax())


def test_the_case_is_static(case: dict[str, Any]) -> None:
    """At rest, upright, the vessel out of the water, the pontoon immersed.

    Heave, roll and pitch rates below 1e-6 (m/s, rad/s; their loads are then < 1e-6 of the
    weights), the vessel moving with the dock (without mooring the two drift together in surge
    at about 2e-5 m/s, which loads nothing).
    """
    ds = case["ds"]
    dock = np.asarray(ds["dock_velocity"].values[-1])
    vessel = np.asarray(ds["vessel_velocity"].values[-1])
    assert np.abs(dock[2:5]).max() < 1e-6
    assert np.abs(vessel - dock).max() < 1e-6
    assert float(ds["vessel_displacement"].values[-1]) == 0.0
    assert abs(float(ds["dock_heel"].values[-1])) < 1e-6
    # The pontoon immersed everywhere and its deck dry (the Winkler foundation's range): the
    # keel's immersion T(x) = the chord's draught − the deflection, within (0, 4.5 m).
    x = np.asarray(case["assembly"].sections.stations, dtype=float)
    aft, fwd = float(ds["dock_draft_aft"].values[-1]), float(ds["dock_draft_fwd"].values[-1])
    immersion = aft + (fwd - aft) * (x - x[0]) / (x[-1] - x[0]) - ds["deflection"].values[-1]
    assert 0.5 < immersion.min() and immersion.max() < 4.0


def test_block_reactions(case: dict[str, Any], reference: dict[str, Any]) -> None:
    engine = np.asarray(case["ds"]["block_force"].values[-1], dtype=float)
    expected = reference["force"]
    assert engine.sum() == pytest.approx(expected.sum(), rel=1e-4)  # both carry the weight
    error, at = _relative_error(engine, expected)
    names = [str(n) for n in case["ds"]["block"].values]
    print(f"{case['mesh']} mesh: block reactions, largest error {error:.2e} of the largest "
          f"reaction at {names[at]}")
    assert error < TOLERANCE, (error, names[at], engine[at], expected[at])


@pytest.mark.parametrize(
    ("name", "beam", "quantity"),
    [
        ("deflection", "a", "chord_deflection"),
        ("bending_moment", "a", "bending_moment"),
        ("vessel_deflection", "b", "chord_deflection"),
        ("vessel_bending_moment", "b", "bending_moment"),
    ],
)
def test_curves(
    case: dict[str, Any],
    reference: dict[str, Any],
    name: str,
    beam: str,
    quantity: str,
) -> None:
    stations = reference["x"] if beam == "a" else reference["s"]
    result = getattr(reference["solution"], beam)
    expected = getattr(result, quantity)(stations)
    engine = np.asarray(case["ds"][name].values[-1], dtype=float)
    error, at = _relative_error(engine, expected)
    print(f"{case['mesh']} mesh: {name}, largest error {error:.2e} of the peak at "
          f"{stations[at]:g} m")
    assert error < TOLERANCE, (
        error,
        stations[at],
        engine[at],
        expected[at],
        np.abs(expected).max(),
    )


def test_the_reference_is_converged(case: dict[str, Any], reference: dict[str, Any]) -> None:
    """The reference's discretisation error on this case is far below the tolerance.

    Halving its elements (0.5 m → 0.25 m) changes no compared quantity by more than 1e-3 of its
    peak (measured: 1.3e-4 at most, the vessel's moment and deflection; the reactions 3e-5):
    with its h² convergence the 0.25 m solution is within a third of that of the continuous
    one, 30 times below the 1 % tolerance.
    """
    coarse = _reference_solution(case, h=0.5)
    fine = reference
    assert _relative_error(coarse["force"], fine["force"])[0] < 1e-3
    for beam, stations in (("a", fine["x"]), ("b", fine["s"])):
        for quantity in ("chord_deflection", "bending_moment"):
            a = getattr(getattr(coarse["solution"], beam), quantity)(stations)
            b = getattr(getattr(fine["solution"], beam), quantity)(stations)
            assert _relative_error(a, b)[0] < 1e-3, (beam, quantity)
