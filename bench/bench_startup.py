"""Start-up figures (`make bench`): `fdc sim` OLOOP1 and `fdc trim` end to end (process start
to exit, kernels cached), each in its own process and through a warm `fdc server`. Prints;
asserts nothing.
"""

from __future__ import annotations

import os
import subprocess
import tempfile

from bench_sim import OLOOP1, end_to_end_seconds, fdc_command, met

COMMANDS = (
    ("sim", "`fdc sim oloop1`", ["sim", str(OLOOP1), "-o", "r.h5", "-q"], 0.7),
    ("trim", "`fdc trim --speed 45 --altitude 609.6`",
     ["trim", "--speed", "45", "--altitude", "609.6"], 0.5),
)  # fmt: skip


def main() -> None:
    local = {name: end_to_end_seconds(command) for name, _, command, _ in COMMANDS}
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, "FDC_SERVER_DIR": folder}  # a server of the bench's own
        env.pop("FDC_SERVER", None)
        server = [*fdc_command(), "server"]
        subprocess.run([*server, "start"], check=True, capture_output=True, env=env)
        try:
            warm = {name: end_to_end_seconds(command, env=env) for name, _, command, _ in COMMANDS}
        finally:
            subprocess.run([*server, "stop"], capture_output=True, env=env)
    for name, text, _, target in COMMANDS:
        print(
            f"{name}: {text} end to end, kernels cached: {local[name]:.2f} s in its own process, "
            f"{warm[name]:.2f} s through `fdc server` (target ≤ {target} s: "
            f"{met(local[name] <= target)} / {met(warm[name] <= target)})"
        )


if __name__ == "__main__":
    main()
