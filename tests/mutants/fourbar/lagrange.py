"""Planted mistakes for lib/fourbar/lagrange.py (see tests/mutation_check.py).

Most are the worked solution's own four-bar mistakes (lib/fourbar/mistakes.py) in the energies,
the Euler–Lagrange torque and the constrained Lagrange equations, planted in the book's
derivation: tests/fourbar/test_lagrange.py must catch each one.
"""

MODULE = "lib/fourbar/lagrange.py"
TESTS = ["tests/fourbar/test_lagrange.py"]
MUTANTS = [
    ("Euler–Lagrange torque without ½ M' θ̇²",
     "return M * thdd + half_M_prime * thd**2 + V_prime", "return M * thdd + V_prime"),
    ("M = T/θ̇² instead of 2T/θ̇² (the seed's factor)",
     "M = sp.diff(reduced, thd, 2)", "M = sp.diff(reduced, thd, 2) / 2"),
    ("centroidal inertias dropped from the kinetic energy",
     "+ I * w**2 / 2)", "+ 0 * I * w**2 / 2)"),
    ("gravity along +y in the potential energy",
     "return sp.Add(*(m * S.G * c[1] for m, c in", "return sp.Add(*(-m * S.G * c[1] for m, c in"),
    ("the seed's rocker potential m3 G b / (2 sin ψ)",
     "return sp.Add(*(m * S.G * c[1] for m, c in zip(MASSES, centres_of_mass(), strict=True)))",
     "return (sp.Add(*(m * S.G * c[1] for m, c in zip(MASSES[:2], centres_of_mass()[:2])))\n"
     "            + S.m3 * S.G * S.b / (2 * sp.sin(_psi)))"),
    ("constraint forces with the wrong sign in the constrained Lagrange equations",
     "equations.append(sp.expand(inertial) - Q[j] - constraint)",
     "equations.append(sp.expand(inertial) - Q[j] + constraint)"),
]
