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
them). The ``*figure`` functions build a :class:`matplotlib.figure.Figure`
directly, not through pyplot, so a notebook cell shows the figure exactly once.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from lib.book.drawing import (
    GREY,
    INK,
    angle_arc,
    com,
    figure,
    force_arrow,
    frame,
    gravity_arrow,
    ground,
    length_label,
    link,
    perp,
    pin,
    place_label,
    point_label,
    straight_arrow,
    torque_arrow,
    unit,
)

THETA_EX1 = np.radians(60)  # rod angle of exercise 1 (60° keeps O, q1, q2 well apart)
THETA_FOURBAR = np.radians(60)  # crank angle of the four-bar drawing


def draw_exercise1(ax, *, q1=(1.8, 0.8), h=2.0, theta=THETA_EX1) -> dict:
    """Draw exercise 1: point masses m1 at q1 and m2 at q2 = q1 + h (cos θ, sin θ),
    joined by a rigid massless rod, with forces f1, f2, gravity g and world axes at O.

    Returns the artists by name, and under ``"points"`` the points O, q1, q2.
    """
    if not h > 0:
        raise ValueError(f"rod length h must be positive, got h={h}")
    q1 = np.asarray(q1, dtype=float)
    q2 = q1 + h * unit(theta)
    o = np.zeros(2)
    rod_dir = unit(theta)
    mass_r = 0.09
    out: dict = {"points": {"O": o, "q1": q1, "q2": q2}}

    # World axes, long enough to pass both masses so the frame reads as the plane.
    x_len = max(q1[0], q2[0]) + 0.7
    y_len = max(q1[1], q2[1]) + 0.5
    out["x_axis"] = straight_arrow(ax, o, (x_len, 0), color=INK, lw=1.3, scale=14)
    out["y_axis"] = straight_arrow(ax, o, (0, y_len), color=INK, lw=1.3, scale=14)
    place_label(ax, (x_len, -0.17), "$x$")
    place_label(ax, (-0.17, y_len), "$y$")
    place_label(ax, (-0.16, -0.16), "$O$")

    # Position vectors stop at the rim of the mass so their heads stay visible.
    for name, q, side in (("q_1", q1, -1.0), ("q_2", q2, 1.0)):
        tip = q - mass_r * q / np.hypot(*q)
        out[f"vec_{name}"] = straight_arrow(ax, o, tip, lw=1.1, scale=11)
        # q1 labelled below its vector, q2 above: both outside the triangle O q1 q2.
        length_label(ax, o, q, f"${name}$", side=side, gap=0.17)

    out["rod"] = link(ax, q1, q2, gid="rod")
    length_label(ax, q1, q2, "$h$", side=-1.0)  # right of the rod: clear of the q2 vector

    # θ: dashed horizontal through q1, arc from it to the rod.
    ax.plot([q1[0], q1[0] + 0.75], [q1[1], q1[1]], ls="--", color=GREY, lw=1.0, zorder=1)
    angle_arc(ax, q1, 0.45, 0.0, theta, r"$\theta$", label_radius=0.62)

    for q in (q1, q2):
        ax.add_patch(Circle(q, mass_r, facecolor=INK, edgecolor=INK, zorder=7))
    # Mass labels to the left of the rod: m1 between the rod and the q2 vector, m2
    # above-left of its mass, away from f2.
    place_label(ax, q1 + 0.28 * perp(rod_dir), "$m_1$")
    place_label(ax, q2 + 0.14 * rod_dir + 0.22 * perp(rod_dir), "$m_2$")

    # Arbitrary force directions, chosen to point away from everything else.
    f1 = 0.7 * unit(np.radians(-40))
    f2 = 0.7 * unit(np.radians(10))
    out["f1"], _ = force_arrow(ax, q1 + mass_r * f1 / 0.7, f1, "$f_1$")
    out["f2"], _ = force_arrow(ax, q2 + mass_r * f2 / 0.7, f2, "$f_2$")

    # Gravity in the empty upper-left region between the y-axis and the q2 vector.
    g_tail = np.array([0.45, y_len - 0.1])
    out["gravity"], _ = gravity_arrow(ax, g_tail, "$g$")

    frame(ax, [o, (x_len + 0.05, 0), (0, y_len + 0.05), (-0.3, -0.3),
                q1 + f1 + 0.3 * f1 / 0.7, q2 + f2 + 0.3 * f2 / 0.7])
    return out


