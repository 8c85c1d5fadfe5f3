"""The four-bar's special positions: the transmission angle, the rocker's limit positions and a
dead point, drawn on configurations lib computes.

- The **transmission angle** μ is the angle at B between the coupler BA and the rocker BC
  (:func:`lib.fourbar.kinematics.transmission_angle`): how squarely the coupler pushes the
  rocker. :func:`draw_transmission_angle` marks it with an arc at B.
- The **limit positions** of the rocker (Norton's toggle positions) are where the crank and the
  coupler are in line, φ = 0 (extended, |OB| = h + a) or φ = π (folded, |OB| = |h − a|): there
  ψ' = 0 and the rocker stands at an extreme angle (:func:`lib.fourbar.limit_positions`).
  :func:`draw_limit_positions` draws both, the line O–A–B through each, and the rocker's swing
  between them.
- A **dead point** is where the coupler and the rocker are in line, μ = 0 or π
  (:func:`lib.fourbar.dead_points`): the crank cannot drive the linkage through it.
  :func:`draw_dead_point` draws one, on a linkage that has one (a crank–rocker has none).

Every position comes from :mod:`lib.fourbar` (the closure, :func:`~lib.fourbar.limit_positions`,
:func:`~lib.fourbar.dead_points`, :func:`~lib.fourbar.transmission_angle_at`); nothing is solved
here. Each ``draw_*`` function returns its artists by name and, under ``"points"``, the drawn
geometry (pins, angles), which the tests compare with lib. :func:`special_positions_figure`
puts the three side by side in one figure made without pyplot.

>>> from matplotlib.figure import Figure
>>> from lib import fourbar
>>> lb = fourbar.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
>>> out = draw_transmission_angle(Figure().add_subplot(), lb, 0.0)
>>> round(float(np.degrees(out["points"]["mu"])), 4)
41.4096
"""

from __future__ import annotations

import math

import numpy as np

from lib import fourbar
from lib.book import drawing
from lib.book.drawing import ACCENT, GREY, INK
from lib.book.fourbar_plots import draw_linkage, fit_view, new_figure
from lib.fourbar.linkage import require_fourbar

__all__ = [
    "RUNNING_EXAMPLE",
    "TRIPLE_ROCKER",
    "draw_dead_point",
    "draw_limit_positions",
    "draw_transmission_angle",
    "special_positions_figure",
]

#: The book's crank–rocker and a triple rocker (non-Grashof: its crank range ends in dead points).
RUNNING_EXAMPLE = fourbar.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
TRIPLE_ROCKER = fourbar.FourBar(2.0, 2.0, 2.0, 3.5, 1.0, 2.0, 1.5)

_LABEL = {"ha": "center", "va": "center", "fontsize": 12, "color": INK, "zorder": 9}


def _direction(v) -> float:
    return math.atan2(v[1], v[0])


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _arc(ax, centre, radius, start, sweep, *, gid, color=ACCENT, **style):
    """An arc (one Line2D, tagged ``gid``) about ``centre`` from angle ``start`` through
    ``sweep`` (signed) radians; returns the line and the point at its middle."""
    t = np.linspace(start, start + sweep, max(16, int(abs(sweep) * 60)))
    xy = np.asarray(centre) + radius * np.column_stack([np.cos(t), np.sin(t)])
    (line,) = ax.plot(xy[:, 0], xy[:, 1], color=color, lw=1.6, zorder=7, gid=gid, **style)
    return line, np.asarray(centre) + radius * drawing.unit(start + sweep / 2)


def _in_line(ax, p, q, *, gid, color=GREY, past=0.3):
    """A thin dashed line through p and q, ``past`` beyond q: 'these are in line'."""
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    u = (q - p) / np.hypot(*(q - p))
    (line,) = ax.plot(*np.column_stack([p, q + past * u]), ls=(0, (4, 3)), lw=1.0,
                      color=color, zorder=4, gid=gid)
    return line


def _fit(ax, *shown, texts=()):
    """:func:`~lib.book.fourbar_plots.fit_view` to the drawings and to every label's anchor."""
    anchors = [t.get_position() for t in texts]
    fit_view(ax, *shown, *([np.asarray(anchors)] if anchors else []), margin=0.45)


