"""design.sent_at: when a broker message was last sent for a queued design

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-13

The dramatiq backend re-sends a queued design whose message may have been lost (a
Redis restart keeps nothing); this column says when it last sent one.
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0002"
down_revision: str | None = "0001"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("design") as batch:
        batch.add_column(sa.Column("sent_at", sa.DateTime(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("design") as batch:
        batch.drop_column("sent_at")
