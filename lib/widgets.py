"""Interactive explorers for the live notebooks (ipywidgets + matplotlib's inline backend).

Each explorer builds its figure once and, on every control change, recomputes with lib's
numeric functions, updates the data of the existing artists and shows the same figure again —
no figure is rebuilt per event. In the static HTML book the widget state is embedded, so the
controls and the initial figure show; moving them needs a live kernel (see the README).

- :class:`Exercise1Explorer` — initial conditions and constant applied forces of exercise 1;
  the motion of the two particles from the three formulations, overlaid (they coincide).
"""

from __future__ import annotations

import io

import ipywidgets as widgets
import numpy as np
from IPython.display import Image, display
from matplotlib.figure import Figure

from lib import exercise1_simulation as sim

__all__ = ["Exercise1Explorer"]

_STYLES = {  # the three formulations: drawn on top of each other, distinguishable
    "approach1": {"lw": 5, "alpha": 0.35, "label": "Approach 1"},
    "approach2": {"lw": 2.5, "ls": "--", "label": "Approach 2"},
    "newton_euler": {"lw": 1, "label": "Newton–Euler"},
}


def _slider(description, value, low, high, step, unit=""):
    return widgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description,
        continuous_update=False, readout_format=".2f",
        style={"description_width": "70px"}, layout={"width": "300px"},
        tooltip=unit,
    )


class Exercise1Explorer:
    """Explore exercise 1: set the initial state and the constant applied forces, see the
    particles' paths from Approach 1, Approach 2 and Newton–Euler, and their largest
    disagreement.

    >>> explorer = Exercise1Explorer()
    >>> explorer.update()            # what a control change triggers
    >>> explorer.last_difference < 1e-9
    True
    """

    def __init__(self, *, params=None, t_end: float = 2.0, dt: float = 0.02):
        self.params = dict(params or {"m1": 1.0, "m2": 0.5, "h": 0.8, "g": 9.81})
        self.t_end, self.dt = t_end, dt
        self.controls = {
            "theta": _slider("θ₀", 0.3, -np.pi, np.pi, 0.05, "rad"),
            "theta_dot": _slider("θ̇₀", 4.0, -10.0, 10.0, 0.1, "rad/s"),
            "x1_dot": _slider("ẋ₁₀", 2.0, -5.0, 5.0, 0.1, "m/s"),
            "y1_dot": _slider("ẏ₁₀", 8.0, -5.0, 10.0, 0.1, "m/s"),
            "f1x": _slider("f₁ₓ", 0.0, -10.0, 10.0, 0.1, "N"),
            "f1y": _slider("f₁ᵧ", 0.0, -10.0, 10.0, 0.1, "N"),
            "f2x": _slider("f₂ₓ", 0.0, -10.0, 10.0, 0.1, "N"),
            "f2y": _slider("f₂ᵧ", 0.0, -10.0, 10.0, 0.1, "N"),
        }
        self.message = widgets.HTML()
        self.output = widgets.Output()
        self.figure = Figure(figsize=(6.4, 4.2), dpi=90)
        self.axes = self.figure.add_subplot()
        self.axes.set(xlabel="x (m)", ylabel="y (m)", title="paths of the two particles")
        self.axes.set_aspect("equal", adjustable="datalim")
        self.lines = {}
        for name, style in _STYLES.items():
            q1, = self.axes.plot([], [], color="C0", **style)
            q2, = self.axes.plot([], [], color="C3", **{k: v for k, v in style.items()
                                                         if k != "label"})
            self.lines[name] = (q1, q2)
        self.rod, = self.axes.plot([], [], "k-", lw=2)
        self.axes.legend(loc="upper left", fontsize=8)
        self.last_difference = float("nan")
        for control in self.controls.values():
            control.observe(self.update, names="value")
        grid = widgets.GridBox(list(self.controls.values()),
                               layout={"grid_template_columns": "repeat(2, 310px)"})
        self.widget = widgets.VBox([grid, self.message, self.output])

    def _inputs(self):
        c = {k: w.value for k, w in self.controls.items()}
        state = {"x1": 0.0, "y1": 0.0, "theta": c["theta"], "x1_dot": c["x1_dot"],
                 "y1_dot": c["y1_dot"], "theta_dot": c["theta_dot"]}
        forces = {"f1": (c["f1x"], c["f1y"]), "f2": (c["f2x"], c["f2y"])}
        return state, forces

    def update(self, _change=None) -> None:
        """Recompute the three motions, update the artists, show the figure again."""
        state, forces = self._inputs()
        try:
            runs = sim.simulate_all(self.params, state, forces, t_end=self.t_end, dt=self.dt)
        except ValueError as error:  # cannot happen within the sliders' ranges; say it anyway
            self.message.value = f"<b>Cannot simulate:</b> {error}"
            return
        h = self.params["h"]
        reference = runs["approach1"][1]
        for name, (_, ys) in runs.items():
            q1, q2 = self.lines[name]
            q1.set_data(ys[:, 0], ys[:, 1])
            q2.set_data(ys[:, 0] + h * np.cos(ys[:, 2]), ys[:, 1] + h * np.sin(ys[:, 2]))
        end = reference[-1]
        self.rod.set_data([end[0], end[0] + h * np.cos(end[2])],
                          [end[1], end[1] + h * np.sin(end[2])])
        self.axes.relim()
        self.axes.autoscale_view()
        self.last_difference = max(float(np.abs(ys - reference).max())
                                   for _, ys in runs.values())
        self.message.value = (
            f"Particle 1 (blue) and particle 2 (red) over {self.t_end:g} s; the rod at the "
            f"end in black. Largest difference between the formulations: "
            f"{self.last_difference:.1e}.")
        self._show()

    def _show(self) -> None:
        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png")
        # set the Output's contents directly (works with or without a kernel capturing output,
        # and keeps exactly one image in the embedded widget state)
        self.output.outputs = ()
        self.output.append_display_data(Image(buffer.getvalue()))

    def _ipython_display_(self):
        self.update()
        display(self.widget)
