"""Free-body diagrams of the four-bar's three links, each cut free and drawn apart (an exploded
view), with the forces lib computes at one state.

Conventions (those of :mod:`lib.fourbar.linkage`, read off :func:`lib.fourbar.newton_euler.
pin_wrenches`): F_O is the force of the ground on the crank at O, F_A of the crank on the coupler
at A, F_B of the coupler on the rocker at B, F_C of the ground on the rocker at C. So the crank
feels F_O and −F_A, the coupler F_A and −F_B, the rocker F_B and F_C: the two arrows drawn at a
pin are equal and opposite (action and reaction). The weights m_i G point along −y from the
centres of mass (the midpoints), and τ turns the crank (counter-clockwise when τ > 0).

The numbers are :func:`lib.fourbar.inverse_dynamics` at the given state; nothing is derived
here. All forces share one scale (metres of arrow per newton), so their lengths compare. Each
link is moved away from the middle of the linkage by ``gap`` metres, without turning, and a
dotted line joins the two copies of a pin A or B.

>>> from matplotlib.figure import Figure
>>> from lib.fourbar import FourBar
>>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
>>> out = draw_free_body(Figure().add_subplot(), lb, 0.5)
>>> sorted(out["vectors"]["coupler"])
['-F_B', 'F_A', 'm_2 G']
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from lib import fourbar
from lib.book.drawing import (
    ACCENT,
    GREY,
    INK,
    com,
    figure,
    force_arrow,
    frame,
    link,
    pin,
    place_label,
    torque_arrow,
    unit,
)

__all__ = ["LINKS", "THETA", "draw_free_body", "free_body_figure", "link_forces"]

#: The links in order, with the pins at their two ends.
LINKS = {"crank": ("O", "A"), "coupler": ("A", "B"), "rocker": ("C", "B")}
#: The crank angle of the book's figure (rad).
THETA = 2.0


def _number(value, name: str, condition: str, ok) -> float:
    message = f"{name} must be a finite number {condition}, got {value!r}"
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise ValueError(message)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(message) from None
    if not math.isfinite(number) or not ok(number):
        raise ValueError(message)
    return number


def link_forces(linkage, theta, theta_dot=0.0, theta_ddot=0.0, branch="open") -> dict:
    """The forces on each link (newtons), by name, and the torque τ (N·m) and geometry, from
    :func:`lib.fourbar.inverse_dynamics`: ``{"points": {O, A, B, C}, "centres": {link: c},
    "forces": {link: {name: (point, vector)}}, "tau": τ}``."""
    r = fourbar.inverse_dynamics(linkage, theta, theta_dot, theta_ddot, branch)
    F = {k: np.array([float(r[f"F_{k}"][0]), float(r[f"F_{k}"][1])]) for k in "OABC"}
    O, C = np.zeros(2), np.array([linkage.g, 0.0])
    A = linkage.a * unit(theta)
    B = A + linkage.h * unit(theta + float(r["phi"]))
    P = {"O": O, "A": A, "B": B, "C": C}
    centres = {name: (P[p] + P[q]) / 2 for name, (p, q) in LINKS.items()}
    weight = {name: np.array([0.0, -m * linkage.G]) for name, m in
              zip(LINKS, (linkage.m1, linkage.m2, linkage.m3), strict=True)}
    forces = {
        "crank": {"F_O": (O, F["O"]), "-F_A": (A, -F["A"]), "m_1 G": (centres["crank"],
                                                                      weight["crank"])},
        "coupler": {"F_A": (A, F["A"]), "-F_B": (B, -F["B"]), "m_2 G": (centres["coupler"],
                                                                         weight["coupler"])},
        "rocker": {"F_B": (B, F["B"]), "F_C": (C, F["C"]), "m_3 G": (centres["rocker"],
                                                                     weight["rocker"])},
    }
    return {"points": P, "centres": centres, "forces": forces, "tau": float(r["tau"])}


def _label(name: str) -> str:
    """The mathtext label of a force name: "m_2 G" → $m_2 G$, "-F_A" → $-F_A$."""
    return f"${name.replace(' ', '')}$"


def draw_free_body(ax, linkage, theta=THETA, *, theta_dot=0.0, theta_ddot=0.0, branch="open",
                   gap=1.0, force_length=1.2) -> dict:
    """Draw the crank, the coupler and the rocker cut free, apart, with their forces at the
    state (θ, θ̇, θ̈) of ``linkage`` on ``branch``: pin forces in the accent colour, weights
    in ink, τ as a curved arrow on the crank. ``gap`` (m, ≥ 0) moves each link away from the
    middle of the linkage; ``force_length`` (m, > 0) is the drawn length of the largest force.

    Returns the artists by name (``"crank"``, ``"coupler"``, ``"rocker"`` the links' lines,
    ``"arrows"`` and ``"labels"`` by link and force name, ``"torque"``), and the drawn
    geometry: ``"points"`` {link: {pin or "c": position as drawn}}, ``"vectors"`` {link:
    {force name: (tail, drawn vector)}}, ``"scale"`` (m of arrow per N), ``"offsets"`` {link:
    translation}, ``"tau"`` (N·m) and ``"torque_sense"`` (+1 counter-clockwise, as drawn).
    Raises ValueError naming a bad parameter.
    """
    if not isinstance(linkage, fourbar.FourBar):
        raise ValueError(f"linkage must be a lib.fourbar.FourBar, got {type(linkage).__name__}")
    theta = _number(theta, "theta", "(rad)", lambda x: True)
    theta_dot = _number(theta_dot, "theta_dot", "(rad/s)", lambda x: True)
    theta_ddot = _number(theta_ddot, "theta_ddot", "(rad/s²)", lambda x: True)
    gap = _number(gap, "gap", ">= 0 (m)", lambda x: x >= 0)
    force_length = _number(force_length, "force_length", "> 0 (m)", lambda x: x > 0)
    if branch not in fourbar.BRANCHES:
        raise ValueError(f"branch must be one of {fourbar.BRANCHES}, got {branch!r}")
    state = link_forces(linkage, theta, theta_dot, theta_ddot, branch)
    P, centres = state["points"], state["centres"]
    largest = max(np.hypot(*v) for forces in state["forces"].values()
                  for _, v in forces.values())
    scale = force_length / largest
    middle = np.mean([P[k] for k in "OABC"], axis=0)

    out: dict = {"points": {}, "vectors": {}, "arrows": {}, "labels": {}, "offsets": {},
                 "scale": scale, "tau": state["tau"]}
    extent = []
    for name, (p, q) in LINKS.items():
        away = centres[name] - middle
        offset = gap * away / np.hypot(*away) if np.hypot(*away) > 0 else np.zeros(2)
        out["offsets"][name] = offset
        ends = {p: P[p] + offset, q: P[q] + offset, "c": centres[name] + offset}
        out["points"][name] = ends
        out[name] = link(ax, ends[p], ends[q], gid=name)
        for k in (p, q):
            pin(ax, ends[k])
        com(ax, ends["c"])
        out["vectors"][name], out["arrows"][name], out["labels"][name] = {}, {}, {}
        for force, (point, vector) in state["forces"][name].items():
            tail, drawn = point + offset, vector * scale
            colour = INK if force.startswith("m_") else ACCENT
            arrow, text = force_arrow(ax, tail, drawn, _label(force), color=colour,
                                      label_gap=0.22)
            out["vectors"][name][force] = (tail, drawn)
            out["arrows"][name][force], out["labels"][name][force] = arrow, text
            extent += [tail, tail + drawn, tail + drawn + 0.5 * drawn / np.hypot(*drawn)]
        extent += [ends[p], ends[q]]

    # action and reaction: a dotted line joins the two drawn copies of pins A and B
    for first, second, key in (("crank", "coupler", "A"), ("coupler", "rocker", "B")):
        a, b = out["points"][first][key], out["points"][second][key]
        ax.plot([a[0], b[0]], [a[1], b[1]], ls=":", color=GREY, lw=1.0, zorder=1)
        place_label(ax, 0.5 * (a + b) + 0.18 * np.array([-1.0, 1.0]) / np.sqrt(2), f"${key}$",
                    fontsize=12, color=GREY)

    # τ about O on the crank, on the side away from the crank, counter-clockwise if τ > 0
    o = out["points"]["crank"]["O"]
    back = theta + np.pi
    sense = 1.0 if state["tau"] >= 0 else -1.0
    start, end = back - sense * 0.9, back + sense * 0.9
    out["torque"], out["torque_label"] = torque_arrow(ax, o, 0.45, start, end, r"$\tau$")
    out["torque_sense"] = float(np.sign(end - start))
    extent += [o + 0.95 * unit(back + s) for s in np.linspace(-1.0, 1.0, 9)]

    frame(ax, extent, margin=0.45)
    return out


def free_body_figure(linkage=None, theta=THETA, **kw) -> Figure:
    """The free-body diagram as a Figure (built without pyplot); ``linkage`` defaults to the
    book's running crank–rocker with point masses. Keywords go to :func:`draw_free_body`."""
    if linkage is None:
        linkage = fourbar.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
    return figure(draw_free_body, linkage=linkage, theta=theta, **kw)
