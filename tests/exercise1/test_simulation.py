"""The numeric demonstration of exercise 1 (d), (e): the three formulations give the same
trajectory; Approach 2 integrated in Cartesian coordinates drifts off the rod, and Baumgarte
stabilization holds it."""

import numpy as np
import pytest

from lib.exercise1 import simulation as sim

PARAMS = {"m1": 1.0, "m2": 0.5, "h": 0.8, "g": 9.81}
STATE = {"x1": 0.0, "y1": 0.0, "theta": 0.3, "x1_dot": 0.5, "y1_dot": 2.0, "theta_dot": 6.0}
FORCES = {"f1": (0.5, 3.0), "f2": (-1.0, 4.0)}


@pytest.fixture(scope="module")
def runs():
    return sim.simulate_all(PARAMS, STATE, FORCES, t_end=5.0, dt=0.01)


def test_three_formulations_agree_over_five_seconds(runs):
    reference = runs["approach1"][1]
    assert reference.shape == (501, 6)
    for name in ("approach2", "newton_euler"):
        assert np.max(np.abs(runs[name][1] - reference)) < 1e-9, name
    # and the motion is not trivial: the rod turns many times, particle 1 travels
    assert abs(reference[-1, 2] - reference[0, 2]) > 10
    assert np.ptp(reference[:, 1]) > 1


def test_energy_changes_exactly_by_the_work_of_the_applied_forces():
    times, ys = sim.simulate("newton_euler", PARAMS, STATE, FORCES, t_end=2.0, dt=0.005)
    energy = sim.energy(PARAMS, ys)
    # power of the constant applied forces, from the particle velocities (written out here)
    h = PARAMS["h"]
    x1d, y1d, th, w = ys[:, 3], ys[:, 4], ys[:, 2], ys[:, 5]
    x2d, y2d = x1d - h * np.sin(th) * w, y1d + h * np.cos(th) * w
    power = (FORCES["f1"][0] * x1d + FORCES["f1"][1] * y1d
             + FORCES["f2"][0] * x2d + FORCES["f2"][1] * y2d)
    dt = np.diff(times)
    work = np.concatenate([[0], np.cumsum((power[1:] + power[:-1]) / 2 * dt)])  # trapezoid
    assert np.max(np.abs(energy - energy[0] - work)) < 1e-3 * np.max(np.abs(work))
    free = sim.simulate("approach1", PARAMS, STATE, {"f1": (0, 0), "f2": (0, 0)},
                        t_end=2.0, dt=0.005)[1]
    e = sim.energy(PARAMS, free)
    assert np.max(np.abs(e - e[0])) < 1e-8 * abs(e[0])


def test_cartesian_integration_drifts_and_baumgarte_holds_the_rod():
    _, plain = sim.simulate_cartesian(PARAMS, STATE, FORCES, t_end=10.0, dt=0.01)
    _, held = sim.simulate_cartesian(PARAMS, STATE, FORCES, t_end=10.0, dt=0.01,
                                     alpha=5.0, beta=5.0)
    drift = np.abs(sim.constraint_violation(PARAMS, plain))
    stabilized = np.abs(sim.constraint_violation(PARAMS, held))
    assert drift[0] < 1e-15 and stabilized[0] < 1e-15
    assert drift.max() > 1e-5                    # visible drift after 10 s
    assert drift[-1] > 10 * drift[len(drift) // 10]  # and it keeps growing
    assert stabilized.max() < drift.max() / 50   # Baumgarte holds it
    # the stabilized trajectory still follows the true motion closely
    _, generalized = sim.simulate("approach1", PARAMS, STATE, FORCES, t_end=10.0, dt=0.01)
    assert np.max(np.abs(held[:, :2] - generalized[:, :2])) < 1e-3


def test_cartesian_initial_state_puts_particle_2_on_the_rod():
    start = sim.cartesian_initial_state(PARAMS, STATE)
    assert np.hypot(start["x2"] - start["x1"], start["y2"] - start["y1"]) == pytest.approx(0.8)
    relative = np.array([start["x2_dot"] - start["x1_dot"], start["y2_dot"] - start["y1_dot"]])
    assert np.linalg.norm(relative) == pytest.approx(0.8 * 6.0)


def test_bad_input_is_refused_before_integrating():
    with pytest.raises(ValueError, match="formulation must be one of"):
        sim.simulate("approach3", PARAMS, STATE, FORCES, t_end=1.0, dt=0.01)
    with pytest.raises(ValueError, match=r"params\['h'\] must be finite and > 0"):
        sim.simulate("approach1", PARAMS | {"h": 0.0}, STATE, FORCES, t_end=1.0, dt=0.01)
    with pytest.raises(ValueError, match="alpha must be finite and >= 0"):
        sim.simulate_cartesian(PARAMS, STATE, FORCES, t_end=1.0, dt=0.01, alpha=-1.0)


def test_constraint_violation_is_the_stretch_in_metres():
    ys = np.zeros((2, 8))
    ys[:, 2] = [0.8, 0.81]  # x2 at the rod length, then 1 cm beyond it
    assert sim.constraint_violation(PARAMS, ys) == pytest.approx([0.0, 0.01], abs=1e-15)
