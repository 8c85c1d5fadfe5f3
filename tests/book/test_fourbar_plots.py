"""Tests of lib/book/fourbar_plots.py: the drawn geometry is the closure's, the artists move with θ,
impossible geometry is refused with the library's error, and the plots render."""

import io

import matplotlib

matplotlib.use("Agg")  # before pyplot: headless, and no GUI windows from a test run

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from lib import fourbar as fb
from lib.book import fourbar_plots as fp

CRANK_ROCKER = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
TRIPLE_ROCKER = fb.FourBar(2.0, 2.0, 2.0, 3.5, 1.0, 1.0, 1.0)  # assembles for |θ| ≤ 1.5529
THETAS = [-2.7, -1.0, 0.0, 0.6, 2.2, 3.1]


def segment(line):
    xy = np.asarray(line.get_xydata(), dtype=float)
    assert xy.shape == (2, 2)
    return xy[0], xy[1]


def length(p, q):
    return float(np.hypot(*(np.asarray(q) - np.asarray(p))))


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def check_drawing_matches_closure(drawing, lb, theta, branch):
    phi, psi = fb.closure(lb, theta, branch)
    A = lb.a * np.array([np.cos(theta), np.sin(theta)])
    B = np.array([lb.g, 0.0]) + lb.b * np.array([np.cos(psi), np.sin(psi)])  # along the rocker
    np.testing.assert_allclose(A + lb.h * np.array([np.cos(theta + phi), np.sin(theta + phi)]),
                               B, atol=1e-12)  # the closure itself closes
    (o, a1), (a2, b2), (c, b3) = (segment(line) for line in drawing.links)
    np.testing.assert_allclose(o, (0, 0), atol=1e-12)
    np.testing.assert_allclose(c, (lb.g, 0), atol=1e-12)
    np.testing.assert_allclose(a1, A, atol=1e-12)
    np.testing.assert_allclose(a2, a1, atol=0)  # pin A joins crank and coupler
    np.testing.assert_allclose(b2, b3, atol=1e-12)  # pin B joins coupler and rocker
    np.testing.assert_allclose(b3, B, atol=1e-12)
    assert length(o, a1) == pytest.approx(lb.a, abs=1e-12)
    assert length(a2, b2) == pytest.approx(lb.h, abs=1e-12)
    assert length(c, b3) == pytest.approx(lb.b, abs=1e-12)
    side = cross(b2 - a2, b3 - c)  # = h b sin(ψ − θ − φ): > 0 on the open branch
    assert (side > 0) == (branch == "open")
    np.testing.assert_allclose(drawing.pins["A"].center, A, atol=1e-12)
    np.testing.assert_allclose(drawing.pins["B"].center, B, atol=1e-12)
    for patches, (p, q) in zip(drawing.centres, ((o, a1), (a2, b2), (c, b3)), strict=True):
        for patch in patches:
            np.testing.assert_allclose(patch.center, (p + q) / 2, atol=1e-12)


@pytest.mark.parametrize("branch", fb.BRANCHES)
@pytest.mark.parametrize("theta", THETAS)
def test_drawn_links_are_the_closure(theta, branch):
    ax = Figure().add_subplot()
    drawing = fp.draw_linkage(ax, CRANK_ROCKER, theta, branch, labels=True)
    check_drawing_matches_closure(drawing, CRANK_ROCKER, theta, branch)
    assert {line.get_gid() for line in drawing.links} == {"crank", "coupler", "rocker"}
    assert all(line in ax.lines for line in drawing.links)


def test_linkage_points_vectorized_close_the_loop():
    thetas = np.linspace(-np.pi, np.pi, 37)
    p = fp.linkage_points(CRANK_ROCKER, thetas, "crossed")
    assert p["B"].shape == (37, 2)
    np.testing.assert_allclose(np.hypot(*(p["B"] - p["C"]).T), CRANK_ROCKER.b, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*(p["B"] - p["A"]).T), CRANK_ROCKER.h, atol=1e-12)


def test_update_moves_the_same_artists_to_the_new_angle():
    ax = Figure().add_subplot()
    drawing = fp.draw_linkage(ax, CRANK_ROCKER, 0.3, "open", labels=True)
    before = (len(ax.lines), len(ax.patches), len(ax.texts))
    label_b = np.array(drawing.labels["B"].get_position())
    ids = [id(a) for a in drawing.moving()]
    for theta in (1.9, -2.4, 0.3 + 2 * np.pi):
        moved = drawing.update(theta)
        assert [id(a) for a in moved] == ids
        check_drawing_matches_closure(drawing, CRANK_ROCKER, theta, "open")
        assert drawing.theta == theta
        np.testing.assert_allclose(drawing.points["A"], segment(drawing.crank)[1])
    assert (len(ax.lines), len(ax.patches), len(ax.texts)) == before  # nothing piled up
    drawing.update(1.9)
    assert np.hypot(*(np.array(drawing.labels["B"].get_position()) - label_b)) > 0.1


