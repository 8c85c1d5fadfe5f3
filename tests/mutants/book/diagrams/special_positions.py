"""Planted mistakes for lib/book/diagrams/special_positions.py (see tests/mutation_check.py): the
special positions drawn somewhere else than lib puts them, or the transmission angle measured
against the wrong link; tests/book/diagrams/test_special_positions.py must catch each one."""

MODULE = "lib/book/diagrams/special_positions.py"
TESTS = ["tests/book/diagrams/test_special_positions.py"]
MUTANTS = [
    ("μ measured against the crank (the arc from B → C to the crank's direction)",
     "sweep = _wrap(_direction(A - B) - start)", "sweep = _wrap(_direction(A) - start)",
     "transmission_angle"),
    ("the rocker's swing drawn from the extended position's angle to itself",
     "sweep = _wrap(extended - folded)", "sweep = _wrap(extended - extended)",
     "limit_positions"),
    ("the dead point drawn at the smallest crank angle that has one, not the largest",
     "theta = max(found)", "theta = min(found)",
     "dead_point"),
    ("the μ = 0 / μ = π label swapped",
     'text = r"$\\mu = \\pi$" if mu > math.pi / 2 else r"$\\mu = 0$"',
     'text = r"$\\mu = 0$" if mu > math.pi / 2 else r"$\\mu = \\pi$"',
     "dead_point or labelled"),
]
