"""The instructor's grader: every submitted notebook, run in a sandbox and graded, into a CSV.

    python -m lib.grade SUBMISSIONS... --out grades.csv [--feedback grades.json]
                        [--parts KEY,KEY...] [--jobs N] [--timeout S] [--cell-timeout S]
                        [--memory MB] [--unsafe-no-isolation]

``--parts`` lists the assignment's keys — the homework's parts (the default: 1a ... 2b) and
practice problems alike (:mod:`lib.grading.registry`), each graded from its variable
``answer_<key>`` by the same judge.

SUBMISSIONS are notebooks or folders of them (:mod:`lib.grading.roster`: every entry of a
folder is graded or listed with the reason it is not — links are never followed; the student
id is the file name without ``.ipynb``, in any case). Each notebook runs in a fresh kernel in
the operating system's sandbox (:mod:`lib.grading.runner`, :mod:`lib.grading.isolation`); its
answers come out as text, and each is parsed and graded by the grader's own checker against
the repository's fingerprints in a child process with memory and time limits
(:mod:`lib.grading.judge`) — nothing of the submission but its answers' text is used.
Notebooks are graded in parallel worker processes, each with a hard time limit: a worker that
crashes or hangs is killed and replaced, and its notebook gets zero with the reason.

The CSV has one row per student: ``student``, the points of each part (``1a`` ... ``2b``),
``total``, ``review`` (the parts whose verdict is *undecided*: a person should look) and
``errors`` (short). The JSON (``--feedback``; by default next to the CSV) has, per student and
part, the verdict (``correct``, ``wrong``, ``undecided``, or ``missing`` when no answer could be
taken out), points, max_points, feedback and mistakes, the student's run errors, the files
skipped, and the settings. Both are always written whole (:mod:`lib.grading.report`).

A broken submission is a grading result, not a failure: the exit status is 0 unless the
command itself is misused (2, with a message naming the argument) or the sandbox cannot be
made here (3, with what is missing; ``--unsafe-no-isolation`` grades without it, which is only
for trying the grader on one's own notebooks).
"""

from __future__ import annotations

import argparse
import json
import os
import queue
import resource
import selectors
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from lib.grading import registry, report, roster
from lib.grading.judge import DEFAULT_SECONDS as JUDGE_SECONDS
from lib.grading.language import _

ROOT = Path(__file__).resolve().parent.parent
#: The homework's parts: the assignment unless ``--parts`` lists others.
PART_KEYS = registry.HOMEWORK
MAX_POINTS = {key: registry.entry(key).points for key in PART_KEYS}
_RESULT, _KERNEL = "RESULT ", "KERNEL "
WORKER_START_SECONDS = 120.0  # importing sympy and the checker in a fresh worker


# ----------------------------------------------------------------------------- arguments
def _positive(kind, what):
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            value = None
        if value is None or value <= 0:
            raise argparse.ArgumentTypeError(f"must be {what} greater than 0, got {text!r}")
        return value
    return parse


def parts_argument(text: str) -> tuple:
    """``--parts``: comma-separated keys, each a homework part or a practice problem."""
    keys = tuple(k.strip() for k in text.split(",") if k.strip())
    known = registry.entries()
    unknown = [k for k in keys if k not in known]
    if not keys or unknown or len(set(keys)) != len(keys):
        raise argparse.ArgumentTypeError(
            f"must be distinct keys among {', '.join(known)}; got {text!r}")
    return keys


def max_points(key: str) -> float:
    return registry.entry(key).points


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m lib.grade", description=__doc__.splitlines()[0],
        epilog="Exit status 0 even when submissions are broken (that is a grade); "
               "2 for a usage error; 3 when the sandbox cannot be made here (the message "
               "says what is missing).")
    parser.add_argument("submissions", nargs="+", metavar="SUBMISSIONS",
                        help="notebooks (.ipynb) or folders of them")
    parser.add_argument("--out", required=True, type=Path, help="the CSV to write")
    parser.add_argument("--feedback", type=Path,
                        help="the JSON of every part's feedback (default: next to --out)")
    parser.add_argument("--parts", type=parts_argument, default=PART_KEYS,
                        help="the assignment's keys, comma-separated: homework parts and "
                             "practice problems (default: the homework's, "
                             f"{','.join(PART_KEYS)})")
    parser.add_argument("--jobs", type=_positive(int, "a whole number"),
                        default=os.cpu_count() or 1,
                        help="notebooks graded at once (default: the number of CPUs)")
    parser.add_argument("--timeout", type=_positive(float, "a number of seconds"),
                        default=120.0, help="time limit of one notebook's cells (default 120)")
    parser.add_argument("--cell-timeout", type=_positive(float, "a number of seconds"),
                        help="time limit of one cell (default: --timeout)")
    parser.add_argument("--memory", type=_positive(int, "a whole number of MB"), default=2048,
                        help="memory (address space) of one notebook's kernel, MB (default "
                             "2048; the kernel itself takes about 800)")
    parser.add_argument("--unsafe-no-isolation", action="store_true",
                        help="grade without the operating-system sandbox (bubblewrap, cgroups): "
                             "only for trying the grader on your own notebooks; a submission "
                             "could then read or change anything this user can")
    return parser


