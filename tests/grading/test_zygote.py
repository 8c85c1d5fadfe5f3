"""lib/grading/zygote.py, piece by piece, each in a fresh process: the kernel's rights really go
(the operating system's own account in /proc/self/status), its limits are set, only the
student edition can be imported, and everything it preloads exists. The whole — a kernel
forked into a sandbox and attacked from inside — is tests/grading/test_isolation.py."""

import json
import subprocess
import sys
import textwrap

import pytest

from lib.grading import edition, zygote
from lib.grading.isolation import unavailable
from tests.conftest import ROOT


def _run(code: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120, cwd=ROOT, **kwargs)


@pytest.mark.skipif(unavailable() is not None, reason="needs the sandbox's kernel features")
def test_drop_privileges_leaves_no_capability_and_installs_the_filter():
    result = _run("""
        import json
        from lib.grading import zygote
        from lib.grading.seccomp import seccomp_filter
        zygote.drop_privileges(seccomp_filter())
        status = dict(l.split(":", 1) for l in open("/proc/self/status").read().splitlines())
        keys = ("CapInh", "CapPrm", "CapEff", "CapBnd", "CapAmb", "NoNewPrivs", "Seccomp")
        print(json.dumps({k: status[k].strip() for k in keys}))
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        refused = libc.unshare(0x10000000) != 0  # CLONE_NEWUSER
        print("unshare refused" if refused else "unshare allowed", ctypes.get_errno())
    """)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    status = json.loads(lines[0])
    assert all(int(status[k], 16) == 0 for k in ("CapInh", "CapPrm", "CapEff", "CapBnd",
                                                   "CapAmb")), status
    assert status["NoNewPrivs"] == "1" and status["Seccomp"] == "2"
    assert lines[1] == "unshare refused 1"  # EPERM, from the filter


def test_set_limits_sets_every_limit_it_names():
    result = _run("""
        import resource
        from lib.grading import zygote
        zygote.set_limits(2**31, 7, 2**20)
        names = ("AS", "FSIZE", "CORE", "RTPRIO", "CPU")
        print([resource.getrlimit(getattr(resource, "RLIMIT_" + n)) for n in names])
    """)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == str([(2**31, 2**31), (2**20, 2**20), (0, 0), (0, 0),
                                         (7, 12)])


def test_use_edition_imports_lib_from_the_edition_only(tmp_path):
    edition.build(tmp_path / "edition")
    result = _run(f"""
        from lib.grading import zygote
        zygote.use_edition({str(tmp_path / "edition")!r})
        import lib, lib.grading.checks
        print(lib.__file__)
        try:
            import lib.exercise1.approach1
        except ImportError:
            print("no reference")
    """)
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == [str(tmp_path / "edition" / "lib" / "__init__.py"),
                                          "no reference"]


def test_everything_preloaded_exists_and_is_in_the_edition():
    result = _run("from lib.grading import zygote\nzygote.preload()\n")
    assert result.returncode == 0 and "could not preload" not in result.stderr, result.stderr
    shipped = {".".join(p.removesuffix(".py").split("/")).removesuffix(".__init__")
               for p in edition.STUDENT_FILES if p.endswith(".py")}
    ours = {name for name in zygote.PRELOAD if name == "lib" or name.startswith("lib.")}
    assert ours <= shipped, ours - shipped


def test_the_output_cap_ends_a_printing_loop_with_its_own_message():
    result = _run(f"""
        from ipykernel.iostream import OutStream
        from ipykernel.zmqshell import ZMQDisplayPublisher
        from lib.grading import zygote
        written = []
        OutStream.write = lambda self, text: written.append(len(text))
        ZMQDisplayPublisher.publish = lambda self, data, *a, **k: written.append(data)
        zygote.cap_output(1000)
        for _ in range(19):
            OutStream.write(None, "x" * 50)
        ZMQDisplayPublisher.publish(None, {{"text/plain": "y" * 40}})
        try:
            OutStream.write(None, "x" * 20)
        except OSError as error:
            print(len(written), str(error).startswith({zygote.OUTPUT_CAPPED!r}))
    """)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["20", "True"]  # 950 + 40 pass; 1010 is past the cap
