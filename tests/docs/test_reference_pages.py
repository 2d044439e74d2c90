"""Generated reference pages match the code they document."""

from __future__ import annotations

from pathlib import Path

from fdc_cli.postprocessing.schema_doc import schema_markdown

ROOT = Path(__file__).resolve().parents[2]


def test_scenario_reference_is_generated_from_the_schema():
    page = ROOT / "docs" / "scenario-file.md"
    assert page.read_text() == schema_markdown(), (
        "docs/scenario-file.md is out of date: run "
        "`python -m fdc_cli.postprocessing.schema_doc > docs/scenario-file.md` (make docs)"
    )


def test_control_block_reference_is_generated_from_the_schema():
    from fdc_cli.control.blocks import BLOCK_MODELS
    from fdc_cli.postprocessing.schema_doc import control_markdown

    page = ROOT / "docs" / "control-blocks.md"
    assert page.read_text() == control_markdown(), (
        "docs/control-blocks.md is out of date: run `make docs`"
    )
    for model in BLOCK_MODELS:  # every block type has its section
        assert f"### {model.__name__}" in page.read_text()


def test_scenario_reference_covers_every_field():
    from fdc_cli.formats.scenario_file import scenario_json_schema

    schema = scenario_json_schema()
    text = schema_markdown(schema)
    for name in schema["properties"]:
        assert f"| `{name}` |" in text
    for definition, body in schema["$defs"].items():
        assert f"### {definition}" in text
        for name in body.get("properties", {}):
            assert f"| `{name}` |" in text, (definition, name)


def test_docs_link_to_existing_pages():
    import re

    for page in (ROOT / "docs").glob("*.md"):
        for target in re.findall(r"\]\(([^)#:]+\.md)(?:#[^)]*)?\)", page.read_text()):
            assert (page.parent / target).exists(), f"{page.name} links to missing {target}"
