"""Expressions made plain and evaluated at points."""

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from lib.problems.numbers import evaluate, plain
from lib.symbols import t

q = dynamicsymbols("q")


def test_derivatives_become_their_own_symbols():
    e = plain(q.diff(t, 2) * q.diff(t) + q)
    assert {s.name for s in e.free_symbols} == {"q", "q_dot", "q_ddot"}


def test_a_third_derivative_is_refused():
    with pytest.raises(ValueError, match="second"):
        plain(q.diff(t, 3))


def test_values_at_points_by_name_whatever_the_assumptions():
    m = sp.Symbol("m", positive=True)
    values = evaluate([m * plain(q), sp.Integer(3)], {"m": np.array([2.0, 3.0]),
                                                      "q": np.array([1.0, 2.0])})
    np.testing.assert_array_equal(values, [[2.0, 6.0], [3.0, 3.0]])
    with pytest.raises(KeyError, match="no value of m"):
        evaluate([m], {"q": np.array([1.0])})
