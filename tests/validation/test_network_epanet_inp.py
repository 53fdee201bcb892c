"""EPANET ``.inp`` import: a network written by WNTR, read by floatdock, solved by both.

Reference: EPANET 2.2 through WNTR's ``EpanetSimulator`` on the very file floatdock reads
(written by ``wntr.network.write_inpfile`` in LPS). floatdock reads it with EPANET's constants
and the Swamee–Jain friction factor of EPANET's D-W, so the two solve the same equations:
flows within 1e-5 relative and heads within 1e-5 m (EPANET's accuracy set to 1e-8 and its
single-precision results file, as in test_network_wntr.py). Bad files give errors naming the
file, section and line.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import wntr

from floatdock import _core
from floatdock.epanet_inp import EpanetInpError, read_epanet_inp

Q_RATED = 0.25  # m³/s


def _network() -> object:
    wn = wntr.network.WaterNetworkModel()
    wn.options.hydraulic.headloss = "D-W"
    wn.options.hydraulic.accuracy = 1e-8
    wn.options.hydraulic.trials = 500
    wn.options.time.duration = 0
    wn.add_reservoir("sea", base_head=0.0)
    wn.add_reservoir("tankA", base_head=-3.0)
    wn.add_reservoir("tankB", base_head=-1.5)
    for name in ("a", "b", "suction", "out"):
        wn.add_junction(name, base_demand=0.0, elevation=-10.0)
    wn.add_pipe("pa", "tankA", "a", length=10.0, diameter=0.3, roughness=0.1, minor_loss=1.5)
    wn.add_pipe("pb", "tankB", "b", length=12.0, diameter=0.3, roughness=0.1, minor_loss=1.5)
    wn.add_valve("vb", "b", "suction", diameter=0.3, valve_type="TCV", initial_setting=3.91)
    wn.add_pipe("main", "a", "suction", length=18.75, diameter=0.5, roughness=0.1, minor_loss=0)
    wn.add_pipe("disch", "out", "sea", length=20.0, diameter=0.5, roughness=0.1, minor_loss=0)
    wn.add_curve("c", "HEAD", [(0.0, 18.0), (Q_RATED, 12.0), (math.sqrt(3) * Q_RATED, 0.0)])
    wn.add_pump("pump", "suction", "out", pump_type="HEAD", pump_parameter="c", speed=0.9)
    return wn


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict, dict]:
    tmp = tmp_path_factory.mktemp("inp")
    wn = _network()
    path = tmp / "net.inp"
    wntr.network.write_inpfile(wn, str(path), units="LPS")
    results = wntr.sim.EpanetSimulator(wn).run_sim(file_prefix=str(tmp / "epanet"))
    return (path, results.link["flowrate"].iloc[0].to_dict(),
            results.node["head"].iloc[0].to_dict())


def test_inp_network_matches_epanet(written: tuple[Path, dict, dict]) -> None:
    path, ref_flows, ref_heads = written
    net = read_epanet_inp(path)
    solution = _core.solve_steady(net.network, net.inputs())
    assert solution.report.converged, solution.report.message
    state = np.array(solution.state)
    flows = dict(zip(net.network.link_names, state[: net.network.link_count], strict=True))
    heads = dict(zip(net.network.node_names,
                     _core.node_heads(net.network, net.inputs(), state), strict=True))
    assert net.pump_speeds["pump"] == pytest.approx(0.9)
    for name, q in ref_flows.items():
        assert flows[name] == pytest.approx(q, rel=1e-5), name
    for name, h in ref_heads.items():
        assert heads[name] == pytest.approx(h, abs=1e-5), name


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        ((r"(?im)^\s*UNITS\s+\S+", "UNITS GPM"), "US units"),
        ((r"(?im)^\s*HEADLOSS\s+\S+", "HEADLOSS H-W"), "HEADLOSS H-W"),
        ((r"TCV", "PRV"), r"\[VALVES\] line \d+: Type PRV"),
        ((r"\[PIPES\]", "[PIPES]\nbad a b ten 300 0.1 0 Open"), r"Length = 'ten' is not a number"),
        ((r"\[JUNCTIONS\]", "[JUNCTIONS]\nx -10 5"), "non-zero demand"),
    ],
)
def test_unsupported_or_bad_files_name_the_line(
    written: tuple[Path, dict, dict], tmp_path: Path, edit: tuple[str, str], match: str
) -> None:
    text = written[0].read_text()
    pattern, new = edit
    bad = tmp_path / "bad.inp"
    edited = re.sub(pattern, new, text, count=1)
    assert edited != text
    bad.write_text(edited)
    with pytest.raises(EpanetInpError, match=match):
        read_epanet_inp(bad)
    assert issubclass(EpanetInpError, ValueError)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"nothing\.inp"):
        read_epanet_inp(tmp_path / "nothing.inp")
