"""Matplotlib figures rendered to SVG without pyplot (thread-safe, no display needed)."""

from __future__ import annotations

import io

from matplotlib.figure import Figure

from service.files import File

SVG = "image/svg+xml"


def figure(width_in: float = 7.0, height_in: float = 5.0) -> Figure:
    """A new figure not registered with pyplot, so renders in threads do not interfere."""
    return Figure(figsize=(width_in, height_in), layout="constrained")


def svg(fig: Figure) -> File:
    """The figure as an SVG file (text kept as text, so it stays searchable)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="svg", metadata={"Date": None})
    return File(buf.getvalue(), SVG)
