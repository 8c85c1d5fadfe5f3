"""Print the book's benchmark table: medians over repeated runs, with ratios against a
baseline measured in the same run (so the figures compare across machines and loads).

    python3 -m lib.tasks bench                 # every bench/bench_*.py, 3 repeats
    python3 -m lib.tasks bench --repeat 5 book # only bench_book.py, 5 repeats

Each bench/bench_*.py module defines ``measure(repeat) -> list[Row]``. The table is printed
as Markdown and saved as JSON under bench/results/ (not committed).
"""

from __future__ import annotations

import argparse
import importlib
import json
import platform
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


@dataclass
class Row:
    name: str
    median_s: float
    runs: int
    baseline: str = ""
    baseline_s: float | None = None
    note: str = ""

    @property
    def ratio(self) -> float | None:
        return self.median_s / self.baseline_s if self.baseline_s else None


def timed(function, repeat: int) -> tuple[float, list[float]]:
    """Median wall time of ``function()`` over ``repeat`` calls, and all the times."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), times


def fresh_process_seconds(code: str, repeat: int, cwd: Path = HERE.parent) -> float:
    """Median of what ``code`` prints last (a duration it measured itself) over ``repeat`` fresh
    Python processes — for cold times, where nothing may be cached."""
    import subprocess

    times = []
    for _ in range(repeat):
        out = subprocess.run([sys.executable, "-c", code], cwd=cwd, check=True,
                             capture_output=True, text=True).stdout
        times.append(float(out.split()[-1]))
    return statistics.median(times)


def table(rows: list[Row]) -> str:
    lines = ["| measurement | median | runs | baseline | ratio | note |",
             "| --- | ---: | ---: | --- | ---: | --- |"]
    for r in rows:
        ratio = f"{r.ratio:.2f}" if r.ratio is not None else ""
        base = f"{r.baseline} ({r.baseline_s:.3g} s)" if r.baseline_s else r.baseline
        lines.append(f"| {r.name} | {r.median_s:.3g} s | {r.runs} | {base} | {ratio} | {r.note} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("only", nargs="*", help="names of bench modules, e.g. book")
    args = parser.parse_args(argv)
    modules = sorted(p.stem for p in HERE.glob("bench_*.py"))
    if args.only:
        modules = [m for m in modules if m.removeprefix("bench_") in args.only]
    rows: list[Row] = []
    for name in modules:
        print(f"running {name} ...", file=sys.stderr, flush=True)
        rows.extend(importlib.import_module(name).measure(args.repeat))
    print(table(rows))
    results = HERE / "results"
    results.mkdir(exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    (results / f"{stamp}.json").write_text(json.dumps(
        {"machine": platform.platform(), "python": sys.version,
         "rows": [asdict(r) | {"ratio": r.ratio} for r in rows]}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
