"""Which signals share an axes in a time-history figure: a reference over its response
(autopilot/theta_ref over θ), the control-surface deflections of one kind together where they
share units (δe δa δr δf; the autopilot's increments; a control law's), each command dashed
over its actual deflection in the surface's colour, everything else on an axes of its own
(n in rpm and pz in inHg among them)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from .mode_bands import is_timeline_signal
from .selection import SYMBOLS

TIMELINE = "#modes"  # the slot of the mode bands among the axes of a figure
CONTROLLER_GROUPS = ("autopilot", "control")
#: the colour of each control surface, on every figure
SURFACE_COLORS = {"e": "C0", "a": "C1", "r": "C2", "f": "C3"}
SURFACE_INPUTS = {f"delta{s}": s for s in SURFACE_COLORS}
INPUTS = (*SURFACE_INPUTS, "n", "pz", "throttle")  # what a control law commands
#: line style of each role: the actual deflection solid, what was asked for dashed, the
#: actuator's input (delayed and limited command) dotted
STYLES = {"actual": "-", "command": "--", "actuator input": ":"}
#: the y-axis label of each family of deflections sharing an axes
FAMILY_LABELS = {"inputs": "deflections", "autopilot": "autopilot Δδ", "control": "control Δ"}


@dataclass(frozen=True)
class Trace:
    """One line of an axes: a signal, its colour (None: the run's), style and legend text."""

    name: str
    label: str
    color: str | None = None
    style: str = "-"


@dataclass(frozen=True)
class Panel:
    """The lines one axes shows; `title` names a shared axes (else the first signal's)."""

    traces: tuple[Trace, ...]
    title: str = ""

    @property
    def name(self) -> str:
        return self.traces[0].name


def reference_target(name: str, names: Sequence[str]) -> str | None:
    """The response a reference is drawn over: 'autopilot/theta_ref' -> 'states/theta' (and
    'control/H_ref' -> 'states/H') when that response is among `names`, else None."""
    group, _, bare = name.rpartition("/")
    if group.split("/")[0] not in CONTROLLER_GROUPS or not bare.endswith("_ref"):
        return None
    for other in names:
        other_group, _, other_bare = other.rpartition("/")
        if other_bare == bare[:-4] and other_group.split("/")[0] not in CONTROLLER_GROUPS:
            return other
    return None


def deflection_role(name: str) -> tuple[str, str, str] | None:
    """(family, input, role) of a signal that is a deflection or its command: 'inputs/deltae'
    -> ('inputs', 'deltae', 'actual'), 'autopilot/cmd_e' -> ('autopilot', 'deltae',
    'command'), 'control/deltar_applied' -> ('control', 'deltar', 'actual'); else None."""
    group, _, bare = name.rpartition("/")
    if group == "inputs" and bare in SURFACE_INPUTS:
        return "inputs", bare, "actual"
    if group == "autopilot":
        for prefix, suffix, role in (("ddelta", "_ap", "actual"), ("cmd_", "", "command"),
                                     ("act_in_", "", "actuator input")):  # fmt: skip
            surface = bare.removeprefix(prefix).removesuffix(suffix)
            if bare.startswith(prefix) and bare.endswith(suffix) and surface in SURFACE_COLORS:
                return "autopilot", f"delta{surface}", role
    if group == "control":
        for suffix, role in (("_applied", "actual"), ("_command", "command")):
            if bare.endswith(suffix) and bare.removesuffix(suffix) in INPUTS:
                return "control", bare.removesuffix(suffix), role
    return None


def _trace(name: str, family: str, signal: str, role: str) -> Trace:
    symbol = SYMBOLS.get(signal, signal)
    symbol = f"Δ{symbol}" if family != "inputs" else symbol
    label = symbol if role == "actual" else f"{symbol} {role}"
    return Trace(name, label, SURFACE_COLORS.get(SURFACE_INPUTS.get(signal, "")), STYLES[role])


def _reference_label(name: str) -> str:
    bare = name.rpartition("/")[2][:-4]
    return f"{SYMBOLS.get(bare, bare)} reference"


def axes_plan(
    names: Sequence[str], units_of: Callable[[str], str], compare: bool = False
) -> list[Panel | str]:
    """What each axes shows: TIMELINE (the autopilot's mode, phase and capture signals as one
    band axes, first) or a Panel. A reference shares the axes of its response; deflections
    of a family share one axes per unit (comparing runs: one per surface, coloured by run),
    commands in the surface's colour over the deflection; other signals have their own."""
    rest = [n for n in names if not is_timeline_signal(n)]
    overlays: dict[str, list[str]] = {}
    for name in rest:
        target = reference_target(name, rest)
        if target is not None:
            overlays.setdefault(target, []).append(name)
    paired = {r for refs in overlays.values() for r in refs}
    slots: list[Panel | str] = [TIMELINE] if len(rest) < len(names) else []
    shared: dict[tuple, list[Trace]] = {}
    for name in rest:
        if name in paired:
            continue
        role = deflection_role(name)
        surface = role is not None and role[1] in SURFACE_INPUTS
        if not surface:  # n, pz and every other signal: an axes of its own
            # a control law's command to n or pz shares the axes of what it applied
            key = ("control", role[1]) if role is not None else None
            if key is None or key not in shared:
                traces = [_trace(name, *role) if role else Trace(name, "")]
                traces += [Trace(r, _reference_label(r), "k", "--") for r in overlays.get(name, [])]
                if key is not None:
                    shared[key] = traces
                slots.append(key or Panel(tuple(traces)))
            else:
                shared[key].append(_trace(name, *role))
            continue
        family, signal, kind = role
        key = (family, signal if compare else units_of(name))
        if key not in shared:
            shared[key] = []
            slots.append(key)
        shared[key].append(_trace(name, family, signal, kind))
    return [_panel(slot, shared) if isinstance(slot, tuple) else slot for slot in slots]


def _panel(key: tuple, shared: dict[tuple, list[Trace]]) -> Panel:
    """The panel of a shared key: each surface's lines together, the deflection first (drawn
    under its command)."""
    traces = shared[key]
    signals = [deflection_role(t.name)[1] for t in traces]
    order = list(dict.fromkeys(signals))
    styles = list(STYLES.values())
    ranked = sorted(
        zip(signals, traces), key=lambda p: (order.index(p[0]), styles.index(p[1].style))
    )
    traces = tuple(t for _, t in ranked)
    if len(traces) == 1:
        return Panel(traces)
    if len(order) == 1:  # one signal and its command
        symbol = SYMBOLS.get(order[0], order[0])
        return Panel(traces, symbol if key[0] == "inputs" else f"Δ{symbol}")
    return Panel(traces, FAMILY_LABELS[key[0]])
