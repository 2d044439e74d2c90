"""Writing aircraft data files (YAML or TOML) from a validated AircraftFile."""

from __future__ import annotations

from .aircraft_file import AircraftFile


def _dump_data(spec: AircraftFile, term_type=dict) -> dict:
    """Plain data of an aircraft file; constant terms as bare numbers."""
    data = spec.model_dump(mode="python", exclude_none=True)  # optional sections left out
    for group in (data["aerodynamics"], data["propulsion"]["coefficients"]):
        for coefficient, terms in group.items():
            group[coefficient] = {
                name: t["value"] if t["times"] == "1" and "table" not in t else term_type(t)
                for name, t in terms.items()
            }
    return data


def _comment(header: str) -> str:
    return "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines())


def dump_aircraft_toml(spec: AircraftFile, header: str = "") -> str:
    """Serialise an aircraft file as TOML (one inline table per term)."""
    from . import toml_writer

    def is_term(path, value):
        return "times" in value

    return _comment(header) + toml_writer.dumps(_dump_data(spec), inline=is_term)


def dump_aircraft_yaml(spec: AircraftFile, header: str = "") -> str:
    """Serialise an aircraft file as YAML (block style, one flow-style term per line)."""
    import yaml

    class FlowDict(dict):
        pass

    class Dumper(yaml.SafeDumper):
        pass

    def flow(dumper, value):
        return dumper.represent_mapping("tag:yaml.org,2002:map", value, flow_style=True)

    Dumper.add_representer(FlowDict, flow)
    Dumper.add_representer(
        tuple, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True)
    )

    data = _dump_data(spec, FlowDict)
    text = yaml.dump(data, Dumper=Dumper, sort_keys=False, default_flow_style=False, width=100)
    return _comment(header) + text
