"""Free heave, roll and pitch decay of FD150 (issue 6) against the linear natural periods.

Scenarios: data/scenarios/free_decay_{heave,roll,pitch}.toml (unmoored, valves closed, every
tank full or empty, so no free surface; released 0.3 m up, heeled 1° or trimmed 0.2°; the
dock table's radiation damping plus 2 % of critical in every DOF). The coupled simulation
integrates the nonlinear 6-DOF DAE.

Reference: the linear natural periods of the generalised eigenproblem C x = ω² (M + A) x about
the body origin (Fossen 2011, §7.5; examples/fd150_natural_periods.py), built here without the
simulation's code path:
- M: ``rigid_body_mass_matrix`` of one body made of the lightship (``lightship_properties``: the
  documented radii of gyration) and the tank water as point masses (the model's assumption,
  docs/physics.md §5) at the tank centroids: a full box tank's water centroid is its box centre, its
  mass ρ_tank V (``Tank.density``);
- C: the exact buoyancy stiffness ``fd.hydrostatics(sections, T).stiffness`` at the static
  equilibrium draught T of ``fd.equilibrium`` plus the weight's rotational stiffness
  −S(F) S(r_G) for the total weight F at the total centre of gravity r_G;
- A: the added-mass table of the assembly at T (the box estimate, an input of both sides).
Each mode is identified by its shape evaluated at the centre of flotation (about the aft-end
origin pitch shows up as a large heave): the dominant one of the vertical translation there,
φ B/2 and θ L/2.

Measured: the period from the zero up-crossings of the decaying signal (heave: the earth z of
the midship point (75, 0, 0) of the body; roll: heel; pitch: trim) about its final mean (the
asymptote of a least-squares fit of a damped cosine), while it is above 1 % of the release
(heave: 3 crossings); the logarithmic decrement from a regression of ln |extremum| over the
successive extrema (parabolic refinement of the 0.5 s samples).

Tolerances:
- period: the issue's requirement, 2 %. The expected difference is far smaller: the damped
  period (longer by 1/√(1 − ζ²) − 1 = 2.7 % in heave, 1e-3 in pitch) is the reference, the
  added mass varies by ±0.6 % over the ±0.3 m heave (period ±0.23 % at the start, decaying),
  GZ is linear to 1e-4 at 1° (wall-sided), and the crossings are interpolated to ≪ 0.1 %.
- decrement δ = 2πζ/√(1 − ζ²) with ζ = the dock table's radiation damping ratio of that DOF
  about P = (L/2, 0, T), B_P,ii / (2 √(C_i (M + A)_P,ii)) at the equilibrium draught (FD150's
  Capytaine table, docs/physics.md §2: 0.207 heave, 0.003 roll, 0.117 pitch at 8.4 m), plus the
  scenario's additional ratio (2 %): 5 %. The budget: the diagonal formula against the
  first-order modal estimate ζ_k = x_kᵀ B x_k / (2 ω_k x_kᵀ (M + A) x_k) of the coupled mode
  (computed and printed here: 0.0, +2.5 and +0.5 % for heave, roll, pitch); the table's B
  varies with the draught over the ±0.3 m heave (linear between 7.0, 8.4 and 10 m: the damping
  is not exactly linear); the integrator at rtol 1e-6 damps or amplifies by a few 1e-3 of the
  amplitude per period, small against decrements of 0.15 to 1.5; peak refinement < 0.5 %.
  5 % still fails a missing radiation damping (heave, pitch: ζ ten and six times the
  scenario's), a factor-2 error in B, or damping on the wrong DOF.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest
from scipy import optimize as scipy_optimize

import floatdock as fd
from floatdock import _core
from floatdock.assembly import assemble_dock, lightship_properties

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"
#: DOF → (scenario file, index in surge … yaw)
CASES = {
    "heave": ("free_decay_heave.toml", 2),
    "roll": ("free_decay_roll.toml", 3),
    "pitch": ("free_decay_pitch.toml", 4),
}


def skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def velocity_transform(r_op: np.ndarray) -> np.ndarray:
    """H⁻¹ with ν_O = H⁻¹ ν_P for a point P = O + r_op (v_O = v_P + ω × (−r_op))."""
    h_inv = np.eye(6)
    h_inv[:3, 3:] = skew(r_op)
    return h_inv


@functools.cache
def linear_modes(dof: str) -> dict:
    """Linear periods (s), modal damping ratios and the matrices of one decay scenario."""
    scenario = fd.load_scenario(SCENARIOS / CASES[dof][0])
    assembly = assemble_dock(
        scenario.dock,
        rho=scenario.rho,
        g=scenario.g,
        mooring=False,
        damping_ratio=scenario.damping_ratio,
    )
    tanks = assembly.tanks.tanks
    volumes = np.array([scenario.initial.tank_volume[t.name] for t in tanks])
    lightship = lightship_properties(scenario.dock)
    eq = fd.equilibrium(
        assembly.sections,
        lightship.mass,
        np.asarray(lightship.p_BoBcm_B),
        tanks=assembly.tanks,
        volumes=volumes,
        rho=scenario.rho,
        g=scenario.g,
    )
    assert eq.converged, eq.message
    # One rigid body: lightship + point masses of water at the box centres (Huygens–Steiner).
    parts = [(lightship.mass, np.asarray(lightship.p_BoBcm_B), np.asarray(lightship.I_Bcm_B))]
    for tank, volume in zip(tanks, volumes, strict=True):
        if volume == 0.0:
            continue
        assert volume == pytest.approx(tank.capacity, rel=1e-12), f"{tank.name}: not full"
        low, high = np.asarray(tank.bounds)
        parts.append((tank.density * volume, 0.5 * (low + high), np.zeros((3, 3))))
    mass = sum(m for m, _, _ in parts)
    cog = sum(m * c for m, c, _ in parts) / mass
    inertia = sum(
        i + m * ((c - cog) @ (c - cog) * np.eye(3) - np.outer(c - cog, c - cog))
        for m, c, i in parts
    )
    body = _core.RigidBodyProperties(mass=mass, p_BoBcm_B=cog, I_Bcm_B=inertia)
    m_rb = np.array(_core.rigid_body_mass_matrix(body))
    draft = eq.draft
    hs = fd.hydrostatics(assembly.sections, draft, rho=scenario.rho, g=scenario.g)
    assert hs.displacement == pytest.approx(mass, rel=1e-9)  # the equilibrium floats it
    c = np.array(hs.stiffness)
    c[3:, 3:] += -skew(np.array([0.0, 0.0, -mass * scenario.g])) @ skew(cog)
    added = np.array(assembly.model.dock.hydrodynamics.added_mass(draft))
    m_total = m_rb + added
    omega2, shapes = np.linalg.eig(np.linalg.solve(m_total, c))
    # The documented damping: B_P = diag(2 ζ_i √((M + A)_P,ii C_i)) about P = (L/2, 0, T),
    # C_3 = ρ g A_wp, C_4 = ρ g ∇ GM_T, C_5 = ρ g ∇ GM_L; B_O = Hᵀ B_P H.
    h_inv = velocity_transform(np.array([0.5 * assembly.length, 0.0, draft]))
    m_p = h_inv.T @ m_total @ h_inv
    rho_g = scenario.rho * scenario.g
    c_p = np.array(
        [
            0.0,
            0.0,
            rho_g * hs.waterplane_area,
            rho_g * hs.volume * (hs.kmt - cog[2]),
            rho_g * hs.volume * (hs.kml - cog[2]),
            0.0,
        ]
    )
    zeta = np.asarray(scenario.damping_ratio)
    h = np.linalg.inv(h_inv)
    table_damping = np.array(assembly.model.dock.hydrodynamics.linear_damping(draft))
    b = table_damping + h.T @ np.diag(2.0 * zeta * np.sqrt(np.diag(m_p) * c_p)) @ h
    # The table's (radiation) damping ratio of each DOF about P: B_P,ii / (2 √(C_i (M + A)_P,ii)).
    b_p = h_inv.T @ table_damping @ h_inv
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta_table = np.where(c_p > 0.0, np.diag(b_p) / (2.0 * np.sqrt(c_p * np.diag(m_p))), 0.0)
    r_f = np.array([hs.cof[0], hs.cof[1], draft])
    modes = {}
    for k in range(6):
        w2 = omega2[k].real
        if w2 <= 1e-6 * np.abs(omega2).max():
            continue  # surge, sway, yaw: no restoring when unmoored
        x = shapes[:, k].real
        u_f = x[:3] + np.cross(x[3:], r_f)  # translation of the centre of flotation
        measure = {
            "heave": abs(u_f[2]),
            "roll": abs(x[3]) * 0.5 * assembly.breadth,
            "pitch": abs(x[4]) * 0.5 * assembly.length,
        }
        name = max(measure, key=measure.get)
        assert name not in modes, f"two modes identified as {name}"
        omega = math.sqrt(w2)
        modes[name] = {
            "period": 2.0 * math.pi / omega,
            "zeta_modal": float(x @ b @ x / (2.0 * omega * (x @ m_total @ x))),
            "purity": measure[name] / sum(measure.values()),
        }
    assert set(modes) == {"heave", "roll", "pitch"}
    return {"scenario": scenario, "modes": modes, "draft": draft, "zeta_table": zeta_table}


@functools.cache
def decay_signal(dof: str) -> tuple[np.ndarray, np.ndarray]:
    scenario = fd.load_scenario(SCENARIOS / CASES[dof][0])
    sim, _, _, status, message = fd.run_scenario(scenario)
    assert status == "completed", message
    record = sim.record()
    signal = {
        # heave at midship (x = L/2 = 75 m): about the aft-end origin the pitch mode, less
        # damped, shows up as 75 m × θ and takes over the heave signal after a few periods
        "heave": record["dock_position"][:, 2] - 75.0 * np.sin(np.radians(record["dock_trim"])),
        "roll": record["dock_heel"],
        "pitch": record["dock_trim"],
    }[dof]
    return np.asarray(record["time"]), np.asarray(signal)


def final_mean(t: np.ndarray, y: np.ndarray, period: float) -> float:
    """The asymptote of a least-squares fit y ≈ m + a e^(−σt) cos(ωt + φ)."""

    def damped(tt, m, a, sigma, omega, phase):
        return m + a * np.exp(-sigma * tt) * np.cos(omega * tt + phase)

    omega = 2.0 * math.pi / period
    p0 = [y[-1], y[0] - y[-1], 0.02 * omega, omega, 0.0]
    fit, _ = scipy_optimize.curve_fit(damped, t, y, p0=p0)
    return float(fit[0])


def up_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    i = np.nonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def extrema(y: np.ndarray) -> np.ndarray:
    """Values of the local extrema of |y| (one sign on three samples), parabola-refined."""
    a, b, c = y[:-2], y[1:-1], y[2:]
    peak = (np.abs(b) >= np.abs(a)) & (np.abs(b) > np.abs(c))
    i = np.nonzero(peak & (a * b > 0) & (c * b > 0))[0]
    a, b, c = a[i], b[i], c[i]
    p = 0.5 * (a - c) / (a - 2.0 * b + c)
    return b - 0.25 * (a - c) * p


@pytest.mark.parametrize("dof", list(CASES))
def test_free_decay_period_matches_linear_eigenperiod(dof: str) -> None:
    """Zero up-crossing period vs the damped 6×6 eigen-period; 2 % (the issue's requirement)."""
    reference = linear_modes(dof)
    mode = reference["modes"][dof]
    zeta = mode["zeta_modal"]
    expected = mode["period"] / math.sqrt(1.0 - zeta**2)
    t, y = decay_signal(dof)
    y = y - final_mean(t, y, mode["period"])
    # Only while the motion is above 1 % of the release: a crossing's time moves by ε/|ẏ| for
    # an error ε of the mean, and heave, damped at 23 % of critical, loses a factor 4.3 per
    # period (the later intervals of its record scatter by ±10 % about the damped period).
    last = np.nonzero(np.abs(y) > 1e-2 * np.abs(y[0]))[0][-1]
    crossings = up_crossings(t[: last + 1], y[: last + 1])
    assert len(crossings) >= 3
    measured = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    print(
        f"{dof}: {len(crossings)} up-crossings, simulated period {measured:.3f} s, "
        f"linear eigen-period {mode['period']:.3f} s "
        f"(damped {expected:.3f} s, mode purity {mode['purity']:.3f}), error "
        f"{measured / expected - 1:+.2e}"
    )
    assert measured == pytest.approx(expected, rel=0.02)


@pytest.mark.parametrize("dof", list(CASES))
def test_free_decay_is_damped_at_the_table_and_scenario_ratio(dof: str) -> None:
    """Logarithmic decrement vs 2πζ/√(1 − ζ²), ζ = the table's radiation ratio + the scenario's.

    ζ = B_P,ii / (2 √(C_i (M + A)_P,ii)) from the dock's hydrodynamic table at the equilibrium
    draught (about P = (L/2, 0, T), the point the scenario's fraction of critical refers to) plus
    the scenario's additional (viscous) ratio of that DOF; 5 %. Only the extrema above 1e-3 of
    the release amplitude count (heave is damped at about 30 % of critical: a few extrema).
    """
    reference = linear_modes(dof)
    mode = reference["modes"][dof]
    index = CASES[dof][1]
    zeta_table = float(reference["zeta_table"][index])
    zeta = zeta_table + reference["scenario"].damping_ratio[index]
    expected = 2.0 * math.pi * zeta / math.sqrt(1.0 - zeta**2)
    t, y = decay_signal(dof)
    peaks = extrema(y - final_mean(t, y, mode["period"]))
    peaks = peaks[np.abs(peaks) > 1e-3 * np.abs(peaks[0])]
    assert len(peaks) >= 3
    assert np.all(peaks[:-1] * peaks[1:] < 0)  # alternating: one extremum per half period
    slope = np.polyfit(np.arange(len(peaks)), np.log(np.abs(peaks)), 1)[0]
    measured = -2.0 * slope
    print(
        f"{dof}: decrement {measured:.4f} over {len(peaks)} extrema, 2πζ/√(1−ζ²) {expected:.4f} "
        f"(ζ = {zeta_table:.4f} table + {zeta - zeta_table:.3f} scenario; "
        f"{measured / expected - 1:+.1%}); modal estimate ζ_k/ζ − 1 = "
        f"{mode['zeta_modal'] / zeta - 1:+.1%}"
    )
    assert measured == pytest.approx(expected, rel=0.05)
