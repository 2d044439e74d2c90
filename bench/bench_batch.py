"""Batch and campaign speed: the figures of the batch issue.

    python bench/bench_batch.py

1. `fdc batch` of the bundled scenarios (scenarios/*.yaml and scenarios/ci/*.yaml) with one
   process and with all cores (two here): wall times and the speed-up (target: parallel
   <= 0.6 x serial on 2 cores).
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


def timed(args: list[str]) -> float:
    started = time.perf_counter()
    done = subprocess.run(FDC + args, cwd=ROOT, capture_output=True, text=True)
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
    print(
        f"campaign OLOOP2 x 200 seeds (one 200-member ensemble): {mc:.2f} s "
        f"(target <= 20 s: {'met' if mc <= 20 else 'NOT met'})"
    )


if __name__ == "__main__":
    main()
