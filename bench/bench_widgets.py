"""The explorers' callbacks: what one control change costs, from the new value to the new PNG
in the widget (target: 100 ms median). Baseline, in the same run: rendering the same figure to
PNG with nothing recomputed."""

from __future__ import annotations

import io
import statistics
import time

import numpy as np
from run import Row, timed

from lib.book.widgets import Exercise1Explorer, FourbarExplorer


def _median_change(control, values) -> float:
    times = []
    for value in values:
        start = time.perf_counter()
        control.value = value
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def measure(repeat: int) -> list[Row]:
    rows = []
    fourbar = FourbarExplorer()
    fourbar.update_linkage()
    png, _ = timed(lambda: fourbar.figure.savefig(io.BytesIO(), format="png"), max(repeat, 5))
    count = max(repeat, 5) * 4
    rows.append(Row("four-bar explorer: a length slider", _median_change(
        fourbar.controls["h"], list(np.linspace(2.7, 3.3, count))), count,
        "PNG render of its figure", png))
    rows.append(Row("four-bar explorer: one Play frame", _median_change(
        fourbar.frame, list(range(1, count + 1))), count, "PNG render of its figure", png))
    ex1 = Exercise1Explorer()
    ex1.update()
    png1, _ = timed(lambda: ex1.figure.savefig(io.BytesIO(), format="png"), max(repeat, 5))
    rows.append(Row("exercise-1 explorer: a force slider", _median_change(
        ex1.controls["f1x"], list(np.linspace(-3, 3, count))), count,
        "PNG render of its figure", png1))
    return rows
