"""Planted mistakes for lib/book/drawing.py (see tests/mutation_check.py)."""

MODULE = "lib/book/drawing.py"
TESTS = ["tests/book/test_drawing.py"]
MUTANTS = [
    ("the left-hand normal turned the other way",
     "return np.array([-v[1], v[0]]) / np.hypot(*v)",
     "return np.array([v[1], -v[0]]) / np.hypot(*v)"),
    ("pins drawn under the links",
     "edgecolor=INK, lw=1.5, zorder=6)", "edgecolor=INK, lw=1.5, zorder=4)"),
    ("the ground drawn above its pin", "base = y - 1.5 * size", "base = y + 1.5 * size"),
    ("a force labelled at its tail",
     "text = place_label(ax, head + label_gap * direction, label, color=color)",
     "text = place_label(ax, tail - label_gap * direction, label, color=color)"),
    ("figures at a fixed aspect",
     "fig.set_size_inches(WIDTH_IN, WIDTH_IN * (y1 - y0) / (x1 - x0))",
     "fig.set_size_inches(WIDTH_IN, WIDTH_IN)"),
]
