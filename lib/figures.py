"""The drawings of the two homework systems, redrawn from code.

The homework's original figures are missing, so the book draws them here:

- :func:`exercise1_figure` (exercise 1): two point masses m1 at q1 and m2 at
  q2 = q1 + h (cos θ, sin θ), joined by a massless rigid rod of length h, with
  external forces f1, f2 and gravity.
- :func:`fourbar_figure` (exercise 2): a four-bar linkage with ground pivots
  O = (0, 0) and C = (g, 0). Crank OA has length a at angle θ from the x-axis;
  coupler AB has length h at angle φ measured at A from the extension of the
  crank (absolute angle θ + φ); rocker CB has length b at absolute angle ψ.
  The actuation torque τ acts on the crank at O.

Conventions: lengths in metres (drawn to scale), angles counter-clockwise
positive (an arc's arrowhead points from the reference line to the link, so a
clockwise arrow means a negative angle, as φ is in the default four-bar), gravity
along −y. Twists and wrenches do not appear in the drawings.

Every ``draw_*`` function draws onto a given Axes and returns a dict of the
artists it made plus, under ``"points"``, the computed points (the tests read
them). The ``*_figure`` functions build a :class:`matplotlib.figure.Figure`
directly, not through pyplot, so a notebook cell shows the figure exactly once.
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Wedge
from matplotlib.path import Path

INK = "#1a1a1a"  # links, masses, labels
GREY = "#555555"  # thin construction lines: position vectors, references, dimensions
ACCENT = "#c0392b"  # the one accent colour: applied forces and torques
FONTSIZE = 15
WIDTH_IN = 6.0  # figure width in inches; at 100 dpi the PNG is 600 px wide
THETA_EX1 = np.radians(60)  # rod angle of exercise 1 (60° keeps O, q1, q2 well apart)
THETA_FOURBAR = np.radians(60)  # crank angle of the four-bar drawing


def _unit(angle: float) -> np.ndarray:
    """Unit vector at ``angle`` (radians, counter-clockwise from +x)."""
    return np.array([np.cos(angle), np.sin(angle)])


def _perp(v: np.ndarray) -> np.ndarray:
    """``v`` turned by +90°, normalised (the left-hand normal of a direction)."""
    v = np.asarray(v, dtype=float)
    return np.array([-v[1], v[0]]) / np.hypot(*v)


def _label(ax, xy, text: str, **kw):
    """Centred mathtext label at ``xy``; centring makes offsets mean the label's middle."""
    kw = {"ha": "center", "va": "center", "fontsize": FONTSIZE, "color": INK, **kw}
    return ax.text(xy[0], xy[1], text, **kw)


def _arrow(ax, tail, head, *, color=GREY, lw=1.2, scale=12, style="-|>", zorder=3):
    """Straight arrow from ``tail`` to ``head`` (data coordinates, no shrinking)."""
    arrow = FancyArrowPatch(
        tuple(tail), tuple(head), arrowstyle=style, mutation_scale=scale,
        color=color, lw=lw, shrinkA=0, shrinkB=0, zorder=zorder,
    )
    ax.add_patch(arrow)
    return arrow


def _arc_points(center, radius: float, start: float, end: float) -> np.ndarray:
    """Points of the arc from angle ``start`` to ``end`` (either direction) about ``center``."""
    t = np.linspace(start, end, max(8, int(abs(end - start) * 40)))
    return np.asarray(center) + radius * np.column_stack([np.cos(t), np.sin(t)])


def _angle_arc(ax, center, radius, start, end, label, *, label_radius=None, color=GREY):
    """Angle mark: an arc about ``center`` from angle ``start`` to ``end`` with its label.

    The arrowhead sits at ``end`` (the link), so the arc reads "measured from the
    reference to the link" and its sense shows the sign. The label goes at the
    mid-angle, just outside the arc, where it lies between the two rays.
    """
    pts = _arc_points(center, radius, start, end)
    arc = FancyArrowPatch(
        path=Path(pts), arrowstyle="-|>", mutation_scale=9, color=color, lw=1.0, zorder=3
    )
    ax.add_patch(arc)
    r = radius + 0.16 if label_radius is None else label_radius
    text = _label(ax, np.asarray(center) + r * _unit(0.5 * (start + end)), label)
    return arc, text


