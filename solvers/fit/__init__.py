"""``spring_fit``: real catalogue springs fitted to a link, a planar arm or a spherical chain.

The spring torques are linear in (k, k L0, F0) for fixed attachments, so the fit is a
linear program in cvxpy, wrapped in a scipy search over attachment points.
"""

from schemas.fit import SpringFitProblem, SpringFitResult
from solvers.fit.solver import REASONS, VERSION, solve
from solvers.registry import Solver

SOLVERS = [
    Solver(
        type="spring_fit",
        problem=SpringFitProblem,
        result=SpringFitResult,
        solve=solve,
        version=VERSION,
        summary="Fit real springs (free length, initial tension, tension only, stroke) "
        "by a cvxpy linear program over sampled postures, with an outer attachment search.",
    )
]

__all__ = ["REASONS", "SOLVERS", "solve"]
