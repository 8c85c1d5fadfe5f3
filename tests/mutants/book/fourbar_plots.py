"""Planted mistakes for lib/book/fourbar_plots.py (see tests/mutation_check.py)."""

MODULE = "lib/book/fourbar_plots.py"
TESTS = ["tests/book/test_fourbar_plots.py"]
MUTANTS = [
    ("coupler drawn at its relative angle φ instead of θ + φ",
     "B = A + lb.h * _unit(theta + phi)", "B = A + lb.h * _unit(phi)"),
    ("the branch ignored: always the open one drawn",
     "phi, psi = fourbar.closure(lb, theta, branch)", "phi, psi = fourbar.closure(lb, theta)"),
    ("update leaves pin B behind", 'self.pins["B"].set_center(tuple(B))', "pass"),
    ("coupler point offset to the right of A → B (J turned the wrong way)",
     "left = np.stack([-AB[..., 1], AB[..., 0]], axis=-1) / lb.h",
     "left = np.stack([AB[..., 1], -AB[..., 0]], axis=-1) / lb.h"),
    ("pin force magnitude from the x component only",
     'return {pin: np.hypot(*result[f"F_{pin}"]) for pin in pins}',
     'return {pin: np.abs(result[f"F_{pin}"][0]) for pin in pins}'),
]
