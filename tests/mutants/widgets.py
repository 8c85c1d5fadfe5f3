"""Planted mistakes for lib/widgets.py (see tests/mutation_check.py)."""

MODULE = "lib/widgets.py"
TESTS = ["tests/test_widgets.py"]
MUTANTS = [
    (
        "controls not connected to the update",
        'control.observe(self.update, names="value")',
        "pass",
    ),
    (
        "paths not updated",
        "q1.set_data(ys[:, 0], ys[:, 1])",
        "pass",
    ),
    (
        "images pile up in the output",
        "self.output.outputs = ()\n",
        "\n",
    ),
]
