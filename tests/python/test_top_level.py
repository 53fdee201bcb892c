"""The top-level namespace, the run status enum and the error hierarchy (python layers).

The top level holds the user-facing names (floatdock's docstring says which); the engine's
building blocks live in their subpackages and their old top-level names resolve there with a
DeprecationWarning. ``RunStatus`` is a ``str`` enum equal to its value; every bad-input error is
an ``InputError`` (a ``ValueError``).
"""

from __future__ import annotations

import dataclasses
import importlib
import warnings
from pathlib import Path

import pytest

import floatdock as fd
from floatdock.io.units import LENGTH, to_si

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"


def test_every_exported_name_resolves() -> None:
    for name in fd.__all__:
        assert getattr(fd, name) is not None, name
    for name in ("Hull", "hydrostatics", "equilibrium", "load_scenario", "simulate", "RunStatus"):
        assert name in fd.__all__


def test_building_blocks_left_the_top_level() -> None:
    moved = fd._MOVED  # name -> subpackage
    assert moved["coriolis_centripetal_matrix"] == "dynamics"
    public = {n for n in dir(fd) if not n.startswith("_")}
    for name, where in moved.items():
        assert name not in public and name not in fd.__all__, name
        module = importlib.import_module(f"floatdock.{where}")
        assert name in module.__all__, (where, name)
        with pytest.warns(DeprecationWarning, match=f"floatdock.{where}.{name}"):
            assert getattr(fd, name) is getattr(module, name)
    with pytest.raises(AttributeError, match="no attribute 'nonsense'"):
        fd.nonsense  # noqa: B018
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fd.dynamics.rigid_body_mass_matrix  # noqa: B018  (the new place: no warning)


def test_the_assembly_left_the_simulation_module() -> None:
    import floatdock.assembly
    import floatdock.simulation

    assert "assemble_dock" not in floatdock.simulation.__all__
    with pytest.warns(DeprecationWarning, match="floatdock.assembly.assemble_dock"):
        assert floatdock.simulation.assemble_dock is floatdock.assembly.assemble_dock
    assert floatdock.simulation.build_simulation is fd.build_simulation  # used there, no warning


def test_run_status_is_a_string_enum() -> None:
    status = fd.RunStatus("vessel_slid_off_blocks")
    assert status is fd.RunStatus.vessel_slid_off_blocks and status.terminal
    assert status == "vessel_slid_off_blocks" and "vessel_slid_off_blocks" == status
    assert str(status) == f"{status}" == "vessel_slid_off_blocks"
    assert {"capsized": 1}[fd.RunStatus.capsized] == 1
    assert not fd.RunStatus.completed.terminal
    with pytest.raises(ValueError):
        fd.RunStatus("sideways")


def test_a_run_returns_the_enum_and_the_dataset_keeps_the_string() -> None:
    scenario = fd.load_scenario(SCENARIOS / "deballasting.toml")
    phase = dataclasses.replace(scenario.phases[0], max_duration=30.0)
    scenario = dataclasses.replace(scenario, phases=(phase,))
    _, _, phases, status, _ = fd.run_scenario(scenario)
    assert status is fd.RunStatus.completed and status == "completed"
    assert phases[0].reason == "max_duration"
    ds = fd.simulate(scenario, progress=False)
    assert type(ds.attrs["status"]) is str and ds.attrs["status"] == "completed"


def test_one_error_hierarchy() -> None:
    for error in (fd.MeshError, fd.UnitError, fd.ModelError, fd.EpanetInpError):
        assert issubclass(error, fd.InputError), error
    assert issubclass(fd.InputError, ValueError)
    assert fd.errors.InputError is fd._core.InputError  # the engine's class, raised by C++ too
    with pytest.raises(fd.InputError, match="length"):
        to_si("150 t", LENGTH)  # a UnitError
    with pytest.raises(fd.InputError):
        fd.Hull.box(-1.0, 1.0, 1.0)  # the engine's own
    with pytest.raises(fd.InputError, match="sample_time"):
        fd.control.ModifiedPController(sample_time=0.0)  # the Python layer's
    with pytest.raises(ValueError):  # except ValueError keeps working
        fd.dynamics.matrix_about_origin([[0.0]], (0.0, 0.0, 0.0))
