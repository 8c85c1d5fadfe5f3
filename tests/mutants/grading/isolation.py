"""Planted holes in lib/grading/isolation.py (see tests/mutation_check.py): each opens one of
the sandbox's walls; the attack tests must notice."""

MODULE = "lib/grading/isolation.py"
TESTS = ["tests/grading/test_isolation.py"]
MUTANTS = [
    ("the host's network", '"--unshare-ipc", "--unshare-net",', '"--unshare-ipc",'),
    ("the host's processes", '["bwrap", "--unshare-user", "--unshare-pid", "--unshare-ipc"',
     '["bwrap", "--unshare-user", "--unshare-ipc"'),
    ("the host's files", '"--ro-bind", "/usr", "/usr", *_system_links()]',
     '"--ro-bind", "/", "/"]'),

    ("a filter that refuses nothing", "program.append((_RET_K, 0, 0, _RET_EPERM))",
     "program.append((_RET_K, 0, 0, _RET_ALLOW))"),
    ("x32 numbers allowed", 'jumps.append((len(program), "deny"))\n        program.append([_JGE_K',
     'jumps.append((len(program), "allow"))\n        program.append([_JGE_K'),
    ("clone into new namespaces allowed", "program.append((_JSET_K, 1, 0, _NAMESPACE_FLAGS))",
     "program.append((_JSET_K, 0, 0, _NAMESPACE_FLAGS))"),
    ("no memory limit", 'memory = self.folders["memory"]\n', 'memory = Path(tempfile.mkdtemp())\n'),
    ("no process limit", '(self.folders["pids"] / "pids.max").write_text(str(limits.processes))',
     "pass"),
    ("an unsized tmpfs", '"--size", str(limits.home_size), "--tmpfs", INSIDE_HOME,',
     '"--tmpfs", INSIDE_HOME,'),
    ("a daemon outlives the kernel", "left = self.cgroup.kill()", "left = []"),
]
