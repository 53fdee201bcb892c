"""Compute the shipped hydrodynamic tables of FD150 and RV115 with Capytaine (docs/physics.md §2).

    python scripts/make_hydrodynamic_tables.py            # writes both tables into data/
    python scripts/make_hydrodynamic_tables.py --convergence   # the two-resolution check only

Each table holds, per draught, the added mass A(ω_n) and the radiation damping B(ω_n) with heave,
roll and pitch each at its own natural frequency (floatdock.hydrodynamics.
capytaine_natural_frequency_table). The mass and restoring that set ω_n at a draught T:

- FD150: the dock floating freely at T, ballasted level (every tank filled to one common height,
  ``floatdock.assembly.ballast_to_draft``; the water frozen, no free-surface correction: the free
  decays run with full tanks); below its light draught, the lightship alone;
- RV115: its docking condition (``vessel_properties``), whatever the draught: on the blocks the
  vessel keeps its mass while its immersion falls.

The restoring is the exact upright buoyancy stiffness at T plus the weight's rotational terms
−S(F) S(r_G). Panels: 5 m on FD150 (1/30 of its length, 544–954 panels); RV115 on a coarser
hull from its offsets table (``rv115_panel_hull``) with 6 m panels (about 300–1,900).
``--convergence`` compares them with finer panels (FD150: 3.75 m; RV115: its STL,
3.8 m) at two draughts. About 10 minutes on two (loaded) cores.
"""

from __future__ import annotations

import argparse
import contextlib
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np

import floatdock as fd
from floatdock import _core
from floatdock.assembly import (
    assemble_dock,
    ballast_to_draft,
    lightship_properties,
    vessel_properties,
)
from floatdock.hydrodynamics import capytaine_natural_frequency_table
from floatdock.io.hydrodynamics import write_hydrodynamic_table

REPO = Path(__file__).resolve().parents[1]
RHO, G = 1025.0, 9.80665
FD150 = REPO / "data" / "docks" / "fd150.toml"
RV115 = REPO / "data" / "vessels" / "rv115.toml"
#: Draughts (m): FD150 from below its light draught to above its deepest submergence, with both
#: sides of the pontoon deck (4.5 m); RV115 from lift-off to above its floating draught.
FD150_DRAFTS = [0.5, 1.0, 2.0, 2.7, 3.5, 4.4, 4.6, 5.5, 7.0, 8.4, 10.0, 11.5, 13.0, 14.5]
RV115_DRAFTS = [0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 4.8, 5.5, 6.5]


@contextlib.contextmanager
def without_hydrodynamics(path: Path) -> Iterator[Path]:
    """A copy of a model file without its [hydrodynamics] table (the one being made)."""
    text = path.read_text(encoding="utf-8").split("\n[hydrodynamics]")[0]
    copy = path.with_name(f".{path.stem}.without_hydrodynamics.toml")
    copy.write_text(text, encoding="utf-8")
    try:
        yield copy
    finally:
        copy.unlink()


def skew(a: np.ndarray) -> np.ndarray:
    """The cross-product matrix S(a)."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def restoring(
    sections: _core.HullSections, draft: float, mass: float, cog: np.ndarray
) -> np.ndarray:
    """Upright buoyancy stiffness at ``draft`` plus the weight's −S(F) S(r_G), about the origin."""
    c = np.array(fd.hydrostatics(sections, draft, rho=RHO, g=G).stiffness)
    c[3:, 3:] += -skew(np.array([0.0, 0.0, -mass * G])) @ skew(cog)
    return c


def combined(parts: list[tuple[float, np.ndarray, np.ndarray]]) -> _core.RigidBodyProperties:
    """One rigid body of (mass, centre, inertia about its centre) parts (Huygens–Steiner)."""
    mass = sum(m for m, _, _ in parts)
    cog = sum(m * c for m, c, _ in parts) / mass
    inertia = sum(
        i + m * ((c - cog) @ (c - cog) * np.eye(3) - np.outer(c - cog, c - cog))
        for m, c, i in parts
    )
    return _core.RigidBodyProperties(mass=mass, p_BoBcm_B=cog, I_Bcm_B=inertia)


