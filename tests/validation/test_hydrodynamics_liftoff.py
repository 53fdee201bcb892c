"""The shipped hydrodynamic tables, the damping estimate and the added mass through lift-off.

References and tolerances (docs/physics.md §2):

- RV115 lifted clear (``vessel_docking``: FD150 de-ballasted to its working draught with the
  vessel on the blocks, its keel ends about 3.4 m above the water): once the vessel's immersed
  volume is zero its added mass must be at most 1 % of its mass (heave, surge, sway) and of
  its rigid-body inertia (roll, pitch, yaw) — the ramp makes it exactly zero; and through the
  transition the heave added mass may not jump: between two outputs it changes by no more than
  the table's largest slope dA/d∇ times the change of immersed volume, plus 1 % (the ramp is
  continuous in ∇, so this bounds it by the physics, not by the implementation).
- The built-in damping estimate against Capytaine: the long box 600 × 10 × 1 m (nearly
  two-dimensional: the waves are 100–250 m long) at ω = 0.5 and 0.8 rad/s, heave and roll,
  must lie within a factor 2 of Capytaine's (the Froude–Krylov force without diffraction
  over-predicts; the figures are printed). A factor-2 band still fails a wrong power of ω or B
  and a Haskind relation off by its factor 2 or 4.
- Bad tables: a vessel file's [hydrodynamics] file with a negative damping diagonal or a
  draught beyond the hull's depth is refused with an error naming the file, the table, the key,
  the value and what was expected.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock.hydrodynamics import capytaine_matrices, matrix_about_origin
from floatdock.io.hydrodynamics import write_hydrodynamic_table

REPO = Path(__file__).resolve().parents[2]
RHO, G = 1025.0, 9.80665


def test_shipped_models_use_the_capytaine_tables() -> None:
    dock = fd.load_dock(REPO / "data" / "docks" / "fd150.toml")
    vessel = fd.load_vessel(REPO / "data" / "vessels" / "rv115.toml")
    for table in (dock.hydrodynamics, vessel.hydrodynamics):
        assert table is not None
        assert "capytaine" in table.source
        assert "natural frequency" in table.source


@pytest.mark.slow
def test_box_damping_estimate_against_capytaine() -> None:
    length, breadth, draft = 600.0, 10.0, 1.0
    hull = fd.Hull.box(length, breadth, 4.0)
    for omega in (0.5, 0.8):
        _, b, _ = capytaine_matrices(hull, draft, omega=omega, rho=RHO, g=G, panel_size=4.0)
        estimate = np.array(
            _core.box_radiation_damping_estimate(
                length=length, breadth=breadth, draft=draft, omegas=[omega] * 3, rho=RHO, g=G
            )
        )
        for name, j in (("heave", 2), ("roll", 3)):
            ratio = estimate[j, j] / b[j, j]
            print(f"long box ω {omega}: {name} B estimate / Capytaine {ratio:.3f}")
            assert 0.5 < ratio < 2.0


def test_box_damping_estimate_on_fd150_is_printed() -> None:
    """FD150's table against the estimate at the same frequencies (information, not asserted).

    Printed: the estimate / Capytaine ratio of B33, B44, B55 about the waterline centre at the
    table's natural frequencies, at 1.0, 2.7 and 4.4 m (deck dry) and 8.4 m (deck submerged:
    the estimate's box has no water over a deck). Recorded in docs/validation.md.
    """
    import xarray as xr

    path = REPO / "data" / "docks" / "fd150_hydrodynamics.nc"
    table = fd.load_dock(REPO / "data" / "docks" / "fd150.toml").hydrodynamics
    assert table is not None
    with xr.open_dataset(path) as ds:
        frequencies = {t: ds.natural_frequency.sel(draft=t).values for t in (1.0, 2.7, 4.4, 8.4)}
    for draft, omegas in frequencies.items():
        point = [-75.0, 0.0, -draft]
        cpt = np.diag(matrix_about_origin(np.array(table.linear_damping(draft)), point))
        estimate = _core.box_radiation_damping_estimate(
            length=150.0, breadth=40.0, draft=draft, omegas=list(omegas), rho=RHO, g=G
        )
        est = np.diag(matrix_about_origin(np.array(estimate), point))
        ratios = ", ".join(f"{est[j] / cpt[j]:.2f}" for j in (2, 3, 4))
        print(f"FD150 T {draft:g} m, ω {np.round(omegas, 3)}: estimate / Capytaine {ratios}")
        assert np.all(est[2:5] > 0.0)


def _vessel_file(tmp_path: Path, damping_sign: float = 1.0, draft: float = 2.0) -> Path:
    table = _core.box_hydrodynamic_table(length=115.0, breadth=22.0, drafts=[1.0, draft])
    b = np.array(table.linear_damping_table)
    b[1, 2, 2] *= damping_sign
    netcdf = tmp_path / "rv115_table.nc"

    class Stand:  # a table-like object: the writer reads these attributes only
        drafts = (1.0, draft)
        added_mass_table = np.array(table.added_mass_table)
        linear_damping_table = b
        source = "stand-in"

    write_hydrodynamic_table(Stand(), netcdf)  # type: ignore[arg-type]
    text = (REPO / "data" / "vessels" / "rv115.toml").read_text()
    text = text.split("\n[hydrodynamics]")[0]
    for name in ("rv115.stl",):
        (tmp_path / name).write_bytes((REPO / "data" / "vessels" / name).read_bytes())
    path = tmp_path / "rv115.toml"
    path.write_text(text + '\n[hydrodynamics]\nsource = "file"\nfile = "rv115_table.nc"\n')
    return path


def test_bad_vessel_table_is_refused(tmp_path: Path) -> None:
    assert fd.load_vessel(_vessel_file(tmp_path)).hydrodynamics is not None
    negative = r"rv115\.toml.*hydrodynamics.*file.*damping.*\(heave, heave\) = -.*nonnegative"
    with pytest.raises(ValueError, match=negative):
        fd.load_vessel(_vessel_file(tmp_path, damping_sign=-1.0))
    too_deep = r"rv115\.toml.*file.*draft is 12 m; expected 0 < draft ≤ the hull's depth \(10 m\)"
    with pytest.raises(ValueError, match=too_deep):
        fd.load_vessel(_vessel_file(tmp_path, draft=12.0))


@pytest.mark.slow
def test_vessel_lifted_clear_has_no_added_mass(shipped_runs) -> None:
    ds = shipped_runs("vessel_docking").dataset()
    vessel = fd.load_vessel(REPO / "data" / "vessels" / "rv115.toml")
    mass = vessel.docking_condition.mass
    inertia = np.diag(np.array(_core.rigid_body_mass_matrix(fd.assembly.vessel_properties(vessel))))
    added = np.asarray(ds["vessel_added_mass"].values)  # (time, dof), rotations in kg·m²
    volume = np.asarray(ds["vessel_displacement"].values) / RHO
    clear = volume <= 0.0
    assert clear.any(), "the vessel never leaves the water"
    assert float(ds["vessel_draft_mid"].values[-1]) < -3.0
    scale = np.concatenate([[mass] * 3, inertia[3:]])
    print(
        f"lifted clear: {clear.sum()} outputs; largest added mass / mass there "
        f"{np.max(np.abs(added[clear]) / scale):.2e}; at the start A33/M = {added[0, 2] / mass:.2f}"
    )
    assert np.all(np.abs(added[clear]) <= 0.01 * scale)
    # Continuity: the heave added mass follows the immersed volume.
    table = vessel.hydrodynamics
    assert table is not None
    reference = _core.HullSections(vessel.hull(), [0.0, 115.0])
    v0 = fd.hydrostatics(reference, table.drafts[0]).volume
    a = np.array([m[2, 2] for m in table.added_mass_table])
    v = np.array([fd.hydrostatics(reference, t).volume for t in table.drafts])
    slope = max(a[0] / v0, float(np.max(np.abs(np.diff(a) / np.diff(v)))))
    jumps = np.abs(np.diff(added[:, 2]))
    bound = slope * np.abs(np.diff(volume)) * 1.01 + 1e-6 * mass
    assert np.all(jumps <= bound + 1e-3 * np.abs(added[1:, 2]))
