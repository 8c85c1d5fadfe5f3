"""Planted mistakes for lib/book/explorers/common.js, the explorers' controls and plots (see
tests/mutation_check.py; a file named <name>_js.py mutates <name>.js)."""

MODULE = "lib/book/explorers/common.js"
TESTS = ["tests/book/explorers/test_fourbar.py", "tests/book/explorers/test_exercise1.py"]
MUTANTS = [
    ("sliders act only on release", 'input.addEventListener("input", () => { show(); '
     'onInput(Number(input.value)); });',
     'input.addEventListener("change", () => { show(); onInput(Number(input.value)); });',
     "torque_on_the_screen"),
    ("a control without its label", 'const label = node("label", {for: id, class: "pmb-name", '
     'text: spec.label});', 'const label = node("span", {class: "pmb-name", text: spec.label});',
     "keyboard"),
    ("the plot's axes keep their first range",
     "    this.range = {x: [xlo, xhi === xlo ? xlo + 1 : xhi], y: [ylo, yhi]};",
     "    if (!this.fitted) this.range = {x: [xlo, xhi === xlo ? xlo + 1 : xhi], y: [ylo, yhi]};"
     "\n    this.fitted = true;",
     "pin_forces"),
]
