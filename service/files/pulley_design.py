"""Files of a pulley design optimization: tradeoff.svg, and the chosen design's pulley files.

``profile.svg``, ``profile.dxf``, ``profile.csv`` and ``torque.svg`` are the ``pulley``
renderers of :mod:`service.files.pulley`, called with the chosen design's own
``pulley`` request (``design_problem``) and result (``design``).
"""

from __future__ import annotations

import textwrap
from typing import Any

import numpy as np
from pydantic import BaseModel

from schemas.pulley_design import PulleyDesignResult
from service.files import Available, File, FileUnavailable, Renderer
from service.files.plot import figure, svg
from service.files.pulley import PULLEY_FILES, pulley_missing


def _result(result: BaseModel) -> PulleyDesignResult:
    if not isinstance(result, PulleyDesignResult):
        raise FileUnavailable("not a pulley_design result")
    return result


def tradeoff_svg(problem: BaseModel, result: BaseModel) -> File:
    """Widest range against the cap on the largest pulley radius (the result's table)."""
    res = _result(result)
    rows = [r for r in res.tradeoff if r.width_deg > 0]
    if not rows:
        raise FileUnavailable("this design has no trade-off table (no feasible design)")
    fig = figure(6.5, 5.5)
    ax = fig.add_subplot()
    cap = np.array([r.max_radius for r in rows]) * 1e3
    width = np.array([r.width_deg for r in rows])
    spring = res.part_number or "the spring"
    count = res.springs_in_parallel or 1
    ax.step(
        cap,
        width,
        where="post",
        color="C0",
        label=f"curve: widest range {spring} x {count} reaches with its largest radius "
        "under the cap (search grid, any boundary state and anchor)",
    )
    ax.plot(cap, width, "o", color="C0", ms=4)
    if res.design is not None and res.design.designed_range_deg and res.design.max_radius:
        d = res.design.designed_range_deg
        ax.plot(
            [res.design.max_radius * 1e3],
            [d[1] - d[0]],
            "r*",
            ms=12,
            label=f"star: the chosen design, exact: its range and its own largest radius "
            f"(objective {res.objective}; below the curve when the objective is "
            "not the widest range)",
        )
    ax.set_xlabel("largest pulley radius allowed (cap) [mm]")
    ax.set_ylabel("compensated range [deg]")
    ax.set_title("range against the cap on the largest pulley radius")
    ax.grid(True, lw=0.3)
    # the labels are sentences: under the plot, not over the curve
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(
        handles,
        [textwrap.fill(t, 90) for t in labels],
        loc="outside lower center",
        fontsize=7,
        frameon=False,
    )
    return svg(fig)


def _design_renderer(name: str) -> Renderer:
    def render(problem: BaseModel, result: BaseModel) -> File:
        res = _result(result)
        if res.design is None or res.design_problem is None:
            raise FileUnavailable("this design has no exact pulley profile")
        return PULLEY_FILES[name](res.design_problem, res.design)

    render.__doc__ = f"The chosen design's {name} (see :mod:`service.files.pulley`)."
    return render


FILES: dict[str, dict[str, Renderer]] = {
    "pulley_design": {
        "tradeoff.svg": tradeoff_svg,
        **{name: _design_renderer(name) for name in PULLEY_FILES},
    },
}


def _available(problem: dict[str, Any], result: dict[str, Any]) -> dict[str, str]:
    missing = {}
    if not any((row or {}).get("width_deg", 0) > 0 for row in result.get("tradeoff") or []):
        missing["tradeoff.svg"] = "no feasible design: the trade-off table is empty"
    design = result.get("design") or {}
    design_problem = result.get("design_problem")
    if design.get("pitch_curve") and design_problem:
        missing.update(pulley_missing(design_problem, design))
    else:
        missing.update(dict.fromkeys(PULLEY_FILES, "no exact pulley profile was found"))
    return missing


AVAILABLE: dict[str, Available] = {"pulley_design": _available}
"""Which files a stored design offers: the trade-off when it has rows, the profile files
when an exact design was found."""
