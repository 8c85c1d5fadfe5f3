"""lib/exercise1/system.py: what the three formulations share — the energies (against
sympy.physics.mechanics), the coordinate map, the substitution of numbers, and the input
checks every formulation's numeric interface goes through."""

import numpy as np
import pytest
import sympy as sp
import sympy.physics.mechanics as me

from lib.exercise1 import approach1, approach2, newton_euler, system
from lib.symbols import ex1, t
from tests.exercise1 import reference as ref
from tests.exercise1.reference import GOOD, good_inputs_with

RNG = np.random.default_rng(3)


def _plain(expr):
    """An expression of lib's symbols in the reference's (the same names, other objects)."""
    pairs = [(ex1.m1, ref.m1), (ex1.m2, ref.m2), (ex1.h, ref.h), (ex1.g, ref.g)]
    for mine, theirs in ((ex1.x1, ref.x1), (ex1.y1, ref.y1), (ex1.theta, ref.theta),
                         (ex1.x2, ref.x2), (ex1.y2, ref.y2)):
        pairs += [(mine.diff(t), theirs.diff(me.dynamicsymbols._t)), (mine, theirs)]
    return sp.sympify(expr).subs(pairs)


def test_the_energies_are_those_of_two_particles_under_gravity():
    N = me.ReferenceFrame("N")
    b1, b2, _ = ref._particles(ref.x1 * N.x + ref.y1 * N.y, ref.x2 * N.x + ref.y2 * N.y, N)
    T = me.kinetic_energy(N, b1, b2)
    V = me.potential_energy(b1, b2)
    assert sp.simplify(_plain(system.kinetic_energy()) - T) == 0
    assert sp.simplify(_plain(system.potential_energy()) - V) == 0


def test_the_coordinate_map_keeps_the_rod_rigid():
    params, state, _ = ref.random_inputs(RNG, 50)
    c = system.cartesian_state(params, state)
    dx, dy = c["x2"] - c["x1"], c["y2"] - c["y1"]
    np.testing.assert_allclose(np.hypot(dx, dy), params["h"], rtol=1e-13)
    # the relative velocity is perpendicular to the rod, and |it| = h |θ̇|
    dvx, dvy = c["x2_dot"] - c["x1_dot"], c["y2_dot"] - c["y1_dot"]
    np.testing.assert_allclose(dx * dvx + dy * dvy, 0, atol=1e-12)
    np.testing.assert_allclose(np.hypot(dvx, dvy), params["h"] * np.abs(state["theta_dot"]),
                               rtol=1e-12)


def test_substitute_evaluates_an_expression_with_its_rates():
    params, state, forces = GOOD
    expr = system.kinetic_energy() + system.potential_energy()
    c = system.cartesian_state(params, state)
    speed2 = {k: c[f"x{k}_dot"] ** 2 + c[f"y{k}_dot"] ** 2 for k in (1, 2)}
    expected = (params["m1"] * speed2[1] + params["m2"] * speed2[2]) / 2 \
        + params["g"] * (params["m1"] * c["y1"] + params["m2"] * c["y2"])
    assert system.substitute(expr, params, state, forces) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("formulation", [approach1, approach2, newton_euler],
                         ids=lambda m: m.__name__.rpartition(".")[2])
def test_every_formulation_checks_its_inputs_here(formulation):
    with pytest.raises(ValueError, match=r"params\['h'\] must be finite and > 0"):
        formulation.accelerations(*good_inputs_with(0, "h", -1.0))


_with = good_inputs_with


@pytest.mark.parametrize(
    ("inputs", "message"),
    [
        (_with(0, "m1", 0.0), r"params\['m1'\] must be finite and > 0, got 0.0"),
        (_with(0, "m2", -1.0), r"params\['m2'\] must be finite and > 0"),
        (_with(0, "h", float("inf")), r"params\['h'\] must be finite and > 0"),
        (_with(0, "g", float("nan")), r"params\['g'\] must be finite"),
        (_with(1, "theta", float("nan")), r"state\['theta'\] must be finite"),
        (_with(2, "f2", (1.0, float("inf"))), r"forces\['f2'\] must be finite"),
        (_with(2, "f1", 3.0), r"forces\['f1'\] must be an \(x, y\) pair"),
        (_with(1, "theta_dot", "fast"), r"state\['theta_dot'\] must be a number"),
        (_with(0, "m1", np.array([1.0, -2.0])), r"params\['m1'\].*\[-2.0\] at \[\[1\]\]"),
    ],
)
def test_bad_values_name_the_parameter_and_the_allowed_range(inputs, message):
    with pytest.raises(ValueError, match=message):
        system.numeric_inputs(*inputs)


def test_missing_or_misspelt_keys_list_the_expected_ones():
    params, state, forces = (dict(d) for d in GOOD)
    state["thetadot"] = state.pop("theta_dot")
    with pytest.raises(ValueError, match=r"missing \['theta_dot'\]; unexpected \['thetadot'\]"):
        system.numeric_inputs(params, state, forces)
    expected = r"params must be a dict with keys \['m1', 'm2', 'h', 'g'\]"
    with pytest.raises(ValueError, match=expected):
        system.numeric_inputs(None, state, forces)


def test_force_pairs_may_mix_a_scalar_and_an_array():
    params, state, _ = (dict(d) for d in GOOD)
    forces = {"f1": (0.0, np.linspace(-1, 1, 5)), "f2": (np.ones(5), 2.0)}
    batch = approach1.accelerations(params, state, forces)
    assert batch["theta_ddot"].shape == (5,)
    single = approach1.accelerations(params, state, {"f1": (0.0, 1.0), "f2": (1.0, 2.0)})
    assert batch["theta_ddot"][-1] == pytest.approx(single["theta_ddot"], rel=1e-14)
