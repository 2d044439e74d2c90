"""Human-readable text reports printed by the CLI."""

from __future__ import annotations

import textwrap


def _equation(name: str, terms) -> str:
    parts = []
    for term in terms:
        factors = [v if p == 1 else f"{v}^{p}" for v, p in term.powers.items()]
        if term.table is not None:  # a gridded table: its name and the variables it reads
            factors.insert(0, f"{term.name}({','.join(_table_axes(term.table))})")
        product = "·".join(factors)
        value = f"{abs(term.value):.6g}"
        body = f"{value}·{product}" if product else value
        if term.table is not None and abs(term.value) == 1.0:
            body = product
        parts.append(("− " if term.value < 0 else "+ ") + body)
    text = " ".join(parts) if parts else "0"
    if text.startswith("+ "):
        text = text[2:]
    elif text.startswith("− "):
        text = "−" + text[2:]
    return textwrap.fill(f"{name:4s}= {text}", width=96, subsequent_indent=" " * 6)


def aircraft_summary(spec, model, path: str) -> str:
    """Summary of an aircraft data file and the model built from it."""
    g, m = spec.geometry, spec.mass_properties
    lines = [
        f"{spec.name}  ({path})",
        *textwrap.wrap(spec.description, 96),
        "",
        "Source:  " + spec.provenance.source,
    ]
    if spec.provenance.licence:
        lines.append("Licence: " + spec.provenance.licence)
    lines += [
        "",
        f"Geometry          chord cbar = {g.chord:.4f} m   span b = {g.span:.3f} m   "
        f"wing area S = {g.wing_area:.3f} m²",
        f"Mass              m = {m.mass:.3f} kg",
        f"Inertia [kg m²]   Ix = {m.Ix:.2f}  Iy = {m.Iy:.2f}  Iz = {m.Iz:.2f}  "
        f"Jxy = {m.Jxy:.2f}  Jxz = {m.Jxz:.2f}  "
        f"Jyz = {m.Jyz:.2f}",
        "",
        "Aerodynamic coefficients (variables in rad; pb2V = pb/2V, qc_V = q·cbar/V, rb2V = rb/2V):",
    ]  # fmt: skip
    for coefficient in ("CX", "CY", "CZ", "Cl", "Cm", "Cn"):
        lines.append("  " + _equation(coefficient, model.coefficient_terms(coefficient)))
    lines += _engine_lines(spec, model)
    env = spec.envelope
    lines += [
        "",
        f"Valid airspeed    {env.airspeed_valid[0]:g}–{env.airspeed_valid[1]:g} m/s TAS "
        f"(simulations stop outside {env.airspeed_guard[0]:g}–{env.airspeed_guard[1]:g} m/s, "
        f"α outside {env.alpha_guard_deg[0]:g}…{env.alpha_guard_deg[1]:g}°, H above "
        f"{env.altitude_max:g} m)",
        "Control limits    "
        + "   ".join(
            f"{name} {low:g}…{high:g} {unit}" for name, (low, high), unit in _limits(spec.limits)
        ),
    ]
    return "\n".join(lines)


def _engine_lines(spec, model) -> list[str]:
    e = spec.propulsion.engine
    if e.type == "jet-power-lag":
        t = e.thrust
        return [
            "",
            f"Engine ({e.type}):  commanded power {e.gain_low_percent:g}·throttle % up to "
            f"throttle {e.throttle_break:g}, then {e.gain_high_percent:g}·throttle "
            f"{_signed(e.offset_high_percent)} %; first-order lag of the power level pow",
            f"               thrust tables (idle, military, maximum) on {len(t.mach)} Mach "
            f"numbers × {len(t.points()[0])} altitudes; angular momentum "
            f"{e.angular_momentum:g} kg m²/s; atmosphere {spec.atmosphere}",
        ]
    lines = [
        "",
        f"Engine ({e.type}):  P = {e.power_unit_kW:g}·[{e.c0:g} {_signed(e.c1)}"
        f"·(pz {_signed(e.pz_offset_inHg)})·(n {_signed(e.n_offset_rpm)}) "
        f"+ ({e.c2:g} {_signed(e.c3)}·n)·(1 − ρ/{e.rho_ref:g})] kW",
        f"               dpt = {e.d0:g} + {e.d1:g}·P/(½ρV³)",
        "Propulsive coefficients:",
    ]  # fmt: skip
    for coefficient in ("CXp", "CYp", "CZp", "Clp", "Cmp", "Cnp"):
        lines.append("  " + _equation(coefficient, model.coefficient_terms(coefficient)))
    return lines


def _table_axes(table) -> list[str]:
    from ..model.aerodynamics import VARIABLE_NAMES

    return [VARIABLE_NAMES[variable] for variable, _ in table.axes]


def _limits(limits):
    for field in type(limits).model_fields:
        if getattr(limits, field) is None:
            continue
        signal, _, unit = field.rpartition("_") if "_" in field else (field, "", "")
        yield signal, getattr(limits, field), "°" if unit == "deg" else unit


def _signed(value: float) -> str:
    return f"+ {value:g}" if value >= 0 else f"− {-value:g}"
