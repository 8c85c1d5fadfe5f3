"""Tests of lib/book/diagrams/free_body.py: every drawn arrow is the force lib says acts on that
link, the two arrows of a pin are opposite, and — independently of lib's signs — every drawn link
is in balance under its drawn forces, weight and τ at rest; labels, layout and bad input."""

import matplotlib

matplotlib.use("Agg")

import doctest

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

from lib import fourbar as fb
from lib.book.diagrams import free_body

RUNNING = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
RODS = fb.FourBar.uniform_rods(1.2, 2.6, 2.2, 3.1, 0.8, 1.7, 1.3)
RNG = np.random.default_rng(20260601)
STATES = [(RUNNING, th, "open") for th in RNG.uniform(-np.pi, np.pi, 4)] + [
    (RODS, th, br) for th in RNG.uniform(-np.pi, np.pi, 3) for br in fb.BRANCHES]
# (link, drawn force name) → (lib's pin force, sign) by the book's convention
ON = {("crank", "F_O"): ("F_O", 1), ("crank", "-F_A"): ("F_A", -1),
      ("coupler", "F_A"): ("F_A", 1), ("coupler", "-F_B"): ("F_B", -1),
      ("rocker", "F_B"): ("F_B", 1), ("rocker", "F_C"): ("F_C", 1)}


def _draw(lb, theta, **kw):
    ax = Figure().add_subplot()
    return ax, free_body.draw_free_body(ax, lb, theta, **kw)


def _drawn(arrow):
    """Tail and vector of a FancyArrowPatch as drawn (its positions in data coordinates)."""
    tail, head = (np.asarray(p, dtype=float) for p in arrow._posA_posB)
    return tail, head - tail


