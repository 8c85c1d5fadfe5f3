"""Planted mistakes for lib/book/explorers/controls.py (see tests/mutation_check.py)."""

MODULE = "lib/book/explorers/controls.py"
TESTS = ["tests/book/explorers/test_controls.py"]
MUTANTS = [
    ("no upper bound", "control.min <= number <= control.max", "control.min <= number"),
    ("the scripts before the generated code",
     'return "\\n\\n".join([generated, "// Data generated from Python", constants,\n'
     '                        script("common.js"), script(explorer)]) + "\\n"',
     'return "\\n\\n".join([script("common.js"), script(explorer), generated, constants]) + "\\n"'),
]
