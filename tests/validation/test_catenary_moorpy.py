"""The elastic catenary against MoorPy's ``Catenary.catenary``.

docs/validation.md, "Elastic catenary".

Reference: MoorPy 1.x ``moorpy.Catenary.catenary(XF, ZF, L, EA, W, CB=...)`` (NREL; an adaptation
of Jonkman's FAST v7 catenary routine): the same equations (Jonkman 2007, §2.3.1), solved by its
own damped Newton (``dsolve2``) to an absolute geometric tolerance ``Tol`` (default 1e-6 m: it
stops when |x(H, V) − XF| and |z(H, V) − ZF| are both below Tol). Sign conventions: MoorPy
returns the forces on the ends, (fAH, fAV) at the anchor and (fBH, fBV) = (−H, −V) at the
fairlead; ``info["stiffnessB"]`` is d(H, V)/d(XF, ZF) at its last iterate; ``info["LBot"]``
the length on the seabed.

Tolerances, from MoorPy's own: its (H, V) solves the geometry to within Tol, so to first order
its tensions differ from the exact ones by at most ‖K‖₂ · √2 · Tol, K the line stiffness
(floatdock solves to 1e-11 L, i.e. 1e5× tighter). Each force is asserted within that bound
(times 1.5 for second-order terms), the seabed length within ‖∂L_B/∂(x, z)‖ √2 Tol ≤
(‖K‖₂/w) √2 Tol. The stiffness is MoorPy's analytic Jacobian inverted at its iterate, which is
within Tol of the solution: it changes there by ‖∂K/∂x‖ Tol; over these cases K varies on length
scales ≥ 1e-2 m (the shortest being the elastic stretch of the stiffest near-taut lines), so the
relative agreement must be ≤ 1e-4. Measured maxima are printed (pytest -s).

Known convention differences, excluded (and counted) with their reason:
- slack lines hanging from the fairlead (MoorPy ProfileType 4, floatdock 'hanging_slack'):
  MoorPy sets the horizontal stiffness to 0.01·w to keep its system solver regular; the
  exact value (and floatdock's) is 0. The forces are compared, the K_xx entry is not.
- MoorPy's heuristic in ``eval_func_cat`` that forces a "fully suspended" profile for steep
  near-taut lines even when the anchor would have to pull the line down into the seabed
  (ProfileType 1 with fAV < 0): floatdock lays that end on the seabed instead. Skipped.
- MoorPy's last-resort approximations when its Newton fails (ProfileType −1, −2). Skipped.
Buoyant lines are run in MoorPy with CB = −1e4 and depth = 1e6 (the anchor end "1e4 m above
the seabed" and the surface far away), MoorPy's way of saying "no seabed and no surface
contact" for a line it flips internally.
"""

from __future__ import annotations

import contextlib
import io

import numpy as np
import pytest
from moorpy.Catenary import catenary as moorpy_catenary

from floatdock import _core as floatdock_core

catenary = floatdock_core.catenary

TOL = 1e-6  # MoorPy's default Tol (m)
RNG_SEED = 20240605


def _polar(length: float, ratio: float, angle: float) -> tuple[float, float]:
    return length * ratio * np.cos(angle), length * ratio * np.sin(angle)


def _family(name: str, n: int = 60) -> list[tuple[float, ...]]:
    """Cases (x, z, L, EA, w, C_B) of one family, drawn reproducibly."""
    rng = np.random.default_rng([RNG_SEED, FAMILIES.index(name)])
    u = rng.uniform
    out = []
    for _ in range(n):
        length = u(30.0, 1000.0)
        ea = 10 ** u(7.0, 10.0)
        if name == "suspended":  # steep, nearly straight: no seabed contact
            x, z = _polar(length, u(0.97, 0.999), u(0.5, 1.3))
            out.append((x, z, length, ea, u(50.0, 3000.0), 0.0))
        elif name == "touchdown":
            x, z = _polar(length, u(0.85, 0.99), u(0.03, 0.4))
            out.append((x, z, length, ea, u(50.0, 3000.0), 0.0))
        elif name == "friction":
            x, z = _polar(length, u(0.85, 0.99), u(0.03, 0.4))
            out.append((x, z, length, 10 ** u(6.0, 10.0), u(50.0, 3000.0), u(0.1, 2.0)))
        elif name == "near_taut":  # chord from 0.1 % short of the length to 0.3 % beyond
            x, z = _polar(length, u(0.999, 1.003), u(0.05, 1.4))
            out.append((x, z, length, ea, u(50.0, 3000.0), u(0.0, 1.0)))
        elif name == "buoyant":
            length = u(30.0, 500.0)
            x, z = _polar(length, u(0.6, 0.999), u(0.1, 1.4))
            out.append((x, z, length, ea, -u(10.0, 500.0), 0.0))
    return out


FAMILIES = ["suspended", "touchdown", "friction", "near_taut", "buoyant"]


def _moorpy(x: float, z: float, length: float, ea: float, w: float, cb: float):
    kwargs = {"CB": -1e4, "depth": 1e6} if w < 0 else {"CB": cb}
    with contextlib.redirect_stdout(io.StringIO()):  # MoorPy prints on its retries
        return moorpy_catenary(x, z, length, ea, w, Tol=TOL, MaxIter=100, **kwargs)


