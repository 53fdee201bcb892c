"""Rail cranes (a point mass travelling along the dock's body x on a wall-top track).

References, each test names its own:
- statics of a floating body: moving a mass m by Δx trims it by Δθ = m Δx / (Δ GM_L) (small
  angles; GM_L the fluid, free-surface corrected longitudinal metacentric height), and the
  static equilibrium of ``fd.equilibrium`` (its own Newton iteration, no dynamics) with the
  cranes' masses at their new positions;
- a block on an inclined plane with Coulomb (rolling) resistance μ: s(t) = s₀ + ½ g (sin θ −
  μ cos θ) t² while tan θ > μ, and no motion at all when tan θ < μ;
- an end buffer as a linear spring k = m (2π/T)²: the crane comes to rest where the spring
  balances the slope within the resistance band, and the stroke is bounded by the kinetic
  energy at impact;
- Newton's second law for the dock and crane together: with no horizontal external force (no
  mooring, no damping, negligible added mass) the system's centre of gravity does not move
  horizontally, whatever the rail forces between them;
- the dock file's lightship: the rigid lightship the engine gets plus the cranes at their file
  positions have the mass, centre and inertia of ``lightship_properties`` (its parallel-axis
  sum);
- beam statics: the girder's still-water bending moment by independent integration of the
  loads, with the cranes as point loads where they have travelled to.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock.assembly import assemble_dock, lightship_properties, origin_height
from floatdock.safety import rotation_matrices

REPO = Path(__file__).resolve().parents[2]
DOCK = REPO / "data" / "docks" / "fd150.toml"
TRAVEL = REPO / "data" / "scenarios" / "crane_travel.toml"
G = 9.80665


def _held_dock_scenario(tmp_path: Path, trim: float, output_interval: float = 1.0) -> fd.Scenario:
    """FD150 held still at 8 m draught and `trim` (deg, + bow down), tanks empty."""
    text = f"""
