"""Planted mistakes for lib/book/show.py (see tests/mutation_check.py)."""

MODULE = "lib/book/show.py"
TESTS = ["tests/book/test_show.py"]
MUTANTS = [
    (
        "a false proof step is displayed instead of refused",
        'raise AssertionError(f"step {number} does not hold: {step.claim}")',
        "pass",
    ),
    (
        "line breaks chosen without the left-hand side's width",
        "while per_line < len(terms) and glyphs(_tex(lhs)) + max(",
        "while per_line < len(terms) and 0 + max(",
    ),
    (
        "time derivatives without dots",
        "    return vlatex(expr, **settings)",
        "    return sp.latex(expr, **settings)",
    ),
]
