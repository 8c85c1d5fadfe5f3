"""Planted mistakes for lib/problems/numbers.py."""

MODULE = "lib/problems/numbers.py"
TESTS = ["tests/problems/test_numbers.py", "tests/problems/test_lagrange.py"]
MUTANTS = [
    ("derivative orders mixed up",
     "replacements[d] = sp.Symbol(plain_key(d.expr, order), real=True)",
     "replacements[d] = sp.Symbol(plain_key(d.expr, 1), real=True)"),
    ("third derivatives let through", "if order > 2 or", "if order > 3 or"),
    ("missing columns not said", "if missing:", "if False:"),
]
