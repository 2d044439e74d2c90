"""Batch and campaign speed: the figures of the batch issue.

    python bench/bench_batch.py

1. `fdc batch` of the bundled scenarios (scenarios/*.yaml and scenarios/ci/*.yaml) with one
   process and with all cores (two here): wall times and the speed-up (target: parallel
   <= 0.6 x serial on 2 cores).
   The same through a warm `fdc server` (figures only).
2. The Monte-Carlo campaign scenarios/campaigns/oloop2-monte-carlo.yaml (OLOOP2 over 200
   turbulence seeds, run as one 200-member ensemble): wall time (target <= 20 s).

Each figure is the wall time of the `fdc` command, start-up included, best of `--repeat`.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FDC = [sys.executable, "-m", "fdc_cli"]


def timed(args: list[str], env: dict | None = None) -> float:
    started = time.perf_counter()
    env = env or {**os.environ, "FDC_SERVER": "0"}
    done = subprocess.run(FDC + args, cwd=ROOT, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - started
    if done.returncode not in (0, 5):  # a check failing is still a timing
        sys.exit(f"fdc {' '.join(args)} failed ({done.returncode}):\n{done.stderr}")
    return wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=2)
    options = parser.parse_args()
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    work = Path(tempfile.mkdtemp(prefix="fdc-bench-batch-"))
    try:
        scenarios = ["scenarios/*.yaml", "scenarios/ci"]
        count = len(list(ROOT.glob("scenarios/*.yaml"))) + len(
            list(ROOT.glob("scenarios/ci/*.yaml"))
        )
        timed(["batch", *scenarios, "-j", "1", "-q", "-o", str(work / "warm")])  # compile caches
        serial = min(timed(["batch", *scenarios, "-j", "1", "-q", "-o", str(work / "s")])
                     for _ in range(options.repeat))  # fmt: skip
        parallel = min(timed(["batch", *scenarios, "-j", str(cores), "-q", "-o", str(work / "p")])
                       for _ in range(options.repeat))  # fmt: skip
        warm = through_server(scenarios, cores, work, options.repeat)
        campaign = ROOT / "scenarios" / "campaigns" / "oloop2-monte-carlo.yaml"
        mc = min(timed(["campaign", "run", str(campaign), "-q", "--no-resume",
                        "-o", str(work / "mc")]) for _ in range(options.repeat))  # fmt: skip
    finally:
        shutil.rmtree(work, ignore_errors=True)
    ratio = parallel / serial
    print(f"batch of {count} bundled scenarios: serial (-j 1) {serial:.2f} s, "
          f"parallel (-j {cores}) {parallel:.2f} s: {ratio:.2f} x serial, speed-up "
          f"{serial / parallel:.2f} (target <= 0.6 x on 2 cores: "
          f"{'met' if ratio <= 0.6 else 'NOT met'}; <= 0.65 x: "
          f"{'met' if ratio <= 0.65 else 'NOT met'})")  # fmt: skip
    print(f"batch through a warm `fdc server`: serial {warm[0]:.2f} s, parallel {warm[1]:.2f} s: "
          f"{warm[1] / warm[0]:.2f} x serial")  # fmt: skip
    print(
        f"campaign OLOOP2 x 200 seeds (one 200-member ensemble): {mc:.2f} s "
        f"(target <= 20 s: {'met' if mc <= 20 else 'NOT met'})"
    )


def through_server(scenarios: list[str], cores: int, work: Path, repeat: int):
    """(serial, parallel) wall times of the batch run through a server of the bench's own
    (its commands fork from a process that has fdc loaded)."""
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, "FDC_SERVER_DIR": folder}
        env.pop("FDC_SERVER", None)
        subprocess.run([*FDC, "server", "start"], check=True, capture_output=True, env=env)
        try:
            return tuple(
                min(timed(["batch", *scenarios, "-j", str(j), "-q", "-o", str(work / f"w{j}")],
                          env) for _ in range(repeat))
                for j in (1, cores)
            )  # fmt: skip
        finally:
            subprocess.run([*FDC, "server", "stop"], capture_output=True, env=env)


if __name__ == "__main__":
    main()
