"""Planted mistakes for lib/grading/fingerprints/exercise1.py (see tests/mutation_check.py):
points that would hide a factor sin θ or cos θ, and a wrong reference for particle 2."""

MODULE = "lib/grading/fingerprints/exercise1.py"
TESTS = ["tests/grading/fingerprints/test_exercise1.py"]
MUTANTS = [
    ("random angles allowed next to the axes",
     "theta = np.concatenate([_angles_away_from_axes(rng, n), SPECIAL_ANGLES])",
     "theta = np.concatenate([rng.uniform(-np.pi, np.pi, n), SPECIAL_ANGLES])"),
    ("sign of θ̈ in particle 2's x acceleration",
     '"x2_ddot": x1 - h * (c * w**2 + s * theta_ddot)',
     '"x2_ddot": x1 - h * (c * w**2 - s * theta_ddot)'),
    ("particle 2 off the rod's end",
     "cartesian = system.cartesian_state(params, state)",
     "cartesian = system.cartesian_state(params | {'h': 1.01 * params['h']}, state)"),
]