def _circle_intersection(p, r_p, q, r_q) -> np.ndarray:
    """Intersection of the circle of radius ``r_p`` about ``p`` with that of radius
    ``r_q`` about ``q``, taking the one to the LEFT of p→q.

    For the four-bar (p = A, q = C) the left point B has cross(B − A, B − C) > 0,
    i.e. sin(ψ − θ − φ) > 0: the "open" assembly. This is only what the drawing
    needs; the linkage kinematics are lib/fourbar/kinematics.py and lib.fourbar.closure.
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
    return p + along * u + across * perp(u)


def draw_fourbar(ax, *, a=1.0, h=2.6, b=2.0, g=3.0, theta=THETA_FOURBAR) -> dict:
    """Draw exercise 2: the four-bar linkage O-A-B-C in its open assembly at crank angle θ.

    Returns the artists by name (``"crank"``, ``"coupler"``, ``"rocker"`` are the
    link Line2Ds) and under ``"points"`` O, A, B, C and the angles theta, phi, psi.
    """
    for name, value in (("a", a), ("h", h), ("b", b), ("g", g)):
        if not value > 0:
            raise ValueError(f"link length {name} must be positive, got {name}={value}")
    o, c = np.zeros(2), np.array([g, 0.0])
    pa = a * unit(theta)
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

    out["crank"] = link(ax, o, pa, gid="crank")
    out["coupler"] = link(ax, pa, pb, gid="coupler")
    out["rocker"] = link(ax, c, pb, gid="rocker")
    for p in (o, c):
        ground(ax, p)
    for p in (o, pa, pb, c):
        pin(ax, p)

    # Centres of mass at the link midpoints; length labels on the outer side of each
    # link, mass labels on the inner side, so the two never meet.
    for i, (p, q, length, side) in enumerate(
        ((o, pa, "$a$", 1.0), (pa, pb, "$h$", 1.0), (c, pb, "$b$", -1.0)), start=1
    ):
        com(ax, 0.5 * (p + q))
        length_label(ax, p, q, length, side=side, gap=0.2)
        if i > 1:  # m1 would crowd the angle marks at O; the crank's mass reads from m2, m3
            length_label(ax, p, q, f"$m_{i}$", side=-side, gap=0.24)

    # θ at O, from a dashed x-direction reference to the crank.
    ax.plot([0, 0.7], [0, 0], ls="--", color=GREY, lw=1.0, zorder=1)
    angle_arc(ax, o, 0.32, 0.0, theta, r"$\theta$", label_radius=0.48)
    # φ at A, from the dashed extension of the crank to the coupler.
    ext = pa + 0.75 * unit(theta)
    ax.plot([pa[0], ext[0]], [pa[1], ext[1]], ls="--", color=GREY, lw=1.0, zorder=1)
    angle_arc(ax, pa, 0.48, theta, theta + phi, r"$\phi$", label_radius=0.66)
    # ψ at C, from a dashed horizontal to the rocker.
    ax.plot([g, g + 0.7], [0, 0], ls="--", color=GREY, lw=1.0, zorder=1)
    angle_arc(ax, c, 0.32, 0.0, psi, r"$\psi$", label_radius=0.48)

    # τ: counter-clockwise on the crank, drawn on the empty left side of O.
    out["torque"], _ = torque_arrow(ax, o, 0.5, np.radians(115), np.radians(225), r"$\tau$")

    # Ground length g as a dimension line below the ground symbols.
    y_dim = -0.5
    for x in (0.0, g):
        ax.plot([x, x], [-0.3, y_dim - 0.1], color=GREY, lw=0.8, zorder=1)
    out["dimension_g"] = straight_arrow(ax, (0, y_dim), (g, y_dim), style="<|-|>", lw=1.0, scale=11)
    place_label(ax, (0.5 * g, y_dim - 0.17), "$g$")

    # Gravity is capital G here (g is the ground length), in the empty upper left.
    top = max(pa[1], pb[1])
    out["gravity"], _ = gravity_arrow(ax, (-0.45, top), "$G$")

    # Point labels: A and B outside the angle between the two links that meet there.
    place_label(ax, (-0.2, 0.12), "$O$")
    point_label(ax, pa, (o, pb), "$A$")
    point_label(ax, pb, (pa, c), "$B$")
    place_label(ax, (g - 0.2, 0.12), "$C$")

    frame(ax, [o, c, pa, pb, (-0.75, -0.75), (g + 0.75, 0), (-0.45, top + 0.1),
                pb + np.array([0.35, 0.3])])
    return out


def exercise1_figure(**kw) -> Figure:
    """Figure of exercise 1; keywords go to :func:`draw_exercise1`."""
    return figure(draw_exercise1, **kw)


def fourbar_figure(**kw) -> Figure:
    """Figure of exercise 2; keywords go to :func:`draw_fourbar`."""
    return figure(draw_fourbar, **kw)
