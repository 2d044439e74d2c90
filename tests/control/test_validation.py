"""Bad control sections are rejected before anything runs, each with a message naming the
field: through fdc_cli.simulate (an InputFileError: one message per problem, with the field
path) and through `fdc sim` (exit status 2, file:line: field: message)."""

from __future__ import annotations

import re

import pytest

from fdc_cli import simulate
from fdc_cli.errors import InputFileError, UsageError

from .harness import scenario

ONE = {"one": {"initial": 1.0}}


def control(blocks=None, references=ONE, **fields) -> dict:
    return {"references": references, "blocks": blocks or {}, **fields}


# fmt: off
CASES = {
    "unknown signal, with a suggestion": (
        control({"err": {"type": "sum", "inputs": ["one", "-thta"]}}),
        "blocks.err.inputs.1: unknown signal 'thta' (did you mean 'theta'",
    ),
    "unknown signal, no close name": (
        control({"k": {"type": "gain", "input": "zzzz", "gain": 1}}),
        "blocks.k.input: unknown signal 'zzzz' (see `fdc signals` for the aircraft's signal names)",
    ),
    "unknown signal in a condition": (
        control({"sw": {"type": "switch", "condition": {"signal": "alpah", "above": 0},
                        "when_true": "one", "when_false": "one"}}),
        "blocks.sw.condition.signal: unknown signal 'alpah' (did you mean 'alpha'",
    ),
    "unknown trim signal of a reference": (
        control(references={"ref": {"initial": "trim thetaa"}}),
        "references.ref.initial: unknown signal 'thetaa' (did you mean 'theta'",
    ),
    "a reference's initial value is neither a number nor 'trim NAME'": (
        control(references={"ref": {"initial": "theta"}}),
        "initial: a number or 'trim NAME' (e.g. 'trim theta'), got 'theta'",
    ),
    "algebraic loop between blocks": (
        control({"fwd": {"type": "sum", "inputs": ["one", "-back"]},
                 "back": {"type": "gain", "input": "fwd", "gain": 2}}),
        "blocks: algebraic loop: fwd -> back -> fwd (put a state in it)",
    ),
    "algebraic loop through a sampled rate limit": (
        control({"fwd": {"type": "sum", "inputs": ["one", "-rl"]},
                 "rl": {"type": "rate_limit", "input": "fwd", "rate": 1}},
                sample_rate_hz=50),
        "blocks: algebraic loop: fwd -> rl -> fwd",
    ),
    "algebraic loop through the aircraft": (
        control({"k": {"type": "gain", "input": "qdyn", "gain": 1e-5}},
                outputs={"deltae": "k"}),
        "outputs.deltae: algebraic loop through the aircraft: deltae <- k <- qdyn",
    ),
    "unstable transfer function": (
        control({"tf": {"type": "transfer_function", "input": "one", "num": [1],
                        "den": [1, -2]}}),
        "blocks.tf.den: unstable: poles at 2 (right half plane)",
    ),
    "unstable complex poles": (
        control({"tf": {"type": "transfer_function", "input": "one", "num": [1],
                        "den": [1, -1, 4]}}),
        "blocks.tf.den: unstable: poles at 0.5+1.936j, 0.5-1.936j",
    ),
    "improper transfer function": (
        control({"tf": {"type": "transfer_function", "input": "one", "num": [1, 0, 0],
                        "den": [1, 1]}}),
        "blocks.tf.num: improper: numerator degree 2 exceeds the denominator's 1",
    ),
    "zero denominator": (
        control({"tf": {"type": "transfer_function", "input": "one", "num": [1],
                        "den": [0, 0]}}),
        "blocks.tf.den: the denominator is zero",
    ),
    "unstable state space": (
        control({"ss": {"type": "state_space", "inputs": ["one"], "A": [[0, 1], [2, 0]],
                        "B": [[0], [1]], "C": [1, 0]}}),
        "blocks.ss.A: unstable: poles at 1.414",
    ),
    "misshapen state space": (
        control({"ss": {"type": "state_space", "inputs": ["one"], "A": [[-1, 0], [0, -2]],
                        "B": [[1, 0], [1]], "C": [1]}}),
        "blocks.ss.B: must be 2 × 1; blocks.ss.C: must be 2 values",
    ),
    "output to an unknown aircraft input": (
        control(outputs={"deltax": "one"}),
        "outputs.deltax: unknown input 'deltax' (did you mean",
    ),
    "output from an aircraft signal": (
        control(outputs={"deltae": "theta"}),
        "outputs.deltae: an aircraft signal: outputs name a block or a reference",
    ),
    "actuator for an input no output drives": (
        control(outputs={"deltae": "one"},
                actuators={"deltaa": {"type": "first_order", "time_constant": 0.1}}),
        "actuators.deltaa: no control output drives 'deltaa'",
    ),
    "first-order actuator without a time constant": (
        control(outputs={"deltae": "one"}, actuators={"deltae": {"rate_limit_deg_s": 20}}),
        "a first-order actuator needs time_constant",
    ),
    "kd without derivative_filter_hz": (
        control({"pid": {"type": "pid", "input": "one", "kp": 1, "kd": 0.5}}),
        "kd needs derivative_filter_hz: an unfiltered derivative is improper",
    ),
    "a block named like an aircraft signal": (
        control({"theta": {"type": "gain", "input": "one", "gain": 1}}),
        "blocks.theta: 'theta' is an aircraft signal; rename it",
    ),
    "a block and a reference of the same name": (
        control({"one": {"type": "gain", "input": "q", "gain": 1}}),
        "blocks.one: 'one' names a reference too",
    ),
    "a name that is no identifier": (
        control({"2nd": {"type": "gain", "input": "one", "gain": 1}}),
        "blocks.2nd: a name of letters, digits and _ (not first)",
    ),
    "unknown block type": (
        control({"k": {"type": "gian", "input": "one", "gain": 1}}),
        "'gain', 'sum', 'product'",
    ),
    "limits in the wrong order": (
        control({"sat": {"type": "saturation", "input": "one", "limits": [1, -1]}}),
        "the saturation's limits: the lower limit must be below the upper one",
    ),
    "limits and limits_deg": (
        control({"sat": {"type": "saturation", "input": "one", "limits": [-1, 1],
                         "limits_deg": [-5, 5]}}),
        "give at most one of limits, limits_deg for the saturation's limits",
    ),
    "integrator starting outside its limits": (
        control({"i": {"type": "integrator", "input": "one", "initial": 2, "limits": [-1, 1]}}),
        "initial 2 lies outside the limits [-1.0, 1.0]",
    ),
    "switch condition without a threshold": (
        control({"sw": {"type": "switch", "condition": {"signal": "one"}, "when_true": "one",
                        "when_false": "one"}}),
        "give one of above, below, above_deg, below_deg for the condition",
    ),
    "lookup breakpoints not increasing": (
        control({"lk": {"type": "lookup", "inputs": ["one"], "breakpoints": [[0, 2, 1]],
                        "values": [0, 1, 2]}}),
        "blocks.lk.breakpoints.0: at least two strictly increasing values",
    ),
    "lookup table of the wrong shape": (
        control({"lk": {"type": "lookup", "inputs": ["one", "one"],
                        "breakpoints": [[0, 1], [0, 1, 2]],
                        "values": [[0, 1], [2, 3]]}}),
        "blocks.lk.values: shape (2, 2) does not match the breakpoints (2, 3)",
    ),
    "gain schedule without a list per signal": (
        control({"gs": {"type": "gain_schedule", "input": "one", "schedule": ["V", "H"],
                        "breakpoints": [[40, 50]], "gains": [1, 2]}}),
        "blocks.gs.breakpoints: one list per signal (2)",
    ),
    "a reference with a table file": (
        control(references={"ref": {"pieces": [{"type": "table", "file": "x.csv"}]}}),
        "reference pieces take inline tables (time and value), not files",
    ),
}
# fmt: on


