"""`fdc warmup`: compile the simulation kernels of the bundled scenarios ahead of first use."""

from __future__ import annotations

from pathlib import Path

import click


@click.command()
@click.option(
    "-j",
    "--jobs",
    type=click.IntRange(1, 64),
    default=None,
    help="processes compiling side by side (default: the number of cores, at most 4)",
)
@click.argument("scenarios", nargs=-1, type=click.Path(exists=True, dir_okay=True))
def warmup(jobs, scenarios):
    """Compile the kernels of every kind of run among SCENARIOS (files or folders; default:
    the bundled scenarios) so that no later run compiles. `make install` runs it; after
    `pip install`, run it once. Compiled kernels are cached per user (see docs/cli.md); a
    second warm-up only loads them.
    """
    import os

    from ..batch.warmup import bundled_scenarios, warm_up
    from ..model._jit import cache_base

    paths = _scenario_paths(scenarios) if scenarios else bundled_scenarios()
    jobs = jobs or max(1, min(4, os.cpu_count() or 1))
    n = len(paths)
    click.echo(f"compiling the kernels of {n} scenario{'s' * (n != 1)} ({jobs} "
               f"process{'es' * (jobs != 1)}) into {cache_base()}", err=True)  # fmt: skip
    seconds = warm_up(paths, jobs, lambda line: click.echo(f"  {line}", err=True))
    click.echo(f"warm-up done in {seconds:.1f} s", err=True)


def _scenario_paths(arguments) -> list[Path]:
    paths = []
    for argument in map(Path, arguments):
        paths += sorted(argument.glob("*.yaml")) if argument.is_dir() else [argument]
    return paths
