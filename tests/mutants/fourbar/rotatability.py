"""Planted mistakes for lib/fourbar/rotatability.py (see tests/mutation_check.py).

Grashof's classification and the crank's assembly range, as sympy formulas, and their chaining
in grashof(): tests/fourbar/test_rotatability.py must catch each one.
"""

MODULE = "lib/fourbar/rotatability.py"
TESTS = ["tests/fourbar/test_rotatability.py"]
MUTANTS = [
    ("Grashof double-rocker and double-crank labels swapped",
     '("crank-rocker", "double-rocker", "rocker-crank", "double-crank",',
     '("crank-rocker", "double-crank", "rocker-crank", "double-rocker",'),
    ("p + q from the wrong pair of the sorting network",
     "sp.Max(*low) + sp.Min(*high)", "sp.Min(*low) + sp.Max(*low)"),
    ("a tie for the shortest link given to the later link",
     "(0, a <= sp.Min(h, b, g))", "(0, a < sp.Min(h, b, g))"),
    ("the change-point tolerance dropped",
     "<= CHANGE_POINT_TOLERANCE * _hold(s_plus_l + p_plus_q)",
     "<= 0 * _hold(s_plus_l + p_plus_q)"),
    ("a change point not counted as Grashof",
     "sp.Piecewise((1, change | (s_plus_l < p_plus_q)), (0, True))",
     "sp.Piecewise((1, s_plus_l < p_plus_q), (0, True))"),
    ("the dead-point diagonals h + b and |h − b| swapped",
     "(h + KAPPA * b) ** 2", "(h - KAPPA * b) ** 2"),
    ("the 1e-12 slack on the cosine reaching −1 dropped",
     "reaches_pi = cos_lo <= -1 + _hold(COS_TOLERANCE)", "reaches_pi = cos_lo <= -1"),
    ("assembly range end from the wrong limit",
     "theta_2 = sp.acos(sp.Min(sp.Max(cos_lo, -1), 1))",
     "theta_2 = sp.acos(sp.Min(sp.Max(cos_hi, -1), 1))"),
    ("the second interval dropped",
     "theta_range = ((lo1, hi1),) if n == 1 else ((lo1, hi1), (lo2, hi2))",
     "theta_range = ((lo1, hi1),)"),
    ("the limit position at |OB| = h + b instead of h + a",
     "reach = h + KAPPA * a", "reach = h + KAPPA * b"),
    ("the limit position's branch not checked (the mirror image kept)",
     "if sign * kappa * math.sin(psi - theta) > 0:", "if True:"),
    ("a dead point's mirror image −θ dropped",
     "found |= {theta, -theta if theta < math.pi else math.pi}", "found |= {theta}"),
]
