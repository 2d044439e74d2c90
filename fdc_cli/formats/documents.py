"""Reading YAML and TOML documents, and turning validation errors into clear problems.

A document is read into plain Python data plus a map from field paths to line numbers (YAML;
TOML parsers give no positions, so TOML problems name the field without a line). Pydantic
errors become one `Problem` per error: file, line, dotted field path, and what is allowed.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

import yaml

from ..errors import InputFileError, Problem
from ..fields import FieldProblems

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

Path_ = tuple[Any, ...]


class Document:
    """Parsed content of a YAML or TOML file with the line of each field (1-based)."""

    def __init__(self, path: Path, data: Any, lines: dict[Path_, int], text: str):
        self.path = path
        self.data = data
        self.lines = lines
        self.text = text

    def line_of(self, location: Path_) -> int | None:
        """Line of the deepest existing prefix of a field path."""
        location = tuple(location)
        while location:
            if location in self.lines:
                return self.lines[location]
            location = location[:-1]
        return None

    def problem(self, location: Path_, message: str) -> Problem:
        field = format_location(location)
        return Problem(str(self.path), field, message, self.line_of(location))


def format_location(location: Path_) -> str:
    """('inputs', 'deltae', 0, 'start') -> 'inputs.deltae[0].start' (the --set syntax)."""
    text = ""
    for part in location:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def read_document(path: str | Path) -> Document:
    """Read a .yaml/.yml or .toml file; raise InputFileError when it cannot be parsed."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputFileError([Problem(str(path), "", "file not found")]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError([Problem(str(path), "", f"cannot be read ({exc})")]) from None
    suffix = path.suffix.lower()
    if suffix == ".toml":
        return _parse_toml(path, text)
    if suffix in (".yaml", ".yml"):
        return _parse_yaml(path, text)
    raise InputFileError(
        [Problem(str(path), "", f"unknown file type '{suffix}' (allowed: .yaml, .yml, .toml)")]
    )


def _parse_toml(path: Path, text: str) -> Document:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError([Problem(str(path), "", f"invalid TOML: {exc}")]) from None
    return Document(path, data, {}, text)


class _Loader(yaml.SafeLoader):
    """Safe YAML with YAML 1.2 numbers: `1e-3` is a float (YAML 1.1 reads it as text)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _parse_yaml(path: Path, text: str) -> Document:
    try:
        root = yaml.compose(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        reason = getattr(exc, "problem", None) or str(exc)
        raise InputFileError([Problem(str(path), "", f"invalid YAML: {reason}", line)]) from None
    lines: dict[Path_, int] = {}
    problems: list[Problem] = []
    constructor = _Loader("")
    try:
        data = _construct(root, (), lines, problems, path, constructor) if root else {}
    except yaml.YAMLError as exc:  # e.g. an invalid timestamp or a bad tag
        raise InputFileError([Problem(str(path), "", f"invalid YAML: {exc}")]) from None
    finally:
        constructor.dispose()
    if problems:
        raise InputFileError(problems)
    return Document(path, data, lines, text)


def _construct(node, location: Path_, lines, problems, path, constructor) -> Any:
    """Build Python data from a YAML node tree, recording the line of every field."""
    lines[location] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        result = {}
        for key_node, value_node in node.value:
            key = constructor.construct_object(key_node, deep=True)
            if key in result:
                problems.append(
                    Problem(
                        str(path),
                        format_location((*location, key)),
                        "duplicate key",
                        key_node.start_mark.line + 1,
                    )
                )
                continue
            result[key] = _construct(
                value_node, (*location, key), lines, problems, path, constructor
            )
            lines[(*location, key)] = key_node.start_mark.line + 1
        return result
    if isinstance(node, yaml.SequenceNode):
        return [
            _construct(item, (*location, i), lines, problems, path, constructor)
            for i, item in enumerate(node.value)
        ]
    return constructor.construct_object(node, deep=True)


def problems_from_pydantic(
    document: Document, error, tags: frozenset = frozenset()
) -> list[Problem]:
    """One Problem per pydantic error, with the field path and the line.

    tags: names of discriminated-union members that pydantic inserts after a list index in
    error locations (e.g. the input piece types), left out of the field path.
    """
    problems = []
    for item in error.errors(include_url=False):
        loc = item["loc"]
        location = tuple(
            part
            for k, part in enumerate(loc)
            if not _is_internal(part)
            and not (part in tags and k > 0 and isinstance(loc[k - 1], int))
        )
        error = (item.get("ctx") or {}).get("error")
        if isinstance(error, FieldProblems):  # several problems, each at its own field
            problems += [document.problem((*location, *at), text) for at, text in error.problems]
        else:
            problems.append(document.problem(location, _message(item)))
    return problems


def _is_internal(part) -> bool:
    # pydantic adds the name of a union member or a function validator to error locations
    return isinstance(part, str) and (part.startswith("function-") or "[" in part)


def _message(item: dict) -> str:
    kind = item["type"]
    if kind == "extra_forbidden":
        return "unknown field (check the spelling; see the file format reference)"
    if kind == "missing":
        return "required field is missing"
    message = item["msg"]
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    if kind in ("float_parsing", "float_type", "int_parsing", "int_type"):
        message = f"{message}, got {item.get('input')!r}"
    return message
