"""Fixtures of the pulley tests; the helpers they share are in :mod:`tests.helpers.pulley`."""

from __future__ import annotations

from typing import Any

import pytest

from tests.helpers.pulley import pulley_request


@pytest.fixture
def request_factory() -> Any:
    return pulley_request
