"""Exercise 1's constraint force: the rod's force on each particle, in tension and in compression.

The force is lib's, not derived here: :func:`lib.exercise1.approach2.accelerations` returns λ of
L̄ = L + λc and the rod's force on particle 1, 2λ(q1 − q2); the force on particle 2 is its
opposite, −2λ(q1 − q2) (:func:`lib.exercise1.approach2.rod_force`). With q1 − q2 = −h u,
u = (cos θ, sin θ) from particle 1 to particle 2, λ < 0 makes the force on particle 1 point
towards particle 2: the rod pulls, tension; λ > 0 pushes the particles apart, compression.

Each arrow is drawn parallel to the rod and beside it (offset to its left by a fixed gap, so
that an arrow pointing along the rod does not hide under it), from the particle it acts on, to
scale: ``scale`` metres of arrow per newton, the same for both panels of the figure.

>>> from matplotlib.figure import Figure
>>> out = draw_constraint_force(Figure().add_subplot(), **TENSION, scale=0.2)
>>> bool(out["lam"] < 0), out["kind"]
(True, 'tension')
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from lib.book.drawing import (
    ACCENT,
    FONTSIZE,
    INK,
    WIDTH_IN,
    DrawingFigure,
    link,
    perp,
    place_label,
    straight_arrow,
)
from lib.exercise1 import approach2, system

__all__ = ["COMPRESSION", "TENSION", "constraint_force_figure", "draw_constraint_force"]

_PARAMS = {"m1": 1.0, "m2": 0.5, "h": 0.8, "g": 9.81}
_AT_REST = {"x1": 0.0, "y1": 0.0, "theta": np.radians(25), "x1_dot": 0.0, "y1_dot": 0.0,
            "theta_dot": 0.0}
_U = np.array([np.cos(_AT_REST["theta"]), np.sin(_AT_REST["theta"])])

#: A rod spinning freely (θ̇ = 4 rad/s, no applied force): the rod holds the particles on their
#: circles about the centre of mass, λ < 0, tension.
TENSION = {"params": _PARAMS, "state": _AT_REST | {"theta_dot": 4.0},
           "forces": {"f1": (0.0, 0.0), "f2": (0.0, 0.0)}}
#: The rod at rest, its particles pushed towards each other along it with 3 N each: the rod
#: holds them apart, λ > 0, compression.
COMPRESSION = {"params": _PARAMS, "state": _AT_REST,
               "forces": {"f1": tuple(3.0 * _U), "f2": tuple(-3.0 * _U)}}

_MASS_R = 0.05  # radius of a particle's dot (m)
_GAP = 0.09  # the arrows' offset beside the rod (m)


def draw_constraint_force(ax, *, params, state, forces, scale: float) -> dict:
    """Draw the rod, both particles and the rod's force on each, at one state.

    ``params``, ``state``, ``forces`` are exercise 1's numeric inputs
    (:mod:`lib.exercise1.system`); ``scale`` (finite, > 0) is the arrows' length in metres per
    newton. Returns the artists by name (``"rod"``, ``"on_1"``, ``"on_2"``, ``"label_1"``,
    ``"label_2"``, ``"title"``), λ (``"lam"``), ``"kind"`` ("tension" or "compression"), and
    under ``"points"`` q1, q2 and the arrows' tails, under ``"vectors"`` the drawn arrows
    (tail to head, m) and the forces themselves (N).

    Raises ValueError for bad inputs (naming the parameter and its allowed range) and when the
    rod carries no force at the state (λ = 0: nothing to draw).
    """
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be finite and > 0 (metres per newton), got {scale}")
    result = approach2.accelerations(params, state, forces)  # checks the inputs
    if np.ndim(result["lam"]) != 0:
        raise ValueError("params, state and forces must be scalars: one state is drawn")
    lam = result["lam"]
    on_1 = np.array(result["rod_force_on_1"], dtype=float)  # 2λ(q1 − q2), from lib
    on_2 = -on_1  # −2λ(q1 − q2): equal and opposite
    magnitude = float(np.hypot(*on_1))
    if magnitude < 1e-9:
        raise ValueError(f"the rod carries no force at this state (lambda = {lam:.3g}): choose "
                         "a state with lambda != 0, in tension (< 0) or compression (> 0)")
    place = system.cartesian_state(params, state)
    q1 = np.array([place["x1"], place["y1"]], dtype=float)
    q2 = np.array([place["x2"], place["y2"]], dtype=float)
    u = (q2 - q1) / np.hypot(*(q2 - q1))
    side = perp(u)  # the arrows run beside the rod, on its left
    kind = "tension" if lam < 0 else "compression"

    out: dict = {"lam": lam, "kind": kind}
    out["rod"] = link(ax, q1, q2, gid="rod")
    for q in (q1, q2):
        ax.add_patch(Circle(q, _MASS_R, facecolor=INK, edgecolor=INK, zorder=7))
    place_label(ax, q1 - 0.16 * u - 0.1 * side, "$m_1$")
    place_label(ax, q2 + 0.16 * u - 0.1 * side, "$m_2$")

    tails, drawn, labels = {}, {}, {}
    for name, q, force, text in (
        ("on_1", q1, on_1, r"$2\lambda(q_1 - q_2)$"),
        ("on_2", q2, on_2, r"$-2\lambda(q_1 - q_2)$"),
    ):
        tail = q + _GAP * side
        vector = scale * force
        tails[name], drawn[name] = tail, vector
        out[name] = straight_arrow(ax, tail, tail + vector, color=ACCENT, lw=2.0, scale=16,
                                   zorder=4)
        # the label above the arrow's middle, further out on the rod's left
        labels[name] = place_label(ax, tail + 0.5 * vector + 0.16 * side, text, color=ACCENT,
                                   fontsize=FONTSIZE - 2)
    out["label_1"], out["label_2"] = labels["on_1"], labels["on_2"]
    sign = "<" if lam < 0 else ">"
    what = ("pulls the particles together" if lam < 0 else "pushes the particles apart")
    out["title"] = ax.set_title(f"{kind}: $\\lambda = {lam:.2f}$ N/m ${sign} 0$\n"
                                f"the rod {what}", fontsize=FONTSIZE - 3, color=INK)
    out["points"] = {"q1": q1, "q2": q2, "tail_1": tails["on_1"], "tail_2": tails["on_2"]}
    out["vectors"] = {"on_1": drawn["on_1"], "on_2": drawn["on_2"],
                      "force_on_1": on_1, "force_on_2": on_2}
    return out


def _fit(ax, out) -> None:
    """Equal-aspect view of the rod, the arrows and the labels, with a margin."""
    pts = [out["points"]["q1"], out["points"]["q2"]]
    for k in (1, 2):
        tail = out["points"][f"tail_{k}"]
        pts += [tail, tail + out["vectors"][f"on_{k}"]]
    pts = np.array(pts)
    centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
    half = 0.5 * (pts.max(axis=0) - pts.min(axis=0)).max() + 0.45
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - 0.75 * half, centre[1] + 0.75 * half)
    ax.set_aspect("equal")
    ax.set_axis_off()


def constraint_force_figure(tension=None, compression=None) -> Figure:
    """Two panels: the rod's force on each particle at a state in tension (left) and one in
    compression (right), drawn to one scale. Each state is a dict with ``params``, ``state``,
    ``forces`` (default :data:`TENSION`, :data:`COMPRESSION`); a figure without pyplot."""
    states = [TENSION if tension is None else tension,
              COMPRESSION if compression is None else compression]
    largest = max(np.hypot(*approach2.accelerations(**s)["rod_force_on_1"]) for s in states)
    if not largest > 1e-9:
        raise ValueError("the rod carries no force in either state: nothing to draw")
    # the longer arrows a third of the rod's length
    scale = min(s["params"]["h"] for s in states) / (3 * largest)
    fig = DrawingFigure(figsize=(WIDTH_IN, 0.55 * WIDTH_IN), dpi=100, facecolor="white")
    for k, s in enumerate(states):
        ax = fig.add_axes((0.5 * k, 0.0, 0.5, 0.8))
        out = draw_constraint_force(ax, **s, scale=scale)
        _fit(ax, out)
    return fig