kind = "scenario"
name = "crane_on_a_held_dock"
dock = "{DOCK.as_posix()}"
dock_motion = "fixed"
mooring = false
[initial]
ballast = "volumes"
draft = "8.0 m"
trim = "{trim} deg"
[solver]
output_interval = "{output_interval} s"
[[phase]]
name = "hold"
max_duration = "1 min"
"""
    path = tmp_path / "held.toml"
    path.write_text(text)
    return fd.load_scenario(path)


def test_engine_lightship_plus_cranes_is_the_file_lightship() -> None:
    """Fixed lightship + the cranes at their file positions = the file's lightship (1e-12).

    Mass and centre by summation, inertia about the total centre by the parallel-axis theorem
    (point masses have no inertia of their own), against ``lightship_properties(dock)``, which
    folds every point mass in; and the engine's first output: total mass and KG of the empty
    dock are those of the file's lightship.
    """
    dock = fd.load_dock(DOCK)
    full = lightship_properties(dock)
    rigid = lightship_properties(dock, rail_cranes=False)
    cranes = [p for p in dock.lightship.point_masses if p.rail is not None]
    assert [p.name for p in cranes] == ["crane_port", "crane_starboard"]
    parts = [(rigid.mass, np.asarray(rigid.p_BoBcm_B), np.asarray(rigid.I_Bcm_B))]
    parts += [(p.mass, np.asarray(p.position, dtype=float), np.zeros((3, 3))) for p in cranes]
    mass = sum(m for m, _, _ in parts)
    cog = sum(m * c for m, c, _ in parts) / mass
    inertia = sum(i + m * ((c - cog) @ (c - cog) * np.eye(3) - np.outer(c - cog, c - cog))
                  for m, c, i in parts)
    assert mass == pytest.approx(full.mass, rel=1e-12)
    assert mass == pytest.approx(dock.lightship.total_mass, rel=1e-12)
    np.testing.assert_allclose(cog, full.p_BoBcm_B, rtol=0, atol=1e-12 * 150.0)
    np.testing.assert_allclose(inertia, full.I_Bcm_B, rtol=1e-12, atol=1e-12 * inertia.max())
    assembly = assemble_dock(dock, mooring=False)
    assert assembly.model.dock.mass.mass == pytest.approx(rigid.mass, rel=1e-15)
    assert [c.name for c in assembly.model.cranes] == ["crane_port", "crane_starboard"]
    sim = _core.Simulation(assembly.model)
    sim.start([0.0, 0.0, -1.3], volumes=np.zeros(32), valve_openings=np.zeros(40))
    out = sim.current_outputs()
    assert out["total_mass"] == pytest.approx(dock.lightship.total_mass, rel=1e-12)
    assert out["kg"] == pytest.approx(dock.lightship.centre_of_mass[2], rel=1e-12)
    np.testing.assert_array_equal(out["crane_position"], [50.0, 100.0])


def test_free_roll_on_a_held_dock_follows_the_inclined_plane(tmp_path: Path) -> None:
    """s(t) = s₀ + ½ g (sin θ − μ cos θ) t² on a dock held at θ = 1° (bow down).

    The held dock has no acceleration, so the crane is a block on a fixed inclined plane. Over
    20 s it covers 28 m at 1.4 m/s, short of the forward buffer. Tolerance 1e-4 m: the
    absolute tolerance of the crane's position state (IDA keeps the local error below it; the
    runs agree to ~1e-6 m).
    """
    theta = math.radians(1.0)
    scenario = _held_dock_scenario(tmp_path, 1.0)
    sim, _, _ = fd.build_simulation(scenario)
    crane = scenario.dock.lightship.point_masses[0]
    mu = crane.rail.rolling_resistance
    sim.set_crane_brake("crane_port", True)
    sim.run_until(20.0)
    record = sim.record()
    t = record["time"]
    s = record["crane_position"][:, 0]
    expected = crane.position[0] + 0.5 * G * (math.sin(theta) - mu * math.cos(theta)) * t**2
    np.testing.assert_allclose(s, expected, rtol=0, atol=1e-4)
    np.testing.assert_allclose(
        record["crane_velocity"][:, 0], G * (math.sin(theta) - mu * math.cos(theta)) * t, atol=1e-4
    )
    # the other crane, braked, has not moved
    np.testing.assert_array_equal(record["crane_position"][:, 1], 100.0)
    assert sim.crane_modes == ["free", "braked"]


def test_crane_does_not_roll_when_the_slope_is_below_the_resistance(tmp_path: Path) -> None:
    """Below tan θ = μ it stays: released on a 0.1° slope (tan θ = 0.0017 < μ = 0.003), 1e-6 m.

    The regularised resistance has u = 0 as an exact equilibrium below the Coulomb limit, so
    there is no creep: over a minute the position changes by no more than round-off.
    """
    scenario = _held_dock_scenario(tmp_path, 0.1)
    mu = scenario.dock.lightship.point_masses[0].rail.rolling_resistance
    assert math.tan(math.radians(0.1)) < mu
    sim, _, _ = fd.build_simulation(scenario)
    sim.set_crane_brake("crane_port", True)
    sim.set_crane_brake("crane_starboard", True)
    sim.run_until(60.0)
    s = sim.record()["crane_position"]
    np.testing.assert_allclose(s, [[50.0, 100.0]] * len(s), rtol=0, atol=1e-6)


def test_end_buffer_stops_the_crane_within_its_stroke(tmp_path: Path) -> None:
    """A crane rolling into the forward buffer: its stroke and rest as a damped spring's.

    On a 1° slope from x = 50 m to the buffer at 142 m the crane arrives at v = √(2 a Δx),
    a = g (sin θ − μ cos θ). On the buffer (spring m ω², ω = 2π/T, damper 2 ζ ω m) it is the
    oscillator δ'' + 2ζω δ' + ω² δ = a, δ(0) = 0, δ'(0) = v, whose first maximum is the stroke
    (closed form below; 2 mm: the 0.01 s output sampling misses the peak by ≤ ½ ω² δ Δt² ≈
    0.5 mm, plus the travel's 1e-4 m). It comes to rest where the spring balances the slope
    within the resistance band, δ_rest ∈ [g (sin θ − μ cos θ), g (sin θ + μ cos θ)] / ω²
    (±1e-4 m, the position's absolute tolerance).
    """
    theta = math.radians(1.0)
    scenario = _held_dock_scenario(tmp_path, 1.0, output_interval=0.01)
    sim, assembly, _ = fd.build_simulation(scenario)
    crane = assembly.model.cranes[0]
    sim.set_crane_brake("crane_port", True)
    sim.run_until(60.0)
    record = sim.record()
    s = record["crane_position"][:, 0]
    omega = 2.0 * math.pi / crane.buffer_period
    zeta = crane.buffer_damping_ratio
    mu = crane.rolling_resistance
    a = G * (math.sin(theta) - mu * math.cos(theta))
    v = math.sqrt(2.0 * a * (crane.x_max - crane.position[0]))
    omega_d = omega * math.sqrt(1.0 - zeta**2)
    t = np.linspace(0.0, math.pi / omega_d, 20001)
    c0 = -a / omega**2
    c1 = (v + zeta * omega * c0) / omega_d
    delta = a / omega**2 + np.exp(-zeta * omega * t) * (
        c0 * np.cos(omega_d * t) + c1 * np.sin(omega_d * t)
    )
    stroke = s.max() - crane.x_max
    print(f"impact {v:.3f} m/s, stroke {stroke:.4f} m, damped spring {delta.max():.4f} m")
    assert stroke == pytest.approx(delta.max(), abs=2e-3)
    rest = s[-1] - crane.x_max
    low = G * (math.sin(theta) - mu * math.cos(theta)) / omega**2
    high = G * (math.sin(theta) + mu * math.cos(theta)) / omega**2
    assert low - 1e-4 <= rest <= high + 1e-4
    assert abs(record["crane_velocity"][-1, 0]) < 1e-4


def _settled_travel(zeta: float = 0.3) -> tuple[fd.Scenario, object, dict]:
    """The crane_travel scenario unmoored and damped ζ = 0.3, both cranes to x = 142 m."""
    scenario = dataclasses.replace(
        fd.load_scenario(TRAVEL), mooring=False, damping_ratio=(zeta,) * 6
    )
    sim, assembly, _ = fd.build_simulation(scenario)
    for name in sim.crane_names:
        sim.set_crane_target(name, 142.0)
    sim.run_until(900.0)
    return scenario, assembly, sim.record()


def test_driven_travel_trims_the_dock_by_the_moment_over_its_stiffness() -> None:
    """Settled trim after both cranes travel to x = 142 m vs m Δx / (Δ GM_L) and the statics.

    FD150 at 3.0 m draught (level ballast, tanks partly full: GM_L includes their longitudinal
    free surface). Both cranes, 150 t each, travel 92 m and 42 m forward at 0.5 m/s.
    Closed form: Δθ = Σ m Δx / (Δ GM_L) with Δ and GM_L of the initial equilibrium; 1 %: the
    linear theory's error at 0.1° (the centre of flotation and GM_L move with the trim by
    O(θ) relative) is far below it. Static equilibrium (``fd.equilibrium``, the cranes' masses
    at x = 142 m in the lightship's centre, the final tank volumes): 1e-3°, as
    test_coupled_equilibrium (ζ = 0.3 damps the settling; 15 min is >60 decay times).
    """
    scenario, assembly, record = _settled_travel()
    cranes = assembly.model.cranes
    np.testing.assert_allclose(record["crane_position"][-1], [142.0, 142.0], atol=1e-3)
    # the travel runs at the travel speed between the ramps
    v = record["crane_velocity"][:, 0]
    assert np.max(np.abs(v)) == pytest.approx(cranes[0].travel_speed, rel=1e-3)
    volumes0 = record["tank_volume"][0]
    e0 = _core.equilibrium(
        assembly.sections,
        assembly.lightship.mass,
        np.asarray(assembly.lightship.p_BoBcm_B),
        tanks=assembly.tanks,
        volumes=volumes0,
        rho=scenario.rho,
    )
    moment = sum(c.mass * (142.0 - c.position[0]) for c in cranes)
    closed = math.degrees(moment / (e0.hydrostatics.displacement * e0.gm_l)) + e0.trim
    trim = record["dock_trim"][-1]
    assert trim == pytest.approx(closed, rel=0.01)
    mass = assembly.lightship.mass
    cog = np.asarray(assembly.lightship.p_BoBcm_B) + np.array([moment / mass, 0.0, 0.0])
    e1 = _core.equilibrium(
        assembly.sections,
        mass,
        cog,
        tanks=assembly.tanks,
        volumes=record["tank_volume"][-1],
        rho=scenario.rho,
    )
    print(f"trim {trim:.5f}°, closed form {closed:.5f}°, static equilibrium {e1.trim:.5f}°")
    assert trim == pytest.approx(e1.trim, abs=1e-3)
    assert record["dock_draft_mid"][-1] == pytest.approx(e1.draft, abs=1e-3)


def test_dock_and_cranes_keep_their_centre_of_gravity_in_place() -> None:
    """No horizontal external force: the system's earth-x centre of gravity stays put (1 mm).

    FD150 empty (no water, so no free surface moving mass), unmoored, undamped, with a
    negligible added mass (1 kg on the diagonal: the table must be positive definite) and
    frictionless cranes; they are driven forward for a minute, then released at 0.5 m/s: they
    coast on into the forward buffers and rebound. Buoyancy and gravity are vertical, so the
    horizontal momentum of dock + cranes is zero throughout: the dock surges aft by about
    Σ m Δx / M_total as the cranes go forward. 1 mm: IDA's error on the dock's x (atol 1e-4 m)
    and the cranes' (1e-4 m), accumulated over the run, against a surge of ~2 m.
    """
    dock = fd.load_dock(DOCK)
    table = _core.HydrodynamicTable(
        [0.5, 20.0], np.array([np.eye(6)] * 2), np.zeros((2, 6, 6)), source="negligible"
    )
    assembly = assemble_dock(dock, mooring=False, damping_ratio=(0.0,) * 6, hydrodynamics=table)
    model = assembly.model
    model.cranes = [
        _core.RailCrane(
            c.name, mass=c.mass, position=c.position, x_min=c.x_min, x_max=c.x_max,
            rolling_resistance=0.0,
        )
        for c in model.cranes
    ]
    rigid = lightship_properties(dock, rail_cranes=False)
    sim = _core.Simulation(model, output_interval=2.0)
    e = _core.equilibrium(
        assembly.sections,
        assembly.lightship.mass,
        np.asarray(assembly.lightship.p_BoBcm_B),
        tanks=assembly.tanks,
        volumes=np.zeros(32),
    )
    z = origin_height(150.0, e.draft, 0.0, 0.0)
    sim.start([0.0, 0.0, z], volumes=np.zeros(32), valve_openings=np.zeros(40))
    for name in sim.crane_names:
        sim.set_crane_target(name, 142.0)
    sim.run_until(60.0)
    for name in sim.crane_names:
        sim.set_crane_brake(name, True)
    sim.run_until(400.0)
    record = sim.record()
    rotations = rotation_matrices(record["dock_heel"], record["dock_trim"], record["dock_yaw"])
    origin = record["dock_position"]
    n = len(origin)
    moment = rigid.mass * (origin + rotations @ np.asarray(rigid.p_BoBcm_B))[:, 0]
    for k, crane in enumerate(model.cranes):
        p = np.stack(
            [
                record["crane_position"][:, k],
                np.full(n, crane.position[1]),
                np.full(n, crane.position[2]),
            ],
            axis=1,
        )
        moment += crane.mass * (origin + np.einsum("nij,nj->ni", rotations, p))[:, 0]
    x_g = moment / (rigid.mass + sum(c.mass for c in model.cranes))
    surge = np.ptp(origin[:, 0])
    print(f"dock surge {surge:.3f} m, system x_G drift {np.ptp(x_g):.2e} m")
    assert surge > 1.0
    assert np.ptp(x_g) < 1e-3
    # the cranes reached the forward buffers
    assert record["crane_position"][:, 0].max() > model.cranes[0].x_max


def test_power_loss_applies_the_brakes_of_driven_cranes(tmp_path: Path) -> None:
    """Fail-safe brakes: a driven crane stops at its brake deceleration when the power fails.

    From 0.5 m/s at a = 0.1 m/s² it stops within v²/(2a) = 1.25 m (+ the 0.1 s ease-off band)
    and holds; a travel command during the power loss is refused; save/restore (and a pickle
    round trip) keep the cranes' modes.
    """
    scenario = _held_dock_scenario(tmp_path, 0.0)
    sim, assembly, _ = fd.build_simulation(scenario)
    crane = assembly.model.cranes[0]
    sim.set_crane_target("crane_port", 140.0)
    sim.run_until(30.0)
    x0 = sim.current_outputs()["crane_position"][0]
    assert sim.current_outputs()["crane_velocity"][0] == pytest.approx(crane.travel_speed)
    sim.set_power_loss(True)
    assert sim.crane_modes == ["braked", "braked"]
    with pytest.raises(fd.InputError, match="power is lost"):
        sim.set_crane_target("crane_port", 100.0)
    saved = pickle.loads(pickle.dumps(sim.save()))
    sim.run_until(60.0)
    out = sim.current_outputs()
    travel = out["crane_position"][0] - x0
    stop = crane.travel_speed**2 / (2.0 * crane.acceleration)
    assert stop <= travel <= stop + crane.travel_speed * 0.1 + 1e-3
    assert out["crane_velocity"][0] == pytest.approx(0.0, abs=1e-6)
    sim.set_power_loss(False)
    sim.set_crane_brake("crane_port", True)
    sim.restore(saved)
    assert sim.crane_modes == ["braked", "braked"]
    with pytest.raises(fd.InputError, match="no such rail crane"):
        sim.set_crane_brake("crane_middle", True)


def _cumulative(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))
    return out


def test_girder_sees_the_cranes_where_they_are() -> None:
    """The one-way girder's still-water moment with both cranes moved to midship.

    The crane_travel dock (3.0 m, level ballast), unmoored (the lines' vertical pull is not in
    the reference), damped ζ = 0.3, with the cranes driven to x = 75 m (port 25 m forward,
    starboard 25 m aft: Σ m x is unchanged, so the dock stays level). Reference: the moment
    from integrating, over 300,001 points, the box pontoon's buoyancy ρ g B T, the uniform
    lightship, each tank's water spread over its length and the cranes as point loads at their
    final ``crane_position`` (test_girder_coupling's independent integration). 1e-3 of the
    largest |M|: the settled dock keeps a trim below 1e-3° (a linear buoyancy error ~1e-4
    relative). With the cranes where the file put them (x = 50, 100 m) the reference would
    differ by the port crane's m g 25 m = 37 MN m at midship, ~0.6 of the largest |M|.
    """
    scenario = fd.load_scenario(TRAVEL)
    phase = dataclasses.replace(
        scenario.phases[0],
        max_duration=900.0,
        actions=tuple(dataclasses.replace(a, value=75.0) for a in scenario.phases[0].actions),
    )
    scenario = dataclasses.replace(
        scenario, mooring=False, damping_ratio=(0.3,) * 6, phases=(phase,)
    )
    ds = fd.simulate(scenario, progress=False)
    end = ds.isel(time=-1)
    np.testing.assert_allclose(end.crane_position.values, [75.0, 75.0], atol=1e-3)
    assert abs(float(end.dock_trim)) < 1e-3 and abs(float(end.dock_heel)) < 1e-3
    dock = scenario.dock
    spec = dock.hull_spec
    rho = scenario.rho
    draft = float(end.dock_draft_mid)
    assert draft < spec.pontoon_depth
    x = np.linspace(0.0, spec.length, 300_001)
    q = np.full_like(x, rho * G * spec.breadth * draft)
    ls = dock.lightship
    q -= np.where((x >= ls.x_start) & (x <= ls.x_end), ls.mass / (ls.x_end - ls.x_start) * G, 0.0)
    for tank, volume in zip(dock.tanks, end.tank_volume.values, strict=True):
        (x0, x1) = tank.x
        inside = (x >= x0) & (x < x1) if x1 < spec.length else (x >= x0) & (x <= x1)
        q -= np.where(inside, rho * volume / (x1 - x0) * G, 0.0)
    shear = _cumulative(q, x)
    for k, p in enumerate(ls.point_masses):
        shear -= np.where(x > float(end.crane_position[k]), p.mass * G, 0.0)
    moment = np.interp(ds["station"].values, x, _cumulative(shear, x))
    engine = end.bending_moment.values
    scale = np.abs(moment).max()
    difference = np.abs(engine - moment).max() / scale
    print(f"max |M| {scale / 1e6:.1f} MN m, largest difference {difference:.1e} of it")
    assert difference < 1e-3
    # not where the file put them: the port crane at x = 50 m hogs the midship by m g 25 m less
    port = ls.point_masses[0]
    midship = int(np.argmin(np.abs(ds["station"].values - 75.0)))
    assert engine[midship] - moment[midship] == pytest.approx(0.0, abs=1e-3 * scale)
    assert port.mass * G * (75.0 - port.position[0]) > 0.5 * scale
