"""Planted mistakes for lib/book/explorers/fourbar.js, the four-bar explorer's drawing and
events (see tests/mutation_check.py; a file named <name>_js.py mutates <name>.js)."""

MODULE = "lib/book/explorers/fourbar.js"
TESTS = ["tests/book/explorers/test_fourbar.py"]
MUTANTS = [
    ("the branch control ignored", "sigma = SIGMA[model.get(\"branch\")];", "sigma = 1;",
     "torque_on_the_screen"),
    ("the revolution computed at half the crank speed",
     "? inverseDynamics(p, th, omega, 0, sigma) : null;",
     "? inverseDynamics(p, th, omega / 2, 0, sigma) : null;",
     "torque_on_the_screen"),
    ("the drawing from the open branch whatever the branch",
     "    const state = crankState(p, th, sigma);\n    if (!state.closes",
     "    const state = crankState(p, th, 1);\n    if (!state.closes",
     "drawing_is_the_linkage"),
    ("the axes never refit when the pin forces are toggled",
     "    legendBox.replaceChildren(legend([[\"τ\", {stroke: COLOURS.tau, width: 2}],\n"
     "      ...shown.map(pin => [`|F_${pin}|`, {stroke: COLOURS[pin], width: 1.2}])]));\n"
     "    plot.fit();",
     "    legendBox.replaceChildren(legend([[\"τ\", {stroke: COLOURS.tau, width: 2}],\n"
     "      ...shown.map(pin => [`|F_${pin}|`, {stroke: COLOURS[pin], width: 1.2}])]));",
     "pin_forces"),
    ("a stale figure next to the message", "    figures.hidden = true;\n",
     "    figures.hidden = false;\n",
     "cannot_close"),
    ("a dead point drawn instead of refused",
     "      if (row === null) {\n        refuse(",
     "      if (false) {\n        refuse(",
     "crank_cannot_drive"),
    ("Play does not turn the crank", "current.omega * dt", "0 * dt",
     "play"),
    ("Pause does not stop", "    playing = false;\n    play.textContent", "    play.textContent",
     "play"),
    ("the marker at the wrong time",
     "plot.mark((((th % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) / omega % period, row[0]);",
     "plot.mark(th, row[0]);",
     "keyboard"),
]
