"""The `fdc` command: a thin layer that parses arguments, calls the library and reports.

Subcommands are imported only when they run, so `fdc --help` stays fast. Every error a user
can cause reaches `main` as an FdcError and is printed without a traceback, with the exit
status of fdc_cli.errors.ExitStatus.
"""

from __future__ import annotations

import importlib
import re
import signal
import sys

import click

from ..errors import ExitStatus, FdcError
from ..version import __version__

# name -> (module, attribute, one-line help shown by `fdc --help`)
COMMANDS = {
    "aircraft": ("fdc_cli.cli.aircraft", "aircraft",
                 "Show, validate or import aircraft data files."),
    "eval": ("fdc_cli.cli.evaluate", "evaluate",
             "Evaluate the model's state derivative and outputs at a point."),
    "signals": ("fdc_cli.cli.signals", "signals",
                "List the model's signals with units and meaning."),
    "trim": ("fdc_cli.cli.trim", "trim",
             "Trim the aircraft in steady flight (and sweeps of trims)."),
    "linearize": ("fdc_cli.cli.linearize", "linearize",
                  "Linear model and modes about a trim point."),
    "margins": ("fdc_cli.cli.margins", "margins",
                "Gain, phase and delay margins of a scenario's control loops."),
    "sim": ("fdc_cli.cli.sim", "sim",
            "Simulate a scenario file and write an HDF5 results file."),
    "schema": ("fdc_cli.cli.sim", "schema", "Print the JSON Schema of scenario files."),
    "nav": ("fdc_cli.cli.nav", "nav", "ILS, VOR and DME signals at an aircraft position."),
    "plot": ("fdc_cli.cli.plot", "plot",
             "Plot signals of results files (FDC's figures, presets, comparisons)."),
    "results": ("fdc_cli.cli.results", "results",
                "Describe a results file; statistics; export to CSV or JSON."),
    "report": ("fdc_cli.cli.report", "report",
               "One self-contained HTML page of a run, a batch or a campaign."),
    "batch": ("fdc_cli.cli.batch", "batch",
              "Run many scenarios in parallel: summary, checks, JUnit report."),
    "campaign": ("fdc_cli.cli.batch", "campaign",
                 "Run campaigns (grids, samples, seeds) of a scenario; plot summaries."),
    "warmup": ("fdc_cli.cli.warmup", "warmup",
               "Compile the simulation kernels ahead of first use (make install runs it)."),
    "server": ("fdc_cli.cli.server", "server",
               "A warm server that starts fdc commands in a fraction of a second (opt-in)."),
}  # fmt: skip


class LazyGroup(click.Group):
    """A command group whose subcommands are imported on first use."""

    def list_commands(self, ctx):
        return list(COMMANDS)

    def get_command(self, ctx, name):
        if name not in COMMANDS:
            return None
        from .conventions import add_examples

        module, attribute, _ = COMMANDS[name]
        return add_examples(getattr(importlib.import_module(module), attribute), name)

    def format_commands(self, ctx, formatter):
        rows = [(name, help_text) for name, (_, _, help_text) in COMMANDS.items()]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


EPILOG = """\b
Examples:
  fdc trim --speed 45 --altitude 609.6 -o trim.yaml    # steady flight, a trim file
  fdc linearize trim.yaml                              # its linear model and modes
  fdc sim scenarios/oloop1-elevator-block.yaml         # FDC's OLOOP1 -> oloop1-elevator-block.h5
  fdc sim --help                                       # each command's options and examples"""


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]}, epilog=EPILOG)
@click.version_option(__version__, prog_name="fdc")
def cli():
    """fdc: flight dynamics and control of the DHC-2 Beaver (and other aircraft).

    Exit status: 0 success, 1 internal error, 2 usage or validation error, 3 trim failure,
    4 simulation stopped by a model-validity guard, 5 check failed, 130 interrupted (Ctrl-C),
    143 terminated (SIGTERM).
    """


OUT_OF_MEMORY = (
    "out of memory: the input asks for more than this machine has (fdc sim --dry-run "
    "estimates a run's memory)"
)


