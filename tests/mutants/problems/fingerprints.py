"""Planted mistakes for lib/problems/fingerprints.py: a stale file passed, an expression
written."""

MODULE = "lib/problems/fingerprints.py"
TESTS = ["tests/problems/test_fingerprints.py"]
MUTANTS = [
    ("--check never fails", "        if found:\n            print(f\"{args.out} differs",
     "        if False:\n            print(f\"{args.out} differs"),
    ("numbers compared loosely", "ok = math.isclose(on_disk, fresh, rel_tol=rtol, abs_tol=1e-300)",
     "ok = True"),
    ("the problems' seeds changed", "return seed + zlib.crc32(key.encode())", "return seed"),
    ("the statement's formula shipped as code",
     '"hint": problem.hint,',
     '"hint": problem.hint, "formula": "sqrt(b**2 - a**2)",'),
]
