"""Planted mistakes for lib/problems/example.py: the walkthrough's file and cell disagree."""

MODULE = "lib/problems/example.py"
TESTS = ["tests/problems/test_example.py"]
MUTANTS = [
    ("the check cell's potential with the wrong sign",
     "V = k * (r - r0)**2 / 2 + m * g * r * sp.sin(theta)\nL = T - V",
     "V = k * (r - r0)**2 / 2 - m * g * r * sp.sin(theta)\nL = T - V"),
    ("the file's key is not its name", 'key="bead_on_turning_rod", title',
     'key="bead_on_rod", title'),
]
