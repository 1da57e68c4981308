"""Spherical chains balanced by one spring per link, and mass substitution (Wang, Kong 2019).

Problem types: ``spherical_chain`` (:mod:`.chain`), ``mass_substitution``
(:mod:`.substitution`), ``spherical_composition`` (:mod:`.composition`: units plus
substituted links, as in the paper's sections 4.2 and 4.3).
"""

from schemas.display import Display, KeyNumber, Table
from schemas.spherical import (
    MassSubstitutionProblem,
    MassSubstitutionResult,
    SphericalChainProblem,
    SphericalChainResult,
    SphericalCompositionProblem,
    SphericalCompositionResult,
)
from solvers.registry import Solver
from solvers.spherical import chain, composition, substitution
from solvers.spherical.chain import solve_spherical_chain
from solvers.spherical.composition import solve_spherical_composition
from solvers.spherical.substitution import solve_mass_substitution
from solvers.spherical.warnings import (
    mass_substitution_warnings,
    spherical_chain_warnings,
    spherical_composition_warnings,
)


def _chain_sizes(problem: SphericalChainProblem) -> dict[str, tuple[str, int]]:
    return {"links": ("links", len(problem.links)), "samples": ("samples", problem.samples)}


def _composition_sizes(problem: SphericalCompositionProblem) -> dict[str, tuple[str, int]]:
    longest = max(range(len(problem.units)), key=lambda i: len(problem.units[i].links))
    return {
        "links": (f"units.{longest}.links", len(problem.units[longest].links)),
        "samples": ("samples", problem.samples),
    }


CHAIN_DISPLAY = Display(
    key_numbers=[
        KeyNumber(path=["energy"], label="Constant potential energy"),
        KeyNumber(path=["max_joint_torque"], label="Largest joint torque left"),
        KeyNumber(path=["unsprung_links"], label="Links needing no spring"),
        KeyNumber(path=["status"], label="Status"),
    ]
)

SUBSTITUTION_DISPLAY = Display(
    key_numbers=[
        KeyNumber(path=["t1"], label="t1"),
        KeyNumber(path=["t2"], label="t2"),
        KeyNumber(path=["mass_error"], label="Mass error"),
        KeyNumber(path=["moment_error"], label="First-moment error"),
        KeyNumber(path=["status"], label="Status"),
    ]
)

COMPOSITION_DISPLAY = Display(
    key_numbers=[
        KeyNumber(path=["energy"], label="Constant potential energy"),
        KeyNumber(path=["ground_mass"], label="Mass given to the ground"),
        KeyNumber(path=["status"], label="Status"),
    ],
    tables=[
        Table(
            path=["units", "*", "springs"],
            title="Springs",
            id="springs-table",
            index="unit",
            count="Springs",
        )
    ],
)

SOLVERS = [
    Solver(
        type="spherical_chain",
        problem=SphericalChainProblem,
        result=SphericalChainResult,
        solve=solve_spherical_chain,
        summary="Wang-Kong springs for a spherical chain: one spring per link from above O "
        "(or Appendix B lines), constant energies, verified over sampled postures.",
        sizes=_chain_sizes,
        warnings=spherical_chain_warnings,
        reasons=chain.REASONS,
        display=CHAIN_DISPLAY,
    ),
    Solver(
        type="mass_substitution",
        problem=MassSubstitutionProblem,
        result=MassSubstitutionResult,
        solve=solve_mass_substitution,
        summary="Two point masses on the joint axes of an RR link with parallel, intersecting "
        "or skew axes (Wang-Kong eqs. 19-27), checked for mass and first moment.",
        warnings=mass_substitution_warnings,
        reasons=substitution.REASONS,
        display=SUBSTITUTION_DISPLAY,
    ),
    Solver(
        type="spherical_composition",
        problem=SphericalCompositionProblem,
        result=SphericalCompositionResult,
        solve=solve_spherical_composition,
        summary="A mechanism reduced to spherical chain units by mass substitution "
        "(Bennett plano-spherical linkage, 3-RRS): augmented links and springs per unit.",
        sizes=_composition_sizes,
        warnings=spherical_composition_warnings,
        reasons=composition.REASONS,
        display=COMPOSITION_DISPLAY,
    ),
]

__all__ = [
    "SOLVERS",
    "solve_mass_substitution",
    "solve_spherical_chain",
    "solve_spherical_composition",
]
