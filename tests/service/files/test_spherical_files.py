"""springs.svg of spherical_chain and spherical_composition designs."""

from __future__ import annotations

import pytest

from schemas.spherical import (
    MassSubstitutionProblem,
    SphericalChainProblem,
    SphericalCompositionProblem,
)
from service.files import FileUnavailable, file_names, render
from solvers.spherical import (
    solve_mass_substitution,
    solve_spherical_chain,
    solve_spherical_composition,
)
from tests import contract


def test_chain_springs_svg() -> None:
    body = contract.example("spherical-chain-3.json")["problem"]
    problem = SphericalChainProblem.model_validate({**body, "posture_deg": [30.0, -45.0, 60.0]})
    result = solve_spherical_chain(problem)
    assert "springs.svg" in file_names("spherical_chain")
    out = render("spherical_chain", "springs.svg", problem, result)
    assert out.media_type == "image/svg+xml"
    text = out.content.decode()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    for word in ("front (x-z)", "side (y-z)", "H1", "H2", "H3", "link 3"):
        assert word in text


def test_refused_spring_is_drawn() -> None:
    body = contract.example("spherical-chain-3.json")["problem"]
    body["links"][1]["spring"] = {"attachment": [0.1, 0.0, 0.14]}
    problem = SphericalChainProblem.model_validate(body)
    result = solve_spherical_chain(problem)
    assert not result.feasible
    text = render("spherical_chain", "springs.svg", problem, result).content.decode()
    assert "refused" in text and "H2" in text


def test_composition_springs_svg() -> None:
    problem = SphericalCompositionProblem.model_validate(
        {
            "type": "spherical_composition",
            "units": [
                {
                    "name": "leg",
                    "rate": 300.0,
                    "links": [
                        {"twist_deg": -90.0, "mass": 0.5, "com": [0.1, 0.0, 0.05]},
                        {"twist_deg": 60.0, "mass": 0.3, "com": [0.05, 0.1, 0.1]},
                    ],
                }
            ],
            "substitutions": [
                {
                    "kind": "points",
                    "mass": 0.6,
                    "com": [0.0, 0.0, 0.0],
                    "points": [
                        {
                            "position": [0.0, 0.0, 0.0],
                            "to": {"unit": 1, "link": 2, "position": [0.0, 0.1, 0.2]},
                        }
                    ],
                }
            ],
        }
    )
    result = solve_spherical_composition(problem)
    assert result.feasible, result.reason
    text = render("spherical_composition", "springs.svg", problem, result).content.decode()
    assert "leg: front (x-z)" in text


def test_substitution_points_svg() -> None:
    body = contract.example("mass-substitution-intersecting.json")["problem"]
    problem = MassSubstitutionProblem.model_validate(body)
    result = solve_mass_substitution(problem)
    text = render("mass_substitution", "points.svg", problem, result).content.decode()
    assert "intersecting axes" in text and "m_i1" in text and "m_i2" in text


def test_infeasible_substitution_has_no_points_svg() -> None:
    problem = MassSubstitutionProblem.model_validate(
        {
            "type": "mass_substitution",
            "axes": "parallel",
            "mass": 1.0,
            "com": [0.1, 0.1, 0.0],
            "t0": 0.3,
            "t2": 0.0,
        }
    )
    result = solve_mass_substitution(problem)
    assert not result.feasible
    with pytest.raises(FileUnavailable):
        render("mass_substitution", "points.svg", problem, result)
