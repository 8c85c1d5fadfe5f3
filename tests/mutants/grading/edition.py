"""Planted mistakes for lib/grading/edition.py (see tests/mutation_check.py): holes in the check
that keeps the reference solutions out of the student edition."""

MODULE = "lib/grading/edition.py"
TESTS = ["tests/grading/test_edition.py"]
MUTANTS = [
    ("a module imported from a shipped package counted as a name in it",
     "            if module in every_module:  # a module",
     "            if module in every_module and False:  # a module"),
    ("every import accepted", "            if not shipped:", "            if False:"),
    ("imports inside functions not seen", "for node in ast.walk(ast.parse(source)):",
     "for node in ast.parse(source).body:"),
]
