"""Planted mistakes for lib/grading/fingerprints/exercise2.py (see tests/mutation_check.py):
a wrong inertia model, points too close to a dead point, and the special points dropped."""

MODULE = "lib/grading/fingerprints/exercise2.py"
TESTS = ["tests/grading/fingerprints/test_exercise2.py"]
MUTANTS = [
    ("uniform rods with the coupler's inertia on the rocker",
     'values |= {"I1": rods.I1, "I2": rods.I2, "I3": rods.I3}',
     'values |= {"I1": rods.I1, "I2": rods.I2, "I3": rods.I2}'),
    ("points allowed at a dead point",
     "if abs(math.sin(theta + phi - psi)) < 0.3 or abs(math.sin(psi)) < 0.2:",
     "if abs(math.sin(psi)) < 0.2:"),
    ("special points on one branch only",
     "for branch in fourbar.BRANCHES]", "for branch in fourbar.BRANCHES[:1]]"),
]
