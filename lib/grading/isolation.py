"""The operating-system sandbox a submitted notebook's kernel runs in.

A submission is hostile code until graded, and nothing inside a Python interpreter can be
trusted to contain it (anything the student's code can reach it can undo). So each kernel runs
in a sandbox the kernel of the operating system enforces, made with `bubblewrap
<https://github.com/containers/bubblewrap>`_ (Debian's ``bubblewrap``) and a cgroup, one per
notebook:

- **namespaces**: its own user (uid 1000 inside, no capabilities), PID (it sees only its own
  processes and the sandbox's placeholder, process 1, which a signal from inside cannot end:
  not the grader, not a classmate's kernel), IPC, UTS, cgroup, network (only its own
  loopback: no network, no socket of the grader or of any other kernel) and mount namespace;
- **files**: a read-only view of the operating system's programs (``/usr``), the Python that
  runs the kernel and the student edition (:data:`lib.grading.edition.STUDENT_FILES`, a
  private copy, at the path the zygote imported it from) — no ``/etc``, no home folder, no
  repository, no other submission, no grader file; the root is read-only; the only writable
  places are small private tmpfs mounts (``/home/student``, ``/tmp``, ``/dev/shm``,
  ``/run/kernel``) that vanish with the sandbox;
- **limits**: a cgroup (:mod:`lib.grading.cgroups`) caps all of its memory (anonymous, tmpfs,
  shared memory, memfd: the kernel charges them all to the cgroup), its processes and threads
  (``pids.max``) and its CPU (one core); rlimits add address space (a MemoryError before the
  cgroup's kill), CPU seconds, file size, no core dumps, no real-time priority; the grader
  enforces the wall-clock limits and kills the sandbox;
- **system calls**: a seccomp filter (:func:`lib.grading.seccomp.seccomp_filter`) refuses
  with EPERM the calls a notebook has no use for and that widen the attack surface of the
  kernel of the operating system (ptrace, bpf, io_uring, perf events, keyrings, mount, new
  namespaces, pidfds, ...).
  Real-time scheduling is refused by RLIMIT_RTPRIO = 0 instead (libzmq sets its threads'
  ordinary policy with the same calls).

The kernel itself is not started by bubblewrap: a zygote (:mod:`lib.grading.zygote`) that has
imported IPython's kernel, sympy and the checker once forks it, and the child joins the
sandbox's cgroup and namespaces, drops every capability, sets no-new-privileges and installs
the same seccomp filter before any student code runs — a second of CPU saved per notebook.

The grader talks to the kernel over ZeroMQ unix sockets that the kernel creates in its own
``/run/kernel`` tmpfs; the grader reaches them through ``/proc/PID/root`` (:meth:`Sandbox.
host_path`), so nothing of the host is writable from inside. Killing bubblewrap ends the
sandbox's PID namespace, which the kernel of the operating system empties at once;
:meth:`Sandbox.close` then checks that the cgroup is empty and removes it — nothing a
submission started outlives it.

:func:`unavailable` says whether all of this can be set up here (and, if not, how to fix it);
the grader refuses to grade without it unless told ``--unsafe-no-isolation``
(:class:`Unisolated`: the same interface, no sandbox).

>>> limits = Limits(memory=2**30)
>>> limits.processes, limits.address_space is None     # RLIMIT_AS: the memory, by default
(64, True)
>>> Limits(cpu_cores=0)
Traceback (most recent call last):
  ...
ValueError: Limits: cpu_cores must be positive, got 0
"""

from __future__ import annotations

import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from lib.grading.cgroups import Cgroup, CgroupError
from lib.grading.seccomp import seccomp_filter

__all__ = ["Limits", "Sandbox", "Unisolated", "unavailable"]

INSIDE_HOME = "/home/student"
INSIDE_KERNEL = "/run/kernel"  # the kernel's sockets and connection file
INSIDE_UID = 1000
#: The sandbox's process 1 until it is closed: the kernel joins its namespaces.
PLACEHOLDER = "/usr/bin/sleep"
_START_SECONDS = 10.0  # for bubblewrap to report its first process


