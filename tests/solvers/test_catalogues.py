"""A request's catalogue as rows (solvers/catalogues.py), as both families read it."""

from __future__ import annotations

import pytest

from schemas.catalogues import Catalogue, parse_catalogue_csv
from solvers.catalogues import rows_of
from solvers.errors import SolverInputError
from solvers.fit.catalogue import ARM_EXAMPLE_CSV
from solvers.fit.catalogue import NAMED as ARM_NAMED
from solvers.pulley.catalogue import EXAMPLE_CSV
from solvers.pulley.catalogue import NAMED as PULLEY_NAMED


@pytest.mark.parametrize(
    ("name", "shipped", "text"),
    [("example", PULLEY_NAMED, EXAMPLE_CSV), ("arm_example", ARM_NAMED, ARM_EXAMPLE_CSV)],
)
def test_a_shipped_name_csv_and_inline_rows_are_the_same_rows(
    name: str, shipped: dict[str, str], text: str
) -> None:
    rows = parse_catalogue_csv(text)
    assert rows_of(Catalogue(name=name), shipped) == rows
    assert rows_of(Catalogue(csv=text), shipped) == rows
    assert rows_of(Catalogue(springs=rows), shipped) == rows


def test_a_name_another_family_ships_is_an_input_error_at_catalogue_name() -> None:
    with pytest.raises(SolverInputError, match="no shipped catalogue 'arm_example'") as err:
        rows_of(Catalogue(name="arm_example"), PULLEY_NAMED)
    assert err.value.field == "catalogue.name"


def test_a_stored_name_the_service_resolved_is_its_rows() -> None:
    rows = parse_catalogue_csv(EXAMPLE_CSV)[:2]
    assert rows_of(Catalogue(name="mine", springs=rows), PULLEY_NAMED) == rows