def section_text(error: InputFileError) -> str:
    """The problems as 'field: message' within the control section, joined by '; ' (the
    indices written .N, as the messages above write them)."""
    problems = error.problems
    fields = [re.sub(r"\[(\d+)\]", r".\1", p.field).removeprefix("control.") for p in problems]
    return "; ".join(f"{f}: {p.message}" for f, p in zip(fields, problems))


@pytest.mark.parametrize(("section", "message"), CASES.values(), ids=CASES.keys())
def test_bad_control_section_is_rejected_naming_the_field(section, message):
    with pytest.raises(InputFileError) as info:
        simulate(scenario(section))
    assert message in section_text(info.value)
    assert all(p.field.startswith("control") for p in info.value.problems)
    assert all(p.file == "<scenario mapping>" for p in info.value.problems)


# fmt: off
SCENARIO_CASES = {
    "sample rate no whole multiple of the step": (
        {"control": control(sample_rate_hz=30)},
        "control.sample_rate_hz: the sample time 1/30 Hz = 0.0333333 s must be a whole "
        "multiple of the step 0.01 s",
    ),
    "sample-hold period no whole multiple of the step": (
        {"control": control({"sh": {"type": "sample_hold", "input": "one", "period": 0.015}})},
        "control.blocks.sh.period: 0.015 s must be a whole multiple of the step 0.01 s",
    ),
    "noise sample time no whole multiple of the step": (
        {"control": control({"nz": {"type": "noise", "input": "one", "standard_deviation": 1,
                                    "sample_time": 0.025}})},
        "control.blocks.nz.sample_time: 0.025 s must be a whole multiple of the step 0.01 s",
    ),
    "an adaptive integrator": (
        {"control": control(), "integrator": {"method": "rk45"}},
        "control: needs a fixed-step integrator",
    ),
    "an input the autopilot drives": (
        {"control": control(outputs={"deltae": "one"}), "autopilot": {"modes": ["PAH"]}},
        "control.outputs: the autopilot drives deltae already",
    ),
}
# fmt: on


