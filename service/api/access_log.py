"""Secrets out of the access log: a query value named like a credential is logged redacted.

A client that sends its key as ``?api_key=eqp_...`` (refused: keys go in the
``Authorization`` header) would otherwise have it written in full to uvicorn's access
log, where anyone who reads the logs could use it.
"""

from __future__ import annotations

import logging
import re

SECRET_NAMES = ("api_key", "access_token", "token", "key")
_SECRET = re.compile(r"([?&](?:" + "|".join(SECRET_NAMES) + r")=)[^&#]*", re.IGNORECASE)
REDACTED = "[redacted]"


def redact(path: str) -> str:
    """``path`` with the value of every query parameter of :data:`SECRET_NAMES` redacted."""
    return _SECRET.sub(rf"\g<1>{REDACTED}", path)


class RedactSecrets(logging.Filter):
    """Redact the path of uvicorn's access records (``args``: client, method, path, ...)."""

    def filter(self, record: logging.LogRecord) -> bool:
        args = record.args
        if isinstance(args, tuple) and len(args) >= 3 and isinstance(args[2], str):
            record.args = (*args[:2], redact(args[2]), *args[3:])
        return True


def install() -> None:
    """Add the filter to uvicorn's access logger, once however many apps are made."""
    access = logging.getLogger("uvicorn.access")
    if not any(isinstance(f, RedactSecrets) for f in access.filters):
        access.addFilter(RedactSecrets())
