"""Bad requests are a ValidationError naming the field; good ones survive a JSON round trip."""

from __future__ import annotations

from typing import Any

import pytest
from pydantic import BaseModel, ValidationError

from schemas.pulley import FiveBarProblem, PulleyProblem
from tests.helpers.pulley import SPRING, example, pulley_request


def _locs(req: dict[str, Any], model: type[BaseModel] = PulleyProblem) -> list[tuple[Any, ...]]:
    with pytest.raises(ValidationError) as err:
        model.model_validate(req)
    return [e["loc"] for e in err.value.errors()]


@pytest.mark.parametrize(
    ("over", "field"),
    [
        ({"spring": {**SPRING, "rate": 0.0}}, "rate"),
        ({"spring": {**SPRING, "rate": -5.0}}, "rate"),
        ({"spring": {**SPRING, "max_extension": 0.0}}, "max_extension"),
        ({"torque": {"type": "gravity", "mass": 0.0, "length": 0.5}}, "mass"),
        ({"torque": {"type": "gravity", "mass": 0.5, "length": -1.0}}, "length"),
        (
            {"range_deg": [-10.0, 90.0], "boundary": {"theta_deg": 0.0, "extension": 0.0}},
            "range_deg",
        ),
        ({"range_deg": [18.0, 180.0]}, "range_deg"),
        ({"range_deg": [90.0, 18.0]}, "range_deg"),
        ({"anchor": {"x": 0.0, "y": 0.0}}, "anchor"),
        ({"boundary": {"theta_deg": 10.0, "extension": 0.0}}, "boundary"),
        ({"boundary": {"theta_deg": 18.0, "extension": 0.1}}, "boundary"),
        ({"points": 10**6}, "points"),
        ({"springs_in_parallel": 0}, "springs_in_parallel"),
        (
            {"torque": {"type": "table", "theta_deg": [0, 10, 5, 20], "torque": [0, 1, 2, 3]}},
            "theta_deg",
        ),
        (
            {
                "spring": {
                    "type": "table",
                    "extension": [0, 0.02, 0.01, 0.05],
                    "force": [1, 2, 3, 4],
                }
            },
            "extension",
        ),
        (
            {
                "spring": {
                    "type": "table",
                    "extension": [0, 0.01, 0.02, 0.05],
                    "force": [1, 2, 0, 4],
                }
            },
            "force",
        ),
        ({"method": "simplex"}, "method"),
        ({"unknown": 1}, "unknown"),
    ],
)
def test_bad_pulley_requests_name_the_field(over: dict[str, Any], field: str) -> None:
    locs = _locs(pulley_request(**over))
    assert any(field in loc for loc in locs), locs


def test_phase_moves_the_allowed_half_turn() -> None:
    ok = pulley_request(
        torque={"type": "gravity", "mass": 0.5, "length": 0.5, "phase_deg": 90.0},
        range_deg=[-60.0, 60.0],
        boundary={"theta_deg": 0.0, "extension": 0.0},
    )
    PulleyProblem.model_validate(ok)
    assert any("range_deg" in loc for loc in _locs({**ok, "range_deg": [-60.0, 100.0]}))


def test_table_range_must_lie_in_the_table() -> None:
    req = pulley_request(
        torque={"type": "table", "theta_deg": [20, 40, 60, 80], "torque": [1, 2, 3, 4]}
    )
    assert any("range_deg" in loc for loc in _locs(req))


def test_five_bar_needs_one_model() -> None:
    fig7 = example("five-bar-endo2010")
    FiveBarProblem.model_validate(fig7)
    assert any("point_masses" in loc for loc in _locs({"type": "five_bar"}, FiveBarProblem))
    both = {**fig7, "point_masses": [{"mass": 1.0, "combination": [0.1, 0.2]}]}
    assert any("point_masses" in loc for loc in _locs(both, FiveBarProblem))
    bad_mass = {**fig7, "masses": [0.6, -0.25, 0.15, 0.12, 0.3, 0.5]}
    assert any("masses" in loc for loc in _locs(bad_mass, FiveBarProblem))
    wrong_count = {**fig7, "pulleys": [None]}
    assert any("pulleys" in loc for loc in _locs(wrong_count, FiveBarProblem))


@pytest.mark.parametrize("name", ["pulley-endo2010-inverted", "pulley-endo2010-ordinary"])
def test_contract_examples_round_trip(name: str) -> None:
    p = PulleyProblem.model_validate(example(name))
    assert PulleyProblem.model_validate_json(p.model_dump_json()) == p


def test_general_linkage_and_joint_pulley() -> None:
    """point_masses as combinations; an ordinary joint gets theta' = theta + 180 deg."""
    from solvers.pulley import solve_five_bar

    problem = FiveBarProblem.model_validate(
        {
            "type": "five_bar",
            "point_masses": [
                {"mass": 1.0, "combination": [0.25, -0.5]},
                {"mass": 0.5, "combination": [0.5, 0.0]},
            ],
            "pulleys": [
                None,
                {
                    "range_deg": [-169.0, -90.0],
                    "spring": SPRING,
                    "anchor": {"x": 0.0, "y": -0.2},
                    "boundary": {"theta_deg": -90.0, "extension": 0.07521},
                    "points": 500,
                },
            ],
        }
    )
    res = solve_five_bar(problem)
    assert [j.coefficient for j in res.joints] == pytest.approx([0.5, -0.5])
    assert [j.kind for j in res.joints] == ["inverted", "ordinary"]
    pulley = res.joints[1].pulley
    assert pulley is not None and pulley.verification is not None
    assert pulley.verification.passed
