"""Planted mistakes for lib/problems/fingerprints.py: a stale file passed, an expression
written."""

MODULE = "lib/problems/fingerprints.py"
TESTS = ["tests/problems/test_fingerprints.py"]
MUTANTS = [
    ("--check never fails", "        return check_file(args.out, fresh,",
     "        return 0 and check_file(args.out, fresh,"),
    ("the problems' seeds changed", "return seed + zlib.crc32(key.encode())", "return seed"),
    ("the statement's formula shipped as code",
     '"hint": problem.hint,',
     '"hint": problem.hint, "formula": "sqrt(b**2 - a**2)",'),
]
