"""Planted mistakes for lib/grading/forces.py (see tests/mutation_check.py).

Each is a way of judging 2b that goes wrong unnoticed: a sign ignored, a spelling or a form of
a pin force refused, points and verdict that disagree, the wrong inertia model;
tests/grading/test_forces.py and the corpus (tests/grading/test_checks.py) must catch each.
"""

MODULE = "lib/grading/forces.py"
TESTS = ["tests/grading/test_forces.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("2b's pin credit ignoring the sign of the pin forces",
     "    comparison = compare(values, reference, tol)",
     "    comparison = compare({k: np.abs(v) for k, v in values.items()},\n"
     "                         {k: np.abs(v) for k, v in reference.items()}, tol)"),
    ("2b: points and verdict disagree again (an ignored key makes 20/20 wrong)",
     '    verdict = "undecided" if undecided else "correct" if points == 20 else "wrong"',
     '    verdict = "undecided" if undecided else "correct" if points == 20 and "extra" not in '
     'problems else "wrong"'),
    ("2b: keys matched exactly only (no spellings, no component keys)",
     "        same = exact or by_spelling.get(_key_spelling(quantity), [])",
     "        same = exact"),
    ("2b: a numpy pair refused",
     "        entries = list(np.ravel(value)) if value.size == 2 else None",
     "        entries = None"),
    ("2b: the best inertia model not chosen (the first one only)",
     "    scored = [_score_2b_in(model, values, problems, fp, n) for model in models]",
     "    scored = [_score_2b_in(model, values, problems, fp, n) for model in models[:1]]"),
]
