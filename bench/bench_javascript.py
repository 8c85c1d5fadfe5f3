"""lib/book/javascript.py: the generated physics in headless Chromium, the cost of one explorer
redraw's computation.

Rows (each a median over ``repeat`` batches of 50 timings taken inside the page, with
``performance.now()``):

- the four-bar's τ, angles, rates and pin forces over one revolution, 720 crank angles, at a
  constant crank rate — what a slider's input event recomputes before drawing; baseline: the
  same loop calling only ``Math.cos`` and ``Math.sin`` per angle (each timing is of 20 loops,
  divided by 20: a headless page's clock has 0.1 ms resolution);
- exercise 1's three formulations' accelerations at 3 × 4 × 500 RK4 stages (three formulations
  over 500 steps); baseline: as many calls of ``Math.sin``.

Skipped (no rows) without Chromium on PATH.
"""

from __future__ import annotations

import shutil
import statistics
import sys
from pathlib import Path

from run import Row

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

_FOURBAR = """([p, n]) => {
  const REPS = 20;  // timer resolution is 0.1 ms in a headless page: time 20 at once
  const times = [], base = [];
  for (let k = 0; k < 50; k++) {
    let start = performance.now(), sink = 0;
    for (let r = 0; r < REPS; r++) {
      for (let i = 0; i < n; i++) {
        const row = fourbar.inverseDynamics(p, 2 * Math.PI * i / n, 2.0, 0.0, 1);
        sink += row ? row[0] : 0;
      }
    }
    times.push((performance.now() - start) / REPS);
    start = performance.now();
    for (let r = 0; r < REPS; r++) {
      for (let i = 0; i < n; i++) sink += Math.cos(i + r) + Math.sin(i - r);
    }
    base.push((performance.now() - start) / REPS);
    window.sink = sink;
  }
  return [times, base];
}"""

_EXERCISE1 = """(n) => {
  const REPS = 20;
  const p = [1.0, 2.0, 0.5, 9.81], s = [0, 0, 0.3, 0, 0, 1], f = [0, 0, 1, 0];
  const noop = (a, b, c) => a;
  const times = [], base = [];
  for (let k = 0; k < 50; k++) {
    let start = performance.now(), sink = 0;
    for (let r = 0; r < REPS; r++) {
      for (let i = 0; i < n; i++) {
        s[2] = 0.3 + 1e-6 * i;
        sink += exercise1.approach1(p, s, f)[2] + exercise1.approach2(p, s, f)[2]
          + exercise1.newton_euler(p, s, f)[2];
      }
    }
    times.push((performance.now() - start) / REPS);
    start = performance.now();
    for (let r = 0; r < REPS; r++) {
      for (let i = 0; i < 3 * n; i++) sink += noop(p, s, f)[0] + Math.sin(i);
    }
    base.push((performance.now() - start) / REPS);
    window.sink = sink;
  }
  return [times, base];
}"""


def measure(repeat: int) -> list[Row]:
    executable = next((p for p in map(shutil.which, ("chromium", "chromium-browser")) if p),
                      None)
    if executable is None:
        print("bench_javascript: no Chromium on PATH, skipped", file=sys.stderr)
        return []
    from playwright.sync_api import sync_playwright

    from lib.book import javascript
    from lib.fourbar import FourBar

    lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5, 0.1, 1.5, 0.8)
    rows = []
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable,
                                             args=["--no-sandbox", "--disable-gpu"])
        page = browser.new_page()
        page.set_content("<!doctype html><title>bench</title>")
        for name, source in (("fourbar", javascript.fourbar_module()),
                             ("exercise1", javascript.exercise1_module())):
            page.evaluate(javascript.LOADER, [name, source])
        four, four_base, ex1, ex1_base = [], [], [], []
        for _ in range(repeat):
            t, b = page.evaluate(_FOURBAR, [list(lb.values), 720])
            four.append(statistics.median(t) / 1000)
            four_base.append(statistics.median(b) / 1000)
            t, b = page.evaluate(_EXERCISE1, 4 * 500)
            ex1.append(statistics.median(t) / 1000)
            ex1_base.append(statistics.median(b) / 1000)
        browser.close()
    rows.append(Row("javascript: four-bar inverse dynamics, 720 angles (one redraw)",
                    statistics.median(four), repeat, "720 × (cos, sin)",
                    statistics.median(four_base), "budget: 16 ms per frame, drawing included"))
    rows.append(Row("javascript: exercise 1, 3 formulations × 2000 RK4 stages",
                    statistics.median(ex1), repeat, "6000 calls of Math.sin",
                    statistics.median(ex1_base), "budget: 50 ms per redraw"))
    return rows
