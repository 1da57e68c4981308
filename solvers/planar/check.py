r"""Independent check: point-position energy over random postures, its analytic gradient.

Nothing here uses the stiffness block matrix or the balance equations. Each sampled
posture places every joint, centre of mass and attachment point by walking the link
chain, and the total potential energy is

.. math:: V = \sum_u m_u g\, y_{G_u} + \sum_j \tfrac12 k_j\, |P_{j,v} - P_{j,u}|^2 .

The joint torques are the gradient of this V, taken point by point: turning joint
J(i-1,i) by d phi turns every point P of links i..n rigidly about the joint O_i, so
dP/d phi_i = perp(P - O_i) with perp(x, y) = (-y, x), and

.. math::
    -\partial V/\partial\phi_i = -\sum_{u \ge i} m_u g\,(G_u - O_i)_x
        - \sum_j k_j\,\big([v_j \ge i]\,(P_{j,v} - O_i) - [u_j \ge i]\,(P_{j,u} - O_i)\big)
          \times d_j ,

with d_j = P_{j,v} - P_{j,u} and a x b = a_x b_y - a_y b_x. This is the chain rule on the
same point positions, not the stiffness-matrix formulas, and it keeps its digits where
central differences of V lose them: with stiff springs V is large and nearly constant, so
a difference of two values of V cancels most of its significant figures (issue 13: two
1e6 N/m springs read 5.8e-6 N m by differences where they balance to 1e-10 N m).
The difference route is kept for the tests (``tests/helpers/planar.py``).

Postures are processed in chunks of :data:`CHUNK`, so memory stays bounded whatever the
sample count (issue 17: building all shifted postures at once took 1.9 GB at n = 10,
45 springs, 20k samples).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from schemas.common import Verification
from solvers.geometry import rotate, unit
from solvers.planar.arm import Arm, Pairs
from solvers.verify import residual_verification

Real = NDArray[np.float64]

CHUNK = 2048
"""Postures per chunk: (CHUNK, 45 springs, 2) doubles is 1.5 MB per array."""


@dataclass(frozen=True)
class Springs:
    """Springs as the request or the synthesis gives them (polar attachments, radians)."""

    pairs: Pairs
    k: Real
    a: Real
    alpha: Real
    b: Real
    beta: Real


def sample_joints(n: int, samples: int, seed: int) -> Real:
    """Relative joint angles phi_u of J(u-1,u), u = 2..n, uniform on the full turn, (S, n-1)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(-np.pi, np.pi, size=(samples, n - 1))


def link_angles(arm: Arm, phi: Real) -> Real:
    """Absolute angles theta_u of q_u, shape (S, n+1) by link number (entry 0 unused)."""
    S = phi.shape[0]
    theta = np.zeros((S, arm.n + 1))
    theta[:, 1] = arm.theta1
    theta[:, 2:] = arm.theta1 + np.cumsum(phi, axis=1)
    return theta


def chain_points(arm: Arm, theta: Real) -> tuple[Real, Real, Real]:
    """q_u, proximal joints J(u-1,u) and distal joints J(u,u+1), each (S, n+1, 2)."""
    q = unit(theta)
    q[:, 0] = 0
    step = arm.r[None, :, None] * q  # r_u q_u; the ground's r is 0
    distal = np.cumsum(step, axis=1)
    proximal = distal - step
    return q, proximal, distal


def _ends(arm: Arm, springs: Springs, q: Real, proximal: Real, distal: Real) -> tuple[Real, Real]:
    u = np.array([p[0] for p in springs.pairs])
    v = np.array([p[1] for p in springs.pairs])
    on_u = distal[:, u] + springs.a[None, :, None] * rotate(q[:, u], springs.alpha[None, :])
    on_v = proximal[:, v] + springs.b[None, :, None] * rotate(q[:, v], springs.beta[None, :])
    return on_u, on_v


def attachment_points(arm: Arm, springs: Springs, theta: Real) -> tuple[Real, Real]:
    """World positions of each spring's two ends, each (S, N, 2)."""
    q, proximal, distal = chain_points(arm, theta)
    return _ends(arm, springs, q, proximal, distal)


def _centres(arm: Arm, q: Real, proximal: Real) -> Real:
    """Centres of mass G_u, (S, n+1, 2): s_u along q_u and e_u across it."""
    across = np.stack([-q[..., 1], q[..., 0]], axis=-1)
    com: Real = proximal + arm.s[None, :, None] * q + arm.e[None, :, None] * across
    return com


