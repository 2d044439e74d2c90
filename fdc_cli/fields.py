"""The base types of every input schema (scenario, aircraft, trim, campaign files).

Strict number fields refuse strings, booleans, NaN and infinity; `Strict` models refuse
unknown fields, so a misspelt field is an error with its name, not silently ignored.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Positive = Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0)]
NonNegative = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)]

#: longest name of a check, metric or other reported item
NAME_LENGTH = 200


def _printable(text: str) -> str:
    if any(not ch.isprintable() for ch in text):
        raise ValueError("must be printable text: no control characters, tabs or line breaks")
    return text


#: a name that is reported (terminal, summaries, JUnit XML): printable, 1 to 200 characters
Name = Annotated[str, Field(min_length=1, max_length=NAME_LENGTH), AfterValidator(_printable)]


class Strict(BaseModel):
    """A schema section that forbids unknown fields."""

    model_config = ConfigDict(extra="forbid")


def one_of(model: BaseModel, names: tuple[str, ...], what: str, required: bool = False):
    """The one field of `names` that is set (or None); ValueError when more, or none though
    `required`."""
    given = [n for n in names if getattr(model, n) is not None]
    if len(given) > 1:
        raise ValueError(f"give at most one of {', '.join(names)} for {what} (got {given})")
    if required and not given:
        raise ValueError(f"give one of {', '.join(names)} for {what}")
    return given[0] if given else None


class FieldProblems(ValueError):
    """Several problems of one schema section, each at its own field (a path relative to the
    section): raised by model validators; the file readers give each its own line."""

    def __init__(self, problems: list[tuple[tuple, str]]):
        self.problems = list(problems)
        super().__init__(
            "; ".join(f"{'.'.join(str(p) for p in loc)}: {message}" for loc, message in problems)
        )
