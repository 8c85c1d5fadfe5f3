"""The book live: JupyterLab started by the ``lab`` task, the four-bar notebook run from its menu
in headless Chromium, and the explorer driven there with the keyboard and with an ``input``
event. What a reader does with ``python3 -m lib.tasks lab``, checked end to end: the server
starts, the kernel runs the notebook, anywidget renders the explorer in the live page with no
console error, the slider redraws the linkage and τ(t), and the new value reaches the kernel's
Python object.

The server runs with its own temporary Jupyter directories (configuration, data, runtime, lab
settings and workspaces, IPython's), so nothing of the user's is read or written; autosave is
off, and the notebook's file is checked still without outputs at the end. The server and its
kernels are shut down, and checked gone, whatever the test's outcome.
"""

from __future__ import annotations

import ast
import json
import os
import re
import secrets
import signal
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

from lib import fourbar, tasks

NOTEBOOK = tasks.ROOT / "book" / "fourbar_motion.ipynb"
START_TIMEOUT = 60  # s, for the server to answer /api/status
RUN_TIMEOUT = 150_000  # ms, for the kernel to run the notebook and the explorer to show

EXPLORER = ".pmb-fourbar"
COUPLER = f"{EXPLORER} .pmb-linkage line.pmb-coupler"
TAU = f'{EXPLORER} svg.pmb-plot polyline[data-name="tau"]'
H_SLIDER = f'{EXPLORER} input[type="range"][name="h"]'
KERNEL_IDLE = re.compile(r"^(?!No Kernel).+ \| Idle$")  # the status bar's kernel item


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _descendants(pid: int) -> set[int]:
    """The processes below ``pid`` (Linux /proc): the kernels start in sessions of their own,
    so a signal to the server's process group would not reach them."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            parents[int(entry.name)] = int(stat.rsplit(")", 1)[1].split()[1])
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


class Lab:
    """A running JupyterLab: its base URL, token, process, runtime folder and log."""

    def __init__(self, url, token, process, runtime, log):
        self.url, self.token, self.process, self.runtime, self.log = (url, token, process,
                                                                     runtime, log)

    def log_text(self) -> str:
        return self.log.read_text(errors="replace")[-6000:]

    def api(self, path, method="GET"):
        request = urllib.request.Request(f"{self.url}api/{path}", method=method,
                                         headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(request, timeout=10) as response:
            body = response.read()
        return json.loads(body) if body else None


def _jupyter_environment(home: Path) -> dict:
    """os.environ with every Jupyter and IPython directory in ``home``; JupyterLab's settings
    there turn autosave off, so that running the cells never writes the notebook's file."""
    folders = {"JUPYTER_CONFIG_DIR": "config", "JUPYTER_DATA_DIR": "data",
               "JUPYTER_RUNTIME_DIR": "runtime", "JUPYTERLAB_SETTINGS_DIR": "lab-settings",
               "JUPYTERLAB_WORKSPACES_DIR": "lab-workspaces", "IPYTHONDIR": "ipython"}
    environment = dict(os.environ)
    for variable, name in folders.items():
        (home / name).mkdir()
        environment[variable] = str(home / name)
    settings = home / "lab-settings" / "@jupyterlab" / "docmanager-extension"
    settings.mkdir(parents=True)
    (settings / "plugin.jupyterlab-settings").write_text(json.dumps({"autosave": False}))
    return environment


