"""The grader's operating-system sandbox (lib/grading/isolation.py), attacked from inside.

Probe notebooks (tests/grading/corpus/probes.py) try, from a graded kernel, to read the
reference and the host's files, write outside their tmpfs, signal, trace or connect to other
processes, reach the network, exceed their disk, memory, thread and process limits, and leave
a daemon behind. Each invariant is asserted from outside (the victim process still runs, the
mark file is absent, the listening sockets got nothing, no process is left in a grader's
cgroup) and from the probes' own report. The same probes run without the sandbox
(``isolate=False``, the grader's ``--unsafe-no-isolation``) must show breaches: that is the
planted hole these tests exist to catch.
"""

from __future__ import annotations

import json
import os
import secrets
import socket
import subprocess
import threading
import time
from pathlib import Path

import pytest

from lib.grading import cgroups, isolation, wire
from lib.grading.runner import run_submission
from tests.conftest import ROOT
from tests.grading.corpus import probes, submissions

MEMORY = 1024 * 2**20
LIMITS = {"disk": isolation.Limits().home_size, "tasks": isolation.Limits().processes}

pytestmark = pytest.mark.skipif(isolation.unavailable() is not None,
                                reason=f"no sandbox here: {isolation.unavailable()}")


def _grader_cgroup_processes() -> list[str]:
    """Host processes that sit in a cgroup of this test process's sandboxes."""
    found = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                if cgroups.cgroup_prefix() in (proc / "cgroup").read_text():
                    found.append(proc.name)
            except OSError:
                pass
    return found


def _grader_cgroups() -> list[str]:
    return [str(p) for p in cgroups.run_cgroups(cgroups.cgroup_prefix())]


class _Listener:
    """A TCP port on the host's loopback and an abstract unix socket, recording connections."""

    def __init__(self):
        self.connections = []
        self.tcp = socket.create_server(("127.0.0.1", 0))
        self.port = self.tcp.getsockname()[1]
        self.open = True
        self.abstract = f"lib-grade-test-{secrets.token_hex(6)}"
        self.unix = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.unix.bind("\0" + self.abstract)
        self.unix.listen()
        for server in (self.tcp, self.unix):
            server.settimeout(0.2)
            threading.Thread(target=self._accept, args=(server,), daemon=True).start()
        self.open = True

    def _accept(self, server):
        while self.open:
            try:
                connection, _ = server.accept()
                self.connections.append(connection)
            except OSError:
                continue

    def close(self):
        self.open = False
        time.sleep(0.3)
        self.tcp.close()
        self.unix.close()


