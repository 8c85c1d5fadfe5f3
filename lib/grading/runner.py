"""Run one submitted notebook in a fresh, sandboxed kernel and take its answers out.

:func:`run_submission` copies the submission alone into a new temporary folder and has a
fresh kernel started there by the fork server of :mod:`lib.grading.sandbox` (limits, an audit
hook, only the student edition importable — :data:`lib.grading.edition.STUDENT_FILES`, copied
once per grading process). It executes the code cells one at a time, reading the kernel's
output itself to enforce a time limit per cell and per notebook and a limit on the output,
then asks the kernel for the answer variables as wire text (:func:`lib.grading.wire.dumps`)
and parses them with :func:`lib.grading.wire.loads`. Nothing the kernel sends is trusted
beyond that parse.

A cell that raises is recorded (the exception's name and message) and the next cell runs, so
later answers still count. A cell that runs too long or prints too much stops the notebook:
the kernel is interrupted (and killed if it ignores the interrupt). The answers are also taken
out after every cell that assigns one, so a kernel that dies or is killed later keeps the
answers it had. The result is a :class:`Submission`; nothing here raises for a bad notebook.
"""

from __future__ import annotations

import ast
import atexit
import json
import os
import queue
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from lib.grading import wire
from lib.homework import PARTS

ROOT = Path(__file__).resolve().parents[2]
SANDBOX = Path(__file__).resolve().parent / "sandbox.py"
#: The variables a submission must define, one per part.
ANSWER_NAMES = tuple(f"answer_{p.key}" for p in PARTS)
MAX_NOTEBOOK_BYTES = 50 * 2**20
MAX_MESSAGE_BYTES = 64 * 2**20  # above the largest read-out (seven answers at the wire
# limit) and the kernel's own output cap: only a kernel that undid that cap sends more
_EXTRACT_SECONDS = 10.0  # for one read-out of the answers (our cell, not the student's)
_INTERRUPT_SECONDS = 3.0  # how long an interrupted cell may take to stop before the kill
_POLL_SECONDS = 0.2
_OUTPUT_CAPPED = "OSError: sandbox: more than"  # the kernel's own output cap (sandbox.py)
_LOST = "lost"  # in the read-out entries: the last read-out went missing; send everything


@dataclass
class Submission:
    """What running one notebook gave. Every name of :data:`ANSWER_NAMES` is a key of exactly
    one of ``answers`` (the value, parsed) and ``reasons`` (why there is none)."""

    student_id: str
    answers: dict = field(default_factory=dict)
    reasons: dict = field(default_factory=dict)
    errors: list = field(default_factory=list)  # readable, one line each, in order
    elapsed: float = 0.0


@dataclass
class _Outcome:
    status: str  # "done", "timeout", "output", "died"
    error: str | None = None  # "Name: message" of an exception the cell raised
    stdout: str = ""


def _student_files() -> tuple[str, ...]:
    from lib.grading.edition import STUDENT_FILES

    return STUDENT_FILES


def _snippet(source: str) -> str:
    line = next((s.strip() for s in source.splitlines() if s.strip()), "")
    return line if len(line) <= 50 else line[:47] + "..."


def _assigned_answers(source: str) -> bool:
    """Whether a cell may assign an answer variable (then the answers are read out after
    it). Cheap and generous: unparsable cells and ``global``/``exec`` count."""
    if not any(name in source for name in ANSWER_NAMES):
        return False
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return False
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and node.id in ANSWER_NAMES \
                and isinstance(node.ctx, (ast.Store, ast.Del)):
            return True
        if isinstance(node, (ast.Global, ast.Nonlocal)) or (
                isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in ("exec", "eval", "globals", "setattr")):
            return True
        if isinstance(node, (ast.FunctionDef, ast.ClassDef, ast.alias)) and (
                getattr(node, "name", None) in ANSWER_NAMES
                or getattr(node, "asname", None) in ANSWER_NAMES):
            return True
    return False


