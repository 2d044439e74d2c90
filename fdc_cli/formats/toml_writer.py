"""A small TOML writer for fdc's own files (tables, numbers, strings, booleans, arrays).

Mappings whose values are all scalars and that sit below a table are written as inline tables
when `inline` says so (used for coefficient terms), otherwise as [dotted.table] sections.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Mapping

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key: str) -> str:
    return key if _BARE_KEY.match(key) else json.dumps(key)


def _value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} to TOML")


def dumps(data: Mapping, inline: Callable[[tuple, Mapping], bool] = lambda p, v: False) -> str:
    """Serialise a mapping as TOML text."""
    lines: list[str] = []

    def table(path: tuple, mapping: Mapping):
        scalars = [
            (k, v)
            for k, v in mapping.items()
            if not isinstance(v, Mapping) or inline((*path, k), v)
        ]
        tables = [
            (k, v)
            for k, v in mapping.items()
            if isinstance(v, Mapping) and not inline((*path, k), v)
        ]
        if path and (scalars or not tables):
            lines.append("")
            lines.append("[" + ".".join(_key(p) for p in path) + "]")
        lines.extend(f"{_key(k)} = {_value(v)}" for k, v in scalars)
        for k, v in tables:
            table((*path, k), v)

    table((), data)
    return "\n".join(lines).lstrip("\n") + "\n"
