"""What the design routes do, one function each, and how a row becomes a response.

Routes parse and shape; these functions decide. Nothing here solves: solving happens
in workers (``service.jobs``) or in ``equipoise solve``. A function that changes
designs owns its unit of work and commits once (see ``service.db.repo``).
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime
from typing import Any, ClassVar

from pydantic import BaseModel
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, object_session, sessionmaker
from starlette.concurrency import run_in_threadpool

from schemas.designs import (
    ACTIVE,
    DesignLinks,
    DesignPublic,
    DesignStatus,
    DesignSummary,
    Progress,
    Timings,
)
from service import catalogues, files
from service.db import repo
from service.db.base import utcnow
from service.db.models import Design
from service.db.session import session_scope, unit_of_work
from service.errors import ApiError
from service.jobs.queue import JobQueue
from service.settings import Settings
from solvers.registry import get_solver

API = "/v1/designs"


class DesignNotFound(ApiError):
    """No such design, or it belongs to another key (the same answer, on purpose)."""

    status = 404


class FileRendering(ApiError):
    """A file the design offers that its worker has not written yet: ask again shortly."""

    status = 503
    title = "File being rendered"
    headers: ClassVar[Mapping[str, str]] = {"Retry-After": "1"}


class IdempotencyConflict(ApiError):
    """An Idempotency-Key reused with a different body."""

    status = 422
    title = "Idempotency-Key reused"
    kind = "idempotency_conflict"
    field = "Idempotency-Key"


class CursorError(ApiError):
    """A list cursor that this service did not make."""

    status = 422
    title = "Invalid request"
    kind = "cursor"
    field = "cursor"


class LimitExceeded(ApiError):
    """A valid request bigger than this deployment's limits; ``errors`` name the fields."""

    status = 422
    title = "Request too large for this service"
    kind = "limit_exceeded"

    def __init__(self, errors: list[dict[str, Any]]) -> None:
        super().__init__("; ".join(e["message"] for e in errors))
        self._errors = errors

    @property
    def errors(self) -> list[dict[str, Any]]:
        return self._errors


def check_limits(problem: BaseModel, settings: Settings) -> None:
    """Refuse a problem that exceeds a size limit of the settings (before anything is stored)."""
    errors = []
    for limit, (field, value) in get_solver(problem.type).measure(problem).items():  # type: ignore[attr-defined]
        bound = settings.limit(limit)
        if value > bound:
            errors.append({
                "field": f"problem.{field}", "pointer": "/problem/" + field.replace(".", "/"),
                "message": f"{value} {limit} exceed this service's limit of {bound} "
                f"(EQUIPOISE_MAX_{limit.upper()})", "kind": LimitExceeded.kind,
            })
    if errors:
        raise LimitExceeded(errors)


_holding = 0
"""``?wait`` requests of this process waiting now (see :func:`submit`)."""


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
    """Add a queued design to the session, or find the one an Idempotency-Key made.

    The caller commits (:func:`store`), then enqueues the design.
    """
    problem_type: str = problem.type  # type: ignore[attr-defined]
    # The hash is of the problem as sent, so a replay still matches after a catalogue it
    # names has changed; the stored problem has the catalogue's rows as they are now.
    digest = request_hash({"name": name, "problem": problem.model_dump(mode="json")})
    problem_json = catalogues.resolve(session, owner, problem).model_dump(mode="json")
    if idempotency_key is not None:
        earlier = repo.find_by_idempotency_key(session, owner=owner, key=idempotency_key)
        if earlier is not None:
            return _replay(earlier, digest)
    design = repo.create_design(
        session, owner=owner, name=name, problem_type=problem_type, problem=problem_json,
        solver_version=get_solver(problem_type).version, idempotency_key=idempotency_key,
        request_hash=digest,
    )
    return Created(design, True)


def _replay(earlier: Design, digest: str) -> Created:
    if earlier.request_hash != digest:
        raise IdempotencyConflict(
            "this Idempotency-Key was already used with a different body; "
            "use a new key for a new design"
        )
    return Created(earlier, False)


def store(factory: sessionmaker[Session], *, owner: str, name: str, problem: BaseModel,
          idempotency_key: str | None) -> Created:
    """:func:`create` as one unit of work, committed before this returns."""
    try:
        with session_scope(factory) as session:
            return create(session, owner=owner, name=name, problem=problem,
                          idempotency_key=idempotency_key)
    except IntegrityError:
        if idempotency_key is None:
            raise
        # Two requests with one key raced and the other committed first: its design stands.
        with factory() as session:
            earlier = repo.find_by_idempotency_key(session, owner=owner, key=idempotency_key)
        if earlier is None:
            raise
        return _replay(earlier, request_hash({"name": name,
                                              "problem": problem.model_dump(mode="json")}))


