"""Planted mistakes for lib/exercise1/approach2.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/approach2.py"
TESTS = ["tests/exercise1/test_approach2.py"]
MUTANTS = [
    (
        "L̄ = L − λc: the multiplier term with the opposite sign (λ > 0 would be tension)",
        "system.potential_energy() + ex1.lam * constraint()",
        "system.potential_energy() - ex1.lam * constraint()",
    ),
    (
        "the rod force without its factor 2: λ(q1 − q2)",
        "sp.expand(terms[q][2]).coeff(ex1.lam) * ex1.lam)",
        "sp.expand(terms[q][2]).coeff(ex1.lam) * ex1.lam / 2)",
    ),
    (
        "the worked solution's λ: the force term's sign flipped (q1 − q2 = +h(cos θ, sin θ))",
        "forces = sp.Add(*(sp.factor(v) * k for k, v in along.items()))",
        "forces = -sp.Add(*(sp.factor(v) * k for k, v in along.items()))",
    ),
    (
        "particle 2's equation divided by m1: gravity no longer cancels from λ",
        "sp.Matrix(second.rhs) / ex1.m2",
        "sp.Matrix(second.rhs) / ex1.m1",
    ),
    (
        "θ̈ from the wrong projection: on the rod (cos θ, sin θ) instead of across it",
        "normal = sp.Matrix([-sp.sin(ex1.theta), sp.cos(ex1.theta)])",
        "normal = sp.Matrix([sp.cos(ex1.theta), sp.sin(ex1.theta)])",
    ),
    (
        "c̈ = 0 without the −|q̇1 − q̇2|² term: (q1 − q2)ᵀ(q̈1 − q̈2) = 0",
        "return sp.Eq(with_accelerations, -velocity_terms)",
        "return sp.Eq(with_accelerations, 0)",
    ),
    (
        "the worked solution's final particle-2 equation: the rod force with the wrong sign",
        "zip(vector_equations(), rod_force(), (1, -1), strict=True)",
        "zip(vector_equations(), rod_force(), (1, 1), strict=True)",
    ),
    (
        "λ's equation with |q1 − q2|² = 1 instead of h²",
        "return sp.Eq(forces + coefficient * ex1.h**2 * ex1.lam, constraint_acceleration().rhs)",
        "return sp.Eq(forces + coefficient * ex1.lam, constraint_acceleration().rhs)",
    ),
    (
        "the tension S = +2hλ (compression counted positive)",
        "sp.factor(sp.together(-2 * ex1.h * lam))",
        "sp.factor(sp.together(2 * ex1.h * lam))",
    ),
    (
        "the tension equations with λ = S/(2h)",
        "along.subs(ex1.lam, -ROD_TENSION / (2 * ex1.h))",
        "along.subs(ex1.lam, ROD_TENSION / (2 * ex1.h))",
    ),
    (
        "index reduction stopped at ċ = 0 (no accelerations in the fifth row)",
        "equations.append(constraint().diff(t, 2))",
        "equations.append(constraint().diff(t))",
    ),
]
