"""The kernels submitted notebooks run in: a fork server, and the rules each kernel lives by.

The runner (:mod:`lib.grading.runner`) starts one server per grading process, as a script with
nothing of the repository importable (``-I``: no current folder on ``sys.path``, no
``PYTHON*`` variables)::

    python -I -B lib/grading/sandbox.py --modules EDITION

The server makes ``lib`` mean the student edition's copy in ``EDITION`` (the editable install's
finder, which maps ``lib`` to the repository, is removed, so ``import lib.approach1`` finds
nothing), imports what every notebook imports (IPython's kernel, sympy, numpy, ``lib.symbols``,
the checker) once, and then forks one kernel per request — a fresh process that has run no one
else's code. Each kernel, before its IPython kernel starts:

1. leaves the server's session and sets resource limits: address space (a memory blow-up is a
   MemoryError), CPU seconds (a loop that ignores every signal still ends), file size, no core
   dumps;
2. moves into its own folder (``ROOT``) with a clean environment (``HOME`` and the Jupyter and
   IPython folders inside ``ROOT``; IPython's history off);
3. installs an audit hook (:class:`Policy`) that refuses, with a PermissionError in the
   student's code: opening for reading outside the Python installation, ``EDITION`` and
   ``ROOT`` (plus /dev/null, /dev/urandom and a little harmless system data); writing,
   creating, renaming or deleting outside ``ROOT``; relative paths with ``..``; links; and,
   once the kernel is up, new processes (subprocess, os.system, os.exec*, os.fork,
   posix_spawn), sockets, ctypes, signals to other processes, raising resource limits,
   sub-interpreters, and re-importing what those would need.

Requests are JSON lines on stdin (``root``, ``cwd``, ``connection_file``, ``env``, ``memory``,
``cpu``, ``file_size``, ``output``, ``quiet_checks``); each reply is ``{"pid": ...}`` on
stdout. The server ends when stdin closes; its kernels end when it does (ipykernel watches its
parent).

Audit hooks are not a complete sandbox (C code can bypass them): they close the routes a
notebook has in Python, and the grader trusts nothing that comes out of the kernel anyway.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import resource
import signal
import sys
import threading

# Modules that would undo the rules: sub-interpreters have no audit hook, cffi opens libraries
# without an audit event, the test modules poke at memory.
_REFUSED_IMPORTS = frozenset({
    "_xxsubinterpreters", "_xxinterpchannels", "_xxinterpqueues", "_testcapi",
    "_testinternalcapi", "_testmultiphase", "_cffi_backend", "cffi",
})
# A second, fresh copy of a module whose functions we replaced would bring the originals back.
_PATCHED_MODULES = frozenset({"_posixsubprocess"})
_PROCESS_EVENTS = frozenset({
    "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "os.fork",
    "os.forkpty", "os.startfile", "pty.spawn", "cpython.PyInterpreterState_New",
    "ctypes.dlopen", "ctypes.dlsym", "ctypes.dlsym/handle", "ctypes.cdata",
    "ctypes.call_function", "ctypes.create_string_buffer", "socket.connect", "socket.bind",
    "socket.sendto", "socket.sendmsg", "socket.getaddrinfo", "socket.gethostbyname",
    "socket.gethostbyaddr", "resource.setrlimit", "resource.prlimit",
    "os.killpg", "gc.get_objects", "gc.get_referrers", "gc.get_referents", "os.setuid",
    "sys.remote_exec", "os.setns", "os.unshare", "os.chroot",
})
_READ_FILES = ("/dev/null", "/dev/urandom", "/dev/random", "/dev/zero", "/etc/localtime",
               "/etc/mime.types")
_READ_FOLDERS = ("/usr/share/zoneinfo", "/usr/share/fonts")  # harmless system data
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_APPEND | os.O_CREAT | os.O_TRUNC


def _inside(path: str, folders) -> bool:
    return any(path == f or path.startswith(f.rstrip("/") + "/") for f in folders)


class Policy:
    """What a submission may touch. Paths are checked after resolving symbolic links
    (``os.path.realpath``), so a link or ``/proc/self/root`` cannot lead outside."""

    def __init__(self, root: str, modules: str):
        real = os.path.realpath
        self.root = real(root)
        self.write = (self.root,)
        prefixes = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix}
        prefixes |= {p for p in sys.path if p and "site-packages" in p}
        self.read = tuple(sorted({real(p) for p in prefixes} | {real(modules), self.root}
                                 | set(_READ_FOLDERS)))
        self.read_files = frozenset(_READ_FILES)
        self.armed = False  # process, socket and ctypes rules start once the kernel is up
        self.pid = os.getpid()
        self._busy = threading.local()

    # -- the rules
    def _path(self, path, event: str) -> str:
        """The absolute, resolved path, or PermissionError for a path we cannot trust."""
        if type(path) is bytes:
            path = os.fsdecode(path)
        elif isinstance(path, str):
            path = str.__str__(path)  # a str subclass's methods could lie to us
        elif type(path).__name__ in ("PosixPath", "PurePosixPath") \
                and type(path).__module__ == "pathlib":
            path = str(path)
        else:
            raise PermissionError(f"sandbox: {event} of a {type(path).__name__} path refused "
                                  "(give a str or a pathlib.Path)")
        if not os.path.isabs(path):
            if ".." in path.split("/"):
                raise PermissionError(f"sandbox: {event} of a relative path with '..' "
                                      f"refused: {path!r}")
            path = os.path.join(os.getcwd(), path)
        return os.path.realpath(path)

    def may_read(self, path: str) -> bool:
        return path in self.read_files or _inside(path, self.read) \
            or _inside(path, (f"/proc/{self.pid}/status", f"/proc/{self.pid}/stat"))

    def check_read(self, path, event):
        resolved = self._path(path, event)
        if not self.may_read(resolved):
            raise PermissionError(f"sandbox: reading {resolved} is not allowed (a submission "
                                  "may read only its own folder and the student edition)")
        return resolved

    def check_write(self, path, event):
        resolved = self._path(path, event)
        if not (_inside(resolved, self.write) or resolved == "/dev/null"):
            raise PermissionError(f"sandbox: writing {resolved} is not allowed (a submission "
                                  "may write only in its own folder)")
        return resolved

    def check_open(self, path, mode, flags):
        if isinstance(path, int):
            return  # an open file descriptor: it was checked when it was opened
        writing = bool((flags or 0) & _WRITE_FLAGS) or any(c in (mode or "") for c in "wax+")
        resolved = (self.check_write if writing else self.check_read)(path, "open")
        if os.path.isdir(resolved) and not _inside(resolved, self.write):
            # a directory's descriptor would make relative paths (dir_fd=) escape the checks
            raise PermissionError(f"sandbox: opening the folder {resolved} is not allowed")

    def hook(self, event: str, args):
        if getattr(self._busy, "flag", False):
            return  # our own checks (realpath, isdir) must not recurse into the hook
        self._busy.flag = True
        try:
            self._dispatch(event, args)
        finally:
            self._busy.flag = False

    def _dispatch(self, event, args):
        if event == "open":
            self.check_open(*args[:3])
        elif event in ("os.listdir", "os.scandir"):
            if args and args[0] not in (None, "", ".") and not isinstance(args[0], int):
                self.check_read(args[0], event)
        elif event == "os.chdir":
            if not isinstance(args[0], int):
                self.check_read(args[0], event)
                if self.armed:
                    self.check_write(args[0], "changing folder")  # keep the cwd inside ROOT
        elif event in ("os.mkdir", "os.remove", "os.rmdir", "os.chmod", "os.chown",
                       "os.utime", "os.truncate", "shutil.rmtree"):
            if args and not isinstance(args[0], int):
                self.check_write(args[0], event)
        elif event == "os.rename":
            source = self.check_write(args[0], event)
            self.check_write(args[1], event)
            if os.path.isdir(source):
                # moving a folder while a path through it is being resolved could change
                # where its '..' leads
                raise PermissionError("sandbox: renaming a folder is not allowed")
        elif event in ("os.link", "os.symlink"):
            raise PermissionError(f"sandbox: {event} is not allowed")
        elif event == "os.kill":
            if self.armed and args[0] not in (self.pid, 0):
                raise PermissionError("sandbox: signals to other processes are not allowed")
        elif self.armed and event in _PROCESS_EVENTS:
            raise PermissionError(f"sandbox: {event} is not allowed in a graded notebook")
        elif self.armed and event == "import" and args[0] in _REFUSED_IMPORTS:
            raise PermissionError(f"sandbox: importing {args[0]} is not allowed")
        elif self.armed and event == "import" and args[0] in _PATCHED_MODULES:
            raise PermissionError(f"sandbox: importing {args[0]} afresh is not allowed")


# ----------------------------------------------------------------------------- set-up
def set_limits(memory_bytes: int, cpu_seconds: int, file_bytes: int) -> None:
    for limit, value in ((resource.RLIMIT_AS, memory_bytes), (resource.RLIMIT_FSIZE, file_bytes),
                         (resource.RLIMIT_CORE, 0)):
        if value is not None:
            resource.setrlimit(limit, (value, value))
    # the soft limit sends SIGXCPU (which ends the process); the hard one SIGKILL
    resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 5))


def isolate_imports(modules: str) -> None:
    """Make ``lib`` mean the copy in ``modules``: drop the editable install's finder and path
    hook (they map ``lib`` to the repository), and anything of ``lib`` already imported."""
    sys.meta_path[:] = [f for f in sys.meta_path
                        if "__editable__" not in getattr(f, "__module__", "")]
    sys.path_hooks[:] = [h for h in sys.path_hooks if "__editable__" not in repr(h)]
    sys.path[:] = [modules] + [p for p in sys.path if "__editable__" not in p]
    for name in [n for n in sys.modules if n == "lib" or n.startswith("lib.")]:
        del sys.modules[name]
    sys.path_importer_cache.clear()
    sys.dont_write_bytecode = True


def _refuse(what):
    def refused(*args, **kwargs):
        raise PermissionError(f"sandbox: {what} is not allowed in a graded notebook")
    return refused


def disarm_process_functions() -> None:
    """Functions that start processes without an audit event of their own: replaced, so the
    original is unreachable (the module is never imported afresh: the hook refuses that)."""
    import _posixsubprocess

    _posixsubprocess.fork_exec = _refuse("starting a process")


def cap_output(limit: int) -> None:
    """Refuse output beyond ``limit`` characters at its source: ipykernel sends what a cell
    prints in one message per flush, which a printing loop makes hundreds of MB long. The
    student's print raises instead; the runner counts the output too, and stops the notebook.
    The read-out of the answers starts a new count (``OutStream.write.reset()``)."""
    from ipykernel.iostream import OutStream
    from ipykernel.zmqshell import ZMQDisplayPublisher

    written = [0]

    def spend(size):
        written[0] += size
        if written[0] > limit:
            raise OSError(f"sandbox: more than {limit} characters of output")

    write, publish = OutStream.write, ZMQDisplayPublisher.publish

    def capped_write(self, string):
        spend(len(string) if isinstance(string, str) else 0)
        return write(self, string)

    def capped_publish(self, data, *args, **kwargs):
        spend(sum(len(str(v)) for v in data.values()) if isinstance(data, dict) else 0)
        return publish(self, data, *args, **kwargs)

    capped_write.reset = lambda: written.__setitem__(0, 0)
    OutStream.write, ZMQDisplayPublisher.publish = capped_write, capped_publish


def _quiet_check(part, answer=None, *args, **kwargs):
    """``check`` in a graded run: the grader judges the answers itself, afterwards."""
    print(f"check({part!r}): not run here; the grader checks the answers after the notebook")


# ----------------------------------------------------------------------------- the server
PRELOAD = (
    # the kernel's own start (its debugger alone is half of it)
    "ipykernel.kernelapp", "ipykernel.ipkernel", "ipykernel.debugger", "IPython.core.debugger",
    "IPython.core.completerlib", "IPython.core.oinspect", "IPython.extensions.storemagic",
    "tornado.platform.asyncio", "tornado.queues", "tornado.locks", "tornado.gen",
    # what the assignment's cells import
    "IPython.display", "sympy", "numpy", "sympy.physics.mechanics", "lib", "lib.symbols",
    "lib.homework", "lib.show", "lib.grading", "lib.grading.wire", "lib.grading.checks",
)


def preload() -> None:
    import importlib

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception as error:  # a missing student module shows up in the notebook
            print(f"sandbox: could not preload {name}: {error}", file=sys.stderr)


def _kernel(request: dict) -> None:
    """The forked child: rules first, then the IPython kernel. Never returns."""
    try:
        os.setsid()  # its own process group: interrupted and killed as one
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        log = os.open(os.path.join(request["root"], "kernel.log"),
                      os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.dup2(log, 1)
        os.dup2(log, 2)
        os.closerange(3, 1024)  # the server's pipes and anything else inherited
        set_limits(request["memory"], request["cpu"], request["file_size"])
        os.environ.clear()
        os.environ.update(request["env"])
        os.chdir(request["cwd"])
        policy = Policy(request["root"], request["modules"])
        sys.addaudithook(policy.hook)
        if request.get("quiet_checks"):
            sys.modules["lib.grading.checks"].check = _quiet_check
        from ipykernel.kernelapp import IPKernelApp

        app = IPKernelApp.instance()
        app.initialize(["-f", request["connection_file"], "--HistoryManager.enabled=False",
                        "--HistoryManager.hist_file=:memory:", "--IPKernelApp.quiet=True"])
        disarm_process_functions()
        cap_output(request["output"])
        policy.armed = True
        app.start()
    except BaseException as error:  # a child must never return into the server
        try:
            print(f"sandbox: the kernel failed: {type(error).__name__}: {error}",
                  file=sys.stderr, flush=True)
        finally:
            os._exit(70)
    os._exit(0)


def _threads() -> int:
    """Threads of this process, the C libraries' too where /proc tells."""
    try:
        return len(os.listdir(f"/proc/{os.getpid()}/task"))
    except OSError:
        return threading.active_count()


def serve(modules: str) -> None:
    isolate_imports(modules)
    preload()
    # what is imported now is shared with every kernel until written to; keep the children's
    # garbage collector from visiting (and so copying) it
    gc.freeze()
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # finished kernels are reaped at once
    replies = sys.stdout
    for line in sys.stdin:
        request = json.loads(line)
        request["modules"] = modules
        if _threads() > 1:  # forking a process with threads can deadlock the child
            replies.write(json.dumps({"error": "the server has threads; cannot fork"}) + "\n")
            replies.flush()
            continue
        pid = os.fork()
        if pid == 0:
            _kernel(request)
        replies.write(json.dumps({"pid": pid}) + "\n")
        replies.flush()


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--modules", required=True, help="the student edition's files")
    options = parser.parse_args(argv)
    serve(os.path.realpath(options.modules))


if __name__ == "__main__":
    main()
