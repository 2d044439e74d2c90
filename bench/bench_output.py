"""Results-file figures (`make bench`): the file of a 50-member 600 s ensemble with its
default recording, plain and compressed, and the time its writing adds. Prints; asserts
nothing.

The reference is the file before results files grew with the run: every signal group
recorded for the whole duration, 252 MB for this run (50 members × 6001 samples × 105
signals × 8 bytes).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from bench_sim import met  # noqa: E402

ENSEMBLE = HERE.parent / "scenarios" / "ensemble-elevator.yaml"
BEFORE = 50 * 6001 * 105 * 8  # [bytes]


def main() -> None:
    from fdc_cli.formats.results_file import ResultsFile
    from fdc_cli.formats.scenario_file import read_scenario
    from fdc_cli.simulation.budget import estimate
    from fdc_cli.simulation.engine import simulate

    loaded = read_scenario(ENSEMBLE, ["time.duration=600", "ensemble.members=50"])
    size = estimate(loaded.scenario)
    with tempfile.TemporaryDirectory() as folder:
        for compression in (None, "gzip", "lzf"):
            path = Path(folder) / f"ensemble-{compression}.h5"
            with ResultsFile(path, size.file_bytes, compression) as sink:
                results = simulate(loaded.scenario, loaded.resources, sink=sink)
                during = sink.write_time
                started = time.perf_counter()
                sink.finish(results)
                end = time.perf_counter() - started
            integration = results.metadata["integration_time"]
            megabytes = path.stat().st_size / 1e6
            line = (
                f"output: 50 × 600 s ensemble, default recording ({size.columns} signals), "
                f"{compression or 'uncompressed'}: {megabytes:6.1f} MB; writing {during:.2f} s "
                f"during the run + {end:.2f} s at the end (integration {integration:.1f} s)"
            )
            if compression is None:
                half = path.stat().st_size <= BEFORE / 2
                line += f" (target ≤ half of {BEFORE / 1e6:.0f} MB: {met(half)})"
            print(line)


if __name__ == "__main__":
    main()