def test_impossible_geometry_is_refused_with_the_library_error():
    ax = Figure().add_subplot()
    with pytest.raises(ValueError, match="cannot close") as drawn:
        fp.draw_linkage(ax, TRIPLE_ROCKER, 2.5)
    with pytest.raises(ValueError) as library:
        fb.closure(TRIPLE_ROCKER, 2.5)
    assert str(drawn.value) == str(library.value)
    assert not ax.lines and not ax.patches  # nothing drawn
    with pytest.raises(ValueError, match="unknown branch"):
        fp.draw_linkage(ax, CRANK_ROCKER, 0.5, "upper")
    with pytest.raises(ValueError, match="cannot close"):
        fp.coupler_curve(TRIPLE_ROCKER, np.linspace(0, 3, 10))
    drawing = fp.draw_linkage(ax, TRIPLE_ROCKER, 0.5)
    before = [segment(line) for line in drawing.links]
    with pytest.raises(ValueError, match="cannot close"):
        drawing.update(2.0)
    for (p, q), line in zip(before, drawing.links, strict=True):  # left where it was
        np.testing.assert_array_equal(segment(line)[0], p)
        np.testing.assert_array_equal(segment(line)[1], q)
    assert drawing.theta == 0.5


def test_coupler_curve_follows_the_chosen_coupler_point():
    thetas = np.linspace(-np.pi, np.pi, 25)
    p = fp.linkage_points(CRANK_ROCKER, thetas)
    middle = fp.coupler_curve(CRANK_ROCKER, thetas)
    np.testing.assert_allclose(middle, (p["A"] + p["B"]) / 2, atol=1e-12)
    point = fp.coupler_curve(CRANK_ROCKER, thetas, along=0.25, across=0.8)
    AB, AP = p["B"] - p["A"], point - p["A"]
    np.testing.assert_allclose(np.hypot(*AP.T), np.hypot(0.25 * CRANK_ROCKER.h, 0.8))
    assert np.all(cross(AB.T, AP.T) > 0)  # across > 0: to the left of A → B
    np.testing.assert_allclose(np.sum(AB * AP, axis=1), 0.25 * CRANK_ROCKER.h**2)
    ax = Figure().add_subplot()
    line = fp.draw_coupler_curve(ax, CRANK_ROCKER, thetas, along=0.25, across=0.8)
    np.testing.assert_allclose(line.get_xydata(), point)


def test_pin_force_magnitudes_and_torque_plot_show_the_data():
    thetas = np.linspace(-np.pi, np.pi, 61)
    result = fb.inverse_dynamics(CRANK_ROCKER, thetas, 3.0, 0.0)
    magnitudes = fp.pin_force_magnitudes(result)
    for pin in "OABC":
        fx, fy = result[f"F_{pin}"]
        np.testing.assert_allclose(magnitudes[pin], np.sqrt(fx**2 + fy**2))
    assert magnitudes["O"].min() > 0 and not np.allclose(magnitudes["O"], magnitudes["C"])
    _fig, (top, bottom) = fp.new_figure(2, 1)
    line = fp.plot_torque(top, thetas, result["tau"], label="τ")
    np.testing.assert_allclose(line.get_ydata(), result["tau"])
    lines = fp.plot_pin_forces(bottom, thetas, result)
    assert set(lines) == set("OABC")
    for pin, pin_line in lines.items():
        np.testing.assert_allclose(pin_line.get_ydata(), magnitudes[pin])
    ticks = top.get_xticks()
    np.testing.assert_allclose(ticks, np.pi / 2 * np.arange(-2, 3))
    assert [t.get_text() for t in top.get_xticklabels()][2] == "0"


@pytest.mark.parametrize("branch", fb.BRANCHES)
def test_torque_parts_add_up_to_the_inverse_dynamics_torque(branch):
    thetas = np.linspace(-np.pi, np.pi, 73)
    for speed in (0.0, 2.5, 6.28):
        parts = fp.torque_parts(CRANK_ROCKER, thetas, speed, branch)
        tau = fb.inverse_dynamics(CRANK_ROCKER, thetas, speed, 0.0, branch)["tau"]
        np.testing.assert_allclose(parts["inertial"] + parts["gravity"], tau, rtol=0, atol=1e-9)
        np.testing.assert_allclose(parts["tau"], tau, rtol=0, atol=1e-9)
    # the inertial part is ½ M' θ̇², the gravity part V', each from generalized_dynamics
    _M, dM, dV = fb.generalized_dynamics(CRANK_ROCKER, thetas, branch)
    parts = fp.torque_parts(CRANK_ROCKER, thetas, 3.0, branch)
    np.testing.assert_allclose(parts["inertial"], 0.5 * dM * 9.0, rtol=1e-12)
    np.testing.assert_allclose(parts["gravity"], dV, rtol=1e-12)
    at_rest = fp.torque_parts(CRANK_ROCKER, thetas, 0.0, branch)
    np.testing.assert_array_equal(at_rest["inertial"], 0.0)  # at rest only gravity is left
    assert np.abs(parts["inertial"]).max() > 1.0 and np.abs(parts["gravity"]).max() > 1.0


