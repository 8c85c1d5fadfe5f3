"""Planted mistakes for lib/book/widgets.py (see tests/mutation_check.py)."""

MODULE = "lib/book/widgets.py"
TESTS = ["tests/book/test_widgets.py"]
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
        "    output.outputs = ()\n",
        "\n",
    ),
]
MUTANTS += [
    (
        "Play moves nothing",
        'self.frame.observe(self.update_frame, names="value")',
        "pass",
    ),
    (
        "partial-revolution linkages drawn anyway",
        "        if not result.full_revolution:",
        "        if False:",
    ),
]
