"""Planted mistakes for lib/problems/practice/cart_pendulum_lagrange.py: the problem's own
physics (the closed-form test and the committed fingerprints catch them)."""

MODULE = "lib/problems/practice/cart_pendulum_lagrange.py"
TESTS = ["tests/problems/practice/test_cart_pendulum_lagrange.py"]
MUTANTS = [
    ("the potential with the wrong sign", "V = -m * g * l * sp.cos(theta)",
     "V = m * g * l * sp.cos(theta)"),
    ("the force on θ", "loads=(Force(at=(x, 0), f=(F, 0)),)",
     "loads=(Force(at=(x + l * sp.sin(theta), 0), f=(F, 0)),)"),
]
