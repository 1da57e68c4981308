r"""Frames of a spherical chain, vectorized over postures, and its exact height ranges.

Convention (the contract's "Spherical chain"; eq. 3 of [1]_ with no offsets): frame i
follows frame i-1 by a right-handed rotation about x by **+alpha_i** (the twist before
joint i, ``twist_deg``), then about z by the joint angle theta_i:

.. math:: {}^{i-1}\mathbf{R}_i = \mathbf{R}_x(\alpha_i)\,\mathbf{R}_z(\theta_i), \qquad
          {}^{0}\mathbf{R}_i = \prod_{j=1}^{i} \mathbf{R}_x(\alpha_j)\mathbf{R}_z(\theta_j)

(R_x, R_z: :func:`solvers.geometry.rotation_about`). Eqs. (3), (6) of [1]_ follow this
sign; eqs. (13)-(15) and (C1)-(C3) are the same transforms with the twists after the first
entering as R_x(-alpha). Positions here come from the matrices only, never from the
paper's printed expansions.

References
----------
.. [1] J. Wang, X. Kong, "A geometric approach to the static balancing of mechanisms
   constructed using spherical kinematic chain units", Mech. Mach. Theory 140 (2019).
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]
EZ = np.array([0.0, 0.0, 1.0])


def iter_frames(
    twists: ArrayLike, cos_t: Array, sin_t: Array, *, start: int = 0, prev: Array | None = None
) -> Iterator[Array]:
    r"""Yield ^0R_1, ^0R_2, ... for a batch of B postures, each as an array (3, 3, B).

    ^0R_i = ^0R_{i-1} R_x(alpha_i) R_z(theta_i). Entries are kept as contiguous rows of
    B postures ("structure of arrays") and the product is written out by columns
    R_0, R_1, R_2 of ^0R_{i-1}, with w = cos(alpha) R_1 + sin(alpha) R_2:

    .. math:: R'_0 = c\,R_0 + s\,w, \quad R'_1 = c\,w - s\,R_0, \quad
              R'_2 = \cos\alpha\,R_2 - \sin\alpha\,R_1

    (c, s = cos, sin theta_i): twelve elementwise operations per link, no 3x3 loops.
    This is what makes 1000 postures of a 12-link chain cost milliseconds.

    Parameters
    ----------
    twists : array_like, shape (n,)
        alpha_i [rad].
    cos_t, sin_t : ndarray, shape (n - start, B)
        cos theta_i and sin theta_i, one row per joint from joint ``start`` on.
    start : int, optional
        0-based index of the first frame to yield.
    prev : ndarray, shape (3, 3, B), optional
        ^0R of frame ``start`` - 1 (identity when ``start`` is 0).

    Yields
    ------
    ndarray, shape (3, 3, B)
        ^0R_i (a fresh array each time).
    """
    al = np.asarray(twists, dtype=float)
    B = cos_t.shape[-1]
    if prev is None:
        prev = np.broadcast_to(np.eye(3)[:, :, None], (3, 3, B))
    for row in range(cos_t.shape[0]):
        ca, sa = math.cos(al[start + row]), math.sin(al[start + row])
        c, s = cos_t[row], sin_t[row]
        r0, r1, r2 = prev[:, 0, :], prev[:, 1, :], prev[:, 2, :]
        # Eq. (3) with no offsets, ^0R_i = ^0R_{i-1} R_x(alpha_i) R_z(theta_i), written out
        # by columns on rows of B postures: faster than a batched 3x3 matmul per link.
        w = ca * r1 + sa * r2
        R = np.empty((3, 3, B))
        R[:, 0, :] = c * r0 + s * w
        R[:, 1, :] = c * w - s * r0
        R[:, 2, :] = ca * r2 - sa * r1
        prev = R
        yield R


def frames(twists: ArrayLike, thetas: ArrayLike) -> Array:
    r"""^0R_i for every link and posture.

    Parameters
    ----------
    twists : array_like, shape (n,)
        alpha_i [rad].
    thetas : array_like, shape (..., n)
        Joint angles theta_i [rad], any batch shape.

    Returns
    -------
    ndarray, shape (..., n, 3, 3)
        Rotation from frame i to the base frame.
    """
    th = np.asarray(thetas, dtype=float)
    flat = th.reshape(-1, th.shape[-1]).T
    mats = np.stack(list(iter_frames(twists, np.cos(flat), np.sin(flat))))  # (n, 3, 3, B)
    return np.moveaxis(mats, -1, 0).reshape(*th.shape, 3, 3)


def _angle(u: Array, v: Array) -> float:
    """Angle between two 3-vectors [rad], accurate near 0 and pi."""
    ux, uy, uz = (float(x) for x in u)
    vx, vy, vz = (float(x) for x in v)
    cross = math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
    return math.atan2(cross, ux * vx + uy * vy + uz * vz)


def up_angle_range(v: ArrayLike, twists: ArrayLike, link: int) -> tuple[float, float]:
    r"""Range of the angle between vertical and a vector fixed in frame ``link``.

    Turning v about joint axis i (angle psi to it) while that axis makes the angle
    phi with vertical sweeps angles [|phi - psi|, min(phi + psi, 2 pi - phi - psi)]
    (a spherical triangle). phi itself ranges over the same construction one frame
    down, for the axis direction R_x(alpha_i) e_z fixed in frame i-1; the union over
    a connected phi-interval is an interval. Every joint turns fully.

    Parameters
    ----------
    v : array_like, shape (3,)
        Vector in frame ``link``; must not be zero.
    twists : array_like
        alpha_1..alpha_n [rad].
    link : int
        0-based frame index (0 = frame 1).

    Returns
    -------
    (lo, hi) : tuple of float
        Least and largest angle from +z [rad], 0 <= lo <= hi <= pi.
    """
    al = np.asarray(twists, dtype=float)
    vec = np.asarray(v, dtype=float)
    psi = _angle(vec, EZ)
    axis_prev = np.array([0.0, -math.sin(al[link]), math.cos(al[link])])
    if link == 0:
        a = b = _angle(axis_prev, EZ)
    else:
        a, b = up_angle_range(axis_prev, al, link - 1)
    lo = 0.0 if a <= psi <= b else min(abs(a - psi), abs(b - psi))
    top = math.pi - psi
    hi = (
        math.pi
        if a <= top <= b
        else max(math.pi - abs(math.pi - (a + psi)), math.pi - abs(math.pi - (b + psi)))
    )
    return lo, hi


def height_range(v: ArrayLike, twists: ArrayLike, link: int) -> tuple[float, float]:
    """Lowest and highest z [m] of a point fixed in frame ``link`` (0-based), O at z = 0."""
    vec = np.asarray(v, dtype=float)
    r = float(np.linalg.norm(vec))
    if r == 0.0:
        return 0.0, 0.0
    lo, hi = up_angle_range(vec, twists, link)
    return r * math.cos(hi), r * math.cos(lo)
