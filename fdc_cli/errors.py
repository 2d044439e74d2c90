"""Exit statuses and the exceptions that carry user-facing problems to the CLI."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum


class ExitStatus(IntEnum):
    """Process exit codes of every fdc command (documented in docs/cli.md)."""

    OK = 0
    ERROR = 1  # an internal error: a bug in fdc
    USAGE = 2  # bad command-line arguments or an invalid input file
    TRIM_FAILED = 3  # no steady flight condition was found
    SIM_STOPPED = 4  # a simulation left the model's validity envelope (partial results written)
    CHECK_FAILED = 5  # a pass/fail check of a scenario (or of a run in a batch) failed
    INTERRUPTED = 130  # Ctrl-C (SIGINT): partial results written and marked incomplete
    TERMINATED = 143  # SIGTERM (CI runners, `timeout`, containers): as for Ctrl-C


def format_location(location: tuple) -> str:
    """Where a value is in a document, in the --set syntax: ('inputs', 'deltae', 0, 'start')
    -> 'inputs.deltae[0].start', ('checks', 1, 'signal') -> 'checks[1].signal'."""
    text = ""
    for part in location:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


class FdcError(Exception):
    """Base of the errors a user can cause; the CLI prints them without a traceback."""

    exit_status: ExitStatus = ExitStatus.ERROR

    def messages(self) -> list[str]:
        return [str(self)]


class UsageError(FdcError):
    """Bad arguments or an unreadable input."""

    exit_status = ExitStatus.USAGE


@dataclass(frozen=True)
class Problem:
    """One thing wrong in an input file: where it is and what is allowed."""

    file: str
    field: str
    message: str
    line: int | None = None

    def __str__(self) -> str:
        where = self.file if self.line is None else f"{self.file}:{self.line}"
        field = f" {self.field}:" if self.field else ""
        return f"{where}:{field} {self.message}"


class InputFileError(UsageError):
    """An input file with one or more problems; one message per problem."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    def messages(self) -> list[str]:
        return [str(p) for p in self.problems]


class TrimError(FdcError):
    """No steady flight condition could be found; the message says why, in plain words."""

    exit_status = ExitStatus.TRIM_FAILED
