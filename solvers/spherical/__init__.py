"""Spherical chains balanced by one spring per link, and mass substitution (Wang, Kong 2019)."""

from schemas.spherical import SphericalChainProblem, SphericalChainResult
from solvers.registry import Solver
from solvers.spherical import chain

SOLVERS = [
    Solver(
        type="spherical_chain",
        problem=SphericalChainProblem,
        result=SphericalChainResult,
        solve=chain.solve,
        version="1.0.0",
        summary="Wang-Kong springs for a spherical chain: one spring per link from above O "
        "(or Appendix B lines), constant energies, verified over sampled postures.",
    ),
]
