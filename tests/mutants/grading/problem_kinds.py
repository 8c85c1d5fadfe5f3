"""Planted mistakes for lib/grading/problem_kinds.py: a judge too lenient or blind."""

MODULE = "lib/grading/problem_kinds.py"
TESTS = ["tests/grading/test_problem_kinds.py",
         "tests/problems/practice/test_cart_pendulum_cartesian.py",
         "tests/problems/practice/test_double_pendulum_pins.py",
         "tests/problems/practice/test_cart_pendulum_equivalence.py"]
MUTANTS = [
    ("constraints never added", "if not rows or solve(A, b).rank >= len(unknowns):",
     "if True:"),
    ("mistakes never named (motion)",
     "    mistake = _recognised(values, entry, tol)\n    if mistake:\n        raise",
     "    mistake = None\n    if mistake:\n        raise"),
    ("every quantity credited", "score = share * len(right)", "score = share * len(quantities)"),
    ("a direction credited with wrong equations",
     'bad = [s for s, o in own.items() if o[0] != "correct"]', "bad = []"),
    ("rank loss of the equations not checked",
     "        check_rank(solution, unknowns, points, ex, name, _(\"them\"))", "        pass"),
]