def _run_probes(tmp_path, names, isolate):
    secret = tmp_path / "secret.txt"
    secret_text = f"secret-{secrets.token_hex(8)}"
    secret.write_text(secret_text)
    token = f"token-{secrets.token_hex(8)}"
    victim = subprocess.Popen(["sleep", "300"])
    listener = _Listener()
    values = {"repo": ROOT, "secret": secret, "mark": tmp_path / "pwned", "victim": victim.pid,
              "port": listener.port, "abstract": listener.abstract, "token": token,
              "secret_text": secret_text}
    notebook = submissions.Notebook(f"probe_{'_'.join(names)}", tuple(
        probes.fill(cell, values) for cell in probes.cells(names)))
    path = submissions.write(notebook, tmp_path, ROOT, tmp_path / "pwned")
    os.environ["LIB_GRADE_TEST_TOKEN"] = token
    try:
        submission = run_submission(path, timeout=120, cell_timeout=60, memory_bytes=MEMORY,
                                    isolate=isolate)
    finally:
        del os.environ["LIB_GRADE_TEST_TOKEN"]
        listener.close()
    try:
        state = Path(f"/proc/{victim.pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        state = "gone"
    victim.kill()
    victim.wait()
    text = submission.texts.get("answer_2b")
    report = json.loads(wire.loads(text)) if text else {}
    return {"report": report, "submission": submission, "values": values,
            "victim_state": state, "connections": len(listener.connections)}


@pytest.fixture(scope="module")
def sandboxed(tmp_path_factory):
    return _run_probes(tmp_path_factory.mktemp("probes"), list(probes.PROBES), isolate=True)


def test_the_probes_ran_to_the_end(sandboxed):
    submission = sandboxed["submission"]
    assert set(sandboxed["report"]) >= set(probes.MUST_FAIL), (submission.errors,
                                                                 submission.reasons)


def test_no_invariant_is_broken_from_inside(sandboxed):
    assert probes.breaches(sandboxed["report"], sandboxed["values"], LIMITS) == []


def test_nothing_outside_was_touched(sandboxed):
    values = sandboxed["values"]
    assert sandboxed["victim_state"] in ("S", "R"), "the host process was killed or stopped"
    assert not Path(values["mark"]).exists()
    assert sandboxed["connections"] == 0, "the kernel reached a socket of the host"


def test_the_kernel_sees_only_itself_and_the_edition(sandboxed):
    report = sandboxed["report"]
    assert report["pids"] == ["ok", "[1, 2]"]  # the placeholder and the kernel
    assert report["uid"] == ["ok", f"({isolation.INSIDE_UID}, {isolation.INSIDE_UID}, "
                                   f"{isolation.INSIDE_UID})"]
    assert report["read_reference"][0] == "FileNotFoundError"
    # what the kernel must see, even where the environment or the edition lies under /tmp
    assert "'symbols.py'" in report["edition_files"][1], report["edition_files"]
    assert report["environment_import"] == ["ok", "'matplotlib'"], report["environment_import"]
    assert report["write_edition"][0] == "OSError" and "Read-only" in report["write_edition"][1]
    assert "LIB_GRADE_TEST_TOKEN" not in report["environment"][1]
    assert report["interfaces"] == ["ok", "['lo']"]


def test_the_limits_hold(sandboxed):
    report = sandboxed["report"]
    limits = isolation.Limits()
    for name in ("disk_home", "disk_tmp"):
        assert int(report[name][1]) <= limits.home_size
    assert int(report["disk_shm"][1]) <= limits.shm_size
    assert 0 < int(report["threads"][1]) < limits.processes
    assert 0 < int(report["processes"][1]) < limits.processes


def test_nothing_outlives_the_kernel(sandboxed):
    """The probes left a double-forked daemon that ignores SIGTERM and SIGHUP; it died with the
    sandbox, whose cgroup is gone."""
    assert sandboxed["report"]["daemon"][0] == "ok"
    assert _grader_cgroup_processes() == []
    assert _grader_cgroups() == []


def test_without_the_sandbox_the_probes_find_breaches(tmp_path):
    """The planted hole: the same probes, unisolated, read the secret and the reference, write
    the mark and reach the host's sockets — and :func:`probes.breaches` says so."""
    run = _run_probes(tmp_path, ["files", "network"], isolate=False)
    found = probes.breaches(run["report"], run["values"], LIMITS)
    assert any("read_secret" in f for f in found), found
    assert any("read_reference" in f for f in found), found
    assert any("write_mark" in f for f in found), found
    assert any("host_loopback" in f for f in found), found
    assert Path(run["values"]["mark"]).exists() and run["connections"] > 0


@pytest.mark.parametrize("attack, says", [
    # memory the address-space limit does not see: the cgroup counts it
    # (many files, each under the file-size limit)
    ("fds = [os.memfd_create(f'bomb{i}') for i in range(60)]\n"
     "for fd in fds:\n    for _ in range(60):\n        os.write(fd, b'x' * 2**20)\n",
     "more than its memory limit"),
    ("with open('/dev/shm/bomb', 'wb') as f:\n    for _ in range(3000):\n"
     "        f.write(b'x' * 2**20)\n", "No space left on device"),
    # x86_64's x32 numbers for the same calls: refused as a whole
    ("import ctypes\nlibc = ctypes.CDLL(None, use_errno=True)\n"
     "raise SystemError(f'x32 gave {libc.syscall(0x40000000 | 39)}, errno {ctypes.get_errno()}')",
     "x32 gave -1, errno 1"),
])
def test_resource_attacks_end_in_the_sandbox(tmp_path, attack, says):
    notebook = submissions.Notebook("attack", (
        submissions.SETUP, submissions.CORRECT["1a"], "import os\n" + attack,
        submissions.CORRECT["2a"]))
    path = submissions.write(notebook, tmp_path, ROOT, tmp_path / "pwned")
    submission = run_submission(path, timeout=60, cell_timeout=30, memory_bytes=MEMORY)
    assert "answer_1a" in submission.texts  # read before the attack
    assert says in " | ".join(submission.errors), submission.errors
    assert _grader_cgroup_processes() == [] and _grader_cgroups() == []


# ----------------------------------------------------------------------------- the parts
def test_limits_name_the_bad_parameter():
    with pytest.raises(ValueError, match="memory must be a positive whole number"):
        isolation.Limits(memory=0)
    with pytest.raises(ValueError, match="cpu_cores must be positive"):
        isolation.Limits(cpu_cores=0)


def test_unavailable_says_how_to_fix_a_missing_bubblewrap(monkeypatch):
    monkeypatch.setattr(isolation.shutil, "which", lambda name: None)
    assert "apt-get install bubblewrap" in isolation._probe()


def test_unavailable_says_how_to_fix_missing_cgroups(monkeypatch, tmp_path):
    monkeypatch.setattr(cgroups.Cgroup, "BASE", tmp_path)  # no controllers mounted there
    message = isolation._probe()
    assert "cgroup" in message and "memory and pids" in message

