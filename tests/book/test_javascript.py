"""lib/book/javascript.py: the JavaScript the static book computes with, evaluated in headless
Chromium (no network, no kernel), agrees with lib — the four-bar's τ, angles, rates and pin
forces with lib.fourbar.inverse_dynamics at random linkages and states on both branches,
Grashof's labels and the crank's assembly ranges with lib.fourbar.grashof (the ranges to 1e-12),
and exercise 1's accelerations with each formulation's own numeric interface — to 1e-9."""

import json
import math

import numpy as np
import pytest

from lib import fourbar
from lib.book import javascript
from lib.exercise1 import approach1, approach2, newton_euler, system
from lib.fourbar import rotatability
from tests.fourbar.reference import grashof_linkages

RTOL = 1e-9
RNG = np.random.default_rng(20261217)


def _relative(got, expected):
    got, expected = np.asarray(got, float), np.asarray(expected, float)
    return float(np.max(np.abs(got - expected) / np.maximum(np.abs(expected), 1.0)))


@pytest.fixture(scope="module")
def page(browser):
    """A blank page with the generated modules loaded as ES modules (from strings: nothing is
    fetched), exposed as window.fourbar and window.exercise1."""
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: m.type in ("error", "warning") and errors.append(m.text))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.route("**/*", lambda route: route.abort())  # nothing leaves the page
    page.set_content("<!doctype html><title>generated code</title>")
    for name, source in (("fourbar", javascript.fourbar_module()),
                         ("exercise1", javascript.exercise1_module())):
        page.evaluate(javascript.LOADER, [name, source])
    yield page
    assert errors == [], errors
    page.close()


def _linkages(n):
    """n random linkages that assemble somewhere, with a crank angle where they do, away from
    the dead points, on a random branch, and a random crank rate and acceleration."""
    cases = []
    while len(cases) < n:
        a, h, b, g = RNG.uniform(0.5, 3.0, 4)
        masses = RNG.uniform(0.2, 3.0, 3)
        inertias = masses * np.array([a, h, b]) ** 2 / 12 * RNG.uniform(0, 2, 3)
        try:
            lb = fourbar.FourBar(a, h, b, g, *masses, *inertias, G=RNG.uniform(0, 15))
        except ValueError:
            continue
        theta = RNG.uniform(-math.pi, math.pi)
        branch = str(RNG.choice(fourbar.BRANCHES))
        try:
            expected = fourbar.inverse_dynamics(lb, theta, RNG.uniform(-4, 4),
                                                RNG.uniform(-10, 10), branch)
        except ValueError:  # does not close there, or a dead point: tried below separately
            continue
        cases.append((lb, theta, branch, expected))
    return cases


def test_the_four_bar_in_the_browser_is_lib_to_1e9_at_200_linkages_on_both_branches(page):
    cases = []
    for lb, theta, branch, _ in _linkages(200):
        theta_dot, theta_ddot = RNG.uniform(-4, 4), RNG.uniform(-10, 10)
        cases.append((lb, theta, theta_dot, theta_ddot, branch))
    assert {c[4] for c in cases} == set(fourbar.BRANCHES)
    inputs = [[list(lb.values), theta, w, wd, 1 if branch == "open" else -1]
              for lb, theta, w, wd, branch in cases]
    got = page.evaluate("cases => cases.map(c => fourbar.inverseDynamics(...c))", inputs)
    names = page.evaluate("fourbar.OUTPUTS")
    worst = 0.0
    for (lb, theta, w, wd, branch), row in zip(cases, got, strict=True):
        expected = fourbar.inverse_dynamics(lb, theta, w, wd, branch)
        flat = {k: v for k, v in expected.items() if not k.startswith("F_")}
        for pin in "OABC":
            flat[f"F_{pin}x"], flat[f"F_{pin}y"] = expected[f"F_{pin}"]
        assert row is not None, (lb, theta, branch)
        worst = max(worst, _relative(row, [flat[k] for k in names]))
    assert worst <= RTOL, worst


