"""Network topology errors are input errors at build time, not singular solves later."""

from __future__ import annotations

import pytest

from floatdock import _core


def _pipe(name: str, a: str, b: str) -> _core.LinkSpec:
    s = _core.LinkSpec()
    s.name, s.kind, s.from_node, s.to_node = name, _core.LinkKind.pipe, a, b
    s.diameter, s.length, s.roughness = 0.3, 10.0, 1e-4
    return s


def test_junctions_cut_off_from_every_boundary_node() -> None:
    spec = _core.NetworkSpec()
    spec.nodes = [
        _core.NodeSpec("T", _core.NodeKind.tank),
        _core.NodeSpec("S", _core.NodeKind.sea_chest),
        _core.NodeSpec("J1", _core.NodeKind.junction),
        _core.NodeSpec("J2", _core.NodeKind.junction),
    ]
    spec.links = [_pipe("p1", "T", "S"), _pipe("p2", "J1", "J2")]
    with pytest.raises(ValueError, match=r"junction 'J1', 'J2': no path to a tank"):
        _core.build_pipe_network(spec)


def test_friction_factor_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="reynolds"):
        _core.darcy_friction_factor(-5.0, 0.0)
    with pytest.raises(ValueError, match="relative_roughness"):
        _core.darcy_friction_factor(1e5, float("nan"))
    assert _core.darcy_friction_factor(1000.0, 0.0) == pytest.approx(0.064)  # laminar 64/Re
