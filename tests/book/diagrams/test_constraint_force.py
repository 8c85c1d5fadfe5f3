"""Tests of lib/book/diagrams/constraint_force.py: the arrows drawn are lib's rod forces (in
direction and relative length), tension pulls the particles together and compression pushes
them apart (checked by hand, not by lib), the labels are there, nothing leaves its axes, and
bad input is refused with the parameter's name and range."""

import itertools

import matplotlib

matplotlib.use("Agg")  # before pyplot: headless

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch
from matplotlib.text import Text

from lib.book.diagrams import constraint_force as cf
from lib.exercise1 import approach2

STATES = [pytest.param(cf.TENSION, "tension", id="tension"),
          pytest.param(cf.COMPRESSION, "compression", id="compression")]
LABELS = {r"$2\lambda(q_1 - q_2)$", r"$-2\lambda(q_1 - q_2)$", "$m_1$", "$m_2$"}
SCALE = 0.05


def _draw(state, scale=SCALE):
    ax = Figure().add_subplot()
    return ax, cf.draw_constraint_force(ax, **state, scale=scale)


def _arrow(patch: FancyArrowPatch):
    """Tail and head of a straight arrow, as drawn (data coordinates)."""
    tail, head = (np.asarray(p, dtype=float) for p in patch._posA_posB)
    return tail, head


@pytest.mark.parametrize(("state", "kind"), STATES)
def test_arrows_are_libs_rod_forces_to_scale(state, kind):
    ax, out = _draw(state)
    lib = approach2.accelerations(**state)
    on_1 = np.array(lib["rod_force_on_1"])
    for name, force in (("on_1", on_1), ("on_2", -on_1)):
        patch = out[name]
        assert patch in ax.patches
        tail, head = _arrow(patch)
        np.testing.assert_allclose(head - tail, SCALE * force, rtol=1e-12, atol=1e-12)
    # the two arrows equal and opposite, and parallel to the rod
    t1, h1 = _arrow(out["on_1"])
    t2, h2 = _arrow(out["on_2"])
    np.testing.assert_allclose(h1 - t1, -(h2 - t2), atol=1e-12)
    q1, q2 = out["points"]["q1"], out["points"]["q2"]
    rod = q2 - q1
    v = h1 - t1
    assert abs(rod[0] * v[1] - rod[1] * v[0]) < 1e-12 * np.hypot(*rod) * np.hypot(*v) + 1e-15
    assert out["kind"] == kind
    assert out["lam"] == pytest.approx(lib["lam"])


def test_tension_pulls_together_and_compression_pushes_apart_by_hand():
    # Independently of lib: a rod spinning freely at ω pulls each particle towards the other
    # with the reduced mass times the centripetal acceleration, m1 m2/(m1 + m2) h ω².
    p, s = cf.TENSION["params"], cf.TENSION["state"]
    _, out = _draw(cf.TENSION)
    q1, q2 = out["points"]["q1"], out["points"]["q2"]
    t1, h1 = _arrow(out["on_1"])
    t2, h2 = _arrow(out["on_2"])
    assert np.dot(h1 - t1, q2 - q1) > 0 and np.dot(h2 - t2, q1 - q2) > 0  # towards each other
    pull = p["m1"] * p["m2"] / (p["m1"] + p["m2"]) * p["h"] * s["theta_dot"] ** 2
    assert np.hypot(*(h1 - t1)) == pytest.approx(SCALE * pull, rel=1e-10)
    assert out["lam"] < 0
    # At rest, pushed together along the rod with F on each end, the rod pushes back with F.
    F = np.hypot(*cf.COMPRESSION["forces"]["f1"])
    _, out = _draw(cf.COMPRESSION)
    q1, q2 = out["points"]["q1"], out["points"]["q2"]
    t1, h1 = _arrow(out["on_1"])
    t2, h2 = _arrow(out["on_2"])
    assert np.dot(h1 - t1, q2 - q1) < 0 and np.dot(h2 - t2, q1 - q2) < 0  # apart
    assert np.hypot(*(h1 - t1)) == pytest.approx(SCALE * F, rel=1e-10)
    assert out["lam"] > 0


