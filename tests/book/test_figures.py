"""Tests of lib/book/figures.py: labels, geometry, layout, rendering, and bad input."""

import itertools

import matplotlib

matplotlib.use("Agg")  # before pyplot: headless, and no GUI windows from a test run

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.path import Path
from matplotlib.text import Text

from lib.book import figures

EX1_LABELS = {
    "$q_1$", "$q_2$", "$h$", "$\\theta$", "$f_1$", "$f_2$", "$g$",
    "$m_1$", "$m_2$", "$O$", "$x$", "$y$",
}
FOURBAR_LABELS = {
    "$O$", "$A$", "$B$", "$C$", "$a$", "$h$", "$b$", "$g$",
    "$\\theta$", "$\\phi$", "$\\psi$", "$\\tau$", "$G$",
}
FIGURES = [
    pytest.param(figures.exercise1_figure, EX1_LABELS, id="exercise1"),
    pytest.param(figures.fourbar_figure, FOURBAR_LABELS, id="fourbar"),
]


def _draw(draw, **kw):
    """Draw onto a fresh (non-pyplot) Axes; return the Axes and the draw function's dict."""
    ax = Figure().add_subplot()
    return ax, draw(ax, **kw)


def _texts(ax):
    return [t for t in ax.findobj(Text) if t.get_text() and t.get_visible()]


def _segment(line):
    """The two end points of a link's Line2D, as drawn."""
    xy = np.asarray(line.get_xydata(), dtype=float)
    assert xy.shape == (2, 2)
    return xy[0], xy[1]


@pytest.mark.parametrize(("make", "labels"), FIGURES)
def test_every_required_label_is_drawn(make, labels):
    texts = {t.get_text() for t in _texts(make().axes[0])}
    assert labels <= texts, f"missing labels: {sorted(labels - texts)}"


def test_exercise1_geometry():
    q1, h, theta = (1.3, 0.7), 2.5, np.radians(50)
    ax, out = _draw(figures.draw_exercise1, q1=q1, h=h, theta=theta)
    pts = out["points"]
    np.testing.assert_allclose(pts["q1"], q1)
    np.testing.assert_allclose(np.hypot(*(pts["q2"] - pts["q1"])), h)
    # The drawn rod (an actual Line2D on the axes), not just the returned numbers.
    rod = out["rod"]
    assert rod in ax.lines and rod.get_gid() == "rod"
    p, q = _segment(rod)
    np.testing.assert_allclose(p, q1)
    np.testing.assert_allclose(q, pts["q2"])
    np.testing.assert_allclose(np.hypot(*(q - p)), h)
    np.testing.assert_allclose(np.arctan2(q[1] - p[1], q[0] - p[0]), theta)


def test_fourbar_geometry_default():
    a, h, b, g, theta = 1.0, 2.6, 2.0, 3.0, np.radians(60)
    ax, out = _draw(figures.draw_fourbar)
    pts = out["points"]
    o, pa, pb, c = (pts[k] for k in "OABC")
    np.testing.assert_allclose(o, (0, 0))
    np.testing.assert_allclose(c, (g, 0))
    np.testing.assert_allclose(pa, a * np.array([np.cos(theta), np.sin(theta)]))
    np.testing.assert_allclose(np.hypot(*(pb - pa)), h, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*(pb - c)), b, atol=1e-12)
    assert pb[1] > 0  # for these numbers the open branch is above the x-axis
    # The angles agree with the points and the open branch is the one drawn.
    phi, psi = pts["phi"], pts["psi"]
    np.testing.assert_allclose(pb, pa + h * np.array([np.cos(theta + phi), np.sin(theta + phi)]))
    np.testing.assert_allclose(pb, c + b * np.array([np.cos(psi), np.sin(psi)]))
    assert np.sin(psi - theta - phi) > 0

    # The actual Line2Ds of the links carry the same geometry.
    lines = {line.get_gid(): line for line in ax.lines if isinstance(line, Line2D)}
    crank, coupler, rocker = (_segment(lines[k]) for k in ("crank", "coupler", "rocker"))
    np.testing.assert_allclose(np.hypot(*(crank[1] - crank[0])), a)
    np.testing.assert_allclose(np.hypot(*(coupler[1] - coupler[0])), h)
    np.testing.assert_allclose(np.hypot(*(rocker[1] - rocker[0])), b)
    np.testing.assert_allclose(crank[0], (0, 0))
    np.testing.assert_allclose(rocker[0], (g, 0))
    np.testing.assert_allclose(coupler[0], crank[1])  # pin A joins crank and coupler
    np.testing.assert_allclose(coupler[1], rocker[1])  # pin B joins coupler and rocker
    u, v = coupler[1] - coupler[0], rocker[1] - rocker[0]
    assert u[0] * v[1] - u[1] * v[0] > 0  # = h b sin(ψ − θ − φ): the open branch


