"""torque.svg of a spring_fit design."""

from __future__ import annotations

import pytest

from schemas.fit import SpringFitProblem
from service.files import FileUnavailable, file_names, render
from solvers.fit import solve_spring_fit


def _problem(**spring: object) -> SpringFitProblem:
    return SpringFitProblem.model_validate(
        {
            "type": "spring_fit",
            "mechanism": {"kind": "link", "length": 0.5, "mass": 2.0, "com": 0.3},
            "springs": [
                {
                    "attachment": {"base": [0.0, 0.5], "point": [0.0, 0.3]},
                    "free_length": {"min": 0.05, "max": 0.5},
                }
                | spring
            ],
            "workspace": {
                "joints": [{"min_deg": -90, "max_deg": 90}],
                "samples": 40,
                "check_samples": 100,
            },
            "search": {"enabled": False},
        }
    )


def test_torque_svg() -> None:
    problem = _problem()
    result = solve_spring_fit(problem)
    assert "torque.svg" in file_names("spring_fit")
    out = render("spring_fit", "torque.svg", problem, result)
    assert out.media_type == "image/svg+xml"
    text = out.content.decode()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    assert "torque reduction" in text and "zero-free-length ideal" in text


def test_no_svg_without_springs() -> None:
    problem = _problem(max_extension=0.001)
    result = solve_spring_fit(problem)
    assert not result.feasible
    with pytest.raises(FileUnavailable):
        render("spring_fit", "torque.svg", problem, result)


def _body(**spring: object) -> dict[str, object]:
    return {"name": "fit", "problem": _problem(**spring).model_dump(mode="json")}


def test_service_fit_and_torque_svg(client) -> None:  # type: ignore[no-untyped-def]
    r = client.post("/v1/designs?wait=30", json=_body())
    assert r.status_code == 201, r.text
    design = r.json()
    assert design["status"] == "succeeded" and design["result"]["feasible"] is True
    svg = client.get(design["links"]["files"]["torque.svg"])
    assert svg.status_code == 200 and svg.headers["content-type"].startswith("image/svg+xml")


def test_service_infeasible_fit_is_succeeded_with_status(client) -> None:  # type: ignore[no-untyped-def]
    r = client.post("/v1/designs?wait=30", json=_body(max_extension=0.001))
    design = r.json()
    assert design["status"] == "succeeded", r.text
    result = design["result"]
    assert result["feasible"] is False and result["solver_status"] == "infeasible"
    assert result["code"] == "infeasible"


def test_service_crossing_bounds_is_422_naming_the_field(client) -> None:  # type: ignore[no-untyped-def]
    body = _body()
    body["problem"]["springs"][0]["rate"] = {"min": 10.0, "max": 1.0}  # type: ignore[index]
    r = client.post("/v1/designs", json=body)
    assert r.status_code == 422
    assert [e["field"] for e in r.json()["errors"]] == ["problem.springs.0.rate.min"]
