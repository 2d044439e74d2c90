"""`fdc signals`: the model's canonical signal names."""

from __future__ import annotations

import click

from ..model.signals import GROUPS, markdown_table


@click.command()
@click.option("--group", type=click.Choice(list(GROUPS)), help="list only this group")
@click.option("--markdown", is_flag=True, help="print the Markdown reference (docs/signals.md)")
@click.option("--json", "as_json", is_flag=True, help="print the signals as JSON")
def signals(group, markdown, as_json):
    """List the model's signals with units and meaning."""
    if markdown:
        click.echo(markdown_table(), nl=False)
        return
    chosen = {name: members for name, members in GROUPS.items() if not group or name == group}
    if as_json:
        from .conventions import echo_json

        rows = [
            {"name": s.name, "group": name, "units": s.units, "description": s.description}
            for name, members in chosen.items()
            for s in members
        ]
        echo_json({"signals": rows})
        return
    for name, members in chosen.items():
        click.echo(f"{name}:")
        for s in members:
            click.echo(f"  {s.name:12s} {s.units:10s} {s.description}")
