"""CORS from EQUIPOISE_CORS_ORIGINS: none by default; listed origins with credentials;
`*` without; preflights answered; refused origins get no CORS headers."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError

from service.main import create_app
from service.settings import Settings

CAD = "https://cad.example.com"
PREFLIGHT = {
    "Access-Control-Request-Method": "POST",
    "Access-Control-Request-Headers": "authorization, content-type, idempotency-key",
}
SLEEP = {"name": "cors", "problem": {"type": "test_sleep"}}


def _client(tmp_path: Path, origins: str) -> TestClient:
    settings = Settings(
        database_url=f"sqlite:///{tmp_path / 'cors.db'}", queue="inline", cors_origins=origins
    )
    return TestClient(create_app(settings))


@pytest.fixture
def listed(tmp_path: Path) -> Iterator[TestClient]:
    with _client(tmp_path, f"{CAD}, http://localhost:3000/") as c:
        yield c


def test_without_origins_there_are_no_cors_headers_and_options_says_what_is_allowed(
    client: TestClient,
) -> None:
    r = client.options("/v1/designs", headers={"Origin": CAD, **PREFLIGHT})
    assert r.status_code == 405
    assert r.headers["Allow"] == "GET, POST"
    assert not [h for h in r.headers if h.lower().startswith("access-control-")]
    assert r.headers["content-type"] == "application/problem+json"
    r = client.get("/v1/designs", headers={"Origin": CAD})
    assert r.status_code == 200
    assert "access-control-allow-origin" not in r.headers
    assert client.request("PATCH", "/v1/designs/x").headers["Allow"] == "DELETE, GET"


def test_a_listed_origin_gets_its_preflight_answered_with_credentials(listed: TestClient) -> None:
    r = listed.options("/v1/designs", headers={"Origin": CAD, **PREFLIGHT})
    assert r.status_code == 200
    assert r.headers["access-control-allow-origin"] == CAD
    assert r.headers["access-control-allow-credentials"] == "true"
    assert "Origin" in r.headers["vary"]
    assert "POST" in r.headers["access-control-allow-methods"]
    # The Fetch standard never lets `*` stand for Authorization: it must be named.
    allowed = {h.strip().lower() for h in r.headers["access-control-allow-headers"].split(",")}
    assert {"authorization", "content-type", "idempotency-key"} <= allowed
    assert int(r.headers["access-control-max-age"]) > 0


def test_a_listed_origin_reads_responses_and_the_headers_it_needs(listed: TestClient) -> None:
    r = listed.post("/v1/designs?wait=5", json=SLEEP, headers={"Origin": "http://localhost:3000"})
    assert r.status_code == 201
    assert r.headers["access-control-allow-origin"] == "http://localhost:3000"
    assert r.headers["access-control-allow-credentials"] == "true"
    assert "Origin" in r.headers["vary"]
    exposed = {h.strip().lower() for h in r.headers["access-control-expose-headers"].split(",")}
    assert {"location", "retry-after", "idempotent-replayed"} <= exposed
    # Errors too: a browser can only read a 422's problem body with the CORS headers.
    bad = listed.post("/v1/designs", json={"name": ""}, headers={"Origin": CAD})
    assert bad.status_code == 422
    assert bad.headers["access-control-allow-origin"] == CAD


def test_an_origin_not_listed_is_refused(listed: TestClient) -> None:
    for origin in (
        "https://evil.example.com",
        "https://cad.example.com.evil.example.com",
        "http://cad.example.com",
    ):
        r = listed.options("/v1/designs", headers={"Origin": origin, **PREFLIGHT})
        assert r.status_code == 400, origin
        assert "access-control-allow-origin" not in r.headers
        assert r.headers["content-type"] == "application/problem+json"
        assert r.json()["detail"].startswith("not allowed in this preflight: origin")
        r = listed.get("/v1/designs", headers={"Origin": origin})
        assert r.status_code == 200
        assert "access-control-allow-origin" not in r.headers


def test_any_origin_is_allowed_without_credentials(tmp_path: Path) -> None:
    with _client(tmp_path, "*") as c:
        r = c.options("/v1/designs", headers={"Origin": CAD, **PREFLIGHT})
        assert r.status_code == 200
        assert r.headers["access-control-allow-origin"] == "*"
        assert "access-control-allow-credentials" not in r.headers
        # Even a request with a cookie gets `*`, never its origin echoed with credentials.
        r = c.get("/v1/designs", headers={"Origin": CAD, "Cookie": "session=1"})
        assert r.headers["access-control-allow-origin"] == "*"
        assert "access-control-allow-credentials" not in r.headers


def test_origins_setting_is_checked(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("EQUIPOISE_CORS_ORIGINS", "https://a.example, http://localhost:8080/")
    assert Settings().cors_origins == ["https://a.example", "http://localhost:8080"]
    monkeypatch.delenv("EQUIPOISE_CORS_ORIGINS")
    assert Settings().cors_origins == []
    for bad in ("cad.example.com", "*, https://a.example"):
        with pytest.raises(ValidationError, match="CORS origin"):
            Settings(cors_origins=bad)
