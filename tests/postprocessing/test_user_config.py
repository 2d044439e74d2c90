"""The user's config.toml: where it is found, what it sets, one message per problem."""

from __future__ import annotations

import numpy as np
import pytest

from fdc_cli.errors import InputFileError
from fdc_cli.postprocessing.user_config import UserConfig, config_path, load_config, parse_config


def test_settings_are_read_and_defaults_kept():
    config = parse_config('angles = "rad"\n[figures]\nformat = "svg"\ndpi = 200\nwidth_in = 9.5\n')
    assert (config.angles, config.figure_format, config.dpi, config.width_in) == (
        "rad", "svg", 200, 9.5)  # fmt: skip
    assert config.style is None and not config.degrees
    assert parse_config("") == UserConfig(path="config.toml")
    assert UserConfig().degrees  # fdc's default: degrees


def test_every_problem_is_one_message_with_its_line():
    text = 'angles = "grad"\ncolour = 1\n[figures]\ndpi = 0\nformat = "gif"\nsize = 3\n'
    with pytest.raises(InputFileError) as info:
        parse_config(text, "c.toml")
    messages = info.value.messages()
    assert messages == [
        "c.toml:1: angles: 'grad': expected one of 'deg', 'rad'",
        "c.toml:2: colour: unknown setting (allowed: angles, [figures])",
        "c.toml:4: figures.dpi: 0: expected a whole number from 20 to 1200",
        "c.toml:5: figures.format: 'gif': expected one of 'png', 'svg', 'pdf'",
        "c.toml:6: figures.size: unknown setting (allowed: format, dpi, width_in, style)",
    ]


def test_bad_toml_and_unknown_styles():
    with pytest.raises(InputFileError, match=r"c.toml:2: not valid TOML"):
        parse_config('angles = "deg"\nangles = \n', "c.toml")
    with pytest.raises(InputFileError, match=r"figures\.style: 'no-such-style'"):
        parse_config('[figures]\nstyle = "no-such-style"\n', "c.toml")
    assert parse_config('[figures]\nstyle = "ggplot"\n').style == "ggplot"


def test_where_the_file_is_found(tmp_path, monkeypatch):
    monkeypatch.delenv("FDC_CONFIG")
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    assert config_path() is None and load_config() == UserConfig()
    (tmp_path / "fdc").mkdir()
    (tmp_path / "fdc" / "config.toml").write_text('angles = "rad"\n')
    assert config_path() == tmp_path / "fdc" / "config.toml"
    assert load_config().angles == "rad"
    other = tmp_path / "other.toml"
    other.write_text("[figures]\ndpi = 300\n")
    monkeypatch.setenv("FDC_CONFIG", str(other))  # the override wins
    assert load_config().dpi == 300 and load_config().angles == "deg"
    monkeypatch.setenv("FDC_CONFIG", str(tmp_path / "missing.toml"))
    with pytest.raises(InputFileError, match=r"missing\.toml: no such file"):
        load_config()
    monkeypatch.setenv("FDC_CONFIG", "")  # empty: no file at all
    assert load_config() == UserConfig()


def test_the_cli_takes_its_defaults_from_the_file(fdc, tmp_path, monkeypatch):
    from fdc_cli.formats.hdf5_results import write_results

    from .synthetic import autopilot_results

    results = tmp_path / "ap.h5"
    write_results(autopilot_results(), results)
    config = tmp_path / "config.toml"
    config.write_text('angles = "rad"\n[figures]\nformat = "svg"\n')
    monkeypatch.setenv("FDC_CONFIG", str(config))
    monkeypatch.chdir(tmp_path)
    r = fdc("plot", results, "theta")
    assert r.code == 0 and r.out.strip() == "wrote ap.svg"
    assert "θ [rad]" in (tmp_path / "ap.svg").read_text()
    assert fdc("plot", results, "theta", "--deg", "-o", "d.svg").code == 0
    assert "θ [deg]" in (tmp_path / "d.svg").read_text()
    assert fdc("plot", results, "theta", "--deg", "--rad").code == 2
    table = fdc("results", results, "--stats", "--signals", "theta").out.splitlines()[1].split()
    assert table[:2] == ["states/theta", "rad"]  # the configured unit
    monkeypatch.setenv("FDC_CONFIG", "")
    table = fdc("results", results, "--stats", "--signals", "theta").out.splitlines()[1].split()
    assert table[:2] == ["states/theta", "deg"] and float(table[3]) == pytest.approx(
        np.degrees(0.12), rel=1e-3)  # fmt: skip
    table = fdc("results", results, "--stats", "--signals", "theta", "--rad").out.splitlines()
    assert table[1].split()[1] == "rad"
    monkeypatch.setenv("FDC_CONFIG", str(config))
    config.write_text("[figures]\ndpi = -1\n")
    bad = fdc("plot", results, "theta")
    assert bad.code == 2 and "config.toml:2: figures.dpi: -1" in bad.err
    assert "Traceback" not in bad.err
