"""lib/book/explorers/fourbar.py and fourbar.js: the four-bar explorer, rendered from its own
module in headless Chromium (the widget manager's part is tested on the built book, in
tests/test_book.py, and live in JupyterLab, in tests/test_lab.py)."""

import math

import numpy as np
import pytest
import traitlets

from lib import fourbar
from lib.book.explorers import controls
from lib.book.explorers import fourbar as explorer
from tests.book.test_javascript import RTOL, _linkages, _relative

DEFAULTS = {c.name: c.default for group in explorer.CONTROLS.values() for c in group}


def _state(**changes):
    return {**DEFAULTS, "branch": "open", "theta": 0.0, "forces": [], **changes}


class View:
    """An explorer on a page: ``selector`` is its root (``.pmb-fourbar``, ``.pmb-exercise1``);
    its element's ``pmbExplorer`` is what it exposes to tests."""

    def __init__(self, page, selector=".pmb-fourbar"):
        self.page, self.selector = page, selector
        self.exposed = f"document.querySelector('{selector}').parentElement.pmbExplorer"

    def js(self, expression, arg=None):
        return self.page.evaluate(expression, arg)

    def shown(self):
        return self.js(f"{self.exposed}.shown()")

    def text(self, what):
        return self.js(f"{self.exposed}.{what}()")

    def drag(self, name, value):
        """What dragging a slider does: its value changes and an input event fires."""
        self.js("""([selector, name, value]) => { const input = document.querySelector(
            `${selector} input[name=${name}]`); input.value = value;
            input.dispatchEvent(new Event("input")); }""", [self.selector, name, value])

    def coupler(self):
        return self.js(f"""() => ['x1', 'y1', 'x2', 'y2'].map(k => Number(
            document.querySelector('{self.selector} .pmb-coupler').getAttribute(k)))""")


class Mounted(View):
    """The explorer alone in a fresh page of the given width, from its own module (MOUNT);
    console errors and warnings kept, and none allowed at close()."""

    module = explorer
    selector = ".pmb-fourbar"

    def __init__(self, browser, width=688, **state):
        page = browser.new_page(viewport={"width": width, "height": 900})
        super().__init__(page, self.selector)
        self.errors = []
        page.on("console", lambda m: m.type in ("error", "warning")
                and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(str(e)))
        page.route("**/*", lambda route: route.abort())  # nothing leaves the page
        page.set_content(f"<!doctype html><html><body style='margin:0 auto;"
                         f"max-width:{width}px'></body></html>")
        page.evaluate(controls.MOUNT, [self.module.esm(), controls.script("explorers.css"),
                                       self.initial(state)])

    @staticmethod
    def initial(state):
        return _state(**state)

    def close(self):
        self.page.close()
        assert self.errors == [], self.errors


def lib_tau(shown):
    """lib.fourbar.inverse_dynamics at what the explorer shows: its linkage, ω, branch, θs."""
    p = shown["params"]
    lb = fourbar.FourBar(*p)
    branch = "open" if shown["sigma"] > 0 else "crossed"
    return fourbar.inverse_dynamics(lb, np.array(shown["thetas"]), shown["omega"], 0.0, branch)


def check_physics_at_random_linkages(view, n=200):
    """The explorer's own generated functions against lib at n random linkages and states on
    both branches: τ and the pin forces to 1e-9."""
    rng = np.random.default_rng(13)
    cases = [(lb, theta, rng.uniform(-4, 4), rng.uniform(-10, 10), branch)
             for lb, theta, branch, _ in _linkages(n)]
    assert {c[4] for c in cases} == set(fourbar.BRANCHES)
    got = view.js(f"""cases => cases.map(([p, theta, omega, alpha, sigma]) =>
        {view.exposed}.physics.inverseDynamics(p, theta, omega, alpha, sigma))""",
                  [[list(lb.values), theta, w, wd, 1 if branch == "open" else -1]
                   for lb, theta, w, wd, branch in cases])
    for (lb, theta, w, wd, branch), row in zip(cases, got, strict=True):
        expected = fourbar.inverse_dynamics(lb, theta, w, wd, branch)
        assert _relative(row[0], expected["tau"]) <= RTOL
        assert _relative(row[7:15], np.ravel([expected[f"F_{pin}"] for pin in "OABC"])) <= RTOL


@pytest.fixture()
def mounted(browser):
    view = Mounted(browser)
    yield view
    view.close()


def test_the_explorer_s_own_physics_is_lib_to_1e9_at_200_linkages_on_both_branches(mounted):
    check_physics_at_random_linkages(mounted)