def _stop(lab: Lab) -> None:
    """Shut the server down as its own API does (its kernels first), then make sure: SIGTERM,
    SIGKILL, and SIGKILL to any kernel still there. Fails when anything had to be killed."""
    process = lab.process
    kernels = _descendants(process.pid)
    if process.poll() is None:
        try:
            lab.api("shutdown", method="POST")
        except OSError:
            pass
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
    deadline = time.monotonic() + 10
    while any(_alive(pid) for pid in kernels) and time.monotonic() < deadline:
        time.sleep(0.1)
    left = sorted(pid for pid in kernels if _alive(pid))
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes of the server still running after its shutdown: {left}"


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab as ``python3 -m lib.tasks lab`` starts it (:func:`lib.tasks.lab_command`: the
    notebooks of book/, --allow-root as root), on a free port with a random token."""
    home = tmp_path_factory.mktemp("jupyter")
    environment = _jupyter_environment(home)
    port, token = _free_port(), secrets.token_hex(24)
    command = tasks.lab_command([f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
                                 "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={token}",
                                 "--no-browser"])
    log_path = home / "server.log"
    with log_path.open("w") as log:
        process = subprocess.Popen([str(part) for part in command], cwd=tasks.ROOT,
                                   env=environment, stdin=subprocess.DEVNULL, stdout=log,
                                   stderr=subprocess.STDOUT)
    running = Lab(f"http://127.0.0.1:{port}/", token, process, home / "runtime", log_path)
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while True:
            assert process.poll() is None, (
                f"JupyterLab exited with {process.returncode}:\n{running.log_text()}")
            try:
                running.api("status")
                break
            except OSError:
                pass
            assert time.monotonic() < deadline, (
                f"JupyterLab did not answer /api/status in {START_TIMEOUT} s:\n"
                f"{running.log_text()}")
            time.sleep(0.25)
        yield running
    finally:
        _stop(running)


def _kernel_value(lab: Lab, name: str) -> list:
    """The trait ``name`` of every FourbarExplorer in the notebook's kernel, read over a second
    connection to the kernel (a silent user expression: nothing shows in the notebook)."""
    from jupyter_client import BlockingKernelClient

    (session,) = [s for s in lab.api("sessions") if s["path"].endswith(NOTEBOOK.name)]
    client = BlockingKernelClient(
        connection_file=str(lab.runtime / f"kernel-{session['kernel']['id']}.json"))
    client.load_connection_file()
    client.start_channels()
    try:
        expression = (f"[w.{name} for w in __import__('gc').get_objects() "
                      "if type(w).__name__ == 'FourbarExplorer']")
        reply = client.execute_interactive("", silent=True, store_history=False,
                                           user_expressions={"value": expression}, timeout=30)
    finally:
        client.stop_channels()
    result = reply["content"]["user_expressions"]["value"]
    assert result["status"] == "ok", result
    return ast.literal_eval(result["data"]["text/plain"])


def _figure(page) -> dict:
    coupler = page.locator(COUPLER)
    return {"coupler": [coupler.get_attribute(k) for k in ("x1", "y1", "x2", "y2")],
            "tau": page.locator(TAU).get_attribute("points"),
            "label": page.locator(EXPLORER).evaluate("el => el.parentElement.pmbExplorer.label()"),
            "h": float(page.locator(H_SLIDER).input_value())}


def _assert_redrawn(before: dict, after: dict, lab: Lab) -> None:
    """The drawing and the plot follow the slider; the label names the lengths' Grashof class
    (as lib.fourbar.grashof does); the kernel's explorer holds the new h."""
    assert after["h"] != before["h"]
    assert after["coupler"] != before["coupler"], "the coupler did not move with h"
    assert after["tau"] != before["tau"], "τ(t) was not redrawn for the new h"
    linkage = fourbar.FourBar(a=1.0, h=after["h"], b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
    grashof = fourbar.grashof(linkage)
    assert grashof.grashof and after["label"].startswith(f"{grashof.label}; "), after["label"]
    deadline = time.monotonic() + 15
    while (held := _kernel_value(lab, "h")) != [pytest.approx(after["h"])]:
        assert time.monotonic() < deadline, (
            f"the kernel's explorer holds h = {held}, the page shows {after['h']}")
        time.sleep(0.25)


# browser first: without Chromium the test skips before the server starts
def test_the_fourbar_explorer_runs_live_in_jupyterlab(browser, lab, artifacts):
    errors = []
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    page.on("console", lambda message: message.type == "error" and errors.append(
        f"console: {message.text} {message.location}"))
    page.on("pageerror", lambda error: errors.append(f"page error: {error}"))
    try:
        # lab_command serves book/ (--notebook-dir), so the notebook is at the root of the tree
        page.goto(f"{lab.url}lab/tree/{NOTEBOOK.name}?token={lab.token}")
        # The kernel is ready when the status bar names it idle: "Python 3 (ipykernel) | Idle"
        # comes after Initializing, Connecting, Unknown, Busy (its kernel_info); the notebook's
        # own execution indicator says idle before the kernel even starts, and Run All Cells
        # clicked then does nothing.
        page.locator(".jp-StatusBar-Item", has_text=KERNEL_IDLE).wait_for(timeout=60_000)
        # Run → Run All Cells, as a reader does
        page.locator(".lm-MenuBar-item", has_text=re.compile(r"^Run$")).click()
        page.locator(".lm-Menu").get_by_role("menuitem", name="Run All Cells",
                                             exact=True).click()
        page.wait_for_function(
            "() => [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')]"
            ".some(p => /\\[(\\*|\\d+)\\]/.test(p.textContent))", timeout=15_000)

        explorer = page.locator(f"{EXPLORER} .pmb-linkage")
        explorer.wait_for(state="attached", timeout=RUN_TIMEOUT)
        explorer.scroll_into_view_if_needed()
        explorer.wait_for(state="visible", timeout=30_000)
        page.wait_for_function(
            "selector => document.querySelector(selector)?.getAttribute('x2') !== null",
            arg=COUPLER, timeout=30_000)
        start = _figure(page)
        assert start["h"] == 3.0 and start["label"].startswith("crank-rocker; "), start
        assert _kernel_value(lab, "h") == [3.0]

        # the keyboard: five steps of 0.01 m
        page.locator(H_SLIDER).focus()
        for _ in range(5):
            page.keyboard.press("ArrowRight")
        keyed = _figure(page)
        assert keyed["h"] == pytest.approx(3.05)
        _assert_redrawn(start, keyed, lab)

        # a value set as a script (or a drag) sets it: the input event
        page.locator(H_SLIDER).evaluate(
            "input => { input.value = '3.5';"
            " input.dispatchEvent(new Event('input', {bubbles: true})); }")
        dragged = _figure(page)
        assert dragged["h"] == 3.5
        _assert_redrawn(keyed, dragged, lab)

        page.locator(EXPLORER).scroll_into_view_if_needed()
        page.screenshot(path=str(artifacts / "lab-fourbar.png"))  # JupyterLab, the explorer
        assert not errors, "console errors in live JupyterLab:\n" + "\n".join(errors)
    except Exception:
        page.screenshot(path=str(artifacts / "lab-fourbar-failure.png"), full_page=True)
        raise
    finally:
        page.close()
    # a save after Run All would leave outputs in the file, committed without any (see
    # tests/test_notebooks.py); another edit of the file meanwhile would not
    saved = [k for k, cell in enumerate(nbformat.read(NOTEBOOK, as_version=4).cells)
             if cell.cell_type == "code" and (cell.outputs or cell.execution_count is not None)]
    assert not saved, f"JupyterLab saved the notebook's file: cells {saved} have outputs"


def test_the_check_fails_on_a_figure_the_slider_did_not_redraw():
    """The live test's check, planted with a mistake: the slider moved, the figure stayed."""
    before = {"coupler": ["1", "0", "2.5", "-2"], "tau": "58,10 60,12", "h": 3.0,
              "label": "crank-rocker; assembles at every crank angle (a full revolution)"}
    with pytest.raises(AssertionError, match="the coupler did not move"):
        _assert_redrawn(before, {**before, "h": 3.05}, lab=None)
    with pytest.raises(AssertionError, match="τ"):
        _assert_redrawn(before, {**before, "h": 3.05, "coupler": ["1", "0", "2.6", "-2"]},
                        lab=None)