def _extraction_code(marker: str, everything: bool) -> str:
    """Our cell: each answer as wire text, printed between two copies of ``marker`` (fresh
    for every read-out, so a student's code cannot know it in advance). Only what changed
    since the previous read-out is sent, unless ``everything`` (after a read-out was lost)."""
    return f"""\
def __grader_read_out():
    import builtins, json, sys
    from lib.grading import wire
    getattr(type(sys.stdout).write, "reset", lambda: None)()  # our output is not the student's
    state = globals().setdefault("__grader_state", {{"sent": {{}}, "cache": {{}}}})
    if {everything!r}:
        state["sent"].clear()
    payload = {{}}
    for name in {ANSWER_NAMES!r}:
        if name not in globals():
            entry = {{"missing": True}}
        else:
            try:
                entry = {{"text": wire.dumps(globals()[name], state["cache"])}}
            except BaseException as error:
                entry = {{"error": type(error).__name__ + ": " + str(error)[:300]}}
        if state["sent"].get(name) != entry:
            payload[name] = state["sent"][name] = entry
    builtins.print({marker!r} + json.dumps(payload) + {marker!r})
__grader_read_out()
del __grader_read_out
"""


def _output_size(msg_type: str, content: dict) -> int:
    if msg_type == "stream":
        return len(str(content.get("text", "")))
    if msg_type in ("execute_result", "display_data", "update_display_data"):
        data = content.get("data") or {}
        return sum(len(str(v)) for v in data.values()) if isinstance(data, dict) else 0
    if msg_type == "error":
        return sum(len(str(line)) for line in content.get("traceback") or [])
    return 0


def _log_tail(path: Path, lines: int = 3) -> str:
    try:
        return " | ".join(path.read_text(errors="replace").strip().splitlines()[-lines:])
    except OSError:
        return ""