def test_where_the_linkage_cannot_close_or_has_a_dead_point_the_browser_says_so(page):
    lb = fourbar.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    short = fourbar.FourBar(2.0, 1.0, 1.0, 3.0, 1.0, 1.0, 1.0)  # cannot reach at θ = π
    with pytest.raises(ValueError, match="cannot close"):
        fourbar.closure(short, math.pi)
    state = page.evaluate("p => fourbar.crankState(p, Math.PI, 1)", list(short.values))
    assert state["closes"] is False and state["d"] > state["hi"]
    assert page.evaluate("p => fourbar.inverseDynamics(p, Math.PI, 1, 0, 1)",
                         list(short.values)) is None
    # a dead point: a linkage whose coupler and rocker are in line at θ = 0 (|AC| = h + b)
    at_dead_point = fourbar.FourBar(1.0, 1.2, 0.8, 3.0, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="dead point"):
        fourbar.inverse_dynamics(at_dead_point, 0.0, 1.0, 0.0)
    assert page.evaluate("p => fourbar.crankState(p, 0, 1).deadPoint", list(at_dead_point.values))
    assert page.evaluate("p => fourbar.crankState(p, 0.5, 1).deadPoint", list(lb.values)) is False


def test_grashof_in_the_browser_is_lib_at_600_linkages_of_every_kind(page):
    """The label, the full revolution, Grashof or not and the shortest link equal lib's; the θ
    ranges to 1e-12 — at linkages of every class, with exact and near change points and ranges
    that touch 0 or π (tests/fourbar/reference.py grashof_linkages)."""
    assert page.evaluate("[fourbar.GRASHOF_LABELS, fourbar.LINKS]") == [
        list(rotatability.GRASHOF_LABELS), list(rotatability.LINKS)]
    linkages = grashof_linkages(600, np.random.default_rng(20261219))
    got = page.evaluate("cases => cases.map(p => fourbar.grashof(p))",
                        [list(lb.values) for lb in linkages])
    worst, labels = 0.0, set()
    for lb, row in zip(linkages, got, strict=True):
        expected = fourbar.grashof(lb)
        assert (row["label"], row["fullRevolution"], row["grashof"], row["shortest"]) == (
            expected.label, expected.full_revolution, expected.grashof, expected.shortest), (
            lb.values[:4], row, expected)
        assert len(row["ranges"]) == len(expected.theta_range), (lb.values[:4], row, expected)
        worst = max(worst, float(np.max(np.abs(np.subtract(row["ranges"],
                                                           expected.theta_range)))))
        labels.add(expected.label)
    assert worst <= 1e-12, worst
    assert labels == set(rotatability.GRASHOF_LABELS)


@pytest.mark.parametrize("formulation", [approach1, approach2, newton_euler],
                         ids=lambda m: m.__name__.rpartition(".")[2])
def test_exercise_1_in_the_browser_is_each_formulation_to_1e9(page, formulation):
    name = formulation.__name__.rpartition(".")[2]
    n = 200
    params = {"m1": 10 ** RNG.uniform(-1, 1, n), "m2": 10 ** RNG.uniform(-1, 1, n),
              "h": RNG.uniform(0.1, 3, n), "g": RNG.uniform(0, 15, n)}
    state = {k: RNG.uniform(-3, 3, n) for k in system.STATE_KEYS}
    forces = {"f1": RNG.normal(0, 5, (2, n)), "f2": RNG.normal(0, 5, (2, n))}
    expected = formulation.accelerations(params, state, forces)
    inputs = [[[params[k][i] for k in system.PARAM_KEYS],
               [state[k][i] for k in system.STATE_KEYS],
               [*forces["f1"][:, i], *forces["f2"][:, i]]] for i in range(n)]
    got = np.array(page.evaluate(f"cases => cases.map(c => exercise1.{name}(...c))", inputs))
    for k, key in enumerate(("x1_ddot", "y1_ddot", "theta_ddot")):
        assert _relative(got[:, k], expected[key]) <= RTOL, key


