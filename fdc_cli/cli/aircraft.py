"""`fdc aircraft show | validate | import-fdc`."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import InputFileError, Problem


@click.group()
def aircraft():
    """Show, validate or import aircraft data files (YAML or TOML)."""


JSON_OPTION = click.option("--json", "as_json", is_flag=True, help="print JSON")


def _identity(spec, document) -> dict:
    """The file, name, checksum and size of an aircraft data file, for JSON."""
    import hashlib

    return {
        "file": str(document.path),
        "name": spec.name,
        "sha256": hashlib.sha256(document.text.encode()).hexdigest(),
        "coefficient_terms": sum(1 for _ in spec.iter_terms()),
    }


@aircraft.command()
@click.argument("file", default="beaver")
@JSON_OPTION
def show(file, as_json):
    """Print a readable summary of an aircraft data file (default: the bundled Beaver)."""
    from ..formats.aircraft_file import read_aircraft_file
    from .reports import aircraft_summary

    spec, document = read_aircraft_file(file)
    model = spec.to_model()
    if as_json:
        from .conventions import echo_json

        echo_json({**_identity(spec, document), "data": spec.model_dump(mode="json")})
        return
    click.echo(aircraft_summary(spec, model, str(document.path)))


@aircraft.command()
@click.argument("file")
@JSON_OPTION
def validate(file, as_json):
    """Check an aircraft data file; exit status 0 when valid, 2 when not."""
    from ..formats.aircraft_file import read_aircraft_file

    spec, document = read_aircraft_file(file)
    spec.to_model()
    identity = _identity(spec, document)
    if as_json:
        from .conventions import echo_json

        echo_json({"ok": True, "exit_status": 0, **identity})
        return
    click.echo(
        f"{document.path}: valid ({spec.name}, {identity['coefficient_terms']} coefficient terms)"
    )


@aircraft.command("import-fdc")
@click.argument("mat_file", type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False),
    required=True,
    help="aircraft data file to write (.yaml, .yml or .toml)",
)
@click.option("--name", help="name of the aircraft in the new file")
@click.option("--force", is_flag=True, help="overwrite an existing output file")
def import_fdc(mat_file, output, name, force):
    """Convert FDC's MAT-file aircraft model (aircraft.dat) into an fdc data file."""
    from ..formats.aircraft_writer import dump_aircraft_toml, dump_aircraft_yaml
    from ..formats.fdc_files import import_fdc_aircraft
    from ..formats.files import write_text_atomic

    out = Path(output)
    suffix = out.suffix.lower()
    if suffix not in (".yaml", ".yml", ".toml"):
        raise InputFileError(
            [Problem(output, "", f"unknown file type '{suffix}' (allowed: .yaml, .yml, .toml)")]
        )
    if out.exists() and not force:
        raise InputFileError([Problem(output, "", "exists already (use --force to overwrite)")])
    from ..formats.outputs import check_outputs

    check_outputs({"-o": out}, [mat_file])
    spec = import_fdc_aircraft(mat_file)
    if name:
        spec = spec.model_copy(update={"name": name})
    header = f"Imported by fdc from the FDC model file {Path(mat_file).name}."
    dump = dump_aircraft_toml if suffix == ".toml" else dump_aircraft_yaml
    text = dump(spec, header)
    write_text_atomic(out, text)
    click.echo(f"wrote {out} ({sum(1 for _ in spec.iter_terms())} coefficient terms)")