@dataclass(frozen=True)
class Limits:
    """What one sandbox may use. Memory covers everything the cgroup is charged for (the
    tmpfs mounts included); ``address_space`` is the kernel's RLIMIT_AS, below it, so that a
    big allocation is a MemoryError in the notebook rather than a killed kernel."""

    memory: int = 2 * 2**30  # bytes, the cgroup's limit
    address_space: int | None = None  # bytes; default: ``memory``
    processes: int = 64  # processes and threads together
    cpu_seconds: int = 300  # RLIMIT_CPU of the kernel
    cpu_cores: float = 1.0  # the cgroup's CPU quota
    file_size: int = 64 * 2**20  # RLIMIT_FSIZE: the largest file it may write
    home_size: int = 64 * 2**20  # tmpfs /home/student (its working folder)
    tmp_size: int = 64 * 2**20  # tmpfs /tmp
    shm_size: int = 16 * 2**20  # tmpfs /dev/shm

    def __post_init__(self):
        for name in ("memory", "processes", "cpu_seconds", "file_size", "home_size",
                     "tmp_size", "shm_size"):
            value = getattr(self, name)
            if not isinstance(value, int) or value <= 0:
                raise ValueError(f"Limits: {name} must be a positive whole number, got {value!r}")
        if not self.cpu_cores > 0:
            raise ValueError(f"Limits: cpu_cores must be positive, got {self.cpu_cores!r}")


# ----------------------------------------------------------------------------- the sandbox
def _python_folders() -> list[str]:
    """What the kernel's Python needs to run: its installation and the virtual environment
    (the same paths inside as outside, so that the interpreter finds itself)."""
    prefixes = (sys.base_prefix, sys.base_exec_prefix, sys.prefix, sys.exec_prefix)
    folders = {os.path.realpath(p) for p in prefixes} | {_normal(p) for p in prefixes}
    folders.add(os.path.dirname(os.path.realpath(sys.executable)))
    # nothing under /usr twice, and no folder inside another
    kept = sorted(f for f in folders if not f.startswith("/usr/") and f != "/usr")
    return [f for f in kept if not any(f != o and f.startswith(o + "/") for o in kept)]


def _normal(path: str) -> str:
    """``path`` absolute and without ``..`` (symbolic links kept: a virtual environment's
    python must be started by its own path)."""
    return os.path.normpath(os.path.abspath(path))


def python_executable() -> str:
    """This Python, by a path that is the same inside the sandbox."""
    return _normal(sys.executable)


def system_links() -> list[str]:
    """bubblewrap's arguments for /bin, /lib, ... as the host has them: symlinks into /usr
    (merged /usr) or read-only folders."""
    arguments = []
    for name in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(name):
            arguments += ["--symlink", os.readlink(name), name]
        elif os.path.isdir(name):
            arguments += ["--ro-bind", name, name]
    return arguments


