"""Plots shared by the four-bar chapters: the linkage at a crank angle, the coupler curve, and
curves over the crank angle (closure angles, torque, pin forces).

Conventions are those of :mod:`lib.fourbar` (and of the homework's Fig. 2, drawn by
:func:`lib.book.figures.fourbar_figure`): O = (0, 0), C = (g, 0), crank OA at θ, coupler AB at
θ + φ, rocker CB at ψ, angles in radians, lengths in metres drawn to scale. Every position is
computed by :func:`lib.fourbar.closure`, so a linkage that cannot close at θ raises the
library's ValueError here too, before anything is drawn.

The linkage is drawn with the homework figure's primitives (:mod:`lib.book.figures`: thick links,
open pins, ground symbols, centre-of-mass marks). :func:`draw_linkage` returns a
:class:`LinkageArtists` whose :meth:`~LinkageArtists.update` moves the same artists to another
crank angle, so a widget or an animation can redraw it without piling up new artists.

Figures come from :func:`new_figure`: a :class:`lib.book.drawing.DrawingFigure`, made without
pyplot, which shows itself exactly once as a notebook cell's value (as SVG in the book).

>>> from lib.fourbar import FourBar
>>> lb = FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)
>>> fig, ax = new_figure()
>>> drawing = draw_linkage(ax, lb, 0.5)
>>> round(float(np.hypot(*(drawing.points["B"] - drawing.points["C"]))), 12)
2.5
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from matplotlib.artist import Artist
from matplotlib.lines import Line2D

from lib import fourbar
from lib.book import drawing
from lib.book.drawing import ACCENT, GREY, INK, WIDTH_IN, DrawingFigure

__all__ = [
    "LinkageArtists",
    "coupler_curve",
    "draw_coupler_curve",
    "draw_linkage",
    "fit_motion",
    "fit_view",
    "frame_strip",
    "linkage_points",
    "mark_where",
    "new_figure",
    "pin_force_magnitudes",
    "plot_over_theta",
    "plot_pin_forces",
    "plot_torque",
    "plot_torque_parts",
    "theta_axis",
    "torque_parts",
]

#: Colours of the four pins in :func:`plot_pin_forces` (the accent for the driven pin O).
PIN_COLOURS = {"O": ACCENT, "A": "#2c7fb8", "B": "#41ab5d", "C": INK}


def new_figure(nrows: int = 1, ncols: int = 1, *, width: float = WIDTH_IN,
               height: float | None = None, **subplots):
    """A white :class:`~lib.book.drawing.DrawingFigure` (no pyplot) with a grid of Axes, laid out
    with the constrained layout. Returns ``(fig, axes)`` like ``plt.subplots``; keywords go to
    :meth:`~matplotlib.figure.Figure.subplots` (``sharex=True``, ...)."""
    height = 0.62 * width if height is None else height
    fig = DrawingFigure(figsize=(width, height), dpi=100, facecolor="white",
                        layout="constrained")
    axes = fig.subplots(nrows, ncols, **subplots)
    return fig, axes


# =========================================================================== the linkage
def _unit(angle):
    angle = np.asarray(angle, dtype=float)
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


def linkage_points(lb: fourbar.FourBar, theta, branch: str = "open") -> dict:
    """The pins O, A, B, C (arrays of shape ``θ.shape + (2,)``) and the angles φ, ψ at crank
    angle θ, from :func:`lib.fourbar.closure`. B is reached along the coupler,
    B = a e(θ) + h e(θ + φ); that it is also C + b e(ψ) is the loop closure (tested).

    Raises the library's ValueError where the linkage cannot close, at an unknown branch.
    """
    theta = np.asarray(theta, dtype=float)
    phi, psi = fourbar.closure(lb, theta, branch)
    A = lb.a * _unit(theta)
    B = A + lb.h * _unit(theta + phi)
    shape = A.shape
    return {"O": np.zeros(shape), "A": A, "B": B,
            "C": np.broadcast_to(np.array([lb.g, 0.0]), shape).copy(),
            "theta": theta, "phi": np.asarray(phi), "psi": np.asarray(psi)}


def _label_position(name, p, gap=0.25):
    """Where a pin's label goes: for A and B ``gap`` away from the pin, opposite the links
    meeting there; for the ground pins O and C outside, beside their ground symbols."""
    if name in "OC":
        return p[name] + (np.array([-0.3, -0.18]) if name == "O" else np.array([0.3, -0.18]))
    return _label_offset(p[name], _NEIGHBOURS[name](p), gap)


def _label_offset(point, neighbours, gap):
    """``gap`` away from ``point``, opposite the bisector of the links to ``neighbours``."""
    bisector = sum((n - point) / np.hypot(*(n - point)) for n in neighbours)
    norm = np.hypot(*bisector)
    direction = np.array([0.0, -1.0]) if norm < 1e-9 else bisector / norm
    return point - gap * direction


@dataclass
class LinkageArtists:
    """The artists of one drawn linkage, and where they are.

    ``crank``, ``coupler``, ``rocker``: the links' Line2Ds (gid ``"crank"``, ...); ``pins``: the
    pin Circles by name (O, A, B, C); ``centres``: the centre-of-mass marks, one list of
    patches per link; ``labels``: the pin labels (Text) when drawn; ``ground``: the ground
    symbols (fixed). ``points`` holds the pins and angles as computed by
    :func:`linkage_points`, ``theta`` the crank angle drawn.
    """

    lb: fourbar.FourBar
    branch: str
    theta: float
    points: dict
    crank: Line2D
    coupler: Line2D
    rocker: Line2D
    pins: dict
    centres: list = field(default_factory=list)
    labels: dict = field(default_factory=dict)
    ground: list = field(default_factory=list)

    @property
    def links(self) -> tuple[Line2D, Line2D, Line2D]:
        return self.crank, self.coupler, self.rocker

    def moving(self) -> list[Artist]:
        """The artists that :meth:`update` moves (for blitting)."""
        out = [*self.links, self.pins["A"], self.pins["B"], *self.labels.values()]
        return out + [patch for patches in self.centres for patch in patches]

    def update(self, theta) -> list[Artist]:
        """Move the drawing to crank angle θ (same branch) and return the moved artists.

        Raises the library's ValueError where the linkage cannot close; then nothing moves.
        """
        p = linkage_points(self.lb, float(theta), self.branch)  # raises before any change
        O, A, B, C = (p[k] for k in "OABC")
        for line, (start, end) in zip(self.links, ((O, A), (A, B), (C, B)), strict=True):
            line.set_data([start[0], end[0]], [start[1], end[1]])
        self.pins["A"].set_center(tuple(A))
        self.pins["B"].set_center(tuple(B))
        for patches, (start, end) in zip(self.centres, ((O, A), (A, B), (C, B)), strict=True):
            for patch in patches:
                patch.set_center(tuple((start + end) / 2))
        for name, text in self.labels.items():
            text.set_position(tuple(_label_position(name, p)))
        self.theta, self.points = float(theta), p
        return self.moving()


_NEIGHBOURS = {"A": lambda p: (p["O"], p["B"]), "B": lambda p: (p["A"], p["C"])}


def draw_linkage(ax, lb: fourbar.FourBar, theta: float, branch: str = "open", *,
                 color: str = INK, alpha: float = 1.0, lw: float = 4.0, centres: bool = True,
                 labels: bool = False, ground: bool = True, zorder: float = 5) -> LinkageArtists:
    """Draw the linkage at crank angle θ on the chosen branch, in the style of the homework
    figure: thick links, open pins, the ground symbols at O and C, centre-of-mass marks at the
    link midpoints (``centres``) and the pin letters (``labels``).

    ``color``, ``alpha`` and ``lw`` restyle the links (a pale, thin drawing for the other
    branch or for frames of a motion). Returns a :class:`LinkageArtists`. Does not set the
    view: call :func:`fit_view` (or ``ax.set_xlim``) once everything is drawn.

    Raises the library's ValueError where the linkage cannot close at θ (nothing is drawn).
    """
    p = linkage_points(lb, float(theta), branch)
    O, A, B, C = (p[k] for k in "OABC")
    links = []
    for name, (start, end) in zip(("crank", "coupler", "rocker"), ((O, A), (A, B), (C, B)),
                                  strict=True):
        line = drawing.link(ax, start, end, gid=name)
        line.set(color=color, alpha=alpha, lw=lw, zorder=zorder)
        links.append(line)
    pins = {}
    for name, point in zip("OABC", (O, A, B, C), strict=True):
        pins[name] = drawing.pin(ax, tuple(point))
        pins[name].set(alpha=alpha, zorder=zorder + 1)
    marks = []
    if centres:
        for start, end in ((O, A), (A, B), (C, B)):
            patches = drawing.com(ax, tuple((start + end) / 2), radius=0.06)
            for patch in patches:
                patch.set(alpha=alpha, zorder=zorder + 1)
            marks.append(patches)
    texts = {}
    if labels:
        for name in "OABC":
            xy = _label_position(name, p)
            texts[name] = ax.text(*xy, f"${name}$", ha="center", va="center", fontsize=13,
                                  color=INK, alpha=alpha, zorder=zorder + 2)
    supports = []
    if ground:
        for point in (O, C):
            supports += drawing.ground(ax, tuple(point))
    return LinkageArtists(lb, branch, float(theta), p, *links, pins, marks, texts, supports)


def fit_view(ax, *shown, margin: float = 0.35) -> None:
    """Equal aspect, no axes box, the view fitted to what is shown: arrays of (x, y) rows
    and :class:`LinkageArtists` (their pins). Patches do not autoscale, so the drawings set
    their view explicitly."""
    pts = np.concatenate([
        np.stack([s.points[k] for k in "OABC"]) if isinstance(s, LinkageArtists)
        else np.asarray(s, dtype=float).reshape(-1, 2) for s in shown])
    lo, hi = pts.min(axis=0) - margin, pts.max(axis=0) + margin
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1] - 0.2, hi[1])  # room for the ground symbols
    ax.set_aspect("equal")
    ax.set_axis_off()


def fit_motion(ax, lb: fourbar.FourBar, thetas, branch: str = "open", *shown) -> None:
    """:func:`fit_view` to every pin position over the crank angles ``thetas`` (and to
    ``shown``), so that nothing leaves the view while the linkage moves."""
    pins = linkage_points(lb, np.asarray(thetas, dtype=float), branch)
    fit_view(ax, pins["A"], pins["B"], pins["O"], pins["C"], *shown)


# =========================================================================== coupler curve
def coupler_curve(lb: fourbar.FourBar, thetas, branch: str = "open", *, along: float = 0.5,
                  across: float = 0.0) -> np.ndarray:
    """The path of a point fixed on the coupler as the crank turns through ``thetas``.

    The point is P = A + along (B − A) + across J(B − A)/h: ``along`` is the fraction of the
    way from A to B (0.5, the default, is the coupler's midpoint, its centre of mass), ``across``
    a distance in metres to the left of A → B (J turns by +90°). Returns an array of shape
    ``(len(thetas), 2)``. Raises the library's ValueError where the linkage cannot close.
    """
    p = linkage_points(lb, np.atleast_1d(np.asarray(thetas, dtype=float)), branch)
    AB = p["B"] - p["A"]
    left = np.stack([-AB[..., 1], AB[..., 0]], axis=-1) / lb.h
    return p["A"] + along * AB + across * left


def draw_coupler_curve(ax, lb: fourbar.FourBar, thetas, branch: str = "open", *,
                       along: float = 0.5, across: float = 0.0, **style) -> Line2D:
    """Draw :func:`coupler_curve` as one thin line (default: the accent colour, dashed for the
    crossed branch); ``style`` goes to ``ax.plot``. Returns the Line2D."""
    xy = coupler_curve(lb, thetas, branch, along=along, across=across)
    style = {"color": ACCENT, "lw": 1.6, "zorder": 3,
             "ls": "-" if branch == "open" else "--", **style}
    (line,) = ax.plot(xy[:, 0], xy[:, 1], **style)
    return line


# =========================================================================== curves over θ
def theta_axis(ax, thetas, label: str = r"crank angle $\theta$ (rad)") -> None:
    """Label the x axis with θ and put ticks at the multiples of π/2 inside ``thetas``."""
    lo, hi = float(np.min(thetas)), float(np.max(thetas))
    ks = np.arange(np.ceil(lo / (np.pi / 2) - 1e-9), np.floor(hi / (np.pi / 2) + 1e-9) + 1)
    names = {0: "0", 1: r"$\pi/2$", -1: r"$-\pi/2$", 2: r"$\pi$", -2: r"$-\pi$",
             4: r"$2\pi$", -4: r"$-2\pi$"}
    ax.set_xticks(ks * np.pi / 2)
    ax.set_xticklabels([names.get(int(k), rf"${int(k)}\pi/2$") for k in ks])
    ax.set_xlim(lo, hi)
    ax.set_xlabel(label)
    ax.grid(True, color="#dddddd", lw=0.6)


def plot_over_theta(ax, thetas, values, *, ylabel: str | None = None, **style) -> Line2D:
    """One curve over the crank angle, on a θ axis (:func:`theta_axis`). Returns the Line2D."""
    (line,) = ax.plot(thetas, values, **style)
    theta_axis(ax, thetas)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    return line


def plot_torque(ax, thetas, taus, *, label: str | None = None, **style) -> Line2D:
    """The crank torque τ(θ) in N·m over the crank angle. Returns the Line2D."""
    style = {"color": ACCENT, "lw": 1.8, **style}
    line = plot_over_theta(ax, thetas, taus, ylabel=r"torque $\tau$ (N·m)", label=label,
                           **style)
    ax.axhline(0.0, color=GREY, lw=0.8, zorder=1)
    return line


def torque_parts(lb: fourbar.FourBar, thetas, theta_dot: float, branch: str = "open") -> dict:
    """The crank torque at constant crank speed (θ̈ = 0) and its two parts, from the
    one-coordinate model :func:`lib.fourbar.generalized_dynamics`: ``"inertial"`` = ½ M'(θ) θ̇²,
    ``"gravity"`` = V'(θ) and ``"tau"`` = their sum (N·m, arrays over ``thetas``). Raises the
    library's ValueError where the linkage cannot close or meets a dead point."""
    _M, dM, dV = fourbar.generalized_dynamics(lb, np.asarray(thetas, dtype=float), branch)
    inertial = 0.5 * dM * theta_dot**2
    return {"tau": inertial + dV, "inertial": inertial, "gravity": dV}


#: Label and style of each curve of :func:`plot_torque_parts`.
TORQUE_PARTS = {
    "tau": (r"$\tau$", {"color": ACCENT, "lw": 2.0}),
    "inertial": (r"$\frac{1}{2}M'\dot\theta^2$",
                 {"color": PIN_COLOURS["A"], "lw": 1.4, "ls": "--"}),
    "gravity": (r"$V'$", {"color": PIN_COLOURS["B"], "lw": 1.4, "ls": ":"}),
}


def plot_torque_parts(ax, thetas, parts: dict) -> dict:
    """τ(θ) and its two parts ½ M' θ̇² and V' (N·m) over the crank angle, one line each, from a
    :func:`torque_parts` result over ``thetas``, with a legend. Returns the Line2Ds by key."""
    lines = {}
    for key, (label, style) in TORQUE_PARTS.items():
        lines[key] = plot_over_theta(ax, thetas, parts[key], label=label, **style)
    ax.set_ylabel(r"torque (N·m)")
    ax.axhline(0.0, color=GREY, lw=0.8, zorder=1)
    ax.legend(loc="best", fontsize=9)
    return lines


def pin_force_magnitudes(result: dict, pins: str = "OABC") -> dict:
    """|F_O|, |F_A|, |F_B|, |F_C| (N) from an :func:`lib.fourbar.inverse_dynamics` result."""
    return {pin: np.hypot(*result[f"F_{pin}"]) for pin in pins}


def plot_pin_forces(ax, thetas, result: dict, *, pins: str = "OABC", **style) -> dict:
    """The magnitudes of the pin forces over the crank angle, one line per pin, from an
    :func:`lib.fourbar.inverse_dynamics` result over ``thetas``. Returns the Line2Ds by pin."""
    lines, peak = {}, 0.0
    for name, magnitude in pin_force_magnitudes(result, pins).items():
        kw = {"color": PIN_COLOURS[name], "lw": 1.6, "label": f"$|F_{name}|$", **style}
        lines[name] = plot_over_theta(ax, thetas, magnitude, **kw)
        peak = max(peak, float(np.max(magnitude)))
    ax.set_ylabel("pin force magnitude (N)")
    ax.set_ylim(0.0, max(ax.get_ylim()[1], 1.05 * peak))  # from 0; room for a shared axis
    return lines


def mark_where(ax, thetas, mask, *, color: str = ACCENT, alpha: float = 0.12,
               label: str | None = None) -> list:
    """Shade the θ intervals where ``mask`` is True (one span per run of consecutive True
    samples, from its first to its last sample). Returns the span patches."""
    thetas, mask = np.asarray(thetas, dtype=float), np.asarray(mask, dtype=bool)
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    spans = []
    for k, (i, j) in enumerate(zip(starts, ends, strict=True)):
        spans.append(ax.axvspan(thetas[i], thetas[j], color=color, alpha=alpha, lw=0,
                                label=label if k == 0 else None))
    return spans


# =========================================================================== motion frames
def frame_strip(lb: fourbar.FourBar, thetas, times, branch: str = "open", *,
                width: float = WIDTH_IN, trace: bool = True):
    """A row of small drawings of the linkage at the crank angles ``thetas`` (one per panel,
    titled with its time in ``times``), all at the same scale, with the coupler midpoint's path
    over the whole row (``trace``). Returns the figure."""
    thetas, times = np.asarray(thetas, dtype=float), np.asarray(times, dtype=float)
    n = len(thetas)
    path = coupler_curve(lb, np.linspace(-np.pi, np.pi, 181), branch) if trace and \
        fourbar.grashof(lb).full_revolution else None
    p = linkage_points(lb, thetas, branch)
    reach = [p[k] for k in "OABC"] + ([] if path is None else [path])
    fig, axes = new_figure(1, n, width=width, height=width / n * 1.3, squeeze=False)
    for ax, theta, time in zip(axes[0], thetas, times, strict=True):
        if path is not None:
            ax.plot(path[:, 0], path[:, 1], color=ACCENT, lw=0.9, ls=":", zorder=2)
        draw_linkage(ax, lb, theta, branch, lw=3.0, centres=False)
        fit_view(ax, *reach, margin=0.25)
        ax.set_title(f"t = {time:.2f} s", fontsize=10)
    return fig
