"""lib.symbols: one object per symbol, the homework's names, usable by sympy.physics.mechanics."""

import pytest
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib.symbols import ex1, fourbar, plain_name, t, to_plain


def test_time_is_the_one_mechanics_differentiates_by():
    assert t is dynamicsymbols._t
    assert ex1.theta.diff(t) == dynamicsymbols("theta", 1, real=True)


@pytest.mark.parametrize(
    ("namespace", "names"),
    [
        (ex1, "m1 m2 h g f1x f1y f2x f2y x1 y1 theta x2 y2 lam alpha beta"),
        (fourbar, "a h b g m1 m2 m3 I1 I2 I3 G theta phi psi tau "
                  "F_Ox F_Oy F_Ax F_Ay F_Bx F_By F_Cx F_Cy"),
    ],
)
def test_every_symbol_has_a_meaning_and_a_unit(namespace, names):
    assert [e.name for e in namespace.table] == names.split()
    for entry in namespace.table:
        assert getattr(namespace, entry.name) is entry.symbol
        assert entry.meaning and entry.unit


def test_assumptions_are_the_physical_ones():
    assert ex1.m1.is_positive and ex1.h.is_positive and fourbar.g.is_positive
    assert fourbar.I1.is_nonnegative and fourbar.I1.is_positive is None
    assert ex1.g.is_real and ex1.g.is_positive is None  # a signed value is allowed in numbers
    assert sp.sqrt(ex1.h**2) == ex1.h
    assert ex1.x1.is_real


def test_exercise1_coordinate_map_and_vectors():
    q2 = ex1.q2_of(ex1.q1, ex1.theta)
    assert sp.simplify((q2 - ex1.q1).norm() - ex1.h) == 0
    assert ex1.f1 == sp.Matrix([ex1.f1x, ex1.f1y])


def test_namespaces_are_read_only():
    with pytest.raises(AttributeError, match="read-only"):
        ex1.h = sp.Symbol("h")


def test_to_plain_makes_derivatives_independent_symbols():
    expr = ex1.x1.diff(t, 2) * sp.cos(ex1.theta) + ex1.theta.diff(t) ** 2 + ex1.lam
    plain = to_plain(expr, [ex1.x1, ex1.theta, ex1.lam])
    names = {s.name for s in plain.free_symbols}
    assert names == {"x1_ddot", "theta", "theta_dot", "lam"}
    assert not plain.atoms(sp.Derivative) and not plain.atoms(sp.core.function.AppliedUndef)
    assert plain_name(ex1.y1, 2) == "y1_ddot"
