"""Planted mistakes for lib/simulate.py (see tests/mutation_check.py)."""

MODULE = "lib/simulate.py"
TESTS = ["tests/test_simulate.py"]
MUTANTS = [
    ("RK4 weights of a different method", "y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)",
     "y = y + h / 4 * (k1 + k2 + k3 + k4)"),
    ("second stage at the start of the step", "k2 = rhs(t + h / 2, y + h / 2 * k1)",
     "k2 = rhs(t, y + h / 2 * k1)"),
    ("last step not shortened", "times = np.minimum(t0 + dt * np.arange(steps + 1), t_end)",
     "times = t0 + dt * np.arange(steps + 1)"),
]
