"""DNS rebinding: a loopback service without API keys answers only loopback Host names
(issue 19, item 10)."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.api.hosts import host_name
from service.main import create_app
from service.settings import Settings


def app_client(tmp: Path, **settings: object) -> TestClient:
    base = {"database_url": f"sqlite:///{tmp / 'h.db'}", "queue": "inline", "allowed_hosts": []}
    return TestClient(
        create_app(Settings(**{**base, **settings})),  # type: ignore[arg-type]
        base_url="http://127.0.0.1:8000",
    )


@pytest.mark.parametrize(
    ("host", "status"),
    [
        ("127.0.0.1:8000", 200),
        ("localhost:8000", 200),
        ("LocalHost", 200),
        ("[::1]:8000", 200),
        ("127.0.0.1", 200),
        ("evil.example", 421),
        ("evil.example:8000", 421),
        ("localhost.evil.example", 421),
        ("127.0.0.1.nip.io:8000", 421),
        ("testserver", 421),
        # Issue 28: the name ended at the bracket, and whatever followed was taken for a port.
        ("[::1]evil.example", 421),
        ("localhost:8000:evil.example", 421),
        ("localhost@evil.example", 421),
    ],
)
def test_only_loopback_host_names_are_answered_without_keys(
    tmp_path: Path, host: str, status: int
) -> None:
    with app_client(tmp_path) as c:
        r = c.get("/v1/designs", headers={"Host": host})
        assert r.status_code == status, r.text
        if status == 421:
            assert r.headers["content-type"] == "application/problem+json"
            assert "EQUIPOISE_ALLOWED_HOSTS" in r.json()["detail"]
            assert c.get("/healthz", headers={"Host": host}).status_code == 421


def test_allowed_hosts_add_names(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("EQUIPOISE_ALLOWED_HOSTS", "dev.internal, cad.lan")
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'h.db'}", queue="inline")
    assert settings.allowed_hosts == ["dev.internal", "cad.lan"]
    with TestClient(create_app(settings), base_url="http://127.0.0.1:8000") as c:
        assert c.get("/v1/designs", headers={"Host": "cad.lan:8000"}).status_code == 200
        assert c.get("/v1/designs", headers={"Host": "other.lan"}).status_code == 421


def test_with_keys_on_the_host_is_not_checked(tmp_path: Path) -> None:
    # Keys are what guard it then: another Host gets the key check's 401, not a 421.
    with app_client(tmp_path, auth=True) as c:
        assert c.get("/v1/designs", headers={"Host": "evil.example"}).status_code == 401


def test_host_name() -> None:
    assert host_name("[::1]:8000") == "[::1]"
    assert host_name("Example.COM:80") == "example.com"
    assert host_name("") == ""
    assert host_name("localhost:") == "localhost"
    assert host_name("[::1]evil.example") is None
    assert host_name("[::1]:80x") is None
    assert host_name("localhost:80:80") is None
