"""Bad spring_fit requests fail validation naming the field (the service answers 422)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest
from pydantic import ValidationError

from schemas.fit import SpringFitProblem

Factory = Callable[..., dict[str, Any]]


def _locs(request: dict[str, Any]) -> list[tuple[Any, ...]]:
    with pytest.raises(ValidationError) as info:
        SpringFitProblem.model_validate(request)
    return [tuple(e["loc"]) for e in info.value.errors()]


def test_valid_requests(lin: Factory, one_link: Factory, spherical: Factory) -> None:
    for req in (lin(), one_link(), spherical()):
        assert SpringFitProblem.model_validate(req).type == "spring_fit"


@pytest.mark.parametrize("field", ["rate", "free_length", "initial_tension"])
def test_crossing_bounds(one_link: Factory, field: str) -> None:
    req = one_link(**{field: {"min": 2.0, "max": 1.0}})
    assert ("springs", 0, field, "min") in _locs(req)


def test_crossing_joint_range(one_link: Factory) -> None:
    req = one_link()
    req["workspace"]["joints"] = [{"min_deg": 30, "max_deg": -30}]
    assert ("workspace", "joints", 0, "min_deg") in _locs(req)


def test_empty_workspace(one_link: Factory, lin: Factory) -> None:
    req = one_link()
    req["workspace"]["joints"] = []
    assert ("workspace", "joints") in _locs(req)
    req = one_link()
    req["workspace"]["samples"] = 0
    assert ("workspace", "samples") in _locs(req)
    req = lin()
    req["workspace"]["joints"] = req["workspace"]["joints"][:2]
    assert ("workspace", "joints") in _locs(req)


def test_planar_attachment_off_its_link(lin: Factory) -> None:
    req = lin()
    req["springs"][0]["attachment"]["between"] = [1, 5]
    assert ("springs", 0, "attachment", "between") in _locs(req)
    req = lin()
    req["springs"][1]["attachment"]["b"] = 0.9  # link 4 is 0.28 m long
    assert ("springs", 1, "attachment", "b") in _locs(req)


def test_candidate_off_its_link(one_link: Factory, spherical: Factory) -> None:
    req = one_link(
        candidates=[{"base": [0, 0.1], "point": [0, 0.3]}, {"base": [0, 0.1], "point": [0.9, 0.3]}]
    )
    assert ("springs", 0, "candidates", 1, "point") in _locs(req)
    req = spherical()
    req["springs"][0] |= {
        "candidates": [{"link": 4, "base_point": [0, 0, 0.1], "attachment": [0, 0, 0.1]}]
    }
    assert ("springs", 0, "candidates", 0, "link") in _locs(req)


def test_attachment_of_the_wrong_mechanism(lin: Factory) -> None:
    req = lin()
    req["springs"][2]["attachment"] = {"base": [0, 0.1], "point": [0, 0.2]}
    assert ("springs", 2, "attachment") in _locs(req)


def test_planar_needs_attachments(lin: Factory) -> None:
    req = lin()
    del req["springs"][0]["attachment"]
    assert ("springs", 0, "between") in _locs(req)  # nor `between` for the planar_arm start
    req["springs"][0]["between"] = [1, 4]
    assert ("springs", 0, "between") in _locs(req)  # `between` for some, attachments for others
    for spring in req["springs"]:
        spring.pop("attachment", None)
        spring["between"] = [2, 5]
    assert ("springs", 0, "between") in _locs(req)


def test_min_stiffness_needs_a_bound(one_link: Factory) -> None:
    assert ("residual_bound",) in _locs(one_link() | {"objective": "min_stiffness"})


def test_non_finite_and_unknown_fields(one_link: Factory) -> None:
    req = one_link()
    req["mechanism"]["mass"] = float("nan")
    assert ("mechanism", "link", "mass") in _locs(req)
    assert ("colour",) in _locs(one_link() | {"colour": "red"})


def test_grid_workspace(one_link: Factory, lin: Factory) -> None:
    req = one_link()
    req["workspace"]["grid"] = [7]
    assert SpringFitProblem.model_validate(req).workspace.grid == [7]
    req["workspace"]["grid"] = [7, 7]
    assert ("workspace", "grid") in _locs(req)
    req["workspace"]["grid"] = [0]
    assert ("workspace", "grid", 0) in _locs(req)
    req = lin()
    req["workspace"]["grid"] = [100, 100, 100]  # 10^6 postures
    assert ("workspace", "grid") in _locs(req)


def test_between_is_for_planar_arms(one_link: Factory) -> None:
    assert ("springs", 0, "between") in _locs(one_link(between=[1, 2]))
