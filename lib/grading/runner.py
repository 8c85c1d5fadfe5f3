"""Run one submitted notebook in a fresh, sandboxed kernel and take its answers out.

:func:`run_submission` starts a fresh IPython kernel for the notebook in an operating-system
sandbox (:mod:`lib.grading.isolation`: its own user, PID, IPC, mount and network namespaces; a
read-only view of the student edition only; private size-limited tmpfs mounts; a cgroup
capping its memory, processes and CPU; a seccomp filter), forked by the process's zygote
(:mod:`lib.grading.zygote`), which has imported what kernels need once, and driven by the
kernel client (:mod:`lib.grading.kernel`). The notebook file itself never enters the sandbox:
the runner reads its code cells and sends them one at a time, enforcing a time limit per cell
and per notebook and a limit on the output.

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
import time
from dataclasses import dataclass, field
from pathlib import Path

from lib.grading import isolation
from lib.grading.kernel import Kernel, edition_copy
from lib.grading.zygote import OUTPUT_CAPPED
from lib.homework import PARTS

ROOT = Path(__file__).resolve().parents[2]
#: The variables a submission must define, one per part.
ANSWER_NAMES = tuple(f"answer_{p.key}" for p in PARTS)
MAX_NOTEBOOK_BYTES = 50 * 2**20
#: The longest answer text taken out of a kernel (the wire parser's own limit: a longer one
#: could not be read anyway). A longer answer costs only itself: the others still come out.
MAX_ANSWER_CHARS = 1_000_000
_READ_OUT_SECONDS = 10.0  # for one read-out of the answers (our request, not the student's)
#: All the read-outs after cells together, per notebook: answers that are slow to print (a
#: student's own sympy class, say) cannot make a notebook cost more than this on top of its
#: own time limit. Past it, the answers are read once more at the end only.
READ_OUT_BUDGET = 30.0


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
    names: tuple = ANSWER_NAMES  # the answer variables taken out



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
                   isolate: bool = True, on_kernel=None,
                   names: tuple | None = None) -> Submission:
    """Run the notebook at ``path`` and take its answers out: the variables ``names`` (default
    :data:`ANSWER_NAMES`, the homework's; an assignment of other keys passes its own).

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
    result = Submission(student_id=path.stem, isolated=isolate,
                        names=tuple(names) if names else ANSWER_NAMES)
    cells, problem = _read_cells(path)
    if problem:
        result.errors.append(problem)
        result.reasons = {name: problem for name in result.names}
        result.elapsed = time.monotonic() - start
        return result
    kernel = None
    try:
        limits = isolation.Limits(memory=int(memory_bytes),
                                  address_space=int(memory_bytes) - 64 * 2**20)
        kernel = Kernel(edition_copy(Path(edition) if edition else ROOT), limits,
                         cpu_seconds=int(timeout + startup_timeout + 30), isolate=isolate,
                         output=max_output_bytes)
        _run(kernel, cells, result, timeout, cell_timeout, max_output_bytes, startup_timeout,
             on_kernel)
    except Exception as error:  # the grader's own failure: reported, never raised
        result.errors.append(f"the grader could not run the notebook: "
                             f"{type(error).__name__}: {str(error)[:300]}")
        for name in result.names:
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
            _mark_unrun(cells[index:], unrun, result.names)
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
                _mark_unrun(cells[index + 1:], unrun, result.names)
                break
            continue
        _mark_unrun(cells[index:], unrun, result.names)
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


def _mark_unrun(cells, unrun: dict, names=ANSWER_NAMES):
    for number, source in cells:
        for name in names:
            if name in source:
                unrun.setdefault(name, number)


def _read_out(kernel, entries: dict, result: Submission, names=None,
              seconds: float = _READ_OUT_SECONDS) -> tuple[bool, bool]:
    """Ask the kernel for the answers ``names`` (out of band: the reply's user expressions)
    and merge them into ``entries``. (alive, complete): whether the kernel still runs, and
    whether every answer came back."""
    names = result.names if names is None else names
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
    for name in result.names:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            result.errors.append("no time was left to read the remaining answers one by one")
            return
        alive, _ = _read_out(kernel, entries, result, (name,), min(_READ_OUT_SECONDS, remaining))
        if not alive:
            return


def _finish(result: Submission, entries: dict, stopped: str | None, unrun: dict):
    for name in result.names:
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
