"""Database errors that say the database is away or its disk is full, not that the
service has a bug: answered 503 (or 507) with Retry-After, not 500.

A lost connection (PostgreSQL restarted, ``pg_terminate_backend``, the network), a pool
with no connection to give within its timeout, SQLite busy past its timeout or unable
to open or write its file: :class:`DatabaseUnavailable`. No space left (SQLite's
``SQLITE_FULL``, PostgreSQL's ``disk_full``): :class:`StorageFull`. Anything else (a
constraint, SQL the database refuses) stays an error of the service's own.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import ClassVar

from sqlalchemy.exc import DBAPIError, InterfaceError, OperationalError
from sqlalchemy.exc import TimeoutError as PoolTimeout

from service.errors import ApiError

SQLITE_FULL = 13
SQLITE_AWAY = {
    5: "busy past its timeout",  # SQLITE_BUSY
    6: "busy past its timeout",  # SQLITE_LOCKED
    8: "read-only",  # SQLITE_READONLY
    10: "a disk I/O error",  # SQLITE_IOERR
    14: "its file cannot be opened",  # SQLITE_CANTOPEN
}
"""What a primary result code says, in words (the answer never quotes the driver, which
may name hosts and paths; the log does)."""
PG_DISK_FULL = "53100"


class DatabaseUnavailable(ApiError):
    status = 503
    title = "Service Unavailable"
    headers: ClassVar[Mapping[str, str]] = {"Retry-After": "5"}

    def __init__(self, reason: str) -> None:
        super().__init__(f"the database is unavailable ({reason}); retry after 5 s")


class StorageFull(ApiError):
    status = 507
    title = "Insufficient Storage"
    headers: ClassVar[Mapping[str, str]] = {"Retry-After": "60"}

    def __init__(self) -> None:
        super().__init__(
            "the database's disk is full: nothing can be stored until space is freed; "
            "retry after 60 s"
        )


def outage(exc: BaseException) -> DatabaseUnavailable | StorageFull | None:
    """The refusal ``exc`` means, or None when it is no outage of the database."""
    if isinstance(exc, PoolTimeout):
        return DatabaseUnavailable("no connection free in time")
    if not isinstance(exc, DBAPIError):
        return None
    code = getattr(exc.orig, "sqlite_errorcode", None)
    if code is not None:  # the primary code is the low byte of an extended one
        if code & 0xFF == SQLITE_FULL:
            return StorageFull()
        return DatabaseUnavailable(SQLITE_AWAY[code & 0xFF]) if code & 0xFF in SQLITE_AWAY else None
    if getattr(exc.orig, "sqlstate", None) == PG_DISK_FULL:
        return StorageFull()
    if exc.connection_invalidated:
        return DatabaseUnavailable("the connection to it was lost")
    if isinstance(exc, OperationalError | InterfaceError):
        return DatabaseUnavailable("it could not run the query")
    return None


def cause(exc: BaseException) -> BaseException:
    """What to log of ``exc``: the driver's error, not the statement and its parameters
    (which can hold a whole problem)."""
    return getattr(exc, "orig", None) or exc


class FullDisk:
    """When a request last found the disk full, for ``/readyz``: its probe writes and
    rolls back, which takes no space, so it cannot see a full disk itself."""

    HOLD_S = 30.0
    """How long after the last such failure the service says it is not ready."""

    def __init__(self) -> None:
        self._at: float | None = None

    def note(self, refusal: ApiError) -> None:
        if isinstance(refusal, StorageFull):
            self._at = time.monotonic()

    def seconds_ago(self) -> float | None:
        """Seconds since the last failure, if within :attr:`HOLD_S`; None otherwise."""
        if self._at is None or time.monotonic() - self._at > self.HOLD_S:
            return None
        return time.monotonic() - self._at
