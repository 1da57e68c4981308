"""Bad input: each gives a 4xx problem+json naming the problem, and stores nothing."""

from __future__ import annotations

import copy
import json
from collections.abc import Callable
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.helpers.service import contract_examples

PULLEY = contract_examples()["pulley-endo2010-inverted.json"]


def _mutate(fn: Callable[[dict[str, Any]], None]) -> str:
    body = copy.deepcopy(PULLEY)
    fn(body)
    return json.dumps(body)


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def apply(body: dict[str, Any]) -> None:
        *parents, last = path.split(".")
        node = body
        for p in parents:
            node = node[p]
        if value is _DELETE:
            del node[last]
        else:
            node[last] = value

    return apply


_DELETE = object()

BAD_BODIES = {
    "wrong type": (_mutate(_set("problem.spring.rate", "stiff")), 422, "problem.spring.rate"),
    "missing field": (_mutate(_set("problem.anchor", _DELETE)), 422, "problem.anchor"),
    "missing name": (_mutate(_set("name", _DELETE)), 422, "name"),
    "unknown field": (_mutate(_set("problem.colour", "red")), 422, "problem.colour"),
    "unknown nested field": (
        _mutate(_set("problem.spring.colour", "red")),
        422,
        "problem.spring.colour",
    ),
    "NaN": (
        _mutate(_set("problem.torque.mass", "NAN_HERE")).replace('"NAN_HERE"', "NaN"),
        422,
        "problem.torque.mass",
    ),
    "infinity": (
        _mutate(_set("problem.anchor.y", "INF")).replace('"INF"', "-Infinity"),
        422,
        "problem.anchor.y",
    ),
    "negative mass": (_mutate(_set("problem.torque.mass", -0.5)), 422, "problem.torque.mass"),
    "negative length": (_mutate(_set("problem.torque.length", -0.5)), 422, "problem.torque.length"),
    "zero rate": (_mutate(_set("problem.spring.rate", 0)), 422, "problem.spring.rate"),
    "array over bound": (_mutate(_set("problem.points", 10**9)), 422, "problem.points"),
    "unknown type": (_mutate(_set("problem.type", "no_such_solver")), 422, "problem"),
    "not an object": ("[1, 2, 3]", 422, "(body)"),
    "malformed JSON": ('{"name": "x", "problem": {', 400, None),
}


