"""Campaign files: a base scenario and its variations, planned into ensembles and single runs.

    scenario: ../oloop2-dryden.yaml     # the base scenario (relative to the campaign file)
    set: {time.duration: 60}           # overrides of the base, as `--set`
    seed: 7                            # the campaign seed: samples and run seeds follow from it
    seeds: 200                         # runs per point with seeds derived from the campaign seed
    grid:                              # full factorial
      - {path: initial.trim.speed, values: [40, 45, 50]}
    sample:                            # random or Latin-hypercube samples (times the grid)
      method: latin_hypercube
      count: 20
      vary:
        - {path: "inputs.deltae[0].amplitude_deg", uniform: [1, 4]}
    metrics: [{name: theta_max, signal: theta_deg, stat: max_abs}]
    checks: [...]                      # more checks for every run (besides the scenario's)

Runs: every grid point times every sample (a point), times `seeds` replicates. The seeds of a
point's replicates are those of the members of an ensemble with the campaign seed
(fdc_cli.seeds.member_seeds), so the replicates of a point run as ONE vectorised ensemble and
give the same numbers as single runs with those seeds. Without `seeds`, points that differ
only in numeric fields an ensemble can vary (initial, inputs, wind) of a deterministic scenario
(no turbulence, no noise) are merged into ensembles of up to `execution.max_members`; anything
else runs as single runs in processes. Reference: docs/batch-and-campaigns.md.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import ValidationError

from .campaign_schema import CampaignFile
from .work import WorkItem

#: scenario sections whose numeric fields an ensemble can vary per member
ENSEMBLE_PREFIXES = ("initial.", "inputs.", "wind.")
#: fields inside inputs that change the structure of the encoded tables
STRUCTURAL = re.compile(r"(^|\.)(type|time|value|value_deg|file|file_value_deg|interpolation)$")


@dataclass
class Plan:
    """The runs of a campaign and the work items that execute them."""

    campaign: CampaignFile
    path: Path
    text: str
    outdir: Path
    runs: list[dict]  # {id, parameters, seed}
    items: list[WorkItem] = field(default_factory=list)

    @property
    def ensembles(self) -> int:
        return sum(1 for item in self.items if item.runs and len(item.runs) > 1)

    def info(self) -> dict:
        return {
            "campaign_file": str(self.path),
            "campaign_text": self.text,
            "campaign_sha256": hashlib.sha256(self.text.encode()).hexdigest(),
            "campaign_seed": self.campaign.seed,
            "runs": len(self.runs),
        }


def _yaml_value(value) -> str:
    import yaml

    text = yaml.safe_dump(value, default_flow_style=True, width=1_000_000).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")]
    return text.removesuffix("...").strip()


def _override(path: str, value) -> str:
    return f"{path}={_yaml_value(value)}"


def read_campaign(path: str | Path) -> tuple[CampaignFile, str, Path]:
    """Read and validate a campaign file; InputFileError with lines for every problem."""
    from ..errors import InputFileError
    from ..formats.documents import problems_from_pydantic, read_document
    from .metrics import Metric, repeated_names

    document = read_document(path)
    if not isinstance(document.data, dict):
        raise InputFileError([document.problem((), "a campaign must be a mapping of fields")])
    try:
        campaign = CampaignFile.model_validate(document.data)
    except ValidationError as exc:
        raise InputFileError(problems_from_pydantic(document, exc)) from None
    problems = []
    for i, metric in enumerate(campaign.metrics):
        try:
            Metric.model_validate(metric)
        except ValidationError as exc:
            problems += [
                document.problem(("metrics", i, *p.field.split(".")), p.message)
                for p in problems_from_pydantic(document, exc)
            ]
    repeated = repeated_names(campaign.metrics)
    problems += [document.problem(("metrics", *at), text) for at, text in repeated]
    if campaign.checks:
        from pydantic import TypeAdapter

        from ..simulation.checks import CHECK_TYPES, Check

        try:
            TypeAdapter(list[Check]).validate_python(campaign.checks)
        except ValidationError as exc:
            for p in problems_from_pydantic(document, exc, frozenset(CHECK_TYPES)):
                problems.append(document.problem(("checks", *_split(p.field)), p.message))
    base = document.path.parent / campaign.scenario
    if not base.is_file():
        problems.append(document.problem(("scenario",), f"scenario file not found: {base}"))
    if problems:
        raise InputFileError(problems)
    return campaign, document.text, document.path


def _split(field: str) -> list:
    parts: list = []
    for part in re.split(r"[.\[\]]+", field):
        if part:
            parts.append(int(part) if part.isdigit() else part)
    return parts


def _set_list(campaign: CampaignFile) -> list[str]:
    if isinstance(campaign.set, list):
        return list(campaign.set)
    return [_override(k, v) for k, v in campaign.set.items()]


def points(campaign: CampaignFile) -> list[dict]:
    """Every point of the campaign: grid product times samples ({path: value})."""
    import numpy as np

    grid = [dict(zip([a.path for a in campaign.grid], combo))
            for combo in itertools.product(*[a.values for a in campaign.grid])]  # fmt: skip
    samples = [{}]
    if campaign.sample is not None:
        section = campaign.sample
        rng = np.random.default_rng([campaign.seed, 0x5A4D])  # "SM": the sampling stream
        n, d = section.count, len(section.vary)
        if section.method == "random":
            u = rng.random((n, d))
        else:
            u = np.empty((n, d))
            for j in range(d):
                u[:, j] = (rng.permutation(n) + rng.random(n)) / n
        samples = [
            {f.path: f.value(float(u[i, j])) for j, f in enumerate(section.vary)} for i in range(n)
        ]
    return [{**g, **s} for g in grid for s in samples]


def _is_deterministic(scenario) -> bool:
    """No turbulence and no noise: the seed does not change the run."""
    if scenario.turbulence is not None:
        return False

    def noisy(node) -> bool:
        if isinstance(node, dict):
            return any(
                ("noise" in str(k) and v not in (None, False, {}, "none")) or noisy(v)
                for k, v in node.items()
            )
        if isinstance(node, list):
            return any(noisy(v) for v in node)
        return False

    return not noisy(scenario.navaids.model_dump())


def _ensemble_path(path: str, values: list) -> bool:
    if not path.startswith(ENSEMBLE_PREFIXES) or STRUCTURAL.search(path):
        return False
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def plan_campaign(path: str | Path, outdir: str | Path | None = None,
                  resume: bool = True) -> Plan:  # fmt: skip
    """Validate a campaign and plan its work items (nothing is simulated)."""
    campaign, text, cpath = read_campaign(path)
    base = str((cpath.parent / campaign.scenario).resolve())
    outdir = Path(outdir) if outdir else Path.cwd() / f"{cpath.stem}-results"
    problem = _problem_in(cpath)
    common = _set_list(campaign)
    first = _base_scenario(base, common, problem).scenario
    pts = points(campaign)
    runs = _runs(campaign, pts, first.seed, problem)
    _validate_points(campaign, pts, first, problem, Path(base).parent)
    plan = Plan(campaign, cpath, text, outdir, runs)
    extra = dict(checks=list(campaign.checks), metrics=list(campaign.metrics), resume=resume)
    for item_id, folder, overrides, group in _groups(campaign, pts, runs, first, common):
        plan.items.append(WorkItem(
            id=item_id, scenario=base, overrides=tuple(overrides),
            output=str(outdir / folder / f"{item_id}.h5"), runs=[_public(r) for r in group],
            **extra,
        ))  # fmt: skip
    return plan


def _problem_in(cpath: Path):
    """problem(location, message): a Problem at a field of the campaign file."""

    def problem(location, message):
        from ..formats.documents import read_document

        return read_document(cpath).problem(location, message)

    return problem


def _base_scenario(base: str, common: list[str], problem):
    """The base scenario with the campaign's `set` overrides (InputFileError at `set`)."""
    from ..errors import FdcError, InputFileError
    from ..formats.scenario_file import read_scenario

    try:
        return read_scenario(base, common)
    except FdcError as exc:
        raise InputFileError(
            [problem(("set",), f"the base scenario with `set`: {m}") for m in exc.messages()]
        ) from None