def _force_arrow(ax, tail, vector, label, *, color=ACCENT, label_gap=0.17):
    """Force arrow from its point of application ``tail`` along ``vector``, labelled
    just beyond the tip (on the line of action, so the label never sits on the arrow)."""
    tail = np.asarray(tail, dtype=float)
    head = tail + np.asarray(vector, dtype=float)
    arrow = _arrow(ax, tail, head, color=color, lw=2.0, scale=16, zorder=4)
    direction = np.asarray(vector) / np.hypot(*vector)
    text = _label(ax, head + label_gap * direction, label, color=color)
    return arrow, text


def _gravity_arrow(ax, tail, label, *, length=0.6):
    """Downward gravity arrow (gravity is along −y) with its label to the right."""
    tail = np.asarray(tail, dtype=float)
    head = tail - [0.0, length]
    arrow = _arrow(ax, tail, head, color=INK, lw=1.6, scale=14)
    text = _label(ax, tail - [-0.14, 0.5 * length], label)
    return arrow, text


def _torque_arrow(ax, center, radius, start, end, label, *, color=ACCENT):
    """Curved torque arrow about ``center`` from angle ``start`` to ``end``
    (``end > start`` draws a counter-clockwise, i.e. positive, torque); labelled
    outside the arc at its mid-angle."""
    pts = _arc_points(center, radius, start, end)
    arrow = FancyArrowPatch(
        path=Path(pts), arrowstyle="-|>", mutation_scale=16, color=color, lw=2.0, zorder=4
    )
    ax.add_patch(arrow)
    text = _label(
        ax, np.asarray(center) + (radius + 0.17) * _unit(0.5 * (start + end)), label, color=color
    )
    return arrow, text


def _ground(ax, point, *, size=0.13):
    """Ground symbol under a pin at ``point``: a triangle hanging from the pin onto a
    hatched base line (the hatching marks the fixed side)."""
    x, y = point
    base = y - 1.5 * size
    tri = Polygon(
        [(x, y), (x - size, base), (x + size, base)], closed=True,
        facecolor="white", edgecolor=INK, lw=1.2, zorder=2,
    )
    ax.add_patch(tri)
    half = 1.7 * size
    artists = [tri, *ax.plot([x - half, x + half], [base, base], color=INK, lw=1.4, zorder=2)]
    step = 0.4 * size
    for x0 in np.arange(x - half + step, x + half + 1e-9, step):
        artists += ax.plot([x0, x0 - step], [base, base - step], color=INK, lw=0.9, zorder=2)
    return artists


def _pin(ax, point, *, radius=0.055):
    """Revolute joint: a small open circle drawn above the links it joins."""
    pin = Circle(point, radius, facecolor="white", edgecolor=INK, lw=1.5, zorder=6)
    ax.add_patch(pin)
    return pin


def _com(ax, point, *, radius=0.07):
    """Centre-of-mass symbol: a circle with two opposite quarters filled."""
    artists = [Circle(point, radius, facecolor="white", edgecolor=INK, lw=1.0, zorder=6)]
    artists += [
        Wedge(point, radius, t, t + 90, facecolor=INK, edgecolor=INK, lw=0, zorder=6)
        for t in (0, 180)
    ]
    for artist in artists:
        ax.add_patch(artist)
    return artists


def _link(ax, p, q, *, gid):
    """A rigid link from ``p`` to ``q``: a thick line (one Line2D, tagged ``gid``)."""
    (line,) = ax.plot(
        [p[0], q[0]], [p[1], q[1]], color=INK, lw=4.0, solid_capstyle="round", zorder=5, gid=gid
    )
    return line


def _length_label(ax, p, q, label, *, side=1.0, gap=0.2):
    """Length label at the middle of segment pq, offset ``gap`` perpendicular to it;
    ``side=+1`` is the left of p→q, ``-1`` the right."""
    mid = 0.5 * (np.asarray(p) + np.asarray(q))
    return _label(ax, mid + side * gap * _perp(np.asarray(q) - np.asarray(p)), label)


