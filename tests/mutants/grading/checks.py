"""Planted mistakes for lib/grading/checks.py (see tests/mutation_check.py).

Each is a way a checker goes wrong unnoticed: too lenient where it must be exact, or blind to
what it must see; tests/grading/test_checks.py (the corpus with its exact points) must catch each.
"""

MODULE = "lib/grading/checks.py"
TESTS = ["tests/grading/test_checks.py"]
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
    ("an equation multiplied by cos θ not seen to vanish at θ = π/2 (rank loss hidden)",
     "    vanishing = live & (size < COLLAPSE * typical)",
     "    vanishing = live & (size < 0 * typical)"),
    ("an equation divided by cos θ not seen to blow up at θ = π/2",
     "    unbounded = live & (size > typical / COLLAPSE)",
     "    unbounded = live & (size > np.inf)"),
    ("2a: τ's coefficient vanishing at a special angle not seen",
     "(np.abs(coefficient) < COLLAPSE * typical)", "(np.abs(coefficient) < 0 * typical)"),
    ("only the sympy name accepted, not the notation table's \"in code\" spelling",
     "            for spelling in {sympy_name, entry.name, _spelling(sympy_name),\n"
     "                             _spelling(entry.name)}:",
     "            for spelling in {sympy_name}:"),
    ("an unknown symbol's feedback without the book's spelling",
     '    return f" — did you mean {exercise.spelled(key)}?" if key else ""',
     '    return ""'),
    ("a plain symbol for λ or τ refused",
     "        elif coordinate is not None and coordinate[1] == 0:",
     "        elif False:"),
    ("LagrangesMethod's multiplier lam1(t) not accepted as λ",
     '                aliases={"lam1": "lam", "lambda1": "lam"})', "                aliases={})"),
    ("2b: points and verdict disagree again (an ignored key makes 20/20 wrong)",
     '    verdict = "undecided" if undecided else "correct" if points == 20 else "wrong"',
     '    verdict = "undecided" if undecided else "correct" if points == 20 and "extra" not in '
     'problems else "wrong"'),
    ("2b: keys matched exactly only (no spellings, no component keys)",
     "        same = exact or by_spelling.get(_key_spelling(quantity), [])",
     "        same = exact"),
    ("2b: a numpy pair refused",
     "        entries = list(np.ravel(value)) if value.size == 2 else None",
     "        entries = None"),
    ("2b: the best inertia model not chosen (the first one only)",
     "    scored = [_score_2b_in(model, values, problems, fp, n) for model in models]",
     "    scored = [_score_2b_in(model, values, problems, fp, n) for model in models[:1]]"),
    ("an Eq between matrices inside a list refused as too deep",
     "    if depth > 6:", "    if depth > 3:"),
]