def _runs(campaign: CampaignFile, pts: list[dict], base_seed: int, problem) -> list[dict]:
    """Every run: each point times its replicates ({id, parameters, seed, point, replicate})."""
    from ..errors import InputFileError
    from ..seeds import member_seeds

    seeds = member_seeds(campaign.seed, campaign.seeds) if campaign.seeds else [base_seed]
    runs = []
    for p, point in enumerate(pts):
        for k, seed in enumerate(seeds):
            runs.append({"id": f"run-{len(runs) + 1:05d}", "parameters": dict(point),
                         "seed": int(seed), "point": p, "replicate": k})  # fmt: skip
    if len(runs) > 2_000_000:
        raise InputFileError([problem((), f"{len(runs)} runs: too many (at most 2,000,000)")])
    return runs


def _validate_points(
    campaign: CampaignFile, pts: list[dict], scenario, problem, base_dir: Path
) -> None:
    """Validate the scenario of every point before anything runs."""
    from ..errors import FdcError, InputFileError
    from ..formats.controller_file import include_controller
    from ..simulation.overrides import set_path
    from ..simulation.scenario import Scenario

    data = scenario.model_dump(exclude_none=True)
    for p, point in enumerate(pts):
        trial = copy.deepcopy(data)
        try:
            for key, value in point.items():
                if key == "control.file":  # another design: the file's section, not merged
                    trial["control"] = {"file": value}
                    include_controller(trial, base_dir)
                else:
                    set_path(trial, key, value)
            Scenario.model_validate(trial)
        except (ValueError, ValidationError, FdcError) as exc:
            where = ", ".join(f"{k}={_yaml_value(v)}" for k, v in point.items())
            message = f"point {p + 1} ({where}): {'; '.join(_reasons(exc, trial)[:4])}"
            raise InputFileError([problem(_where(campaign, point), message)]) from None


