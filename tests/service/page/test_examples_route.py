"""GET /v1/examples and /v1/examples/{name}: the repo's example requests, for the page;
GET /static/{name}: the page's own files, and nothing beside them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from tests import contract


def test_every_example_is_listed_with_its_type(client: TestClient) -> None:
    listed = client.get("/v1/examples").json()["data"]
    files = contract.examples()
    assert [e["name"] + ".json" for e in listed] == sorted(files)
    for e in listed:
        body = files[e["name"] + ".json"]
        assert e["type"] == body["problem"]["type"] and e["title"] == body["name"]


@pytest.mark.parametrize("name", sorted(contract.examples()))
def test_an_example_is_the_file_and_posts(client: TestClient, name: str) -> None:
    body = client.get(f"/v1/examples/{name.removesuffix('.json')}").json()
    assert body == contract.example(name)
    assert client.get(f"/v1/examples/{name}").json() == body  # with the suffix too


@pytest.mark.parametrize("name", ["nope", "..%2Fpyproject", ".hidden", "a" * 150])
def test_unknown_or_unsafe_names_are_404(client: TestClient, name: str) -> None:
    r = client.get(f"/v1/examples/{name}")
    assert r.status_code == 404 and r.headers["content-type"] == "application/problem+json"


def test_examples_dir_setting(
    client: TestClient, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "mine.json").write_text(
        json.dumps({"name": "Mine", "problem": {"type": "test_sleep"}})
    )
    (tmp_path / "not-a-request.json").write_text('{"hello": 1}')
    (tmp_path / "broken.json").write_text("{")
    monkeypatch.setenv("EQUIPOISE_EXAMPLES_DIR", str(tmp_path))
    assert client.get("/v1/examples").json()["data"] == [
        {"name": "mine", "title": "Mine", "type": "test_sleep"}
    ]
    assert client.get("/v1/examples/not-a-request").status_code == 404
    monkeypatch.setenv("EQUIPOISE_EXAMPLES_DIR", str(tmp_path / "absent"))
    assert client.get("/v1/examples").json() == {"data": []}


def test_static_assets(client: TestClient) -> None:
    r = client.get("/static/app.js")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/javascript")
    assert client.get("/static/page.css").headers["content-type"].startswith("text/css")
    for bad in ("index.html", "nope.js", "..%2F__init__.py", ".x.js"):
        assert client.get(f"/static/{bad}").status_code == 404, bad
