"""Interactive explorers for the live notebooks (ipywidgets + matplotlib's inline backend).

Each explorer builds its figure once and, on every control change, recomputes with lib's
numeric functions, updates the data of the existing artists and shows the same figure again —
no figure is rebuilt per event. In the static HTML book the widget state is embedded, so the
controls and the initial figure show; moving them needs a live kernel (see the README).

- :class:`Exercise1Explorer` — initial conditions and constant applied forces of exercise 1;
  the motion of the two particles from the three formulations, overlaid (they coincide).
- :class:`FourbarExplorer` — the four-bar's lengths, masses, inertias, crank speed and branch,
  and a Play control for θ: the linkage with its coupler-point trace, and τ(t) over one crank
  revolution at constant speed with a marker at the current instant (optionally the pin-force
  magnitudes). Geometry that cannot turn a full revolution, or passes a toggle position, shows
  a message with the θ range that does work — never a traceback.
"""

from __future__ import annotations

import io

import ipywidgets as widgets
import numpy as np
from IPython.display import Image, display
from matplotlib.figure import Figure

from lib import fourbar
from lib.book import fourbar_plots
from lib.exercise1 import simulation as sim

__all__ = ["Exercise1Explorer", "FourbarExplorer"]

_STYLES = {  # the three formulations: drawn on top of each other, distinguishable
    "approach1": {"lw": 5, "alpha": 0.35, "label": "Approach 1"},
    "approach2": {"lw": 2.5, "ls": "--", "label": "Approach 2"},
    "newton_euler": {"lw": 1, "label": "Newton–Euler"},
}