async def submit(factory: sessionmaker[Session], queue: JobQueue, *, owner: str, name: str,
                 problem: BaseModel, idempotency_key: str | None, wait: float,
                 max_waiting: int = 16) -> tuple[DesignPublic, str, bool]:
    """Store a design (commit), then queue it; wait up to ``wait`` s for it to finish.

    At most ``max_waiting`` requests of this process wait at once; past that a request
    is answered at once (202), as without ``wait``: waiting is a convenience, not work.

    Returns the design as it stands (and as JSON text, result included) and whether it
    was created (False: an Idempotency-Key replay). Database work runs in threads, off
    the event loop.
    """
    created = await run_in_threadpool(store, factory, owner=owner, name=name, problem=problem,
                                      idempotency_key=idempotency_key)
    design_id = created.design.id
    if created.created:
        queue.enqueue(design_id)

    def finished() -> bool:
        with factory() as session:
            return is_finished(session, design_id)

    async def finished_async() -> bool:
        return await run_in_threadpool(finished)

    global _holding
    if wait > 0 and _holding < max_waiting:
        _holding += 1  # one event loop: the count needs no lock
        try:
            await queue.wait(design_id, wait, finished_async)
        finally:
            _holding -= 1

    def load() -> tuple[DesignPublic, str]:
        with factory() as session:
            design = get(session, design_id, owner)
            return public(design), public_json(design)

    shown, text = await run_in_threadpool(load)
    return shown, text, created.created


def get(session: Session, design_id: str, owner: str) -> Design:
    design = repo.get_owned_design(session, design_id, owner)
    if design is None:
        raise DesignNotFound(f"no design {design_id!r}")
    return design


def is_finished(session: Session, design_id: str) -> bool:
    status = repo.status_of(session, design_id)
    return status is None or status.finished


def encode_cursor(design: Design) -> str:
    raw = json.dumps([design.created_at.isoformat(), design.id]).encode()
    return base64.urlsafe_b64encode(raw).decode().rstrip("=")


def decode_cursor(cursor: str) -> tuple[datetime, str]:
    """The ``(created_at, id)`` of the design a cursor points after."""
    try:
        raw = base64.urlsafe_b64decode(cursor + "=" * (-len(cursor) % 4))
        created, design_id = json.loads(raw)
        when = datetime.fromisoformat(created)
        if when.tzinfo is None:  # every cursor this service makes is in UTC, with its offset
            raise ValueError("naive datetime")
        return when, str(design_id)
    except (ValueError, TypeError, binascii.Error, json.JSONDecodeError) as exc:
        raise CursorError("cursor is not one this service returned") from exc


def listing(session: Session, *, owner: str, limit: int, cursor: str | None = None,
            problem_type: str | None = None, status: DesignStatus | None = None,
            ) -> tuple[list[Design], str | None]:
    """A page of the owner's designs, newest first, and the cursor of the next page."""
    after = decode_cursor(cursor) if cursor is not None else None
    rows = repo.list_designs(session, owner=owner, limit=limit + 1, after=after,
                             problem_type=problem_type, status=status)
    more = len(rows) > limit
    rows = rows[:limit]
    return rows, encode_cursor(rows[-1]) if more and rows else None


def remove(session: Session, design_id: str, owner: str) -> Design | None:
    """Cancel a queued or running design, or delete a finished one, and commit.

    Returns the cancelled design, or None when it was deleted.
    """
    with unit_of_work(session):
        design = get(session, design_id, owner)
        if design.status in ACTIVE and repo.cancel_design(session, design_id):
            session.refresh(design)
            return design
        if repo.delete_finished(session, design_id):
            return None
        raise DesignNotFound(f"no design {design_id!r}")  # deleted by a concurrent request


NOT_WRITTEN = ("it was not written within the design's time limit (EQUIPOISE_TIME_LIMIT_S), "
               "or its worker stopped first")


@dataclass(frozen=True)
class FileStates:
    """What a design says of its files: offered (each a URL in ``links.files``), the
    offered ones its worker is still writing, and those it lacks, with why."""

    offered: list[str]
    rendering: list[str]
    missing: dict[str, str]


def file_states(design: Design) -> FileStates:
    """The design's files as its row stands.

    A worker stores a succeeded design's result first, then writes its files one by
    one (``service.jobs.run``): meanwhile the stage is ``repo.RENDERING`` and every
    offered file not yet stored is ``rendering``. A design whose rendering time ran out
    (its worker killed, say) lists those among the files it lacks instead.
    """
    if design.status != DesignStatus.SUCCEEDED:
        return FileStates([], [], {})
    if design.files is None:  # stored before workers rendered files
        result = stored_result(design)
        if result is None:
            return FileStates([], [], {})
        names, missing = files.listing(design.type, design.problem, result)
        return FileStates(names, [], missing)
    names = [n for n, why in design.files.items() if why is None]
    missing = {n: why for n, why in design.files.items() if why is not None}
    if design.stage != repo.RENDERING:
        return FileStates(names, [], missing)
    session = object_session(design)
    stored = repo.stored_file_names(session, design.id) if session is not None else set()
    pending = [n for n in names if n not in stored]
    deadline = design.lease_expires_at
    if deadline is not None and deadline > utcnow():
        return FileStates(names, pending, missing)
    return FileStates([n for n in names if n in stored], [],
                      dict(sorted((missing | dict.fromkeys(pending, NOT_WRITTEN)).items())))


