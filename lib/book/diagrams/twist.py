"""The planar twist of a rigid body, drawn: a rod with a body point q moving with q̇ while the
body turns at ω, the point of the (extended) body that is passing through the origin O, and its
velocity v = q̇ − ω J q, with the decomposition q̇ = v + ω J q at q.

Every velocity drawn comes from :mod:`lib.planar`: the twist (v, ω) from
:func:`lib.planar.twist_from_point_velocity`, and the velocity of each drawn body point from
:func:`lib.planar.point_velocity`. Conventions as in :mod:`lib.book.figures`: metres to scale,
angles counter-clockwise; velocities are drawn ``scale`` metres long per m/s.

:func:`draw_twist` returns the artists by name, under ``"points"`` the drawn points (O, q and
the rod's far end ``"end"``), and under ``"vectors"`` each drawn velocity as
``{"tail": ..., "velocity": ...}`` (velocity in m/s; the arrow runs from tail to
tail + scale · velocity).

>>> from matplotlib.figure import Figure
>>> out = draw_twist(Figure().add_subplot(), q=(1.0, 0.0), q_dot=(0.0, 1.0), omega=1.0)
>>> [float(x) for x in out["vectors"]["v"]["velocity"]]   # turning about O: v = 0
[0.0, 0.0]
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from lib import planar
from lib.book.drawing import (
    GREY,
    INK,
    figure,
    frame,
    link,
    perp,
    place_label,
    straight_arrow,
    torque_arrow,
    unit,
)

__all__ = ["VELOCITY", "draw_twist", "twist_figure"]

VELOCITY = "#1f5fa8"  # velocities: one colour, apart from the forces' accent
THETA = np.radians(140)  # the rod's default angle: clear of the velocity parallelogram at q


def _finite(value, name: str, n: int | None = None) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if n is not None and array.shape != (n,):
        raise ValueError(f"{name} must have {n} components, got {value!r}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return array


def _velocity_arrow(ax, tail, velocity, scale, *, style="-", gid):
    head = np.asarray(tail) + scale * np.asarray(velocity)
    arrow = straight_arrow(ax, tail, head, color=VELOCITY, lw=2.0, scale=15, zorder=4)
    arrow.set_linestyle(style)
    arrow.set_gid(gid)
    return arrow


def draw_twist(ax, *, q=(1.6, 1.1), theta=THETA, length=1.3, q_dot=(0.5, 0.6),
               omega=0.6, scale=0.9) -> dict:
    """Draw a rod with the body point q (angle θ, length ``length``), its velocity q̇, the turning
    rate ω, the body point passing through the origin and its velocity v = q̇ − ω J q.

    Raises ValueError, naming the parameter and its allowed range, for a q closer than 0.5 m to
    the origin (the two points would overlap), ``length`` or ``scale`` not positive, ω = 0 (the
    arc shows the sense of turning) or anything not finite.
    """
    q = _finite(q, "q", 2)
    q_dot = _finite(q_dot, "q_dot", 2)
    for name, value in (("theta", theta), ("omega", omega)):
        _finite(value, name)
    for name, value in (("length", length), ("scale", scale)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be positive and finite, got {name}={value}")
    if not np.hypot(*q) >= 0.5:
        raise ValueError(f"q must be at least 0.5 m from the origin, got |q|={np.hypot(*q):.3g}")
    if omega == 0:
        raise ValueError("omega must be non-zero (the arc shows the sense of turning), got 0")

    o = np.zeros(2)
    end = q + length * unit(theta)
    V = planar.twist_from_point_velocity(q, q_dot, omega)  # (v, ω): v = q̇ − ω J q
    v = V[:2]
    velocities = {name: planar.point_velocity(V, p) for name, p in (("q", q), ("O", o))}
    omega_Jq = velocities["q"] - v  # ω J q, the turning part of q̇
    out: dict = {
        "points": {"O": o, "q": q, "end": end},
        "twist": V,
        "scale": scale,
        "vectors": {
            "q_dot": {"tail": q, "velocity": velocities["q"]},
            "v": {"tail": o, "velocity": velocities["O"]},
            "v_at_q": {"tail": q, "velocity": v},
            "omega_Jq": {"tail": q + scale * v, "velocity": omega_Jq},
        },
    }

    # The world axes, and the arm from O to q: the body extended to the origin (dashed).
    reach = np.array([max(q[0], end[0]) + 0.5, max(q[1], end[1]) + 0.4])
    out["x_axis"] = straight_arrow(ax, (-0.3, 0), (reach[0], 0), color=GREY, lw=1.0, scale=11)
    out["y_axis"] = straight_arrow(ax, (0, -0.3), (0, reach[1]), color=GREY, lw=1.0, scale=11)
    place_label(ax, (reach[0], -0.16), "$x$", color=GREY)
    place_label(ax, (-0.16, reach[1]), "$y$", color=GREY)
    (out["extension"],) = ax.plot([0, q[0]], [0, q[1]], ls=(0, (4, 3)), color=GREY, lw=1.2,
                                  zorder=2, gid="extension")

    out["rod"] = link(ax, q, end, gid="rod")
    out["q_mark"] = ax.add_patch(Circle(q, 0.06, facecolor=INK, edgecolor=INK, zorder=7))
    out["O_mark"] = ax.add_patch(Circle(o, 0.06, facecolor="white", edgecolor=INK, lw=1.5,
                                        zorder=7))

    # Velocities: q̇ at q, v at O; at q the parallelogram q̇ = v + ω J q (dashed parts).
    vec = out["vectors"]
    out["q_dot"] = _velocity_arrow(ax, q, vec["q_dot"]["velocity"], scale, gid="q_dot")
    out["v"] = _velocity_arrow(ax, o, vec["v"]["velocity"], scale, gid="v")
    out["v_at_q"] = _velocity_arrow(ax, q, v, scale, style="--", gid="v_at_q")
    out["omega_Jq"] = _velocity_arrow(ax, q + scale * v, omega_Jq, scale, style="--",
                                      gid="omega_Jq")

    def beyond(tail, velocity, gap=0.2):
        """Just past the arrow's head; for a zero velocity (no arrow), below-right of the tail."""
        speed = np.hypot(*velocity)
        direction = velocity / speed if speed > 1e-9 else np.array([0.7, -0.7])
        return tail + scale * velocity + gap * direction

    labels = [
        place_label(ax, q - 0.25 * unit(theta) + 0.12 * perp(unit(theta)), "$q$"),
        place_label(ax, (-0.2, 0.18), "$O$"),
        place_label(ax, beyond(q, vec["q_dot"]["velocity"]), r"$\dot q$", color=VELOCITY),
        place_label(ax, beyond(o, v), "$v$", color=VELOCITY),
    ]
    # ω J q: beside its arrow's middle, outside the parallelogram (away from q).
    middle = q + scale * (v + 0.5 * omega_Jq)
    side = perp(omega_Jq)
    side = -side if side @ (q - middle) > 0 else side
    labels.append(place_label(ax, middle + 0.3 * side, r"$\omega J q$", color=VELOCITY,
                              fontsize=13))
    # ω: a curved arrow about the rod's far end, in the sense of turning.
    start = theta + np.radians(40)
    sweep = np.radians(100) * np.sign(omega)
    out["omega"], omega_label = torque_arrow(ax, end, 0.35, start, start + sweep,
                                             r"$\omega$", color=VELOCITY)
    out["labels"] = [*labels, omega_label]

    tips = [vector["tail"] + scale * vector["velocity"] for vector in vec.values()]
    frame(ax, [o, q, end, (-0.45, -0.45), reach + 0.1, end + 0.75, end - 0.75,
               *tips, *(t.get_position() for t in out["labels"])], margin=0.3)
    return out


def twist_figure(**kw) -> Figure:
    """The planar twist's figure; keywords go to :func:`draw_twist`."""
    return figure(draw_twist, **kw)
