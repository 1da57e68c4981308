"""A returned design is a valid request (issue 13, item 4), for the types no other test
covers: pulley, five_bar, pulley_design, planar_topology, spherical_composition (and
mass_substitution, which has nothing to post back: see its test).

Each test takes what a result returns, posts it back as a request through the
registered solver, exactly as given, and checks the verdict and the design agree.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from solvers.registry import get_solver

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def example(name: str) -> dict[str, Any]:
    return copy.deepcopy(json.loads((EXAMPLES / f"{name}.json").read_text())["problem"])


def post(problem: dict[str, Any]) -> Any:
    """Validate ``problem`` as the API does (from JSON) and solve it with its warnings."""
    solver = get_solver(problem["type"])
    return solver.run(solver.problem.model_validate_json(json.dumps(problem)))


def same_verdict(a: Any, b: Any) -> None:
    assert (a.feasible, a.code) == (b.feasible, b.code), (a.reason, b.reason)
    assert [w.code for w in a.warnings] == [w.code for w in b.warnings]


@pytest.mark.parametrize("name", ["pulley-endo2010-ordinary", "pulley-endo2010-inverted"])
def test_pulley_result_posted_back(name: str) -> None:
    """The result's anchor, boundary, designed range and count, with the request's torque
    and spring: the same pulley."""
    problem = example(name)
    first = post(problem)
    assert first.feasible and first.designed_range_deg is not None
    again = problem | {
        "anchor": first.anchor.model_dump(),
        "boundary": first.boundary.model_dump(),
        "range_deg": first.designed_range_deg,
        "method": first.method,
        "springs_in_parallel": first.springs_in_parallel,
    }
    second = post(again)
    same_verdict(first, second)
    np.testing.assert_allclose(second.pitch_curve, first.pitch_curve, rtol=0, atol=1e-12)


def test_pulley_design_problem_posted_back() -> None:
    """``design_problem`` is the ``pulley`` request of the chosen design: posted as it is,
    it gives the same verified pulley."""
    result = post(example("pulley-design-endo2010"))
    assert result.feasible and result.design is not None and result.design_problem is not None
    again = post(result.design_problem.model_dump(mode="json"))
    assert again.feasible and again.code == result.design.code
    assert {w.code for w in again.warnings} == {w.code for w in result.warnings}
    np.testing.assert_allclose(again.pitch_curve, result.design.pitch_curve, rtol=0, atol=1e-12)
    assert again.verification is not None and result.verification is not None
    assert again.verification.max_residual == pytest.approx(result.verification.max_residual)


def test_five_bar_joints_posted_back_as_point_masses() -> None:
    """Each joint's equivalent pendulum (eq. 8), posted back as a point mass of that mass on
    that joint at the equivalent length, gives the same coefficients."""
    first = post(example("five-bar-endo2010"))
    assert first.feasible
    n = len(first.joints)
    length = first.joints[0].equivalent_length
    masses = []
    for j, joint in enumerate(first.joints):
        sign = 1.0 if joint.kind == "inverted" else -1.0
        combination = [sign * length if i == j else 0.0 for i in range(n)]
        masses.append({"mass": joint.equivalent_mass, "combination": combination})
    second = post({"type": "five_bar", "point_masses": masses, "equivalent_length": length})
    same_verdict(first, second)
    for a, b in zip(first.joints, second.joints, strict=True):
        assert b.coefficient == pytest.approx(a.coefficient, rel=1e-12)
        assert (b.kind, b.equivalent_mass) == (a.kind, pytest.approx(a.equivalent_mass))


def test_five_bar_joint_pulley_posted_back() -> None:
    """A joint's pulley, posted back as a ``pulley`` with the joint's equivalent pendulum."""
    pulley = {
        k: v for k, v in example("pulley-endo2010-inverted").items() if k not in ("type", "torque")
    }
    problem = example("five-bar-endo2010") | {"pulleys": [pulley, None]}
    first = post(problem)
    joint = first.joints[0]
    assert joint.pulley is not None
    phase = 0.0 if joint.kind == "inverted" else 180.0
    again = post(
        pulley
        | {
            "type": "pulley",
            "torque": {
                "type": "gravity",
                "mass": joint.equivalent_mass,
                "length": joint.equivalent_length,
                "phase_deg": phase,
            },
        }
    )
    assert (again.feasible, again.code) == (joint.pulley.feasible, joint.pulley.code)
    np.testing.assert_allclose(again.pitch_curve, joint.pulley.pitch_curve, rtol=0, atol=1e-12)


def test_planar_topology_next_offset_posted_back() -> None:
    """``next_offset`` posted back gives the next page: ranks continue, totals agree."""
    problem = example("planar-topology-n5") | {"limit": 2}
    first = post(problem)
    assert first.feasible and first.next_offset is not None
    second = post(problem | {"offset": first.next_offset})
    same_verdict(first, second)
    assert second.total == first.total and second.minimum_springs == first.minimum_springs
    assert second.configurations[0].rank == first.configurations[-1].rank + 1
    assert second.configurations[0].robustness >= first.configurations[-1].robustness


def test_spherical_composition_units_posted_back_as_chains() -> None:
    """Each unit's augmented links (eqs. 22-23) and springs, posted as a ``spherical_chain``
    with the springs' attachments and rates, balance with the same base points."""
    problem = example("spherical-composition-bennett")
    result = post(problem)
    assert result.feasible
    for u, (unit, ur) in enumerate(zip(problem["units"], result.units, strict=True)):
        augmented = sorted((a for a in result.augmented if a.unit == u + 1), key=lambda a: a.link)
        by_link = {s.link: s for s in ur.springs}
        links = []
        for i, link in enumerate(unit["links"]):
            aug = next((a for a in augmented if a.link == i + 1), None)
            mass, com = (aug.mass, aug.com) if aug is not None else (link["mass"], link["com"])
            entry = {"twist_deg": link["twist_deg"], "mass": mass, "com": com}
            if i + 1 in by_link:
                entry["spring"] = {"attachment": by_link[i + 1].attachment}
            links.append(entry)
        rates = [
            by_link[i + 1].rate if i + 1 in by_link else unit.get("rate", 1.0)
            for i in range(len(links))
        ]
        chain = post(
            {
                "type": "spherical_chain",
                "gravity": problem["gravity"],
                "links": links,
                "rates": rates,
            }
        )
        assert chain.feasible and chain.code is None, chain.reason
        for s in chain.springs:
            np.testing.assert_allclose(s.base_point, by_link[s.link].base_point, atol=1e-12)


def test_mass_substitution_has_nothing_to_post_back() -> None:
    """Its request is a link; its result is point masses, which no ``mass_substitution``
    request takes. What can be checked: the points reproduce the request's mass and
    first moment (here, not by the solver's own check)."""
    problem = example("mass-substitution-intersecting")
    result = post(problem)
    assert result.feasible
    m = np.array([p.mass for p in result.points])
    pos = np.array([p.position for p in result.points])
    assert m.sum() == pytest.approx(problem["mass"], rel=1e-12)
    np.testing.assert_allclose(m @ pos, problem["mass"] * np.array(problem["com"]), atol=1e-12)
