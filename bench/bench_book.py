"""Book build (cold and cached), the whole test suite, and the slowest notebook.

Baselines, measured in the same run: executing an empty notebook (a kernel start and one cell)
for notebook times, and the cold build for the cached build.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from run import Row, timed

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
sys.path.insert(0, str(ROOT))
from lib.tasks import BUILD_COMMAND  # noqa: E402


def _build(out: Path) -> None:
    subprocess.run([BIN / "jupyter-book", *BUILD_COMMAND, "--path-output", out],
                   cwd=ROOT, check=True, capture_output=True)


def _execute(nb) -> None:
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(ROOT / "book")}}).execute()


def measure(repeat: int) -> list[Row]:
    rows = []
    cold, cached = [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            _build(Path(tmp))
            cold.append(time.perf_counter() - start)
            start = time.perf_counter()
            _build(Path(tmp))  # nothing changed: every notebook comes from the cache
            cached.append(time.perf_counter() - start)
    cold_s = statistics.median(cold)
    rows.append(Row("book build, cold (all notebooks executed)", cold_s, repeat))
    rows.append(Row("book build, cached (no change)", statistics.median(cached), repeat,
                    "cold build", cold_s))

    empty = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("pass")])
    empty_s, _ = timed(lambda: _execute(nbformat.from_dict(empty)), repeat)
    slowest = ("", 0.0)
    for path in sorted((ROOT / "book").rglob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        seconds, _ = timed(lambda nb=nb: _execute(nbformat.from_dict(nb)), repeat)
        if seconds > slowest[1]:
            slowest = (path.relative_to(ROOT).as_posix(), seconds)
    rows.append(Row(f"slowest notebook: {slowest[0]}", slowest[1], repeat,
                    "empty notebook", empty_s))

    suite_s, _ = timed(lambda: subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-n", "2", "--dist", "loadfile"],
        cwd=ROOT, check=True, capture_output=True), repeat)
    rows.append(Row("test suite (lint excluded, 2 workers)", suite_s, repeat))
    return rows
