"""Planted mistakes for lib/grading/timelimit.py (see tests/mutation_check.py).

Each is a way the time limit goes wrong unnoticed: an inner block that outlives the outer one,
an outer block left without its timer, a caller's timer lost;
tests/grading/test_timelimit.py and tests/grading/test_checks.py must catch each.
"""

MODULE = "lib/grading/timelimit.py"
TESTS = ["tests/grading/test_timelimit.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("an inner block outlives the outer one",
     "        deadline = min(deadline, outer)", "        deadline = deadline"),
    ("the outer block's timer not re-armed after an inner block",
     "            signal.setitimer(signal.ITIMER_REAL, max(outer - now, 1e-4))",
     "            pass"),
    ("a caller's timer not restored after the block",
     "        elif previous_timer > 0:", "        elif False:"),
]