@pytest.mark.parametrize("theta_deg", [0, 45, 120, 200, 300])
def test_fourbar_open_branch_over_a_revolution(theta_deg):
    # A crank–rocker assembles at every crank angle; the branch must stay the open one.
    theta = np.radians(theta_deg)
    _, out = _draw(figures.draw_fourbar, theta=theta)
    pts = out["points"]
    assert np.hypot(*(pts["B"] - pts["A"])) == pytest.approx(2.6, abs=1e-12)
    assert np.hypot(*(pts["B"] - pts["C"])) == pytest.approx(2.0, abs=1e-12)
    assert np.sin(pts["psi"] - theta - pts["phi"]) > 0


@pytest.mark.parametrize(("make", "labels"), FIGURES)
def test_no_pyplot_figure_is_left_open(make, labels):
    plt.close("all")
    fig = make()
    assert isinstance(fig, Figure)
    assert plt.get_fignums() == []


@pytest.mark.parametrize(("make", "labels"), FIGURES)
def test_renders_to_png(make, labels, tmp_path):
    path = tmp_path / "figure.png"
    fig = make()
    fig.savefig(path)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 10_000  # a line drawing, not an empty canvas
    width, height = fig.get_size_inches() * fig.dpi
    assert 550 <= width <= 700 and 200 <= height <= 700


@pytest.mark.parametrize(("make", "labels"), FIGURES)
def test_labels_overlap_neither_each_other_nor_drawn_lines(make, labels):
    fig = make()
    ax = fig.axes[0]
    renderer = FigureCanvasAgg(fig).get_renderer()
    boxes = {t.get_text(): t.get_window_extent(renderer) for t in _texts(ax)}
    for (s, p), (t, q) in itertools.combinations(boxes.items(), 2):
        assert not p.overlaps(q), f"labels {s} and {t} overlap"
    # Every line and patch (links, arrows, arcs, pins, ground) as polylines in display
    # coordinates; to_polygons() also drops the dummy vertex of CLOSEPOLY, which
    # Path.intersects_bbox would otherwise take as a real point at (0, 0).
    shapes = [
        (artist, Path(poly))
        for artist in ax.lines + ax.patches
        for poly in artist.get_transform()
        .transform_path(artist.get_path())
        .to_polygons(closed_only=False)
    ]
    for text, box in boxes.items():
        for artist, path in shapes:
            assert not path.intersects_bbox(box, filled=False), (
                f"label {text} touches {type(artist).__name__} {artist.get_gid() or ''}"
            )


def test_exercise1_rejects_non_positive_h():
    for h in (0.0, -1.0):
        with pytest.raises(ValueError, match=r"\bh\b"):
            _draw(figures.draw_exercise1, h=h)
    with pytest.raises(ValueError, match=r"\bh\b"):
        figures.exercise1_figure(h=0)


@pytest.mark.parametrize("name", ["a", "h", "b", "g"])
@pytest.mark.parametrize("value", [0.0, -2.0])
def test_fourbar_rejects_non_positive_length(name, value):
    with pytest.raises(ValueError, match=rf"\b{name}={value}"):
        _draw(figures.draw_fourbar, **{name: value})


@pytest.mark.parametrize(
    "kw",
    [
        {"h": 0.5, "b": 0.5},  # |AC| ≈ 2.65 > h + b = 1: the coupler and rocker cannot reach
        {"h": 6.0, "b": 1.0},  # |AC| < |h − b| = 5: one circle inside the other
        {"g": 1.0, "a": 1.0, "h": 1.0, "b": 1.0, "theta": 0.0},  # A on C: |AC| = 0
    ],
)
def test_fourbar_rejects_geometry_that_cannot_assemble(kw):
    with pytest.raises(ValueError, match=r"cannot assemble at theta=.*\|AC\|=.*\[\|h-b\|, h\+b\]"):
        _draw(figures.draw_fourbar, **kw)
    with pytest.raises(ValueError, match="cannot assemble"):
        figures.fourbar_figure(**kw)


@pytest.mark.parametrize("make", [figures.exercise1_figure, figures.fourbar_figure])
def test_figures_display_themselves_in_jupyter_without_pyplot(make):
    # Without pyplot no inline-backend formatter exists: the figure must bring its own
    # representations, or a notebook shows the text "<Figure size ...>" instead of the drawing.
    fig = make()
    assert "<svg" in fig._repr_svg_()
    assert fig._repr_png_().startswith(b"\x89PNG")
