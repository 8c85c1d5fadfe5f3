"""Planted holes in lib/grading/seccomp.py (see tests/mutation_check.py): each lets through
system calls the sandbox's filter must refuse; the filter's tests and the attack tests must
notice."""

MODULE = "lib/grading/seccomp.py"
TESTS = ["tests/grading/test_seccomp.py", "tests/grading/test_isolation.py"]
MUTANTS = [
    ("a filter that refuses nothing", "program.append((_RET_K, 0, 0, _RET_EPERM))",
     "program.append((_RET_K, 0, 0, _RET_ALLOW))"),
    ("x32 numbers allowed", 'jumps.append((len(program), "deny"))\n        program.append([_JGE_K',
     'jumps.append((len(program), "allow"))\n        program.append([_JGE_K'),
    ("clone into new namespaces allowed", "program.append((_JSET_K, 1, 0, _NAMESPACE_FLAGS))",
     "program.append((_JSET_K, 0, 0, _NAMESPACE_FLAGS))"),
]
