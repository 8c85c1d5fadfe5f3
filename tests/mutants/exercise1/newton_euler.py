"""Planted mistakes for lib/exercise1/newton_euler.py (see tests/mutation_check.py)."""

MODULE = "lib/exercise1/newton_euler.py"
TESTS = ["tests/exercise1/test_newton_euler.py"]
MUTANTS = [
    (
        "twist with v = q̇1 + θ̇ J q1",
        "planar.twist_from_point_velocity(_q1, _q1_dot, _theta_dot)",
        "planar.twist_from_point_velocity(-_q1, _q1_dot, _theta_dot)",
    ),
    (
        "Ṁ V dropped from d/dt(M V)",
        "rate = M * sp.Matrix(TWIST_RATE) + sp.Matrix(spatial_inertia_rate(cartesian)) * V",
        "rate = M * sp.Matrix(TWIST_RATE)",
    ),
    (
        "the worked solution's Ṁ V = −ad_V (M V) instead of −ad_Vᵀ (M V)",
        "rate = M * sp.Matrix(TWIST_RATE) + sp.Matrix(spatial_inertia_rate(cartesian)) * V",
        "rate = M * sp.Matrix(TWIST_RATE) - sp.Matrix(planar.ad(V)) * M * V",
    ),
    (
        "gravity wrench with the wrong sign (gravity along +y)",
        "return _matrix(planar.weight_wrench(ex1.m1, q1, ex1.g)",
        "return -_matrix(planar.weight_wrench(ex1.m1, q1, ex1.g)",
    ),
    (
        "moment of f2 taken with particle 1's arm",
        "planar.wrench(ex1.f2, q2)",
        "planar.wrench(ex1.f2, q1)",
    ),
    (
        "back-substitution q̈1 = v̇ + θ̈ J q1 − θ̇ J q̇1",
        "return v_dot + theta_ddot * _J * q1 + theta_dot * _J * q1_dot",
        "return v_dot + theta_ddot * _J * q1 - theta_dot * _J * q1_dot",
    ),
    (
        "V̇ without the term −θ̇ J q̇1",
        "v_dot = _q1_ddot - _theta_ddot * _J * _q1 - _theta_dot * _J * _q1_dot",
        "v_dot = _q1_ddot - _theta_ddot * _J * _q1",
    ),
    (
        "particle 2 given mass m1 in the spatial inertia",
        "planar.point_mass_inertia(ex1.m2, q2)",
        "planar.point_mass_inertia(ex1.m1, q2)",
    ),
    (
        "centre-of-mass form with corner m cᵀc (the centroidal inertia lost)",
        "corner = ex1.m1 * q1.dot(q1) + ex1.m2 * q2.dot(q2)",
        "corner = m * centre_of_mass().dot(centre_of_mass())",
    ),
    (
        "Ṁ's corner without its factor 2",
        "corner = 2 * ex1.m1 * q1.dot(q1.diff(t)) + 2 * ex1.m2 * q2.dot(q2.diff(t))",
        "corner = ex1.m1 * q1.dot(q1.diff(t)) + ex1.m2 * q2.dot(q2.diff(t))",
    ),
]
