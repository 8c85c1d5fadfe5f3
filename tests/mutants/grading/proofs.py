"""Planted mistakes for lib/grading/proofs.py (see tests/mutation_check.py).

Each is a way of judging a proof that goes wrong unnoticed: credit for combining wrong
equations, an identity held to an absolute tolerance, a symbolic check that no longer proves,
a time limit swallowed; tests/grading/test_proofs.py and the corpus
(tests/grading/test_checks.py) must catch each.
"""

MODULE = "lib/grading/proofs.py"
TESTS = ["tests/grading/test_proofs.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("a proof credited although the equations it combines are wrong",
     '        bad = [k for k, o in own.items() if o.verdict == verdict]',
     '        bad = [k for k, o in own.items() if o.verdict == verdict == "undecided"]'),
    ("an identity held to an absolute tolerance, not relative to the size of its terms",
     "    ok = np.abs(total) <= tol * scale + 1e-12",
     "    ok = np.abs(total) <= tol + 1e-12"),
    ("the symbolic check with particle 2's acceleration off the coordinate map",
     '        y["x2_ddot"]: y["x1_ddot"] - h * (c * w**2 + s * a),',
     '        y["x2_ddot"]: y["x1_ddot"] + h * (c * w**2 + s * a),'),
    ("the whole check's time-out swallowed by a confirmation (the answer never undecided)",
     "        if time_is_up():\n            raise",
     "        if False:\n            raise"),
]
