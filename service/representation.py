"""How a stored design is shown: the full representation (GET) and the list summary.

Kept apart from :mod:`service.designs` and the database so that ``equipoise solve`` can
shape a design exactly as the API does without importing SQLAlchemy: anything with the
fields of :class:`StoredDesign` (a ``Design`` row, or the CLI's own record) is shown.
"""

from __future__ import annotations

import json
from datetime import datetime
from typing import Any, Protocol

from schemas.designs import (
    DesignLinks,
    DesignPublic,
    DesignStatus,
    DesignSummary,
    Progress,
    Timings,
)
from service import files

API = "/v1/designs"


class StoredDesign(Protocol):
    """The fields of a stored design that its representation reads (a ``Design`` row)."""

    @property
    def id(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def status(self) -> DesignStatus: ...
    @property
    def problem(self) -> dict[str, Any]: ...
    @property
    def result(self) -> dict[str, Any] | None: ...
    @property
    def result_json(self) -> str | None: ...
    @property
    def feasible(self) -> bool | None: ...
    @property
    def files(self) -> dict[str, str | None] | None: ...
    @property
    def error(self) -> str | None: ...
    @property
    def progress(self) -> float | None: ...
    @property
    def stage(self) -> str | None: ...
    @property
    def solver_version(self) -> str: ...
    @property
    def attempts(self) -> int: ...
    @property
    def created_at(self) -> datetime: ...
    @property
    def started_at(self) -> datetime | None: ...
    @property
    def finished_at(self) -> datetime | None: ...


def has_result(design: StoredDesign) -> bool:
    return design.result_json is not None or design.result is not None


def stored_result(design: StoredDesign) -> dict[str, Any] | None:
    """The stored result as a dict: its JSON text, or the ``result`` column of rows older
    than migration 0004 (None before it has one)."""
    if design.result_json is not None:
        parsed: dict[str, Any] = json.loads(design.result_json)
        return parsed
    return design.result


def _links(design: StoredDesign) -> DesignLinks:
    base = f"{API}/{design.id}"
    names: list[str] = []
    missing: dict[str, str] = {}
    if design.status != DesignStatus.SUCCEEDED:
        pass
    elif design.files is not None:  # rendered when it succeeded: exactly those that exist
        names = [n for n, why in design.files.items() if why is None]
        missing = {n: why for n, why in design.files.items() if why is not None}
    elif (result := stored_result(design)) is not None:  # stored before workers rendered files
        names, missing = files.listing(design.type, design.problem, result)
    return DesignLinks(self=base, files={n: f"{base}/files/{n}" for n in names},
                       unavailable=missing)


def _progress(design: StoredDesign) -> Progress:
    return Progress(fraction=min(1.0, max(0.0, design.progress or 0.0)), stage=design.stage)


def public(design: StoredDesign) -> DesignPublic:
    """The full representation (GET /v1/designs/{id}); its ``result`` is None when the
    row holds it as text (:func:`public_json` splices that text in)."""
    queued = run = None
    if design.started_at is not None:
        queued = (design.started_at - design.created_at).total_seconds()
        if design.finished_at is not None:
            run = (design.finished_at - design.started_at).total_seconds()
    return DesignPublic(
        id=design.id, name=design.name, type=design.type, status=design.status,
        problem=design.problem, result=None if design.result_json is not None else design.result,
        error=design.error, progress=_progress(design), solver_version=design.solver_version,
        attempts=design.attempts, created_at=design.created_at, started_at=design.started_at,
        finished_at=design.finished_at, timings=Timings(queued_s=queued, run_s=run),
        links=_links(design),
    )


def public_json(design: StoredDesign) -> str:
    """:func:`public` as JSON text, with the stored result text as it is: a GET neither
    decodes nor re-validates a result of hundreds of kilobytes."""
    if design.result_json is None:
        return public(design).model_dump_json()
    # The other fields, then the result (JSON objects have no order to keep).
    shown = public(design).model_dump_json(exclude={"result"})
    return f'{shown[:-1]},"result":{design.result_json}}}'


def summary(design: StoredDesign) -> DesignSummary:
    feasible = design.feasible
    if feasible is None and design.status == DesignStatus.SUCCEEDED and design.files is None:
        legacy = design.result  # rows before migration 0004 (loads this one column)
        feasible = legacy.get("feasible") if isinstance(legacy, dict) else None
    return DesignSummary(
        id=design.id, name=design.name, type=design.type, status=design.status,
        feasible=feasible, error=design.error, progress=_progress(design),
        created_at=design.created_at, finished_at=design.finished_at, links=_links(design),
    )