def _reasons(exc: Exception, data: dict) -> list[str]:
    """What is wrong with a point's scenario, one `field: message` per problem."""
    from ..errors import FdcError
    from ..formats.documents import Document, problems_from_pydantic
    from ..simulation.checks import CHECK_TYPES
    from ..simulation.pilot_inputs import PIECE_TYPES

    if isinstance(exc, ValidationError):
        document = Document(Path(""), data, {}, "")
        found = problems_from_pydantic(document, exc, frozenset(PIECE_TYPES + CHECK_TYPES))
        return [f"{p.field}: {p.message}" if p.field else p.message for p in found]
    return exc.messages() if isinstance(exc, FdcError) else [str(exc)]


def _groups(campaign: CampaignFile, pts: list[dict], runs: list[dict], scenario,
            common: list[str]) -> list[tuple[str, str, list[str], list[dict]]]:  # fmt: skip
    """How the runs are executed: (item id, results folder, overrides, runs) per work item.

    Replicates of a point (`seeds`) run as one ensemble per point; points that differ only in
    fields an ensemble can vary, of a deterministic scenario, are merged into ensembles of up
    to `execution.max_members`; anything else runs as single runs."""
    use_ensembles = campaign.execution.ensembles == "auto" and scenario.ensemble is None
    if use_ensembles and campaign.seeds and campaign.seeds > 1:
        ensemble = _override("ensemble", {"members": campaign.seeds})
        return [
            (f"ens-{p + 1:05d}", "ensembles",
             [*common, *(_override(k, v) for k, v in point.items()), f"seed={campaign.seed}",
              ensemble],
             [r for r in runs if r["point"] == p])
            for p, point in enumerate(pts)
        ]  # fmt: skip
    vary_paths = list(pts[0]) if pts else []
    mergeable = (
        use_ensembles
        and len(pts) > 1
        and _is_deterministic(scenario)
        and all(_ensemble_path(k, [pt[k] for pt in pts]) for k in vary_paths)
    )
    if mergeable:
        size = campaign.execution.max_members
        groups = []
        for g, start in enumerate(range(0, len(runs), size)):
            group = runs[start : start + size]
            if len(group) == 1:
                overrides = [*common, *(_override(k, v) for k, v in group[0]["parameters"].items())]
            else:
                vary = [{"path": k, "values": [float(r["parameters"][k]) for r in group]}
                        for k in vary_paths]  # fmt: skip
                overrides = [*common, _override("ensemble", {"members": len(group), "vary": vary})]
            groups.append((f"ens-{g + 1:05d}", "ensembles", overrides, group))
        return groups
    singles = []
    for run in runs:
        overrides = [*common, *(_override(k, v) for k, v in run["parameters"].items())]
        if campaign.seeds:
            overrides.append(f"seed={run['seed']}")
        singles.append((run["id"], "runs", overrides, [run]))
    return singles