def fd150_matrices():
    """FD150's hull and its M(T), C(T): floating freely at T, ballasted level (water frozen)."""
    with without_hydrodynamics(FD150) as path:
        dock = fd.load_dock(path)
    assembly = assemble_dock(dock, rho=RHO, g=G, mooring=False)
    lightship = lightship_properties(dock)
    tanks = assembly.tanks.tanks

    def matrices(draft: float) -> tuple[np.ndarray, np.ndarray]:
        light = (lightship.mass, np.asarray(lightship.p_BoBcm_B), np.asarray(lightship.I_Bcm_B))
        parts = [light]
        try:
            volumes = ballast_to_draft(assembly, draft, RHO)
        except ValueError:  # below the light draught (or above the deepest): the lightship
            volumes = np.zeros(len(tanks))
        for tank, volume in zip(tanks, volumes, strict=True):
            if volume <= 0.0:
                continue
            (x0, y0, z0), (x1, y1, z1) = np.asarray(tank.bounds)
            height = (z1 - z0) * volume / tank.capacity
            centre = np.array([0.5 * (x0 + x1), 0.5 * (y0 + y1), z0 + 0.5 * height])
            parts.append((tank.density * volume, centre, np.zeros((3, 3))))
        body = combined(parts)
        mass = np.array(_core.rigid_body_mass_matrix(body))
        return mass, restoring(assembly.sections, draft, body.mass, np.asarray(body.p_BoBcm_B))

    return dock.hull(), matrices


#: RV115's panel hull: every third station of its offsets table (3.75 m apart) and 19 of its
#: 26 waterlines (its STL, from every station and waterline, gives 3,800 immersed triangles at
#: 6.5 m, 20 minutes of Capytaine on two loaded cores; this one about 1,900 panels).
RV115_STATION_STEP = 3
RV115_WATERLINES = (0, 1, 2, 3, 5, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 22, 25)


def rv115_panel_hull() -> fd.Hull:
    """The coarser hull RV115's radiation problems are solved on (its volume: 0.3–0.4 % less)."""
    table = np.genfromtxt(RV115.parent / "rv115_offsets.csv", delimiter=",")
    waterlines, stations, half_breadths = table[0, 1:], table[1:, 0], table[1:, 1:]
    rows = list(range(0, len(stations), RV115_STATION_STEP))
    if rows[-1] != len(stations) - 1:
        rows.append(len(stations) - 1)
    columns = list(RV115_WATERLINES)
    return fd.Hull.from_offsets(
        stations[rows].tolist(),
        waterlines[columns].tolist(),
        half_breadths[np.ix_(rows, columns)],
        source="rv115_offsets.csv (every third station, 19 waterlines)",
    )


def rv115_matrices():
    """RV115's panel hull and its M, C(T): the docking condition at every draught."""
    with without_hydrodynamics(RV115) as path:
        vessel = fd.load_vessel(path)
    hull = vessel.hull()
    (x0, _, _), (x1, _, _) = hull.bounds
    knuckles = set(_core.HullSections.knuckles(hull))
    stations = sorted(knuckles | set(np.arange(x0, x1, 5.0).tolist()))
    sections = _core.HullSections(hull, stations)
    body = vessel_properties(vessel)
    mass = np.array(_core.rigid_body_mass_matrix(body))

    def matrices(draft: float) -> tuple[np.ndarray, np.ndarray]:
        return mass, restoring(sections, draft, body.mass, np.asarray(body.p_BoBcm_B))

    return rv115_panel_hull(), matrices


