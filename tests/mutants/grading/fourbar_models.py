"""Planted mistakes for lib/grading/fourbar_models.py (see tests/mutation_check.py).

Exercise 2's inertia models and assembly branches: tests/grading/test_checks.py (the corpus,
with the explicit-closure answers of both branches and the uniform-rod answers) must catch each.
"""

MODULE = "lib/grading/fourbar_models.py"
TESTS = ["tests/grading/test_fourbar_models.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("an answer right on one whole branch not recognised",
     "        if mine.any() and ok[mine].all() and (~mine).any():",
     "        if False:"),
    ("the branches swapped: the crossed one credited",
     'STATED_BRANCH = "open"\nOTHER_BRANCH = "crossed"',
     'STATED_BRANCH = "crossed"\nOTHER_BRANCH = "open"'),
    ("an answer without I_i judged as point masses only (uniform rods rejected)",
     '    return ("rigid",) if set(used) & INERTIAS else ("point_mass", "uniform_rod")',
     '    return ("rigid",) if set(used) & INERTIAS else ("point_mass",)'),
    ("an answer without I_i judged as uniform rods only",
     '    return ("rigid",) if set(used) & INERTIAS else ("point_mass", "uniform_rod")',
     '    return ("rigid",) if set(used) & INERTIAS else ("uniform_rod",)'),
]
