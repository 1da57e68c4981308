"""A key sent in the query string is refused, and never written in full to the access log."""

from __future__ import annotations

import logging
from pathlib import Path

from service.main import create_app
from service.settings import Settings


def test_the_access_log_redacts_credentials_in_the_query(tmp_path: Path) -> None:
    create_app(Settings(database_url=f"sqlite:///{tmp_path / 'a.db'}", queue="inline"))
    # As uvicorn's access logger makes it (uvicorn.protocols.http: client, method, path, ...).
    record = logging.LogRecord(
        "uvicorn.access",
        logging.INFO,
        __file__,
        1,
        '%s - "%s %s HTTP/%s" %d',
        ("127.0.0.1:5000", "GET", "/v1/designs?api_key=eqp_secret&limit=5&token=t0k", "1.1", 401),
        None,
    )
    assert logging.getLogger("uvicorn.access").filter(record)
    line = record.getMessage()
    assert "eqp_secret" not in line and "t0k" not in line
    assert "/v1/designs?api_key=[redacted]&limit=5&token=[redacted]" in line