def stored_file(session: Session, design: Design, name: str) -> tuple[files.File, str]:
    """A file of a succeeded design and its ETag; :class:`FileRendering` while its worker
    is still writing it, :class:`files.FileUnavailable` when the design has none.

    A design solved since migration 0004 has its files stored (rendered once by its
    worker): they are read, never rendered again. An older one's are rendered now.
    """
    if design.status != DesignStatus.SUCCEEDED or not _has_result(design):
        raise files.FileUnavailable(
            f"design {design.id} is {design.status}; files exist once it has succeeded"
        )
    if design.files is not None:
        row = repo.design_file(session, design.id, name)
        if row is not None:
            return files.File(row.content, row.media_type), row.etag
        states = file_states(design)
        if name in states.rendering:
            raise FileRendering(f"{name} of design {design.id} is being rendered; "
                                "ask again in a second")
        why = states.missing.get(name)
        raise files.FileUnavailable(f"design {design.id} has no file {name!r}"
                                    + (f": {why}" if why else ""))
    try:
        solver = get_solver(design.type)
    except KeyError:
        raise files.FileUnavailable(f"no solver is registered for type {design.type!r}, "
                                    "so its files cannot be drawn") from None
    problem = solver.problem.model_validate(design.problem)
    result = solver.result.model_validate(stored_result(design))
    file = files.render(design.type, name, problem, result)
    return file, hashlib.sha256(file.content).hexdigest()[:32]


async def written_file(factory: sessionmaker[Session], queue: JobQueue, *, design_id: str,
                       owner: str, name: str, wait: float) -> tuple[files.File, str]:
    """:func:`stored_file`, waiting up to ``wait`` s for a file its worker is writing
    (woken as the worker stores each file, as ``?wait`` is), then :class:`FileRendering`.

    A client that downloads the files straight after ``POST ?wait`` thus gets them, STEP
    included, without handling a 503; reads run in threads, the wait is an asyncio wait.
    """
    def read() -> tuple[files.File, str]:
        with factory() as session:
            return stored_file(session, get(session, design_id, owner), name)

    got: tuple[files.File, str] | None = None

    async def ready() -> bool:
        nonlocal got
        try:
            got = await run_in_threadpool(read)
        except FileRendering:
            return False
        return True

    if not await ready() and wait > 0:
        await queue.wait(design_id, wait, ready)
    return got if got is not None else await run_in_threadpool(read)


# -- shaping --------------------------------------------------------------------------
def _has_result(design: Design) -> bool:
    return design.result_json is not None or design.result is not None


def stored_result(design: Design) -> dict[str, Any] | None:
    """The stored result as a dict: its JSON text, or the ``result`` column of rows older
    than migration 0004 (None before it has one)."""
    if design.result_json is not None:
        parsed: dict[str, Any] = json.loads(design.result_json)
        return parsed
    return design.result


def _links(design: Design) -> DesignLinks:
    base = f"{API}/{design.id}"
    states = file_states(design)
    return DesignLinks(self=base, files={n: f"{base}/files/{n}" for n in states.offered},
                       rendering=states.rendering, unavailable=states.missing)


def _progress(design: Design) -> Progress:
    return Progress(fraction=min(1.0, max(0.0, design.progress or 0.0)), stage=design.stage)


def public(design: Design) -> DesignPublic:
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


def public_json(design: Design) -> str:
    """:func:`public` as JSON text, with the stored result text as it is: a GET neither
    decodes nor re-validates a result of hundreds of kilobytes."""
    if design.result_json is None:
        return public(design).model_dump_json()
    # The other fields, then the result (JSON objects have no order to keep).
    shown = public(design).model_dump_json(exclude={"result"})
    return f'{shown[:-1]},"result":{design.result_json}}}'


def body_key(design: Design) -> tuple[str, str] | None:
    """What names a design's body for good: a finished design whose files are written
    never changes again (None while it still can)."""
    if not design.status.finished or design.stage == repo.RENDERING:
        return None
    finished = design.finished_at.isoformat() if design.finished_at is not None else ""
    return design.id, finished


def summary(design: Design) -> DesignSummary:
    feasible = design.feasible
    if feasible is None and design.status == DesignStatus.SUCCEEDED and design.files is None:
        legacy = design.result  # rows before migration 0004 (loads this one column)
        feasible = legacy.get("feasible") if isinstance(legacy, dict) else None
    return DesignSummary(
        id=design.id, name=design.name, type=design.type, status=design.status,
        feasible=feasible, error=design.error, progress=_progress(design),
        created_at=design.created_at, finished_at=design.finished_at, links=_links(design),
    )
