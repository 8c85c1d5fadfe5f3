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
        "images pile up in the exercise-1 output",
        "        # and keeps exactly one image in the embedded widget state)\n"
        "        self.output.outputs = ()\n",
        "        # and keeps exactly one image in the embedded widget state)\n",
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
