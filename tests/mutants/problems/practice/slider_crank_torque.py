"""Planted mistakes for lib/problems/practice/slider_crank_torque.py (NE τ = EL τ catches
them)."""

MODULE = "lib/problems/practice/slider_crank_torque.py"
TESTS = ["tests/problems/practice/test_slider_crank_pins.py"]
MUTANTS = [
    ("the crank's inertia about its centre", "m1 * a**2 / 3 * s.rate(theta)**2",
     "m1 * a**2 / 12 * s.rate(theta)**2"),
    ("the piston force along +x", "Force(at=(x, 0), f=(-P, 0))))", "Force(at=(x, 0), f=(P, 0))))"),
]
