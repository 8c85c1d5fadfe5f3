"""Planted mistakes for lib/grading/checks.py (see tests/mutation_check.py).

The entry point's own mistakes: a time-out judged wrong instead of flagged, output that does
not fit a notebook cell, a graded kernel that judges in the notebook, fingerprints read again
for every answer; tests/grading/test_checks.py must catch each. The judging itself has its own
planted mistakes, next to this file: answers.py, evaluation.py, equations.py, proofs.py,
forces.py, feedback.py, timelimit.py.
"""

MODULE = "lib/grading/checks.py"
TESTS = ["tests/grading/test_checks.py"]
MUTANTS = [
    ("a time-out judged wrong instead of undecided",
     '    except TimeLimit:\n        return Result(part, "undecided", 0, max_points,',
     '    except TimeLimit:\n        return Result(part, "wrong", 0, max_points,'),
    ("check()'s output not wrapped to a notebook cell",
     "print(fill(grade(part, answer).line(), width=WIDTH))",
     "print(fill(grade(part, answer).line(), width=10_000))"),
    ("a graded kernel's check() judges in the notebook",
     "    if os.environ.get(QUIET_VARIABLE):", "    if False:"),
    ("the fingerprints read again for every answer (no shared cache)",
     "@functools.lru_cache(maxsize=8)\ndef _load(", "def _load("),
]