def potential(arm: Arm, springs: Springs, phi: Real) -> Real:
    """Total potential energy V at each posture [J], shape (S,)."""
    theta = link_angles(arm, phi)
    q, proximal, distal = chain_points(arm, theta)
    com = _centres(arm, q, proximal)
    V: Real = arm.g * np.sum(arm.m[None, 2:] * com[:, 2:, 1], axis=1)
    if springs.pairs:
        on_u, on_v = _ends(arm, springs, q, proximal, distal)
        d = on_v - on_u
        V = V + 0.5 * np.sum(springs.k[None, :] * np.sum(d * d, axis=-1), axis=1)
    return V


def _cross(a: Real, b: Real) -> Real:
    out: Real = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def joint_torques(arm: Arm, springs: Springs, phi: Real) -> Real:
    """Net torque of gravity and springs on each joint, -dV/dphi_u [N m], shape (S, n-1).

    The analytic gradient of :func:`potential` (module docstring). Positive turns link u
    counter-clockwise relative to link u-1; zero when balanced.
    """
    S, J = phi.shape
    theta = link_angles(arm, phi)
    q, proximal, distal = chain_points(arm, theta)
    com = _centres(arm, q, proximal)
    weight = arm.g * arm.m  # (n+1,), entries 0 and 1 (ground) carry no torque
    tau = np.empty((S, J))
    if springs.pairs:
        on_u, on_v = _ends(arm, springs, q, proximal, distal)
        d = on_v - on_u
        kd = springs.k[None, :, None] * d
        u = np.array([p[0] for p in springs.pairs])
        v = np.array([p[1] for p in springs.pairs])
    for j in range(J):
        i = j + 2  # joint J(i-1, i) turns links i..n
        pivot = proximal[:, i]
        t = -np.sum(weight[None, i:] * (com[:, i:, 0] - pivot[:, None, 0]), axis=1)
        if springs.pairs:
            moved_v = v >= i
            moved_u = u >= i
            if np.any(moved_v):
                t -= np.sum(_cross(on_v[:, moved_v] - pivot[:, None], kd[:, moved_v]), axis=1)
            if np.any(moved_u):
                t += np.sum(_cross(on_u[:, moved_u] - pivot[:, None], kd[:, moved_u]), axis=1)
        tau[:, j] = t
    return tau


@dataclass(frozen=True)
class Check:
    """The verification block, the sampled energy, and each spring's length and force range."""

    verification: Verification
    energy_mean: float
    length_min: Real
    length_max: Real
    force_max: Real


def _chunks(phi: Real) -> Iterator[Real]:
    for start in range(0, phi.shape[0], CHUNK):
        yield phi[start : start + CHUNK]


def verify(arm: Arm, springs: Springs, *, samples: int, seed: int, tolerance: float) -> Check:
    """Energy spread and largest joint torque over ``samples`` random postures, chunked."""
    phi = sample_joints(arm.n, samples, seed)
    torques = np.empty_like(phi)
    V = np.empty(samples)
    N = len(springs.pairs)
    lo, hi = np.full(N, np.inf), np.full(N, -np.inf)
    start = 0
    for part in _chunks(phi):
        stop = start + part.shape[0]
        torques[start:stop] = joint_torques(arm, springs, part)
        V[start:stop] = potential(arm, springs, part)
        if N:
            on_u, on_v = attachment_points(arm, springs, link_angles(arm, part))
            lengths = np.linalg.norm(on_v - on_u, axis=-1)
            lo = np.minimum(lo, lengths.min(axis=0))
            hi = np.maximum(hi, lengths.max(axis=0))
        start = stop
    scale = arm.gravity_scale()
    ver = residual_verification(
        torques,
        scale=scale,
        relative_to="largest gravity torque about J12 with the arm stretched horizontally",
        method=(
            f"point-position energy (sum m g y + sum k |d|^2 / 2) at {samples} random postures, "
            "joint torques from its analytic gradient (each joint turns the points beyond it "
            "rigidly), not from the stiffness formulas"
        ),
        tolerance=tolerance,
        energy=V,
        energy_tolerance=tolerance * scale * np.pi * (arm.n - 1),
    )
    return Check(
        verification=ver,
        energy_mean=float(np.mean(V)),
        length_min=lo,
        length_max=hi,
        force_max=springs.k * hi,
    )
