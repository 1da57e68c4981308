"""Requests: the contract's examples as they are, and every bad input a 422 naming its field."""

from __future__ import annotations

from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st
from pydantic import BaseModel, ValidationError

from schemas.planar import (
    PlanarArmProblem,
    PlanarArmResult,
    PlanarTopologyProblem,
    PlanarTopologyResult,
)
from solvers.planar import solve_planar_arm, solve_planar_topology
from tests.helpers.planar import arm_request, example


@pytest.mark.parametrize("name", ["planar-arm-lin2012", "planar-arm-search"])
def test_contract_arm_examples_validate_and_solve(name: str) -> None:
    p = PlanarArmProblem.model_validate(example(name))
    r = solve_planar_arm(p)
    assert r.feasible and r.verification is not None and r.verification.passed
    assert {"between", "rate", "a", "alpha_deg", "b", "beta_deg"} <= set(r.springs[0].model_dump())
    back = PlanarArmResult.model_validate_json(r.model_dump_json())
    assert back == r


def test_contract_topology_example_validates_and_solves() -> None:
    p = PlanarTopologyProblem.model_validate(example("planar-topology-n5"))
    r = solve_planar_topology(p)
    assert r.minimum_springs == 5 and r.total == 4
    assert [c.robustness for c in r.configurations] == [18, 19, 19, 19]
    assert PlanarTopologyResult.model_validate_json(r.model_dump_json()) == r


def _loc(req: dict[str, Any], model: type[BaseModel] = PlanarArmProblem) -> tuple[Any, ...]:
    with pytest.raises(ValidationError) as info:
        model.model_validate(req)
    return tuple(info.value.errors()[0]["loc"])


def _link(**over: Any) -> list[dict[str, Any]]:
    links = arm_request()["links"]
    links[1].update(over)
    return links


@pytest.mark.parametrize(
    ("over", "loc"),
    [
        ({"links": []}, ("links",)),
        ({"links": _link(length=0.0)}, ("links", 1, "length")),
        ({"links": _link(length=-1.0)}, ("links", 1, "length")),
        ({"links": _link(mass=0.0)}, ("links", 1, "mass")),
        ({"links": _link(com=0.8)}, ("links", 1, "com")),
        ({"links": _link(com=-0.1)}, ("links", 1, "com")),
        ({"springs": [{"between": [4, 1], "rate": 1.0}]}, ("springs", 0, "between")),
        ({"springs": [{"between": [1, 5], "rate": 1.0}]}, ("springs",)),
        ({"springs": [{"between": [1, 4], "rate": 0.0}]}, ("springs", 0, "rate")),
        (
            {"springs": [{"between": [1, 4], "rate": 1.0}, {"between": [1, 4], "rate": 2.0}]},
            ("springs",),
        ),
        ({"springs": [{"between": [1, 4], "rate": 1.0, "a": 0.1}]}, ("springs", 0)),
        ({"springs": None, "configuration": [[0, 1], [0, 0]], "rate": 1.0}, ("configuration",)),
        (
            {
                "springs": None,
                "configuration": [[0, 0, 1, 1], [0, 0, 0, 1], [0, 0, 0, 0], [1, 0, 0, 0]],
                "rate": 1.0,
            },
            ("configuration",),
        ),
        (
            {
                "springs": None,
                "configuration": [[0, 0, 2, 1], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]],
                "rate": 1.0,
            },
            ("configuration",),
        ),
        (
            {
                "springs": None,
                "configuration": [[1, 0, 1, 1], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]],
                "rate": 1.0,
            },
            ("configuration",),
        ),
        (
            {
                "springs": None,
                "configuration": [[0, 0, 1, 1], [0, 0, 0, 1], [0, 0, 0, 0]],
                "rate": 1.0,
            },
            ("configuration",),
        ),
        ({"limits": {"rate_min": 10.0, "rate_max": 5.0}}, ("limits", "rate_max")),
        ({"limits": {"regions": [{"link": 9, "along": [0, 1], "across": [0, 0]}]}}, ("limits",)),
        (
            {"limits": {"regions": [{"link": 2, "along": [1, 0], "across": [0, 0]}]}},
            ("limits", "regions", 0, "along"),
        ),
        (
            {"springs": [{"between": [1, 4], "a": 0.1, "alpha_deg": 0, "b": 0.1, "beta_deg": 0}]},
            ("springs", 0, "rate"),
        ),
        ({"samples": 10}, ("samples",)),
        ({"posture_deg": [0.0]}, ("posture_deg",)),
        ({"gravity": float("nan")}, ("gravity",)),
        ({"colour": "red"}, ("colour",)),
    ],
)
def test_bad_arm_input_names_the_field(over: dict[str, Any], loc: tuple[Any, ...]) -> None:
    assert _loc(arm_request(**over))[: len(loc)] == loc


def test_search_is_bounded_by_links() -> None:
    links = [{"length": 0.3, "mass": 1.0, "com": 0.1}] * 6  # n = 7
    assert _loc({"type": "planar_arm", "links": links, "rate": 1.0}) == ("rate",)


@pytest.mark.parametrize("links", [1, 11, 0])
def test_bad_topology_input_names_the_field(links: int) -> None:
    assert _loc({"type": "planar_topology", "links": links}, PlanarTopologyProblem) == ("links",)


def test_topology_page_bounds() -> None:
    assert _loc({"type": "planar_topology", "links": 5, "limit": 0}, PlanarTopologyProblem) == (
        "limit",
    )
    assert _loc({"type": "planar_topology", "links": 5, "offset": -1}, PlanarTopologyProblem) == (
        "offset",
    )


@given(st.floats(0.01, 2.0), st.floats(0.0, 1.0), st.floats(0.1, 100.0))
def test_arm_request_round_trips(length: float, frac: float, mass: float) -> None:
    req = arm_request(links=[{"length": length, "mass": mass, "com": length * frac}] * 3)
    p = PlanarArmProblem.model_validate(req)
    assert PlanarArmProblem.model_validate_json(p.model_dump_json()) == p
