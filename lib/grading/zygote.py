"""The kernels' zygote: imports what every graded kernel needs once, then forks each kernel
into its own sandbox.

Starting a kernel from nothing costs about a second of CPU per notebook (Python, IPython's
kernel, sympy, the checker); a class of 500 would spend minutes on it. So each grading
process starts one zygote, a trusted process outside any sandbox, that imports all of that
once from the student edition and holds no threads (a process with threads cannot safely fork
or join namespaces)::

    python -I -B lib/grading/zygote.py --edition EDITION

For each request (a JSON line on stdin) it forks a child that enters the sandbox bubblewrap
has made for that notebook (:class:`lib.grading.isolation.Sandbox`: its namespaces, mounts and
cgroup) and becomes the notebook's kernel:

1. the child joins the sandbox's cgroup, then its mount, IPC, UTS, network, cgroup and PID
   namespaces and last its user namespace (``setns`` on ``/proc/PID/ns/*`` of the sandbox's
   first process; joining the user namespace gives up the grader's rights outside it), and
   forks once more — a PID namespace is entered by one's children;
2. the grandchild (the kernel) leaves the zygote's session, closes every inherited file,
   takes a clean environment, the rlimits (address space, CPU seconds, file size, no core
   dumps, no real-time priority), drops every capability (bounding, permitted, effective,
   inheritable, ambient), sets no-new-privileges, installs the seccomp filter of
   :func:`lib.grading.seccomp.seccomp_filter`, checks in ``/proc/self/status`` that all of
   that holds (and exits otherwise), and only then starts the IPython kernel.

The child's reply is ``{"pid": ...}``: the kernel, as the host sees it. Without isolation
(``"isolate": false``, the grader's ``--unsafe-no-isolation``) steps 1 and the capability,
no-new-privileges and seccomp parts of 2 are skipped. The zygote ends when its stdin closes.
"""

from __future__ import annotations

import argparse
import ctypes
import gc
import json
import os
import resource
import signal
import sys
import threading

_NAMESPACES = (  # joined in this order: the user namespace last, since joining it gives up
    # the rights (of the grader's user) that joining the others needs
    ("mnt", 0x00020000), ("ipc", 0x08000000), ("uts", 0x04000000), ("net", 0x40000000),
    ("cgroup", 0x02000000), ("pid", 0x20000000), ("user", 0x10000000))
_PR_SET_NO_NEW_PRIVS, _PR_CAPBSET_DROP, _PR_SET_SECCOMP, _SECCOMP_MODE_FILTER = 38, 24, 22, 2
_PR_CAP_AMBIENT, _PR_CAP_AMBIENT_CLEAR_ALL = 47, 4
_LINUX_CAPABILITY_VERSION_3 = 0x20080522

PRELOAD = (
    # the kernel's own start (its debugger alone is half of it)
    "ipykernel.kernelapp", "ipykernel.ipkernel", "ipykernel.debugger", "IPython.core.debugger",
    "IPython.core.completerlib", "IPython.core.oinspect", "IPython.extensions.storemagic",
    "tornado.platform.asyncio", "tornado.queues", "tornado.locks", "tornado.gen",
    # what the assignment's cells import
    "IPython.display", "sympy", "numpy", "sympy.physics.mechanics", "lib", "lib.symbols",
    "lib.homework", "lib.book", "lib.book.show", "lib.grading", "lib.grading.wire",
    "lib.grading.sympy_text", "lib.grading.number_sizes",
    "lib.grading.checks", "lib.grading.answers", "lib.grading.evaluation", "lib.grading.equations",
    "lib.grading.proofs", "lib.grading.forces", "lib.grading.feedback", "lib.grading.timelimit",
)


class _Cap(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32),
                ("inheritable", ctypes.c_uint32)]


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _Program(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]


_LIBC = ctypes.CDLL(None, use_errno=True)


def _ok(result: int, what: str) -> None:
    if result != 0:
        number = ctypes.get_errno()
        raise OSError(number, f"{what}: {os.strerror(number)}")


def _prctl(option: int, *args: int) -> int:
    values = [ctypes.c_ulong(a) for a in (*args, 0, 0, 0, 0)[:4]]
    return _LIBC.prctl(ctypes.c_int(option), *values)


