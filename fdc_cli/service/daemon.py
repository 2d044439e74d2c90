"""The warm server: a process with fdc imported and its serial kernels loaded that listens on
a Unix socket and runs each command in a fork of itself.

    Server(run, paths, idle_seconds).serve()    # until stopped or idle

The parent only accepts, forks and reaps: a child per command takes the client's standard
streams, folder, environment and umask, runs `run(args)` and exits with its status, which the
parent sends back. A client that goes away (its connection closes) gets its command stopped
with SIGTERM; a child whose server dies gets SIGTERM too (Linux). Nothing a command does
reaches the next one: each starts from the same preloaded parent.
"""

from __future__ import annotations

import atexit
import contextlib
import io
import json
import os
import select
import signal
import socket
import struct
import sys
import time
from collections.abc import Callable

from ..batch.lifetime import parent_death_signal
from ..formats.interrupts import Terminated
from .client import connect

REQUEST_TIMEOUT = 2.0  # [s] for a client to send its request once connected
MAX_REQUEST = 1 << 22  # bytes: argv and environment
STOPS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
#: held across fork(): the child resets their handlers before it can get one
HELD = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGCHLD)


def log(message: str) -> None:
    print(f"{time.strftime('%Y-%m-%d %H:%M:%S')} {message}", file=sys.stderr, flush=True)


def receive(conn: socket.socket) -> tuple[dict, list[int]]:
    """A client's message (its length first) and the file descriptors sent with it."""
    data, fds, _, _ = socket.recv_fds(conn, 65536, 3)
    data = bytearray(data)
    if len(data) < 4:
        raise ValueError("no request")
    size = int.from_bytes(data[:4], "big")
    if size > MAX_REQUEST:
        raise ValueError("request too large")
    while len(data) < 4 + size:
        chunk = conn.recv(65536)
        if not chunk:
            raise ValueError("request cut short")
        data += chunk
    return json.loads(data[4 : 4 + size]), fds


def _still_open(conn: socket.socket) -> bool:
    """Whether the client's end of `conn` is still open (it may have sent nothing more)."""
    timeout = conn.gettimeout()
    conn.setblocking(False)
    try:
        return conn.recv(1, socket.MSG_PEEK) != b""
    except BlockingIOError:
        return True
    except OSError:
        return False
    finally:
        conn.settimeout(timeout)


def peer_uid(conn: socket.socket) -> int:
    credentials = conn.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED, struct.calcsize("3i"))
    return struct.unpack("3i", credentials)[2]


def listen(path: str) -> socket.socket:
    """A socket listening at `path`, unless a server answers there (OSError); a stale
    socket file is replaced.

    The socket is bound and listening under a temporary name and only then linked to `path`
    (a link, unlike a rename, never replaces a file: of two servers starting at once, one
    gets `path`): a client never finds a socket that refuses it because it is not listening
    yet, which it would take for a stale one and remove."""
    temporary = f"{path}.{os.getpid()}"
    with contextlib.suppress(FileNotFoundError):
        os.unlink(temporary)
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        listener.bind(temporary)
        os.chmod(temporary, 0o600)  # (its folder is closed to others already)
        listener.listen(16)
        try:
            os.link(temporary, path)
        except FileExistsError:
            try:
                connect(path).close()  # removes a stale socket file
            except OSError:
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(path)
                os.link(temporary, path)
            else:
                raise OSError(f"a server listens on {path} already") from None
    except BaseException:
        listener.close()
        raise
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
    return listener