@pytest.mark.parametrize(("fields", "message"), SCENARIO_CASES.values(), ids=SCENARIO_CASES.keys())
def test_bad_control_in_its_scenario_is_rejected(fields, message):
    data = scenario(fields.pop("control"), **fields)
    with pytest.raises(UsageError, match=re.escape(message)):
        simulate(data)


def test_several_problems_are_all_reported():
    section = control(
        {
            "err": {"type": "sum", "inputs": ["one", "-thta"]},
            "tf": {"type": "transfer_function", "input": "err", "num": [1], "den": [1, -2]},
        },
        outputs={"deltax": "err"},
    )
    with pytest.raises(InputFileError) as info:
        simulate(scenario(section))
    assert len(info.value.problems) == 3
    text = section_text(info.value)
    for message in (
        "blocks.err.inputs.1: unknown signal 'thta'",
        "blocks.tf.den: unstable",
        "outputs.deltax: unknown input 'deltax'",
    ):
        assert message in text


# --- fdc sim --------------------------------------------------------------------------------

BAD_FILE = """\
initial:
  trim: {speed: 45, altitude: 1000}
time: {duration: 1, step: 0.01}
control:
  references:
    theta_ref: {initial: trim theta}
  blocks:
    err: {type: sum, inputs: [theta_ref, -thta]}
    lagged: {type: transfer_function, input: err, num: [1], den: [1, -2]}
  outputs: {deltae: lagged}
"""


def test_fdc_sim_rejects_a_bad_controller_with_exit_status_2(fdc, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_FILE.replace("-2]}", "2]}"))  # one problem: the unknown signal
    result = fdc("sim", path, "-o", tmp_path / "r.h5")
    assert result.code == 2, (result.out, result.err)
    assert re.search(rf"{re.escape(str(path))}:\d+: control\b", result.err), result.err
    assert "blocks.err.inputs" in result.err
    assert "unknown signal 'thta' (did you mean 'theta'" in result.err
    assert "Traceback" not in result.err + result.out
    assert not (tmp_path / "r.h5").exists()


def test_fdc_sim_gives_each_control_problem_its_own_line(fdc, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_FILE)
    result = fdc("sim", path, "-o", tmp_path / "r.h5")
    assert result.code == 2
    assert re.search(
        rf"{re.escape(str(path))}:8: control\.blocks\.err\.inputs\[1\]: unknown "
        "signal 'thta'",
        result.err,
    ), result.err
    assert re.search(
        rf"{re.escape(str(path))}:9: control\.blocks\.lagged\.den: unstable", result.err
    ), result.err
