"""Import of EPANET ``.inp`` networks in SI units (EPANET 2.2 Users Manual, Appendix C).

Users bring networks drawn elsewhere; floatdock solves them with its own pipe-network model. The
subset that maps onto that model is read: [JUNCTIONS] (zero demand), [RESERVOIRS] and [TANKS]
(boundary heads: a reservoir's head, a tank's elevation + initial level), [PIPES] (open),
[PUMPS] (HEAD curves, SPEED), [VALVES] (TCV: a throttle of loss coefficient = setting), [CURVES],
[STATUS] (OPEN only) and [OPTIONS] (UNITS in LPS, LPM, MLD, CMH or CMD; HEADLOSS D-W;
VISCOSITY). Anything else that changes the hydraulics (demands, emitters, PRV/PSV/FCV/PBV/GPV
valves, closed links, check-valve pipes, power pumps, curves of more than three points,
Hazen–Williams or Chezy–Manning head loss, US units) is an error naming the file, section,
line and field, rather than a silently different network. Layout sections ([COORDINATES],
[VERTICES], [LABELS], [BACKDROP], [TAGS], [REPORT], [TIMES], [QUALITY]…) are ignored.

The network is built with EPANET's constants (g = 32.2 ft/s², ν = 1.1e-5 ft²/s × VISCOSITY,
its minor-loss factor 0.02517) and the Swamee–Jain friction factor that EPANET's D-W uses, so
that floatdock solves the network EPANET solves; pass ``friction_law="colebrook_white"`` for the
implicit formula. A HEAD curve of one point (q, h) is EPANET's H = 4/3 h − (h/3)(Q/q)²; of three
points, the quadratic through them (EPANET fits A − B Q^C, the same curve when C = 2).

EPANET has neither entrance/exit losses at reservoirs and tanks nor a pump run-out limit or an
NPSH check, so the network read has none either: its boundary nodes' entrance and exit loss
coefficients are 0, its pumps' run-out flow is where the curve's head falls to zero (EPANET
extrapolates its curves that far) and their NPSH required 0 (not checked).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from floatdock import _core
from floatdock.errors import EpanetInpError, InputError

FLOW_UNITS = {  # to m³/s
    "LPS": 1e-3,
    "LPM": 1e-3 / 60.0,
    "MLD": 1e3 / 86400.0,
    "CMH": 1.0 / 3600.0,
    "CMD": 1.0 / 86400.0,
}
G_EPANET = 32.2 * 0.3048  # m/s²
NU_WATER_EPANET = 1.1e-5 * 0.3048**2  # m²/s at VISCOSITY 1
MINOR_FACTOR = 0.02517 / (8.0 / (32.2 * math.pi**2))  # EPANET's rounded K conversion
_IGNORED = {
    "TITLE", "COORDINATES", "VERTICES", "LABELS", "BACKDROP", "TAGS", "REPORT", "TIMES",
    "QUALITY", "REACTIONS", "SOURCES", "MIXING", "ENERGY", "PATTERNS", "CONTROLS", "RULES", "END",
}
_READ = {"JUNCTIONS", "RESERVOIRS", "TANKS", "PIPES", "PUMPS", "VALVES", "CURVES", "STATUS",
         "OPTIONS", "DEMANDS", "EMITTERS"}


@dataclass
class EpanetNetwork:
    """A network read from an ``.inp`` file, with the inputs EPANET would solve it for."""

    network: _core.PipeNetwork
    boundary_heads: dict[str, float] = field(default_factory=dict)  # m
    pump_speeds: dict[str, float] = field(default_factory=dict)
    valve_openings: dict[str, float] = field(default_factory=dict)  # deg

    def inputs(self) -> _core.NetworkInputs:
        """NetworkInputs with the file's heads, pump speeds and (fully open) valves."""
        net = self.network
        inputs = _core.NetworkInputs(net)
        inputs.boundary_head = np.array([self.boundary_heads[n] for n in net.boundary_names])
        inputs.pump_speed = np.array([self.pump_speeds[n] for n in net.pump_names])
        inputs.valve_opening = np.array([self.valve_openings[n] for n in net.valve_names])
        return inputs


@dataclass
class _Line:
    number: int
    fields: list[str]


def _sections(path: Path) -> dict[str, list[_Line]]:
    sections: dict[str, list[_Line]] = {}
    current: str | None = None
    for number, raw in enumerate(path.read_text(errors="replace").splitlines(), start=1):
        text = raw.split(";", 1)[0].strip()
        if not text:
            continue
        if text.startswith("["):
            current = text.strip("[]").strip().upper()
            if current not in _IGNORED | _READ:
                raise EpanetInpError(f"{path}: line {number}: unknown section [{current}]")
            sections.setdefault(current, [])
            continue
        if current is None:
            raise EpanetInpError(f"{path}: line {number}: data before the first [SECTION]")
        sections[current].append(_Line(number, text.split()))
    return sections