def test_figure_draws_both_states_to_one_scale():
    fig = cf.constraint_force_figure()
    lengths = []
    for ax in fig.axes:
        arrows = [p for p in ax.patches if isinstance(p, FancyArrowPatch)]
        assert len(arrows) == 2
        lengths.append(np.hypot(*np.subtract(*_arrow(arrows[0])[::-1])))
    forces = [np.hypot(*approach2.accelerations(**s)["rod_force_on_1"])
              for s in (cf.TENSION, cf.COMPRESSION)]
    assert lengths[0] / lengths[1] == pytest.approx(forces[0] / forces[1], rel=1e-12)


def test_labels_and_titles_are_drawn():
    fig = cf.constraint_force_figure()
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0].startswith("tension") and "pulls the particles together" in titles[0]
    assert titles[1].startswith("compression") and "pushes the particles apart" in titles[1]
    assert "< 0" in titles[0] and "> 0" in titles[1]
    for ax in fig.axes:
        texts = {t.get_text() for t in ax.findobj(Text) if t.get_text()}
        assert texts >= LABELS, LABELS - texts


def _drawn(ax):
    return [a for a in [*ax.patches, *ax.lines, *ax.texts] if a.get_visible()]


def test_nothing_is_drawn_outside_its_axes_and_labels_do_not_overlap():
    fig = cf.constraint_force_figure()
    renderer = FigureCanvasAgg(fig).get_renderer()
    figure_box = fig.bbox
    for ax in fig.axes:
        box = ax.get_window_extent(renderer)
        for artist in _drawn(ax):
            extent = artist.get_window_extent(renderer)
            assert (extent.x0 >= box.x0 - 0.5 and extent.x1 <= box.x1 + 0.5
                    and extent.y0 >= box.y0 - 0.5 and extent.y1 <= box.y1 + 0.5), artist
        title = ax.title.get_window_extent(renderer)
        assert title.x0 >= figure_box.x0 and title.x1 <= figure_box.x1
        assert title.y1 <= figure_box.y1
        labels = [t.get_window_extent(renderer) for t in ax.texts if t.get_text()]
        for a, b in itertools.combinations(labels, 2):
            assert not a.overlaps(b)


def test_no_pyplot_figure_and_it_displays_itself():
    plt.close("all")
    fig = cf.constraint_force_figure()
    assert isinstance(fig, Figure) and plt.get_fignums() == []
    assert "<svg" in fig._repr_svg_()
    assert fig._repr_png_().startswith(b"\x89PNG")


@pytest.mark.parametrize("scale", [0.0, -1.0, np.nan, np.inf])
def test_bad_scale_is_refused_with_its_range(scale):
    with pytest.raises(ValueError, match=r"scale must be finite and > 0"):
        _draw(cf.TENSION, scale=scale)


def test_bad_inputs_name_the_parameter():
    bad = {**cf.TENSION, "params": cf.TENSION["params"] | {"h": -1.0}}
    with pytest.raises(ValueError, match=r"params\['h'\] must be finite and > 0"):
        _draw(bad)
    with pytest.raises(ValueError, match=r"params\['h'\] must be finite and > 0"):
        cf.constraint_force_figure(tension=bad)
    many = {**cf.TENSION, "state": cf.TENSION["state"] | {"theta": np.array([0.1, 0.2])}}
    with pytest.raises(ValueError, match="one state"):
        _draw(many)


def test_a_state_without_rod_force_is_refused():
    still = {**cf.COMPRESSION, "forces": {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}}
    with pytest.raises(ValueError, match=r"lambda = .*lambda != 0"):
        _draw(still)
