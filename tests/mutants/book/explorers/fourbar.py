"""Planted mistakes for lib/book/explorers/fourbar.py (see tests/mutation_check.py)."""

MODULE = "lib/book/explorers/fourbar.py"
TESTS = ["tests/book/explorers/test_fourbar.py"]
MUTANTS = [
    ("the branches' signs swapped", '(1 if branch == "open" else -1)',
     '(-1 if branch == "open" else 1)', "torque_on_the_screen"),
    ("an unknown pin accepted", "        if unknown:\n", "        if False:\n", "python_refuses"),
]
