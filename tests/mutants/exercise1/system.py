"""Planted mistakes for lib/exercise1/system.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/system.py"
TESTS = ["tests/exercise1/test_system.py", "tests/exercise1/test_approach1.py",
         "tests/exercise1/test_simulation.py"]
MUTANTS = [
    (
        "particle 2's velocity without the rod's turning",
        '"x2_dot": state["x1_dot"] - h * np.sin(theta) * w,',
        '"x2_dot": state["x1_dot"],',
    ),
    (
        "gravity along +y in the potential",
        "return ex1.m1 * ex1.g * q1[1] + ex1.m2 * ex1.g * q2[1]",
        "return -ex1.m1 * ex1.g * q1[1] - ex1.m2 * ex1.g * q2[1]",
    ),
    (
        "kinetic energy without ½",
        "return (ex1.m1 * q1_dot.dot(q1_dot) + ex1.m2 * q2_dot.dot(q2_dot)) / 2",
        "return ex1.m1 * q1_dot.dot(q1_dot) + ex1.m2 * q2_dot.dot(q2_dot)",
    ),
    (
        "zero masses accepted",
        "lambda v: np.isfinite(v) & (v > 0)",
        "lambda v: np.isfinite(v) & (v >= 0)",
    ),
    (
        "NaN state accepted",
        '_require(s[name], f"state[{name!r}]", "finite", np.isfinite)',
        "pass",
    ),
    (
        "unexpected keys accepted",
        "unexpected = [k for k in mapping if k not in keys]",
        "unexpected = []",
    ),
]
