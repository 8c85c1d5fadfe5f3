"""Planted mistakes for lib/fourbar/kinematics.py (see tests/mutation_check.py).

Worked-solution mistakes in the velocity and acceleration ratios, planted in the book's
derivation: tests/fourbar/test_kinematics.py must catch each one.
"""

MODULE = "lib/fourbar/kinematics.py"
TESTS = ["tests/fourbar/test_kinematics.py"]
MUTANTS = [
    ("sign of the rocker velocity ratio",
     "dpsi = sp.cancel(sp.trigsimp(_cross(cols[1], -cols[0])) / det)",
     "dpsi = sp.cancel(sp.trigsimp(_cross(cols[1], cols[0])) / det)"),
    ("M' without the φ'', ψ'' terms (chain rule cut short)",
     "+ sp.diff(expr, DPHI) * DDPHI + sp.diff(expr, DPSI) * DDPSI)", ")"),
    ("the closure's branch sign flipped in the solved form (open and crossed swapped)",
     "form = sp.atan2(_B, _A) - SIGMA * sp.acos", "form = sp.atan2(_B, _A) + SIGMA * sp.acos"),
    ("the transmission angle with |AC|² = a² + g² + 2ag cos θ",
     "b**2 - a**2 - g**2 + 2 * a * g * sp.cos(_theta)",
     "b**2 - a**2 - g**2 - 2 * a * g * sp.cos(_theta)"),
]
