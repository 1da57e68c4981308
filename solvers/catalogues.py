"""A request's catalogue as rows, for every family that takes one (``pulley_design``,
``spring_fit``); each family ships its own catalogues by name."""

from __future__ import annotations

from collections.abc import Mapping

from schemas.catalogues import Catalogue, CatalogueSpring, parse_catalogue_csv
from solvers.errors import SolverInputError


def rows_of(catalogue: Catalogue, shipped: Mapping[str, str]) -> list[CatalogueSpring]:
    """The rows of ``catalogue``: inline, or the catalogue of that name in ``shipped``
    (name -> CSV text).

    A CSV is parsed into the rows when the request is validated, and the service fills in
    a stored catalogue's rows beside its name, so only a shipped name is left to look up.
    """
    if catalogue.springs is not None:
        return list(catalogue.springs)
    assert catalogue.name is not None  # exactly one source (schemas.catalogues.Catalogue)
    if catalogue.name not in shipped:
        raise SolverInputError(
            f"no shipped catalogue {catalogue.name!r} (shipped: {sorted(shipped)}); stored "
            "catalogues are resolved by the service",
            field="catalogue.name",
        )
    return parse_catalogue_csv(shipped[catalogue.name])
