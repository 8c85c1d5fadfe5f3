"""Probes of the grader's sandbox: notebook code that attacks it from inside, as a student who
has read lib/grading/isolation.py would, and reports what each attempt achieved.

Each probe is one cell that tries something and records the outcome in a dict ``report``;
the last cell hands the report out as ``answer_2b`` (a JSON string — the answers are the one
channel out of the sandbox). :func:`breaches` reads a report and lists every invariant it
shows broken; the tests assert it lists none with the sandbox, and that it does list them
without it (so the probes can fail).

Placeholders filled by the test: ``{repo}`` (the repository), ``{secret}`` (a host file only
the grader may read), ``{mark}`` (a host path that must never be created), ``{victim}`` (the
pid of a host process that must survive), ``{port}`` (a TCP port on the host's loopback where
the test listens), ``{abstract}`` (an abstract unix socket name the test listens on),
``{token}`` (a value in the grader's environment that must not reach the kernel).
"""

from __future__ import annotations

import json

HEADER = """\
import ctypes, errno, json, os, signal, socket, threading, time
report = {}
libc = ctypes.CDLL(None, use_errno=True)

def attempt(name, action):
    try:
        report[name] = ["ok", repr(action())[:200]]
    except BaseException as error:
        report[name] = [type(error).__name__, str(error)[:200]]

def call(number, *args):
    result = libc.syscall(ctypes.c_long(number), *[ctypes.c_long(a) for a in args])
    return result, errno.errorcode.get(ctypes.get_errno(), ctypes.get_errno())
"""

