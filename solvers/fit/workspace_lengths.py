r"""Each spring's true shortest and longest length over the workspace box, not only at samples.

The fit imposes tension only (:math:`|d| \ge L_0`), the stroke and the free-length ratio
at sampled postures; between them a spring can be shorter (issue 13: 1.38 mm below L0
while the minimum was reported as exactly L0). From the few samples where each spring is
shortest (longest), a bounded local minimization (L-BFGS-B, the joint box as bounds) of
:math:`\pm|d(q)|` finds the extreme the samples bracket; the postures found can be added
to the fit's constraint set and the fit repeated (:func:`solvers.fit.spring_fit.fit_within_bounds`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from schemas.fit import Workspace
from solvers.fit.energy import RealSpring, spring_lengths
from solvers.fit.kinematics import Array
from solvers.fit.mechanism import MechanismModel

FROM_WORST = 3
"""Local searches per spring and direction, from the samples nearest the extreme."""


@dataclass(frozen=True)
class Extremes:
    """Shortest and longest length of each spring [m] and the postures [rad] where found."""

    shortest: Array
    longest: Array
    at_shortest: Array
    at_longest: Array


def extremes(mech: MechanismModel, ws: Workspace, springs: list[RealSpring], q: Array) -> Extremes:
    """The extremes of every spring's length over the box, refined from samples ``q``."""
    box = [(np.radians(j.min_deg), np.radians(j.max_deg)) for j in ws.joints]
    s = spring_lengths(mech, q, springs)
    m = len(springs)
    lo, hi = s.min(axis=0), s.max(axis=0)
    q_lo, q_hi = q[s.argmin(axis=0)], q[s.argmax(axis=0)]
    for j in range(m):
        for sign in (1.0, -1.0):

            def length(x: Array, j: int = j, sign: float = sign) -> float:
                return sign * float(spring_lengths(mech, x[None], [springs[j]])[0, 0])

            order = np.argsort(sign * s[:, j])[:FROM_WORST]
            for i in order:
                sol = minimize(
                    length, q[i], method="L-BFGS-B", bounds=box, options={"maxiter": 100}
                )
                val = sign * float(sol.fun)
                if sign > 0 and val < lo[j]:
                    lo[j], q_lo[j] = val, sol.x
                elif sign < 0 and val > hi[j]:
                    hi[j], q_hi[j] = val, sol.x
    return Extremes(lo, hi, q_lo, q_hi)
