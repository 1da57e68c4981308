"""`/docs` and `/redoc` render with no internet: their scripts and styles are served here.

The browser refuses every request beyond loopback (the `browsing` fixture records them and
fails the test if any was tried), so a page that still needs a CDN renders blank and fails.
"""

from __future__ import annotations

import re

import httpx
import pytest

from tests.helpers.page import Browsing
from tests.service.servers import Server

pytestmark = [pytest.mark.slow, pytest.mark.browser, pytest.mark.server]


@pytest.mark.parametrize("path", ["/docs", "/redoc"])
def test_docs_pages_name_no_outside_asset(server: Server, path: str) -> None:
    html = httpx.get(server.url + path, timeout=10).text
    assert not re.findall(r"https?://(?!127\.0\.0\.1|localhost)[^\"' ]+\.(?:js|css)", html)


def test_swagger_ui_renders_offline(browsing: Browsing) -> None:
    page = browsing.page
    page.goto(browsing.base + "/docs")
    page.wait_for_selector(".swagger-ui .opblock", timeout=30_000)
    assert page.locator(".swagger-ui .opblock").count() >= 8  # every operation is listed
    assert "equipoise" in page.locator(".swagger-ui .info").inner_text()


def test_redoc_renders_offline(browsing: Browsing) -> None:
    page = browsing.page
    page.goto(browsing.base + "/redoc")
    page.wait_for_selector("h1:has-text('equipoise')", timeout=30_000)
    assert page.get_by_text("/v1/designs", exact=False).count() > 0