# ----------------------------------------------------------------------------- one notebook
def grade_notebook(path, *, timeout: float, cell_timeout: float, memory_mb: int, judge,
                   isolate: bool = True, on_kernel=None, parts: tuple = PART_KEYS) -> dict:
    """Run one notebook and grade the answers' texts of the assignment's ``parts`` with
    ``judge`` (a :class:`lib.grading.judge.Judge`): the record the CSV and JSON are made of."""
    from lib.grading.runner import run_submission

    keys = parts
    submission = run_submission(path, timeout=timeout, cell_timeout=cell_timeout,
                                memory_bytes=memory_mb * 2**20, isolate=isolate,
                                on_kernel=on_kernel,
                                names=tuple(registry.answer_name(k) for k in keys))
    parts = {}
    for key in keys:
        name = registry.answer_name(key)
        if name in submission.texts:
            parts[key] = judge.grade(key, submission.texts[name])
        else:
            parts[key] = _zero(key, "missing", submission.reasons.get(name, "missing"))
    return _record(submission.student_id, path, parts, submission.errors, submission.elapsed)


def _zero(key, verdict, feedback) -> dict:
    return {"verdict": verdict, "points": 0.0, "max_points": max_points(key),
            "feedback": feedback, "mistakes": []}


def _record(student, path, parts, errors, elapsed) -> dict:
    return {"student": student, "file": str(path), "parts": parts,
            "total": sum(p["points"] for p in parts.values()),
            "max_total": sum(max_points(k) for k in parts),
            "review": [k for k, p in parts.items() if p["verdict"] == "undecided"],
            "errors": list(errors), "elapsed": round(elapsed, 2)}


def failed_record(student, path, reason, keys: tuple = PART_KEYS) -> dict:
    """The record of a notebook the grader itself could not finish: zero, with the reason."""
    feedback = _("not graded: {reason}").format(reason=reason)
    parts = {key: _zero(key, "missing", feedback) for key in keys}
    return _record(student, path, parts, [reason], 0.0)


# ----------------------------------------------------------------------------- workers
def _worker_main(argv) -> int:
    """A worker process: read notebook paths (JSON lines) on stdin, answer ``RESULT {json}``
    lines on stdout. Anything else it prints goes to stderr, so it cannot corrupt the reply.
    Its answers are judged by one :class:`~lib.grading.judge.Judge` (a server it starts)."""
    from lib.grading.judge import Judge

    parser = argparse.ArgumentParser(prog="python -m lib.grade --worker")
    parser.add_argument("--timeout", type=float, required=True)
    parser.add_argument("--cell-timeout", type=float, required=True)
    parser.add_argument("--memory", type=int, required=True)
    parser.add_argument("--unsafe-no-isolation", action="store_true")
    parser.add_argument("--parts", type=parts_argument, default=PART_KEYS)
    options = parser.parse_args(argv)
    # the worker reads what kernels send (bounded messages, bounded queues): should that ever
    # grow past this, the worker fails alone and the pool gives its notebook zero with the reason
    limit = max(4096, options.memory + 1024) * 2**20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    replies = os.fdopen(os.dup(sys.stdout.fileno()), "w", buffering=1)
    sys.stdout = sys.stderr
    with Judge(log=sys.stderr) as judge:
        for line in sys.stdin:
            path = json.loads(line)

            def on_kernel(pid):
                replies.write(f"{_KERNEL}{pid}\n")

            record = grade_notebook(path, timeout=options.timeout,
                                    cell_timeout=options.cell_timeout, memory_mb=options.memory,
                                    judge=judge, isolate=not options.unsafe_no_isolation,
                                    on_kernel=on_kernel, parts=options.parts)
            replies.write(_RESULT + json.dumps(record) + "\n")
    return 0


class WorkerFailed(Exception):
    pass


