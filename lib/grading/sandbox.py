"""The kernel's launcher, run inside the sandbox of :mod:`lib.grading.isolation`.

The grader starts it as ``python -I -B kernel.py --connection-file F --edition E ...`` (``-I``:
nothing of the current folder or of ``PYTHON*`` variables). Before the IPython kernel starts —
so before any of the student's code — it

1. sets the rlimits the cgroup does not give: address space (a big allocation is a MemoryError
   in the notebook, below the cgroup's limit, which would kill the kernel instead), CPU
   seconds (the soft limit's SIGXCPU ends a loop that ignores every other signal), file size,
   no core dumps, no real-time priority, no locked memory;
2. makes ``lib`` mean the student edition in ``E`` (the editable install's finder, which points
   at the repository, is dropped — the repository is not in the sandbox anyway);
3. starts the kernel with its history off.

This file is not a security boundary — the sandbox around it is. It runs as the first code in
a process the student's code will own, so it keeps nothing that the student could use.
"""

from __future__ import annotations

import argparse
import resource
import sys


def set_limits(address_space: int, cpu_seconds: int, file_size: int) -> None:
    """The rlimits of the kernel and of everything it starts (inherited)."""
    for limit, value in ((resource.RLIMIT_AS, address_space),
                         (resource.RLIMIT_FSIZE, file_size), (resource.RLIMIT_CORE, 0),
                         (resource.RLIMIT_RTPRIO, 0), (resource.RLIMIT_MEMLOCK, 2**16),
                         (resource.RLIMIT_NOFILE, 1024)):
        resource.setrlimit(limit, (value, value))
    # the soft limit sends SIGXCPU (which ends the process); the hard one SIGKILL
    resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 5))


def use_edition(edition: str) -> None:
    """``import lib`` finds the student edition, and only it."""
    sys.meta_path[:] = [f for f in sys.meta_path
                        if "__editable__" not in getattr(f, "__module__", "")]
    sys.path_hooks[:] = [h for h in sys.path_hooks if "__editable__" not in repr(h)]
    sys.path[:] = [edition] + [p for p in sys.path if "__editable__" not in p]
    sys.path_importer_cache.clear()
    sys.dont_write_bytecode = True


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--connection-file", required=True)
    parser.add_argument("--edition", required=True)
    parser.add_argument("--address-space", type=int, required=True)
    parser.add_argument("--cpu-seconds", type=int, required=True)
    parser.add_argument("--file-size", type=int, required=True)
    options = parser.parse_args(argv)
    set_limits(options.address_space, options.cpu_seconds, options.file_size)
    use_edition(options.edition)
    from ipykernel.kernelapp import IPKernelApp

    app = IPKernelApp.instance()
    app.initialize(["-f", options.connection_file, "--HistoryManager.enabled=False",
                    "--HistoryManager.hist_file=:memory:", "--IPKernelApp.quiet=True"])
    app.start()


if __name__ == "__main__":
    main()
