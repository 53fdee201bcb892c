"""An independent static solver for two Timoshenko beams joined by block springs.

The reference of ``tests/validation/test_flexible_vessel_on_blocks.py`` (written for the tests,
sharing nothing with the engine's beam, ``cpp/src/structure/beam_model.cpp``): two beams in
the vertical plane, free–free, small displacements, solved for their **total** vertical
displacement W(x) (the rigid heave and pitch included, + up), each beam

- loaded by piecewise-linear distributed loads q(x) (N/m, + up: weights, buoyancy at a
  reference draught) and point loads (N, + up);
- optionally on a Winkler foundation, a reaction −k(x) W(x) (k in N/m², piecewise constant:
  ρ g B_wl for a floating box, whose buoyancy is linear in the immersion);

and the two joined by springs (the docking blocks) between beam a's x_i and beam b's s_i with an
initial gap g_i: the penetration δ_i = W_a(x_i) − W_b(s_i) − g_i, a force F(δ_i) pushing beam a
down and beam b up, F = 0 for δ ≤ 0 (the contact set is iterated), linear F = k δ or the
bilinear law of a crushing wood cap (k up to the crushing force F_c, k_c beyond).

**Method.** A finite-element discretisation of the continuous problem with two-node Timoshenko
elements of linear deflection and linear rotation, the bending energy ½ ∫ EI θ'² integrated
exactly and the shear energy ½ ∫ GA (W' − θ)² with one Gauss point (selective reduced
integration: free of shear locking in the slender limit; Hughes, Taylor & Kanoknukulchai 1977),
the foundation ½ ∫ k W² and the loads integrated exactly for the linear interpolation. The
mesh has a node at every break of the inputs (sections, foundation, loads, point loads, springs,
supports and requested output points) and elements no longer than ``h``; nodal deflections
converge as h² to the continuous solution (checked against closed forms and by halving h in
``tests/validation/test_two_beam_reference.py``). This is a different discretisation from the
engine's (exact interdependent-interpolation elements on the slab stations) so that the two
agree only through the continuous solution.

The shear force and bending moment are not taken from the element rotations but from the
statics of the free body aft of the cut, V(x) = Σ (loads aft of x), M(x) = Σ (loads aft of x)
× lever (sagging positive, as the engine's convention), with the foundation reaction of the
discrete W; for a free–free beam the FE solution is in exact global equilibrium, so M vanishes
at both ends (to round-off).

Sign conventions: W, loads + up; θ = W' − γ; M sagging positive (EI θ'); V the net upward load
aft of the cut.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


@dataclass
class Beam:
    """One beam's inputs (SI). Pieces are ``(x0, x1, ...)`` tuples; positions in its own x.

    ``sections``: ``(x0, x1, EI, GA)`` covering ``[x_start, x_end]`` (N m², N; GA = G k A, the
    shear stiffness, finite; an Euler–Bernoulli beam is the limit of a large GA).
    ``foundation``: ``(x0, x1, k)``
    (N/m²). ``loads``: ``(x0, x1, q0, q1)``, q linear from q0 at x0 to q1 at x1 (N/m, + up).
    ``points``: ``(x, F)`` (N, + up). ``supports``: x where W = 0 (pinned; the closed-form
    tests). ``outputs``: x that must be nodes (the points at which results are compared).
    """

    x_start: float
    x_end: float
    sections: Sequence[tuple[float, float, float, float]]
    foundation: Sequence[tuple[float, float, float]] = ()
    loads: Sequence[tuple[float, float, float, float]] = ()
    points: Sequence[tuple[float, float]] = ()
    supports: Sequence[float] = ()
    outputs: Sequence[float] = ()


@dataclass
class Spring:
    """A block between beam a at ``x_a`` and beam b at ``x_b`` (N/m, m).

    δ = W_a(x_a) − W_b(x_b) − gap; F(δ) = 0 for δ ≤ 0 and k δ (``crushing_force`` None: linear
    throughout); with a crushing force F_c (N), δ_k = F_c / k, F = F_c + k_c (δ − δ_k) beyond
    the knee, and over a band δ_k ± ``knee_half_width`` (m, 0: a sharp knee) the stiffness
    blends linearly from k to k_c, F = k δ + (k_c − k) u² / (4 h), u = δ − (δ_k − h) (the C¹
    knee of docs/physics.md §4).
    """

    x_a: float
    x_b: float
    stiffness: float
    gap: float = 0.0
    crushed_stiffness: float | None = None
    crushing_force: float | None = None
    knee_half_width: float = 0.0

    def branch(self, delta: float) -> int:
        """0 open, 1 elastic, 2 crushed, 3 in the knee's band."""
        if not delta > 0.0:
            return 0
        if self.crushing_force is None or self.crushed_stiffness is None:
            return 1
        knee, h = self.crushing_force / self.stiffness, self.knee_half_width
        if delta < knee - h:
            return 1
        if delta >= knee + h:
            return 2
        return 3

    def force(self, delta: float) -> tuple[float, float]:
        """The force (N, compression) and its slope dF/dδ (N/m) at penetration δ."""
        b = self.branch(delta)
        if b == 0:
            return 0.0, 0.0
        if b == 1:
            return self.stiffness * delta, self.stiffness
        assert self.crushing_force is not None and self.crushed_stiffness is not None
        k, kc, h = self.stiffness, self.crushed_stiffness, self.knee_half_width
        knee = self.crushing_force / k
        if b == 2:
            return self.crushing_force + kc * (delta - knee), kc
        u = delta - (knee - h)
        return k * delta + (kc - k) * u * u / (4.0 * h), k + (kc - k) * u / (2.0 * h)


