"""Planted holes in lib/grading/zygote.py (see tests/mutation_check.py): the kernel forked
into a sandbox must join all of it and give up every right; the attack tests must notice."""

MODULE = "lib/grading/zygote.py"
TESTS = ["tests/grading/test_zygote.py", "tests/grading/test_isolation.py"]
MUTANTS = [
    ("the host's processes", '("cgroup", 0x02000000), ("pid", 0x20000000), ("user", 0x10000000))',
     '("cgroup", 0x02000000), ("user", 0x10000000))'),
    ("the host's files", '("mnt", 0x00020000), ("ipc", 0x08000000),', '("ipc", 0x08000000),'),
    ("the host's network", '("uts", 0x04000000), ("net", 0x40000000),', '("uts", 0x04000000),'),
    ("rights kept, no filter", "    if request[\"isolate\"]:\n        drop_privileges(seccomp)",
     "    if False:\n        drop_privileges(seccomp)"),
    ("no file-size limit", "(resource.RLIMIT_FSIZE, file_size), ", ""),
    ("the capability bounding set kept", "for capability in range(last + 1):",
     "for capability in range(0):"),
    ("displayed output not counted against the cap",
     "spend(sum(len(str(v)) for v in data.values()) if isinstance(data, dict) else 0)",
     "spend(0)"),
]
