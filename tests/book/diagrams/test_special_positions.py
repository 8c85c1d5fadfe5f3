"""lib/book/diagrams/special_positions.py: the drawn transmission angle, limit positions and dead
point are lib's (pins, angles, collinearity), labelled, inside their axes, and bad input is
refused with a message naming the parameter and what is allowed."""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

from lib import fourbar
from lib.book.diagrams import special_positions as sp

CRANK_ROCKER = sp.RUNNING_EXAMPLE
WITH_DEAD_POINTS = [sp.TRIPLE_ROCKER,
                    fourbar.FourBar(2.5, 1.0, 3.0, 3.0, 1.0, 2.0, 1.5),   # Grashof double rocker
                    fourbar.FourBar(2.0, 3.0, 1.0, 2.5, 1.0, 2.0, 1.5)]   # rocker–crank


def _ax():
    return Figure().add_subplot()


def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _lib_points(lb, theta, branch="open"):
    phi, psi = fourbar.closure(lb, theta, branch)
    A = lb.a * np.array([math.cos(theta), math.sin(theta)])
    return {"O": np.zeros(2), "A": A, "B": A + lb.h * np.array([math.cos(theta + phi),
                                                                 math.sin(theta + phi)]),
            "C": np.array([lb.g, 0.0]), "phi": phi, "psi": psi}


def _same_as_lib(points, lb, branch="open"):
    expected = _lib_points(lb, points["theta"], branch)
    for k in "OABC":
        np.testing.assert_allclose(points[k], expected[k], atol=1e-12)
    assert points["phi"] == pytest.approx(float(expected["phi"]), abs=1e-12)
    assert points["psi"] == pytest.approx(float(expected["psi"]), abs=1e-12)


@pytest.mark.parametrize("theta", [-2.5, 0.0, 1.0, 2.2, math.pi])
@pytest.mark.parametrize("branch", fourbar.BRANCHES)
def test_the_transmission_angle_arc_is_libs_mu(theta, branch):
    ax = _ax()
    out = sp.draw_transmission_angle(ax, CRANK_ROCKER, theta, branch)
    p = out["points"]
    _same_as_lib(p, CRANK_ROCKER, branch)
    assert p["mu"] == pytest.approx(float(fourbar.transmission_angle_at(CRANK_ROCKER, theta)),
                                    abs=1e-12)
    # the arc, as drawn: centred on B, from the ray B→C to the ray B→A, sweeping μ
    xy = out["mu_arc"].get_xydata()
    radii = np.hypot(*(xy - p["B"]).T)
    np.testing.assert_allclose(radii, radii[0], rtol=1e-12)
    start, end = (np.arctan2(*(q - p["B"])[::-1]) for q in (xy[0], xy[-1]))
    to_c, to_a = (np.arctan2(*(p[k] - p["B"])[::-1]) for k in "CA")
    assert math.cos(start - to_c) == pytest.approx(1.0, abs=1e-12)
    assert math.cos(end - to_a) == pytest.approx(1.0, abs=1e-12)
    swept = np.unwrap(np.arctan2(*(xy - p["B"]).T[::-1]))
    assert abs(swept[-1] - swept[0]) == pytest.approx(p["mu"], abs=1e-12)
    assert out["mu_label"].get_text() == r"$\mu$"


@pytest.mark.parametrize("branch", fourbar.BRANCHES)
def test_the_limit_positions_drawn_have_crank_and_coupler_in_line(branch):
    out = sp.draw_limit_positions(_ax(), CRANK_ROCKER, branch)
    lib = fourbar.limit_positions(CRANK_ROCKER, branch)
    for kind in ("extended", "folded"):
        p = out["points"][kind]
        assert p["theta"] == lib[kind].theta
        _same_as_lib(p, CRANK_ROCKER, branch)
        crank, coupler = p["A"] - p["O"], p["B"] - p["A"]
        assert abs(_cross(crank, coupler)) < 1e-10
        reach = np.hypot(*p["B"])
        a, h = CRANK_ROCKER.a, CRANK_ROCKER.h
        assert reach == pytest.approx(a + h if kind == "extended" else h - a, abs=1e-10)
        # the links as drawn are the pins
        drawn = out[kind]
        np.testing.assert_allclose(drawn.coupler.get_xydata(), [p["A"], p["B"]], atol=1e-12)
        # the dashed line runs through O and B
        line = out[f"{kind}_line"].get_xydata()
        assert abs(_cross(line[-1] - line[0], p["B"])) < 1e-9
    # the swing arc is B's circle about C between the rocker's extreme angles
    arc = out["swing_arc"].get_xydata()
    np.testing.assert_allclose(np.hypot(*(arc - [CRANK_ROCKER.g, 0]).T), CRANK_ROCKER.b,
                               rtol=1e-12)
    np.testing.assert_allclose(arc[0], out["points"]["folded"]["B"], atol=1e-12)
    np.testing.assert_allclose(arc[-1], out["points"]["extended"]["B"], atol=1e-12)
    assert out["points"]["swing"] == (lib["folded"].psi, lib["extended"].psi)
    texts = {t.get_text() for t in out["labels"].values()}
    assert {r"extended: $|OB| = h + a$", r"folded: $|OB| = |h - a|$", r"$\Delta\psi$"} <= texts