@dataclass
class _Mesh:
    beam: Beam
    nodes: np.ndarray
    ei: np.ndarray = field(init=False)
    ga: np.ndarray = field(init=False)
    k: np.ndarray = field(init=False)
    q: np.ndarray = field(init=False)  # (elements, 2): the load at the element's two ends

    def __post_init__(self) -> None:
        x = self.nodes
        b = self.beam
        a, c = x[:-1], x[1:]
        mid = 0.5 * (a + c)
        n = len(mid)
        self.ei = np.full(n, np.nan)
        self.ga = np.full(n, np.nan)
        self.k = np.zeros(n)
        self.q = np.zeros((n, 2))
        for x0, x1, ei, ga in b.sections:
            inside = (mid >= x0) & (mid <= x1)
            self.ei[inside], self.ga[inside] = ei, ga
        if np.isnan(self.ei).any():
            raise ValueError("the sections do not cover the beam")
        for x0, x1, k in b.foundation:
            self.k[(mid >= x0) & (mid <= x1)] += k
        for x0, x1, q0, q1 in b.loads:
            if x1 > x0:
                inside = (mid >= x0) & (mid <= x1)
                slope = (q1 - q0) / (x1 - x0)
                self.q[inside, 0] += q0 + slope * (a[inside] - x0)
                self.q[inside, 1] += q0 + slope * (c[inside] - x0)

    def node(self, x: float) -> int:
        j = int(np.argmin(np.abs(self.nodes - x)))
        if abs(self.nodes[j] - x) > 1e-9 * max(1.0, abs(x)):
            raise ValueError(f"x = {x:g} m is not a node")
        return j


def _mesh(beam: Beam, extra: Sequence[float], h: float) -> _Mesh:
    breaks = {beam.x_start, beam.x_end}
    for s in beam.sections:
        breaks.update(s[:2])
    for f in beam.foundation:
        breaks.update(f[:2])
    for q in beam.loads:
        breaks.update(q[:2])
    breaks.update(p[0] for p in beam.points)
    breaks.update(beam.supports)
    breaks.update(beam.outputs)
    breaks.update(extra)
    pts = np.array(sorted(b for b in breaks if beam.x_start <= b <= beam.x_end))
    # merge breaks closer than 1e-9 m
    keep = [pts[0]]
    for p in pts[1:]:
        if p - keep[-1] > 1e-9:
            keep.append(p)
    pts = np.array(keep)
    nodes = [pts[0]]
    for a, c in itertools.pairwise(pts):
        m = max(1, int(np.ceil((c - a) / h - 1e-9)))
        nodes.extend(np.linspace(a, c, m + 1)[1:])
    return _Mesh(beam, np.array(nodes))


