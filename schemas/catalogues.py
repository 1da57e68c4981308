"""The API's stored spring catalogues: what a client puts and reads back."""

from __future__ import annotations

from datetime import datetime
from typing import Self

from pydantic import Field, model_validator

from schemas.common import Model, field_error
from schemas.pulley_design import (
    CatalogueCsv,
    CatalogueRows,
    CatalogueSpring,
    parse_catalogue_csv,
)


class CatalogueCreate(Model):
    """``PUT /v1/catalogues/{name}``: the rows as CSV (units in the header) or as JSON."""

    csv: CatalogueCsv | None = None
    springs: CatalogueRows | None = None

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        if (self.csv is None) == (self.springs is None):
            raise ValueError("give exactly one of csv and springs")
        if self.csv is not None:
            try:
                self.springs = parse_catalogue_csv(self.csv)
            except ValueError as exc:  # located at csv, as a problem's catalogue.csv is
                raise field_error(("csv",), "catalogue_csv", str(exc), None) from None
        return self


class CatalogueSummary(Model):
    name: str
    count: int = Field(description="Springs in the catalogue.")
    created_at: datetime
    updated_at: datetime
    self_url: str = Field(description="Where to read it.")


class CataloguePublic(CatalogueSummary):
    springs: list[CatalogueSpring]


class CataloguesPage(Model):
    data: list[CatalogueSummary]
    count: int
