"""The instructor's grader: a class of 50 submissions graded by ``python -m lib.grade`` on 2
workers (target: 60 s on the 2-core machine). The class: 38 complete notebooks with correct
answers (each part derived as the chapters do it), 7 with a wrong answer (the corpus's wrong
answers in turn), and 5 hostile ones (an endless loop, an exception, file reading, enormous
output, a file that is no notebook). A class whose answers take the corpus's every correct
form in turn costs more, mostly in the students' own code: some forms derive the answer with
sympy for seconds (``_class(folder, every_form=True)``).

Baselines, measured in the same run: executing the same 50 notebooks plainly — nbclient, a
fresh unsandboxed kernel each, 2 at a time, no answers taken out, no grading; and starting and
stopping one bare kernel. Also, what one notebook costs inside the grader, part by part, so
that the figures say where the time goes.
"""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from run import Row, timed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from tests.grading.corpus import submissions  # noqa: E402
from tests.grading.corpus.answers import CORPUS  # noqa: E402

COUNT, JOBS, TIMEOUT = 50, 2, 20  # seconds per notebook: the endless loop costs this
#: ``BENCH_GRADE_CLASS=500 python3 -m lib.tasks bench grade`` grades a class of 500 instead
#: (the issue's "500 in 10 minutes"; its baseline run then takes as long again)
COUNT = int(os.environ.get("BENCH_GRADE_CLASS", COUNT))
HOSTILE = ("endless_loop", "exception", "reads_files", "enormous_output", "not_a_notebook")
WRONG = 7
# 1d and 1e re-define answer_1a ... answer_1c: they go first, so that a wrong 1a stays wrong
ORDER = ("1d", "1e", "1a", "1b", "1c", "2a", "2b")


def _class(folder: Path, every_form: bool) -> list[Path]:
    """The class: its correct answers are the corpus's first (the derivation as the chapters
    do it) or, with ``every_form``, each correct form in turn — some of which derive the
    answer with sympy in the notebook itself, for seconds."""
    correct = {p: itertools.cycle([c.code for c in CORPUS
                                   if c.part == p and c.verdict == "correct"][:None if
                                                                               every_form else 1])
               for p in ORDER}
    wrong = itertools.cycle([c for c in CORPUS if c.verdict == "wrong"
                             and "huge" not in c.name])
    mark = folder / "never"
    notebooks = []
    for i in range(COUNT - len(HOSTILE)):
        replace = {}
        if i < WRONG:
            case = next(wrong)
            replace[case.part] = case.code
        codes = {p: replace.get(p, next(correct[p])) for p in ORDER}
        cells = [c for p in ORDER for c in (codes[p], f'check("{p}", answer_{p})')]
        notebooks.append(submissions.Notebook(f"student{i:02d}", tuple(cells)))
    notebooks += [n for n in submissions.NOTEBOOKS if n.name in HOSTILE]
    return [submissions.write(n, folder, ROOT, mark) for n in notebooks]


def _grade(folder: Path, *options: str) -> float:
    out = folder.parent / "grades.csv"
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "lib.grade", str(folder), "--out", str(out),
                    "--jobs", str(JOBS), "--timeout", str(TIMEOUT), *options], cwd=ROOT,
                   check=True, capture_output=True)
    return time.perf_counter() - start


def _execute_plainly(paths: list[Path]) -> None:
    import nbformat
    from nbclient import NotebookClient

    def one(path):
        try:
            notebook = nbformat.read(path, as_version=4)
        except Exception:
            return  # the file that is no notebook: nothing to run
        client = NotebookClient(notebook, timeout=TIMEOUT, allow_errors=True,
                                kernel_name="python3", resources={"metadata": {"path": ROOT}})
        try:
            client.execute()
        except Exception:
            pass  # the endless loop's timeout, the enormous output

    with ThreadPoolExecutor(JOBS) as pool:
        list(pool.map(one, paths))


def _bare_kernel() -> None:
    from jupyter_client import KernelManager

    manager = KernelManager(kernel_name="python3")
    manager.start_kernel()
    client = manager.client()
    client.start_channels()
    client.wait_for_ready(timeout=60)
    client.stop_channels()
    manager.shutdown_kernel(now=True)


