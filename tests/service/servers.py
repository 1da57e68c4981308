"""Start ``equipoise serve`` (or ``equipoise worker``) as real subprocesses for tests and
benchmarks: a free loopback port, a temporary database, and a clean kill."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import httpx
import pytest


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
        self.proc = subprocess.Popen(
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
            start_new_session=True,
            cwd=self.tree,
        )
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
        if self.proc is None or self.proc.poll() is not None:
            self._reap_group()
            return
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=5)
        self._reap_group()

    def _reap_group(self) -> None:
        # Kill anything left in the session (workers of a killed server, say).
        if self.proc is not None:
            with suppress(ProcessLookupError, PermissionError):
                os.killpg(self.proc.pid, signal.SIGKILL)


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
