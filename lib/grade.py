"""The instructor's grader: every submitted notebook, run in a sandbox and graded, into a CSV.

    python -m lib.grade SUBMISSIONS... --out grades.csv [--feedback grades.json]
                        [--jobs N] [--timeout S] [--cell-timeout S] [--memory MB]

SUBMISSIONS are notebooks or folders (every ``*.ipynb`` directly inside, sorted); the student
id is the file name without ``.ipynb``. Each notebook runs in a fresh sandboxed kernel
(:mod:`lib.grading.runner`); its answers are graded by the grader's own checker against the
repository's fingerprints (:func:`lib.grading.checks.grade`) — nothing of the submission but
its answers' text is used. Notebooks are graded in parallel worker processes, each with a hard
time limit: a worker that crashes or hangs is killed and replaced, and its notebook gets zero
with the reason.

The CSV has one row per student: ``student``, the points of each part (``1a`` ... ``2b``),
``total``, ``review`` (the parts whose verdict is *undecided*: a person should look) and
``errors`` (short). The JSON (``--feedback``; by default next to the CSV) has, per student and
part, the verdict (``correct``, ``wrong``, ``undecided``, or ``missing`` when no answer could be
taken out), points, max_points, feedback and mistakes, and the student's run errors.

A broken submission is a grading result, not a failure: the exit status is 0 unless the
command itself is misused (2, with a message naming the argument).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import queue
import selectors
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from lib.homework import PARTS

ROOT = Path(__file__).resolve().parent.parent
PART_KEYS = tuple(p.key for p in PARTS)
MAX_POINTS = {p.key: p.points for p in PARTS}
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


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m lib.grade", description=__doc__.splitlines()[0],
        epilog="Exit status 0 even when submissions are broken (that is a grade); "
               "2 for a usage error.")
    parser.add_argument("submissions", nargs="+", metavar="SUBMISSIONS",
                        help="notebooks (.ipynb) or folders of them")
    parser.add_argument("--out", required=True, type=Path, help="the CSV to write")
    parser.add_argument("--feedback", type=Path,
                        help="the JSON of every part's feedback (default: next to --out)")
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
    return parser


def find_submissions(arguments) -> tuple[list[Path], list[str]]:
    """The notebooks the arguments name, and the arguments that name nothing."""
    found, problems = [], []
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            notebooks = sorted(p for p in path.glob("*.ipynb") if p.is_file())
            if not notebooks:
                problems.append(f"no .ipynb files in the folder {argument}")
            found.extend(notebooks)
        elif path.is_file():
            found.append(path)
        else:
            problems.append(f"no such file or folder: {argument}")
    return found, problems


def student_ids(paths: list[Path]) -> list[str]:
    """File names without .ipynb; where two coincide, the relative paths tell them apart."""
    stems = [p.stem for p in paths]
    return [p.stem if stems.count(p.stem) == 1 else str(p.with_suffix("")) for p in paths]


# ----------------------------------------------------------------------------- one notebook
def grade_notebook(path, *, timeout: float, cell_timeout: float, memory_mb: int, checker,
                   fingerprints, on_kernel=None) -> dict:
    """Run one notebook and grade its answers: the record the CSV and JSON are made of."""
    from lib.grading.runner import run_submission

    submission = run_submission(path, timeout=timeout, cell_timeout=cell_timeout,
                                memory_bytes=memory_mb * 2**20, on_kernel=on_kernel)
    parts = {}
    for key in PART_KEYS:
        name = f"answer_{key}"
        if name in submission.texts:
            parts[key] = _grade_text(checker, key, submission.texts[name], fingerprints)
        else:
            parts[key] = _zero(key, "missing", submission.reasons.get(name, "missing"))
    return _record(submission.student_id, path, parts, submission.errors, submission.elapsed)


def _grade_text(checker, key, text, fingerprints) -> dict:
    from lib.grading import wire

    try:
        answer = wire.loads(text)
    except wire.WireError as error:
        return _zero(key, "missing", f"answer_{key}: {error}")
    return _grade_part(checker, key, answer, fingerprints)


def _grade_part(checker, key, answer, fingerprints) -> dict:
    try:
        result = checker.grade(key, answer, fingerprints)
        return {"verdict": str(result.verdict), "points": float(result.points),
                "max_points": int(result.max_points), "feedback": str(result.feedback),
                "mistakes": [str(m) for m in result.mistakes]}
    except Exception as error:  # a checker bug must not cost the student: a person decides
        return _zero(key, "undecided", f"the checker failed on this answer "
                                       f"({type(error).__name__}: {str(error)[:200]})")


def _zero(key, verdict, feedback) -> dict:
    return {"verdict": verdict, "points": 0.0, "max_points": MAX_POINTS[key],
            "feedback": feedback, "mistakes": []}


def _record(student, path, parts, errors, elapsed) -> dict:
    return {"student": student, "file": str(path), "parts": parts,
            "total": sum(p["points"] for p in parts.values()),
            "max_total": sum(MAX_POINTS.values()),
            "review": [k for k, p in parts.items() if p["verdict"] == "undecided"],
            "errors": list(errors), "elapsed": round(elapsed, 2)}


def failed_record(student, path, reason) -> dict:
    """The record of a notebook the grader itself could not finish: zero, with the reason."""
    parts = {key: _zero(key, "missing", f"not graded: {reason}") for key in PART_KEYS}
    return _record(student, path, parts, [reason], 0.0)


# ----------------------------------------------------------------------------- workers
def _worker_main(argv) -> int:
    """A worker process: read notebook paths (JSON lines) on stdin, answer ``RESULT {json}``
    lines on stdout. Anything else it prints goes to stderr, so it cannot corrupt the reply."""
    parser = argparse.ArgumentParser(prog="python -m lib.grade --worker")
    parser.add_argument("--timeout", type=float, required=True)
    parser.add_argument("--cell-timeout", type=float, required=True)
    parser.add_argument("--memory", type=int, required=True)
    options = parser.parse_args(argv)
    replies = os.fdopen(os.dup(sys.stdout.fileno()), "w", buffering=1)
    sys.stdout = sys.stderr
    from lib.grading import checks

    fingerprints = checks.load_fingerprints()
    for line in sys.stdin:
        path = json.loads(line)

        def on_kernel(pid):
            replies.write(f"{_KERNEL}{pid}\n")

        record = grade_notebook(path, timeout=options.timeout, cell_timeout=options.cell_timeout,
                                memory_mb=options.memory, checker=checks,
                                fingerprints=fingerprints, on_kernel=on_kernel)
        replies.write(_RESULT + json.dumps(record) + "\n")
    return 0


class WorkerFailed(Exception):
    pass


def worker_command(timeout: float, cell_timeout: float, memory_mb: int) -> list[str]:
    return [sys.executable, "-m", "lib.grade", "--worker", "--timeout", str(timeout),
            "--cell-timeout", str(cell_timeout), "--memory", str(memory_mb)]


class _Worker:
    """One worker process, its kernel's pid, and line-by-line replies with a deadline."""

    def __init__(self, timeout: float, cell_timeout: float, memory_mb: int, log):
        env = dict(os.environ)
        # the workers import this very lib, wherever it is
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
        self.process = subprocess.Popen(
            worker_command(timeout, cell_timeout, memory_mb), stdin=subprocess.PIPE,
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


def hard_limit(timeout: float) -> float:
    """Seconds the pool grants one notebook before killing its worker: the notebook's limit,
    the kernel's start, the read-outs and the grading, with room for a loaded machine."""
    return 2 * timeout + 180.0


def grade_all(paths: list[Path], ids: list[str], *, jobs: int, timeout: float,
              cell_timeout: float, memory_mb: int = 2048, progress=None) -> list[dict]:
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
                    worker = _Worker(timeout, cell_timeout, memory_mb, log)
                record = worker.grade(paths[index], hard_limit(timeout))
                record["student"] = ids[index]
            except (WorkerFailed, OSError, ValueError) as error:
                if worker is not None:
                    worker.kill()
                worker = None
                record = failed_record(ids[index], paths[index], str(error))
            records[index] = record
            if progress:
                progress(record)
        if worker is not None:
            worker.close()

    threads = [threading.Thread(target=slot, daemon=True) for _ in range(min(jobs, len(paths)))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    log.close()
    return records


# ----------------------------------------------------------------------------- the outputs
def _points(value: float) -> str:
    return f"{value:g}"


def write_csv(path: Path, records: list[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="", encoding="utf-8") as out:
        writer = csv.writer(out)
        writer.writerow(["student", *PART_KEYS, "total", "review", "errors"])
        for r in records:
            errors = "; ".join(r["errors"])
            writer.writerow([r["student"], *(_points(r["parts"][k]["points"]) for k in PART_KEYS),
                             _points(r["total"]), " ".join(r["review"]),
                             errors if len(errors) <= 200 else errors[:197] + "..."])


def write_json(path: Path, records: list[dict], settings: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    document = {"max_points": MAX_POINTS, "settings": settings,
                "students": {r["student"]: r for r in records}}
    path.write_text(json.dumps(document, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--worker"]:
        return _worker_main(argv[1:])
    parser = _parser()
    args = parser.parse_args(argv)
    paths, problems = find_submissions(args.submissions)
    if problems and not paths:
        parser.error("SUBMISSIONS: " + "; ".join(problems))
    if args.out.is_dir():
        parser.error(f"--out: {args.out} is a folder; give the CSV file to write")
    feedback = args.feedback or args.out.with_suffix(".json")
    cell_timeout = min(args.cell_timeout or args.timeout, args.timeout)
    for problem in problems:
        print(f"warning: {problem}", file=sys.stderr)
    ids = student_ids(paths)
    start = time.monotonic()
    done = [0]

    def progress(record):
        done[0] += 1
        flag = f"  [{'; '.join(record['errors'])[:70]}]" if record["errors"] else ""
        print(f"[{done[0]}/{len(paths)}] {record['student']}: {_points(record['total'])}/"
              f"{record['max_total']}{flag}", flush=True)

    records = grade_all(paths, ids, jobs=args.jobs, timeout=args.timeout,
                        cell_timeout=cell_timeout, memory_mb=args.memory, progress=progress)
    write_csv(args.out, records)
    write_json(feedback, records, {"timeout": args.timeout, "cell_timeout": cell_timeout,
                                   "memory_mb": args.memory, "jobs": args.jobs})
    elapsed = time.monotonic() - start
    totals = [r["total"] for r in records]
    review = sum(len(r["review"]) for r in records)
    broken = sum(1 for r in records if r["errors"])
    print(f"graded {len(records)} submissions in {elapsed:.1f} s: mean "
          f"{sum(totals) / len(totals):.1f}/{records[0]['max_total']}, {broken} with errors, "
          f"{review} parts to review -> {args.out}, {feedback}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
