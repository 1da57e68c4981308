r"""Independent check: total potential energy over postures and its finite differences.

Written from the request's own frames (a plane rotation for the link, complex numbers for
the planar arm, scipy rotations for the sphere), without the Jacobians or torque maps the
fit uses. A spring with free length
:math:`L_0` and initial tension :math:`F_0` pulls with :math:`F(s) = k (s - L_0) + F_0`
for :math:`s \ge L_0`, so its stored energy is

.. math:: E(s) = \int_{L_0}^{s} F\,d\sigma = \tfrac12 k (s - L_0)^2 + F_0 (s - L_0).

The residual joint torque is the central difference of
:math:`U = \sum m g h + \sum E` in each joint value, with step ``h``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from schemas.fit import (
    Attachment,
    FitLink,
    FitPlanarArm,
    LinkAttachment,
    PlanarAttachment,
    SphericalAttachment,
)
from solvers.fit.kinematics import Array
from solvers.fit.mechanism import MechanismModel
from solvers.geometry import rotate

Complex = NDArray[np.complex128]


@dataclass(frozen=True)
class RealSpring:
    """A fitted spring for the check: attachment (request form), k [N/m], L0 [m], F0 [N]."""

    attachment: Attachment
    rate: float
    free_length: float
    initial_tension: float


def _planar_points(mech: FitPlanarArm, q: Array) -> tuple[list[Complex], list[Complex]]:
    """Proximal joints and directions exp(i psi) of links 1..n (complex (S,), per posture).

    Index w is link w + 1; the ground's "proximal joint" is J12 (the origin), as is link 2's.
    """
    S = q.shape[0]
    psi = np.radians(mech.ground_angle_deg) + np.cumsum(q, axis=1)
    direction = [np.full(S, np.exp(1j * np.radians(mech.ground_angle_deg)))]
    joints = [np.zeros(S, dtype=complex), np.zeros(S, dtype=complex)]
    for u in range(len(mech.links)):
        direction.append(np.exp(1j * psi[:, u]))
        if u > 0:
            joints.append(joints[-1] + mech.links[u - 1].length * direction[u])
    return joints, direction


def _positions(
    mech: MechanismModel, q: Array, springs: list[RealSpring]
) -> tuple[Array, list[tuple[Array, Array]]]:
    """Heights of the centres of mass (S, n) and spring end points per spring (S, dim)."""
    S = q.shape[0]
    ends: list[tuple[Array, Array]] = []
    if isinstance(mech, FitLink):
        th = q[:, 0]
        heights = (mech.com * np.cos(th))[:, None]
        for sp in springs:
            att = sp.attachment
            assert isinstance(att, LinkAttachment)
            moving = rotate(np.array(att.point), -th)  # the link turns clockwise by theta
            ends.append((np.broadcast_to(np.array(att.base), (S, 2)), moving))
        return heights, ends
    if isinstance(mech, FitPlanarArm):
        joints, direction = _planar_points(mech, q)
        # com along q_u and com_offset to its left: (com + i offset) q_u in complex form.
        heights = np.stack(
            [
                np.imag(
                    joints[u + 1]
                    + (mech.links[u].com + 1j * mech.links[u].com_offset) * direction[u + 1]
                )
                for u in range(len(mech.links))
            ],
            1,
        )
        for sp in springs:
            att = sp.attachment
            assert isinstance(att, PlanarAttachment)
            u, v = att.between
            ea = att.a * np.exp(1j * np.radians(att.alpha_deg))
            eb = att.b * np.exp(1j * np.radians(att.beta_deg))
            base = joints[0]
            if u > 1:  # a is measured from the distal joint J(u, u+1)
                base = joints[u - 1] + mech.links[u - 2].length * direction[u - 1]
            pa = base + ea * direction[u - 1]
            pb = joints[v - 1] + eb * direction[v - 1]
            ends.append((np.stack([pa.real, pa.imag], 1), np.stack([pb.real, pb.imag], 1)))
        return heights, ends
    frames: list[Rotation] = []
    current = Rotation.identity(S)
    for i, lk in enumerate(mech.links):
        angles = np.stack([np.full(S, np.radians(lk.twist_deg)), q[:, i]], 1)
        step = Rotation.from_euler("XZ", angles)  # intrinsic: R_x(twist) then R_z(theta)
        current = current * step
        frames.append(current)
    heights = np.stack(
        [fr.apply(lk.com)[:, 2] for fr, lk in zip(frames, mech.links, strict=True)], 1
    )
    for sp in springs:
        att = sp.attachment
        assert isinstance(att, SphericalAttachment)
        ends.append(
            (
                np.broadcast_to(np.array(att.base_point), (S, 3)),
                frames[att.link - 1].apply(att.attachment),
            )
        )
    return heights, ends


def spring_lengths(mech: MechanismModel, q: Array, springs: list[RealSpring]) -> Array:
    """|d| (S, m) of every spring at postures ``q`` [rad]."""
    _, ends = _positions(mech, q, springs)
    return (
        np.stack([np.linalg.norm(b - a, axis=1) for a, b in ends], 1)
        if ends
        else np.zeros((q.shape[0], 0))
    )


def potential(
    mech: MechanismModel,
    q: Array,
    springs: list[RealSpring],
    gravity: float,
    *,
    with_springs: bool = True,
) -> Array:
    """Total potential energy U (S,) [J]: gravity from point heights plus spring energies."""
    heights, _ = _positions(mech, q, springs)
    masses = np.array([mech.mass] if isinstance(mech, FitLink) else [lk.mass for lk in mech.links])
    U = gravity * heights @ masses
    if with_springs and springs:
        s = spring_lengths(mech, q, springs)
        k = np.array([sp.rate for sp in springs])
        x = s - np.array([sp.free_length for sp in springs])
        F0 = np.array([sp.initial_tension for sp in springs])
        U = U + (0.5 * k * x**2 + F0 * x).sum(axis=1)
    return U


def torque_by_differences(
    mech: MechanismModel,
    q: Array,
    springs: list[RealSpring],
    gravity: float,
    *,
    with_springs: bool = True,
    h: float = 1e-5,
) -> Array:
    """dU/dq (S, n) [N m] by central differences of :func:`potential` (error O(h^2))."""
    out = np.empty_like(q)
    for j in range(q.shape[1]):
        step = np.zeros(q.shape[1])
        step[j] = h
        up = potential(mech, q + step, springs, gravity, with_springs=with_springs)
        down = potential(mech, q - step, springs, gravity, with_springs=with_springs)
        out[:, j] = (up - down) / (2 * h)
    return out
