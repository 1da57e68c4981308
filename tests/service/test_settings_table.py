"""README's table of settings is :func:`service.settings.settings_table`: every setting,
its default and its description, from ``Settings.model_fields``."""

from __future__ import annotations

from pathlib import Path

from service.settings import Settings, settings_table

README = Path(__file__).resolve().parents[2] / "README.md"


def _readme_table() -> str:
    text = README.read_text()
    start = text.index("| variable | default | |")
    return text[start : text.index("\n\n", start)] + "\n"


def test_the_readme_lists_every_setting_as_settings_table_renders_it() -> None:
    assert _readme_table() == settings_table(), (
        "README's settings table is stale: paste in the output of "
        '`python -c "from service.settings import settings_table; print(settings_table())"`'
    )


def test_every_setting_is_described_and_named_in_the_table() -> None:
    table = settings_table()
    for name, field in Settings.model_fields.items():
        assert field.description, f"{name} has no description"
        assert f"`EQUIPOISE_{name.upper()}`" in table
    for name in ("HOST", "PORT", "POLL_INTERVAL_S", "PAGE_SIZE_MAX"):
        assert f"| `EQUIPOISE_{name}` |" in _readme_table()
