"""Every query the service makes, as small functions over a Session.

State changes of a design are conditional updates (``UPDATE ... WHERE status = ...``)
so that two workers, a redelivered message or a cancel racing a finish can never
both win: the row is the source of truth.
"""

from __future__ import annotations

import base64
import binascii
import json
import uuid
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import and_, delete, or_, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from service.db.base import utcnow
from service.db.models import FINISHED, Design


class CursorError(ValueError):
    """A list cursor that this service did not make."""


def create_design(
    session: Session,
    *,
    owner: str,
    name: str,
    problem_type: str,
    problem: dict[str, Any],
    solver_version: str,
    idempotency_key: str | None = None,
    request_hash: str | None = None,
) -> tuple[Design, bool]:
    """Insert a queued design and commit; returns ``(design, created)``.

    With an ``idempotency_key`` already used by ``owner``, nothing is inserted and the
    earlier design is returned with ``created=False`` (the caller compares hashes).
    """
    if idempotency_key is not None:
        earlier = find_by_idempotency_key(session, owner=owner, key=idempotency_key)
        if earlier is not None:
            return earlier, False
    design = Design(
        id=str(uuid.uuid4()),
        owner=owner,
        name=name,
        type=problem_type,
        status="queued",
        problem=problem,
        solver_version=solver_version,
        idempotency_key=idempotency_key,
        request_hash=request_hash,
        progress=0.0,
        attempts=0,
        cancel_requested=False,
        created_at=utcnow(),
    )
    session.add(design)
    try:
        session.commit()
    except IntegrityError:
        # Two requests with one key raced; the other one's row stands.
        session.rollback()
        if idempotency_key is None:
            raise
        earlier = find_by_idempotency_key(session, owner=owner, key=idempotency_key)
        if earlier is None:
            raise
        return earlier, False
    return design, True


def find_by_idempotency_key(session: Session, *, owner: str, key: str) -> Design | None:
    return session.scalar(
        select(Design).where(Design.owner == owner, Design.idempotency_key == key)
    )


def get_owned_design(session: Session, design_id: str, owner: str) -> Design | None:
    """The design if it exists and belongs to ``owner``; None otherwise (both are a 404)."""
    design = session.get(Design, design_id, populate_existing=True)
    if design is None or design.owner != owner:
        return None
    return design


def encode_cursor(design: Design) -> str:
    raw = json.dumps([design.created_at.isoformat(), design.id]).encode()
    return base64.urlsafe_b64encode(raw).decode().rstrip("=")


def decode_cursor(cursor: str) -> tuple[datetime, str]:
    try:
        raw = base64.urlsafe_b64decode(cursor + "=" * (-len(cursor) % 4))
        created, design_id = json.loads(raw)
        return datetime.fromisoformat(created), str(design_id)
    except (ValueError, TypeError, binascii.Error, json.JSONDecodeError) as exc:
        raise CursorError("cursor is not one this service returned") from exc


def list_designs(
    session: Session,
    *,
    owner: str,
    limit: int,
    cursor: str | None = None,
    problem_type: str | None = None,
    status: str | None = None,
) -> tuple[list[Design], str | None]:
    """A page of the owner's designs, newest first, and the cursor of the next page."""
    query = select(Design).where(Design.owner == owner)
    if problem_type is not None:
        query = query.where(Design.type == problem_type)
    if status is not None:
        query = query.where(Design.status == status)
    if cursor is not None:
        created, design_id = decode_cursor(cursor)
        query = query.where(
            or_(
                Design.created_at < created,
                and_(Design.created_at == created, Design.id < design_id),
            )
        )
    query = query.order_by(Design.created_at.desc(), Design.id.desc()).limit(limit + 1)
    rows = list(session.scalars(query))
    more = len(rows) > limit
    rows = rows[:limit]
    return rows, encode_cursor(rows[-1]) if more and rows else None


def next_queued_ids(session: Session, limit: int = 8) -> list[str]:
    """Oldest queued designs first (candidates to claim)."""
    query = (
        select(Design.id)
        .where(Design.status == "queued")
        .order_by(Design.created_at, Design.id)
        .limit(limit)
    )
    return list(session.scalars(query))


def mark_sent(session: Session, design_ids: list[str]) -> None:
    """Record that a broker message was sent for these designs."""
    if design_ids:
        session.execute(update(Design).where(Design.id.in_(design_ids)).values(sent_at=utcnow()))
        session.commit()


def due_for_sending(session: Session, *, resend_after_s: float, limit: int = 500) -> list[str]:
    """Queued designs with no message sent, or none for ``resend_after_s`` (it may be lost)."""
    stale = utcnow() - timedelta(seconds=resend_after_s)
    query = (
        select(Design.id)
        .where(Design.status == "queued",
               or_(Design.sent_at.is_(None), Design.sent_at < stale))
        .order_by(Design.created_at, Design.id)
        .limit(limit)
    )
    return list(session.scalars(query))


