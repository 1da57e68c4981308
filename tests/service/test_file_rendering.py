"""The result is stored, and ``POST ?wait`` answered, before the files are rendered; while a
file is being written the design lists it in ``links.rendering`` and a GET of it waits,
then answers 503 with Retry-After; a file not written in time is listed as unavailable
(issue 16.6, issue 19.3)."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from schemas.designs import DesignStatus
from service import designs, files, representation
from service.api import compression
from service.db import repo
from service.db.models import Design, DesignFile
from service.db.session import session_scope
from service.jobs import run
from service.main import create_app
from service.settings import Settings
from solvers.registry import get_solver
from tests.helpers.service import claimed_design, rendered

EXAMPLES = Path(__file__).parents[2] / "examples"
# the 2000-point example cut to 200 points: quick to solve, with every pulley file
BODY: dict[str, Any] = json.loads((EXAMPLES / "pulley-endo2010-inverted.json").read_text())
BODY["problem"]["points"] = 200


@pytest.fixture
def gate(monkeypatch: pytest.MonkeyPatch) -> Iterator[threading.Event]:
    """STEP files are written only once the gate opens (at most 15 s later)."""
    opened = threading.Event()
    real = files.render_one

    def held(problem_type: str, name: str, *args: Any, **kwargs: Any) -> Any:
        if name.endswith(".step"):
            opened.wait(15)
        return real(problem_type, name, *args, **kwargs)

    monkeypatch.setattr(files, "render_one", held)
    yield opened
    opened.set()


def _client(tmp_path: Path, **overrides: Any) -> TestClient:
    settings = Settings(
        database_url=f"sqlite:///{tmp_path / 'equipoise.db'}",
        queue="inline",
        workers=2,
        lease_s=2.0,
        **overrides,
    )
    return TestClient(create_app(settings))


def test_post_wait_answers_once_the_result_is_stored(
    tmp_path: Path, gate: threading.Event, monkeypatch: pytest.MonkeyPatch
) -> None:
    with _client(tmp_path, file_wait_s=0) as client:
        r = client.post("/v1/designs?wait=5", json=BODY)
        # before: the worker rendered every file before the design succeeded, so this
        # waited for the held STEP file and answered 202, still running
        assert r.status_code == 201, r.text
        d = r.json()
        assert d["status"] == "succeeded" and d["result"]["feasible"]
        links = d["links"]
        assert "profile.step" in links["files"] and "profile.step" in links["rendering"]
        assert set(links["rendering"]) <= set(links["files"])
        step = client.get(links["files"]["profile.step"])
        assert step.status_code == 503 and step.headers["retry-after"] == "1"
        assert step.headers["content-type"] == "application/problem+json"
        assert "being rendered" in step.json()["detail"]
        # the quick files come first and are served while STEP is held
        deadline = time.monotonic() + 30
        while client.get(links["self"]).json()["links"]["rendering"] != ["profile.step"]:
            assert time.monotonic() < deadline
            time.sleep(0.05)
        svg = client.get(links["files"]["profile.svg"])
        assert svg.status_code == 200 and svg.content.lstrip().startswith(b"<")
        # its body can still change: gzipped afresh each time (quickly), never kept
        levels: list[int] = []
        real = compression.gzip.compress
        monkeypatch.setattr(
            compression.gzip,
            "compress",
            lambda data, level, **kw: levels.append(level) or real(data, level, **kw),
        )
        for _ in range(2):
            again = client.get(links["self"], headers={"Accept-Encoding": "gzip"})
            assert again.headers["content-encoding"] == "gzip"
            assert again.json()["links"]["rendering"] == ["profile.step"]
        assert levels == [compression.LEVEL_EACH] * 2
        gate.set()
        d = rendered(client, d)  # not a stale body: GETs of a rendering design are not kept
        assert d["links"]["rendering"] == [] and set(d["links"]["files"]) == set(links["files"])
        assert d["progress"]["stage"] == "done"
        got = client.get(links["files"]["profile.step"])
        assert got.status_code == 200 and got.content.startswith(b"ISO-10303-21")
        with client.app.state.sessionmaker() as s:  # type: ignore[attr-defined]
            row = s.get(Design, d["id"])
            assert row is not None and row.stage == "done" and row.lease_expires_at is None


def test_a_file_get_waits_for_the_file_being_written(tmp_path: Path, gate: threading.Event) -> None:
    with _client(tmp_path, file_wait_s=10) as client:
        d = client.post("/v1/designs?wait=5", json=BODY).json()
        assert d["status"] == "succeeded" and "profile.step" in d["links"]["rendering"]
        threading.Timer(0.3, gate.set).start()
        got = client.get(d["links"]["files"]["profile.step"])
        assert got.status_code == 200 and got.content.startswith(b"ISO-10303-21")


def _claimed_pulley(tmp_path: Path) -> tuple[Any, str]:
    problem = get_solver("pulley").problem.model_validate(BODY["problem"])
    return claimed_design(tmp_path / "run.db", problem.model_dump(mode="json"))


def test_files_not_written_within_the_time_limit_are_listed_as_missing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    factory, design_id = _claimed_pulley(tmp_path)
    limit_s = 3.0
    real = files.render_one

    def slow_step(problem_type: str, name: str, *args: Any, **kwargs: Any) -> Any:
        if name.endswith(".step"):  # a writer that runs past the design's time limit
            with factory() as s:
                row = s.get(Design, design_id)
                assert row is not None and row.started_at is not None
                late = (row.started_at - repo.utcnow()).total_seconds() + limit_s + 0.3
            time.sleep(max(0.0, late))
        return real(problem_type, name, *args, **kwargs)

    monkeypatch.setattr(files, "render_one", slow_step)
    woken: list[str] = []
    status = run.run_design(
        factory, design_id, worker="w", lease_s=5, time_limit_s=limit_s, stored=woken.append
    )
    assert status == DesignStatus.SUCCEEDED and woken and set(woken) == {design_id}
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None and row.stage == repo.RENDERING
        stored = {f.name for f in s.query(DesignFile).filter_by(design_id=design_id)}
        assert "profile.step" not in stored and "profile.svg" in stored
        states = designs.file_states(row)
        assert states.rendering == [] and "profile.step" not in states.offered
        assert states.missing["profile.step"] == representation.NOT_WRITTEN
        with pytest.raises(files.FileUnavailable, match="time limit"):
            designs.stored_file(s, row, "profile.step")
        assert designs.stored_file(s, row, "profile.svg")[0].media_type == "image/svg+xml"


def _writing_the_held_step(factory: Any, design_id: str) -> threading.Thread:
    """A worker thread running the claimed design, once it has succeeded and is writing the
    STEP file the ``gate`` holds."""
    worker = threading.Thread(
        target=run.run_design, args=(factory, design_id), kwargs={"worker": "w", "lease_s": 5}
    )
    worker.start()
    deadline = time.monotonic() + 30
    while True:
        with factory() as s:
            row = s.get(Design, design_id)
            assert row is not None
            if row.status == DesignStatus.SUCCEEDED and designs.file_states(row).rendering == [
                "profile.step"
            ]:
                return worker
        assert time.monotonic() < deadline
        time.sleep(0.05)


def test_a_design_deleted_while_its_files_are_written_stores_none(
    tmp_path: Path, gate: threading.Event, caplog: pytest.LogCaptureFixture
) -> None:
    factory, design_id = _claimed_pulley(tmp_path)
    worker = _writing_the_held_step(factory, design_id)
    with session_scope(factory) as s:
        assert repo.delete_finished(s, design_id)
    gate.set()
    worker.join(timeout=30)
    assert not worker.is_alive()
    with factory() as s:
        assert s.query(DesignFile).filter_by(design_id=design_id).count() == 0
    assert not [r for r in caplog.records if r.levelname == "ERROR"], caplog.text


def test_a_file_its_writer_fails_on_is_listed_missing_with_the_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    factory, design_id = _claimed_pulley(tmp_path)
    real = files.render

    def broken_svg(problem_type: str, name: str, *args: Any) -> Any:
        if name == "profile.svg":
            raise ValueError("a writer's bug")
        return real(problem_type, name, *args)

    monkeypatch.setattr(files, "render", broken_svg)
    status = run.run_design(factory, design_id, worker="w", lease_s=5)
    assert status == DesignStatus.SUCCEEDED  # the result stands; one file is missing
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None and row.stage == "done"
        why = designs.file_states(row).missing["profile.svg"]
        assert why.startswith(files.UNWRITTEN) and "ValueError: a writer's bug" in why
        with pytest.raises(files.FileUnavailable, match="a writer's bug"):
            designs.stored_file(s, row, "profile.svg")
        assert designs.stored_file(s, row, "profile.csv")[0].content


def test_a_file_stored_while_its_get_reads_is_never_a_404(
    tmp_path: Path, gate: threading.Event, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A file GET reads the file's row and which files are stored in two statements; the
    worker may commit the file between them (SQLite outside a write and PostgreSQL's read
    committed give each statement the latest commit). It then answers "being rendered"
    (asked again, it is served), never "has no file": a 404 for a file the design offers
    was seen in full runs on a loaded machine (test_team, test_contract_example_lifecycle)."""
    factory, design_id = _claimed_pulley(tmp_path)
    worker = _writing_the_held_step(factory, design_id)

    def step_stored() -> bool:
        with factory() as s:
            return s.get(DesignFile, (design_id, "profile.step")) is not None

    real = repo.design_file
    raced: list[bool] = []

    def then_the_worker_commits(session: Any, key: str, name: str) -> Any:
        row = real(session, key, name)
        if not raced:  # the worker stores the file right after this statement
            raced.append(True)
            gate.set()
            until = time.monotonic() + 30
            while not step_stored():
                assert time.monotonic() < until
                time.sleep(0.02)
        return row

    monkeypatch.setattr(repo, "design_file", then_the_worker_commits)
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None
        with pytest.raises(designs.FileRendering):  # was FileUnavailable: "has no file"
            designs.stored_file(s, row, "profile.step")
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None
        assert designs.stored_file(s, row, "profile.step")[0].content.startswith(b"ISO-10303")
    worker.join(timeout=30)
    assert not worker.is_alive()
