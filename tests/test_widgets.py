"""The live explorers: a control change recomputes, updates the existing artists (the figure is
not rebuilt) and shows the result; the formulations shown agree."""

import matplotlib.pyplot as plt
import numpy as np

from lib.widgets import Exercise1Explorer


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