def _show_figure(figure: Figure, output: widgets.Output) -> None:
    """Render the figure to PNG and make it the Output's only content. Setting the contents
    directly works with or without a kernel capturing output, and keeps exactly one image in
    the embedded widget state."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    output.outputs = ()
    output.append_display_data(Image(buffer.getvalue()))


def _slider(description, value, low, high, step, unit=""):
    return widgets.FloatSlider(
        value=value, min=low, max=high, step=step, description=description,
        continuous_update=False, readout_format=".2f",
        style={"description_width": "80px"}, layout={"width": "245px"},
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
                               layout={"grid_template_columns": "repeat(2, 250px)"})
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
        _show_figure(self.figure, self.output)

    def _ipython_display_(self):
        self.update()
        display(self.widget)


class FourbarExplorer:
    """Explore the four-bar: change the linkage, watch it turn and see the driving torque.

    ``update_linkage`` runs when a parameter changes (new geometry, new torque curve);
    ``update_frame`` when only the crank angle moves (the Play control): it moves the existing
    artists. Both redraw the one figure.

    >>> explorer = FourbarExplorer()
    >>> explorer.update_linkage()
    >>> explorer.grashof_label.value.startswith("crank-rocker")
    True
    >>> explorer.controls["g"].value = 9.0   # the crank can no longer reach: a message
    >>> "cannot" in explorer.message.value
    True
    """

    FRAMES = 72  # crank angles per revolution

    def __init__(self):
        self.controls = {
            "a": _slider("a (m)", 1.0, 0.2, 5.0, 0.05), "h": _slider("h (m)", 3.0, 0.2, 5.0, 0.05),
            "b": _slider("b (m)", 2.5, 0.2, 5.0, 0.05), "g": _slider("g (m)", 3.0, 0.2, 10.0, 0.05),
            "m1": _slider("m₁ (kg)", 1.0, 0.1, 10.0, 0.1),
            "m2": _slider("m₂ (kg)", 2.0, 0.1, 10.0, 0.1),
            "m3": _slider("m₃ (kg)", 1.5, 0.1, 10.0, 0.1),
            "I1": _slider("I₁ (kg m²)", 0.0, 0.0, 5.0, 0.05),
            "I2": _slider("I₂ (kg m²)", 0.0, 0.0, 5.0, 0.05),
            "I3": _slider("I₃ (kg m²)", 0.0, 0.0, 5.0, 0.05),
            "omega": _slider("ω (rad/s)", 6.28, 0.5, 20.0, 0.1),
        }
        self.branch = widgets.Dropdown(options=list(fourbar.BRANCHES), value="open",
                                       description="branch", layout={"width": "200px"})
        self.pin_forces = widgets.Checkbox(value=False, description="pin forces |F|")
        self.frame = widgets.IntSlider(value=0, min=0, max=self.FRAMES - 1,
                                       description="frame", layout={"width": "300px"})
        self.play = widgets.Play(value=0, min=0, max=self.FRAMES - 1, interval=80,
                                 description="play")
        widgets.jslink((self.play, "value"), (self.frame, "value"))
        self.grashof_label = widgets.HTML()
        self.message = widgets.HTML()
        self.output = widgets.Output()
        self.figure = Figure(figsize=(9, 3.8), dpi=80)
        self.ax_link, self.ax_tau = self.figure.subplots(1, 2, width_ratios=[1.2, 1])
        self.tau_line, = self.ax_tau.plot([], [], color="C0", label="τ")
        self.marker, = self.ax_tau.plot([], [], "o", color="C3", ms=7)
        self.force_lines = {pin: self.ax_tau.plot([], [], lw=1, label=f"|F_{pin}|")[0]
                            for pin in "OABC"}
        self.ax_tau.set(xlabel="t (s)", ylabel="τ (N·m)  /  |F| (N)")
        self.ax_tau.grid(alpha=0.3)
        self.drawing = None
        self.lb = None
        self.times = self.thetas = self.tau = None
        for control in (*self.controls.values(), self.branch, self.pin_forces):
            control.observe(self.update_linkage, names="value")
        self.frame.observe(self.update_frame, names="value")
        grid = widgets.GridBox([*self.controls.values(), self.branch, self.pin_forces],
                               layout={"grid_template_columns": "repeat(3, 250px)"})
        self.widget = widgets.VBox([grid, widgets.HBox([self.play, self.frame]),
                                    self.grashof_label, self.message, self.output])

    def _linkage(self):
        values = {k: w.value for k, w in self.controls.items() if k != "omega"}
        return fourbar.FourBar(**values)

    def update_linkage(self, _change=None) -> None:
        """New parameters: check the linkage, recompute one revolution, redraw."""
        try:
            lb = self._linkage()
            result = fourbar.grashof(lb)
        except ValueError as error:
            self._refuse(str(error))
            return
        where = ("at every crank angle (a full revolution)" if result.full_revolution
                 else f"only for θ in {result.describe()}")
        self.grashof_label.value = f"{result.label}; assembles {where}"
        if not result.full_revolution:
            self._refuse("this linkage cannot turn a full crank revolution; it assembles only "
                         f"for θ in {result.describe()}")
            return
        omega = self.controls["omega"].value
        period = 2 * np.pi / omega
        times = np.linspace(0.0, period, self.FRAMES)
        thetas = omega * times
        try:
            dynamics = fourbar.inverse_dynamics(lb, thetas, omega, 0.0, branch=self.branch.value)
        except ValueError as error:  # a toggle position inside the revolution
            self._refuse(f"{error} — try the other branch or other lengths")
            return
        self.lb, self.times, self.thetas, self.tau = lb, times, thetas, dynamics["tau"]
        self.message.value = ""
        self.ax_link.cla()
        self.drawing = fourbar_plots.draw_linkage(self.ax_link, lb, float(thetas[0]),
                                                  self.branch.value)
        curve = fourbar_plots.coupler_curve(lb, thetas, self.branch.value)
        self.ax_link.plot(curve[:, 0], curve[:, 1], color="0.6", lw=1, ls="--", zorder=0)
        fourbar_plots.fit_motion(self.ax_link, lb, thetas, self.branch.value, curve)
        self.tau_line.set_data(times, self.tau)
        magnitudes = fourbar_plots.pin_force_magnitudes(dynamics)
        for pin, line in self.force_lines.items():
            line.set_data(times, magnitudes[pin])
            line.set_visible(self.pin_forces.value)
        shown = [self.tau_line, *(self.force_lines.values() if self.pin_forces.value else ())]
        self.ax_tau.legend(handles=shown, loc="upper right", fontsize=7)
        self.ax_tau.relim(visible_only=True)
        self.ax_tau.autoscale_view()
        self.update_frame()

    def update_frame(self, _change=None) -> None:
        """The crank angle moved: move the linkage and the marker, redraw."""
        if self.drawing is None:
            return
        k = self.frame.value
        self.drawing.update(float(self.thetas[k]))
        self.marker.set_data([self.times[k]], [self.tau[k]])
        self._show()

    def _refuse(self, text: str) -> None:
        self.message.value = f"<b>Cannot show this linkage:</b> {text}"
        self.drawing = None

    def _show(self) -> None:
        _show_figure(self.figure, self.output)

    def _ipython_display_(self):
        self.update_linkage()
        display(self.widget)
