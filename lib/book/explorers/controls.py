"""What the explorers share: their controls, defined once in Python, and the ES module text.

An explorer is an `anywidget <https://anywidget.dev>`_ widget: one ES module (``_esm``) that
renders it in the browser, in the static HTML book (no kernel) and live in JupyterLab alike.
The module is put together here, as text, from

1. the generated physics (:mod:`lib.book.javascript`: printed from lib's sympy results),
2. data generated from Python (the controls below, the branches),
3. the hand-written drawing and event code next to this file (``common.js`` and the
   explorer's own ``.js``), which computes nothing itself.

A blob module cannot import another, so the parts are concatenated. Each control is a
:class:`Control`; its range is the one the slider offers, the one Python checks when a
notebook sets the value (:func:`check_value`), and the one the page states.

>>> c = Control("a", "a", 0.2, 5.0, 0.01, "m", 1.0)
>>> check_value(c, 2.0)
2.0
>>> check_value(c, 7.0)
Traceback (most recent call last):
...
ValueError: a must be a number in [0.2, 5] m, got 7.0
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import anywidget
import traitlets

__all__ = ["MOUNT", "Control", "Explorer", "check_value", "controls_json", "float_trait",
           "float_traits", "module_source", "script"]

_HERE = Path(__file__).parent

#: A JavaScript function ``([esm, css, state]) => Promise`` that renders an explorer into a
#: new ``<div class="pmb-mounted">`` of the page, with a stand-in for anywidget's model
#: (``get``, ``set`` with change events, ``on``, ``save_changes``) holding ``state``: how the
#: tests and the bench run an explorer's own module without a widget manager. The state is
#: ``window.pmbState``; the element's ``pmbExplorer`` is what the explorer exposes.
MOUNT = """([esm, css, state]) => {
  const style = document.createElement("style");
  style.textContent = css;
  document.head.append(style);
  const listeners = {};
  const model = {
    get: key => state[key],
    set: (key, value) => {
      state[key] = value;
      for (const listener of listeners[`change:${key}`] || []) listener();
    },
    on: (event, listener) => { (listeners[event] = listeners[event] || []).push(listener); },
    save_changes: () => {},
  };
  window.pmbState = state;
  const el = document.createElement("div");
  el.className = "pmb-mounted";
  document.body.append(el);
  return import(URL.createObjectURL(new Blob([esm], {type: "text/javascript"})))
    .then(module => { module.default.render({model, el}); });
}"""


@dataclass(frozen=True)
class Control:
    """A slider: the trait ``name`` it sets, the ``label`` it shows, its range, step, unit and
    the value it starts at."""

    name: str
    label: str
    min: float
    max: float
    step: float
    unit: str
    default: float


def check_value(control: Control, value) -> float:
    """``value`` as a float when it lies in the control's range; ValueError naming the control
    and its range otherwise (what a notebook that sets an explorer's trait gets)."""
    message = (f"{control.name} must be a number in [{control.min:g}, {control.max:g}]"
               f"{' ' + control.unit if control.unit else ''}, got {value!r}")
    if isinstance(value, bool):
        raise ValueError(message)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(message) from None
    if not (math.isfinite(number) and control.min <= number <= control.max):
        raise ValueError(message)
    return number


def float_trait(control: Control):
    """A synced float trait for the control and its traitlets validator, which refuses values
    outside the control's range with :func:`check_value`'s message. In a class body::

        a, _validate_a = float_trait(Control("a", "a", 0.2, 5.0, 0.01, "m", 1.0))
    """
    def validate(self, proposal):
        try:
            return check_value(control, proposal["value"])
        except ValueError as error:
            raise traitlets.TraitError(str(error)) from None

    return (traitlets.Float(control.default).tag(sync=True),
            traitlets.validate(control.name)(validate))


def float_traits(controls) -> dict:
    """:func:`float_trait` for each control, by name (the trait) and ``_validate_<name>`` (its
    validator), to be put into a class body: ``locals().update(float_traits(...))``."""
    traits = {}
    for control in controls:
        traits[control.name], traits[f"_validate_{control.name}"] = float_trait(control)
    return traits


class Explorer(anywidget.AnyWidget):
    """What every explorer is: an anywidget widget whose ES module is its class's
    :meth:`module` (built once per process) and whose style is ``explorers.css``."""

    _esm = traitlets.Unicode().tag(sync=True)
    _css = traitlets.Unicode().tag(sync=True)

    @classmethod
    def module(cls) -> str:
        raise NotImplementedError

    @traitlets.default("_esm")
    def _default_esm(self):
        return self.module()

    @traitlets.default("_css")
    def _default_css(self):
        return script("explorers.css")


def controls_json(groups: dict[str, tuple[Control, ...]]) -> str:
    """The control groups as the JavaScript array ``[{title, controls: [...]}, ...]``."""
    return json.dumps([{"title": title, "controls": [asdict(c) for c in controls]}
                       for title, controls in groups.items()], ensure_ascii=False)


@functools.cache
def script(name: str) -> str:
    """The text of a hand-written file next to this module (``common.js``, ``fourbar.js``,
    ``explorers.css``, ...)."""
    return (_HERE / name).read_text(encoding="utf-8")


def module_source(generated: str, data: dict[str, object], explorer: str) -> str:
    """One self-contained ES module: the ``generated`` physics, the ``data`` as constants
    (JSON), ``common.js`` and the ``explorer``'s own script, in that order."""
    constants = "\n".join(f"const {key} = {value if isinstance(value, str) else json.dumps(value)};"
                          for key, value in data.items())
    return "\n\n".join([generated, "// Data generated from Python", constants,
                        script("common.js"), script(explorer)]) + "\n"
