"""The schema of campaign files (the planning: campaign.py; reference:
docs/batch-and-campaigns.md)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from ..fields import Strict


class GridAxis(Strict):
    """One axis of the grid: a scenario field and its values."""

    path: str = Field(min_length=1, description="scenario field, as for --set")
    values: list[Any] = Field(min_length=1, description="the values (any YAML value)")


class SampledField(Strict):
    """A scenario field drawn per sample: uniform, normal or one of a list."""

    path: str = Field(min_length=1, description="scenario field, as for --set")
    uniform: tuple[float, float] | None = Field(None, description="[low, high]")
    normal: tuple[float, float] | None = Field(None, description="[mean, standard deviation]")
    choice: list[Any] | None = Field(None, min_length=1, description="equally likely values")
    integer: bool = Field(False, description="round the drawn value to an integer")

    @model_validator(mode="after")
    def _check(self):
        given = [k for k in ("uniform", "normal", "choice") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"{self.path}: give exactly one of uniform, normal, choice")
        if self.uniform and self.uniform[0] > self.uniform[1]:
            raise ValueError(f"{self.path}: uniform low must not exceed high")
        if self.normal and self.normal[1] < 0:
            raise ValueError(f"{self.path}: the standard deviation must not be negative")
        return self

    def value(self, u: float):
        """The value at the probability u in [0, 1)."""
        if self.choice is not None:
            return self.choice[min(int(u * len(self.choice)), len(self.choice) - 1)]
        if self.uniform is not None:
            low, high = self.uniform
            value = low + u * (high - low)
        else:
            from statistics import NormalDist

            mean, sigma = self.normal
            u = min(max(u, 1e-12), 1 - 1e-12)
            value = mean + sigma * NormalDist().inv_cdf(u) if sigma > 0 else mean
        return round(value) if self.integer else float(value)


class SampleSection(Strict):
    method: Literal["random", "latin_hypercube"] = Field(
        description="independent random samples, or a Latin hypercube (stratified per field)"
    )
    count: int = Field(ge=1, le=1_000_000, description="number of samples")
    vary: list[SampledField] = Field(min_length=1, description="the sampled fields")


class ExecutionSection(Strict):
    ensembles: Literal["auto", "never"] = Field(
        "auto", description="auto: run what an ensemble can express as ensembles; never"
    )
    max_members: int = Field(1000, ge=1, description="largest merged ensemble")


class CampaignFile(Strict):
    """A campaign: a base scenario and its variations."""

    description: str = Field("", description="what the campaign shows")
    scenario: str = Field(description="the base scenario file, relative to the campaign file")
    set: dict[str, Any] | list[str] = Field(
        default_factory=dict,
        description="overrides of the base scenario: {path: value} or ['path=value', ...]",
    )
    seed: int = Field(0, ge=0, description="campaign seed (samples and the derived run seeds)")
    seeds: int | None = Field(
        None, ge=1, le=1_000_000, description="runs per point, with seeds derived from `seed`"
    )
    grid: list[GridAxis] = Field(default_factory=list, description="full-factorial axes")
    sample: SampleSection | None = Field(None, description="random or Latin-hypercube samples")
    metrics: list[dict] = Field(default_factory=list, description="summary metrics")
    checks: list[dict] = Field(default_factory=list, description="more checks for every run")
    execution: ExecutionSection = Field(default_factory=ExecutionSection)

    @model_validator(mode="after")
    def _check(self):
        paths = [a.path for a in self.grid] + [v.path for v in (self.sample.vary if self.sample
                                                                 else [])]  # fmt: skip
        repeated = sorted({p for p in paths if paths.count(p) > 1})
        if repeated:
            raise ValueError(f"fields varied twice: {', '.join(repeated)}")
        if "seed" in paths:
            raise ValueError("vary the seed with `seeds: N`, not as a field")
        return self
