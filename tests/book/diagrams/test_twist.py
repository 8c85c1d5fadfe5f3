"""Tests of lib/book/diagrams/twist.py: the drawn velocities are lib's and obey rigid-body
kinematics, the labels are there and inside the axes, and bad input is refused by name."""

import itertools

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

from lib import planar
from lib.book.diagrams import twist

RNG = np.random.default_rng(14)
LABELS = {"$q$", "$O$", r"$\dot q$", "$v$", r"$\omega$", r"$\omega J q$", "$x$", "$y$"}


def _draw(**kw):
    ax = Figure().add_subplot()
    return ax, twist.draw_twist(ax, **kw)


def _ends(arrow):
    """Tail and head of a straight arrow as drawn (its path starts at the tail, and its second
    vertex is the midpoint of the shaft)."""
    vertices = arrow.get_path().vertices
    return vertices[0], 2 * vertices[1] - vertices[0]


def _states(n=20):
    for _ in range(n):
        q = RNG.uniform(0.6, 2.0, 2) * RNG.choice([-1, 1], 2)
        yield {"q": q, "theta": RNG.uniform(-np.pi, np.pi), "q_dot": RNG.normal(size=2),
               "omega": RNG.uniform(0.2, 1.5) * RNG.choice([-1, 1])}


def test_the_drawn_arrows_are_libs_velocities():
    for state in _states():
        ax, out = _draw(**state)
        V = planar.twist_from_point_velocity(state["q"], state["q_dot"], state["omega"])
        expected = {"q_dot": (state["q"], planar.point_velocity(V, state["q"])),
                    "v": ((0.0, 0.0), V[:2]),
                    "v_at_q": (state["q"], V[:2])}
        for name, (tail, velocity) in expected.items():
            drawn = out["vectors"][name]
            np.testing.assert_allclose(drawn["tail"], tail, atol=1e-12)
            np.testing.assert_allclose(drawn["velocity"], velocity, atol=1e-12)
            assert out[name] in ax.patches
            a, b = _ends(out[name])
            np.testing.assert_allclose(a, tail, atol=1e-12)
            np.testing.assert_allclose(b, np.asarray(tail) + out["scale"] * velocity, atol=1e-12)


def test_every_body_point_moves_as_rigid_body_kinematics_says():
    # Independently of lib: move the body rigidly for a short time dt — q along q̇, everything
    # turned by ω dt about q — and difference the positions of q, of the rod's end and of the
    # body point that was at O. Each must move with v + ω J p (v, ω as drawn).
    dt = 1e-6
    for state in _states():
        _, out = _draw(**state)
        q, q_dot, w = state["q"], state["q_dot"], state["omega"]
        v = out["vectors"]["v"]["velocity"]

        def moved(p, h, q=q, q_dot=q_dot, w=w):
            c, s = np.cos(w * h), np.sin(w * h)
            return q + h * q_dot + np.array([[c, -s], [s, c]]) @ (p - q)

        for name in ("O", "q", "end"):
            p = out["points"][name]
            by_motion = (moved(p, dt) - moved(p, -dt)) / (2 * dt)
            np.testing.assert_allclose(by_motion, v + w * np.array([-p[1], p[0]]), atol=1e-8)
        # the point at O moves with v; q with q̇; and q̇ = v + ω J q, as the parallelogram shows
        np.testing.assert_allclose((moved(np.zeros(2), dt) - moved(np.zeros(2), -dt)) / (2 * dt),
                                   v, atol=1e-8)
        vec = out["vectors"]
        np.testing.assert_allclose(vec["q_dot"]["velocity"], q_dot, atol=1e-12)
        np.testing.assert_allclose(vec["omega_Jq"]["velocity"], w * np.array([-q[1], q[0]]),
                                   atol=1e-12)
        np.testing.assert_allclose(vec["omega_Jq"]["tail"] + out["scale"]
                                   * vec["omega_Jq"]["velocity"],
                                   q + out["scale"] * q_dot, atol=1e-12)