def draw_transmission_angle(ax, linkage, theta: float, branch: str = "open") -> dict:
    """Draw the linkage at crank angle θ with its transmission angle μ: an arc at B from the
    rocker's direction B → C to the coupler's B → A, labelled μ.

    Returns ``{"linkage": LinkageArtists, "mu_arc": Line2D, "mu_label": Text, "points": {O, A,
    B, C, theta, phi, psi, mu}}`` with μ from :func:`lib.fourbar.transmission_angle_at`.
    Raises ValueError when θ is not a finite crank angle where the linkage assembles (naming
    the range).
    """
    lb = require_fourbar(linkage)
    theta = _crank_angle(lb, theta)
    drawn = draw_linkage(ax, lb, theta, branch, labels=True, centres=False)
    p = drawn.points
    A, B, C = (np.asarray(p[k], dtype=float) for k in "ABC")
    mu = float(fourbar.transmission_angle_at(lb, theta))
    start = _direction(C - B)
    sweep = _wrap(_direction(A - B) - start)  # |sweep| = μ, the short way round
    arc, middle = _arc(ax, B, 0.45, start, sweep, gid="mu_arc")
    label_at = B + 0.78 * (middle - B) / np.hypot(*(middle - B))
    label = ax.text(*label_at, r"$\mu$", **{**_LABEL, "color": ACCENT})
    _fit(ax, drawn, texts=[label, *drawn.labels.values()])
    points = {**{k: np.asarray(p[k], dtype=float) for k in "OABC"},
              "theta": theta, "phi": float(p["phi"]), "psi": float(p["psi"]), "mu": mu}
    return {"linkage": drawn, "mu_arc": arc, "mu_label": label, "points": points}


def _crank_angle(lb, theta) -> float:
    try:
        value = float(theta)
    except (TypeError, ValueError):
        raise ValueError(f"theta must be a real crank angle in radians, got {theta!r}") from None
    result = fourbar.grashof(lb)
    if not math.isfinite(value) or not bool(result.contains(value)):
        raise ValueError(f"theta = {value!r} is outside the range where this linkage "
                         f"assembles: θ ∈ {result.describe()}")
    return value


def draw_limit_positions(ax, linkage, branch: str = "open") -> dict:
    """Draw both limit positions of the rocker: the linkage where the crank and the coupler are
    in line, extended (|OB| = h + a, in ink) and folded (|OB| = |h − a|, grey), a dashed line
    through O, A and B at each, and the arc B sweeps about C between the rocker's extreme
    angles.

    Returns ``{"extended": LinkageArtists, "folded": LinkageArtists, "extended_line",
    "folded_line", "swing_arc": Line2D, "labels": {name: Text}, "points": {"extended": {O, A, B,
    C, theta, phi, psi}, "folded": {...}, "swing": (ψ at the folded, ψ at the extended)}}``.
    Raises ValueError when the linkage lacks either limit position on the branch.
    """
    lb = require_fourbar(linkage)
    found = fourbar.limit_positions(lb, branch)
    if set(found) != {"extended", "folded"}:
        raise ValueError(
            f"linkage has {sorted(found) or 'no'} limit position(s) on the {branch} branch; "
            "draw_limit_positions needs both, extended and folded (a crank–rocker has them)")
    out: dict = {"labels": {}, "points": {}}
    styles = {"extended": {"color": INK}, "folded": {"color": "#8a8a8a", "lw": 3.0}}
    for kind, position in found.items():
        drawn = draw_linkage(ax, lb, position.theta, branch, centres=False,
                             ground=kind == "extended", **styles[kind])
        p = drawn.points
        out[kind] = drawn
        out[f"{kind}_line"] = _in_line(ax, p["O"], p["B"], gid=f"{kind}_line")
        out["points"][kind] = {**{k: np.asarray(p[k], dtype=float) for k in "OABC"},
                               "theta": position.theta, "phi": position.phi,
                               "psi": position.psi}
    folded, extended = found["folded"].psi, found["extended"].psi
    sweep = _wrap(extended - folded)
    C = np.array([lb.g, 0.0])
    out["swing_arc"], middle = _arc(ax, C, lb.b, folded, sweep, gid="swing_arc", ls="--")
    out["points"]["swing"] = (folded, extended)
    # the two kinds named under the ground line, in their own colours (nothing is drawn there)
    low = min(out["points"][k][name][1] for k in found for name in "AB") - 0.5
    for row, (kind, text) in enumerate((("extended", r"extended: $|OB| = h + a$"),
                                        ("folded", r"folded: $|OB| = |h - a|$"))):
        out["labels"][kind] = ax.text(lb.g / 2, min(low, -0.6) - 0.45 * row, text,
                                      **{**_LABEL, "color": styles[kind]["color"]})
    out["labels"]["swing"] = ax.text(*(C + 1.15 * (middle - C)), r"$\Delta\psi$",
                                     **{**_LABEL, "color": ACCENT})
    for name, offset in (("O", (-0.3, -0.18)), ("C", (0.3, -0.18))):
        out["labels"][name] = ax.text(*(out["points"]["extended"][name] + offset),
                                      f"${name}$", **_LABEL)
    _fit(ax, out["extended"], out["folded"], out["swing_arc"].get_xydata(),
         texts=out["labels"].values())
    return out