def _point_label(ax, point, neighbours, text, *, gap=0.22):
    """Label ``point`` on the side away from the links running to ``neighbours``
    (opposite the bisector of their directions), where nothing else is drawn."""
    point = np.asarray(point, dtype=float)
    bisector = sum((n - point) / np.hypot(*(n - point)) for n in map(np.asarray, neighbours))
    return _label(ax, point - gap * bisector / np.hypot(*bisector), text)


def _frame(ax, points, margin=0.15):
    """Fit the view to ``points`` (patches and texts do not autoscale), equal aspect,
    no axes box or ticks: the drawings carry their own axes."""
    pts = np.asarray(points, dtype=float)
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_axis_off()


def draw_exercise1(ax, *, q1=(1.8, 0.8), h=2.0, theta=THETA_EX1) -> dict:
    """Draw exercise 1: point masses m1 at q1 and m2 at q2 = q1 + h (cos θ, sin θ),
    joined by a rigid massless rod, with forces f1, f2, gravity g and world axes at O.

    Returns the artists by name, and under ``"points"`` the points O, q1, q2.
    """
    if not h > 0:
        raise ValueError(f"rod length h must be positive, got h={h}")
    q1 = np.asarray(q1, dtype=float)
    q2 = q1 + h * _unit(theta)
    o = np.zeros(2)
    rod_dir = _unit(theta)
    mass_r = 0.09
    out: dict = {"points": {"O": o, "q1": q1, "q2": q2}}

    # World axes, long enough to pass both masses so the frame reads as the plane.
    x_len = max(q1[0], q2[0]) + 0.7
    y_len = max(q1[1], q2[1]) + 0.5
    out["x_axis"] = _arrow(ax, o, (x_len, 0), color=INK, lw=1.3, scale=14)
    out["y_axis"] = _arrow(ax, o, (0, y_len), color=INK, lw=1.3, scale=14)
    _label(ax, (x_len, -0.17), "$x$")
    _label(ax, (-0.17, y_len), "$y$")
    _label(ax, (-0.16, -0.16), "$O$")

    # Position vectors stop at the rim of the mass so their heads stay visible.
    for name, q, side in (("q_1", q1, -1.0), ("q_2", q2, 1.0)):
        tip = q - mass_r * q / np.hypot(*q)
        out[f"vec_{name}"] = _arrow(ax, o, tip, lw=1.1, scale=11)
        # q1 labelled below its vector, q2 above: both outside the triangle O q1 q2.
        _length_label(ax, o, q, f"${name}$", side=side, gap=0.17)

    out["rod"] = _link(ax, q1, q2, gid="rod")
    _length_label(ax, q1, q2, "$h$", side=-1.0)  # right of the rod: clear of the q2 vector

    # θ: dashed horizontal through q1, arc from it to the rod.
    ax.plot([q1[0], q1[0] + 0.75], [q1[1], q1[1]], ls="--", color=GREY, lw=1.0, zorder=1)
    _angle_arc(ax, q1, 0.45, 0.0, theta, r"$\theta$", label_radius=0.62)

    for q in (q1, q2):
        ax.add_patch(Circle(q, mass_r, facecolor=INK, edgecolor=INK, zorder=7))
    # Mass labels to the left of the rod: m1 between the rod and the q2 vector, m2
    # above-left of its mass, away from f2.
    _label(ax, q1 + 0.28 * _perp(rod_dir), "$m_1$")
    _label(ax, q2 + 0.14 * rod_dir + 0.22 * _perp(rod_dir), "$m_2$")

    # Arbitrary force directions, chosen to point away from everything else.
    f1 = 0.7 * _unit(np.radians(-40))
    f2 = 0.7 * _unit(np.radians(10))
    out["f1"], _ = _force_arrow(ax, q1 + mass_r * f1 / 0.7, f1, "$f_1$")
    out["f2"], _ = _force_arrow(ax, q2 + mass_r * f2 / 0.7, f2, "$f_2$")

    # Gravity in the empty upper-left region between the y-axis and the q2 vector.
    g_tail = np.array([0.45, y_len - 0.1])
    out["gravity"], _ = _gravity_arrow(ax, g_tail, "$g$")

    _frame(ax, [o, (x_len + 0.05, 0), (0, y_len + 0.05), (-0.3, -0.3),
                q1 + f1 + 0.3 * f1 / 0.7, q2 + f2 + 0.3 * f2 / 0.7])
    return out


