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

from ..errors import InputFileError, Problem, format_location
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


#: input files larger than this are refused unread [bytes]
MAX_BYTES = 32 * 2**20


def read_document(path: str | Path) -> Document:
    """Read a .yaml/.yml or .toml file; raise InputFileError when it cannot be parsed."""
    path = Path(path)
    try:
        if path.exists() and not path.is_file():  # a folder, a device, a pipe
            raise InputFileError([Problem(str(path), "", "not a regular file")])
        if path.exists() and path.stat().st_size > MAX_BYTES:
            limit = f"{MAX_BYTES // 2**20} MiB"
            raise InputFileError(
                [Problem(str(path), "", f"larger than {limit}: not an input file")]
            )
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
    except RecursionError:
        raise InputFileError([Problem(str(path), "", f"invalid TOML: {_TOO_DEEP}")]) from None
    if _depth(data) > MAX_DEPTH:
        raise InputFileError([Problem(str(path), "", f"invalid TOML: {_TOO_DEEP}")])
    return Document(path, data, {}, text)


#: YAML (and TOML) documents nested deeper than this are refused (Python recursion limits)
MAX_DEPTH = 100
#: YAML aliases (`*name`) may repeat at most this many nodes in all (alias bombs)
MAX_ALIAS_NODES = 100_000
_TOO_DEEP = f"nested more than {MAX_DEPTH} levels deep"


