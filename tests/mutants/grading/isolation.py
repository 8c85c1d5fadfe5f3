"""Planted holes in lib/grading/isolation.py (see tests/mutation_check.py): each opens one of
the sandbox's walls; the attack tests must notice."""

MODULE = "lib/grading/isolation.py"
TESTS = ["tests/grading/test_isolation.py"]
MUTANTS = [
    ("the host's network", '"--unshare-ipc", "--unshare-net",', '"--unshare-ipc",'),
    ("the host's processes", '["bwrap", "--unshare-user", "--unshare-pid", "--unshare-ipc"',
     '["bwrap", "--unshare-user", "--unshare-ipc"'),
    ("the host's files", '"--ro-bind", "/usr", "/usr", *system_links()]',
     '"--ro-bind", "/", "/"]'),
    ("an unsized tmpfs", '"--size", str(limits.home_size), "--tmpfs", INSIDE_HOME,',
     '"--tmpfs", INSIDE_HOME,'),
    ("a daemon outlives the kernel", "left = self.cgroup.kill()", "left = []"),
]
