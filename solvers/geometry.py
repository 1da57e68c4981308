"""Rotations (in the plane, and about a coordinate axis in 3-D) and unit vectors, vectorized."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def rotation(angle: ArrayLike) -> NDArray[np.float64]:
    """R(angle): counter-clockwise rotation matrices, shape ``angle.shape + (2, 2)``."""
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def unit(angle: ArrayLike) -> NDArray[np.float64]:
    """(cos angle, sin angle), shape ``angle.shape + (2,)``."""
    a = np.asarray(angle, dtype=float)
    return np.stack([np.cos(a), np.sin(a)], -1)


def rotate(points: ArrayLike, angle: ArrayLike) -> NDArray[np.float64]:
    """Turn ``points`` (..., 2) counter-clockwise by ``angle`` (broadcast)."""
    p = np.asarray(points, dtype=float)
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    return np.stack([c * p[..., 0] - s * p[..., 1], s * p[..., 0] + c * p[..., 1]], -1)


_PLANES = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}
"""The plane each coordinate axis of 3-D space is normal to, in right-handed order."""


def rotation_about(axis: str, angle: ArrayLike) -> NDArray[np.float64]:
    """R_x, R_y or R_z (``axis``): right-handed rotations in 3-D, shape ``angle.shape + (3, 3)``.

    The plane rotation :func:`rotation` acting in the plane normal to ``axis``
    (as in the modified Denavit-Hartenberg transforms R_x(alpha) R_z(theta)).
    """
    i, j = _PLANES[axis]
    r = rotation(angle)
    out = np.zeros((*r.shape[:-2], 3, 3))
    k = 3 - i - j
    out[..., k, k] = 1.0
    out[..., [[i], [j]], [i, j]] = r
    return out