def _circle_intersection(p, r_p, q, r_q) -> np.ndarray:
    """Intersection of the circle of radius ``r_p`` about ``p`` with that of radius
    ``r_q`` about ``q``, taking the one to the LEFT of p→q.

    For the four-bar (p = A, q = C) the left point B has cross(B − A, B − C) > 0,
    i.e. sin(ψ − θ − φ) > 0: the "open" assembly. This is only what the drawing
    needs; lib/fourbar.py (to be written) will own the linkage kinematics.
    Raises ValueError when the circles do not meet.
    """
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    d = np.hypot(*(q - p))
    if d == 0 or not abs(r_p - r_q) <= d <= r_p + r_q:
        raise ValueError(
            f"circles do not intersect: distance {d:.6g} is outside "
            f"[|r_p-r_q|, r_p+r_q] = [{abs(r_p - r_q):.6g}, {r_p + r_q:.6g}]"
        )
    u = (q - p) / d
    along = (r_p**2 - r_q**2 + d**2) / (2 * d)  # distance from p to the chord's midpoint
    across = np.sqrt(max(r_p**2 - along**2, 0.0))  # half the chord (0 when tangent)
    return p + along * u + across * _perp(u)


def draw_fourbar(ax, *, a=1.0, h=2.6, b=2.0, g=3.0, theta=THETA_FOURBAR) -> dict:
    """Draw exercise 2: the four-bar linkage O-A-B-C in its open assembly at crank angle θ.

    Returns the artists by name (``"crank"``, ``"coupler"``, ``"rocker"`` are the
    link Line2Ds) and under ``"points"`` O, A, B, C and the angles theta, phi, psi.
    """
    for name, value in (("a", a), ("h", h), ("b", b), ("g", g)):
        if not value > 0:
            raise ValueError(f"link length {name} must be positive, got {name}={value}")
    o, c = np.zeros(2), np.array([g, 0.0])
    pa = a * _unit(theta)
    d = np.hypot(*(c - pa))
    if d == 0 or not abs(h - b) <= d <= h + b:
        raise ValueError(
            f"cannot assemble at theta={np.degrees(theta):.6g}°: |AC|={d:.6g} is outside "
            f"[|h-b|, h+b] = [{abs(h - b):.6g}, {h + b:.6g}]"
        )
    pb = _circle_intersection(pa, h, c, b)
    assert abs(np.hypot(*(pb - pa)) - h) < 1e-12, "|AB| != h"
    assert abs(np.hypot(*(pb - c)) - b) < 1e-12, "|CB| != b"
    coupler_angle = np.arctan2(*(pb - pa)[::-1])  # θ + φ
    phi = (coupler_angle - theta + np.pi) % (2 * np.pi) - np.pi  # wrapped to [-π, π)
    psi = np.arctan2(*(pb - c)[::-1])
    out: dict = {
        "points": {"O": o, "A": pa, "B": pb, "C": c, "theta": theta, "phi": phi, "psi": psi}
    }

    out["crank"] = _link(ax, o, pa, gid="crank")
    out["coupler"] = _link(ax, pa, pb, gid="coupler")
    out["rocker"] = _link(ax, c, pb, gid="rocker")
    for p in (o, c):
        _ground(ax, p)
    for p in (o, pa, pb, c):
        _pin(ax, p)

    # Centres of mass at the link midpoints; length labels on the outer side of each
    # link, mass labels on the inner side, so the two never meet.
    for i, (p, q, length, side) in enumerate(
        ((o, pa, "$a$", 1.0), (pa, pb, "$h$", 1.0), (c, pb, "$b$", -1.0)), start=1
    ):
        _com(ax, 0.5 * (p + q))
        _length_label(ax, p, q, length, side=side, gap=0.2)
        if i > 1:  # m1 would crowd the angle marks at O; the crank's mass reads from m2, m3
            _length_label(ax, p, q, f"$m_{i}$", side=-side, gap=0.24)

    # θ at O, from a dashed x-direction reference to the crank.
    ax.plot([0, 0.7], [0, 0], ls="--", color=GREY, lw=1.0, zorder=1)
    _angle_arc(ax, o, 0.32, 0.0, theta, r"$\theta$", label_radius=0.48)
    # φ at A, from the dashed extension of the crank to the coupler.
    ext = pa + 0.75 * _unit(theta)
    ax.plot([pa[0], ext[0]], [pa[1], ext[1]], ls="--", color=GREY, lw=1.0, zorder=1)
    _angle_arc(ax, pa, 0.48, theta, theta + phi, r"$\phi$", label_radius=0.66)
    # ψ at C, from a dashed horizontal to the rocker.
    ax.plot([g, g + 0.7], [0, 0], ls="--", color=GREY, lw=1.0, zorder=1)
    _angle_arc(ax, c, 0.32, 0.0, psi, r"$\psi$", label_radius=0.48)

    # τ: counter-clockwise on the crank, drawn on the empty left side of O.
    out["torque"], _ = _torque_arrow(ax, o, 0.5, np.radians(115), np.radians(225), r"$\tau$")

    # Ground length g as a dimension line below the ground symbols.
    y_dim = -0.5
    for x in (0.0, g):
        ax.plot([x, x], [-0.3, y_dim - 0.1], color=GREY, lw=0.8, zorder=1)
    out["dimension_g"] = _arrow(ax, (0, y_dim), (g, y_dim), style="<|-|>", lw=1.0, scale=11)
    _label(ax, (0.5 * g, y_dim - 0.17), "$g$")

    # Gravity is capital G here (g is the ground length), in the empty upper left.
    top = max(pa[1], pb[1])
    out["gravity"], _ = _gravity_arrow(ax, (-0.45, top), "$G$")

    # Point labels: A and B outside the angle between the two links that meet there.
    _label(ax, (-0.2, 0.12), "$O$")
    _point_label(ax, pa, (o, pb), "$A$")
    _point_label(ax, pb, (pa, c), "$B$")
    _label(ax, (g - 0.2, 0.12), "$C$")

    _frame(ax, [o, c, pa, pb, (-0.75, -0.75), (g + 0.75, 0), (-0.45, top + 0.1),
                pb + np.array([0.35, 0.3])])
    return out


