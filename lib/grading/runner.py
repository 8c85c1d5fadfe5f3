"""Run one submitted notebook in a fresh, sandboxed kernel and take its answers out.

:func:`run_submission` starts a fresh IPython kernel for the notebook in an operating-system
sandbox (:mod:`lib.grading.isolation`: its own user, PID, IPC, mount and network namespaces; a
read-only view of the student edition only; private size-limited tmpfs mounts; a cgroup
capping its memory, processes and CPU; a seccomp filter), forked by the process's zygote
(:mod:`lib.grading.zygote`), which has imported what kernels need once. The notebook file
itself never enters the sandbox: the runner reads its code cells and sends them one at a
time, enforcing a time limit per cell and per notebook and a limit on the output.

**The answers travel out of band.** After every cell (whether or not it names an answer — a
cell can set ``globals()["answer_" + k]``), the runner sends a request of its own whose
``user_expressions`` the kernel evaluates and returns in its reply on the shell channel: each
answer variable as wire text (:func:`lib.grading.wire.dumps`), one expression per answer, each
with its own size limit (:data:`MAX_ANSWER_CHARS`). Nothing goes through the student's
standard output, which the student owns (``sys.stdout = sys.__stdout__`` changes nothing), and
nothing is charged to the student's output budget. What the kernel returns is only text: the
runner does not parse it (:class:`Submission` holds ``texts``); the judge does, under its own
limits (:mod:`lib.grading.judge`). A submission that tampers with its own read-out can change
only its own answers' text, which must still pass the checker.

A cell that raises is recorded (the exception's name and message) and the next cell runs, so
later answers still count. A cell that runs too long or prints too much stops the notebook:
the kernel is interrupted (and the sandbox killed if it ignores the interrupt). Since the
answers are read after every cell, a kernel that dies later keeps the answers it had. The
result is a :class:`Submission`; nothing here raises for a bad notebook.
"""

from __future__ import annotations

import ast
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
from dataclasses import dataclass, field
from itertools import count
from pathlib import Path

from lib.grading import isolation
from lib.grading.zygote import OUTPUT_CAPPED
from lib.homework import PARTS

ROOT = Path(__file__).resolve().parents[2]
#: The variables a submission must define, one per part.
ANSWER_NAMES = tuple(f"answer_{p.key}" for p in PARTS)
MAX_NOTEBOOK_BYTES = 50 * 2**20
#: The longest answer text taken out of a kernel (the wire parser's own limit: a longer one
#: could not be read anyway). A longer answer costs only itself: the others still come out.
MAX_ANSWER_CHARS = 1_000_000
MAX_MESSAGE_BYTES = 16 * 2**20  # a reply with every answer at its limit is ~11 MB; a kernel
# that sends a message larger than this loses its connection instead of our memory
_READ_OUT_SECONDS = 10.0  # for one read-out of the answers (our request, not the student's)
#: All the read-outs after cells together, per notebook: answers that are slow to print (a
#: student's own sympy class, say) cannot make a notebook cost more than this on top of its
#: own time limit. Past it, the answers are read once more at the end only.
READ_OUT_BUDGET = 30.0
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
class Submission:
    """What running one notebook gave. Every name of :data:`ANSWER_NAMES` is a key of exactly
    one of ``texts`` (the answer as wire text, :func:`lib.grading.wire.dumps`, not yet parsed:
    parsing untrusted text is the judge's job, under its own limits) and ``reasons`` (why
    there is none)."""

    student_id: str
    texts: dict = field(default_factory=dict)
    reasons: dict = field(default_factory=dict)
    errors: list = field(default_factory=list)  # readable, one line each, in order
    elapsed: float = 0.0
    isolated: bool = True


@dataclass
class _Outcome:
    status: str  # "done", "timeout", "output", "died"
    error: str | None = None  # "Name: message" of an exception the cell raised
    reply: dict | None = None  # the shell reply's content, when it came


def _snippet(source: str) -> str:
    line = next((s.strip() for s in source.splitlines() if s.strip()), "")
    return line if len(line) <= 50 else line[:47] + "..."


