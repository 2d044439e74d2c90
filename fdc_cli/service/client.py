"""A command sent to the warm server: argv, folder, environment and the three standard streams
(their file descriptors, SCM_RIGHTS); the server's fork runs it, this process forwards the
signals it gets and exits with the command's status. Standard library only."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import sys

from .key import any_socket, server_paths

CONNECT_TIMEOUT = 0.5  # [s] a server that does not take the connection by then is not used
START_TIMEOUT = 5.0  # [s] for the server to answer a status or stop request
PID_TIMEOUT = 30.0  # [s] until the server says which process runs the command
FORWARDED = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
OFF = ("0", "off", "no", "false")


def connect(path: str, timeout: float = CONNECT_TIMEOUT) -> socket.socket:
    """A connection to the server at `path`; a socket file nobody listens on is removed."""
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.settimeout(timeout)
    try:
        before = os.lstat(path).st_ino
        sock.connect(path)
    except ConnectionRefusedError:  # a stale socket: its server is gone
        sock.close()
        with contextlib.suppress(OSError):
            if os.lstat(path).st_ino == before:  # (not a new server's meanwhile)
                os.unlink(path)
        raise
    except OSError:
        sock.close()
        raise
    return sock


def send(sock: socket.socket, message: dict, fds: list[int] = ()) -> None:
    """One JSON message, its length first (the descriptors ride along with its first byte)."""
    data = json.dumps(message).encode()
    data = len(data).to_bytes(4, "big") + data
    sent = socket.send_fds(sock, [data], list(fds))
    if sent < len(data):  # (a large environment may not go in one piece)
        sock.sendall(data[sent:])


def read_line(sock: socket.socket, buffer: bytearray) -> str | None:
    """The next line the server sends (None: the connection ended first)."""
    while b"\n" not in buffer:
        chunk = sock.recv(4096)
        if not chunk:
            return None
        buffer += chunk
    line, _, rest = bytes(buffer).partition(b"\n")
    buffer[:] = rest
    return line.decode()


def ask(message: dict) -> dict | None:
    """Send the server of this environment a request (status, stop) and return its answer;
    None when no server answers."""
    paths = server_paths()
    if paths is None:
        return None
    try:
        with connect(paths["socket"], START_TIMEOUT) as sock:
            send(sock, message)
            line = read_line(sock, bytearray())
            return json.loads(line) if line else None
    except (OSError, ValueError):
        return None


def wanted(args: list[str]) -> bool:
    """Whether a command line may go to a server: FDC_SERVER is not off, and it is a command
    (not `fdc server ...`, not a bare `fdc` or `fdc --help`)."""
    if os.environ.get("FDC_SERVER", "").strip().lower() in OFF:
        return False
    return bool(args) and not args[0].startswith("-") and args[0] != "server"


def run_in_server(args: list[str]) -> int | None:
    """Run `fdc args` in the warm server of this environment and return its exit status;
    None when there is none (or it cannot take the command): run it here."""
    if not wanted(args) or None in (sys.stdin, sys.stdout, sys.stderr) or not any_socket():
        return None
    paths = server_paths()
    if paths is None or not os.path.exists(paths["socket"]):
        return None
    try:
        sock = connect(paths["socket"])
    except OSError:
        return None
    with sock:
        return _run(sock, args)


def _request(args: list[str]) -> dict:
    umask = os.umask(0o022)
    os.umask(umask)
    streams = [(s.encoding, s.errors) for s in (sys.stdin, sys.stdout, sys.stderr)]
    affinity = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None
    return {
        "op": "run", "args": args, "argv0": sys.argv[0], "cwd": os.getcwd(),
        "env": dict(os.environ), "umask": umask, "streams": streams, "affinity": affinity,
    }  # fmt: skip


class _Forward:
    """While in use, the signals this process gets go to the command's process (held until
    its pid is known)."""

    def __init__(self) -> None:
        self.pid: int | None = None
        self.pending: list[int] = []
        self.previous: dict = {}

    def __call__(self, signum, frame) -> None:
        if self.pid is None:
            self.pending.append(signum)
        else:
            with contextlib.suppress(ProcessLookupError):  # it ended meanwhile
                os.kill(self.pid, signum)

    def to(self, pid: int) -> None:
        self.pid = pid
        for signum in self.pending:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signum)

    def __enter__(self) -> _Forward:
        for signum in FORWARDED:
            if signal.getsignal(signum) is not signal.SIG_IGN:
                self.previous[signum] = signal.signal(signum, self)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)


def _run(sock: socket.socket, args: list[str]) -> int | None:
    """Send the command, forward signals to the process running it, return its status; None
    when the server ended the connection before starting it (run it here). Once the request
    is sent the command never runs here otherwise: the server may have started it."""
    buffer = bytearray()
    with _Forward() as forward:
        try:
            for stream in (sys.stdout, sys.stderr):
                stream.flush()
            send(sock, _request(args), [0, 1, 2])
        except (OSError, ValueError):  # the server ended first: it cannot have started it
            return None
        try:
            sock.settimeout(PID_TIMEOUT)
            line = read_line(sock, buffer)
        except TimeoutError:
            print(f"fdc: error: the fdc server did not start the command within "
                  f"{PID_TIMEOUT:g} s; FDC_SERVER=0 runs commands without it",
                  file=sys.stderr)  # fmt: skip
            return 1  # (the connection closes: a server that gets to it now does not start it)
        except OSError:  # reset: the server ended without starting it
            line = None
        if line is None or not line.startswith("pid "):  # not started (a stopping server)
            if forward.pending:  # interrupted meanwhile: nothing to run
                print("fdc: error: interrupted", file=sys.stderr)
                return 128 + forward.pending[0]
            return None
        forward.to(int(line.split()[1]))
        try:
            sock.settimeout(None)
            line = read_line(sock, buffer) or ""
        except OSError:
            line = ""
    if not line.startswith("exit "):
        print("fdc: error: the fdc server ended before the command did", file=sys.stderr)
        return 1
    return int(line.split()[1])
