"""`fdc server`, black box: a command run through the warm server behaves as the same command
run locally (FDC_SERVER=0): the same results to the bit, exit statuses, messages, output
streams, folder, Ctrl-C and SIGTERM; a different key or a stale socket runs locally.

One server serves the module, in a private socket folder (FDC_SERVER_DIR); the kernel cache
is the one the other tests use (FDC_CACHE_DIR as set, else the user's), so nothing compiles
twice.
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from ..conftest import ROOT
from .test_signals import LONG, SHORT, Fdc, _wait_gone

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="POSIX sockets")

FAILING_CHECK = SHORT + "checks:\n  - {name: fast, type: bounds, signal: V, min: 46, max: 50}\n"
BAD_FIELD = SHORT + "tiem: {duration: 1}\n"


def fdc(*args, env: dict, cwd: Path, **options) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "fdc_cli", *map(str, args)],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=900, **options,
    )  # fmt: skip


def status(env: dict, cwd: Path) -> dict:
    done = fdc("server", "status", "--json", env=env, cwd=cwd)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def start_server(env: dict, cwd: Path, request, idle_minutes: float = 10) -> dict:
    """Start a server for `env`; it is stopped (or killed) when the test or module ends."""
    done = fdc("server", "start", "--idle-minutes", idle_minutes, env=env, cwd=cwd)
    assert done.returncode == 0, done.stderr
    info = status(env, cwd)

    def finish() -> None:
        fdc("server", "stop", env=env, cwd=cwd)
        if _wait_gone([info["pid"]], 10):
            os.kill(info["pid"], signal.SIGKILL)

    request.addfinalizer(finish)
    return info


@pytest.fixture(scope="module")
def env(tmp_path_factory, request) -> dict:
    """The environment of the module's server (running)."""
    folder = tmp_path_factory.mktemp("server")
    environment = {**os.environ, "PYTHONPATH": str(ROOT), "FDC_CONFIG": "",
                   "FDC_SERVER_DIR": str(folder / "sockets")}  # fmt: skip
    environment.pop("FDC_SERVER", None)
    start_server(environment, folder, request)
    return environment


def local(env: dict) -> dict:
    return {**env, "FDC_SERVER": "0"}


def served(env: dict, cwd: Path) -> int:
    return status(env, cwd)["commands_served"]


def datasets(path: Path) -> dict[str, bytes]:
    found = {}
    with h5py.File(path) as f:
        f.visititems(
            lambda name, item: found.__setitem__(name, np.asarray(item[()]).tobytes())
            if isinstance(item, h5py.Dataset) else None
        )  # fmt: skip
    return found


def test_status_json_tells_the_running_server(env, tmp_path):
    info = status(env, tmp_path)
    assert info["running"] and info["idle_minutes"] == 10
    assert Path(info["socket"]).exists() and Path(info["socket"]).stat().st_mode & 0o077 == 0
    assert Path(info["socket"]).parent.stat().st_mode & 0o777 == 0o700
    assert os.path.exists(f"/proc/{info['pid']}")


def test_a_sim_in_the_server_writes_the_same_file_to_the_bit_in_the_clients_folder(env, tmp_path):
    (tmp_path / "short.yaml").write_text(SHORT)
    before = served(env, tmp_path)
    warm = fdc("sim", "short.yaml", "-o", "warm.h5", env=env, cwd=tmp_path)
    assert warm.returncode == 0, warm.stderr
    assert served(env, tmp_path) == before + 1  # it went through the server
    cold = fdc("sim", "short.yaml", "-o", "cold.h5", env=local(env), cwd=tmp_path)
    assert cold.returncode == 0, cold.stderr
    assert served(env, tmp_path) == before + 1  # FDC_SERVER=0: it did not
    assert "Results: " in warm.stdout + warm.stderr  # the client's streams
    warm_data, cold_data = datasets(tmp_path / "warm.h5"), datasets(tmp_path / "cold.h5")
    assert "states/V" in warm_data and warm_data == cold_data


def test_exit_statuses_and_messages_pass_through(env, tmp_path):
    (tmp_path / "bad.yaml").write_text(BAD_FIELD)
    (tmp_path / "check.yaml").write_text(FAILING_CHECK)
    before = served(env, tmp_path)
    for name, code, text in (("bad.yaml", 2, "tiem"), ("check.yaml", 5, "fast")):
        warm = fdc("sim", name, "-o", "run.h5", env=env, cwd=tmp_path)
        cold = fdc("sim", name, "-o", "run.h5", env=local(env), cwd=tmp_path)
        assert warm.returncode == cold.returncode == code, warm.stderr
        assert text in warm.stdout + warm.stderr
        assert _timeless(warm.stderr) == _timeless(cold.stderr)
        assert _timeless(warm.stdout) == _timeless(cold.stdout)
    assert served(env, tmp_path) == before + 2


def _timeless(text: str) -> str:
    """Text with its wall times (which differ between two runs) left out."""
    text = " ".join(text.split())  # (wrapped to the terminal's width)
    return re.sub(r"[0-9.,]+ ?(s|ms)\b|[0-9,]+ member-steps/s|[0-9,.]+× real time", "#", text)