class Server:
    """Accept commands on `paths["socket"]` until stopped, or idle for `idle_seconds`."""

    def __init__(self, run: Callable[[list[str]], int], paths: dict, idle_seconds: float):
        self.run, self.paths, self.idle_seconds = run, paths, idle_seconds
        self.started = time.time()
        self.last_active = time.monotonic()
        self.jobs: dict[int, socket.socket | None] = {}  # child pid -> its client's connection
        self.served = 0
        self.stopping = False
        self.listener: socket.socket | None = None
        self.wakeup = socket.socketpair()

    def info(self) -> dict:
        return {
            "running": True, "pid": os.getpid(), "socket": self.paths["socket"],
            "log": self.paths["log"], "started": time.strftime(
                "%Y-%m-%dT%H:%M:%S%z", time.localtime(self.started)),
            "idle_minutes": self.idle_seconds / 60, "commands_served": self.served,
            "commands_running": len(self.jobs),
        }  # fmt: skip

    def serve(self) -> None:
        for sock in self.wakeup:
            sock.setblocking(False)
        signal.set_wakeup_fd(self.wakeup[1].fileno())
        signal.signal(signal.SIGCHLD, lambda signum, frame: None)
        for signum in STOPS:
            signal.signal(signum, self._stop)
        self.listener = listen(self.paths["socket"])
        log(f"listening on {self.paths['socket']} (pid {os.getpid()})")
        try:
            while self.jobs or not (self.stopping or self._idle()):
                self._step()
        finally:
            self._close_listener()
            log("stopped")

    def _idle(self) -> bool:
        return not self.jobs and time.monotonic() - self.last_active > self.idle_seconds

    def _stop(self, signum=None, frame=None) -> None:
        self.stopping = True

    def _close_listener(self) -> None:
        if self.listener is not None:
            self.listener.close()
            self.listener = None
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self.paths["socket"])

    def _step(self) -> None:
        """Wait for a connection, a client gone, a child ended or a signal; act on it."""
        if self.stopping:
            self._close_listener()
        timeout = None
        if not self.jobs:
            timeout = max(0.0, self.idle_seconds - (time.monotonic() - self.last_active))
        watched = [self.wakeup[0], *(c for c in self.jobs.values() if c is not None)]
        if self.listener is not None:
            watched.append(self.listener)
        ready, _, _ = select.select(watched, [], [], timeout)
        for sock in ready:
            if sock is self.listener:
                self._accept()
            elif sock is self.wakeup[0]:
                self._drain_wakeup()
            else:
                self._client_gone(sock)
        self._reap()

    def _drain_wakeup(self) -> None:
        try:
            while self.wakeup[0].recv(512):
                pass
        except BlockingIOError:
            pass

    def _accept(self) -> None:
        conn, _ = self.listener.accept()
        fds: list[int] = []
        try:
            conn.settimeout(REQUEST_TIMEOUT)
            if peer_uid(conn) != os.getuid():
                raise ValueError("another user")
            request, fds = receive(conn)
            if not isinstance(request, dict):
                raise ValueError("not a JSON object")
            if request.get("op") == "run" and len(fds) == 3 and not self.stopping:
                if not _still_open(conn):  # its client gave up waiting: it must not run
                    raise ValueError("client gone before its command started")
                self._fork(conn, request, fds)
                return
            self._answer(conn, request.get("op"))
        except (OSError, ValueError) as exc:
            log(f"request refused: {exc}")
        except Exception as exc:  # one bad request never ends the server
            log(f"request failed: {exc!r}")
        finally:
            for fd in fds:
                os.close(fd)
        conn.close()

    def _answer(self, conn: socket.socket, op: str | None) -> None:
        if op == "stop":
            log("stop requested")
            self._stop()
        conn.sendall(json.dumps(self.info()).encode() + b"\n")

    def _fork(self, conn: socket.socket, request: dict, fds: list[int]) -> None:
        server_pid = os.getpid()
        held = signal.pthread_sigmask(signal.SIG_BLOCK, HELD)
        try:
            pid = os.fork()
            if pid == 0:
                self._child(conn, request, fds, server_pid, held)  # never returns
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, held)
        self.jobs[pid] = conn
        self.served += 1
        self.last_active = time.monotonic()
        try:
            conn.sendall(f"pid {pid}\n".encode())
        except OSError:
            self._client_gone(conn)
        for fd in fds:
            os.close(fd)
        fds.clear()

    def _client_gone(self, conn: socket.socket) -> None:
        """The client's connection closed (or sent what it should not): stop its command."""
        for pid, job in self.jobs.items():
            if job is conn:
                log(f"client of {pid} gone: stopping it")
                self.jobs[pid] = None
                conn.close()
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, signal.SIGTERM)
                return

    def _reap(self) -> None:
        """Send each ended child's exit status to its client."""
        for pid in list(self.jobs):
            done, status = os.waitpid(pid, os.WNOHANG)
            if not done:
                continue
            code = os.waitstatus_to_exitcode(status)
            conn = self.jobs.pop(pid)
            self.last_active = time.monotonic()
            if conn is not None:
                with contextlib.suppress(OSError):
                    conn.sendall(f"exit {code if code >= 0 else 128 - code}\n".encode())
                conn.close()

    def _child(self, conn, request: dict, fds: list[int], server_pid: int, held) -> None:
        """In the fork: become the client's process, run its command, exit with its status.

        The signals a command gets (the client forwards them as soon as it knows this pid)
        are blocked until their handlers are those of a fresh process: Ctrl-C raises
        KeyboardInterrupt, SIGTERM and SIGHUP end the process (until fdc's main() handles
        SIGTERM), SIGCHLD is ignored."""
        code = 1
        try:
            try:
                signal.set_wakeup_fd(-1)
                signal.signal(signal.SIGINT, signal.default_int_handler)
                for signum in (signal.SIGTERM, signal.SIGHUP, signal.SIGCHLD):
                    signal.signal(signum, signal.SIG_DFL)
            finally:
                signal.pthread_sigmask(signal.SIG_SETMASK, held)
            for sock in (*self.wakeup, self.listener, conn, *self.jobs.values()):
                if sock is not None:
                    sock.close()
            parent_death_signal(signal.SIGTERM)
            if os.getppid() != server_pid:  # the server died before the above was in place
                code = 128 + signal.SIGTERM
                return
            adopt(request, fds)
            code = self.run(request["args"])
        except KeyboardInterrupt as exc:  # before fdc's main() handles it: as a fresh process
            code = 128 + (signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)
            with contextlib.suppress(Exception):
                print("fdc: error: interrupted", file=sys.stderr)
        except BaseException:  # the child ends here, whatever happened
            import traceback

            traceback.print_exc()
        finally:
            try:  # a late signal must not keep this fork from ending here
                signal.pthread_sigmask(signal.SIG_BLOCK, HELD)
                atexit._run_exitfuncs()
                for stream in (sys.stdout, sys.stderr):
                    with contextlib.suppress(OSError, ValueError):
                        stream.flush()
            finally:
                os._exit(code)


