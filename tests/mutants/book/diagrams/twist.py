"""Planted mistakes for lib/book/diagrams/twist.py (see tests/mutation_check.py)."""

MODULE = "lib/book/diagrams/twist.py"
TESTS = ["tests/book/diagrams/test_twist.py"]
MUTANTS = [
    ("v = q̇ + ω J q (the sign of the ω J q term)",
     "V = planar.twist_from_point_velocity(q, q_dot, omega)",
     "V = planar.twist_from_point_velocity(-q, q_dot, omega)"),
    ("the arrow at O drawn with the velocity of q (a wrong point)",
     'for name, p in (("q", q), ("O", o))}', 'for name, p in (("q", q), ("O", q))}'),
    ("the turning part drawn reversed, q̇ − v the wrong way round",
     'omega_Jq = velocities["q"] - v', 'omega_Jq = v - velocities["q"]'),
    ("the ω arc turning against ω", "sweep = np.radians(100) * np.sign(omega)",
     "sweep = np.radians(100)"),
    ("arrows drawn at twice their scale",
     "head = np.asarray(tail) + scale * np.asarray(velocity)",
     "head = np.asarray(tail) + 2 * scale * np.asarray(velocity)"),
    ("a q at the origin accepted", "if not np.hypot(*q) >= 0.5:", "if np.hypot(*q) < 0.0:"),
]