# ----------------------------------------------------------------------------- the child
def enter_sandbox(init_pid: int, cgroup_procs: list[str]) -> None:
    """Join the cgroup and every namespace of the sandbox whose first process is
    ``init_pid`` (on the host). Called in a single-threaded child; its children are in the
    sandbox's PID namespace."""
    for procs in cgroup_procs:
        with open(procs, "w") as file:
            file.write(str(os.getpid()))
    descriptors = [(os.open(f"/proc/{init_pid}/ns/{name}", os.O_RDONLY), flag, name)
                   for name, flag in _NAMESPACES]  # all opened before any is joined
    for fd, flag, name in descriptors:
        _ok(_LIBC.setns(fd, flag), f"joining the sandbox's {name} namespace")
        os.close(fd)


def drop_privileges(seccomp: bytes) -> None:
    """No capability of any kind, no way to gain one, and the system-call filter; then check
    that the kernel of the operating system agrees."""
    last = int(open("/proc/sys/kernel/cap_last_cap").read())
    for capability in range(last + 1):
        _ok(_prctl(_PR_CAPBSET_DROP, capability), "dropping the capability bounding set")
    _ok(_prctl(_PR_CAP_AMBIENT, _PR_CAP_AMBIENT_CLEAR_ALL), "clearing ambient capabilities")
    header, data = _CapHeader(_LINUX_CAPABILITY_VERSION_3, 0), (_Cap * 2)()
    _ok(_LIBC.capset(ctypes.byref(header), ctypes.byref(data)), "dropping capabilities")
    _ok(_prctl(_PR_SET_NO_NEW_PRIVS, 1), "setting no-new-privileges")
    program = ctypes.create_string_buffer(seccomp, len(seccomp))
    fprog = _Program(len(seccomp) // 8, ctypes.cast(program, ctypes.c_void_p).value)
    _ok(_prctl(_PR_SET_SECCOMP, _SECCOMP_MODE_FILTER, ctypes.addressof(fprog)),
        "installing the system-call filter")
    status = dict(line.split(":", 1) for line in open("/proc/self/status").read().splitlines()
                  if ":" in line)
    for key in ("CapInh", "CapPrm", "CapEff", "CapBnd", "CapAmb"):
        if int(status[key], 16) != 0:
            raise OSError(f"{key} is {status[key].strip()} after dropping every capability")
    if status["NoNewPrivs"].strip() != "1" or status["Seccomp"].strip() != "2":
        raise OSError("no-new-privileges or the system-call filter did not take")


def set_limits(address_space: int, cpu_seconds: int, file_size: int) -> None:
    """The rlimits of the kernel and of everything it starts (inherited)."""
    for limit, value in ((resource.RLIMIT_AS, address_space),
                         (resource.RLIMIT_FSIZE, file_size), (resource.RLIMIT_CORE, 0),
                         (resource.RLIMIT_RTPRIO, 0), (resource.RLIMIT_MEMLOCK, 2**16),
                         (resource.RLIMIT_NOFILE, 1024)):
        resource.setrlimit(limit, (value, value))
    # the soft limit sends SIGXCPU (which ends the process); the hard one SIGKILL
    resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 5))


#: How a print past the output cap fails (the runner recognises it: "enormous output").
OUTPUT_CAPPED = "sandbox: more than"


def cap_output(limit: int) -> None:
    """Refuse output beyond ``limit`` characters at its source. ipykernel sends what a cell
    prints in one message per flush, which a printing loop makes hundreds of MB long — more
    than the runner reads (a message that large drops the connection), so it could not count
    it. This is not a boundary (the student's code can undo it; then the cell's time limit and
    the cgroup's memory end the flood): it makes the usual case quick and its reason plain."""
    from ipykernel.iostream import OutStream
    from ipykernel.zmqshell import ZMQDisplayPublisher

    written = [0]

    def spend(size):
        written[0] += size
        if written[0] > limit:
            raise OSError(f"{OUTPUT_CAPPED} {limit} characters of output")

    write, publish = OutStream.write, ZMQDisplayPublisher.publish

    def capped_write(self, string):
        spend(len(string) if isinstance(string, str) else 0)
        return write(self, string)

    def capped_publish(self, data, *args, **kwargs):
        spend(sum(len(str(v)) for v in data.values()) if isinstance(data, dict) else 0)
        return publish(self, data, *args, **kwargs)

    OutStream.write, ZMQDisplayPublisher.publish = capped_write, capped_publish