def adopt(request: dict, fds: list[int]) -> None:
    """Take the client's standard streams, folder, environment (time zone and unbuffered
    output included), umask and CPU affinity."""
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    for target, fd in enumerate(fds):
        os.dup2(fd, target)
        os.close(fd)
    os.environ.clear()
    os.environ.update(request["env"])
    time.tzset()
    (in_enc, in_err), (out_enc, out_err), (err_enc, err_err) = request["streams"]
    # the process's standard streams, as Python makes them: stdout line-buffered on a
    # terminal, stderr always; both unbuffered with PYTHONUNBUFFERED (python -u)
    sys.stdin = sys.__stdin__ = open(0, encoding=in_enc, errors=in_err, closefd=False)  # noqa: SIM115
    if os.environ.get("PYTHONUNBUFFERED"):
        sys.stdout = sys.__stdout__ = _unbuffered(1, out_enc, out_err)
        sys.stderr = sys.__stderr__ = _unbuffered(2, err_enc, err_err)
    else:
        sys.stdout = sys.__stdout__ = open(1, "w", encoding=out_enc, errors=out_err, closefd=False)  # noqa: SIM115
        sys.stderr = sys.__stderr__ = open(2, "w", 1, err_enc, err_err, closefd=False)  # noqa: SIM115
    sys.argv = [request["argv0"], *request["args"]]
    os.chdir(request["cwd"])
    os.umask(request["umask"])
    if request.get("affinity") and hasattr(os, "sched_setaffinity"):
        with contextlib.suppress(OSError, ValueError):  # (CPUs the server may not use)
            os.sched_setaffinity(0, request["affinity"])


def _unbuffered(fd: int, encoding: str, errors: str) -> io.TextIOWrapper:
    """A text stream on `fd` as `python -u` makes it: no buffer below, written through."""
    raw = open(fd, "wb", buffering=0, closefd=False)  # noqa: SIM115
    return io.TextIOWrapper(raw, encoding, errors, write_through=True)
