"""Planted mistakes for lib/grading/checks.py (see tests/mutation_check.py).

Each is a way a checker goes wrong unnoticed: too lenient where it must be exact, or blind to
what it must see; tests/test_checks.py (the corpus with its exact points) must catch each.
"""

MODULE = "lib/grading/checks.py"
TESTS = ["tests/test_checks.py"]
MUTANTS = [
    ("tolerance too loose: 1 % counts as right",
     'ok, error = _agreement(value, reference[key], tol["relative"])',
     'ok, error = _agreement(value, reference[key], 1e-2)'),
    ("sign-insensitive comparison of values",
     "error = np.abs(value - reference) / (np.abs(reference) + scale)",
     "error = np.abs(np.abs(value) - np.abs(reference)) / (np.abs(reference) + scale)"),
    ("λ's convention acceptance (any constant factor) applied to the accelerations and τ",
     'ok, error = _agreement(value, reference[key], tol["relative"])',
     'ok, error = _agreement(value * np.median(reference[key] / value), reference[key],\n'
     '                               tol["relative"])'),
    ("2b's pin credit ignoring the sign of the pin forces",
     "    comparison = _compare(values, reference, tol)",
     "    comparison = _compare({k: np.abs(v) for k, v in values.items()},\n"
     "                          {k: np.abs(v) for k, v in reference.items()}, tol)"),
    ("mistakes never recognised",
     'return all(_agreement(v, mistake_values[k], tol["mistake"])[0].all()',
     'return all(_agreement(v, mistake_values[k], 0 * tol["mistake"])[0].all()'),
    ("the rod's constraint appended with the wrong sign of its velocity term",
     "        rhs.append(-(vx**2 + vy**2))", "        rhs.append(vx**2 + vy**2)"),
    ("a proof credited although the equations it combines are wrong",
     '        bad = [k for k, o in own.items() if o.verdict == verdict]',
     '        bad = [k for k, o in own.items() if o.verdict == verdict == "undecided"]'),
    ("squares of an unknown not noticed as non-linear",
     "            bad.add(unknowns[j])", "            pass"),
]
