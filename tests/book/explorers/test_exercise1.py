"""lib/book/explorers/exercise1.py and exercise1.js: exercise 1's explorer, rendered from its
own module in headless Chromium, against lib.exercise1.simulation."""

import numpy as np
import pytest
import traitlets

from lib.book.explorers import exercise1 as explorer
from lib.exercise1 import simulation as sim
from tests.book.explorers.test_fourbar import Mounted as FourbarMounted

DEFAULTS = {c.name: c.default for group in explorer.CONTROLS.values() for c in group}


class Mounted(FourbarMounted):
    module = explorer
    selector = ".pmb-exercise1"

    @staticmethod
    def initial(state):
        return {**DEFAULTS, **state}


@pytest.fixture()
def mounted(browser):
    view = Mounted(browser)
    yield view
    view.close()


def _lib_runs(shown):
    """lib.exercise1.simulation's runs at what the explorer shows."""
    params = dict(zip(("m1", "m2", "h", "g"), shown["params"], strict=True))
    start = dict(zip(("x1", "y1", "theta", "x1_dot", "y1_dot", "theta_dot"), shown["state"],
                     strict=True))
    f = shown["forces"]
    forces = {"f1": (f[0], f[1]), "f2": (f[2], f[3])}
    dt = shown["dt"]
    t_end = shown["steps"] * dt
    runs = sim.simulate_all(params, start, forces, t_end=t_end, dt=dt)
    plain = sim.simulate_cartesian(params, start, forces, t_end=t_end, dt=dt)[1]
    alpha, beta = shown["gains"]
    held = sim.simulate_cartesian(params, start, forces, t_end=t_end, dt=dt, alpha=alpha,
                                  beta=beta)[1]
    return (runs, sim.constraint_violation(params, plain),
            sim.constraint_violation(params, held))


def check_against_lib(view, controls=None):
    """What the explorer shows against lib.exercise1.simulation; with ``controls`` (name →
    value), also that it shows the motion those controls set."""
    shown = view.shown()
    if controls:
        named = dict(zip(("m1", "m2", "h", "g"), shown["params"], strict=True))
        named.update(zip(("theta", "x1_dot", "y1_dot", "theta_dot"),
                         [shown["state"][k] for k in (2, 3, 4, 5)], strict=True))
        named.update(zip(("f1x", "f1y", "f2x", "f2y"), shown["forces"], strict=True))
        named.update(alpha=shown["gains"][0], beta=shown["gains"][1], dt=shown["dt"],
                     t_end=shown["steps"] * shown["dt"])
        for name, value in controls.items():
            assert named[name] == pytest.approx(value, abs=1e-12), name
    runs, plain, held = _lib_runs(shown)
    h = shown["params"][2]
    for name, (_, ys) in runs.items():
        got = np.array(shown["runs"][name])
        assert got.shape == ys.shape, name
        assert np.max(np.abs(got - ys) / np.maximum(np.abs(ys), 1.0)) <= 1e-9, name
    # the stretch itself is a rounding-size number: compared absolutely, at the rod's scale
    assert np.max(np.abs(np.array(shown["plain"]) - plain)) <= 1e-12 * h
    assert np.max(np.abs(np.array(shown["held"]) - held)) <= 1e-12 * h
    return shown


def test_the_three_paths_and_the_drift_are_lib_s_and_follow_the_controls(mounted):
    first = check_against_lib(mounted, DEFAULTS)
    assert first["difference"] < 1e-12
    assert max(abs(v) for v in first["held"]) < max(abs(v) for v in first["plain"])
    before = mounted.js("document.querySelector('polyline[data-name=approach1-1]')"
                        ".getAttribute('points')")
    for name, value in (("f1x", -3.0), ("theta_dot", 2.0), ("h", 1.5), ("dt", 0.02),
                        ("alpha", 0.0), ("beta", 10.0)):
        mounted.drag(name, value)
        assert mounted.js("window.pmbState")[name] == value
        check_against_lib(mounted, {name: value})
    after = mounted.js("document.querySelector('polyline[data-name=approach1-1]')"
                       ".getAttribute('points')")
    assert after != before
    assert "Largest difference between the three formulations" in mounted.text("summary")


def test_the_integrator_is_lib_s_rk4(mounted):
    """One RK4 step of y' = (y1, −y0) from (1, 0): the classical method's own numbers."""
    got = mounted.js("document.querySelector('.pmb-mounted').pmbExplorer.physics.rk4("
                     "y => [y[1], -y[0]], [1, 0], 0.1, 1)")
    from lib.simulate import rk4

    _, expected = rk4(lambda t, y: np.array([y[1], -y[0]]), [1.0, 0.0], t_end=0.1, dt=0.1)
    assert np.allclose(got, expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize("width", [390, 688])
def test_nothing_needs_sideways_scrolling(browser, width, artifacts):
    view = Mounted(browser, width=width)
    try:
        assert view.js("document.scrollingElement.scrollWidth") <= width
        view.page.screenshot(path=artifacts / f"exercise1-explorer-{width}.png", full_page=True)
    finally:
        view.close()


def test_python_refuses_values_the_sliders_do_not_offer():
    widget = explorer.Exercise1Explorer(f1x=2.0)
    assert widget.f1x == 2.0
    with pytest.raises(traitlets.TraitError, match=r"dt must be a number in \[0.002, 0.05\] s"):
        widget.dt = 1.0
    with pytest.raises(traitlets.TraitError, match="m1 must be a number in"):
        widget.m1 = -1.0
