"""Planted mistakes for lib/exercise1/equivalence.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/equivalence.py"
TESTS = ["tests/exercise1/test_equivalence.py"]
MUTANTS = [
    (
        "θ projection along the rod instead of across it",
        "n = sp.Matrix([-_s, _c])  # across the rod",
        "n = sp.Matrix([_c, _s])  # across the rod",
    ),
    (
        "x sum with particle 2's y equation",
        "E_b[0] + E_b[2], E_a[0], E_B[0] + E_B[2]",
        "E_b[0] + E_b[3], E_a[0], E_B[0] + E_B[2]",
    ),
    (
        "λ defined without the factor 2",
        "(2 * ex1.h**2)",
        "(ex1.h**2)",
    ),
    (
        "third row of Tᵀ with q1 × f of the wrong sign",
        "q1_cross = sp.Matrix([[ex1.y1, -ex1.x1]])",
        "q1_cross = sp.Matrix([[-ex1.y1, ex1.x1]])",
    ),
    (
        "residuals as lhs + rhs",
        "difference = eq.lhs - eq.rhs",
        "difference = eq.lhs + eq.rhs",
    ),
    (
        "every step holds",
        "return bool(r.is_zero_matrix) if isinstance(r, sp.MatrixBase) else r == 0",
        "return True",
    ),
    (
        "the combination shown is not the one computed (x2's row for y2's)",
        "E_B[1] + E_B[3], names,",
        "E_B[1] + E_B[2], names,",
    ),
    (
        "the shown third row of Tᵀ E_c with the wrong sign of q1 ×",
        "E_C[2] + (q1_cross * sp.Matrix(E_C[:2]))[0], names_c,",
        "E_C[2] - (q1_cross * sp.Matrix(E_C[:2]))[0], names_c,",
    ),
]
