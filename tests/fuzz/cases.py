"""Fuzz cases: a seed file of the corpus, mutated, and the fdc command that reads it.

The corpus is the bundled scenarios, aircraft and campaign files, a trim file, a results file
and the hand-written cases of tests/fuzz/corpus (the inputs that broke fdc before). A
`Workspace` is a scratch copy of scenarios/ and aircraft/ (so relative file names resolve),
where `Case.run` writes the mutated file beside its seed and calls the CLI in-process,
returning the exit status, the captured output and the time taken.
"""

from __future__ import annotations

import contextlib
import io
import random
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

from .mutations import mutate, mutate_bytes

ROOT = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).resolve().parent / "corpus"
#: the exit statuses of docs/cli.md
DOCUMENTED = {0, 1, 2, 3, 4, 5, 130, 143}
KINDS = ("scenario", "aircraft", "campaign", "trim", "results")


@dataclass(frozen=True)
class Outcome:
    status: int
    out: str
    err: str
    seconds: float

    @property
    def traceback(self) -> bool:
        return "Traceback (most recent call last)" in self.err or self.status == 1


class Workspace:
    """A scratch folder holding copies of the seed files, laid out as in the repository."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        for name in ("scenarios", "aircraft"):
            if not (self.folder / name).exists():
                shutil.copytree(ROOT / name, self.folder / name)
        corpus = self.folder / "scenarios" / "fuzz-corpus"
        if not corpus.exists():
            shutil.copytree(CORPUS, corpus)
        # mutated files of other workers come and go beside the seeds: never seeds themselves
        self.seeds = {
            kind: sorted(p for p in self._seeds(kind) if not p.name.startswith("fuzz-"))
            for kind in KINDS
        }

    def _seeds(self, kind: str):
        scenarios, corpus = self.folder / "scenarios", self.folder / "scenarios" / "fuzz-corpus"
        if kind == "scenario":
            yield from scenarios.glob("*.yaml")
            yield from (scenarios / "ci").glob("*.yaml")
            yield from (scenarios / "control").glob("*.yaml")
            yield from corpus.glob("scenario-*.yaml")
        elif kind == "aircraft":
            yield from (self.folder / "aircraft").glob("*.yaml")
            yield from corpus.glob("aircraft-*.yaml")
        elif kind == "campaign":
            yield from (scenarios / "campaigns").glob("*.yaml")
            yield from corpus.glob("campaign-*.yaml")
        elif kind == "trim":
            yield from corpus.glob("trim-*.yaml")
        elif kind == "results":
            yield from corpus.glob("results-*.h5")

    def case(self, rng: random.Random, number: int, kinds: tuple[str, ...] = KINDS) -> Case:
        """A random mutated case of one of `kinds` (weighted towards scenarios)."""
        weighted = ("scenario",) * 4 + ("aircraft",) * 2 + ("campaign", "trim", "results")
        kind = rng.choice([k for k in weighted if k in kinds and self.seeds[k]])
        seed = rng.choice(self.seeds[kind])
        if kind == "results":
            return Case(kind, seed, mutate_bytes(seed.read_bytes(), rng), number)
        return Case(kind, seed, mutate(seed.read_text(encoding="utf-8"), rng), number)


@dataclass
class Case:
    """One mutated file of a kind, to be read by the command of its kind."""

    kind: str
    seed: Path
    content: str | bytes
    number: int = 0

    @property
    def path(self) -> Path:
        return self.seed.with_name(f"fuzz-{self.number}-{self.seed.name}")

    def argv(self) -> list[str]:
        path = str(self.path)
        out = str(self.path.with_suffix(".out"))
        return {
            "scenario": ["sim", path, "--dry-run"],
            "aircraft": ["aircraft", "validate", path],
            "campaign": ["campaign", "run", path, "--dry-run", "-o", out],
            "trim": ["linearize", path, "--json"],
            "results": ["results", path, "--json"],
        }[self.kind]

    def write(self) -> None:
        if isinstance(self.content, bytes):
            self.path.write_bytes(self.content)
        else:
            self.path.write_text(self.content, encoding="utf-8", errors="surrogatepass")

    def run(self) -> Outcome:
        """Write the file, run its command through the CLI's error funnel, clean up."""
        from fdc_cli.cli.main import main

        self.write()
        out, err = io.StringIO(), io.StringIO()
        started = time.perf_counter()
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    main(self.argv())
                    status = 0
                except SystemExit as exc:
                    status = exc.code if isinstance(exc.code, int) else 1
        finally:
            self.path.unlink(missing_ok=True)
            shutil.rmtree(self.path.with_suffix(".out"), ignore_errors=True)
        return Outcome(status, out.getvalue(), err.getvalue(), time.perf_counter() - started)