class Sandbox:
    """One notebook's sandbox. :meth:`start` makes its cgroup and bubblewrap's namespaces and
    mounts around a placeholder process; :meth:`kernel_request` is what the zygote
    (:mod:`lib.grading.zygote`) needs to fork the kernel into it; :meth:`watch` follows that
    kernel; :meth:`host_path` reaches the sandbox's files; :meth:`close` ends it all."""

    isolated = True

    def __init__(self, edition: Path, limits: Limits, env: dict[str, str], name: str):
        self.edition, self.limits, self.env, self.name = Path(edition), limits, env, name
        self.process: subprocess.Popen | None = None  # bubblewrap
        self.init_pid: int | None = None  # the sandbox's process 1, as the host sees it
        self.pid: int | None = None  # the kernel, as the host sees it
        self.pidfd: int | None = None
        self.cgroup: Cgroup | None = None
        self.log = tempfile.TemporaryFile()  # bubblewrap's own messages

    def command(self, files: dict[str, int], info_fd: int, seccomp_fd: int) -> list[str]:
        limits = self.limits
        command = ["bwrap", "--unshare-user", "--unshare-pid", "--unshare-ipc", "--unshare-net",
                   # (no --disable-userns: its nested user namespace would not own the
                   # mounts the kernel must join; the seccomp filter refuses new namespaces)
                   "--unshare-uts", "--unshare-cgroup-try",
                   "--uid", str(INSIDE_UID), "--gid", str(INSIDE_UID), "--hostname", "sandbox",
                   # the placeholder is process 1: a signal from inside cannot end it
                   "--die-with-parent", "--new-session", "--as-pid-1", "--cap-drop", "ALL",
                   # the private mounts first: what is bound next may lie below them (a
                   # virtual environment under /tmp), and must not be hidden by them
                   "--proc", "/proc", "--dev", "/dev",
                   "--size", str(limits.shm_size), "--tmpfs", "/dev/shm",
                   "--size", str(limits.tmp_size), "--tmpfs", "/tmp",
                   "--size", str(limits.home_size), "--tmpfs", INSIDE_HOME,
                   "--size", str(2**20), "--tmpfs", INSIDE_KERNEL,
                   "--ro-bind", "/usr", "/usr", *system_links()]
        for folder in _python_folders():
            command += ["--ro-bind", folder, folder]
        # the edition where the zygote imported it from (its modules know that path)
        command += ["--ro-bind", str(self.edition), str(self.edition)]
        for inside, fd in files.items():
            command += ["--ro-bind-data", str(fd), inside]
        command += ["--remount-ro", "/", "--chdir", INSIDE_HOME, "--clearenv",
                    "--seccomp", str(seccomp_fd), "--info-fd", str(info_fd),
                    "--", PLACEHOLDER, "infinity"]
        return command

    def start(self, files: dict[str, bytes]) -> None:
        """Create the cgroup and the sandbox; ``files`` are written read-only at their paths
        inside (the connection file). Raises RuntimeError naming what failed."""
        bwrap = shutil.which("bwrap")
        if bwrap is None:
            raise RuntimeError("bubblewrap (bwrap) is not installed")
        self.cgroup = Cgroup(self.name, self.limits)
        pipes = []  # read ends we hand to bubblewrap
        try:
            data_fds = {inside: self._pipe_with(content, pipes)
                        for inside, content in files.items()}
            seccomp_fd = self._pipe_with(seccomp_filter(), pipes)
            info_read, info_write = os.pipe()
            pipes.append(info_write)
            command = self.command(data_fds, info_write, seccomp_fd)
            command[0] = bwrap
            self.process = subprocess.Popen(
                self.cgroup.enter_command(command), stdin=subprocess.DEVNULL, stdout=self.log,
                stderr=self.log, pass_fds=[*data_fds.values(), seccomp_fd, info_write],
                close_fds=True)
        finally:
            for fd in pipes:
                os.close(fd)
        try:
            self.init_pid = self._child_pid(info_read)
        finally:
            os.close(info_read)
        self._wait_for_placeholder()

    def kernel_request(self, connection_file: str, address_space: int, cpu_seconds: int,
                       file_size: int, output: int) -> dict:
        """What the zygote needs to fork this sandbox's kernel (paths as the kernel sees
        them)."""
        return {"isolate": True, "init_pid": self.init_pid, "output": output,
                "cgroup_procs": [str(f) for f in self.cgroup.procs_files()],
                "seccomp": seccomp_filter().hex(), "connection_file": connection_file,
                "log": f"{INSIDE_KERNEL}/kernel.log", "cwd": INSIDE_HOME, "env": self.env,
                "address_space": address_space, "cpu_seconds": cpu_seconds,
                "file_size": file_size}

    @staticmethod
    def _pipe_with(content: bytes, pipes: list) -> int:
        """A pipe holding ``content`` (written now: it fits the pipe's buffer), its read end."""
        if len(content) > 60_000:
            raise ValueError("Sandbox: a file handed in must be under 60 kB")
        read, write = os.pipe()
        os.write(write, content)
        os.close(write)
        pipes.append(read)
        return read

    def _child_pid(self, info_read: int) -> int:
        deadline = time.monotonic() + _START_SECONDS
        text = b""
        while b"}" not in text:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self.process.poll() is not None:
                raise RuntimeError(f"the sandbox did not start: {self.messages() or 'no reply'}")
            ready, _, _ = select.select([info_read], [], [], min(remaining, 0.5))
            if ready:
                text += os.read(info_read, 4096)
        return int(json.loads(text.decode())["child-pid"])

    def _wait_for_placeholder(self) -> None:
        """Until the sandbox is made: bubblewrap's first process becomes the placeholder
        only after its mounts (a kernel that joined before would see them half-made)."""
        command = Path(f"/proc/{self.init_pid}/cmdline")
        deadline = time.monotonic() + _START_SECONDS
        while time.monotonic() < deadline:
            try:
                if command.read_bytes().split(b"\0")[0] == PLACEHOLDER.encode():
                    return
            except OSError:
                pass
            if self.process.poll() is not None:
                break
            time.sleep(0.001)
        raise RuntimeError(f"the sandbox did not start: {self.messages() or 'no reply'}")

    def watch(self, pid: int) -> None:
        """Follow the kernel ``pid`` (the zygote's reply)."""
        self.pid = pid
        try:
            self.pidfd = os.pidfd_open(pid)
        except OSError:
            self.pidfd = None

    def host_path(self, inside: str) -> str:
        """Where the host reaches the sandbox's path ``inside`` (through its root)."""
        return f"/proc/{self.init_pid}/root{inside}"

    def alive(self) -> bool:
        """Whether the kernel still runs."""
        if self.pidfd is None:
            return False
        return not select.select([self.pidfd], [], [], 0)[0]  # readable once it has ended

    def interrupt(self) -> None:
        if self.pid is not None and self.alive():
            try:
                os.kill(self.pid, signal.SIGINT)
            except OSError:
                pass

    def messages(self, chars: int = 600) -> str:
        """The end of what bubblewrap and the kernel wrote (for the errors column)."""
        texts = []
        try:
            self.log.seek(0)
            texts.append(self.log.read().decode(errors="replace"))
        except (OSError, ValueError):
            pass
        try:
            with open(self.host_path(f"{INSIDE_KERNEL}/kernel.log"), "rb") as log:
                log.seek(0, os.SEEK_END)
                log.seek(max(0, log.tell() - 4 * chars))
                texts.append(log.read().decode(errors="replace"))
        except OSError:
            pass
        return " | ".join("\n".join(texts).strip().splitlines())[-chars:]

    def memory_events(self) -> dict:
        return self.cgroup.memory_events() if self.cgroup else {}

    def close(self) -> list[int]:
        """End everything in the sandbox and remove its cgroup; the pids that would not die
        (none, normally)."""
        left: list[int] = []
        if self.process is not None:
            try:
                self.process.kill()  # bubblewrap; its PID namespace dies with it
            except OSError:
                pass
            self.process.wait()
        if self.cgroup is not None:
            left = self.cgroup.kill()
            self.cgroup.remove()
        self._close_files()
        return left

    def _close_files(self):
        for close in (lambda: os.close(self.pidfd) if self.pidfd is not None else None,
                      self.log.close):
            try:
                close()
            except OSError:
                pass
        self.pidfd = None