def read_out_expression(name: str) -> str:
    """The expression the kernel evaluates to hand out ``name``: its wire text, or ``(n,)``
    when that text has ``n`` characters, more than :data:`MAX_ANSWER_CHARS`. A dict kept in
    the kernel's namespace caches the text of sympy objects already sent (they are
    immutable), so reading unchanged answers after every cell costs little."""
    return (f"(_grader_text if len(_grader_text := __import__('lib.grading.wire', "
            f"fromlist=['dumps']).dumps({name}, globals().setdefault('_grader_cache', {{}})))"
            f" <= {MAX_ANSWER_CHARS} else (len(_grader_text),))")


def parse_read_out(value) -> dict:
    """One ``user_expressions`` entry of a reply, as a read-out entry: ``{"text": ...}``,
    ``{"missing": True}``, ``{"error": why}``. The kernel is untrusted: anything that is not
    exactly what :func:`read_out_expression` makes is an error, never an exception."""
    if not isinstance(value, dict):
        return {"error": "the kernel's reply was not readable"}
    if value.get("status") != "ok":
        name = str(value.get("ename", "?"))[:80]
        if name == "NameError":
            return {"missing": True}
        return {"error": f"{name}: {str(value.get('evalue', ''))[:300]}"}
    data = value.get("data")
    text = data.get("text/plain") if isinstance(data, dict) else None
    if not isinstance(text, str) or len(text) > 2 * MAX_ANSWER_CHARS + 100:
        return {"error": "the kernel's reply was not readable"}
    try:
        node = ast.parse(text, mode="eval").body
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return {"error": "the kernel's reply was not readable"}
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return {"text": node.value}
    if isinstance(node, ast.Tuple) and len(node.elts) == 1 \
            and isinstance(node.elts[0], ast.Constant) and type(node.elts[0].value) is int:
        return {"error": f"too large: its text has {node.elts[0].value:,} characters "
                         f"(at most {MAX_ANSWER_CHARS:,}); simplify it"}
    return {"error": "the kernel's reply was not readable"}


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


def _edition_copy(source: Path) -> Path:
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


class _Kernel:
    """One kernel in its sandbox, driven request by request."""

    def __init__(self, edition: Path, limits: isolation.Limits, cpu_seconds: int,
                 isolate: bool, output: int = 10_000_000):
        kind = isolation.Sandbox if isolate else isolation.Unisolated
        self.output = output
        self.edition = edition
        self.sandbox = kind(edition, limits, dict(KERNEL_ENV),
                            name=f"{isolation.cgroup_prefix()}{os.getpid()}-{next(_NAMES)}")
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
        except (RuntimeError, OSError, ValueError, isolation.CgroupError) as error:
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
                user_expressions: dict | None = None) -> tuple[_Outcome, int]:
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
                return _Outcome("timeout", error), size
            ready = dict(poller.poll(int(min(_POLL_SECONDS, remaining) * 1000) + 1))
            if not ready:
                if not self.alive():
                    return _Outcome("died", error), size
                continue
            if iopub.socket in ready:
                kind, content = self._message(iopub, msg_id)
                size += _output_size(kind, content) if kind else 0
                if kind == "error":
                    error = _error_of(content)
                if size > output_budget:
                    return _Outcome("output", error), size
            if shell.socket in ready:
                kind, content = self._message(shell, msg_id)
                if kind == "execute_reply":
                    if content.get("status") == "error":
                        error = _error_of(content)
                    return _Outcome("done", error, content), size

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


def _read_cells(path: Path) -> tuple[list[tuple[int, str]] | None, str | None]:
    """The notebook's code cells as (1-based cell number, source), or why it cannot be read."""
    import nbformat

    try:
        size = path.stat().st_size
        if size > MAX_NOTEBOOK_BYTES:
            return None, f"not graded: the file is {size / 2**20:.0f} MB (at most " \
                         f"{MAX_NOTEBOOK_BYTES // 2**20} MB)"
        notebook = nbformat.reads(path.read_text(encoding="utf-8"), as_version=4)
        cells = []
        for number, cell in enumerate(notebook.get("cells", []), 1):
            if cell.get("cell_type") != "code":
                continue
            source = cell.get("source", "")
            source = "".join(source) if isinstance(source, list) else source
            if not isinstance(source, str):
                return None, f"not a notebook: cell {number}'s source is not text"
            cells.append((number, source))
        return cells, None
    except Exception as error:  # nbformat raises many kinds for a file that is not a notebook
        return None, f"not a notebook: {path.name} could not be read as one " \
                     f"({type(error).__name__}: {str(error)[:200]})"


