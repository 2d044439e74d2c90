"""Canonical signal names of the Beaver model, with units and meaning.

The names are FDC's; scripts and results files depend on them, so they stay stable. The order
of OUTPUTS is the order in which the model kernel returns its additional outputs.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Signal:
    name: str
    units: str
    description: str


STATES = (
    Signal("V", "m/s", "true airspeed"),
    Signal("alpha", "rad", "angle of attack"),
    Signal("beta", "rad", "sideslip angle"),
    Signal("p", "rad/s", "roll rate (body axes)"),
    Signal("q", "rad/s", "pitch rate (body axes)"),
    Signal("r", "rad/s", "yaw rate (body axes)"),
    Signal("psi", "rad", "yaw angle (heading of the X body axis, 3-2-1 Euler angles)"),
    Signal("theta", "rad", "pitch angle"),
    Signal("phi", "rad", "roll angle"),
    Signal("xe", "m", "position north of the origin (Earth axes)"),
    Signal("ye", "m", "position east of the origin (Earth axes)"),
    Signal("H", "m", "altitude above the reference (positive up)"),
)

#: the control-surface deflections: variables of the coefficient terms, the first inputs
CONTROL_SURFACES = (
    Signal("deltae", "rad", "elevator deflection (positive trailing edge down)"),
    Signal("deltaa", "rad", "aileron deflection (positive gives a negative rolling moment)"),
    Signal("deltar", "rad", "rudder deflection (positive gives a negative yawing moment)"),
    Signal("deltaf", "rad", "flap deflection"),
)
#: the inputs of the piston engine and propeller model (model/propulsion.py)
PISTON_ENGINE_INPUTS = (
    Signal("n", "rpm", "engine speed"),
    Signal("pz", "inHg", "manifold pressure"),
)
#: the input and the state of the jet engine with a power lag (model/jet_engine.py)
JET_ENGINE_INPUTS = (Signal("throttle", "1", "throttle setting (0 idle, 1 maximum power)"),)
JET_ENGINE_STATES = (Signal("pow", "%", "engine power level (0 to 100 percent)"),)
#: the Beaver's inputs: its control surfaces, then its engine's
INPUTS = CONTROL_SURFACES + PISTON_ENGINE_INPUTS

WIND = (
    Signal("uw", "m/s", "wind velocity along the X body axis"),
    Signal("vw", "m/s", "wind velocity along the Y body axis"),
    Signal("ww", "m/s", "wind velocity along the Z body axis"),
    Signal("uwdot", "m/s^2", "time derivative of uw"),
    Signal("vwdot", "m/s^2", "time derivative of vw"),
    Signal("wwdot", "m/s^2", "time derivative of ww"),
)

_DERIVATIVE_UNITS = {"m/s": "m/s^2", "rad": "rad/s", "rad/s": "rad/s^2", "m": "m/s"}


def derivative_signal(signal: Signal) -> Signal:
    """The signal of a state's time derivative: `<name>dot`, its units per second."""
    units = _DERIVATIVE_UNITS.get(signal.units, f"{signal.units}/s")
    return Signal(f"{signal.name}dot", units, f"time derivative of {signal.name}")


DERIVATIVES = tuple(derivative_signal(s) for s in STATES)