def draw_dead_point(ax, linkage, branch: str = "open") -> dict:
    """Draw a dead point of the linkage: the configuration where the coupler and the rocker are
    in line (μ = 0 or π, :func:`lib.fourbar.dead_points`; the largest such crank angle), with a
    dashed line through A, B and C and the linkage a little before it in grey.

    Returns ``{"linkage": LinkageArtists, "before": LinkageArtists, "dead_line": Line2D,
    "labels": {name: Text}, "points": {O, A, B, C, theta, phi, psi, mu}}``. Raises ValueError
    for a linkage without a dead point (a crank–rocker, a double crank), saying which kinds
    have them.
    """
    lb = require_fourbar(linkage)
    found = fourbar.dead_points(lb)
    if not found:
        raise ValueError(
            f"linkage ({fourbar.grashof(lb).label}, a, h, b, g = "
            f"{', '.join(f'{x:g}' for x in lb.values[:4])}) has no dead point: its crank turns "
            "fully without the coupler and the rocker coming in line; draw_dead_point needs a "
            "linkage whose crank range ends (a triple rocker, a Grashof double rocker, a "
            "rocker–crank)")
    theta = max(found)
    inside = theta - 0.2 if fourbar.grashof(lb).contains(theta - 0.2) else theta + 0.2
    before = draw_linkage(ax, lb, inside, branch, color="#9a9a9a", alpha=0.7, lw=2.5,
                          centres=False, ground=False, zorder=3)
    drawn = draw_linkage(ax, lb, theta, branch, labels=True, centres=False)
    p = drawn.points
    A, B, C = (np.asarray(p[k], dtype=float) for k in "ABC")
    mu = float(fourbar.transmission_angle_at(lb, theta))
    line = _in_line(ax, A, C, gid="dead_line", color=ACCENT, past=0.0)
    text = r"$\mu = \pi$" if mu > math.pi / 2 else r"$\mu = 0$"
    normal = drawing.perp(C - A)
    normal = normal if normal[1] <= 0 else -normal  # below AC: away from the grey drawing
    labels = {"mu": ax.text(*(B + 0.5 * normal), text, **{**_LABEL, "color": ACCENT})}
    _fit(ax, drawn, before, texts=[*labels.values(), *drawn.labels.values()])
    points = {**{k: np.asarray(p[k], dtype=float) for k in "OABC"},
              "theta": theta, "phi": float(p["phi"]), "psi": float(p["psi"]), "mu": mu}
    return {"linkage": drawn, "before": before, "dead_line": line, "labels": labels,
            "points": points}


def special_positions_figure(linkage=RUNNING_EXAMPLE, theta: float = 2.2,
                             dead_linkage=TRIPLE_ROCKER):
    """Three panels, without pyplot: the crank–rocker's transmission angle at θ, its two limit
    positions, and a dead point of ``dead_linkage`` (one that has one). Returns the
    :class:`~lib.book.drawing.DrawingFigure`; its axes are ``fig.axes`` in that order."""
    fig, axes = new_figure(1, 3, width=9.0, height=4.2)
    draw_transmission_angle(axes[0], linkage, theta)
    draw_limit_positions(axes[1], linkage)
    draw_dead_point(axes[2], dead_linkage)
    for ax, title in zip(axes, ("transmission angle", "limit positions", "a dead point"),
                         strict=True):
        ax.set_title(title, fontsize=11)
    return fig