def test_the_points_and_the_rod_are_where_they_are_said_to_be():
    ax, out = _draw(q=(1.0, 2.0), theta=0.3, length=1.2)
    rod = out["rod"]
    assert rod in ax.lines
    a, b = np.asarray(rod.get_xydata())
    np.testing.assert_allclose(a, (1.0, 2.0))
    np.testing.assert_allclose(b, (1.0 + 1.2 * np.cos(0.3), 2.0 + 1.2 * np.sin(0.3)))
    np.testing.assert_allclose(out["points"]["end"], b)


def test_the_omega_arc_turns_with_the_sign_of_omega():
    for sign in (1, -1):
        _, out = _draw(omega=0.8 * sign)
        vertices = out["omega"].get_path().vertices
        centre = out["points"]["end"]
        a, b = vertices[0] - centre, vertices[1] - centre
        assert np.sign(a[0] * b[1] - a[1] * b[0]) == sign


def test_every_label_is_drawn():
    fig = twist.twist_figure()
    texts = {t.get_text() for t in fig.axes[0].findobj(Text) if t.get_text()}
    assert texts >= LABELS, f"missing labels: {sorted(LABELS - texts)}"


def test_a_body_turning_about_the_origin_has_v_zero():
    _, out = _draw(q=(1.0, 0.5), q_dot=(-0.5, 1.0), omega=1.0)  # q̇ = ω J q
    np.testing.assert_allclose(out["vectors"]["v"]["velocity"], (0.0, 0.0), atol=1e-15)
    assert all(np.all(np.isfinite(t.get_position())) for t in out["labels"])


@pytest.mark.parametrize("state", [{}, {"q": (1.0, 0.5), "q_dot": (-0.5, 1.0), "omega": 1.0},
                                   *itertools.islice(_states(), 6)])
def test_nothing_is_outside_the_axes(state):
    fig = twist.twist_figure(**state)
    ax = fig.axes[0]
    renderer = FigureCanvasAgg(fig).get_renderer()
    inside = ax.get_window_extent(renderer)
    for artist in [*ax.patches, *ax.lines, *[t for t in ax.texts if t.get_text()]]:
        box = artist.get_window_extent(renderer)
        assert inside.x0 - 1 <= box.x0 and box.x1 <= inside.x1 + 1, artist
        assert inside.y0 - 1 <= box.y0 and box.y1 <= inside.y1 + 1, artist


def test_labels_do_not_overlap_in_the_default_figure():
    fig = twist.twist_figure()
    renderer = FigureCanvasAgg(fig).get_renderer()
    boxes = {t.get_text(): t.get_window_extent(renderer)
             for t in fig.axes[0].texts if t.get_text()}
    for (s, p), (t, r) in itertools.combinations(boxes.items(), 2):
        assert not p.overlaps(r), f"labels {s} and {t} overlap"


def test_figure_is_built_without_pyplot_and_renders():
    plt.close("all")
    fig = twist.twist_figure()
    assert isinstance(fig, Figure) and plt.get_fignums() == []
    assert fig._repr_png_().startswith(b"\x89PNG")
    width, height = fig.get_size_inches() * fig.dpi
    assert 550 <= width <= 700 and 200 <= height <= 700


@pytest.mark.parametrize(("kw", "message"), [
    ({"q": (0.1, 0.2)}, r"q must be at least 0\.5 m from the origin"),
    ({"q": (1.0, 2.0, 3.0)}, "q must have 2 components"),
    ({"q_dot": (np.nan, 0.0)}, "q_dot must be finite"),
    ({"length": 0.0}, r"length must be positive and finite, got length=0\.0"),
    ({"scale": -1.0}, r"scale must be positive and finite, got scale=-1\.0"),
    ({"omega": 0.0}, "omega must be non-zero"),
    ({"theta": np.inf}, "theta must be finite"),
])
def test_bad_input_names_the_parameter_and_its_range(kw, message):
    with pytest.raises(ValueError, match=message):
        _draw(**kw)