class Unisolated(Sandbox):
    """``--unsafe-no-isolation``: the kernel as a plain process of this user in a temporary
    folder, with the rlimits only. The student's code can read and change whatever this user
    can. For trying the grader on one's own notebooks, never for a class."""

    isolated = False

    def start(self, files: dict[str, bytes]) -> None:
        self.folder = Path(tempfile.mkdtemp(prefix="unisolated-kernel-"))
        for inside, content in files.items():  # the inside paths they name, made host paths
            target = Path(self.host_path(inside))
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(content.replace(INSIDE_KERNEL.encode(),
                                               self.host_path(INSIDE_KERNEL).encode()))
        for folder in (INSIDE_HOME, "/tmp"):
            Path(self.host_path(folder)).mkdir(parents=True, exist_ok=True)

    def kernel_request(self, connection_file: str, address_space: int, cpu_seconds: int,
                       file_size: int, output: int) -> dict:
        env = {key: (value if key == "PATH" else
                     value.replace(INSIDE_HOME, self.host_path(INSIDE_HOME))
                     .replace("/tmp", self.host_path("/tmp")))
               for key, value in self.env.items()}
        return {"isolate": False, "output": output,
                "connection_file": self.host_path(connection_file),
                "log": self.host_path(f"{INSIDE_KERNEL}/kernel.log"),
                "cwd": self.host_path(INSIDE_HOME), "env": env,
                "address_space": address_space, "cpu_seconds": cpu_seconds,
                "file_size": file_size}

    def host_path(self, inside: str) -> str:
        return str(self.folder) + inside

    def close(self) -> list[int]:
        if self.pid is not None:
            try:
                os.killpg(self.pid, signal.SIGKILL)  # the kernel leads its own group
            except OSError:
                pass
        shutil.rmtree(getattr(self, "folder", None) or "/nonexistent", ignore_errors=True)
        self._close_files()
        return []


# ----------------------------------------------------------------------------- can we?
_PROBE: list = []


def unavailable() -> str | None:
    """None when submissions can be sandboxed on this machine; otherwise what is missing and
    how to fix it. Probes once per process: a cgroup, and bubblewrap running ``true``."""
    if _PROBE:
        return _PROBE[0]
    _PROBE.append(_probe())
    return _PROBE[0]


def _probe() -> str | None:
    if sys.platform != "linux":
        return f"the sandbox needs Linux (namespaces, cgroups); this is {sys.platform}"
    if shutil.which("bwrap") is None:
        return ("bubblewrap is not installed (Debian/Ubuntu: apt-get install bubblewrap; "
                "Fedora: dnf install bubblewrap)")
    try:
        seccomp_filter()
    except ValueError as error:
        return str(error)
    try:
        probe = Cgroup(f"lib-grade-probe-{os.getpid()}", Limits())
    except CgroupError as error:
        return str(error)
    try:
        run = subprocess.run(
            probe.enter_command(["bwrap", "--unshare-user", "--unshare-pid", "--unshare-net",
                                 "--unshare-ipc", "--disable-userns", "--die-with-parent",
                                 "--ro-bind", "/usr", "/usr", *system_links(), "--",
                                 "/bin/true"]), capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as error:
        return f"bubblewrap could not be run ({error})"
    finally:
        probe.kill()
        probe.remove()
    if run.returncode != 0:
        return (f"bubblewrap cannot create namespaces here ({run.stderr.strip()[:300]}); "
                "allow unprivileged user namespaces (sysctl kernel.unprivileged_userns_clone=1, "
                "user.max_user_namespaces > 0; on Ubuntu 24.04 also "
                "kernel.apparmor_restrict_unprivileged_userns=0) or run the grader as root")
    return None