def test_the_torque_on_the_screen_is_lib_s_and_follows_the_sliders(mounted):
    first = mounted.shown()
    assert first["label"] == "crank-rocker"
    assert _relative(first["tau"], lib_tau(first)["tau"]) <= RTOL
    before = mounted.coupler()
    for name, value in (("h", 3.4), ("m2", 4.0), ("I2", 1.2), ("omega", 9.0), ("G", 3.0)):
        mounted.drag(name, value)
        shown = mounted.shown()
        assert shown["params"][list(explorer.fourbar.FourBar.__dataclass_fields__).index(name)]\
            == value if name != "omega" else shown["omega"] == value
        assert _relative(shown["tau"], lib_tau(shown)["tau"]) <= RTOL, name
    assert mounted.coupler() != before  # the drawing moved with h
    mounted.js("document.querySelector('.pmb-fourbar select[name=branch]').value = 'crossed';"
               "document.querySelector('.pmb-fourbar select[name=branch]')"
               ".dispatchEvent(new Event('change'))")
    shown = mounted.shown()
    assert shown["sigma"] == -1
    assert _relative(shown["tau"], lib_tau(shown)["tau"]) <= RTOL


def test_the_pin_forces_are_lib_s_and_the_axis_refits_when_they_are_hidden(mounted):
    def y_range():
        return mounted.js("() => [...document.querySelectorAll('.pmb-plot .pmb-grid text')]"
                          ".map(t => t.textContent)")

    only_tau = y_range()
    for pin in "OABC":
        mounted.js(f"document.querySelector('input[name=F_{pin}]').click()")
    shown = mounted.shown()
    expected = lib_tau(shown)
    for pin in "OABC":
        magnitude = np.hypot(*expected[f"F_{pin}"])
        assert _relative(shown["magnitudes"][pin], magnitude) <= RTOL, pin
    assert mounted.js("window.pmbState.forces") == list("OABC")
    assert y_range() != only_tau
    for pin in "OABC":
        mounted.js(f"document.querySelector('input[name=F_{pin}]').click()")
    assert y_range() == only_tau  # back to τ's own range: the axis shrinks again


def test_the_grashof_label_is_lib_s(mounted):
    for values in ({"a": 1.0, "h": 3.0, "b": 2.5, "g": 3.0}, {"a": 3.0, "h": 3.0, "b": 2.5,
                                                              "g": 1.0}):
        for name, value in values.items():
            mounted.drag(name, value)
        lb = fourbar.FourBar(**{k: v for k, v in mounted.js("window.pmbState").items()
                                if k in fourbar.FourBar.__dataclass_fields__})
        assert mounted.text("label").startswith(fourbar.grashof(lb).label + ";")


def test_a_linkage_that_cannot_close_shows_the_message_and_no_figure(mounted):
    # the crank longer than the others allow: it assembles only for part of a revolution
    for name, value in (("a", 2.0), ("h", 2.0), ("b", 2.0), ("g", 3.5)):
        mounted.drag(name, value)
    message = mounted.text("message")
    lb = fourbar.FourBar(2.0, 2.0, 2.0, 3.5, *(DEFAULTS[k] for k in ("m1", "m2", "m3")))
    lo, hi = fourbar.grashof(lb).theta_range[0]
    assert "cannot turn a full crank revolution" in message
    assert f"[{lo:.4g}" in message and f"{hi:.4g}]" in message, message
    assert mounted.shown() is None
    assert mounted.js("document.querySelector('.pmb-figures').hidden")
    assert mounted.js("document.querySelector('.pmb-figures').offsetHeight") == 0
    # not at any angle: one link longer than the other three together
    mounted.drag("g", 9.0)
    assert "cannot be assembled at any crank angle" in mounted.text("message")
    # and back: the figure returns, the message goes
    for name, value in (("a", 1.0), ("h", 3.0), ("b", 2.5), ("g", 3.0)):
        mounted.drag(name, value)
    assert mounted.text("message") == "" and mounted.shown()["label"] == "crank-rocker"


def test_a_position_where_the_crank_cannot_drive_shows_the_message(mounted):
    # a change-point linkage (s + l = p + q) folds flat at θ = π: coupler and rocker line up
    for name, value in (("a", 1.0), ("h", 2.0), ("b", 3.0), ("g", 2.0)):
        mounted.drag(name, value)
    assert "line up" in mounted.text("message"), mounted.text("message")
    assert mounted.shown() is None


