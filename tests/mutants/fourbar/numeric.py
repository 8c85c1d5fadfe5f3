"""Planted mistakes for lib/fourbar/numeric.py (see tests/mutation_check.py).

The closure formula and its checks (branches, assembly, dead points), the rates formula built
from the ratios and the registration of Grashof's formulas: tests/fourbar/test_numeric.py and
tests/fourbar/test_rotatability.py must catch each one.
"""

MODULE = "lib/fourbar/numeric.py"
TESTS = ["tests/fourbar/test_numeric.py", "tests/fourbar/test_rotatability.py"]
MUTANTS = [
    ("open and crossed branches swapped",
     'return 1.0 if branch == "open" else -1.0', 'return -1.0 if branch == "open" else 1.0'),
    ("single-argument arctangent for ψ",
     "(phi, sp.atan2(ry, rx), hx / h", "(phi, sp.atan(ry / rx), hx / h"),
    ("φ̈ without the θ̇² term", "(r1 * w, r2 * w, r1 * wd + r11 * w**2,",
     "(r1 * w, r2 * w, r1 * wd,"),
    ("dead points not detected", "near = np.abs(s) < DEAD_POINT_TOLERANCE",
     "near = np.abs(s) < 0"),
    ("only the upper assembly limit checked", "bad = (d < lo - slack) | (d > hi + slack)",
     "bad = d > hi + slack"),
    ("the closure's branch sign flipped in the sympy formula",
     "hx = (along * ux - SIGMA * across * uy) / d", "hx = (along * ux + SIGMA * across * uy) / d"),
    ("the assembly range's cosines registered in the wrong order",
     'Formula("crank_range", (COSINES,)', 'Formula("crank_range", (COSINES[::-1],)'),
    ("Grashof's sums registered as (p + q, s + l)",
     "(*grashof_sums(), shortest_link())", "(*grashof_sums()[::-1], shortest_link())"),
    ("the coupler's centre of mass drawn at B",
     "vectors = (P[\"A\"], P[\"B2\"], *centres_of_mass())",
     "vectors = (P[\"A\"], P[\"B2\"], *centres_of_mass()[:1], P[\"B2\"], "
     "centres_of_mass()[2])"),
    ("a pin force's magnitude from one component",
     "sp.sqrt(PIN_UNKNOWNS[k] ** 2 + PIN_UNKNOWNS[k + 1] ** 2)", "sp.Abs(PIN_UNKNOWNS[k])"),
]
