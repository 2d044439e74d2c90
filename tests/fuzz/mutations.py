"""Mutations of input files for the fuzz tests: text edits and edits of the parsed structure.

`mutate(text, rng)` returns a mutated copy of a YAML text: a character, line or span edit, a
value replaced by a hostile token (aliases, deep nesting, odd numbers, dates, tags, control
characters), or an edit of the parsed data (a value replaced, a key dropped or added, a
value wrapped in a list) written back as YAML. `mutate_bytes` edits binary files.
"""

from __future__ import annotations

import random
import re

import yaml

from fdc_cli.errors import InputFileError
from fdc_cli.formats.documents import parse_yaml_text

#: values that have broken readers and validators before (and their neighbours)
TOKENS = (
    "", "~", "[]", "{}", "[a, b]", "{a: 1}", "-1", "0", "-0.0", "1e-300", "1e300", "1e9",
    "1e12", ".nan", ".inf", "-.inf", "true", "no", "'x'", "2010-13-45", "2010-01-01",
    "12:30:00", "0x10", "0o17", "999999999999999999999999", "&r [*r]", "*undefined",
    "!!binary aGVsbG8=", "!!python/object:os.system x", "!!set {a, b}", "\"\\x1b[31m<&>\"",
    "\"a\\tb\\u0000\"", "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
    "? [a, b]", "'x' : 1", "- [1, 2]", "|\n  text", "&x 1", "[1, 2, 3, 4, 5]",
    "{type: []}", "{type: step}", "[nan, inf]", "1_000", "+12", "1e-6", "1e6", "100000",
)  # fmt: skip
#: values given to fields by structure edits
VALUES = (None, [], {}, -1, 0, 1, -1e9, 1e-300, 1e300, 10**30, "x", "", True, [1, 2], {"a": 1},
          "2010-13-45", "\x1b[1m<&\">", [[[]]], 0.5, 1e6, 2**63)  # fmt: skip

_SCALAR = re.compile(r"(:\s+|-\s+)([^\s#\[\]{},][^#\n]*)")


def mutate(text: str, rng: random.Random) -> str:
    """One to three random mutations of a YAML text."""
    for _ in range(rng.choice((1, 1, 2, 3))):
        text = rng.choice(_TEXT_MUTATIONS)(text, rng)
    return text


def _replace_value(text: str, rng: random.Random) -> str:
    matches = list(_SCALAR.finditer(text))
    if not matches:
        return _insert_token(text, rng)
    match = rng.choice(matches)
    return text[: match.start(2)] + rng.choice(TOKENS) + text[match.end(2) :]


def _insert_token(text: str, rng: random.Random) -> str:
    at = rng.randrange(len(text) + 1)
    return text[:at] + rng.choice(TOKENS) + text[at:]


def _change_char(text: str, rng: random.Random) -> str:
    if not text:
        return rng.choice(TOKENS)
    at = rng.randrange(len(text))
    char = rng.choice(":-[]{}&*!?|>'\"#,. \n\t\x00\x1b0123456789eE")
    return text[:at] + char + text[at + 1 :]


def _delete_span(text: str, rng: random.Random) -> str:
    if not text:
        return text
    at = rng.randrange(len(text))
    return text[:at] + text[at + rng.randint(1, 40) :]


def _duplicate_line(text: str, rng: random.Random) -> str:
    lines = text.splitlines(keepends=True)
    if not lines:
        return text
    at = rng.randrange(len(lines))
    return "".join([*lines[: at + 1], lines[at], *lines[at + 1 :]])


def _edit_structure(text: str, rng: random.Random) -> str:
    try:  # bounded: plain yaml.safe_load would expand an earlier mutation's alias bomb
        data = parse_yaml_text(text)
    except InputFileError:
        return _replace_value(text, rng)
    places = list(_places(data))
    if not places:
        return _replace_value(text, rng)
    container, key = rng.choice(places)
    action = rng.randrange(4)
    if action == 0:
        container[key] = rng.choice(VALUES)
    elif action == 1 and isinstance(container, dict):
        del container[key]
    elif action == 2:
        container[key] = [container[key]]
    elif isinstance(container, dict):
        container[rng.choice(("extra", "typo_field", "type", "name", "file"))] = rng.choice(VALUES)
    else:
        container.insert(key, container[key])
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def _places(data, depth: int = 0):
    """(container, key) of every value in nested lists and mappings."""
    if depth > 20:
        return
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(
        data, list) else ()  # fmt: skip
    for key, value in list(items):
        yield data, key
        yield from _places(value, depth + 1)


def _alias_bomb(text: str, rng: random.Random) -> str:
    levels = rng.randint(4, 12)
    bomb = "b0: &b0 [x, x, x, x, x, x, x, x, x]\n"
    for k in range(1, levels):
        bomb += f"b{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 9) + "]\n"
    return bomb + text if rng.random() < 0.5 else text + "\n" + bomb


def _deep_nesting(text: str, rng: random.Random) -> str:
    depth = rng.choice((50, 150, 1000, 5000))
    return text + "\nnested: " + "[" * depth + "]" * depth + "\n"


_TEXT_MUTATIONS = (
    _replace_value, _replace_value, _replace_value, _insert_token, _change_char, _delete_span,
    _duplicate_line, _edit_structure, _edit_structure, _edit_structure, _edit_structure,
    _alias_bomb, _deep_nesting,
)  # fmt: skip


def mutate_bytes(data: bytes, rng: random.Random) -> bytes:
    """A binary file with a few bytes changed, a span zeroed, or cut short."""
    data = bytearray(data)
    action = rng.randrange(3)
    if action == 0:
        for _ in range(rng.randint(1, 16)):
            data[rng.randrange(len(data))] = rng.randrange(256)
    elif action == 1:
        at, size = rng.randrange(len(data)), rng.randint(1, 4096)
        data[at : at + size] = bytes(len(data[at : at + size]))
    else:
        del data[rng.randrange(len(data)) :]
    return bytes(data)