@pytest.mark.parametrize("lb", WITH_DEAD_POINTS, ids=["triple-rocker", "double-rocker",
                                                       "rocker-crank"])
def test_the_dead_point_drawn_has_coupler_and_rocker_in_line(lb):
    out = sp.draw_dead_point(_ax(), lb)
    p = out["points"]
    assert p["theta"] == max(fourbar.dead_points(lb))
    _same_as_lib(p, lb)
    assert abs(_cross(p["B"] - p["A"], p["B"] - p["C"])) < 1e-10
    assert abs(math.sin(p["theta"] + p["phi"] - p["psi"])) < 1e-6
    assert min(p["mu"], math.pi - p["mu"]) < 1e-6
    label = out["labels"]["mu"].get_text()
    assert label == (r"$\mu = \pi$" if p["mu"] > 1 else r"$\mu = 0$")


def test_bad_input_is_refused_naming_the_parameter_and_the_range():
    with pytest.raises(ValueError, match=r"theta = 3\.0 is outside the range where this linkage "
                                         r"assembles: θ ∈ \[-1\.55"):
        sp.draw_transmission_angle(_ax(), sp.TRIPLE_ROCKER, 3.0)
    with pytest.raises(ValueError, match=r"theta = nan is outside"):
        sp.draw_transmission_angle(_ax(), CRANK_ROCKER, float("nan"))
    with pytest.raises(ValueError, match="theta must be a real crank angle"):
        sp.draw_transmission_angle(_ax(), CRANK_ROCKER, "one")
    with pytest.raises(ValueError, match=r"crank-rocker.*has no dead point.*draw_dead_point needs"):
        sp.draw_dead_point(_ax(), CRANK_ROCKER)
    with pytest.raises(ValueError, match="draw_limit_positions needs both"):
        sp.draw_limit_positions(_ax(), sp.TRIPLE_ROCKER)
    with pytest.raises(TypeError, match="expected a FourBar"):
        sp.draw_dead_point(_ax(), (2.0, 2.0, 2.0, 3.5))


def _texts(ax):
    return [t for t in ax.findobj(Text) if t.get_text() and t.get_visible() and t is not ax.title]


def test_the_figure_is_labelled_and_nothing_leaves_its_axes():
    plt.close("all")
    fig = sp.special_positions_figure()
    assert plt.get_fignums() == []  # built without pyplot
    renderer = FigureCanvasAgg(fig).get_renderer()
    assert [ax.get_title() for ax in fig.axes] == ["transmission angle", "limit positions",
                                                   "a dead point"]
    labels = [{t.get_text() for t in _texts(ax)} for ax in fig.axes]
    assert {r"$\mu$", "$A$", "$B$", "$O$", "$C$"} <= labels[0]
    assert {r"$\Delta\psi$", "$O$", "$C$"} <= labels[1]
    assert {r"$\mu = \pi$", "$A$", "$B$"} <= labels[2]
    for ax in fig.axes:
        box = ax.get_window_extent(renderer)
        for artist in [*_texts(ax), *ax.lines, *ax.patches]:
            extent = artist.get_window_extent(renderer)
            assert box.x0 - 1 <= extent.x0 and extent.x1 <= box.x1 + 1, artist
            assert box.y0 - 1 <= extent.y0 and extent.y1 <= box.y1 + 1, artist
    assert fig._repr_png_().startswith(b"\x89PNG")
