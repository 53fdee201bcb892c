"""Free-floating equilibrium of the FD150 U-section across the pontoon-deck step.

Reference: the definition of equilibrium itself, checked independently of the solver — the
displaced volume equals m/ρ, and the centres of buoyancy and gravity lie on one vertical
(their horizontal earth-frame offset vanishes). Both are evaluated with ``fd.hydrostatics`` at
the returned pose and the rotation of docs/conventions.md. The waterplane area jumps from 6000 to
1200 m² at the deck (z = 4.5 m): the cases straddle it with off-centre centres of gravity, so
the deck edge immerses on one side only. Tolerances: volume 1e-9 relative, B–G offset 1e-7 m
(the solver's stopping tests are 1e-11 and 1e-10·L).
"""

from __future__ import annotations

import numpy as np
import pytest

import floatdock as fd

RHO = 1025.0


@pytest.mark.parametrize("draft", [4.2, 4.45, 4.49, 4.51, 4.6, 5.0])
@pytest.mark.parametrize("cog", [(76.0, 0.3, 8.0), (73.0, -0.5, 6.0)])
def test_equilibrium_across_the_deck_step(draft: float, cog: tuple[float, float, float]) -> None:
    hull = fd.Hull.u_dock(150.0, 40.0, 4.5, 4.0, 16.0)
    mass = RHO * fd.hydrostatics(hull, draft).volume
    e = fd.equilibrium(hull, mass, cog)
    assert e.converged, e.message
    h = fd.hydrostatics(hull, e.draft, heel=e.heel, trim=e.trim)
    assert h.volume == pytest.approx(mass / RHO, rel=1e-9)
    rotation = fd.dynamics.rotation_from_heel_trim_yaw(e.heel, e.trim, 0.0)
    offset = rotation @ (np.asarray(h.cob) - np.asarray(cog))
    assert np.hypot(offset[0], offset[1]) < 1e-7
