"""lib/book/drawing.py: the primitives every figure shares put their marks where they say."""

import math

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon, Wedge

from lib.book import drawing


@pytest.fixture
def ax():
    return Figure().add_subplot()


def test_unit_and_perp_are_unit_vectors_at_the_stated_angles():
    np.testing.assert_allclose(drawing.unit(math.pi / 2), [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(drawing.perp([3.0, 0.0]), [0.0, 1.0])  # +90°, normalised
    np.testing.assert_allclose(drawing.perp([0.0, -2.0]), [1.0, 0.0])


def test_a_pin_is_an_open_circle_above_the_links(ax):
    pin = drawing.pin(ax, (1.0, 2.0))
    link = drawing.link(ax, (0, 0), (1, 2), gid="crank")
    assert isinstance(pin, Circle) and pin.center == (1.0, 2.0)
    assert pin.get_facecolor()[:3] == (1.0, 1.0, 1.0)
    assert pin.get_zorder() > link.get_zorder() and link.get_gid() == "crank"


def test_the_ground_hangs_below_its_pin(ax):
    artists = drawing.ground(ax, (0.5, 1.0), size=0.1)
    triangle = artists[0]
    assert isinstance(triangle, Polygon)
    ys = triangle.get_xy()[:, 1]
    assert ys.max() == pytest.approx(1.0) and ys.min() == pytest.approx(1.0 - 0.15)
    assert len(artists) > 3  # base line and hatching


def test_a_centre_of_mass_mark_has_two_filled_quarters(ax):
    artists = drawing.com(ax, (0.0, 0.0))
    wedges = [a for a in artists if isinstance(a, Wedge)]
    assert len(artists) == 3 and sorted(w.theta1 for w in wedges) == [0, 180]


def test_a_force_is_labelled_beyond_its_tip_on_its_line_of_action(ax):
    _, text = drawing.force_arrow(ax, (1.0, 1.0), (0.0, 2.0), "$F$", label_gap=0.5)
    assert text.get_position() == pytest.approx((1.0, 3.5))
    assert text.get_color() == drawing.ACCENT


def test_arcs_run_from_start_to_end_and_a_torque_is_labelled_outside_its_arc(ax):
    points = drawing.arc_points((1.0, 0.0), 0.5, 0.0, math.pi / 2)
    np.testing.assert_allclose(points[0], (1.5, 0.0), atol=1e-15)
    np.testing.assert_allclose(points[-1], (1.0, 0.5), atol=1e-15)
    d = np.diff(points - (1.0, 0.0), axis=0)
    r = points[:-1] - (1.0, 0.0)
    assert np.all(r[:, 0] * d[:, 1] - r[:, 1] * d[:, 0] > 0)  # counter-clockwise throughout
    _, text = drawing.torque_arrow(ax, (0, 0), 1.0, 0.0, math.pi / 2, r"$\tau$")
    assert np.hypot(*text.get_position()) == pytest.approx(1.17)
    assert text.get_position() == pytest.approx((1.17 / math.sqrt(2),) * 2)


def test_frame_fits_every_point_with_equal_axes(ax):
    drawing.frame(ax, [(0, 0), (2, 1)], margin=0.1)
    assert ax.get_xlim() == pytest.approx((-0.1, 2.1))
    assert ax.get_ylim() == pytest.approx((-0.1, 1.1))
    assert ax.get_aspect() == 1.0 and not ax.axison


def test_a_figure_shows_itself_as_svg_and_png_at_its_drawings_aspect():
    def draw(ax):
        drawing.link(ax, (0, 0), (2, 1), gid="rod")
        drawing.frame(ax, [(0, 0), (2, 1)], margin=0.0)

    fig = drawing.figure(draw)
    width, height = fig.get_size_inches()
    assert width == drawing.WIDTH_IN and height == pytest.approx(width / 2)
    assert fig._repr_svg_().lstrip().startswith("<?xml")
    assert fig._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
