"""The Python façade: fdc_cli.simulate takes a file, a mapping or a Scenario."""

import numpy as np
import pytest

from fdc_cli import simulate
from fdc_cli.errors import InputFileError
from fdc_cli.simulation.scenario import Scenario

SHORT = {"initial": {"state": {"H": 1000}}, "time": {"duration": 0.5, "step": 0.01}}


def test_a_mapping_a_scenario_and_a_file_give_the_same_run(tmp_path):
    text = "initial: {state: {H: 1000}}\ntime: {duration: 0.5, step: 0.01}\n"
    path = tmp_path / "short.yaml"
    path.write_text(text)
    runs = [simulate(SHORT), simulate(Scenario.model_validate(SHORT)), simulate(path)]
    for other in runs[1:]:
        assert np.array_equal(other["V"], runs[0]["V"])
    assert runs[2].metadata["scenario_file"] == str(path)
    assert runs[2].metadata["scenario_text"] == text
    # the explicit state starts at the aircraft's nominal point and holds no equilibrium
    assert runs[0]["V"][0] == 45.0 and runs[0]["n"][0] == 1800.0


def test_table_files_are_relative_to_base_dir(tmp_path):
    (tmp_path / "de.csv").write_text("time,deltae\n0,0\n0.2,0.01\n")
    data = {**SHORT, "inputs": {"deltae": [{"type": "table", "file": "de.csv"}]}}
    results = simulate(data, base_dir=tmp_path)
    # deltae = trim value (0 for an explicit state) + the table, held after its last point
    assert results["deltae"][-1] == pytest.approx(0.01, abs=1e-15)
    with pytest.raises(InputFileError, match="table file not found"):
        simulate(data)  # relative to the working directory: not there


def test_a_run_too_large_is_refused_unless_allowed(monkeypatch):
    from fdc_cli.simulation import budget

    huge = {**SHORT, "ensemble": {"members": 1_000_000}}
    with pytest.raises(budget.RunTooLarge, match=r"ensemble\.members"):
        simulate(huge)
    monkeypatch.setattr(budget, "MAX_MEMBER_STEPS", 10)  # a small run, now "too long"
    with pytest.raises(budget.RunTooLarge, match="member-steps"):
        simulate(SHORT)
    assert simulate(SHORT, allow_large=True)["V"][0] == 45.0


def test_trim_and_linearize_are_those_of_the_cli(beaver):
    import math

    from fdc_cli import linearize, trim
    from fdc_cli.analysis.linearize import linearize as linearise
    from fdc_cli.analysis.trim import trim as solve
    from fdc_cli.analysis.trim_condition import TrimCondition
    from fdc_cli.errors import UsageError

    point = trim("beaver", speed=45, altitude=609.6, gamma_deg=2.0)
    same = solve(beaver, TrimCondition(speed=45.0, altitude=609.6, gamma=math.radians(2.0)))
    np.testing.assert_array_equal(point.x, same.x)
    assert point.gamma == pytest.approx(math.radians(2.0), abs=1e-12)
    lin = linearize(point, beaver, outputs=("V", "Hdot"))
    np.testing.assert_array_equal(lin.A, linearise(beaver, same.x, same.u).A)
    assert lin.outputs == ("V", "Hdot")
    with pytest.raises(UsageError, match="unknown trim field"):
        trim(beaver, sped=45)


def test_read_results_reads_what_write_results_wrote(tmp_path):
    from fdc_cli import read_results
    from fdc_cli.formats.hdf5_results import write_results

    results = simulate(SHORT)
    write_results(results, tmp_path / "run.h5")
    assert read_results(tmp_path / "run.h5") == results


def test_a_check_of_a_signal_the_run_will_not_record_is_refused_before_the_run():
    from fdc_cli.simulation.engine import UnknownSignals

    scenario = {
        "initial": {"trim": {"speed": 45, "altitude": 300}},
        "time": {"duration": 600, "step": 0.01},
        "checks": [{"name": "typo", "type": "max_abs", "signal": "thetaa_deg", "limit": 5}],
    }
    with pytest.raises(UnknownSignals, match=r"checks\[0\]\.signal: no signal 'thetaa_deg'"):
        simulate(scenario)


def test_a_mapping_with_bad_fields_gives_one_message_per_problem():
    """A mapping is validated as a file is: an InputFileError (exit status 2 in the CLI's
    terms) naming each field, with a suggestion for a misspelt one, not pydantic's error."""
    from fdc_cli import Simulation

    bad = {"time": {"duration": -1}, "inputs": {"deltae": [{"type": "stpe"}]}, "stopp": {}}
    for run in (simulate, Simulation):
        with pytest.raises(InputFileError) as info:
            run(bad)
        fields = {p.field: p.message for p in info.value.problems}
        assert set(fields) == {"time.duration", "inputs.deltae[0]", "stopp"}, fields
        assert "greater than 0" in fields["time.duration"]
        assert "unknown input type 'stpe'" in fields["inputs.deltae[0]"]
        assert "stop" in fields["stopp"]  # the did-you-mean
        assert all(p.file == "<scenario mapping>" for p in info.value.problems)
