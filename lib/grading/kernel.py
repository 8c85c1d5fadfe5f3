"""The grader's client of one kernel in its sandbox: started through the zygote, driven over
ZeroMQ request by request.

Each grading process copies the student edition once (:func:`edition_copy`: the only files of
the repository a sandbox sees) and starts one zygote for it (:class:`Zygote`, the server of
:mod:`lib.grading.zygote`, which has imported what kernels need). A :class:`Kernel` is one
notebook's kernel: it makes the notebook's operating-system sandbox
(:class:`lib.grading.isolation.Sandbox`, or :class:`lib.grading.isolation.Unisolated`), has
the zygote fork an IPython kernel into it, waits until that kernel has made its ZeroMQ unix
sockets in its own ``/run/kernel`` tmpfs, and only then connects, once, through
``/proc/PID/root``: the client never reconnects (the socket folder is the student's, and a
symbolic link put there would lead a reconnection to a socket of the host), and a message
larger than :data:`MAX_MESSAGE_BYTES` drops the connection instead of filling the grader's
memory.

:meth:`Kernel.execute` runs code until its reply comes on the shell channel, its time runs out
or its output passes a budget (:class:`Outcome`); :meth:`Kernel.interrupt` stops a cell, and
kills the sandbox when the kernel does not answer again. The kernel holds the connection's key,
so it could send anything: a message that does not answer our request is ignored, and output is
only counted (of an error, its name and message are kept):

>>> _output_size("stream", {"text": "hello"}), _output_size("status", {"state": "busy"})
(5, 0)
>>> _error_of({"ename": "ZeroDivisionError", "evalue": "division by zero"})
'ZeroDivisionError: division by zero'
"""

from __future__ import annotations

import atexit
import json
import os
import queue
import secrets
import shutil
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass
from itertools import count
from pathlib import Path

from lib.grading import cgroups, isolation

MAX_MESSAGE_BYTES = 16 * 2**20  # a reply with every answer at its limit is ~11 MB; a kernel
# that sends a message larger than this loses its connection instead of our memory
_INTERRUPT_SECONDS = 3.0  # how long an interrupted cell may take to stop before the kill
_POLL_SECONDS = 0.2
_ONE_THREAD = {  # one thread each: kernels share the cores
    "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
#: What the kernel's environment holds: nothing of the grader's.
KERNEL_ENV = {
    "PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": isolation.INSIDE_HOME,
    "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "TMPDIR": "/tmp", "MPLBACKEND": "agg",
    "MPLCONFIGDIR": "/tmp/matplotlib", "IPYTHONDIR": "/tmp/ipython",
    "JUPYTER_CONFIG_DIR": "/tmp/jupyter", "JUPYTER_DATA_DIR": "/tmp/jupyter-data",
    "JUPYTER_RUNTIME_DIR": "/tmp/jupyter-runtime", "PYDEVD_DISABLE_FILE_VALIDATION": "1",
    "LIB_GRADING_QUIET": "1",  # check() only prints a line: the grader judges afterwards
    **_ONE_THREAD,
}


@dataclass
class Outcome:
    """How one request to the kernel ended (:meth:`Kernel.execute`)."""

    status: str  # "done", "timeout", "output", "died"
    error: str | None = None  # "Name: message" of an exception the cell raised
    reply: dict | None = None  # the shell reply's content, when it came


def _error_of(content: dict) -> str:
    return f"{str(content.get('ename', '?'))[:80]}: {str(content.get('evalue', ''))[:300]}"


def _output_size(msg_type: str, content: dict) -> int:
    if msg_type == "stream":
        return len(str(content.get("text", "")))
    if msg_type in ("execute_result", "display_data", "update_display_data"):
        data = content.get("data") or {}
        return sum(len(str(v)) for v in data.values()) if isinstance(data, dict) else 0
    if msg_type == "error":
        return sum(len(str(line)) for line in content.get("traceback") or [])
    return 0


# ----------------------------------------------------------------------------- the edition
_EDITIONS: dict = {}
_EDITIONS_LOCK = threading.Lock()


def edition_copy(source: Path) -> Path:
    """A private copy of the student edition's files (:data:`lib.grading.edition.
    STUDENT_FILES`, the notebook excepted), made once per process: the sandbox sees this
    folder and nothing else of the repository."""
    from lib.grading.edition import STUDENT_FILES

    key = str(Path(source).resolve())
    with _EDITIONS_LOCK:
        if key not in _EDITIONS:
            folder = Path(tempfile.mkdtemp(prefix="graded-edition-"))
            for name in STUDENT_FILES:
                path = Path(source) / name
                if path.is_file() and not name.endswith(".ipynb"):
                    target = folder / name
                    target.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(path, target)
            folder.chmod(0o755)
            _EDITIONS[key] = folder
        return _EDITIONS[key]


@atexit.register
def _remove_editions():
    for folder in _EDITIONS.values():
        shutil.rmtree(folder, ignore_errors=True)
    _EDITIONS.clear()


_CONTEXT = []


def _context():
    """The zmq context of the kernel clients: a message larger than ``MAX_MESSAGE_BYTES``
    (a flood of output in one piece) drops the connection instead of being read."""
    import zmq

    if not _CONTEXT:
        context = zmq.Context()
        context.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)
        # a few messages buffered, not thousands: a kernel flooding its output channel must
        # not fill the grader's memory (what is dropped is output, which only counts)
        context.setsockopt(zmq.RCVHWM, 16)
        # never reconnect: the kernel's socket folder is the student's, and through
        # /proc/PID/root a symbolic link put there would lead a reconnection to a socket of
        # the host's. The client connects once, after the kernel has made its sockets.
        context.setsockopt(zmq.RECONNECT_IVL, -1)
        _CONTEXT.append(context)
    return _CONTEXT[0]


