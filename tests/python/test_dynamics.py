"""Binding surface of the dynamics area (RigidBodyProperties, M_RB, C_RB, gravity, residual).

References: M_RB against the parallel-axis form (Fossen 2011 eq. 3.44 / §3.3), the weight's
wrench against an explicit cross product, and the Newton–Euler residual's static equilibrium
(a body at rest loaded by minus its weight has zero residual). All are exact up to rounding,
hence 1e-12 relative. The numerics are tested in tests/cpp/dynamics.
"""

from __future__ import annotations

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core


def skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


@pytest.fixture
def body() -> _core.RigidBodyProperties:
    inertia = np.array([[2.0e3, 100.0, -50.0], [100.0, 3.0e3, 20.0], [-50.0, 20.0, 4.0e3]])
    return _core.RigidBodyProperties(
        mass=1.5e3, p_BoBcm_B=np.array([0.7, -0.4, 0.3]), I_Bcm_B=inertia
    )


def test_properties_and_validation(body: _core.RigidBodyProperties) -> None:
    assert body.mass == 1.5e3
    np.testing.assert_array_equal(body.p_BoBcm_B, [0.7, -0.4, 0.3])
    assert "RigidBodyProperties" in repr(body)
    with pytest.raises(ValueError, match="mass"):
        _core.RigidBodyProperties(mass=-1.0, p_BoBcm_B=np.zeros(3), I_Bcm_B=np.eye(3))
    with pytest.raises(fd.InputError, match="triangle"):
        _core.RigidBodyProperties(mass=1.0, p_BoBcm_B=np.zeros(3), I_Bcm_B=np.diag([1, 1, 3.0]))
    gyr = _core.RigidBodyProperties.from_radii_of_gyration(2.0, np.zeros(3), np.array([1, 2, 2.0]))
    np.testing.assert_allclose(np.diag(gyr.I_Bcm_B), [2.0, 8.0, 8.0])


def test_mass_matrix_parallel_axis(body: _core.RigidBodyProperties) -> None:
    m_rb = _core.rigid_body_mass_matrix(body)
    assert m_rb.shape == (6, 6)
    r = np.asarray(body.p_BoBcm_B)
    expected = np.zeros((6, 6))
    expected[:3, :3] = body.mass * np.eye(3)
    expected[:3, 3:] = -body.mass * skew(r)
    expected[3:, :3] = body.mass * skew(r)
    expected[3:, 3:] = body.I_Bcm_B + body.mass * (r @ r * np.eye(3) - np.outer(r, r))
    np.testing.assert_allclose(m_rb, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    assert np.linalg.eigvalsh(m_rb).min() > 0.0


def test_coriolis_power_is_zero(body: _core.RigidBodyProperties) -> None:
    m_rb = _core.rigid_body_mass_matrix(body)
    nu = np.array([0.8, -0.3, 0.5, 0.9, -0.6, 0.4])
    c = _core.coriolis_centripetal_matrix(m_rb, nu)
    np.testing.assert_array_equal(c, -c.T)
    np.testing.assert_allclose(c @ nu, _core.coriolis_centripetal_force(m_rb, nu), atol=1e-9)
    assert abs(nu @ _core.coriolis_centripetal_force(m_rb, nu)) < 1e-12 * np.abs(m_rb).max()


def test_gravity_wrench_and_static_residual(body: _core.RigidBodyProperties) -> None:
    heel, trim, yaw = 5.0, -2.0, 30.0  # degrees
    r_wb = fd.dynamics.rotation_from_heel_trim_yaw(heel, trim, yaw)
    f_w = np.array([0.0, 0.0, -body.mass * 9.80665])
    expected = np.concatenate(
        [r_wb.T @ f_w, r_wb.T @ np.cross(r_wb @ np.asarray(body.p_BoBcm_B), f_w)]
    )
    wrench = _core.gravity_wrench_vector(body, heel=heel, trim=trim, yaw=yaw)
    np.testing.assert_allclose(wrench, expected, rtol=0, atol=1e-12 * np.abs(f_w).max())
    zero = np.zeros(6)
    residual = _core.newton_euler_residual(body, zero, zero, -wrench, heel=heel, trim=trim, yaw=yaw)
    np.testing.assert_allclose(residual, 0.0, atol=1e-9)
    # Added mass enters as (M_RB + A) ν̇.
    a = np.diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]) * 1e3
    nu_dot = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    residual = _core.newton_euler_residual(
        body, zero, nu_dot, -wrench, added_mass=a, heel=heel, trim=trim, yaw=yaw
    )
    np.testing.assert_allclose(
        residual, (_core.rigid_body_mass_matrix(body) + a) @ nu_dot, atol=1e-9
    )
    with pytest.raises(ValueError, match="nu"):
        _core.newton_euler_residual(body, np.full(6, np.nan), zero, zero)
