"""Planted mistakes for lib/fourbar/linkage.py (see tests/mutation_check.py).

Most are the worked solution's own four-bar mistakes (lib/fourbar/mistakes.py), planted in the
book's derivation; tests/fourbar/test_linkage.py must catch each one.
"""

MODULE = "lib/fourbar/linkage.py"
TESTS = ["tests/fourbar/test_linkage.py"]
MUTANTS = [
    ("sign of the rocker velocity ratio",
     "dpsi = sp.cancel(sp.trigsimp(_cross(cols[1], -cols[0])) / det)",
     "dpsi = sp.cancel(sp.trigsimp(_cross(cols[1], cols[0])) / det)"),
    ("Euler–Lagrange torque without ½ M' θ̇²",
     "return M * thdd + half_M_prime * thd**2 + V_prime", "return M * thdd + V_prime"),
    ("M = T/θ̇² instead of 2T/θ̇² (the seed's factor)",
     "M = sp.diff(reduced, thd, 2)", "M = sp.diff(reduced, thd, 2) / 2"),
    ("open and crossed branches swapped",
     'return 1.0 if branch == "open" else -1.0', 'return -1.0 if branch == "open" else 1.0'),
    ("action–reaction broken at A (same sign on both links, as the seed)",
     'link2 = planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])',
     'link2 = -planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])'),
    ("moment of the pin force at C with the wrong sign",
     'link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], P["C"])',
     'link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], -P["C"])'),
    ("centroidal inertias dropped from the kinetic energy",
     "+ I * w**2 / 2)", "+ 0 * I * w**2 / 2)"),
    ("centroidal inertias dropped from Newton–Euler",
     "M = planar.spatial_inertia(m, c, I)", "M = planar.spatial_inertia(m, c, 0)"),
    ("gravity along +y in the potential energy",
     "return sp.Add(*(m * S.G * c[1] for m, c in", "return sp.Add(*(-m * S.G * c[1] for m, c in"),
    ("gravity along +y in Newton–Euler",
     "weight = planar.weight_wrench(m, c, S.G)", "weight = planar.weight_wrench(m, c, -S.G)"),
    ("the seed's rocker potential m3 G b / (2 sin ψ)",
     "return sp.Add(*(m * S.G * c[1] for m, c in zip(_MASSES, centres_of_mass(), strict=True)))",
     "return (sp.Add(*(m * S.G * c[1] for m, c in zip(_MASSES[:2], centres_of_mass()[:2])))\n"
     "            + S.m3 * S.G * S.b / (2 * sp.sin(_psi)))"),
    ("single-argument arctangent for ψ",
     "psi = np.arctan2(ry, rx)  # direction of B − C", "psi = np.arctan(ry / rx)"),
    ("M' without the φ'', ψ'' terms (chain rule cut short)",
     "+ sp.diff(expr, DPHI) * DDPHI + sp.diff(expr, DPSI) * DDPSI)", ")"),
    ("φ̈ without the θ̇² term", "phi_ddot = dphi * theta_ddot + ddphi * w2",
     "phi_ddot = dphi * theta_ddot"),
    ("constraint forces with the wrong sign in the constrained Lagrange equations",
     "equations.append(sp.expand(inertial) - Q[j] - constraint)",
     "equations.append(sp.expand(inertial) - Q[j] + constraint)"),
    ("toggle positions not detected", "near = np.abs(s) < TOGGLE_TOLERANCE",
     "near = np.abs(s) < 0"),
    ("only the upper assembly limit checked", "bad = (d < lo - slack) | (d > hi + slack)",
     "bad = d > hi + slack"),
    ("negative inertias accepted", '(kind == "inertia" and number < 0)',
     '(kind == "inertia" and number < -1)'),
    ("Grashof double-rocker mislabelled", '"coupler": "double-rocker"',
     '"coupler": "double-crank"'),
    ("assembly range end from the wrong limit",
     "theta_2 = math.acos(min(max(c_lo, -1.0), 1.0))",
     "theta_2 = math.acos(min(max(c_hi, -1.0), 1.0))"),
]