def worker_command(timeout: float, cell_timeout: float, memory_mb: int,
                   unsafe: bool = False, parts: tuple = PART_KEYS) -> list[str]:
    return [sys.executable, "-m", "lib.grade", "--worker", "--timeout", str(timeout),
            "--cell-timeout", str(cell_timeout), "--memory", str(memory_mb),
            *(["--unsafe-no-isolation"] if unsafe else []),
            *(["--parts", ",".join(parts)] if tuple(parts) != PART_KEYS else [])]


class _Worker:
    """One worker process, its kernel's pid, and line-by-line replies with a deadline."""

    def __init__(self, timeout: float, cell_timeout: float, memory_mb: int, log,
                 unsafe: bool = False, parts: tuple = PART_KEYS):
        env = dict(os.environ)
        # the workers import this very lib, wherever it is
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
        self.process = subprocess.Popen(
            worker_command(timeout, cell_timeout, memory_mb, unsafe, parts),
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=log, cwd=ROOT, env=env,
            start_new_session=True)  # its own process group: killed as one
        self.selector = selectors.DefaultSelector()
        self.selector.register(self.process.stdout, selectors.EVENT_READ)
        self.buffer = b""
        self.kernel_pid = None
        self.started = time.monotonic()

    def grade(self, path: Path, seconds: float) -> dict:
        self.limit = seconds
        deadline = time.monotonic() + seconds
        if self.started is not None:  # the first notebook also waits for the imports
            deadline += WORKER_START_SECONDS
            self.started = None
        try:
            self.process.stdin.write((json.dumps(str(path)) + "\n").encode())
            self.process.stdin.flush()
        except OSError as error:
            raise WorkerFailed(f"the grading worker could not take the notebook ({error})") \
                from None
        while True:
            line = self._line(deadline)
            if line.startswith(_KERNEL):
                self.kernel_pid = int(line[len(_KERNEL):])
            elif line.startswith(_RESULT):
                self.kernel_pid = None
                return json.loads(line[len(_RESULT):])

    def _line(self, deadline) -> str:
        while b"\n" not in self.buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise WorkerFailed(f"grading did not finish within the grader's hard limit of "
                                   f"{self.limit:g} s; the worker was killed")
            if self.selector.select(timeout=min(remaining, 1.0)):
                chunk = os.read(self.process.stdout.fileno(), 1 << 16)
                if not chunk:
                    code = self.process.wait()
                    raise WorkerFailed(f"the grading worker crashed (exit status {code})")
                self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return line.decode(errors="replace")

    def kill(self):
        for group in (self.process.pid, self.kernel_pid):
            if group:
                try:
                    os.killpg(group, signal.SIGKILL)  # the worker's group; the kernel's own
                except OSError:
                    pass
        self.process.wait()
        self.selector.close()

    def close(self):
        try:
            self.process.stdin.close()
            self.process.wait(timeout=30)
        except (OSError, subprocess.TimeoutExpired):
            self.kill()
        else:
            self.selector.close()


def hard_limit(timeout: float, parts: tuple = PART_KEYS) -> float:
    """Seconds the pool grants one notebook before killing its worker: the notebook's limit,
    the kernel's start, the read-outs and the grading (each part's judge may take its own
    limit), with room for a loaded machine."""
    return 2 * timeout + 180.0 + len(parts) * JUDGE_SECONDS


def grade_all(paths: list[Path], ids: list[str], *, jobs: int, timeout: float,
              cell_timeout: float, memory_mb: int = 2048, unsafe: bool = False,
              progress=None, parts: tuple = PART_KEYS) -> list[dict]:
    """Grade every notebook with ``jobs`` worker processes; records in the order of ``paths``."""
    todo: queue.Queue = queue.Queue()
    for index in range(len(paths)):
        todo.put(index)
    records: list = [None] * len(paths)
    log = tempfile.TemporaryFile()

    def slot():
        worker = None
        while True:
            try:
                index = todo.get_nowait()
            except queue.Empty:
                break
            try:
                if worker is None:
                    worker = _Worker(timeout, cell_timeout, memory_mb, log, unsafe, parts)
                limit = hard_limit(timeout) if tuple(parts) == PART_KEYS else \
                    hard_limit(timeout, parts)
                record = worker.grade(paths[index], limit)
                record["student"] = ids[index]
            except (WorkerFailed, OSError, ValueError) as error:
                if worker is not None:
                    worker.kill()
                worker = None
                record = failed_record(ids[index], paths[index], str(error), parts)
            records[index] = record
            if progress:
                progress(record)
        if worker is not None:
            worker.close()

    from lib.grading import cgroups

    # the workers' sandboxes are named after this run, so that whatever becomes of a worker
    # (killed at the hard limit, crashed), nothing of them outlives the run
    run = f"{os.getpid()}x{time.monotonic_ns() % 10**6}"
    previous = os.environ.get(cgroups.RUN_VARIABLE)
    os.environ[cgroups.RUN_VARIABLE] = run
    try:
        threads = [threading.Thread(target=slot, daemon=True)
                   for _slot in range(min(jobs, len(paths)))]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    finally:
        if previous is None:
            os.environ.pop(cgroups.RUN_VARIABLE, None)
        else:
            os.environ[cgroups.RUN_VARIABLE] = previous
        log.close()
        left = cgroups.sweep(cgroups.cgroup_prefix(run))
    if left:
        print(f"warning: could not remove the cgroups {left}", file=sys.stderr)
    return records


