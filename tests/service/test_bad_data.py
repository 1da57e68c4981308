"""Bad data is a 4xx naming the field, never a 500 (issue 19, item 9), on SQLite and on
PostgreSQL alike: PostgreSQL cannot store U+0000, so both refuse it at validation."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from service.main import create_app
from service.settings import Settings
from tests.service.pg import pg_schema_url

SPRING = {"part_number": "A-1", "rate": 1150.0, "initial_tension": 14.71,
          "max_extension": 0.07521, "free_length": 0.1, "outer_diameter": 0.012, "mass": 0.038}


@contextmanager
def database(kind: str, tmp: Path) -> Iterator[str]:
    if kind == "sqlite":
        yield f"sqlite:///{tmp / 'bad.db'}"
    else:
        with pg_schema_url() as url:
            yield url


@pytest.fixture(params=["sqlite", "postgresql"])
def any_client(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[TestClient]:
    with database(request.param, tmp_path) as url:
        settings = Settings(database_url=url, queue="inline", workers=2, lease_s=2.0,
                            max_body_bytes=200_000)
        with TestClient(create_app(settings), raise_server_exceptions=False) as c:
            yield c


def fields(r: Any) -> list[str]:
    return [e["field"] for e in r.json()["errors"]]


def test_nul_characters_are_a_422_naming_the_field(any_client: TestClient) -> None:
    c = any_client
    r = c.post("/v1/designs", json={"name": "a\x00b", "problem": {"type": "test_sleep"}})
    assert r.status_code == 422 and fields(r) == ["name"], r.text
    r = c.post("/v1/designs", json={"name": "a", "problem": {"type": "test_sleep",
                                                             "tag": "x\x00"}})
    assert r.status_code == 422 and fields(r) == ["problem.tag"], r.text
    r = c.put("/v1/catalogues/parts", json={"springs": [SPRING, {**SPRING,
                                                                 "part_number": "B\x00"}]})
    assert r.status_code == 422 and fields(r) == ["springs.1.part_number"], r.text
    csv = ("part_number,rate [N/mm],initial_tension [N],max_extension [mm],free_length [mm],"
           "outer_diameter [mm],mass [g]\nA\x00,1.15,14.71,75.21,100,12,38\n")
    r = c.put("/v1/catalogues/parts", json={"csv": csv})
    assert r.status_code == 422 and fields(r) == ["csv"], r.text
    # Nothing was stored half-way.
    assert c.get("/v1/designs").json()["count"] == 0
    assert c.get("/v1/catalogues").json()["count"] == 0


def test_nul_in_ids_and_filters_is_not_a_500(any_client: TestClient) -> None:
    c = any_client
    assert c.get("/v1/designs/a%00b").status_code == 404
    assert c.delete("/v1/designs/a%00b").status_code == 404
    assert c.get("/v1/designs/a%00b/files/profile.svg").status_code == 404
    r = c.get("/v1/designs?type=a%00b")
    assert r.status_code == 422 and fields(r) == ["query.type"], r.text


CSV_HEADER = ("part_number,rate [N/mm],initial_tension [N],max_extension [mm],free_length [mm],"
              "outer_diameter [mm],mass [g]\n")


def test_a_csv_cell_longer_than_the_csv_module_reads_is_a_422_naming_the_field(
        client: TestClient) -> None:
    # The csv module refuses a field over 131,072 characters with _csv.Error (was a 500).
    csv = CSV_HEADER + "A," + "1" * 140_000 + ",14.71,75.21,100,12,38\n"
    r = client.put("/v1/catalogues/long", json={"csv": csv})
    assert r.status_code == 422 and fields(r) == ["csv"], r.text
    assert "row 2" in r.json()["errors"][0]["message"]
    problem = {"type": "pulley_design", "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
               "within_deg": [0, 90], "points": 300, "catalogue": {"csv": csv}}
    r = client.post("/v1/designs", json={"name": "x", "problem": problem})
    assert r.status_code == 422 and fields(r) == ["problem.catalogue.csv"], r.text
    # A bad value in a PUT's CSV is located at csv too, not at the whole body.
    r = client.put("/v1/catalogues/bad", json={"csv": CSV_HEADER + "A,x,1,1,1,1,1\n"})
    assert r.status_code == 422 and fields(r) == ["csv"], r.text