def error(message: str) -> None:
    click.echo(f"fdc: error: {printable(message)}", err=True)


def printable(text: str) -> str:
    """Text safe for a terminal: control characters (escape sequences) shown as \\xNN."""
    return "".join(
        ch if ch.isprintable() or ch in "\n\t" else ch.encode("unicode_escape").decode()
        for ch in text
    )


def wants_json(argv: list[str]) -> bool:
    """Whether the command line asks for JSON output (`--json` before any `--`)."""
    return "--json" in (argv[: argv.index("--")] if "--" in argv else argv)


def json_failure(status: int, messages: list[str]) -> None:
    """The JSON object a `--json` command prints on stdout when it fails."""
    from .conventions import echo_json

    echo_json({"ok": False, "exit_status": int(status), "errors": messages})


def usage_message(exc: click.ClickException) -> str:
    """A Click usage error in fdc's words: the command, what is wrong, the options or
    commands meant (did you mean), where the help is."""
    import difflib

    ctx = getattr(exc, "ctx", None)
    command = ctx.command_path if ctx is not None else "fdc"
    meant: list[str] = []
    if isinstance(exc, click.exceptions.NoSuchOption):
        text = f"no such option {exc.option_name!r}"
        meant = sorted(exc.possibilities or [])
    else:
        text = exc.format_message().rstrip(".")
        text = text[:1].lower() + text[1:]
        name = re.match(r"no such command '([^']*)'", text)
        if name and ctx is not None and isinstance(ctx.command, click.Group):
            text = name[0]  # (Click's own suggestion, where it makes one, replaced by ours)
            meant = difflib.get_close_matches(name[1], ctx.command.list_commands(ctx))
    if meant:
        text += "; did you mean " + " or ".join(repr(m) for m in meant) + "?"
    return f"{command}: {text} (see '{command} --help')"


def main(argv: list[str] | None = None) -> int:
    """Run the CLI and return (via sys.exit) its exit status; from the command line (no
    `argv`), in the warm server of this environment when one runs (fdc_cli/service)."""
    if argv is None:
        from ..service.client import run_in_server

        status = run_in_server(sys.argv[1:])
        if status is not None:
            sys.exit(status)
    from ..formats.interrupts import handle_sigterm, interrupt_name, interrupt_status
    from .conventions import json_printed

    args = list(sys.argv[1:] if argv is None else argv)
    messages: list[str] = []
    json_printed(reset=True)
    previous = handle_sigterm()
    try:
        cli.main(args=args, prog_name="fdc", standalone_mode=False)
        status = ExitStatus.OK
    except FdcError as exc:
        messages = exc.messages()
        for message in messages:
            error(message)
        status = exc.exit_status
    except click.exceptions.Exit as exc:
        status = exc.exit_code
    except click.ClickException as exc:
        messages = [usage_message(exc)]
        error(messages[0])
        status = ExitStatus.USAGE
    except (click.exceptions.Abort, KeyboardInterrupt) as exc:  # click: Abort from Ctrl-C
        cause = exc if isinstance(exc, KeyboardInterrupt) else exc.__cause__
        messages = [interrupt_name(cause)]
        error(messages[0])
        status = interrupt_status(cause)
    except BrokenPipeError:
        status = ExitStatus.OK
    except MemoryError:  # a run confirmed with --allow-large that did not fit after all
        messages = [OUT_OF_MEMORY]
        error(OUT_OF_MEMORY)
        status = ExitStatus.USAGE
    except Exception:  # a bug: show everything needed to report it
        import traceback

        traceback.print_exc()
        messages = ["internal error (a bug in fdc); please report it with the traceback"]
        error(messages[0] + " above")
        status = ExitStatus.ERROR
    finally:
        if previous is not None:  # (main may run inside another program, e.g. the tests)
            signal.signal(signal.SIGTERM, previous)
    if status != ExitStatus.OK and wants_json(args) and not json_printed():
        json_failure(status, [printable(m) for m in messages])
    sys.exit(int(status))


if __name__ == "__main__":  # pragma: no cover
    main()
