"""What the page shows of a result: its key numbers and its tables, by result path.

Each family declares a :class:`Display` on its problem types' ``Solver`` entries
(``solvers.registry.Solver.display``); ``GET /v1/solvers`` serves it, and the page
(``service/static/results.js``) draws any type from it with no code of its own. A path
is a list of keys into the result; ``*`` stands for each item of a list. Units come from
the result schema's field descriptions unless a number says otherwise.
"""

from __future__ import annotations

from pydantic import Field

from schemas.common import Model

ResultPath = list[str]


class KeyNumber(Model):
    """One tile of the key numbers; left out when its value is absent (or null, unless
    ``when_null`` says what to show)."""

    path: ResultPath = Field(description="Where in the result; `*` shows one tile per item.")
    label: str = Field(description="The tile's label; `{n}` is the item's 1-based index.")
    key: str | None = Field(
        default=None,
        description="The tile's `data-key`; default: the path, dotted, items "
        "by their 0-based index.",
    )
    unit: str | None = Field(
        default=None,
        description="Unit shown; default: the result schema's for the path; empty: none.",
    )
    unit_at: ResultPath | None = Field(
        default=None,
        description="A result path holding the unit, shown as the result states it (no mm).",
    )
    percent: bool = Field(default=False, description="A fraction shown as a percentage.")
    when_null: str | None = Field(default=None, description="What a null value shows.")
    text: str | None = Field(
        default=None,
        description="A sentence of the item's fields, each `{field}` shown "
        "with its unit, in place of the value.",
    )
    largest: bool = Field(
        default=False, description="One tile: the largest value over the `*` items."
    )


class Column(Model):
    """One column of a table."""

    path: ResultPath = Field(description="Where in a row.")
    from_one: bool = Field(default=False, description="A 0-based index, shown from 1.")


class Table(Model):
    """A table of result rows; left out when the path holds no rows."""

    path: ResultPath = Field(
        description="Where the rows are; through `*`, the rows of every item, each "
        "prefixed with the item's 1-based index under `index`."
    )
    title: str | None = Field(default=None, description="Default: the path's last key.")
    id: str | None = Field(default=None, description="The table's element id on the page.")
    index: str | None = Field(default=None, description="Column naming a `*` path's item.")
    columns: list[Column] | None = Field(
        default=None, description="Default: every column of scalars or number lists."
    )
    count: str | None = Field(
        default=None, description="Label of a first key number counting the rows."
    )


SPRINGS = Table(path=["springs"], title="Springs", id="springs-table", count="Springs")
"""A result's ``springs``, counted first among the key numbers: what most types show."""


class Display(Model):
    """The key numbers and tables of a problem type's results.

    After ``tables``, every other top-level list of objects in the result is shown as a
    table of its own (``warnings`` aside: they have their box).
    """

    key_numbers: list[KeyNumber] | None = Field(
        default=None, description="Default: every top-level scalar of the result."
    )
    tables: list[Table] = Field(default_factory=lambda: [SPRINGS])
