r"""Independent check of a spherical chain design: its potential over sampled postures.

The potential is summed from point positions only: each centre of mass P_i and
attachment B_i is carried to the base frame by the transforms of
:mod:`solvers.spherical.kinematics`, and

.. math:: V(\boldsymbol\theta) = \sum_i m_i g P_{iz}
          + \sum_{i\ \mathrm{sprung}} \tfrac12 k_i |\mathbf{B}_i - \mathbf{H}_i|^2 .

Joint torques are central differences of V. Nothing here uses the design formulas
(h = m g / k, the constant energies), so a wrong design shows up as spread and torque.

For round-off, each spring term is split as |B - H|^2 = |B|^2 + |H|^2 - 2 H . B: the
first two are lengths that no rotation changes, so they are added once per link and
the differences (spread, torques) are taken of m g P_z - k H . B alone, whose size
is that of the gravity terms rather than of the (possibly huge) spring energies.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from solvers.geometry import rotate
from solvers.spherical.kinematics import iter_frames

Array = NDArray[np.float64]

STEP = 1e-5
"""Central-difference step in the joint angles [rad]."""


@dataclass(frozen=True)
class PointModel:
    """Masses and springs of one chain, as points fixed in the link frames.

    ``extra_*`` are point masses fixed in link frames (e.g. taken from substituted
    bodies), kept apart from the links so a composition is checked without eqs. (22)-(23).
    """

    twists: Array  # (n,) rad
    masses: Array  # (n,)
    coms: Array  # (n, 3) in the link frames
    rates: Array  # (n,), 0 where unsprung
    attachments: Array  # (n, 3) in the link frames
    base_points: Array  # (n, 3) in the base frame
    gravity: float
    extra_links: NDArray[np.int_] | None = None  # (p,) 0-based link of each point mass
    extra_masses: Array | None = None  # (p,)
    extra_points: Array | None = None  # (p, 3) in that link's frame


def _extra_by_link(model: PointModel) -> dict[int, list[int]]:
    extra: dict[int, list[int]] = {}
    if model.extra_links is not None:
        for p, link in enumerate(model.extra_links):
            extra.setdefault(int(link), []).append(p)
    return extra


def link_energy(
    model: PointModel, i: int, R: Array, extra: dict[int, list[int]], *, lengths: bool = False
) -> tuple[Array, Array | None]:
    """Posture-dependent part of V_i, m_i g P_iz - k_i H_i . B_i (+ extra points), for frames
    R (3, 3, B) of link i (0-based); and |B_i - H_i|^2 when ``lengths``."""
    Pz = model.coms[i] @ R[2]  # height of the centre of mass
    B = np.einsum("rkb,k->rb", R, model.attachments[i])  # attachment, base frame
    H = model.base_points[i]
    # Eqs. (16)-(18) as summed from points: m g P_z + k |B - H|^2 / 2 less k (|B|^2 + |H|^2) / 2.
    V = model.gravity * model.masses[i] * Pz - model.rates[i] * (H @ B)
    if i in extra and model.extra_masses is not None and model.extra_points is not None:
        pts = extra[i]
        z = model.extra_points[pts] @ R[2]  # heights of the extra points, (p, B)
        V = V + model.gravity * (model.extra_masses[pts] @ z)
    if not lengths:
        return V, None
    d = B - H[:, None]
    return V, np.einsum("rb,rb->b", d, d)


def spring_constants(model: PointModel) -> Array:
    """k_i (|B_i|^2 + |H_i|^2) / 2 per link: the part of V_i no posture changes."""
    b2 = np.einsum("ij,ij->i", model.attachments, model.attachments)
    h2 = np.einsum("ij,ij->i", model.base_points, model.base_points)
    return 0.5 * model.rates * (b2 + h2)


def sample_postures(n: int, samples: int, seed: int) -> Array:
    """``samples`` postures with every theta_i uniform in [0, 2 pi): shape (samples, n)."""
    return np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, size=(samples, n))


@dataclass(frozen=True)
class Sampled:
    """What the sampled postures show."""

    link_varying: Array  # (samples, n) posture-dependent part of V_i
    link_constant: Array  # (n,) the part no posture changes
    torque: Array  # (samples, n) dV/dtheta_j by central differences
    spring_length: Array  # (samples, n) |B_i - H_i|

    @property
    def link_energy(self) -> Array:
        """V_i at each sampled posture, (samples, n) [J]."""
        return self.link_varying + self.link_constant


CHUNK = 4096
"""Postures evaluated at once (bounds memory: n frames of 9 x CHUNK floats are kept)."""


def sample(model: PointModel, thetas: Array, *, step: float = STEP) -> Sampled:
    """Potentials, central-difference torques and spring lengths at ``thetas`` (N, n).

    dV/dtheta_j = (V(theta + step e_j) - V(theta - step e_j)) / (2 step). Turning joint
    j moves only links j..n, so both shifted batches start from the unshifted frame
    j - 1 and sum the potentials of links j..n only (the others cancel exactly).
    Postures go in chunks of :data:`CHUNK`.
    """
    parts = [_sample(model, thetas[k : k + CHUNK], step) for k in range(0, len(thetas), CHUNK)]
    return Sampled(
        np.concatenate([p.link_varying for p in parts]),
        parts[0].link_constant,
        np.concatenate([p.torque for p in parts]),
        np.concatenate([p.spring_length for p in parts]),
    )


def _sample(model: PointModel, thetas: Array, step: float) -> Sampled:
    N, n = thetas.shape
    c, s = np.cos(thetas.T), np.sin(thetas.T)  # (n, N)
    extra = _extra_by_link(model)
    V = np.empty((n, N))
    L2 = np.empty((n, N))
    Rs = []
    for i, R in enumerate(iter_frames(model.twists, c, s)):
        v, l2 = link_energy(model, i, R, extra, lengths=True)
        assert l2 is not None
        V[i], L2[i] = v, l2
        Rs.append(R)
    # (cos, sin)(theta_j +- step): (cos, sin) theta_j turned by +-step; row j holds both
    # batches, + then -, for every joint at once.
    turned = rotate(np.stack([c, s], -1), np.array([step, -step])[:, None, None])  # (2, n, N, 2)
    c_shift = turned[..., 0].transpose(1, 0, 2).reshape(n, 2 * N)
    s_shift = turned[..., 1].transpose(1, 0, 2).reshape(n, 2 * N)
    torque = np.empty((N, n))
    for j in range(n):
        cj, sj = c_shift[j], s_shift[j]
        cb = np.concatenate([cj[None], np.tile(c[j + 1 :], 2)])
        sb = np.concatenate([sj[None], np.tile(s[j + 1 :], 2)])
        prev = None if j == 0 else np.concatenate([Rs[j - 1], Rs[j - 1]], axis=-1)
        dV = np.zeros(2 * N)
        for row, R in enumerate(iter_frames(model.twists, cb, sb, start=j, prev=prev)):
            dV += link_energy(model, j + row, R, extra)[0]
        torque[:, j] = (dV[:N] - dV[N:]) / (2.0 * step)
    return Sampled(V.T, spring_constants(model), torque, np.sqrt(L2.T))
