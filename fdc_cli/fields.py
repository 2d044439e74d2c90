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

    @classmethod
    def __pydantic_init_subclass__(cls, **kwargs) -> None:
        super().__pydantic_init_subclass__(**kwargs)
        STRICT_MODELS.setdefault(cls.__name__, []).append(cls)


#: every Strict model by class name (the `title` of its validation errors): the fields a
#: misspelt name was meant to be are looked up here
STRICT_MODELS: dict[str, list[type[Strict]]] = {}


def field_names_at(title: str, location: tuple, models: tuple = ()) -> list[str]:
    """The field names allowed at `location` (a pydantic error location without its last
    part) of the Strict model named `title` (or of `models`), from its JSON Schema; [] when
    unknown."""
    nodes = []
    for model in models or STRICT_MODELS.get(title, []):
        try:
            schema = model.model_json_schema()
        except Exception:  # (a schema pydantic cannot write: no suggestion, no harm)
            continue
        found = [schema]
        for part in location:
            defs = schema.get("$defs", {})
            tag = part[1:-1] if isinstance(part, str) and part.startswith("[") else part
            found = _children(found, part, defs) or _tagged(found, tag, defs) or found
        nodes += found
    return sorted({name for node in nodes for name in node.get("properties", {})})


def _children(nodes: list[dict], part, defs: dict) -> list[dict]:
    """The schema nodes one location part below `nodes` (unions and references resolved)."""
    below = []
    for node in _expand(nodes, defs):
        if isinstance(part, int):
            below += [node["items"]] if isinstance(node.get("items"), dict) else []
        elif part in node.get("properties", {}):
            below.append(node["properties"][part])
        elif isinstance(node.get("additionalProperties"), dict):
            below.append(node["additionalProperties"])
    return list(_expand(below, defs))


def _tagged(nodes: list[dict], tag, defs: dict) -> list[dict]:
    """The members of a union whose `type` is `tag` (pydantic puts the tag of a discriminated
    union's member in the error location)."""
    members = []
    for node in _expand(nodes, defs):
        kind = node.get("properties", {}).get("type", {})
        if tag == kind.get("const") or tag in kind.get("enum", ()):
            members.append(node)
    return members


def _expand(nodes: list[dict], defs: dict):
    """Each node with its $ref followed and its anyOf/oneOf/allOf alternatives spread."""
    stack = list(nodes)
    while stack:
        node = stack.pop()
        ref = node.get("$ref", "")
        if ref.startswith("#/$defs/") and ref[8:] in defs:
            stack.append(defs[ref[8:]])
            continue
        alternatives = [*node.get("anyOf", []), *node.get("oneOf", []), *node.get("allOf", [])]
        stack += alternatives
        if not alternatives or "properties" in node:
            yield node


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