def _public(run: dict) -> dict:
    return {"id": run["id"], "parameters": run["parameters"], "seed": run["seed"]}


def _where(campaign: CampaignFile, point: dict) -> tuple:
    for i, axis in enumerate(campaign.grid):
        if axis.path in point:
            return ("grid", i)
    return ("sample",)


def run_campaign(plan: Plan, jobs: int, scheduler: str | None = None,
                 progress=None) -> list[dict]:  # fmt: skip
    """Execute a plan; returns the records in run order and writes the summaries
    (summary.csv, summary.h5 in the output folder). Interrupted (Ctrl-C, SIGTERM): the
    summaries of the runs that finished, the others 'interrupted', marked incomplete, and
    CampaignInterrupted carrying the records."""
    from .runner import run_items
    from .work import unfinished_records

    records_by_id: dict[str, dict] = {}

    def done(item, records):
        for record in records:
            records_by_id[record["id"]] = record
        if progress is not None:
            progress.update(records, item)

    try:
        shown = progress is not None and getattr(progress, "enabled", True)
        run_items(plan.items, jobs, done, scheduler, progress.partial if shown else None)
    except KeyboardInterrupt as exc:
        for record in unfinished_records(plan.items, set(records_by_id)):
            records_by_id[record["id"]] = record
        records = [records_by_id[r["id"]] for r in plan.runs if r["id"] in records_by_id]
        write_campaign_summaries(plan, records, complete=False)
        raise CampaignInterrupted(records) from exc
    records = [records_by_id[r["id"]] for r in plan.runs if r["id"] in records_by_id]
    write_campaign_summaries(plan, records)
    return records


class CampaignInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM; `records`: every run, the unfinished ones 'interrupted'."""

    def __init__(self, records: list[dict]):
        super().__init__("interrupted")
        self.records = records


def campaign_records(plan: Plan, records: list[dict]) -> list[dict]:
    """Records as written to campaign summaries: deterministic columns only (no wall time;
    file paths relative to the output folder)."""
    out = []
    for record in records:
        record = dict(record)
        record.pop("wall_time", None)
        record.pop("resumed", None)
        record["scenario"] = plan.campaign.scenario
        if record.get("file"):
            with contextlib.suppress(ValueError):
                file = Path(record["file"]).resolve()
                record["file"] = str(file.relative_to(plan.outdir.resolve()))
        out.append(record)
    return out


def write_campaign_summaries(plan: Plan, records: list[dict], complete: bool = True) -> None:
    from .summary import write_summary

    clean = campaign_records(plan, records)
    info = {**plan.info(), "complete": complete}
    write_summary(clean, plan.outdir / "summary.csv", info)
    write_summary(clean, plan.outdir / "summary.h5", info)


def plan_data(plan: Plan) -> dict:
    """What `fdc campaign run --dry-run --json` prints: the plan, every work item."""
    return {
        "ok": True,
        "exit_status": 0,
        "campaign": str(plan.path),
        "outdir": str(plan.outdir),
        "runs": len(plan.runs),
        "ensembles": plan.ensembles,
        "items": [
            {"id": item.id, "runs": len(item.runs or []), "output": item.output}
            for item in plan.items
        ],
    }


def plan_text(plan: Plan) -> str:
    """What `fdc campaign run --dry-run` prints."""
    lines = [
        f"campaign {plan.path}: {len(plan.runs)} runs in {len(plan.items)} work items "
        f"({plan.ensembles} ensembles), results in {plan.outdir}",
    ]
    for item in plan.items[:20]:
        members = len(item.runs or [])
        lines.append(f"  {item.id}: {members} run{'s' if members != 1 else ''} -> {item.output}")
    if len(plan.items) > 20:
        lines.append(f"  ... and {len(plan.items) - 20} more")
    return "\n".join(lines)