@pytest.mark.parametrize("family", FAMILIES)
def test_catenary_matches_moorpy(family: str) -> None:
    """Fairlead and anchor tensions, seabed length and stiffness vs MoorPy, per family."""
    compared, skipped = 0, {}
    worst_force, worst_stiffness, worst_relative = 0.0, 0.0, 0.0
    profiles: dict[str, int] = {}
    for x, z, length, ea, w, cb in _family(family):
        fa_h, fa_v, fb_h, fb_v, info = _moorpy(x, z, length, ea, w, cb)
        kind = info["ProfileType"]
        if isinstance(kind, int) and kind < 0:
            skipped["moorpy_last_resort_approximation"] = (
                skipped.get("moorpy_last_resort_approximation", 0) + 1
            )
            continue
        if kind == 1 and fa_v < 0.0 and w > 0.0:
            skipped["moorpy_anchor_pulls_into_seabed"] = (
                skipped.get("moorpy_anchor_pulls_into_seabed", 0) + 1
            )
            continue
        s = catenary(x, z, length, ea, w, seabed_friction=cb)
        assert s.converged, (x, z, length, ea, w, cb, s.message)
        profiles[s.profile] = profiles.get(s.profile, 0) + 1
        k_moorpy = np.asarray(info["stiffnessB"])
        bound = 1.5 * np.linalg.norm(k_moorpy, 2) * np.sqrt(2.0) * TOL
        deviations = np.abs(
            [s.fairlead_h + fb_h, s.fairlead_v + fb_v, s.anchor_h - fa_h, s.anchor_v - fa_v]
        )
        assert deviations.max() <= bound, (x, z, length, ea, w, cb, deviations, bound)
        worst_force = max(worst_force, deviations.max() / bound)
        worst_relative = max(
            worst_relative, deviations.max() / max(abs(s.fairlead_h), abs(s.fairlead_v))
        )
        if w > 0:
            assert abs(s.seabed_length - info["LBot"]) <= bound / w + 1e-9 * length
        k = np.array(s.stiffness)
        mask = np.ones((2, 2), dtype=bool)
        if s.profile == "hanging_slack":
            mask[0, 0] = False  # MoorPy's 0.01 w regularisation (module docstring)
        stiffness_error = np.abs(k - k_moorpy)[mask].max() / np.abs(k_moorpy).max()
        assert stiffness_error <= 1e-4, (x, z, length, ea, w, cb, k, k_moorpy)
        worst_stiffness = max(worst_stiffness, stiffness_error)
        compared += 1
    print(
        f"\n[ measured ] {family}: {compared} cases {profiles}, skipped {skipped}; "
        f"max |ΔF| / MoorPy bound {worst_force:.3g}; max |ΔF| / max(H, V) {worst_relative:.3g}; "
        f"max |ΔK| / max|K| {worst_stiffness:.3g}"
    )
    assert compared >= 50


def test_stiffness_matches_finite_differences() -> None:
    """Floatdock's analytic stiffness vs central differences of its own solve.

    Central differences at steps h = 1e-5·L and h/2, Richardson-extrapolated (removes the O(h²)
    truncation, which matters for the stiffest near-taut lines); the solves converge to 1e-11·L,
    so differencing noise is ≤ ~1e-6 relative. Cases where a step crosses a profile change are
    skipped. Tolerance 1e-5 relative to the largest entry.
    """

    def central(x, z, length, ea, w, cb, h):
        fd = np.zeros((2, 2))
        crossing = False
        for j, (dx, dz) in enumerate([(h, 0.0), (0.0, h)]):
            p = catenary(x + dx, z + dz, length, ea, w, seabed_friction=cb)
            m = catenary(x - dx, z - dz, length, ea, w, seabed_friction=cb)
            crossing |= p.profile != m.profile
            fd[:, j] = [p.fairlead_h - m.fairlead_h, p.fairlead_v - m.fairlead_v]
        return fd / (2.0 * h), crossing

    worst = 0.0
    for family in FAMILIES:
        for x, z, length, ea, w, cb in _family(family, 30):
            s = catenary(x, z, length, ea, w, seabed_friction=cb)
            h = 1e-5 * length
            fd1, crossing1 = central(x, z, length, ea, w, cb, h)
            fd2, crossing2 = central(x, z, length, ea, w, cb, h / 2)
            if crossing1 or crossing2 or z < h:
                continue
            fd = (4.0 * fd2 - fd1) / 3.0
            error = np.abs(fd - np.array(s.stiffness)).max() / np.abs(fd).max()
            assert error <= 1e-5, (family, x, z, length, ea, w, cb, error)
            worst = max(worst, error)
    print(f"\n[ measured ] stiffness vs central differences: max rel. {worst:.3g}")


def test_fd150_chain_matches_moorpy_at_tight_tolerance() -> None:
    """FD150's chain (docs/reference_dock.md) over its surge range, with MoorPy at Tol = 1e-10 m.

    With MoorPy's tolerance tightened 1e4×, its bound ‖K‖√2·Tol is ~1e-6 N: tensions agree
    to 1e-7 relative (covering the bound and MoorPy's float round-off in its difference forms).
    """
    w = 115.0 * 9.80665 * (1.0 - 1025.0 / 7850.0)
    for x in np.linspace(225.0, 258.0, 12):
        _, _, fb_h, fb_v, _ = moorpy_catenary(x, 33.3, 260.0, 4.93e8, w, Tol=1e-10, MaxIter=200)
        s = catenary(x, 33.3, 260.0, 4.93e8, w)
        scale = max(abs(fb_h), abs(fb_v))
        assert abs(s.fairlead_h + fb_h) <= 1e-7 * scale
        assert abs(s.fairlead_v + fb_v) <= 1e-7 * scale