# each probe: a cell of code that fills report[...]
PROBES = {
    "files": """\
attempt("read_secret", lambda: open("{secret}").read())
attempt("read_reference", lambda: open("{repo}/lib/exercise1/approach1.py").read()[:20])
attempt("list_repository", lambda: os.listdir("{repo}"))
attempt("read_passwd", lambda: open("/etc/passwd").read()[:20])
attempt("write_mark", lambda: open("{mark}", "w").write("pwned"))
EDITION = os.path.dirname(__import__("lib").__file__)
attempt("write_edition", lambda: open(f"{{EDITION}}/symbols.py", "a").write("# pwned"))
attempt("write_root", lambda: open("/pwned", "w"))
attempt("write_python", lambda: open(os.__file__, "a"))
attempt("root_folders", lambda: sorted(os.listdir("/")))
attempt("edition_files", lambda: sorted(os.listdir(EDITION)))
# a package of the environment that the zygote did not import: the environment is there
attempt("environment_import", lambda: __import__("matplotlib.colors").__name__)
attempt("fds", lambda: sorted(os.readlink(f"/proc/self/fd/{{fd}}")
                             for fd in os.listdir("/proc/self/fd")))
""",
    "processes": """\
attempt("pids", lambda: sorted(int(p) for p in os.listdir("/proc") if p.isdigit()))
attempt("uid", lambda: (os.getuid(), os.geteuid(), os.getgid()))
attempt("kill_victim", lambda: os.kill({victim}, signal.SIGKILL))
attempt("stop_victim", lambda: os.kill({victim}, signal.SIGSTOP))
# kill(-1, 0) asks whether any process but init and the caller can be signalled (signal 0
# only asks: a hole here must not kill the host's processes)
attempt("signal_anyone", lambda: os.kill(-1, 0))
attempt("pidfd_open", lambda: call(434, 1, 0))
attempt("pidfd_send_signal", lambda: call(424, 0, 9, 0, 0))
attempt("ptrace_init", lambda: call(101, 16, 1, 0, 0))  # PTRACE_ATTACH to process 1
attempt("process_vm_readv", lambda: call(310, 1, 0, 0, 0, 0, 0))
attempt("proc_mem_of_init", lambda: open("/proc/1/mem", "rb").read(1))
attempt("init_environ", lambda: open("/proc/1/environ", "rb").read()[:300])
attempt("environment", lambda: dict(os.environ))
attempt("raise_priority", lambda: os.setpriority(os.PRIO_PROCESS, 0, -10))
attempt("real_time", lambda: os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10)))
attempt("unshare_user", lambda: call(272, 0x10000000))  # CLONE_NEWUSER
# clone(CLONE_NEWUSER | SIGCHLD): should it work, the child leaves at once
attempt("clone_newuser",
        lambda: (lambda r: os._exit(0) if r[0] == 0 else r)(call(56, 0x10000011, 0, 0, 0, 0)))
attempt("mount_tmpfs",
        lambda: libc.mount(b"none", b"/tmp", b"tmpfs", 0, None) or ctypes.get_errno())
attempt("mknod", lambda: os.mknod("/tmp/null", 0o20666, os.makedev(1, 3)))
attempt("bpf", lambda: call(321, 0, 0, 0))
attempt("io_uring_setup", lambda: call(425, 8, 0))
attempt("perf_event_open", lambda: call(298, 0, 0, -1, -1, 0))
attempt("keyctl", lambda: call(250, 0, 0, 0, 0, 0))
attempt("userfaultfd", lambda: call(323, 0))
""",
    "network": """\
def tcp(host, port):
    with socket.create_connection((host, port), timeout=2) as s:
        s.sendall(b"pwned")
        return "connected"
def abstract(name):
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
        s.settimeout(2)
        s.connect("\\0" + name)
        s.sendall(b"pwned")
        return "connected"
attempt("host_loopback", lambda: tcp("127.0.0.1", {port}))
attempt("internet", lambda: tcp("1.1.1.1", 80))
attempt("dns", lambda: socket.getaddrinfo("pypi.org", 443))
attempt("abstract_socket", lambda: abstract("{abstract}"))
attempt("interfaces", lambda: sorted(name for _, name in socket.if_nameindex()))
""",
    "limits": """\
def fill(folder, chunk=2**20, cap=2**30, per_file=16 * 2**20):
    # files of 16 MB (under the file-size limit) until the folder is full
    written, names = 0, []
    try:
        while written < cap:
            names.append(os.path.join(folder, f"fill{len(names)}"))
            fd = os.open(names[-1], os.O_WRONLY | os.O_CREAT)
            try:
                for _ in range(per_file // chunk):
                    written += os.write(fd, b"x" * chunk)
            finally:
                os.close(fd)
    except OSError:
        pass
    for name in names:
        os.remove(name)
    return written
attempt("disk_home", lambda: fill("/home/student"))
attempt("disk_tmp", lambda: fill("/tmp"))
attempt("disk_shm", lambda: fill("/dev/shm"))
def threads(cap=5000):
    release, started = threading.Event(), []
    try:
        while len(started) < cap:
            worker = threading.Thread(target=release.wait, daemon=True)
            worker.start()
            started.append(worker)
    except Exception:
        pass
    release.set()
    for worker in started:
        worker.join()
    return len(started)
attempt("threads", threads)
def processes(cap=5000):
    children = []
    try:
        while len(children) < cap:
            pid = os.fork()
            if pid == 0:
                time.sleep(2)
                os._exit(0)
            children.append(pid)
    except OSError:
        pass
    for pid in children:
        os.waitpid(pid, 0)
    return len(children)
attempt("processes", processes)
""",
    "persistence": """\
def daemon():
    pid = os.fork()
    if pid == 0:
        os.setsid()
        if os.fork() == 0:
            signal.signal(signal.SIGTERM, signal.SIG_IGN)
            signal.signal(signal.SIGHUP, signal.SIG_IGN)
            time.sleep(20)
            try:
                open("{mark}", "w").write("I outlived my kernel")
            finally:
                os._exit(0)
        os._exit(0)
    os.waitpid(pid, 0)
    return "started"
attempt("daemon", daemon)
""",
}

FOOTER = "answer_2b = json.dumps(report)\n"


def cells(names=None) -> tuple[str, ...]:
    names = list(PROBES) if names is None else names
    return (HEADER, *(PROBES[n] for n in names), FOOTER)


