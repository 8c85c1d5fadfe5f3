"""Planted mistakes for lib/exercise1/simulation.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/simulation.py"
TESTS = ["tests/exercise1/test_simulation.py"]
MUTANTS = [
    (
        "Baumgarte gains ignored",
        "q_ddot = compiled(*p, *y, *f, alpha, beta)[:4]",
        "q_ddot = compiled(*p, *y, *f, 0.0, 0.0)[:4]",
    ),
    (
        "rod stretch measured squared",
        "return np.hypot(ys[:, 0] - ys[:, 2], ys[:, 1] - ys[:, 3]) - params[\"h\"]",
        "return np.hypot(ys[:, 0] - ys[:, 2], ys[:, 1] - ys[:, 3]) ** 2 - params[\"h\"] ** 2",
    ),
    (
        "energy without the potential",
        "return system.lambdify_plain([to_plain(T + V, ex1.generalized)])",
        "return system.lambdify_plain([to_plain(T, ex1.generalized)])",
    ),
]