def make(name: str, hull, matrices, drafts: list[float], panel: float, output: Path) -> None:
    """Compute one table, print it, write it."""
    start = time.perf_counter()
    table, infos = capytaine_natural_frequency_table(
        hull, drafts, matrices, rho=RHO, g=G, panel_size=panel, progress=True
    )
    elapsed = time.perf_counter() - start
    print(f"{name}: {len(drafts)} draughts, panels {panel:g} m, {elapsed:.0f} s")
    for info in infos:
        t = info["draft"]
        a, b = table.evaluate(t)
        print(
            f"  T {t:5.2f} m  {info['panels']:5d} panels  ω_n "
            + ", ".join(
                f"{w:.3f} ({m})" for w, m in zip(info["omega"], info["method"], strict=True)
            )
            + f"  A33 {a[2, 2]:.3e}  B33 {b[2, 2]:.3e}"
        )
    omegas = np.array([info["omega"] for info in infos])
    methods = np.array([info["method"] for info in infos], dtype=object)
    write_hydrodynamic_table(
        table,
        output,
        description=(
            f"{name}: made by scripts/make_hydrodynamic_tables.py, rho={RHO:g} kg/m3; heave, roll, "
            "pitch at their natural frequencies (variable natural_frequency)"
        ),
        natural_frequencies=omegas,
        frequency_methods=methods,
    )
    print(f"  written {output.relative_to(REPO)}")


def convergence() -> None:
    """Heave, roll, pitch A and B about the origin at fixed frequencies: table vs finer panels.

    The frequencies are natural frequencies of the tables (FD150: heave at 2.7 m, roll and
    pitch at 8.4 m; RV115: heave, roll at 4.8 m and pitch at 1 m), used at both draughts.
    """
    fd150 = fd150_matrices()[0]
    with without_hydrodynamics(RV115) as path:
        rv115_stl = fd.load_vessel(path).hull()
    cases = [
        ("FD150", (fd150, 5.0), (fd150, 3.75), [2.7, 8.4], (0.785, 0.394, 0.300)),
        ("RV115", (rv115_panel_hull(), 6.0), (rv115_stl, 3.8), [1.0, 4.8], (0.869, 0.551, 0.686)),
    ]
    for name, coarse, fine, drafts, omegas in cases:
        for draft in drafts:
            values = []
            for hull, size in (coarse, fine):
                row = []
                for omega in omegas:
                    a, b, text = fd.hydrodynamics.capytaine_matrices(
                        hull, draft, omega=omega, rho=RHO, g=G, panel_size=size
                    )
                    row.append((a, b, text.rsplit(", ", 1)[1]))
                values.append(row)
            for k, (mode, j) in enumerate((("heave", 2), ("roll", 3), ("pitch", 4))):
                (ac, bc, nc), (af, bf, nf) = values[0][k], values[1][k]
                print(
                    f"{name} T {draft:g} m {mode:5} ω {omegas[k]:g}: A {ac[j, j]:.4e} ({nc}) vs "
                    f"{af[j, j]:.4e} ({nf}) {ac[j, j] / af[j, j] - 1:+.2%}; B {bc[j, j]:.4e} vs "
                    f"{bf[j, j]:.4e} {bc[j, j] / bf[j, j] - 1:+.2%}",
                    flush=True,
                )


def main() -> None:
    """The command line (module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--convergence", action="store_true", help="the mesh check only")
    parser.add_argument("--only", choices=("FD150", "RV115"), help="make one of the tables")
    args = parser.parse_args()
    if args.convergence:
        convergence()
        return
    if args.only in (None, "FD150"):
        hull, matrices = fd150_matrices()
        output = REPO / "data" / "docks" / "fd150_hydrodynamics.nc"
        make("FD150", hull, matrices, FD150_DRAFTS, 5.0, output)
    if args.only in (None, "RV115"):
        hull, matrices = rv115_matrices()
        output = REPO / "data" / "vessels" / "rv115_hydrodynamics.nc"
        make("RV115", hull, matrices, RV115_DRAFTS, 6.0, output)


if __name__ == "__main__":
    main()
