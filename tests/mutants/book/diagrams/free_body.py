"""Planted mistakes for lib/book/diagrams/free_body.py (see tests/mutation_check.py): the
worked solution's own sign mistakes, drawn."""

MODULE = "lib/book/diagrams/free_body.py"
TESTS = ["tests/book/diagrams/test_free_body.py"]
MUTANTS = [
    ("the same sign on both links of pin A (the worked solution's +f2 on crank and coupler)",
     '"-F_A": (A, -F["A"])', '"-F_A": (A, F["A"])'),
    ("the same sign on both links of pin B",
     '"-F_B": (B, -F["B"])', '"-F_B": (B, F["B"])'),
    ("the weights pointing up",
     "np.array([0.0, -m * linkage.G])", "np.array([0.0, m * linkage.G])"),
    ("F_C drawn at O (its moment taken about the wrong point)",
     '"F_C": (C, F["C"])', '"F_C": (O, F["C"])'),
    ("τ drawn turning the other way",
     'sense = 1.0 if state["tau"] >= 0 else -1.0', 'sense = -1.0 if state["tau"] >= 0 else 1.0'),
    ("forces drawn at different scales (pin forces and weights)",
     "tail, drawn = point + offset, vector * scale",
     "tail, drawn = point + offset, vector * (scale if force.startswith(\"m_\") else 2 * scale)"),
]
