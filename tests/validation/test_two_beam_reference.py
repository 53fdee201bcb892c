"""The two-beam reference solver (tests/validation/two_beam_reference.py) against closed forms.

The reference of the flexible-vessel test must converge to the continuous solution; these
cases show that it does, and how fast:

- Hetényi (1946), *Beams on Elastic Foundation*, the infinite Euler–Bernoulli beam on a Winkler
  foundation under a point load P: W(x) = −P β/(2k) e^{−β|x|}(cos β|x| + sin β|x|),
  M(x) = P/(4β) e^{−β|x|}(cos β|x| − sin β|x|) (sagging positive), β = (k / 4EI)^{1/4};
  modelled by a free–free beam of length 20/β (the ends' effect e^{−10} = 5e-5 of the peak);
- Hetényi's finite free–free beam of length L under P at its middle: the deflection there
  P β/(2k) (cosh βL + cos βL + 2)/(sinh βL + sin βL) and the moment
  P/(4β) (cosh βL − cos βL)/(sinh βL + sin βL) (they tend to the infinite beam's for βL → ∞
  and to the rigid beam's P/(kL), PL/8 for βL → 0), for βL = 1, 3, 6;
- the simply supported Timoshenko beam under a central point load (W = PL³/48EI + PL/4GA,
  M = PL/4) and under a uniform load (W = 5qL⁴/384EI + qL²/8GA, M = qL²/8), with a shear
  deflection of a third of the bending one;
- rigid bodies on springs with gaps and the crushing law: a stiff beam on three springs over a
  stiff, heavily founded one, the middle spring with a gap that closes or not, one crushed;
  closed forms of the statics of a rigid body on springs.

The Euler–Bernoulli cases use GA = 1e6 EI β²: a shear deflection of 1e-6 of the
bending one. Tolerances: with the element size h = 1/(20β), L/160 (the finite beams) or L/80
(the simply supported ones) the discretisation error is at most 1.4e-4 of the compared values
(measured: the simply supported beam's deflection under the uniform load; the finite beams'
7e-5 or less) and 2.5e-4 of the peaks over the infinite beam's whole curves; it falls as h²
(checked by halving h). The tolerances, 3e-4 (1e-3 for the infinite beam's curves, truncated at
20/β), leave room for that and round-off only; the moments of the statically determinate
simply supported beam are exact (1e-9).
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest


def _reference():  # the sibling module, by path (pytest runs with --import-mode=importlib)
    name = "two_beam_reference"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
        assert spec is not None and spec.loader is not None
        sys.modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules[name])
    return sys.modules[name]


_ref = _reference()
Beam, Spring, solve = _ref.Beam, _ref.Spring, _ref.solve

EI = 2.0e12  # N m² (a dock-sized girder)
K = 1025.0 * 9.80665 * 40.0  # N/m²: the waterplane of a 40 m wide box
BETA = (K / (4.0 * EI)) ** 0.25
P = 1.0e6


def _free_free(length: float, h: float) -> tuple[Beam, float]:
    beam = Beam(
        0.0,
        length,
        sections=[(0.0, length, EI, 1e6 * EI * BETA**2)],
        foundation=[(0.0, length, K)],
        points=[(length / 2, -P)],
        outputs=[length / 2],
    )
    return beam, h


def test_infinite_beam_on_winkler_foundation() -> None:
    length = 20.0 / BETA
    beam, h = _free_free(length, 0.05 / BETA)
    s = solve(beam, h=h)
    u = BETA * np.abs(s.a.x - length / 2)
    w_ref = -P * BETA / (2 * K) * np.exp(-u) * (np.cos(u) + np.sin(u))
    m_ref = P / (4 * BETA) * np.exp(-u) * (np.cos(u) - np.sin(u))
    w_err = np.max(np.abs(s.a.w - w_ref)) / np.max(np.abs(w_ref))
    m_err = np.max(np.abs(s.a.moment - m_ref)) / np.max(np.abs(m_ref))
    assert w_err < 1e-3, w_err
    assert m_err < 1e-3, m_err
    # free ends: in equilibrium, no moment at the far end
    assert abs(s.a.moment[-1]) < 1e-6 * P / BETA


@pytest.mark.parametrize("beta_l", [1.0, 3.0, 6.0])
def test_finite_free_free_beam_hetenyi(beta_l: float) -> None:
    length = beta_l / BETA
    beam, _ = _free_free(length, 0.0)
    s = solve(beam, h=length / 160)
    bl = beta_l
    w_ref = (
        -P * BETA / (2 * K) * (math.cosh(bl) + math.cos(bl) + 2) / (math.sinh(bl) + math.sin(bl))
    )
    m_ref = P / (4 * BETA) * (math.cosh(bl) - math.cos(bl)) / (math.sinh(bl) + math.sin(bl))
    w = s.a.deflection([length / 2])[0]
    m = s.a.bending_moment([length / 2])[0]
    assert w == pytest.approx(w_ref, rel=3e-4)
    assert m == pytest.approx(m_ref, rel=3e-4)


def test_discretisation_error_falls_as_h_squared() -> None:
    """Halving h divides the error of the central deflection of the βL = 20 beam by about 4."""
    length = 20.0 / BETA
    w_ref = -P * BETA / (2 * K)  # the infinite beam (the finite one's differs by 4e-9)
    errors = []
    for h in (0.4 / BETA, 0.2 / BETA, 0.1 / BETA):
        beam, _ = _free_free(length, h)
        errors.append(abs(solve(beam, h=h).a.deflection([length / 2])[0] - w_ref) / abs(w_ref))
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(3.5 < r < 4.5 for r in ratios), (errors, ratios)


@pytest.mark.parametrize("load", ["point", "uniform"])
def test_simply_supported_timoshenko_beam(load: str) -> None:
    length, ei = 20.0, 4.0e10
    ga = 12.0 * ei / length**2  # the shear deflection a third of the bending one (point load)
    q = 1.0e5
    beam = Beam(
        0.0,
        length,
        sections=[(0.0, length, ei, ga)],
        points=[(length / 2, -P)] if load == "point" else [],
        loads=[(0.0, length, -q, -q)] if load == "uniform" else [],
        supports=[0.0, length],
        outputs=[length / 2],
    )
    s = solve(beam, h=length / 80)
    if load == "point":
        w_ref = -(P * length**3 / (48 * ei) + P * length / (4 * ga))
        m_ref = P * length / 4
    else:
        w_ref = -(5 * q * length**4 / (384 * ei) + q * length**2 / (8 * ga))
        m_ref = q * length**2 / 8
    assert s.a.deflection([length / 2])[0] == pytest.approx(w_ref, rel=3e-4)
    assert s.a.bending_moment([length / 2])[0] == pytest.approx(m_ref, rel=1e-9)


def _rigid_pair(gap: float, crushing_force: float | None = None) -> tuple[object, float, float]:
    """A stiff 20 m beam of weight W on springs at 2, 10 and 18 m over nearly rigid ground.

    The ground: a stiff beam on a foundation 1e4 times stiffer than the springs per metre.
    """
    k, weight, length = 1.0e9, 3.0e6, 20.0
    stiff = [(0.0, length, 1e16, 1e16)]
    ground = Beam(0.0, length, sections=stiff, foundation=[(0.0, length, 1e4 * k)])
    vessel = Beam(
        0.0, length, sections=stiff, loads=[(0.0, length, -weight / length, -weight / length)]
    )
    kc = 0.2 * k
    springs = [
        Spring(x, x, k, gap if x == 10.0 else 0.0, kc if crushing_force else None, crushing_force)
        for x in (2.0, 10.0, 18.0)
    ]
    return solve(ground, vessel, springs, h=0.5), k, weight


@pytest.mark.parametrize("gap", [0.5e-3, 5.0e-3])
def test_contact_set_of_a_rigid_body_on_springs(gap: float) -> None:
    s, k, weight = _rigid_pair(gap)
    # vessel sinks z: 2 k z + k (z − g)⁺ = W
    z = weight / (2 * k)
    if z > gap:
        z = (weight + k * gap) / (3 * k)
    expected = [k * z, k * max(z - gap, 0.0), k * z]
    # (the stiff ground beam heaves uniformly: the relative compression is the same)
    assert s.spring_force.sum() == pytest.approx(weight, rel=1e-6)
    np.testing.assert_allclose(s.spring_force, expected, rtol=1e-3, atol=1e-6 * weight)
    assert (s.spring_force[1] == 0.0) == (gap > weight / (2 * k))


def test_crushed_spring_follows_the_bilinear_law() -> None:
    # crushing at 0.9 MN: the three springs share 3 MN, each beyond the knee (0.9 mm)
    s, k, weight = _rigid_pair(0.0, crushing_force=0.9e6)
    # equal compression z: 3 (F_c + k_c (z − F_c/k)) = W
    fc, kc = 0.9e6, 0.2 * k
    z = fc / k + (weight / 3 - fc) / kc
    np.testing.assert_allclose(s.penetration, z, rtol=1e-3)
    np.testing.assert_allclose(s.spring_force, weight / 3, rtol=1e-3)


def test_spring_in_the_knee_band() -> None:
    """Three springs at W/3 = the crushing force each, inside the C¹ knee's band.

    The penetration is the root of k δ + (k_c − k) u²/(4h) = W/3, u = δ − (δ_k − h).
    """
    k, weight, length = 1.0e9, 3.0e6, 20.0
    fc, kc, h = 1.0e6, 0.2e9, 1.0e-4
    stiff = [(0.0, length, 1e16, 1e16)]
    ground = Beam(0.0, length, sections=stiff, foundation=[(0.0, length, 1e4 * k)])
    vessel = Beam(
        0.0, length, sections=stiff, loads=[(0.0, length, -weight / length, -weight / length)]
    )
    springs = [Spring(x, x, k, 0.0, kc, fc, knee_half_width=h) for x in (2.0, 10.0, 18.0)]
    s = solve(ground, vessel, springs, h=0.5)
    a, knee = (kc - k) / (4.0 * h), fc / k
    c = k * (knee - h) - weight / 3
    u = (-k + math.sqrt(k * k - 4.0 * a * c)) / (2.0 * a)
    assert 0.0 < u < 2.0 * h
    np.testing.assert_allclose(s.penetration, knee - h + u, rtol=1e-3)
    np.testing.assert_allclose(s.spring_force, weight / 3, rtol=1e-3)
