"""A settled coupled run equals the static equilibrium of ``fd.equilibrium``.

Case: the free_decay_roll scenario's dock (FD150 unmoored, valves closed) with an asymmetric
ballast, so that the equilibrium is heeled and trimmed and one tank has a free surface: P2P
(port, aft) empty and P7S (starboard, forward) half full, every other tank as in the scenario
(full, or empty: P1C, P8C and the wall tanks). Damping 30 % of critical in every DOF. The
simulation starts level at 8.0 m draught at rest, i.e. not at the equilibrium (≈ 7.09 m, heel
≈ 1.13°, trim ≈ 0.64°), and runs for 900 s.

Reference: ``fd.equilibrium(sections, lightship mass, lightship CoG, tanks=..., volumes=the
final volumes)``: the static balance of weight, ballast (re-levelled at the pose) and buoyancy,
solved by its own Newton iteration (volume to 1e-11, lever to 1e-10 L) without the dynamics.
The final volumes differ from the initial ones only by the closed valves' leaks (~5e-3 m³).

Tolerances: draught 1 mm, heel and trim 1e-3°.
- decay envelope: the restoring modes decay as e^(−ζ ω t) with ζ ≈ 0.3 (the modal estimate of
  test_coupled_free_decay differs from the diagonal ζ by ≤ 2 %) and ω ≥ 0.27 rad/s (heave and
  pitch, T ≈ 23 s): after 900 s the factor is e^(−73), nothing of the ≤ 0.9 m, ≤ 1.2° start;
- the integrator at a steady state: IDA's Newton stops at a correction below ~1/3 of the error
  weight, rtol |z| + atol = 7e-6 + 1e-4 m on the origin's z and ~1e-6 on the quaternion:
  ≤ 4e-5 m and ≤ 4e-5°;
- the dock keeps a slow drift and yaw (surge, sway and yaw have neither restoring nor damping
  when unmoored; the release starts them through the mass coupling), and the critical-fraction
  damping acts on the body-axes velocities, whose heave, roll and pitch components are nonzero
  for a heeled and trimmed drifting dock: a steady offset ≈ 2ζ u_k/ω_k per DOF (u_k the body-
  axes velocity at the waterplane centre). With the final velocities printed by the test
  (~1e-2 m/s drift, ~4e-5 rad/s yaw) this is ~1e-4 m and ~1e-4°.
Together ≤ 0.2 mm and ≤ 2e-4°, so 1 mm and 1e-3° hold with a margin and still catch a wrong
lever, sign or tank centroid (a 1 m error in one full tank's centroid moves the heel by ~0.2°).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

import floatdock as fd
from floatdock import _core
from floatdock.assembly import assemble_dock

SCENARIO = Path(__file__).resolve().parents[2] / "data" / "scenarios" / "free_decay_roll.toml"
DURATION = 900.0
ZETA = 0.3


def test_settled_run_equals_static_equilibrium() -> None:
    """Final draught, heel, trim of a heavily damped run vs fd.equilibrium; 1 mm, 1e-3°."""
    scenario = fd.load_scenario(SCENARIO)
    scenario = dataclasses.replace(scenario, damping_ratio=(ZETA,) * 6)
    assembly = assemble_dock(
        scenario.dock,
        rho=scenario.rho,
        g=scenario.g,
        motion="free",
        mooring=False,
        damping_ratio=scenario.damping_ratio,
    )
    volumes = dict(scenario.initial.tank_volume)
    capacity = {tank.name: tank.capacity for tank in assembly.tanks.tanks}
    volumes["P2P"] = 0.0
    volumes["P7S"] = 0.5 * capacity["P7S"]
    start_volumes = np.array([volumes[tank.name] for tank in assembly.tanks.tanks])
    s = scenario.solver
    sim = _core.Simulation(
        assembly.model,
        relative_tolerance=s.relative_tolerance,
        absolute_tolerance_scale=s.absolute_tolerance_scale,
        linear_solver=s.linear_solver,
        output_interval=5.0,
    )
    sim.start(
        np.array([0.0, 0.0, -8.0]),
        heel=0.0,
        trim=0.0,
        volumes=start_volumes,
        valve_openings=np.zeros(len(sim.valve_names)),
    )
    result = sim.run_until(DURATION)
    assert result["status"] == "running", result["message"]
    record = sim.record()
    final_volumes = np.asarray(record["tank_volume"][-1])
    lightship = assembly.lightship
    eq = fd.equilibrium(
        assembly.sections,
        lightship.mass,
        np.asarray(lightship.p_BoBcm_B),
        tanks=assembly.tanks,
        volumes=final_volumes,
        rho=scenario.rho,
        g=scenario.g,
    )
    assert eq.converged, eq.message
    draft = record["dock_draft_mid"][-1]
    heel = record["dock_heel"][-1]
    trim = record["dock_trim"][-1]
    print(
        f"equilibrium: draught {eq.draft:.5f} m, heel {eq.heel:.5f}°, trim {eq.trim:.5f}°; "
        f"run at {record['time'][-1]:.0f} s: differences {(draft - eq.draft) * 1e3:+.4f} mm, "
        f"{heel - eq.heel:+.2e}°, {trim - eq.trim:+.2e}°; leaks moved "
        f"{np.abs(final_volumes - start_volumes).max():.1e} m³; final body velocity "
        f"{np.array2string(np.asarray(record['dock_velocity'][-1]), precision=2)}"
    )
    assert abs(eq.heel) > 0.5 and abs(eq.trim) > 0.1  # a non-trivial equilibrium
    assert abs(draft - eq.draft) <= 1e-3
    assert abs(heel - eq.heel) <= 1e-3
    assert abs(trim - eq.trim) <= 1e-3
