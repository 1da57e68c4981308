"""Plane rotations and unit vectors, vectorized over angles."""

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
