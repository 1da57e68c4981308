"""Matplotlib figures rendered to SVG without pyplot (thread-safe, no display needed)."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import numpy as np

from service.files import MEDIA_TYPES, File

if TYPE_CHECKING:
    from matplotlib.figure import Figure

SVG = MEDIA_TYPES[".svg"]


def figure(width_in: float = 7.0, height_in: float = 5.0) -> Figure:
    """A new figure not registered with pyplot, so renders in threads do not interfere."""
    from matplotlib.figure import Figure  # here: matplotlib takes ~0.5 s to import

    return Figure(figsize=(width_in, height_in), layout="constrained")


def svg(fig: Figure) -> File:
    """The figure as an SVG file (text kept as text, so it stays searchable)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="svg", metadata={"Date": None})
    return File(buf.getvalue(), SVG)


def zigzag(p: np.ndarray, q: np.ndarray, *, turns: int = 8, width: float = 0.012) -> np.ndarray:
    """A spring drawn from ``p`` to ``q`` (2-D): straight ends, ``turns`` zigzags between."""
    d = q - p
    length = float(np.hypot(*d))
    if length < 1e-9:
        return np.array([p, q])
    t = np.linspace(0.15, 0.85, 2 * turns + 1)
    side = np.array([-d[1], d[0]]) / length
    wiggle = np.where(np.arange(t.size) % 2 == 0, 1.0, -1.0)
    wiggle[[0, -1]] = 0.0
    mid = p[None, :] + t[:, None] * d[None, :] + (width * wiggle)[:, None] * side[None, :]
    return np.vstack([p, mid, q])
