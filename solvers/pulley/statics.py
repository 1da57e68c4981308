r"""Independent check: turn a polygonal pulley, wrap the cable, and measure the torque.

Nothing here uses the synthesis' formulas (no energy balance, no support function,
no moment-arm law). A taut cable fixed to the polygon's first vertex (the last,
when the cable runs the other way) wraps the polygon and leaves it at the vertex
that is extreme as seen from the anchor; its length is the wrapped arc plus the
free segment, the extension follows from the boundary state, the force from the
spring law, and the torque is the cross product of O->tangent vertex with the
cable force. Works in the pulley frame, where the anchor turns by +theta.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from solvers.geometry import rotate

Array = NDArray[np.float64]


def _angles_from(p: Array, v: Array, ref: Array) -> Array:
    """A pseudo-angle of v - p (M, K) from the direction ``ref`` (M, 2): increasing with the
    counter-clockwise angle over (-pi, pi], mapped to (-2, 2] without trigonometry."""
    dx = v[None, :, 0] - p[:, 0, None]
    dy = v[None, :, 1] - p[:, 1, None]
    rx, ry = ref[:, 0, None], ref[:, 1, None]
    c = rx * dy - ry * dx
    s = rx * dx + ry * dy
    return np.copysign(1.0 - s / (np.abs(s) + np.abs(c)), c)


def tangent_vertex(polygon: Array, p: Array, sense: float) -> NDArray[np.intp]:
    """Index of the vertex of a convex polygonal arc extreme as seen from each point ``p``.

    ``sense`` = +1 picks the most counter-clockwise direction (the cable then turns
    the pulley counter-clockwise), -1 the most clockwise. Vectorized over the points:
    argmax over every k-th vertex first, then bisection over the 2k + 1 vertices around the
    winner (the angle seen from p is unimodal along a convex arc), with k = N / 16:
    about 16 + 2 log2(N) work per point instead of N.
    """
    n = len(polygon)
    k = max(n // 16, 1)
    ref = polygon.mean(0)[None, :] - p  # look from p toward the pulley
    coarse_idx = np.arange(0, n, k)
    if coarse_idx[-1] != n - 1:
        coarse_idx = np.append(coarse_idx, n - 1)
    a = sense * _angles_from(p, polygon[coarse_idx], ref)
    j = coarse_idx[np.argmax(a, axis=1)]
    # bisection in [j - k, j + k] for the first vertex after which the view turns back
    lo = np.maximum(j - k, 0)
    hi = np.minimum(j + k, n - 1)
    px, py = np.ascontiguousarray(p[:, 0]), np.ascontiguousarray(p[:, 1])
    vx = np.ascontiguousarray(polygon[:, 0])
    vy = np.ascontiguousarray(polygon[:, 1])
    for _ in range(int(np.ceil(np.log2(2 * k + 2)))):
        mid = (lo + hi) >> 1
        nxt = np.minimum(mid + 1, n - 1)
        ax, ay = vx.take(mid) - px, vy.take(mid) - py
        bx, by = vx.take(nxt) - px, vy.take(nxt) - py
        rising = (sense * (ax * by - ay * bx) > 0) & (mid < hi)
        lo = np.where(rising, mid + 1, lo)
        hi = np.where(rising, hi, mid)
    return lo


def cable(polygon: Array, anchor: Array, theta: Array, sense: float) -> tuple[Array, Array, Array]:
    """Cable geometry at arm angles ``theta`` [rad].

    Returns (tangent vertex [m] (M, 2), unit vector from it toward the anchor (M, 2),
    cable path length from the fixed end to the anchor [m] (M,)), all in the pulley
    frame. The fixed end is vertex 0 for ``sense`` = +1 (the cable wraps
    counter-clockwise from it) and the last vertex for -1.
    """
    p = rotate(anchor, theta)  # the anchor in the pulley frame
    seg = np.hypot(*np.diff(polygon, axis=0).T)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    i = tangent_vertex(polygon, p, sense)
    wrapped = arc[i] if sense > 0 else arc[-1] - arc[i]
    t = polygon[i]
    d = p - t
    free = np.hypot(d[:, 0], d[:, 1])
    return t, d / free[:, None], wrapped + free


def spring_torque(
    polygon: Array,
    anchor: Array,
    theta: Array,
    sense: float,
    boundary: tuple[float, float],
    force: Callable[[Array], Array],
) -> tuple[Array, Array]:
    """The cable's torque about O [N m] (counter-clockwise positive) and the extension x [m].

    The extension is the cable path length minus its value at the boundary angle
    plus the boundary extension (an inextensible cable); the torque is
    :math:`(T - O) \\times F u`. It balances the load when it equals tau (tau turns the
    arm clockwise, the cable's counter-clockwise torque holds it).
    """
    th_b, x_b = boundary
    _, _, length_b = cable(polygon, anchor, np.array([th_b]), sense)
    t, u, length = cable(polygon, anchor, theta, sense)
    x = x_b + length - length_b[0]
    f = force(x)
    torque = f * (t[:, 0] * u[:, 1] - t[:, 1] * u[:, 0])  # F_s r, the left side of eq. (2)
    return torque, x