class DrawingFigure(Figure):
    """A Figure that displays itself in Jupyter (as SVG, and PNG for frontends without SVG).

    A plain Figure made without pyplot has no display formatter until something activates the
    inline backend, and would show as the text "<Figure size ...>". The SVG keeps the line
    drawing sharp at any zoom in the HTML book.
    """

    def _render(self, fmt: str):
        buffer = io.BytesIO()
        self.savefig(buffer, format=fmt, facecolor=self.get_facecolor())
        return buffer.getvalue()

    def _repr_svg_(self) -> str:
        return self._render("svg").decode()

    def _repr_png_(self) -> bytes:
        return self._render("png")


def _figure(draw, **kw) -> Figure:
    """A white Figure, WIDTH_IN wide, whose one Axes holds ``draw(ax, **kw)`` and fills
    the figure at the drawing's aspect ratio (so the PNG has no empty bands).

    Built with :class:`Figure`, not pyplot: nothing is registered with pyplot, so a
    notebook shows the returned figure once (as the cell's value or via display()).
    """
    fig = DrawingFigure(figsize=(WIDTH_IN, WIDTH_IN), dpi=100, facecolor="white")
    ax = fig.add_axes((0, 0, 1, 1))
    draw(ax, **kw)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    fig.set_size_inches(WIDTH_IN, WIDTH_IN * (y1 - y0) / (x1 - x0))
    return fig


def exercise1_figure(**kw) -> Figure:
    """Figure of exercise 1; keywords go to :func:`draw_exercise1`."""
    return _figure(draw_exercise1, **kw)


def fourbar_figure(**kw) -> Figure:
    """Figure of exercise 2; keywords go to :func:`draw_fourbar`."""
    return _figure(draw_fourbar, **kw)
