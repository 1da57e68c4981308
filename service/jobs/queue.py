"""The JobQueue protocol and what every backend shares: waiting for a design to finish.

The route commits the design row first and only then calls ``enqueue(id)``; the row,
not the message, is the source of truth, so a lost message delays a design (workers
also poll for queued rows) but never loses it. That is also why ``enqueue`` never
refuses: with the broker down the design waits, committed, and is sent later.

A backend is built with the process's sessionmaker (``create_app`` makes it) and
commits each of its steps as one unit of work (``session_scope``).
"""

from __future__ import annotations

import asyncio
import threading
from collections import defaultdict
from collections.abc import Awaitable, Callable
from typing import Protocol


class JobQueue(Protocol):
    """What the service needs from a queue backend."""

    def start(self) -> None:
        """Start workers (or connect); called from the app's lifespan."""

    def stop(self) -> None:
        """Stop workers; queued designs stay queued in the database."""

    def enqueue(self, design_id: str) -> None:
        """Hand a committed, queued design to the workers."""

    def cancel(self, design_id: str) -> None:
        """Stop the work on a design that the database already marks cancelled."""

    def healthy(self) -> bool:
        """True when the queue can take work (for /readyz)."""

    async def wait(
        self, design_id: str, timeout: float, finished: Callable[[], Awaitable[bool]]
    ) -> None:
        """Return when the design finished or ``timeout`` passed."""


class Waiters:
    """Wake coroutines waiting on a design when some thread learns it finished.

    Waiting also polls ``finished()`` now and then, so a design finished elsewhere (by
    another node's worker) is noticed too.
    """

    def __init__(self, poll_s: float = 0.5) -> None:
        self._lock = threading.Lock()
        self._waiting: dict[str, list[tuple[asyncio.AbstractEventLoop, asyncio.Event]]] = (
            defaultdict(list)
        )
        self.poll_s = poll_s

    def notify(self, design_id: str) -> None:
        with self._lock:
            waiting = self._waiting.pop(design_id, [])
        for loop, event in waiting:
            loop.call_soon_threadsafe(event.set)

    async def wait(
        self, design_id: str, timeout: float, finished: Callable[[], Awaitable[bool]]
    ) -> None:
        event = asyncio.Event()
        entry = (asyncio.get_running_loop(), event)
        with self._lock:
            self._waiting[design_id].append(entry)
        try:
            loop = asyncio.get_running_loop()
            deadline = loop.time() + timeout
            while not await finished():
                left = deadline - loop.time()
                if left <= 0:
                    return
                try:
                    await asyncio.wait_for(event.wait(), timeout=min(left, self.poll_s))
                except TimeoutError:
                    continue
                event.clear()
                with self._lock:
                    if entry not in self._waiting[design_id]:
                        self._waiting[design_id].append(entry)
        finally:
            with self._lock:
                lst = self._waiting.get(design_id)
                if lst and entry in lst:
                    lst.remove(entry)
                if lst == []:
                    self._waiting.pop(design_id, None)
