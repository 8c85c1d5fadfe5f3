"""The sandbox's cgroup (lib/grading/cgroups.py): it holds the limits it is given, everything
started in it is in it, and a grading run removes its cgroups and what is in them."""

from __future__ import annotations

import os
import subprocess
import time

import pytest

from lib.grading import cgroups
from lib.grading.cgroups import Cgroup, CgroupError
from lib.grading.isolation import Limits


@pytest.fixture
def cgroup():
    """A cgroup of this test process's run (skipped where none can be made: not root, or no
    cgroup hierarchy with the memory and pids controllers)."""
    try:
        made = Cgroup(f"{cgroups.cgroup_prefix('cgroup-test')}{os.getpid()}",
                      Limits(memory=256 * 2**20, processes=17, cpu_cores=0.5))
    except CgroupError as error:
        pytest.skip(f"no cgroup here: {error}")
    yield made
    made.kill()
    made.remove()


def _read(folder, name) -> str:
    return (folder / name).read_text().strip()


def test_a_cgroup_holds_its_limits(cgroup):
    if "memory" in cgroup.folders:  # v1
        memory = cgroup.folders["memory"]
        assert _read(memory, "memory.limit_in_bytes") == str(256 * 2**20)
        if (memory / "memory.memsw.limit_in_bytes").exists():  # swap counts too
            assert _read(memory, "memory.memsw.limit_in_bytes") == str(256 * 2**20)
        assert _read(cgroup.folders["pids"], "pids.max") == "17"
        if "cpu" in cgroup.folders:
            cpu = cgroup.folders["cpu"]
            assert int(_read(cpu, "cpu.cfs_quota_us")) == int(_read(cpu, "cpu.cfs_period_us")) // 2
    else:  # v2
        folder = cgroup.folders[""]
        assert _read(folder, "memory.max") == str(256 * 2**20)
        assert _read(folder, "pids.max") == "17"
        if (folder / "cpu.max").exists():
            assert _read(folder, "cpu.max") == "50000 100000"


def test_what_is_started_inside_is_in_it_and_killed_with_it(cgroup):
    sleeper = subprocess.Popen(cgroup.enter_command(["sleep", "60"]))
    deadline = time.monotonic() + 5
    while sleeper.pid not in cgroup.pids() and time.monotonic() < deadline:
        time.sleep(0.01)
    assert sleeper.pid in cgroup.pids()
    assert cgroup.kill() == []
    assert sleeper.wait(timeout=5) == -9
    assert cgroup.memory_events().keys() == {"limit_hits", "oom_kills"}


def test_a_run_sweeps_its_cgroups(tmp_path):
    """Whatever became of a worker, the run removes its cgroups and what is in them."""
    try:
        cgroup = Cgroup(f"{cgroups.cgroup_prefix('sweep-test')}1", Limits())
    except CgroupError as error:
        pytest.skip(f"no cgroup here: {error}")
    sleeper = subprocess.Popen(cgroup.enter_command(["sleep", "60"]))
    deadline = time.monotonic() + 5
    while not cgroup.pids() and time.monotonic() < deadline:
        time.sleep(0.01)
    assert cgroup.pids()
    assert cgroups.sweep(cgroups.cgroup_prefix("sweep-test")) == []
    assert sleeper.wait(timeout=5) == -9
    assert cgroups.run_cgroups(cgroups.cgroup_prefix("sweep-test")) == []


def test_a_run_names_its_cgroups(monkeypatch):
    monkeypatch.setenv(cgroups.RUN_VARIABLE, "42x7")
    assert cgroups.cgroup_prefix() == "lib-grade-42x7-"
    monkeypatch.delenv(cgroups.RUN_VARIABLE)
    assert cgroups.cgroup_prefix() == f"lib-grade-{os.getpid()}-"
    assert cgroups.cgroup_prefix("other") == "lib-grade-other-"


def test_no_hierarchy_is_a_cgroup_error(monkeypatch, tmp_path):
    monkeypatch.setattr(Cgroup, "BASE", tmp_path)  # no controllers mounted there
    assert Cgroup.version() is None
    with pytest.raises(CgroupError, match="memory and pids"):
        Cgroup("lib-grade-nowhere", Limits())
