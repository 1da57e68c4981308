"""Pulley synthesis (Endo 2010): a spring and a non-circular pulley producing a torque profile.

Three problem types, each solved in its own module and re-exported here:

* ``pulley``: :func:`solve_pulley` (:mod:`solvers.pulley.synthesis`) dispatches on
  ``problem.method`` as ``scipy.optimize.minimize`` does: ``"envelope"`` (default, exact:
  :mod:`solvers.pulley.envelope`) or ``"endo2010"`` (the paper's polygon,
  :mod:`solvers.pulley.polygon`);
* ``five_bar``: :func:`solve_five_bar` (:mod:`solvers.pulley.five_bar`) decomposes a
  linkage into one equivalent pendulum per joint (eq. 8);
* ``pulley_design``: :func:`solve_pulley_design` (:mod:`solvers.pulley.design_search`)
  searches spring, count, boundary state and anchor, evaluating many designs at once
  (:mod:`solvers.pulley.evaluate`).
"""

from __future__ import annotations

import math

from schemas.pulley import (
    FiveBarProblem,
    FiveBarResult,
    JointPulley,
    PulleyProblem,
    PulleyResult,
)
from schemas.pulley_design import PulleyDesignProblem, PulleyDesignResult
from solvers.pulley.design_search import solve_pulley_design
from solvers.pulley.five_bar import solve_five_bar
from solvers.pulley.synthesis import REASONS, solve_pulley
from solvers.registry import Solver
from solvers.warnings import five_bar_warnings, pulley_design_warnings, pulley_warnings

__all__ = ["REASONS", "SOLVERS", "solve_five_bar", "solve_pulley", "solve_pulley_design"]


def _profile_points(p: PulleyProblem | JointPulley, prefix: str = "") -> tuple[str, int]:
    """Points of the profile a request asks for: ``points``, or the paper's angle steps."""
    if p.method == "endo2010":
        span = abs(p.range_deg[1] - p.range_deg[0])
        return f"{prefix}step_deg", math.ceil(span / p.step_deg) + 1
    return f"{prefix}points", p.points


def _pulley_sizes(problem: PulleyProblem) -> dict[str, tuple[str, int]]:
    return {"points": _profile_points(problem)}


def _five_bar_sizes(problem: FiveBarProblem) -> dict[str, tuple[str, int]]:
    # The work and the result grow with every pulley's profile: the bound is on their
    # sum (16 pulleys of 100,000 points each once passed a 100,000-point limit).
    joints = [_profile_points(p, f"pulleys.{i}.") for i, p in enumerate(problem.pulleys or [])
              if p is not None]
    if not joints:
        return {}
    return {"points": ("pulleys", sum(n for _, n in joints))}


def _design_sizes(problem: PulleyDesignProblem) -> dict[str, tuple[str, int]]:
    return {"points": ("points", problem.points)}


SOLVERS = [
    Solver(type="pulley", problem=PulleyProblem, result=PulleyResult, solve=solve_pulley,
           summary="Non-circular pulley and spring for a torque profile (Endo 2010, Sec. II).",
           sizes=_pulley_sizes, warnings=pulley_warnings),
    Solver(type="five_bar", problem=FiveBarProblem, result=FiveBarResult, solve=solve_five_bar,
           summary="Five-bar (or point-mass linkage) decomposed into one pendulum per joint, "
                   "each optionally with its pulley (Endo 2010, eq. 8).",
           sizes=_five_bar_sizes, warnings=five_bar_warnings),
    Solver(type="pulley_design", problem=PulleyDesignProblem, result=PulleyDesignResult,
           solve=solve_pulley_design,
           summary="Best spring, count, boundary state and anchor for a torque profile "
                   "(widest, smallest, least energy, most robust); convex best "
                   "approximation where no exact pulley exists.",
           sizes=_design_sizes, warnings=pulley_design_warnings),
]
