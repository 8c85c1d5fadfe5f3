"""Planted mistakes for lib/grading/answers.py (see tests/mutation_check.py).

Each is a way of reading answers that goes wrong unnoticed: a spelling the book shows refused,
a hint lost, a form of the answer refused; tests/grading/test_answers.py and the corpus in
tests/grading/test_checks.py must catch each.
"""

MODULE = "lib/grading/answers.py"
TESTS = ["tests/grading/test_answers.py", "tests/grading/test_checks.py"]
MUTANTS = [
    ("only the sympy name accepted, not the notation table's \"in code\" spelling",
     "            for spelling in {sympy_name, entry.name, spelling_of(sympy_name),\n"
     "                             spelling_of(entry.name)}:",
     "            for spelling in {sympy_name}:"),
    ("an unknown symbol's feedback without the book's spelling",
     '    return _(" — did you mean {symbol}?").format(symbol=exercise.spelled(key)) '
     'if key else ""',
     '    return ""'),
    ("a plain symbol for λ or τ refused",
     "        elif coordinate is not None and coordinate[1] == 0:",
     "        elif False:"),
    ("LagrangesMethod's multiplier lam1(t) not accepted as λ",
     '               aliases={"lam1": "lam", "lambda1": "lam"})', "               aliases={})"),
    ("an Eq between matrices inside a list refused as too deep",
     "    if depth > 6:", "    if depth > 3:"),
]
