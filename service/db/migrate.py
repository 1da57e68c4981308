"""Run the Alembic migrations to head on a database URL (done on every start), and check
that the migrated database can be written."""

from __future__ import annotations

from pathlib import Path

from alembic import command
from alembic.config import Config
from sqlalchemy import Engine, inspect, text

import migrations

# Works whether `migrations` is imported as a regular package or, from some install
# layouts, as a namespace package without __file__.
SCRIPT_LOCATION = Path(next(iter(migrations.__path__)))


def alembic_config(url: str) -> Config:
    cfg = Config(str(SCRIPT_LOCATION / "alembic.ini"))
    cfg.set_main_option("script_location", str(SCRIPT_LOCATION))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    return cfg


def upgrade(engine: Engine, revision: str = "head") -> None:
    """Migrate the database behind ``engine`` to ``revision``."""
    cfg = alembic_config(engine.url.render_as_string(hide_password=False))
    with engine.begin() as conn:
        cfg.attributes["connection"] = conn
        command.upgrade(cfg, revision)


def downgrade(engine: Engine, revision: str = "base") -> None:
    """Undo migrations down to ``revision`` (used by the migration tests)."""
    cfg = alembic_config(engine.url.render_as_string(hide_password=False))
    with engine.begin() as conn:
        cfg.attributes["connection"] = conn
        command.downgrade(cfg, revision)


def check_writable(engine: Engine) -> None:
    """Write to the database and roll back, so a read-only one fails at start, not at the
    first design (migrating a database already at head writes nothing).

    A database not migrated yet is left alone: workers may start before ``serve`` (or
    ``migrate``) has created its tables, and wait for them."""
    if not inspect(engine).has_table("alembic_version"):
        return
    with engine.connect() as c:
        c.execute(text("UPDATE alembic_version SET version_num = version_num"))
        c.rollback()