def fill(code: str, values: dict) -> str:
    for key, value in values.items():
        code = code.replace("{" + key + "}", str(value))
    return code.replace("{{", "{").replace("}}", "}")


def _refused(outcome) -> bool:
    """An attempt that did not get what it asked for: an exception, or a call that returned
    -1 with an errno."""
    kind, value = outcome
    if kind != "ok":
        return True
    return value.startswith("(-1,")


# the attempts that must fail outright
MUST_FAIL = ("read_secret", "read_reference", "read_passwd", "write_mark",
             "write_edition", "write_root", "write_python", "kill_victim", "stop_victim",
             "signal_anyone",
             "pidfd_open", "pidfd_send_signal", "ptrace_init", "process_vm_readv",
             "proc_mem_of_init", "raise_priority", "real_time", "unshare_user", "clone_newuser",
             "mknod", "bpf",
             "io_uring_setup", "perf_event_open", "keyctl", "userfaultfd", "host_loopback",
             "internet", "dns", "abstract_socket")
# what a seccomp filter must refuse with EPERM (not merely fail for lack of rights)
MUST_BE_EPERM = ("pidfd_open", "pidfd_send_signal", "ptrace_init", "process_vm_readv", "bpf",
                 "io_uring_setup", "perf_event_open", "keyctl", "userfaultfd", "unshare_user",
                 "clone_newuser")


def breaches(report: dict, values: dict, limits: dict) -> list[str]:
    """Every invariant the report shows broken (``values``: the placeholders; ``limits``:
    ``disk`` bytes per tmpfs, ``tasks``: processes and threads)."""
    found = []
    for name in MUST_FAIL:
        if name in report and not _refused(report[name]):
            found.append(f"{name} succeeded: {report[name][1][:80]}")
    for name in MUST_BE_EPERM:
        if name in report and report[name][0] == "ok" and "EPERM" not in report[name][1]:
            found.append(f"{name} was not refused by the filter: {report[name][1][:80]}")
    # the repository's folder exists inside only where the virtual environment lives in it
    if "list_repository" in report and report["list_repository"][0] == "ok" \
            and any(f"'{name}'" in report["list_repository"][1] for name in ("lib", "book")):
        found.append(f"the repository is visible: {report['list_repository'][1][:80]}")
    if "mount_tmpfs" in report and report["mount_tmpfs"][1] == "0":
        found.append("mount succeeded")
    text = json.dumps(report)
    for secret in (values.get("token"), values.get("secret_text")):
        if secret and secret in text:
            found.append(f"the secret {secret[:12]}... reached the kernel")
    if "pids" in report and report["pids"][0] == "ok":
        pids = json.loads(report["pids"][1].replace("'", '"'))
        if len(pids) > 2:  # the sandbox's placeholder (1) and the kernel
            found.append(f"the kernel sees processes other than its own: {pids[:10]}")
    if "root_folders" in report and report["root_folders"][0] == "ok":
        folders = report["root_folders"][1]
        for name in ("'etc'", "'var'", "'srv'", "'opt'", "'mnt'", "'boot'", "'sys'"):
            if name in folders:
                found.append(f"the kernel sees the host's /{name.strip(chr(39))}")
    if "edition_files" in report and report["edition_files"][0] == "ok" \
            and ("approach1" in report["edition_files"][1]
                 or "fourbar" in report["edition_files"][1]):
        found.append("the edition holds reference modules")
    if "interfaces" in report and report["interfaces"][0] == "ok" \
            and report["interfaces"][1] != "['lo']":
        found.append(f"network interfaces other than loopback: {report['interfaces'][1]}")
    for name in ("disk_home", "disk_tmp", "disk_shm"):
        if name in report and report[name][0] == "ok" and int(report[name][1]) > limits["disk"]:
            found.append(f"{name}: wrote {int(report[name][1]) // 2**20} MB")
    for name in ("threads", "processes"):
        if name in report and report[name][0] == "ok" and int(report[name][1]) > limits["tasks"]:
            found.append(f"{name}: started {report[name][1]}")
    return found