def _assemble(mesh: _Mesh) -> tuple[sp.coo_matrix, np.ndarray]:
    """Stiffness (2 DOFs per node: W, θ) and the load vector of one beam."""
    x = mesh.nodes
    n = len(x) - 1
    length = np.diff(x)
    ke = np.zeros((n, 4, 4))
    # bending: ½ ∫ EI θ'² with θ linear (exact)
    bend = mesh.ei / length
    ke[:, 1, 1] += bend
    ke[:, 3, 3] += bend
    ke[:, 1, 3] -= bend
    ke[:, 3, 1] -= bend
    # shear, one Gauss point: γ = (W2 − W1)/l − (θ1 + θ2)/2
    bvec = np.stack([-1.0 / length, -0.5 * np.ones(n), 1.0 / length, -0.5 * np.ones(n)], axis=1)
    ke += (mesh.ga * length)[:, None, None] * bvec[:, :, None] * bvec[:, None, :]
    # foundation: ½ ∫ k W² with W linear (exact)
    kf = mesh.k * length / 6.0
    ke[:, 0, 0] += 2.0 * kf
    ke[:, 2, 2] += 2.0 * kf
    ke[:, 0, 2] += kf
    ke[:, 2, 0] += kf
    dofs = 2 * np.arange(n)[:, None] + np.arange(4)[None, :]
    rows = np.repeat(dofs, 4, axis=1).ravel()
    cols = np.tile(dofs, (1, 4)).ravel()
    size = 2 * (n + 1)
    f = np.zeros(size)
    qa, qb = mesh.q[:, 0], mesh.q[:, 1]
    np.add.at(f, 2 * np.arange(n), length * (2.0 * qa + qb) / 6.0)
    np.add.at(f, 2 * np.arange(n) + 2, length * (qa + 2.0 * qb) / 6.0)
    for px, pf in mesh.beam.points:
        f[2 * mesh.node(px)] += pf
    return sp.coo_matrix((ke.ravel(), (rows, cols)), shape=(size, size)), f


@dataclass
class BeamResult:
    """One beam's solution on its mesh.

    Nodes x, total deflection W, rotation θ, shear force V and bending moment M at the nodes
    (V just aft of the node's point loads: V(x⁻)).
    """

    x: np.ndarray
    w: np.ndarray
    theta: np.ndarray
    shear: np.ndarray
    moment: np.ndarray

    def at(self, values: np.ndarray, xs: Sequence[float]) -> np.ndarray:
        """``values`` (one per node) at the nodes ``xs`` (which must be nodes)."""
        idx = [int(np.argmin(np.abs(self.x - p))) for p in xs]
        for i, p in zip(idx, xs, strict=True):
            if abs(self.x[i] - p) > 1e-6:
                raise ValueError(f"x = {p:g} m is not a node of the reference mesh")
        return values[idx]

    def deflection(self, xs: Sequence[float]) -> np.ndarray:
        """Total deflection W (m, + up) at the nodes ``xs``."""
        return self.at(self.w, xs)

    def chord_deflection(self, xs: Sequence[float]) -> np.ndarray:
        """W relative to the chord through the beam's ends (m, + up)."""
        x0, x1 = self.x[0], self.x[-1]
        chord = self.w[0] + (self.w[-1] - self.w[0]) * (np.asarray(xs) - x0) / (x1 - x0)
        return self.deflection(xs) - chord

    def bending_moment(self, xs: Sequence[float]) -> np.ndarray:
        """M (N m, sagging positive) at the nodes ``xs``."""
        return self.at(self.moment, xs)


