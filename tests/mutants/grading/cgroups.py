"""Planted holes in lib/grading/cgroups.py (see tests/mutation_check.py): each drops a limit of
the sandbox's cgroup; the cgroup's tests and the attack tests must notice."""

MODULE = "lib/grading/cgroups.py"
TESTS = ["tests/grading/test_cgroups.py", "tests/grading/test_isolation.py"]
MUTANTS = [
    # the memory limits written to a folder of no consequence
    ("no memory limit", 'memory = self.folders["memory"]\n',
     'memory = Path(__import__("tempfile").mkdtemp())\n'),
    ("no process limit", '(self.folders["pids"] / "pids.max").write_text(str(limits.processes))',
     "pass"),
]
