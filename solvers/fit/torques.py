r"""Spring torques as linear maps of (k, k L0, F0) over sampled postures.

A spring between the points P and Q, of length :math:`s = |\mathbf d|`,
:math:`\mathbf d = \mathbf Q - \mathbf P`, pulls with :math:`F = k (s - L_0) + F_0`. Its
contribution to the joint torque that holds the mechanism (dU/dq) is

.. math:: \tau_j = F \frac{\mathbf d^T}{s} \Big(\frac{\partial \mathbf Q}{\partial q_j}
   - \frac{\partial \mathbf P}{\partial q_j}\Big)
   = k\, h_j + (F_0 - k L_0)\, g_j,
   \qquad h_j = \mathbf d^T \Delta\mathbf J_j,\; g_j = h_j / s

so, for fixed attachments, every joint torque is linear in the stiffness k and in the
preload terms p = k L0 and F0 (which enter only as F0 - p; the bounds tell them apart).
A zero-free-length spring is the case p = F0 = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from solvers.fit.kinematics import Array, Chain, gravity_gradient, point, point_jacobian, pose


@dataclass(frozen=True)
class Ends:
    """The two attachment points of one spring: (link, local point) each; link 0 = ground."""

    link_p: int
    local_p: Array
    link_q: int
    local_q: Array


@dataclass(frozen=True)
class TorqueMaps:
    """Gravity torque and per-spring unit torque maps at S postures of an n-joint chain.

    ``gravity`` (S, n); ``k_map`` (S, n, m) the torque per unit k at zero preload (h);
    ``c_map`` (S, n, m) the torque per newton of F0 - k L0 (g); ``lengths`` (S, m).
    """

    gravity: Array
    k_map: Array
    c_map: Array
    lengths: Array

    def residual(self, k: Array, c: Array) -> Array:
        """Residual joint torque (S, n) [N m] for rates k and c = F0 - k L0 [N]."""
        return self.gravity + self.k_map @ k + self.c_map @ c


def torque_maps(chain: Chain, q: Array, springs: list[Ends]) -> TorqueMaps:
    """The maps of :class:`TorqueMaps` at joint values ``q`` (S, n) [rad]."""
    frames = pose(chain, q)
    S, n, m = frames.count, chain.n, len(springs)
    k_map = np.zeros((S, n, m))
    c_map = np.zeros((S, n, m))
    lengths = np.zeros((S, m))
    for c, e in enumerate(springs):
        P = point(frames, e.link_p, e.local_p)
        Q = point(frames, e.link_q, e.local_q)
        d = Q - P
        s = np.linalg.norm(d, axis=1)
        dJ = point_jacobian(chain, frames, e.link_q, Q) - point_jacobian(chain, frames, e.link_p, P)
        h = np.einsum("sd,snd->sn", d, dJ)
        k_map[:, :, c] = h
        # A spring of zero length has no direction; its preload torque is taken as zero there.
        c_map[:, :, c] = np.divide(h, s[:, None], out=np.zeros_like(h), where=s[:, None] > 1e-12)
        lengths[:, c] = s
    return TorqueMaps(gravity_gradient(chain, frames), k_map, c_map, lengths)


def lengths_at(chain: Chain, q: Array, springs: list[Ends]) -> Array:
    """Spring lengths |d| (S, m) at joint values ``q`` (S, n) [rad]."""
    frames = pose(chain, q)
    out = np.zeros((frames.count, len(springs)))
    for c, e in enumerate(springs):
        d = point(frames, e.link_q, e.local_q) - point(frames, e.link_p, e.local_p)
        out[:, c] = np.linalg.norm(d, axis=1)
    return out
