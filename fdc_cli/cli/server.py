"""`fdc server start|stop|status`: the opt-in warm command server (fdc_cli/service)."""

from __future__ import annotations

import os
import sys
import time

import click

from ..errors import FdcError, UsageError

START_WAIT = 900.0  # [s] a first start after an update may compile the serial kernels
STOP_WAIT = 10.0  # [s]


class ServerError(FdcError):
    """The server could not be started."""


def _paths(create: bool = False) -> dict:
    from ..service.key import server_directory, server_paths

    paths = server_paths(create=create)
    if paths is None:
        raise UsageError(f"no private folder for the server's socket ({server_directory()} "
                         "must be this user's, mode 0700; or set FDC_SERVER_DIR)")  # fmt: skip
    return paths


def _status() -> dict | None:
    from ..service.client import ask

    return ask({"op": "status"})


@click.group()
def server():
    """A warm server that runs fdc commands in a fraction of a second (opt-in).

    While it runs, every `fdc` command of this environment (the same fdc, Python, kernel
    cache and FDC_*/NUMBA_*/PYTHON*/BLAS variables) runs in a fresh fork of it, with fdc
    already imported and its compiled kernels loaded: about 0.2 to 0.3 s of start-up instead
    of 1.8 s.
    FDC_SERVER=0 runs a command here instead. It ends after --idle-minutes without commands.
    """


@server.command()
@click.option("--idle-minutes", type=click.FloatRange(0, min_open=True), default=30.0,
              show_default=True, help="end after this long without a command")  # fmt: skip
@click.option("--foreground", is_flag=True,
              help="run the server in this process, logging to stderr (to debug it)")  # fmt: skip
def start(idle_minutes: float, foreground: bool) -> None:
    """Start the server of this environment in the background (unless one runs)."""
    paths = _paths(create=True)
    info = _status()
    if info is not None:
        click.echo(f"fdc server already running (pid {info['pid']}, {info['socket']})")
        return
    if foreground:
        _serve(paths, idle_minutes)
        return
    pid = _spawn(paths, idle_minutes)
    click.echo(f"fdc server started (pid {pid}, {paths['socket']}; idle timeout "
               f"{idle_minutes:g} min, log {paths['log']})")  # fmt: skip


def _serve(paths: dict, idle_minutes: float) -> None:
    from ..batch.runner import preload
    from ..batch.warmup import load_warmed_kinds
    from ..service.daemon import Server, log
    from .main import COMMANDS

    log(f"loading fdc (pid {os.getpid()})")
    preload()
    log(f"loaded the kernels of {load_warmed_kinds()} kinds of run")
    for module, _, _ in COMMANDS.values():
        __import__(module)
    try:
        Server(run_command, paths, idle_minutes * 60).serve()
    except OSError as exc:  # another server took the socket meanwhile
        raise ServerError(str(exc)) from None


def _spawn(paths: dict, idle_minutes: float) -> int:
    """Start `fdc server start --foreground` detached (its own session, stdio to the log);
    wait until it answers."""
    import subprocess
    from pathlib import Path

    command = [sys.executable, "-m", "fdc_cli", "server", "start", "--foreground",
               "--idle-minutes", repr(idle_minutes)]  # fmt: skip
    with open(paths["log"], "wb") as log:
        process = subprocess.Popen(
            command, stdin=subprocess.DEVNULL, stdout=log, stderr=log, start_new_session=True,
            cwd=Path(__file__).resolve().parents[2],  # this fdc_cli first on the path
        )  # fmt: skip
    click.echo("starting the fdc server (loading fdc and its compiled kernels)", err=True)
    deadline = time.monotonic() + START_WAIT
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise ServerError(f"the fdc server ended at start (status {process.returncode}): "
                              f"{_tail(paths['log'])}")  # fmt: skip
        info = _status()
        if info is not None and info["pid"] == process.pid:
            return process.pid
        time.sleep(0.1)
    process.terminate()
    raise ServerError(f"the fdc server did not answer within {START_WAIT:g} s")


def _tail(path: str, lines: int = 5) -> str:
    try:
        with open(path, errors="replace") as log:
            return " | ".join(log.read().strip().splitlines()[-lines:])
    except OSError:
        return "no log"


def run_command(args: list[str]) -> int:
    """Run `fdc args` through the CLI's error funnel and return its exit status."""
    from .main import main

    try:
        main(args)
    except SystemExit as exc:
        if exc.code is None or isinstance(exc.code, int):
            return exc.code or 0
        print(exc.code, file=sys.stderr)
        return 1
    return 0


@server.command()
@click.option("--json", "as_json", is_flag=True, help="as JSON")
def status(as_json: bool) -> None:
    """Whether the server of this environment runs: its pid, socket, start, idle timeout."""
    from .conventions import echo_json

    info = _status() or {"running": False, "socket": _paths()["socket"]}
    if as_json:
        echo_json(info)
    elif info["running"]:
        click.echo(f"fdc server running: pid {info['pid']}, socket {info['socket']}, started "
                   f"{info['started']}, idle timeout {info['idle_minutes']:g} min, "
                   f"{info['commands_served']} commands served")  # fmt: skip
    else:
        click.echo("no fdc server for this environment (fdc server start starts one)")


@server.command()
def stop() -> None:
    """Stop the server of this environment (the commands it runs finish first)."""
    from ..service.client import ask

    info = ask({"op": "stop"})
    if info is None:
        click.echo("no fdc server for this environment")
        return
    deadline = time.monotonic() + STOP_WAIT
    while time.monotonic() < deadline and _alive(info["pid"]):
        time.sleep(0.05)
    if _alive(info["pid"]):
        click.echo(f"fdc server (pid {info['pid']}) stops once its commands end")
    else:
        click.echo(f"fdc server stopped (pid {info['pid']})")


def _alive(pid: int) -> bool:
    try:
        if os.waitpid(pid, os.WNOHANG)[0]:  # a server this process started (and ended)
            return False
    except ChildProcessError:
        pass
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
