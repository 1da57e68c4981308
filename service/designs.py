"""What the design routes do, one function each, and how a row becomes a response.

Routes parse and shape; these functions decide. Nothing here solves: solving happens
in workers (``service.jobs``) or in ``equipoise solve``.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel
from sqlalchemy.orm import Session, sessionmaker
from starlette.concurrency import run_in_threadpool

from schemas.designs import DesignLinks, DesignPublic, DesignSummary, Progress, Timings
from service import catalogues, files
from service.db import repo
from service.db.models import FINISHED, Design
from service.jobs.queue import JobQueue
from service.settings import Settings
from solvers.registry import get_solver

API = "/v1/designs"


class DesignNotFound(LookupError):
    """No such design, or it belongs to another key (the same answer, on purpose)."""


class IdempotencyConflict(ValueError):
    """An Idempotency-Key reused with a different body."""


class LimitExceeded(ValueError):
    """A valid request bigger than this deployment's limits; ``errors`` name the fields."""

    def __init__(self, errors: list[dict[str, Any]]) -> None:
        super().__init__("; ".join(e["message"] for e in errors))
        self.errors = errors


def check_limits(problem: BaseModel, settings: Settings) -> None:
    """Refuse a problem that exceeds a size limit of the settings (before anything is stored)."""
    errors = []
    for limit, (field, value) in get_solver(problem.type).measure(problem).items():  # type: ignore[attr-defined]
        bound = settings.limit(limit)
        if value > bound:
            errors.append({
                "field": f"problem.{field}", "pointer": "/problem/" + field.replace(".", "/"),
                "message": f"{value} {limit} exceed this service's limit of {bound} "
                f"(EQUIPOISE_MAX_{limit.upper()})", "kind": "limit_exceeded",
            })
    if errors:
        raise LimitExceeded(errors)


@dataclass(frozen=True)
class Created:
    design: Design
    created: bool


def request_hash(body: dict[str, Any]) -> str:
    """A hash of the canonical JSON of a validated body (key order does not matter)."""
    canon = json.dumps(body, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canon.encode()).hexdigest()


def create(session: Session, *, owner: str, name: str, problem: BaseModel,
           idempotency_key: str | None) -> Created:
    """Store a queued design and commit it (the caller enqueues it afterwards)."""
    problem_type: str = problem.type  # type: ignore[attr-defined]
    # The hash is of the problem as sent, so a replay still matches after a catalogue it
    # names has changed; the stored problem has the catalogue's rows as they are now.
    digest = request_hash({"name": name, "problem": problem.model_dump(mode="json")})
    problem_json = catalogues.resolve(session, owner, problem).model_dump(mode="json")
    design, created = repo.create_design(
        session, owner=owner, name=name, problem_type=problem_type, problem=problem_json,
        solver_version=get_solver(problem_type).version, idempotency_key=idempotency_key,
        request_hash=digest,
    )
    if not created and design.request_hash != digest:
        raise IdempotencyConflict(
            "this Idempotency-Key was already used with a different body; "
            "use a new key for a new design"
        )
    return Created(design, created)


async def submit(factory: sessionmaker[Session], queue: JobQueue, *, owner: str, name: str,
                 problem: BaseModel, idempotency_key: str | None, wait: float
                 ) -> tuple[DesignPublic, bool]:
    """Store a design (commit), then queue it; wait up to ``wait`` s for it to finish.

    Returns the design as it stands and whether it was created (False: an
    Idempotency-Key replay). Database work runs in threads, off the event loop.
    """

    def store() -> Created:
        with factory() as session:
            return create(session, owner=owner, name=name, problem=problem,
                          idempotency_key=idempotency_key)

    created = await run_in_threadpool(store)
    design_id = created.design.id
    if created.created:
        queue.enqueue(design_id)

    def finished() -> bool:
        with factory() as session:
            return is_finished(session, design_id)

    async def finished_async() -> bool:
        return await run_in_threadpool(finished)

    if wait > 0:
        await queue.wait(design_id, wait, finished_async)

    def load() -> DesignPublic:
        with factory() as session:
            return public(get(session, design_id, owner))

    return await run_in_threadpool(load), created.created


def get(session: Session, design_id: str, owner: str) -> Design:
    design = repo.get_owned_design(session, design_id, owner)
    if design is None:
        raise DesignNotFound(f"no design {design_id!r}")
    return design


def is_finished(session: Session, design_id: str) -> bool:
    status = repo.status_of(session, design_id)
    return status is None or status in FINISHED


def remove(session: Session, design_id: str, owner: str) -> tuple[str, Design | None]:
    """Cancel a queued or running design, or delete a finished one.

    Returns ``("cancelled", design)`` or ``("deleted", None)``.
    """
    design = get(session, design_id, owner)
    if design.status in ("queued", "running") and repo.cancel_design(session, design_id):
        session.refresh(design)
        return "cancelled", design
    if repo.delete_finished(session, design_id):
        return "deleted", None
    raise DesignNotFound(f"no design {design_id!r}")  # deleted by a concurrent request


def render_file(design: Design, name: str) -> files.File:
    """A file of a succeeded design; :class:`files.FileUnavailable` otherwise."""
    if design.status != "succeeded" or design.result is None:
        raise files.FileUnavailable(
            f"design {design.id} is {design.status}; files exist once it has succeeded"
        )
    solver = get_solver(design.type)
    problem = solver.problem.model_validate(design.problem)
    result = solver.result.model_validate(design.result)
    return files.render(design.type, name, problem, result)


# -- shaping --------------------------------------------------------------------------
def _links(design: Design) -> DesignLinks:
    base = f"{API}/{design.id}"
    names: list[str] = []
    missing: dict[str, str] = {}
    if design.status == "succeeded" and design.result is not None:
        names, missing = files.listing(design.type, design.problem, design.result)
    return DesignLinks(self=base, files={n: f"{base}/files/{n}" for n in names},
                       unavailable=missing)


def _progress(design: Design) -> Progress:
    return Progress(fraction=min(1.0, max(0.0, design.progress or 0.0)), stage=design.stage)


def public(design: Design) -> DesignPublic:
    """The full representation (GET /v1/designs/{id})."""
    queued = run = None
    if design.started_at is not None:
        queued = (design.started_at - design.created_at).total_seconds()
        if design.finished_at is not None:
            run = (design.finished_at - design.started_at).total_seconds()
    return DesignPublic(
        id=design.id, name=design.name, type=design.type, status=design.status,
        problem=design.problem, result=design.result, error=design.error,
        progress=_progress(design), solver_version=design.solver_version,
        attempts=design.attempts, created_at=design.created_at, started_at=design.started_at,
        finished_at=design.finished_at, timings=Timings(queued_s=queued, run_s=run),
        links=_links(design),
    )


def summary(design: Design) -> DesignSummary:
    feasible = design.result.get("feasible") if isinstance(design.result, dict) else None
    return DesignSummary(
        id=design.id, name=design.name, type=design.type, status=design.status,
        feasible=feasible, error=design.error, progress=_progress(design),
        created_at=design.created_at, finished_at=design.finished_at, links=_links(design),
    )
