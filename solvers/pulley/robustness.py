r"""Robustness: the designed pulley's statics with the spring's rate and initial tension
off by their tolerances."""

from __future__ import annotations

import numpy as np

from schemas.pulley import LinearSpring, PulleyProblem, PulleyResult
from schemas.pulley_design import Robustness
from solvers.pulley import statics
from solvers.pulley.search import Search
from solvers.pulley.spring import spring_law
from solvers.pulley.synthesis import setup_of


def tolerance_residual(
    pp: PulleyProblem, res: PulleyResult, rate_tol: float, tension_tol: float, *, samples: int = 800
) -> tuple[float, float]:
    """Worst residual [N m] and its fraction of max |tau| by the statics simulation, with the
    rate and initial tension moved to each corner of their tolerance box."""
    setup = setup_of(pp)
    th = np.deg2rad(np.array(res.samples.theta_deg))
    t = np.linspace(th[0], th[-1], samples + 1)
    mid = 0.5 * (t[1:] + t[:-1])
    tau = setup.profile(mid)
    n = pp.springs_in_parallel
    assert isinstance(pp.spring, LinearSpring)
    worst = 0.0
    for dk in (-rate_tol, rate_tol):
        for df in (-tension_tol, tension_tol):
            k = pp.spring.rate * (1 + dk)
            f0 = pp.spring.initial_tension * (1 + df)
            law = spring_law(
                LinearSpring(
                    type="linear", rate=k, initial_tension=f0, max_extension=pp.spring.max_extension
                ),
                n,
            )
            torque, _ = statics.spring_torque(
                np.array(res.pitch_curve),
                setup.anchor,
                mid,
                setup.sigma,
                (setup.theta_b, setup.x_b),
                law.force,
            )
            worst = max(worst, float(np.max(np.abs(torque - tau))))
    return worst, worst / float(np.max(np.abs(tau)))


def robustness_of(search: Search, pp: PulleyProblem, res: PulleyResult) -> Robustness:
    """Robustness: the designed pulley's statics at the corners of the tolerance box."""
    worst, frac = tolerance_residual(pp, res, *search.tols)
    return Robustness(
        rate_tolerance=search.tols[0],
        tension_tolerance=search.tols[1],
        worst_residual_abs=worst,
        worst_residual=frac,
        method="statics simulation of the designed pulley with the spring rate and "
        "initial tension at each corner of their tolerance box",
    )
