"""lib/book/explorers/controls.py: the controls' ranges and the module text."""

import json

import pytest
import traitlets

from lib.book.explorers import controls
from lib.book.explorers.controls import Control, check_value

A = Control("a", "a", 0.2, 5.0, 0.01, "m", 1.0)


@pytest.mark.parametrize("value", [0.2, 1, 5.0, "2.5"])
def test_a_value_in_range_is_taken_as_a_float(value):
    assert check_value(A, value) == float(value)


@pytest.mark.parametrize("value", [0.19, 5.01, float("nan"), float("inf"), True, None, "x",
                                   [1.0]])
def test_a_value_out_of_range_names_the_control_and_its_range(value):
    with pytest.raises(ValueError, match=r"^a must be a number in \[0.2, 5\] m, got "):
        check_value(A, value)


def test_the_trait_refuses_what_the_slider_does_not_offer():
    class Holder(traitlets.HasTraits):
        a, _validate_a = controls.float_trait(A)

    holder = Holder()
    assert holder.a == 1.0
    holder.a = 4.5
    with pytest.raises(traitlets.TraitError, match=r"a must be a number in \[0.2, 5\] m"):
        holder.a = 6.0
    assert holder.a == 4.5


def test_the_controls_reach_javascript_as_groups():
    groups = json.loads(controls.controls_json({"Lengths": (A,)}))
    assert groups == [{"title": "Lengths", "controls": [
        {"name": "a", "label": "a", "min": 0.2, "max": 5.0, "step": 0.01, "unit": "m",
         "default": 1.0}]}]


def test_the_module_is_the_generated_code_then_the_data_then_the_scripts():
    source = controls.module_source("// generated", {"X": [1, 2], "Y": '{"k": 1}'},
                                    "fourbar.js")
    order = [source.index(s) for s in ("// generated", "const X = [1, 2];",
                                       'const Y = {"k": 1};', "function rangeControl(",
                                       "export default {render}")]
    assert order == sorted(order)
    assert "import " not in source.replace("import(", "")  # a blob module cannot import


def test_the_scripts_compute_no_physics():
    """The hand-written files draw and react; every formula comes from the generated module.
    A trigonometric, square-root or norm call in them would be a formula typed by hand."""
    for name in ("common.js", "fourbar.js", "exercise1.js"):
        text = controls.script(name)
        for call in ("Math.sin", "Math.cos", "Math.tan", "Math.sqrt", "Math.hypot", "Math.atan",
                     "Math.acos", "Math.asin"):
            assert call not in text, (name, call)
