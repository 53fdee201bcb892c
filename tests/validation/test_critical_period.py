"""The critical period: a vessel on one aft docking block against the textbook.

Reference: Derrett & Barrass, *Ship Stability for Masters and Mates*, ch. "Drydocking and
grounding". A ship trimmed by the stern touches a single block aft; while the water falls the
block takes the upthrust

    P = MCTC · t / l

(t the change of trim in cm since the ship floated free, l the block's horizontal distance from
the centre of flotation in m, MCTC = Δ GM_L / (100 L) in t·m/cm), and the ship's metacentric
height suffers a virtual loss, in either of two textbook forms

    GG' = P · KM / W        (P as an upward force at the keel; the ship keeps W and KM), or
    GG' = P · KG / (W − P)  (P as a weight removed at the keel: displacement W − P, new KM').

Both give the righting moment per radian about the keel, (W − P) KM' − W KG, when the first
form's KM is the KM' of the reduced draught; with the free-floating KM (as the first form is
used), it is off by (W − P)(KM' − KM). Both forms are tested, each with what makes it exact.

Set-up (the engine, ``floatdock._core.Simulation``): FD150 held fixed (dock motion "fixed",
ballast and pose held) with ONE block, at K07's position (dock x = 35 m, on the centreline): the
aft-most keel block under RV115's keel in vessel_docking.toml (the vessel origin at dock x = 20 m,
so the block is at vessel x = 15 m, where the flat keel line begins; the blocks aft of it are
under the cut-up stern). No ropes or fenders. The vessel is started near its statically lifted
pose for a series of dock draughts giving lifts h = 2.5 mm … 0.2 m of the block over the
vessel's free-floating keel (t ≈ 0.5 … 42 cm), and settles under 50 % critical damping.

References computed apart from the simulation (no dynamics, contact module or height map):
- RV115's free-floating MCTC, centre of flotation and KM_T from ``fd.equilibrium`` /
  ``fd.hydrostatics`` on its hull;
- the exact static equilibrium of the vessel on a linear spring at the block (buoyancy from
  ``fd.hydrostatics`` at the pose, force and pitch-moment balance), solved by ``fsolve``.

Tolerances and the expected nonlinearity: the textbook formula is first order in t. Its error
comes from what changes while the stern lifts: the pitch stiffness about the centre of
flotation, C55 = B KM_L − W KG with B = W − P, falls (B drops by P, and KM_L changes with the
draught), and the centre of flotation moves (the lever changes). Both are first order in t, so
the relative error e(t) = P / (MCTC t / l) − 1 is proportional to t and vanishes as t → 0. The
test checks that e(t)/t is constant over two decades of t, and predicts e(t) from the
hydrostatics at the start and end of the lift (the trapezoidal mean of C55 and of the lever),
which is exact to second order: its remainder is O(t²), a few per cent of e at the largest t.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.optimize import fsolve

import floatdock as fd
from floatdock import _core
from floatdock.assembly import (
    BLOCK_DAMPING,
    add_vessel,
    assemble_dock,
    initial_pose,
    origin_height,
)

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "data" / "scenarios" / "vessel_docking_manual.toml"  # no ballast control

#: The single block: K07's position in the dock frame (docs/reference_dock.md: keel blocks every
#: 2.5 m from x = 20 m, the 7th at 35 m), on the centreline.
BLOCK_X = 35.0
#: Lifts of the block over the vessel's free-floating keel (m).
LIFTS = (0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.2)
#: The vessel's damping (fraction of critical per DOF): settles fast, no effect on the statics.
DAMPING = 0.5
SETTLE_TIME = 1500.0


def _rotation(heel: float, trim: float) -> np.ndarray:
    return np.asarray(_core.rotation_from_heel_trim_yaw(heel, trim, 0.0))


@dataclasses.dataclass
class Free:
    """RV115 free-floating in its docking condition (fd.equilibrium / fd.hydrostatics)."""

    hull: fd.Hull
    mass: float
    weight: float
    lcg: float
    kg: float
    length: float
    draft: float
    trim: float
    kmt: float
    gmt: float
    gml: float
    mctc: float  # t·m/cm
    lcf: float  # vessel frame
    waterplane_area: float


@pytest.fixture(scope="module")
def scenario() -> fd.Scenario:
    return fd.load_scenario(SCENARIO)


@pytest.fixture(scope="module")
def free(scenario: fd.Scenario) -> Free:
    model = scenario.vessel.model
    c = model.docking_condition
    hull = model.hull()
    e = fd.equilibrium(hull, c.mass, (c.lcg, c.tcg, c.vcg), rho=scenario.rho)
    assert e.converged
    h = fd.hydrostatics(hull, e.draft, e.heel, e.trim, rho=scenario.rho)
    (x0, _, _), (x1, _, _) = hull.bounds
    length = x1 - x0
    gml = h.kml - c.vcg
    return Free(
        hull=hull,
        mass=c.mass,
        weight=c.mass * scenario.g,
        lcg=c.lcg,
        kg=c.vcg,
        length=length,
        draft=e.draft,
        trim=e.trim,
        kmt=h.kmt,
        gmt=h.kmt - c.vcg,
        gml=gml,
        mctc=c.mass / 1000.0 * gml / (100.0 * length),
        lcf=h.cof[0],
        waterplane_area=h.waterplane_area,
    )


def _centre_of_flotation_x(free: Free, draft: float, trim: float, x_origin: float) -> float:
    """Earth x of the centre of flotation (on the waterplane) of the vessel at a pose."""
    h = fd.hydrostatics(free.hull, draft, 0.0, trim)
    theta = math.radians(trim)
    x_f = h.cof[0]
    z_f = draft + (x_f - 0.5 * free.length) * math.tan(theta)  # the waterline at x_f
    return x_origin + math.cos(theta) * x_f + math.sin(theta) * z_f


@dataclasses.dataclass
class Landing:
    """A settled landing on the one block: the dock draught, the block force, the vessel pose."""

    lift: float
    sim: _core.Simulation
    dock_draft: float
    block_top: float  # earth z of the block top (m)
    force: float  # N
    draft: float
    trim: float
    position: np.ndarray


@pytest.fixture(scope="module")
def landings(scenario: fd.Scenario, free: Free) -> list[Landing]:
    vessel = dataclasses.replace(
        scenario.vessel,
        model=dataclasses.replace(scenario.vessel.model, mooring=None),  # no ropes, no fenders
        damping_ratio=(DAMPING,) * 6,
    )
    held = dataclasses.replace(scenario, dock_motion="fixed", mooring=False, vessel=vessel)
    assembly = assemble_dock(
        held.dock,
        rho=held.rho,
        g=held.g,
        water_depth=held.water_depth,
        motion="fixed",
        mooring=False,
    )
    pose = initial_pose(held, assembly)  # 12.5 m: the vessel floats clear
    add_vessel(held, assembly, pose)
    blocks = held.dock.blocks
    law = _core.BlockLaw.wood_crushing(
        blocks.stiffness,
        blocks.crushed_stiffness,
        blocks.crushing_pressure,
        blocks.cap_area,
        damping=BLOCK_DAMPING,
    )
    assembly.model.blocks = _core.DockingBlocks(
        ["K07"],
        np.array([[BLOCK_X, 0.0, blocks.top]]),
        law=law,
        cap_area=blocks.cap_area,
        friction_coefficient=blocks.friction,
    )
    assembly.model.validate()
    p_free, _, trim_free = assembly.vessel_pose
    p_free = np.asarray(p_free)
    keel = p_free + _rotation(0.0, trim_free) @ np.array([BLOCK_X - p_free[0], 0.0, 0.0])
    contact_draft = blocks.top - keel[2]  # the dock draught at which the block touches
    rho, g = held.rho, held.g
    lever = _centre_of_flotation_x(free, free.draft, free.trim, p_free[0]) - BLOCK_X
    out = []
    for lift in LIFTS:
        dock_draft = contact_draft - lift
        # Start near the lifted pose (linear theory) so that the landing does not bounce.
        p = lift / (
            1 / (rho * g * free.waterplane_area)
            + lever**2 / (free.weight * free.gml)
            + 1 / blocks.stiffness
        )
        d_trim = math.degrees(p * lever / (free.weight * free.gml))
        r0, r1 = _rotation(0.0, trim_free), _rotation(0.0, trim_free + d_trim)
        z_f = free.draft + (free.lcf - 0.5 * free.length) * math.tan(math.radians(trim_free))
        c = np.array([free.lcf, 0.0, z_f])
        start = p_free + r0 @ c + np.array([0.0, 0.0, p / (rho * g * free.waterplane_area)])
        start = start - r1 @ c
        sim = _core.Simulation(assembly.model, output_interval=50.0, relative_tolerance=1e-8)
        z_dock = origin_height(assembly.length, dock_draft, 0.0, 0.0)
        sim.start(
            np.array([0.0, 0.0, z_dock]),
            volumes=pose.volumes,
            valve_openings=np.zeros(len(sim.valve_names)),
            vessel_position=start,
            vessel_heel=0.0,
            vessel_trim=trim_free + d_trim,
        )
        result = sim.run_until(SETTLE_TIME)
        assert result["status"] == "running", result
        o = sim.current_outputs()
        out.append(
            Landing(
                lift=lift,
                sim=sim,
                dock_draft=dock_draft,
                block_top=z_dock + blocks.top,
                force=float(np.asarray(o["block_force"])[0]),
                draft=float(o["vessel_draft_mid"]),
                trim=float(o["vessel_trim"]),
                position=np.asarray(o["vessel_position"], dtype=float),
            )
        )
    return out


def _exact_static(
    free: Free, landing: Landing, stiffness: float, rho: float
) -> tuple[float, float, float]:
    """The exact static equilibrium on the block: (mark draught m, trim deg, P N).

    Buoyancy + P = W, moments balance about the block, and
    the keel at the block (vessel x_c, y = 0, z = 0: the flat keel line) down at the block top
    less the compression P/k. The vessel's surge is neutral (all forces vertical), so its x is
    the settled one.
    """
    x_o = landing.position[0]
    weight = free.weight
    gravity = free.weight / free.mass

    def residual(u: np.ndarray) -> list[float]:
        draft, trim, p_mn = u
        p = p_mn * 1e6
        h = fd.hydrostatics(free.hull, draft, 0.0, trim)
        theta = math.radians(trim)
        buoyancy = h.volume * rho * gravity
        x_g = x_o + math.cos(theta) * free.lcg + math.sin(theta) * free.kg
        x_b = x_o + math.cos(theta) * h.cob[0] + math.sin(theta) * h.cob[2]
        x_c = (BLOCK_X - x_o) / math.cos(theta)
        z_c = origin_height(free.length, draft, 0.0, trim) - math.sin(theta) * x_c
        return [
            (buoyancy + p - weight) / weight,
            (weight * (x_g - BLOCK_X) - buoyancy * (x_b - BLOCK_X)) / (weight * 10.0),
            z_c - (landing.block_top - p / stiffness),
        ]

    # Start from a perturbed guess (not the simulation's answer) and check the residual.
    guess = [landing.draft + 0.01, landing.trim + 0.01, 1.1 * landing.force / 1e6]
    solution = fsolve(residual, guess, xtol=1e-13)
    assert np.abs(residual(solution)).max() < 1e-10  # relative force, 10 m moment, m of gap
    return float(solution[0]), float(solution[1]), float(solution[2] * 1e6)


def test_the_vessel_rests_on_the_one_block(landings: list[Landing]) -> None:
    for landing in landings:
        o = landing.sim.current_outputs()
        assert np.abs(np.asarray(o["vessel_velocity"])).max() < 1e-9, landing.lift
        assert 0.0 < landing.force < 4.5e6  # below the wood's crushing knee (0.95 × 4.8 MN)
        assert o["block_load_fraction"] == pytest.approx(landing.force / 8.0e6 / 9.80665, rel=1e-6)
        assert o["vessel_heel"] == pytest.approx(0.0, abs=1e-9)


def test_upthrust_against_the_exact_statics(
    scenario: fd.Scenario, free: Free, landings: list[Landing]
) -> None:
    """The settled simulation is the static equilibrium.

    IDA at rtol 1e-8 after 1500 s of 50 % damping (velocities < 1e-9); 1e-5 on P allows the
    integrator's position tolerance (1e-4 m × 1e-8 scale) through the block stiffness, with
    margin.
    """
    stiffness = scenario.dock.blocks.stiffness
    for landing in landings:
        draft, trim, p = _exact_static(free, landing, stiffness, scenario.rho)
        assert landing.force == pytest.approx(p, rel=1e-5), landing.lift
        assert landing.trim == pytest.approx(trim, abs=1e-6), landing.lift
        assert landing.draft == pytest.approx(draft, abs=1e-6), landing.lift


def _textbook(free: Free, landing: Landing, lever: float) -> tuple[float, float]:
    """(t in cm, MCTC t / l in N) for a landing."""
    t_cm = math.radians(landing.trim - free.trim) * free.length * 100.0
    return t_cm, free.mctc * t_cm / lever * 1000.0 * (free.weight / free.mass)


def _predicted_error(
    free: Free,
    draft: float,
    trim: float,
    x_origin: float,
    force: float,
    trim0: float,
    lever0: float,
) -> float:
    """The textbook's relative error e = P / (MCTC t / l) − 1, predicted to second order.

    The trapezoidal means, over the lift,
    of the pitch stiffness about the centre of flotation C55 = B KM_L − W KG (B = W − P) and of
    the lever, from the hydrostatics at the free-floating and at the lifted pose.
    """
    h1 = fd.hydrostatics(free.hull, draft, 0.0, trim)
    c0 = free.weight * free.gml
    c1 = (free.weight - force) * h1.kml - free.weight * free.kg
    lever1 = _centre_of_flotation_x(free, draft, trim, x_origin) - BLOCK_X
    d_theta = math.radians(trim - trim0)
    t_cm = d_theta * free.length * 100.0
    p_textbook = free.mctc * t_cm / lever0 * 1000.0 * (free.weight / free.mass)
    return 0.5 * (c0 + c1) * d_theta / (0.5 * (lever0 + lever1)) / p_textbook - 1.0


def test_upthrust_against_mctc_t_over_l(free: Free, landings: list[Landing]) -> None:
    """P = MCTC · t / l, first order in t: the error is proportional to t and vanishes with it.

    l is the horizontal distance between the block and the free-floating centre of flotation:
    at 0.51° of trim the keel point under the block is 4.8 m below the waterline, so l is 4 cm
    (1.2e-3) shorter than the body-frame distance LCF − 15 m (the textbook's small-angle view).
    """
    x_origin = 20.0  # the free-floating vessel's origin (vessel_docking.toml: x = 20 m)
    lever = _centre_of_flotation_x(free, free.draft, free.trim, x_origin) - BLOCK_X
    assert lever == pytest.approx(free.lcf - 15.0, rel=2e-3)
    errors, ts = [], []
    for landing in landings:
        t_cm, p_textbook = _textbook(free, landing, lever)
        e = landing.force / p_textbook - 1.0
        predicted = _predicted_error(
            free,
            landing.draft,
            landing.trim,
            landing.position[0],
            landing.force,
            free.trim,
            lever,
        )
        assert e == pytest.approx(predicted, rel=0.05, abs=2e-5), (landing.lift, e, predicted)
        errors.append(e)
        ts.append(t_cm)
    errors, ts = np.array(errors), np.array(ts)
    assert ts[0] < 1.0 and ts[-1] > 40.0  # two decades of t
    slope = errors / ts  # per cm
    assert np.all(slope < 0.0)  # the textbook overestimates P: C55 falls, the lever grows
    np.testing.assert_allclose(slope, slope[0], rtol=0.02)  # e ∝ t: first order
    assert abs(errors[0]) < 2e-4  # → 0 with t (t = 0.5 cm)
    assert abs(errors[-1]) < 0.02  # 1.3 % at t = 41.5 cm (P = 1.16 MN)


def _roll_stiffness(landing: Landing, delta: float = 1e-5) -> float:
    """The vessel's roll stiffness (N·m/rad) on the block from the engine's loads.

    The residual of its momentum rows at rest (−τ) with the vessel rolled by ±δ about the horizontal
    (earth x) axis through the keel point on the block.
    """
    sim = landing.sim
    y = np.asarray(sim.state(), dtype=float)
    yp = np.asarray(sim.state_derivative(), dtype=float)
    o = 13  # the vessel's 13 unknowns follow the dock's (docs/simulation.md)
    assert sim.layout["tanks"] == 26
    p0, q0 = y[o : o + 3].copy(), y[o + 3 : o + 7].copy()
    r0 = _quaternion_matrix(q0)
    theta = math.radians(landing.trim)
    contact = p0 + r0 @ np.array([(BLOCK_X - p0[0]) / math.cos(theta), 0.0, 0.0])

    def moment(d: float) -> float:
        qx = np.array([math.cos(d / 2), math.sin(d / 2), 0.0, 0.0])
        q = _quaternion_product(qx, q0)
        r = _quaternion_matrix(q)
        p = contact + _quaternion_matrix(qx) @ (p0 - contact)
        z = y.copy()
        z[o : o + 3], z[o + 3 : o + 7] = p, q
        rows = np.asarray(sim.evaluate_residual(sim.time, z, yp))[o + 7 : o + 13]
        force_w, torque_w = r @ -rows[:3], r @ -rows[3:]
        return float((torque_w + np.cross(p - contact, force_w))[0])

    return -(moment(delta) - moment(-delta)) / (2.0 * delta)


def _quaternion_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def _quaternion_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_virtual_loss_of_gm(free: Free, landings: list[Landing]) -> None:
    """The vessel's roll stiffness on the block K = W (GM − GG') against the textbook.

    Exact (small heel about the keel point on the block): K = B (z_B + BM_T − z_c) − W (z_G − z_c)
    with earth heights at the settled pose (fd.hydrostatics) and B = W − P; the engine's loads
    must give it to the finite-difference error (1e-5). Form 2, GG' = P KG/(W − P) with KM' of
    the reduced draught: K = (W − P)(KM' − KG − GG') = (W − P) KM' − W KG, equal to the exact K
    up to the body- vs earth-frame heights at 0.51° of trim (O(θ²) = 8e-5; 2e-4 allowed). Form 1,
    GG' = P KM / W with the free-floating KM: K = W GM − P KM, off by (W − P)(KM' − KM), which is
    first order in P (KM' − KM ∝ the rise P/TPC) and vanishes with it.
    """
    weight = free.weight
    for landing in landings:
        k_engine = _roll_stiffness(landing)
        p = landing.force
        h = fd.hydrostatics(free.hull, landing.draft, 0.0, landing.trim)
        r = _rotation(0.0, landing.trim)
        origin = landing.position
        z_b = (origin + r @ np.asarray(h.cob))[2]
        z_g = (origin + r @ np.array([free.lcg, 0.0, free.kg]))[2]
        theta = math.radians(landing.trim)
        z_c = (origin + r @ np.array([(BLOCK_X - origin[0]) / math.cos(theta), 0.0, 0.0]))[2]
        buoyancy = weight - p
        assert h.volume * 1025.0 * weight / free.mass == pytest.approx(buoyancy, rel=1e-6)
        k_exact = buoyancy * (z_b + h.bmt - z_c) - weight * (z_g - z_c)
        assert k_engine == pytest.approx(k_exact, rel=1e-5), landing.lift
        loss_kg = p * free.kg / (weight - p)
        k_form2 = (weight - p) * (h.kmt - free.kg - loss_kg)
        assert k_form2 == pytest.approx(k_engine, rel=2e-4), landing.lift
        loss_km = p * free.kmt / weight
        k_form1 = weight * (free.gmt - loss_km)
        explained = (weight - p) * (h.kmt - free.kmt)
        assert k_form1 - k_engine == pytest.approx(-explained, rel=0.05, abs=2e-4 * k_engine)
    small = landings[0]
    assert (
        abs(weight * (free.gmt - small.force * free.kmt / weight) / _roll_stiffness(small) - 1.0)
        < 2e-4
    )  # form 1 → exact as P → 0 (P = 15 kN)


# ---- the coupled docking run ------------------------------------------------------------------


@pytest.fixture(scope="module")
def docking(scenario: fd.Scenario) -> object:
    """vessel_docking.toml to 600 s into its critical period (the dock trims by 0.3°)."""
    from floatdock.results import results_dataset

    phases = list(scenario.phases)
    phases[1] = dataclasses.replace(phases[1], max_duration=600.0)
    short = dataclasses.replace(scenario, phases=tuple(phases[:2]))
    sim, assembly, records, status, message = fd.run_scenario(short)
    return short, sim, assembly, results_dataset(sim, short, records, status, message)


def test_first_contact_and_upthrust_in_the_docking_run(free: Free, docking: object) -> None:
    """The coupled run: the stern lands on K07 first and its upthrust follows MCTC·t/l.

    In the coupled run (free dock, winch ropes), while the stern pivots on K07, its upthrust
    follows MCTC·t/l with the second-order error predicted from the hydrostatics (as in the
    held-dock case) within 1.5e-2, which covers what the coupled run
    adds: the 8 winch ropes (50 kN, the deck 0.2–0.8 m above the bollards, so each pulls the
    vessel down by 0.5–2.8 kN, and less as the bow comes down: a change of moment of order
    100 kN·m, i.e. +0.3 to +1 % of P), the vessel's damping (5 % of critical) against its
    rising with the dock (≈ 0.1 %) and the pitch oscillation left by the landing (damped by
    5 % of critical: ±0.4 % from 90 s after the contact; ±0.35 % around a mean of +1.15 % at
    60–90 s with the pumps' entrance and exit losses, whose slower rise lands the stern 19 s
    later, so the comparison starts at 90 s). l is measured from the recorded positions at
    contact (the winches let the vessel drift 0.1 m aft before it).
    """
    import json

    _, _, _, ds = docking
    cp = json.loads(ds.attrs["critical_period"])
    assert cp["first_contact_block"] == "K07" and cp["first_contact_block_x"] == BLOCK_X
    time = ds["time"].values
    force = ds["block_force"].values[:, 6]
    trim = ds["vessel_trim"].values
    trim0 = np.interp(cp["first_contact_time"], time, trim)
    at = cp["first_contact_time"]
    x_vessel = np.interp(at, time, ds["vessel_position"].values[:, 0])
    x_dock = np.interp(at, time, ds["dock_position"].values[:, 0])
    lever = _centre_of_flotation_x(free, free.draft, free.trim, x_vessel) - (x_dock + BLOCK_X)
    assert cp["lever"] == pytest.approx(lever, abs=1e-3)  # the summary's l
    single = (time > cp["first_contact_time"] + 90.0) & (time <= cp["peak_upthrust_time"])
    assert single.sum() >= 10
    for k in np.flatnonzero(single):
        t_cm = math.radians(trim[k] - trim0) * free.length * 100.0
        p_textbook = free.mctc * t_cm / lever * 1000.0 * (free.weight / free.mass)
        # the vessel origin relative to the block's earth x, as in _predicted_error
        origin = ds["vessel_position"].values[k][0] - ds["dock_position"].values[k][0]
        expected = 1.0 + _predicted_error(
            free,
            float(ds["vessel_draft_mid"].values[k]),
            float(trim[k]),
            float(origin),
            float(force[k]),
            float(trim0),
            lever,
        )
        assert force[k] / p_textbook == pytest.approx(expected, abs=1.5e-2), time[k]
    p_peak = cp["peak_upthrust"]
    assert cp["textbook_upthrust_at_peak"] == pytest.approx(p_peak, rel=0.03)


def test_system_gm_against_an_independent_sum(docking: object) -> None:
    """GM_T of dock + vessel as one rigid body, computed apart from the engine's output.

    From the bodies' hydrostatics at their recorded poses (fd.hydrostatics), the tank water at
    its clipped centroids (tank_states) and both centres of gravity in the earth frame:
    GM = (I_T − Σ μ_t i_t) / V + z_B − z_G, the waterplanes' I_T about their common centroid
    line. Same definition as the engine's output,
    computed apart; agreement to 1e-3 m (hydrostatics exact, poses as recorded).
    """
    scenario, _, assembly, ds = docking
    rho = scenario.rho
    vessel = assembly.vessel
    lightship = assembly.lightship
    for k in (ds.sizes["time"] // 2, ds.sizes["time"] - 1):
        pose = {
            body: (
                np.asarray(ds[f"{body}_position"].values[k]),
                _core.rotation_from_heel_trim_yaw(
                    float(ds[f"{body}_heel"].values[k]),
                    float(ds[f"{body}_trim"].values[k]),
                    float(ds[f"{body}_yaw"].values[k]),
                ),
            )
            for body in ("dock", "vessel")
        }
        dock_h = fd.hydrostatics(
            assembly.sections,
            float(ds["dock_draft_mid"].values[k]),
            float(ds["dock_heel"].values[k]),
            float(ds["dock_trim"].values[k]),
            rho=rho,
        )
        vessel_h = fd.hydrostatics(
            vessel.sections,
            float(ds["vessel_draft_mid"].values[k]),
            float(ds["vessel_heel"].values[k]),
            float(ds["vessel_trim"].values[k]),
            rho=rho,
        )
        water = _core.tank_states(
            assembly.tanks,
            np.asarray(ds["tank_volume"].values[k]),
            hull=assembly.sections,
            draft=float(ds["dock_draft_mid"].values[k]),
            heel=float(ds["dock_heel"].values[k]),
            trim=float(ds["dock_trim"].values[k]),
        )
        mass_d = lightship.mass + sum(w.mass for w in water)
        moment = lightship.mass * np.asarray(lightship.p_BoBcm_B) + sum(
            w.mass * np.asarray(w.centroid_body) for w in water
        )
        # ρ_t μ_t i_t / ρ (m⁴): the free surface of a tank of permeability μ (the engine's
        # convention, hydrostatics/tank.cpp: the structure takes that share of the surface)
        fs = sum(
            t.density * t.permeability * w.i_t / rho
            for t, w in zip(assembly.tanks.tanks, water, strict=True)
        )

        def earth(body: str, p: Any, pose: dict = pose) -> np.ndarray:
            origin, r = pose[body]
            return origin + np.asarray(r) @ np.asarray(p)

        z_g = (
            mass_d * earth("dock", moment / mass_d)[2]
            + vessel.mass.mass * earth("vessel", vessel.mass.p_BoBcm_B)[2]
        ) / (mass_d + vessel.mass.mass)
        parts = []
        for body, h in (("dock", dock_h), ("vessel", vessel_h)):
            if h.volume <= 0.0:
                continue
            y_f = earth(body, [h.cof[0], h.cof[1], 0.0])[1]
            parts.append(
                (h.volume, earth(body, h.cob)[2], h.waterplane_area, y_f, h.bmt * h.volume)
            )
        volume = sum(v for v, *_ in parts)
        area = sum(a for _, _, a, _, _ in parts)
        y_c = sum(a * yf for _, _, a, yf, _ in parts) / area
        i_t = sum(i + a * (yf - y_c) ** 2 for _, _, a, yf, i in parts)
        z_b = sum(v * zb for v, zb, *_ in parts) / volume
        gm = (i_t - fs) / volume + z_b - z_g
        assert float(ds["gm_t_system"].values[k]) == pytest.approx(gm, abs=1e-3), k