def test_the_crank_angle_slider_and_the_keyboard_move_the_linkage(mounted):
    before = mounted.coupler()
    mounted.page.focus(".pmb-fourbar input[name=theta]")
    for _ in range(200):
        mounted.page.keyboard.press("ArrowRight")
    assert mounted.js("window.pmbState.theta") == pytest.approx(0.2)
    assert mounted.coupler() != before
    frame = mounted.shown()["frame"]
    lb = fourbar.FourBar(*mounted.shown()["params"])
    expected = fourbar.inverse_dynamics(lb, frame["theta"], mounted.shown()["omega"], 0.0)
    assert _relative(frame["tau"], expected["tau"]) <= RTOL
    # the marker sits on the τ curve at t = θ/ω: between the curve's points on either side
    marker = mounted.js("() => { const m = document.querySelector('.pmb-marker'); "
                        "return [Number(m.getAttribute('cx')), Number(m.getAttribute('cy'))]; }")
    curve = np.array([[float(v) for v in point.split(",")] for point in mounted.js(
        "document.querySelector('polyline[data-name=tau]').getAttribute('points')").split()])
    k = int(np.searchsorted(mounted.shown()["thetas"], frame["theta"]))
    (x0, y0), (x1, y1) = curve[k - 1], curve[k]
    assert x0 <= marker[0] <= x1 and min(y0, y1) - 1e-6 <= marker[1] <= max(y0, y1) + 1e-6
    labels = mounted.js("() => [...document.querySelectorAll('.pmb-fourbar input')].map(i => "
                        "i.labels.length)")
    assert all(n == 1 for n in labels), labels  # every control has its label


@pytest.mark.parametrize("branch", fourbar.BRANCHES)
def test_the_drawing_is_the_linkage_lib_computes(mounted, branch):
    from lib.book.fourbar_plots import linkage_points

    mounted.js(f"document.querySelector('.pmb-fourbar select[name=branch]').value = '{branch}';"
               "document.querySelector('.pmb-fourbar select[name=branch]')"
               ".dispatchEvent(new Event('change'))")
    for name, value in (("theta", 1.234), ("b", 2.2)):
        mounted.drag(name, value)
    shown = mounted.shown()
    lb = fourbar.FourBar(*shown["params"])
    expected = linkage_points(lb, shown["frame"]["theta"], branch)
    drawn = mounted.js("""() => Object.fromEntries(['crank', 'coupler', 'rocker'].map(n => {
        const l = document.querySelector(`.pmb-${n}`);
        return [n, ['x1', 'y1', 'x2', 'y2'].map(k => Number(l.getAttribute(k)))]; }))""")
    flip = np.array([1, -1, 1, -1])  # the drawing's y axis points down the screen
    for name, (u, v) in {"crank": "OA", "coupler": "AB", "rocker": "CB"}.items():
        wanted = np.concatenate([expected[u], expected[v]])
        assert np.allclose(np.array(drawn[name]) * flip, wanted, rtol=0, atol=1e-12), name
    centres = mounted.js("() => [...document.querySelectorAll('.pmb-com')].map(c => "
                         "[Number(c.getAttribute('cx')), -Number(c.getAttribute('cy'))])")
    midpoints = [(expected["O"] + expected["A"]) / 2, (expected["A"] + expected["B"]) / 2,
                 (expected["C"] + expected["B"]) / 2]
    assert np.allclose(centres, midpoints, rtol=0, atol=1e-12)


def test_play_turns_the_crank_at_display_rate_and_pause_stops_it(mounted):
    mounted.js("document.querySelector('.pmb-play').click()")
    mounted.page.wait_for_timeout(600)
    moving = mounted.js("window.pmbState.theta")
    assert moving > 0.5  # ω = 6.28 rad/s for 0.6 s
    mounted.js("document.querySelector('.pmb-play').click()")
    stopped = mounted.js("window.pmbState.theta")
    mounted.page.wait_for_timeout(200)
    assert mounted.js("window.pmbState.theta") == stopped


@pytest.mark.parametrize("width", [390, 688])
def test_nothing_needs_sideways_scrolling(browser, width, artifacts):
    view = Mounted(browser, width=width)
    try:
        assert view.js("document.scrollingElement.scrollWidth") <= width
        wide = view.js(f"""() => [...document.querySelectorAll('.pmb-explorer *')].filter(
            e => e.getBoundingClientRect().right > {width} + 0.5).map(e => e.outerHTML
            .slice(0, 80))""")
        assert wide == []
        view.page.screenshot(path=artifacts / f"fourbar-explorer-{width}.png", full_page=True)
    finally:
        view.close()


def test_python_refuses_values_the_sliders_do_not_offer():
    widget = explorer.FourbarExplorer(h=2.0, forces=["B", "O"])
    assert widget.linkage().h == 2.0 and widget.forces == ["O", "B"]
    with pytest.raises(traitlets.TraitError, match=r"h must be a number in \[0.2, 5\] m"):
        widget.h = 0.0
    with pytest.raises(traitlets.TraitError, match="branch must be one of"):
        widget.branch = "upside-down"
    with pytest.raises(traitlets.TraitError, match="forces must be pins among"):
        widget.forces = ["D"]
    with pytest.raises(traitlets.TraitError, match="theta must be a number in"):
        widget.theta = -1.0
    assert math.isclose(explorer.CONTROLS["Lengths"][0].default, widget.a)


def test_the_module_is_generated_code_and_the_explorer_s_script():
    source = explorer.esm()
    assert source.startswith("// Generated by lib/book/javascript.py")
    assert "export function inverseDynamics(" in source and "export default {render}" in source
