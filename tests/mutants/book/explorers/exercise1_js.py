"""Planted mistakes for lib/book/explorers/exercise1.js, exercise 1's explorer (see
tests/mutation_check.py; a file named <name>_js.py mutates <name>.js)."""

MODULE = "lib/book/explorers/exercise1.js"
TESTS = ["tests/book/explorers/test_exercise1.py"]
MUTANTS = [
    ("RK4's weights wrong", "(k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i])",
     "(k1[i] + 2 * k2[i] + 3 * k3[i] + k4[i])",
     "integrator"),
    ("Baumgarte's gains never applied",
     "const held = stretch(cartesianRun(p, y0, forces, gains, dt, steps));",
     "const held = stretch(cartesianRun(p, y0, forces, [0, 0], dt, steps));",
     "three_paths"),
    ("one step too few",
     "const dt = get(\"dt\"), steps = Math.max(1, Math.round(get(\"t_end\") / dt));",
     "const dt = get(\"dt\"), steps = Math.max(1, Math.round(get(\"t_end\") / dt) - 1);",
     "three_paths"),
    ("the forces of the two particles swapped",
     'const forces = ["f1x", "f1y", "f2x", "f2y"].map(get);',
     'const forces = ["f2x", "f2y", "f1x", "f1y"].map(get);',
     "three_paths"),
]