def _depth(data: Any, limit: int = MAX_DEPTH + 1) -> int:
    """Nesting depth of lists and mappings (counted up to `limit`), without recursion."""
    deepest, stack = 0, [(data, 0)]
    while stack and deepest < limit:
        value, depth = stack.pop()
        deepest = max(deepest, depth)
        if isinstance(value, dict):
            stack.extend((v, depth + 1) for v in value.values())
        elif isinstance(value, list):
            stack.extend((v, depth + 1) for v in value)
    return deepest


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml's when installed
    """Safe YAML with YAML 1.2 numbers: `1e-3` is a float (YAML 1.1 reads it as text)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


class _DocumentError(Exception):
    """A problem that ends reading a YAML document (recursive alias, alias bomb)."""

    def __init__(self, message: str, line: int):
        super().__init__(message)
        self.line = line


def _check_depth(text: str) -> None:
    """Refuse nesting deeper than MAX_DEPTH before composing (the composer recurses)."""
    depth = 0
    for event in yaml.parse(text, Loader=_Loader):
        if isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_DEPTH:
                raise yaml.composer.ComposerError(None, None, _TOO_DEEP, event.start_mark)
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1


def _parse_yaml(path: Path, text: str) -> Document:
    try:
        _check_depth(text)
        root = yaml.compose(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else None
        reason = getattr(exc, "problem", None) or str(exc)
        if "nesting depth" in reason:  # libyaml's own limit (about 1000 levels)
            reason = _TOO_DEEP
        raise InputFileError([Problem(str(path), "", f"invalid YAML: {reason}", line)]) from None
    builder = _Builder(path)
    try:
        data = builder.build(root, ()) if root else {}
    except _DocumentError as exc:
        raise InputFileError([Problem(str(path), "", f"invalid YAML: {exc}", exc.line)]) from None
    finally:
        builder.constructor.dispose()
    if builder.problems:
        raise InputFileError(builder.problems)
    return Document(path, data, builder.lines, text)


def parse_yaml_text(text: str, name: str = "<text>") -> Any:
    """Plain data of a YAML text with the limits of file reading (depth, aliases, keys);
    raises InputFileError naming `name`."""
    return _parse_yaml(Path(name), text).data


class _Builder:
    """Builds Python data from a YAML node tree, recording the line of every field.

    Aliases are followed (a node reached again is counted against MAX_ALIAS_NODES), a node
    that contains itself is refused, keys must be plain values and a value that cannot be
    constructed (e.g. the date 2010-13-45) is a problem at its line.
    """

    def __init__(self, path: Path):
        self.path = path
        self.lines: dict[Path_, int] = {}
        self.problems: list[Problem] = []
        self.constructor = _Loader("")
        self.seen: set[int] = set()
        self.repeated = 0
        self.open: set[int] = set()  # the nodes being built (ancestors of the current one)

    def build(self, node, location: Path_) -> Any:
        line = node.start_mark.line + 1
        self.lines[location] = line
        if id(node) in self.open:
            raise _DocumentError("an alias refers to a node that contains it (recursive)", line)
        if id(node) in self.seen:
            self.repeated += 1
            if self.repeated > MAX_ALIAS_NODES:
                raise _DocumentError(
                    f"aliases expand to more than {MAX_ALIAS_NODES} nodes (an alias bomb?)", line
                )
        self.seen.add(id(node))
        if len(self.open) >= MAX_DEPTH:
            raise _DocumentError(_TOO_DEEP, line)
        if isinstance(node, yaml.ScalarNode):
            return self._scalar(node, location)
        self.open.add(id(node))
        try:
            if isinstance(node, yaml.MappingNode):
                return self._mapping(node, location)
            return [self.build(item, (*location, i)) for i, item in enumerate(node.value)]
        finally:
            self.open.discard(id(node))

    def _mapping(self, node, location: Path_) -> dict:
        result = {}
        for key_node, value_node in node.value:
            line = key_node.start_mark.line + 1
            if not isinstance(key_node, yaml.ScalarNode):
                message = "a key must be a plain name, not a list or mapping"
                self.problems.append(
                    Problem(str(self.path), format_location(location), message, line)
                )
                continue
            key = self._scalar(key_node, location)
            if key in result:
                field = format_location((*location, key))
                self.problems.append(Problem(str(self.path), field, "duplicate key", line))
                continue
            result[key] = self.build(value_node, (*location, key))
            self.lines[(*location, key)] = line
        return result

    def _scalar(self, node, location: Path_) -> Any:
        try:
            return self.constructor.construct_object(node, deep=True)
        except (yaml.YAMLError, ValueError, TypeError, OverflowError) as exc:
            reason = getattr(exc, "problem", None) or str(exc)
            shown = node.value if len(node.value) <= 40 else node.value[:40] + "…"
            self.problems.append(
                Problem(
                    str(self.path),
                    format_location(location),
                    f"invalid value {shown!r} ({reason})",
                    node.start_mark.line + 1,
                )
            )
            return None


def problems_from_pydantic(
    document: Document, error, tags: frozenset = frozenset(), fields: frozenset = frozenset()
) -> list[Problem]:
    """One Problem per pydantic error, with the field path and the line.

    tags: names of discriminated-union members that pydantic inserts after a list index (or
    after one of `fields`) in error locations (e.g. the input piece types), left out of the
    field path.
    """
    problems = []
    title = getattr(error, "title", "") or ""  # the model's class name
    for item in error.errors(include_url=False):
        loc = item["loc"]
        location = tuple(
            part
            for k, part in enumerate(loc)
            if not _is_internal(part)
            and not (
                part in tags and k > 0 and (isinstance(loc[k - 1], int) or loc[k - 1] in fields)
            )
        )
        cause = (item.get("ctx") or {}).get("error")
        if isinstance(cause, FieldProblems):  # several problems, each at its own field
            problems += [document.problem((*location, *at), text) for at, text in cause.problems]
        else:
            problems.append(document.problem(location, _message(item, title)))
    return problems


def unknown_field(title: str, loc: tuple, models: tuple = ()) -> str:
    """The message of an unknown field: the fields meant, when a name is close to it (the
    fields of the Strict model named `title`, or of `models`)."""
    import difflib

    from ..fields import field_names_at

    name = str(loc[-1]) if loc else ""
    meant = difflib.get_close_matches(name, field_names_at(title, tuple(loc[:-1]), models), n=3)
    if meant:
        return "unknown field; did you mean " + " or ".join(repr(m) for m in meant) + "?"
    return "unknown field (check the spelling; see the file format reference)"


def _is_internal(part) -> bool:
    # pydantic adds the name of a union member or a function validator to error locations
    return isinstance(part, str) and (part.startswith("function-") or "[" in part)


def _message(item: dict, title: str = "") -> str:
    kind = item["type"]
    if kind == "extra_forbidden":
        return unknown_field(title, item["loc"])
    if kind == "missing":
        return "required field is missing"
    message = item["msg"]
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    if kind in ("float_parsing", "float_type", "int_parsing", "int_type"):
        message = f"{message}, got {item.get('input')!r}"
    return message