def run_submission(path, *, timeout: float = 120.0, cell_timeout: float = 60.0,
                   max_output_bytes: int = 10_000_000, memory_bytes: int = 2 * 2**30,
                   startup_timeout: float = 60.0, edition: Path | None = None,
                   isolate: bool = True, on_kernel=None) -> Submission:
    """Run the notebook at ``path`` and take its answers out.

    ``timeout`` bounds the student's cells together, ``cell_timeout`` each cell (seconds);
    ``max_output_bytes`` their output together; ``memory_bytes`` all the memory of the
    kernel's sandbox (its cgroup: the kernel, what it starts, its tmpfs files). ``edition``
    is a folder laid out like the student edition whose files the kernel may import (the
    repository by default). ``isolate=False`` runs the kernel without the sandbox (the
    grader's ``--unsafe-no-isolation``). ``on_kernel(pid)`` is called when the kernel has
    started (``pid`` as the host sees it).
    """
    for name, value in (("timeout", timeout), ("cell_timeout", cell_timeout),
                        ("max_output_bytes", max_output_bytes), ("memory_bytes", memory_bytes),
                        ("startup_timeout", startup_timeout)):
        if not value > 0:
            raise ValueError(f"run_submission: {name} must be positive, got {value!r}")
    start = time.monotonic()
    path = Path(path)
    result = Submission(student_id=path.stem, isolated=isolate)
    cells, problem = _read_cells(path)
    if problem:
        result.errors.append(problem)
        result.reasons = {name: problem for name in ANSWER_NAMES}
        result.elapsed = time.monotonic() - start
        return result
    kernel = None
    try:
        limits = isolation.Limits(memory=int(memory_bytes),
                                  address_space=int(memory_bytes) - 64 * 2**20)
        kernel = _Kernel(_edition_copy(Path(edition) if edition else ROOT), limits,
                         cpu_seconds=int(timeout + startup_timeout + 30), isolate=isolate,
                         output=max_output_bytes)
        _run(kernel, cells, result, timeout, cell_timeout, max_output_bytes, startup_timeout,
             on_kernel)
    except Exception as error:  # the grader's own failure: reported, never raised
        result.errors.append(f"the grader could not run the notebook: "
                             f"{type(error).__name__}: {str(error)[:300]}")
        for name in ANSWER_NAMES:
            if name not in result.texts:
                result.reasons.setdefault(name, "not graded: the grader failed (see errors)")
    finally:
        if kernel is not None:
            left = kernel.close()
            if left:
                result.errors.append(f"the grader could not end processes {left} of this "
                                     "notebook's sandbox")
    result.elapsed = time.monotonic() - start
    return result


