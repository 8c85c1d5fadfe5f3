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
        "time derivatives without dots",
        "    return vlatex(expr)",
        "    return sp.latex(expr)",
    ),
]