def _kernel(request: dict, seccomp: bytes) -> None:
    """The grandchild: its own session, nothing inherited, the limits; then the kernel."""
    os.setsid()  # its own process group: interrupted and killed as one
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    null = os.open(os.devnull, os.O_RDWR)
    log = os.open(request["log"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    os.dup2(null, 0)
    os.dup2(log, 1)
    os.dup2(log, 2)
    os.closerange(3, 65536)  # the zygote's pipes and anything else inherited
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    set_limits(request["address_space"], request["cpu_seconds"], request["file_size"])
    if request["isolate"]:
        drop_privileges(seccomp)
    from ipykernel.kernelapp import IPKernelApp

    app = IPKernelApp.instance()
    app.initialize(["-f", request["connection_file"], "--HistoryManager.enabled=False",
                    "--HistoryManager.hist_file=:memory:", "--IPKernelApp.quiet=True"])
    cap_output(request["output"])
    app.start()


def _child(request: dict, reply: int) -> None:
    """The forked child: into the sandbox, fork the kernel, report its pid. Never returns."""
    try:
        seccomp = bytes.fromhex(request.get("seccomp", ""))
        if request["isolate"]:
            enter_sandbox(request["init_pid"], request["cgroup_procs"])
        pid = os.fork()
        if pid == 0:
            try:
                os.close(reply)
                _kernel(request, seccomp)
            except BaseException as error:
                print(f"zygote: the kernel failed: {type(error).__name__}: {error}",
                      file=sys.stderr, flush=True)
            finally:
                os._exit(70)
        os.write(reply, json.dumps({"pid": pid}).encode())
        os._exit(0)
    except BaseException as error:
        try:
            os.write(reply, json.dumps({"error": f"{type(error).__name__}: {error}"}).encode())
        finally:
            os._exit(71)


# ----------------------------------------------------------------------------- the server
def use_edition(edition: str) -> None:
    """``import lib`` finds the student edition, and only it (the editable install's finder,
    which points at the repository, is dropped)."""
    sys.meta_path[:] = [f for f in sys.meta_path
                        if "__editable__" not in getattr(f, "__module__", "")]
    sys.path_hooks[:] = [h for h in sys.path_hooks if "__editable__" not in repr(h)]
    sys.path[:] = [edition] + [p for p in sys.path if "__editable__" not in p]
    for name in [n for n in sys.modules if n == "lib" or n.startswith("lib.")]:
        del sys.modules[name]
    sys.path_importer_cache.clear()
    sys.dont_write_bytecode = True


def preload() -> None:
    import importlib

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception as error:  # a missing module shows up in the notebook instead
            print(f"zygote: could not preload {name}: {error}", file=sys.stderr)


def _threads() -> int:
    try:
        return len(os.listdir(f"/proc/{os.getpid()}/task"))
    except OSError:
        return threading.active_count()


def spawn(request: dict) -> dict:
    """Fork the kernel of one request; the child's reply."""
    if _threads() > 1:  # forking (and joining namespaces) needs a single thread
        return {"error": "the zygote has threads; cannot fork"}
    read, write = os.pipe()
    child = os.fork()
    if child == 0:
        os.close(read)
        _child(request, write)
    os.close(write)
    with os.fdopen(read, "rb") as answer:
        text = answer.read(4096)
    os.waitpid(child, 0)
    try:
        return json.loads(text.decode() or "{}") or {"error": "no reply from the child"}
    except ValueError:
        return {"error": "an unreadable reply from the child"}


def serve(edition: str) -> None:
    use_edition(edition)
    preload()
    # what is imported now is shared with every kernel until written to; keep the children's
    # garbage collector from visiting (and so copying) it
    gc.freeze()
    replies = sys.stdout
    for line in sys.stdin:
        replies.write(json.dumps(spawn(json.loads(line))) + "\n")
        replies.flush()


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edition", required=True, help="the student edition's files")
    options = parser.parse_args(argv)
    serve(os.path.realpath(options.edition))


if __name__ == "__main__":
    main()
