"""Drawing primitives shared by every figure of the book: ink, arrows, angle arcs, pins,
ground hatching, links, centres of mass, and the figure that displays itself in Jupyter.

Conventions: data coordinates in metres (drawings are to scale), angles counter-clockwise
positive from +x, gravity along −y. Each primitive draws onto a given Axes and returns the
artists it made, so that tests can read them.

>>> from matplotlib.figure import Figure
>>> ax = Figure().add_subplot()
>>> pin(ax, (0.0, 0.0)).get_radius()
0.055
>>> [float(x) for x in perp([0.0, 2.0])]   # +90°: from +y to −x
[-1.0, 0.0]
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


def unit(angle: float) -> np.ndarray:
    """Unit vector at ``angle`` (radians, counter-clockwise from +x)."""
    return np.array([np.cos(angle), np.sin(angle)])


def perp(v: np.ndarray) -> np.ndarray:
    """``v`` turned by +90°, normalised (the left-hand normal of a direction)."""
    v = np.asarray(v, dtype=float)
    return np.array([-v[1], v[0]]) / np.hypot(*v)


def place_label(ax, xy, text: str, **kw):
    """Centred mathtext label at ``xy``; centring makes offsets mean the label's middle."""
    kw = {"ha": "center", "va": "center", "fontsize": FONTSIZE, "color": INK, **kw}
    return ax.text(xy[0], xy[1], text, **kw)


def straight_arrow(ax, tail, head, *, color=GREY, lw=1.2, scale=12, style="-|>", zorder=3):
    """Straight arrow from ``tail`` to ``head`` (data coordinates, no shrinking)."""
    arrow = FancyArrowPatch(
        tuple(tail), tuple(head), arrowstyle=style, mutation_scale=scale,
        color=color, lw=lw, shrinkA=0, shrinkB=0, zorder=zorder,
    )
    ax.add_patch(arrow)
    return arrow


def arc_points(center, radius: float, start: float, end: float) -> np.ndarray:
    """Points of the arc from angle ``start`` to ``end`` (either direction) about ``center``."""
    t = np.linspace(start, end, max(8, int(abs(end - start) * 40)))
    return np.asarray(center) + radius * np.column_stack([np.cos(t), np.sin(t)])


def angle_arc(ax, center, radius, start, end, label, *, label_radius=None, color=GREY):
    """Angle mark: an arc about ``center`` from angle ``start`` to ``end`` with its label.

    The arrowhead sits at ``end`` (the link), so the arc reads "measured from the
    reference to the link" and its sense shows the sign. The label goes at the
    mid-angle, just outside the arc, where it lies between the two rays.
    """
    pts = arc_points(center, radius, start, end)
    arc = FancyArrowPatch(
        path=Path(pts), arrowstyle="-|>", mutation_scale=9, color=color, lw=1.0, zorder=3
    )
    ax.add_patch(arc)
    r = radius + 0.16 if label_radius is None else label_radius
    text = place_label(ax, np.asarray(center) + r * unit(0.5 * (start + end)), label)
    return arc, text


def force_arrow(ax, tail, vector, label, *, color=ACCENT, label_gap=0.17):
    """Force arrow from its point of application ``tail`` along ``vector``, labelled
    just beyond the tip (on the line of action, so the label never sits on the arrow)."""
    tail = np.asarray(tail, dtype=float)
    head = tail + np.asarray(vector, dtype=float)
    arrow = straight_arrow(ax, tail, head, color=color, lw=2.0, scale=16, zorder=4)
    direction = np.asarray(vector) / np.hypot(*vector)
    text = place_label(ax, head + label_gap * direction, label, color=color)
    return arrow, text


def gravity_arrow(ax, tail, label, *, length=0.6):
    """Downward gravity arrow (gravity is along −y) with its label to the right."""
    tail = np.asarray(tail, dtype=float)
    head = tail - [0.0, length]
    arrow = straight_arrow(ax, tail, head, color=INK, lw=1.6, scale=14)
    text = place_label(ax, tail - [-0.14, 0.5 * length], label)
    return arrow, text


def torque_arrow(ax, center, radius, start, end, label, *, color=ACCENT):
    """Curved torque arrow about ``center`` from angle ``start`` to ``end``
    (``end > start`` draws a counter-clockwise, i.e. positive, torque); labelled
    outside the arc at its mid-angle."""
    pts = arc_points(center, radius, start, end)
    arrow = FancyArrowPatch(
        path=Path(pts), arrowstyle="-|>", mutation_scale=16, color=color, lw=2.0, zorder=4
    )
    ax.add_patch(arrow)
    text = place_label(
        ax, np.asarray(center) + (radius + 0.17) * unit(0.5 * (start + end)), label, color=color
    )
    return arrow, text


def ground(ax, point, *, size=0.13):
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


def pin(ax, point, *, radius=0.055):
    """Revolute joint: a small open circle drawn above the links it joins."""
    circle = Circle(point, radius, facecolor="white", edgecolor=INK, lw=1.5, zorder=6)
    ax.add_patch(circle)
    return circle


def com(ax, point, *, radius=0.07):
    """Centre-of-mass symbol: a circle with two opposite quarters filled."""
    artists = [Circle(point, radius, facecolor="white", edgecolor=INK, lw=1.0, zorder=6)]
    artists += [
        Wedge(point, radius, t, t + 90, facecolor=INK, edgecolor=INK, lw=0, zorder=6)
        for t in (0, 180)
    ]
    for artist in artists:
        ax.add_patch(artist)
    return artists


def link(ax, p, q, *, gid):
    """A rigid link from ``p`` to ``q``: a thick line (one Line2D, tagged ``gid``)."""
    (line,) = ax.plot(
        [p[0], q[0]], [p[1], q[1]], color=INK, lw=4.0, solid_capstyle="round", zorder=5, gid=gid
    )
    return line


def length_label(ax, p, q, label, *, side=1.0, gap=0.2):
    """Length label at the middle of segment pq, offset ``gap`` perpendicular to it;
    ``side=+1`` is the left of p→q, ``-1`` the right."""
    mid = 0.5 * (np.asarray(p) + np.asarray(q))
    return place_label(ax, mid + side * gap * perp(np.asarray(q) - np.asarray(p)), label)


def point_label(ax, point, neighbours, text, *, gap=0.22):
    """Label ``point`` on the side away from the links running to ``neighbours``
    (opposite the bisector of their directions), where nothing else is drawn."""
    point = np.asarray(point, dtype=float)
    bisector = sum((n - point) / np.hypot(*(n - point)) for n in map(np.asarray, neighbours))
    return place_label(ax, point - gap * bisector / np.hypot(*bisector), text)


def frame(ax, points, margin=0.15):
    """Fit the view to ``points`` (patches and texts do not autoscale), equal aspect,
    no axes box or ticks: the drawings carry their own axes."""
    pts = np.asarray(points, dtype=float)
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_axis_off()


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


def figure(draw, **kw) -> Figure:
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
