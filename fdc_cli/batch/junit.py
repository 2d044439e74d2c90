"""JUnit XML reports of a batch or campaign: one test case per run and one per check.

CI systems (GitLab, Jenkins, GitHub Actions test reporters) display the file: a run that did
not finish is an error (invalid scenario, trim failure, crash) or a failure (stopped by a
model-validity guard); a check that failed is a failure whose message gives the measured value
and the limit.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

ERRORS = ("invalid", "trim-failed", "error", "crashed", "interrupted")
#: characters XML 1.0 cannot hold at all (control characters, lone surrogates, U+FFFE/F)
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def xml_text(text: str) -> str:
    """Text that XML 1.0 can hold: characters it cannot are written as \\xNN (ElementTree
    escapes <, & and quotes itself)."""
    return _NOT_XML.sub(lambda m: m.group().encode("unicode_escape").decode(), text)


def _clean(root: ET.Element) -> None:
    for element in root.iter():
        element.attrib.update({k: xml_text(v) for k, v in element.attrib.items()})
        if element.text:
            element.text = xml_text(element.text)


def _case(suite, classname: str, name: str, seconds: float) -> ET.Element:
    return ET.SubElement(suite, "testcase", classname=classname, name=name, time=f"{seconds:.3f}")


def junit_xml(records: list[dict], name: str = "fdc batch") -> ET.ElementTree:
    """The report as an ElementTree (see write_junit)."""
    root = ET.Element("testsuites", name=name)
    suite = ET.SubElement(root, "testsuite", name=name)
    tests = failures = errors = skipped = 0
    total = 0.0
    for record in records:
        classname = f"{name}.{record['id']}".replace(" ", "_")
        wall = float(record.get("wall_time") or 0.0)
        total += wall
        case = _case(suite, classname, "run", wall)
        tests += 1
        status = record["status"]
        message = record.get("message") or ""
        first = message.splitlines()[0] if message else status
        if status in ERRORS:
            errors += 1
            element = ET.SubElement(case, "error", message=f"{status}: {first}", type=status)
            element.text = message
        elif status == "stopped":
            failures += 1
            element = ET.SubElement(case, "failure", message=f"stopped: {first}", type=status)
            element.text = message
        props = ET.SubElement(case, "properties")
        for key in ("scenario", "file", "stop_reason", "seed", "member"):
            if record.get(key) not in (None, ""):
                ET.SubElement(props, "property", name=key, value=str(record[key]))
        for key, value in sorted((record.get("parameters") or {}).items()):
            ET.SubElement(props, "property", name=f"parameter {key}", value=str(value))
        for outcome in record.get("checks") or []:
            tests += 1
            check = _case(suite, classname, f"check: {outcome['name']}", 0.0)
            if outcome.get("error"):
                errors += 1
                ET.SubElement(check, "error", message=outcome["message"], type="check error")
            elif not outcome["passed"]:
                failures += 1
                element = ET.SubElement(
                    check, "failure", message=outcome["message"], type=outcome["type"]
                )
                element.text = (
                    f"measured: {outcome.get('value')}\nlimit: {outcome.get('limit')}\n"
                    f"{outcome['message']}"
                )
        if status == "skipped":
            skipped += 1
    for element in (root, suite):
        element.set("tests", str(tests))
        element.set("failures", str(failures))
        element.set("errors", str(errors))
        element.set("time", f"{total:.3f}")
    suite.set("skipped", str(skipped))
    _clean(root)
    ET.indent(root)
    return ET.ElementTree(root)


def write_junit(records: list[dict], path: str | Path, name: str = "fdc batch") -> None:
    """Write the JUnit XML report (atomically)."""
    from ..formats.files import write_text_atomic

    tree = junit_xml(records, name)
    text = ET.tostring(tree.getroot(), encoding="unicode", xml_declaration=False)
    write_text_atomic(path, '<?xml version="1.0" encoding="UTF-8"?>\n' + text + "\n")