def test_torque_parts_plot_draws_each_part_under_its_label():
    thetas = np.linspace(0.0, 2 * np.pi, 91)
    parts = fp.torque_parts(CRANK_ROCKER, thetas, 6.28)
    _fig, ax = fp.new_figure()
    lines = fp.plot_torque_parts(ax, thetas, parts)
    assert set(lines) == {"tau", "inertial", "gravity"}
    labels = {"tau": r"$\tau$", "inertial": r"$\frac{1}{2}M'\dot\theta^2$", "gravity": "$V'$"}
    for key, line in lines.items():
        np.testing.assert_allclose(line.get_xdata(), thetas)
        np.testing.assert_allclose(line.get_ydata(), parts[key])
        assert line.get_label() == labels[key]
        assert line in ax.lines
    legend = ax.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == [labels[k] for k in lines]
    assert ax.get_ylabel() == "torque (N·m)"
    assert [t.get_text() for t in ax.get_xticklabels()] == [
        "0", r"$\pi/2$", r"$\pi$", r"$3\pi/2$", r"$2\pi$"]
    assert len({line.get_color() for line in lines.values()}) == 3  # told apart
    lo, hi = ax.get_ylim()
    assert lo <= min(p.min() for p in parts.values()) and hi >= max(p.max() for p in parts.values())


def test_mark_where_shades_each_run_of_true_samples():
    thetas = np.linspace(0, 10, 11)
    mask = np.array([1, 1, 0, 0, 1, 0, 0, 1, 1, 1, 1], dtype=bool)
    ax = Figure().add_subplot()
    spans = fp.mark_where(ax, thetas, mask, label="wrong")
    extents = [tuple(np.round(s.get_x() + np.array([0, s.get_width()]), 12)) for s in spans]
    assert extents == [(0.0, 1.0), (4.0, 4.0), (7.0, 10.0)]
    assert [s.get_label() == "wrong" for s in spans] == [True, False, False]  # one legend entry
    assert fp.mark_where(ax, thetas, np.zeros(11, bool)) == []


def png(fig) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    return buffer.getvalue()


def test_figures_render_to_png_without_pyplot():
    plt.close("all")
    fig, ax = fp.new_figure()
    drawing = fp.draw_linkage(ax, CRANK_ROCKER, 1.0, labels=True)
    other = fp.draw_linkage(ax, CRANK_ROCKER, 1.0, "crossed", color="#999999", alpha=0.5)
    curve = fp.coupler_curve(CRANK_ROCKER, np.linspace(-np.pi, np.pi, 91))
    fp.draw_coupler_curve(ax, CRANK_ROCKER, np.linspace(-np.pi, np.pi, 91))
    fp.fit_view(ax, drawing, other, curve)
    lo, hi = np.array([ax.get_xlim(), ax.get_ylim()]).T
    assert np.all(curve >= lo) and np.all(curve <= hi)
    assert np.all(drawing.points["B"] >= lo) and np.all(drawing.points["B"] <= hi)
    strip = fp.frame_strip(CRANK_ROCKER, [0.0, 1.5, 3.0], [0.0, 0.1, 0.2])
    assert len(strip.axes) == 3
    assert [a.get_title() for a in strip.axes] == ["t = 0.00 s", "t = 0.10 s", "t = 0.20 s"]
    for figure in (fig, strip):
        data = png(figure)
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5_000
        assert "<svg" in figure._repr_svg_()  # shows itself in a notebook
    assert plt.get_fignums() == []  # no stray pyplot figure


def test_fit_motion_keeps_every_pin_in_view_over_the_revolution():
    lb = CRANK_ROCKER
    thetas = np.linspace(0.0, 2 * np.pi, 73)
    ax = Figure().subplots()
    drawing = fp.draw_linkage(ax, lb, 0.0)
    fp.fit_motion(ax, lb, thetas, "open")
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    pins = fp.linkage_points(lb, thetas)
    for name in "OABC":
        x, y = pins[name][:, 0], pins[name][:, 1]
        assert np.all((x0 < x) & (x < x1) & (y0 < y) & (y < y1)), name
    # A at θ = π is at x = −a, left of everything the first frame shows
    assert x0 < -lb.a < drawing.points["O"][0]