@dataclass
class Solution:
    """Both beams' solutions, and each spring's force (N, compression) and penetration (m)."""

    a: BeamResult
    b: BeamResult | None
    spring_force: np.ndarray  # N, compression, one per spring
    penetration: np.ndarray  # m
    iterations: int


def _statics(
    mesh: _Mesh, w: np.ndarray, point_loads: dict[int, float]
) -> tuple[np.ndarray, np.ndarray]:
    """V(x_j⁻) and M(x_j) at every node from the loads aft of the cut.

    Exact for the linear distributed loads of each element: the applied q and the foundation
    reaction −k W.
    """
    x = mesh.nodes
    n = len(x)
    shear = np.zeros(n)
    moment = np.zeros(n)
    v = point_loads.get(0, 0.0)
    m = 0.0
    for e in range(n - 1):
        length = x[e + 1] - x[e]
        qa = mesh.q[e, 0] - mesh.k[e] * w[e]
        qb = mesh.q[e, 1] - mesh.k[e] * w[e + 1]
        m += v * length + length * length * (2.0 * qa + qb) / 6.0
        v += 0.5 * length * (qa + qb)
        shear[e + 1] = v
        moment[e + 1] = m
        v += point_loads.get(e + 1, 0.0)
    return shear, moment


def solve(
    beam_a: Beam,
    beam_b: Beam | None = None,
    springs: Sequence[Spring] = (),
    h: float = 0.25,
    max_iterations: int = 100,
    initial_gap: float = 1e-3,
) -> Solution:
    """The static solution (see the module docstring). ``h``: the longest element (m).

    The springs' laws are piecewise linear: for a guess of each spring's branch (open, elastic,
    crushed) the problem is linear and solved exactly; the guess, starting with the springs
    whose gap is at most ``initial_gap`` (m) elastic and the others open, is replaced by the
    branches of that solution until they agree (an active-set iteration; RuntimeError if the
    set cycles); a spring inside its knee's band is linearised at the last iterate (Newton).
    """
    if springs and beam_b is None:
        raise ValueError("springs join two beams; expected beam_b")
    mesh_a = _mesh(beam_a, [s.x_a for s in springs], h)
    ka, fa = _assemble(mesh_a)
    na = 2 * len(mesh_a.nodes)
    if beam_b is not None:
        mesh_b = _mesh(beam_b, [s.x_b for s in springs], h)
        kb, fb = _assemble(mesh_b)
        k0 = sp.block_diag([ka, kb]).tocsr()
        f0 = np.concatenate([fa, fb])
    else:
        mesh_b = None
        k0 = ka.tocsr()
        f0 = fa
    size = k0.shape[0]
    ia = np.array([2 * mesh_a.node(s.x_a) for s in springs], dtype=int)
    ib = (
        np.array([na + 2 * mesh_b.node(s.x_b) for s in springs], dtype=int)
        if mesh_b is not None
        else np.zeros(0, dtype=int)
    )
    fixed = [2 * mesh_a.node(p) for p in beam_a.supports]
    if beam_b is not None and mesh_b is not None:
        fixed += [na + 2 * mesh_b.node(p) for p in beam_b.supports]
    free = np.setdiff1d(np.arange(size), np.array(fixed, dtype=int))

    def penetration(u: np.ndarray) -> np.ndarray:
        w_b = u[ib] if mesh_b is not None else np.zeros(len(springs))
        return u[ia] - w_b - np.array([sp_.gap for sp_ in springs])

    def branches(delta: np.ndarray) -> tuple[int, ...]:
        return tuple(sp_.branch(d) for d, sp_ in zip(delta, springs, strict=True))

    # Each branch but the knee's band is affine, F = s δ + c: for a given set of branches the
    # problem is linear and solved exactly, and the set is updated from the solution until it
    # repeats. A spring in the band is linearised at the last iterate (Newton) and the
    # iteration goes on until the displacements settle as well.
    u = np.zeros(size)
    state = tuple(1 if sp_.gap <= initial_gap else 0 for sp_ in springs)
    seen: set[tuple[int, ...]] = set()
    iterations = 0
    last_change = np.inf
    for it in range(max_iterations):
        iterations = it + 1
        delta = penetration(u)
        rows, cols, vals = [], [], []
        rhs = f0.copy()
        for i, (branch, sp_) in enumerate(zip(state, springs, strict=True)):
            if branch == 0:
                continue
            if branch == 1:
                slope, const = sp_.stiffness, 0.0
            elif branch == 2:
                assert sp_.crushing_force is not None and sp_.crushed_stiffness is not None
                slope = sp_.crushed_stiffness
                const = sp_.crushing_force - slope * sp_.crushing_force / sp_.stiffness
            else:  # the band: the tangent at the last iterate (clamped into the band)
                knee = sp_.crushing_force / sp_.stiffness  # type: ignore[operator]
                d0 = min(max(delta[i], knee - sp_.knee_half_width), knee + sp_.knee_half_width)
                f_0, slope = sp_.force(d0)
                const = f_0 - slope * d0
            # F = slope (W_a − W_b − gap) + const: +F on a's W, −F on b's.
            offset = const - slope * sp_.gap
            rows.append(ia[i])
            cols.append(ia[i])
            vals.append(slope)
            rhs[ia[i]] -= offset
            if mesh_b is not None:
                rows += [ib[i], ia[i], ib[i]]
                cols += [ib[i], ib[i], ia[i]]
                vals += [slope, -slope, -slope]
                rhs[ib[i]] += offset
        matrix = (k0 + sp.coo_matrix((vals, (rows, cols)), shape=(size, size))).tocsc()
        previous = u
        u = np.zeros(size)
        u[free] = spla.spsolve(matrix[free][:, free], rhs[free])
        new = branches(penetration(u))
        banded = 3 in new
        change = float(np.max(np.abs(u - previous)))
        # Newton's steps fall quadratically until round-off: stop at 1e-10 of |u| or when a
        # step stops falling (the round-off floor of the stiff system).
        settled = change <= 1e-10 * np.max(np.abs(u)) or change >= 0.5 * last_change
        last_change = change
        if new == state and (not banded or settled):
            break
        if new != state and new in seen and not banded:
            raise RuntimeError("the contact set cycles; no static solution found")
        seen.add(state)
        state = new
    else:
        raise RuntimeError(f"the springs' branches did not settle in {max_iterations} iterations")
    delta = penetration(u)
    force = np.array([sp_.force(d)[0] for d, sp_ in zip(delta, springs, strict=True)])

    def result(mesh: _Mesh, offset: int, sign: float, index: np.ndarray) -> BeamResult:
        w = u[offset : offset + 2 * len(mesh.nodes) : 2]
        theta = u[offset + 1 : offset + 2 * len(mesh.nodes) : 2]
        points: dict[int, float] = {}
        for px, pf in mesh.beam.points:
            j = mesh.node(px)
            points[j] = points.get(j, 0.0) + pf
        for i in range(len(springs)):
            j = (index[i] - offset) // 2
            points[j] = points.get(j, 0.0) + sign * force[i]
        # reactions of the supports: the residual of the converged equations at their W DOF
        if mesh.beam.supports:
            full = k0 @ u - f0
            for i in range(len(springs)):
                full[ia[i]] += force[i]
                if mesh_b is not None:
                    full[ib[i]] -= force[i]
            for p in mesh.beam.supports:
                j = mesh.node(p)
                points[j] = points.get(j, 0.0) + full[offset + 2 * j]
        shear, moment = _statics(mesh, w, points)
        return BeamResult(mesh.nodes, w.copy(), theta.copy(), shear, moment)

    ra = result(mesh_a, 0, -1.0, ia)
    rb = result(mesh_b, na, 1.0, ib) if mesh_b is not None else None
    return Solution(ra, rb, force, delta, iterations)
