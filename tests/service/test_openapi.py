"""The OpenAPI document generates a good client: valid, verbs for operation ids, designs
typed per problem type, error bodies documented where they are sent, and content types
and limits as the server has them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from solvers.registry import registry
from tests.helpers.service import make_design

ROOT = Path(__file__).resolve().parents[2]
OPERATIONS = {
    ("post", "/v1/designs"): "create_design",
    ("get", "/v1/designs"): "list_designs",
    ("get", "/v1/designs/{design_id}"): "get_design",
    ("delete", "/v1/designs/{design_id}"): "delete_design",
    ("get", "/v1/designs/{design_id}/events"): "stream_design_events",
    ("get", "/v1/designs/{design_id}/files/{name}"): "get_design_file",
    ("put", "/v1/catalogues/{name}"): "put_catalogue",
    ("get", "/v1/catalogues/{name}"): "get_catalogue",
    ("delete", "/v1/catalogues/{name}"): "delete_catalogue",
    ("get", "/v1/catalogues"): "list_catalogues",
    ("get", "/v1/solvers"): "list_solvers",
    ("get", "/v1/examples"): "list_examples",
    ("get", "/v1/examples/{name}"): "get_example",
    ("get", "/healthz"): "healthz",
    ("get", "/readyz"): "readyz",
}


@pytest.fixture
def doc(client: TestClient) -> dict[str, Any]:
    document: dict[str, Any] = client.get("/openapi.json").json()
    return document


def _ref(schema: dict[str, Any]) -> str:
    return str(schema["$ref"]).rsplit("/", 1)[1]


def _operations(doc: dict[str, Any]) -> list[tuple[str, str, dict[str, Any]]]:
    return [(m, p, op) for p, ops in doc["paths"].items() for m, op in ops.items()]


def test_the_document_is_valid_openapi(doc: dict[str, Any]) -> None:
    from openapi_spec_validator import validate  # here: a quarter second at collection

    validate(doc)
    assert doc["openapi"].startswith("3.1")


def test_operation_ids_are_verbs(doc: dict[str, Any]) -> None:
    assert {(m, p): op["operationId"] for m, p, op in _operations(doc)} == OPERATIONS


def test_every_error_body_is_a_problem_detail_on_problem_json(doc: dict[str, Any]) -> None:
    seen = 0
    for method, path, op in _operations(doc):
        for status, response in op["responses"].items():
            if status[0] not in "45" or (path, status) == ("/readyz", "503"):
                continue
            content = response.get("content", {})
            assert list(content) == ["application/problem+json"], (method, path, status)
            assert _ref(content["application/problem+json"]["schema"]) == "ProblemDetail"
            seen += 1
        assert "HTTPValidationError" not in json.dumps(op), (method, path)
    assert seen > 50
    detail = doc["components"]["schemas"]["ProblemDetail"]
    assert set(detail["required"]) == {"title", "status"}
    items = detail["properties"]["errors"]["anyOf"][0]["items"]
    field_error = doc["components"]["schemas"][_ref(items)]
    assert set(field_error["required"]) == {"field", "pointer", "message", "kind"}


def test_a_real_422_matches_the_documented_problem_detail(
    client: TestClient, doc: dict[str, Any]
) -> None:
    from schemas.designs import ProblemDetail

    r = client.post("/v1/designs", json={"name": "x", "problem": {"type": "pulley"}})
    assert r.status_code == 422
    assert r.headers["content-type"] == "application/problem+json"
    body = ProblemDetail.model_validate(r.json())
    assert body.errors and {e.field for e in body.errors} >= {"problem.torque"}


@pytest.mark.parametrize(
    ("method", "path", "status"),
    [
        ("post", "/v1/designs", "201"),
        ("post", "/v1/designs", "202"),
        ("get", "/v1/designs/{design_id}", "200"),
        ("delete", "/v1/designs/{design_id}", "200"),
    ],
)
def test_designs_are_typed_per_problem_type(
    doc: dict[str, Any], method: str, path: str, status: str
) -> None:
    schemas = doc["components"]["schemas"]
    response = doc["paths"][path][method]["responses"][status]["content"]["application/json"]
    union = response["schema"]
    mapping = union["discriminator"]["mapping"]
    assert union["discriminator"]["propertyName"] == "type"
    assert set(mapping) == set(registry())
    assert sorted(_ref(m) for m in union["oneOf"]) == sorted(
        r.rsplit("/", 1)[1] for r in mapping.values()
    )
    for problem_type, ref in mapping.items():
        member = schemas[ref.rsplit("/", 1)[1]]
        props = member["properties"]
        assert props["type"]["const"] == problem_type
        solver = registry()[problem_type]
        assert _ref(props["problem"]) == solver.problem.__name__
        result_refs = [_ref(s) for s in props["result"]["anyOf"] if "$ref" in s]
        assert result_refs == [solver.result.__name__]
        # The result's own schema is there, with the shared outcome fields typed.
        result = schemas[solver.result.__name__]
        assert {"feasible", "buildable", "verification"} <= set(result["properties"])


def test_the_request_body_is_typed_and_wait_states_the_real_limit(
    doc: dict[str, Any], client: TestClient
) -> None:
    post = doc["paths"]["/v1/designs"]["post"]
    body = doc["components"]["schemas"][
        _ref(post["requestBody"]["content"]["application/json"]["schema"])
    ]
    assert set(body["properties"]["problem"]["discriminator"]["mapping"]) == set(registry())
    wait = next(p for p in post["parameters"] if p["name"] == "wait")
    limit = client.get("/v1/solvers").json()["limits"]["max_wait_s"]
    assert wait["schema"]["x-maximum-honoured"] == limit == 60
    assert "600" not in json.dumps(wait) and "At most 60 s" in wait["description"]
    # Longer waits are cut, not refused: no `maximum` a client would enforce.
    assert "maximum" not in json.dumps(wait["schema"]["anyOf"])
    r = client.post("/v1/designs?wait=6000", json={"name": "w", "problem": {"type": "test_sleep"}})
    assert r.status_code == 201


def test_file_content_types_are_the_ones_the_server_sends(
    client: TestClient, doc: dict[str, Any]
) -> None:
    documented = doc["paths"]["/v1/designs/{design_id}/files/{name}"]["get"]["responses"]["200"]
    body = json.loads((ROOT / "examples" / "pulley-endo2010-ordinary.json").read_text())
    design = make_design(client, body["problem"], wait=60)
    assert design["status"] == "succeeded", design
    assert {"profile.dxf", "profile.csv", "profile.svg"} <= set(design["links"]["files"])
    for url in design["links"]["files"].values():
        r = client.get(url)
        assert r.status_code == 200, url
        assert r.headers["content-type"].split(";")[0] in documented["content"], url


def test_events_are_documented_as_an_event_stream(doc: dict[str, Any]) -> None:
    ok = doc["paths"]["/v1/designs/{design_id}/events"]["get"]["responses"]["200"]
    assert list(ok["content"]) == ["text/event-stream"]
    assert "`progress`" in ok["description"] and "`status`" in ok["description"]


def test_same_named_models_get_distinct_titles(doc: dict[str, Any]) -> None:
    titles = [s.get("title") for s in doc["components"]["schemas"].values()]
    assert len(titles) == len(set(titles))
