"""FD150's linear heave, roll and pitch natural periods vs draught (issue 6 groundwork).

For each mean draught T the example combines
- the exact hydrostatic stiffness of the FD150 hull (``floatdock.hydrostatics``: the 6×6
  buoyancy stiffness about the body origin) plus the gravity terms of the weight,
- the rigid-body mass matrix M_RB about the body origin (``rigid_body_mass_matrix``) of the
  lightship plus the ballast water that makes the dock float at T, and
- the built-in box added-mass ESTIMATE A(T) (``box_added_mass_estimate``: strip theory with
  DNV-RP-C205 Table A-1 rectangle coefficients, high-frequency heave and roll),
and prints the uncoupled natural periods T_i = 2π √((M + A)_ii / C_ii) — heave at the centre
of flotation, roll and pitch about the centre of gravity with C44 = ρ g ∇ GM_T and
C55 = ρ g ∇ GM_L — next to the coupled periods of the 6×6 generalised eigenproblem
C x = ω² (M + A) x (all matrices about the body origin), which do not depend on the reference
point.

Mass model (an assumption of this example, not the dock file): the lightship structure
(7,700 t at (75, 0, 6) m) has radii of gyration 0.35 B about x and L/√12 about y and z; the
two cranes are point masses; the ballast water fills the pontoon tanks as one level layer
(permeability 0.97) and then the wing-wall tanks (0.95), treated as solid (no free-surface
effect). The dock floats upright and level.

Usage: python examples/fd150_natural_periods.py [--drafts 1.5 2.7 4 6 8 10 13]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import floatdock as fd
from floatdock import _core
from floatdock.assembly import lightship_properties
from floatdock.io.dock import DockModel

ROOT = Path(__file__).resolve().parents[1]
RHO = 1025.0
G = 9.80665


def box_inertia(mass: float, size: np.ndarray) -> np.ndarray:
    """Inertia (kg·m²) of a uniform box of the given (x, y, z) size about its centre."""
    sx, sy, sz = size
    return mass / 12.0 * np.diag([sy**2 + sz**2, sx**2 + sz**2, sx**2 + sy**2])


def combine(parts: list[tuple[float, np.ndarray, np.ndarray]]) -> _core.RigidBodyProperties:
    """Mass properties of (mass, centre, inertia about own centre) parts."""
    mass = sum(m for m, _, _ in parts)
    cog = sum(m * c for m, c, _ in parts) / mass
    inertia = np.zeros((3, 3))
    for m, c, i in parts:
        r = c - cog
        inertia += i + m * (r @ r * np.eye(3) - np.outer(r, r))
    return _core.RigidBodyProperties(mass=mass, p_BoBcm_B=cog, I_Bcm_B=inertia)


def dock_mass(dock: DockModel, mass: float) -> _core.RigidBodyProperties:
    """Lightship plus ballast water (pontoon layer, then wall tanks) totalling `mass` kg."""
    (x0, y0, _), (x1, y1, _) = dock.hull_spec.bounds
    length, breadth = x1 - x0, y1 - y0
    ls = dock.lightship
    # The lightship as the coupled simulation models it (radii of gyration 0.35 B, L/√12).
    props = lightship_properties(dock)
    parts = [(props.mass, np.asarray(props.p_BoBcm_B), np.asarray(props.I_Bcm_B))]
    water = mass - ls.total_mass
    if water < 0.0:
        raise ValueError(f"draught below the lightship draught: ballast {water / 1e3:.0f} t")
    pontoon_capacity = RHO * 0.97 * length * breadth * 4.5
    in_pontoon = min(water, pontoon_capacity)
    if in_pontoon > 0.0:
        h = in_pontoon / (RHO * 0.97 * length * breadth)
        size = np.array([length, breadth, h])
        parts.append(
            (in_pontoon, np.array([length / 2, 0.0, h / 2]), box_inertia(in_pontoon, size))
        )
    in_walls = water - in_pontoon
    if in_walls > 0.0:
        h = in_walls / (RHO * 0.95 * length * 2 * 4.0)
        if h > 6.0:
            raise ValueError("ballast exceeds the tank capacity")
        for y in (18.0, -18.0):
            m = in_walls / 2
            size = np.array([length, 4.0, h])
            parts.append((m, np.array([length / 2, y, 4.5 + h / 2]), box_inertia(m, size)))
    return combine(parts)


def gravity_stiffness(props: _core.RigidBodyProperties) -> np.ndarray:
    """6×6 stiffness of the weight about the body origin for small rotations (−S(F) S(r_g))."""

    def skew(a: np.ndarray) -> np.ndarray:
        return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])

    c = np.zeros((6, 6))
    weight = np.array([0.0, 0.0, -props.mass * G])
    c[3:, 3:] = -skew(weight) @ skew(np.asarray(props.p_BoBcm_B))
    return c


def shift_mass_matrix(m: np.ndarray, r_op: np.ndarray) -> np.ndarray:
    """A generalised mass about O re-expressed about point P = O + r_op (same axes)."""

    def skew(a: np.ndarray) -> np.ndarray:
        return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])

    # ν_O = H ν_P with v_O = v_P + w × (−r_op) = v_P + S(r_op) w.
    h = np.eye(6)
    h[:3, 3:] = skew(r_op)
    return h.T @ m @ h


def main() -> None:
    """Print the natural-period table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=ROOT / "data" / "docks" / "fd150.toml")
    parser.add_argument(
        "--drafts", type=float, nargs="+", default=[1.5, 2.7, 4.0, 6.0, 8.0, 10.0, 13.0]
    )
    args = parser.parse_args()

    dock = fd.load_dock(args.model)
    hull = dock.hull()
    (x0, y0, _), (x1, y1, _) = dock.hull_spec.bounds
    length, breadth = x1 - x0, y1 - y0
    print(
        f"FD150 linear natural periods (L = {length:g} m, B = {breadth:g} m); added mass from the "
        "box estimate (DNV-RP-C205 Table A-1 strip theory), ballast as solid layers"
    )
    header = (
        f"{'T m':>5s} {'mass t':>8s} {'GM_T m':>7s} {'GM_L m':>7s} {'A33/m':>6s} "
        f"{'T3 s':>6s} {'T4 s':>6s} {'T5 s':>6s} | {'coupled eigen-periods s':>24s}"
    )
    print(header)
    print("-" * len(header))
    for draft in args.drafts:
        hs = fd.hydrostatics(hull, draft, rho=RHO, g=G)
        mass = RHO * hs.volume
        props = dock_mass(dock, mass)
        m_rb = _core.rigid_body_mass_matrix(props)
        a = _core.box_added_mass_estimate(length=length, breadth=breadth, draft=draft, rho=RHO)
        c = np.asarray(hs.stiffness) + gravity_stiffness(props)
        kg = props.p_BoBcm_B[2]
        gm_t, gm_l = hs.kmt - kg, hs.kml - kg
        # Uncoupled: heave at the centre of flotation, roll/pitch about the CoG.
        cog = np.asarray(props.p_BoBcm_B)
        m_g = shift_mass_matrix(m_rb + a, cog)
        t3 = 2 * np.pi * np.sqrt((mass + a[2, 2]) / (RHO * G * hs.waterplane_area))
        t4 = 2 * np.pi * np.sqrt(m_g[3, 3] / (RHO * G * hs.volume * gm_t))
        t5 = 2 * np.pi * np.sqrt(m_g[4, 4] / (RHO * G * hs.volume * gm_l))
        # Coupled: C x = ω² (M + A) x about the body origin.
        omega2 = np.linalg.eigvals(np.linalg.solve(m_rb + a, c)).real
        periods = sorted(2 * np.pi / np.sqrt(w2) for w2 in omega2 if w2 > 1e-8)
        coupled = " ".join(f"{p:7.2f}" for p in periods[:3])
        print(
            f"{draft:5.2f} {mass / 1e3:8.0f} {gm_t:7.2f} {gm_l:7.1f} {a[2, 2] / mass:6.2f} "
            f"{t3:6.2f} {t4:6.2f} {t5:6.2f} | {coupled:>24s}"
        )
    print(
        "T3 heave 2π√((m + A33)/(ρ g A_wp)); T4, T5 roll/pitch 2π√((I + A)_G/(ρ g ∇ GM)); "
        "coupled: the three nonzero eigen-periods of the 6×6 problem (heave, roll, pitch mix)."
    )


if __name__ == "__main__":
    main()
