"""Controller files: a scenario's `control:` section kept in a file of its own, so that one
design is flown in many scenarios and campaigns.

    control: {file: controllers/pitch-hold.yaml}                 # the whole section
    control: {file: pitch-hold.yaml, blocks: {pid: {kp: -2}}}    # with fields overridden

The file holds the section's fields (references, blocks, outputs, ...); fields the scenario
gives beside `file` are merged over it, mapping by mapping. Problems of fields that come from
the file are reported at the file's lines.
"""

from __future__ import annotations

import copy
from pathlib import Path

from ..errors import InputFileError, Problem
from .documents import Document, read_document


def merged(base: dict, over: dict) -> dict:
    """`over` merged into a copy of `base`, mapping by mapping (other values replace)."""
    result = copy.deepcopy(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(result.get(key), dict):
            result[key] = merged(result[key], value)
        else:
            result[key] = copy.deepcopy(value)
    return result


def include_controller(data: dict, base_dir: Path, where: str = "") -> Document | None:
    """Replace data['control'] = {file: F, ...} by F's fields with the others merged over
    them; return F's Document (None when there is no controller file). InputFileError when
    F cannot be read or is not a mapping."""
    section = data.get("control")
    if not isinstance(section, dict) or not isinstance(section.get("file"), str):
        return None
    path = Path(base_dir) / section["file"]
    if not path.is_file():
        raise InputFileError([Problem(where, "control.file", f"controller file not found: {path}")])
    document = read_document(path)
    if not isinstance(document.data, dict):
        raise InputFileError([document.problem((), "a controller file is a mapping of fields")])
    if "file" in document.data:
        raise InputFileError([document.problem(("file",), "a controller file names no other")])
    rest = {key: value for key, value in section.items() if key != "file"}
    data["control"] = merged(document.data, rest)
    return document


class WithController(Document):
    """A scenario document whose control section comes (partly) from a controller file:
    problems of fields the scenario does not give are located in the controller file."""

    def __init__(self, scenario: Document, controller: Document):
        super().__init__(scenario.path, scenario.data, scenario.lines, scenario.text)
        self.controller = controller

    def problem(self, location, message: str) -> Problem:
        location = tuple(location)
        if location[:1] == ("control",) and len(location) > 1:
            own = self.line_of(location)
            if own is None or own == self.lines.get(("control",)):
                found = self.controller.problem(location[1:], message)
                return Problem(found.file, "control." + found.field, message, found.line)
        return super().problem(location, message)
