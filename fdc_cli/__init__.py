"""fdc: flight dynamics and control toolkit built around the nonlinear DHC-2 Beaver model.

from fdc_cli import load_aircraft
ac = load_aircraft("beaver")            # or a path to an aircraft data file
xdot = ac.derivatives(x, u, wind=None)  # x (12,) or (N, 12); u (6,) or (N, 6)
out = ac.outputs(x, u)                  # name -> value or (N,) array
point = trim(ac, speed=45, altitude=609.6)   # a TrimResult, as `fdc trim`
lin = linearize(point, ac)              # a LinearModel, as `fdc linearize`
res = simulate("scenarios/oloop1-elevator-block.yaml")   # Results, as `fdc sim`
res = read_results("run.h5")            # Results of a results file
sim = Simulation("scenarios/oloop1-elevator-block.yaml")   # stepped: sim.step(), sim.run(until=…)
envs = FlightVectorEnv(scenario, num_envs=256, task="attitude")   # gymnasium (the gym extra)

docs/python-api.md describes these with examples.
"""

from __future__ import annotations

import os

from .version import __version__

__all__ = [
    "FlightEnv",
    "FlightVectorEnv",
    "Simulation",
    "__version__",
    "linearize",
    "load_aircraft",
    "read_results",
    "simulate",
    "trim",
]


def __getattr__(name: str):
    """Simulation and the gymnasium environments, imported on first use (the command line
    never needs them; the environments need the `gym` extra)."""
    if name == "Simulation":
        from .stepping import Simulation

        return Simulation
    if name in ("FlightEnv", "FlightVectorEnv"):
        try:
            from .stepping import environment
        except ModuleNotFoundError as error:
            if error.name != "gymnasium":
                raise
            raise ModuleNotFoundError(
                f"fdc_cli.{name} needs gymnasium: pip install 'fdc[gym]'", name="gymnasium"
            ) from None
        return getattr(environment, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def load_aircraft(name_or_path="beaver"):
    """Load an aircraft data file (YAML or TOML) or a bundled aircraft by name."""
    from .formats.aircraft_file import load_aircraft as _load

    return _load(name_or_path)


def _aircraft(aircraft):
    """An aircraft model as given, or loaded from a bundled name or a data file."""
    return load_aircraft(aircraft) if isinstance(aircraft, (str, os.PathLike)) else aircraft


def trim(aircraft="beaver", *, method="root", **condition):
    """Trim an aircraft (a model, a bundled name or a data file) as `fdc trim` does.

    condition: the fields of a scenario's `initial.trim` (speed [m/s], altitude [m],
    gamma_deg, climb_rate [m/s], flaps_deg, heading_deg, turn_rate_deg_s, rpm, pz [inHg], ...);
    returns an analysis.trim.TrimResult (x, u, state, inputs, converged, warnings).
    """
    from .analysis.trim import trim as solve
    from .analysis.trim_request import ALIASES, FIELDS, condition_from_user
    from .errors import UsageError

    unknown = [name for name in condition if name not in FIELDS and name not in ALIASES]
    if unknown:
        raise UsageError(f"unknown trim field(s) {unknown}; known: {', '.join(FIELDS)}")
    return solve(_aircraft(aircraft), condition_from_user(condition), method=method)


def linearize(point, aircraft=None, *, outputs=None):
    """Linearise an aircraft about a trim (a TrimResult) as `fdc linearize` does.

    aircraft: a model, a bundled name or a data file; default the aircraft the point was
    trimmed for (the Beaver for a point without one).
    Returns the full analysis.linearize.LinearModel (the aircraft's states: the Beaver's 12,
    the F-16's 13 with the engine's power level; its controls and the 6 wind inputs; outputs:
    `outputs` or the default: the states, Hdot and for the Beaver pb2V, qc_V, rb2V);
    `.longitudinal()`, `.lateral()`, `.to_control()` follow.
    """
    from .analysis.linearize import linearize as linearise
    from .errors import UsageError

    if aircraft is None:
        aircraft = getattr(point, "aircraft", None) or "beaver"
    model = _aircraft(aircraft)
    names = getattr(point, "state_names", model.state_names)
    if tuple(names) != model.state_names:
        raise UsageError(
            f"the trim point has the states {', '.join(names)}; {model.name} has "
            f"{', '.join(model.state_names)}: linearise it with the aircraft it was trimmed for"
        )
    return linearise(model, point.x, point.u, outputs=outputs)


def read_results(path):
    """The Results of a results file written by `fdc sim` (InputFileError when it is not one)."""
    from .formats.hdf5_results import read_results as read

    return read(path)


def simulate(scenario, *, base_dir=".", aircraft=None, progress=None, allow_large=False):
    """Simulate a scenario and return its Results (fdc_cli.simulation.results.Results).

    scenario: a Scenario, a mapping of scenario fields, or a scenario file (YAML/TOML);
    base_dir: the folder relative file names are relative to (for a file: its folder);
    aircraft: a model to fly instead of the scenario's aircraft file; allow_large: run even
    when the run's estimated memory or length exceeds the limits (see docs/cli.md).
    """
    from .simulation.engine import UnknownSignals
    from .simulation.engine import simulate as run
    from .stepping.loading import load

    loaded = load(scenario, base_dir, aircraft, stepped=False)
    try:
        return run(loaded.scenario, loaded.resources, scenario_text=loaded.text,
                   scenario_file=loaded.file, progress=progress,
                   allow_large=allow_large)  # fmt: skip
    except UnknownSignals as exc:  # a check's signal: with its line, for a file
        if loaded.source is None:
            raise
        raise loaded.source.problems(exc.problems) from None
