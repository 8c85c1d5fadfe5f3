"""Animations that play in the static HTML book: matplotlib's FuncAnimation rendered with
``to_jshtml`` — a self-contained JavaScript player with every frame embedded as a PNG.

Each function returns the player's HTML and closes its figure (``plt.close``), so a notebook
shows the animation and no stray still figure. Frames are counted against matplotlib's
``animation.embed_limit`` (which otherwise silently drops the frames past it) and the page size
is kept under :data:`PAGE_BUDGET_BYTES`.
"""

from __future__ import annotations

import re

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation

from lib import fourbar
from lib.book import fourbar_plots

__all__ = ["PAGE_BUDGET_BYTES", "fourbar_revolution"]

#: The largest animation a page may embed (the whole page must stay under 5 MB).
PAGE_BUDGET_BYTES = 4_000_000


def fourbar_revolution(lb: fourbar.FourBar, *, omega: float = 2 * np.pi, frames: int = 60,
                       branch: str = "open", dpi: int = 60) -> str:
    """One crank revolution at constant speed ω (rad/s): the linkage with its coupler-point
    trace on the left, the driving torque τ(t) from :func:`lib.fourbar.inverse_dynamics` on the
    right with a marker at the current instant. Returns the HTML of the JavaScript player.

    Raises ValueError (from the library) when the linkage cannot turn a full revolution, and
    when the frames would not fit the page budget.
    """
    if not (np.isfinite(omega) and omega > 0):
        raise ValueError(f"omega must be finite and > 0, got {omega}")
    if not (isinstance(frames, int) and 2 <= frames <= 400):
        raise ValueError(f"frames must be an integer in [2, 400], got {frames!r}")
    period = 2 * np.pi / omega
    times = np.linspace(0.0, period, frames, endpoint=False)
    thetas = omega * times
    dense_t = np.linspace(0.0, period, 361)
    dense = fourbar.inverse_dynamics(lb, omega * dense_t, omega, 0.0, branch=branch)
    tau = fourbar.inverse_dynamics(lb, thetas, omega, 0.0, branch=branch)["tau"]

    fig, (ax_link, ax_tau) = plt.subplots(1, 2, figsize=(9, 3.8), dpi=dpi,
                                          gridspec_kw={"width_ratios": [1.2, 1]})
    drawing = fourbar_plots.draw_linkage(ax_link, lb, float(thetas[0]), branch)
    curve = fourbar_plots.coupler_curve(lb, omega * dense_t, branch)
    ax_link.plot(curve[:, 0], curve[:, 1], color="0.6", lw=1, ls="--", zorder=0)
    fourbar_plots.fit_motion(ax_link, lb, omega * dense_t, branch, curve)
    ax_link.set_title("linkage and coupler curve")
    ax_tau.plot(dense_t, dense["tau"], color="C0")
    marker, = ax_tau.plot([times[0]], [tau[0]], "o", color="C3", ms=8)
    ax_tau.set(xlabel="t (s)", ylabel="τ (N·m)", title=f"driving torque at ω = {omega:.3g} rad/s")
    ax_tau.grid(alpha=0.3)
    fig.tight_layout()

    def frame(k):
        marker.set_data([times[k]], [tau[k]])
        return [*drawing.update(float(thetas[k])), marker]

    animation = FuncAnimation(fig, frame, frames=frames, interval=1000 * period / frames,
                              blit=False)
    limit_mb = PAGE_BUDGET_BYTES / 2**20
    with matplotlib.rc_context({"animation.embed_limit": limit_mb}):
        html = animation.to_jshtml(default_mode="loop")
    plt.close(fig)
    # matplotlib's player links Font Awesome from a CDN; the book's theme brings its own icons
    html = re.sub(r'<link rel="stylesheet"[^>]*font-awesome[^>]*>', "", html)
    embedded = len(re.findall(r"frames\[\d+\] = ", html))
    if embedded < frames or len(html) > PAGE_BUDGET_BYTES:
        raise ValueError(f"the animation does not fit the page budget: {embedded} of {frames} "
                         f"frames, {len(html) / 1e6:.1f} MB; use fewer frames or a lower dpi")
    return html
