"""The live explorers: a control change recomputes, updates the existing artists (the figure is
not rebuilt) and shows the result; the formulations shown agree."""

import matplotlib.pyplot as plt
import numpy as np

from lib.book.widgets import Exercise1Explorer


def test_exercise1_explorer_updates_its_artists_in_place():
    explorer = Exercise1Explorer()
    explorer.update()
    figure, line = explorer.figure, explorer.lines["approach1"][0]
    before = np.array(line.get_xydata())
    explorer.controls["f1x"].value = 5.0  # what moving the slider does
    after = np.array(line.get_xydata())
    assert explorer.figure is figure and explorer.lines["approach1"][0] is line
    assert before.shape == after.shape and not np.allclose(before, after)
    assert explorer.last_difference < 1e-9
    assert "Largest difference between the formulations" in explorer.message.value
    assert len(explorer.output.outputs) == 1  # one image, replaced on every update
    assert explorer.output.outputs[0]["data"]["image/png"]
    assert plt.get_fignums() == []


def test_three_formulations_are_drawn_on_the_same_path():
    explorer = Exercise1Explorer()
    explorer.update()
    paths = [np.array(q1.get_xydata()) for q1, _ in explorer.lines.values()]
    assert np.allclose(paths[0], paths[1], atol=1e-9) and np.allclose(paths[0], paths[2])


def test_fourbar_explorer_moves_its_artists_and_redraws_the_torque():
    from lib.book.widgets import FourbarExplorer

    explorer = FourbarExplorer()
    explorer.update_linkage()
    figure, tau_line = explorer.figure, explorer.tau_line
    pin_a = explorer.drawing.pins["A"]
    before = pin_a.center
    explorer.frame.value = 18  # a quarter turn of the Play control
    assert pin_a.center != before and explorer.drawing.pins["A"] is pin_a
    assert explorer.marker.get_xdata()[0] == explorer.times[18]
    tau_before = np.array(tau_line.get_ydata())
    explorer.controls["m2"].value = 6.0
    assert explorer.figure is figure and explorer.tau_line is tau_line
    assert not np.allclose(tau_line.get_ydata(), tau_before)
    assert explorer.grashof_label.value.startswith("crank-rocker")
    assert explorer.message.value == ""
    assert len(explorer.output.outputs) == 1


def test_fourbar_explorer_explains_instead_of_failing():
    from lib.book.widgets import FourbarExplorer

    explorer = FourbarExplorer()
    explorer.update_linkage()
    explorer.controls["g"].value = 9.0  # nothing can close
    assert "Cannot show this linkage" in explorer.message.value
    explorer.controls["g"].value = 3.0
    explorer.controls["a"].value = 2.8  # a rocking crank: only part of the revolution works
    assert "cannot turn a full crank revolution" in explorer.message.value
    assert "rad" in explorer.message.value  # the θ range that does work
    explorer.frame.value = 5  # moving the crank with nothing to show is harmless
    explorer.controls["a"].value = 1.0
    assert explorer.message.value == ""
    explorer.pin_forces.value = True
    assert all(line.get_visible() for line in explorer.force_lines.values())
