"""Planted mistakes for lib/book/practice.py (see tests/mutation_check.py)."""

MODULE = "lib/book/practice.py"
TESTS = ["tests/book/test_practice.py"]
MUTANTS = [
    ("a force's generalized force without the point's derivative",
     "total += sum(f * sp.diff(p, q) for f, p in zip(load.f, load.at, strict=True))",
     "total += sum(f * p for f, p in zip(load.f, load.at, strict=True))"),
    ("the equivalence's combination T = J instead of Jᵀ",
     "    T = J.T  # b's answer", "    T = J  # b's answer"),
    ("the tension solved without the constraint's second derivative",
     "        equations += [c.diff(t, 2) for c in system.constraints]",
     "        equations += [c for c in system.constraints]"),
    ("the statement without the symbols line",
     'f"Your symbols: `{symbols_line(key)}`', 'f"Your symbols: `symbols`'),
]
