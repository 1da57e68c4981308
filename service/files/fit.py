"""Files of a ``spring_fit`` design: ``torque.svg``, gravity and residual torque along a path.

The path is the straight line through joint space from the workspace's lowest corner to
its highest; the result carries the torques along it, so the renderer only draws.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pydantic import BaseModel

from schemas.fit import SpringFitResult
from service.files import Available, File, FileUnavailable, Renderer
from service.files.plot import figure, svg


def torque_svg(problem: BaseModel, result: BaseModel) -> File:
    """Gravity torque, residual torque with the fitted springs and the ideal's, per joint."""
    if not isinstance(result, SpringFitResult) or result.path is None:
        raise FileUnavailable("this design has no fitted springs to plot")
    path = result.path
    gravity = np.asarray(path.gravity)
    residual = np.asarray(path.residual)
    ideal = None if path.ideal_residual is None else np.asarray(path.ideal_residual)
    n = gravity.shape[1]
    s = np.linspace(0.0, 1.0, gravity.shape[0])
    fig = figure(7.0, 2.2 + 1.8 * n)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    for j, ax in enumerate(axes):
        ax.plot(s, gravity[:, j], color="0.5", lw=1.5, label="gravity (unbalanced)")
        worst = float(np.abs(residual[:, j]).max())
        ax.plot(
            s,
            residual[:, j],
            color="tab:red",
            lw=1.8,
            label=f"residual, fitted springs (max {worst:.3g} N m)",
        )
        if ideal is not None:
            ax.plot(
                s,
                ideal[:, j],
                color="tab:blue",
                lw=1.0,
                ls="--",
                label="residual, zero-free-length ideal",
            )
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(f"joint {j + 1} torque [N m]")
        ax.grid(True, alpha=0.3)
    first, last = path.joint_deg[0], path.joint_deg[-1]
    axes[-1].set_xlabel(
        "path through the workspace: "
        + ", ".join(
            f"q{j + 1} {a:.0f} to {b:.0f} deg"
            for j, (a, b) in enumerate(zip(first, last, strict=True))
        )
    )
    for ax in axes:
        ax.legend(loc="best", fontsize="small")
    reduction = result.check.torque_reduction if result.check is not None else float("nan")
    axes[0].set_title(f"spring fit: torque reduction {100 * reduction:.1f} % (check set)")
    return svg(fig)


FILES: dict[str, dict[str, Renderer]] = {"spring_fit": {"torque.svg": torque_svg}}


def _path_missing(problem: dict[str, Any], result: dict[str, Any]) -> dict[str, str]:
    return {} if result.get("path") else {"torque.svg": "this design has no fitted springs"}


AVAILABLE: dict[str, Available] = {"spring_fit": _path_missing}
"""A fit that found no springs has no torque path to plot."""
