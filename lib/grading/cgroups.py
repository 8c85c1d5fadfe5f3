"""The cgroup of a graded kernel's sandbox: the limits the kernel of the operating system
holds on everything the sandbox runs, and the sweep that leaves nothing of a grading run behind.

A :class:`Cgroup` (v1: a folder per controller, memory, pids and cpu; v2: one folder) caps all
of a sandbox's memory (anonymous, tmpfs, shared memory, memfd: the kernel charges them all to
the cgroup, and swap too), its processes and threads (``pids.max``) and its CPU (the quota of
:attr:`lib.grading.isolation.Limits.cpu_cores`). The sandbox's first process is started inside
it (:meth:`Cgroup.enter_command`) and the kernel joins it (the zygote writes its pid into
:meth:`Cgroup.procs_files`), so everything they start is in it; :meth:`Cgroup.kill` ends them
all, whatever they did to their process groups or sessions.

The cgroups of one grading run share a name prefix (:func:`cgroup_prefix`, from
:data:`RUN_VARIABLE`), so that the run can :func:`sweep` them all at its end, whatever became
of a worker:

>>> cgroup_prefix("1234x5")
'lib-grade-1234x5-'
"""

from __future__ import annotations

import os
import shlex
import signal
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from lib.grading.isolation import Limits

__all__ = ["RUN_VARIABLE", "Cgroup", "CgroupError", "cgroup_prefix", "run_cgroups", "sweep"]


class CgroupError(RuntimeError):
    pass


def _own_cgroups() -> dict[str, str]:
    """This process's cgroup path per v1 controller, and under "" the v2 (unified) one."""
    found = {}
    try:
        lines = Path("/proc/self/cgroup").read_text().splitlines()
    except OSError:
        return found
    for line in lines:
        _, controllers, path = line.split(":", 2)
        for controller in controllers.split(",") if controllers else [""]:
            found[controller] = path
    return found


