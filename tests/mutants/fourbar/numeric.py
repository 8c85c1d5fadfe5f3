"""Planted mistakes for lib/fourbar/numeric.py (see tests/mutation_check.py).

The numeric closure, its checks (branches, assembly, toggles) and the rates built from the
ratios: tests/fourbar/test_numeric.py must catch each one.
"""

MODULE = "lib/fourbar/numeric.py"
TESTS = ["tests/fourbar/test_numeric.py"]
MUTANTS = [
    ("open and crossed branches swapped",
     'return 1.0 if branch == "open" else -1.0', 'return -1.0 if branch == "open" else 1.0'),
    ("single-argument arctangent for ψ",
     "psi = np.arctan2(ry, rx)  # direction of B − C", "psi = np.arctan(ry / rx)"),
    ("φ̈ without the θ̇² term", "phi_ddot = dphi * theta_ddot + ddphi * w2",
     "phi_ddot = dphi * theta_ddot"),
    ("toggle positions not detected", "near = np.abs(s) < TOGGLE_TOLERANCE",
     "near = np.abs(s) < 0"),
    ("only the upper assembly limit checked", "bad = (d < lo - slack) | (d > hi + slack)",
     "bad = d > hi + slack"),
]
