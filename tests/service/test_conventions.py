"""The service's conventions, checked directly: repo functions leave the commit to their
caller, the Dramatiq backend uses the settings it is given, and DesignStatus keeps the
wire format of the Literal it replaced."""

from __future__ import annotations

from pathlib import Path

import pytest
from pydantic import TypeAdapter, ValidationError

from schemas.designs import DesignStatus
from service.db import repo
from service.db.migrate import upgrade
from service.db.session import make_engine, make_sessionmaker, session_scope
from service.settings import Settings


def test_repo_functions_leave_the_commit_to_the_unit_of_work(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'u.db'}")
    upgrade(engine)
    factory = make_sessionmaker(engine)
    fields = {
        "owner": "-",
        "name": "n",
        "problem_type": "test_sleep",
        "problem": {"type": "test_sleep"},
        "solver_version": "0",
    }
    with factory() as s:
        repo.create_design(s, **fields)  # type: ignore[arg-type]
    with factory() as s:
        assert repo.next_queued_ids(s) == [], "a repo function committed"
    with session_scope(factory) as s:
        design_id = repo.create_design(s, **fields).id  # type: ignore[arg-type]
    with factory() as s:
        assert repo.claim_design(s, design_id, worker="w", lease_s=5)
    with factory() as s:
        assert repo.status_of(s, design_id) == DesignStatus.QUEUED, "the claim committed"
    with session_scope(factory) as s:
        assert repo.claim_design(s, design_id, worker="w", lease_s=5)
    with factory() as s:
        assert repo.status_of(s, design_id) is DesignStatus.RUNNING
        assert not repo.claim_design(s, design_id, worker="other", lease_s=5)
    engine.dispose()


def test_dramatiq_backend_uses_the_settings_it_is_given(tmp_path: Path) -> None:
    from service.jobs.dramatiq import DramatiqQueue

    settings = Settings(
        database_url=f"sqlite:///{tmp_path / 'd.db'}",
        queue="dramatiq",
        redis_url="redis://127.0.0.1:1/3",
        redis_namespace="injected",
        time_limit_s=7,
    )
    queue = DramatiqQueue(settings, make_sessionmaker(make_engine(settings.database_url)))
    assert queue.broker.namespace == "injected" and queue.done_channel == "injected:done"
    kwargs = queue.broker.client.connection_pool.connection_kwargs
    assert (kwargs["port"], kwargs["db"]) == (1, 3)
    assert queue.solve_design.options["time_limit"] == 7000
    assert queue.solve_design.broker is queue.broker


def test_design_status_keeps_the_wire_format_of_its_literal() -> None:
    status = TypeAdapter(DesignStatus)
    assert status.json_schema() == {"enum": [s.value for s in DesignStatus], "type": "string"}
    assert status.validate_json('"running"') is DesignStatus.RUNNING
    assert status.dump_json(DesignStatus.RUNNING) == b'"running"'
    with pytest.raises(ValidationError) as err:
        status.validate_python("done")
    assert err.value.errors()[0]["type"] == "literal_error"
    assert [s for s in DesignStatus if s.finished] == ["succeeded", "failed", "cancelled"]
