"""Planted mistakes for lib/problems/lagrange.py: the multiplier's convention, a load's
generalized force, the constraint at acceleration level."""

MODULE = "lib/problems/lagrange.py"
TESTS = ["tests/problems/test_lagrange.py"]
MUTANTS = [
    ("LagrangesMethod's multiplier sign kept", "{lam: -mine for lam, mine",
     "{lam: mine for lam, mine"),
    ("a force's work with the wrong sign",
     "forcelist.append((point, load.f[0] * N.x + load.f[1] * N.y))",
     "forcelist.append((point, -load.f[0] * N.x + load.f[1] * N.y))"),
    ("the constraint at velocity level", "*(c.diff(t, 2) for c in kinematics)",
     "*(c.diff(t, 1) for c in kinematics)"),
    ("constraint rows without the velocity term", "c_ddot = plain(c.diff(t, 2))",
     "c_ddot = plain(c.diff(t, 2).subs({d: 0 for d in c.diff(t).atoms(sp.Derivative)}))"),
]
