r"""Independent check: point-position energy over random postures, finite-difference torques.

Nothing here uses the stiffness block matrix or the balance equations. Each sampled
posture places every joint, centre of mass and attachment point by walking the link
chain, and the total potential energy is

.. math:: V = \sum_u m_u g\, y_{G_u} + \sum_j \tfrac12 k_j\, |P_{j,v} - P_{j,u}|^2 .

The joint torques are central differences of V in the relative joint angles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from schemas.common import Verification
from solvers.geometry import rotate, unit
from solvers.planar.arm import Arm, Pairs
from solvers.verify import residual_verification

Real = NDArray[np.float64]

STEP = 1e-5
"""Finite-difference step [rad]: balances truncation (h^2) against round-off (eps/h)."""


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


def attachment_points(arm: Arm, springs: Springs, theta: Real) -> tuple[Real, Real]:
    """World positions of each spring's two ends, each (S, N, 2)."""
    q, proximal, distal = chain_points(arm, theta)
    u = np.array([p[0] for p in springs.pairs])
    v = np.array([p[1] for p in springs.pairs])
    on_u = distal[:, u] + springs.a[None, :, None] * rotate(q[:, u], springs.alpha[None, :])
    on_v = proximal[:, v] + springs.b[None, :, None] * rotate(q[:, v], springs.beta[None, :])
    return on_u, on_v


def potential(arm: Arm, springs: Springs, phi: Real) -> Real:
    """Total potential energy V at each posture [J], shape (S,)."""
    theta = link_angles(arm, phi)
    q, proximal, _ = chain_points(arm, theta)
    across = np.stack([-q[..., 1], q[..., 0]], axis=-1)
    com = proximal + arm.s[None, :, None] * q + arm.e[None, :, None] * across
    V = arm.g * np.sum(arm.m[None, 2:] * com[:, 2:, 1], axis=1)
    if springs.pairs:
        on_u, on_v = attachment_points(arm, springs, theta)
        d = on_v - on_u
        V = V + 0.5 * np.sum(springs.k[None, :] * np.sum(d * d, axis=-1), axis=1)
    return V


def joint_torques(arm: Arm, springs: Springs, phi: Real) -> Real:
    """Net torque of gravity and springs on each joint, -dV/dphi_u [N m], shape (S, n-1).

    Positive turns link u counter-clockwise relative to link u-1; zero when balanced.
    """
    S, J = phi.shape
    shifted = np.repeat(phi[None], 2 * J, axis=0)
    for i in range(J):
        shifted[2 * i, :, i] += STEP
        shifted[2 * i + 1, :, i] -= STEP
    V = potential(arm, springs, shifted.reshape(-1, J)).reshape(2 * J, S)
    return -(V[0::2] - V[1::2]).T / (2 * STEP)


@dataclass(frozen=True)
class Check:
    """The verification block, the sampled energy, and each spring's length and force range."""

    verification: Verification
    energy_mean: float
    length_min: Real
    length_max: Real
    force_max: Real


def verify(
    arm: Arm, springs: Springs, *, samples: int, seed: int, tolerance: float
) -> Check:
    """Energy spread and largest joint torque over ``samples`` random postures."""
    phi = sample_joints(arm.n, samples, seed)
    torques = joint_torques(arm, springs, phi)
    V = potential(arm, springs, phi)
    scale = arm.gravity_scale()
    on_u, on_v = attachment_points(arm, springs, link_angles(arm, phi))
    lengths = np.linalg.norm(on_v - on_u, axis=-1)
    ver = residual_verification(
        torques,
        scale=scale,
        relative_to="largest gravity torque about J12 with the arm stretched horizontally",
        method=(
            f"point-position energy (sum m g y + sum k |d|^2 / 2) at {samples} random postures, "
            "joint torques by central differences of it in the joint angles"
        ),
        tolerance=tolerance,
        energy=V,
        energy_tolerance=tolerance * scale * np.pi * (arm.n - 1),
    )
    return Check(
        verification=ver,
        energy_mean=float(np.mean(V)),
        length_min=lengths.min(axis=0),
        length_max=lengths.max(axis=0),
        force_max=springs.k * lengths.max(axis=0),
    )
