"""Planted mistakes for lib/grading/practice.py: the student's symbols and the problem's
Exercise."""

MODULE = "lib/grading/practice.py"
TESTS = ["tests/grading/test_practice.py", "tests/problems/practice/test_cart_pendulum_lagrange.py",
         "tests/problems/practice/test_cart_pendulum_cartesian.py"]
MUTANTS = [
    ("masses without their assumptions", "out.append(sp.Symbol(name, positive=True))",
     "out.append(sp.Symbol(name, real=True))"),
    ("coordinates as plain symbols", "out.append(dynamicsymbols(name, real=True))",
     "out.append(sp.Symbol(name, real=True))"),
    ("LagrangesMethod's lam1 not accepted", 'for spelling in ("lam1", "lambda1", "lambda")',
     'for spelling in ()'),
    ("the special angles forgotten by the feedback", 'angles=angles)', 'angles=())'),
]