class _Reader:
    def __init__(self, path: Path) -> None:
        self.path = path
        self.sections = _sections(path)

    def fail(self, section: str, line: _Line, what: str) -> EpanetInpError:
        return EpanetInpError(f"{self.path}: [{section}] line {line.number}: {what}")

    def number(self, section: str, line: _Line, index: int, name: str) -> float:
        if index >= len(line.fields):
            raise self.fail(section, line, f"missing field {name}")
        try:
            value = float(line.fields[index])
        except ValueError:
            raise self.fail(
                section, line, f"{name} = {line.fields[index]!r} is not a number"
            ) from None
        if not math.isfinite(value):
            raise self.fail(section, line, f"{name} = {value} is not finite")
        return value

    def lines(self, section: str) -> list[_Line]:
        return self.sections.get(section, [])


def read_epanet_inp(
    path: str | Path, *, friction_law: str = "swamee_jain"
) -> EpanetNetwork:
    """Read an EPANET ``.inp`` file in SI units into a floatdock pipe network (see module doc).

    Raises ``EpanetInpError`` (a ``ValueError``) naming the file, section, line and field for
    anything outside the supported subset, and ``FileNotFoundError`` for a missing file.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such EPANET input file")
    r = _Reader(path)
    options = {line.fields[0].upper(): line for line in r.lines("OPTIONS")}
    units_line = options.get("UNITS")
    units = units_line.fields[1].upper() if units_line and len(units_line.fields) > 1 else "GPM"
    if units not in FLOW_UNITS:
        raise EpanetInpError(
            f"{path}: [OPTIONS] UNITS {units}: expected SI flow units "
            f"({', '.join(FLOW_UNITS)}); US units are not supported"
        )
    q_unit = FLOW_UNITS[units]
    headloss = options.get("HEADLOSS")
    kind = headloss.fields[1].upper() if headloss and len(headloss.fields) > 1 else "H-W"
    if kind != "D-W":
        raise EpanetInpError(
            f"{path}: [OPTIONS] HEADLOSS {kind}: expected D-W (Darcy-Weisbach); floatdock's "
            "pipes are Darcy-Weisbach"
        )
    viscosity = 1.0
    if "VISCOSITY" in options:
        viscosity = r.number("OPTIONS", options["VISCOSITY"], 1, "VISCOSITY")
    for section in ("DEMANDS", "EMITTERS"):
        for line in r.lines(section):
            if len(line.fields) > 1 and r.number(section, line, 1, "value") != 0.0:
                raise r.fail(section, line, "non-zero demands/emitters are not supported")

    nodes: list[_core.NodeSpec] = []
    heads: dict[str, float] = {}
    for line in r.lines("JUNCTIONS"):
        if len(line.fields) > 2 and r.number("JUNCTIONS", line, 2, "Demand") != 0.0:
            raise r.fail("JUNCTIONS", line, "a non-zero demand is not supported")
        nodes.append(_core.NodeSpec(line.fields[0], _core.NodeKind.junction))
    for line in r.lines("RESERVOIRS"):
        if len(line.fields) > 2:
            raise r.fail("RESERVOIRS", line, "head patterns are not supported")
        nodes.append(_core.NodeSpec(line.fields[0], _core.NodeKind.sea_chest, 0.0, 0.0))
        heads[line.fields[0]] = r.number("RESERVOIRS", line, 1, "Head")
    for line in r.lines("TANKS"):
        nodes.append(_core.NodeSpec(line.fields[0], _core.NodeKind.tank, 0.0, 0.0))
        heads[line.fields[0]] = r.number("TANKS", line, 1, "Elevation") + r.number(
            "TANKS", line, 2, "InitLevel"
        )

    curves: dict[str, list[tuple[float, float]]] = {}
    for line in r.lines("CURVES"):
        curves.setdefault(line.fields[0], []).append(
            (r.number("CURVES", line, 1, "X") * q_unit, r.number("CURVES", line, 2, "Y"))
        )
    for line in r.lines("STATUS"):
        if len(line.fields) < 2 or line.fields[1].upper() != "OPEN":
            raise r.fail("STATUS", line, "only OPEN is supported (closed or set links are not)")

    links: list[_core.LinkSpec] = []
    speeds: dict[str, float] = {}
    openings: dict[str, float] = {}
    for line in r.lines("PIPES"):
        s = _core.LinkSpec()
        s.name, s.kind = line.fields[0], _core.LinkKind.pipe
        if len(line.fields) < 6:
            raise r.fail("PIPES", line, "expected ID Node1 Node2 Length Diameter Roughness")
        s.from_node, s.to_node = line.fields[1], line.fields[2]
        s.length = r.number("PIPES", line, 3, "Length")
        s.diameter = r.number("PIPES", line, 4, "Diameter") / 1000.0  # mm
        s.roughness = r.number("PIPES", line, 5, "Roughness") / 1000.0  # mm (D-W, SI)
        if len(line.fields) > 6:
            s.loss_coefficient = r.number("PIPES", line, 6, "MinorLoss") * MINOR_FACTOR
        if len(line.fields) > 7 and line.fields[7].upper() != "OPEN":
            raise r.fail("PIPES", line, f"Status {line.fields[7]}: only OPEN pipes are supported")
        links.append(s)
    for line in r.lines("PUMPS"):
        s = _core.LinkSpec()
        s.name, s.kind = line.fields[0], _core.LinkKind.pump
        s.from_node, s.to_node = line.fields[1], line.fields[2]
        words = [w.upper() for w in line.fields[3:]]
        values = line.fields[3:]
        if "HEAD" not in words:
            raise r.fail("PUMPS", line, "only HEAD-curve pumps are supported (not POWER)")
        curve_id = values[words.index("HEAD") + 1]
        if curve_id not in curves:
            raise r.fail("PUMPS", line, f"HEAD curve '{curve_id}' is not in [CURVES]")
        h0, a1, a2, rated = _pump_curve(curves[curve_id], r, line)
        s.shutoff_head, s.head_linear, s.head_quadratic, s.rated_flow = h0, a1, a2, rated
        # No run-out limit (EPANET has none): the curve holds up to its zero-head flow (a curve
        # that does not fall is the engine's error).
        if a2 < 0.0 and h0 > 0.0:
            zero_head = (-a1 - math.sqrt(a1 * a1 - 4.0 * a2 * h0)) / (2.0 * a2)
            s.max_flow = max(zero_head, 1.001 * rated)
        s.npsh_required = 0.0
        speeds[s.name] = 1.0
        if "SPEED" in words:
            speeds[s.name] = r.number("PUMPS", line, 3 + words.index("SPEED") + 1, "SPEED")
        links.append(s)
    for line in r.lines("VALVES"):
        if len(line.fields) < 6:
            raise r.fail("VALVES", line, "expected ID Node1 Node2 Diameter Type Setting")
        if line.fields[4].upper() != "TCV":
            raise r.fail("VALVES", line, f"Type {line.fields[4]}: only TCV valves are supported")
        s = _core.LinkSpec()
        s.name, s.kind = line.fields[0], _core.LinkKind.valve
        s.from_node, s.to_node = line.fields[1], line.fields[2]
        s.diameter = r.number("VALVES", line, 3, "Diameter") / 1000.0
        k = r.number("VALVES", line, 5, "Setting")
        if not k > 0.0:
            raise r.fail("VALVES", line, f"Setting {k}: a TCV's loss coefficient must be > 0")
        # A throttle of constant K: a two-row table, used fully open.
        s.valve_opening = np.array([20.0, 90.0])  # degrees at this boundary
        s.valve_loss_coefficient = [k * MINOR_FACTOR, k * MINOR_FACTOR]
        openings[s.name] = 90.0
        links.append(s)

    spec = _core.NetworkSpec()
    net_options = _core.NetworkOptions()
    laws = {"swamee_jain": _core.FrictionLaw.swamee_jain,
            "colebrook_white": _core.FrictionLaw.colebrook_white}
    if friction_law not in laws:
        raise InputError(f"friction_law: {friction_law!r}; expected one of {sorted(laws)}")
    net_options.friction_law = laws[friction_law]
    net_options.g = G_EPANET
    net_options.kinematic_viscosity = NU_WATER_EPANET * viscosity
    spec.options = net_options
    spec.nodes, spec.links = nodes, links
    network = _core.build_pipe_network(spec)
    return EpanetNetwork(network, heads, speeds, openings)


def _pump_curve(
    points: list[tuple[float, float]], r: _Reader, line: _Line
) -> tuple[float, float, float, float]:
    """(H0, a1, a2, rated flow) of a HEAD curve given as (Q m³/s, H m) points."""
    if len(points) == 1:
        q, h = points[0]
        return 4.0 * h / 3.0, 0.0, -h / (3.0 * q * q), q
    if len(points) == 3:
        flows = np.array([p[0] for p in points])
        heads = np.array([p[1] for p in points])
        a2, a1, h0 = np.polyfit(flows, heads, 2)
        return float(h0), float(a1), float(a2), float(flows[1])
    raise r.fail("PUMPS", line, f"a HEAD curve of {len(points)} points; expected 1 or 3")