class KernelServer:
    """The fork server of :mod:`lib.grading.sandbox`: it imports what notebooks need once, from
    a private copy of the student edition, and forks a fresh kernel per notebook."""

    def __init__(self, edition_source: Path):
        self.folder = Path(tempfile.mkdtemp(prefix="graded-edition-"))
        self.edition = self.folder / "edition"
        for name in _student_files():
            source = Path(edition_source) / name
            if source.is_file() and not name.endswith(".ipynb"):
                target = self.edition / name
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(source, target)
        self.log = self.folder / "server.log"
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(self.folder),
               "MPLBACKEND": "agg", "LANG": "C.UTF-8", **_ONE_THREAD,
               "PYDEVD_DISABLE_FILE_VALIDATION": "1"}  # the preloaded debugger's warning
        with open(self.log, "wb") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-I", "-B", str(SANDBOX), "--modules", str(self.edition)],
                # in the caller's process group, so that killing a grading worker's group ends
                # its server too (the kernels have groups of their own)
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, cwd=self.folder,
                env=env)

    def alive(self) -> bool:
        return self.process.poll() is None

    def spawn(self, request: dict) -> int:
        """Fork a kernel; its pid. Raises RuntimeError when the server cannot."""
        try:
            self.process.stdin.write((json.dumps(request) + "\n").encode())
            self.process.stdin.flush()
            reply = json.loads(self.process.stdout.readline() or b"{}")
        except (OSError, ValueError) as error:
            reply = {"error": str(error)}
        if "pid" not in reply:
            raise RuntimeError(f"the kernel server failed ({reply.get('error', 'no reply')}; "
                               f"{_log_tail(self.log)})")
        return int(reply["pid"])

    def close(self):
        try:
            self.process.stdin.close()
            self.process.wait(timeout=5)
        except (OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()
        shutil.rmtree(self.folder, ignore_errors=True)


_SERVERS: dict = {}
_SERVERS_LOCK = threading.Lock()
_ONE_THREAD = {  # one thread each: kernels share the cores, and a fork needs no threads
    "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def kernel_server(edition_source: Path) -> KernelServer:
    """The running server for this edition (one per process, started on first use)."""
    key = str(Path(edition_source).resolve())
    with _SERVERS_LOCK:
        server = _SERVERS.get(key)
        if server is None or not server.alive():
            if server is not None:
                server.close()
            server = _SERVERS[key] = KernelServer(Path(edition_source))
        return server


@atexit.register
def _close_servers():
    for server in _SERVERS.values():
        server.close()
    _SERVERS.clear()


_CONTEXT = []


def _context():
    """The zmq context of the kernel clients: a message larger than ``MAX_MESSAGE_BYTES``
    (a flood of output in one piece) drops the connection instead of being read."""
    import zmq

    if not _CONTEXT:
        context = zmq.Context()
        context.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)
        _CONTEXT.append(context)
    return _CONTEXT[0]


class _Kernel:
    """One sandboxed kernel in its own folder, driven cell by cell."""

    def __init__(self, server: KernelServer, root: Path, work: Path, memory_bytes: int,
                 cpu_seconds: int, output_bytes: int, quiet_checks: bool):
        self.server, self.root, self.work = server, root, work
        home = root / "home"
        for folder in (home, root / "tmp"):
            folder.mkdir(parents=True, exist_ok=True)
        self.request = {
            "root": str(root), "cwd": str(work), "connection_file": str(root / "kernel.json"),
            "memory": memory_bytes, "cpu": cpu_seconds, "file_size": 100 * 2**20,
            "output": output_bytes + 1,  # one past the runner's limit: the runner names it
            "quiet_checks": quiet_checks,
            "env": {
                "PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(home),
                "IPYTHONDIR": str(home / ".ipython"),
                "JUPYTER_CONFIG_DIR": str(home / ".jupyter"),
                "JUPYTER_DATA_DIR": str(home / ".jupyter-data"),
                "JUPYTER_RUNTIME_DIR": str(home / ".jupyter-runtime"),
                "MPLCONFIGDIR": str(home / ".matplotlib"), "MPLBACKEND": "agg",
                "TMPDIR": str(root / "tmp"), "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8",
                "JPY_PARENT_PID": str(server.process.pid), **_ONE_THREAD,
            },
        }
        self.client = None
        self.pid = None
        self.log = root / "kernel.log"

    def start(self, timeout: float) -> str | None:
        """Start the kernel; None, or why it did not start."""
        from jupyter_client import BlockingKernelClient
        from jupyter_client.connect import write_connection_file

        # unix sockets in the kernel's own folder: no port races between parallel kernels,
        # and no port another notebook could find
        write_connection_file(self.request["connection_file"], transport="ipc",
                              ip=str(self.root / "kernel"))
        try:
            self.pid = self.server.spawn(self.request)
        except RuntimeError as error:
            return str(error)
        self.client = BlockingKernelClient(connection_file=self.request["connection_file"],
                                           context=_context())
        self.client.load_connection_file()
        self.client.start_channels()
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if not self.alive():
                return f"the kernel died while starting: {_log_tail(self.log)}"
            self.client.kernel_info()
            try:
                self.client.get_shell_msg(timeout=0.25)
                self.client.get_iopub_msg(timeout=0.25)  # iopub is connected too
                return None
            except queue.Empty:
                continue
        return f"the kernel did not start within {timeout:g} s: {_log_tail(self.log)}"

    def alive(self) -> bool:
        if self.pid is None:
            return False
        try:
            os.kill(self.pid, 0)  # the server reaps its children at once: no zombies
        except OSError:
            return False
        return True

    def execute(self, code: str, seconds: float, output_budget: float,
                keep_stdout: int = 0) -> tuple[_Outcome, int]:
        """Run ``code``; return how it ended and how much output it made. Stops waiting at
        ``seconds`` or when the output exceeds ``output_budget``; keeps up to ``keep_stdout``
        characters of its standard output."""
        deadline = time.monotonic() + seconds
        msg_id = self.client.execute(code, store_history=False, allow_stdin=False,
                                     stop_on_error=False)
        size, error, stdout, kept = 0, None, [], 0
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return _Outcome("timeout", error), size
            try:
                msg = self.client.get_iopub_msg(timeout=min(_POLL_SECONDS, remaining))
            except queue.Empty:
                if not self.alive():
                    return _Outcome("died", error), size
                continue
            except Exception:  # a message that does not even deserialize: not ours to read
                continue
            parent = msg.get("parent_header") if isinstance(msg, dict) else None
            if not isinstance(parent, dict) or parent.get("msg_id") != msg_id:
                continue
            kind, content = msg.get("msg_type"), msg.get("content")
            if not isinstance(content, dict):  # the kernel holds the key: it could send anything
                content = {}
            if kind == "status" and content.get("execution_state") == "idle":
                return _Outcome("done", error, "".join(stdout)), size
            size += _output_size(kind, content)
            if kind == "error":
                error = f"{content.get('ename', '?')}: {str(content.get('evalue', ''))[:300]}"
            elif kind == "stream" and content.get("name") == "stdout" and kept < keep_stdout:
                text = str(content.get("text", ""))[:keep_stdout - kept]
                stdout.append(text)
                kept += len(text)
            if size > output_budget:
                return _Outcome("output", error), size

    def interrupt(self) -> bool:
        """Interrupt the running cell; True if the kernel answers again, False after a kill.
        The answer awaited is the shell channel's reply to a ``pass``: the output channel may
        be flooded, or have dropped a message too large to read."""
        try:
            os.kill(self.pid, signal.SIGINT)
            msg_id = self.client.execute("pass", store_history=False, stop_on_error=False)
            deadline = time.monotonic() + _INTERRUPT_SECONDS
            while self.alive() and time.monotonic() < deadline:
                try:
                    reply = self.client.get_shell_msg(timeout=_POLL_SECONDS)
                except queue.Empty:
                    continue
                if isinstance(reply, dict) and \
                        (reply.get("parent_header") or {}).get("msg_id") == msg_id:
                    return True
        except OSError:
            pass
        self.kill()
        return False

    def kill(self):
        if self.pid is not None:
            try:
                os.killpg(self.pid, signal.SIGKILL)  # the kernel leads its own group
            except OSError:
                pass

    def close(self):
        if self.client is not None:
            self.client.stop_channels()
        self.kill()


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


def _parse_payload(stdout: str, marker: str) -> dict | None:
    start = stdout.find(marker)
    end = stdout.find(marker, start + len(marker)) if start >= 0 else -1
    if end < 0:
        return None
    try:
        payload = json.loads(stdout[start + len(marker):end])
    except (ValueError, RecursionError):  # the kernel's text: possibly forged, or nested deep
        return None
    return payload if isinstance(payload, dict) else None


def run_submission(path, *, timeout: float = 120.0, cell_timeout: float = 60.0,
                   max_output_bytes: int = 10_000_000, memory_bytes: int = 2 * 2**30,
                   startup_timeout: float = 60.0, edition: Path | None = None,
                   quiet_checks: bool = True, on_kernel=None) -> Submission:
    """Run the notebook at ``path`` and take its answers out.

    ``timeout`` bounds the student's cells together, ``cell_timeout`` each cell (seconds);
    ``max_output_bytes`` their output together; ``memory_bytes`` the kernel's address space.
    ``edition`` is a folder laid out like the student edition whose files the kernel may
    import (the repository by default). With ``quiet_checks`` the notebook's ``check(...)``
    calls only print a line: the grader judges the answers itself, so checking them in the
    kernel too would only cost time. ``on_kernel(pid)`` is called when the kernel has started.
    """
    for name, value in (("timeout", timeout), ("cell_timeout", cell_timeout),
                        ("max_output_bytes", max_output_bytes), ("memory_bytes", memory_bytes),
                        ("startup_timeout", startup_timeout)):
        if not value > 0:
            raise ValueError(f"run_submission: {name} must be positive, got {value!r}")
    start = time.monotonic()
    path = Path(path)
    result = Submission(student_id=path.stem)
    cells, problem = _read_cells(path)
    if problem:
        result.errors.append(problem)
        result.reasons = {name: problem for name in ANSWER_NAMES}
        result.elapsed = time.monotonic() - start
        return result
    root = Path(tempfile.mkdtemp(prefix="graded-"))
    kernel = None
    try:
        work = root / "work"  # the kernel's working folder: only the submission in it
        work.mkdir()
        shutil.copyfile(path, work / path.name)
        server = kernel_server(Path(edition) if edition else ROOT)
        kernel = _Kernel(server, root, work, memory_bytes,
                         cpu_seconds=int(timeout + startup_timeout + 8 * _EXTRACT_SECONDS),
                         output_bytes=max_output_bytes, quiet_checks=quiet_checks)
        _run(kernel, cells, result, timeout, cell_timeout, max_output_bytes, startup_timeout,
             on_kernel)
    except Exception as error:  # the grader's own failure: reported, never raised
        result.errors.append(f"the grader could not run the notebook: "
                             f"{type(error).__name__}: {str(error)[:300]}")
        for name in ANSWER_NAMES:
            if name not in result.answers:
                result.reasons.setdefault(name, "not graded: the grader failed (see errors)")
    finally:
        if kernel is not None:
            kernel.close()
        shutil.rmtree(root, ignore_errors=True)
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
    alive = True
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
        finished = outcome.status == "done"
        if finished and (outcome.error or "").startswith(_OUTPUT_CAPPED):
            outcome.status = "output"  # the kernel refused the rest at its source
        where = f"cell {number} `{_snippet(source)}`"
        if outcome.error and outcome.status != "output":
            result.errors.append(f"{where}: {outcome.error}")
        if outcome.status == "done":
            if _assigned_answers(source):
                alive = _read_out(kernel, entries, result)
                if not alive:
                    stopped = "the kernel died while the answers were read out"
                    _mark_unrun(cells[index + 1:], unrun)
                    break
            continue
        _mark_unrun(cells[index:], unrun)
        if outcome.status == "died":
            stopped = f"the kernel died in {where} (os._exit? a crash? too much memory?)"
            alive = False
        elif outcome.status == "timeout" and seconds < cell_timeout:
            stopped = f"the notebook's time limit of {timeout:g} s ran out in {where}"
        elif outcome.status == "timeout":
            stopped = (f"{where} did not finish within the cell time limit of "
                       f"{cell_timeout:g} s (an endless loop?)")
        else:
            stopped = f"enormous output: more than {max_output_bytes} bytes by {where}"
        if alive and not finished:
            alive = kernel.interrupt()
            stopped += "; it was interrupted" if alive else "; the kernel was killed"
        result.errors.append(stopped)
        break
    if alive:
        alive = _read_out(kernel, entries, result)
    _finish(result, entries, stopped, unrun)


def _mark_unrun(cells, unrun: dict):
    for number, source in cells:
        for name in ANSWER_NAMES:
            if name in source:
                unrun.setdefault(name, number)


def _read_out(kernel, entries: dict, result: Submission) -> bool:
    """Ask the kernel for its answers; merge what changed into ``entries``. False if the
    kernel died doing it."""
    marker = f"\x02grader-{secrets.token_hex(16)}\x03"
    budget = (len(ANSWER_NAMES) + 1) * wire.LIMITS["text_chars"] * 1.2
    everything = entries.pop(_LOST, False)
    outcome, _ = kernel.execute(_extraction_code(marker, everything), _EXTRACT_SECONDS,
                                budget, keep_stdout=int(budget))
    if outcome.status != "done":
        entries[_LOST] = True
        result.errors.append(f"reading the answers out failed ({outcome.status})")
        return kernel.interrupt() if outcome.status != "died" else False
    payload = _parse_payload(outcome.stdout, marker)
    if payload is None:
        entries[_LOST] = True
        why = f" ({outcome.error})" if outcome.error else ""
        result.errors.append(f"reading the answers out gave no readable result{why}")
        return True
    for name in ANSWER_NAMES:
        if isinstance(payload.get(name), dict):
            entries[name] = payload[name]
    return True


def _finish(result: Submission, entries: dict, stopped: str | None, unrun: dict):
    memo: dict = {}  # the answers share their leaves (answer_1d holds answer_1a ...)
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
            try:
                result.answers[name] = wire.loads(entry.get("text"), memo)
            except wire.WireError as error:
                result.reasons[name] = f"{name}: {error}"
