"""The long fuzz (`make fuzz`): mutate the corpus COUNT times and run fdc on every case.

    python -m tests.fuzz.fuzz --count 2000 --seed 1 [--jobs 2] [--timeout 60] [--keep DIR]
                              [--kinds scenario,aircraft,campaign,trim,results]

Each case runs in a worker process (the CLI in-process, fdc imported once per worker); a case
that takes longer than --timeout is a hang (the worker is replaced). Prints the count of every
exit status, then every traceback, undocumented status and hang with its seed file; the mutated
files of those are kept in --keep. Exit status 1 when there was any.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import random
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from .cases import DOCUMENTED, KINDS, Workspace


def _worker(folder: str, kinds: tuple[str, ...], requests, replies, parent: int) -> None:
    from fdc_cli.batch.lifetime import worker_started

    worker_started(parent)  # a fuzz run killed or interrupted takes its workers with it
    workspace = Workspace(Path(folder))
    while True:
        job = requests.get()
        if job is None:
            return
        number, seed = job
        case = workspace.case(random.Random(seed), number, kinds)
        outcome = case.run()
        replies.put((number, case.kind, str(case.seed.name), outcome, case.content))


class Pool:
    """Worker processes, each running one case at a time; a hung worker is replaced."""

    def __init__(self, folder: str, jobs: int, kinds: tuple[str, ...]):
        self.folder, self.kinds = folder, kinds
        self.context = multiprocessing.get_context("spawn")
        self.replies = self.context.Queue()
        self.workers = [self._start() for _ in range(jobs)]

    def _start(self):
        requests = self.context.Queue()
        process = self.context.Process(
            target=_worker,
            args=(self.folder, self.kinds, requests, self.replies, os.getpid()),
            daemon=True,
        )
        process.start()
        return {"process": process, "requests": requests, "job": None, "since": 0.0}

    def run(self, jobs: list[tuple[int, int]], timeout: float, report) -> None:
        pending = list(reversed(jobs))
        while pending or any(w["job"] for w in self.workers):
            for worker in self.workers:
                if worker["job"] is None and pending:
                    worker["job"], worker["since"] = pending.pop(), time.perf_counter()
                    worker["requests"].put(worker["job"])
            try:
                number, kind, seed, outcome, content = self.replies.get(timeout=0.5)
                for worker in self.workers:
                    if worker["job"] and worker["job"][0] == number:
                        worker["job"] = None
                report(number, kind, seed, outcome, content)
            except Exception:  # queue.Empty: look for hangs
                pass
            for k, worker in enumerate(self.workers):
                hung = time.perf_counter() - worker["since"] > timeout
                if worker["job"] and (hung or not worker["process"].is_alive()):
                    what = "hang" if hung else "worker died"
                    report(worker["job"][0], what, f"seed {worker['job'][1]}", None, None)
                    worker["process"].kill()
                    self.workers[k] = self._start()

    def close(self) -> None:
        for worker in self.workers:
            worker["requests"].put(None)
        for worker in self.workers:
            worker["process"].join(timeout=5)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2000, help="number of mutated files")
    parser.add_argument("--seed", type=int, default=1, help="random seed of the run")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds before a hang")
    parser.add_argument("--keep", default="fuzz-failures", help="folder for failing cases")
    parser.add_argument("--kinds", default=",".join(KINDS), help="file kinds to mutate")
    args = parser.parse_args(argv)
    kinds = tuple(k for k in args.kinds.split(",") if k)
    if not kinds or set(kinds) - set(KINDS):
        parser.error(f"--kinds: choose from {', '.join(KINDS)}")
    rng = random.Random(args.seed)
    jobs = [(n, rng.getrandbits(64)) for n in range(args.count)]
    counts: Counter = Counter()
    by_kind: Counter = Counter()
    bad: list[str] = []
    slowest = [0.0, ""]
    keep = Path(args.keep)

    def report(number, kind, seed, outcome, content):
        by_kind[kind] += 1
        if outcome is None:  # a hang, or a worker that died (a crash in compiled code)
            counts[kind] += 1
            bad.append(f"case {number}: {kind} (timeout {args.timeout:g} s), {seed}")
            return
        counts[outcome.status] += 1
        if outcome.seconds > slowest[0]:
            slowest[:] = [outcome.seconds, f"case {number} ({kind}, {seed})"]
        if outcome.traceback or outcome.status not in DOCUMENTED:
            bad.append(f"case {number}: {kind} from {seed}, exit {outcome.status}:\n"
                       + outcome.err[-2000:])  # fmt: skip
            keep.mkdir(exist_ok=True)
            name = keep / f"case-{number}-{seed}"
            mode = "wb" if isinstance(content, bytes) else "w"
            with open(name, mode) as handle:
                handle.write(content)
        done = sum(counts.values())
        if done % 100 == 0:
            print(f"{done} cases, {time.perf_counter() - started:.0f} s", file=sys.stderr)

    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="fdc-fuzz-") as folder:
        Workspace(Path(folder))  # the scratch copy, made once before the workers start
        pool = Pool(folder, args.jobs, kinds)
        try:
            pool.run(jobs, args.timeout, report)
        finally:
            pool.close()
    elapsed = time.perf_counter() - started
    print(f"fuzz: {sum(counts.values())} cases (seed {args.seed}) in {elapsed:.0f} s")
    print("by kind: " + ", ".join(f"{k} {n}" for k, n in sorted(by_kind.items())))
    print("by exit status: " + ", ".join(f"{k}: {n}" for k, n in sorted(counts.items(), key=str)))
    print(f"slowest case: {slowest[0]:.2f} s, {slowest[1]}")
    tracebacks = len(bad) - counts["hang"] - counts["worker died"]
    print(
        f"tracebacks or undocumented statuses: {tracebacks}; hangs: {counts['hang']}; "
        f"workers died: {counts['worker died']}"
    )
    for line in bad:
        print("\n" + line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
