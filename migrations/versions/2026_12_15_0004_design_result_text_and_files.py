"""design.result_json, design.feasible, design.files and design_file: results stored as
the JSON text pydantic wrote, and a succeeded design's files rendered once

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-15

A GET serves ``result_json`` as it is (no decoding, no re-validation); listing reads
``feasible`` and ``files`` without loading any result. ``design_file`` holds each file a
worker rendered when the design succeeded, with its ETag. Rows written before keep
their ``result`` (JSON) and are served from it, their files rendered on demand.
"""

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op
from sqlalchemy.dialects import postgresql

revision: str = "0004"
down_revision: str | None = "0003"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

JSON = sa.JSON().with_variant(postgresql.JSONB(), "postgresql")


def upgrade() -> None:
    with op.batch_alter_table("design") as batch:
        batch.add_column(sa.Column("result_json", sa.Text(), nullable=True))
        batch.add_column(sa.Column("feasible", sa.Boolean(), nullable=True))
        batch.add_column(sa.Column("files", JSON, nullable=True))
    op.create_table(
        "design_file",
        sa.Column("design_id", sa.String(length=36), nullable=False),
        sa.Column("name", sa.String(length=100), nullable=False),
        sa.Column("media_type", sa.String(length=100), nullable=False),
        sa.Column("etag", sa.String(length=64), nullable=False),
        sa.Column("content", sa.LargeBinary(), nullable=False),
        sa.ForeignKeyConstraint(
            ["design_id"],
            ["design.id"],
            ondelete="CASCADE",
            name=op.f("design_file_design_id_fkey"),
        ),
        sa.PrimaryKeyConstraint("design_id", "name", name=op.f("design_file_pkey")),
    )


def downgrade() -> None:
    op.drop_table("design_file")
    with op.batch_alter_table("design") as batch:
        batch.drop_column("files")
        batch.drop_column("feasible")
        batch.drop_column("result_json")
