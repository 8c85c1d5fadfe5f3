"""The points and values of every problem: special angles last, states on the constraints,
the mistakes' values different from the reference's."""

import numpy as np
import pytest

from lib.problems import loader, reference


@pytest.mark.parametrize("problem", [p for p in loader.problems() if p.kind != "equivalence"],
                         ids=lambda p: p.key)
def test_every_problem_has_special_points_and_distinct_mistakes(problem):
    P = reference.points(problem, np.random.default_rng(8), 6)
    angles = reference.angle_keys(problem)
    for i, a in enumerate(angles):
        np.testing.assert_allclose(P[a][6 + 4 * i:10 + 4 * i], reference.SPECIAL)
    values = reference.values(problem, P)
    for mistake in problem.mistakes:
        wrong = reference.mistake_values(problem, mistake, P)
        assert any(not np.allclose(wrong[k], values[k]) for k in wrong), mistake.id


def test_states_lie_on_the_constraint():
    problem = loader.load("cart_pendulum_cartesian")
    P = reference.points(problem, np.random.default_rng(9), 5)
    np.testing.assert_allclose((P["x_p"] - P["x"])**2 + P["y_p"]**2, P["l"]**2, rtol=1e-12)
    np.testing.assert_allclose((P["x_p"] - P["x"]) * (P["x_p_dot"] - P["x_dot"])
                               + P["y_p"] * P["y_p_dot"], 0, atol=1e-12)


def test_branch_values_are_the_allowed_ones():
    problem = loader.load("slider_crank_closure")
    P = reference.points(problem, np.random.default_rng(10), 30)
    assert set(P["sigma"]) == {-1.0, 1.0}