def _kernel_start(isolate: bool) -> float:
    """Start one kernel (in its sandbox, or not) until it answers, then close it."""
    from lib.grading import isolation
    from lib.grading.kernel import Kernel, edition_copy

    kernel = Kernel(edition_copy(ROOT), isolation.Limits(), 300, isolate)
    start = time.perf_counter()
    problem = kernel.start(60)
    elapsed = time.perf_counter() - start
    kernel.close()
    assert problem is None, problem
    return elapsed


def _bare_sandbox() -> None:
    """The sandbox alone: a cgroup and bubblewrap's namespaces and mounts around /bin/true."""
    from lib.grading import cgroups, isolation

    cgroup = cgroups.Cgroup(f"lib-grade-bench-{time.monotonic_ns()}", isolation.Limits())
    try:
        subprocess.run(cgroup.enter_command([
            "bwrap", "--unshare-user", "--unshare-pid", "--unshare-ipc", "--unshare-net",
            "--unshare-uts", "--disable-userns", "--die-with-parent", "--ro-bind", "/usr", "/usr",
            *isolation.system_links(), "--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp",
            "--", "/bin/true"]), check=True)
    finally:
        cgroup.kill()
        cgroup.remove()


def _one_notebook_parts(folder: Path, repeat: int) -> list[Row]:
    """Inside one grading process: a kernel's start with and without the sandbox, one
    complete notebook in the sandbox, and the checker on its answers."""
    from lib.grading import checks, runner, wire

    good = submissions.write(submissions.NOTEBOOKS[0], folder, ROOT, folder / "never")
    start = time.perf_counter()
    submission = runner.run_submission(good)
    first = time.perf_counter() - start
    run, _ = timed(lambda: runner.run_submission(good), repeat)
    sandboxed = sorted(_kernel_start(True) for _ in range(max(repeat, 3)))[max(repeat, 3) // 2]
    plain = sorted(_kernel_start(False) for _ in range(max(repeat, 3)))[max(repeat, 3) // 2]
    sandbox, _ = timed(_bare_sandbox, max(repeat, 5))
    fingerprints = checks.load_fingerprints()
    grading, _ = timed(lambda: [checks.grade(key[-2:], wire.loads(text), fingerprints)
                                for key, value in submission.texts.items()
                                for text in [value]], repeat)
    bare, _ = timed(_bare_kernel, repeat)
    return [
        Row("grader: a kernel's start in its sandbox (target: the sandbox <= 0.3 s)",
            sandboxed, max(repeat, 3), "the same kernel started without the sandbox", plain,
            f"the sandbox's own cost: {sandboxed - plain:+.3f} s"),
        Row("grader: the sandbox alone (cgroup + bubblewrap around /bin/true)", sandbox,
            max(repeat, 5), "the same kernel started without the sandbox", plain),
        Row("grader: the first notebook of a worker", first, 1,
            "start and stop a bare kernel", bare),
        Row("grader: run one complete notebook in the sandbox", run, repeat,
            "start and stop a bare kernel", bare),
        Row("grader: check its 7 answers (grader side)", grading, repeat,
            "start and stop a bare kernel", bare),
    ]


def measure(repeat: int) -> list[Row]:
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "class"
        folder.mkdir()
        paths = _class(folder, every_form=False)
        graded = sorted(_grade(folder) for _ in range(repeat))[repeat // 2]
        unisolated = _grade(folder, "--unsafe-no-isolation")
        plain, _ = timed(lambda: _execute_plainly(paths), 1)
        bare, _ = timed(_bare_kernel, max(repeat, 3))
        rows = [
            Row(f"grade {COUNT} submissions, CLI, {JOBS} workers (target {COUNT * 1.2:g} s)",
                graded, repeat,
                f"execute them plainly (nbclient, {JOBS} at a time)", plain,
                f"--timeout {TIMEOUT}; {len(HOSTILE)} hostile incl. an endless loop"),
            Row(f"grade {COUNT} submissions, CLI, {JOBS} workers", graded, repeat,
                "the same without the sandbox (--unsafe-no-isolation)", unisolated),
            Row(f"grade {COUNT} submissions, CLI, {JOBS} workers", graded, repeat,
                "start and stop a bare kernel", bare),
        ]
        parts = Path(tmp) / "parts"
        parts.mkdir()
        rows += _one_notebook_parts(parts, repeat)
    return rows
