"""De-ballasting FD150 against a hand network calculation (issue 18: pumps within their curves).

Scenario: data/scenarios/deballasting.toml. FD150 floats at 13.0 m with every tank at one common
level; at t = 0 the 32 tank valves open (30 s actuators) and the four ballast pumps start; the
run stops when the midship draught reads 2.7 m.

Reference: an independent small steady-flow model written here (no floatdock.hydraulics, no
engine code; the dock file's data only), integrated over the draining tanks by scipy:

- **Network, per pump group** (the cross-over and flooding valves stay shut): each tank drains
  through its DN300 valve and 10 m DN300 branch (fittings K 1.5) into a main junction, the
  DN500 main (four pipes) carries the flow to the pump tee, and the pump delivers through its
  non-return valve (K 1.2) and 20 m DN500 discharge to the submerged outlet. Bernoulli between
  reservoirs at rest (the tanks, the sea): along every path the total-head drop is
  Σ (K + f L/D) V²/(2g) with f by Colebrook–White at the pipe's Reynolds number (solved here by
  fixed point), the valves' K(θ) from the dock file's table (interpolated in ln K, the model's
  documented law, with the actuators' 3°/s travel and 0.5° seal), an entrance loss of 0.5 where
  the water leaves a tank and an exit loss of 1.0 where it enters the sea. The pump delivers
  along its curve H = 18 − 6 (Q/Q_r)², but never more than its run-out Q_max = 1.2 Q_r =
  0.8 m³/s (docs/physics.md §6: the curve continues vertically there; the engine's smoothing
  band, 0.1 % of Q_max, is left out). Heads in the earth frame: a tank's is its level − T, the
  outlet's 0 (submerged). The
  five main-junction heads of each group solve continuity (scipy.optimize.root); each branch's
  flow is the inverse of its loss law and the pump line's flow the root of its head balance.
  The first 3.5 s, until the valve discs are 10° open, are left out (their trickle is ~0.1 m³).
- **Hydrostatics**: the U-dock upright at the draught T where its displacement ρ V(T) (a
  150 × 40 m box pontoon of 4.5 m and two 4 m wing walls) carries the 8,000 t lightship and the
  ballast, ρ Σ V_i; a tank's level is its bottom + V/(μ A); it stops giving water at
  1e-3 of its capacity (the engine's "empty" event), its valve then closed.
- **Symmetry**: FD150's half-turn symmetry maps group FS onto AP and FP onto AS (docs/
  validation.md, "pump-failure study"); the hand model integrates AP and AS and doubles them
  (the engine's run stays level to 1e-6°, and its FP/FS flows equal AS/AP: checked).

What the reference leaves out, and what each costs (the tolerance is 1 %): the mooring lines'
vertical pull (the engine run without mooring ends 5.6 s, 0.09 %, earlier: printed, and held
to the reference within 0.1 %), the dock's heave dynamics (a quasi-static lag of ~2 mm of
draught, < 1 s), the closed
valves' leaks (1e-6 m²/s × ≤ 13 m, 1e-5 of the flow), the regularisations of Q|Q|
((v_ε/v)²/2 < 1e-4) and the tanks' free-surface shift (none: the dock stays level).

Checks: the de-ballasting time (the stop event) against the reference, within 1 %; the same for
the old physics (no entrance or exit losses, no run-out: the dock file's K = 0 and a far run-out)
against the reference with those terms removed; no pump cavitates in the run (the reference has
no NPSH term), and the pumps run out (their flag) where the reference's flow exceeds Q_max.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, root

import floatdock as fd
from floatdock.io.network import CheckValve, Pipe, Pump, Valve

SCENARIO = Path(__file__).resolve().parents[2] / "data" / "scenarios" / "deballasting.toml"
NU = 1.19e-6  # m²/s, sea water at 15 °C (the engine's default, ITTC 7.5-02-01-03)
RUNOUT_RATIO = 1.2  # the default run-out flow / rated flow (docs/models.md)
CUTOFF = 1e-3  # a tank is empty at this fraction of its capacity (the engine's default)
SEAL = 0.5  # deg: the valve disc passes nothing below it (the engine's default)
BAND = 1.0  # deg: the actuator slows within this band of its command


def colebrook(reynolds: float, relative_roughness: float) -> float:
    """Darcy f: 1/√f = −2 log10(ε/(3.7 D) + 2.51/(Re √f)) by fixed point on 1/√f."""
    x = 8.0
    for _ in range(60):
        x_new = -2.0 * math.log10(relative_roughness / 3.7 + 2.51 * x / reynolds)
        if abs(x_new - x) < 1e-14 * x:
            break
        x = x_new
    return 1.0 / (x_new * x_new)


def darcy(reynolds: float, relative_roughness: float) -> float:
    """Darcy f: 64/Re below Re 2000, Colebrook–White above 4000, linear in between.

    (The engine's C¹ cubic differs there; only the first seconds' trickles and the root
    finder's trials see it.)
    """
    if reynolds <= 2000.0:
        return 64.0 / max(reynolds, 1e-12)
    if reynolds >= 4000.0:
        return colebrook(reynolds, relative_roughness)
    w = (reynolds - 2000.0) / 2000.0
    return (1.0 - w) * 64.0 / 2000.0 + w * colebrook(4000.0, relative_roughness)


@dataclasses.dataclass(frozen=True)
class Line:
    """A series of fittings, valves and pipes of one bore: loss Σ(K + f L/D) V²/(2g)."""

    diameter: float
    k: float  # fittings, valves, entrance, exit
    pipes: tuple[tuple[float, float], ...]  # (length, roughness)

    @property
    def area(self) -> float:
        """Bore area, m²."""
        return math.pi * self.diameter**2 / 4.0

    def loss(self, q: float, g: float, k_extra: float = 0.0) -> float:
        """Head loss (m) at flow q ≥ 0."""
        v = q / self.area
        if v <= 0.0:
            return 0.0
        re = v * self.diameter / NU
        friction = sum(
            darcy(re, e / self.diameter) * length / self.diameter for length, e in self.pipes
        )
        return (self.k + k_extra + friction) * v * v / (2.0 * g)

    def flow(self, head: float, g: float, k_extra: float = 0.0) -> float:
        """Flow (m³/s) under a head drop ≥ 0: V = √(2gΔh/(K + Σ f L/D)) by fixed point."""
        if head <= 0.0:
            return 0.0
        v = 2.0
        for _ in range(200):
            re = v * self.diameter / NU
            friction = sum(
                darcy(re, e / self.diameter) * length / self.diameter for length, e in self.pipes
            )
            v_new = math.sqrt(2.0 * g * head / (self.k + k_extra + friction))
            if abs(v_new - v) < 1e-13 * v_new:
                break
            v = v_new if re > 4000.0 else 0.5 * (v + v_new)  # damped where f ∝ 1/V
        return v_new * self.area


def valve_k(model, disc: float) -> float:
    """K at a disc opening (deg): ln K linear between the table's openings; κ ∝ θ⁴ below."""
    opening, k = np.asarray(model.opening), np.asarray(model.loss_coefficient)
    if disc <= 0.0:
        return math.inf
    if disc < opening[0]:
        return k[0] / (disc / opening[0]) ** 4
    return float(math.exp(np.interp(disc, opening, np.log(k))))


def actuator(t: float, rate: float) -> float:
    """Valve angle (deg) at time t after a 0 → 90° command: full speed, then slowing in BAND."""
    ramp = (90.0 - BAND) / rate
    if t <= ramp:
        return rate * t
    return 90.0 - BAND * math.exp(-(t - ramp) * rate / BAND)


@dataclasses.dataclass
class Group:
    """One pump group's drainage network by hand."""

    tanks: list  # floatdock.io.tanks.Tank
    branch: list[Line]  # per tank: entrance + valve (open K) + branch pipe
    junction: list[int]  # per tank: index of its main junction
    mains: list[tuple[int, int, Line]]  # (from junction, to junction, pipe)
    suction: int  # index of the pump tee
    discharge: Line  # non-return valve + discharge pipe + exit
    valve_model: object
    open_k: float  # the valve's K at 90°


def build_group(dock, group, entrance: float, exit_: float) -> Group:
    net = dock.network
    links = {link.name: link for link in net.links}
    by_to = {link.to_node: link for link in net.links}
    roughness = {link.name: link.roughness for link in net.links if isinstance(link, Pipe)}
    pump = links[group.pump]
    assert isinstance(pump, Pump)
    # The main: the junctions of the group's pipes of DN500 not leading to a tank.
    mains_links = [
        link
        for link in net.links
        if isinstance(link, Pipe) and link.name.startswith(f"{group.name}.main")
    ]
    names = sorted({n for link in mains_links for n in (link.from_node, link.to_node)})
    index = {n: i for i, n in enumerate(names)}
    mains = [
        (
            index[link.from_node],
            index[link.to_node],
            Line(link.diameter, link.loss_coefficient, ((link.length, link.roughness),)),
        )
        for link in mains_links
    ]
    tanks, branch, junction = [], [], []
    valve_model = None
    for tank_name in group.tanks:
        valve = by_to[tank_name]
        assert isinstance(valve, Valve)
        pipe = by_to[valve.from_node]
        assert isinstance(pipe, Pipe) and pipe.diameter == valve.diameter
        valve_model = net.valve_models[valve.model]
        tanks.append(dock.tank(tank_name))
        branch.append(
            Line(
                valve.diameter,
                entrance + pipe.loss_coefficient,
                ((pipe.length, roughness[pipe.name]),),
            )
        )
        junction.append(index[pipe.from_node])
    nrv = next(
        link
        for link in net.links
        if isinstance(link, CheckValve) and link.from_node == pump.to_node
    )
    out = next(
        link for link in net.links if isinstance(link, Pipe) and link.from_node == nrv.to_node
    )
    assert nrv.diameter == out.diameter
    discharge = Line(
        out.diameter,
        nrv.loss_coefficient + out.loss_coefficient + exit_,
        ((out.length, out.roughness),),
    )
    open_k = valve_k(valve_model, 90.0)
    return Group(
        tanks, branch, junction, mains, index[pump.from_node], discharge, valve_model, open_k
    )


@dataclasses.dataclass(frozen=True)
class PumpCurve:
    """H = H₀ − (H₀ − H_r)(Q/Q_r)², m; the run-out flow Q_max, m³/s."""

    shutoff: float
    rated_flow: float
    rated_head: float
    max_flow: float  # math.inf: no run-out limit

    def head(self, q: float) -> float:
        """The curve's head at flow q ≥ 0, m."""
        return self.shutoff - (self.shutoff - self.rated_head) * (q / self.rated_flow) ** 2


class HandModel:
    """Tank volumes of groups AP and AS → dV/dt, the draught, the pumps' flows."""

    def __init__(self, scenario, *, entrance: float, exit_: float, runout: bool) -> None:
        dock = scenario.dock
        self.g, self.rho = scenario.g, scenario.rho
        groups = {group.name: group for group in dock.pump_groups}
        self.groups = [build_group(dock, groups[n], entrance, exit_) for n in ("AP", "AS")]
        model = next(iter(dock.network.pump_models.values()))
        self.pump = PumpCurve(
            model.shutoff_head,
            model.rated_flow,
            model.rated_head,
            RUNOUT_RATIO * model.rated_flow if runout else math.inf,
        )
        self.rate = self.groups[0].valve_model.rate
        hull = dock.hull_spec
        self.length, self.breadth = hull.length, hull.breadth
        self.pontoon, self.wall = hull.pontoon_depth, hull.wall_width
        self.light = dock.lightship.total_mass
        self.tanks = [t for group in self.groups for t in group.tanks]
        self.guess = [None, None]
        self.limited = [False, False]
        self.last_flow = [0.0, 0.0]

    def displacement_volume(self, draft: float) -> float:
        """Displaced volume of the upright U-dock at draught T, m³."""
        lb = self.length * self.breadth
        if draft <= self.pontoon:
            return lb * draft
        return lb * self.pontoon + 2.0 * self.length * self.wall * (draft - self.pontoon)

    def draft(self, ballast: float) -> float:
        """T of the upright dock carrying the lightship and `ballast` m³ (both halves)."""
        target = self.light / self.rho + ballast
        return brentq(lambda t: self.displacement_volume(t) - target, 0.0, 16.0, xtol=1e-13)

    @staticmethod
    def level(tank, volume: float) -> float:
        """A box tank's level (body z, m) holding `volume` m³."""
        area = (tank.x[1] - tank.x[0]) * (tank.y[1] - tank.y[0])
        return tank.z[0] + volume / (tank.permeability * area)

    def initial_volumes(self, draft: float) -> np.ndarray:
        """Every tank filled to one level that floats the dock at `draft` (both halves)."""
        ballast = self.displacement_volume(draft) - self.light / self.rho

        def fill(z: float) -> list[float]:
            return [
                t.capacity * min(max((z - t.z[0]) / (t.z[1] - t.z[0]), 0.0), 1.0)
                for t in self.tanks
            ]

        z = brentq(lambda z: 2.0 * sum(fill(z)) - ballast, 0.0, 10.5, xtol=1e-13)
        return np.array(fill(z))

    def group_flows(
        self, k: int, volumes: np.ndarray, draft: float, t: float, empty: np.ndarray
    ) -> tuple[np.ndarray, float]:
        """Per tank outflow (m³/s) and the pump's flow of group k."""
        group = self.groups[k]
        theta = actuator(t, self.rate)
        disc = max(theta - SEAL, 0.0) * 90.0 / (90.0 - SEAL)
        k_valve = valve_k(group.valve_model, disc) if disc > 0.0 else math.inf
        heads = [self.level(tank, v) - draft for tank, v in zip(group.tanks, volumes, strict=True)]
        nj = 1 + max(max(a, b) for a, b, _ in group.mains)
        g = self.g

        def curve_flow(h_s: float) -> float:
            # The pump line's head balance H(Q) − loss(Q) + h_s = h_outlet (0), continued to
            # Q < 0 as the engine's curve is (a₂ Q|Q|), so that it stays smooth for the root
            # finder; the solutions have Q > 0 (the tanks drain), the non-return valve open.
            def balance(q: float) -> float:
                if q >= 0.0:
                    return self.pump.head(q) - group.discharge.loss(q, g) + h_s
                return (
                    self.pump.head(-q)
                    + 2.0 * (self.pump.shutoff - self.pump.head(-q))
                    + group.discharge.loss(-q, g)
                    + h_s
                )

            low, high = -3.0, 3.0  # bracketed however far the root finder's trial heads go
            while balance(high) > 0.0:
                high *= 2.0
            while balance(low) < 0.0:
                low *= 2.0
            return brentq(balance, low, high, xtol=1e-14)

        def outflows(h: np.ndarray) -> np.ndarray:
            q = np.zeros(len(heads))
            if math.isinf(k_valve):
                return q
            for i, (line, j) in enumerate(zip(group.branch, group.junction, strict=True)):
                if not empty[i] and heads[i] > h[j]:
                    q[i] = line.flow(heads[i] - h[j], g, k_valve)
            return q

        def residual(h: np.ndarray, pump: float | None) -> np.ndarray:
            """Continuity at the main's junctions; the pump on its curve, or at `pump` m³/s."""
            net = np.zeros(nj)
            for i, q in enumerate(outflows(h)):
                net[group.junction[i]] += q
            for a, b, line in group.mains:
                dh = h[a] - h[b]
                q = math.copysign(line.flow(abs(dh), g), dh)
                net[a] -= q
                net[b] += q
            net[group.suction] -= curve_flow(h[group.suction]) if pump is None else pump
            return net * 100.0

        def solve(pump: float | None) -> np.ndarray | None:
            # From the last solution, else (or if that fails) from every junction 0.5 m below
            # the lowest tank: all branches then flow.
            fresh = np.full(nj, min(heads) - 0.5)
            last = self.guess[k]
            for guess in (fresh,) if last is None or np.max(last) >= min(heads) else (last, fresh):
                solution = root(
                    residual, guess, args=(pump,), method="hybr", options={"xtol": 1e-13}
                )
                if np.max(np.abs(residual(solution.x, pump))) <= 1e-7:  # 1e-9 m³/s
                    return solution.x
            return None

        # Either the pump on its curve with a flow up to the run-out, or held at the run-out
        # with the curve's flow at that suction head above it (the limit binds): the case that
        # held at the last solve is tried first.
        cases = [None, self.pump.max_flow]
        if self.limited[k]:
            cases.reverse()
        for pump in cases:
            h = solve(pump)
            if h is None:
                continue
            curve = curve_flow(h[group.suction])
            if (pump is None and curve <= self.pump.max_flow) or (
                pump is not None and curve >= pump
            ):
                self.guess[k], self.limited[k] = h, pump is not None
                return outflows(h), curve if pump is None else pump
        raise RuntimeError(f"hand network of group {k} at t = {t} s: no consistent solution")

    def rates(self, t: float, volumes: np.ndarray, empty: np.ndarray) -> np.ndarray:
        """dV/dt of the tanks of groups AP and AS (m³/s); the pumps' flows in last_flow."""
        draft = self.draft(2.0 * float(np.sum(volumes)))
        out = np.zeros_like(volumes)
        start = 0
        for k, group in enumerate(self.groups):
            n = len(group.tanks)
            q, pump = self.group_flows(
                k, volumes[start : start + n], draft, t, empty[start : start + n]
            )
            out[start : start + n] = -q
            self.last_flow[k] = pump
            start += n
        return out

    def run(self, draft0: float, stop: float, t_end: float) -> dict:
        """Integrate to the stop draught: the time, and the pump flows along the way."""
        volumes = self.initial_volumes(draft0)
        capacity = np.array([t.capacity for t in self.tanks])
        empty = np.zeros(len(volumes), dtype=bool)
        # From the time the discs are 10° open: before it the trickle through the cracking
        # valves (κ ∝ θ⁴: at most 0.06 m³/s per group at 10°, ~0.1 m³ in all) is left out.
        t0 = (SEAL + 10.0 * (90.0 - SEAL) / 90.0) / self.rate
        times, flows, ballast = [], [], []
        while True:

            def stop_event(_t, v):
                return self.draft(2.0 * float(np.sum(v))) - stop

            stop_event.terminal = True
            events = [stop_event]
            for i in np.flatnonzero(~empty):

                def empties(_t, v, i=i):
                    return v[i] - CUTOFF * capacity[i]

                empties.terminal = True
                empties.direction = -1
                events.append(empties)

            def rhs(t, v, empty=empty):
                return self.rates(t, v, empty)

            result = solve_ivp(
                rhs,
                (t0, t_end),
                volumes,
                method="RK45",
                rtol=1e-7,
                atol=1e-6,
                events=events,
                dense_output=False,
                max_step=60.0,
            )
            times += list(result.t)
            for t, v in zip(result.t, result.y.T, strict=True):
                self.rates(t, v, empty)
                flows.append(tuple(self.last_flow))
                ballast.append(2.0 * float(np.sum(v)))
            if result.status != 1:
                raise RuntimeError("hand model: the stop draught was not reached")
            if result.t_events[0].size:
                return {
                    "time": float(result.t_events[0][0]),
                    "t": np.array(times),
                    "pump_flow": np.array(flows),
                    "ballast": np.array(ballast),
                }
            t0, volumes = float(result.t[-1]), result.y[:, -1].copy()
            # Every tank at its cut-off now (mirror-image tanks empty together) stops giving.
            empty |= volumes <= CUTOFF * capacity * (1.0 + 1e-9)


def old_physics(scenario: fd.Scenario) -> fd.Scenario:
    """The scenario with the dock file's entrance/exit losses 0, no run-out, no NPSH check."""
    network = scenario.dock.network
    nodes = tuple(
        dataclasses.replace(n, entrance_loss_coefficient=0.0, exit_loss_coefficient=0.0)
        for n in network.nodes
    )
    pumps = {
        name: dataclasses.replace(m, max_flow=100.0 * m.rated_flow, npsh_required=0.0)
        for name, m in network.pump_models.items()
    }
    network = dataclasses.replace(network, nodes=nodes, pump_models=pumps)
    dock = dataclasses.replace(scenario.dock, network=network)
    return dataclasses.replace(scenario, dock=dock)


@functools.cache
def engine_runs() -> dict:
    scenario = fd.load_scenario(SCENARIO)
    runs = {}
    for name, sc in (
        ("new", scenario),
        ("old", old_physics(scenario)),
        ("new_unmoored", dataclasses.replace(scenario, mooring=False)),
    ):
        ds = fd.simulate(sc, progress=False)
        assert ds.attrs["status"] == "completed", ds.attrs["message"]
        runs[name] = ds
    return runs


@functools.cache
def hand_runs() -> dict:
    scenario = fd.load_scenario(SCENARIO)
    draft0 = float(scenario.initial.draft)
    stop = 2.7
    runs = {}
    for name, entrance, exit_, runout in (("new", 0.5, 1.0, True), ("old", 0.0, 0.0, False)):
        model = HandModel(scenario, entrance=entrance, exit_=exit_, runout=runout)
        runs[name] = model.run(draft0, stop, scenario.max_duration)
    return runs


def test_the_shipped_file_has_the_documented_defaults() -> None:
    """The reference's inputs are the dock file's (and the defaults the docs state)."""
    network = fd.load_scenario(SCENARIO).dock.network
    for node in network.nodes:
        if node.type != "junction":
            assert (node.entrance_loss_coefficient, node.exit_loss_coefficient) == (0.5, 1.0)
    for model in network.pump_models.values():
        assert model.max_flow == pytest.approx(RUNOUT_RATIO * model.rated_flow, rel=1e-15)


@pytest.mark.slow
def test_deballasting_time_against_the_hand_network_calculation() -> None:
    """Stop time (draft_mid = 2.7 m) of the engine vs the hand model: within 1 %."""
    engine, hand = engine_runs(), hand_runs()
    for name in ("new", "old"):
        t_engine = float(engine[name]["time"].values[-1])
        t_hand = hand[name]["time"]
        print(
            f"[ measured ] de-ballasting time ({name} physics): engine {t_engine:.1f} s, "
            f"hand {t_hand:.1f} s ({(t_engine / t_hand - 1.0) * 100:+.3f} %)"
        )
        assert t_engine == pytest.approx(t_hand, rel=1e-2)
    # Without the mooring lines' pull (which the hand model leaves out) the remaining terms
    # it leaves out are below 1e-4 (the module docstring): 0.1 %.
    t_unmoored = float(engine["new_unmoored"]["time"].values[-1])
    print(
        f"[ measured ] without mooring: engine {t_unmoored:.1f} s "
        f"({(t_unmoored / hand['new']['time'] - 1.0) * 100:+.3f} % from the hand model)"
    )
    assert t_unmoored == pytest.approx(hand["new"]["time"], rel=1e-3)
    before, after = (float(engine[n]["time"].values[-1]) for n in ("old", "new"))
    print(
        f"[ measured ] entrance/exit losses and run-out: {before:.0f} s → {after:.0f} s "
        f"({(after / before - 1.0) * 100:+.1f} %)"
    )
    assert after > before


@pytest.mark.slow
def test_pumps_run_out_and_do_not_cavitate() -> None:
    """The run-out holds the flow at Q_max; no pump cavitates; FP/FS mirror AS/AP.

    Where the run-out flag is set the flow is Q_max (within the engine's band, 0.1 % of
    Q_max), never above it; NPSH_a > NPSH_r throughout; FP/FS mirror AS/AP (the half-turn
    symmetry).
    """
    ds = engine_runs()["new"]
    flow = ds["pump_flow"].values
    runout = ds["pump_runout"].values.astype(bool)
    q_max = RUNOUT_RATIO * 2400.0 / 3600.0
    assert runout.any(axis=0).all()
    assert flow.max() <= q_max * (1.0 + 1e-9)
    np.testing.assert_allclose(flow[runout], q_max, rtol=1e-3)
    assert not ds["pump_cavitating"].values.astype(bool).any()
    margin = ds["pump_npsh_available"].values - ds["pump_npsh_required"].values
    print(
        f"[ measured ] smallest NPSH margin {margin.min():.2f} m; largest pump flow "
        f"{flow.max():.4f} m³/s (run-out {q_max:.4f}); run-out active "
        f"{runout[:, 0].mean() * 100:.0f} % of the outputs"
    )
    assert margin.min() > 0.0
    names = list(ds["pump"].values)
    for a, b in (("AP.pump", "FS.pump"), ("AS.pump", "FP.pump")):
        np.testing.assert_allclose(
            flow[:, names.index(a)], flow[:, names.index(b)], rtol=1e-5, atol=1e-6
        )
    hand = hand_runs()["new"]
    hand_max = float(np.max(hand["pump_flow"]))
    print(f"[ measured ] largest pump flow: engine {flow.max():.4f}, hand {hand_max:.4f} m³/s")
    assert flow.max() == pytest.approx(hand_max, rel=2e-3)
