"""lib/book/explorers/: what a reader waits for, in headless Chromium, on the explorers
themselves (their own module, mounted with lib.book.explorers.controls.MOUNT).

Rows (medians over ``repeat`` batches; each batch the median of its readings):

- four-bar: a slider's input event → the new frame ready to paint (the handler, the
  recomputed revolution with τ and the four pin forces at 721 angles, the SVG updates, style
  and layout); 40 readings per batch, alternating the coupler length. Budget 16 ms, a frame.
  Baseline: the same with only the readout updated (the θ slider of a paused crank).
- four-bar: dragging, one input per display frame for 2 s: the frames/s kept, against an
  empty requestAnimationFrame loop.
- four-bar: Play, frames per second over 2 s. Budget ≥ 55 frames/s. Baseline: an empty
  requestAnimationFrame loop (the display rate of the headless page).
- exercise 1: a control change → redraw, the three formulations and the two Cartesian runs
  integrated over the explorer's default interval (2 s, step 10 ms). Budget 50 ms. Baseline:
  the same change with the integration interval at its shortest (0.5 s).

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

_INPUT = """([name, values]) => {
  const input = document.querySelector(`input[name=${name}]`);
  const plot = document.querySelector(".pmb-plot");
  const times = [];
  for (const value of values) {
    const start = performance.now();
    input.value = value; input.dispatchEvent(new Event("input"));
    plot.getBoundingClientRect();  // style and layout of the new frame, as the paint needs
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return times[times.length >> 1];
}"""

_DRAG = """async ([name, values]) => {
  // a drag: one input event per display frame, for 2 s; the frames/s it keeps
  const input = document.querySelector(`input[name=${name}]`);
  const frame = () => new Promise(resolve => requestAnimationFrame(resolve));
  let count = 0;
  const start = performance.now();
  while (performance.now() - start < 2000) {
    input.value = values[count % values.length];
    input.dispatchEvent(new Event("input"));
    await frame();
    count++;
  }
  return count / ((performance.now() - start) / 1000);
}"""

_PLAY = """async () => {
  const frame = () => new Promise(resolve => requestAnimationFrame(resolve));
  const button = document.querySelector(".pmb-play");
  let count = 0, start = null;
  const theta = () => window.pmbState.theta;
  button.click();
  await frame();
  let last = theta();
  start = performance.now();
  while (performance.now() - start < 2000) {
    await frame();
    if (theta() !== last) { count++; last = theta(); }
  }
  const elapsed = (performance.now() - start) / 1000;
  button.click();
  let empty = 0;
  const t0 = performance.now();
  while (performance.now() - t0 < 2000) { await frame(); empty++; }
  return [count / elapsed, empty / ((performance.now() - t0) / 1000)];
}"""

_CHANGE = """([values]) => {
  const input = document.querySelector("input[name=f1x]");
  const times = [];
  for (const value of values) {
    const start = performance.now();
    input.value = value; input.dispatchEvent(new Event("input"));
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return times[times.length >> 1];
}"""


def _mount(browser, module, state):
    from lib.book.explorers import controls

    page = browser.new_page(viewport={"width": 688, "height": 900})
    page.set_content("<!doctype html><html><body style='margin:0 auto;max-width:688px'>"
                     "</body></html>")
    page.evaluate(controls.MOUNT, [module.esm(), controls.script("explorers.css"), state])
    return page


def measure(repeat: int) -> list[Row]:
    executable = next((p for p in map(shutil.which, ("chromium", "chromium-browser")) if p),
                      None)
    if executable is None:
        print("bench_explorers: no Chromium on PATH, skipped", file=sys.stderr)
        return []
    from playwright.sync_api import sync_playwright

    from lib.book.explorers import exercise1, fourbar

    defaults = {c.name: c.default for group in fourbar.CONTROLS.values() for c in group}
    four_state = {**defaults, "branch": "open", "theta": 0.0, "forces": ["O", "A", "B", "C"]}
    ex1_state = {c.name: c.default for group in exercise1.CONTROLS.values() for c in group}
    values = [3.0 + 0.01 * (k % 2) for k in range(40)]
    rows = {"input": [], "theta": [], "drag": [], "play": [], "raf": [], "change": [],
            "short": []}
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable,
                                             args=["--no-sandbox", "--disable-gpu"])
        page = _mount(browser, fourbar, four_state)
        for _ in range(repeat):
            rows["input"].append(page.evaluate(_INPUT, ["h", values]) / 1000)
            rows["theta"].append(page.evaluate(_INPUT, ["theta", [0.5, 0.51]]) / 1000)
            rows["drag"].append(page.evaluate(_DRAG, ["h", values]))
            fps, raf = page.evaluate(_PLAY)
            rows["play"].append(fps)
            rows["raf"].append(raf)
        page.close()
        page = _mount(browser, exercise1, ex1_state)
        forces = [0.5 + 0.1 * (k % 2) for k in range(20)]
        for _ in range(repeat):
            rows["change"].append(page.evaluate(_CHANGE, [forces]) / 1000)
        page.evaluate("document.querySelector('input[name=t_end]').value = 0.5;"
                      "document.querySelector('input[name=t_end]')"
                      ".dispatchEvent(new Event('input'))")
        for _ in range(repeat):
            rows["short"].append(page.evaluate(_CHANGE, [forces]) / 1000)
        page.close()
        browser.close()
    m = {k: statistics.median(v) for k, v in rows.items()}
    return [
        Row("explorer: four-bar slider input → frame ready (τ and 4 pin forces, 721 angles)",
            m["input"], repeat, "the crank-angle slider (one frame, no revolution)",
            m["theta"], "budget: 16 ms"),
        Row("explorer: four-bar dragging a slider, seconds per frame", 1 / m["drag"], repeat,
            "an empty requestAnimationFrame loop", 1 / m["raf"],
            f"{m['drag']:.1f} frames/s while dragging (display: {m['raf']:.1f})"),
        Row("explorer: four-bar Play, seconds per frame", 1 / m["play"], repeat,
            "an empty requestAnimationFrame loop", 1 / m["raf"],
            f"{m['play']:.1f} frames/s (display: {m['raf']:.1f}); budget ≥ 55 frames/s"),
        Row("explorer: exercise 1 control change → redraw (2 s at 10 ms, 5 integrations)",
            m["change"], repeat, "the same over 0.5 s", m["short"], "budget: 50 ms"),
    ]
