"""Planted mistakes for lib/book/javascript.py (see tests/mutation_check.py): the browser's
physics must stay lib's, which the in-browser agreement tests must notice."""

MODULE = "lib/book/javascript.py"
TESTS = ["tests/book/test_javascript.py"]
MUTANTS = [
    ("a sign flipped in the sympy τ and pin forces handed to the printer",
     "parts.append(formula_function(name, f.arguments, f.expressions, f.outputs))",
     "parts.append(formula_function(name, f.arguments, [-e for e in f.expressions] "
     "if name == 'newton_euler_solution' else f.expressions, f.outputs))",
     "four_bar_in_the_browser"),
    ("the branch sign lost on the way to the closure",
     "closure(crank, [sigma], p);", "closure(crank, [1], p);",
     "four_bar_in_the_browser"),
    ("the dead point never reported", "deadPoint: Math.abs(sin) < DEAD_POINT_TOLERANCE",
     "deadPoint: false",
     "cannot_close"),
    ("the rates fed to Newton–Euler in the wrong order",
     "[thetaDot, phiDot, psiDot, thetaDdot, phiDdot, psiDdot]",
     "[thetaDot, psiDot, phiDot, thetaDdot, phiDdot, psiDdot]",
     "four_bar_in_the_browser"),
    ("exercise 1's state and forces swapped",
     "groups = (system.PLAIN_ARGUMENTS[:4], system.PLAIN_ARGUMENTS[4:10],\n"
     "              system.PLAIN_ARGUMENTS[10:])",
     "groups = (system.PLAIN_ARGUMENTS[:4], system.PLAIN_ARGUMENTS[10:],\n"
     "              system.PLAIN_ARGUMENTS[4:10])",
     "each_formulation"),
    ("Baumgarte's gains handed to the printer in the wrong order",
     "approach2.CARTESIAN_ARGUMENTS,", "(*approach2.CARTESIAN_ARGUMENTS[:3], "
     "approach2.CARTESIAN_ARGUMENTS[3][::-1]),",
     "cartesian_coordinates"),
    ("Grashof's folded dead point taken at the stretched one",
     "dead_point_cosine(lengths, [-1]);", "dead_point_cosine(lengths, [1]);",
     "grashof_in_the_browser"),
    ("the browser's second θ interval dropped",
     "n === 1 ? [[lo1, hi1]] : [[lo1, hi1], [lo2, hi2]]", "[[lo1, hi1]]",
     "grashof_in_the_browser"),
    ("a range through 0 or π taken for a full revolution",
     "fullRevolution: n === 1 && lo1 === -Math.PI && hi1 === Math.PI",
     "fullRevolution: n === 1",
     "grashof_in_the_browser"),
    ("Grashof's labels exported in another order than the codes'",
     "json.dumps(GRASHOF_LABELS, ensure_ascii=False)",
     "json.dumps(sorted(GRASHOF_LABELS), ensure_ascii=False)",
     "grashof_in_the_browser"),
]
