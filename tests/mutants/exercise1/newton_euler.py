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
        "planar.wrench(ex1.f2, q2), _FORCES)",
        "planar.wrench(ex1.f2, q1), _FORCES)",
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
    (
        "named M with corner I_O + m|c|² (I_O taken for I_c)",
        "I_c = _I_O - _m * (_c_x**2 + _c_y**2)",
        "I_c = _I_O",
    ),
    (
        "named momentum rate without Ṁ V",
        "rate = M * sp.Matrix(TWIST_RATE) + M.diff(t) * V",
        "rate = M * sp.Matrix(TWIST_RATE)",
    ),
    (
        "the total weight put at particle 1 instead of the centre of mass",
        "planar.weight_wrench(_m, (_c_x, _c_y), ex1.g))",
        "planar.weight_wrench(_m, q1, ex1.g))",
    ),
    (
        "the body frame turned the wrong way (Ad of −θ)",
        "Ad = sp.Matrix(planar.adjoint(ex1.theta, _q1))",
        "Ad = sp.Matrix(planar.adjoint(-ex1.theta, _q1))",
    ),
    (
        "the body wrench mapped by Ad⁻¹ (the twists' map) instead of Adᵀ",
        "F_b = (Ad.T * sp.Matrix(wrench()))",
        "F_b = (Ad.inv() * sp.Matrix(wrench()))",
    ),
    (
        "written_with_total_mass with m1 = m + m2",
        "return sp.sympify(expr).subs(ex1.m1, _m - ex1.m2).expand()",
        "return sp.sympify(expr).subs(ex1.m1, _m + ex1.m2).expand()",
    ),
]
