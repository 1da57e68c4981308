"""A refused body says what it most likely meant (:mod:`service.hints`): a problem sent
without its ``{name, problem}`` wrapper is one error naming the body, and a misspelt
field gets "did you mean"; every other 422 is as pydantic words it."""

from __future__ import annotations

import json
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.helpers.service import CONTRACT

PULLEY: dict[str, Any] = json.loads((CONTRACT / "pulley-endo2010-inverted.json").read_text())


def _post(client: TestClient, body: Any) -> dict[str, Any]:
    r = client.post("/v1/designs", json=body)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"] == "application/problem+json"
    answer: dict[str, Any] = r.json()
    return answer


@pytest.mark.parametrize("problem", [PULLEY["problem"], {"type": "test_sleep"}])
def test_a_problem_alone_is_one_error_saying_to_wrap_it(
    client: TestClient, problem: dict[str, Any]
) -> None:
    answer = _post(client, problem)
    kind = problem["type"]
    wrapped = f'{{"name": "...", "problem": {{"type": "{kind}", ...}}}}'
    assert answer["detail"] == (
        f"this body is a `{kind}` problem on its own; send it inside a design: {wrapped}"
    )
    assert answer["errors"] == [
        {
            "field": "(body)",
            "pointer": "/",
            "message": answer["detail"],
            "kind": "problem_not_wrapped",
        }
    ]


def test_an_object_that_is_no_known_problem_keeps_its_field_errors(client: TestClient) -> None:
    answer = _post(client, {"type": "nope", "rate": 1})
    assert [e["field"] for e in answer["errors"]] == ["name", "problem", "type", "rate"]


@pytest.mark.parametrize(
    ("change", "field", "meant"),
    [
        (lambda p: p["spring"].update(rat=p["spring"].pop("rate")), "problem.spring.rat", "rate"),
        (lambda p: p.update(anchr=p.pop("anchor")), "problem.anchr", "anchor"),
        (lambda p: p.update(pionts=p.pop("points")), "problem.pionts", "points"),
        (lambda p: p["boundary"].update(theta=0.0), "problem.boundary.theta", "theta_deg"),
    ],
)
def test_a_misspelt_field_gets_did_you_mean(
    client: TestClient, change: Any, field: str, meant: str
) -> None:
    body = json.loads(json.dumps(PULLEY))
    change(body["problem"])
    errors = {e["field"]: e for e in _post(client, body)["errors"]}
    assert errors[field]["message"] == (f"Extra inputs are not permitted; did you mean `{meant}`?")
    assert errors[field]["kind"] == "extra_forbidden"


def test_a_name_close_to_no_field_gets_no_guess(client: TestClient) -> None:
    body = json.loads(json.dumps(PULLEY))
    body["problem"]["colour"] = "red"
    answer = _post(client, body)
    assert answer["errors"][0]["message"] == "Extra inputs are not permitted"


def test_a_misspelt_wrapper_field_gets_did_you_mean(client: TestClient) -> None:
    answer = _post(client, {"nmae": "x", "problem": {"type": "test_sleep"}})
    messages = {e["field"]: e["message"] for e in answer["errors"]}
    assert messages["nmae"] == "Extra inputs are not permitted; did you mean `name`?"
    assert messages["name"] == "Field required"