# ----------------------------------------------------------------------------- the command
UNSAFE_WARNING = "WARNING: graded without isolation (--unsafe-no-isolation)"


def _points(value: float) -> str:
    return f"{value:g}"


def _isolation_problem() -> str | None:
    from lib.grading import isolation

    return isolation.unavailable()


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--worker"]:
        return _worker_main(argv[1:])
    parser = _parser()
    args = parser.parse_args(argv)
    if args.out.is_dir():
        parser.error(f"--out: {args.out} is a folder; give the CSV file to write")
    unsafe = args.unsafe_no_isolation
    from lib.grading.runner import MAX_NOTEBOOK_BYTES

    with tempfile.TemporaryDirectory(prefix="grade-") as private:  # mode 0700: the grader's
        found = roster.collect(args.submissions, Path(private), MAX_NOTEBOOK_BYTES)
        if not found.entries:
            parser.error(report.visible("SUBMISSIONS: " + "; ".join(
                found.problems or ["nothing to grade"])))
        problem = _isolation_problem()
        if problem and not unsafe:
            print(f"cannot grade: {problem}. Fix that, or pass --unsafe-no-isolation to grade "
                  "without isolation (unsafe with students' code).", file=sys.stderr)
            return 3
        if unsafe:
            print(f"{UNSAFE_WARNING}: the students' code runs with this user's rights",
                  file=sys.stderr)
        for warning in found.problems + [f"skipped {s}" for s in found.skipped]:
            print(report.visible(f"warning: {warning}"), file=sys.stderr)
        records = _grade(found, args, unsafe)
    feedback = args.feedback or args.out.with_suffix(".json")
    cell_timeout = min(args.cell_timeout or args.timeout, args.timeout)
    report.write_csv(args.out, records, notice=UNSAFE_WARNING if unsafe else None,
                     parts=args.parts)
    report.write_json(feedback, records, {
        "timeout": args.timeout, "cell_timeout": cell_timeout, "memory_mb": args.memory,
        "jobs": args.jobs, "isolation": not unsafe}, skipped=found.skipped)
    totals = [r["total"] for r in records]
    review = sum(len(r["review"]) for r in records)
    broken = sum(1 for r in records if r["errors"])
    print(f"graded {len(records)} submissions: mean {sum(totals) / len(totals):.1f}/"
          f"{records[0]['max_total']}, {broken} with errors, {review} parts to review -> "
          f"{report.visible(args.out)}, {report.visible(feedback)}")
    return 0


def _grade(found, args, unsafe: bool) -> list[dict]:
    """Records in the roster's order: the accepted entries graded by the pool, the refused
    ones zero with the reason."""
    cell_timeout = min(args.cell_timeout or args.timeout, args.timeout)
    accepted = [e for e in found.entries if e.copy is not None]
    start, done = time.monotonic(), [0]

    def progress(record):
        done[0] += 1
        flag = f"  [{'; '.join(record['errors'])[:70]}]" if record["errors"] else ""
        print(report.visible(f"[{done[0]}/{len(accepted)}] {record['student']}: "
                             f"{_points(record['total'])}/{record['max_total']}{flag}"),
              flush=True)

    graded = iter(grade_all([e.copy for e in accepted], [e.student for e in accepted],
                            jobs=args.jobs, timeout=args.timeout, cell_timeout=cell_timeout,
                            memory_mb=args.memory, unsafe=unsafe, progress=progress,
                            parts=args.parts))
    records = []
    for entry in found.entries:
        record = next(graded) if entry.copy is not None \
            else failed_record(entry.student, entry.source, entry.reason, args.parts)
        record["file"] = entry.source  # not the private copy
        records.append(record)
    print(f"{len(accepted)} notebooks run in {time.monotonic() - start:.1f} s", flush=True)
    return records


if __name__ == "__main__":
    sys.exit(main())
