"""Core bindings: the heel/trim/yaw convention (docs/conventions.md) and the environment."""

from __future__ import annotations

import numpy as np
import pytest

import floatdock as fd


def test_positive_heel_is_starboard_down() -> None:
    rotation = fd.dynamics.rotation_from_heel_trim_yaw(heel=3.0)
    starboard_edge = rotation @ [0.0, -20.0, 0.0]
    assert starboard_edge[2] == pytest.approx(-20.0 * np.sin(np.radians(3.0)), rel=1e-14)


def test_positive_trim_is_bow_down() -> None:
    bow = fd.dynamics.rotation_from_heel_trim_yaw(trim=1.0) @ [150.0, 0.0, 0.0]
    assert bow[2] == pytest.approx(-150.0 * np.sin(np.radians(1.0)), rel=1e-14)


def test_angles_round_trip_in_degrees() -> None:
    rotation = fd.dynamics.rotation_from_heel_trim_yaw(12.0, -4.0, 135.0)
    angles = fd.dynamics.heel_trim_yaw_from_rotation(rotation)
    np.testing.assert_allclose(angles, (12.0, -4.0, 135.0))
    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-15)


def test_rotation_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="heel"):
        fd.dynamics.rotation_from_heel_trim_yaw(heel=float("nan"))
    with pytest.raises(ValueError, match="proper rotation"):
        fd.dynamics.heel_trim_yaw_from_rotation(2 * np.eye(3))


def test_environment_defaults_and_validation() -> None:
    env = fd.assembly.Environment()
    assert (env.rho, env.g) == (1025.0, 9.80665)
    assert fd.assembly.Environment(rho=1000.0, water_depth=22.0).water_depth == 22.0
    with pytest.raises(ValueError, match="rho"):
        fd.assembly.Environment(rho=-1.0)
    with pytest.raises(ValueError, match="water_depth"):
        fd.assembly.Environment(water_depth=0.0)


def test_version() -> None:
    from importlib.metadata import version

    assert fd.__version__ == version("floatdock")
