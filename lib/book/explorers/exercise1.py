"""Exercise 1's explorer: the three formulations' motions overlaid, and Approach 2's drift.

Sliders set the system (m1, m2, h, g), the initial state (particle 1 starts at the origin,
with θ₀, ẋ₁₀, ẏ₁₀, θ̇₀), the constant applied forces f1, f2, and the integration: its length,
its step and Baumgarte's gains α, β. On every change the browser integrates, by fixed-step
RK4 (the method of :func:`lib.simulate.rk4`),

- Approach 1, Approach 2 and Newton–Euler in (x1, y1, θ), and draws both particles' paths on
  top of each other (they coincide: the same equations), with the rod at the end;
- Approach 2 in its own Cartesian coordinates (x1, y1, x2, y2), with c̈ = 0 and with
  Baumgarte's c̈ + 2αċ + β²c = 0, and plots how far the rod has stretched, | |q1 − q2| − h |,
  over time (log scale).

The accelerations, the coordinate map and the stretch are the functions
:mod:`lib.book.javascript` prints from lib.exercise1's sympy results; the page therefore works
without a kernel, and tests/book/explorers/test_exercise1.py checks it against
:mod:`lib.exercise1.simulation`.

>>> explorer = Exercise1Explorer(theta=0.5)
>>> explorer.theta, explorer.dt
(0.5, 0.01)
>>> explorer.dt = 0
Traceback (most recent call last):
...
traitlets.traitlets.TraitError: dt must be a number in [0.002, 0.05] s, got 0.0
"""

from __future__ import annotations

import functools

from lib.book import javascript
from lib.book.explorers.controls import (
    Control,
    Explorer,
    controls_json,
    float_traits,
    module_source,
)

__all__ = ["CONTROLS", "FORMULATIONS", "Exercise1Explorer", "esm"]

#: The sliders, by group. The starting values are the chapter's: a rod thrown upwards and
#: spinning, with constant forces on both particles.
CONTROLS = {
    "The system": (Control("m1", "m₁", 0.1, 5.0, 0.01, "kg", 1.0),
                   Control("m2", "m₂", 0.1, 5.0, 0.01, "kg", 0.5),
                   Control("h", "h", 0.1, 3.0, 0.01, "m", 0.8),
                   Control("g", "g", 0.0, 20.0, 0.01, "m/s²", 9.81)),
    "Initial state (particle 1 at the origin)": (
        Control("theta", "θ₀", -3.14, 3.14, 0.01, "rad", 0.3),
        Control("theta_dot", "θ̇₀", -10.0, 10.0, 0.1, "rad/s", 6.0),
        Control("x1_dot", "ẋ₁₀", -5.0, 5.0, 0.1, "m/s", 0.5),
        Control("y1_dot", "ẏ₁₀", -5.0, 10.0, 0.1, "m/s", 2.0)),
    "Constant applied forces": (
        Control("f1x", "f₁ₓ", -10.0, 10.0, 0.1, "N", 0.5),
        Control("f1y", "f₁ᵧ", -10.0, 10.0, 0.1, "N", 3.0),
        Control("f2x", "f₂ₓ", -10.0, 10.0, 0.1, "N", -1.0),
        Control("f2y", "f₂ᵧ", -10.0, 10.0, 0.1, "N", 4.0)),
    "Integration": (
        Control("t_end", "T", 0.5, 10.0, 0.1, "s", 2.0),
        Control("dt", "Δt", 0.002, 0.05, 0.001, "s", 0.01),
        Control("alpha", "α", 0.0, 20.0, 0.1, "1/s", 5.0),
        Control("beta", "β", 0.0, 20.0, 0.1, "1/s", 5.0)),
}
#: The formulations drawn, in order: the names of lib.exercise1's modules and their labels.
FORMULATIONS = (("approach1", "Approach 1"), ("approach2", "Approach 2"),
                ("newton_euler", "Newton–Euler"))


@functools.cache
def esm() -> str:
    """The explorer's ES module: exercise 1's generated physics, the controls and the
    formulations, then ``common.js`` and ``exercise1.js``."""
    formulations = [{"name": name, "label": label} for name, label in FORMULATIONS]
    return module_source(javascript.exercise1_module(),
                         {"CONTROLS": controls_json(CONTROLS), "FORMULATIONS": formulations},
                         "exercise1.js")


class Exercise1Explorer(Explorer):
    """Exercise 1's explorer (see the module docstring). Keyword arguments set the starting
    values of any name of :data:`CONTROLS`."""

    locals().update(float_traits(c for group in CONTROLS.values() for c in group))

    @classmethod
    def module(cls) -> str:
        return esm()
