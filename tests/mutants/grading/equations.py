"""Planted mistakes for lib/grading/equations.py (see tests/mutation_check.py).

Each is a way of judging equations of motion that goes wrong unnoticed: the statement's
kinematics added wrongly, a vanishing coefficient or a stray multiplier let through;
tests/grading/test_equations.py and the corpus (tests/grading/test_checks.py) must catch each.
"""

MODULE = "lib/grading/equations.py"
TESTS = ["tests/grading/test_equations.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("the rod's constraint appended with the wrong sign of its velocity term",
     "        rhs.append(-(vx**2 + vy**2))", "        rhs.append(vx**2 + vy**2)"),
    ("2a: τ's coefficient vanishing at a special angle not seen",
     "(np.abs(coefficient) < COLLAPSE * typical)", "(np.abs(coefficient) < 0 * typical)"),
    ("q̈2 of the coordinate map with the centripetal term's sign flipped",
     "    return (x1_ddot - h * (c * theta_dot**2 + s * theta_ddot),",
     "    return (x1_ddot - h * (-c * theta_dot**2 + s * theta_ddot),"),
    ("λ let into Approach 1's equations (only 1c refuses a multiplier)",
     '    if part in ("1a", "1c") and "lam" in used:',
     '    if part == "1c" and "lam" in used:'),
]
