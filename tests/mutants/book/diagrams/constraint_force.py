"""Planted mistakes for lib/book/diagrams/constraint_force.py (see tests/mutation_check.py)."""

MODULE = "lib/book/diagrams/constraint_force.py"
TESTS = ["tests/book/diagrams/test_constraint_force.py"]
MUTANTS = [
    ("the force on particle 2 with the sign of particle 1's (no third law)",
     "on_2 = -on_1  # −2λ(q1 − q2): equal and opposite",
     "on_2 = on_1  # −2λ(q1 − q2): equal and opposite"),
    ("the rod force without its factor 2: λ(q1 − q2)",
     'on_1 = np.array(result["rod_force_on_1"], dtype=float)  # 2λ(q1 − q2), from lib',
     'on_1 = np.array(result["rod_force_on_1"], dtype=float) / 2  # 2λ(q1 − q2), from lib'),
    ("λ > 0 called tension",
     'kind = "tension" if lam < 0 else "compression"',
     'kind = "tension" if lam > 0 else "compression"'),
    ("arrows drawn head to tail (pointing at the particle)",
     "out[name] = straight_arrow(ax, tail, tail + vector, color=ACCENT",
     "out[name] = straight_arrow(ax, tail + vector, tail, color=ACCENT"),
    ("the two panels drawn to their own scales",
     "out = draw_constraint_force(ax, **s, scale=scale)",
     "out = draw_constraint_force(ax, **s, scale=scale * (k + 1))"),
]
