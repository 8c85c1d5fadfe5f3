"""Planted mistakes for lib/fourbar/linkage.py (see tests/mutation_check.py).

The linkage's validation: tests/fourbar/test_linkage.py must catch each one (Grashof's classes
and assembly ranges moved to lib/fourbar/rotatability.py, with their mistakes).
"""

MODULE = "lib/fourbar/linkage.py"
TESTS = ["tests/fourbar/test_linkage.py"]
MUTANTS = [
    ("negative inertias accepted", '(kind == "inertia" and number < 0)',
     '(kind == "inertia" and number < -1)'),
]
