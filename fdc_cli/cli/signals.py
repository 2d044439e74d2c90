"""`fdc signals`: the model's canonical signal names."""

from __future__ import annotations

import click

from ..model.signals import GROUPS, markdown_table


@click.command()
@click.option("--group", type=click.Choice(list(GROUPS)), help="list only this group")
@click.option("--markdown", is_flag=True, help="print the Markdown reference (docs/signals.md)")
def signals(group, markdown):
    """List the model's signals with units and meaning."""
    if markdown:
        click.echo(markdown_table(), nl=False)
        return
    for name, members in GROUPS.items():
        if group and name != group:
            continue
        click.echo(f"{name}:")
        for s in members:
            click.echo(f"  {s.name:12s} {s.units:10s} {s.description}")
