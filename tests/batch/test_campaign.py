"""Campaigns: sampling, planning into ensembles, equivalence with single runs, resuming, bad
files, and the same summary on a Dask LocalCluster."""

import csv

import numpy as np
import pytest

from fdc_cli.batch.campaign import plan_campaign, points, read_campaign, run_campaign
from fdc_cli.batch.summary import read_summary_h5

from ..conftest import ROOT

SCENARIOS = ROOT / "scenarios"
OLOOP2 = f"""\
scenario: {SCENARIOS / "oloop2-dryden.yaml"}
set: {{time.duration: 2, record: [states]}}
seed: 11
seeds: 4
metrics:
  - {{name: V_std, signal: V, stat: std}}
  - {{name: theta_max, signal: theta_deg, stat: max_abs}}
checks:
  - {{name: bank small, type: max_abs, signal: phi_deg, limit: 30}}
"""
GRID = f"""\
scenario: {SCENARIOS / "oloop1-elevator-block.yaml"}
set: {{time.duration: 2, record: [states]}}
seed: 3
grid:
  - {{path: initial.trim.speed, values: [40, 50]}}
sample:
  method: latin_hypercube
  count: 3
  vary:
    - {{path: "inputs.deltae[0].amplitude_deg", uniform: [1, 4]}}
metrics:
  - {{name: theta_max, signal: theta_deg, stat: max_abs}}
  - {{name: V_final, signal: V, stat: final}}
"""


