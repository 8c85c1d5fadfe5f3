"""The four-bar explorer: the linkage turning, τ(t) over a revolution, the pin forces, live.

Every length, mass and inertia, gravity, the crank speed ω and the assembly branch are
sliders (they act while dragged); the drawing shows the pins, the ground, the centres of mass
and the path of the coupler's centre of mass; the plot shows the driving torque τ(t) over one
revolution at constant ω (θ̈ = 0) with the current instant marked, and, on request, the pin-force
magnitudes |F_O|, |F_A|, |F_B|, |F_C|; the axes refit to what is shown. The status line names
the Grashof type and the crank angles where the linkage assembles. A linkage that cannot turn
a full revolution, or meets a position where the crank cannot drive it, shows that message
instead of the figure. Play turns the crank at ω, at display rate.

All of it runs in the browser, from the functions :mod:`lib.book.javascript` prints from
lib.fourbar's sympy results (``grashof``, ``crankState``, ``inverseDynamics``), so it works in
the static HTML book without a kernel and agrees with :func:`lib.fourbar.inverse_dynamics`
(tests/book/explorers/test_fourbar.py checks both in headless Chromium).

The state lives in traits that Python can read and set:

>>> explorer = FourbarExplorer(b=2.0, branch="crossed")
>>> explorer.linkage().b, explorer.branch
(2.0, 'crossed')
>>> explorer.omega = 50.0
Traceback (most recent call last):
...
traitlets.traitlets.TraitError: omega must be a number in [0.5, 20] rad/s, got 50.0
"""

from __future__ import annotations

import functools
import math

import traitlets

from lib import fourbar
from lib.book import javascript
from lib.book.explorers.controls import (
    Control,
    Explorer,
    controls_json,
    float_trait,
    float_traits,
    module_source,
)

__all__ = ["CONTROLS", "PINS", "FourbarExplorer", "esm"]

#: The sliders, by group: name, label, range, step, unit, starting value. The linkage starts
#: as the book's crank–rocker (chapter "The four-bar linkage").
CONTROLS = {
    "Lengths": (Control("a", "a", 0.2, 5.0, 0.01, "m", 1.0),
                Control("h", "h", 0.2, 5.0, 0.01, "m", 3.0),
                Control("b", "b", 0.2, 5.0, 0.01, "m", 2.5),
                Control("g", "g", 0.2, 10.0, 0.01, "m", 3.0)),
    "Masses": (Control("m1", "m₁", 0.1, 10.0, 0.01, "kg", 1.0),
               Control("m2", "m₂", 0.1, 10.0, 0.01, "kg", 2.0),
               Control("m3", "m₃", 0.1, 10.0, 0.01, "kg", 1.5)),
    "Inertias about the centres of mass": (
        Control("I1", "I₁", 0.0, 5.0, 0.01, "kg·m²", 0.0),
        Control("I2", "I₂", 0.0, 5.0, 0.01, "kg·m²", 0.0),
        Control("I3", "I₃", 0.0, 5.0, 0.01, "kg·m²", 0.0)),
    "Gravity, crank speed, branch": (
        Control("G", "G", 0.0, 20.0, 0.01, "m/s²", 9.81),
        Control("omega", "ω", 0.5, 20.0, 0.01, "rad/s", 6.28)),
}
#: The pins whose force magnitudes the plot can add.
PINS = ("O", "A", "B", "C")
_BY_NAME = {c.name: c for group in CONTROLS.values() for c in group}
#: The linkage's constants in the order the generated functions take them (lib.fourbar).
_PARAMETER_NAMES = [symbol.name for symbol in fourbar.PARAMETERS]
_THETA = Control("theta", "θ", 0.0, math.tau, 0.001, "rad", 0.0)


@functools.cache
def esm() -> str:
    """The explorer's ES module: the generated four-bar physics, the controls, the branches
    and their signs, then ``common.js`` and ``fourbar.js``."""
    signs = {branch: (1 if branch == "open" else -1) for branch in fourbar.BRANCHES}
    return module_source(javascript.fourbar_module(),
                         {"PARAMETERS": _PARAMETER_NAMES, "CONTROLS": controls_json(CONTROLS),
                          "BRANCHES": list(fourbar.BRANCHES),
                          "SIGMA": signs, "THETA": _THETA.__dict__},
                         "fourbar.js")


class FourbarExplorer(Explorer):
    """The four-bar explorer (see the module docstring). Keyword arguments set the starting
    values: any name of :data:`CONTROLS`, ``branch``, ``theta`` and ``forces`` (the pins whose
    force magnitudes are plotted, a subset of :data:`PINS`)."""

    branch = traitlets.Unicode("open").tag(sync=True)
    theta, _validate_theta = float_trait(_THETA)
    forces = traitlets.List(traitlets.Unicode(), default_value=[]).tag(sync=True)
    locals().update(float_traits(_BY_NAME.values()))

    @classmethod
    def module(cls) -> str:
        return esm()

    @traitlets.validate("branch")
    def _validate_branch(self, proposal):
        if proposal["value"] not in fourbar.BRANCHES:
            raise traitlets.TraitError(f"branch must be one of {list(fourbar.BRANCHES)}, got "
                                       f"{proposal['value']!r}")
        return proposal["value"]

    @traitlets.validate("forces")
    def _validate_forces(self, proposal):
        unknown = [pin for pin in proposal["value"] if pin not in PINS]
        if unknown:
            raise traitlets.TraitError(f"forces must be pins among {list(PINS)}, got {unknown}")
        return [pin for pin in PINS if pin in proposal["value"]]

    def linkage(self) -> fourbar.FourBar:
        """The linkage the explorer shows, as a :class:`lib.fourbar.FourBar` (ValueError when
        it cannot be assembled)."""
        return fourbar.FourBar(**{name: getattr(self, name) for name in _PARAMETER_NAMES})
