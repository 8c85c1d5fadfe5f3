"""Planted mistakes for lib/fourbar/lagrange.py (see tests/mutation_check.py).

Most are the worked solution's own four-bar mistakes (lib/fourbar/mistakes.py) in the energies,
the Euler–Lagrange torque and the constrained Lagrange equations, planted in the book's
derivation: tests/fourbar/test_lagrange.py must catch each one.
"""

MODULE = "lib/fourbar/lagrange.py"
TESTS = ["tests/fourbar/test_lagrange.py"]
MUTANTS = [
    ("Euler–Lagrange torque without ½ M' θ̇²",
     "return M * thdd + half_M_prime * thd**2 + gravity_torque()",
     "return M * thdd + gravity_torque()"),
    ("M = T/θ̇² instead of 2T/θ̇² (the seed's factor)",
     "M = sp.diff(_reduced(_kinetic_energy()), _theta.diff(t), 2)",
     "M = sp.diff(_reduced(_kinetic_energy()), _theta.diff(t), 2) / 2"),
    ("centroidal inertias dropped from the kinetic energy",
     "terms.append(sp.trigsimp(sp.expand(m * c_dot.dot(c_dot) / 2)) + I * w**2 / 2)",
     "terms.append(sp.trigsimp(sp.expand(m * c_dot.dot(c_dot) / 2)) + 0 * I * w**2 / 2)"),
    ("gravity along +y in the potential energy",
     "return sp.Add(*(m * S.G * c[1] for m, c in", "return sp.Add(*(-m * S.G * c[1] for m, c in"),
    ("the seed's rocker potential m3 G b / (2 sin ψ)",
     "return sp.Add(*(m * S.G * c[1] for m, c in zip(MASSES, centres_of_mass(), strict=True)))",
     "return (sp.Add(*(m * S.G * c[1] for m, c in zip(MASSES[:2], centres_of_mass()[:2])))\n"
     "            + S.m3 * S.G * S.b / (2 * sp.sin(_psi)))"),
    ("constraint forces with the wrong sign in the constrained Lagrange equations",
     "equations.append(sp.expand(inertial) - Q[j] - constraint)",
     "equations.append(sp.expand(inertial) - Q[j] + constraint)"),
    ("½M' per link without its ½",
     "_by_second_ratios(along(M_i) / 2, [m, I])", "_by_second_ratios(along(M_i), [m, I])"),
    ("V' as the partial derivative ∂V/∂θ (the worked solution's printed torque)",
     "V_prime = tidy(along(potential_energy()), list(MASSES))",
     "V_prime = tidy(sp.diff(potential_energy(), _theta), list(MASSES))"),
    ("a link's kinetic energy with ¼ m |ċ|² (the seed's M = T/θ̇²)",
     "out.append(m * _rate_tidy(c_dot.dot(c_dot)) / 2 + I * w**2 / 2)",
     "out.append(m * _rate_tidy(c_dot.dot(c_dot)) / 4 + I * w**2 / 2)"),
]
