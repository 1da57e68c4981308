"""API keys: ``eqp_<id>_<secret>``, shown once, stored as a SHA-256 hash.

Keys are 32 random bytes, so an unsalted fast hash is enough (as for GitHub tokens):
there is no dictionary to attack, and lookups stay one indexed query.

:func:`create_key` and :func:`revoke_key` own their unit of work: they commit once.
"""

from __future__ import annotations

import hashlib
import secrets
from collections.abc import Mapping
from typing import ClassVar

from sqlalchemy.orm import Session

from service.db import repo
from service.db.base import utcnow
from service.db.models import ApiKey
from service.db.session import unit_of_work
from service.errors import ApiError

PREFIX = "eqp_"


class InvalidKey(ApiError):
    """Missing, malformed, unknown or revoked key."""

    status = 401
    headers: ClassVar[Mapping[str, str]] = {"WWW-Authenticate": 'Bearer realm="equipoise"'}


def hash_secret(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


def create_key(session: Session, name: str) -> tuple[ApiKey, str]:
    """Store a new key and return it with its plain text (never stored, shown once)."""
    key_id = secrets.token_hex(6)
    plain = f"{PREFIX}{key_id}_{secrets.token_urlsafe(32)}"
    with unit_of_work(session):
        row = repo.add_key(session, key_id=key_id, name=name, secret_hash=hash_secret(plain))
    return row, plain


def revoke_key(session: Session, key_id: str) -> bool:
    """Revoke an active key; False if there is none of that id."""
    with unit_of_work(session):
        row = repo.get_key(session, key_id)
        if row is None or row.revoked_at is not None:
            return False
        row.revoked_at = utcnow()
    return True


def authenticate(session: Session, authorization: str | None) -> str:
    """The key id for an ``Authorization: Bearer ...`` header; :class:`InvalidKey` otherwise."""
    if not authorization:
        raise InvalidKey("this service needs an API key: send 'Authorization: Bearer <key>'")
    scheme, _, token = authorization.partition(" ")
    token = token.strip()
    if scheme.lower() != "bearer" or not token.startswith(PREFIX) or len(token) > 200:
        raise InvalidKey("malformed Authorization header: expected 'Bearer eqp_...'")
    row = repo.key_by_hash(session, hash_secret(token))
    if row is None:
        raise InvalidKey("unknown API key")
    if row.revoked_at is not None:
        raise InvalidKey("this API key was revoked")
    return row.id
