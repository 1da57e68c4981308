"""A private Redis and ``equipoise worker`` processes for the team-deployment tests."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

import pytest
import redis

from tests.service.servers import forget, free_port, spawn, stop_group


def require_redis_server() -> str:
    path = shutil.which("redis-server")
    if path is None:
        if os.environ.get("CI") == "true":
            pytest.fail("redis-server is not installed (CI=true: must not skip)")
        pytest.skip("redis-server is not installed")
    return path


class PrivateRedis:
    """A redis-server of our own on a free port (never the machine's shared one)."""

    def __init__(self, tmp: Path) -> None:
        self.binary = require_redis_server()
        self.port = free_port()
        self.url = f"redis://127.0.0.1:{self.port}/0"
        self.dir = tmp
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> PrivateRedis:
        self.proc = spawn(
            [
                self.binary,
                "--port",
                str(self.port),
                "--bind",
                "127.0.0.1",
                "--save",
                "",
                "--appendonly",
                "no",
                "--dir",
                str(self.dir),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        client = redis.Redis.from_url(self.url)
        deadline = time.monotonic() + 10
        while True:
            try:
                client.ping()
                return self
            except redis.ConnectionError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.05)

    def stop(self) -> None:
        if self.proc is not None:
            stop_group(self.proc, grace=0)  # nothing of its data is kept: no need to wait
            self.proc = None


@contextmanager
def private_redis(tmp: Path) -> Iterator[PrivateRedis]:
    r = PrivateRedis(tmp).start()
    try:
        yield r
    finally:
        r.stop()


class Worker:
    """One ``equipoise worker`` (a Dramatiq main process and its worker process)."""

    def __init__(self, env: dict[str, str], *, processes: int = 1, log: Path | None = None):
        self.env = env
        self.processes = processes
        self.log = log
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> Worker:
        out = open(self.log, "ab") if self.log else subprocess.DEVNULL  # noqa: SIM115
        self.proc = spawn(
            [sys.executable, "-m", "service.cli", "worker", "-p", str(self.processes)],
            env=self.env,
            stdout=out,
            stderr=out,
        )
        return self

    def kill9(self) -> None:
        """SIGKILL the worker and its children at once, as a machine dying would."""
        assert self.proc is not None
        with suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait(timeout=10)
        forget(self.proc)

    def stop(self) -> None:
        if self.proc is None:
            return
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            with suppress(subprocess.TimeoutExpired):
                self.proc.wait(timeout=20)
        with suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGKILL)
        forget(self.proc)
