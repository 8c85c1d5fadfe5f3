"""Planted mistakes in lib/grading/number_sizes.py (see tests/mutation_check.py): each makes a
bound smaller than the numbers sympy makes — a number bomb would then reach sympy — and the
bounds' tests must notice."""

MODULE = "lib/grading/number_sizes.py"
TESTS = ["tests/grading/test_number_sizes.py"]
MUTANTS = [
    ("a sum's numerators without the other terms' denominators",
     "max((s.num for s in sizes), default=0) + den + len(sizes).bit_length(), den)",
     "max((s.num for s in sizes), default=0) + len(sizes).bit_length(), den)"),
    ("an integer power multiplies the bits once too few",
     "return Size(p * base.num + exponent_size.num, p * base.den)",
     "return Size((p - 1) * base.num + exponent_size.num, (p - 1) * base.den)"),
    ("a negative power keeps the base's bits",
     "max(base.den, p * base.num))", "max(base.den, base.num))"),
    ("a product only as large as its largest factor",
     "return Size(sum(s.num for s in others) + max((s.num for s in sums), default=0)",
     "return Size(max((s.num for s in others), default=0) + max((s.num for s in sums), "
     "default=0)"),
    ("a function of an inverse function not squared",
     'if name in ("Abs", "sign", "atan2") or any(_of_an_inverse(a) for a in arguments):',
     'if name in ("Abs", "sign", "atan2"):'),
]
