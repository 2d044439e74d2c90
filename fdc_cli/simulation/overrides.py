"""Setting scenario fields by path: `inputs.deltae[0].amplitude_deg`, `time.duration`.

Used by `fdc sim --set PATH=VALUE` and by ensemble variations.
"""

from __future__ import annotations

import re
from typing import Any

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)")


def parse_path(path: str) -> list[str | int]:
    """'inputs.deltae[0].amplitude' -> ['inputs', 'deltae', 0, 'amplitude']."""
    parts: list[str | int] = []
    for segment in path.split("."):
        match = _PART.fullmatch(segment.strip())
        if not match:
            raise ValueError(f"cannot read field path {path!r} (write e.g. inputs.deltae[0].start)")
        parts.append(match.group(1))
        parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", match.group(2)))
    return parts


def set_path(data: dict, path: str, value: Any) -> None:
    """Set a field in nested dicts and lists, creating missing mappings on the way."""
    parts = parse_path(path)
    node: Any = data
    for here, part in enumerate(parts[:-1]):
        following = parts[here + 1]
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise ValueError(f"{path}: there is no item [{part}] here")
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise ValueError(f"{path}: {part!r} is not inside a mapping")
        if node.get(part) is None:
            if isinstance(following, int):
                raise ValueError(f"{path}: there is no list {part!r} to index")
            node[part] = {}
        node = node[part]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise ValueError(f"{path}: there is no item [{last}] here")
    elif not isinstance(node, dict):
        raise ValueError(f"{path}: {last!r} is not inside a mapping")
    node[last] = value
