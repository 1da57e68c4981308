"""Fixtures of the spring_fit tests: the request factories of :mod:`tests.helpers.fit`."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest

from tests.helpers.fit import lin_request, link_request, spherical_request


@pytest.fixture
def lin() -> Callable[..., dict[str, Any]]:
    return lin_request


@pytest.fixture
def one_link() -> Callable[..., dict[str, Any]]:
    return link_request


@pytest.fixture
def spherical() -> Callable[..., dict[str, Any]]:
    return spherical_request