@pytest.mark.parametrize(("lb", "theta", "branch"), STATES)
def test_each_arrow_is_the_force_lib_says_acts_on_that_link(lb, theta, branch):
    _, out = _draw(lb, theta, branch=branch, theta_dot=1.3, theta_ddot=-0.4)
    r = fb.inverse_dynamics(lb, theta, 1.3, -0.4, branch)
    scale = out["scale"]
    for (name, force), (pin, sign) in ON.items():
        tail, vector = _drawn(out["arrows"][name][force])
        expected = sign * np.array(r[pin], dtype=float)
        np.testing.assert_allclose(vector / scale, expected, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(out["vectors"][name][force][1], vector, atol=1e-12)
    masses = {"crank": lb.m1, "coupler": lb.m2, "rocker": lb.m3}
    for name, m in masses.items():
        (key,) = [k for k in out["arrows"][name] if k.startswith("m_")]
        tail, vector = _drawn(out["arrows"][name][key])
        np.testing.assert_allclose(vector / scale, (0.0, -m * lb.G), atol=1e-9)  # down, −y
        np.testing.assert_allclose(tail, out["points"][name]["c"], atol=1e-12)
    assert np.sign(out["tau"]) == out["torque_sense"] and out["tau"] == pytest.approx(r["tau"])


@pytest.mark.parametrize(("lb", "theta", "branch"), STATES)
def test_the_two_arrows_of_each_pin_are_opposite(lb, theta, branch):
    _, out = _draw(lb, theta, branch=branch, theta_dot=-2.0)
    for first, second in ((("crank", "-F_A"), ("coupler", "F_A")),
                          (("coupler", "-F_B"), ("rocker", "F_B"))):
        _, u = _drawn(out["arrows"][first[0]][first[1]])
        _, v = _drawn(out["arrows"][second[0]][second[1]])
        np.testing.assert_allclose(u, -v, atol=1e-12)
        assert np.hypot(*u) > 0


@pytest.mark.parametrize(("lb", "theta", "branch"), STATES)
def test_every_drawn_link_is_in_balance_at_rest(lb, theta, branch):
    # statics, from the drawing alone: the drawn arrows (tails = points of application), scaled
    # back to newtons, and τ with its drawn sense, sum to zero force and zero moment per link
    _, out = _draw(lb, theta, branch=branch)
    scale = out["scale"]
    for name in free_body.LINKS:
        force, moment = np.zeros(2), 0.0
        for arrow in out["arrows"][name].values():
            tail, vector = _drawn(arrow)
            f = vector / scale
            force += f
            moment += tail[0] * f[1] - tail[1] * f[0]
        if name == "crank":
            moment += out["torque_sense"] * abs(out["tau"])
        size = lb.G * (lb.m1 + lb.m2 + lb.m3)
        assert np.abs(force).max() < 1e-10 * size, (name, force)
        assert abs(moment) < 1e-10 * size * (lb.a + lb.g + lb.h), (name, moment)


def test_the_links_are_drawn_apart_with_their_lengths_and_pins():
    _, out = _draw(RUNNING, 0.7)
    lengths = {"crank": RUNNING.a, "coupler": RUNNING.h, "rocker": RUNNING.b}
    for name, (p, q) in free_body.LINKS.items():
        xy = np.asarray(out[name].get_xydata(), dtype=float)
        np.testing.assert_allclose(np.hypot(*(xy[1] - xy[0])), lengths[name])
        np.testing.assert_allclose(xy, [out["points"][name][p], out["points"][name][q]])
    gap = np.hypot(*(out["points"]["crank"]["A"] - out["points"]["coupler"]["A"]))
    assert gap > 0.5  # cut free: the two copies of pin A are apart


def test_labels_present_and_nothing_outside_the_axes():
    fig = free_body.free_body_figure()
    ax = fig.axes[0]
    texts = {t.get_text() for t in ax.findobj(Text) if t.get_text()}
    assert {"$F_O$", "$-F_A$", "$F_A$", "$-F_B$", "$F_B$", "$F_C$", "$m_1G$", "$m_2G$",
            "$m_3G$", r"$\tau$"} <= texts
    renderer = FigureCanvasAgg(fig).get_renderer()
    box = ax.get_window_extent(renderer)
    for artist in [*ax.texts, *ax.patches, *ax.lines]:
        extent = artist.get_window_extent(renderer)
        assert (extent.x0 >= box.x0 - 0.5 and extent.x1 <= box.x1 + 0.5
                and extent.y0 >= box.y0 - 0.5 and extent.y1 <= box.y1 + 0.5), artist


def test_figure_without_pyplot_and_displays_itself():
    plt.close("all")
    fig = free_body.free_body_figure(theta=-1.0)
    assert plt.get_fignums() == []
    assert "<svg" in fig._repr_svg_()
    width = fig.get_size_inches()[0] * fig.dpi
    assert 550 <= width <= 700


@pytest.mark.parametrize(("kw", "word"), [
    ({"theta": float("nan")}, "theta"), ({"theta": "1"}, "theta"),
    ({"theta_dot": float("inf")}, "theta_dot"), ({"gap": -0.1}, "gap"),
    ({"force_length": 0.0}, "force_length"), ({"branch": "upper"}, "branch"),
])
def test_bad_input_names_the_parameter_and_its_range(kw, word):
    theta = kw.pop("theta", 0.5)
    with pytest.raises(ValueError, match=rf"\b{word}\b.*(must|one of)"):
        _draw(RUNNING, theta, **kw)


def test_not_a_linkage_and_a_linkage_that_cannot_close():
    with pytest.raises(ValueError, match=r"linkage must be a lib\.fourbar\.FourBar"):
        _draw((1.0, 3.0, 2.5, 3.0), 0.5)
    rocker = fb.FourBar(1.0, 1.2, 1.1, 2.5, 1.0, 1.0, 1.0)  # |AC| = 3.5 > h + b at θ = π
    with pytest.raises(ValueError):
        _draw(rocker, np.pi)


def test_docstring_examples():
    result = doctest.testmod(free_body, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