class Zygote:
    """The kernels' zygote of :mod:`lib.grading.zygote` (one per grading process): it imports
    what kernels need once, from the student edition, and forks each kernel into its
    sandbox."""

    def __init__(self, edition: Path):
        self.edition = Path(edition)
        self.log = tempfile.TemporaryFile()
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": "/nonexistent",
               "MPLBACKEND": "agg", "LANG": "C.UTF-8", **_ONE_THREAD,
               "PYDEVD_DISABLE_FILE_VALIDATION": "1"}  # the preloaded debugger's warning
        self.process = subprocess.Popen(
            [isolation.python_executable(), "-I", "-B", str(ZYGOTE), "--edition",
             str(self.edition)],
            # in the caller's process group, so that killing a grading worker's group ends
            # its zygote too (the kernels have sessions of their own)
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, cwd="/", env=env)

    def alive(self) -> bool:
        return self.process.poll() is None

    def spawn(self, request: dict) -> int:
        """Fork a kernel; its pid. Raises RuntimeError when the zygote cannot."""
        try:
            self.process.stdin.write((json.dumps(request) + "\n").encode())
            self.process.stdin.flush()
            reply = json.loads(self.process.stdout.readline() or b"{}")
        except (OSError, ValueError) as error:
            reply = {"error": str(error)}
        if not isinstance(reply, dict) or "pid" not in reply:
            self.log.seek(0)
            tail = self.log.read().decode(errors="replace").strip()[-300:]
            raise RuntimeError(f"the zygote failed ({reply.get('error', 'no reply')}; {tail})")
        return int(reply["pid"])

    def close(self):
        try:
            self.process.stdin.close()
            self.process.wait(timeout=5)
        except (OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()
        self.log.close()


ZYGOTE = Path(__file__).resolve().parent / "zygote.py"
_ZYGOTES: dict = {}


def _zygote(edition: Path) -> Zygote:
    """The running zygote for this edition (one per process, started on first use)."""
    key = str(edition)
    with _EDITIONS_LOCK:
        zygote = _ZYGOTES.get(key)
        if zygote is None or not zygote.alive():
            if zygote is not None:
                zygote.close()
            zygote = _ZYGOTES[key] = Zygote(edition)
        return zygote


@atexit.register
def _close_zygotes():
    for zygote in _ZYGOTES.values():
        zygote.close()
    _ZYGOTES.clear()


_NAMES = count()


class Kernel:
    """One kernel in its sandbox, driven request by request."""

    def __init__(self, edition: Path, limits: isolation.Limits, cpu_seconds: int,
                 isolate: bool, output: int = 10_000_000):
        kind = isolation.Sandbox if isolate else isolation.Unisolated
        self.output = output
        self.edition = edition
        self.sandbox = kind(edition, limits, dict(KERNEL_ENV),
                            name=f"{cgroups.cgroup_prefix()}{os.getpid()}-{next(_NAMES)}")
        self.limits, self.cpu_seconds = limits, cpu_seconds
        self.client = None

    @property
    def pid(self):
        return self.sandbox.pid

    def start(self, timeout: float) -> str | None:
        """Start the kernel; None, or why it did not start."""
        from jupyter_client import BlockingKernelClient

        ports = {"shell_port": 1, "iopub_port": 2, "stdin_port": 3, "control_port": 4,
                 "hb_port": 5}
        info = {"transport": "ipc", "ip": f"{isolation.INSIDE_KERNEL}/k", **ports,
                "key": secrets.token_hex(32), "signature_scheme": "hmac-sha256",
                "kernel_name": ""}
        connection = f"{isolation.INSIDE_KERNEL}/connection.json"
        limits = self.limits
        try:
            zygote = _zygote(self.edition)
            self.sandbox.start({connection: json.dumps(info).encode()})
            self.sandbox.watch(zygote.spawn(self.sandbox.kernel_request(
                connection, limits.address_space or limits.memory, self.cpu_seconds,
                limits.file_size, self.output + 1)))  # one past ours: the runner names it
        except (RuntimeError, OSError, ValueError, cgroups.CgroupError) as error:
            return f"the sandbox could not be started: {error}"
        if not self._sockets_made(ports, timeout):
            return f"the kernel did not make its sockets within {timeout:g} s: " \
                   f"{self.sandbox.messages()}"
        self.client = BlockingKernelClient(context=_context())
        self.client.load_connection_info(
            {**info, "ip": self.sandbox.host_path(f"{isolation.INSIDE_KERNEL}/k")})
        self.client.start_channels(hb=False)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if not self.alive():
                return f"the kernel died while starting: {self.sandbox.messages()}"
            self.client.kernel_info()
            try:
                self.client.get_shell_msg(timeout=0.25)
                self.client.get_iopub_msg(timeout=0.25)  # iopub is connected too
                return None
            except queue.Empty:
                continue
        return f"the kernel did not start within {timeout:g} s: {self.sandbox.messages()}"

    def _sockets_made(self, ports: dict, timeout: float) -> bool:
        """Wait until the kernel has bound every socket (before any student code runs)."""
        paths = [self.sandbox.host_path(f"{isolation.INSIDE_KERNEL}/k-{port}")
                 for port in ports.values()]
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(os.path.exists(path) for path in paths):
                return True
            if not self.alive():
                return False
            time.sleep(0.002)
        return False

    def alive(self) -> bool:
        return self.sandbox.alive()

    def execute(self, code: str, seconds: float, output_budget: float,
                user_expressions: dict | None = None) -> tuple[Outcome, int]:
        """Run ``code``; return how it ended (with the shell reply) and how much output it
        made. Stops waiting at ``seconds`` or when the output exceeds ``output_budget``.

        The request is done when its reply comes on the shell channel (which carries the
        error's name and message too). The output channel is read meanwhile only to count the
        output: it may drop messages when a kernel floods it, so nothing waits on it."""
        import zmq

        deadline = time.monotonic() + seconds
        msg_id = self.client.execute(code, silent=False, store_history=False,
                                     allow_stdin=False, stop_on_error=False,
                                     user_expressions=user_expressions or {})
        shell, iopub = self.client.shell_channel, self.client.iopub_channel
        poller = zmq.Poller()
        poller.register(shell.socket, zmq.POLLIN)
        poller.register(iopub.socket, zmq.POLLIN)
        size, error = 0, None
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return Outcome("timeout", error), size
            ready = dict(poller.poll(int(min(_POLL_SECONDS, remaining) * 1000) + 1))
            if not ready:
                if not self.alive():
                    return Outcome("died", error), size
                continue
            if iopub.socket in ready:
                kind, content = self._message(iopub, msg_id)
                size += _output_size(kind, content) if kind else 0
                if kind == "error":
                    error = _error_of(content)
                if size > output_budget:
                    return Outcome("output", error), size
            if shell.socket in ready:
                kind, content = self._message(shell, msg_id)
                if kind == "execute_reply":
                    if content.get("status") == "error":
                        error = _error_of(content)
                    return Outcome("done", error, content), size

    @staticmethod
    def _message(channel, msg_id) -> tuple[str | None, dict]:
        """One message of ``channel`` if it answers ``msg_id``: (type, content); else
        (None, {}). The kernel holds the key, so it could send anything: nothing is assumed."""
        try:
            msg = channel.get_msg(timeout=0)
        except queue.Empty:
            return None, {}
        except Exception:  # a message that does not even deserialize: not ours to read
            return None, {}
        parent = msg.get("parent_header") if isinstance(msg, dict) else None
        if not isinstance(parent, dict) or parent.get("msg_id") != msg_id:
            return None, {}
        content = msg.get("content")
        return str(msg.get("msg_type")), content if isinstance(content, dict) else {}

    def interrupt(self) -> bool:
        """Interrupt the running cell; True if the kernel answers again, False after a kill.
        The answer awaited is the shell channel's reply to a ``pass``: the output channel may
        be flooded, or have dropped a message too large to read."""
        self.sandbox.interrupt()
        try:
            msg_id = self.client.execute("pass", store_history=False, stop_on_error=False)
        except Exception:
            self.close()
            return False
        deadline = time.monotonic() + _INTERRUPT_SECONDS
        while self.alive() and time.monotonic() < deadline:
            try:
                reply = self.client.get_shell_msg(timeout=_POLL_SECONDS)
            except queue.Empty:
                continue
            except Exception:
                continue
            if isinstance(reply, dict) and \
                    (reply.get("parent_header") or {}).get("msg_id") == msg_id:
                return True
        self.close()
        return False

    def close(self) -> list[int]:
        if self.client is not None:
            self.client.stop_channels()
            self.client = None
        return self.sandbox.close()