def claim_design(session: Session, design_id: str, *, worker: str, lease_s: float) -> bool:
    """Move a design from ``queued`` to ``running`` for ``worker``; False if someone else did."""
    now = utcnow()
    done = session.execute(
        update(Design)
        .where(Design.id == design_id, Design.status == "queued")
        .values(
            status="running",
            worker=worker,
            started_at=now,
            lease_expires_at=now + timedelta(seconds=lease_s),
            attempts=Design.attempts + 1,
            progress=0.0,
            stage="starting",
        )
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def renew_lease(
    session: Session,
    design_id: str,
    *,
    worker: str,
    lease_s: float,
    progress: float | None = None,
    stage: str | None = None,
) -> bool:
    """Extend the running design's lease (and record progress); False once it is not ours."""
    values: dict[str, Any] = {"lease_expires_at": utcnow() + timedelta(seconds=lease_s)}
    if progress is not None:
        values["progress"] = max(0.0, min(1.0, float(progress)))
    if stage is not None:
        values["stage"] = stage[:200]
    done = session.execute(
        update(Design)
        .where(Design.id == design_id, Design.status == "running", Design.worker == worker)
        .values(**values)
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def finish_design(
    session: Session,
    design_id: str,
    *,
    worker: str,
    status: str,
    result: dict[str, Any] | None = None,
    error: str | None = None,
) -> bool:
    """Store the outcome of a run we hold; False if the design was cancelled or taken over."""
    assert status in FINISHED
    done = session.execute(
        update(Design)
        .where(Design.id == design_id, Design.status == "running", Design.worker == worker)
        .values(
            status=status,
            result=result,
            error=error,
            finished_at=utcnow(),
            lease_expires_at=None,
            progress=1.0 if status == "succeeded" else Design.progress,
            stage="done" if status == "succeeded" else status,
        )
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def fail_running(session: Session, design_id: str, *, error: str) -> bool:
    """Fail a running design whoever holds it (time limit, too many worker deaths)."""
    done = session.execute(
        update(Design)
        .where(Design.id == design_id, Design.status == "running")
        .values(status="failed", error=error, finished_at=utcnow(), lease_expires_at=None,
                stage="failed")
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def requeue_expired(session: Session, *, max_attempts: int) -> tuple[list[str], list[str]]:
    """Running designs whose lease ran out: requeue them, or fail those tried too often.

    Returns ``(requeued_ids, failed_ids)``.
    """
    now = utcnow()
    stale = list(
        session.execute(
            select(Design.id, Design.attempts).where(
                Design.status == "running", Design.lease_expires_at < now
            )
        )
    )
    requeued: list[str] = []
    failed: list[str] = []
    for design_id, attempts in stale:
        if attempts >= max_attempts:
            done = session.execute(
                update(Design)
                .where(Design.id == design_id, Design.status == "running",
                       Design.lease_expires_at < now)
                .values(status="failed", finished_at=now, lease_expires_at=None, stage="failed",
                        error=f"the worker running this design died {attempts} times; "
                        "it is not tried again")
            )
            (failed if done.rowcount else []).append(design_id)  # type: ignore[attr-defined]
        else:
            done = session.execute(
                update(Design)
                .where(Design.id == design_id, Design.status == "running",
                       Design.lease_expires_at < now)
                .values(status="queued", worker=None, lease_expires_at=None, stage="requeued",
                        progress=0.0, sent_at=None)
            )
            (requeued if done.rowcount else []).append(design_id)  # type: ignore[attr-defined]
    session.commit()
    return requeued, failed


def release(session: Session, *, workers: list[str]) -> int:
    """Put the running designs of stopped ``workers`` back in the queue (not an attempt)."""
    done = session.execute(
        update(Design)
        .where(Design.status == "running", Design.worker.in_(workers))
        .values(status="queued", worker=None, lease_expires_at=None, stage="requeued",
                progress=0.0, attempts=Design.attempts - 1, sent_at=None)
    )
    session.commit()
    return int(done.rowcount)  # type: ignore[attr-defined]


def cancel_design(session: Session, design_id: str) -> bool:
    """Cancel a queued or running design; False if it had already finished."""
    done = session.execute(
        update(Design)
        .where(Design.id == design_id, Design.status.in_(("queued", "running")))
        .values(status="cancelled", cancel_requested=True, finished_at=utcnow(),
                lease_expires_at=None, stage="cancelled")
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def delete_finished(session: Session, design_id: str) -> bool:
    """Delete a finished design; False if it is still queued or running."""
    done = session.execute(
        delete(Design).where(Design.id == design_id, Design.status.in_(FINISHED))
    )
    session.commit()
    return done.rowcount == 1  # type: ignore[attr-defined]


def status_of(session: Session, design_id: str) -> str | None:
    return session.scalar(select(Design.status).where(Design.id == design_id))