def test_approach_2_in_cartesian_coordinates_with_baumgarte_in_the_browser_is_lib_to_1e9(page):
    n = 200
    params = {"m1": 10 ** RNG.uniform(-1, 1, n), "m2": 10 ** RNG.uniform(-1, 1, n),
              "h": RNG.uniform(0.1, 3, n), "g": RNG.uniform(0, 15, n)}
    # states off the constraint too: the stabilization acts on c and ċ
    state = {k: RNG.uniform(-3, 3, n) for k in system.CARTESIAN_STATE_KEYS}
    forces = {"f1": RNG.normal(0, 5, (2, n)), "f2": RNG.normal(0, 5, (2, n))}
    gains = RNG.uniform(0, 20, (n, 2))
    keys = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam")
    inputs, expected = [], []
    for i in range(n):
        p = {k: v[i] for k, v in params.items()}
        q = {k: v[i] for k, v in state.items()}
        f = {"f1": forces["f1"][:, i], "f2": forces["f2"][:, i]}
        result = approach2.cartesian_accelerations(p, q, f, *gains[i])
        expected.append([result[k] for k in keys])
        inputs.append([[p[k] for k in system.PARAM_KEYS],
                       [q[k] for k in system.CARTESIAN_STATE_KEYS],
                       [*f["f1"], *f["f2"]], list(gains[i])])
    got = np.array(page.evaluate("cases => cases.map(c => exercise1.approach2_cartesian(...c))",
                                 inputs))
    expected = np.array(expected)
    for k, key in enumerate(keys):
        assert _relative(got[:, k], expected[:, k]) <= RTOL, key


def test_the_coordinate_map_and_the_rod_stretch_in_the_browser_are_lib(page):
    from lib.exercise1 import simulation

    n = 200
    params = {"m1": 1.0, "m2": 0.5, "h": RNG.uniform(0.1, 3, n), "g": 9.81}
    state = {k: RNG.uniform(-3, 3, n) for k in system.STATE_KEYS}
    expected = system.cartesian_state(params, state)
    inputs = [[[params["m1"], params["m2"], params["h"][i], params["g"]],
               [state[k][i] for k in system.STATE_KEYS]] for i in range(n)]
    got = np.array(page.evaluate("cases => cases.map(c => exercise1.cartesian_state(...c))",
                                 inputs))
    for k, key in enumerate(system.CARTESIAN_STATE_KEYS):
        assert _relative(got[:, k], expected[key]) <= RTOL, key
    # off the constraint: a stretched rod
    moved = got + RNG.normal(0, 0.1, got.shape)
    stretch = page.evaluate("cases => cases.map(c => exercise1.rod_stretch(...c)[0])",
                            [[inputs[i][0], list(moved[i])] for i in range(n)])
    for i in range(n):
        lib_value = simulation.constraint_violation({"h": params["h"][i]}, moved[i:i + 1])[0]
        assert abs(stretch[i] - lib_value) <= 1e-12 * max(1.0, params["h"][i]), i


def test_the_modules_are_self_contained_text():
    for source in (javascript.fourbar_module(), javascript.exercise1_module()):
        assert "import " not in source and "fetch(" not in source
        json.dumps(source)  # embeddable in a page or a widget's state as it is


def test_the_stored_text_is_what_building_gives_and_any_change_in_lib_builds_again(
        tmp_path, monkeypatch):
    (tmp_path / "pyproject.toml").write_text("")
    (tmp_path / "lib").mkdir()
    source = tmp_path / "lib" / "physics.py"
    source.write_text("A = 1\n")
    monkeypatch.setattr(javascript, "_CHECKOUT", tmp_path)
    builds = []

    def build():
        builds.append(source.read_text())
        return f"// from {source.read_text()!r}"

    first = javascript._stored("m", build)
    assert javascript._stored("m", build) == first and len(builds) == 1  # kept
    source.write_text("A = 2\n")
    assert javascript._stored("m", build) == "// from 'A = 2\\n'" and len(builds) == 2
    # and the real modules: what is stored is what a fresh derivation prints
    assert javascript.fourbar_module() == javascript._fourbar_source()