class Cgroup:
    """A cgroup for one sandbox (v1: a folder per controller; v2: one folder), created under
    this process's own cgroup (``parent`` names a folder of ours to nest in).

    >>> Cgroup.version() in ("v1", "v2", None)
    True
    """

    V1_CONTROLLERS = ("memory", "pids", "cpu")
    BASE = Path("/sys/fs/cgroup")

    def __init__(self, name: str, limits: Limits):
        self.name = name
        self.folders: dict[str, Path] = {}
        kind = self.version()
        if kind is None:
            raise CgroupError("no cgroup hierarchy with the memory and pids controllers is "
                              "mounted under /sys/fs/cgroup")
        own = _own_cgroups()
        try:
            if kind == "v1":
                for controller in self.V1_CONTROLLERS:
                    root = self.BASE / controller
                    if not (root / "cgroup.procs").exists():
                        if controller == "cpu":
                            continue  # the CPU quota is a courtesy, not a boundary
                        raise CgroupError(f"the {controller} controller is not mounted")
                    folder = root / own.get(controller, "/").lstrip("/") / name
                    folder.mkdir(parents=True)
                    self.folders[controller] = folder
                memory = self.folders["memory"]
                (memory / "memory.limit_in_bytes").write_text(str(limits.memory))
                if (memory / "memory.memsw.limit_in_bytes").exists():  # swap counts too
                    (memory / "memory.memsw.limit_in_bytes").write_text(str(limits.memory))
                (self.folders["pids"] / "pids.max").write_text(str(limits.processes))
                if "cpu" in self.folders:
                    period = int((self.folders["cpu"] / "cpu.cfs_period_us").read_text())
                    (self.folders["cpu"] / "cpu.cfs_quota_us").write_text(
                        str(int(period * limits.cpu_cores)))
            else:
                folder = self._v2_parent(own.get("", "/")) / name
                folder.mkdir(parents=True)
                self.folders[""] = folder
                (folder / "memory.max").write_text(str(limits.memory))
                if (folder / "memory.swap.max").exists():
                    (folder / "memory.swap.max").write_text("0")
                (folder / "pids.max").write_text(str(limits.processes))
                if (folder / "cpu.max").exists():
                    (folder / "cpu.max").write_text(f"{int(100000 * limits.cpu_cores)} 100000")
        except OSError as error:
            self.remove()
            raise CgroupError(f"cannot create the cgroup {name} ({error}); the grader needs "
                              "to run as root, or in a cgroup delegated to it") from None

    @classmethod
    def version(cls) -> str | None:
        if (cls.BASE / "memory" / "cgroup.procs").exists() \
                and (cls.BASE / "pids" / "cgroup.procs").exists():
            return "v1"
        controllers = cls.BASE / "cgroup.controllers"
        if controllers.exists() and {"memory", "pids"} <= set(controllers.read_text().split()):
            return "v2"
        return None

    def _v2_parent(self, own: str) -> Path:
        """A v2 folder whose children may have the memory and pids controllers. Processes may
        not sit in a folder whose controllers are handed to children, so the grader's own
        folder will not do; a folder beside the tree's root (as root) does."""
        folder = self.BASE / "lib-grade"
        folder.mkdir(exist_ok=True)
        wanted = {"memory", "pids", "cpu"} & set((folder / "cgroup.controllers").read_text()
                                                   .split())
        enabled = set((folder / "cgroup.subtree_control").read_text().split())
        if not wanted <= enabled:
            (folder / "cgroup.subtree_control").write_text(
                " ".join(f"+{c}" for c in sorted(wanted - enabled)))
        return folder

    # -- membership
    def procs_files(self) -> list[Path]:
        return [folder / "cgroup.procs" for folder in self.folders.values()]

    def enter_command(self, command: list[str]) -> list[str]:
        """``command`` prefixed so that it runs inside this cgroup (a shell writes its own pid
        into every ``cgroup.procs``, then becomes the command): everything it starts is in."""
        writes = " && ".join(f"echo $$ > {shlex.quote(str(f))}" for f in self.procs_files())
        return ["/bin/sh", "-c", f'{writes} && exec "$@"', "sh", *command]

    def pids(self) -> list[int]:
        found = set()
        for procs in self.procs_files():
            try:
                found |= {int(p) for p in procs.read_text().split()}
            except OSError:
                pass
        return sorted(found)

    def memory_events(self) -> dict:
        """How often the memory limit was hit (``limit_hits``) and processes were killed for
        it (``oom_kills``), where the hierarchy tells."""
        events = {"limit_hits": 0, "oom_kills": 0}
        try:
            if "memory" in self.folders:
                folder = self.folders["memory"]
                events["limit_hits"] = int((folder / "memory.failcnt").read_text())
                for line in (folder / "memory.oom_control").read_text().splitlines():
                    key, _, value = line.partition(" ")
                    if key == "oom_kill":
                        events["oom_kills"] = int(value)
            elif "" in self.folders:
                for line in (self.folders[""] / "memory.events").read_text().splitlines():
                    key, _, value = line.partition(" ")
                    if key == "max":
                        events["limit_hits"] = int(value)
                    elif key == "oom_kill":
                        events["oom_kills"] = int(value)
        except (OSError, ValueError):
            pass
        return events

    def kill(self, seconds: float = 5.0) -> list[int]:
        """SIGKILL everything in the cgroup until it is empty; the pids still there after
        ``seconds`` (none, unless a process is stuck in the kernel of the operating system)."""
        if "" in self.folders and (self.folders[""] / "cgroup.kill").exists():
            try:
                (self.folders[""] / "cgroup.kill").write_text("1")
            except OSError:
                pass
        deadline = time.monotonic() + seconds
        while True:
            pids = self.pids()
            if not pids or time.monotonic() > deadline:
                return pids
            _kill(pids)
            time.sleep(0.01)

    def remove(self) -> None:
        for folder in self.folders.values():
            try:
                folder.rmdir()
            except OSError:
                pass
        self.folders = {k: f for k, f in self.folders.items() if f.exists()}


def _kill(pids) -> None:
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass  # gone already


#: Set by the grader for its workers: the cgroups of one grading run share a prefix, so that
#: the run can sweep them all at its end (:func:`sweep`), whatever became of a worker.
RUN_VARIABLE = "LIB_GRADE_RUN"


def cgroup_prefix(run: str | None = None) -> str:
    """``lib-grade-RUN-`` for the run ``run`` (default: :data:`RUN_VARIABLE`, else this
    process's pid): the start of the names of the run's cgroups."""
    run = run or os.environ.get(RUN_VARIABLE) or str(os.getpid())
    return f"lib-grade-{run}-"


def run_cgroups(prefix: str) -> list[Path]:
    """The cgroup folders whose names start with ``prefix``, in every hierarchy."""
    found = []
    for base in Cgroup.BASE.iterdir() if Cgroup.BASE.exists() else []:
        found += [p for p in base.rglob(f"{prefix}*") if p.is_dir()]
    if (Cgroup.BASE / "lib-grade").exists():
        found += [p for p in (Cgroup.BASE / "lib-grade").glob(f"{prefix}*") if p.is_dir()]
    return sorted(set(found))


def sweep(prefix: str) -> list[str]:
    """Kill every process in the cgroups named ``prefix``... and remove them; the folders that
    could not be removed. The grader calls it when a run ends."""
    left = []
    for folder in run_cgroups(prefix):
        for _ in range(100):
            try:
                pids = [int(p) for p in (folder / "cgroup.procs").read_text().split()]
            except OSError:
                break
            if not pids:
                break
            _kill(pids)
            time.sleep(0.01)
        try:
            folder.rmdir()
        except OSError:
            left.append(str(folder))
    return left