def test_json_on_stdout_of_the_client(env, tmp_path):
    before = served(env, tmp_path)
    warm = fdc("trim", "--speed", "45", "--altitude", "609.6", "--json", env=env, cwd=tmp_path)
    assert served(env, tmp_path) == before + 1  # it went through the server
    cold = fdc("trim", "--speed", "45", "--altitude", "609.6", "--json", env=local(env),
               cwd=tmp_path)  # fmt: skip
    assert warm.returncode == 0 and warm.stderr == cold.stderr
    assert json.loads(warm.stdout) == json.loads(cold.stdout)


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_to_the_client_stops_the_command_as_locally(env, tmp_path, signum, code):
    (tmp_path / "long.yaml").write_text(LONG)
    before = served(env, tmp_path)
    run = Fdc("sim", "long.yaml", "-o", "long.h5", cwd=tmp_path, env=env)
    run.wait_for("%")  # the progress bar on the client's terminal: integrating
    assert run.stop(signum) == code
    assert "partial results written to long.h5 (marked incomplete)" in run.err
    with h5py.File(tmp_path / "long.h5") as f:
        assert not f.attrs["complete"] and f.attrs["stop_reason"] == "interrupted"
    assert status(env, tmp_path)["commands_running"] == 0
    assert served(env, tmp_path) == before + 1  # it ran in the server, not here


def _send_command(env: dict, cwd: Path, args: list[str], streams: list[int]) -> socket.socket:
    """A connection to the module's server with `fdc args` sent on it, as the client sends
    it (standard streams `streams`)."""
    from fdc_cli.service.client import connect, send

    sock = connect(status(env, cwd)["socket"], 30)
    request = {"op": "run", "args": args, "argv0": "fdc", "cwd": str(cwd), "env": env,
               "umask": 0o022, "streams": [("utf-8", "strict")] * 3}  # fmt: skip
    send(sock, request, streams)
    return sock


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_as_soon_as_the_command_starts_stops_it(env, tmp_path, signum, code):
    """The client forwards a signal (a Ctrl-C pressed while it connected) the moment it
    learns the pid: the fresh fork, still setting itself up, must act on it."""
    from fdc_cli.service.client import read_line

    (tmp_path / "short.yaml").write_text(SHORT)
    before = served(env, tmp_path)
    with open(os.devnull) as null, open(tmp_path / "out.txt", "w") as out:
        for _ in range(5):
            with _send_command(env, tmp_path, ["sim", "short.yaml", "-o", "run.h5"],
                               [null.fileno(), out.fileno(), out.fileno()]) as sock:  # fmt: skip
                buffer = bytearray()
                line = read_line(sock, buffer)
                assert line.startswith("pid "), line
                os.kill(int(line.split()[1]), signum)
                assert read_line(sock, buffer) == f"exit {code}"
    assert "Traceback" not in (tmp_path / "out.txt").read_text()
    assert served(env, tmp_path) == before + 5


def test_a_request_that_is_not_a_json_object_does_not_end_the_server(env, tmp_path):
    from fdc_cli.service.client import connect

    info = status(env, tmp_path)
    for payload in (b"[1, 2]", b'"run"', b"null", b"{not json"):
        with connect(info["socket"], 30) as sock:
            sock.sendall(len(payload).to_bytes(4, "big") + payload)
            assert sock.recv(4096) == b""  # refused: the connection closes
    after = status(env, tmp_path)
    assert after["running"] and after["pid"] == info["pid"]


def test_a_client_that_dies_takes_its_command_with_it(env, tmp_path):
    (tmp_path / "long.yaml").write_text(LONG)
    client = subprocess.Popen(
        [sys.executable, "-m", "fdc_cli", "sim", "long.yaml", "-o", "long.h5"],
        cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    deadline = time.monotonic() + 60
    while status(env, tmp_path)["commands_running"] == 0:
        assert time.monotonic() < deadline and client.poll() is None
        time.sleep(0.1)
    client.kill()
    client.wait()
    while status(env, tmp_path)["commands_running"]:
        assert time.monotonic() < deadline, "the command lives on without its client"
        time.sleep(0.1)


def test_another_cache_folder_is_another_key_and_runs_locally(env, tmp_path):
    before = served(env, tmp_path)
    other = {**env, "FDC_CACHE_DIR": str(tmp_path / "other-cache")}
    done = fdc("signals", "--json", env=other, cwd=tmp_path)
    assert done.returncode == 0 and json.loads(done.stdout)
    assert not status(other, tmp_path)["running"]
    assert served(env, tmp_path) == before


def test_a_stale_socket_is_removed_and_the_command_runs_locally(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FDC_SERVER_DIR": str(tmp_path / "s")}
    env.pop("FDC_SERVER", None)
    path = Path(status(env, tmp_path)["socket"])
    assert path.parent == tmp_path / "s"  # (not made yet: named all the same)
    path.parent.mkdir(mode=0o700, exist_ok=True)
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as dead:
        dead.bind(str(path))  # a socket file nobody listens on: its server was killed
    done = fdc("signals", "--json", env=env, cwd=tmp_path)
    assert done.returncode == 0 and json.loads(done.stdout)
    assert not path.exists()


def test_stop_ends_the_server(tmp_path, request):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FDC_SERVER_DIR": str(tmp_path / "s")}
    env.pop("FDC_SERVER", None)
    info = start_server(env, tmp_path, request)
    again = fdc("server", "start", env=env, cwd=tmp_path)
    assert again.returncode == 0 and f"already running (pid {info['pid']}" in again.stdout
    done = fdc("server", "stop", env=env, cwd=tmp_path)
    assert done.returncode == 0 and f"stopped (pid {info['pid']})" in done.stdout
    assert _wait_gone([info["pid"]], 5) == []
    assert not Path(info["socket"]).exists() and not status(env, tmp_path)["running"]


def test_an_idle_server_ends_by_itself(tmp_path, request):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FDC_SERVER_DIR": str(tmp_path / "s")}
    env.pop("FDC_SERVER", None)
    info = start_server(env, tmp_path, request, idle_minutes=0.02)  # 1.2 s
    assert info["idle_minutes"] == 0.02
    assert _wait_gone([info["pid"]], 15) == []
    assert not Path(info["socket"]).exists()
