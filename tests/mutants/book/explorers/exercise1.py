"""Planted mistakes for lib/book/explorers/exercise1.py (see tests/mutation_check.py)."""

MODULE = "lib/book/explorers/exercise1.py"
TESTS = ["tests/book/explorers/test_exercise1.py"]
MUTANTS = [
    ("a formulation left out", '"FORMULATIONS": formulations}',
     '"FORMULATIONS": formulations[:2]}', "three_paths"),
]
