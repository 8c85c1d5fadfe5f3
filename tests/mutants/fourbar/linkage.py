"""Planted mistakes for lib/fourbar/linkage.py (see tests/mutation_check.py).

The linkage's validation and Grashof's classes and assembly ranges:
tests/fourbar/test_linkage.py must catch each one.
"""

MODULE = "lib/fourbar/linkage.py"
TESTS = ["tests/fourbar/test_linkage.py"]
MUTANTS = [
    ("negative inertias accepted", '(kind == "inertia" and number < 0)',
     '(kind == "inertia" and number < -1)'),
    ("Grashof double-rocker mislabelled", '"coupler": "double-rocker"',
     '"coupler": "double-crank"'),
    ("assembly range end from the wrong limit",
     "theta_2 = math.acos(min(max(c_lo, -1.0), 1.0))",
     "theta_2 = math.acos(min(max(c_hi, -1.0), 1.0))"),
]