@pytest.mark.parametrize("case", sorted(BAD_BODIES))
def test_bad_input_is_problem_json_and_stores_nothing(client: TestClient, case: str) -> None:
    body, status, field = BAD_BODIES[case]
    r = client.post("/v1/designs", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    assert problem["status"] == status and problem["title"] and problem["detail"]
    if field is not None:
        fields = [e["field"] for e in problem["errors"]]
        assert field in fields, fields
        assert field in problem["detail"]
    assert client.get("/v1/designs").json()["count"] == 0


def test_body_over_the_limit_is_413(client: TestClient) -> None:
    big = json.dumps({"name": "x" * 300_000, "problem": {"type": "test_sleep"}})
    r = client.post("/v1/designs", content=big, headers={"Content-Type": "application/json"})
    assert r.status_code == 413
    assert r.headers["content-type"] == "application/problem+json"
    assert "EQUIPOISE_MAX_BODY_BYTES" in r.json()["detail"]

    def chunks() -> Any:  # no Content-Length: the limit is enforced while reading
        for _ in range(30):
            yield b" " * 10_000
        yield b'{"name": "x", "problem": {"type": "test_sleep"}}'

    r = client.post("/v1/designs", content=chunks(), headers={"Content-Type": "application/json"})
    assert r.status_code == 413
    assert client.get("/v1/designs").json()["count"] == 0


def test_wrong_method_is_405_problem_json(client: TestClient) -> None:
    r = client.put("/v1/designs")
    assert r.status_code == 405 and r.headers["content-type"] == "application/problem+json"
    assert "PUT" in r.json()["detail"]


def test_bad_query_parameters_name_the_parameter(client: TestClient) -> None:
    r = client.get("/v1/designs?limit=0")
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "query.limit"
    r = client.get("/v1/designs?status=done")
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "query.status"
    r = client.post("/v1/designs?wait=-1", json={"name": "x", "problem": {"type": "test_sleep"}})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "query.wait"
    assert client.get("/v1/designs").json()["count"] == 0


def test_sizes_and_bad_plugin_fields(client: TestClient) -> None:
    r = client.post(
        "/v1/designs", json={"name": "x", "problem": {"type": "test_sleep", "seconds": -1}}
    )
    assert r.status_code == 422
    assert r.json()["errors"][0] == {
        "field": "problem.seconds",
        "pointer": "/problem/seconds",
        "message": "Input should be greater than or equal to 0",
        "kind": "greater_than_equal",
    }


def test_size_limits_come_from_settings_and_name_the_field(tmp_path: Any) -> None:
    from service.main import create_app
    from service.settings import Settings

    settings = Settings(
        database_url=f"sqlite:///{tmp_path / 'l.db'}",
        queue="inline",
        workers=1,
        max_samples=500,
        max_links=3,
        max_enumeration=10,
        max_points=100,
    )
    examples = contract_examples()
    with TestClient(create_app(settings)) as client:
        limits = client.get("/v1/solvers").json()["limits"]
        assert (limits["max_samples"], limits["max_links"], limits["max_enumeration"]) == (
            500,
            3,
            10,
        )
        r = client.post("/v1/designs", json=examples["planar-arm-lin2012.json"])
        assert r.status_code == 422 and r.headers["content-type"] == "application/problem+json"
        fields = {e["field"]: e["message"] for e in r.json()["errors"]}
        assert set(fields) == {"problem.links", "problem.samples"}
        assert "EQUIPOISE_MAX_SAMPLES" in fields["problem.samples"]
        r = client.post("/v1/designs", json=examples["planar-topology-n5.json"])
        assert {e["field"] for e in r.json()["errors"]} == {"problem.links", "problem.limit"}
        r = client.post("/v1/designs", json=examples["pulley-endo2010-inverted.json"])
        assert [e["field"] for e in r.json()["errors"]] == ["problem.points"]
        ordinary = examples["pulley-endo2010-ordinary.json"]  # endo2010: 80 angle steps
        assert client.post("/v1/designs", json=ordinary).status_code == 202
        finer = {**ordinary, "problem": {**ordinary["problem"], "step_deg": 0.5}}  # 159 steps
        r = client.post("/v1/designs", json=finer)
        assert [e["field"] for e in r.json()["errors"]] == ["problem.step_deg"]
        ok = client.post(
            "/v1/designs?wait=30",
            json={"name": "small", "problem": {"type": "planar_topology", "links": 3, "limit": 10}},
        )
        assert ok.status_code == 201, ok.text
        assert client.get("/v1/designs").json()["count"] == 2


def test_405_lists_every_allowed_method(client: TestClient) -> None:
    # Before: an empty Allow header and the text "it allows " (included routers were
    # not looked into).
    r = client.put("/v1/designs")
    assert r.status_code == 405 and r.headers["allow"] == "GET, POST"
    assert r.json()["detail"].endswith("it allows GET, POST")
    assert client.patch("/v1/designs/x").headers["allow"] == "DELETE, GET"


def test_a_body_that_is_not_json_is_415(client: TestClient) -> None:
    r = client.post(
        "/v1/designs",
        content=b"name=x",
        headers={"Content-Type": "application/x-www-form-urlencoded"},
    )
    assert r.status_code == 415 and r.headers["content-type"] == "application/problem+json"
    assert "application/json" in r.json()["detail"]


def test_a_cursor_with_a_naive_datetime_is_422_not_500(client: TestClient) -> None:
    import base64

    forged = base64.urlsafe_b64encode(json.dumps(["2026-01-01T00:00:00", "x"]).encode())
    r = client.get("/v1/designs", params={"cursor": forged.decode().rstrip("=")})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "cursor"
