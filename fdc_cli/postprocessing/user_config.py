"""The user's defaults for figures and printed tables: `config.toml` in fdc's configuration
folder ($XDG_CONFIG_HOME/fdc, else ~/.config/fdc), or the file $FDC_CONFIG names.

    angles = "deg"            # figures and printed tables: "deg" (default) or "rad"
    [figures]
    format = "png"            # default image of `fdc plot`: png, svg or pdf
    dpi = 120                 # PNG resolution [dots per inch]
    width_in = 10.0           # figure width [in] (heights follow the number of axes)
    style = "ggplot"          # a matplotlib style name or a .mplstyle file

Every setting is optional; a file with an unknown setting or a wrong value is refused with one
`file:line: setting: what is allowed` message per problem (exit 2). Data files stay SI.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputFileError, Problem

ENVIRONMENT = "FDC_CONFIG"
ANGLES = ("deg", "rad")
FIGURE_FORMATS = ("png", "svg", "pdf")


@dataclass(frozen=True)
class UserConfig:
    """The defaults in effect (those of the file, else fdc's)."""

    angles: str = "deg"
    figure_format: str = "png"
    dpi: int = 120
    width_in: float | None = None
    style: str | None = None
    path: str | None = None  # the file read, None when there is none

    @property
    def degrees(self) -> bool:
        return self.angles == "deg"


def config_path() -> Path | None:
    """The configuration file in effect: $FDC_CONFIG (empty: none), else config.toml in
    $XDG_CONFIG_HOME/fdc or ~/.config/fdc when it exists."""
    named = os.environ.get(ENVIRONMENT)
    if named is not None:
        return Path(named).expanduser() if named.strip() else None
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    path = Path(base) / "fdc" / "config.toml"
    return path if path.is_file() else None


def _line_of(text: str, section: str, key: str) -> int | None:
    """The line of `key = …` in [section] ('' for the top level), for messages."""
    current = ""
    for number, line in enumerate(text.splitlines(), start=1):
        header = re.match(r"\s*\[\s*([^\]]+?)\s*\]", line)
        if header:
            current = header.group(1)
        elif current == section and re.match(rf"\s*{re.escape(key)}\s*=", line):
            return number
    return None


def _check(section: str, key: str, value, problems, where) -> object:
    """The value of one setting, or None after recording a problem."""
    name = f"{section}.{key}" if section else key
    allowed = {
        ("", "angles"): f"one of {', '.join(map(repr, ANGLES))}",
        ("figures", "format"): f"one of {', '.join(map(repr, FIGURE_FORMATS))}",
        ("figures", "dpi"): "a whole number from 20 to 1200",
        ("figures", "width_in"): "a width in inches from 2 to 40",
        ("figures", "style"): "a matplotlib style name or a .mplstyle file",
    }[(section, key)]
    ok = False
    if key in ("angles", "format"):
        ok = value in (ANGLES if key == "angles" else FIGURE_FORMATS)
    elif key == "dpi":
        ok = isinstance(value, int) and not isinstance(value, bool) and 20 <= value <= 1200
    elif key == "width_in":
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and 2 <= value <= 40
    elif key == "style":
        ok = isinstance(value, str) and _style_exists(value, where)
    if not ok:
        problems.append(Problem(where[0], name, f"{value!r}: expected {allowed}",
                                _line_of(where[1], section, key)))  # fmt: skip
        return None
    return value


def _style_exists(name: str, where) -> bool:
    if name.endswith(".mplstyle"):
        return (Path(where[0]).parent / Path(name).expanduser()).is_file()
    import matplotlib.style

    return name in matplotlib.style.available or name == "default"


SETTINGS = {"": ("angles",), "figures": ("format", "dpi", "width_in", "style")}


def parse_config(text: str, path: str = "config.toml") -> UserConfig:
    """The UserConfig of a configuration file's text (InputFileError: every problem)."""
    import sys

    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line = re.search(r"line (\d+)", str(exc))
        raise InputFileError([Problem(path, "", f"not valid TOML: {exc}",
                                      int(line.group(1)) if line else None)]) from None  # fmt: skip
    problems: list[Problem] = []
    values: dict[str, object] = {}
    for key, value in data.items():
        if key in SETTINGS and key != "" and isinstance(value, dict):
            for inner, item in value.items():
                if inner not in SETTINGS[key]:
                    problems.append(Problem(path, f"{key}.{inner}", "unknown setting (allowed: "
                                            f"{', '.join(SETTINGS[key])})",
                                            _line_of(text, key, inner)))  # fmt: skip
                else:
                    values[f"{key}.{inner}"] = _check(key, inner, item, problems, (path, text))
        elif key in SETTINGS[""]:
            values[key] = _check("", key, value, problems, (path, text))
        else:
            allowed = ", ".join([*SETTINGS[""], "[figures]"])
            problems.append(Problem(path, key, f"unknown setting (allowed: {allowed})",
                                    _line_of(text, "", key)))  # fmt: skip
    if problems:
        raise InputFileError(problems)
    style = values.get("figures.style")
    if isinstance(style, str) and style.endswith(".mplstyle"):
        style = str(Path(path).parent / Path(style).expanduser())
    return UserConfig(
        angles=str(values.get("angles") or "deg"),
        figure_format=str(values.get("figures.format") or "png"),
        dpi=int(values.get("figures.dpi") or 120),
        width_in=float(values["figures.width_in"]) if values.get("figures.width_in") else None,
        style=style,
        path=path,
    )


def load_config(path: str | Path | None = None) -> UserConfig:
    """The defaults of the configuration file in effect (config_path), or fdc's own."""
    path = config_path() if path is None else Path(path)
    if path is None:
        return UserConfig()
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        if os.environ.get(ENVIRONMENT):
            problem = Problem(str(path), "", f"no such file (${ENVIRONMENT} names it)")
            raise InputFileError([problem]) from None
        return UserConfig()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError([Problem(str(path), "", f"cannot read: {exc}")]) from None
    return parse_config(text, str(path))