def _run(kernel, cells, result, timeout, cell_timeout, max_output_bytes, startup_timeout,
         on_kernel):
    problem = kernel.start(startup_timeout)
    if on_kernel and kernel.pid:
        on_kernel(kernel.pid)
    entries: dict = {}  # the latest read-out entry of each answer
    if problem:
        result.errors.append(problem)
        _finish(result, entries, problem, {})
        return
    deadline = time.monotonic() + timeout
    output = 0
    stopped = None  # why the notebook stopped early, if it did
    unrun: dict = {}  # answer name -> the first cell that assigns it and was not run
    alive, read_out_time = True, 0.0
    for index, (number, source) in enumerate(cells):
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            stopped = f"the notebook's time limit of {timeout:g} s ran out before cell {number}"
            result.errors.append(stopped)
            _mark_unrun(cells[index:], unrun)
            break
        seconds = min(cell_timeout, remaining)
        outcome, size = kernel.execute(source, seconds, max_output_bytes - output)
        output += size
        where = f"cell {number} `{_snippet(source)}`"
        if outcome.status == "done" and OUTPUT_CAPPED in (outcome.error or ""):
            outcome.status = "output"  # the kernel refused the rest at its source
        if outcome.error and outcome.status != "output":
            result.errors.append(f"{where}: {outcome.error}")
        if outcome.status == "done":
            if read_out_time > READ_OUT_BUDGET:
                continue  # the answers are read at the end
            began = time.monotonic()
            alive, ok = _read_out(kernel, entries, result)
            read_out_time += time.monotonic() - began
            if read_out_time > READ_OUT_BUDGET:
                result.errors.append(f"reading the answers out after each cell took more "
                                     f"than {READ_OUT_BUDGET:g} s; they are read at the end")
            if not alive:
                stopped = "the kernel died while the answers were read out"
                _mark_unrun(cells[index + 1:], unrun)
                break
            continue
        _mark_unrun(cells[index:], unrun)
        if outcome.status == "died":
            stopped = f"the kernel died in {where} (os._exit? a crash? out of memory?)"
            if kernel.sandbox.memory_events().get("oom_kills"):
                stopped = (f"the kernel was killed in {where}: the notebook used more than "
                           f"its memory limit ({kernel.limits.memory // 2**20} MB)")
            alive = False
        elif outcome.status == "timeout" and seconds < cell_timeout:
            stopped = f"the notebook's time limit of {timeout:g} s ran out in {where}"
        elif outcome.status == "timeout":
            stopped = (f"{where} did not finish within the cell time limit of "
                       f"{cell_timeout:g} s (an endless loop?)")
        else:
            stopped = f"enormous output: more than {max_output_bytes} bytes by {where}"
        if alive:
            alive = kernel.interrupt()
            stopped += "; it was interrupted" if alive else "; the kernel was killed"
        result.errors.append(stopped)
        break
    if alive:
        alive, ok = _read_out(kernel, entries, result)
        if alive and not ok:
            _read_out_one_by_one(kernel, entries, result)
    _finish(result, entries, stopped, unrun)


def _mark_unrun(cells, unrun: dict):
    for number, source in cells:
        for name in ANSWER_NAMES:
            if name in source:
                unrun.setdefault(name, number)


def _read_out(kernel, entries: dict, result: Submission, names=ANSWER_NAMES,
              seconds: float = _READ_OUT_SECONDS) -> tuple[bool, bool]:
    """Ask the kernel for the answers ``names`` (out of band: the reply's user expressions)
    and merge them into ``entries``. (alive, complete): whether the kernel still runs, and
    whether every answer came back."""
    expressions = {name: read_out_expression(name) for name in names}
    outcome, _ = kernel.execute("", seconds, float("inf"), expressions)
    if outcome.status != "done" or not isinstance(outcome.reply, dict):
        result.errors.append(f"reading the answers out failed ({outcome.status})")
        if outcome.status == "died":
            return False, False
        return kernel.interrupt(), False
    values = outcome.reply.get("user_expressions")
    values = values if isinstance(values, dict) else {}
    complete = True
    for name in names:
        entry = parse_read_out(values.get(name))
        if "error" in entry and "too large" not in entry["error"]:
            complete = False
        entries[name] = entry
    return True, complete


def _read_out_one_by_one(kernel, entries: dict, result: Submission):
    """After a read-out that failed: each answer alone, so that one that cannot be read out
    (too slow, too large) costs only itself."""
    deadline = time.monotonic() + 2 * _READ_OUT_SECONDS  # for all of them together
    for name in ANSWER_NAMES:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            result.errors.append("no time was left to read the remaining answers one by one")
            return
        alive, _ = _read_out(kernel, entries, result, (name,), min(_READ_OUT_SECONDS, remaining))
        if not alive:
            return


def _finish(result: Submission, entries: dict, stopped: str | None, unrun: dict):
    for name in ANSWER_NAMES:
        entry = entries.get(name)
        if entry is None or entry.get("missing"):
            if name in unrun:
                result.reasons[name] = f"not run: {name} is set in cell {unrun[name]}, " \
                                       f"after the notebook stopped ({stopped})"
            elif entry is None and stopped:
                result.reasons[name] = f"no answers could be read: {stopped}"
            elif entry is None:
                result.reasons[name] = "no answers could be read out of the kernel"
            else:
                result.reasons[name] = f"missing: the notebook does not define {name}"
        elif "error" in entry:
            result.reasons[name] = f"{name} could not be taken out of the kernel: " \
                                   f"{str(entry['error'])[:300]}"
        else:
            result.texts[name] = entry["text"]
