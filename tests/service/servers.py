"""Start ``equipoise serve`` (or ``equipoise worker``) as real subprocesses for tests and
benchmarks: a free loopback port, a temporary database, and a clean kill.

Each server (and each worker and Redis of ``team.py``) runs in a process group of its own
(``start_new_session``: a Ctrl-C at the terminal reaches pytest alone, which stops them in
order) and is tracked by :func:`spawn` until stopped. However the run ends, nothing is
left: a fixture's finaliser stops its server; an interrupted start, or a run stopped
before its finalisers ran, is cleaned up at exit (``atexit``) and on SIGTERM (``timeout``,
CI's cancel), which kill each group still tracked: SIGTERM, then SIGKILL after a grace.
"""

from __future__ import annotations

import atexit
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import httpx
import pytest

GRACE_S = 5.0
"""How long a group has after SIGTERM before it is killed."""

_live: dict[int, subprocess.Popen[bytes]] = {}
"""Each group started and not yet stopped, by its id (its leader's pid)."""
_lock = threading.Lock()
_hooked = False


def spawn(args: list[str], **popen: Any) -> subprocess.Popen[bytes]:
    """Start ``args`` in a new process group, tracked until :func:`stop_group`."""
    with _lock:
        if not _hooked:
            _hook()
        proc = subprocess.Popen(args, start_new_session=True, **popen)
        _live[proc.pid] = proc
    return proc


def stop_group(proc: subprocess.Popen[bytes], grace: float = GRACE_S) -> None:
    """SIGTERM to the process's group, SIGKILL to what is left after ``grace``."""
    with suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGTERM)
    with suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=grace)
    deadline = time.monotonic() + grace  # the leader's children may outlive it
    while _group_alive(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    with suppress(ProcessLookupError, PermissionError):
        os.killpg(proc.pid, signal.SIGKILL)
    with suppress(subprocess.TimeoutExpired):
        proc.wait(timeout=5)
    forget(proc)


def forget(proc: subprocess.Popen[bytes]) -> None:
    """Stop tracking a group that is gone (stopped by its owner's own means)."""
    with _lock:
        _live.pop(proc.pid, None)


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except (ProcessLookupError, PermissionError):
        return False
    return True


def stop_all() -> None:
    """Stop every group still tracked (the exit hooks' work)."""
    with _lock:
        procs = list(_live.values())
    for proc in procs:
        stop_group(proc)


def _hook() -> None:
    """Register :func:`stop_all` at exit and on SIGTERM (whose default ends the process
    without running ``atexit``); then SIGTERM does what it did before."""
    global _hooked
    _hooked = True
    atexit.register(stop_all)
    if threading.current_thread() is not threading.main_thread():
        return  # signal handlers can only be set from the main thread
    previous = signal.getsignal(signal.SIGTERM)

    def on_sigterm(signum: int, frame: Any) -> None:
        stop_all()
        if callable(previous):
            previous(signum, frame)
        elif previous != signal.SIG_IGN:
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            os.kill(os.getpid(), signal.SIGTERM)

    signal.signal(signal.SIGTERM, on_sigterm)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


class Server:
    """One ``equipoise serve`` process on 127.0.0.1."""

    def __init__(
        self,
        database_url: str,
        *,
        port: int | None = None,
        log: Path | None = None,
        tree: Path | None = None,
        **settings: str | int | float,
    ) -> None:
        """``tree``: run the service of that checkout (another revision) instead of this one."""
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = {**os.environ, "EQUIPOISE_DATABASE_URL": database_url, "PYTHONUNBUFFERED": "1"}
        self.tree = tree
        if tree is not None:
            self.env["PYTHONPATH"] = str(tree)
        self.env.update({f"EQUIPOISE_{k.upper()}": str(v) for k, v in settings.items()})
        self.log = log
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self, timeout: float = 60, ready: str = "/readyz") -> Server:
        """Start it and wait until ``ready`` answers 200 (``/healthz`` when no worker is
        meant to be consuming yet: /readyz needs one)."""
        out = open(self.log, "ab") if self.log else subprocess.DEVNULL  # noqa: SIM115
        self.proc = spawn(
            [
                sys.executable,
                "-m",
                "service.cli",
                "serve",
                "--port",
                str(self.port),
                "--log-level",
                "warning",
            ],
            env=self.env,
            stdout=out,
            stderr=out,
            cwd=self.tree,
        )
        try:
            return self._ready(timeout, ready)
        except BaseException:  # a start that fails (or is interrupted) leaves nothing
            self.stop()
            raise

    def _ready(self, timeout: float, ready: str) -> Server:
        assert self.proc is not None
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited with {self.proc.returncode}; see {self.log}")
            try:
                if httpx.get(f"{self.url}{ready}", timeout=1).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise TimeoutError(f"server not ready after {timeout} s; see {self.log}")

    def kill9(self) -> None:
        """SIGKILL the server process alone, as a crash would (its workers must notice)."""
        assert self.proc is not None
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=10)

    def stop(self) -> None:
        if self.proc is None:
            return
        if self.proc.poll() is None:
            # The server alone first: it stops its own workers as a deployment's would.
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=5)
        # Then anything left in its group (workers of a killed server, say).
        with suppress(ProcessLookupError, PermissionError):
            os.killpg(self.proc.pid, signal.SIGKILL)
        forget(self.proc)


@contextmanager
def running_server(database_url: str, **kwargs: object) -> Iterator[Server]:
    server = Server(database_url, **kwargs)  # type: ignore[arg-type]
    server.start()
    try:
        yield server
    finally:
        server.stop()


def wait_finished(url: str, ids: list[str], timeout: float = 60) -> list[dict[str, Any]]:
    """Poll until every design in ``ids`` has finished; fail the test after ``timeout``."""
    deadline = time.monotonic() + timeout
    with httpx.Client(base_url=url, timeout=10) as c:
        while True:
            designs = [c.get(f"/v1/designs/{i}").json() for i in ids]
            if all(d["status"] in ("succeeded", "failed", "cancelled") for d in designs):
                return designs
            if time.monotonic() > deadline:
                pytest.fail(f"not finished: {[(d['id'], d['status']) for d in designs]}")
            time.sleep(0.1)


def all_designs(url: str, **filters: str) -> list[dict[str, Any]]:
    """Every design the list endpoint gives (following cursors), with optional filters."""
    out: list[dict[str, Any]] = []
    params: dict[str, str | int] = {"limit": 100, **filters}
    with httpx.Client(base_url=url, timeout=30) as c:
        while True:
            page = c.get("/v1/designs", params=params).json()
            out += page["data"]
            if not page["next_cursor"]:
                return out
            params["cursor"] = page["next_cursor"]