def write(tmp_path, text, name="c.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def rows(path):
    return list(csv.DictReader(open(path)))


def test_latin_hypercube_is_stratified_and_reproducible(tmp_path):
    text = GRID.replace("count: 3", "count: 10")
    campaign, _, _ = read_campaign(write(tmp_path, text))
    pts = points(campaign)
    assert len(pts) == 20 and pts == points(campaign)
    amplitudes = np.array([p["inputs.deltae[0].amplitude_deg"] for p in pts[:10]])
    assert sorted(np.floor((amplitudes - 1) / 0.3).astype(int)) == list(range(10))
    random = read_campaign(write(tmp_path, text.replace("latin_hypercube", "random"), "r.yaml"))
    assert points(random[0]) != pts


def test_seed_replicates_run_as_one_ensemble_equal_to_single_runs(tmp_path):
    path = write(tmp_path, OLOOP2)
    plan = plan_campaign(path, tmp_path / "ens")
    assert len(plan.items) == 1 and len(plan.items[0].runs) == 4
    ensemble = run_campaign(plan, 2)
    single = plan_campaign(
        write(tmp_path, OLOOP2 + "execution: {ensembles: never}\n", "single.yaml"),
        tmp_path / "single",
    )
    assert len(single.items) == 4
    separate = run_campaign(single, 2)
    for a, b in zip(ensemble, separate):
        assert a["seed"] == b["seed"] and a["status"] == b["status"] == "passed"
        assert a["figures"] == b["figures"]  # bit for bit
    first, second = (
        rows(tmp_path / "ens" / "summary.csv"),
        rows(tmp_path / "single" / "summary.csv"),
    )
    keep = [k for k in first[0] if k not in ("file", "member")]
    assert [[r[k] for k in keep] for r in first] == [[r[k] for k in keep] for r in second]
    data, attrs = read_summary_h5(tmp_path / "ens" / "summary.h5")
    assert attrs["campaign_seed"] == 11 and data["V_std"].shape == (4,)


def test_grid_of_a_deterministic_scenario_merges_into_an_ensemble_and_resumes(tmp_path):
    path = write(tmp_path, GRID)
    plan = plan_campaign(path, tmp_path / "out")
    assert len(plan.runs) == 6 and len(plan.items) == 1 and len(plan.items[0].runs) == 6
    first = run_campaign(plan, 1)
    assert not any(r["resumed"] for r in first)
    summary = (tmp_path / "out" / "summary.csv").read_text()
    again = run_campaign(plan_campaign(path, tmp_path / "out"), 1)
    assert all(r["resumed"] for r in again)
    assert (tmp_path / "out" / "summary.csv").read_text() == summary
    # a changed campaign (other metrics) is rerun
    changed = write(tmp_path, GRID.replace("stat: final", "stat: mean"))
    assert not any(r["resumed"] for r in run_campaign(plan_campaign(changed, tmp_path / "out"), 1))
    table = rows(tmp_path / "out" / "summary.csv")
    assert [float(r["param.initial.trim.speed"]) for r in table] == [40] * 3 + [50] * 3


def test_campaign_cli_and_plot(fdc, tmp_path):
    path = write(tmp_path, OLOOP2.replace("seeds: 4", "seeds: 3"))
    result = fdc("campaign", "run", path, "-o", tmp_path / "o", "--junit", tmp_path / "j.xml")
    assert result.code == 0, result.err
    assert "3 runs: 3 passed" in result.out
    out = tmp_path / "hist.png"
    assert fdc("campaign", "plot", tmp_path / "o" / "summary.h5", "V_std", "-o", out).code == 0
    assert out.stat().st_size > 1000
    scatter = fdc("campaign", "plot", tmp_path / "o" / "summary.csv", "V_std", "--against",
                  "seed", "-o", tmp_path / "s.png")  # fmt: skip
    assert scatter.code == 0
    assert fdc("campaign", "plot", tmp_path / "o" / "summary.h5", "nope").code == 2


@pytest.mark.parametrize("text, message", [
    ("scenario: missing.yaml\n", "scenario file not found"),
    ("seeds: 3\n", "scenario: required field is missing"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nseed: -1\n", "seed"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\ngrid:\n  - {{path: initial.trim.sped,"
     " values: [1]}\n", "initial.trim.sped"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nsample: {{method: lhs, count: 2,"
     " vary: []}\n", "sample.method"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nset: {{time.duration: -1}}\n",
     "time.duration"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nmetrics: [{{name: a, signal: V,"
     " stat: median}]\n", "metrics[0].stat"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nchecks: [{{name: a, type: final,"
     " signal: V}]\n", "give min or max"),
    (f"scenario: {SCENARIOS / 'oloop1-elevator-block.yaml'}\nunknown: 1\n", "unknown"),
])  # fmt: skip
def test_bad_campaign_files_exit_2(fdc, tmp_path, text, message):
    result = fdc("campaign", "run", write(tmp_path, text), "-o", tmp_path / "o")
    assert result.code == 2, result.err
    assert "c.yaml" in result.err and message in result.err, result.err
    assert "Traceback" not in result.err


def test_same_summary_on_a_dask_local_cluster(fdc, tmp_path):
    pytest.importorskip("distributed")
    from distributed import LocalCluster

    text = OLOOP2.replace("seeds: 4", "seeds: 3") + GRID.split("seed: 3\n")[1].split("metrics")[0]
    text = text.replace("initial.trim.speed", "initial.trim.altitude").replace(
        "[40, 50]", "[500, 700]"
    )
    path = write(tmp_path, text.replace('"inputs.deltae[0].amplitude_deg", uniform: [1, 4]',
                                        "turbulence.sigma, uniform: [0.5, 1.5]"))  # fmt: skip
    local = plan_campaign(path, tmp_path / "local")
    assert len(local.items) == 6  # 2 grid x 3 samples points, 3 seeds each
    run_campaign(local, 2)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:  # fmt: skip
        result = fdc("campaign", "run", path, "-o", tmp_path / "dask", "-q",
                     "--scheduler", cluster.scheduler_address)  # fmt: skip
    assert result.code == 0, result.err
    a = (tmp_path / "local" / "summary.csv").read_text()
    b = (tmp_path / "dask" / "summary.csv").read_text()
    assert a == b and len(rows(tmp_path / "local" / "summary.csv")) == 18
