r"""Point positions and joint Jacobians of the three mechanisms, vectorized over postures.

Internally every mechanism is a :class:`Chain`: link 0 is the ground (its points are given
in the base frame), links 1..n move, and joint j turns links j..n. A point of a link is
``(link, local)`` with ``local`` in that link's frame.

- planar (Lin 2012): link i has absolute angle :math:`\psi_i = \psi_1 + \sum_{w \le i} \phi_w`
  and its frame has its origin at the proximal joint :math:`J_{i-1,i}`, x along
  :math:`\mathbf q_i`; :math:`\partial \mathbf p / \partial \phi_j = \mathbf E (\mathbf p -
  \mathbf J_j)` with :math:`\mathbf E` the quarter turn.
- spherical (Wang-Kong 2019): :math:`\mathbf R_i = \mathbf R_{i-1} \mathbf R_x(\gamma_i)
  \mathbf R_z(\theta_i)`, all axes through O, so :math:`\partial \mathbf p / \partial \theta_j =
  \mathbf z_j \times \mathbf p`.

Gravity points along -y (planar) or -z (spherical); the potential is :math:`\sum m g\, h`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from solvers.geometry import rotation, rotation_about

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Chain:
    """A serial chain: kind, joint-variable map and link inertia, in internal units (rad, m).

    The request's joint variable q relates to the internal angle by
    ``phi = sign * q``; torques with respect to q are ``sign * dU/dphi``.
    """

    kind: str  # "planar" or "spherical"
    masses: Array  # (n,)
    coms: Array  # (n, dim), in link frames
    gravity: float
    lengths: Array | None = None  # planar: (n,) joint-to-joint lengths r_i
    psi1: float = 0.0  # planar: direction of the ground vector q_1
    twists: Array | None = None  # spherical: (n,) twist before each joint
    sign: float = 1.0

    @property
    def n(self) -> int:
        return int(self.masses.shape[0])

    @property
    def dim(self) -> int:
        return 2 if self.kind == "planar" else 3


@dataclass(frozen=True)
class Pose:
    """Link frames at S postures: rotations (S, n, dim, dim) and origins (S, n, dim)."""

    rot: Array
    origin: Array

    @property
    def count(self) -> int:
        return int(self.rot.shape[0])


def pose(chain: Chain, q: Array) -> Pose:
    """Frames of links 1..n at joint values ``q`` (S, n) [rad], in the request's convention."""
    phi = chain.sign * np.atleast_2d(np.asarray(q, dtype=float))
    S, n = phi.shape
    if chain.kind == "planar":
        assert chain.lengths is not None
        psi = chain.psi1 + np.cumsum(phi, axis=1)
        rot = rotation(psi)  # Lin 2012, eq. (3)
        step = chain.lengths[None, :, None] * rot[..., 0]  # r_i q_i, q_i = R(psi_i) e_x
        origin = np.concatenate([np.zeros((S, 1, 2)), np.cumsum(step, axis=1)[:, :-1]], axis=1)
        return Pose(rot, origin)
    assert chain.twists is not None
    rot = np.empty((S, n, 3, 3))
    current = np.broadcast_to(np.eye(3), (S, 3, 3))
    twist = rotation_about("x", chain.twists)  # (n, 3, 3)
    turn = rotation_about("z", phi)  # (S, n, 3, 3)
    for i in range(n):
        current = current @ twist[i] @ turn[:, i]
        rot[:, i] = current
    return Pose(rot, np.zeros((S, n, 3)))


def point(frames: Pose, link: int, local: Array) -> Array:
    """Positions (S, dim) of the point ``local`` of ``link`` (0 = ground, base frame)."""
    local = np.asarray(local, dtype=float)
    if link == 0:
        return np.broadcast_to(local, (frames.count, local.shape[0])).copy()
    i = link - 1
    return frames.origin[:, i] + frames.rot[:, i] @ local


def point_jacobian(chain: Chain, frames: Pose, link: int, position: Array) -> Array:
    """d position / d q (S, n, dim) for a point of ``link`` already at ``position`` (S, dim)."""
    S, n, dim = frames.count, chain.n, chain.dim
    jac = np.zeros((S, n, dim))
    for j in range(link):  # joints 1..link move the point
        if chain.kind == "planar":
            rel = position - frames.origin[:, j]
            jac[:, j, 0], jac[:, j, 1] = -rel[:, 1], rel[:, 0]
        else:
            axis = frames.rot[:, j, :, 2]
            jac[:, j] = np.cross(axis, position)
    return chain.sign * jac


def up(chain: Chain) -> Array:
    """The unit vector against gravity."""
    return np.array([0.0, 1.0]) if chain.kind == "planar" else np.array([0.0, 0.0, 1.0])


def gravity_gradient(chain: Chain, frames: Pose) -> Array:
    r"""dU_g/dq (S, n) [N m]: the torque each joint must supply to hold the unsprung chain.

    .. math:: \frac{\partial U_g}{\partial q_j} = \sum_i m_i g\,
       \mathbf e_{up}^T \frac{\partial \mathbf p_i}{\partial q_j}
    """
    total = np.zeros((frames.count, chain.n))
    e = up(chain)
    for i in range(chain.n):
        p = point(frames, i + 1, chain.coms[i])
        total += chain.masses[i] * chain.gravity * (point_jacobian(chain, frames, i + 1, p) @ e)
    return total
