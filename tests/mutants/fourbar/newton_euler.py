"""Planted mistakes for lib/fourbar/newton_euler.py (see tests/mutation_check.py).

Most are the worked solution's own four-bar mistakes (lib/fourbar/mistakes.py) in the pin
wrenches and Newton–Euler per link, planted in the book's derivation:
tests/fourbar/test_newton_euler.py must catch each one.
"""

MODULE = "lib/fourbar/newton_euler.py"
TESTS = ["tests/fourbar/test_newton_euler.py"]
MUTANTS = [
    ("action–reaction broken at A (same sign on both links, as the seed)",
     'link2 = planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])',
     'link2 = -planar.wrench(F["A"], P["A"]) - planar.wrench(F["B"], P["B2"])'),
    ("moment of the pin force at C with the wrong sign",
     'link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], P["C"])',
     'link3 = planar.wrench(F["B"], P["B3"]) + planar.wrench(F["C"], -P["C"])'),
    ("centroidal inertias dropped from Newton–Euler",
     "M = planar.spatial_inertia(m, c, I)", "M = planar.spatial_inertia(m, c, 0)"),
    ("gravity along +y in Newton–Euler",
     "weight = planar.weight_wrench(m, c, S.G)", "weight = planar.weight_wrench(m, c, -S.G)"),
]
MUTANTS += [
    ("Ṁ with the corner of a point turning about O (zero), as the worked solution",
     "M_dot = planar.spatial_inertia_dot(m, c, c.diff(t))",
     "M_dot = planar.spatial_inertia_dot(m, c, c.diff(t)).subs(c.diff(t)[0], 0)"),
]
