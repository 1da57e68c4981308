"""Fixtures of the planar tests; the request builders are in :mod:`tests.helpers.planar`."""

from __future__ import annotations

import pytest

from schemas.planar import PlanarArmProblem
from tests.helpers.planar import example


@pytest.fixture
def paper_arm() -> PlanarArmProblem:
    """The contract's Lin 2012 example, validated."""
    return PlanarArmProblem.model_validate(example("planar-arm-lin2012"))