OUTPUTS = (
    Signal("u", "m/s", "airspeed component along the X body axis"),
    Signal("v", "m/s", "airspeed component along the Y body axis"),
    Signal("w", "m/s", "airspeed component along the Z body axis"),
    Signal("udot", "m/s^2", "time derivative of u"),
    Signal("vdot", "m/s^2", "time derivative of v"),
    Signal("wdot", "m/s^2", "time derivative of w"),
    Signal("pb2V", "1", "dimensionless roll rate p b / 2V"),
    Signal("qc_V", "1", "dimensionless pitch rate q cbar / V (full chord)"),
    Signal("rb2V", "1", "dimensionless yaw rate r b / 2V"),
    Signal("gamma", "rad", "flight-path angle arcsin(Hdot / V)"),
    Signal("fpa", "g", "flight-path acceleration Vdot / g0"),
    Signal("chi", "rad", "ground-track azimuth atan2(yedot, xedot)"),
    Signal("Phi", "rad", "bank angle of the wing axis arcsin(sin(phi) cos(theta))"),
    Signal("dpt", "1", "dimensionless total-pressure increase across the propeller"),
    Signal("P", "kW", "engine power"),
    Signal("Ax", "g", "specific force along X (aerodynamic + propulsive), accelerometer at c.g."),
    Signal(
        "Ay",
        "g",
        "specific force along Y (aerodynamic + propulsive, without the CY_betadot "
        "term), accelerometer at c.g.",
    ),
    Signal("Az", "g", "specific force along Z (aerodynamic + propulsive), accelerometer at c.g."),
    Signal("axk", "g", "kinematic acceleration along X relative to the air (all forces) / g0"),
    Signal(
        "ayk",
        "g",
        "kinematic acceleration along Y relative to the air (all forces but the "
        "CY_betadot term) / g0",
    ),
    Signal("azk", "g", "kinematic acceleration along Z relative to the air (all forces) / g0"),
    Signal("CX", "1", "aerodynamic force coefficient along X"),
    Signal("CY", "1", "aerodynamic force coefficient along Y (without the CY_betadot term)"),
    Signal("CZ", "1", "aerodynamic force coefficient along Z"),
    Signal("Cl", "1", "aerodynamic rolling-moment coefficient"),
    Signal("Cm", "1", "aerodynamic pitching-moment coefficient"),
    Signal("Cn", "1", "aerodynamic yawing-moment coefficient"),
    Signal("CXp", "1", "propulsive force coefficient along X"),
    Signal("CYp", "1", "propulsive force coefficient along Y"),
    Signal("CZp", "1", "propulsive force coefficient along Z"),
    Signal("Clp", "1", "propulsive rolling-moment coefficient"),
    Signal("Cmp", "1", "propulsive pitching-moment coefficient"),
    Signal("Cnp", "1", "propulsive yawing-moment coefficient"),
    Signal("Xa", "N", "aerodynamic force along X"),
    Signal("Ya", "N", "aerodynamic force along Y (without the CY_betadot term)"),
    Signal("Za", "N", "aerodynamic force along Z"),
    Signal("La", "N m", "aerodynamic rolling moment"),
    Signal("Ma", "N m", "aerodynamic pitching moment"),
    Signal("Na", "N m", "aerodynamic yawing moment"),
    Signal("Xp", "N", "propulsive force along X"),
    Signal("Yp", "N", "propulsive force along Y"),
    Signal("Zp", "N", "propulsive force along Z"),
    Signal("Lp", "N m", "propulsive rolling moment"),
    Signal("Mp", "N m", "propulsive pitching moment"),
    Signal("Np", "N m", "propulsive yawing moment"),
    Signal("Xgr", "N", "gravity force along X"),
    Signal("Ygr", "N", "gravity force along Y"),
    Signal("Zgr", "N", "gravity force along Z"),
    Signal("Xw", "N", "wind correction force along X (non-steady atmosphere)"),
    Signal("Yw", "N", "wind correction force along Y (non-steady atmosphere)"),
    Signal("Zw", "N", "wind correction force along Z (non-steady atmosphere)"),
    Signal("Hdot", "m/s", "rate of climb (ground-referenced)"),
    Signal("rho", "kg/m^3", "air density"),
    Signal("ps", "Pa", "static pressure"),
    Signal("T", "K", "air temperature"),
    Signal("mu", "kg/(m s)", "dynamic viscosity of air"),
    Signal("g", "m/s^2", "gravitational acceleration"),
    Signal("a", "m/s", "speed of sound"),
    Signal("M", "1", "Mach number"),
    Signal("qdyn", "Pa", "dynamic pressure rho V^2 / 2"),
    Signal("qc", "Pa", "impact pressure"),
    Signal("Ve", "m/s", "equivalent airspeed"),
    Signal("Vc", "m/s", "calibrated airspeed"),
    Signal("Tt", "K", "total temperature"),
    Signal("Re", "1/m", "Reynolds number per metre"),
    Signal("Rc", "1", "Reynolds number based on the mean aerodynamic chord"),
)

STATE_NAMES = tuple(s.name for s in STATES)
#: every state and input name of an aircraft of any propulsion model (what a scenario may
#: give before its aircraft is known; the aircraft's own are checked when it is)
ANY_STATE_NAMES = (*STATE_NAMES, *(s.name for s in JET_ENGINE_STATES))
ANY_INPUT_NAMES = (*(s.name for s in INPUTS), *(s.name for s in JET_ENGINE_INPUTS))
INPUT_NAMES = tuple(s.name for s in INPUTS)
WIND_NAMES = tuple(s.name for s in WIND)
DERIVATIVE_NAMES = tuple(s.name for s in DERIVATIVES)
OUTPUT_NAMES = tuple(s.name for s in OUTPUTS)

GROUPS = {
    "states": STATES,
    "inputs": INPUTS,
    "wind": WIND,
    "derivatives": DERIVATIVES,
    "outputs": OUTPUTS,
}

BY_NAME = {s.name: s for group in GROUPS.values() for s in group}


def markdown_table() -> str:
    """The signal reference of docs/signals.md, generated from this module."""
    lines = ["# Signals of the aircraft model", ""]
    lines.append(
        "Generated by `fdc signals --markdown` from `fdc_cli/model/signals.py`; "
        "do not edit by hand."
    )
    for group, signals in GROUPS.items():
        lines += ["", f"## {group}", "", "| name | units | meaning |", "|---|---|---|"]
        lines += [f"| `{s.name}` | {s.units} | {s.description} |" for s in signals]
    return "\n".join(lines) + "\n"
