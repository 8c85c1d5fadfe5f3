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
    ("the inertial part without its ½ (M' θ̇² instead of ½ M' θ̇²)",
     "inertial = 0.5 * dM * theta_dot**2", "inertial = dM * theta_dot**2", "torque_parts"),
    ("the torque as the inertial part minus gravity's",
     '"tau": inertial + dV', '"tau": inertial - dV', "torque_parts"),
    ("the inertial and gravity curves drawn from each other's data (labels swapped)",
     "lines[key] = plot_over_theta(ax, thetas, parts[key], label=label, **style)",
     "lines[key] = plot_over_theta(ax, thetas, parts[{'inertial': 'gravity', 'gravity': "
     "'inertial'}.get(key, key)], label=label, **style)", "torque_parts"),
]
